// prune_by_crowding and nsga2_survivors with Nsga2Survival::pruning_crowding.
#include <moshape/algorithms/nsga2.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <moshape/core/errors.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/random.hpp>

namespace moshape {
namespace {

using ::testing::ElementsAre;

std::vector<std::size_t> all_of(const ObjectiveMatrix& points) {
  std::vector<std::size_t> indices(static_cast<std::size_t>(points.rows()));
  std::iota(indices.begin(), indices.end(), std::size_t{0});
  return indices;
}

// The definition, directly: recompute crowding_distance() of the remaining members after every
// removal and remove the smallest (ties: the later one in `remaining`).
std::vector<std::size_t> naive_pruning(const ObjectiveMatrix& points,
                                       std::vector<std::size_t> remaining, std::size_t keep) {
  while (remaining.size() > keep) {
    const std::vector<double> distance = crowding_distance(points, remaining);
    std::size_t victim = 0;
    for (std::size_t i = 1; i < distance.size(); ++i) {
      if (distance[i] <= distance[victim]) victim = i;
    }
    remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(victim));
  }
  std::sort(remaining.begin(), remaining.end());
  return remaining;
}

// Random points; with levels > 0 every coordinate is one of `levels` values, so ties abound.
ObjectiveMatrix random_points(Eigen::Index n, Eigen::Index m, int levels, std::uint64_t seed) {
  Engine engine = make_engine(seed);
  ObjectiveMatrix points(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) {
      points(i, j) =
          levels > 0
              ? static_cast<double>(uniform_index(engine, static_cast<std::uint64_t>(levels)))
              : uniform01(engine);
    }
  }
  return points;
}

// Six members of the linear front (x, 10 - x): every crowding distance is (x_next - x_prev) / 5.
ObjectiveMatrix linear_front() {
  ObjectiveMatrix points(6, 2);
  points << 0, 10,  // boundary
      1, 9,         // distance 2 / 5
      2, 8,         // 3 / 5
      4, 6,         // 5 / 5
      7, 3,         // 6 / 5
      10, 0;        // boundary
  return points;
}

TEST(PruningCrowding, HandExampleWherePruningAndOneShotDiffer) {
  const ObjectiveMatrix points = linear_front();
  // One shot: the three smallest distances (x = 1, 2, 4) go at once, leaving x = 0, 7, 10.
  EXPECT_THAT(nsga2_survivors(points, 3, Nsga2Survival::crowding), ElementsAre(0, 4, 5));
  // Pruning: x = 1 goes (2/5); x = 2 now spans 0..4 (4/5) and goes; then x = 4 spans 0..7
  // (7/5) and x = 7 spans 4..10 (6/5), so x = 7 goes, leaving x = 0, 4, 10: gaps 4 and 6
  // instead of 7 and 3.
  EXPECT_THAT(prune_by_crowding(points, all_of(points), 3), ElementsAre(0, 3, 5));
  EXPECT_THAT(nsga2_survivors(points, 3, Nsga2Survival::pruning_crowding), ElementsAre(0, 3, 5));
  // Removing a single member, the two agree.
  EXPECT_THAT(nsga2_survivors(points, 5, Nsga2Survival::pruning_crowding),
              ElementsAre(0, 2, 3, 4, 5));
  EXPECT_EQ(nsga2_survivors(points, 5, Nsga2Survival::pruning_crowding),
            nsga2_survivors(points, 5, Nsga2Survival::crowding));
}

TEST(PruningCrowding, WholeFrontsFirstThenPruningOfTheNextFront) {
  ObjectiveMatrix points(9, 2);
  points.topRows(6) = linear_front().array() + 1.0;  // front 1
  points.row(6) << 0, 20;                            // front 0
  points.row(7) << 20, 0;                            // front 0
  points.row(8) << 30, 30;                           // front 2
  EXPECT_THAT(nsga2_survivors(points, 5, Nsga2Survival::pruning_crowding),
              ElementsAre(0, 3, 5, 6, 7));
  EXPECT_THAT(nsga2_survivors(points, 5, Nsga2Survival::crowding), ElementsAre(0, 4, 5, 6, 7));
  EXPECT_THAT(nsga2_survivors(points, 8, Nsga2Survival::pruning_crowding),
              ElementsAre(0, 1, 2, 3, 4, 5, 6, 7));
  EXPECT_EQ(nsga2_survivors(points, 9, Nsga2Survival::pruning_crowding).size(), 9u);
}

