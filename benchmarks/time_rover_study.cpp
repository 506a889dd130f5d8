// The paper's whole study, timed: 2 experiments (exp1-wall, exp2-temporal) x 5 values of beta
// (0, 0.05, 0.1, 0.25, 0.5) x N seeds, one 10,000-generation NSGA-II trial of Table 1 settings
// each, trials spread over the machine's cores (one trial per thread). Prints each trial's CPU
// seconds per cell (median, max), the wall time, and the wall time the 30-seed study would take
// at that rate.
// Usage: time_rover_study [--seeds N] [--generations G] [--threads T]   (defaults: 1, 10000, 2)
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/algorithms/variation.hpp>
#include <moshape/problems/rover/rover.hpp>
#include <moshape/shaping/registry.hpp>

#include "command_line.hpp"

namespace {

struct Options {
  std::size_t seeds = 1;
  std::size_t generations = 10000;
  std::size_t threads = 2;
};

// Throws with the option, the value and what was expected; false after printing --help.
bool parse(int argc, char** argv, Options& options) {
  namespace po = boost::program_options;
  using moshape::benchmarks::positive_count;
  auto seeds = static_cast<long long>(options.seeds);
  auto generations = static_cast<long long>(options.generations);
  auto threads = static_cast<long long>(options.threads);
  po::options_description description("time_rover_study options");
  description.add_options()("help", "this text")("seeds", po::value(&seeds)->default_value(seeds),
                                                 "seeds per cell (> 0)")(
      "generations", po::value(&generations)->default_value(generations),
      "generations per trial (> 0)")("threads", po::value(&threads)->default_value(threads),
                                     "trials run at once (> 0)");
  if (!moshape::benchmarks::parse_command_line(argc, argv, description)) return false;
  options.seeds = positive_count("seeds", seeds);
  options.generations = positive_count("generations", generations);
  options.threads = positive_count("threads", threads);
  return true;
}

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct Trial {
  std::size_t experiment;
  std::size_t beta;
  std::uint64_t seed;
  double cpu_seconds = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    Options options;
    if (!parse(argc, argv, options)) return 0;
    const std::vector<std::string> experiments = {"exp1-wall", "exp2-temporal"};
    const std::vector<double> betas = {0.0, 0.05, 0.1, 0.25, 0.5};
    std::vector<moshape::rover::RoverProblem> problems;
    for (const std::string& name : experiments) {
      problems.emplace_back(moshape::rover::load_rover_scenario(
          std::string(MOSHAPE_ROVER_SCENARIOS) + "/" + name + ".yaml"));
    }
    std::vector<Trial> trials;
    for (std::size_t e = 0; e < experiments.size(); ++e)
      for (std::size_t b = 0; b < betas.size(); ++b)
        for (std::uint64_t seed = 1; seed <= options.seeds; ++seed)
          trials.push_back({e, b, seed});

    const auto& defaults = moshape::rover::rover_defaults;
    moshape::Nsga2Settings settings;
    settings.population = defaults.population;
    settings.threads = 1;  // one trial per thread
    settings.variation =
        moshape::policy_variation({defaults.mutation_rate, defaults.mutation_scale});
    const moshape::Nsga2 nsga2(settings);
    moshape::RunLimits limits;
    limits.generations = options.generations;

    const auto start = std::chrono::steady_clock::now();
    tbb::task_arena arena(static_cast<int>(options.threads));
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, trials.size(), [&](std::size_t i) {
        Trial& trial = trials[i];
        const auto shaper = moshape::builtin_shaper_registry().make(
            "entropy-bonus:beta=" + std::to_string(betas[trial.beta]) + ",k=5");
        const double begin = thread_cpu_seconds();
        nsga2.run(problems[trial.experiment], *shaper, limits, trial.seed, {});
        trial.cpu_seconds = thread_cpu_seconds() - begin;
      });
    });
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::printf("%zu trials of %zu generations on %zu threads\n", trials.size(),
                options.generations, options.threads);
    std::printf("%-14s %6s %14s %14s\n", "experiment", "beta", "median cpu s", "max cpu s");
    for (std::size_t e = 0; e < experiments.size(); ++e) {
      for (std::size_t b = 0; b < betas.size(); ++b) {
        std::vector<double> seconds;
        for (const Trial& trial : trials)
          if (trial.experiment == e && trial.beta == b) seconds.push_back(trial.cpu_seconds);
        std::sort(seconds.begin(), seconds.end());
        std::printf("%-14s %6.2f %14.2f %14.2f\n", experiments[e].c_str(), betas[b],
                    seconds[seconds.size() / 2], seconds.back());
      }
    }
    const double full_study = wall * 30.0 / static_cast<double>(options.seeds) * 10000.0 /
                              static_cast<double>(options.generations);
    std::printf("wall %.1f s; the 30-seed, 10000-generation study at this rate: %.1f min\n", wall,
                full_study / 60.0);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "time_rover_study: " << e.what() << "\n";
    return 1;
  }
}
