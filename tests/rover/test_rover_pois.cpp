// POI semantics (coupling, observation window, one-time payouts) and objectives over POI sets
// and time windows, with scripted rovers.
#include <gtest/gtest.h>

#include <moshape/problems/rover/rover.hpp>

#include "scripted.hpp"

namespace moshape::rover {
namespace {

// Two rovers in a 10 x 10 world; one POI at (5, 5) with the given settings.
RoverScenario one_poi(std::size_t coupling, bool repeat, std::size_t begin = 0,
                      std::size_t end = until_end) {
  RoverScenario s;
  s.width = 10;
  s.height = 10;
  s.steps = 10;
  Poi poi;
  poi.location = {5, 5};
  poi.coupling = coupling;
  poi.repeat = repeat;
  poi.window_begin = begin;
  poi.window_end = end;
  s.pois = {poi};
  s.rovers = {RoverSpec{{5, 5.5}, 1, 5, 4}, RoverSpec{{1, 1}, 1, 5, 4}};
  s.objectives = {ObjectiveSpec{"all", {}, {}, 0, until_end}};
  return s;
}

Controller stay() {
  return [](std::size_t, std::size_t, std::span<const Vec2>) { return Vec2{0, 0}; };
}

TEST(RoverPois, StartIsNeverRewardedAndRepeatPaysEveryStep) {
  // Rover 0 sits inside the radius from the start: rewarded at each of the 10 steps (after
  // each move), never for the start itself (there is no step before the first move).
  const Rollout r = simulate(RoverWorld(one_poi(1, true)), stay());
  EXPECT_EQ(r.objectives[0], 10.0);
}

TEST(RoverPois, CouplingNeedsThatManyRoversAtTheSameStep) {
  EXPECT_EQ(simulate(RoverWorld(one_poi(2, true)), stay()).objectives[0], 0.0);
  // Rover 1 walks to the POI: from (1, 1) it is within radius 1 of (5, 5) after 5 moves.
  const auto walk = testing::follow({testing::Route{{{5, 5.5}}}, testing::Route{{{5, 5}}}}, 0.6);
  const Rollout r = simulate(RoverWorld(one_poi(2, true)), walk);
  EXPECT_EQ(r.objectives[0], 6.0);  // steps 4..9
}

TEST(RoverPois, OneTimePoiPaysOnce) {
  EXPECT_EQ(simulate(RoverWorld(one_poi(1, false)), stay()).objectives[0], 1.0);
}

TEST(RoverPois, ObservationWindowIsInclusive) {
  EXPECT_EQ(simulate(RoverWorld(one_poi(1, true, 3, 5)), stay()).objectives[0], 3.0);
  // A one-time POI outside its window does not pay and is still available later.
  EXPECT_EQ(simulate(RoverWorld(one_poi(1, false, 7, 9)), stay()).objectives[0], 1.0);
}

TEST(RoverPois, RadiusIsStrict) {
  RoverScenario s = one_poi(1, true);
  s.rovers[0].start = {5, 6};  // exactly at the radius: not observing
  EXPECT_EQ(simulate(RoverWorld(s), stay()).objectives[0], 0.0);
}

TEST(RoverObjectives, TemporalWindowsAndPoiSets) {
  RoverScenario s = one_poi(1, true);
  Poi second = s.pois[0];
  second.location = {1, 1.5};
  second.group = 1;
  second.reward = 10;
  s.pois.push_back(second);
  s.poi_groups = 2;
  s.objectives = {ObjectiveSpec{"first-half", {}, {}, 0, 4},
                  ObjectiveSpec{"all", {}, {}, 0, until_end},
                  ObjectiveSpec{"group-1-late", {1}, {}, 8, until_end},
                  ObjectiveSpec{"poi-0", {}, {0}, 0, until_end}};
  const Rollout r = simulate(RoverWorld(s), stay());
  EXPECT_EQ(r.objectives[0], 5.0 * 11.0);  // both POIs, steps 0..4
  EXPECT_EQ(r.objectives[1], 10.0 * 11.0);
  EXPECT_EQ(r.objectives[2], 2.0 * 10.0);  // steps 8, 9 of the 10-point POI
  EXPECT_EQ(r.objectives[3], 10.0);
}

TEST(RoverObjectives, OneTimePayoutCountsInEveryObjectiveWhoseWindowHoldsIt) {
  RoverScenario s = one_poi(1, false, 6, 9);
  s.objectives = {ObjectiveSpec{"first-half", {}, {}, 0, 4},
                  ObjectiveSpec{"all", {}, {}, 0, until_end}};
  const Rollout r = simulate(RoverWorld(s), stay());
  EXPECT_EQ(r.objectives[0], 0.0);
  EXPECT_EQ(r.objectives[1], 1.0);
}

}  // namespace
}  // namespace moshape::rover
