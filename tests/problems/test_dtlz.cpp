#include <moshape/problems/dtlz.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <moshape/core/errors.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/problem.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;

static_assert(ProblemType<DtlzProblem>);

// Position variables first, then every distance variable set to `tail`.
Vector point(const DtlzProblem& problem, std::initializer_list<double> head, double tail) {
  Vector x = Vector::Constant(static_cast<Eigen::Index>(problem.variables()), tail);
  Eigen::Index i = 0;
  for (const double value : head)
    x[i++] = value;
  return x;
}

TEST(Dtlz, StandardVariableCounts) {
  EXPECT_EQ(DtlzProblem(1, 3).variables(), 7u);
  EXPECT_EQ(DtlzProblem(2, 3).variables(), 12u);
  EXPECT_EQ(DtlzProblem(6, 5).variables(), 14u);
  EXPECT_EQ(DtlzProblem(7, 3).variables(), 22u);
  EXPECT_EQ(DtlzProblem(2, 4, 6).variables(), 6u);
  const Problem problem = DtlzProblem(3, 4);
  EXPECT_EQ(problem.name(), "dtlz3");
  EXPECT_EQ(problem.objective_names().back(), "f4");
  EXPECT_EQ(problem.dimension(), 13);
}

TEST(Dtlz, RejectsBadArgumentsNamingFieldValueAndRule) {
  try {
    DtlzProblem(8, 3);
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(), "dtlz: number = 8 is invalid; expected 1 to 7");
  }
  try {
    DtlzProblem(2, 1);
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(), "dtlz2: objectives = 1 is invalid; expected a number >= 2");
  }
  try {
    DtlzProblem(2, 3, 2);
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "dtlz2: variables = 2 is invalid; expected 0 (standard) or a number >= "
                 "objectives (3)");
  }
}

TEST(Dtlz, KnownValuesAtHandComputedPoints) {
  const double r = std::sqrt(0.5);
  const DtlzProblem dtlz1(1, 3);
  // Distance variables at 0.5 give g = 100 (5 + sum(0 - cos 0)) = 0.
  const Vector f1 = dtlz1.objectives(point(dtlz1, {0.5, 0.5}, 0.5));
  EXPECT_NEAR(f1[0], 0.125, 1e-12);
  EXPECT_NEAR(f1[1], 0.125, 1e-12);
  EXPECT_NEAR(f1[2], 0.25, 1e-12);

  const DtlzProblem dtlz2(2, 3);
  const Vector f2 = dtlz2.objectives(point(dtlz2, {0.5, 0.5}, 0.5));
  EXPECT_NEAR(f2[0], 0.5, 1e-15);
  EXPECT_NEAR(f2[1], 0.5, 1e-15);
  EXPECT_NEAR(f2[2], r, 1e-15);
  // Distance variables at 1: g = 10 * 0.25, radius 3.5.
  EXPECT_NEAR(dtlz2.objectives(point(dtlz2, {0.5, 0.5}, 1.0))[2], 3.5 * r, 1e-12);

  const DtlzProblem dtlz3(3, 3);
  EXPECT_NEAR(dtlz3.objectives(point(dtlz3, {0.5, 0.5}, 0.5))[2], r, 1e-12);

  const DtlzProblem dtlz4(4, 3);
  const Vector f4 = dtlz4.objectives(point(dtlz4, {0.5, 0.5}, 0.5));
  EXPECT_NEAR(f4[0], 1.0, 1e-15);  // 0.5^100 pi/2 is a zero angle in practice
  EXPECT_NEAR(f4[2], 0.0, 1e-15);

  for (const int number : {5, 6}) {
    const DtlzProblem dtlz(number, 3);
    const Vector f = dtlz.objectives(point(dtlz, {0.0, 0.3}, number == 5 ? 0.5 : 0.0));
    EXPECT_NEAR(f[0], r, 1e-15) << number;  // g = 0 makes theta_2 = pi/4 whatever x_2
    EXPECT_NEAR(f[1], r, 1e-15) << number;
    EXPECT_NEAR(f[2], 0.0, 1e-15) << number;
  }
  const DtlzProblem dtlz6(6, 3);
  EXPECT_NEAR(dtlz6.objectives(point(dtlz6, {1.0, 0.0}, 1.0))[2], 11.0, 1e-12);  // g = k = 10

  const DtlzProblem dtlz7(7, 3);
  EXPECT_NEAR(dtlz7.objectives(point(dtlz7, {0.0, 0.0}, 0.0))[2], 6.0, 1e-12);
  // t (1 + sin 3 pi t) = 1 at t = 1: h = 3 - 2 * 1/2.
  EXPECT_NEAR(dtlz7.objectives(point(dtlz7, {1.0, 1.0}, 0.0))[2], 4.0, 1e-12);
  // g = 1 + 9 when every distance variable is 1: h = 3, f3 = 11 * 3.
  EXPECT_NEAR(dtlz7.objectives(point(dtlz7, {0.0, 0.0}, 1.0))[2], 33.0, 1e-12);
}

