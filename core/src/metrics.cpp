#include <moshape/core/metrics.hpp>

#include <algorithm>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>

namespace moshape {

std::string to_string(Better better) {
  return better == Better::higher ? "higher" : "lower";
}

const std::vector<std::string>& reserved_metric_names() {
  // generations.csv's and summary.csv's own columns (and the labels summary.csv starts with).
  static const std::vector<std::string> names = {"generation",
                                                 "evaluations",
                                                 "hypervolume",
                                                 "front_size",
                                                 "seconds",
                                                 "refinement_evaluations",
                                                 "refinement_nonfinite",
                                                 "entropy",
                                                 "config",
                                                 "problem",
                                                 "algorithm",
                                                 "variant",
                                                 "shaping",
                                                 "refine",
                                                 "seed",
                                                 "generations"};
  return names;
}

std::string MetricSpec::validation_error() const {
  constexpr std::size_t longest = 40;
  const bool well_formed = !name.empty() && name.size() <= longest && name.front() >= 'a' &&
                           name.front() <= 'z' && std::all_of(name.begin(), name.end(), [](char c) {
                             return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
                           });
  if (!well_formed) {
    return invalid_text("metric", "name", name,
                        "a lower-case letter, then lower-case letters, digits or '_', at most " +
                            std::to_string(longest) + " characters");
  }
  const std::vector<std::string>& reserved = reserved_metric_names();
  if (std::find(reserved.begin(), reserved.end(), name) != reserved.end()) {
    return invalid_text("metric", "name", name,
                        "a name that is not a column every run has (" + join(reserved) + ")");
  }
  if (description.empty() || description.find('\n') != std::string::npos) {
    return "metric '" + name + "': description = '" + description +
           "' is invalid; expected one non-empty line";
  }
  return {};
}

void MetricSpec::validate() const {
  const std::string error = validation_error();
  if (!error.empty()) throw InvalidArgument(error);
}

void check_metric_declarations(const std::vector<MetricSpec>& metrics,
                               const std::vector<std::string>& owners) {
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    const std::string error = metrics[i].validation_error();
    if (!error.empty()) throw InvalidArgument(owners[i] + ": " + error);
    for (std::size_t j = 0; j < i; ++j) {
      if (metrics[j].name != metrics[i].name) continue;
      throw InvalidArgument("metric '" + metrics[i].name + "' is declared by " + owners[j] +
                            " and by " + owners[i] + "; expected one declaration per name");
    }
  }
}

}  // namespace moshape
