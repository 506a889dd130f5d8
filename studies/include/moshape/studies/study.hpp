#pragma once
/// \file
/// Comparative studies: a grid of configurations (problems x algorithms x shaping variants x
/// refinement variants) run over common seeds, resumable, on one machine or under MPI.
///
/// The study spec (YAML; unknown keys are errors naming file, line and key):
/// \verbatim
///   name: demo                          # optional; default: the spec file's stem
///   problems:                           # each: a problem spec ("dtlz2:objectives=4"), or a map:
///     - name: exp1                      #   `scenario:` or `problem:`, a `name:` label and any
///                                       #   run setting (reference_point, variables, ...)
///       scenario: ../../problems/rover/scenarios/exp1-wall.yaml   # relative to the spec
///       reference_point: [-1, -1]
///     - {problem: zdt1, shaping: none}  #   `shaping:` in a problem keeps only the variants
///                                       #   it names there (a one-sample behaviour has no
///                                       #   entropy to reward)
///   algorithms:                         # optional; each an algorithm spec (a grid such as
///     - nsga2                           #   survival=[crowding,pruning-crowding] expands to one
///     - "spea2:archive=[50,100]"        #   entry per value) or a map: `algorithm:` (a spec,
///     - {algorithm: nsga2, name: big, population: 200}   # grids too), `name:` and settings
///     - {algorithm: nsga2, shaping: [none, "entropy-bonus:beta=0.05"]}  # its own variants,
///                                       #   in place of the study's list below
///   shaping:                            # shaping specs; `beta=[0,0.05]` expands to one variant
///     - entropy-bonus:beta=[0,0.05],k=5 #   per value
///     - {name: "no bonus", shaping: none}  # a display name (one spec, no grid): the variant's
///                                       #   label, not part of its identity; without one the
///                                       #   label is short_shaping_names()' ("β = 0.05")
///   refine: ["", "bobyqa:members=5"]    # optional; "" = no refinement
///   budget: {generations: 2000}         # or {evaluations: N}
///   seeds: 1..10                        # or a list [1, 2, 5]
///   baseline: entropy-bonus:beta=0,k=5  # a variant label, or the shaping spec of one variant
///                                       #   (default: the first variant)
///   plugins: [librules.so]              # plug-ins (rules, algorithms, problems), relative to
///                                       #   the spec
///   log_every: 10                       # generations.csv every 10th generation (and the last)
///   checkpoint_every: 500               # each trial saves itself every 500 generations
///                                       #   (trials/<id>/seed-<r>.checkpoint); rerunning the
///                                       #   command resumes killed trials mid-way
///   settings: {threads: 1}              # run settings for every configuration
/// \endverbatim
/// A configuration starts from `moshape run`'s defaults (the paper's Table 1 for scenarios), then
/// takes `settings`, the problem's entry, the algorithm's entry, the budget, the shaping and
/// refine variant. A spec string and a setting may not both set one thing (`nsga2:population=75`
/// with `population: 50` is refused naming both); a spec string wins over a default (the
/// Table 1 population of a scenario). One trial = one seed of one configuration; seed r is the same
/// for every configuration (common random numbers), so comparisons can be paired.
///
/// A study directory holds:
/// \verbatim
///   study.yaml            the resolved spec: every configuration with all its settings, its id
///                         and labels; scenario paths point into scenarios/
///   scenarios/            a copy of every scenario file (<stem>-<digest>.yaml)
///   trials/<id>/seed-<r>/ one finished trial: the files of `moshape run` (single_run.hpp),
///                         each directory appearing atomically when complete
///   trials/<id>/seed-<r>.checkpoint  an unfinished trial's saved state (checkpoint_every, or a
///                         cancelled study), deleted when the trial's directory is in place
///   summary.csv           one row per finished trial (summary_columns()), rebuilt from trials/
///   failures.csv          config,problem,variant,seed,message of the trials that threw in the
///                         last invocation (absent when none did)
/// \endverbatim
/// Everything but trials/ can be deleted and is recomputed; nothing is ever half-written.

#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <moshape/runs/run_config.hpp>
#include <moshape/runs/single_run.hpp>