TEST(Dtlz, Dtlz1FrontIsTheHalfSimplexLattice) {
  const ObjectiveMatrix front = DtlzProblem(1, 3).pareto_front(100);
  EXPECT_EQ(front.rows(), 91);  // 12 divisions: C(14, 2) = 91 <= 100 < C(15, 2)
  for (Eigen::Index i = 0; i < front.rows(); ++i) {
    EXPECT_NEAR(front.row(i).sum(), 0.5, 1e-14);
    EXPECT_GE(front.row(i).minCoeff(), 0.0);
  }
  EXPECT_EQ(DtlzProblem(1, 2).pareto_front(100).rows(), 100);
}

TEST(Dtlz, SphereFrontsHaveUnitNorm) {
  for (const int number : {2, 3, 4}) {
    const ObjectiveMatrix front = DtlzProblem(number, 3).pareto_front(100);
    ASSERT_EQ(front.rows(), 91);
    for (Eigen::Index i = 0; i < front.rows(); ++i)
      EXPECT_NEAR(front.row(i).norm(), 1.0, 1e-14);
  }
  const ObjectiveMatrix five = DtlzProblem(2, 5).pareto_front(200);
  EXPECT_EQ(five.rows(), 126);  // 5 divisions: C(9, 4) = 126 <= 200 < C(10, 4) = 210
  EXPECT_EQ(non_dominated_indices(five).size(), 126u);
}

TEST(Dtlz, DegenerateFrontsAreTheCurveAndReachable) {
  for (const int number : {5, 6}) {
    const DtlzProblem problem(number, 4);
    const ObjectiveMatrix front = problem.pareto_front(50);
    ASSERT_EQ(front.rows(), 50);
    for (Eigen::Index i = 0; i < front.rows(); ++i) {
      EXPECT_NEAR(front.row(i).norm(), 1.0, 1e-14);
      const double x1 = static_cast<double>(i) / 49.0;
      const Vector f = problem.objectives(point(problem, {x1, 0.9, 0.1}, number == 5 ? 0.5 : 0.0));
      EXPECT_NEAR((f - front.row(i).transpose()).norm(), 0.0, 1e-14);
    }
  }
}

TEST(Dtlz, Dtlz7FrontIsReachableDisconnectedAndNonDominated) {
  const DtlzProblem problem(7, 3);
  const ObjectiveMatrix front = problem.pareto_front(400);
  EXPECT_EQ(front.rows(), 400);  // 20 values per axis
  EXPECT_EQ(non_dominated_indices(front).size(), 400u);
  for (Eigen::Index i = 0; i < front.rows(); ++i) {
    const Vector f = problem.objectives(point(problem, {front(i, 0), front(i, 1)}, 0.0));
    EXPECT_NEAR(f[2], front(i, 2), 1e-12);
    // Each coordinate lies in [0, 0.2514] or [0.6316, 0.8594] (Huband et al. 2006).
    for (const Eigen::Index c : {0, 1}) {
      const double t = front(i, c);
      EXPECT_TRUE(t <= 0.25142 || (t >= 0.63159 && t <= 0.85941)) << t;
    }
  }
}

TEST(Dtlz, ReferencePoints) {
  EXPECT_EQ(DtlzProblem(1, 3).reference_point(), Vector::Constant(3, 0.55));
  EXPECT_EQ(DtlzProblem(2, 4).reference_point(), Vector::Constant(4, 1.1));
  const Vector dtlz5 = DtlzProblem(5, 3).reference_point();
  EXPECT_NEAR(dtlz5[0], 1.1 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(dtlz5[2], 1.1, 1e-12);
  const Vector dtlz7 = DtlzProblem(7, 3).reference_point();
  EXPECT_NEAR(dtlz7[0], 1.1 * 0.85940, 1e-4);
  // max of t (1 + sin 3 pi t) on the front: 1.6930 at t = 0.8594 (min f3 = 2.614).
  EXPECT_NEAR(dtlz7[2], 6.0 + 0.1 * 2.0 * 1.6930, 1e-3);
}

}  // namespace
}  // namespace moshape
