// Reading scenarios: the shipped files, the paper authors' format, and error messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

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
  EXPECT_THROW(load_rover_scenario("/nonexistent/scenario.yaml"), InvalidArgument);
}

}  // namespace
}  // namespace moshape::rover
