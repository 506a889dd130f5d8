#pragma once
/// \file
/// The interface every multi-objective algorithm implements, and what a run takes and returns.
/// An algorithm either runs to completion (run()) or, better, is driven a generation at a time:
/// start() gives an Optimizer with step(), done(), population(), stats() and save(), and
/// restore() continues a saved one exactly — pymoo's ask/tell and pagmo2's evolve(population)
/// are the models. run() is then a loop over step(); NSGA-II and SPEA2 work this way.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <moshape/core/metrics.hpp>
#include <moshape/core/problem.hpp>
#include <moshape/core/types.hpp>
#include <moshape/shaping/shaper.hpp>

namespace moshape {

/// When a run stops, and what its observer measures against.
struct RunLimits {
  /// Number of generations after the initial population (generation 0); 0 = no limit.
  std::size_t generations = 0;
  /// Evaluation budget, initial population included: a generation runs only if all of its
  /// offspring fit in the budget; 0 = no limit. At least one of the two limits must be set.
  std::size_t evaluations = 0;
  /// Hypervolume reference point in the internal (minimised) sense, one value per objective;
  /// empty = the observer reports NaN hypervolume.
  Vector reference_point = Vector();
  /// The observer's GenerationStats::entropy (mean kNN entropy of the behaviours, the paper's
  /// proxy with k = 5) at every generation g with g % behaviour_entropy == 0; 0 = never. It costs
  /// one estimate per individual, so long runs ask for it only at the generations they log.
  std::size_t behaviour_entropy = 0;
  /// Metrics of the raw objectives (a problem's IGD+ against its true front), computed for the
  /// observer's GenerationStats::metrics on the population (or archive) they measure.
  std::vector<ObjectiveMetric> metrics = {};
  /// These metrics at every generation g with g % metrics_every == 0; 0 = never. (The shaping
  /// rule's own metrics are read every generation: they cost nothing.)
  std::size_t metrics_every = 1;

