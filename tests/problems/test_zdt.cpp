#include <moshape/problems/zdt.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include <moshape/core/errors.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/problem.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;

static_assert(ProblemType<ZdtProblem>);

Vector point(std::size_t n, double first, double rest) {
  Vector x = Vector::Constant(static_cast<Eigen::Index>(n), rest);
  x[0] = first;
  return x;
}

TEST(Zdt, StandardShapesAndBounds) {
  EXPECT_EQ(ZdtProblem(ZdtFunction::zdt1).variables(), 30u);
  EXPECT_EQ(ZdtProblem(ZdtFunction::zdt3).variables(), 30u);
  EXPECT_EQ(ZdtProblem(ZdtFunction::zdt4).variables(), 10u);
  EXPECT_EQ(ZdtProblem(ZdtFunction::zdt6).variables(), 10u);
  EXPECT_EQ(ZdtProblem(ZdtFunction::zdt2, 5).variables(), 5u);
  const Bounds box = ZdtProblem(ZdtFunction::zdt4).bounds();
  EXPECT_EQ(box.lower[0], 0.0);
  EXPECT_EQ(box.upper[0], 1.0);
  EXPECT_EQ(box.lower[9], -5.0);
  EXPECT_EQ(box.upper[9], 5.0);
  const Problem problem = ZdtProblem(ZdtFunction::zdt6);
  EXPECT_EQ(problem.name(), "zdt6");
  EXPECT_EQ(problem.objective_count(), 2u);
  EXPECT_EQ(problem.senses()[1], Sense::minimise);
}

TEST(Zdt, RejectsTooFewVariablesNamingTheValue) {
  try {
    ZdtProblem(ZdtFunction::zdt1, 1);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "zdt1: variables = 1 is invalid; expected 0 (standard) or a number >= 2");
  }
}

TEST(Zdt, KnownValuesAtHandComputedPoints) {
  const ZdtProblem zdt1(ZdtFunction::zdt1);
  EXPECT_NEAR(zdt1.objectives(point(30, 0.25, 0.0))[1], 0.5, 1e-15);
  EXPECT_NEAR(zdt1.objectives(point(30, 0.25, 1.0))[1], 10.0 * (1.0 - std::sqrt(0.025)), 1e-12);
  EXPECT_NEAR(ZdtProblem(ZdtFunction::zdt2).objectives(point(30, 0.5, 0.0))[1], 0.75, 1e-15);
  // sin(2.5 pi) = 1: f2 = 1 - 0.5 - 0.25.
  EXPECT_NEAR(ZdtProblem(ZdtFunction::zdt3).objectives(point(30, 0.25, 0.0))[1], 0.25, 1e-15);
  const ZdtProblem zdt4(ZdtFunction::zdt4);
  EXPECT_NEAR(zdt4.objectives(point(10, 0.5, 0.0))[1], 1.0 - std::sqrt(0.5), 1e-12);
  // Each x_i = 1 adds 1 - 10 cos(4 pi) = -9 to 1 + 10 * 9: g = 10.
  EXPECT_NEAR(zdt4.objectives(point(10, 0.5, 1.0))[1], 10.0 * (1.0 - std::sqrt(0.05)), 1e-12);
  const ZdtProblem zdt6(ZdtFunction::zdt6);
  const Vector at_zero = zdt6.objectives(point(10, 0.0, 0.0));
  EXPECT_NEAR(at_zero[0], 1.0, 1e-15);
  EXPECT_NEAR(at_zero[1], 0.0, 1e-15);
  const double f1 = 1.0 - std::exp(-1.0 / 3.0);  // x1 = 1/12: sin(pi/2) = 1
  const Vector at_peak = zdt6.objectives(point(10, 1.0 / 12.0, 1.0));
  EXPECT_NEAR(at_peak[0], f1, 1e-12);
  EXPECT_NEAR(at_peak[1], 10.0 * (1.0 - (f1 / 10.0) * (f1 / 10.0)), 1e-12);
}

