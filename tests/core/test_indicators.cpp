#include <moshape/core/indicators.hpp>

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <moshape/core/errors.hpp>
#include <moshape/core/random.hpp>

namespace {

using moshape::ObjectiveMatrix;
using ::testing::HasSubstr;

ObjectiveMatrix random_set(Eigen::Index n, Eigen::Index m, std::uint64_t seed) {
  auto engine = moshape::make_engine(seed);
  ObjectiveMatrix points(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < m; ++j)
      points(i, j) = moshape::uniform01(engine);
  }
  return points;
}

// Reference {(0,1), (1,0)}; approximation {(0.5, 1.5), (2, 0)}.
struct HandExample : ::testing::Test {
  ObjectiveMatrix reference{{0.0, 1.0}, {1.0, 0.0}};
  ObjectiveMatrix approximation{{0.5, 1.5}, {2.0, 0.0}};
};

TEST_F(HandExample, Igd) {
  // (0,1): nearest (0.5,1.5) at sqrt(0.5); (1,0): nearest (2,0) at 1.
  EXPECT_DOUBLE_EQ(moshape::igd(approximation, reference), (std::sqrt(0.5) + 1.0) / 2.0);
}

TEST_F(HandExample, IgdPlus) {
  // d+((0,1), (0.5,1.5)) = ||(0.5, 0.5)||; d+((1,0), (2,0)) = ||(1, 0)|| = 1.
  EXPECT_DOUBLE_EQ(moshape::igd_plus(approximation, reference), (std::sqrt(0.5) + 1.0) / 2.0);
}

TEST_F(HandExample, AdditiveEpsilon) {
  // (0,1): min(max(0.5,0.5), max(2,-1)) = 0.5; (1,0): min(max(-0.5,1.5), max(1,0)) = 1.
  EXPECT_DOUBLE_EQ(moshape::additive_epsilon(approximation, reference), 1.0);
}

TEST(IgdPlus, IgnoresImprovementsThatIgdPenalises) {
  // A point better than the reference in one objective: IGD counts that distance, IGD+ not.
  const ObjectiveMatrix reference{{1.0, 1.0}};
  const ObjectiveMatrix approximation{{0.0, 1.0}};
  EXPECT_DOUBLE_EQ(moshape::igd(approximation, reference), 1.0);
  EXPECT_DOUBLE_EQ(moshape::igd_plus(approximation, reference), 0.0);
  EXPECT_DOUBLE_EQ(moshape::additive_epsilon(approximation, reference), 0.0);
}

TEST(Indicators, SetAgainstItselfIsZero) {
  for (const Eigen::Index m : {1, 2, 3, 5}) {
    const ObjectiveMatrix set = random_set(40, m, static_cast<std::uint64_t>(m));
    EXPECT_EQ(moshape::igd(set, set), 0.0);
    EXPECT_EQ(moshape::igd_plus(set, set), 0.0);
    EXPECT_EQ(moshape::additive_epsilon(set, set), 0.0);
  }
}

TEST(Indicators, TranslationByDeltaGivesEpsilonDelta) {
  const ObjectiveMatrix set = random_set(30, 3, 7);
  for (const double delta : {0.25, -0.125, 2.0}) {
    const ObjectiveMatrix shifted = set.array() + delta;
    EXPECT_NEAR(moshape::additive_epsilon(shifted, set), delta, 1e-12) << delta;
  }
}

TEST(Indicators, AddingPointsNeverWorsensTheIndicators) {
  const ObjectiveMatrix reference = random_set(50, 3, 11);
  const ObjectiveMatrix small = random_set(10, 3, 12);
  ObjectiveMatrix large(30, 3);
  large << small, random_set(20, 3, 13);
  EXPECT_LE(moshape::igd(large, reference), moshape::igd(small, reference));
  EXPECT_LE(moshape::igd_plus(large, reference), moshape::igd_plus(small, reference));
  EXPECT_LE(moshape::additive_epsilon(large, reference),
            moshape::additive_epsilon(small, reference));
}

TEST(Indicators, ValidationNamesTheArgument) {
  const ObjectiveMatrix three = ObjectiveMatrix::Zero(1, 3);
  const ObjectiveMatrix empty(0, 2);
  try {
    moshape::igd(ObjectiveMatrix::Zero(1, 2), three);
    FAIL();
  } catch (const moshape::InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("igd: approximation has 2 objectives but reference_set "
                                        "has 3; expected the same number of objectives"));
  }
  try {
    moshape::igd_plus(empty, ObjectiveMatrix::Zero(1, 2));
    FAIL();
  } catch (const moshape::InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("igd_plus: approximation is empty"));
  }
  try {
    moshape::additive_epsilon(ObjectiveMatrix::Zero(1, 2), empty);
    FAIL();
  } catch (const moshape::InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("additive_epsilon: reference_set is empty"));
  }
  ObjectiveMatrix with_nan = ObjectiveMatrix::Zero(2, 2);
  with_nan(1, 0) = std::numeric_limits<double>::quiet_NaN();
  try {
    moshape::igd(with_nan, ObjectiveMatrix::Zero(1, 2));
    FAIL();
  } catch (const moshape::InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("approximation(1, 0) is NaN"));
  }
}

}  // namespace
