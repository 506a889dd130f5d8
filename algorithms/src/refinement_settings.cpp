// RefinementSettings: validation, the algorithm table and the spec string.
#include <nlopt.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include <moshape/algorithms/refinement.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/spec.hpp>
#include <moshape/core/text.hpp>

#include "refinement_detail.hpp"

namespace moshape {
namespace {

constexpr const char* who = "refinement";

struct ShortName {
  const char* name;
  nlopt_algorithm algorithm;
};
constexpr ShortName short_names[] = {{"bobyqa", NLOPT_LN_BOBYQA},
                                     {"sbplx", NLOPT_LN_SBPLX},
                                     {"neldermead", NLOPT_LN_NELDERMEAD},
                                     {"cobyla", NLOPT_LN_COBYLA}};

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

// Local algorithms that run alone: LN_* and LD_*, but not the augmented-Lagrangian wrappers,
// which need a subsidiary optimiser.
bool usable_alone(const std::string& nlopt_name) {
  const bool local = nlopt_name.rfind("LN_", 0) == 0 || nlopt_name.rfind("LD_", 0) == 0;
  return local && nlopt_name.find("AUGLAG") == std::string::npos;
}

std::size_t parse_count(const std::string& key, const std::string& text) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    throw InvalidArgument(invalid_text(who, key, text, "a non-negative integer"));
  }
  return value;
}

double parse_real(const std::string& key, const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    throw InvalidArgument(invalid_text(who, key, text, "a number"));
  }
  return value;
}

}  // namespace

namespace detail {

std::optional<nlopt_algorithm> resolve_refinement_algorithm(const std::string& name) {
  const std::string key = lower(name);
  for (const ShortName& entry : short_names) {
    if (key == entry.name) return entry.algorithm;
  }
  const std::string nlopt_name = upper(name);
  if (!usable_alone(nlopt_name)) return std::nullopt;
  const int found = static_cast<int>(nlopt_algorithm_from_string(nlopt_name.c_str()));
  if (found < 0 || found >= static_cast<int>(NLOPT_NUM_ALGORITHMS)) return std::nullopt;
  return static_cast<nlopt_algorithm>(found);
}

std::string canonical_algorithm_name(nlopt_algorithm algorithm) {
  for (const ShortName& entry : short_names) {
    if (entry.algorithm == algorithm) return entry.name;
  }
  return nlopt_algorithm_to_string(algorithm);
}

}  // namespace detail

std::string to_string(RefinementObjectives objectives) {
  return objectives == RefinementObjectives::raw ? "raw" : "shaped";
}

RefinementObjectives refinement_objectives_from_string(const std::string& text) {
  if (text == "raw") return RefinementObjectives::raw;
  if (text == "shaped") return RefinementObjectives::shaped;
  throw InvalidArgument(invalid_text(who, "objectives", text, "one of: raw, shaped"));
}

std::vector<std::string> refinement_algorithm_names() {
  std::vector<std::string> names;
  for (const ShortName& entry : short_names)
    names.emplace_back(entry.name);
  for (int a = 0; a < static_cast<int>(NLOPT_NUM_ALGORITHMS); ++a) {
    const char* name = nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a));
    if (name != nullptr && usable_alone(name)) names.emplace_back(name);
  }
  return names;
}

std::vector<std::string> refinement_parameter_names() {
  return {"every", "members", "budget", "rho", "step", "objectives"};
}

std::string RefinementSettings::validation_error() const {
  if (!detail::resolve_refinement_algorithm(algorithm)) {
    return std::string(who) + ": algorithm = '" + algorithm +
           "' is unknown; expected one of: " + join(refinement_algorithm_names());
  }
  if (members < 1) return invalid_field(who, "members", members, "a number >= 1");
  if (budget < 1) return invalid_field(who, "budget", budget, "a number >= 1");
  if (!std::isfinite(rho) || rho < 0.0) {
    return invalid_field(who, "rho", rho, "a finite number >= 0");
  }
  if (!(step > 0.0 && step <= 0.5)) {
    return invalid_field(who, "step", step, "a number in (0, 0.5]");
  }
  return {};
}

void RefinementSettings::validate() const {
  if (auto error = validation_error(); !error.empty()) throw InvalidArgument(error);
}

std::string RefinementSettings::to_spec() const {
  const auto resolved = detail::resolve_refinement_algorithm(algorithm);
  const std::string name = resolved ? detail::canonical_algorithm_name(*resolved) : algorithm;
  return name + ":every=" + std::to_string(every) + ",members=" + std::to_string(members) +
         ",budget=" + std::to_string(budget) + ",rho=" + shortest_text(rho) +
         ",step=" + shortest_text(step) + ",objectives=" + to_string(objectives);
}

RefinementSettings parse_refinement_spec(const std::string& spec) {
  const ParsedSpec parsed = parse_spec(spec, "refinement spec");
  RefinementSettings settings;
  settings.algorithm = parsed.name;
  const auto resolved = detail::resolve_refinement_algorithm(settings.algorithm);
  if (!resolved) settings.validate();  // throws, listing the algorithms
  settings.algorithm = detail::canonical_algorithm_name(*resolved);
  for (const auto& [key, value] : parsed.parameters) {
    if (key == "every") {
      settings.every = parse_count(key, value);
    } else if (key == "members") {
      settings.members = parse_count(key, value);
    } else if (key == "budget") {
      settings.budget = parse_count(key, value);
    } else if (key == "rho") {
      settings.rho = parse_real(key, value);
    } else if (key == "step") {
      settings.step = parse_real(key, value);
    } else if (key == "objectives") {
      settings.objectives = refinement_objectives_from_string(value);
    } else {
      throw InvalidArgument(std::string(who) + ": unknown parameter '" + key + "' in '" + spec +
                            "'; expected one of: " + join(refinement_parameter_names()));
    }
  }
  settings.validate();
  return settings;
}

}  // namespace moshape
