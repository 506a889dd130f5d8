// Attainment surfaces and EAF differences of hand-made runs, against values worked by hand.
#include <moshape/statistics/eaf.hpp>

#include <gtest/gtest.h>

#include <vector>

#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

ObjectiveMatrix points(std::initializer_list<std::pair<double, double>> list) {
  ObjectiveMatrix m(static_cast<Eigen::Index>(list.size()), 2);
  Eigen::Index i = 0;
  for (const auto& [x, y] : list) {
    m(i, 0) = x;
    m(i, 1) = y;
    ++i;
  }
  return m;
}

// Three runs of two points each:
//   run 0: (1, 4) (3, 2)    run 1: (2, 3) (4, 1)    run 2: (1, 5) (5, 1)
const std::vector<ObjectiveMatrix> three_runs = {points({{1, 4}, {3, 2}}), points({{2, 3}, {4, 1}}),
                                                 points({{1, 5}, {5, 1}})};

TEST(AttainmentSurface, BestMedianAndWorstOfThreeRuns) {
  // Sweeping x: the lowest y of each run so far is, after x = 1: (4, -, 5); x = 2: (4, 3, 5);
  // x = 3: (2, 3, 5); x = 4: (2, 1, 5); x = 5: (2, 1, 1). The k-th smallest per step, kept
  // when it falls, gives the corners.
  EXPECT_EQ(attainment_surface(three_runs, 1), points({{1, 4}, {2, 3}, {3, 2}, {4, 1}}));
  EXPECT_EQ(attainment_surface(three_runs, 2), points({{1, 5}, {2, 4}, {3, 3}, {4, 2}, {5, 1}}));
  EXPECT_EQ(attainment_surface(three_runs, 3), points({{2, 5}, {5, 2}}));
  EXPECT_EQ(median_level(3), 2u);
  EXPECT_EQ(median_level(10), 5u);
  EXPECT_EQ(median_level(1), 1u);
}

TEST(AttainmentSurface, CornersAreAttainedExactlyByTheLevel) {
  // (2, 4): run 0 by (1, 4), run 1 by (2, 3), not run 2: 2 of 3.
  EXPECT_DOUBLE_EQ(attained_fraction(three_runs, 2, 4), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(attained_fraction(three_runs, 2, 5), 1.0);
  EXPECT_DOUBLE_EQ(attained_fraction(three_runs, 0.5, 9), 0.0);
}

TEST(AttainmentSurface, DominatedAndDuplicatePointsChangeNothing) {
  std::vector<ObjectiveMatrix> runs = three_runs;
  runs[0] = points({{1, 4}, {3, 2}, {3, 3}, {1, 4}});
  EXPECT_EQ(attainment_surface(runs, 2), attainment_surface(three_runs, 2));
}

TEST(AttainmentSurface, RefusesBadLevelsAndShapes) {
  try {
    attainment_surface(three_runs, 4);
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "attainment_surface: level = 4 is invalid; expected 1 to the number of runs (3)");
  }
  try {
    attainment_surface({ObjectiveMatrix::Zero(2, 3)}, 1);
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(
        error.what(),
        "attainment_surface: columns of run 0 = 3 is invalid; expected 2 (two objectives)");
  }
}

TEST(EafDifference, OneRunAgainstOneRun) {
  // A = {(1, 4), (3, 2)}, B = {(2, 3), (4, 1)}, box up to (6, 6). Rows of y:
  //   [1, 2): A attains nothing, B from x = 4:      [4, 6) x [1, 2) = -1
  //   [2, 3): A from x = 3, B from 4:               [3, 4) x [2, 3) = +1
  //   [3, 4): A from 3, B from 2:                   [2, 3) x [3, 4) = -1
  //   [4, 6): A from 1, B from 2:                   [1, 2) x [4, 6) = +1
  Vector upper(2);
  upper << 6, 6;
  const std::vector<EafRectangle> cells =
      eaf_difference({points({{1, 4}, {3, 2}})}, {points({{2, 3}, {4, 1}})}, upper);
  ASSERT_EQ(cells.size(), 4u);
  const double expected[4][5] = {
      {4, 1, 6, 2, -1}, {3, 2, 4, 3, 1}, {2, 3, 3, 4, -1}, {1, 4, 2, 6, 1}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(cells[i].x_lower, expected[i][0]) << i;
    EXPECT_EQ(cells[i].y_lower, expected[i][1]) << i;
    EXPECT_EQ(cells[i].x_upper, expected[i][2]) << i;
    EXPECT_EQ(cells[i].y_upper, expected[i][3]) << i;
    EXPECT_EQ(cells[i].difference, expected[i][4]) << i;
  }
}

TEST(EafDifference, RowsWithTheSameCellsMerge) {
  // A = {(1, 1)} attains the whole box, B = {(3, 2)} from (3, 2): +1 on [1, 6) x [1, 2) and on
  // [1, 3) x [2, 6).
  Vector upper(2);
  upper << 6, 6;
  const std::vector<EafRectangle> cells =
      eaf_difference({points({{1, 1}})}, {points({{3, 2}})}, upper);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0].x_upper, 6.0);
  EXPECT_EQ(cells[0].y_upper, 2.0);
  EXPECT_EQ(cells[1].x_lower, 1.0);
  EXPECT_EQ(cells[1].x_upper, 3.0);
  EXPECT_EQ(cells[1].y_lower, 2.0);
  EXPECT_EQ(cells[1].y_upper, 6.0);
  // The same runs on both sides: no difference anywhere.
  EXPECT_TRUE(eaf_difference(three_runs, three_runs, upper).empty());
}

TEST(EafDifference, AgreesWithTheAttainedFractionsEverywhere) {
  // Three runs against two; every cell's centre and a grid of points outside the cells.
  const std::vector<ObjectiveMatrix> b = {points({{2, 2}, {0.5, 6}}), points({{3, 1.5}})};
  Vector upper(2);
  upper << 7, 7;
  const std::vector<EafRectangle> cells = eaf_difference(three_runs, b, upper);
  for (double x = 0.25; x < 7; x += 0.5) {
    for (double y = 0.25; y < 7; y += 0.5) {
      double expected = attained_fraction(three_runs, x, y) - attained_fraction(b, x, y);
      double found = 0.0;
      for (const EafRectangle& c : cells) {
        if (c.x_lower <= x && x < c.x_upper && c.y_lower <= y && y < c.y_upper)
          found += c.difference;
      }
      EXPECT_NEAR(found, expected, 1e-15) << x << ", " << y;
    }
  }
}

TEST(EafDifference, PointsOutsideTheBoxAreIgnoredAndEmptySetsRefused) {
  Vector upper(2);
  upper << 2, 2;
  EXPECT_TRUE(eaf_difference({points({{3, 1}})}, {points({{1, 3}})}, upper).empty());
  try {
    eaf_difference({}, three_runs, upper);
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(), "eaf_difference: runs of A = 0 is invalid; expected at least 1");
  }
}

}  // namespace
}  // namespace moshape
