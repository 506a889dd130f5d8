// Moves: rescaling, clipping, clamping into the world, zero actions, and walls that block moves
// (head-on, grazing, through endpoints and corners) without ever trapping a rover.
#include <gtest/gtest.h>

#include <cmath>

#include <moshape/problems/rover/rover.hpp>

namespace moshape::rover {
namespace {

RoverScenario open_world(MoveMode mode = MoveMode::rescale) {
  RoverScenario s;
  s.width = 10;
  s.height = 10;
  s.move_mode = mode;
  s.pois = {Poi{}};
  s.pois[0].location = {9, 9};
  s.rovers = {RoverSpec{{5, 5}, 1.0, 5.0, 4}};
  s.objectives = {ObjectiveSpec{"all", {}, {}, 0, until_end}};
  return s;
}

double length(Vec2 v) {
  return std::sqrt(squared_norm(v));
}

TEST(RoverDynamics, RescaleMovesExactlyMaxStepAndZeroActionStays) {
  const RoverWorld world(open_world());
  EXPECT_NEAR(length(world.move(0, {5, 5}, {0.1, 0.0}) - Vec2{5, 5}), 1.0, 1e-12);
  EXPECT_NEAR(length(world.move(0, {5, 5}, {0.3, -0.4}) - Vec2{5, 5}), 1.0, 1e-12);
  EXPECT_EQ(world.move(0, {5, 5}, {0.0, 0.0}), (Vec2{5, 5}));
}

TEST(RoverDynamics, ClipKeepsShortMovesAndLimitsLongOnes) {
  const RoverWorld world(open_world(MoveMode::clip));
  const Vec2 short_move = world.move(0, {5, 5}, {0.3, -0.4});
  EXPECT_NEAR(short_move.x, 5.3, 1e-12);
  EXPECT_NEAR(short_move.y, 4.6, 1e-12);
  EXPECT_NEAR(length(world.move(0, {5, 5}, {1.0, 1.0}) - Vec2{5, 5}), 1.0, 1e-12);
}

TEST(RoverDynamics, PositionsAreClampedIntoTheWorld) {
  const RoverWorld world(open_world());
  EXPECT_EQ(world.move(0, {9.5, 5}, {1, 0}), (Vec2{10, 5}));
  EXPECT_EQ(world.move(0, {0.2, 0.3}, {-1, -1}), (Vec2{0, 0}));
}

const std::vector<Segment> vertical_wall{{{5, 2}, {5, 8}}};

TEST(RoverWalls, HeadOnMoveStopsJustBeforeTheWall) {
  const Vec2 end = move_with_walls({4.5, 5}, {5.5, 5}, vertical_wall);
  EXPECT_LT(end.x, 5.0);
  EXPECT_GT(end.x, 5.0 - 1e-5);
  EXPECT_EQ(end.y, 5.0);
}

TEST(RoverWalls, GrazingParallelMovesAreFree) {
  EXPECT_EQ(move_with_walls({4.999, 1}, {4.999, 9}, vertical_wall), (Vec2{4.999, 9}));
  // Along the wall's own line, beyond its end: free until the end point, then blocked.
  const Vec2 along = move_with_walls({5, 0}, {5, 1.5}, vertical_wall);
  EXPECT_EQ(along, (Vec2{5, 1.5}));
  const Vec2 into_end = move_with_walls({5, 1.5}, {5, 2.5}, vertical_wall);
  EXPECT_LT(into_end.y, 2.0);
}

TEST(RoverWalls, NoTunnellingThroughEndpointsOrCorners) {
  // Exactly through an end point.
  const Vec2 through_end = move_with_walls({4, 1}, {6, 3}, vertical_wall);
  EXPECT_LT(through_end.x, 5.0);
  // Through the shared corner of an L of two walls.
  const std::vector<Segment> corner{{{5, 5}, {5, 8}}, {{5, 5}, {8, 5}}};
  const Vec2 diagonal = move_with_walls({6, 6}, {4, 4}, corner);
  EXPECT_GT(diagonal.x, 5.0);
  EXPECT_GT(diagonal.y, 5.0);
  // Just past an end point (within the margin) counts as the wall too.
  const Vec2 near_end = move_with_walls({4.5, 2 - 1e-12}, {5.5, 2 - 1e-12}, vertical_wall);
  EXPECT_LT(near_end.x, 5.0);
}

TEST(RoverWalls, ABlockedRoverCanAlwaysMoveAwayOrAlong) {
  Vec2 p = move_with_walls({4.5, 5}, {5.5, 5}, vertical_wall);
  for (int i = 0; i < 3; ++i)
    p = move_with_walls(p, {p.x + 1, p.y + 0.01}, vertical_wall);  // pushing
  EXPECT_LT(p.x, 5.0);
  const Vec2 away = move_with_walls(p, {p.x - 1, p.y}, vertical_wall);
  EXPECT_NEAR(away.x, p.x - 1, 1e-12);
  const Vec2 along = move_with_walls(p, {p.x, p.y + 1}, vertical_wall);
  EXPECT_NEAR(along.y, p.y + 1, 1e-12);
}

TEST(RoverWalls, WorldMovesStopAtWallsAfterClamping) {
  RoverScenario s = open_world();
  s.walls = vertical_wall;
  s.rovers[0].start = {3, 5};
  const RoverWorld world(s);
  const Vec2 end = world.move(0, {4.5, 5}, {1, 0});
  EXPECT_LT(end.x, 5.0);
  // Random pushes: no move ever touches the wall, and none ends on it.
  Vec2 p{4.9, 5};
  for (int i = 0; i < 500; ++i) {
    const Vec2 next = world.move(0, p, {std::cos(i * 0.7), std::sin(i * 1.3)});
    EXPECT_GT(first_contact(p, next, vertical_wall[0], 0.0), 1.0) << "step " << i;
    EXPECT_GT(distance_to_segment(next, vertical_wall[0]), 0.0);
    p = next;
  }
}

TEST(RoverWalls, StartsOnAWallAreRejected) {
  RoverScenario s = open_world();
  s.walls = {{{5, 0}, {5, 10}}};
  EXPECT_NE(s.validation_error().find("rovers[0].start"), std::string::npos);
}

}  // namespace
}  // namespace moshape::rover
