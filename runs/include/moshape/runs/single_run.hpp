#pragma once
/// \file
/// One run, from a RunConfig to its output directory, in two steps a study runner can call
/// thousands of times:
///   resolve_run  checks everything by building every component (problem, shaping rule,
///                algorithm, refinement, limits) and fixes the run's identity; it only reads the
///                registry, so plug-ins are loaded once, before (load_run_plugins);
///   execute_run  runs a resolved run; it does not change it, so one ResolvedRun may be executed
///                again, or from several threads at once, with identical results.
///
/// A run directory holds:
///   front.csv        final non-dominated set, raw objectives in the problem's own sense
///                    (header: member and the objective names, quoted per RFC 4180)
///   genomes.csv      the decision vectors of the front members
///   generations.csv  one row per generation, written as the run goes (a killed run keeps its
///                    log in the staging directory): generation,evaluations,hypervolume,
///                    front_size,seconds,refinement_evaluations,refinement_nonfinite,entropy
///                    (entropy: the population's mean kNN entropy, the paper's proxy with
///                    k = 5, whatever the shaping rule; after-run refinement adds one last row,
///                    generation = last + 1, with the refined front's statistics), then one
///                    column per declared metric (ResolvedRun::metrics: the algorithm's, the
///                    problem's, the shaping rule's), nan where not measured;
///                    read_generations() reads it back, and logs of any earlier layout
///   metrics.csv      when the run declares metrics: name,better,description of each, so a
///                    report knows which way each column is better
///   archive.csv      runs whose result is an archive over behaviour cells (MOME): every member,
///                    member,cell, the descriptor's components, the objectives in the problem's
///                    sense (member: the index far-pois.csv and archive-trajectories.csv use;
///                    absent after an after-run refinement, which may move members out of cells)
///   centroids.csv    with archive.csv: the cells' centres, cell and the descriptor's components
///   trajectories.csv rover runs: every front member's path, member,step,rover,x,y
///   archive-trajectories.csv  rover runs with archive.csv: every archive member's path, the
///                    same layout
///   far-pois.csv     rover runs of scenarios with far POIs: member,in_front,far_paid for every
///                    member the run keeps (its final population or archive), 0/1 flags
///   scenario.yaml    rover runs: a copy of the scenario file, which run.yaml refers to, so the
///                    directory repeats from anywhere
///   run.yaml         the resolved configuration (enough to rerun the run), the moshape version,
///                    the run's identity and the scenario's digest
/// The files are written into a staging directory (StagedDirectory) that is renamed into place
/// only when complete, so an interrupted or failed run leaves no half-written output, and an
/// existing run is never overwritten.
///
/// Checkpoints (run_into_directory with RunCheckpoints): DIR.checkpoint, beside the run
/// directory DIR — a fixed place no clean-up removes — holds the whole state of the run every
/// `every` generations and when it is cancelled: the moshape version, the run's identity, the
/// generations log so far and the optimizer's state (population, archive, the shaping rule's
/// memory, every random stream, counters, compute seconds). It is replaced atomically and
/// deleted only once DIR is in place (with the temporaries killed attempts left beside it).
/// Running the same run into DIR again resumes from it and gives the files of an uninterrupted
/// run byte for byte but for the seconds column, which sums the compute time of all attempts.

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/algorithms/refinement.hpp>
#include <moshape/runs/run_config.hpp>

