#include <moshape/pagmo/uda.hpp>

#include <pagmo/problem.hpp>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>
#include <moshape/pagmo/problem.hpp>
#include <moshape/runs/registries.hpp>

namespace moshape {
namespace {

// Any pagmo2 problem as a moshape Problem: its fitness as minimised objectives (counted in the
// population's fevals), the decision vector as the behaviour.
struct PagmoFitness {
  const pagmo::problem* problem = nullptr;
  Bounds bounds() const {
    const auto [lower, upper] = problem->get_bounds();
    return {Eigen::Map<const Vector>(lower.data(), static_cast<Eigen::Index>(lower.size())),
            Eigen::Map<const Vector>(upper.data(), static_cast<Eigen::Index>(upper.size()))};
  }
  std::vector<Sense> senses() const {
    return std::vector<Sense>(problem->get_nobj(), Sense::minimise);
  }
  std::string name() const { return problem->get_name(); }
  bool thread_safe() const {
    return problem->get_thread_safety() >= pagmo::thread_safety::constant;
  }
  Evaluation evaluate(const Vector& x) const {
    const pagmo::vector_double f =
        problem->fitness(pagmo::vector_double(x.data(), x.data() + x.size()));
    return {Eigen::Map<const Vector>(f.data(), static_cast<Eigen::Index>(f.size())), x.transpose()};
  }
};

std::string who(const std::string& algorithm, const std::string& shaping) {
  return "pagmo2 algorithm 'moshape " + algorithm + " + " + shaping + "'";
}

}  // namespace

MoshapeAlgorithm::MoshapeAlgorithm(std::string algorithm, std::string shaping, unsigned generations,
                                   unsigned seed)
    : algorithm_(std::move(algorithm)),
      shaping_(std::move(shaping)),
      generations_(generations),
      seed_(seed) {
  const Registries registries = builtin_registries();
  registries.algorithms.parse(algorithm_);
  registries.shapers.make(shaping_);
  if (generations_ == 0) {
    throw InvalidArgument(invalid_field(who(algorithm_, shaping_), "generations", 0, ">= 1"));
  }
}

void MoshapeAlgorithm::set_seed(unsigned seed) {
  seed_ = seed;
  evolves_ = 0;
}

std::string MoshapeAlgorithm::get_name() const {
  return "moshape " + algorithm_ + " + " + shaping_;
}

pagmo::population MoshapeAlgorithm::evolve(pagmo::population population) const {
  const std::string name = who(algorithm_, shaping_);
  pagmo::problem& pagmo_problem = population.get_problem();
  if (pagmo_problem.get_nc() > 0) {
    throw InvalidArgument(name + ": problem '" + pagmo_problem.get_name() +
                          "' has constraints; moshape's algorithms take none");
  }
  if (population.size() == 0) return population;
  const Registries registries = builtin_registries();
  AlgorithmContext context;
  context.population = population.size();
  context.objectives = pagmo_problem.get_nobj();
  const std::unique_ptr<Algorithm> algorithm = registries.algorithms.make(algorithm_, context);
  if (!algorithm->steps()) {
    throw InvalidArgument(name + ": '" + algorithm_ + "' does not step; expected nsga2 or spea2");
  }
  const std::unique_ptr<Shaper> shaper = registries.shapers.make(shaping_);

  // The evaluated population handed over: genomes, minimised objectives and behaviours.
  const PagmoProblem* own = pagmo_problem.extract<PagmoProblem>();
  if (own != nullptr && own->shaping() != nullptr) {
    throw InvalidArgument(name + ": problem '" + pagmo_problem.get_name() +
                          "' is shaped inside pagmo2; shape here instead (the UDA's shaping)");
  }
  const Problem problem = own != nullptr ? own->problem() : Problem(PagmoFitness{&pagmo_problem});
  InitialPopulation initial;
  for (const pagmo::vector_double& x : population.get_x())
    initial.genomes.push_back(
        Eigen::Map<const Vector>(x.data(), static_cast<Eigen::Index>(x.size())));
  initial.objectives.resize(static_cast<Eigen::Index>(population.size()),
                            static_cast<Eigen::Index>(problem.objective_count()));
  if (own != nullptr) {
    // A moshape problem's behaviours are not in the pagmo population: evaluated once more.
    const std::vector<Evaluation> evaluations = problem.evaluate_batch(initial.genomes);
    for (std::size_t i = 0; i < evaluations.size(); ++i) {
      initial.objectives.row(static_cast<Eigen::Index>(i)) = evaluations[i].objectives.transpose();
      initial.behaviours.push_back(evaluations[i].behaviour);
    }
    flip_to_minimisation(initial.objectives, problem.senses());
    pagmo_problem.increment_fevals(population.size());
  } else {
    for (std::size_t i = 0; i < population.size(); ++i) {
      const pagmo::vector_double& f = population.get_f()[i];
      for (std::size_t j = 0; j < f.size(); ++j)
        initial.objectives(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = f[j];
      initial.behaviours.push_back(initial.genomes[i].transpose());
    }
  }

  RunLimits limits;
  limits.generations = generations_;
  std::unique_ptr<Optimizer> optimizer;
  try {
    optimizer = algorithm->start(problem, *shaper, limits, seed_ + evolves_++, initial);
  } catch (const InvalidArgument& error) {
    throw InvalidArgument(name + ": " + error.what());
  }
  while (!optimizer->done())
    optimizer->step();
  const RunResult result = optimizer->result();
  if (result.genomes.size() != population.size()) {
    throw InvalidArgument(name + ": the algorithm returned " +
                          std::to_string(result.genomes.size()) + " members for a population of " +
                          std::to_string(population.size()) +
                          " (spea2 needs archive = population here)");
  }
  // pagmo2 counts what moshape evaluated: the foreign problem's calls counted themselves.
  if (own != nullptr) pagmo_problem.increment_fevals(result.evaluations);
  for (std::size_t i = 0; i < result.genomes.size(); ++i) {
    const Vector& x = result.genomes[i];
    Vector f = result.objectives.row(static_cast<Eigen::Index>(i)).transpose();
    population.set_xf(i, pagmo::vector_double(x.data(), x.data() + x.size()),
                      pagmo::vector_double(f.data(), f.data() + f.size()));
  }
  return population;
}

}  // namespace moshape
