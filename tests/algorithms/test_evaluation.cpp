#include <moshape/algorithms/evaluation.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include <moshape/core/errors.hpp>
#include <moshape/core/random.hpp>
#include <moshape/problems/zdt.hpp>

namespace moshape {
namespace {

// Maximises its single objective, so evaluation must flip it; counts concurrent calls.
struct Maximising {
  std::atomic<int>* active;
  std::atomic<int>* peak;
  bool safe = true;
  Bounds bounds() const { return {Vector::Zero(2), Vector::Ones(2)}; }
  std::vector<Sense> senses() const { return {Sense::maximise, Sense::minimise}; }
  bool thread_safe() const { return safe; }
  Evaluation evaluate(const Vector& x) const {
    const int now = ++*active;
    int seen = peak->load();
    while (now > seen && !peak->compare_exchange_weak(seen, now)) {
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    --*active;
    Vector f(2);
    f << x.sum(), x[0];
    return {f, x.transpose()};
  }
};

std::vector<Vector> genomes(std::size_t count) {
  std::vector<Vector> result;
  for (std::size_t i = 0; i < count; ++i) {
    result.push_back(Vector::Constant(2, static_cast<double>(i) / static_cast<double>(count)));
  }
  return result;
}

// Records the size of every batch it is given; each result depends on its genome only.
struct RecordsBatches {
  std::shared_ptr<std::vector<std::size_t>> sizes = std::make_shared<std::vector<std::size_t>>();
  std::shared_ptr<std::mutex> lock = std::make_shared<std::mutex>();
  Bounds bounds() const { return {Vector::Zero(2), Vector::Ones(2)}; }
  std::vector<Sense> senses() const { return {Sense::minimise, Sense::minimise}; }
  Evaluation evaluate(const Vector& x) const { return {x, x.transpose()}; }
  std::size_t batch_size() const { return 4; }
  std::vector<Evaluation> evaluate_batch(std::span<const Vector> xs) const {
    {
      const std::lock_guard<std::mutex> guard(*lock);
      sizes->push_back(xs.size());
    }
    std::vector<Evaluation> results;
    for (const Vector& x : xs)
      results.push_back(evaluate(x));
    return results;
  }
};

TEST(PopulationEvaluator, EvaluatesInBlocksOfTheProblemsBatchSize) {
  for (const std::size_t threads : {1, 2}) {
    const RecordsBatches recorder;
    const Problem problem = recorder;
    const PopulationEvaluator evaluator(problem, threads);
    const EvaluatedPopulation population = evaluator.evaluate(genomes(10));
    std::vector<std::size_t> sizes = *recorder.sizes;
    std::sort(sizes.begin(), sizes.end());
    EXPECT_EQ(sizes, (std::vector<std::size_t>{2, 4, 4})) << threads << " threads";
    for (Eigen::Index i = 0; i < 10; ++i)
      EXPECT_DOUBLE_EQ(population.raw(i, 0), static_cast<double>(i) / 10.0);
  }
}

TEST(PopulationEvaluator, ConvertsToMinimisationAndKeepsOrder) {
  std::atomic<int> active{0}, peak{0};
  const Problem problem = Maximising{&active, &peak};
  const PopulationEvaluator evaluator(problem, 2);
  const EvaluatedPopulation population = evaluator.evaluate(genomes(8));
  ASSERT_EQ(population.raw.rows(), 8);
  ASSERT_EQ(population.behaviours.size(), 8u);
  for (Eigen::Index i = 0; i < 8; ++i) {
    const double value = static_cast<double>(i) / 8.0;
    EXPECT_EQ(population.raw(i, 0), -2.0 * value);  // maximised: negated
    EXPECT_EQ(population.raw(i, 1), value);
    EXPECT_EQ(population.behaviours[static_cast<std::size_t>(i)](0, 1), value);
  }
}

TEST(PopulationEvaluator, OneAndTwoThreadsGiveIdenticalResults) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt3);
  Engine engine = make_engine(4);
  std::vector<Vector> population(64, Vector(30));
  for (Vector& x : population) {
    for (Eigen::Index i = 0; i < 30; ++i)
      x[i] = uniform01(engine);
  }
  const EvaluatedPopulation one = PopulationEvaluator(problem, 1).evaluate(population);
  const EvaluatedPopulation two = PopulationEvaluator(problem, 2).evaluate(population);
  EXPECT_EQ(one.raw, two.raw);
  for (std::size_t i = 0; i < population.size(); ++i) {
    EXPECT_EQ(one.behaviours[i], two.behaviours[i]);
  }
}

TEST(PopulationEvaluator, ProblemThatIsNotThreadSafeIsEvaluatedSerially) {
  std::atomic<int> active{0}, peak{0};
  const Problem problem = Maximising{&active, &peak, false};
  const PopulationEvaluator evaluator(problem, 4);
  EXPECT_EQ(evaluator.threads(), 1u);
  evaluator.evaluate(genomes(16));
  EXPECT_EQ(peak.load(), 1);
}

TEST(PopulationEvaluator, EvaluatorsShareTheCallersExecutor) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt3, 2);
  auto executor = std::make_shared<const Executor>(3);
  const PopulationEvaluator first(problem, executor);
  const PopulationEvaluator second(problem, executor);
  EXPECT_EQ(first.threads(), 3u);
  EXPECT_EQ(executor.use_count(), 3);  // no arena of their own
  const std::vector<Vector> population = genomes(40);
  const EvaluatedPopulation alone = PopulationEvaluator(problem, 1).evaluate(population);
  EXPECT_EQ(first.evaluate(population).raw, alone.raw);
  EXPECT_EQ(second.evaluate(population).raw, alone.raw);
  EXPECT_EQ(PopulationEvaluator(problem, nullptr).threads(), 1u);  // no executor: serial
  // A problem that is not thread-safe stays serial on a shared executor too.
  std::atomic<int> active{0}, peak{0};
  const Problem unsafe = Maximising{&active, &peak, false};
  const PopulationEvaluator serial(unsafe, executor);
  EXPECT_EQ(serial.threads(), 1u);
  serial.evaluate(genomes(16));
  EXPECT_EQ(peak.load(), 1);
}

TEST(PopulationEvaluator, ZeroThreadsMeansEveryHardwareThread) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1);
  EXPECT_GE(PopulationEvaluator(problem, 0).threads(), 1u);
}

TEST(PopulationEvaluator, ProblemErrorsReachTheCaller) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1, 5);
  const PopulationEvaluator evaluator(problem, 2);
  try {
    evaluator.evaluate({Vector::Zero(5), Vector::Zero(3)});
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(), "problem 'zdt1': decision vector has 3 entries, expected 5");
  }
}

}  // namespace
}  // namespace moshape
