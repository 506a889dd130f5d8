#pragma once
/// \file
/// The rover world: sensing, moving and rewarding. RoverProblem runs them for several episodes at
/// once (one per vector lane, see src/rover/world_lanes.hpp); the one-episode methods here run
/// the same code, for tests and for scripted controllers through simulate().
///
/// One step t = 0..steps-1, as in the paper authors' code: every rover observes, then acts, then
/// all move, then POIs pay for the rovers' new positions. The start is never rewarded.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <moshape/core/types.hpp>
#include <moshape/problems/rover/scenario.hpp>

namespace moshape::rover {

namespace detail {
struct WorldLanes;  // the lane-parallel kernels behind observe, move and reward
}

/// A validated scenario with the tables its steps need (squared radii, POI-to-objective links).
class RoverWorld {
 public:
  explicit RoverWorld(RoverScenario scenario);  ///< validates

  const RoverScenario& scenario() const { return scenario_; }     ///< the validated scenario
  std::size_t rovers() const { return scenario_.rovers.size(); }  ///< rovers in the team
  std::size_t steps() const { return scenario_.steps; }           ///< steps of one episode
  std::size_t objectives() const { return scenario_.objectives.size(); }  ///< objectives
  /// Sensor readings of `rover`: RoverScenario::input_size().
  std::size_t input_size(std::size_t rover) const { return input_sizes_[rover]; }
  /// The largest input_size() of the team (for scratch buffers).
  std::size_t max_input_size() const { return max_input_size_; }

  /// Sensor readings of `rover` (input_size(rover) floats) given everyone's positions.
  void observe(std::span<const Vec2> positions, std::size_t rover, float* readings) const;
  /// Where `rover` ends when it acts `action` (each coordinate in [-1, 1]) from `from`:
  /// scaled per the move mode, clamped into the world, stopped by walls.
  Vec2 move(std::size_t rover, Vec2 from, Vec2 action) const;
  /// Adds what the POIs pay at `step` for `positions` to `objectives` (objectives() values);
  /// `paid` (one flag per POI, zero at the episode's start) records one-time payouts.
  void reward(std::span<const Vec2> positions, std::size_t step, std::uint8_t* paid,
              double* objectives) const;

 private:
  friend struct detail::WorldLanes;
  std::size_t cone_of(Vec2 offset, std::size_t cones) const;
  double wall_distance(Vec2 from, Vec2 direction, double range) const;

  RoverScenario scenario_;
  std::vector<std::size_t> input_sizes_;
  std::size_t max_input_size_ = 0;
  std::vector<double> poi_radius2_;
  // For each POI, the objectives it pays into (flattened, offsets per POI).
  std::vector<std::size_t> poi_objective_offsets_;
  std::vector<std::size_t> poi_objectives_;
  std::vector<double> poi_count_per_group_;
  // Density sensors: exp(scale * distance), scale = -1 / temperature.
  double poi_density_scale_ = 0.0;
  double rover_density_scale_ = 0.0;
};

/// One episode's record.
struct Rollout {
  Vector objectives;       ///< in the scenario's (maximised) sense
  SampleMatrix positions;  ///< (steps + 1) x 2R: row t = every rover's (x, y) before move t,
                           ///< row `steps` = the final positions
};

/// Chooses an action (each coordinate in [-1, 1]) for `rover` at `step`.
using Controller =
    std::function<Vec2(std::size_t step, std::size_t rover, std::span<const Vec2> positions)>;

/// Runs one episode with scripted actions (tests, tools). Not the fast path.
Rollout simulate(const RoverWorld& world, const Controller& controller);

}  // namespace moshape::rover
