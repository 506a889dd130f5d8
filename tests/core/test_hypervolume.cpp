#include <moshape/core/hypervolume.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/hypervolume_test_sets.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <moshape/core/benchmark_sets.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/random.hpp>

namespace moshape {
namespace {

TEST(Hypervolume, AViewOfPartOfABufferGivesTheValueOfTheSameRowsAsAMatrix) {
  Engine engine = make_engine(4);
  for (const Eigen::Index m : {2, 3, 4, 5}) {
    const ObjectiveMatrix all = sphere_front_sample(60, m, engine);
    const ObjectiveMatrix middle = all.middleRows(10, 30);
    const ObjectiveView view(all.data() + 10 * m, 30, m);  // rows 10..39, in place
    const Vector reference = Vector::Constant(m, 1.1);
    EXPECT_EQ(hypervolume(view, reference), hypervolume(middle, reference)) << m;
    EXPECT_EQ(hypervolume_contributions(view, reference),
              hypervolume_contributions(middle, reference));
  }
}

using ::testing::HasSubstr;
using Algo = HypervolumeAlgorithm;

ObjectiveMatrix matrix(std::initializer_list<std::initializer_list<double>> rows) {
  const auto n = static_cast<Eigen::Index>(rows.size());
  const auto m = n == 0 ? 0 : static_cast<Eigen::Index>(rows.begin()->size());
  ObjectiveMatrix result(n, m);
  Eigen::Index i = 0;
  for (const auto& row : rows) {
    Eigen::Index k = 0;
    for (double v : row)
      result(i, k++) = v;
    ++i;
  }
  return result;
}

Vector filled(Eigen::Index m, double value) {
  return Vector::Constant(m, value);
}

// Points on a coarse grid in [0, 1.2]: many ties, duplicates, dominated points and, against the
// reference 1 in every objective, points outside the box.
using testing_sets::grid_points;
using testing_sets::uniform_points;

// The fast algorithms that apply to m objectives (WFG and QHV apply to all).
std::vector<Algo> algorithms_for(Eigen::Index m) {
  std::vector<Algo> result = {Algo::automatic, Algo::wfg, Algo::qhv};
  if (m == 2) result.push_back(Algo::sweep_2d);
  if (m == 3) result.push_back(Algo::sweep_3d);
  if (m == 4) result.push_back(Algo::hv4d);
  return result;
}

void expect_close(double actual, double expected, double relative, const std::string& what) {
  EXPECT_NEAR(actual, expected, relative * std::max(1.0, std::abs(expected))) << what;
}

TEST(Hypervolume, EmptySetIsZeroForEveryAlgorithm) {
  for (Eigen::Index m = 1; m <= 6; ++m) {
    const ObjectiveMatrix none(0, m);
    for (Algo algorithm : algorithms_for(m)) {
      if (m == 1 && algorithm != Algo::automatic && algorithm != Algo::wfg &&
          algorithm != Algo::qhv)
        continue;
      EXPECT_EQ(hypervolume(none, filled(m, 1.0), algorithm), 0.0) << to_string(algorithm);
    }
    EXPECT_EQ(hypervolume(none, filled(m, 1.0), Algo::brute_force), 0.0);
  }
}

TEST(Hypervolume, OneObjectiveIsDistanceFromMinimumToReference) {
  EXPECT_DOUBLE_EQ(hypervolume(matrix({{3.0}, {1.5}, {2.0}}), filled(1, 4.0)), 2.5);
  EXPECT_EQ(hypervolume(matrix({{5.0}, {4.0}}), filled(1, 4.0)), 0.0);
  EXPECT_DOUBLE_EQ(hypervolume(matrix({{-1.0}}), filled(1, 1.0), Algo::brute_force), 2.0);
}

TEST(Hypervolume, HandComputedTwoDimensionalStaircase) {
  const ObjectiveMatrix points = matrix({{1, 3}, {2, 2}, {3, 1}});
  for (Algo algorithm : algorithms_for(2)) {
    EXPECT_DOUBLE_EQ(hypervolume(points, filled(2, 4.0), algorithm), 6.0) << to_string(algorithm);
  }
}

TEST(Hypervolume, HandComputedThreeAndFourDimensionalSets) {
  // Boxes of volume 4 and 2 overlapping in a unit cube.
  const ObjectiveMatrix three = matrix({{0, 0, 1}, {1, 1, 0}});
  for (Algo algorithm : algorithms_for(3)) {
    EXPECT_DOUBLE_EQ(hypervolume(three, filled(3, 2.0), algorithm), 5.0) << to_string(algorithm);
  }
  // Unit boxes of the 4 axis-shifted corners: each 1 x 2 x 2 x 2 = 8, pairwise overlaps of 4,
  // triple overlaps of 2, the quadruple one 1: 4*8 - 6*4 + 4*2 - 1 = 15.
  const ObjectiveMatrix four = matrix({{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}});
  for (Algo algorithm : algorithms_for(4)) {
    EXPECT_DOUBLE_EQ(hypervolume(four, filled(4, 2.0), algorithm), 15.0) << to_string(algorithm);
  }
  EXPECT_DOUBLE_EQ(hypervolume(matrix({{0, 0, 0, 0, 0}}), Vector::LinSpaced(5, 1, 5)), 120.0);
}

TEST(Hypervolume, PointsOutsideTheBoxContributeNothing) {
  // On the boundary (not strictly better) or beyond it in one objective.
  const ObjectiveMatrix points = matrix({{1, 0, 0}, {0, 2, 0}, {0, 0, 5}});
  for (Algo algorithm : algorithms_for(3)) {
    EXPECT_EQ(hypervolume(points, filled(3, 1.0), algorithm), 0.0) << to_string(algorithm);
  }
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(hypervolume(matrix({{inf, 0.0}, {0.5, 0.5}}), filled(2, 1.0)), 0.25);
}

TEST(Hypervolume, MatchesBruteForceOnSmallRandomSets) {
  Engine engine = make_engine(20240601);
  for (Eigen::Index m = 2; m <= 8; ++m) {
    const int trials = m <= 4 ? 40 : 12;
    for (int trial = 0; trial < trials; ++trial) {
      const auto n = static_cast<Eigen::Index>(1 + uniform_index(engine, m <= 5 ? 14 : 10));
      const ObjectiveMatrix points =
          trial % 2 == 0 ? grid_points(engine, n, m) : uniform_points(engine, n, m);
      const double expected = hypervolume(points, filled(m, 1.0), Algo::brute_force);
      for (Algo algorithm : algorithms_for(m)) {
        expect_close(hypervolume(points, filled(m, 1.0), algorithm), expected, 1e-12,
                     "m=" + std::to_string(m) + " trial=" + std::to_string(trial) + " " +
                         to_string(algorithm));
      }
    }
  }
}

TEST(Hypervolume, AddingDominatedOrDuplicatePointsChangesNothing) {
  Engine engine = make_engine(7);
  for (Eigen::Index m = 2; m <= 6; ++m) {
    const ObjectiveMatrix base = sphere_front_sample(30, m, engine);
    ObjectiveMatrix extended(base.rows() + 3, m);
    extended.topRows(base.rows()) = base;
    extended.row(base.rows()) = base.row(3);                                // duplicate
    extended.row(base.rows() + 1) = (base.row(5).array() + 0.01).matrix();  // dominated
    extended.row(base.rows() + 2) = base.row(7);                            // weakly
    extended(base.rows() + 2, 0) += 0.02;                                   // dominated
    for (Algo algorithm : algorithms_for(m)) {
      expect_close(hypervolume(extended, filled(m, 1.1), algorithm),
                   hypervolume(base, filled(m, 1.1), algorithm), 1e-13,
                   "m=" + std::to_string(m) + " " + to_string(algorithm));
    }
  }
}

TEST(Hypervolume, FastAlgorithmsAgreeWithWfgOnMediumSets) {
  Engine engine = make_engine(99);
  const std::vector<std::pair<Eigen::Index, Eigen::Index>> cases = {{2, 1000}, {3, 300}, {4, 200},
                                                                    {5, 200},  {6, 80},  {8, 40}};
  for (const auto& [m, n] : cases) {
    for (int kind = 0; kind < 3; ++kind) {
      const ObjectiveMatrix points = kind == 0   ? sphere_front_sample(n, m, engine)
                                     : kind == 1 ? uniform_points(engine, n, m)
                                                 : grid_points(engine, n, m);
      const Vector reference = filled(m, kind == 0 ? 1.1 : 1.0);
      const double wfg = hypervolume(points, reference, Algo::wfg);
      for (Algo algorithm : algorithms_for(m)) {
        expect_close(hypervolume(points, reference, algorithm), wfg, 1e-12,
                     "m=" + std::to_string(m) + " kind=" + std::to_string(kind) + " " +
                         to_string(algorithm));
      }
    }
  }
}

// Below 256 points the sweeps sort by a branch-free merge sort, keeping std::sort's order
// where coordinates tie: every size from 1 to 256 (odd and even numbers of merge passes), with
// distinct coordinates and with coordinates rounded onto a coarse grid, agrees with WFG.
TEST(Hypervolume, SetsOfEverySizeBelowTheRadixSortWithAndWithoutTiesAgreeWithWfg) {
  Engine engine = make_engine(256);
  for (Eigen::Index m = 2; m <= 4; ++m) {
    for (Eigen::Index n = 1; n <= 256; n += (n < 40 ? 1 : 23)) {
      for (const bool tied : {false, true}) {
        ObjectiveMatrix points = sphere_front_sample(n, m, engine);
        if (tied) points = (points.array() * 8.0).round() / 8.0;
        const double wfg = hypervolume(points, filled(m, 1.1), Algo::wfg);
        expect_close(
            hypervolume(points, filled(m, 1.1)), wfg, 1e-12,
            "m=" + std::to_string(m) + " n=" + std::to_string(n) + (tied ? " tied" : " distinct"));
      }
    }
  }
}

TEST(Hypervolume, FourDimensionalKernelHandlesHeavyTies) {
  // Coarse grids make many points equal in some of x, y, z: the staircase edge cases.
  Engine engine = make_engine(31);
  for (int trial = 0; trial < 40; ++trial) {
    const ObjectiveMatrix points = grid_points(engine, 80, 4);
    expect_close(hypervolume(points, filled(4, 1.0), Algo::hv4d),
                 hypervolume(points, filled(4, 1.0), Algo::wfg), 1e-12,
                 "trial=" + std::to_string(trial));
  }
}

TEST(Hypervolume, WfgLimitSetFilterHandlesTiesAndDuplicates) {
  // Coarse grids in 5 and 6 objectives: limit sets full of rows tied in their last coordinate,
  // equal rows and rows clipped to the new point in every coordinate but one (the cases the
  // fused limit-set filter treats specially), checked against inclusion-exclusion.
  Engine engine = make_engine(55);
  for (Eigen::Index m = 5; m <= 6; ++m) {
    for (int trial = 0; trial < 60; ++trial) {
      const auto n = static_cast<Eigen::Index>(8 + uniform_index(engine, 7));
      ObjectiveMatrix points = grid_points(engine, n, m);
      points.row(n - 1) = points.row(0);  // an exact duplicate
      const double expected = hypervolume(points, filled(m, 1.0), Algo::brute_force);
      expect_close(hypervolume(points, filled(m, 1.0), Algo::wfg), expected, 1e-12,
                   "m=" + std::to_string(m) + " trial=" + std::to_string(trial));
    }
  }
}

TEST(Hypervolume, WfgAndQhvMatchBruteForceOnSmallSetsWithTiesDuplicatesAndOutsidePoints) {
  // Sets (and so WFG limit sets) of four to seven rows take inclusion-exclusion over their
  // subsets, specialised per row length: 5 to 10 objectives, plus 17 (past the specialised
  // lengths and past the subset path's 16-value limit). Sets of 8 to 14 rows make QHV split
  // around pivots, through boxes whose points were clipped to several pivots (ties with the
  // pivot in the split objective go to no box). Grid points give ties, duplicates (of the
  // pivot too) and points on or outside the reference box.
  Engine engine = make_engine(4242);
  for (const Eigen::Index m : {5, 6, 7, 8, 9, 10, 17}) {
    for (int trial = 0; trial < 24; ++trial) {
      const auto n = static_cast<Eigen::Index>(4 + uniform_index(engine, m <= 8 ? 11 : 7));
      ObjectiveMatrix points =
          trial % 3 == 2 ? uniform_points(engine, n, m) : grid_points(engine, n, m);
      points.row(n - 1) = points.row(0);                       // an exact duplicate
      if (trial % 2 == 0) points.row(n - 2).setConstant(1.0);  // on the reference: outside
      const double expected = hypervolume(points, filled(m, 1.0), Algo::brute_force);
      for (const Algo algorithm : {Algo::wfg, Algo::qhv}) {
        expect_close(hypervolume(points, filled(m, 1.0), algorithm), expected, 1e-12,
                     "m=" + std::to_string(m) + " trial=" + std::to_string(trial) + " " +
                         to_string(algorithm));
      }
    }
  }
}

TEST(Hypervolume, QhvAgreesWithWfgOnFrontsOfFiveToTenObjectives) {
  // Sphere, linear and grid fronts in 5-10 objectives against the WFG recursion (an independent
  // algorithm), also after a larger call left deeper buffers behind.
  Engine engine = make_engine(1234);
  for (const Eigen::Index m : {5, 6, 7, 8, 10}) {
    const Eigen::Index n = m <= 6 ? 150 : 40;
    for (int kind = 0; kind < 3; ++kind) {
      ObjectiveMatrix points = kind == 0   ? sphere_front_sample(n, m, engine)
                               : kind == 1 ? uniform_points(engine, n, m)
                                           : grid_points(engine, n, m);
      if (kind == 1) {  // onto the simplex: a linear front
        for (Eigen::Index i = 0; i < n; ++i)
          points.row(i) /= points.row(i).sum();
      }
      const Vector reference = filled(m, 1.1);
      expect_close(hypervolume(points, reference, Algo::qhv),
                   hypervolume(points, reference, Algo::wfg), 1e-12,
                   "m=" + std::to_string(m) + " kind=" + std::to_string(kind));
    }
  }
}

// The volume of a 5-D set as slabs along the fifth objective, each the 4-D volume (by the
// HV4D+ kernel) of the points at or below the slab: independent of the WFG limit sets.
double five_d_by_slabs(const ObjectiveMatrix& points, const Vector& reference) {
  std::vector<double> levels;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (points(i, 4) < reference[4]) levels.push_back(points(i, 4));
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  levels.push_back(reference[4]);
  double volume = 0.0;
  for (std::size_t l = 0; l + 1 < levels.size(); ++l) {
    std::vector<Eigen::Index> below;
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      if (points(i, 4) <= levels[l]) below.push_back(i);
    }
    ObjectiveMatrix slab(static_cast<Eigen::Index>(below.size()), 4);
    for (std::size_t r = 0; r < below.size(); ++r)
      slab.row(static_cast<Eigen::Index>(r)) = points.row(below[r]).leftCols(4);
    volume += hypervolume(slab, reference.head(4), Algo::hv4d) * (levels[l + 1] - levels[l]);
  }
  return volume;
}

TEST(Hypervolume, FiveObjectiveSetsUseTheSmallFourDimensionalKernelExactly) {
  // Up to 20 points in 5 objectives against inclusion-exclusion, and 26 to 45 against 4-D
  // slabs: their 4-D limit sets straddle the size at which the WFG base case switches from the
  // small O(n^3) 4-D sweep to the HV4D+ kernel (kSmall4dMaxPoints = 32).
  Engine engine = make_engine(777);
  for (int trial = 0; trial < 24; ++trial) {
    const bool small = trial < 12;
    const auto n = static_cast<Eigen::Index>(small ? 14 + uniform_index(engine, 7)
                                                   : 26 + uniform_index(engine, 20));
    ObjectiveMatrix points =
        trial % 2 == 0 ? grid_points(engine, n, 5) : uniform_points(engine, n, 5);
    points.row(n - 1) = points.row(1);                           // an exact duplicate
    points.row(n - 2) = (points.row(2).array() + 0.2).matrix();  // dominated (or outside)
    points(n - 3, 4) = 1.0;                                      // on the reference: outside
    const double expected = small ? hypervolume(points, filled(5, 1.0), Algo::brute_force)
                                  : five_d_by_slabs(points, filled(5, 1.0));
    expect_close(hypervolume(points, filled(5, 1.0), Algo::wfg), expected, 1e-12,
                 "trial=" + std::to_string(trial));
  }
}

TEST(Hypervolume, FourDimensionalKernelHandlesLargeTiedSetsWithDuplicates) {
  // Hundreds of grid points (equal x, y or z values, runs of duplicates, points on and beyond
  // the reference): the vectorised scans skip pairs of entries and the front update drops
  // several points at once, before, after and around the insertion position.
  Engine engine = make_engine(77);
  for (int trial = 0; trial < 12; ++trial) {
    ObjectiveMatrix points =
        trial % 2 == 0 ? grid_points(engine, 400, 4) : uniform_points(engine, 400, 4);
    for (Eigen::Index i = 0; i < 40; ++i)
      points.row(399 - i) = points.row(i);  // exact duplicates
    const Vector reference = filled(4, 1.0);
    expect_close(hypervolume(points, reference, Algo::hv4d),
                 hypervolume(points, reference, Algo::wfg), 1e-12,
                 "trial=" + std::to_string(trial));
  }
}

TEST(Hypervolume, FiveObjectiveVolumeIsInvariantUnderObjectivePermutations) {
  // Each permutation gives the WFG sweep other slices, limit sets and 4-D kernel inputs: rows
  // equal to the new point in two of x, y, z (the constant-time test), ties and duplicates.
  Engine engine = make_engine(91);
  const std::vector<std::vector<Eigen::Index>> orders = {
      {0, 1, 2, 3, 4}, {4, 3, 2, 1, 0}, {2, 0, 4, 1, 3}, {1, 4, 0, 3, 2}};
  for (int kind = 0; kind < 3; ++kind) {
    ObjectiveMatrix points = kind == 0   ? sphere_front_sample(300, 5, engine)
                             : kind == 1 ? uniform_points(engine, 200, 5)
                                         : grid_points(engine, 200, 5);
    for (Eigen::Index i = 0; i < 10; ++i)
      points.row(points.rows() - 1 - i) = points.row(i);
    const Vector reference = filled(5, kind == 0 ? 1.1 : 1.0);
    double first = 0.0;
    for (std::size_t o = 0; o < orders.size(); ++o) {
      ObjectiveMatrix permuted(points.rows(), 5);
      for (Eigen::Index k = 0; k < 5; ++k)
        permuted.col(k) = points.col(orders[o][static_cast<std::size_t>(k)]);
      const double value = hypervolume(permuted, reference);
      if (o == 0) {
        first = value;
        EXPECT_GT(value, 0.0);
      } else {
        expect_close(value, first, 1e-12,
                     "kind=" + std::to_string(kind) + " order=" + std::to_string(o));
      }
    }
  }
}

TEST(Hypervolume, FiveObjectiveSlicesAgreeWithFourDimensionalKernel) {
  // With a constant fifth objective the 5-D volume is the 4-D one times its extent.
  Engine engine = make_engine(5);
  const ObjectiveMatrix four = sphere_front_sample(120, 4, engine);
  ObjectiveMatrix five(four.rows(), 5);
  five.leftCols(4) = four;
  five.col(4).setConstant(0.6);
  expect_close(hypervolume(five, filled(5, 1.1)),
               0.5 * hypervolume(four, filled(4, 1.1), Algo::hv4d), 1e-12, "5-D slab");
}

TEST(Hypervolume, FiveObjectiveVolumeEqualsFourDimensionalSlabs) {
  // Hundreds of points: the WFG top level's 4-D limit sets come from fronts of hundreds of rows,
  // filtered with the staircases of rows equal to the new point in one of x, y, z. Grid points
  // give ties, duplicates and points on or outside the box; uniform and sphere points large
  // fronts.
  Engine engine = make_engine(2026);
  for (int kind = 0; kind < 3; ++kind) {
    for (int trial = 0; trial < 3; ++trial) {
      ObjectiveMatrix points = kind == 0   ? sphere_front_sample(250, 5, engine)
                               : kind == 1 ? uniform_points(engine, 250, 5)
                                           : grid_points(engine, 250, 5);
      for (Eigen::Index i = 0; i < 20; ++i)
        points.row(points.rows() - 1 - i) = points.row(i);          // exact duplicates
      points.row(100) = (points.row(101).array() + 0.05).matrix();  // dominated
      const Vector reference = filled(5, kind == 0 ? 1.1 : 1.0);
      const double slabs = five_d_by_slabs(points, reference);
      for (const Algo algorithm : {Algo::wfg, Algo::qhv}) {
        expect_close(hypervolume(points, reference, algorithm), slabs, 1e-12,
                     "kind=" + std::to_string(kind) + " trial=" + std::to_string(trial) + " " +
                         to_string(algorithm));
      }
    }
  }
}

TEST(Hypervolume, SphereFrontSampleIsMutuallyNonDominatedOnTheUnitSphere) {
  Engine engine = make_engine(3);
  const ObjectiveMatrix points = sphere_front_sample(50, 4, engine);
  ASSERT_EQ(points.rows(), 50);
  ASSERT_EQ(points.cols(), 4);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    EXPECT_NEAR((1.0 - points.row(i).array()).matrix().norm(), 1.0, 1e-12);
    EXPECT_GE(points.row(i).minCoeff(), 0.0);
    EXPECT_LE(points.row(i).maxCoeff(), 1.0);
    for (Eigen::Index j = 0; j < points.rows(); ++j) {
      if (i == j) continue;
      EXPECT_FALSE((points.row(j).array() <= points.row(i).array()).all());
    }
  }
  Engine again = make_engine(3);
  EXPECT_EQ(sphere_front_sample(50, 4, again), points);
  EXPECT_THROW(sphere_front_sample(3, 0, engine), InvalidArgument);
}

