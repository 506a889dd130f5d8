#pragma once
/// \file
/// The shaping-rule registry: turns a spec string such as "entropy-bonus:beta=0.05,k=5" into a
/// Shaper. Each rule declares its typed parameters (ParameterSpec, core/parameters.hpp, the same
/// declarations algorithms and problems use); the registry checks names, types and ranges and
/// reports what exists when a name or parameter is unknown.

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <moshape/core/parameters.hpp>
#include <moshape/shaping/shaper.hpp>

namespace moshape {

/// The checked parameter values of one spec, every parameter present (defaults filled in).
class ShaperParameters {
 public:
  /// Holds `values` (parameter name to text) of `rule` as given: ShaperRegistry::parse()
  /// checks them against `specs` and fills in the defaults before it builds one.
  ShaperParameters(std::string rule, std::vector<ParameterSpec> specs,
                   std::map<std::string, std::string> values);

  /// The value of real parameter `name`; throws InvalidArgument if there is no such one.
  double real(const std::string& name) const;
  /// The value of integer parameter `name`; throws InvalidArgument if there is no such one.
  int integer(const std::string& name) const;
  /// The value of choice parameter `name`; throws InvalidArgument if there is no such one.
  const std::string& choice(const std::string& name) const;
  const std::string& rule_name() const { return rule_; }  ///< the rule they belong to

  /// "rule:p1=v1,p2=v2" with every parameter in declaration order: parsing it gives the same
  /// parameters even if defaults change later, so run records stay exact.
  std::string canonical_spec() const;

 private:
  const std::string& raw(const std::string& name) const;

  std::string rule_;
  std::vector<ParameterSpec> specs_;
  std::map<std::string, std::string> values_;
};

/// A named shaping rule: its parameters and how to build a shaper from checked values.
struct ShapingRule {
  std::string name;                       ///< the spec's name part; no ':' ',' '='
  std::string summary;                    ///< one line for `moshape shapers`
  std::vector<ParameterSpec> parameters;  ///< in the order canonical specs list them
  std::function<std::unique_ptr<Shaper>(const ShaperParameters&)> make;  ///< the factory
};

/// Rules by name: builds shapers from spec strings, checking every parameter.
class ShaperRegistry {
 public:
  /// An empty registry; see builtin_shaper_registry() for the one with moshape's rules.
  ShaperRegistry() = default;

  /// Adds a rule. Throws InvalidArgument when the name is taken, empty, or contains ':' ',' '='.
  void add(ShapingRule rule);

  /// Parses "name" or "name:key=value,key=value" (the grammar of core's parse_spec: blanks
  /// trimmed, a key given twice refused) and builds the shaper. Throws InvalidArgument
  /// listing the known rules (unknown name) or the rule's parameters (unknown parameter), or
  /// naming the parameter, the bad value and the rule it breaks.
  std::unique_ptr<Shaper> make(const std::string& spec) const;

  /// Parses and checks a spec without building it.
  ShaperParameters parse(const std::string& spec) const;

  bool contains(const std::string& name) const { return rules_.count(name) > 0; }  ///< a rule
  std::vector<std::string> names() const;  ///< the rules' names, sorted
  /// The rule called `name`; throws InvalidArgument listing the known rules otherwise.
  const ShapingRule& rule(const std::string& name) const;

  /// Help text: every rule with its parameters, defaults and ranges.
  std::string describe() const;

 private:
  std::map<std::string, ShapingRule> rules_;
};

/// A registry holding the built-in rules: none, entropy-bonus, entropy-objective, novelty-bonus.
ShaperRegistry builtin_shaper_registry();

}  // namespace moshape
