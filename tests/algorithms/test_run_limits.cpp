#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/algorithms/nsga2.hpp>
#include <moshape/algorithms/spea2.hpp>
#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

TEST(RunLimits, NeedsAtLeastOneLimit) {
  EXPECT_EQ(RunLimits{}.validation_error(),
            "run limits: generations = 0 and evaluations = 0 is invalid; expected at least one "
            "of them > 0");
  EXPECT_EQ((RunLimits{.generations = 1}).validation_error(), "");
  EXPECT_EQ((RunLimits{.evaluations = 10}).validation_error(), "");
  EXPECT_THROW(RunLimits{}.validate(), InvalidArgument);
}

TEST(RunLimits, ReferencePointMustBeFinite) {
  RunLimits limits{.generations = 5};
  limits.reference_point = Vector::Constant(2, 1.1);
  limits.reference_point[1] = std::numeric_limits<double>::infinity();
  EXPECT_THAT(limits.validation_error(),
              ::testing::StartsWith("run limits: reference_point[1] = inf is invalid; expected a "
                                    "finite value"));
}

TEST(AlgorithmSettings, Nsga2PopulationMustBeAtLeastFour) {
  EXPECT_EQ((Nsga2Settings{.population = 2}).validation_error(),
            "nsga2: population = 2 is invalid; expected a number >= 4");
  EXPECT_EQ(Nsga2Settings{}.validation_error(), "");
  EXPECT_EQ((Nsga2Settings{.population = 75}).validation_error(), "");  // the paper's size
  try {
    Nsga2(Nsga2Settings{.population = 3});
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(), "nsga2: population = 3 is invalid; expected a number >= 4");
  }
}

TEST(AlgorithmSettings, Spea2PopulationMustBeAtLeastTwo) {
  EXPECT_EQ((Spea2Settings{.population = 1}).validation_error(),
            "spea2: population = 1 is invalid; expected a number >= 2");
  EXPECT_EQ((Spea2Settings{.population = 3}).validation_error(), "");
  EXPECT_EQ((Spea2Settings{.population = 30}).archive_size(), 30u);
  EXPECT_EQ((Spea2Settings{.population = 30, .archive = 10}).archive_size(), 10u);
  EXPECT_THROW(Spea2(Spea2Settings{.population = 0}), InvalidArgument);
}

TEST(AlgorithmSettings, DescriptionsNameEverySetting) {
  EXPECT_EQ(Nsga2().description(),
            "nsga2:population=100;crossover=sbx:probability=0.9,eta=20;mutation=polynomial:"
            "probability=1/n,eta=20");
  EXPECT_EQ(Spea2(Spea2Settings{.population = 40, .archive = 20, .variation = policy_variation()})
                .description(),
            "spea2:population=40,archive=20;crossover=none;mutation=policy:rate=0.75,scale=0.5");
}

}  // namespace
}  // namespace moshape
