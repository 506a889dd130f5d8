#include <moshape/shaping/registry.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include <moshape/core/errors.hpp>
#include <moshape/shaping/builtin.hpp>

namespace moshape {
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items)
    text += (text.empty() ? "" : ", ") + item;
  return text;
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

bool parse_real(const std::string& text, double& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last && std::isfinite(value);
}

std::string format_bound(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string range_rule(const ParameterSpec& spec, const char* what) {
  std::string rule = std::string("expected ") + what;
  const bool has_min = std::isfinite(spec.minimum);
  const bool has_max = std::isfinite(spec.maximum);
  if (has_min && has_max) {
    rule += " in [" + format_bound(spec.minimum) + ", " + format_bound(spec.maximum) + "]";
  } else if (has_min) {
    rule += " >= " + format_bound(spec.minimum);
  } else if (has_max) {
    rule += " <= " + format_bound(spec.maximum);
  }
  return rule;
}

// Throws unless `value` is acceptable for `spec`; the message names rule, parameter and value.
void check_value(const std::string& rule, const ParameterSpec& spec, const std::string& value) {
  const std::string where = "shaping rule '" + rule + "': " + spec.name + " = '" + value + "' ";
  switch (spec.kind) {
    case ParameterKind::real: {
      double number = 0.0;
      if (!parse_real(value, number)) throw InvalidArgument(where + "is not a finite number");
      if (number < spec.minimum || number > spec.maximum) {
        throw InvalidArgument(where + "is out of range; " + range_rule(spec, "a number"));
      }
      return;
    }
    case ParameterKind::integer: {
      double number = 0.0;
      if (!parse_real(value, number) || number != std::floor(number) ||
          value.find_first_of(".eE") != std::string::npos) {
        throw InvalidArgument(where + "is not an integer");
      }
      if (number < spec.minimum || number > spec.maximum) {
        throw InvalidArgument(where + "is out of range; " + range_rule(spec, "an integer"));
      }
      return;
    }
    case ParameterKind::choice:
      if (std::find(spec.choices.begin(), spec.choices.end(), value) == spec.choices.end()) {
        throw InvalidArgument(where + "is not one of: " + join(spec.choices));
      }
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
    throw InvalidArgument("shaping rule '" + rule_ + "' has no parameter '" + name + "'");
  }
  return found->second;
}

double ShaperParameters::real(const std::string& name) const {
  double value = 0.0;
  parse_real(raw(name), value);  // checked when the parameters were built
  return value;
}

int ShaperParameters::integer(const std::string& name) const {
  return static_cast<int>(real(name));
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
  const auto colon = spec.find(':');
  const std::string name = trim(spec.substr(0, colon));
  const ShapingRule& found = rule(name);
  std::map<std::string, std::string> values;
  for (const ParameterSpec& parameter : found.parameters)
    values[parameter.name] = parameter.default_value;
  if (colon != std::string::npos) {
    std::vector<std::string> given;
    std::stringstream list(spec.substr(colon + 1));
    std::string item;
    while (std::getline(list, item, ',')) {
      const auto equals = item.find('=');
      const std::string key = trim(item.substr(0, equals));
      if (equals == std::string::npos || key.empty()) {
        throw InvalidArgument("shaping spec '" + spec + "': '" + item +
                              "' is not of the form key=value");
      }
      const auto parameter = std::find_if(found.parameters.begin(), found.parameters.end(),
                                          [&](const ParameterSpec& p) { return p.name == key; });
      if (parameter == found.parameters.end()) {
        std::vector<std::string> known;
        for (const ParameterSpec& p : found.parameters)
          known.push_back(p.name);
        throw InvalidArgument("shaping rule '" + name + "' has no parameter '" + key + "'; " +
                              (known.empty() ? std::string("it takes no parameters")
                                             : "its parameters: " + join(known)));
      }
      if (std::find(given.begin(), given.end(), key) != given.end()) {
        throw InvalidArgument("shaping spec '" + spec + "' gives '" + key + "' twice");
      }
      given.push_back(key);
      const std::string value = trim(item.substr(equals + 1));
      check_value(name, *parameter, value);
      values[key] = value;
    }
  }
  return ShaperParameters(name, found.parameters, std::move(values));
}

std::unique_ptr<Shaper> ShaperRegistry::make(const std::string& spec) const {
  const ShaperParameters parameters = parse(spec);
  return rule(trim(spec.substr(0, spec.find(':')))).make(parameters);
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
