#pragma once
/// \file
/// The full configuration of one optimisation run, as `moshape run` and study specs give it.
/// It is a plain struct; its settings are described once, in the table run_fields(), which
/// drives reading and writing run.yaml, the command line's flags and a study's overrides, so a
/// new setting is added in one place. run.yaml stores a configuration resolved (every default
/// written out), and reading that file back gives the same configuration, so any run can be
/// repeated exactly.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/core/problem.hpp>
#include <moshape/runs/registries.hpp>

namespace moshape {

/// Every setting of one run; the defaults are `moshape run`'s.
struct RunConfig {
  /// Problem: a rover scenario file when `scenario` is set, else a registered problem's spec
  /// (`moshape problems`): zdt1..zdt6, dtlz1..dtlz7, a plug-in's, with parameters
  /// (`dtlz2:objectives=3`). A problem's `objectives` and `variables` parameters are the two
  /// fields below: resolve_run() moves them out of the spec, so equal runs read alike.
  std::string scenario;
  std::string problem = "zdt1";  ///< the problem spec when `scenario` is empty
  std::size_t objectives = 0;    ///< 0 = the problem's standard count
  std::size_t variables = 0;     ///< 0 = the problem's standard count

  /// Algorithm: a registered algorithm's spec (`moshape algorithms`), e.g. "nsga2",
  /// "nsga2:survival=pruning-crowding", "spea2:archive=100"; resolve_run() writes every
  /// parameter out. Every algorithm takes `population=` too, which resolve_run() moves into
  /// `population`. Its stopping rule: generations, or an evaluation budget when > 0.
  std::string algorithm = "nsga2";
  std::size_t population = 100;  ///< individuals per generation
  /// Algorithm parameters given as settings of their own, as run.yaml files and flags of
  /// earlier moshape versions name them (archive, survival, duplicates): resolve_run() moves
  /// them into `algorithm`, refusing one the spec also gives or the algorithm does not take.
  std::map<std::string, std::string> algorithm_settings;
  std::size_t generations = 250;  ///< the stopping rule when evaluations is 0
  std::size_t evaluations = 0;    ///< > 0: stop after this many evaluations instead

  /// Variation: crossover sbx|none|sbx-per-agent (rover: SBX applied to each rover's policy as
  /// a block), mutation polynomial|policy.
  std::string crossover = "sbx";
  double crossover_probability = 0.9;   ///< SBX: chance a pair is recombined
  double crossover_eta = 20.0;          ///< SBX distribution index
  std::string mutation = "polynomial";  ///< polynomial or policy
  double mutation_probability = 0.0;    ///< polynomial, per variable; 0 = 1/n
  double mutation_eta = 20.0;           ///< polynomial
  double mutation_rate = 0.75;          ///< policy
  double mutation_scale = 0.5;          ///< policy

  /// Fitness shaping: a registry spec, and plug-ins that add rules.
  std::string shaping = "none";
  std::vector<std::string> plugins;  ///< shared libraries whose rules `shaping` may name

  /// NLopt refinement spec (see parse_refinement_spec); empty = none. every=0 refines the final
  /// front after the run, every=K >= 1 inside the run.
  std::string refine;
  /// Behaviour descriptor an archive algorithm (MOME) keys its cells on: one the problem offers
  /// (`moshape problems` lists them, e.g. the rover's final-positions); empty = the problem's
  /// first. Other algorithms ignore it, and resolve_run() clears it for them.
  std::string descriptor;

  std::uint64_t seed = 1;   ///< the run's only source of randomness
  std::size_t threads = 1;  ///< evaluation threads, 0 = all; results do not depend on it
  /// Generations between checkpoints of a run into a directory (single_run.hpp), 0 = none;
  /// like `threads`, it does not change results and is outside the run's identity.
  std::size_t checkpoint_every = 0;

  /// Hypervolume reference point in the problem's own sense; empty = the problem's default.
  std::vector<double> reference_point;

  /// The paper's Table 1 settings for rover runs: population 75, 10 000 generations, policy
  /// mutation 0.75 / 0.5, no crossover.
  static RunConfig rover_defaults(const std::string& scenario);

