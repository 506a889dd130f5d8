#include <moshape/algorithms/nsga2.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <thread>

#include <moshape/core/errors.hpp>
#include <moshape/core/indicators.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/problems/dtlz.hpp>
#include <moshape/problems/zdt.hpp>
#include <moshape/shaping/registry.hpp>

#include "algorithms/test_support.hpp"

namespace moshape {
namespace {

using testing_support::identical;
using testing_support::IdentityShaper;
using testing_support::ObserverLog;
using testing_support::PoisonedShaper;
using testing_support::StalledZdt1;

RunLimits zdt_limits(std::size_t generations) {
  RunLimits limits{.generations = generations};
  limits.reference_point = Vector::Constant(2, 1.1);
  return limits;
}

TEST(Nsga2, CrowdedRankingAndSurvivorsOnAHandExample) {
  ObjectiveMatrix points(6, 2);
  points << 0, 3,  // front 0
      1, 2,        // front 0 (interior)
      3, 0,        // front 0
      1, 3,        // front 1
      2, 2,        // front 1
      4, 4;        // front 2
  const CrowdedRanking ranking = crowded_ranking(points);
  EXPECT_THAT(ranking.rank, ::testing::ElementsAre(0, 0, 0, 1, 1, 2));
  EXPECT_TRUE(std::isinf(ranking.crowding[0]));
  EXPECT_NEAR(ranking.crowding[1], 3.0 / 3.0 + 3.0 / 3.0, 1e-12);
  // Front 0 fits, one member of front 1 is needed: both are boundary (infinite) -> lower index.
  EXPECT_THAT(nsga2_survivors(points, 4), ::testing::ElementsAre(0, 1, 2, 3));
  EXPECT_THAT(nsga2_survivors(points, 2), ::testing::ElementsAre(0, 2));  // boundaries first
}

TEST(Nsga2, ObserverSeesEveryGenerationWithRawStatistics) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  IdentityShaper shaper;
  ObserverLog log;
  const RunResult result =
      Nsga2(Nsga2Settings{.population = 20}).run(problem, shaper, zdt_limits(5), 1, log.observer());
  ASSERT_EQ(log.rows.size(), 6u);
  for (std::size_t g = 0; g < log.rows.size(); ++g) {
    EXPECT_EQ(log.rows[g].generation, g);
    EXPECT_EQ(log.rows[g].evaluations, 20 * (g + 1));
    EXPECT_GE(log.rows[g].front_size, 1u);
    EXPECT_LE(log.rows[g].front_size, 20u);
  }
  EXPECT_EQ(result.generations, 5u);
  EXPECT_EQ(result.evaluations, 120u);
  ASSERT_EQ(result.genomes.size(), 20u);
  EXPECT_EQ(result.objectives.rows(), 20);
  EXPECT_EQ(result.behaviours.size(), 20u);
  EXPECT_EQ(problem.evaluate(result.genomes[7]).objectives, result.objectives.row(7).transpose());
  EXPECT_EQ(log.rows.back().front_size, non_dominated_indices(result.objectives).size());
}

TEST(Nsga2, SameSeedSameResultAndLogDifferentSeedDifferentResult) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt2);
  const Nsga2 algorithm(Nsga2Settings{.population = 24});
  IdentityShaper shaper;
  ObserverLog first, second, other;
  const RunResult a = algorithm.run(problem, shaper, zdt_limits(20), 42, first.observer());
  const RunResult b = algorithm.run(problem, shaper, zdt_limits(20), 42, second.observer());
  const RunResult c = algorithm.run(problem, shaper, zdt_limits(20), 43, other.observer());
  EXPECT_TRUE(identical(a, b));
  EXPECT_EQ(first.rows, second.rows);
  EXPECT_FALSE(identical(a, c));
  EXPECT_NE(first.rows, other.rows);
}

TEST(Nsga2, OddPopulationKeepsItsSizeEveryGeneration) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  IdentityShaper shaper;
  ObserverLog log;
  const RunResult result =
      Nsga2(Nsga2Settings{.population = 75}).run(problem, shaper, zdt_limits(6), 3, log.observer());
  EXPECT_EQ(result.genomes.size(), 75u);
  EXPECT_EQ(result.evaluations, 75u * 7u);
  EXPECT_EQ(log.rows.back().evaluations, 75u * 7u);
}

