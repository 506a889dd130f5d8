#include <moshape/problems/synthetic.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <moshape/core/errors.hpp>
#include <moshape/core/indicators.hpp>
#include <moshape/core/point_set.hpp>
#include <moshape/problems/dtlz.hpp>
#include <moshape/problems/zdt.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;

struct NotSynthetic {
  Bounds bounds() const { return {Vector::Zero(1), Vector::Ones(1)}; }
  std::vector<Sense> senses() const { return {Sense::minimise}; }
  Evaluation evaluate(const Vector& x) const { return {x, x.transpose()}; }
};

TEST(Synthetic, ListsEveryProblem) {
  EXPECT_THAT(synthetic_problem_names(),
              ::testing::ElementsAre("zdt1", "zdt2", "zdt3", "zdt4", "zdt6", "dtlz1", "dtlz2",
                                     "dtlz3", "dtlz4", "dtlz5", "dtlz6", "dtlz7"));
}

TEST(Synthetic, MakesEveryListedProblemWithStandardSizes) {
  for (const std::string& name : synthetic_problem_names()) {
    const Problem problem = make_synthetic_problem(name);
    EXPECT_EQ(problem.name(), name);
    EXPECT_TRUE(is_synthetic(problem));
    EXPECT_EQ(synthetic_reference_point(problem).size(),
              static_cast<Eigen::Index>(problem.objective_count()));
    EXPECT_EQ(synthetic_pareto_front(problem, 20).cols(),
              static_cast<Eigen::Index>(problem.objective_count()));
  }
  EXPECT_EQ(make_synthetic_problem("ZDT1").dimension(), 30);
  EXPECT_EQ(make_synthetic_problem("dtlz2").objective_count(), 3u);
  const Problem custom = make_synthetic_problem("dtlz2", {.objectives = 5, .variables = 8});
  EXPECT_EQ(custom.objective_count(), 5u);
  EXPECT_EQ(custom.dimension(), 8);
  EXPECT_EQ(make_synthetic_problem("zdt4", {.variables = 4}).dimension(), 4);
}

TEST(Synthetic, UnknownNameListsTheKnownOnes) {
  try {
    make_synthetic_problem("zdt5");
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "unknown synthetic problem 'zdt5'; known problems: zdt1, zdt2, zdt3, zdt4, "
                 "zdt6, dtlz1, dtlz2, dtlz3, dtlz4, dtlz5, dtlz6, dtlz7");
  }
}

TEST(Synthetic, ZdtWithOtherThanTwoObjectivesIsAnError) {
  try {
    make_synthetic_problem("zdt2", {.objectives = 3});
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "zdt2: objectives = 3 is invalid; expected 2 (ZDT problems have "
                 "exactly 2 objectives)");
  }
}

TEST(Synthetic, NonSyntheticProblemHasNoFront) {
  const Problem problem = NotSynthetic{};
  EXPECT_FALSE(is_synthetic(problem));
  EXPECT_THROW(
      {
        try {
          synthetic_pareto_front(problem, 10);
        } catch (const InvalidArgument& error) {
          EXPECT_THAT(error.what(), HasSubstr("'unnamed problem' is not a synthetic problem"));
          throw;
        }
      },
      InvalidArgument);
  EXPECT_THROW(synthetic_reference_point(problem), InvalidArgument);
}

TEST(Synthetic, TheTrueFrontSamplesAreTheCommittedOnes) {
  // problems/fronts/<name>.txt is the documented reference set of each problem's metrics.
  const std::string fronts = std::string(MOSHAPE_ROVER_SCENARIOS) + "/../../fronts/";
  for (const std::string& name : synthetic_problem_names()) {
    const Problem problem = make_synthetic_problem(name);
    const ObjectiveMatrix sample = true_front_sample(problem);
    std::ifstream in(fronts + name + ".txt");
    ASSERT_TRUE(in) << fronts + name + ".txt";
    const std::vector<PointSet> committed = read_point_sets(in, name + ".txt");
    ASSERT_EQ(committed.size(), 1u) << name;
    EXPECT_EQ(committed[0].points, sample) << name
                                           << ": the sampling changed; regenerate the file and "
                                              "say so in problems/fronts/README.md";
  }
  EXPECT_EQ(true_front_sample(make_synthetic_problem("zdt1")).rows(), 1000);
  EXPECT_EQ(true_front_sample(make_synthetic_problem("dtlz2")).rows(), 990);
}

TEST(Synthetic, DeclaresIgdIgdPlusAndEpsilonOfTheNonDominatedMembers) {
  const Problem problem = make_synthetic_problem("zdt1");
  const std::vector<ObjectiveMetric> metrics = true_front_metrics(problem);
  ASSERT_EQ(metrics.size(), 3u);
  EXPECT_EQ(metrics[0].spec.name, "igd");
  EXPECT_EQ(metrics[1].spec.name, "igd_plus");
  EXPECT_EQ(metrics[2].spec.name, "epsilon");
  for (const ObjectiveMetric& metric : metrics) {
    EXPECT_EQ(metric.spec.better, Better::lower);
    EXPECT_EQ(metric.spec.validation_error(), "");
  }
  EXPECT_THAT(metrics[0].spec.description, HasSubstr("the true front's 1000-point sample"));
  const ObjectiveMatrix front = true_front_sample(problem);
  // The front itself scores 0, and a dominated member changes nothing.
  ObjectiveMatrix population(3, 2);
  population << 0.0, 1.0, 1.0, 0.0, 2.0, 2.0;
  ObjectiveMatrix members(2, 2);
  members << 0.0, 1.0, 1.0, 0.0;
  EXPECT_DOUBLE_EQ(metrics[0].compute(front), 0.0);
  EXPECT_DOUBLE_EQ(metrics[1].compute(population), igd_plus(members, front));
  EXPECT_DOUBLE_EQ(metrics[2].compute(population), additive_epsilon(members, front));
  EXPECT_GT(metrics[0].compute(population), 0.0);
}

}  // namespace
}  // namespace moshape
