#include <moshape/shaping/registry.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include <moshape/core/errors.hpp>
#include <moshape/core/spec.hpp>
#include <moshape/core/text.hpp>
#include <moshape/shaping/builtin.hpp>

namespace moshape {
namespace {

bool parse_real(const std::string& text, double& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last && std::isfinite(value);
}

// Exactly, digits only (an optional sign): "5", "+5", "-3"; not "5.0", "1e3" or "0x10".
bool parse_integer(const std::string& text, long long& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  auto [end, error] = std::from_chars(first, last, value);
  return first != last && error == std::errc() && end == last;
}

// An integer parameter's declared range clamped to int's, so every accepted value fits the
// int that ShaperParameters::integer returns.
std::pair<long long, long long> integer_range(const ParameterSpec& spec) {
  constexpr double low = std::numeric_limits<int>::min();
  constexpr double high = std::numeric_limits<int>::max();
  const double minimum = std::isnan(spec.minimum) ? low : std::clamp(spec.minimum, low, high);
  const double maximum = std::isnan(spec.maximum) ? high : std::clamp(spec.maximum, low, high);
  return {static_cast<long long>(std::ceil(minimum)), static_cast<long long>(std::floor(maximum))};
}

std::string range_rule(const ParameterSpec& spec) {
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

std::string rule_who(const std::string& rule) {
  return "shaping rule '" + rule + "'";
}

// Throws unless `value` is acceptable for `spec`; the message names rule, parameter, value and
// the range or choices.
void check_value(const std::string& rule, const ParameterSpec& spec, const std::string& value) {
  const auto refuse = [&](const std::string& expected) {
    throw InvalidArgument(invalid_text(rule_who(rule), spec.name, value, expected));
  };
  switch (spec.kind) {
    case ParameterKind::real: {
      double number = 0.0;
      if (!parse_real(value, number) || number < spec.minimum || number > spec.maximum)
        refuse(range_rule(spec));
      return;
    }
    case ParameterKind::integer: {
      long long number = 0;
      const auto [low, high] = integer_range(spec);
      if (!parse_integer(value, number) || number < low || number > high) refuse(range_rule(spec));
      return;
    }
    case ParameterKind::choice:
      if (std::find(spec.choices.begin(), spec.choices.end(), value) == spec.choices.end())
        refuse("one of: " + join(spec.choices));
      return;
  }
}

}  // namespace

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

ShaperParameters::ShaperParameters(std::string rule, std::vector<ParameterSpec> specs,
                                   std::map<std::string, std::string> values)
    : rule_(std::move(rule)), specs_(std::move(specs)), values_(std::move(values)) {}

const std::string& ShaperParameters::raw(const std::string& name) const {
  const auto found = values_.find(name);
  if (found == values_.end()) {
    throw InvalidArgument(rule_who(rule_) + " has no parameter '" + name + "'");
  }
  return found->second;
}

double ShaperParameters::real(const std::string& name) const {
  double value = 0.0;
  parse_real(raw(name), value);  // checked when the parameters were built
  return value;
}

int ShaperParameters::integer(const std::string& name) const {
  const std::string& text = raw(name);
  long long value = 0;
  // Checked when parsed; parameters built by hand are checked here.
  if (!parse_integer(text, value) || value < std::numeric_limits<int>::min() ||
      value > std::numeric_limits<int>::max()) {
    throw InvalidArgument(invalid_text(rule_who(rule_), name, text,
                                       "an integer in [" +
                                           std::to_string(std::numeric_limits<int>::min()) + ", " +
                                           std::to_string(std::numeric_limits<int>::max()) + "]"));
  }
  return static_cast<int>(value);
}

const std::string& ShaperParameters::choice(const std::string& name) const {
  return raw(name);
}

std::string ShaperParameters::canonical_spec() const {
  std::string spec = rule_;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    spec += (i == 0 ? ":" : ",") + specs_[i].name + "=" + values_.at(specs_[i].name);
  }
  return spec;
}

void ShaperRegistry::add(ShapingRule rule) {
  if (rule.name.empty() || rule.name.find_first_of(":,= ") != std::string::npos) {
    throw InvalidArgument(
        "shaping rule name '" + rule.name +
        "' is invalid; expected a non-empty name without ':', ',', '=' or spaces");
  }
  if (!rule.make) throw InvalidArgument("shaping rule '" + rule.name + "' has no factory");
  for (const ParameterSpec& spec : rule.parameters)
    check_value(rule.name, spec, spec.default_value);
  const std::string name = rule.name;
  if (!rules_.emplace(name, std::move(rule)).second) {
    throw InvalidArgument("shaping rule '" + name + "' is already registered");
  }
}

std::vector<std::string> ShaperRegistry::names() const {
  std::vector<std::string> names;
  for (const auto& entry : rules_)
    names.push_back(entry.first);
  return names;
}

const ShapingRule& ShaperRegistry::rule(const std::string& name) const {
  const auto found = rules_.find(name);
  if (found == rules_.end()) {
    throw InvalidArgument("unknown shaping rule '" + name + "'; known rules: " + join(names()));
  }
  return found->second;
}

ShaperParameters ShaperRegistry::parse(const std::string& spec) const {
  const ParsedSpec parsed = parse_spec(spec, "shaping spec");
  const ShapingRule& found = rule(parsed.name);
  std::map<std::string, std::string> values;
  for (const ParameterSpec& parameter : found.parameters)
    values[parameter.name] = parameter.default_value;
  for (const auto& [key, value] : parsed.parameters) {
    const std::string& wanted = key;  // clang < 16 cannot capture a structured binding
    const auto parameter = std::find_if(found.parameters.begin(), found.parameters.end(),
                                        [&](const ParameterSpec& p) { return p.name == wanted; });
    if (parameter == found.parameters.end()) {
      std::vector<std::string> known;
      for (const ParameterSpec& p : found.parameters)
        known.push_back(p.name);
      throw InvalidArgument(rule_who(parsed.name) + " has no parameter '" + key + "'; " +
                            (known.empty() ? std::string("it takes no parameters")
                                           : "its parameters: " + join(known)));
    }
    check_value(parsed.name, *parameter, value);
    values[key] = value;
  }
  return ShaperParameters(parsed.name, found.parameters, std::move(values));
}

std::unique_ptr<Shaper> ShaperRegistry::make(const std::string& spec) const {
  const ShaperParameters parameters = parse(spec);
  return rule(parameters.rule_name()).make(parameters);
}

std::string ShaperRegistry::describe() const {
  std::ostringstream out;
  for (const auto& [name, rule] : rules_) {
    out << "  " << name << ": " << rule.summary << '\n';
    for (const ParameterSpec& p : rule.parameters) {
      out << "      " << p.name << "=" << p.default_value << "  " << p.help;
      if (p.kind == ParameterKind::choice) out << " (" << join(p.choices) << ")";
      out << '\n';
    }
  }
  return out.str();
}

ShaperRegistry builtin_shaper_registry() {
  ShaperRegistry registry;
  register_none(registry);
  register_entropy_bonus(registry);
  register_entropy_objective(registry);
  register_novelty_bonus(registry);
  return registry;
}

}  // namespace moshape
