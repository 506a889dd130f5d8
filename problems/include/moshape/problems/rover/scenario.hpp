#pragma once
/// \file
/// A rover scenario: the world, its walls and points of interest (POIs), the rovers, their
/// sensors, and the objectives. Plain data, checked by validate(); read from YAML by
/// load_rover_scenario() in moshape's own format or the paper authors' format.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <moshape/problems/rover/geometry.hpp>

namespace moshape::rover {

/// A step bound meaning "to the episode's last step".
inline constexpr std::size_t until_end = std::numeric_limits<std::size_t>::max();

/// How a policy's two outputs in [-1, 1] become a move.
enum class MoveMode {
  rescale,  ///< the authors' rule: scaled to length exactly max_step (a zero vector stays)
  clip      ///< output * max_step, shortened to max_step when longer: short moves are possible
};
std::string to_string(MoveMode mode);  ///< "rescale" or "clip"
/// Reads the name to_string() writes; throws InvalidArgument listing both otherwise.
MoveMode move_mode_from_string(const std::string& text);

/// What a sensor cone reads from the items it sees.
enum class ObservationMode {
  density,  ///< mean over the items in the cone of exp(-distance / temperature); 0 if none
  count     ///< items in the cone / all POIs (resp. all rovers)
};
std::string to_string(ObservationMode mode);  ///< "density" or "count"
/// Reads the name to_string() writes; throws InvalidArgument listing both otherwise.
ObservationMode observation_mode_from_string(const std::string& text);

/// A point of interest: where it is, who must observe it, when, and what it pays.
struct Poi {
  std::string name;                    ///< for objectives and messages; default "poi<index>"
  std::size_t group = 0;               ///< sensor channel group (the authors' `obj`)
  Vec2 location{};                     ///< position in the world, inside [0, width] x [0, height]
  double radius = 1.0;                 ///< a rover observes it when its distance is < radius
  std::size_t coupling = 1;            ///< rovers that must observe it at the same step
  std::size_t window_begin = 0;        ///< active for steps in [window_begin, window_end]
  std::size_t window_end = until_end;  ///< last active step, inclusive
  double reward = 1.0;                 ///< paid at each step the condition holds...
  bool repeat = true;                  ///< ...or only the first time when false
};

/// One rover: where it starts, how far it moves and what its sensors see.
struct RoverSpec {
  Vec2 start{};                     ///< position before step 0
  double max_step = 1.0;            ///< length of the longest move in one step
  double observation_radius = 5.0;  ///< sensors see items within this distance (<=)
  std::size_t cones = 4;            ///< equal cones; cone 0 starts at +x, counter-clockwise
};

/// What every rover's sensor cones read (the policy's inputs).
struct SensorSettings {
  ObservationMode mode = ObservationMode::density;  ///< what a cone reads
  double poi_temperature = 2.0;    ///< density mode: the temperature of POI readings
  double rover_temperature = 2.0;  ///< density mode: the temperature of other rovers' readings
  bool own_position = false;       ///< append the rover's (x, y)
  bool wall_channels = false;  ///< append per cone 1 - d/radius of the nearest wall on its bisector
};

/// Bounds of a scenario's counts, enforced by the readers and validate(): every product of counts
/// (a policy's input size) is then far from wrapping, and a crafted file cannot make a run
/// allocate or loop without end.
inline constexpr std::size_t max_episode_steps = 100000;
inline constexpr std::size_t max_cones = 256;       ///< one cone and one group: 256 inputs
inline constexpr std::size_t max_poi_groups = 255;  ///< cones * (groups + 1) <= 256 inputs
inline constexpr std::size_t max_whole_number = 1000000000000000;  ///< 1e15: windows, couplings

/// An objective sums the rewards its POIs pay during steps [first_step, last_step].
struct ObjectiveSpec {
  std::string name;                   ///< column name in front.csv and the reports
  std::vector<std::size_t> groups;    ///< POIs of these groups...
  std::vector<std::size_t> pois;      ///< ...and these POIs; both empty = every POI
  std::size_t first_step = 0;         ///< first step counted
  std::size_t last_step = until_end;  ///< last step counted, inclusive
};

/// A whole scenario as plain data; validate() checks it, the loaders below validate it.
struct RoverScenario {
  std::string name = "rover";              ///< the problem name runs and reports show
  std::string source;                      ///< file it was read from (for messages), may be empty
  double width = 20.0;                     ///< the world is [0, width] x [0, height]
  double height = 20.0;                    ///< see width
  std::size_t steps = 25;                  ///< steps of one episode
  std::size_t poi_groups = 1;              ///< POI channels per cone; every POI's group is below it
  MoveMode move_mode = MoveMode::rescale;  ///< how policy outputs become moves
  WallSettings wall_settings{};            ///< tolerances of the wall contact test
  SensorSettings sensors{};                ///< shared by every rover
  std::vector<Segment> walls;              ///< wall segments; moves do not cross them
  std::vector<Poi> pois;                   ///< points of interest
  std::vector<RoverSpec> rovers;           ///< one policy each
  std::vector<ObjectiveSpec> objectives;   ///< one objective each, maximised

  /// Policy input size of a rover: cones * (poi_groups + 1) [+ 2] [+ cones].
  std::size_t input_size(std::size_t rover) const;
  /// Whether POI `poi` pays into objective `objective`.
  bool objective_includes(std::size_t objective, std::size_t poi) const;

  std::string validation_error() const;  ///< empty when valid, else names the field and rule
  void validate() const;                 ///< throws InvalidArgument(validation_error())
};

/// Reads a scenario file: moshape's format (top-level `world`, `rovers`, ...) or the authors'
/// (`Meta`, `Environment`, `Agents`), told apart by the sections. Throws ParseError naming the
/// file, the line, the key and what was expected; the result is validated.
RoverScenario load_rover_scenario(const std::string& path);
/// load_rover_scenario() on text in memory; `source` names it in messages.
RoverScenario parse_rover_scenario(const std::string& text, const std::string& source = "<string>");

/// World size, walls, POIs, starts and objectives as JSON, for scripts/render-rover.py.
std::string scenario_geometry_json(const RoverScenario& scenario);

}  // namespace moshape::rover
