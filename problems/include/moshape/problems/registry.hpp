#pragma once
/// \file
/// The problem registry: the problems `moshape run --problem NAME:key=value` and a study spec's
/// `problem:` can name, built-in (ZDT, DTLZ, the rover domain) or added by a plug-in or by code.
/// A ProblemDomain says how a kind of problem is built from its typed parameters and what it
/// adds to a run beyond evaluation — the domain hooks: its default hypervolume reference point,
/// its agents' genome blocks (per-agent crossover), extra files about the final front
/// (trajectories.csv), behaviour descriptors (fixed-length vectors with finite bounds, for
/// archive methods such as MOME) and the yes/no outcomes a report judges its trials by (the
/// rover domain's escape from the local optimum). Every hook is optional; a run that needs a
/// missing one is refused naming the problem and the hook.

#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <moshape/core/descriptor.hpp>
#include <moshape/core/metrics.hpp>
#include <moshape/core/parameters.hpp>
#include <moshape/core/problem.hpp>
#include <moshape/core/types.hpp>

namespace moshape {

/// What a domain's factory is given: the checked parameters, and for a domain that reads its
/// problem from a file (the rover's scenario) that file's path and content.
struct ProblemSource {
  const ParameterValues& parameters;  ///< every declared parameter, defaults filled in
  std::string file;                   ///< path as given (messages name it); empty without
  std::string file_text;              ///< its content, read once by the caller
};

/// One file a run writes beside its standard ones: its name in the run directory and content.
struct RunFile {
  std::string name;     ///< file name, no directory
  std::string content;  ///< written as is
};

/// What a run kept at the end, for a domain's extra files (ProblemDomain::extra_outputs).
struct FinalMembers {
  std::span<const Vector> genomes;     ///< the final population, or the whole archive
  std::span<const std::size_t> front;  ///< its distinct non-dominated members (indexes genomes)
  /// The algorithm keeps an archive over behaviour cells (MOME): the run writes archive.csv,
  /// and files about every member are wanted, not only about the front's.
  bool archive = false;
};

/// One trial judged by a yes/no criterion on its final front (TrialOutcome::judge).
struct FrontVerdict {
  bool achieved = false;            ///< some front member meets the criterion
  std::size_t members = 0;          ///< front members looked at
  std::size_t members_meeting = 0;  ///< of which meet it
};

/// A yes/no criterion a domain judges its trials by, beyond the objectives (the rover domain:
/// escape from the local optimum, a front member paid by a POI behind the wall). A report gives
/// each criterion of a problem a table: per variant the trials, how many achieved it, the rate
/// with a Wilson 95 % interval and the front members meeting it; stats.csv rows
/// NAME_trials, NAME_count, NAME_rate, NAME_wilson_low and NAME_wilson_high (NAME: `name`).
struct TrialOutcome {
  std::string name;             ///< in stats.csv, e.g. "escape"
  std::string title;            ///< the report section's heading
  std::string explanation;      ///< its paragraph: what counts and how it is computed
  std::string achieved_column;  ///< e.g. "escaped"
  std::string rate_column;      ///< e.g. "escape rate"
  std::string members_column;   ///< e.g. "front members paid by a far POI"
  /// Judges one finished trial from the files of its directory (extra_outputs' included);
  /// throws Error when they cannot be read.
  std::function<FrontVerdict(const std::string& trial_directory)> judge;
  /// Optional: the same criterion on everything the algorithm keeps at the end (its final
  /// population or archive), not only its front; the report then gives both, with stats.csv rows
  /// NAME_kept_count, NAME_kept_rate, NAME_kept_wilson_low and NAME_kept_wilson_high.
  std::function<FrontVerdict(const std::string& trial_directory)> judge_kept;
  std::string kept_explanation;     ///< the sentence saying what judge_kept counts
  std::string kept_members_column;  ///< e.g. "kept members paid by a far POI"
  /// Optional: what it means for the report's other numbers when no trial of any variant
  /// achieved it (front or kept), added to the problem's "In short" sentence then.
  std::string none_achieved;
};

/// A kind of problem: its parameters, its factory and its hooks.
struct ProblemDomain {
  std::string name;                       ///< the spec's name part; no ':' ',' '=' or blanks
  std::string summary;                    ///< one line for `moshape problems`
  std::vector<ParameterSpec> parameters;  ///< in the order canonical specs list them
  /// Its problems are read from a file (a run's `scenario`), which the factory receives.
  bool reads_file = false;
  std::function<Problem(const ProblemSource&)> make;  ///< the factory (required)

  /// Hypervolume reference point in the problem's own sense, one value per objective.
  std::function<std::vector<double>(const Problem&)> default_reference_point;
  /// Genome index blocks of the agents (crossover sbx-per-agent); absent = not multi-agent.
  std::function<std::vector<IndexRange>(const Problem&)> agent_blocks;
  /// Files about what the run kept (the front's members; every member when it is an archive).
  std::function<std::vector<RunFile>(const Problem&, const FinalMembers&)> extra_outputs;
  /// The behaviour descriptors a problem offers, the first being its default.
  std::function<std::vector<BehaviourDescriptor>(const Problem&)> descriptors;
  /// The criteria its trials are judged by in a report (may be none for a given problem).
  std::function<std::vector<TrialOutcome>(const Problem&)> outcomes;
  /// Metrics of the raw objectives it declares (the synthetic problems: IGD, IGD+ and additive
  /// epsilon against a sample of the true front), logged every generation like hypervolume.
  std::function<std::vector<ObjectiveMetric>(const Problem&)> metrics;
};

/// Problem domains by name: builds problems from spec strings, checking every parameter.
class ProblemRegistry {
 public:
  /// An empty registry; builtin_problem_registry() (studies) holds moshape's.
  ProblemRegistry() = default;

  /// Adds a domain. Throws InvalidArgument when the name is taken, empty or contains ':' ',' '='
  /// or a blank, when it has no factory, or when a default breaks its own parameter's rule.
  void add(ProblemDomain domain);

  /// Parses "name" or "name:key=value,..." against the domain's parameters, defaults filled in.
  /// Names match case-insensitively when no domain has the exact name ("ZDT1" is zdt1). Throws
  /// InvalidArgument listing the known problems or the domain's parameters, or naming the bad
  /// value and its rule.
  ParameterValues parse(const std::string& spec) const;
  /// parse() and the domain's factory; `file` and `file_text` as ProblemSource holds them.
  Problem make(const std::string& spec, const std::string& file = {},
               const std::string& file_text = {}) const;

  bool contains(const std::string& name) const;  ///< exactly or case-insensitively
  std::vector<std::string> names() const;        ///< sorted
  /// The domain called `name` (see parse()); throws InvalidArgument listing the known ones.
  const ProblemDomain& domain(const std::string& name) const;

  /// Help text: every problem with its parameters, defaults and hooks.
  std::string describe() const;

 private:
  const ProblemDomain* find(const std::string& name) const;
  std::map<std::string, ProblemDomain> domains_;
};

/// Adds zdt1, zdt2, zdt3, zdt4, zdt6 and dtlz1 ... dtlz7, each with `objectives` and
/// `variables` (0 = the problem's standard count), their reference points and the decision
/// vector as descriptor.
void register_synthetic_problems(ProblemRegistry& registry);

}  // namespace moshape
