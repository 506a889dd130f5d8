#include <moshape/core/pareto.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <moshape/core/errors.hpp>
#include <moshape/core/random.hpp>

namespace {

using moshape::ObjectiveMatrix;
using Fronts = std::vector<std::vector<std::size_t>>;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double inf = std::numeric_limits<double>::infinity();

// Values on a coarse grid so that ties and exact duplicates are frequent.
ObjectiveMatrix grid_points(Eigen::Index n, Eigen::Index m, int levels, std::uint64_t seed) {
  auto engine = moshape::make_engine(seed);
  ObjectiveMatrix points(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) {
      points(i, j) =
          static_cast<double>(moshape::uniform_index(engine, static_cast<std::uint64_t>(levels)));
    }
  }
  return points;
}

ObjectiveMatrix continuous_points(Eigen::Index n, Eigen::Index m, std::uint64_t seed) {
  auto engine = moshape::make_engine(seed);
  ObjectiveMatrix points(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < m; ++j)
      points(i, j) = moshape::uniform01(engine);
  }
  return points;
}

bool plain_dominates(const ObjectiveMatrix& p, Eigen::Index a, Eigen::Index b) {
  bool better = false;
  for (Eigen::Index j = 0; j < p.cols(); ++j) {
    if (p(a, j) > p(b, j)) return false;
    if (p(a, j) < p(b, j)) better = true;
  }
  return better;
}

// Peel fronts by definition: a front is every remaining point no remaining point dominates.
Fronts brute_force_fronts(const ObjectiveMatrix& points) {
  std::vector<bool> removed(static_cast<std::size_t>(points.rows()), false);
  Fronts fronts;
  std::size_t left = removed.size();
  while (left > 0) {
    std::vector<std::size_t> front;
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      if (removed[static_cast<std::size_t>(i)]) continue;
      bool dominated = false;
      for (Eigen::Index j = 0; j < points.rows() && !dominated; ++j) {
        dominated = !removed[static_cast<std::size_t>(j)] && plain_dominates(points, j, i);
      }
      if (!dominated) front.push_back(static_cast<std::size_t>(i));
    }
    for (const std::size_t i : front)
      removed[i] = true;
    left -= front.size();
    fronts.push_back(front);
  }
  return fronts;
}

// Deb 2002 written out, with the documented tie rule (stable order) and zero-range rule.
std::vector<double> brute_force_crowding(const ObjectiveMatrix& points,
                                         const std::vector<std::size_t>& front) {
  const std::size_t n = front.size();
  std::vector<double> distance(n, 0.0);
  if (n <= 2) return std::vector<double>(n, inf);
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return points(static_cast<Eigen::Index>(front[a]), j) <
             points(static_cast<Eigen::Index>(front[b]), j);
    });
    auto value = [&](std::size_t s) {
      return points(static_cast<Eigen::Index>(front[order[s]]), j);
    };
    const double range = value(n - 1) - value(0);
    if (range == 0.0) continue;
    distance[order[0]] = inf;
    distance[order[n - 1]] = inf;
    for (std::size_t s = 1; s + 1 < n; ++s) {
      distance[order[s]] += (value(s + 1) - value(s - 1)) / range;
    }
  }
  return distance;
}

TEST(Dominance, StrictAndWeak) {
  const double a[] = {1, 2};
  const double b[] = {1, 3};
  const double c[] = {0, 4};
  EXPECT_TRUE(moshape::dominates(a, b, 2));
  EXPECT_FALSE(moshape::dominates(b, a, 2));
  EXPECT_FALSE(moshape::dominates(a, a, 2));
  EXPECT_FALSE(moshape::dominates(a, c, 2));
  EXPECT_FALSE(moshape::dominates(c, a, 2));
}

TEST(NonDominatedSort, HandExampleWithTiesAndDuplicates) {
  ObjectiveMatrix points(7, 2);
  points << 1, 3,  //
      1, 2,        //
      2, 1,        //
      2, 1,        // duplicate of 2: same front
      3, 3,        //
      0, 5,        //
      2, 2;
  EXPECT_EQ(moshape::non_dominated_sort(points), (Fronts{{1, 2, 3, 5}, {0, 6}, {4}}));
  EXPECT_THAT(moshape::non_domination_ranks(points), ElementsAre(1, 0, 0, 0, 2, 0, 1));
  EXPECT_THAT(moshape::non_dominated_indices(points), ElementsAre(1, 2, 3, 5));
}

TEST(NonDominatedSort, EmptyAndSinglePoint) {
  EXPECT_TRUE(moshape::non_dominated_sort(ObjectiveMatrix(0, 3)).empty());
  EXPECT_TRUE(moshape::non_dominated_indices(ObjectiveMatrix(0, 2)).empty());
  EXPECT_EQ(moshape::non_dominated_sort(ObjectiveMatrix::Zero(1, 2)), (Fronts{{0}}));
  EXPECT_EQ(moshape::non_dominated_sort(ObjectiveMatrix::Zero(3, 4)), (Fronts{{0, 1, 2}}));
}

