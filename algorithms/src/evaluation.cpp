#include <moshape/algorithms/evaluation.hpp>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>

namespace moshape {

struct PopulationEvaluator::Arena {
  explicit Arena(std::size_t threads) : arena(static_cast<int>(threads)) {}
  tbb::task_arena arena;
};

PopulationEvaluator::PopulationEvaluator(const Problem& problem, std::size_t threads)
    : problem_(problem), threads_(threads) {
  if (threads_ == 0) threads_ = static_cast<std::size_t>(tbb::info::default_concurrency());
  if (!problem.thread_safe()) threads_ = 1;
  if (threads_ > 1) arena_ = std::make_unique<Arena>(threads_);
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
  if (arena_) {
    arena_->arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t b = range.begin(); b != range.end(); ++b)
                            evaluate_block(b);
                        });
    });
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
