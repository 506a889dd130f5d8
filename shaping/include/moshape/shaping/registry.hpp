#pragma once
// The shaping-rule registry: turns a spec string such as "entropy-bonus:beta=0.05,k=5" into a
// Shaper. Each rule declares its typed parameters; the registry checks names, types and ranges
// and reports what exists when a name or parameter is unknown.

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <moshape/shaping/shaper.hpp>

namespace moshape {

enum class ParameterKind { real, integer, choice };

// One typed parameter of a rule. Ranges are inclusive; `choices` applies to choice parameters.
// An integer parameter's range is clamped to int's (the type ShaperParameters::integer returns),
// and its values are read exactly as digits ("5", not "5.0" or "1e3").
struct ParameterSpec {
  std::string name;
  ParameterKind kind = ParameterKind::real;
  std::string default_value;
  std::string help;
  double minimum = -std::numeric_limits<double>::infinity();
  double maximum = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;
};

// Builders of parameter specs, so each rule's declaration reads as one line per parameter.
ParameterSpec real_parameter(std::string name, std::string default_value, std::string help,
                             double minimum = -std::numeric_limits<double>::infinity(),
                             double maximum = std::numeric_limits<double>::infinity());
ParameterSpec integer_parameter(std::string name, std::string default_value, std::string help,
                                double minimum = -std::numeric_limits<double>::infinity(),
                                double maximum = std::numeric_limits<double>::infinity());
ParameterSpec choice_parameter(std::string name, std::string default_value, std::string help,
                               std::vector<std::string> choices);

// The checked parameter values of one spec, every parameter present (defaults filled in).
class ShaperParameters {
 public:
  ShaperParameters(std::string rule, std::vector<ParameterSpec> specs,
                   std::map<std::string, std::string> values);

  double real(const std::string& name) const;
  int integer(const std::string& name) const;
  const std::string& choice(const std::string& name) const;
  const std::string& rule_name() const { return rule_; }

  // "rule:p1=v1,p2=v2" with every parameter in declaration order: parsing it gives the same
  // parameters even if defaults change later, so run records stay exact.
  std::string canonical_spec() const;

 private:
  const std::string& raw(const std::string& name) const;

  std::string rule_;
  std::vector<ParameterSpec> specs_;
  std::map<std::string, std::string> values_;
};

struct ShapingRule {
  std::string name;
  std::string summary;
  std::vector<ParameterSpec> parameters;
  std::function<std::unique_ptr<Shaper>(const ShaperParameters&)> make;
};

class ShaperRegistry {
 public:
  // An empty registry; see builtin_shaper_registry() for the one with moshape's rules.
  ShaperRegistry() = default;

  // Adds a rule. Throws InvalidArgument when the name is taken, empty, or contains ':' ',' '='.
  void add(ShapingRule rule);

  // Parses "name" or "name:key=value,key=value" (the grammar of core's parse_spec: blanks
  // trimmed, a key given twice refused) and builds the shaper. Throws InvalidArgument
  // listing the known rules (unknown name) or the rule's parameters (unknown parameter), or
  // naming the parameter, the bad value and the rule it breaks.
  std::unique_ptr<Shaper> make(const std::string& spec) const;

  // Parses and checks a spec without building it.
  ShaperParameters parse(const std::string& spec) const;

  bool contains(const std::string& name) const { return rules_.count(name) > 0; }
  std::vector<std::string> names() const;
  const ShapingRule& rule(const std::string& name) const;

  // Help text: every rule with its parameters, defaults and ranges.
  std::string describe() const;

 private:
  std::map<std::string, ShapingRule> rules_;
};

// A registry holding the built-in rules: none, entropy-bonus, entropy-objective, novelty-bonus.
ShaperRegistry builtin_shaper_registry();

}  // namespace moshape
