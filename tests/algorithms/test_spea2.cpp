#include <moshape/algorithms/spea2.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include <moshape/core/errors.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/problems/zdt.hpp>
#include <moshape/shaping/registry.hpp>

#include "algorithms/test_support.hpp"

namespace moshape {
namespace {

using ::testing::ElementsAre;
using testing_support::identical;
using testing_support::IdentityShaper;
using testing_support::ObserverLog;
using testing_support::PoisonedShaper;

RunLimits zdt_limits(std::size_t generations) {
  RunLimits limits{.generations = generations};
  limits.reference_point = Vector::Constant(2, 1.1);
  return limits;
}

// Points (t, 6 - t) on a line, so distances are sqrt(2) |t_i - t_j|.
ObjectiveMatrix on_a_line(std::initializer_list<double> ts) {
  ObjectiveMatrix points(static_cast<Eigen::Index>(ts.size()), 2);
  Eigen::Index row = 0;
  for (const double t : ts) {
    points(row, 0) = t;
    points(row, 1) = 6.0 - t;
    ++row;
  }
  return points;
}

TEST(Spea2, FitnessOnAHandWorkedExample) {
  ObjectiveMatrix points(5, 2);
  points << 1, 1,  // A: dominates B and C, strength 2
      2, 2,        // B: dominated by A, dominates C: strength 1, raw fitness 2
      3, 3,        // C: dominated by A and B: raw fitness 2 + 1
      0, 4,        // D: non-dominated
      4, 0;        // E: non-dominated
  const std::vector<double> fitness = spea2_fitness(points, 1);
  // Density 1 / (sigma^1 + 2): A, B, C have a neighbour at sqrt(2); D and E nearest B at sqrt(8).
  const double near = 1.0 / (std::sqrt(2.0) + 2.0);
  const double far = 1.0 / (std::sqrt(8.0) + 2.0);
  EXPECT_NEAR(fitness[0], near, 1e-12);
  EXPECT_NEAR(fitness[1], 2.0 + near, 1e-12);
  EXPECT_NEAR(fitness[2], 3.0 + near, 1e-12);
  EXPECT_NEAR(fitness[3], far, 1e-12);
  EXPECT_NEAR(fitness[4], far, 1e-12);
  // k = 2: D's second nearest is A or C at sqrt(10).
  EXPECT_NEAR(spea2_fitness(points, 2)[3], 1.0 / (std::sqrt(10.0) + 2.0), 1e-12);
}

TEST(Spea2, TruncationRemovesByLexicographicNearestNeighbourDistances) {
  // t = 0, 1, 1.5, 3, 6. Sorted distance lists (in units of sqrt 2):
  //   0: 1 1.5 3 6 | 1: 0.5 1 2 5 | 1.5: 0.5 1.5 1.5 4.5 | 3: 1.5 2 3 3 | 6: 3 4.5 5 6
  // 1 and 1.5 share the smallest distance; 1's second distance (1) is smaller: remove t = 1.
  // Then 0: 1.5 3 6 | 1.5: 1.5 1.5 4.5 | 3: 1.5 3 3 | 6: 3 4.5 6 -> remove t = 1.5.
  const ObjectiveMatrix points = on_a_line({0.0, 1.0, 1.5, 3.0, 6.0});
  EXPECT_THAT(spea2_truncate(points, {0, 1, 2, 3, 4}, 4), ElementsAre(0, 2, 3, 4));
  EXPECT_THAT(spea2_truncate(points, {0, 1, 2, 3, 4}, 3), ElementsAre(0, 3, 4));
  // Then 0: 3 6 | 3: 3 3 | 6: 3 6 -> remove t = 3; the boundaries survive.
  EXPECT_THAT(spea2_truncate(points, {4, 3, 2, 1, 0}, 2), ElementsAre(0, 4));
  // Distances count only among the candidates: 1: 0.5 5 | 1.5: 0.5 4.5 | 6: 4.5 5, so this time
  // t = 1.5 goes (its second neighbour, t = 6, is nearer).
  EXPECT_THAT(spea2_truncate(points, {1, 2, 4}, 2), ElementsAre(1, 4));
  EXPECT_THAT(spea2_truncate(points, {1, 3}, 5), ElementsAre(1, 3));
}

TEST(Spea2, TruncationRemovesDuplicatesFirst) {
  const ObjectiveMatrix points = on_a_line({0.0, 2.0, 2.0, 4.0});
  EXPECT_THAT(spea2_truncate(points, {0, 1, 2, 3}, 3), ElementsAre(0, 2, 3));
}

TEST(Spea2, EnvironmentalSelectionFillsUpByFitnessOrTruncates) {
  ObjectiveMatrix points(5, 2);
  points << 1, 1, 2, 2, 3, 3, 0, 4, 4, 0;
  const std::vector<double> fitness = spea2_fitness(points, 1);
  // Three non-dominated (A, D, E); a fourth slot goes to the best dominated one (B).
  EXPECT_THAT(spea2_environmental_selection(points, fitness, 4), ElementsAre(0, 1, 3, 4));
  EXPECT_THAT(spea2_environmental_selection(points, fitness, 3), ElementsAre(0, 3, 4));
  // Too many non-dominated: A (sqrt 10 from D and E) goes, D and E are sqrt 32 apart.
  EXPECT_THAT(spea2_environmental_selection(points, fitness, 2), ElementsAre(3, 4));
  EXPECT_THAT(spea2_environmental_selection(points, fitness, 9), ElementsAre(0, 1, 2, 3, 4));
}

TEST(Spea2, ObserverSeesTheArchiveEveryGeneration) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  IdentityShaper shaper;
  ObserverLog log;
  const RunResult result = Spea2(Spea2Settings{.population = 20, .archive = 10})
                               .run(problem, shaper, zdt_limits(6), 1, log.observer());
  ASSERT_EQ(log.rows.size(), 7u);
  for (std::size_t g = 0; g < log.rows.size(); ++g) {
    EXPECT_EQ(log.rows[g].generation, g);
    EXPECT_EQ(log.rows[g].evaluations, 20 * (g + 1));
    EXPECT_LE(log.rows[g].front_size, 10u);
  }
  EXPECT_EQ(result.genomes.size(), 10u);
  EXPECT_EQ(result.evaluations, 140u);
  EXPECT_EQ(result.generations, 6u);
  EXPECT_EQ(problem.evaluate(result.genomes[3]).objectives, result.objectives.row(3).transpose());
}

TEST(Spea2, SameSeedSameResultAndLog) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt3);
  const Spea2 algorithm(Spea2Settings{.population = 30});
  IdentityShaper shaper;
  ObserverLog first, second, other;
  const RunResult a = algorithm.run(problem, shaper, zdt_limits(20), 9, first.observer());
  const RunResult b = algorithm.run(problem, shaper, zdt_limits(20), 9, second.observer());
  const RunResult c = algorithm.run(problem, shaper, zdt_limits(20), 10, other.observer());
  EXPECT_TRUE(identical(a, b));
  EXPECT_EQ(first.rows, second.rows);
  EXPECT_FALSE(identical(a, c));
}

