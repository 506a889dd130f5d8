#include <moshape/shaping/registry.hpp>

#include <algorithm>
#include <limits>
#include <sstream>
#include <utility>

#include <moshape/core/errors.hpp>
#include <moshape/core/spec.hpp>
#include <moshape/core/text.hpp>
#include <moshape/shaping/builtin.hpp>

namespace moshape {
namespace {

std::string rule_who(const std::string& rule) {
  return "shaping rule '" + rule + "'";
}

}  // namespace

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
  parse_real_text(raw(name), value);  // checked when the parameters were built
  return value;
}

int ShaperParameters::integer(const std::string& name) const {
  const std::string& text = raw(name);
  int value = 0;
  // Checked when parsed; parameters built by hand are checked here.
  if (!parse_integer_text(text, value)) {
    throw InvalidArgument(invalid_text(rule_who(rule_), name, text,
                                       "an integer in [" +
                                           std::to_string(std::numeric_limits<int>::min()) + ", " +
                                           std::to_string(std::numeric_limits<int>::max()) + "]"));
  }
  return value;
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
  check_parameter_defaults(rule_who(rule.name), rule.parameters);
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
  const ParameterValues values = parse_parameters(parsed, "shaping rule", found.parameters);
  std::map<std::string, std::string> texts;
  for (const ParameterSpec& parameter : found.parameters)
    texts[parameter.name] = values.text(parameter.name);
  return ShaperParameters(parsed.name, found.parameters, std::move(texts));
}

std::unique_ptr<Shaper> ShaperRegistry::make(const std::string& spec) const {
  const ShaperParameters parameters = parse(spec);
  return rule(parameters.rule_name()).make(parameters);
}

std::string ShaperRegistry::describe() const {
  std::ostringstream out;
  for (const auto& [name, rule] : rules_) {
    out << "  " << name << ": " << rule.summary << '\n' << describe_parameters(rule.parameters);
    // What its default instance says of itself: whether a host that shapes individuals one at a
    // time (a pagmo2 problem) can apply it, and which metrics it adds.
    try {
      const std::unique_ptr<Shaper> shaper = make(name);
      const ShaperScope scope = shaper->scope();
      out << "      (shapes "
          << (scope.population ? "against the whole population" : "each individual alone")
          << (scope.progress ? ", reads the run's progress" : "");
      std::vector<std::string> metrics;
      for (const MetricSpec& metric : shaper->metrics())
        metrics.push_back(metric.name);
      if (!metrics.empty()) out << "; metrics: " << join(metrics);
      out << ")\n";
    } catch (const std::exception&) {
      // A rule whose defaults do not build says nothing more here; make() names its error.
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
