#pragma once
/// \file
/// Batched, parallel evaluation of a population on an Executor (oneTBB). Each individual's result
/// goes to its own slot, so the outcome is bit-identical for any thread count.

#include <cstddef>
#include <memory>
#include <vector>

#include <moshape/algorithms/executor.hpp>
#include <moshape/core/problem.hpp>
#include <moshape/core/types.hpp>

namespace moshape {

/// What evaluating a population gives selection and shaping.
struct EvaluatedPopulation {
  ObjectiveMatrix raw;                   ///< internal (minimised) sense, one row per genome
  std::vector<SampleMatrix> behaviours;  ///< one per genome
};

/// Evaluates populations of one problem, in batches, on an executor.
class PopulationEvaluator {
 public:
  /// Evaluates on its own executor of `threads` threads (0 = every hardware thread). A problem
  /// that is not thread-safe is evaluated serially whatever `threads` says. `problem` must
  /// outlive the evaluator.
  PopulationEvaluator(const Problem& problem, std::size_t threads);
  /// Evaluates on `executor`, shared with whoever else uses it (null: serially); a problem that
  /// is not thread-safe is evaluated serially on the calling thread.
  PopulationEvaluator(const Problem& problem, std::shared_ptr<const Executor> executor);
  ~PopulationEvaluator();
  PopulationEvaluator(const PopulationEvaluator&) = delete;
  PopulationEvaluator& operator=(const PopulationEvaluator&) = delete;

  /// The number of threads evaluation actually uses (shared with other users of its executor).
  std::size_t threads() const { return executor_ ? executor_->threads() : 1; }

  /// Evaluates every genome (an exception from the problem propagates to the caller).
  EvaluatedPopulation evaluate(const std::vector<Vector>& genomes) const;

 private:
  const Problem& problem_;
  std::shared_ptr<const Executor> executor_;  // null when serial
};

}  // namespace moshape