namespace moshape {

/// One configuration of the grid, fully resolved.
struct StudyConfiguration {
  std::string id;         ///< config_identity(settings): stable across renaming and reordering
  std::string problem;    ///< the problem's label
  std::string algorithm;  ///< the algorithm's label
  std::string shaping;    ///< canonical shaping spec
  std::string refine;     ///< canonical refinement spec, "" = none
  std::string variant;    ///< label of (algorithm, shaping, refine) as the report names it
  RunConfig settings;     ///< seed = 0 (each trial sets its own); paths relative to the folder
                          ///< of the file they were read from resolved, made absolute
};

/// A study as read from its spec or its directory: the resolved grid, seeds and baseline.
struct Study {
  std::string name;  ///< the spec's `name`, default the spec file's stem
  std::vector<StudyConfiguration> configurations;  ///< in spec order
  std::vector<std::uint64_t> seeds;                ///< in spec order, distinct
  std::string baseline;                            ///< a variant label
  /// False when the spec named no baseline and the first variant was taken (study.yaml says
  /// `baseline_given: false` then; the report says which variant it took).
  bool baseline_given = true;
  std::size_t log_every = 1;  ///< generations.csv keeps every log_every-th generation and the last
  std::vector<std::string> plugins;  ///< absolute paths
  std::string moshape_version;       ///< of the moshape that wrote study.yaml (read_study)