TEST(NonDominatedSort, MatchesBruteForceOnRandomSets) {
  std::uint64_t seed = 0;
  for (const Eigen::Index m : {1, 2, 3, 5}) {
    for (const Eigen::Index n : {1, 2, 10, 57, 300}) {
      for (const int levels : {3, 8, 0}) {
        const ObjectiveMatrix points =
            levels > 0 ? grid_points(n, m, levels, ++seed) : continuous_points(n, m, ++seed);
        const Fronts expected = brute_force_fronts(points);
        EXPECT_EQ(moshape::non_dominated_sort(points), expected)
            << "m=" << m << " n=" << n << " levels=" << levels;
        EXPECT_EQ(moshape::non_dominated_indices(points), expected.front());
        const auto ranks = moshape::non_domination_ranks(points);
        for (std::size_t f = 0; f < expected.size(); ++f) {
          for (const std::size_t i : expected[f])
            EXPECT_EQ(ranks[i], f);
        }
      }
    }
  }
}

TEST(NonDominatedSort, RejectsNaNNamingTheEntry) {
  ObjectiveMatrix points = ObjectiveMatrix::Zero(3, 2);
  points(2, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    moshape::non_dominated_sort(points);
    FAIL() << "expected InvalidArgument";
  } catch (const moshape::InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("points(2, 1) is NaN"));
  }
}

TEST(CrowdingDistance, HandExample) {
  ObjectiveMatrix points(4, 2);
  points << 0, 4,  //
      1, 2,        //
      3, 1,        //
      4, 0;
  const auto distance = moshape::crowding_distance(points, {0, 1, 2, 3});
  EXPECT_EQ(distance[0], inf);
  EXPECT_EQ(distance[3], inf);
  EXPECT_DOUBLE_EQ(distance[1], (3.0 - 0.0) / 4.0 + (4.0 - 1.0) / 4.0);
  EXPECT_DOUBLE_EQ(distance[2], (4.0 - 1.0) / 4.0 + (2.0 - 0.0) / 4.0);
}

TEST(CrowdingDistance, SmallFrontsAreInfiniteAndZeroRangesContributeNothing) {
  ObjectiveMatrix points(3, 2);
  points << 0, 5,  //
      1, 5,        //
      2, 5;
  EXPECT_THAT(moshape::crowding_distance(points, {0, 2}), ElementsAre(inf, inf));
  EXPECT_TRUE(moshape::crowding_distance(points, {}).empty());
  EXPECT_THAT(moshape::crowding_distance(points, {0, 1, 2}), ElementsAre(inf, 1.0, inf));
  EXPECT_THAT(moshape::crowding_distance(ObjectiveMatrix::Zero(4, 3), {0, 1, 2, 3}),
              ElementsAre(0.0, 0.0, 0.0, 0.0));
}

TEST(CrowdingDistance, MatchesBruteForceOnRandomFronts) {
  std::uint64_t seed = 100;
  for (const Eigen::Index m : {2, 3, 5}) {
    for (const int levels : {4, 0}) {
      const ObjectiveMatrix points =
          levels > 0 ? grid_points(200, m, levels, ++seed) : continuous_points(200, m, ++seed);
      for (const auto& front : moshape::non_dominated_sort(points)) {
        const auto expected = brute_force_crowding(points, front);
        const auto actual = moshape::crowding_distance(points, front);
        ASSERT_EQ(actual.size(), expected.size());
        for (std::size_t i = 0; i < actual.size(); ++i) {
          EXPECT_DOUBLE_EQ(actual[i], expected[i]) << "m=" << m << " member " << i;
        }
      }
    }
  }
}

TEST(CrowdingDistance, RejectsIndicesOutOfRange) {
  try {
    moshape::crowding_distance(ObjectiveMatrix::Zero(3, 2), {0, 7});
    FAIL() << "expected InvalidArgument";
  } catch (const moshape::InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("front[1] = 7"));
    EXPECT_THAT(error.what(), HasSubstr("points.rows() = 3"));
  }
}

}  // namespace

namespace {

TEST(DistinctNonDominated, OneMemberPerVectorWithItsCount) {
  ObjectiveMatrix points(6, 2);
  points << 1, 3,  //
      2, 2,        //
      1, 3,        //
      3, 3,        // dominated
      2, 2,        //
      1, 3;
  const moshape::DistinctFront distinct = moshape::distinct_non_dominated(points);
  EXPECT_THAT(distinct.members, ElementsAre(0u, 1u));
  EXPECT_THAT(distinct.counts, ElementsAre(3u, 2u));
  EXPECT_TRUE(moshape::distinct_non_dominated(ObjectiveMatrix(0, 2)).members.empty());
}

}  // namespace