TEST(Nsga2, OneAndTwoThreadsGiveIdenticalRuns) {
  const Problem problem = DtlzProblem(2, 3);
  IdentityShaper shaper;
  ObserverLog one_log, two_log;
  RunLimits limits{.generations = 15};
  limits.reference_point = Vector::Constant(3, 1.1);
  const RunResult one = Nsga2(Nsga2Settings{.population = 40, .threads = 1})
                            .run(problem, shaper, limits, 5, one_log.observer());
  const RunResult two = Nsga2(Nsga2Settings{.population = 40, .threads = 2})
                            .run(problem, shaper, limits, 5, two_log.observer());
  EXPECT_TRUE(identical(one, two));
  EXPECT_EQ(one_log.rows, two_log.rows);
}

TEST(Nsga2, ResultsAreTheSameOnAnySharedExecutor) {
  const Problem problem = DtlzProblem(2, 3);
  IdentityShaper shaper;
  RunLimits limits{.generations = 10};
  limits.reference_point = Vector::Constant(3, 1.1);
  ObserverLog own_log;
  const RunResult own = Nsga2(Nsga2Settings{.population = 40, .threads = 1})
                            .run(problem, shaper, limits, 5, own_log.observer());
  for (const std::size_t threads : {1, 2, 3}) {
    Nsga2Settings settings{.population = 40};
    settings.executor = std::make_shared<const Executor>(threads);
    ObserverLog log;
    EXPECT_TRUE(identical(own, Nsga2(settings).run(problem, shaper, limits, 5, log.observer())))
        << threads << " threads";
    EXPECT_EQ(log.rows, own_log.rows);
  }
  // Two runs side by side on one 2-thread executor: each as if alone.
  Nsga2Settings settings{.population = 40};
  settings.executor = std::make_shared<const Executor>(2);
  const Nsga2 algorithm(settings);
  RunResult first, second;
  std::thread other([&] { first = algorithm.run(problem, shaper, limits, 5); });
  second = algorithm.run(problem, shaper, limits, 5);
  other.join();
  EXPECT_TRUE(identical(own, first));
  EXPECT_TRUE(identical(own, second));
}

TEST(Nsga2, OneStatefulShaperServesManyRunsUnchanged) {
  // A novelty archive grows as a run shapes; the run shapes with its own clone, so the second
  // run with the same shaper is the first one again, and a fresh shaper's.
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  const ShaperRegistry registry = builtin_shaper_registry();
  const std::unique_ptr<Shaper> shaper = registry.make("novelty-bonus:k=3,weight=0.5,archive=20");
  const Nsga2 algorithm(Nsga2Settings{.population = 12});
  const RunResult first = algorithm.run(problem, *shaper, zdt_limits(8), 4);
  const RunResult second = algorithm.run(problem, *shaper, zdt_limits(8), 4);
  EXPECT_TRUE(identical(first, second));
  const std::unique_ptr<Shaper> fresh = registry.make("novelty-bonus:k=3,weight=0.5,archive=20");
  EXPECT_TRUE(identical(first, algorithm.run(problem, *fresh, zdt_limits(8), 4)));
  // The archive matters: without it (archive=0) the run differs.
  const std::unique_ptr<Shaper> forgetful = registry.make("novelty-bonus:k=3,weight=0.5,archive=0");
  EXPECT_FALSE(identical(first, algorithm.run(problem, *forgetful, zdt_limits(8), 4)));
}

TEST(Nsga2, NonFiniteSelectionObjectivesAreRefusedByPlace) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  const Nsga2 algorithm(Nsga2Settings{.population = 8});
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT([&] { algorithm.run(problem, PoisonedShaper(3, 7, 1, inf), zdt_limits(5), 1); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  "shaper 'poisoned': generation 3, individual 7, selection objective 1 = inf; "
                  "expected finite values"));
  EXPECT_THAT([&] { algorithm.run(problem, PoisonedShaper(0, 2, 0, -inf), zdt_limits(5), 1); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  "shaper 'poisoned': generation 0, individual 2, selection objective 0 = -inf; "
                  "expected finite values"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { algorithm.run(problem, PoisonedShaper(1, 15, 1, nan), zdt_limits(5), 1); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  "shaper 'poisoned': generation 1, individual 15, selection objective 1 = nan; "
                  "expected finite values"));
}

