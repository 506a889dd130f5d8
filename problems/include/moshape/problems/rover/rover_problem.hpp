#pragma once
/// \file
/// The multi-rover domain as a moshape problem: the genome is the team's policy parameters, the
/// objectives the scenario's rewards (maximised), the behaviour the joint trajectory.
///
///   auto scenario =
///       moshape::rover::load_rover_scenario("problems/rover/scenarios/exp1-wall.yaml");
///   moshape::rover::RoverProblem problem(scenario);     // Table 1 policies: [16, 16], init ±0.2
///   moshape::Problem erased(problem);
///
/// Copies share the immutable world; evaluation keeps its scratch memory per thread, so it is
/// thread-safe and allocates only the Evaluations it returns (moshape::release_thread_caches()
/// of <moshape/core/thread_caches.hpp> frees a thread's scratch memory between runs).

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <moshape/core/problem.hpp>
#include <moshape/core/random.hpp>
#include <moshape/problems/rover/policy.hpp>
#include <moshape/problems/rover/scenario.hpp>
#include <moshape/problems/rover/world.hpp>

namespace moshape::rover {

/// The paper's Table 1 settings, for the CLI and studies to apply when a rover scenario runs.
struct RoverRunDefaults {
  std::size_t population = 75;      ///< NSGA-II population
  std::size_t generations = 10000;  ///< generations of one trial
  double mutation_rate = 0.75;      ///< PolicyMutationSettings::rate
  double mutation_scale = 0.5;      ///< PolicyMutationSettings::scale
  int entropy_k = 5;                ///< k of the kNN entropy of trajectories
  double entropy_beta = 0.05;       ///< the paper's best; it also ran 0, 0.1, 0.25, 0.5
  PolicySettings policy{};          ///< hidden [16, 16], init ±0.2
};
/// The Table 1 settings as one value.
inline const RoverRunDefaults rover_defaults{};

/// A rover scenario as a ProblemType: genome = every rover's policy parameters, objectives =
/// the scenario's rewards, behaviour = the joint trajectory.
class RoverProblem {
 public:
  explicit RoverProblem(RoverScenario scenario, PolicySettings policy = {});  ///< validates both

  // ProblemType, with its optional methods:
  Bounds bounds() const;                            ///< ±policy.genome_limit for every parameter
  std::vector<Sense> senses() const;                ///< all maximise
  Evaluation evaluate(const Vector& genome) const;  ///< objectives, T x 2R trajectory
  /// Several genomes at once, policy_lanes episodes side by side (each result exactly as
  /// evaluate() gives it): the fast path PopulationEvaluator takes.
  std::vector<Evaluation> evaluate_batch(std::span<const Vector> genomes) const;
  std::size_t batch_size() const { return policy_lanes; }  ///< policy_lanes
  std::string name() const;                                ///< `rover:<scenario name>`
  std::vector<std::string> objective_names() const;        ///< the scenario's objective names
  bool thread_safe() const { return true; }                ///< yes: scratch memory is per thread

  std::size_t dimension() const;          ///< genome size: every rover's policy parameters
  const RoverScenario& scenario() const;  ///< the validated scenario
  const PolicySettings& policy() const;   ///< the validated policy settings
  /// [begin, end) of each rover's parameters, for per-agent crossover (e.g. IndexRange blocks).
  std::vector<std::pair<std::size_t, std::size_t>> agent_blocks() const;
  /// A genome as Table 1 initialises policies (uniform ±init limits), for initial populations.
  Vector sample_initial(Engine& engine) const;
  /// The whole episode of `genome`: objectives and (steps + 1) x 2R positions (row t before move
  /// t, last row the final positions), for trajectories.csv and pictures.
  Rollout trajectory(const Vector& genome) const;

 private:
  struct Model;
  std::shared_ptr<const Model> model_;
};

namespace detail {
// Which build of the episode kernel runs (all compute identically): chosen from the processor
// unless forced, which tests use to compare the builds. Not for concurrent use with runs.
enum class KernelIsa { automatic, baseline, avx2, avx512 };
void force_kernel_isa(KernelIsa isa);  // throws InvalidArgument if the processor lacks it
KernelIsa kernel_isa();                // the one that runs
}  // namespace detail

}  // namespace moshape::rover
