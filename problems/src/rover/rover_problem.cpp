#include <moshape/problems/rover/rover_problem.hpp>

#include <cstdint>

#include <moshape/core/errors.hpp>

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

// Per-thread scratch of evaluate(): grows to the largest problem seen, then never allocates.
struct Scratch {
  std::vector<float> parameters;
  std::vector<float> readings;  // rovers x stride
  std::vector<float> outputs;   // 2 per rover
  std::vector<Vec2> positions;
  std::vector<std::uint8_t> paid;
};

Scratch& thread_scratch() {
  thread_local Scratch scratch;
  return scratch;
}

template <class Container>
void ensure_size(Container& c, std::size_t n) {
  if (c.size() < n) c.resize(n);
}

// The fast episode: writes the objectives and `steps` rows of positions (before each move),
// plus the final positions when `final_row` is set.
void run_episode(const RoverWorld& world, const PolicyNetworks& networks, const Vector& genome,
                 double* objectives, SampleMatrix& positions_out, bool final_row) {
  Scratch& s = thread_scratch();
  const std::size_t rovers = world.rovers();
  const std::size_t steps = world.steps();
  ensure_size(s.parameters, networks.storage_size());
  const std::size_t stride = world.max_input_size() + 8;
  ensure_size(s.readings, rovers * stride);
  ensure_size(s.outputs, 2 * rovers);
  ensure_size(s.positions, rovers);
  ensure_size(s.paid, world.scenario().pois.size());
  networks.load(genome.data(), s.parameters.data());
  for (std::size_t r = 0; r < rovers; ++r)
    s.positions[r] = world.scenario().rovers[r].start;
  std::fill(s.paid.begin(), s.paid.end(), std::uint8_t{0});
  const std::span<const Vec2> positions(s.positions.data(), rovers);
  double* row = positions_out.data();  // row-major: 2R contiguous values per step
  for (std::size_t t = 0; t < steps; ++t) {
    for (std::size_t r = 0; r < rovers; ++r) {
      *row++ = s.positions[r].x;
      *row++ = s.positions[r].y;
    }
    // Everyone observes before anyone moves; then all networks run at once.
    for (std::size_t r = 0; r < rovers; ++r)
      world.observe(positions, r, s.readings.data() + r * stride);
    networks.forward_team(s.parameters.data(), s.readings.data(), stride, s.outputs.data());
    for (std::size_t r = 0; r < rovers; ++r) {
      const Vec2 action{static_cast<double>(s.outputs[2 * r]),
                        static_cast<double>(s.outputs[2 * r + 1])};
      s.positions[r] = world.move(r, s.positions[r], action);
    }
    world.reward(positions, t, s.paid.data(), objectives);
  }
  if (final_row) {
    for (std::size_t r = 0; r < rovers; ++r) {
      *row++ = s.positions[r].x;
      *row++ = s.positions[r].y;
    }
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
  check_genome(genome, dimension());
  const RoverWorld& world = model_->world;
  Evaluation result;
  result.objectives = Vector::Zero(static_cast<Eigen::Index>(world.objectives()));
  result.behaviour.resize(static_cast<Eigen::Index>(world.steps()),
                          static_cast<Eigen::Index>(2 * world.rovers()));
  run_episode(world, model_->networks, genome, result.objectives.data(), result.behaviour, false);
  return result;
}

Rollout RoverProblem::trajectory(const Vector& genome) const {
  check_genome(genome, dimension());
  const RoverWorld& world = model_->world;
  Rollout rollout;
  rollout.objectives = Vector::Zero(static_cast<Eigen::Index>(world.objectives()));
  rollout.positions.resize(static_cast<Eigen::Index>(world.steps() + 1),
                           static_cast<Eigen::Index>(2 * world.rovers()));
  run_episode(world, model_->networks, genome, rollout.objectives.data(), rollout.positions, true);
  return rollout;
}

}  // namespace moshape::rover
