#include <moshape/algorithms/evaluation.hpp>

#include <algorithm>

namespace moshape {

PopulationEvaluator::PopulationEvaluator(const Problem& problem, std::size_t threads)
    : PopulationEvaluator(problem, threads == 1 || !problem.thread_safe()
                                       ? nullptr
                                       : std::make_shared<const Executor>(threads)) {}

PopulationEvaluator::PopulationEvaluator(const Problem& problem,
                                         std::shared_ptr<const Executor> executor)
    : problem_(problem), executor_(std::move(executor)) {
  if (!problem.thread_safe() || (executor_ && executor_->threads() == 1)) executor_.reset();
}

PopulationEvaluator::~PopulationEvaluator() = default;

EvaluatedPopulation PopulationEvaluator::evaluate(const std::vector<Vector>& genomes) const {
  // Fixed blocks of the problem's batch size, whatever the thread count; each result goes to
  // its genome's slot.
  const std::size_t block = problem_.batch_size();
  const std::size_t blocks = (genomes.size() + block - 1) / block;
  std::vector<Evaluation> results(genomes.size());
  auto evaluate_block = [&](std::size_t b) {
    const std::size_t begin = b * block;
    const std::size_t count = std::min(block, genomes.size() - begin);
    std::vector<Evaluation> part = problem_.evaluate_batch({genomes.data() + begin, count});
    std::move(part.begin(), part.end(), results.begin() + static_cast<std::ptrdiff_t>(begin));
  };
  if (executor_) {
    executor_->for_each(blocks, evaluate_block);
  } else {
    for (std::size_t b = 0; b < blocks; ++b)
      evaluate_block(b);
  }

  EvaluatedPopulation population;
  const auto objectives = static_cast<Eigen::Index>(problem_.objective_count());
  population.raw.resize(static_cast<Eigen::Index>(genomes.size()), objectives);
  population.behaviours.reserve(genomes.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    population.raw.row(static_cast<Eigen::Index>(i)) = results[i].objectives.transpose();
    population.behaviours.push_back(std::move(results[i].behaviour));
  }
  flip_to_minimisation(population.raw, problem_.senses());
  return population;
}

}  // namespace moshape
