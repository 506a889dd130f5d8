#include <moshape/shaping/conformance.hpp>

#include <memory>

#include <moshape/core/random.hpp>

namespace moshape {
namespace {

constexpr int generations = 4;

PopulationView view_of(const ConformancePopulation& population, int generation) {
  return {population.raw, population.behaviours, population.senses,
          static_cast<std::size_t>(generation), generation / double(generations - 1)};
}

// Outputs of `shaper` over the standard generations, starting at `first`.
std::vector<ObjectiveMatrix> run(Shaper& shaper, const ConformancePopulation& population,
                                 int first = 0) {
  std::vector<ObjectiveMatrix> outputs;
  for (int g = first; g < generations; ++g)
    outputs.push_back(shaper.shape(view_of(population, g)));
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

  std::unique_ptr<Shaper> first = shaper.clone();
  std::unique_ptr<Shaper> second = shaper.clone();
  const std::vector<ObjectiveMatrix> outputs = run(*first, population);
  check_shapes(outputs, population, who, problems);
  if (population.raw != untouched.raw) problems.push_back(who + " modified the raw objectives");
  for (std::size_t i = 0; i < population.behaviours.size(); ++i) {
    if (population.behaviours[i] != untouched.behaviours[i]) {
      problems.push_back(who + " modified behaviour " + std::to_string(i));
      break;
    }
  }
  if (run(*second, population) != outputs) {
    problems.push_back(who + " is not deterministic: two clones given the same calls differ");
  }

  // A clone taken after two generations must continue like the original.
  std::unique_ptr<Shaper> original = shaper.clone();
  run(*original, population, generations - 2);
  std::unique_ptr<Shaper> copy = original->clone();
  if (original->shape(view_of(population, 1)) != copy->shape(view_of(population, 1))) {
    problems.push_back(who + " clone() does not copy the shaper's state");
  }

  if (registry != nullptr) {
    try {
      std::unique_ptr<Shaper> parsed = registry->make(shaper.spec());
      if (parsed->spec() != shaper.spec()) {
        problems.push_back(who + " spec parses back as '" + parsed->spec() + "'");
      } else if (run(*parsed, population) != outputs) {
        problems.push_back(who + " rebuilt from its spec gives other outputs");
      }
    } catch (const std::exception& error) {
      problems.push_back(who + " spec does not parse: " + error.what());
    }
  }
  return problems;
}

}  // namespace moshape
