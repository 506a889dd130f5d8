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
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/algorithms/nsga2.hpp>
#include <moshape/core/problem.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {

/// Every setting of one run; the defaults are `moshape run`'s.
struct RunConfig {
  /// Problem: a rover scenario file when `scenario` is set, else a synthetic problem by name
  /// (zdt1..zdt6, dtlz1..dtlz7).
  std::string scenario;
  std::string problem = "zdt1";  ///< the synthetic problem when `scenario` is empty
  std::size_t objectives = 0;    ///< 0 = the problem's standard count
  std::size_t variables = 0;     ///< 0 = the problem's standard count

  /// Algorithm and its stopping rule: generations, or an evaluation budget when > 0.
  std::string algorithm = "nsga2";  ///< nsga2 or spea2
  std::size_t population = 100;     ///< individuals per generation
  std::size_t archive = 0;          ///< SPEA2 archive size; 0 = population
  /// NSGA-II's truncation of the last front; anything but crowding is an error for spea2.
  Nsga2Survival survival = Nsga2Survival::crowding;
  /// NSGA-II's handling of objective-vector copies (Nsga2Duplicates); `last` is an error for spea2.
  Nsga2Duplicates duplicates = Nsga2Duplicates::keep;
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

  std::uint64_t seed = 1;   ///< the run's only source of randomness
  std::size_t threads = 1;  ///< evaluation threads, 0 = all; results do not depend on it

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

/// The problem `config` names (scenario or synthetic problem, with its sizes).
Problem make_run_problem(const RunConfig& config);
/// The algorithm of `config` with its variation, survival and refinement settings for `problem`
/// (whose shape decides e.g. per-rover crossover blocks).
std::unique_ptr<Algorithm> make_run_algorithm(const RunConfig& config, const Problem& problem);

}  // namespace moshape
