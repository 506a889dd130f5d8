#pragma once
// Batched, parallel evaluation of a population (oneTBB). Each individual's result goes to its
// own slot, so the outcome is bit-identical for any thread count.

#include <cstddef>
#include <memory>
#include <vector>

#include <moshape/core/problem.hpp>
#include <moshape/core/types.hpp>

namespace moshape {

struct EvaluatedPopulation {
  ObjectiveMatrix raw;                   // internal (minimised) sense, one row per genome
  std::vector<SampleMatrix> behaviours;  // one per genome
};

class PopulationEvaluator {
 public:
  // `threads` = 0 uses every hardware thread. A problem that is not thread-safe is evaluated
  // serially whatever `threads` says. `problem` must outlive the evaluator.
  PopulationEvaluator(const Problem& problem, std::size_t threads);
  ~PopulationEvaluator();
  PopulationEvaluator(const PopulationEvaluator&) = delete;
  PopulationEvaluator& operator=(const PopulationEvaluator&) = delete;

  // The number of threads evaluation actually uses.
  std::size_t threads() const { return threads_; }

  // Evaluates every genome (an exception from the problem propagates to the caller).
  EvaluatedPopulation evaluate(const std::vector<Vector>& genomes) const;

 private:
  struct Arena;
  const Problem& problem_;
  std::size_t threads_;
  std::unique_ptr<Arena> arena_;  // null when serial
};

}  // namespace moshape