  const StudyConfiguration& configuration(const std::string& id) const;  ///< throws when unknown
};

/// Default labels of shaping variants that were given no `name:`, one per canonical spec (as
/// study.yaml records them), in their order. The specs of one rule are told apart by the
/// parameters whose values differ between them, written `key = value` (beta, alpha, gamma,
/// lambda, rho, sigma, tau, epsilon as Greek letters) and joined by ", ": "β = 0.05". Where the
/// specs hold several rules, each label starts with its rule ("entropy-bonus β = 0.05"), and a
/// rule with one spec is its name alone ("none", "novelty-bonus"). Labels that would be equal,
/// or equal to one of `taken` (the names given), are the specs themselves.
std::vector<std::string> short_shaping_names(const std::vector<std::string>& canonical_specs,
                                             const std::vector<std::string>& taken = {});

/// The variant label `wanted` means in `study`: a label itself, else the shaping spec of the
/// variants of exactly one label, compared as `shapers` canonicalises it (and as written).
/// Throws InvalidArgument naming `key` (e.g. "baseline"), the value and the labels otherwise.
std::string variant_label_of(const Study& study, const std::string& wanted,
                             const ShaperRegistry& shapers, const std::string& key);

/// The identity of a configuration: run_identity() with the seed left out.
std::string config_identity(const RunConfig& settings);

/// Reads and expands a spec. Plug-ins named by it are loaded into `registries` so that its
/// shaping, algorithm and problem specs can be checked and canonicalised; every configuration is
/// resolved (resolve_run) before anything runs. Throws ParseError ("file:line: ...") or
/// InvalidArgument naming the problem.
Study read_study_spec(const std::string& path, Registries& registries);
/// The same with the built-in algorithms and problems; shaping plug-ins load into `registry`.
Study read_study_spec(const std::string& path, ShaperRegistry& registry);

/// Reads a study directory's study.yaml (as run_study writes it).
Study read_study(const std::string& directory);

/// The columns of summary.csv: config, problem, algorithm, variant, shaping, refine, one column
/// per setting that varies across the study (e.g. beta), seed, hypervolume (final, raw
/// objectives), evaluations, generations, seconds, front_size (distinct final non-dominated
/// points), entropy (the final population's mean kNN entropy, the paper's proxy with k = 5),
/// moshape_version (of the trial); then summary_metric_names() of its rows (empty where a trial
/// does not have the metric).
std::vector<std::string> summary_columns(const Study& study);

/// One finished trial, as summary.csv lists it.
struct TrialSummary {
  std::string config;           ///< StudyConfiguration::id
  std::uint64_t seed = 0;       ///< the trial's seed
  double hypervolume = 0.0;     ///< of the final front, raw objectives
  std::size_t evaluations = 0;  ///< evaluations used (generations.csv's last row)
  std::size_t generations = 0;  ///< generations run
  double seconds = 0.0;         ///< the run's wall time (generations.csv's last row)
  std::size_t front_size = 0;   ///< distinct final non-dominated points
  double entropy = 0.0;         ///< the final population's mean kNN entropy (proxy, k = 5)
  MetricValues metrics{};       ///< declared metrics' final values (generations.csv's last row)
  std::vector<std::string> metric_names{};  ///< their names in declaration order (metrics.csv)
  std::string moshape_version;  ///< the version that ran the trial (its run.yaml), "" if unknown
};

/// The declared metrics of the rows, in order of first appearance (row order, then name).
std::vector<std::string> summary_metric_names(const std::vector<TrialSummary>& summary);

/// Reads one trial directory's summary row; `refined_after`: the configuration refines its final
/// front after the run (its log's last row is the refinement's, not a generation).
TrialSummary summarise_trial(const std::string& trial_directory, const std::string& config,
                             std::uint64_t seed, bool refined_after = false);

/// The summary rows of every finished trial of `study` in `directory` (configuration order, then
/// seed order), read from the trial directories; nothing is written.
std::vector<TrialSummary> read_trial_summaries(const std::string& directory, const Study& study);

/// Rebuilds DIR/summary.csv from DIR/trials (rows in configuration order, then seed order) and
/// returns its rows. A summary is never replaced by one lacking a trial it lists: that trial is
/// named (Error) and the file kept.
std::vector<TrialSummary> rebuild_summary(const std::string& directory, const Study& study);

/// rebuild_summary once every trial of `expected` (trial_path()s, e.g. those other MPI ranks
/// reported finished) has its run.yaml visible in DIR, looking again every 100 ms for up to
/// `wait`; throws Error naming those still missing then, leaving summary.csv as it was.
std::vector<TrialSummary> rebuild_summary_when_visible(
    const std::string& directory, const Study& study, const std::vector<std::string>& expected,
    std::chrono::milliseconds wait = std::chrono::seconds(10));

/// How run_study() runs: parallelism, whether it may add to a study, progress output.
struct StudyOptions {
  std::size_t jobs = 0;  ///< trials side by side on this machine (0 = one per hardware thread)
  bool extend = false;   ///< allow new configurations and seeds in an existing study
  /// Continue a study whose trials so far another moshape version ran (refused otherwise).
  bool allow_version_change = false;
  bool dry_run = false;  ///< list the trials, run nothing
  /// Progress lines; `interactive` redraws one line instead of printing one every few seconds.
  std::ostream* progress = nullptr;
  bool interactive = false;  ///< see progress
  /// Checked between every trial's generations: on a request, running trials stop with their
  /// checkpoints (trials/ID/seed-R.checkpoint), no new one starts, and run_study returns
  /// with StudyOutcome::cancelled set. May be null.
  const CancelToken* cancel = nullptr;
  /// Where the spec's problems, algorithms and rules are looked up (and its plug-ins loaded
  /// into): a caller's own components, such as the Python package's; null = builtin_registries().
  Registries* registries = nullptr;
};

/// What run_study() did, and the summary it rebuilt.
struct StudyOutcome {
  std::size_t trials = 0;     ///< in the study
  std::size_t finished = 0;   ///< before this invocation
  std::size_t ran = 0;        ///< by this invocation (this rank's share under MPI on rank 0: all)
  std::size_t failed = 0;     ///< trials that threw in this invocation (listed in failures.csv)
  std::size_t cancelled = 0;  ///< trials a cancel request stopped or kept from starting
  std::vector<TrialSummary> summary;  ///< rank 0 only
  int rank = 0;                       ///< this process's MPI rank (0 without MPI)
};

/// Per problem and variant: n, mean and standard error of the final hypervolume, as a few lines
/// of text for a terminal (the report has the full statistics).
std::string study_overview(const Study& study, const std::vector<TrialSummary>& summary);

/// Runs (or resumes, or extends) the study of `spec` in `directory`. Under MPI, every rank calls
/// it; rank 0 checks the directory, lists the trials and hands them out; a failure on any rank
/// before the trials start stops every rank with its message. Throws when the spec changed
/// configurations that already have trials (the message names what changed) or adds to the
/// study without options.extend. With jobs > 1 or several ranks, threads = 0 (all cores) runs a
/// trial on one thread.
StudyOutcome run_study(const std::string& spec, const std::string& directory,
                       const StudyOptions& options, std::ostream& out);

/// Trial path relative to the study directory: `trials/ID/seed-R`.
std::string trial_path(const std::string& config, std::uint64_t seed);

}  // namespace moshape
