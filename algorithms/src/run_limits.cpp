#include <cmath>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/core/errors.hpp>

namespace moshape {

std::string RunLimits::validation_error() const {
  if (generations == 0 && evaluations == 0) {
    return "run limits: generations = 0 and evaluations = 0 is invalid; expected at least one "
           "of them > 0";
  }
  for (Eigen::Index i = 0; i < reference_point.size(); ++i) {
    if (!std::isfinite(reference_point[i])) {
      return "run limits: reference_point[" + std::to_string(i) +
             "] = " + std::to_string(reference_point[i]) + " is invalid; expected a finite value";
    }
  }
  for (const ObjectiveMetric& metric : metrics) {
    const std::string error = metric.spec.validation_error();
    if (!error.empty()) return "run limits: " + error;
    if (!metric.compute) {
      return "run limits: metric '" + metric.spec.name + "' has no compute function";
    }
  }
  return {};
}

void RunLimits::validate() const {
  if (auto error = validation_error(); !error.empty()) throw InvalidArgument(error);
}

}  // namespace moshape
