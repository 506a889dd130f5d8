// NSGA-II with NLopt refinement against NSGA-II alone at the same total number of evaluations,
// on ZDT1, ZDT2 (30 variables) and DTLZ2 (3 objectives, 12 variables), over seeds 1..N.
// Variants (population 100, SBX + polynomial mutation defaults):
//   nsga2            the whole budget on generations
//   nsga2+after      generations on budget - members * budget, then refine_result on the
//                    final front with what is left (AFTER spec)
//   nsga2+memetic    refinement inside the run (INSIDE spec), same total budget
// Reports the mean and standard deviation of IGD (to a 1000-point sample of the true front)
// and hypervolume (the problem's reference point) of the final non-dominated front, and the
// evaluations actually used, as a Markdown table.
// Usage: compare_refinement [--seeds N] [--evaluations E] [--after SPEC] [--inside SPEC]
#include <cmath>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/algorithms/refinement.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/indicators.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/problems/synthetic.hpp>
#include <moshape/shaping/registry.hpp>

#include "command_line.hpp"

namespace {

struct Options {
  std::size_t seeds = 10;
  std::size_t evaluations = 25000;
  std::string after = "bobyqa:members=10,budget=200";
  std::string inside = "bobyqa:every=25,members=5,budget=100";
};

struct Sample {
  double igd = 0.0;
  double hypervolume = 0.0;
  double evaluations = 0.0;
};

struct Summary {
  double mean = 0.0;
  double sd = 0.0;
};

Summary summarise(const std::vector<double>& values) {
  Summary s;
  for (const double v : values)
    s.mean += v;
  s.mean /= static_cast<double>(values.size());
  for (const double v : values)
    s.sd += (v - s.mean) * (v - s.mean);
  s.sd = values.size() > 1 ? std::sqrt(s.sd / static_cast<double>(values.size() - 1)) : 0.0;
  return s;
}

moshape::ObjectiveMatrix front_of(const moshape::ObjectiveMatrix& points) {
  const std::vector<std::size_t> rows = moshape::non_dominated_indices(points);
  moshape::ObjectiveMatrix front(static_cast<Eigen::Index>(rows.size()), points.cols());
  for (std::size_t r = 0; r < rows.size(); ++r)
    front.row(static_cast<Eigen::Index>(r)) = points.row(static_cast<Eigen::Index>(rows[r]));
  return front;
}

Sample measure(const moshape::Problem& problem, const moshape::RunResult& result) {
  const moshape::ObjectiveMatrix front = front_of(result.objectives);
  return {moshape::igd(front, moshape::synthetic_pareto_front(problem, 1000)),
          moshape::hypervolume(front, moshape::synthetic_reference_point(problem)),
          static_cast<double>(result.evaluations)};
}

enum class Variant { alone, after, memetic };

Sample run_once(const moshape::Problem& problem, Variant variant, const Options& options,
                std::uint64_t seed) {
  const auto shaper = moshape::builtin_shaper_registry().make("none");
  moshape::Nsga2Settings settings;
  moshape::RunLimits limits;
  limits.evaluations = options.evaluations;
  if (variant == Variant::memetic)
    settings.refinement = moshape::parse_refinement_spec(options.inside);
  const moshape::RefinementSettings after = moshape::parse_refinement_spec(options.after);
  if (variant == Variant::after) limits.evaluations -= after.members * after.budget;
  moshape::RunResult result = moshape::Nsga2(settings).run(problem, *shaper, limits, seed, {});
  if (variant == Variant::after) {
    const std::size_t left =
        options.evaluations > result.evaluations ? options.evaluations - result.evaluations : 0;
    result = moshape::refine_result(problem, std::move(result), after, seed, nullptr, left);
  }
  return measure(problem, result);
}

// Throws with the option, the value and what was expected; false after printing --help.
bool parse(int argc, char** argv, Options& options) {
  namespace po = boost::program_options;
  using moshape::benchmarks::positive_count;
  auto seeds = static_cast<long long>(options.seeds);
  auto evaluations = static_cast<long long>(options.evaluations);
  po::options_description description("compare_refinement options");
  description.add_options()("help", "this text")("seeds", po::value(&seeds)->default_value(seeds),
                                                 "seeds 1..N (> 0)")(
      "evaluations", po::value(&evaluations)->default_value(evaluations),
      "evaluations per run (> 0)")("after", po::value(&options.after)->default_value(options.after),
                                   "refinement spec applied after the run")(
      "inside", po::value(&options.inside)->default_value(options.inside),
      "refinement spec applied inside the run");
  if (!moshape::benchmarks::parse_command_line(argc, argv, description)) return false;
  options.seeds = positive_count("seeds", seeds);
  options.evaluations = positive_count("evaluations", evaluations);
  // The run before refinement gets what the refinement leaves; it needs some.
  const moshape::RefinementSettings after = moshape::parse_refinement_spec(options.after);
  moshape::parse_refinement_spec(options.inside);
  if (options.evaluations <= after.members * after.budget) {
    throw std::invalid_argument(
        "--evaluations " + std::to_string(options.evaluations) + " is invalid with --after '" +
        options.after +
        "'; expected more than members x budget = " + std::to_string(after.members * after.budget));
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    if (!parse(argc, argv, options)) return 0;
  } catch (const std::exception& error) {
    std::cerr << "compare_refinement: " << error.what() << '\n';
    return 2;
  }
  struct Case {
    std::string name;
    moshape::Problem problem;
  };
  const std::vector<Case> cases = {
      {"ZDT1", moshape::make_synthetic_problem("zdt1")},
      {"ZDT2", moshape::make_synthetic_problem("zdt2")},
      {"DTLZ2 (3 obj.)", moshape::make_synthetic_problem("dtlz2", {.objectives = 3})}};
  const std::vector<std::pair<Variant, std::string>> variants = {
      {Variant::alone, "NSGA-II"},
      {Variant::after, "NSGA-II + after `" + options.after + "`"},
      {Variant::memetic, "NSGA-II + inside `" + options.inside + "`"}};

  std::cout << "Total evaluations " << options.evaluations << " per run, population 100, seeds 1.."
            << options.seeds << "; mean ± sd.\n\n"
            << "| problem | variant | IGD | hypervolume | evaluations used |\n"
            << "|---|---|---|---|---|\n"
            << std::scientific << std::setprecision(3);
  for (const Case& c : cases) {
    for (const auto& [variant, label] : variants) {
      std::vector<double> igds, hvs, evals;
      for (std::size_t seed = 1; seed <= options.seeds; ++seed) {
        const Sample s = run_once(c.problem, variant, options, seed);
        igds.push_back(s.igd);
        hvs.push_back(s.hypervolume);
        evals.push_back(s.evaluations);
      }
      const Summary igd = summarise(igds);
      const Summary hv = summarise(hvs);
      std::cout << "| " << c.name << " | " << label << " | " << igd.mean << " ± " << igd.sd << " | "
                << std::fixed << std::setprecision(5) << hv.mean << " ± " << hv.sd << " | "
                << std::setprecision(0) << summarise(evals).mean << " |\n"
                << std::scientific << std::setprecision(3);
    }
  }
  return 0;
}
