// docs/tutorials/add-a-problem.md: a new problem type (the ProblemType concept with its
// optional methods and the batch hook) run by NSGA-II, and a new rover scenario file loaded,
// validated and played by scripted team strategies that show its trade-off.
// Compiled and run by ctest (label docs); MOSHAPE_DOCS_DIR is docs/ of the source tree.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/problem.hpp>
#include <moshape/problems/rover/rover.hpp>
#include <moshape/shaping/registry.hpp>

namespace {

// [tutorial:problem]
// Fonseca and Fleming's problem: two objectives, both minimised, n variables in [-4, 4]; the
// Pareto set is x1 = ... = xn in [-1/sqrt(n), 1/sqrt(n)].
class FonsecaFleming {
 public:
  explicit FonsecaFleming(int variables) : n_(variables) {}

  // Required: the box, the senses and one evaluation.
  moshape::Bounds bounds() const {
    return {moshape::Vector::Constant(n_, -4.0), moshape::Vector::Constant(n_, 4.0)};
  }
  std::vector<moshape::Sense> senses() const {
    return {moshape::Sense::minimise, moshape::Sense::minimise};
  }
  moshape::Evaluation evaluate(const moshape::Vector& x) const {
    const double shift = 1.0 / std::sqrt(static_cast<double>(n_));
    const double f1 = 1.0 - std::exp(-(x.array() - shift).square().sum());
    const double f2 = 1.0 - std::exp(-(x.array() + shift).square().sum());
    moshape::Evaluation result;
    result.objectives.resize(2);
    result.objectives << f1, f2;
    result.behaviour = x.transpose();  // one sample: what novelty-bonus compares
    return result;
  }

  // Optional: names for files and reports, a start distribution, thread safety.
  std::string name() const { return "fonseca-fleming"; }
  std::vector<std::string> objective_names() const { return {"f1", "f2"}; }
  moshape::Vector sample_initial(moshape::Engine& engine) const {  // near the origin
    moshape::Vector x(n_);
    for (int i = 0; i < n_; ++i)
      x[i] = moshape::uniform(engine, -2.0, 2.0);
    return x;
  }
  bool thread_safe() const { return true; }

  // Optional batch hook: several genomes at once (here simply one after the other; a real
  // problem would share work between them). Each result must equal evaluate() of that genome.
  std::vector<moshape::Evaluation> evaluate_batch(std::span<const moshape::Vector> xs) const {
    std::vector<moshape::Evaluation> results;
    results.reserve(xs.size());
    for (const moshape::Vector& x : xs)
      results.push_back(evaluate(x));
    return results;
  }
  std::size_t batch_size() const { return 4; }

