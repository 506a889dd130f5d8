#include <moshape/algorithms/conformance.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include <moshape/shaping/registry.hpp>

namespace moshape {
namespace {

struct Observed {
  RunResult result;
  std::vector<GenerationStats> log;
};

Observed observe(const Algorithm& algorithm, const Problem& problem, const Shaper& shaper,
                 const RunLimits& limits, std::uint64_t seed) {
  Observed observed;
  observed.result = algorithm.run(problem, shaper, limits, seed,
                                  [&](const GenerationStats& s) { observed.log.push_back(s); });
  return observed;
}

bool same_log(const std::vector<GenerationStats>& a, const std::vector<GenerationStats>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool hv = a[i].hypervolume == b[i].hypervolume ||
                    (std::isnan(a[i].hypervolume) && std::isnan(b[i].hypervolume));
    if (a[i].generation != b[i].generation || a[i].evaluations != b[i].evaluations || !hv ||
        a[i].front_size != b[i].front_size) {
      return false;
    }
  }
  return true;
}

void check_log(const Observed& run, const RunLimits& limits, std::vector<std::string>& failures) {
  if (run.log.empty()) {
    failures.push_back("the observer was never called (expected generation 0 at least)");
    return;
  }
  for (std::size_t i = 0; i < run.log.size(); ++i) {
    if (run.log[i].generation != i) {
      failures.push_back("observer call " + std::to_string(i) + " reports generation " +
                         std::to_string(run.log[i].generation) + "; expected " + std::to_string(i));
      return;
    }
    if (i > 0 && run.log[i].evaluations < run.log[i - 1].evaluations) {
      failures.push_back("evaluations decrease at generation " + std::to_string(i));
    }
    if (limits.evaluations > 0 && run.log[i].evaluations > limits.evaluations) {
      failures.push_back("generation " + std::to_string(i) + " reports " +
                         std::to_string(run.log[i].evaluations) + " evaluations; the budget is " +
                         std::to_string(limits.evaluations));
    }
  }
  if (run.log.back().generation != run.result.generations) {
    failures.push_back("the last observed generation is " +
                       std::to_string(run.log.back().generation) + " but the result reports " +
                       std::to_string(run.result.generations));
  }
  if (run.log.back().evaluations != run.result.evaluations) {
    failures.push_back("the last observed evaluations (" +
                       std::to_string(run.log.back().evaluations) + ") differ from the result's (" +
                       std::to_string(run.result.evaluations) + ")");
  }
  if (limits.generations > 0 && run.result.generations > limits.generations) {
    failures.push_back("ran " + std::to_string(run.result.generations) +
                       " generations; the limit is " + std::to_string(limits.generations));
  }
  if (limits.evaluations > 0 && run.result.evaluations > limits.evaluations) {
    failures.push_back("used " + std::to_string(run.result.evaluations) +
                       " evaluations; the budget is " + std::to_string(limits.evaluations));
  }
}

// Every metric value the observer sees is of a declared metric: the algorithm's or the limits'
// (the raw shaper declares none). Declarations are valid and distinct.
void check_metrics(const Algorithm& algorithm, const Observed& run, const RunLimits& limits,
                   std::vector<std::string>& failures) {
  std::vector<MetricSpec> declared = algorithm.metrics();
  std::vector<std::string> owners(declared.size(), "the algorithm");
  for (const ObjectiveMetric& metric : limits.metrics) {
    declared.push_back(metric.spec);
    owners.push_back("the limits");
  }
  try {
    check_metric_declarations(declared, owners);
  } catch (const std::exception& error) {
    failures.push_back(error.what());
  }
  for (const GenerationStats& stats : run.log) {
    for (const auto& entry : stats.metrics) {
      const std::string& name = entry.first;
      const bool known = std::any_of(declared.begin(), declared.end(),
                                     [&](const MetricSpec& m) { return m.name == name; });
      if (!known) {
        failures.push_back("generation " + std::to_string(stats.generation) + " reports metric '" +
                           name + "', which nothing declares");
        return;
      }
    }
  }
}

void check_result(const RunResult& result, const Problem& problem,
                  std::vector<std::string>& failures) {
  const auto rows = static_cast<std::size_t>(result.objectives.rows());
  if (result.genomes.empty() || result.genomes.size() != rows || result.behaviours.size() != rows) {
    failures.push_back("the result holds " + std::to_string(result.genomes.size()) + " genomes, " +
                       std::to_string(rows) + " objective rows and " +
                       std::to_string(result.behaviours.size()) +
                       " behaviours; expected as many of each, at least one");
    return;
  }
  if (static_cast<std::size_t>(result.objectives.cols()) != problem.objective_count()) {
    failures.push_back("the result has " + std::to_string(result.objectives.cols()) +
                       " objective columns; the problem has " +
                       std::to_string(problem.objective_count()));
    return;
  }
  const Bounds& bounds = problem.bounds();
  for (std::size_t i = 0; i < rows; ++i) {
    const Vector& genome = result.genomes[i];
    if (genome.size() != problem.dimension() || (genome.array() < bounds.lower.array()).any() ||
        (genome.array() > bounds.upper.array()).any()) {
      failures.push_back("result genome " + std::to_string(i) + " is outside the bounds");
      return;
    }
    if (!result.objectives.row(static_cast<Eigen::Index>(i)).allFinite()) {
      failures.push_back("result objectives of member " + std::to_string(i) + " are not finite");
      return;
    }
    Vector expected = problem.evaluate(genome).objectives;
    for (std::size_t j = 0; j < problem.objective_count(); ++j) {
      if (problem.senses()[j] == Sense::maximise) expected(static_cast<Eigen::Index>(j)) *= -1;
    }
    if (expected.transpose() != result.objectives.row(static_cast<Eigen::Index>(i))) {
      failures.push_back("result objectives of member " + std::to_string(i) +
                         " differ from the problem's evaluation of its genome (internal, "
                         "minimised sense)");
      return;
    }
  }
}

}  // namespace

std::vector<std::string> check_algorithm_conformance(const Algorithm& algorithm,
                                                     const Problem& problem,
                                                     const RunLimits& limits, std::uint64_t seed) {
  std::vector<std::string> failures;
  if (algorithm.description().empty()) failures.push_back("description() is empty");
  const std::unique_ptr<Shaper> raw = builtin_shaper_registry().make("none");
  const Observed first = observe(algorithm, problem, *raw, limits, seed);
  check_log(first, limits, failures);
  check_metrics(algorithm, first, limits, failures);
  check_result(first.result, problem, failures);
  const Observed again = observe(algorithm, problem, *raw, limits, seed);
  if (again.result.genomes != first.result.genomes ||
      again.result.objectives != first.result.objectives || !same_log(first.log, again.log)) {
    failures.push_back("two runs with seed " + std::to_string(seed) +
                       " differ; expected identical results and logs");
  }
  return failures;
}

}  // namespace moshape