TEST(Nsga2, EntropyObjectiveWithoutFloorOnAStalledBehaviourIsRefused) {
  // log(0): the entropy objective (column 2, maximised, so +inf when minimised) is infinite.
  const Problem problem{StalledZdt1{}};
  const std::unique_ptr<Shaper> shaper =
      builtin_shaper_registry().make("entropy-objective:floor=0");
  EXPECT_THAT(
      [&] { Nsga2(Nsga2Settings{.population = 8}).run(problem, *shaper, zdt_limits(2), 1); },
      ::testing::ThrowsMessage<InvalidArgument>(
          "shaper '" + shaper->spec() +
          "': generation 0, individual 0, selection objective 2 = inf; expected finite "
          "values"));
}

TEST(Nsga2, EvaluationBudgetStopsBeforeOverspending) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  IdentityShaper shaper;
  ObserverLog log;
  const RunResult result = Nsga2(Nsga2Settings{.population = 10})
                               .run(problem, shaper, {.evaluations = 95}, 3, log.observer());
  EXPECT_EQ(result.evaluations, 90u);  // 10 initial + 8 generations; a 9th would need 100
  EXPECT_EQ(result.generations, 8u);
  EXPECT_TRUE(std::isnan(log.rows.back().hypervolume));  // no reference point given
  // With both limits the first one reached wins.
  const RunResult both = Nsga2(Nsga2Settings{.population = 10})
                             .run(problem, shaper, {.generations = 3, .evaluations = 95}, 3, {});
  EXPECT_EQ(both.generations, 3u);
}

TEST(Nsga2, RunArgumentErrorsNameTheProblem) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  IdentityShaper shaper;
  const Nsga2 algorithm(Nsga2Settings{.population = 10});
  RunLimits limits{.generations = 2};
  limits.reference_point = Vector::Constant(3, 1.1);
  try {
    algorithm.run(problem, shaper, limits, 1, {});
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "nsga2: reference_point has 3 values; expected one per objective of 'zdt1' (2)");
  }
  try {
    algorithm.run(problem, shaper, {.evaluations = 5}, 1, {});
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "nsga2: evaluations = 5 is invalid; expected at least the initial population "
                 "(10)");
  }
  EXPECT_THROW(algorithm.run(problem, shaper, {}, 1, {}), InvalidArgument);
}

// Records what it is shown and returns the raw objectives with a chosen number of rows. A run
// shapes with its own clone, so the clones share one record.
class RecordingShaper final : public Shaper {
 public:
  struct Record {
    std::vector<Eigen::Index> rows;
    std::vector<std::size_t> behaviours;
    std::vector<std::size_t> generations;
    std::vector<double> progress;
  };
  explicit RecordingShaper(Eigen::Index drop_rows = 0) : drop_rows_(drop_rows) {}
  std::string spec() const override { return "recording"; }
  ObjectiveMatrix shape(const PopulationView& population) override {
    record->rows.push_back(population.raw.rows());
    record->behaviours.push_back(population.behaviours.size());
    record->generations.push_back(population.generation);
    record->progress.push_back(population.progress);
    return population.raw.topRows(population.raw.rows() - drop_rows_);
  }
  std::unique_ptr<Shaper> clone() const override {
    return std::make_unique<RecordingShaper>(*this);
  }
  std::shared_ptr<Record> record = std::make_shared<Record>();

 private:
  Eigen::Index drop_rows_;
};

TEST(Nsga2, ShaperSeesTheMergedPopulationEveryGeneration) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  RecordingShaper shaper;
  Nsga2(Nsga2Settings{.population = 8}).run(problem, shaper, {.generations = 4}, 1, {});
  EXPECT_THAT(shaper.record->rows, ::testing::ElementsAre(8, 16, 16, 16, 16));
  EXPECT_THAT(shaper.record->behaviours, ::testing::ElementsAre(8, 16, 16, 16, 16));
  EXPECT_THAT(shaper.record->generations, ::testing::ElementsAre(0, 1, 2, 3, 4));
  EXPECT_THAT(shaper.record->progress, ::testing::ElementsAre(0.0, 0.25, 0.5, 0.75, 1.0));
}

TEST(Nsga2, MisshapenShaperOutputIsAnErrorNamingTheShaper) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  RecordingShaper shaper(1);
  try {
    Nsga2(Nsga2Settings{.population = 8}).run(problem, shaper, {.generations = 4}, 1, {});
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(), "shaper 'recording': returned 7 rows for 8 individuals");
  }
}