TEST(Hypervolume, RejectsMismatchedReference) {
  try {
    hypervolume(matrix({{1, 2, 3}}), filled(2, 4.0));
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("reference point has 2 values"));
    EXPECT_THAT(error.what(), HasSubstr("3 objective columns"));
  }
}

TEST(Hypervolume, RejectsNaNAndNamesItsPlace) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    hypervolume(matrix({{1, 2}, {0.5, nan}}), filled(2, 4.0));
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("point 1, objective 1 is NaN"));
  }
  try {
    hypervolume(matrix({{1, 2}}), Vector::Constant(2, nan));
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("reference[0] is NaN"));
    EXPECT_THAT(error.what(), HasSubstr("must be finite"));
  }
}

TEST(Hypervolume, RejectsZeroColumnsAndWrongAlgorithmDimension) {
  try {
    hypervolume(ObjectiveMatrix(3, 0), Vector(0));
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("at least 1 objective column, got 0"));
  }
  try {
    hypervolume(matrix({{1, 2}}), filled(2, 4.0), Algo::hv4d);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("hv4d needs exactly 4 objectives, got 2"));
  }
  Engine engine = make_engine(1);
  try {
    hypervolume(uniform_points(engine, 40, 3), filled(3, 2.0), Algo::brute_force);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("at most 20 points"));
  }
}

TEST(Hypervolume, AlgorithmNames) {
  EXPECT_EQ(to_string(Algo::automatic), "automatic");
  EXPECT_EQ(to_string(Algo::sweep_3d), "sweep_3d");
  EXPECT_EQ(to_string(Algo::qhv), "qhv");
  EXPECT_EQ(to_string(Algo::brute_force), "brute_force");
}

}  // namespace
}  // namespace moshape
