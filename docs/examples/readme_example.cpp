// README.md, "Using the library": the paper's method in a few lines: NSGA-II whose selection
// sees every reward plus 0.05 times the kNN entropy of the team's trajectory, on Experiment 1.
// Compiled and run by ctest; the README's block is checked against the region below.
#include <iostream>
#include <string>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/problems/rover/rover.hpp>
#include <moshape/shaping/registry.hpp>

int main() {
  const std::string path = MOSHAPE_SOURCE_DIR "/problems/rover/scenarios/exp1-wall.yaml";
  // [tutorial:readme]
  const moshape::Problem problem =
      moshape::rover::RoverProblem(moshape::rover::load_rover_scenario(path));
  const auto shaper = moshape::builtin_shaper_registry().make("entropy-bonus:beta=0.05,k=5");
  moshape::Nsga2Settings settings;
  settings.population = 30;
  settings.variation = moshape::policy_variation();  // Table 1's mutation, no crossover
  moshape::RunLimits limits;
  limits.generations = 40;
  limits.reference_point = moshape::Vector::Constant(2, 1.0);  // rewards (-1, -1), minimised
  const moshape::RunResult result = moshape::Nsga2(settings).run(problem, *shaper, limits, 1);
  const double hv = moshape::hypervolume(result.objectives, limits.reference_point);
  // [tutorial:readme]
  std::cout << "hypervolume " << hv << " after " << result.evaluations << " evaluations\n";
  return result.evaluations == 30u * 41u && hv > 0.0 ? 0 : 1;
}
