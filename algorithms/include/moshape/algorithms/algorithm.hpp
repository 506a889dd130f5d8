#pragma once
/// \file
/// The interface every multi-objective algorithm implements, and what a run takes and returns.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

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
};

/// Called once per generation, generation 0 included, from the thread that called run().
using Observer = std::function<void(const GenerationStats&)>;

/// What a run returns: its final population (or archive) and what it spent.
struct RunResult {
  std::vector<Vector> genomes{};           ///< final population (NSGA-II) or archive (SPEA2)
  ObjectiveMatrix objectives{};            ///< their raw objectives, internal (minimised) sense
  std::vector<SampleMatrix> behaviours{};  ///< their behaviours
  std::size_t evaluations = 0;             ///< used by the run
  std::size_t generations = 0;             ///< completed after generation 0
  RefinementReport refinement{};           ///< included in `evaluations`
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
  virtual RunResult run(const Problem& problem, const Shaper& prototype, const RunLimits& limits,
                        std::uint64_t seed, const Observer& observer) const = 0;
};

}  // namespace moshape