TEST(Zdt, BehaviourIsTheDecisionVectorAsOneRow) {
  const Vector x = point(30, 0.3, 0.2);
  const Evaluation evaluation = ZdtProblem(ZdtFunction::zdt1).evaluate(x);
  ASSERT_EQ(evaluation.behaviour.rows(), 1);
  ASSERT_EQ(evaluation.behaviour.cols(), 30);
  EXPECT_EQ(evaluation.behaviour(0, 0), 0.3);
  EXPECT_EQ(evaluation.behaviour(0, 29), 0.2);
}

TEST(Zdt, FrontsLieOnTheOptimalCurveAndAreNonDominated) {
  for (const auto function :
       {ZdtFunction::zdt1, ZdtFunction::zdt2, ZdtFunction::zdt3, ZdtFunction::zdt4}) {
    const ZdtProblem problem(function);
    const ObjectiveMatrix front = problem.pareto_front(200);
    ASSERT_EQ(front.rows(), 200) << to_string(function);
    EXPECT_EQ(non_dominated_indices(front).size(), 200u) << to_string(function);
    for (Eigen::Index i = 0; i < front.rows(); ++i) {
      // On the front x1 = f1 and every other variable is at its g = 1 optimum (0).
      const Vector f = problem.objectives(point(problem.variables(), front(i, 0), 0.0));
      EXPECT_NEAR(f[1], front(i, 1), 1e-12) << to_string(function) << " row " << i;
    }
  }
  const ObjectiveMatrix zdt1 = ZdtProblem(ZdtFunction::zdt1).pareto_front(11);
  EXPECT_EQ(zdt1(0, 0), 0.0);
  EXPECT_EQ(zdt1(0, 1), 1.0);
  EXPECT_EQ(zdt1(10, 0), 1.0);
  EXPECT_EQ(zdt1(10, 1), 0.0);
}

TEST(Zdt, Zdt3FrontIsDisconnectedWithKnownExtremes) {
  const ObjectiveMatrix front = ZdtProblem(ZdtFunction::zdt3).pareto_front(1000);
  EXPECT_NEAR(front.col(0).maxCoeff(), 0.8518, 1e-3);
  EXPECT_NEAR(front.col(1).minCoeff(), -0.7733, 1e-3);
  // No point in the gap between the first two segments (f1 in (0.0830, 0.1822)).
  for (Eigen::Index i = 0; i < front.rows(); ++i) {
    EXPECT_FALSE(front(i, 0) > 0.0831 && front(i, 0) < 0.1821) << front(i, 0);
  }
}

TEST(Zdt, Zdt6FrontStartsAtTheSmallestReachableF1) {
  const ZdtProblem zdt6(ZdtFunction::zdt6);
  const ObjectiveMatrix front = zdt6.pareto_front(50);
  EXPECT_NEAR(front(0, 0), 0.2807753191, 1e-9);
  EXPECT_NEAR(front(49, 0), 1.0, 1e-15);
  for (Eigen::Index i = 0; i < front.rows(); ++i) {
    EXPECT_NEAR(front(i, 1), 1.0 - front(i, 0) * front(i, 0), 1e-15);
  }
}

TEST(Zdt, ReferencePointsAreThePaddedNadir) {
  EXPECT_EQ(ZdtProblem(ZdtFunction::zdt1).reference_point(), Vector::Constant(2, 1.1));
  EXPECT_EQ(ZdtProblem(ZdtFunction::zdt2).reference_point(), Vector::Constant(2, 1.1));
  EXPECT_EQ(ZdtProblem(ZdtFunction::zdt4).reference_point(), Vector::Constant(2, 1.1));
  const Vector zdt6 = ZdtProblem(ZdtFunction::zdt6).reference_point();
  const double low = 0.2807753191;
  EXPECT_NEAR(zdt6[0], 1.0 + 0.1 * (1.0 - low), 1e-9);
  EXPECT_NEAR(zdt6[1], 1.1 * (1.0 - low * low), 1e-9);
  const Vector zdt3 = ZdtProblem(ZdtFunction::zdt3).reference_point();
  EXPECT_NEAR(zdt3[0], 1.1 * 0.851833, 1e-4);
  EXPECT_NEAR(zdt3[1], 1.0 + 0.1 * (1.0 + 0.773348), 1e-4);
}

}  // namespace
}  // namespace moshape
