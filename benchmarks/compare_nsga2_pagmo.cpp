// NSGA-II on ZDT1 (30 variables), moshape against pagmo2, with identical settings: population
// 100, 250 generations, SBX 0.9 / eta 20, polynomial mutation 1/n / eta 20. moshape runs twice:
// with Deb et al.'s one-shot crowding truncation (as pagmo2) and with pruning-crowding. Reports
//  1. the final hypervolume (reference 1.1, 1.1) of each seed, and the mean and standard
//     deviation over seeds, and
//  2. the wall time of whole processes: `moshape run ...` (both survivals) against this program
//     re-invoked as a process that runs only the pagmo2 algorithm (`--pagmo-process SEED`),
//     median of seeds.
// Usage: compare_nsga2_pagmo [--seeds N] [--moshape PATH]   (defaults: 10, the built binary)
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/zdt.hpp>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/problems/synthetic.hpp>
#include <moshape/shaping/registry.hpp>

#include "command_line.hpp"

extern char** environ;

namespace {

constexpr unsigned population = 100;
constexpr unsigned generations = 250;

double front_hypervolume(const moshape::ObjectiveMatrix& objectives) {
  const moshape::Vector reference = moshape::Vector::Constant(2, 1.1);
  return moshape::hypervolume(objectives, reference);
}

double pagmo_hypervolume(unsigned seed) {
  pagmo::problem problem{pagmo::zdt(1u, 30u)};
  pagmo::population pop{problem, population, seed};
  pagmo::algorithm algorithm{pagmo::nsga2(generations, 0.9, 20.0, 1.0 / 30.0, 20.0, seed)};
  pop = algorithm.evolve(pop);
  moshape::ObjectiveMatrix objectives(static_cast<Eigen::Index>(pop.size()), 2);
  for (std::size_t i = 0; i < pop.size(); ++i) {
    objectives(static_cast<Eigen::Index>(i), 0) = pop.get_f()[i][0];
    objectives(static_cast<Eigen::Index>(i), 1) = pop.get_f()[i][1];
  }
  return front_hypervolume(objectives);
}

double moshape_hypervolume(unsigned seed, moshape::Nsga2Survival survival) {
  const moshape::Problem problem = moshape::make_synthetic_problem("zdt1");
  moshape::Nsga2Settings settings;
  settings.population = population;
  settings.survival = survival;
  const moshape::Nsga2 algorithm(settings);
  auto shaper = moshape::builtin_shaper_registry().make("none");
  moshape::RunLimits limits;
  limits.generations = generations;
  limits.reference_point = moshape::Vector::Constant(2, 1.1);
  return front_hypervolume(algorithm.run(problem, *shaper, limits, seed).objectives);
}

// Wall seconds of one child process; throws if it fails.
double time_process(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& arg : args)
    argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot start " + args[0]);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  posix_spawn_file_actions_destroy(&actions);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(args[0] + " failed");
  }
  return seconds;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double mean(const std::vector<double>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

// Sample standard deviation (0 for a single value).
double deviation(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  const double centre = mean(values);
  double sum = 0.0;
  for (double value : values)
    sum += (value - centre) * (value - centre);
  return std::sqrt(sum / static_cast<double>(values.size() - 1));
}

// Mean of `ours` minus mean of pagmo2's, with the standard error of that difference.
void report_difference(const char* name, const std::vector<double>& ours,
                       const std::vector<double>& theirs) {
  const double n = static_cast<double>(ours.size());
  const double error =
      std::sqrt((deviation(ours) * deviation(ours) + deviation(theirs) * deviation(theirs)) / n);
  std::printf("  %-26s - pagmo2 = %+.2e  (standard error %.1e)  %s\n", name,
              mean(ours) - mean(theirs), error,
              mean(ours) >= mean(theirs) ? "at least as good" : "WORSE");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    namespace po = boost::program_options;
    long long seed_count = 10;
    std::string moshape_binary = MOSHAPE_BINARY;
    long long pagmo_seed = 0;
    po::options_description description("compare_nsga2_pagmo options");
    description.add_options()("help", "this text")(
        "seeds", po::value(&seed_count)->default_value(seed_count), "seeds 1..N (> 0)")(
        "moshape", po::value(&moshape_binary)->default_value(moshape_binary),
        "the moshape binary whose whole-process time is measured")(
        "pagmo-process", po::value(&pagmo_seed),
        "internal: run pagmo2's NSGA-II once with this seed and print its hypervolume");
    const auto values = moshape::benchmarks::parse_command_line(argc, argv, description);
    if (!values) return 0;
    constexpr long long largest_seed = std::numeric_limits<unsigned>::max();  // pagmo2's seeds
    if (values->count("pagmo-process") != 0) {
      const std::size_t seed =
          moshape::benchmarks::positive_count("pagmo-process", pagmo_seed, largest_seed);
      std::cout << pagmo_hypervolume(static_cast<unsigned>(seed)) << '\n';
      return 0;
    }
    const std::size_t seeds =
        moshape::benchmarks::positive_count("seeds", seed_count, largest_seed);
    std::vector<double> crowding, pruning, theirs, crowding_seconds, pruning_seconds, their_seconds;
    const std::filesystem::path scratch =
        std::filesystem::temp_directory_path() / ("moshape_compare_" + std::to_string(getpid()));
    // The default run as before (no --survival), then with pruning-crowding.
    auto moshape_run = [&](unsigned seed, const std::vector<std::string>& extra) {
      const std::filesystem::path out =
          scratch / (std::to_string(seed) + "-" + std::to_string(extra.size()));
      std::vector<std::string> args = {
          moshape_binary, "run",  "--problem",     "zdt1", "--algorithm", "nsga2",
          "--population", "100",  "--generations", "250",  "--seed",      std::to_string(seed),
          "--shaping",    "none", "--threads",     "1",    "--out",       out.string()};
      args.insert(args.end(), extra.begin(), extra.end());
      return time_process(args);
    };
    std::printf(
        "hypervolume (reference 1.1, 1.1) and process seconds; moshape crowding is Deb "
        "2002 as pagmo2\n");
    std::printf(
        "seed  pagmo2_hv             crowding_hv           pruning_hv            "
        "pagmo2_s  crowding_s  pruning_s\n");
    for (unsigned seed = 1; seed <= static_cast<unsigned>(seeds); ++seed) {
      theirs.push_back(pagmo_hypervolume(seed));
      crowding.push_back(moshape_hypervolume(seed, moshape::Nsga2Survival::crowding));
      pruning.push_back(moshape_hypervolume(seed, moshape::Nsga2Survival::pruning_crowding));
      their_seconds.push_back(time_process({argv[0], "--pagmo-process", std::to_string(seed)}));
      crowding_seconds.push_back(moshape_run(seed, {}));
      pruning_seconds.push_back(moshape_run(seed, {"--survival", "pruning-crowding"}));
      std::printf("%4u  %.17f  %.17f  %.17f  %8.4f  %10.4f  %9.4f\n", seed, theirs.back(),
                  crowding.back(), pruning.back(), their_seconds.back(), crowding_seconds.back(),
                  pruning_seconds.back());
    }
    std::filesystem::remove_all(scratch);
    std::printf("mean hypervolume over seeds 1-%zu (sample sd):\n", seeds);
    std::printf("  pagmo2                     %.6f  (%.1e)\n", mean(theirs), deviation(theirs));
    std::printf("  moshape crowding           %.6f  (%.1e)\n", mean(crowding), deviation(crowding));
    std::printf("  moshape pruning-crowding   %.6f  (%.1e)\n", mean(pruning), deviation(pruning));
    report_difference("moshape crowding", crowding, theirs);
    report_difference("moshape pruning-crowding", pruning, theirs);
    std::printf(
        "median process seconds: pagmo2 %.4f  moshape run %.4f  moshape run --survival "
        "pruning-crowding %.4f  ratio pagmo2/moshape %.2f\n",
        median(their_seconds), median(crowding_seconds), median(pruning_seconds),
        median(their_seconds) / median(crowding_seconds));
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "compare_nsga2_pagmo: " << error.what() << '\n';
    return 1;
  }
}
