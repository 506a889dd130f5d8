#include <moshape/algorithms/executor.hpp>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>

namespace moshape {
namespace {

// oneTBB counts threads in an int; far more than any machine has is a mistake.
constexpr std::size_t max_threads = 65536;

std::size_t checked_threads(std::size_t threads) {
  if (threads > max_threads) {
    throw InvalidArgument(
        invalid_field("executor", "threads", threads,
                      "0 (every hardware thread) or 1 to " + std::to_string(max_threads)));
  }
  return threads == 0 ? static_cast<std::size_t>(tbb::info::default_concurrency()) : threads;
}

}  // namespace

struct Executor::Pool {
  explicit Pool(std::size_t threads) : arena(static_cast<int>(threads)) {}
  tbb::task_arena arena;
};

Executor::Executor(std::size_t threads) : threads_(checked_threads(threads)) {
  if (threads_ > 1) pool_ = std::make_unique<Pool>(threads_);
}

Executor::~Executor() = default;

void Executor::for_each(std::size_t count, const std::function<void(std::size_t)>& task) const {
  if (!pool_) {
    for (std::size_t i = 0; i < count; ++i)
      task(i);
    return;
  }
  pool_->arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t i = range.begin(); i != range.end(); ++i)
                          task(i);
                      });
  });
}

}  // namespace moshape
