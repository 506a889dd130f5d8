// Reading scenarios: the shipped files, the paper authors' format, and error messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include <moshape/core/errors.hpp>
#include <moshape/problems/rover/rover.hpp>

#include "scripted.hpp"

namespace moshape::rover {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& text) {
  try {
    parse_rover_scenario(text, "bad.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(RoverScenarioFiles, ShippedScenariosLoad) {
  const RoverScenario exp1 = load_rover_scenario(testing::scenario_path("exp1-wall.yaml"));
  EXPECT_EQ(exp1.name, "exp1-wall");
  EXPECT_EQ(exp1.walls.size(), 1u);
  EXPECT_EQ(exp1.pois.size(), 4u);
  EXPECT_EQ(exp1.steps, 25u);
  EXPECT_EQ(exp1.poi_groups, 2u);
  const RoverScenario exp2 = load_rover_scenario(testing::scenario_path("exp2-temporal.yaml"));
  ASSERT_EQ(exp2.objectives.size(), 2u);
  EXPECT_EQ(exp2.objectives[0].last_step, 10u);  // first half of 22 steps
  EXPECT_EQ(exp2.objectives[1].last_step, until_end);
}

const char* authors_example = R"(Meta:
  num_objs: 2
Environment:
  dimensions: [20, 20]
  ep_length: 25
  timestep_penalty: 0
  global_reward_mode: "Aggregated"
  observation_mode: 'density'
  poi_obs_temp: 2
  agent_obs_temp: 2
  include_location_in_obs: False
  pois:
    - obj: 0
      location: [4, 6]
      radius: 1
      coupling: 2
      obs_window: [0, 100]
      reward: 1
      repeat: True
    - obj: 1
      location: [15, 16]
      radius: 2
      coupling: 1
      obs_window: [3, 10]
      reward: 5
      repeat: False
Agents:
  starting_locs: [[3, 3], [3, 4]]
  num_sensors: [4, 4]
  observation_radii: [5, 5]
  max_step_sizes: [1, 1]
)";

TEST(RoverScenarioFiles, AuthorsFormatReadsUnchanged) {
  const RoverScenario s = parse_rover_scenario(authors_example, "authors.yaml");
  EXPECT_EQ(s.width, 20.0);
  EXPECT_EQ(s.steps, 25u);
  EXPECT_EQ(s.poi_groups, 2u);
  ASSERT_EQ(s.pois.size(), 2u);
  EXPECT_EQ(s.pois[1].group, 1u);
  EXPECT_EQ(s.pois[1].radius, 2.0);
  EXPECT_EQ(s.pois[1].window_begin, 3u);
  EXPECT_EQ(s.pois[1].window_end, 10u);
  EXPECT_FALSE(s.pois[1].repeat);
  ASSERT_EQ(s.rovers.size(), 2u);
  EXPECT_EQ(s.rovers[1].start, (Vec2{3, 4}));
  EXPECT_EQ(s.rovers[0].cones, 4u);
  EXPECT_FALSE(s.sensors.own_position);
  ASSERT_EQ(s.objectives.size(), 2u);
  EXPECT_TRUE(s.objective_includes(1, 1));
  EXPECT_FALSE(s.objective_includes(1, 0));
  EXPECT_EQ(RoverWorld(s).input_size(0), 12u);
}

TEST(RoverScenarioFiles, AuthorsFinalRewardModeCountsTheLastStepOnly) {
  std::string text = authors_example;
  text.replace(text.find("Aggregated"), 10, "Final");
  const RoverScenario s = parse_rover_scenario(text, "authors.yaml");
  EXPECT_EQ(s.objectives[0].first_step, 24u);
  EXPECT_EQ(s.objectives[0].last_step, 24u);
}

TEST(RoverScenarioFiles, ErrorsNameFileLineKeyAndExpectation) {
  const std::string base = "world: {size: [10, 10]}\nrovers: [{start: [1, 1]}]\n";
  EXPECT_THAT(error_of(base), HasSubstr("key 'pois' is missing"));
  EXPECT_EQ(error_of(base + "pois:\n  - {location: [5, 5], radius: abc}\n"),
            "bad.yaml:4: key 'pois[0].radius': expected a number, got 'abc'");
  EXPECT_THAT(
      error_of(base + "pois:\n  - {location: [5, 5], radius: -1}\n"),
      HasSubstr("bad.yaml:4: key 'pois[0].radius': expected a finite number > 0, got '-1'"));
  EXPECT_THAT(
      error_of(base + "pois:\n  - {location: [5, 5], radios: 1}\n"),
      HasSubstr("bad.yaml:4: key 'pois[0].radios' is unknown; expected one of: name, group"));
  EXPECT_THAT(error_of(base + "pois:\n  - {location: [5]}\n"),
              HasSubstr("key 'pois[0].location': expected a point [x, y]"));
  EXPECT_THAT(error_of(base + "pois:\n  - {location: [50, 5]}\n"),
              HasSubstr("bad.yaml: scenario: pois[0].location = [50, 5] is invalid; expected a "
                        "point inside the world"));
  EXPECT_THAT(error_of("world: {size: [10, 10]\n"), HasSubstr("bad.yaml:2: not valid YAML"));
  EXPECT_THAT(
      error_of(base + "pois: [{location: [5, 5]}]\nobjectives: [{steps: most}]\n"),
      HasSubstr("key 'objectives[0].steps': expected all, first-half, second-half or a window"));
  EXPECT_THAT(error_of("Meta: {num_objs: 2}\nEnvironment: {dimensions: [20, 20]}\nAgents: {}\n"),
              HasSubstr("key 'Environment.ep_length' is missing"));
  EXPECT_THAT([] { load_rover_scenario("/nonexistent/scenario.yaml"); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  "/nonexistent/scenario.yaml: cannot open file for reading"));
}

// Counts are bounded where they are read, so no product of them wraps (cones = 2^62 + 1 with 3
// groups gave 4 inputs and passed the check, then the sensors wrote past their buffer) and no
// count makes loading loop for ages (group: 1e11 made 1e11 objectives).
TEST(RoverScenarioFiles, CountsAreBoundedWithKeyValueAndLimit) {
  const std::string world = "world: {size: [10, 10]}\n";
  const std::string pois = "pois: [{location: [5, 5]}]\n";
  const std::string rover = "rovers: [{start: [1, 1]}]\n";
  EXPECT_EQ(error_of(world + "sensors: {groups: 3}\n" + pois +
                     "rovers: [{start: [1, 1], cones: 4611686018427387905}]\n"),
            "bad.yaml:4: key 'rovers[0].cones': expected a whole number in [1, 256], got "
            "'4611686018427387905'");
  EXPECT_EQ(error_of(world + "pois: [{location: [5, 5], group: 1e11}]\n" + rover),
            "bad.yaml:2: key 'pois[0].group': expected a whole number in [0, 254], got '1e11'");
  EXPECT_EQ(error_of(world + "episode: {steps: 1e12}\n" + pois + rover),
            "bad.yaml:2: key 'episode.steps': expected a whole number in [1, 100000], got '1e12'");
  EXPECT_EQ(error_of(world + "episode: {steps: 100001}\n" + pois + rover),
            "bad.yaml:2: key 'episode.steps': expected a whole number in [1, 100000], got "
            "'100001'");
  EXPECT_EQ(error_of(world + "sensors: {groups: 256}\n" + pois + rover),
            "bad.yaml:2: key 'sensors.groups': expected a whole number in [1, 255], got '256'");
  EXPECT_EQ(error_of(world + "pois: [{location: [5, 5], window: [0, 1e16]}]\n" + rover),
            "bad.yaml:2: key 'pois[0].window[1]': expected a whole number in [0, "
            "1000000000000000], got '1e16'");
  EXPECT_EQ(error_of(world + "pois: [{location: [5, 5], coupling: -1}]\n" + rover),
            "bad.yaml:2: key 'pois[0].coupling': expected a whole number in [1, "
            "1000000000000000], got '-1'");
  EXPECT_EQ(parse_rover_scenario(world + "episode: {steps: 100000.0}\n" + pois + rover).steps,
            max_episode_steps);
}

TEST(RoverScenarioFiles, AuthorsFormatCountsAreBoundedToo) {
  const auto with = [](const std::string& from, const std::string& to) {
    std::string text = authors_example;
    text.replace(text.find(from), from.size(), to);
    return error_of(text);
  };
  EXPECT_EQ(with("num_sensors: [4, 4]", "num_sensors: [4611686018427387905, 4]"),
            "bad.yaml:29: key 'Agents.num_sensors[0]': expected a whole number in [1, 256], got "
            "'4611686018427387905'");
  EXPECT_EQ(with("ep_length: 25", "ep_length: 1e9"),
            "bad.yaml:5: key 'Environment.ep_length': expected a whole number in [1, 100000], got "
            "'1e9'");
  EXPECT_EQ(with("num_objs: 2", "num_objs: 1e11"),
            "bad.yaml:2: key 'Meta.num_objs': expected a whole number in [1, 255], got '1e11'");
  EXPECT_EQ(with("obj: 0", "obj: 1e11"),
            "bad.yaml:13: key 'Environment.pois[0].obj': expected a whole number in [0, 254], got "
            "'1e11'");
}

// A scenario built in code is held to the same bounds, and its input size never wraps.
TEST(RoverScenarioFiles, ValidationBoundsEveryFactorOfTheInputSize) {
  RoverScenario s = parse_rover_scenario(
      "world: {size: [10, 10]}\npois: [{location: [5, 5]}]\nrovers: [{start: [1, 1]}]\n");
  s.poi_groups = 3;
  s.rovers[0].cones = 4611686018427387905u;
  EXPECT_EQ(s.input_size(0), std::numeric_limits<std::size_t>::max());
  EXPECT_EQ(s.validation_error(),
            "scenario: rovers[0].cones = 4611686018427387905 is invalid; expected a whole number "
            "in [1, 256]");
  s.rovers[0].cones = 4;
  s.poi_groups = std::size_t{1} << 62;
  EXPECT_EQ(s.validation_error(),
            "scenario: poi_groups = 4611686018427387904 is invalid; expected a whole number in "
            "[1, 255]");
  s.poi_groups = 1;
  s.steps = 100001;
  EXPECT_EQ(s.validation_error(),
            "scenario: episode.steps = 100001 is invalid; expected a whole number in [1, 100000]");
}

// A key that is a list or a mapping is a ParseError naming file and line, not a YAML exception.
TEST(RoverScenarioFiles, NonScalarKeysAreParseErrors) {
  const std::string base =
      "world: {size: [10, 10]}\npois: [{location: [5, 5]}]\nrovers: [{start: [1, 1]}]\n";
  EXPECT_EQ(error_of(base + "? [a, b]\n: 1\n"),
            "bad.yaml:4: a key of '(top level)' is not a plain name; expected one of: format, "
            "name, world, episode, sensors, walls, pois, rovers, objectives");
  EXPECT_EQ(error_of("world: {size: [10, 10], ? {a: 1} : 2}\n"
                     "pois: [{location: [5, 5]}]\nrovers: [{start: [1, 1]}]\n"),
            "bad.yaml:1: a key of 'world' is not a plain name; expected one of: size, moves, "
            "wall_backoff, wall_end_margin");
  std::string authors = authors_example;
  authors.replace(authors.find("  timestep_penalty: 0"), 20, "  ? [a, b] : 0");
  EXPECT_EQ(error_of(authors), "no error");  // the authors' format ignores unknown keys
  // A section that is not a mapping is a ParseError too (yaml-cpp's BadSubscript escaped).
  EXPECT_EQ(error_of("Meta: {num_objs: 2}\nEnvironment: 5\nAgents: {}\n"),
            "bad.yaml:2: key 'Environment': expected a mapping, got '5'");
  EXPECT_EQ(error_of("Meta: [1, 2]\nEnvironment: {}\nAgents: {}\n"),
            "bad.yaml:1: key 'Meta': expected a mapping with num_objs");
}

}  // namespace
}  // namespace moshape::rover
