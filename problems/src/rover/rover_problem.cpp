#include <moshape/problems/rover/rover_problem.hpp>

#include <algorithm>
#include <atomic>
#include <cstdint>

#include <moshape/core/errors.hpp>
#include <moshape/core/thread_caches.hpp>

#include "lanes.hpp"
#include "world_lanes.hpp"

namespace moshape::rover {

struct RoverProblem::Model {
  Model(RoverScenario scenario, PolicySettings settings)
      : world(std::move(scenario)), policy(std::move(settings)) {
    policy.validate();
    for (std::size_t r = 0; r < world.rovers(); ++r)
      shapes.push_back(network_shape(world.input_size(r), policy));
    networks = PolicyNetworks(shapes);
  }
  RoverWorld world;
  PolicySettings policy;
  std::vector<NetworkShape> shapes;
  PolicyNetworks networks;
};

namespace {

using detail::KernelIsa;
constexpr std::size_t L = lanes::L;

// Per-thread scratch of the episodes: grows to the largest problem seen, then never allocates.
struct Scratch {
  std::vector<float> parameters;  // the lanes' policies (PolicyNetworks::storage_size())
  std::vector<float> readings;    // per rover: max_input_size() x L
  std::vector<float> outputs;     // per rover: 2 x L
  std::vector<double> actions;    // 2 x L
  std::vector<double> x;          // rovers x L
  std::vector<double> y;
  std::vector<std::int64_t> paid;  // POIs x L
  std::vector<double> totals;      // objectives x L
  std::vector<double> sensing;     // WorldLanes::observe's sums and counts
};

Scratch& thread_scratch() {
  thread_local Scratch scratch;
  return scratch;
}

// release_thread_caches() frees this thread's episode buffers too.
void release_thread_scratch() {
  thread_scratch() = Scratch{};
}
[[maybe_unused]] const bool scratch_release_registered =
    (register_thread_cache_release(&release_thread_scratch), true);

template <class Container>
void ensure_size(Container& c, std::size_t n) {
  if (c.size() < n) c.resize(n);
}

// One call's episodes: up to L, one per lane. Lane l runs genomes[l] and writes its
// objectives (objectives[l], in the scenario's sense) and `steps` rows of positions before each
// move (positions[l], row-major (steps [+ 1]) x 2R), plus the final positions when `final_row`.
// Unused lanes repeat lane 0's policy; their results are dropped.
struct EpisodeBatch {
  const RoverWorld& world;
  const PolicyNetworks& networks;
  const double* const* genomes;
  std::size_t count;
  double* const* objectives;
  double* const* positions;
  bool final_row;
  Scratch& s;
};

// A rover's network in every lane (lanes::forward), built per instruction set. Kept out of line:
// inlined into the episode loop its registers are allocated worse (measured).
using ForwardFunction = void (*)(const float*, const PolicyLayer*, std::size_t, const float*,
                                 float*);

// Forward: the network for the kernel's instruction set.
template <bool Fma, ForwardFunction Forward>
[[gnu::always_inline]] inline void run_episodes_inline(const EpisodeBatch& batch) {
  const RoverWorld& world = batch.world;
  const PolicyNetworks& networks = batch.networks;
  const double* const* genomes = batch.genomes;
  const std::size_t count = batch.count;
  double* const* objectives = batch.objectives;
  double* const* positions = batch.positions;
  Scratch& s = batch.s;
  using detail::WorldLanes;
  const RoverScenario& scenario = world.scenario();
  const std::size_t rovers = world.rovers();
  const std::size_t steps = world.steps();
  const std::size_t stride = world.max_input_size() * L;
  // The world runs only the halves of the lanes that hold episodes (a single evaluation or the
  // tail of a population: half the world's work); the networks always run all L lanes, the
  // unused ones on stale but finite readings, and their results are dropped.
  const std::size_t used = count <= lanes::H ? lanes::H : L;
  const double* lanes_genomes[L];
  for (std::size_t l = 0; l < L; ++l)
    lanes_genomes[l] = genomes[l < count ? l : 0];
  lanes::load_genomes(lanes_genomes, networks.genome_size(), s.parameters.data());
  for (std::size_t r = 0; r < rovers; ++r) {
    std::fill_n(s.x.data() + r * L, L, scenario.rovers[r].start.x);
    std::fill_n(s.y.data() + r * L, L, scenario.rovers[r].start.y);
  }
  std::fill(s.paid.begin(), s.paid.end(), std::int64_t{0});
  std::fill(s.totals.begin(), s.totals.end(), 0.0);

  auto record = [&](std::size_t row) {
    for (std::size_t l = 0; l < count; ++l) {
      double* out = positions[l] + row * 2 * rovers;
      for (std::size_t r = 0; r < rovers; ++r) {
        out[2 * r] = s.x[r * L + l];
        out[2 * r + 1] = s.y[r * L + l];
      }
    }
  };
  for (std::size_t t = 0; t < steps; ++t) {
    record(t);
    // Everyone observes before anyone moves.
    for (std::size_t r = 0; r < rovers; ++r) {
      WorldLanes::observe<Fma>(world, s.x.data(), s.y.data(), r, s.readings.data() + r * stride,
                               s.sensing.data(), used);
    }
    for (std::size_t r = 0; r < rovers; ++r) {
      const std::span<const PolicyLayer> layers = networks.layers(r);
      Forward(s.parameters.data(), layers.data(), layers.size(), s.readings.data() + r * stride,
              s.outputs.data() + r * 2 * L);
    }
    for (std::size_t r = 0; r < rovers; ++r) {
      for (std::size_t k = 0; k < 2 * L; ++k)
        s.actions[k] = static_cast<double>(s.outputs[r * 2 * L + k]);
      WorldLanes::move(world, r, s.actions.data(), s.x.data(), s.y.data(), used);
    }
    WorldLanes::reward(world, s.x.data(), s.y.data(), t, s.paid.data(), s.totals.data(), used);
  }
  if (batch.final_row) record(steps);
  for (std::size_t l = 0; l < count; ++l) {
    for (std::size_t o = 0; o < world.objectives(); ++o)
      objectives[l][o] = s.totals[o * L + l];
  }
}

// The same episodes built for three instruction sets; the widest the processor has runs.
#ifdef MOSHAPE_ROVER_ISA_VARIANTS
[[gnu::noinline]] __attribute__((target("avx512f,avx512vl,avx512dq,avx512bw,fma"))) void
forward_avx512(const float* storage, const PolicyLayer* layers, std::size_t count,
               const float* input, float* output) {
  lanes::forward<true>(storage, layers, count, input, output);
}
__attribute__((target("avx512f,avx512vl,avx512dq,avx512bw,fma"))) void run_episodes_avx512(
    const EpisodeBatch& batch) {
  run_episodes_inline<true, forward_avx512>(batch);
}
[[gnu::noinline]] __attribute__((target("avx2,fma"))) void forward_avx2(const float* storage,
                                                                        const PolicyLayer* layers,
                                                                        std::size_t count,
                                                                        const float* input,
                                                                        float* output) {
  lanes::forward<true>(storage, layers, count, input, output);
}
__attribute__((target("avx2,fma"))) void run_episodes_avx2(const EpisodeBatch& batch) {
  run_episodes_inline<true, forward_avx2>(batch);
}
#endif
[[gnu::noinline]] void forward_baseline(const float* storage, const PolicyLayer* layers,
                                        std::size_t count, const float* input, float* output) {
  lanes::forward<false>(storage, layers, count, input, output);
}
void run_episodes_baseline(const EpisodeBatch& batch) {
  run_episodes_inline<false, forward_baseline>(batch);
}

std::atomic<KernelIsa> forced_isa{KernelIsa::automatic};

KernelIsa best_isa() {
#ifdef MOSHAPE_ROVER_ISA_VARIANTS
  static const KernelIsa best =
      (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
       __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
       __builtin_cpu_supports("fma"))
          ? KernelIsa::avx512
          : ((__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
                 ? KernelIsa::avx2
                 : KernelIsa::baseline);
  return best;
#else
  return KernelIsa::baseline;
#endif
}

void run_episodes(const EpisodeBatch& batch) {
  KernelIsa isa = forced_isa.load(std::memory_order_relaxed);
  if (isa == KernelIsa::automatic) isa = best_isa();
#ifdef MOSHAPE_ROVER_ISA_VARIANTS
  if (isa == KernelIsa::avx512) return run_episodes_avx512(batch);
  if (isa == KernelIsa::avx2) return run_episodes_avx2(batch);
#endif
  run_episodes_baseline(batch);
}

// Prepares the scratch and runs `genomes` (any number) in groups of L.
void run_batches(const RoverWorld& world, const PolicyNetworks& networks,
                 std::span<const Vector* const> genomes, std::span<double* const> objectives,
                 std::span<double* const> positions, bool final_row) {
  Scratch& s = thread_scratch();
  ensure_size(s.parameters, networks.storage_size());
  ensure_size(s.readings, world.rovers() * world.max_input_size() * L);
  ensure_size(s.outputs, world.rovers() * 2 * L);
  ensure_size(s.actions, 2 * L);
  ensure_size(s.x, world.rovers() * L);
  ensure_size(s.y, world.rovers() * L);
  ensure_size(s.paid, world.scenario().pois.size() * L);  // reset by each batch
  ensure_size(s.totals, world.objectives() * L);
  ensure_size(s.sensing, detail::WorldLanes::observe_scratch(world));
  for (std::size_t begin = 0; begin < genomes.size(); begin += L) {
    const std::size_t count = std::min(L, genomes.size() - begin);
    const double* lane_genomes[L];
    for (std::size_t l = 0; l < count; ++l)
      lane_genomes[l] = genomes[begin + l]->data();
    run_episodes({world, networks, lane_genomes, count, objectives.data() + begin,
                  positions.data() + begin, final_row, s});
  }
}

}  // namespace

RoverProblem::RoverProblem(RoverScenario scenario, PolicySettings policy)
    : model_(std::make_shared<const Model>(std::move(scenario), std::move(policy))) {}

Bounds RoverProblem::bounds() const {
  const auto n = static_cast<Eigen::Index>(dimension());
  const double limit = model_->policy.genome_limit;
  return {Vector::Constant(n, -limit), Vector::Constant(n, limit)};
}

std::vector<Sense> RoverProblem::senses() const {
  return std::vector<Sense>(model_->world.objectives(), Sense::maximise);
}

std::string RoverProblem::name() const {
  return "rover:" + model_->world.scenario().name;
}

std::vector<std::string> RoverProblem::objective_names() const {
  std::vector<std::string> names;
  for (const ObjectiveSpec& objective : model_->world.scenario().objectives)
    names.push_back(objective.name);
  return names;
}

std::size_t RoverProblem::dimension() const {
  return model_->networks.genome_size();
}
const RoverScenario& RoverProblem::scenario() const {
  return model_->world.scenario();
}
const PolicySettings& RoverProblem::policy() const {
  return model_->policy;
}

std::vector<std::pair<std::size_t, std::size_t>> RoverProblem::agent_blocks() const {
  return model_->networks.genome_blocks();
}

Vector RoverProblem::sample_initial(Engine& engine) const {
  return sample_policy_genome(model_->shapes, model_->policy, engine);
}

static void check_genome(const Vector& genome, std::size_t dimension) {
  if (static_cast<std::size_t>(genome.size()) != dimension) {
    throw InvalidArgument("rover: genome has " + std::to_string(genome.size()) +
                          " values; expected " + std::to_string(dimension));
  }
}

Evaluation RoverProblem::evaluate(const Vector& genome) const {
  std::vector<Evaluation> results = evaluate_batch({&genome, 1});
  return std::move(results.front());
}

std::vector<Evaluation> RoverProblem::evaluate_batch(std::span<const Vector> genomes) const {
  const RoverWorld& world = model_->world;
  std::vector<Evaluation> results(genomes.size());
  std::vector<const Vector*> inputs;
  std::vector<double*> objectives;
  std::vector<double*> positions;
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    check_genome(genomes[i], dimension());
    results[i].objectives = Vector::Zero(static_cast<Eigen::Index>(world.objectives()));
    results[i].behaviour.resize(static_cast<Eigen::Index>(world.steps()),
                                static_cast<Eigen::Index>(2 * world.rovers()));
    inputs.push_back(&genomes[i]);
    objectives.push_back(results[i].objectives.data());
    positions.push_back(results[i].behaviour.data());
  }
  run_batches(world, model_->networks, inputs, objectives, positions, false);
  return results;
}

Rollout RoverProblem::trajectory(const Vector& genome) const {
  check_genome(genome, dimension());
  const RoverWorld& world = model_->world;
  Rollout rollout;
  rollout.objectives = Vector::Zero(static_cast<Eigen::Index>(world.objectives()));
  rollout.positions.resize(static_cast<Eigen::Index>(world.steps() + 1),
                           static_cast<Eigen::Index>(2 * world.rovers()));
  const Vector* input = &genome;
  double* objectives = rollout.objectives.data();
  double* positions = rollout.positions.data();
  run_batches(world, model_->networks, {&input, 1}, {&objectives, 1}, {&positions, 1}, true);
  return rollout;
}

namespace detail {

void force_kernel_isa(KernelIsa isa) {
  if (isa != KernelIsa::automatic && isa != KernelIsa::baseline && isa > best_isa()) {
    throw InvalidArgument("rover: this processor cannot run the requested episode kernel");
  }
  forced_isa.store(isa, std::memory_order_relaxed);
}

KernelIsa kernel_isa() {
  const KernelIsa isa = forced_isa.load(std::memory_order_relaxed);
  return isa == KernelIsa::automatic ? best_isa() : isa;
}

}  // namespace detail
}  // namespace moshape::rover
