#include <moshape/problems/rover/world.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace moshape::rover {

RoverWorld::RoverWorld(RoverScenario scenario) : scenario_(std::move(scenario)) {
  scenario_.validate();
  for (std::size_t r = 0; r < scenario_.rovers.size(); ++r) {
    input_sizes_.push_back(scenario_.input_size(r));
    max_input_size_ = std::max(max_input_size_, input_sizes_.back());
  }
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

void RoverWorld::observe(std::span<const Vec2> positions, std::size_t rover,
                         float* readings) const {
  const RoverSpec& spec = scenario_.rovers[rover];
  const SensorSettings& sensors = scenario_.sensors;
  const std::size_t cones = spec.cones;
  const std::size_t groups = scenario_.poi_groups;
  const bool density = sensors.mode == ObservationMode::density;
  const double radius2 = spec.observation_radius * spec.observation_radius;
  const Vec2 self = positions[rover];

  // Channels: groups * cones POI channels, then cones rover channels. Sums and counts first.
  constexpr std::size_t max_channels = 512;
  double sum[max_channels];
  double count[max_channels];
  const std::size_t channels = (groups + 1) * cones;
  std::fill(sum, sum + channels, 0.0);
  std::fill(count, count + channels, 0.0);

  const double poi_scale = -1.0 / sensors.poi_temperature;
  for (std::size_t p = 0; p < scenario_.pois.size(); ++p) {
    const Poi& poi = scenario_.pois[p];
    const Vec2 d = poi.location - self;
    const double d2 = squared_norm(d);
    if (d2 > radius2) continue;
    const std::size_t c = poi.group * cones + cone_of(d, cones);
    count[c] += 1.0;
    if (density) sum[c] += std::exp(std::sqrt(d2) * poi_scale);
  }
  const double rover_scale = -1.0 / sensors.rover_temperature;
  const std::size_t rover_base = groups * cones;
  for (std::size_t q = 0; q < positions.size(); ++q) {
    if (q == rover) continue;
    const Vec2 d = positions[q] - self;
    const double d2 = squared_norm(d);
    if (d2 > radius2) continue;
    const std::size_t c = rover_base + cone_of(d, cones);
    count[c] += 1.0;
    if (density) sum[c] += std::exp(std::sqrt(d2) * rover_scale);
  }

  const auto poi_total = static_cast<double>(scenario_.pois.size());
  const auto rover_total = static_cast<double>(positions.size());
  for (std::size_t c = 0; c < channels; ++c) {
    double value = 0.0;
    if (density) {
      value = count[c] > 0.0 ? sum[c] / count[c] : 0.0;
    } else {
      value = count[c] / (c < rover_base ? poi_total : rover_total);
    }
    readings[c] = static_cast<float>(value);
  }
  std::size_t next = channels;
  if (sensors.own_position) {
    readings[next++] = static_cast<float>(self.x);
    readings[next++] = static_cast<float>(self.y);
  }
  if (sensors.wall_channels) {
    for (std::size_t c = 0; c < cones; ++c) {
      const double angle =
          (static_cast<double>(c) + 0.5) * 2.0 * std::numbers::pi / static_cast<double>(cones);
      const double range = spec.observation_radius;
      const double d = wall_distance(self, {std::cos(angle), std::sin(angle)}, range);
      readings[next++] = static_cast<float>(1.0 - d / range);
    }
  }
}

Vec2 RoverWorld::move(std::size_t rover, Vec2 from, Vec2 action) const {
  const double max_step = scenario_.rovers[rover].max_step;
  const Vec2 a{std::clamp(action.x, -1.0, 1.0), std::clamp(action.y, -1.0, 1.0)};
  const double length = std::sqrt(squared_norm(a));
  if (length == 0.0) return from;
  Vec2 delta{};
  if (scenario_.move_mode == MoveMode::rescale || length > 1.0) {
    delta = (max_step / length) * a;
  } else {
    delta = max_step * a;
  }
  const Vec2 target{std::clamp(from.x + delta.x, 0.0, scenario_.width),
                    std::clamp(from.y + delta.y, 0.0, scenario_.height)};
  if (scenario_.walls.empty()) return target;
  return move_with_walls(from, target, scenario_.walls, scenario_.wall_settings);
}

void RoverWorld::reward(std::span<const Vec2> positions, std::size_t step, std::uint8_t* paid,
                        double* objectives) const {
  for (std::size_t p = 0; p < scenario_.pois.size(); ++p) {
    const Poi& poi = scenario_.pois[p];
    if (step < poi.window_begin || step > poi.window_end) continue;
    if (!poi.repeat && paid[p]) continue;
    std::size_t observers = 0;
    for (const Vec2 position : positions) {
      if (squared_norm(position - poi.location) < poi_radius2_[p]) ++observers;
    }
    if (observers < poi.coupling) continue;
    paid[p] = 1;
    for (std::size_t k = poi_objective_offsets_[p]; k < poi_objective_offsets_[p + 1]; ++k) {
      const ObjectiveSpec& objective = scenario_.objectives[poi_objectives_[k]];
      if (step >= objective.first_step && step <= objective.last_step) {
        objectives[poi_objectives_[k]] += poi.reward;
      }
    }
  }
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
