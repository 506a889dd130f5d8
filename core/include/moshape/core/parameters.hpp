#pragma once
/// \file
/// Typed parameters of named components, one grammar and one set of rules for all of them:
/// shaping rules (`entropy-bonus:beta=0.05,k=5`), algorithms (`nsga2:survival=crowding`) and
/// problems (`dtlz2:objectives=3`) declare their parameters as ParameterSpec lists; a spec string
/// (parse_spec's grammar) is checked against them here, defaults filled in, and the values read
/// back typed. Messages name the component ("algorithm 'nsga2'"), the parameter, the bad value
/// and the range or choices, so every registry words its refusals the same way.

#include <limits>
#include <map>
#include <string>
#include <vector>

#include <moshape/core/spec.hpp>

namespace moshape {

/// The type of a parameter's values: a real number, an int, or one of listed words.
enum class ParameterKind { real, integer, choice };

/// One typed parameter. Ranges are inclusive; `choices` applies to choice parameters. An integer
/// parameter's range is clamped to int's (the type ParameterValues::integer returns), and its
/// values are read exactly as digits ("5", not "5.0" or "1e3").
struct ParameterSpec {
  std::string name;                          ///< the key in specs: `component:name=value`
  ParameterKind kind = ParameterKind::real;  ///< how values are read and checked
  std::string default_value;                 ///< as text, checked like a given value
  std::string help;                          ///< one line for the listing commands
  double minimum = -std::numeric_limits<double>::infinity();  ///< smallest value allowed
  double maximum = std::numeric_limits<double>::infinity();   ///< largest value allowed
  std::vector<std::string> choices;                           ///< the allowed words
};

/// Builders of parameter specs, so each declaration reads as one line per parameter.
ParameterSpec real_parameter(std::string name, std::string default_value, std::string help,
                             double minimum = -std::numeric_limits<double>::infinity(),
                             double maximum = std::numeric_limits<double>::infinity());
/// See real_parameter().
ParameterSpec integer_parameter(std::string name, std::string default_value, std::string help,
                                double minimum = -std::numeric_limits<double>::infinity(),
                                double maximum = std::numeric_limits<double>::infinity());
/// See real_parameter().
ParameterSpec choice_parameter(std::string name, std::string default_value, std::string help,
                               std::vector<std::string> choices);

/// "an integer in [1, 10]", "a number >= 0", "one of: a, b": what `spec` accepts.
std::string parameter_rule(const ParameterSpec& spec);

/// Throws InvalidArgument "<owner>: <name> = '<value>' is invalid; expected <rule>" unless
/// `value` is acceptable for `spec`; `owner` names the component, e.g. "algorithm 'nsga2'".
void check_parameter_value(const std::string& owner, const ParameterSpec& spec,
                           const std::string& value);

/// `text` as an int when it is one exactly (digits, optional sign); false otherwise.
bool parse_integer_text(const std::string& text, int& value);
/// `text` as a finite double (an optional leading '+'); false otherwise.
bool parse_real_text(const std::string& text, double& value);

/// The checked values of one spec of a component, every declared parameter present.
class ParameterValues {
 public:
  ParameterValues() = default;
  /// `kind` words the component ("algorithm", "problem"); the values are taken as given:
  /// parse_parameters() checks them.
  ParameterValues(std::string kind, std::string name, std::vector<ParameterSpec> specs,
                  std::map<std::string, std::string> values);

  const std::string& name() const { return name_; }                   ///< the component's
  const std::vector<ParameterSpec>& specs() const { return specs_; }  ///< as declared
  std::string owner() const;  ///< "<kind> '<name>'", as messages name it
  /// Whether the component declares `parameter`.
  bool has(const std::string& parameter) const { return values_.count(parameter) > 0; }

  double real(const std::string& parameter) const;  ///< throws when there is no such one
  int integer(const std::string& parameter) const;  ///< throws when there is no such one
  /// The value as text (a choice parameter's word); throws when there is no such one.
  const std::string& text(const std::string& parameter) const;

  /// A copy with `parameter` (declared, else InvalidArgument) set to `value`, checked.
  ParameterValues with(const std::string& parameter, const std::string& value) const;

  /// "name:p1=v1,p2=v2" with every parameter in declaration order, leaving out those named in
  /// `leave_out` (and the ':' when none is left): parsing it gives the same values even if
  /// defaults change later, so records stay exact.
  std::string canonical_spec(const std::vector<std::string>& leave_out = {}) const;

 private:
  std::string kind_;
  std::string name_;
  std::vector<ParameterSpec> specs_;
  std::map<std::string, std::string> values_;
};

/// Checks the parameters of `parsed` against `specs` (the component `kind` `parsed.name`
/// declares) and fills in the defaults. Throws InvalidArgument naming the component and the
/// unknown parameter (listing the known ones) or the bad value and its rule.
ParameterValues parse_parameters(const ParsedSpec& parsed, const std::string& kind,
                                 const std::vector<ParameterSpec>& specs);

/// Checks every default of `specs` (a registry refuses a component whose defaults break its own
/// rules), naming `owner`.
void check_parameter_defaults(const std::string& owner, const std::vector<ParameterSpec>& specs);

/// The listing of a component's parameters for `moshape shapers / algorithms / problems`: one
/// line each, "      name=default  help (choices or range)".
std::string describe_parameters(const std::vector<ParameterSpec>& specs);

}  // namespace moshape
