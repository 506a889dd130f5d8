#include <moshape/shaping/conformance.hpp>

#include <memory>
#include <numeric>

#include <moshape/core/entropy.hpp>
#include <moshape/core/metrics.hpp>
#include <moshape/core/random.hpp>

namespace moshape {
namespace {

constexpr int generations = 4;

// The same individuals every generation, as the survivors of a run are: identities 0, 1, ...
// and ages equal to the generation.
struct ViewRows {
  std::vector<std::uint64_t> ids;
  std::vector<std::vector<std::size_t>> ages;  // per generation
  explicit ViewRows(std::size_t rows) : ids(rows), ages(generations) {
    std::iota(ids.begin(), ids.end(), std::uint64_t{0});
    for (int g = 0; g < generations; ++g)
      ages[static_cast<std::size_t>(g)].assign(rows, static_cast<std::size_t>(g));
  }
};

PopulationView view_of(const ConformancePopulation& population, const ViewRows& rows,
                       int generation, double progress = -1.0) {
  return {population.raw,
          population.behaviours,
          population.senses,
          static_cast<std::size_t>(generation),
          progress >= 0.0 ? progress : generation / double(generations - 1),
          {},
          rows.ids,
          rows.ages[static_cast<std::size_t>(generation)]};
}

// The population of one individual (row `i`), for the scope check.
ConformancePopulation only(const ConformancePopulation& population, Eigen::Index i) {
  ConformancePopulation one;
  one.raw = population.raw.row(i);
  one.behaviours = {population.behaviours[static_cast<std::size_t>(i)]};
  one.senses = population.senses;
  return one;
}

// What the rule declares and publishes must hold what it says (core/metrics.hpp, shaper.hpp),
// and its scope must be true of its outputs.
void check_declarations(const Shaper& shaper, const ConformancePopulation& population,
                        const ViewRows& rows, const std::string& who,
                        std::vector<std::string>& problems) {
  const std::vector<MetricSpec> declared = shaper.metrics();
  try {
    check_metric_declarations(declared, std::vector<std::string>(declared.size(), who));
  } catch (const std::exception& error) {
    problems.push_back(error.what());
  }
  std::unique_ptr<Shaper> probe = shaper.clone();
  for (int g = 0; g < generations; ++g) {
    probe->shape(view_of(population, rows, g));
    for (const auto& entry : probe->metric_values()) {
      const std::string& name = entry.first;
      const bool known = std::any_of(declared.begin(), declared.end(),
                                     [&](const MetricSpec& m) { return m.name == name; });
      if (!known)
        problems.push_back(who + " gave a value of metric '" + name + "' it does not declare");
    }
    const PublishedEntropies* published = probe->published_entropies();
    if (published == nullptr) continue;
    if (published->values.size() != population.raw.rows()) {
      problems.push_back(who + " published " + std::to_string(published->values.size()) +
                         " entropies for " + std::to_string(population.raw.rows()) +
                         " individuals");
      continue;
    }
    for (std::size_t i = 0; i < population.behaviours.size(); ++i) {
      if (published->values[static_cast<Eigen::Index>(i)] !=
          knn_entropy(population.behaviours[i], published->settings)) {
        problems.push_back(who + " published an entropy of individual " + std::to_string(i) +
                           " that knn_entropy() does not give");
        break;
      }
    }
  }
  const ShaperScope scope = shaper.scope();
  if (!scope.population) {
    // Each individual alone must be shaped as it is among the others.
    std::unique_ptr<Shaper> whole = shaper.clone();
    const ObjectiveMatrix together = whole->shape(view_of(population, rows, 1));
    for (Eigen::Index i = 0; i < population.raw.rows(); ++i) {
      std::unique_ptr<Shaper> single = shaper.clone();
      const ConformancePopulation one = only(population, i);
      const PopulationView alone{one.raw, one.behaviours, one.senses, 1,
                                 1 / double(generations - 1)};
      if (single->shape(alone) != together.row(i)) {
        problems.push_back(who + " says it needs no population, but individual " +
                           std::to_string(i) + " alone is shaped differently");
        break;
      }
    }
  }
  if (!scope.progress) {
    std::unique_ptr<Shaper> early = shaper.clone();
    std::unique_ptr<Shaper> late = shaper.clone();
    if (early->shape(view_of(population, rows, 1, 0.0)) !=
        late->shape(view_of(population, rows, 1, 1.0))) {
      problems.push_back(who +
                         " says it does not read the run's progress, but its output changes "
                         "with it");
    }
  }
}

// Outputs of `shaper` over the standard generations, starting at `first`.
std::vector<ObjectiveMatrix> run(Shaper& shaper, const ConformancePopulation& population,
                                 const ViewRows& rows, int first = 0) {
  std::vector<ObjectiveMatrix> outputs;
  for (int g = first; g < generations; ++g)
    outputs.push_back(shaper.shape(view_of(population, rows, g)));
  return outputs;
}

void check_shapes(const std::vector<ObjectiveMatrix>& outputs,
                  const ConformancePopulation& population, const std::string& who,
                  std::vector<std::string>& problems) {
  for (std::size_t g = 0; g < outputs.size(); ++g) {
    const ObjectiveMatrix& out = outputs[g];
    const std::string at = who + " at generation " + std::to_string(g) + ": ";
    if (out.rows() != population.raw.rows()) {
      problems.push_back(at + std::to_string(out.rows()) + " rows for " +
                         std::to_string(population.raw.rows()) + " individuals");
    }
    if (out.cols() < population.raw.cols()) {
      problems.push_back(at + std::to_string(out.cols()) + " columns, fewer than the " +
                         std::to_string(population.raw.cols()) + " raw objectives");
    }
    if (!out.allFinite()) problems.push_back(at + "output has NaN or infinite values");
  }
}

}  // namespace

ConformancePopulation make_conformance_population(Eigen::Index individuals, Eigen::Index objectives,
                                                  Eigen::Index samples, Eigen::Index features,
                                                  std::uint64_t seed) {
  Engine engine = make_engine(seed);
  ConformancePopulation population;
  population.raw.resize(individuals, objectives);
  for (Eigen::Index i = 0; i < population.raw.size(); ++i)
    population.raw.data()[i] = uniform01(engine);
  for (Eigen::Index i = 0; i < individuals; ++i) {
    SampleMatrix behaviour(samples, features);
    for (Eigen::Index j = 0; j < behaviour.size(); ++j)
      behaviour.data()[j] = uniform(engine, -5, 5);
    population.behaviours.push_back(behaviour);
  }
  population.senses.assign(static_cast<std::size_t>(objectives), Sense::minimise);
  if (objectives > 1) population.senses.back() = Sense::maximise;
  return population;
}

std::vector<std::string> check_shaper_conformance(const Shaper& shaper,
                                                  const ConformancePopulation& population,
                                                  const ShaperRegistry* registry) {
  std::vector<std::string> problems;
  const std::string who = "shaper '" + shaper.spec() + "'";
  const ConformancePopulation untouched = population;
  const ViewRows rows(static_cast<std::size_t>(population.raw.rows()));

  std::unique_ptr<Shaper> first = shaper.clone();
  std::unique_ptr<Shaper> second = shaper.clone();
  const std::vector<ObjectiveMatrix> outputs = run(*first, population, rows);
  check_shapes(outputs, population, who, problems);
  if (population.raw != untouched.raw) problems.push_back(who + " modified the raw objectives");
  for (std::size_t i = 0; i < population.behaviours.size(); ++i) {
    if (population.behaviours[i] != untouched.behaviours[i]) {
      problems.push_back(who + " modified behaviour " + std::to_string(i));
      break;
    }
  }
  if (run(*second, population, rows) != outputs) {
    problems.push_back(who + " is not deterministic: two clones given the same calls differ");
  }

  // A clone taken after two generations must continue like the original.
  std::unique_ptr<Shaper> original = shaper.clone();
  run(*original, population, rows, generations - 2);
  std::unique_ptr<Shaper> copy = original->clone();
  if (original->shape(view_of(population, rows, 1)) != copy->shape(view_of(population, rows, 1))) {
    problems.push_back(who + " clone() does not copy the shaper's state");
  }

  check_declarations(shaper, population, rows, who, problems);

  if (registry != nullptr) {
    try {
      std::unique_ptr<Shaper> parsed = registry->make(shaper.spec());
      if (parsed->spec() != shaper.spec()) {
        problems.push_back(who + " spec parses back as '" + parsed->spec() + "'");
      } else if (run(*parsed, population, rows) != outputs) {
        problems.push_back(who + " rebuilt from its spec gives other outputs");
      }
    } catch (const std::exception& error) {
      problems.push_back(who + " spec does not parse: " + error.what());
    }
  }
  return problems;
}

}  // namespace moshape