namespace moshape {

/// A run checked and built: everything execute_run needs, nothing it changes.
struct ResolvedRun {
  RunConfig config;             ///< canonical shaping and refine specs, reference point filled in
  std::string identity;         ///< run_identity(config)
  std::string scenario_text;    ///< the scenario file's content as read (rover runs)
  std::string scenario_digest;  ///< file_digest of it
  std::shared_ptr<const Problem> problem;       ///< shared by every execution (evaluation is const)
  std::shared_ptr<const ProblemDomain> domain;  ///< its domain's hooks (extra files, descriptors)
  std::vector<std::string> objective_names;     ///< the problem's, for front.csv's header
  std::vector<Sense> senses;                    ///< the problem's objective senses
  std::shared_ptr<const Shaper> shaper;         ///< the prototype every execution clones
  std::shared_ptr<const Algorithm> algorithm;   ///< built from the config, shared (run is const)
  std::optional<RefinementSettings> after_run_refinement;  ///< every = 0: the final front
  RunLimits limits;  ///< the algorithm's share of the budget; reference point minimised
  /// Declared metrics, the columns after generations.csv's own: the algorithm's, then the
  /// problem's (in `limits.metrics`), then the shaping rule's; names are unique.
  std::vector<MetricSpec> metrics;
  /// Things about the run that are legal but probably not meant, one sentence each, for the
  /// caller to show before the run starts (e.g. an entropy rule on one-sample behaviours).
  std::vector<std::string> warnings;
};

/// Loads the plug-ins of `config` into `registries` (a path loaded before is harmless), so that
/// resolve_run can find their rules, algorithms and problems. Call it once per process and
/// configuration set, before any run starts: afterwards the registries are only read.
void load_run_plugins(const RunConfig& config, Registries& registries);
/// The same for shaping plug-ins alone (MOSHAPE_SHAPING_PLUGIN), into a shaping registry.
void load_run_plugins(const RunConfig& config, ShaperRegistry& registry);

/// Checks and builds the run: the problem from its domain (its spec's `objectives=` and
/// `variables=` moved into their fields, the spec canonical), the shaper, the algorithm (its
/// spec with every parameter written out, `population=` moved into `population`, the legacy
/// algorithm_settings folded in), refinement and limits. Throws InvalidArgument (or the scenario
/// reader's ParseError) naming the field, the bad value and the rule; nothing is written.
ResolvedRun resolve_run(const RunConfig& config, const Registries& registries);
/// resolve_run with the built-in algorithms and problems and the rules of `shapers`.
ResolvedRun resolve_run(const RunConfig& config, const ShaperRegistry& shapers);

/// The same run with another seed (and so another identity); nothing is rebuilt.
ResolvedRun with_seed(ResolvedRun run, std::uint64_t seed);

/// What execute_run() produced: everything write_run_outputs() puts in a run directory.
struct SingleRunOutcome {
  RunConfig resolved;                        ///< canonical shaping spec, reference point filled in
  std::string identity;                      ///< run_identity(resolved)
  std::string scenario_text;                 ///< rover runs: copied into the run directory
  std::string scenario_digest;               ///< file_digest of scenario_text (rover runs)
  std::vector<std::string> objective_names;  ///< front.csv's objective columns
  std::vector<Sense> senses;                 ///< the problem's objective senses
  RunResult result;                          ///< the final population and front
  std::vector<GenerationStats> generations;  ///< every generation's statistics, in order
  std::vector<MetricSpec> metrics;           ///< ResolvedRun::metrics
  std::vector<RunFile> extra_files;  ///< written beside the standard ones (trajectories.csv)
};

/// Runs a resolved run; `progress` (may be empty) sees every generation's statistics as they
/// come, on the calling thread, with the behaviour entropy at every `entropy_every`-th generation
/// (0 = none); the outcome's last row always has it.
SingleRunOutcome execute_run(const ResolvedRun& run, const Observer& progress = {},
                             std::size_t entropy_every = 1);

/// load_run_plugins + resolve_run + execute_run, for one-off runs.
SingleRunOutcome execute_run(const RunConfig& config, Registries& registries,
                             const Observer& progress = {});
/// The same with the built-in algorithms and problems and the rules of `registry`.
SingleRunOutcome execute_run(const RunConfig& config, ShaperRegistry& registry,
                             const Observer& progress = {});

/// Writes the outcome into `directory` (which must not exist or be empty), all at once.
void write_run_outputs(const std::string& directory, const SingleRunOutcome& outcome);

/// A request to stop runs between generations (SIGINT, SIGTERM, a Python KeyboardInterrupt).
/// Thread-safe and lock-free, so a signal handler may set it.
class CancelToken {
 public:
  void request() noexcept { requested_.store(true); }  ///< asks every run that checks it to stop
  bool requested() const noexcept { return requested_.load(); }  ///< whether it was asked
  void reset() noexcept { requested_.store(false); }             ///< forgets the request

 private:
  std::atomic<bool> requested_{false};
};

/// Where and how often a run saves itself, and what may stop it early.
struct RunCheckpoints {
  std::string path;       ///< the checkpoint file (checkpoint_path()); empty = none at all
  std::size_t every = 0;  ///< generations between checkpoints; 0 = only when cancelled
  const CancelToken* cancel = nullptr;  ///< checked between generations; may be null
};

/// DIR.checkpoint for the run directory DIR (a study's trials/ID/seed-R.checkpoint).
std::string checkpoint_path(const std::string& run_directory);

/// Thrown by run_into_directory() when its cancel token was set: the run stopped between two
/// generations, wrote its checkpoint (when it has a path) and nothing else.
class RunCancelled : public Error {
 public:
  /// `generation`: the last completed one.
  RunCancelled(std::size_t generation, std::string checkpoint);
  std::size_t generation() const { return generation_; }         ///< last completed
  const std::string& checkpoint() const { return checkpoint_; }  ///< "" when none written

 private:
  std::size_t generation_;
  std::string checkpoint_;
};

/// Claims `directory` first (so a bad --out fails before the run), executes the run streaming
/// generations.csv into the staging directory, writes the other files and puts the directory in
/// place. Returns the outcome.
/// `log_every` thins generations.csv to every log_every-th generation (the last one always
/// logged); the outcome keeps every generation.
///
/// With `checkpoints`, the run is driven a generation at a time (Algorithm::start): it resumes
/// from checkpoints.path when that file exists — refusing, with the file's name, one of another
/// moshape version or run identity, or a truncated one, and leaving it in place — saves itself
/// there every `every` generations, and on a cancel request saves itself and throws
/// RunCancelled. `every` needs an algorithm that steps and a shaping rule that can save its
/// state (both refused by name otherwise); an algorithm that only runs to completion is run as
/// before, uncancellable, when `every` is 0.
SingleRunOutcome run_into_directory(const ResolvedRun& run, const std::string& directory,
                                    const Observer& progress = {}, std::size_t log_every = 1,
                                    const RunCheckpoints& checkpoints = {});

/// Reads a generations.csv back (as run_into_directory and write_run_outputs write it, with
/// any number of metric columns, or as earlier versions wrote it: without entropy or metrics).
/// Throws ParseError naming the file and line of anything else.
std::vector<GenerationStats> read_generations(const std::string& path);

/// Reads a run directory's metrics.csv; none when the file is absent (a run without declared
/// metrics, or one written before they existed). Throws ParseError naming the file and line.
std::vector<MetricSpec> read_run_metrics(const std::string& run_directory);

}  // namespace moshape
