#include <moshape/problems/registry.hpp>

#include <algorithm>
#include <cctype>
#include <sstream>
#include <utility>

#include <moshape/core/errors.hpp>
#include <moshape/core/spec.hpp>
#include <moshape/core/text.hpp>
#include <moshape/problems/synthetic.hpp>

namespace moshape {
namespace {

std::string domain_who(const std::string& name) {
  return "problem '" + name + "'";
}

std::string lower_case(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::vector<std::string> hook_names(const ProblemDomain& domain) {
  std::vector<std::string> hooks;
  if (domain.reads_file) hooks.push_back("read from a file (--scenario)");
  if (domain.default_reference_point) hooks.push_back("default reference point");
  if (domain.agent_blocks) hooks.push_back("agent blocks (sbx-per-agent)");
  if (domain.extra_outputs) hooks.push_back("extra run files");
  if (domain.descriptors) hooks.push_back("behaviour descriptors");
  if (domain.outcomes) hooks.push_back("trial outcomes");
  if (domain.metrics) hooks.push_back("metrics");
  return hooks;
}

// The first `count` decision variables, in the problem's bounds.
BehaviourDescriptor leading_variables(const Problem& problem, Eigen::Index count, std::string name,
                                      std::string summary) {
  BehaviourDescriptor descriptor;
  descriptor.name = std::move(name);
  descriptor.summary = std::move(summary);
  for (Eigen::Index i = 0; i < count; ++i)
    descriptor.components.push_back("x" + std::to_string(i + 1));
  descriptor.lower = problem.bounds().lower.head(count);
  descriptor.upper = problem.bounds().upper.head(count);
  descriptor.describe = [count](const Vector& genome, const Evaluation&) {
    return Vector(genome.head(count));
  };
  return descriptor;
}

// What every synthetic problem offers: its first two decision variables (the default, a plane
// an archive can tile) and the whole decision vector.
std::vector<BehaviourDescriptor> decision_descriptor(const Problem& problem) {
  const Eigen::Index d = problem.dimension();
  return {leading_variables(problem, std::min<Eigen::Index>(2, d), "first-two-variables",
                            "the first two decision variables"),
          leading_variables(problem, d, "variables", "the decision vector")};
}

ProblemDomain synthetic_domain(const std::string& name) {
  ProblemDomain domain;
  domain.name = name;
  const bool zdt = name.rfind("zdt", 0) == 0;
  domain.summary = zdt ? "ZDT benchmark (Zitzler, Deb and Thiele 2000), 2 objectives, minimised"
                       : "DTLZ benchmark (Deb, Thiele, Laumanns and Zitzler 2005), minimised";
  domain.parameters = {
      integer_parameter("objectives", "0",
                        zdt ? "objectives (0 = 2; ZDT has only 2)" : "objectives (0 = 3)", 0),
      integer_parameter("variables", "0", "decision variables (0 = the standard count)", 0)};
  domain.make = [name](const ProblemSource& source) {
    return make_synthetic_problem(
        name, {static_cast<std::size_t>(source.parameters.integer("objectives")),
               static_cast<std::size_t>(source.parameters.integer("variables"))});
  };
  domain.default_reference_point = [](const Problem& problem) {
    const Vector reference = synthetic_reference_point(problem);
    return std::vector<double>(reference.data(), reference.data() + reference.size());
  };
  domain.descriptors = decision_descriptor;
  domain.metrics = true_front_metrics;
  return domain;
}

}  // namespace

void ProblemRegistry::add(ProblemDomain domain) {
  if (domain.name.empty() || domain.name.find_first_of(":,= \t") != std::string::npos) {
    throw InvalidArgument(
        "problem name '" + domain.name +
        "' is invalid; expected a non-empty name without ':', ',', '=' or blanks");
  }
  if (!domain.make) throw InvalidArgument(domain_who(domain.name) + " has no factory");
  check_parameter_defaults(domain_who(domain.name), domain.parameters);
  const std::string name = domain.name;
  if (!domains_.emplace(name, std::move(domain)).second) {
    throw InvalidArgument(domain_who(name) + " is already registered");
  }
}

const ProblemDomain* ProblemRegistry::find(const std::string& name) const {
  if (const auto exact = domains_.find(name); exact != domains_.end()) return &exact->second;
  const std::string wanted = lower_case(name);
  for (const auto& [known, domain] : domains_) {
    if (lower_case(known) == wanted) return &domain;
  }
  return nullptr;
}

bool ProblemRegistry::contains(const std::string& name) const {
  return find(name) != nullptr;
}

std::vector<std::string> ProblemRegistry::names() const {
  std::vector<std::string> names;
  for (const auto& entry : domains_)
    names.push_back(entry.first);
  return names;
}

const ProblemDomain& ProblemRegistry::domain(const std::string& name) const {
  const ProblemDomain* found = find(name);
  if (found == nullptr) {
    throw InvalidArgument("problem = '" + name + "' is unknown; expected one of: " + join(names()));
  }
  return *found;
}

ParameterValues ProblemRegistry::parse(const std::string& spec) const {
  ParsedSpec parsed = parse_spec(spec, "problem spec");
  parsed.name = domain(parsed.name).name;  // the registered spelling
  return parse_parameters(parsed, "problem", domain(parsed.name).parameters);
}

Problem ProblemRegistry::make(const std::string& spec, const std::string& file,
                              const std::string& file_text) const {
  const ParameterValues values = parse(spec);
  const ProblemDomain& found = domain(values.name());
  if (found.reads_file && file.empty()) {
    throw InvalidArgument(domain_who(found.name) +
                          " is read from a file; expected a scenario (--scenario FILE)");
  }
  return found.make(ProblemSource{values, file, file_text});
}

std::string ProblemRegistry::describe() const {
  std::ostringstream out;
  for (const auto& [name, domain] : domains_) {
    out << "  " << name << ": " << domain.summary << '\n' << describe_parameters(domain.parameters);
    const std::vector<std::string> hooks = hook_names(domain);
    if (!hooks.empty()) out << "      (" << join(hooks) << ")\n";
  }
  return out.str();
}

void register_synthetic_problems(ProblemRegistry& registry) {
  for (const std::string& name : synthetic_problem_names())
    registry.add(synthetic_domain(name));
}

}  // namespace moshape