  std::string validation_error() const;  ///< empty when valid
  void validate() const;                 ///< throws InvalidArgument(validation_error())
};

/// What local refinement (refinement.hpp) did, summed over its rounds.
struct RefinementReport {
  std::size_t evaluations = 0;  ///< problem evaluations used by refinement
  std::size_t members = 0;      ///< member refinements started
  std::size_t improved = 0;     ///< of which found a better scalarised value
  std::size_t nonfinite = 0;    ///< of which were ended by a NaN or infinite objective
};

/// Statistics of one generation's population (NSGA-II) or archive (SPEA2), of RAW objectives.
struct GenerationStats {
  std::size_t generation = 0;   ///< 0 = the initial population
  std::size_t evaluations = 0;  ///< so far, this generation's included
  double hypervolume = 0.0;     ///< of the raw objectives w.r.t. RunLimits::reference_point
  std::size_t front_size = 0;   ///< raw non-dominated members
  double seconds = 0.0;         ///< wall time since the run started
  /// Refinement so far (its evaluations are included in `evaluations`).
  std::size_t refinement_evaluations = 0;
  std::size_t refinement_nonfinite = 0;  ///< member refinements ended by NaN / infinity
  /// Mean kNN entropy (the paper's proxy, k = 5) of the population's behaviours, whatever rule
  /// shapes the run, at the generations RunLimits::behaviour_entropy asks for; NaN otherwise.
  double entropy = std::numeric_limits<double>::quiet_NaN();
  /// Declared metrics by name (RunLimits::metrics, the shaping rule's, the algorithm's) at the
  /// generations RunLimits::metrics_every asks for.
  MetricValues metrics{};
};

/// Called once per generation, generation 0 included, from the thread that called run().
using Observer = std::function<void(const GenerationStats&)>;

/// Where the members of an archive over behaviour cells lie (MOME): what a run directory's
/// archive.csv and centroids.csv record.
struct ArchiveCells {
  std::string descriptor;               ///< the descriptor's name, e.g. "final-positions"
  std::vector<std::string> components;  ///< one name per descriptor value
  ObjectiveMatrix centroids{};          ///< one row per cell, in the descriptor's space
  std::vector<std::size_t> cells{};     ///< each result member's cell (a row of centroids)
  ObjectiveMatrix descriptors{};        ///< each result member's descriptor, one row each
};

/// What a run returns: its final population (or archive) and what it spent.
struct RunResult {
  std::vector<Vector> genomes{};           ///< final population (NSGA-II) or archive (SPEA2)
  ObjectiveMatrix objectives{};            ///< their raw objectives, internal (minimised) sense
  std::vector<SampleMatrix> behaviours{};  ///< their behaviours
  std::size_t evaluations = 0;             ///< used by the run
  std::size_t generations = 0;             ///< completed after generation 0
  RefinementReport refinement{};           ///< included in `evaluations`
  /// Set by algorithms whose result is an archive over behaviour cells, row for row with
  /// `genomes`; dropped by refine_result (refined members may have left their cells).
  std::optional<ArchiveCells> archive{};
};

/// An evaluated population as an optimizer holds it (NSGA-II's population, SPEA2's archive).
struct OptimizerPopulation {
  std::vector<Vector> genomes{};           ///< decision vectors
  ObjectiveMatrix objectives{};            ///< raw objectives, internal (minimised) sense
  std::vector<SampleMatrix> behaviours{};  ///< one per genome
  /// Row identities: the order in which the run evaluated (or was given) each individual,
  /// 0, 1, ...; an individual keeps its identity for as long as it survives.
  std::vector<std::uint64_t> ids{};
};

/// How a run's first population is made.
struct InitialPopulation {
  /// Empty: the problem's sample_initial(), drawn from the run's engine. Else exactly the
  /// algorithm's population size of genomes, evaluated by the run (and counted)...
  std::vector<Vector> genomes{};
  /// ...unless these hold their evaluation too (one row / one matrix per genome, objectives in
  /// the internal, minimised sense): used as given, not evaluated again and not counted, as when
  /// a population migrates between islands.
  ObjectiveMatrix objectives{};
  std::vector<SampleMatrix> behaviours{};  ///< see objectives
};

/// A run in progress, driven one generation at a time. It owns everything it uses (a copy of the
/// problem, its own clone of the shaper, every random stream, the counters), so it may outlive
/// the arguments of Algorithm::start(). Deterministic: the same calls give the same states for
/// any thread count.
class Optimizer {
 public:
  virtual ~Optimizer() = default;
  /// Whether the limits allow no further generation.
  virtual bool done() const = 0;
  /// One generation: variation, evaluation, shaping and selection. Throws Error when done().
  virtual void step() = 0;
  /// Generations completed after the initial population (generation 0).
  virtual std::size_t generation() const = 0;
  /// The current population (NSGA-II) or archive (SPEA2).
  virtual OptimizerPopulation population() const = 0;
  /// The current generation's raw statistics, as run()'s observer sees them (the entropy when
  /// RunLimits::behaviour_entropy asks for it at this generation).
  virtual GenerationStats stats() const = 0;
  /// What run() would return if the run ended here.
  virtual RunResult result() const = 0;
  /// The whole state (population, archive, rankings, the shaper's state, every random stream,
  /// counters, compute seconds so far) in moshape's binary format (core/binary_io.hpp):
  /// Algorithm::restore() continues it exactly. Throws Error when the run's shaping rule cannot
  /// save its state (shaping/state.hpp).
  virtual void save(std::ostream& out) const = 0;
};

/// A multi-objective optimiser whose selection sees shaped objectives.
class Algorithm {
 public:
  virtual ~Algorithm() = default;
  /// Canonical name and settings, e.g. "nsga2:population=100", for logs and run.yaml.
  virtual std::string description() const = 0;
  /// One run. Deterministic: the same arguments give the same result and the same observer
  /// calls (but for `seconds`), for any thread count. Selection uses the shape() of each
  /// evaluated population by a clone of `prototype` made for this run, so a stateful rule (a
  /// novelty archive) starts every run from the prototype's state and the prototype is never
  /// changed: one shaper serves any number of runs, also at the same time. Statistics and the
  /// result use raw objectives. Throws InvalidArgument when a selection objective is not finite.
  /// The default is a loop over start()'s step(), the observer called after generation 0 and
  /// after every step.
  virtual RunResult run(const Problem& problem, const Shaper& prototype, const RunLimits& limits,
                        std::uint64_t seed, const Observer& observer = {}) const;

  /// Metrics this algorithm declares (e.g. an archive's coverage); its GenerationStats::metrics
  /// hold their values. None by default.
  virtual std::vector<MetricSpec> metrics() const { return {}; }

  /// Whether start() and restore() work (false for an algorithm that implements only run()).
  virtual bool steps() const { return false; }

  /// The run as an Optimizer at generation 0 (`initial`: see InitialPopulation). The default
  /// throws InvalidArgument: an algorithm that implements only run() cannot be stepped, saved
  /// or resumed.
  virtual std::unique_ptr<Optimizer> start(const Problem& problem, const Shaper& prototype,
                                           const RunLimits& limits, std::uint64_t seed,
                                           const InitialPopulation& initial = {}) const;
  /// An Optimizer continuing one that save() wrote, on the same problem, shaper and limits.
  /// Throws InvalidArgument naming `source` when the data is truncated, was saved by another
  /// algorithm or settings, or does not fit the problem. The default refuses like start().
  virtual std::unique_ptr<Optimizer> restore(const Problem& problem, const Shaper& prototype,
                                             const RunLimits& limits, std::istream& in,
                                             const std::string& source) const;
};

}  // namespace moshape