  /// The checks that need no file and no registry (names, ranges, limits); empty when they
  /// pass, else names the field, the value and the rule. resolve_run() (single_run.hpp) checks
  /// everything else by building every component.
  std::string validation_error() const;
  void validate() const;  ///< throws InvalidArgument(validation_error())
};

/// One setting of RunConfig: how it is named in run.yaml and on the command line, and how it is
/// read from and written as text. Every reader and writer of configurations goes through this
/// table, so they cannot disagree.
struct RunField {
  std::string key;   ///< run.yaml key, e.g. "crossover_probability"
  std::string flag;  ///< command-line option without "--", e.g. "crossover-probability"
  std::string help;  ///< one line (or a few) for --help
  /// A list: a YAML sequence; on the command line either repeated (plugins) or one text of
  /// numbers separated by blanks or commas (reference point).
  bool list = false;
  /// Whether the setting changes results. `threads` does not, so it is outside a run's identity.
  bool identity = true;
  /// An algorithm parameter that earlier versions kept as a setting of its own (survival,
  /// duplicates, archive): read from files, specs and flags into RunConfig::algorithm_settings,
  /// never written (the algorithm spec holds it), and in the identity where it always was.
  bool legacy = false;
  /// The value as text, one item for a scalar: the exact text that `set` reads back.
  std::function<std::vector<std::string>(const RunConfig&)> get;
  /// Reads `items` (one for a scalar) into the configuration. Throws InvalidArgument worded
  /// "<name> = '<text>' is invalid; expected <rule>", `name` as the caller calls the setting.
  std::function<void(RunConfig&, const std::vector<std::string>& items, const std::string& name)>
      set;
};

/// Every setting, in run.yaml order.
const std::vector<RunField>& run_fields();
/// The field with run.yaml key `key`, or nullptr.
const RunField* find_run_field(const std::string& key);
std::vector<std::string> run_field_keys();  ///< the keys of run_fields(), in order

/// What run.yaml records besides the settings: who wrote it, and what makes the run itself.
struct RunRecord {
  std::string moshape_version;  ///< empty: a configuration written by hand
  std::string identity;         ///< run_identity() of the settings
  std::string scenario_digest;  ///< scenario_digest() of the scenario file, when there is one
};

/// Writes `config` as YAML: a header comment, the record's keys (when set) and every setting.
void write_run_config(std::ostream& out, const RunConfig& config, const RunRecord& record = {});

/// Reads a run.yaml. A file that moshape wrote (it has `moshape_version`) must hold every
/// setting, so a truncated file is refused naming the missing keys; a file written by hand
/// (no `moshape_version`) may give any subset, the rest keeping their defaults. Relative
/// `scenario` and `plugins` paths are taken relative to the file's own folder. When the file
/// records a `scenario_digest`, the scenario must still have that content. Throws ParseError
/// ("path:line: ...") naming the key and what was expected, InvalidArgument when the file
/// cannot be opened.
RunConfig read_run_config(const std::string& path);

/// A short stable identity of the settings that change results (every field but `threads` and
/// `plugins`, whose location does not matter: the shaping spec names the rule),
/// with the scenario file stood in for by its content: equal for equal runs wherever their files
/// live, different when anything that matters differs. 16 hexadecimal digits.
std::string run_identity(const RunConfig& config);
/// The same with the scenario's digest already known (file_digest of config.scenario).
std::string run_identity(const RunConfig& config, const std::string& scenario_digest);

/// A digest of the content of a file (SHA-1 based, 32 hexadecimal digits). Throws
/// InvalidArgument naming the path when it cannot be read.
std::string file_digest(const std::string& path);

/// The domain of the problem `config` names: the problem spec's, or the rover domain's when a
/// scenario is given and the spec names no domain read from a file.
const ProblemDomain& run_problem_domain(const RunConfig& config, const ProblemRegistry& problems);
/// The problem `config` names (scenario or registered problem, with its sizes).
Problem make_run_problem(const RunConfig& config, const ProblemRegistry& problems);
/// make_run_problem with the built-in problems.
Problem make_run_problem(const RunConfig& config);
/// The algorithm of `config` (a resolved one: resolve_run) with the run's variation and
/// refinement for `problem` (whose domain decides e.g. per-rover crossover blocks).
std::unique_ptr<Algorithm> make_run_algorithm(const RunConfig& config, const Problem& problem,
                                              const Registries& registries);
/// make_run_algorithm with the built-in algorithms and problems.
std::unique_ptr<Algorithm> make_run_algorithm(const RunConfig& config, const Problem& problem);

/// Settings that a spec string and a setting of their own both name: the algorithm spec's
/// `population=` with `population`, the problem spec's `objectives=` / `variables=` with
/// theirs. `given` holds the run.yaml keys the caller set explicitly (flags, a study's entries);
/// a default is not given, and the spec wins over it. Empty when nothing clashes, else names
/// both, e.g. "algorithm 'nsga2:population=75' and population = 50 both set population; give
/// one of them".
std::string spec_setting_conflict(const RunConfig& config, const std::vector<std::string>& given);

}  // namespace moshape