TEST(Spea2, OneAndTwoThreadsGiveIdenticalRuns) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt2);
  IdentityShaper shaper;
  ObserverLog one_log, two_log;
  const RunResult one = Spea2(Spea2Settings{.population = 30, .threads = 1})
                            .run(problem, shaper, zdt_limits(15), 4, one_log.observer());
  const RunResult two = Spea2(Spea2Settings{.population = 30, .threads = 2})
                            .run(problem, shaper, zdt_limits(15), 4, two_log.observer());
  EXPECT_TRUE(identical(one, two));
  EXPECT_EQ(one_log.rows, two_log.rows);
}

TEST(Spea2, ResultsAreTheSameOnAnySharedExecutor) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt2);
  IdentityShaper shaper;
  const RunResult own =
      Spea2(Spea2Settings{.population = 30}).run(problem, shaper, zdt_limits(10), 4);
  for (const std::size_t threads : {2, 3}) {
    Spea2Settings settings{.population = 30};
    settings.executor = std::make_shared<const Executor>(threads);
    EXPECT_TRUE(identical(own, Spea2(settings).run(problem, shaper, zdt_limits(10), 4)))
        << threads << " threads";
  }
}

TEST(Spea2, OneStatefulShaperServesManyRunsUnchanged) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  const ShaperRegistry registry = builtin_shaper_registry();
  const std::unique_ptr<Shaper> shaper = registry.make("novelty-bonus:k=3,weight=0.5,archive=20");
  const Spea2 algorithm(Spea2Settings{.population = 12});
  const RunResult first = algorithm.run(problem, *shaper, zdt_limits(8), 4);
  EXPECT_TRUE(identical(first, algorithm.run(problem, *shaper, zdt_limits(8), 4)));
  const std::unique_ptr<Shaper> fresh = registry.make("novelty-bonus:k=3,weight=0.5,archive=20");
  EXPECT_TRUE(identical(first, algorithm.run(problem, *fresh, zdt_limits(8), 4)));
}

TEST(Spea2, NonFiniteSelectionObjectivesAreRefusedByPlace) {
  // Generation 2 shapes the 12 offspring and the archive of 12.
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(
      [&] {
        Spea2(Spea2Settings{.population = 12})
            .run(problem, PoisonedShaper(2, 20, 1, inf), zdt_limits(4), 1);
      },
      ::testing::ThrowsMessage<InvalidArgument>(
          "shaper 'poisoned': generation 2, individual 20, selection objective 1 = inf; "
          "expected finite values"));
}

TEST(Spea2, EvaluationBudgetAndArgumentErrors) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  IdentityShaper shaper;
  const Spea2 algorithm(Spea2Settings{.population = 10});
  EXPECT_EQ(algorithm.run(problem, shaper, {.evaluations = 35}, 1, {}).evaluations, 30u);
  try {
    algorithm.run(problem, shaper, {.evaluations = 9}, 1, {});
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "spea2: evaluations = 9 is invalid; expected at least the initial population "
                 "(10)");
  }
}

TEST(Spea2, ConvergesOnZdt1) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  IdentityShaper shaper;
  ObserverLog log;
  const RunResult result = Spea2().run(problem, shaper, zdt_limits(250), 1, log.observer());
  EXPECT_EQ(result.evaluations, 25100u);
  RecordProperty("hypervolume", std::to_string(log.rows.back().hypervolume));
  EXPECT_GT(log.rows.back().hypervolume, 0.86);
  EXPECT_EQ(log.rows.back().front_size, 100u);
}

}  // namespace
}  // namespace moshape
