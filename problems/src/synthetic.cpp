#include <moshape/problems/synthetic.hpp>

#include <algorithm>
#include <cctype>

#include <memory>

#include <moshape/core/errors.hpp>
#include <moshape/core/indicators.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/text.hpp>
#include <moshape/problems/dtlz.hpp>
#include <moshape/problems/zdt.hpp>

namespace moshape {
namespace {

constexpr ZdtFunction zdt_functions[] = {ZdtFunction::zdt1, ZdtFunction::zdt2, ZdtFunction::zdt3,
                                         ZdtFunction::zdt4, ZdtFunction::zdt6};

std::string lower_case(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

}  // namespace

std::vector<std::string> synthetic_problem_names() {
  std::vector<std::string> names;
  for (const ZdtFunction function : zdt_functions)
    names.push_back(to_string(function));
  for (int number = 1; number <= 7; ++number)
    names.push_back("dtlz" + std::to_string(number));
  return names;
}

Problem make_synthetic_problem(const std::string& name, const SyntheticOptions& options) {
  const std::string key = lower_case(name);
  for (const ZdtFunction function : zdt_functions) {
    if (key != to_string(function)) continue;
    if (options.objectives != 0 && options.objectives != 2) {
      throw InvalidArgument(invalid_field(key, "objectives", options.objectives,
                                          "2 (ZDT problems have exactly 2 objectives)"));
    }
    return ZdtProblem(function, options.variables);
  }
  for (int number = 1; number <= 7; ++number) {
    if (key != "dtlz" + std::to_string(number)) continue;
    return DtlzProblem(number, options.objectives == 0 ? 3 : options.objectives, options.variables);
  }
  throw InvalidArgument("unknown synthetic problem '" + name +
                        "'; known problems: " + join(synthetic_problem_names()));
}

bool is_synthetic(const Problem& problem) {
  return problem.extract<ZdtProblem>() != nullptr || problem.extract<DtlzProblem>() != nullptr;
}

ObjectiveMatrix synthetic_pareto_front(const Problem& problem, std::size_t points) {
  if (const auto* zdt = problem.extract<ZdtProblem>()) return zdt->pareto_front(points);
  if (const auto* dtlz = problem.extract<DtlzProblem>()) return dtlz->pareto_front(points);
  throw InvalidArgument("problem '" + problem.name() +
                        "' is not a synthetic problem, so it has no analytic Pareto front");
}

ObjectiveMatrix true_front_sample(const Problem& problem) {
  return synthetic_pareto_front(problem, true_front_sample_points);
}

std::vector<ObjectiveMetric> true_front_metrics(const Problem& problem) {
  // One sample per run, shared by the three metrics' functions (and their copies).
  const auto front = std::make_shared<const ObjectiveMatrix>(true_front_sample(problem));
  const auto of_front = [front](double (*indicator)(ObjectiveView, ObjectiveView)) {
    return [front, indicator](const ObjectiveMatrix& raw) {
      const std::vector<std::size_t> members = distinct_non_dominated(raw).members;
      ObjectiveMatrix points(static_cast<Eigen::Index>(members.size()), raw.cols());
      for (std::size_t i = 0; i < members.size(); ++i)
        points.row(static_cast<Eigen::Index>(i)) = raw.row(static_cast<Eigen::Index>(members[i]));
      return indicator(points, *front);
    };
  };
  const std::string sample = "the true front's " + std::to_string(front->rows()) + "-point sample";
  return {
      {{"igd", "IGD: mean distance from " + sample + " to the nearest front member", Better::lower},
       of_front(&igd)},
      {{"igd_plus",
        "IGD+: as IGD with only the amounts by which a member is worse counted (Ishibuchi et al. "
        "2015)",
        Better::lower},
       of_front(&igd_plus)},
      {{"epsilon",
        "additive epsilon: the least shift that makes the front weakly dominate " + sample,
        Better::lower},
       of_front(&additive_epsilon)},
  };
}

Vector synthetic_reference_point(const Problem& problem) {
  if (const auto* zdt = problem.extract<ZdtProblem>()) return zdt->reference_point();
  if (const auto* dtlz = problem.extract<DtlzProblem>()) return dtlz->reference_point();
  throw InvalidArgument("problem '" + problem.name() +
                        "' is not a synthetic problem, so it has no default reference point");
}

}  // namespace moshape
