// The trade-offs the paper's experiments are about exist in the shipped scenarios: scripted
// (hand-written) team strategies and what they earn.
#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <string>

#include <moshape/problems/rover/rover.hpp>

#include "scripted.hpp"

namespace moshape::rover {
namespace {

using testing::Route;
using testing::scenario_path;
using testing::team;

struct Exp1 : ::testing::Test {
  RoverWorld world{load_rover_scenario(scenario_path("exp1-wall.yaml"))};
  Vector run(const Controller& c) { return simulate(world, c).objectives; }
  // Strategies of the whole team (both rovers on the same route).
  Route near_a{{{3, 12.5}}};
  Route near_b{{{3, 7.5}}};
  Route far_a_over_top{{{9.5, 19.2}, {10.5, 19.2}, {15, 12.5}}};
  Route far_b_under_bottom{{{9.5, 0.8}, {10.5, 0.8}, {15, 7.5}}};
  Route far_a_straight{{{15, 12.5}}};  // into the wall
};

TEST_F(Exp1, NearPoisAreMutuallyExclusiveObjectives) {
  const Vector a = run(team(near_a));
  const Vector b = run(team(near_b));
  std::cout << "near-a " << a.transpose() << ", near-b " << b.transpose() << "\n";
  EXPECT_GT(a[0], 0.0);
  EXPECT_EQ(a[1], 0.0);
  EXPECT_GT(b[1], 0.0);
  EXPECT_EQ(b[0], 0.0);
}

TEST_F(Exp1, GoingAroundTheWallBeatsStayingNearOnBothObjectives) {
  const Vector near_first_a = run(team(near_a));
  const Vector near_first_b = run(team(near_b));
  const Vector far_a = run(team(far_a_over_top));
  const Vector far_b = run(team(far_b_under_bottom));
  std::cout << "far-a " << far_a.transpose() << ", far-b " << far_b.transpose() << "\n";
  EXPECT_GT(far_a[0], near_first_a[0]);
  EXPECT_GE(far_a[1], near_first_a[1]);
  EXPECT_GT(far_b[1], near_first_b[1]);
  EXPECT_GE(far_b[0], near_first_b[0]);
}

TEST_F(Exp1, TheWallBlocksTheDirectRoute) {
  const Vector straight = run(team(far_a_straight));
  EXPECT_EQ(straight[0], 0.0);
  EXPECT_EQ(straight[1], 0.0);
}

// The difficulty sweep of Experiment 1 (studies/specs/science/wall-sweep.yaml): the same world
// with walls of length 8, 12, 16 (exp1-wall.yaml itself) and 18. In every one, the near POIs
// are mutually exclusive, going around either end of the wall to a far POI beats staying near
// on its objective, and the straight route is blocked; the longer the wall, the less the detour
// earns.
struct WallSweepCase {
  const char* file;
  double gap_y;  // a y inside the top gap (the bottom gap is at 20 - gap_y)
};

class WallSweep : public ::testing::TestWithParam<WallSweepCase> {
 protected:
  RoverWorld world{load_rover_scenario(scenario_path(GetParam().file))};
  Vector run(const Controller& c) { return simulate(world, c).objectives; }
  Route over_top() const {
    const double y = GetParam().gap_y;
    return Route{{{9.5, y}, {10.5, y}, {15, 12.5}}};
  }
  Route under_bottom() const {
    const double y = 20.0 - GetParam().gap_y;
    return Route{{{9.5, y}, {10.5, y}, {15, 7.5}}};
  }
};

TEST_P(WallSweep, NearPoisAreExclusiveGoingAroundBeatsStayingAndTheWallBlocks) {
  const Vector a = run(team(Route{{{3, 12.5}}}));
  const Vector b = run(team(Route{{{3, 7.5}}}));
  const Vector far_a = run(team(over_top()));
  const Vector far_b = run(team(under_bottom()));
  const Vector straight = run(team(Route{{{15, 12.5}}}));
  std::cout << GetParam().file << ": near-a " << a.transpose() << ", near-b " << b.transpose()
            << ", far-a " << far_a.transpose() << ", far-b " << far_b.transpose() << ", straight "
            << straight.transpose() << "\n";
  EXPECT_GT(a[0], 0.0);
  EXPECT_EQ(a[1], 0.0);
  EXPECT_GT(b[1], 0.0);
  EXPECT_EQ(b[0], 0.0);
  EXPECT_GT(far_a[0], a[0]);
  EXPECT_GE(far_a[1], a[1]);
  EXPECT_GT(far_b[1], b[1]);
  EXPECT_GE(far_b[0], b[0]);
  EXPECT_EQ(straight[0], 0.0);
  EXPECT_EQ(straight[1], 0.0);
}

INSTANTIATE_TEST_SUITE_P(Exp1, WallSweep,
                         ::testing::Values(WallSweepCase{"exp1-wall-short.yaml", 14.5},
                                           WallSweepCase{"exp1-wall-medium.yaml", 16.5},
                                           WallSweepCase{"exp1-wall.yaml", 18.5},
                                           WallSweepCase{"exp1-wall-long.yaml", 19.5}),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           name = name.substr(0, name.find('.'));
                           std::erase(name, '-');
                           return name;
                         });

TEST(WallSweepOrder, TheLongerTheWallTheLessGoingAroundEarns) {
  const char* files[] = {"exp1-wall-short.yaml", "exp1-wall-medium.yaml", "exp1-wall.yaml",
                         "exp1-wall-long.yaml"};
  const double gaps[] = {14.5, 16.5, 18.5, 19.5};
  double previous = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const RoverWorld world{load_rover_scenario(scenario_path(files[i]))};
    const double far_a =
        simulate(world, team(Route{{{9.5, gaps[i]}, {10.5, gaps[i]}, {15, 12.5}}})).objectives[0];
    EXPECT_LT(far_a, previous) << files[i];
    previous = far_a;
  }
}

struct Exp2 : ::testing::Test {
  RoverWorld world{load_rover_scenario(scenario_path("exp2-temporal.yaml"))};
};

TEST_F(Exp2, RushingTheInnerRingWinsTheFirstHalfTheOuterRingTheWholeEpisode) {
  const RoverScenario& s = world.scenario();
  auto at = [&](const std::string& name) {
    for (const Poi& poi : s.pois)
      if (poi.name == name) return poi.location;
    throw std::runtime_error("no POI " + name);
  };
  // Inner: each rover takes two inner POIs, then both meet at the outer POI between them.
  const Vector inner =
      simulate(world, testing::follow({Route{{at("inner-0"), at("inner-1"), at("outer-3")}},
                                       Route{{at("inner-3"), at("inner-2"), at("outer-3")}}}))
          .objectives;
  // Outer: both rovers sweep the outer ring together.
  const Route sweep{{at("outer-0"), at("outer-1"), at("outer-2"), at("outer-3"), at("outer-4")}};
  const Vector outer = simulate(world, team(sweep, 0.9)).objectives;
  std::cout << "inner " << inner.transpose() << ", outer " << outer.transpose() << "\n";
  EXPECT_GT(inner[0], outer[0]);
  EXPECT_GT(outer[1], inner[1]);
  // Nobody collects everything: 4 inner + 8 outer POIs.
  EXPECT_LT(std::max(inner[1], outer[1]), 4.0 + 24 * 3.0);
}

}  // namespace
}  // namespace moshape::rover
