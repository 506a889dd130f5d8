// The pagmo2 bridge's cost, both ways, in one run:
// - pagmo2's NSGA-II on a moshape problem through PagmoProblem against the same fitness code
//   written directly as a pagmo2 UDP (ZDT1, and the rover's Experiment 1 with Table 1
//   policies): the bridge adds type erasure, the checks of Problem and the Evaluation
//   (behaviour) a moshape problem returns;
// - moshape's NSGA-II as a pagmo2 UDA (MoshapeAlgorithm, one evolve of G generations from a
//   population made by make_population) against the same run started natively
//   (Algorithm::run): the UDA adds the pagmo population, the behaviours' second evaluation at
//   the hand-over and the copy back.
#include <benchmark/benchmark.h>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <moshape/pagmo/problem.hpp>
#include <moshape/pagmo/uda.hpp>
#include <moshape/problems/rover/rover_problem.hpp>
#include <moshape/problems/rover/scenario.hpp>
#include <moshape/problems/synthetic.hpp>
#include <moshape/problems/zdt.hpp>
#include <moshape/runs/registries.hpp>

namespace {

// ZDT1 written directly as a UDP around moshape's own objective code.
struct DirectZdt1 {
  moshape::ZdtProblem zdt{moshape::ZdtFunction::zdt1};
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const moshape::Vector f = zdt.objectives(
        Eigen::Map<const moshape::Vector>(x.data(), static_cast<Eigen::Index>(x.size())));
    return {f[0], f[1]};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(30, 0.0), pagmo::vector_double(30, 1.0)};
  }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
};

// The rover problem written directly as a UDP: minus the rewards.
struct DirectRover {
  std::shared_ptr<const moshape::rover::RoverProblem> rover;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const moshape::Evaluation e = rover->evaluate(
        Eigen::Map<const moshape::Vector>(x.data(), static_cast<Eigen::Index>(x.size())));
    return {-e.objectives[0], -e.objectives[1]};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const moshape::Bounds b = rover->bounds();
    return {pagmo::vector_double(b.lower.data(), b.lower.data() + b.lower.size()),
            pagmo::vector_double(b.upper.data(), b.upper.data() + b.upper.size())};
  }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
};

std::shared_ptr<const moshape::rover::RoverProblem> exp1() {
  static const auto rover =
      std::make_shared<const moshape::rover::RoverProblem>(moshape::rover::load_rover_scenario(
          std::string(MOSHAPE_ROVER_SCENARIOS) + "/exp1-wall.yaml"));
  return rover;
}

// NSGA-II (pagmo2) for `generations` on `problem`, a population of `size` drawn by pagmo.
void evolve(benchmark::State& state, const pagmo::problem& problem, unsigned size,
            unsigned generations) {
  unsigned seed = 1;
  for (auto _ : state) {
    pagmo::population population(problem, size, seed);
    pagmo::algorithm nsga2(pagmo::nsga2(generations, 0.9, 20.0, 1.0 / 30.0, 20.0, seed++));
    population = nsga2.evolve(population);
    benchmark::DoNotOptimize(population.get_f().data());
  }
}

void BM_PagmoNsga2Zdt1_Bridge(benchmark::State& state) {
  evolve(state, pagmo::problem(moshape::PagmoProblem(moshape::make_synthetic_problem("zdt1"))), 100,
         50);
}
void BM_PagmoNsga2Zdt1_Direct(benchmark::State& state) {
  evolve(state, pagmo::problem(DirectZdt1{}), 100, 50);
}
void BM_PagmoNsga2Rover_Bridge(benchmark::State& state) {
  evolve(state, pagmo::problem(moshape::PagmoProblem(moshape::Problem(*exp1()))), 76, 10);
}
void BM_PagmoNsga2Rover_Direct(benchmark::State& state) {
  evolve(state, pagmo::problem(DirectRover{exp1()}), 76, 10);
}

// moshape's NSGA-II with `shaping` for `generations` from a population of `size`: as a UDA,
// from a pagmo2 population made (and evaluated) inside the timed loop, as a pagmo2 user has it.
// Every iteration runs the same seed, so both cases repeat one computation.
void uda(benchmark::State& state, const moshape::Problem& problem, const std::string& shaping,
         unsigned size, unsigned generations) {
  const pagmo::problem wrapped{moshape::PagmoProblem(problem)};
  for (auto _ : state) {
    pagmo::population population = moshape::make_population(wrapped, size, 1);
    pagmo::algorithm algorithm(moshape::MoshapeAlgorithm("nsga2", shaping, generations, 1));
    population = algorithm.evolve(population);
    benchmark::DoNotOptimize(population.get_f().data());
  }
}

// The same run started natively from the same genomes (drawn once, outside the timing; the run
// evaluates them), with the seed the UDA's first evolve uses: the same generations, so the
// difference is what the UDA adds (the pagmo2 population, the second evaluation at the
// hand-over, the copies).
void native(benchmark::State& state, const moshape::Problem& problem, const std::string& shaping,
            unsigned size, unsigned generations) {
  const moshape::Registries registries = moshape::builtin_registries();
  moshape::AlgorithmContext context;
  context.population = size;
  context.objectives = problem.objective_count();
  const auto algorithm = registries.algorithms.make("nsga2", context);
  const auto shaper = registries.shapers.make(shaping);
  moshape::RunLimits limits;
  limits.generations = generations;
  const pagmo::population drawn =
      moshape::make_population(pagmo::problem(moshape::PagmoProblem(problem)), size, 1);
  moshape::InitialPopulation initial;
  for (const pagmo::vector_double& x : drawn.get_x())
    initial.genomes.emplace_back(
        Eigen::Map<const moshape::Vector>(x.data(), static_cast<Eigen::Index>(x.size())));
  for (auto _ : state) {
    const auto optimizer = algorithm->start(problem, *shaper, limits, 1, initial);
    while (!optimizer->done())
      optimizer->step();
    const moshape::RunResult result = optimizer->result();
    benchmark::DoNotOptimize(result.objectives.data());
  }
}

const moshape::Problem& zdt1() {
  static const moshape::Problem problem = moshape::make_synthetic_problem("zdt1");
  return problem;
}
const moshape::Problem& rover_problem() {
  static const moshape::Problem problem(*exp1());
  return problem;
}

void BM_MoshapeNsga2Zdt1_Uda(benchmark::State& state) {
  uda(state, zdt1(), "none", 100, 250);
}
void BM_MoshapeNsga2Zdt1_Native(benchmark::State& state) {
  native(state, zdt1(), "none", 100, 250);
}
void BM_MoshapeNsga2RoverBonus_Uda(benchmark::State& state) {
  uda(state, rover_problem(), "entropy-bonus:beta=0.05,k=5", 76, 200);
}
void BM_MoshapeNsga2RoverBonus_Native(benchmark::State& state) {
  native(state, rover_problem(), "entropy-bonus:beta=0.05,k=5", 76, 200);
}

}  // namespace

BENCHMARK(BM_MoshapeNsga2Zdt1_Uda)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MoshapeNsga2Zdt1_Native)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MoshapeNsga2RoverBonus_Uda)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MoshapeNsga2RoverBonus_Native)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PagmoNsga2Zdt1_Bridge)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PagmoNsga2Zdt1_Direct)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PagmoNsga2Rover_Bridge)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PagmoNsga2Rover_Direct)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