TEST(PruningCrowding, KeepsExactlyTheRequestedNumberOfFrontMembers) {
  const ObjectiveMatrix points = random_points(40, 3, 0, 7);
  const std::vector<std::size_t> front = {3, 5, 8, 13, 21, 22, 30, 34, 39};
  for (std::size_t keep = 0; keep <= front.size() + 2; ++keep) {
    const std::vector<std::size_t> kept = prune_by_crowding(points, front, keep);
    EXPECT_EQ(kept.size(), std::min(keep, front.size()));
    EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
    EXPECT_TRUE(std::includes(front.begin(), front.end(), kept.begin(), kept.end()));
  }
  EXPECT_TRUE(prune_by_crowding(points, {}, 3).empty());
}

TEST(PruningCrowding, BoundaryMembersStayWhileFiniteOnesAreLeft) {
  for (const Eigen::Index m : {2, 3, 4}) {
    const ObjectiveMatrix points = random_points(60, m, 0, 11 + static_cast<std::uint64_t>(m));
    const std::vector<std::size_t> front = non_dominated_sort(points)[0];
    const std::vector<double> distance = crowding_distance(points, front);
    std::vector<std::size_t> boundary;
    for (std::size_t i = 0; i < front.size(); ++i) {
      if (std::isinf(distance[i])) boundary.push_back(front[i]);
    }
    ASSERT_LT(boundary.size(), front.size()) << "m=" << m;
    for (std::size_t keep = boundary.size(); keep < front.size(); ++keep) {
      const std::vector<std::size_t> kept = prune_by_crowding(points, front, keep);
      EXPECT_TRUE(std::includes(kept.begin(), kept.end(), boundary.begin(), boundary.end()))
          << "m=" << m << " keep=" << keep;
    }
    // Fewer places than boundary members: the survivors are boundary members.
    const std::vector<std::size_t> few = prune_by_crowding(points, front, boundary.size() - 1);
    EXPECT_TRUE(std::includes(boundary.begin(), boundary.end(), few.begin(), few.end()));
  }
}

TEST(PruningCrowding, MatchesRecomputingEveryDistanceAfterEachRemoval) {
  // Exact agreement (ties included) shows the neighbour-only updates give crowding_distance()
  // of the remaining members bit for bit, also when boundary members have to go.
  // Small sets of many objectives are mostly boundary members, some tied at an extreme.
  std::uint64_t seed = 100;
  for (const Eigen::Index n : {5, 8, 12, 30}) {
    for (const Eigen::Index m : {1, 2, 3, 5}) {
      for (const int levels : {2, 3, 6, 0}) {
        for (int repeat = 0; repeat < 10; ++repeat) {
          const ObjectiveMatrix points = random_points(n, m, levels, ++seed);
          const std::vector<std::size_t> fronts[] = {all_of(points), non_dominated_sort(points)[0]};
          for (const std::vector<std::size_t>& front : fronts) {
            for (std::size_t keep = 0; keep <= front.size(); ++keep) {
              ASSERT_EQ(prune_by_crowding(points, front, keep), naive_pruning(points, front, keep))
                  << "n=" << n << " m=" << m << " levels=" << levels << " seed=" << seed
                  << " members=" << front.size() << " keep=" << keep;
            }
          }
        }
      }
    }
  }
}

TEST(PruningCrowding, OneRemovalIsTheOneShotChoice) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const ObjectiveMatrix all = random_points(50, 2 + static_cast<Eigen::Index>(seed % 2), 0, seed);
    const std::vector<std::size_t> front = non_dominated_sort(all)[0];
    ObjectiveMatrix points(static_cast<Eigen::Index>(front.size()), all.cols());
    for (std::size_t i = 0; i < front.size(); ++i)
      points.row(static_cast<Eigen::Index>(i)) = all.row(static_cast<Eigen::Index>(front[i]));
    const std::size_t keep = front.size() - 1;
    EXPECT_EQ(nsga2_survivors(points, keep, Nsga2Survival::pruning_crowding),
              nsga2_survivors(points, keep, Nsga2Survival::crowding))
        << "seed " << seed;
  }
}

TEST(PruningCrowding, TiesAreBrokenByPositionWithoutRandomness) {
  // All members equal: every distance is 0 (then infinite for the last two), so the later
  // members go first.
  const ObjectiveMatrix same = ObjectiveMatrix::Zero(8, 2);
  EXPECT_THAT(prune_by_crowding(same, all_of(same), 3), ElementsAre(0, 1, 2));
  EXPECT_THAT(prune_by_crowding(same, all_of(same), 1), ElementsAre(0));
  const ObjectiveMatrix points = random_points(80, 2, 5, 3);
  const std::vector<std::size_t> front = all_of(points);
  EXPECT_EQ(prune_by_crowding(points, front, 20), prune_by_crowding(points, front, 20));
}

TEST(PruningCrowding, RejectsIndicesOutOfRange) {
  EXPECT_THAT(
      [] {
        prune_by_crowding(ObjectiveMatrix::Zero(3, 2), {0, 7}, 1);
      },
      ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("front[1] = 7")));
}

}  // namespace
}  // namespace moshape
