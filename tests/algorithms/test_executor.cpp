#include <moshape/algorithms/executor.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

TEST(Executor, RunsEveryTaskOnce) {
  for (const std::size_t threads : {1, 2, 3}) {
    const Executor executor(threads);
    EXPECT_EQ(executor.threads(), threads);
    std::vector<std::atomic<int>> calls(1000);
    executor.for_each(calls.size(), [&](std::size_t i) { ++calls[i]; });
    EXPECT_TRUE(std::all_of(calls.begin(), calls.end(), [](const auto& c) { return c == 1; }))
        << threads << " threads";
    executor.for_each(0, [](std::size_t) { FAIL() << "no task to run"; });
  }
  EXPECT_GE(Executor(0).threads(), 1u);  // every hardware thread
}

TEST(Executor, OneThreadRunsTheTasksInOrderOnTheCallingThread) {
  const Executor executor(1);
  std::vector<std::size_t> order;
  const auto caller = std::this_thread::get_id();
  executor.for_each(5, [&](std::size_t i) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    order.push_back(i);
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(Executor, AnExceptionFromATaskReachesTheCaller) {
  for (const std::size_t threads : {1, 2}) {
    const Executor executor(threads);
    EXPECT_THROW(executor.for_each(10,
                                   [](std::size_t i) {
                                     if (i == 7) throw std::runtime_error("task 7");
                                   }),
                 std::runtime_error);
  }
}

TEST(Executor, AnAbsurdThreadCountIsRefused) {
  EXPECT_THAT([] { Executor executor(100000); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  "executor: threads = 100000 is invalid; expected 0 (every hardware thread) or "
                  "1 to 65536"));
}

TEST(Executor, CallersSharingItNeverRunMoreTasksAtOnceThanItsThreads) {
  // Four callers (runs side by side) share a 2-thread executor: at most 2 tasks at a time.
  const Executor executor(2);
  std::atomic<int> running{0};
  std::atomic<int> most{0};
  std::atomic<int> done{0};
  auto task = [&](std::size_t) {
    const int now = ++running;
    int seen = most.load();
    while (now > seen && !most.compare_exchange_weak(seen, now)) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    --running;
    ++done;
  };
  std::vector<std::thread> callers;
  for (int c = 0; c < 4; ++c)
    callers.emplace_back([&] { executor.for_each(10, task); });
  for (std::thread& caller : callers)
    caller.join();
  EXPECT_EQ(done.load(), 40);
  EXPECT_LE(most.load(), 2);
  EXPECT_GE(most.load(), 1);
}

}  // namespace
}  // namespace moshape
