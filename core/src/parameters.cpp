#include <moshape/core/parameters.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <utility>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>

namespace moshape {
namespace {

// Exactly, digits only (an optional sign): "5", "+5", "-3"; not "5.0", "1e3" or "0x10".
bool parse_long(const std::string& text, long long& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  auto [end, error] = std::from_chars(first, last, value);
  return first != last && error == std::errc() && end == last;
}

// An integer parameter's declared range clamped to int's, so every accepted value fits the
// int that integer() returns.
std::pair<long long, long long> integer_range(const ParameterSpec& spec) {
  constexpr double low = std::numeric_limits<int>::min();
  constexpr double high = std::numeric_limits<int>::max();
  const double minimum = std::isnan(spec.minimum) ? low : std::clamp(spec.minimum, low, high);
  const double maximum = std::isnan(spec.maximum) ? high : std::clamp(spec.maximum, low, high);
  return {static_cast<long long>(std::ceil(minimum)), static_cast<long long>(std::floor(maximum))};
}

}  // namespace

bool parse_real_text(const std::string& text, double& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last && std::isfinite(value);
}

bool parse_integer_text(const std::string& text, int& value) {
  long long wide = 0;
  if (!parse_long(text, wide) || wide < std::numeric_limits<int>::min() ||
      wide > std::numeric_limits<int>::max()) {
    return false;
  }
  value = static_cast<int>(wide);
  return true;
}

ParameterSpec real_parameter(std::string name, std::string default_value, std::string help,
                             double minimum, double maximum) {
  return {std::move(name),
          ParameterKind::real,
          std::move(default_value),
          std::move(help),
          minimum,
          maximum,
          {}};
}

ParameterSpec integer_parameter(std::string name, std::string default_value, std::string help,
                                double minimum, double maximum) {
  ParameterSpec spec =
      real_parameter(std::move(name), std::move(default_value), std::move(help), minimum, maximum);
  spec.kind = ParameterKind::integer;
  return spec;
}

ParameterSpec choice_parameter(std::string name, std::string default_value, std::string help,
                               std::vector<std::string> choices) {
  ParameterSpec spec = real_parameter(std::move(name), std::move(default_value), std::move(help));
  spec.kind = ParameterKind::choice;
  spec.choices = std::move(choices);
  return spec;
}

std::string parameter_rule(const ParameterSpec& spec) {
  if (spec.kind == ParameterKind::choice) return "one of: " + join(spec.choices);
  if (spec.kind == ParameterKind::integer) {
    const auto [low, high] = integer_range(spec);
    return "an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
  }
  std::string rule = "a number";
  const bool has_min = std::isfinite(spec.minimum);
  const bool has_max = std::isfinite(spec.maximum);
  if (has_min && has_max) {
    rule += " in [" + format_value(spec.minimum) + ", " + format_value(spec.maximum) + "]";
  } else if (has_min) {
    rule += " >= " + format_value(spec.minimum);
  } else if (has_max) {
    rule += " <= " + format_value(spec.maximum);
  }
  return rule;
}

void check_parameter_value(const std::string& owner, const ParameterSpec& spec,
                           const std::string& value) {
  bool fits = false;
  switch (spec.kind) {
    case ParameterKind::real: {
      double number = 0.0;
      fits = parse_real_text(value, number) && number >= spec.minimum && number <= spec.maximum;
      break;
    }
    case ParameterKind::integer: {
      long long number = 0;
      const auto [low, high] = integer_range(spec);
      fits = parse_long(value, number) && number >= low && number <= high;
      break;
    }
    case ParameterKind::choice:
      fits = std::find(spec.choices.begin(), spec.choices.end(), value) != spec.choices.end();
      break;
  }
  if (!fits) throw InvalidArgument(invalid_text(owner, spec.name, value, parameter_rule(spec)));
}

void check_parameter_defaults(const std::string& owner, const std::vector<ParameterSpec>& specs) {
  for (const ParameterSpec& spec : specs)
    check_parameter_value(owner, spec, spec.default_value);
}

ParameterValues::ParameterValues(std::string kind, std::string name,
                                 std::vector<ParameterSpec> specs,
                                 std::map<std::string, std::string> values)
    : kind_(std::move(kind)),
      name_(std::move(name)),
      specs_(std::move(specs)),
      values_(std::move(values)) {}

std::string ParameterValues::owner() const {
  return kind_ + " '" + name_ + "'";
}

const std::string& ParameterValues::text(const std::string& parameter) const {
  const auto found = values_.find(parameter);
  if (found == values_.end()) {
    throw InvalidArgument(owner() + " has no parameter '" + parameter + "'");
  }
  return found->second;
}

double ParameterValues::real(const std::string& parameter) const {
  double value = 0.0;
  if (!parse_real_text(text(parameter), value)) {
    throw InvalidArgument(invalid_text(owner(), parameter, text(parameter), "a finite number"));
  }
  return value;
}

int ParameterValues::integer(const std::string& parameter) const {
  int value = 0;
  // Checked when parsed; values built by hand are checked here.
  if (!parse_integer_text(text(parameter), value)) {
    throw InvalidArgument(invalid_text(owner(), parameter, text(parameter),
                                       "an integer in [" +
                                           std::to_string(std::numeric_limits<int>::min()) + ", " +
                                           std::to_string(std::numeric_limits<int>::max()) + "]"));
  }
  return value;
}

ParameterValues ParameterValues::with(const std::string& parameter,
                                      const std::string& value) const {
  const auto spec = std::find_if(specs_.begin(), specs_.end(),
                                 [&](const ParameterSpec& p) { return p.name == parameter; });
  if (spec == specs_.end()) {
    throw InvalidArgument(owner() + " has no parameter '" + parameter + "'");
  }
  check_parameter_value(owner(), *spec, value);
  ParameterValues copy = *this;
  copy.values_[parameter] = value;
  return copy;
}

std::string ParameterValues::canonical_spec(const std::vector<std::string>& leave_out) const {
  std::string spec = name_;
  bool first = true;
  for (const ParameterSpec& parameter : specs_) {
    if (std::find(leave_out.begin(), leave_out.end(), parameter.name) != leave_out.end()) continue;
    spec += (first ? ":" : ",") + parameter.name + "=" + values_.at(parameter.name);
    first = false;
  }
  return spec;
}

ParameterValues parse_parameters(const ParsedSpec& parsed, const std::string& kind,
                                 const std::vector<ParameterSpec>& specs) {
  const std::string owner = kind + " '" + parsed.name + "'";
  std::map<std::string, std::string> values;
  for (const ParameterSpec& parameter : specs)
    values[parameter.name] = parameter.default_value;
  for (const auto& [key, value] : parsed.parameters) {
    const std::string& wanted = key;  // clang < 16 cannot capture a structured binding
    const auto parameter = std::find_if(specs.begin(), specs.end(),
                                        [&](const ParameterSpec& p) { return p.name == wanted; });
    if (parameter == specs.end()) {
      std::vector<std::string> known;
      for (const ParameterSpec& p : specs)
        known.push_back(p.name);
      throw InvalidArgument(owner + " has no parameter '" + key + "'; " +
                            (known.empty() ? std::string("it takes no parameters")
                                           : "its parameters: " + join(known)));
    }
    check_parameter_value(owner, *parameter, value);
    values[key] = value;
  }
  return ParameterValues(kind, parsed.name, specs, std::move(values));
}

std::string describe_parameters(const std::vector<ParameterSpec>& specs) {
  std::ostringstream out;
  for (const ParameterSpec& p : specs) {
    out << "      " << p.name << "=" << p.default_value << "  " << p.help;
    // Choices list their words; numbers their range, as a refusal would word it.
    out << " (" << (p.kind == ParameterKind::choice ? join(p.choices) : parameter_rule(p)) << ")";
    out << '\n';
  }
  return out.str();
}

}  // namespace moshape