 private:
  int n_;
};
static_assert(moshape::ProblemType<FonsecaFleming>);
// [tutorial:problem]

bool run_new_problem() {
  // [tutorial:run]
  const moshape::Problem problem(FonsecaFleming(3));  // checks bounds and names at once
  const auto shaper = moshape::builtin_shaper_registry().make("none");
  moshape::Nsga2Settings settings;
  settings.population = 60;
  moshape::RunLimits limits;
  limits.generations = 100;
  limits.reference_point = moshape::Vector::Constant(2, 1.0);
  const moshape::RunResult result = moshape::Nsga2(settings).run(problem, *shaper, limits, 1, {});
  const std::vector<std::size_t> front = moshape::non_dominated_indices(result.objectives);
  moshape::ObjectiveMatrix points(static_cast<Eigen::Index>(front.size()), 2);
  for (std::size_t i = 0; i < front.size(); ++i)
    points.row(static_cast<Eigen::Index>(i)) =
        result.objectives.row(static_cast<Eigen::Index>(front[i]));
  const double hv = moshape::hypervolume(points, limits.reference_point);
  std::cout << problem.name() << ": " << front.size() << " non-dominated, hypervolume " << hv
            << '\n';
  // [tutorial:run]
  return hv > 0.3;  // the true front's hypervolume for this reference point is 0.342
}

// [tutorial:scripted]
// A scripted team: each rover heads at full speed through its waypoints and stays at the last.
moshape::rover::Controller waypoints(std::vector<std::vector<moshape::rover::Vec2>> routes) {
  auto next = std::make_shared<std::vector<std::size_t>>(routes.size(), 0);
  return [routes = std::move(routes), next](std::size_t, std::size_t rover,
                                            std::span<const moshape::rover::Vec2> positions) {
    const auto& route = routes[rover];
    std::size_t& i = (*next)[rover];
    auto towards = [&](moshape::rover::Vec2 target) {
      return moshape::rover::Vec2{target.x - positions[rover].x, target.y - positions[rover].y};
    };
    auto length = [](moshape::rover::Vec2 d) { return std::hypot(d.x, d.y); };
    while (i + 1 < route.size() && length(towards(route[i])) < 0.6)
      ++i;
    const moshape::rover::Vec2 d = towards(route[i]);
    if (i + 1 == route.size() && length(d) < 0.6) return moshape::rover::Vec2{0.0, 0.0};
    return moshape::rover::Vec2{d.x / length(d), d.y / length(d)};
  };
}

// The strategies' paths and rewards as a run directory holds them (trajectories.csv and
// front.csv), so `moshape render --run DIR` draws them.
void write_for_render(const std::vector<moshape::rover::Controller>& strategies,
                      const moshape::rover::RoverWorld& world, const std::string& directory) {
  std::filesystem::create_directories(directory);
  std::ofstream paths(directory + "/trajectories.csv");
  std::ofstream front(directory + "/front.csv");
  paths << "member,step,rover,x,y\n";
  front << "member,home,across\n";
  for (std::size_t member = 0; member < strategies.size(); ++member) {
    const moshape::rover::Rollout rollout = simulate(world, strategies[member]);
    for (Eigen::Index step = 0; step < rollout.positions.rows(); ++step) {
      for (Eigen::Index rover = 0; rover < rollout.positions.cols() / 2; ++rover)
        paths << member << ',' << step << ',' << rover << ',' << rollout.positions(step, 2 * rover)
              << ',' << rollout.positions(step, 2 * rover + 1) << '\n';
    }
    front << member << ',' << rollout.objectives[0] << ',' << rollout.objectives[1] << '\n';
  }
}

bool play_new_scenario() {
  // Reading validates the whole file: a POI outside the world, a start on a wall or a typo in a
  // key is an error naming the file, line and key.
  const moshape::rover::RoverScenario scenario =
      moshape::rover::load_rover_scenario(MOSHAPE_DOCS_DIR "/examples/rover/detour.yaml");
  const moshape::rover::RoverWorld world(scenario);
  const std::vector<moshape::rover::Vec2> home = {{3, 3}};
  const std::vector<moshape::rover::Vec2> around = {{13, 7}, {13, 9}, {3, 13}};
  const std::vector<moshape::rover::Vec2> through = {{3, 13}};  // into the wall
  const moshape::Vector stay = simulate(world, waypoints({home, home})).objectives;
  const moshape::Vector detour = simulate(world, waypoints({around, around})).objectives;
  const moshape::Vector split = simulate(world, waypoints({home, around})).objectives;
  const moshape::Vector blocked = simulate(world, waypoints({through, through})).objectives;
  std::cout << "both home " << stay.transpose() << "\nboth around " << detour.transpose()
            << "\none each " << split.transpose() << "\nstraight up " << blocked.transpose()
            << '\n';
  // [tutorial:scripted]
  write_for_render(
      {waypoints({home, home}), waypoints({around, around}), waypoints({home, around})}, world,
      "detour-scripted");
  // Staying pays home only, the detour pays across only, one rover alone across earns nothing
  // there (coupling 2), and the wall blocks the straight route.
  return stay[0] > 0 && stay[1] == 0 && detour[1] > 0 && detour[0] == 0 && split[1] == 0 &&
         blocked[1] == 0;
}

}  // namespace

int main() {
  const bool problem_ok = run_new_problem();
  const bool scenario_ok = play_new_scenario();
  return problem_ok && scenario_ok ? 0 : 1;
}
