// Sensor cones and readings against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <moshape/problems/rover/rover.hpp>

namespace moshape::rover {
namespace {

RoverScenario sensing_scenario(ObservationMode mode) {
  RoverScenario s;
  s.width = 20;
  s.height = 20;
  s.poi_groups = 2;
  s.sensors.mode = mode;
  auto poi = [](std::size_t group, Vec2 at) {
    Poi p;
    p.group = group;
    p.location = at;
    return p;
  };
  s.pois = {poi(0, {7, 5}), poi(0, {6, 6}), poi(0, {5, 8}), poi(1, {2, 5}), poi(1, {5, 11})};
  s.rovers = {RoverSpec{{5, 5}, 1, 5, 4}, RoverSpec{{5, 2}, 1, 5, 4}};
  s.objectives = {ObjectiveSpec{"all", {}, {}, 0, until_end}};
  return s;
}

std::vector<float> observe(const RoverWorld& world, std::size_t rover) {
  std::vector<Vec2> positions;
  for (const RoverSpec& r : world.scenario().rovers)
    positions.push_back(r.start);
  std::vector<float> readings(world.input_size(rover));
  world.observe(positions, rover, readings.data());
  return readings;
}

TEST(RoverSensors, DensityPerGroupAndConeThenRovers) {
  const RoverWorld world(sensing_scenario(ObservationMode::density));
  ASSERT_EQ(world.input_size(0), 12u);
  const std::vector<float> r = observe(world, 0);
  const float expected[12] = {
      static_cast<float>((std::exp(-1.0) + std::exp(-std::sqrt(2.0) / 2)) / 2),  // g0 cone 0
      static_cast<float>(std::exp(-1.5)),  // g0 cone 1: (5, 8) lies on the 90° boundary
      0,
      0,  // g0 cones 2, 3
      0,
      0,
      static_cast<float>(std::exp(-1.5)),
      0,  // g1: (2, 5) on the 180° boundary; (5, 11) too far
      0,
      0,
      0,
      static_cast<float>(std::exp(-1.5))};  // the other rover at (5, 2): cone 3
  for (int i = 0; i < 12; ++i)
    EXPECT_FLOAT_EQ(r[static_cast<std::size_t>(i)], expected[i]) << "channel " << i;
}

TEST(RoverSensors, CountDividesByAllPoisAndAllRovers) {
  const RoverWorld world(sensing_scenario(ObservationMode::count));
  const std::vector<float> r = observe(world, 0);
  EXPECT_FLOAT_EQ(r[0], 2.0f / 5);
  EXPECT_FLOAT_EQ(r[1], 1.0f / 5);
  EXPECT_FLOAT_EQ(r[6], 1.0f / 5);
  EXPECT_FLOAT_EQ(r[11], 1.0f / 2);
}

TEST(RoverSensors, BoundaryPointsBelongToExactlyOneCone) {
  RoverScenario s = sensing_scenario(ObservationMode::count);
  s.pois.clear();
  const Vec2 offsets[] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};  // 0°, 90°, 180°, 270°
  for (const Vec2 d : offsets) {
    Poi p;
    p.location = Vec2{5, 5} + d;
    s.pois.push_back(p);
  }
  s.poi_groups = 1;
  for (const std::size_t cones : {4u, 8u, 3u}) {
    s.rovers[0].cones = cones;
    s.rovers[1].cones = cones;
    const RoverWorld world(s);
    const std::vector<float> r = observe(world, 0);
    float total = 0;
    for (std::size_t c = 0; c < cones; ++c)
      total += r[c];
    EXPECT_FLOAT_EQ(total, 1.0f) << cones << " cones";
    if (cones == 4) {
      for (std::size_t c = 0; c < 4; ++c)
        EXPECT_FLOAT_EQ(r[c], 0.25f) << "cone " << c;
    }
  }
}

TEST(RoverSensors, OwnPositionAndWallChannels) {
  RoverScenario s = sensing_scenario(ObservationMode::density);
  s.sensors.own_position = true;
  s.sensors.wall_channels = true;
  s.walls = {{{8, 0}, {8, 20}}};  // 3 to the right: the 45° bisector meets it at 3 * sqrt(2)
  const RoverWorld world(s);
  ASSERT_EQ(world.input_size(0), 12u + 2u + 4u);
  const std::vector<float> r = observe(world, 0);
  EXPECT_EQ(r[12], 5.0f);
  EXPECT_EQ(r[13], 5.0f);
  EXPECT_NEAR(r[14], 1.0 - 3.0 * std::sqrt(2.0) / 5.0, 1e-6);  // cone 0
  EXPECT_EQ(r[15], 0.0f);
  EXPECT_EQ(r[16], 0.0f);
  EXPECT_NEAR(r[17], 1.0 - 3.0 * std::sqrt(2.0) / 5.0, 1e-6);  // cone 3 (315°)
}

}  // namespace
}  // namespace moshape::rover