// Selection maximises what it is shown: the raw front must move away from the optimum.
class NegatingShaper final : public Shaper {
 public:
  std::string spec() const override { return "negate"; }
  ObjectiveMatrix shape(const PopulationView& population) override { return -population.raw; }
  std::unique_ptr<Shaper> clone() const override { return std::make_unique<NegatingShaper>(); }
};

TEST(Nsga2, SelectionUsesShapedObjectivesAndStatisticsUseRawOnes) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  NegatingShaper negating;
  IdentityShaper identity;
  ObserverLog log;
  const Nsga2 algorithm(Nsga2Settings{.population = 20});
  const RunResult worse = algorithm.run(problem, negating, zdt_limits(30), 2, log.observer());
  const RunResult better = algorithm.run(problem, identity, zdt_limits(30), 2, {});
  EXPECT_GT(worse.objectives.col(1).mean(), 2.0 * better.objectives.col(1).mean());
  // Raw statistics: the log's front size is that of the raw objectives, not the shaped ones.
  EXPECT_EQ(log.rows.back().front_size, non_dominated_indices(worse.objectives).size());
}

TEST(Nsga2, ConvergesOnZdt1) {
  // Population 100, 250 generations (25 100 evaluations), as pagmo2's comparison run.
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  IdentityShaper shaper;
  ObserverLog log;
  const auto start = std::chrono::steady_clock::now();
  const RunResult result = Nsga2().run(problem, shaper, zdt_limits(250), 1, log.observer());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.evaluations, 25100u);
  EXPECT_GT(log.rows.back().hypervolume, 0.86);
  RecordProperty("hypervolume", std::to_string(log.rows.back().hypervolume));
  RecordProperty("seconds", std::to_string(seconds));
}

TEST(Nsga2, PruningCrowdingConvergesOnZdt1) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  IdentityShaper shaper;
  ObserverLog log;
  const Nsga2 algorithm(Nsga2Settings{.survival = Nsga2Survival::pruning_crowding});
  const RunResult result = algorithm.run(problem, shaper, zdt_limits(250), 1, log.observer());
  EXPECT_EQ(result.evaluations, 25100u);
  EXPECT_GT(log.rows.back().hypervolume, 0.86);
  RecordProperty("hypervolume", std::to_string(log.rows.back().hypervolume));
}

TEST(Nsga2, PruningCrowdingRunsAreReproducibleAndDifferFromCrowding) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  IdentityShaper shaper;
  const Nsga2 pruning(Nsga2Settings{.population = 24, .survival = Nsga2Survival::pruning_crowding});
  ObserverLog first, second;
  const RunResult a = pruning.run(problem, shaper, zdt_limits(30), 7, first.observer());
  const RunResult b = pruning.run(problem, shaper, zdt_limits(30), 7, second.observer());
  EXPECT_TRUE(identical(a, b));
  EXPECT_EQ(first.rows, second.rows);
  const RunResult crowding =
      Nsga2(Nsga2Settings{.population = 24}).run(problem, shaper, zdt_limits(30), 7, {});
  EXPECT_FALSE(identical(a, crowding));
}

TEST(Nsga2, DescriptionNamesSurvivalOnlyWhenNotTheDefault) {
  EXPECT_THAT(Nsga2(Nsga2Settings{.survival = Nsga2Survival::crowding}).description(),
              ::testing::StartsWith("nsga2:population=100;crossover="));
  EXPECT_THAT(Nsga2(Nsga2Settings{.survival = Nsga2Survival::pruning_crowding}).description(),
              ::testing::StartsWith("nsga2:population=100,survival=pruning-crowding;crossover="));
}

TEST(Nsga2, SurvivalNamesConvertBothWays) {
  EXPECT_THAT(nsga2_survival_names(), ::testing::ElementsAre("crowding", "pruning-crowding"));
  for (const std::string& name : nsga2_survival_names()) {
    ASSERT_TRUE(nsga2_survival_from_name(name).has_value()) << name;
    EXPECT_EQ(nsga2_survival_name(*nsga2_survival_from_name(name)), name);
  }
  EXPECT_FALSE(nsga2_survival_from_name("pruning_crowding").has_value());
  EXPECT_EQ((Nsga2Settings{.survival = static_cast<Nsga2Survival>(7)}).validation_error(),
            "nsga2: survival = 7 is invalid; expected crowding or pruning-crowding");
}

