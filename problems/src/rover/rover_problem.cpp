#include <moshape/problems/rover/rover_problem.hpp>

#include <algorithm>
#include <cstdint>

#include <moshape/core/errors.hpp>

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

template <class Container>
void ensure_size(Container& c, std::size_t n) {
  if (c.size() < n) c.resize(n);
}

// Up to L episodes side by side, one per lane: lane l runs genomes[l] and writes its
// objectives (objectives[l], in the scenario's sense) and `steps` rows of positions before each
// move (positions[l], row-major (steps [+ 1]) x 2R), plus the final positions when `final_row`.
// Unused lanes repeat lane 0's policy; their results are dropped.
MOSHAPE_ROVER_CLONES
void run_episodes(const RoverWorld& world, const PolicyNetworks& networks,
                  const double* const* genomes, std::size_t count, double* const* objectives,
                  double* const* positions, bool final_row, Scratch& s) {
  using detail::WorldLanes;
  const RoverScenario& scenario = world.scenario();
  const std::size_t rovers = world.rovers();
  const std::size_t steps = world.steps();
  const std::size_t stride = world.max_input_size() * L;
  for (std::size_t l = 0; l < L; ++l)
    networks.load(genomes[l < count ? l : 0], l, s.parameters.data());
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
      WorldLanes::observe(world, s.x.data(), s.y.data(), r, s.readings.data() + r * stride,
                          s.sensing.data());
    }
    for (std::size_t r = 0; r < rovers; ++r) {
      const std::span<const PolicyLayer> layers = networks.layers(r);
      lanes::forward(s.parameters.data(), layers.data(), layers.size(),
                     s.readings.data() + r * stride, s.outputs.data() + r * 2 * L);
    }
    for (std::size_t r = 0; r < rovers; ++r) {
      for (std::size_t k = 0; k < 2 * L; ++k)
        s.actions[k] = static_cast<double>(s.outputs[r * 2 * L + k]);
      WorldLanes::move(world, r, s.actions.data(), s.x.data(), s.y.data());
    }
    WorldLanes::reward(world, s.x.data(), s.y.data(), t, s.paid.data(), s.totals.data());
  }
  if (final_row) record(steps);
  for (std::size_t l = 0; l < count; ++l) {
    for (std::size_t o = 0; o < world.objectives(); ++o)
      objectives[l][o] = s.totals[o * L + l];
  }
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
  s.paid.assign(world.scenario().pois.size() * L, 0);
  s.totals.assign(world.objectives() * L, 0.0);
  ensure_size(s.sensing, detail::WorldLanes::observe_scratch(world));
  for (std::size_t begin = 0; begin < genomes.size(); begin += L) {
    const std::size_t count = std::min(L, genomes.size() - begin);
    const double* lane_genomes[L];
    for (std::size_t l = 0; l < count; ++l)
      lane_genomes[l] = genomes[begin + l]->data();
    run_episodes(world, networks, lane_genomes, count, objectives.data() + begin,
                 positions.data() + begin, final_row, s);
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

}  // namespace moshape::rover
