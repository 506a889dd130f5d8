// Throughput of batched population evaluation with 1 and 2 threads on a problem whose
// evaluation dominates (a synthetic stand-in for a rollout: ZDT1 plus a fixed amount of
// floating-point work per call). The ratio of items_per_second between the two cases is the
// parallel speed-up; results are identical for both (checked).
#include <benchmark/benchmark.h>

#include <cmath>

#include <moshape/algorithms/evaluation.hpp>
#include <moshape/core/random.hpp>
#include <moshape/problems/rover/rover.hpp>
#include <moshape/problems/synthetic.hpp>

namespace {

// About 50 microseconds of work per evaluation, deterministic and independent of threads.
struct CostlyZdt1 {
  moshape::Problem zdt1 = moshape::make_synthetic_problem("zdt1");
  moshape::Bounds bounds() const { return zdt1.bounds(); }
  std::vector<moshape::Sense> senses() const { return zdt1.senses(); }
  moshape::Evaluation evaluate(const moshape::Vector& x) const {
    moshape::Evaluation e = zdt1.evaluate(x);
    double state = x[0];
    for (int i = 0; i < 20000; ++i)
      state = std::sin(state + 1e-3 * i);
    e.objectives[0] += 1e-300 * state;  // keep the work observable to the optimiser
    return e;
  }
};

const std::vector<moshape::Vector>& genomes() {
  static const std::vector<moshape::Vector> population = [] {
    moshape::Engine engine = moshape::make_engine(1);
    std::vector<moshape::Vector> result;
    for (int i = 0; i < 100; ++i) {
      moshape::Vector x(30);
      for (int j = 0; j < 30; ++j)
        x[j] = moshape::uniform01(engine);
      result.push_back(x);
    }
    return result;
  }();
  return population;
}

void BM_EvaluatePopulation(benchmark::State& state) {
  const moshape::Problem problem = CostlyZdt1{};
  const moshape::PopulationEvaluator evaluator(problem, static_cast<std::size_t>(state.range(0)));
  const moshape::ObjectiveMatrix serial =
      moshape::PopulationEvaluator(problem, 1).evaluate(genomes()).raw;
  for (auto _ : state) {
    moshape::EvaluatedPopulation population = evaluator.evaluate(genomes());
    benchmark::DoNotOptimize(population.raw.data());
    if (population.raw != serial) state.SkipWithError("results depend on the thread count");
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(genomes().size()));
}
BENCHMARK(BM_EvaluatePopulation)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The rover problem itself on exp1-wall: `policies` Table 1 policies per call (75, the paper's
// population; 600, a call where evaluation dominates the threads' fixed cost of waking up).
void BM_EvaluateRoverPopulation(benchmark::State& state) {
  const moshape::Problem problem = moshape::rover::RoverProblem(moshape::rover::load_rover_scenario(
      std::string(MOSHAPE_ROVER_SCENARIOS) + "/exp1-wall.yaml"));
  moshape::Engine engine = moshape::make_engine(2);
  const auto count = static_cast<std::size_t>(state.range(1));
  std::vector<moshape::Vector> policies;
  for (std::size_t i = 0; i < count; ++i)
    policies.push_back(problem.sample_initial(engine));
  const moshape::PopulationEvaluator evaluator(problem, static_cast<std::size_t>(state.range(0)));
  const moshape::ObjectiveMatrix serial =
      moshape::PopulationEvaluator(problem, 1).evaluate(policies).raw;
  for (auto _ : state) {
    moshape::EvaluatedPopulation population = evaluator.evaluate(policies);
    benchmark::DoNotOptimize(population.raw.data());
    if (population.raw != serial) state.SkipWithError("results depend on the thread count");
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(count));
}
BENCHMARK(BM_EvaluateRoverPopulation)
    ->ArgNames({"threads", "policies"})
    ->ArgsProduct({{1, 2}, {75, 600}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