TEST(Nsga2, ConvergesOnDtlz2WithThreeObjectives) {
  // IGD against a 1000-point sample (Das-Dennis lattice on the sphere) below 0.08: NSGA-II's
  // 3-objective spread is uneven but every member is near the sphere.
  const DtlzProblem dtlz2(2, 3);
  const Problem problem = dtlz2;
  IdentityShaper shaper;
  const RunResult result =
      Nsga2(Nsga2Settings{.population = 100}).run(problem, shaper, {.generations = 250}, 1, {});
  const double distance = igd(result.objectives, dtlz2.pareto_front(1000));
  RecordProperty("igd", std::to_string(distance));
  EXPECT_LT(distance, 0.08);
}

// ZDT1 with objectives rounded to a grid of 0.25: many members share an objective vector, as the
// rover scenarios' integer rewards make them do.
struct CoarseZdt1 {
  ZdtProblem zdt{ZdtFunction::zdt1};
  Bounds bounds() const { return zdt.bounds(); }
  std::vector<Sense> senses() const { return zdt.senses(); }
  Evaluation evaluate(const Vector& x) const {
    Evaluation evaluation = zdt.evaluate(x);
    for (double& value : evaluation.objectives)
      value = std::round(value * 4.0) / 4.0;
    return evaluation;
  }
};

TEST(Nsga2Duplicates, DuplicateRowsAreTheLaterCopiesNaNEqualToNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ObjectiveMatrix points(7, 2);
  points << 1, 2,  //
      0, 3,        //
      1, 2,        // copy of 0
      nan, 1,      //
      0, 3,        // copy of 1
      nan, 1,      // copy of 3
      1, 2;        // copy of 0
  EXPECT_THAT(duplicate_rows(points), ::testing::ElementsAre(2, 4, 5, 6));
  EXPECT_TRUE(duplicate_rows(ObjectiveMatrix(0, 2)).empty());
  ObjectiveMatrix signed_zero(2, 1);
  signed_zero << 0.0, -0.0;  // equal numbers
  EXPECT_THAT(duplicate_rows(signed_zero), ::testing::ElementsAre(1));
}

TEST(Nsga2Duplicates, CopiesAreRankedAfterEveryDistinctMember) {
  // Minimised. Front 0: (0,3) and four copies of (3,0); front 1: (1,4), (3.5,1); front 2.
  ObjectiveMatrix points(8, 2);
  points << 3, 0,  // 0 front 0
      3, 0,        // 1 copy of 0
      0, 3,        // 2 front 0
      3, 0,        // 3 copy of 0
      3, 0,        // 4 copy of 0
      1, 4,        // 5 front 1
      3.5, 1,      // 6 front 1
      4, 4;        // 7 front 2
  // keep: front 0 (0, 1, 2, 3, 4) fits in 5 places whole, copies included.
  EXPECT_THAT(nsga2_survivors(points, 5), ::testing::ElementsAre(0, 1, 2, 3, 4));
  EXPECT_THAT(nsga2_survivors(points, 5, Nsga2Survival::crowding, Nsga2Duplicates::keep),
              ::testing::ElementsAre(0, 1, 2, 3, 4));
  // last: every distinct member (0, 2, 5, 6, 7) before any copy.
  EXPECT_THAT(nsga2_survivors(points, 5, Nsga2Survival::crowding, Nsga2Duplicates::last),
              ::testing::ElementsAre(0, 2, 5, 6, 7));
  // Fewer places: the distinct ones by rank, then crowding (5 and 6 are both boundary: lower
  // index); more places: one copy fills the last.
  EXPECT_THAT(nsga2_survivors(points, 3, Nsga2Survival::crowding, Nsga2Duplicates::last),
              ::testing::ElementsAre(0, 2, 5));
  const std::vector<std::size_t> six =
      nsga2_survivors(points, 6, Nsga2Survival::crowding, Nsga2Duplicates::last);
  ASSERT_EQ(six.size(), 6u);
  for (std::size_t member : {0, 2, 5, 6, 7})
    EXPECT_TRUE(std::count(six.begin(), six.end(), member)) << member;
  EXPECT_THAT(
      nsga2_survivors(points, 4, Nsga2Survival::pruning_crowding, Nsga2Duplicates::last).size(),
      4u);
  // Without copies, last is keep.
  ObjectiveMatrix distinct(4, 2);
  distinct << 0, 3, 1, 2, 3, 0, 2, 2;
  for (std::size_t count = 1; count <= 4; ++count) {
    EXPECT_EQ(nsga2_survivors(distinct, count, Nsga2Survival::crowding, Nsga2Duplicates::last),
              nsga2_survivors(distinct, count));
  }
}

