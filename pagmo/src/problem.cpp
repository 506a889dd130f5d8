#include <moshape/pagmo/problem.hpp>

#include <span>

#include <moshape/core/errors.hpp>
#include <moshape/core/random.hpp>
#include <moshape/core/text.hpp>

namespace moshape {
namespace {

Vector to_vector(const double* data, std::size_t size) {
  return Eigen::Map<const Vector>(data, static_cast<Eigen::Index>(size));
}

// The raw objectives of `evaluations` as rows, minimised.
ObjectiveMatrix minimised(const std::vector<Evaluation>& evaluations,
                          const std::vector<Sense>& senses) {
  ObjectiveMatrix raw(static_cast<Eigen::Index>(evaluations.size()),
                      static_cast<Eigen::Index>(senses.size()));
  for (std::size_t i = 0; i < evaluations.size(); ++i)
    raw.row(static_cast<Eigen::Index>(i)) = evaluations[i].objectives.transpose();
  flip_to_minimisation(raw, senses);
  return raw;
}

std::string who(const Problem& problem) {
  return "pagmo2 problem '" + problem.name() + "'";
}

}  // namespace

void PagmoProblem::init(Problem problem, std::shared_ptr<const Shaper> shaping) {
  problem_ = std::make_shared<const Problem>(std::move(problem));
  shaping_ = std::move(shaping);
  objectives_ = problem_->objective_count();
  if (!shaping_) return;
  const ShaperScope scope = shaping_->scope();
  if (scope.population || scope.progress) {
    throw InvalidArgument(
        who(*problem_) + ": shaping rule '" + shaping_->spec() + "' needs " +
        (scope.population ? std::string("the whole population")
                          : std::string("the run's progress")) +
        "; a pagmo2 problem shapes one individual at a time, without the run, so it takes only "
        "rules that need neither (none, entropy-bonus with a constant beta, entropy-objective)");
  }
  // The rule's column count, from one individual the problem's own sampler draws.
  Engine engine = make_engine(0);
  const Vector x = problem_->sample_initial(engine);
  objectives_ = shaped({problem_->evaluate(x)}).size();
}

const Problem& PagmoProblem::problem() const {
  if (!problem_) throw Error("pagmo2 problem: empty (default-constructed); it has no problem");
  return *problem_;
}

pagmo::vector_double PagmoProblem::shaped(const std::vector<Evaluation>& evaluations) const {
  const Problem& p = problem();
  const ObjectiveMatrix raw = minimised(evaluations, p.senses());
  ObjectiveMatrix selection = raw;
  if (shaping_) {
    std::vector<SampleMatrix> behaviours;
    behaviours.reserve(evaluations.size());
    for (const Evaluation& evaluation : evaluations)
      behaviours.push_back(evaluation.behaviour);
    const std::unique_ptr<Shaper> rule = shaping_->clone();
    selection = rule->shape(PopulationView{raw, behaviours, p.senses(), 0, 0.0});
  }
  return pagmo::vector_double(selection.data(), selection.data() + selection.size());
}

pagmo::vector_double PagmoProblem::fitness(const pagmo::vector_double& x) const {
  const Problem& p = problem();
  if (x.size() != static_cast<std::size_t>(p.dimension())) {
    throw InvalidArgument(
        invalid_field(who(p), "decision vector size", x.size(), std::to_string(p.dimension())));
  }
  return shaped({p.evaluate(to_vector(x.data(), x.size()))});
}

pagmo::vector_double PagmoProblem::batch_fitness(const pagmo::vector_double& xs) const {
  const Problem& p = problem();
  const auto n = static_cast<std::size_t>(p.dimension());
  if (n == 0 || xs.size() % n != 0) {
    throw InvalidArgument(invalid_field(who(p), "batch size", xs.size(),
                                        "a multiple of the dimension " + std::to_string(n)));
  }
  std::vector<Vector> genomes;
  genomes.reserve(xs.size() / n);
  for (std::size_t at = 0; at < xs.size(); at += n)
    genomes.push_back(to_vector(xs.data() + at, n));
  // Rows shaped together equal rows shaped alone: the rule needs no population (see above).
  return shaped(p.evaluate_batch(std::span<const Vector>(genomes)));
}

pagmo::vector_double PagmoProblem::raw_fitness(const pagmo::vector_double& x) const {
  const Problem& p = problem();
  const ObjectiveMatrix raw = minimised({p.evaluate(to_vector(x.data(), x.size()))}, p.senses());
  return pagmo::vector_double(raw.data(), raw.data() + raw.size());
}

std::pair<pagmo::vector_double, pagmo::vector_double> PagmoProblem::get_bounds() const {
  const Bounds& bounds = problem().bounds();
  return {pagmo::vector_double(bounds.lower.data(), bounds.lower.data() + bounds.lower.size()),
          pagmo::vector_double(bounds.upper.data(), bounds.upper.data() + bounds.upper.size())};
}

std::string PagmoProblem::get_name() const {
  if (!problem_) return "moshape (empty)";
  return "moshape " + problem_->name() + (shaping_ ? ", shaped by " + shaping_->spec() : "");
}

std::string PagmoProblem::get_extra_info() const {
  if (!problem_) return "";
  std::vector<std::string> senses;
  for (std::size_t i = 0; i < problem_->objective_count(); ++i)
    senses.push_back(problem_->objective_names()[i] + " (" + to_string(problem_->senses()[i]) +
                     ")");
  return "\tobjectives: " + join(senses) + "; fitness minimises every one\n" +
         "\tshaping: " + (shaping_ ? shaping_->spec() : std::string("none")) + "\n";
}

pagmo::thread_safety PagmoProblem::get_thread_safety() const {
  return problem_ && problem_->thread_safe() ? pagmo::thread_safety::constant
                                             : pagmo::thread_safety::none;
}

pagmo::population make_population(const pagmo::problem& problem, std::size_t size,
                                  std::uint64_t seed) {
  const PagmoProblem* udp = problem.extract<PagmoProblem>();
  if (udp == nullptr) {
    throw InvalidArgument("make_population: the pagmo2 problem '" + problem.get_name() +
                          "' does not hold a moshape PagmoProblem");
  }
  // pagmo2 seeds are 32 bits: the 64-bit seed folded (high half xor low half).
  pagmo::population population(problem, 0u, static_cast<unsigned>(seed ^ (seed >> 32)));
  Engine engine = make_engine(seed);
  for (std::size_t i = 0; i < size; ++i) {
    const Vector x = udp->problem().sample_initial(engine);
    population.push_back(pagmo::vector_double(x.data(), x.data() + x.size()));
  }
  return population;
}

}  // namespace moshape
