// The pagmo2 bridge's cost: pagmo2's NSGA-II on a moshape problem through PagmoProblem against
// the same fitness code written directly as a pagmo2 UDP, in one run (ZDT1, and the rover's
// Experiment 1 with Table 1 policies). The bridge adds type erasure, the checks of Problem and
// the Evaluation (behaviour) a moshape problem returns.
#include <benchmark/benchmark.h>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <moshape/pagmo/problem.hpp>
#include <moshape/problems/rover/rover_problem.hpp>
#include <moshape/problems/rover/scenario.hpp>
#include <moshape/problems/synthetic.hpp>
#include <moshape/problems/zdt.hpp>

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

}  // namespace

BENCHMARK(BM_PagmoNsga2Zdt1_Bridge)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PagmoNsga2Zdt1_Direct)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PagmoNsga2Rover_Bridge)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PagmoNsga2Rover_Direct)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
