#pragma once
// Machinery NSGA-II and SPEA2 share (private to moshape_algorithms): the population record,
// the run context (budget, evaluation, shaping, statistics, saved state) and offspring production.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/algorithms/evaluation.hpp>
#include <moshape/algorithms/executor.hpp>
#include <moshape/algorithms/refinement.hpp>
#include <moshape/algorithms/variation.hpp>
#include <moshape/core/binary_io.hpp>
#include <moshape/core/random.hpp>

namespace moshape::detail {

struct Population {
  std::vector<Vector> genomes;
  ObjectiveMatrix raw;  // internal (minimised) sense
  std::vector<SampleMatrix> behaviours;
  std::vector<std::uint64_t> ids;  // row identities (OptimizerPopulation::ids)

  std::size_t size() const { return genomes.size(); }
};

Population concatenate(const Population& first, const Population& second);
Population select(const Population& population, const std::vector<std::size_t>& indices);
// The same without copying genomes and behaviours: they are moved out of the arguments.
Population concatenate(Population&& first, Population&& second);
Population select(Population&& population, const std::vector<std::size_t>& indices);
ObjectiveMatrix select_rows(const ObjectiveMatrix& matrix, const std::vector<std::size_t>& rows);
RunResult to_result(Population population, std::size_t evaluations, std::size_t generations);
OptimizerPopulation to_optimizer_population(const Population& population);
void save_population(BinaryWriter& out, const Population& population);
// Reads what save_population wrote, checking it against `problem` (genome size, objectives).
Population restore_population(BinaryReader& in, const Problem& problem);

// Checks the arguments of a run that the settings alone cannot: the reference point's size and
// an evaluation budget that holds the initial population. `who` prefixes messages.
void check_run_arguments(const std::string& who, const Problem& problem, const RunLimits& limits,
                         std::size_t initial_size);

// Validation of an algorithm's in-run refinement settings (empty when valid or absent).
std::string in_run_refinement_error(const std::string& who,
                                    const std::optional<RefinementSettings>& settings);
// ";refine=<spec>" when set, else empty: appended to an algorithm's description.
std::string refinement_description(const std::optional<RefinementSettings>& settings);

// One run's state that is not the algorithm's own: the engine every variation and selection
// draw comes from (serially), the evaluation counter, the run's own clone of the shaper, its
// limits and clock, and its own copy of the problem (so an Optimizer outlives what it was started
// with: `start(RoverProblem(...), ...)` converts to a temporary Problem). Evaluation runs on
// `executor` when given, else on `threads` threads of its own.
class RunContext {
 public:
  RunContext(const Problem& problem, const Shaper& prototype, const RunLimits& limits,
             std::uint64_t seed, std::size_t threads, std::shared_ptr<const Executor> executor);

  Engine& engine() { return engine_; }
  const Bounds& bounds() const { return problem_.bounds(); }
  std::size_t evaluations() const { return evaluations_; }
  const RunLimits& limits() const { return limits_; }

  // The first population: `initial` as InitialPopulation says (of `size` genomes).
  Population initial_population(std::size_t size, const InitialPopulation& initial,
                                const std::string& who);
  Population evaluate(std::vector<Vector> genomes);

  // Whether generation `generation` (1-based), which evaluates `offspring` genomes, fits in
  // the limits.
  bool may_run(std::size_t generation, std::size_t offspring) const;

  // The shaper's selection objectives of `population`, checked for shape and finiteness.
  ObjectiveMatrix shape(const Population& population, std::size_t generation);

  // Raw statistics of `population` and, when due, the mean entropy of its behaviours (the
  // shaper's published estimates when it made them with the logged settings) and the declared
  // metrics (RunLimits::metrics and the shaper's).
  GenerationStats stats(std::size_t generation, const Population& population) const;

  // Whether `settings` asks for a refinement round at `generation` (>= 1).
  static bool refinement_due(const std::optional<RefinementSettings>& settings,
                             std::size_t generation);
  // One refinement round on `population` (within the evaluation budget left); returns the
  // improved points for selection to consider. Counts their evaluations.
  Population refine(const RefinementSettings& settings, const Population& population,
                    std::size_t generation);
  const RefinementReport& refinement_report() const { return refinement_; }

  // The context's state (engine, counters, compute seconds so far, the shaper's memory); throws
  // Error when the shaping rule cannot save its state.
  void save(BinaryWriter& out) const;
  // Continues a saved state of a run with the same seed.
  void restore(BinaryReader& in);

 private:
  double progress(std::size_t generation) const;
  // Generations each row has survived at `generation` (from births_).
  std::vector<std::size_t> ages(const Population& population, std::size_t generation) const;
  // Keeps the shaper's published entropies of `population` when they are the logged estimate.
  void keep_published_entropies(const Population& population);

  const Problem problem_;  // before evaluator_, which refers to it
  std::unique_ptr<Shaper> shaper_;
  RunLimits limits_;
  PopulationEvaluator evaluator_;
  Engine engine_;
  std::size_t evaluations_ = 0;
  std::uint64_t next_id_ = 0;
  std::uint64_t seed_;
  RefinementReport refinement_;
  std::chrono::steady_clock::time_point start_;
  double seconds_before_ = 0.0;  // compute time of earlier attempts (a restored run)
  // births_[g]: the first row identity evaluated in generation g (identities only grow), so a
  // row's age needs no field of its own; born_before_: the first identity not yet shaped.
  std::vector<std::uint64_t> births_;
  std::uint64_t born_before_ = 0;
  // The last shaping's published entropies by row identity (empty when it published none).
  std::unordered_map<std::uint64_t, double> published_entropies_;
};

// The magic of a saved optimizer and the first things it records, checked by restore_header.
void save_header(BinaryWriter& out, const std::string& description, std::uint64_t seed);
// Reads and checks them: the same kind of data, saved by an algorithm of this description.
// Returns the seed.
std::uint64_t restore_header(BinaryReader& in, const std::string& description);

// Throws InvalidArgument naming `who` (e.g. "shaper 'none'"), the generation, the first
// individual (row) and selection objective (column), both 0-based, whose value is not finite.
// NaN or infinity would reach crowding distances (inf - inf) and the sorts of selection.
void check_finite_selection(const std::string& who, const ObjectiveMatrix& shaped,
                            std::size_t generation);

// `count` children: pairs of parents from `pick_parent` (index into `parents`), crossed and
// each child mutated; the second child of the last pair is dropped when `count` is odd.
std::vector<Vector> make_offspring(const std::vector<Vector>& parents, std::size_t count,
                                   const std::function<std::size_t()>& pick_parent,
                                   const VariationSettings& variation, const Bounds& bounds,
                                   Engine& engine);
// The same with each parent drawn by `next_parent` (a reference valid until the children are
// made), for parents that are not one vector of genomes (MOME's cells).
std::vector<Vector> make_offspring(std::size_t count,
                                   const std::function<const Vector&()>& next_parent,
                                   const VariationSettings& variation, const Bounds& bounds,
                                   Engine& engine);

}  // namespace moshape::detail
