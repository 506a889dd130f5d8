// docs/tutorials/use-from-cmake.md: a run through the installed package, twice: with moshape's
// run API (a RunConfig resolved and executed, as `moshape run` does) and with the algorithm API
// directly (problem, shaper, NSGA-II, observer). Exit status 0 when both ran as expected.
#include <iostream>
#include <string>
#include <vector>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/problems/synthetic.hpp>
#include <moshape/shaping/registry.hpp>
#include <moshape/runs/single_run.hpp>

namespace {

bool run_api() {
  // [tutorial:run-api]
  moshape::RunConfig config;  // every field has the default of `moshape run`
  config.problem = "zdt1";
  config.population = 40;
  config.generations = 60;
  config.shaping = "novelty-bonus:k=10,weight=0.05";
  config.seed = 1;
  const moshape::ShaperRegistry registry = moshape::builtin_shaper_registry();
  // Checks every setting and builds every component; throws InvalidArgument naming the field.
  const moshape::ResolvedRun resolved = moshape::resolve_run(config, registry);
  for (const std::string& warning : resolved.warnings)
    std::cerr << "warning: " << warning << '\n';
  std::cout << "run " << resolved.identity << ": " << resolved.config.shaping << '\n';
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const moshape::SingleRunOutcome outcome =
        moshape::execute_run(moshape::with_seed(resolved, seed));
    const moshape::GenerationStats& last = outcome.generations.back();
    std::cout << "  seed " << seed << ": hypervolume " << last.hypervolume << ", "
              << last.front_size << " front points, " << outcome.result.evaluations
              << " evaluations\n";
  }
  // [tutorial:run-api]
  return resolved.config.shaping == "novelty-bonus:k=10,weight=0.05,archive=500,add=2";
}

bool algorithm_api() {
  // [tutorial:algorithm-api]
  const moshape::Problem problem = moshape::make_synthetic_problem("dtlz2");  // 3 objectives
  const moshape::ShaperRegistry registry = moshape::builtin_shaper_registry();
  const auto shaper = registry.make("none");
  moshape::Nsga2Settings settings;
  settings.population = 40;
  moshape::RunLimits limits;
  limits.generations = 60;
  limits.reference_point = moshape::Vector::Constant(3, 1.1);  // minimised sense
  const auto observer = [](const moshape::GenerationStats& stats) {
    if (stats.generation % 20 == 0)
      std::cout << "  generation " << stats.generation << ": hypervolume " << stats.hypervolume
                << '\n';
  };
  const moshape::RunResult result =
      moshape::Nsga2(settings).run(problem, *shaper, limits, /*seed=*/1, observer);
  // The result holds the final population; its objectives are raw and minimised.
  moshape::ObjectiveMatrix front(0, result.objectives.cols());
  for (const std::size_t i : moshape::non_dominated_indices(result.objectives)) {
    front.conservativeResize(front.rows() + 1, Eigen::NoChange);
    front.row(front.rows() - 1) = result.objectives.row(static_cast<Eigen::Index>(i));
  }
  const double hv = moshape::hypervolume(front, limits.reference_point);
  std::cout << "dtlz2: " << front.rows() << " non-dominated, hypervolume " << hv << '\n';
  // [tutorial:algorithm-api]
  return result.evaluations == 40u * 61u && hv > 0.0;
}

}  // namespace

int main() {
  const bool run_ok = run_api();
  const bool algorithm_ok = algorithm_api();
  return run_ok && algorithm_ok ? 0 : 1;
}