TEST(Nsga2Duplicates, DefaultIsKeepAndLastRunsAreReproducibleAndDiffer) {
  EXPECT_EQ(Nsga2Settings{}.duplicates, Nsga2Duplicates::keep);
  const Problem problem{CoarseZdt1{}};
  IdentityShaper shaper;
  const Nsga2 by_default(Nsga2Settings{.population = 24});
  const Nsga2 keep(Nsga2Settings{.population = 24, .duplicates = Nsga2Duplicates::keep});
  const Nsga2 last(Nsga2Settings{.population = 24, .duplicates = Nsga2Duplicates::last});
  ObserverLog first, second;
  const RunResult d = by_default.run(problem, shaper, zdt_limits(30), 5, {});
  const RunResult k = keep.run(problem, shaper, zdt_limits(30), 5, {});
  const RunResult a = last.run(problem, shaper, zdt_limits(30), 5, first.observer());
  const RunResult b = last.run(problem, shaper, zdt_limits(30), 5, second.observer());
  EXPECT_TRUE(identical(d, k));
  EXPECT_TRUE(identical(a, b));
  EXPECT_EQ(first.rows, second.rows);
  EXPECT_FALSE(identical(a, k));
  // The final population of `last` holds fewer copies than that of `keep`.
  EXPECT_LT(duplicate_rows(a.objectives).size(), duplicate_rows(k.objectives).size());
}

TEST(Nsga2Duplicates, DescriptionNamesAndValidation) {
  EXPECT_THAT(Nsga2(Nsga2Settings{}).description(),
              ::testing::StartsWith("nsga2:population=100;crossover="));
  EXPECT_THAT(Nsga2(Nsga2Settings{.duplicates = Nsga2Duplicates::last}).description(),
              ::testing::StartsWith("nsga2:population=100,duplicates=last;crossover="));
  EXPECT_THAT(nsga2_duplicates_names(), ::testing::ElementsAre("keep", "last"));
  for (const std::string& name : nsga2_duplicates_names())
    EXPECT_EQ(nsga2_duplicates_name(*nsga2_duplicates_from_name(name)), name);
  EXPECT_FALSE(nsga2_duplicates_from_name("first").has_value());
  EXPECT_EQ((Nsga2Settings{.duplicates = static_cast<Nsga2Duplicates>(5)}).validation_error(),
            "nsga2: duplicates = 5 is invalid; expected keep or last");
}

}  // namespace
}  // namespace moshape

namespace moshape {
namespace {

// A problem that gives NaN is named as the culprit, not the shaping rule that meets it next.
TEST(Nsga2Evaluation, ANonFiniteObjectiveOfTheProblemIsTheProblemsFault) {
  struct Holes {
    Bounds bounds() const { return {Vector::Zero(2), Vector::Ones(2)}; }
    std::vector<Sense> senses() const { return {Sense::minimise, Sense::maximise}; }
    std::string name() const { return "holes"; }
    Evaluation evaluate(const Vector& x) const {
      Evaluation e{Vector(2), x.transpose()};
      e.objectives << x(0), x(1) > 0.9 ? std::numeric_limits<double>::quiet_NaN() : x(1);
      return e;
    }
  };
  const Problem problem = Holes{};
  const auto none = builtin_shaper_registry().make("none");
  RunLimits limits;
  limits.generations = 50;
  EXPECT_THAT(
      [&] { Nsga2(Nsga2Settings{.population = 20}).run(problem, *none, limits, 1); },
      ::testing::ThrowsMessage<InvalidArgument>(::testing::AllOf(
          ::testing::HasSubstr("problem 'holes': evaluation "),
          ::testing::HasSubstr("gave objective 2 (f2) = nan; expected finite objectives"))));
}

}  // namespace
}  // namespace moshape
