#include <moshape/algorithms/registry.hpp>

#include <sstream>
#include <utility>

#include <moshape/algorithms/mome.hpp>
#include <moshape/algorithms/nsga2.hpp>
#include <moshape/algorithms/spea2.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/spec.hpp>
#include <moshape/core/text.hpp>

namespace moshape {
namespace {

std::string type_who(const std::string& name) {
  return "algorithm '" + name + "'";
}

std::unique_ptr<Algorithm> make_nsga2(const ParameterValues& values,
                                      const AlgorithmContext& context) {
  Nsga2Settings settings;
  settings.population = context.population;
  settings.threads = context.threads;
  settings.variation = context.variation;
  settings.refinement = context.refinement;
  // The choices were checked against these names when the spec was parsed.
  settings.survival = *nsga2_survival_from_name(values.text("survival"));
  settings.duplicates = *nsga2_duplicates_from_name(values.text("duplicates"));
  return std::make_unique<Nsga2>(settings);
}

std::unique_ptr<Algorithm> make_spea2(const ParameterValues& values,
                                      const AlgorithmContext& context) {
  Spea2Settings settings;
  settings.population = context.population;
  settings.archive = static_cast<std::size_t>(values.integer("archive"));
  settings.threads = context.threads;
  settings.variation = context.variation;
  settings.refinement = context.refinement;
  return std::make_unique<Spea2>(settings);
}

std::unique_ptr<Algorithm> make_mome(const ParameterValues& values,
                                     const AlgorithmContext& context) {
  if (!context.descriptor) {
    throw InvalidArgument(
        "algorithm 'mome' keys its cells on a behaviour descriptor; expected a "
        "run whose problem offers one (the run's `descriptor`)");
  }
  MomeSettings settings;
  settings.population = context.population;
  settings.cells = static_cast<std::size_t>(values.integer("cells"));
  settings.front = static_cast<std::size_t>(values.integer("front"));
  settings.batch = static_cast<std::size_t>(values.integer("batch"));
  settings.cvt_samples = static_cast<std::size_t>(values.integer("cvt_samples"));
  settings.threads = context.threads;
  settings.variation = context.variation;
  settings.descriptor = *context.descriptor;
  return std::make_unique<Mome>(settings);
}

// SPEA2's archive = 0 means the population size: written out, as run records always were.
ParameterValues resolve_spea2(const ParameterValues& values, const AlgorithmContext& context) {
  if (values.integer("archive") != 0) return values;
  return values.with("archive", std::to_string(context.population));
}

}  // namespace

void AlgorithmRegistry::add(AlgorithmType type) {
  if (type.name.empty() || type.name.find_first_of(":,= \t") != std::string::npos) {
    throw InvalidArgument(
        "algorithm name '" + type.name +
        "' is invalid; expected a non-empty name without ':', ',', '=' or blanks");
  }
  if (!type.make) throw InvalidArgument(type_who(type.name) + " has no factory");
  check_parameter_defaults(type_who(type.name), type.parameters);
  const std::string name = type.name;
  if (!types_.emplace(name, std::move(type)).second) {
    throw InvalidArgument(type_who(name) + " is already registered");
  }
}

std::vector<std::string> AlgorithmRegistry::names() const {
  std::vector<std::string> names;
  for (const auto& entry : types_)
    names.push_back(entry.first);
  return names;
}

const AlgorithmType& AlgorithmRegistry::type(const std::string& name) const {
  const auto found = types_.find(name);
  if (found == types_.end()) {
    throw InvalidArgument("algorithm = '" + name +
                          "' is unknown; expected one of: " + join(names()));
  }
  return found->second;
}

ParameterValues AlgorithmRegistry::parse(const std::string& spec) const {
  const ParsedSpec parsed = parse_spec(spec, "algorithm spec");
  return parse_parameters(parsed, "algorithm", type(parsed.name).parameters);
}

std::unique_ptr<Algorithm> AlgorithmRegistry::make(const std::string& spec,
                                                   const AlgorithmContext& context) const {
  const ParameterValues values = parse(spec);
  const AlgorithmType& found = type(values.name());
  if (context.refinement && !found.refines_inside) {
    throw InvalidArgument(type_who(found.name) +
                          " does not refine inside a run; expected refine every = 0 (the final "
                          "front, after the run) or no refinement");
  }
  return found.make(values, context);
}

std::string AlgorithmRegistry::canonical_spec(const std::string& spec,
                                              const AlgorithmContext& context) const {
  const ParameterValues values = parse(spec);
  const AlgorithmType& found = type(values.name());
  return (found.resolve ? found.resolve(values, context) : values).canonical_spec();
}

std::string AlgorithmRegistry::describe() const {
  std::ostringstream out;
  for (const auto& [name, type] : types_) {
    out << "  " << name << ": " << type.summary << '\n' << describe_parameters(type.parameters);
  }
  return out.str();
}

void register_builtin_algorithms(AlgorithmRegistry& registry) {
  registry.add({"nsga2",
                "NSGA-II (Deb et al. 2002): non-dominated sorting and crowding of parents + "
                "offspring",
                {choice_parameter("survival", nsga2_survival_name(Nsga2Survival::crowding),
                                  "truncation of the last front: crowding (at once, Deb et al. "
                                  "2002) or pruning-crowding (least crowded one at a time, "
                                  "Kukkonen and Deb 2006)",
                                  nsga2_survival_names()),
                 choice_parameter("duplicates", nsga2_duplicates_name(Nsga2Duplicates::keep),
                                  "members whose objective vector equals an earlier member's: keep "
                                  "(ranked like any member) or last (ranked after every distinct "
                                  "member)",
                                  nsga2_duplicates_names())},
                make_nsga2,
                true,
                {}});
  registry.add({"spea2",
                "SPEA2 (Zitzler, Laumanns and Thiele 2001): strength fitness, density and an "
                "archive truncated by nearest-neighbour distances",
                {integer_parameter("archive", "0", "archive size (0 = the population size)", 0)},
                make_spea2,
                true,
                resolve_spea2});
  AlgorithmType mome;
  mome.name = "mome";
  mome.summary =
      "MOME (Pierrot et al. 2022), QDax's MOMERepertoire: a CVT archive over the run's behaviour "
      "descriptor (a fixed seed; k-means++ and Lloyd on cvt_samples uniform points), each cell a "
      "non-dominated set of at most `front` raw members; parents uniform over filled cells, then "
      "within the cell; a child no member dominates enters and removes those it dominates, "
      "unless its cell is full (then it is dropped); takes no shaping; defaults as QDax's "
      "example";
  mome.parameters = {integer_parameter("cells", "64", "CVT cells", 1, 1000000),
                     integer_parameter("front", "50", "members per cell at most", 1, 1000000),
                     integer_parameter("batch", "100", "offspring per generation", 1, 1e9),
                     integer_parameter("cvt_samples", "20000",
                                       "uniform samples k-means runs on (>= cells)", 1, 1e8)};
  mome.make = make_mome;
  mome.uses_descriptor = true;
  registry.add(std::move(mome));
}

AlgorithmRegistry builtin_algorithm_registry() {
  AlgorithmRegistry registry;
  register_builtin_algorithms(registry);
  return registry;
}

}  // namespace moshape
