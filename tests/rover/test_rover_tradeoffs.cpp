// The trade-offs the paper's experiments are about exist in the shipped scenarios: scripted
// (hand-written) team strategies and what they earn.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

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
// with walls of length 8, 12, 16 (exp1-wall.yaml itself) and 18; and the team-size versions of
// exp1-wall.yaml (studies/specs/science/team-size.yaml), with 3 and 4 rovers and every POI
// needing the whole team. In every one, the near POIs are mutually exclusive (a team split
// between them earns nothing), going around either end of the wall to a far POI beats staying
// near on its objective, and the straight route is blocked; the longer the wall, the less the
// detour earns.
struct WallSweepCase {
  const char* file;
  double gap_y;  // a y inside the top gap (the bottom gap is at 20 - gap_y)
};

class WallSweep : public ::testing::TestWithParam<WallSweepCase> {
 protected:
  RoverWorld world{load_rover_scenario(scenario_path(GetParam().file))};
  std::size_t rovers() const { return world.scenario().rovers.size(); }
  // Every rover on `route`.
  Vector run(const Route& route) { return simulate(world, team(route, 0.6, rovers())).objectives; }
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
  const Vector a = run(Route{{{3, 12.5}}});
  const Vector b = run(Route{{{3, 7.5}}});
  const Vector far_a = run(over_top());
  const Vector far_b = run(under_bottom());
  const Vector straight = run(Route{{{15, 12.5}}});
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

// The near POIs need the whole team at once: however the team is split between them (all but
// one at one of them, the rest at the other), neither pays.
TEST_P(WallSweep, ATeamSplitBetweenTheNearPoisEarnsNothing) {
  for (std::size_t at_a = 1; at_a < rovers(); ++at_a) {
    std::vector<Route> routes(rovers(), Route{{{3, 7.5}}});
    std::fill_n(routes.begin(), at_a, Route{{{3, 12.5}}});
    const Vector split = simulate(world, testing::follow(routes)).objectives;
    EXPECT_EQ(split[0], 0.0) << at_a << " of " << rovers() << " rovers at near-a";
    EXPECT_EQ(split[1], 0.0) << at_a << " of " << rovers() << " rovers at near-a";
  }
}

std::string file_stem(const std::string& file) {
  std::string name = file.substr(0, file.find('.'));
  std::erase(name, '-');
  return name;
}

INSTANTIATE_TEST_SUITE_P(Exp1, WallSweep,
                         ::testing::Values(WallSweepCase{"exp1-wall-short.yaml", 14.5},
                                           WallSweepCase{"exp1-wall-medium.yaml", 16.5},
                                           WallSweepCase{"exp1-wall.yaml", 18.5},
                                           WallSweepCase{"exp1-wall-long.yaml", 19.5}),
                         [](const auto& info) { return file_stem(info.param.file); });

INSTANTIATE_TEST_SUITE_P(TeamSize, WallSweep,
                         ::testing::Values(WallSweepCase{"exp1-wall-3rovers.yaml", 18.5},
                                           WallSweepCase{"exp1-wall-4rovers.yaml", 18.5}),
                         [](const auto& info) { return file_stem(info.param.file); });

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

// Experiment 2 and its team-size versions (studies/specs/science/team-size.yaml): the inner
// ring is activated by one rover, the outer ring needs the whole team.
struct TemporalCase {
  const char* file;
  std::vector<std::vector<std::string>> inner;  // the inner POIs each rover takes, in order
};

class Exp2 : public ::testing::TestWithParam<TemporalCase> {
 protected:
  RoverWorld world{load_rover_scenario(scenario_path(GetParam().file))};
  const RoverScenario& scenario() const { return world.scenario(); }
  Vec2 at(const std::string& name) const {
    for (const Poi& poi : scenario().pois)
      if (poi.name == name) return poi.location;
    throw std::runtime_error("no POI " + name);
  }
  // Inner: the rovers share out the inner ring, then the whole team meets at outer-3.
  Vector rush_inner() const {
    std::vector<Route> routes;
    for (const auto& names : GetParam().inner) {
      Route route;
      for (const std::string& name : names)
        route.points.push_back(at(name));
      route.points.push_back(at("outer-3"));
      routes.push_back(route);
    }
    return simulate(world, testing::follow(routes)).objectives;
  }
  // Outer: the whole team sweeps the outer ring together, as a convoy (every outer POI needs
  // every rover at once).
  Vector sweep_outer() const {
    const Route sweep{{at("outer-0"), at("outer-1"), at("outer-2"), at("outer-3"), at("outer-4")}};
    return simulate(world, testing::convoy(sweep, 0.9)).objectives;
  }
};

TEST_P(Exp2, RushingTheInnerRingWinsTheFirstHalfTheOuterRingTheWholeEpisode) {
  ASSERT_EQ(GetParam().inner.size(), scenario().rovers.size());
  const Vector inner = rush_inner();
  const Vector outer = sweep_outer();
  std::cout << GetParam().file << ": inner " << inner.transpose() << ", outer " << outer.transpose()
            << "\n";
  EXPECT_GT(inner[0], outer[0]);
  EXPECT_GT(outer[1], inner[1]);
  // Nobody collects everything: 4 inner + 24 outer POIs.
  EXPECT_LT(std::max(inner[1], outer[1]), 4.0 + 24 * 3.0);
}

// No outer POI can be reached in the first half from any start, so the first half pays at most
// the inner ring's 4 points, which rushing the inner ring collects: the best first half there
// is, and it loses the whole episode to the outer sweep above.
TEST_P(Exp2, TheOuterRingIsOutOfReachInTheFirstHalfAndRushingTheInnerRingTakesItAll) {
  const std::size_t first_half_moves = scenario().objectives[0].last_step + 1;
  double inner_total = 0.0;
  for (const Poi& poi : scenario().pois) {
    if (poi.name.starts_with("inner")) {
      EXPECT_EQ(poi.coupling, 1u) << poi.name;
      inner_total += poi.reward;
      continue;
    }
    EXPECT_EQ(poi.coupling, scenario().rovers.size()) << poi.name;
    for (const RoverSpec& rover : scenario().rovers)
      EXPECT_GE(std::sqrt(squared_norm(poi.location - rover.start)) - poi.radius,
                first_half_moves * rover.max_step)
          << poi.name;
  }
  EXPECT_EQ(rush_inner()[0], inner_total);
}

INSTANTIATE_TEST_SUITE_P(
    TeamSize, Exp2,
    ::testing::Values(TemporalCase{"exp2-temporal.yaml",
                                   {{"inner-0", "inner-1"}, {"inner-3", "inner-2"}}},
                      TemporalCase{"exp2-temporal-3rovers.yaml",
                                   {{"inner-0", "inner-1"}, {"inner-2"}, {"inner-3"}}},
                      TemporalCase{"exp2-temporal-4rovers.yaml",
                                   {{"inner-3"}, {"inner-1"}, {"inner-2"}, {"inner-0"}}}),
    [](const auto& info) { return file_stem(info.param.file); });

}  // namespace
}  // namespace moshape::rover
