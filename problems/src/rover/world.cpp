#include <moshape/problems/rover/world.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <moshape/core/errors.hpp>

#include "world_lanes.hpp"

namespace moshape::rover {

RoverWorld::RoverWorld(RoverScenario scenario) : scenario_(std::move(scenario)) {
  scenario_.validate();
  for (std::size_t r = 0; r < scenario_.rovers.size(); ++r) {
    input_sizes_.push_back(scenario_.input_size(r));
    max_input_size_ = std::max(max_input_size_, input_sizes_.back());
  }
  poi_density_scale_ = -1.0 / scenario_.sensors.poi_temperature;
  rover_density_scale_ = -1.0 / scenario_.sensors.rover_temperature;
  poi_count_per_group_.assign(scenario_.poi_groups, 0.0);
  poi_objective_offsets_.push_back(0);
  for (std::size_t p = 0; p < scenario_.pois.size(); ++p) {
    const Poi& poi = scenario_.pois[p];
    poi_radius2_.push_back(poi.radius * poi.radius);
    poi_count_per_group_[poi.group] += 1.0;
    for (std::size_t o = 0; o < scenario_.objectives.size(); ++o) {
      if (scenario_.objective_includes(o, p)) poi_objectives_.push_back(o);
    }
    poi_objective_offsets_.push_back(poi_objectives_.size());
  }
}

// Cone k covers angles [k, k+1) * 360°/cones from +x counter-clockwise, so a point on a
// boundary belongs to the cone that starts there. Four cones (the default) are decided by
// signs alone, exactly; other counts by atan2. A zero offset is in cone 0.
std::size_t RoverWorld::cone_of(Vec2 d, std::size_t cones) const {
  if (cones == 4) {
    if (d.x > 0.0 && d.y >= 0.0) return 0;
    if (d.x <= 0.0 && d.y > 0.0) return 1;
    if (d.x < 0.0 && d.y <= 0.0) return 2;
    if (d.x >= 0.0 && d.y < 0.0) return 3;
    return 0;
  }
  if (cones == 1) return 0;
  double angle = std::atan2(d.y, d.x);
  if (angle < 0.0) angle += 2.0 * std::numbers::pi;
  const auto k =
      static_cast<std::size_t>(angle * static_cast<double>(cones) / (2.0 * std::numbers::pi));
  return std::min(k, cones - 1);
}

double RoverWorld::wall_distance(Vec2 from, Vec2 direction, double range) const {
  double nearest = range;
  const Vec2 to = from + range * direction;
  for (const Segment& wall : scenario_.walls) {
    const double t = first_contact(from, to, wall, 0.0);
    if (t <= 1.0) nearest = std::min(nearest, t * range);
  }
  return nearest;
}

namespace {

// One episode's positions in every lane (the lane kernels' layout).
struct SameInEveryLane {
  explicit SameInEveryLane(std::span<const Vec2> positions)
      : x(positions.size() * lanes::L), y(positions.size() * lanes::L) {
    for (std::size_t r = 0; r < positions.size(); ++r) {
      std::fill_n(x.begin() + static_cast<std::ptrdiff_t>(r * lanes::L), lanes::L, positions[r].x);
      std::fill_n(y.begin() + static_cast<std::ptrdiff_t>(r * lanes::L), lanes::L, positions[r].y);
    }
  }
  std::vector<double> x;
  std::vector<double> y;
};

}  // namespace

void RoverWorld::observe(std::span<const Vec2> positions, std::size_t rover,
                         float* readings) const {
  if (positions.size() != rovers()) {
    throw InvalidArgument("rover world: observe got " + std::to_string(positions.size()) +
                          " positions; expected " + std::to_string(rovers()));
  }
  const SameInEveryLane team(positions);
  std::vector<double> scratch(detail::WorldLanes::observe_scratch(*this));
  std::vector<float> all(input_sizes_[rover] * lanes::L);
  // Every lane holds the same episode: one half of them is enough.
  detail::WorldLanes::observe<false>(*this, team.x.data(), team.y.data(), rover, all.data(),
                                     scratch.data(), lanes::H);
  for (std::size_t c = 0; c < input_sizes_[rover]; ++c)
    readings[c] = all[c * lanes::L];
}

Vec2 RoverWorld::move(std::size_t rover, Vec2 from, Vec2 action) const {
  std::vector<double> x(rovers() * lanes::L, 0.0);
  std::vector<double> y(rovers() * lanes::L, 0.0);
  std::fill_n(x.begin() + static_cast<std::ptrdiff_t>(rover * lanes::L), lanes::L, from.x);
  std::fill_n(y.begin() + static_cast<std::ptrdiff_t>(rover * lanes::L), lanes::L, from.y);
  double actions[2 * lanes::L];
  std::fill_n(actions, lanes::L, action.x);
  std::fill_n(actions + lanes::L, lanes::L, action.y);
  detail::WorldLanes::move(*this, rover, actions, x.data(), y.data(), lanes::H);
  return {x[rover * lanes::L], y[rover * lanes::L]};
}

void RoverWorld::reward(std::span<const Vec2> positions, std::size_t step, std::uint8_t* paid,
                        double* totals_out) const {
  const SameInEveryLane team(positions);
  std::vector<std::int64_t> paid_lanes(scenario_.pois.size() * lanes::L);
  for (std::size_t p = 0; p < scenario_.pois.size(); ++p)
    std::fill_n(paid_lanes.begin() + static_cast<std::ptrdiff_t>(p * lanes::L), lanes::L,
                paid[p] ? std::int64_t{-1} : std::int64_t{0});
  std::vector<double> totals(objectives() * lanes::L);
  for (std::size_t o = 0; o < objectives(); ++o)
    std::fill_n(totals.begin() + static_cast<std::ptrdiff_t>(o * lanes::L), lanes::L,
                totals_out[o]);
  detail::WorldLanes::reward(*this, team.x.data(), team.y.data(), step, paid_lanes.data(),
                             totals.data(), lanes::H);
  for (std::size_t p = 0; p < scenario_.pois.size(); ++p)
    paid[p] = paid_lanes[p * lanes::L] != 0 ? 1 : 0;
  for (std::size_t o = 0; o < objectives(); ++o)
    totals_out[o] = totals[o * lanes::L];
}

Rollout simulate(const RoverWorld& world, const Controller& controller) {
  const std::size_t rovers = world.rovers();
  const std::size_t steps = world.steps();
  std::vector<Vec2> positions;
  for (const RoverSpec& spec : world.scenario().rovers)
    positions.push_back(spec.start);
  std::vector<Vec2> actions(rovers);
  std::vector<std::uint8_t> paid(world.scenario().pois.size(), 0);
  Rollout rollout;
  rollout.objectives = Vector::Zero(static_cast<Eigen::Index>(world.objectives()));
  rollout.positions.resize(static_cast<Eigen::Index>(steps + 1),
                           static_cast<Eigen::Index>(2 * rovers));
  auto record = [&](std::size_t row) {
    for (std::size_t r = 0; r < rovers; ++r) {
      rollout.positions(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(2 * r)) =
          positions[r].x;
      rollout.positions(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(2 * r + 1)) =
          positions[r].y;
    }
  };
  for (std::size_t t = 0; t < steps; ++t) {
    record(t);
    for (std::size_t r = 0; r < rovers; ++r)
      actions[r] = controller(t, r, positions);
    for (std::size_t r = 0; r < rovers; ++r)
      positions[r] = world.move(r, positions[r], actions[r]);
    world.reward(positions, t, paid.data(), rollout.objectives.data());
  }
  record(steps);
  return rollout;
}

}  // namespace moshape::rover
