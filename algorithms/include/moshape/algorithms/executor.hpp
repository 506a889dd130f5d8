#pragma once
/// \file
/// A thread budget for evaluation that callers share. Each run used to build its own pool, and
/// threads = 0 meant every core, so K runs side by side oversubscribed the machine. A caller
/// that runs several runs at once (a study runner) creates one Executor with the threads it may
/// use and hands it to every run (Nsga2Settings::executor, Spea2Settings::executor); their
/// evaluations then share those threads, however many runs call it at the same time. Results
/// do not depend on the executor's size: each individual's result goes to its own slot.
///
///   auto executor = std::make_shared<moshape::Executor>(2);
///   moshape::Nsga2Settings settings;
///   settings.executor = executor;  // every run made with `settings` evaluates on these 2 threads

#include <cstddef>
#include <functional>
#include <memory>

namespace moshape {

/// A fixed number of threads that any number of callers share (see the top of this file).
class Executor {
 public:
  /// `threads` = 0 uses every hardware thread; 1 runs every task on the calling thread.
  explicit Executor(std::size_t threads);
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  /// The number of threads tasks run on (at least 1).
  std::size_t threads() const { return threads_; }

  /// Calls task(i) for every i in [0, count), in any order, and returns when all are done. An
  /// exception from a task propagates to the caller (the others may or may not have run). Safe
  /// to call from several threads at once. With threads() > 1 the tasks of all calls share one
  /// pool of threads() threads (a caller waiting for its tasks may be one of them); with 1, each
  /// call runs its tasks on its own calling thread, in order.
  void for_each(std::size_t count, const std::function<void(std::size_t)>& task) const;

 private:
  struct Pool;  // oneTBB's task_arena, kept out of this header
  std::size_t threads_;
  std::unique_ptr<Pool> pool_;  // null when threads_ == 1
};

}  // namespace moshape
