// Handing trials to workers: threads of this process, and under MPI the ranks of the job, rank 0
// handing out trial indices one at a time as workers ask (dynamic load balancing). Only each
// process's main thread calls MPI (MPI_THREAD_FUNNELED).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#if MOSHAPE_WITH_MPI
#include <mpi.h>
#endif

#include <moshape/core/errors.hpp>

#include "study_detail.hpp"

namespace moshape::detail {
namespace {

constexpr std::uint64_t no_trial = std::numeric_limits<std::uint64_t>::max();

std::string run_guarded(const std::function<std::string(std::size_t)>& run, std::size_t index) {
  try {
    return run(index);
  } catch (const std::exception& error) {
    return error.what();
  } catch (...) {
    return "unknown error";
  }
}

// What the workers of this process report to its main thread.
struct Mailbox {
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::size_t> started;
  std::deque<std::pair<std::size_t, std::string>> finished;
  std::size_t workers_left = 0;

  void deliver(const TrialEvents& events) {
    std::unique_lock lock(mutex);
    while (!started.empty() || !finished.empty()) {
      std::deque<std::size_t> s;
      std::deque<std::pair<std::size_t, std::string>> f;
      s.swap(started);
      f.swap(finished);
      lock.unlock();
      for (std::size_t index : s)
        if (events.started) events.started(index);
      for (const auto& [index, failure] : f)
        if (events.finished) events.finished(index, failure);
      lock.lock();
    }
  }

  // Delivers what the workers reported, ticks at most twice a second, and says whether this
  // process's workers are all done with nothing left to deliver.
  bool drain(const TrialEvents& events, std::chrono::steady_clock::time_point& last_tick) {
    deliver(events);
    const auto now = std::chrono::steady_clock::now();
    if (events.tick && now - last_tick >= std::chrono::milliseconds(500)) {
      events.tick();
      last_tick = now;
    }
    std::lock_guard lock(mutex);
    return workers_left == 0 && started.empty() && finished.empty();
  }
};

// Joins the workers however the dispatcher's loop ends: `stop` makes them take no new trial, so
// an exception on the dispatching thread waits only for the trials already running.
class WorkerGroup {
 public:
  WorkerGroup(std::vector<std::thread> workers, std::atomic<bool>& stop)
      : workers_(std::move(workers)), stop_(stop) {}
  ~WorkerGroup() {
    stop_ = true;
    join();
  }
  void join() {
    for (std::thread& worker : workers_)
      if (worker.joinable()) worker.join();
  }
  WorkerGroup(const WorkerGroup&) = delete;
  WorkerGroup& operator=(const WorkerGroup&) = delete;

 private:
  std::vector<std::thread> workers_;
  std::atomic<bool>& stop_;
};

// Local workers that take trial indices from `next` (a source that may block) until it says no.
std::vector<std::thread> start_workers(std::size_t jobs, Mailbox& mailbox,
                                       const std::function<std::optional<std::size_t>()>& next,
                                       const std::function<std::string(std::size_t)>& run) {
  mailbox.workers_left = jobs;
  std::vector<std::thread> workers;
  for (std::size_t w = 0; w < jobs; ++w) {
    workers.emplace_back([&mailbox, &next, &run] {
      while (const std::optional<std::size_t> index = next()) {
        {
          std::lock_guard lock(mailbox.mutex);
          mailbox.started.push_back(*index);
        }
        mailbox.changed.notify_all();
        std::string failure = run_guarded(run, *index);
        {
          std::lock_guard lock(mailbox.mutex);
          mailbox.finished.emplace_back(*index, std::move(failure));
        }
        mailbox.changed.notify_all();
      }
      {
        std::lock_guard lock(mailbox.mutex);
        --mailbox.workers_left;
      }
      mailbox.changed.notify_all();
    });
  }
  return workers;
}

// The trial indices 0..count-1, handed out once each to whoever asks first (this process's
// workers and, on rank 0, the other ranks); none after `stop`.
class TrialCounter {
 public:
  explicit TrialCounter(std::size_t count) : count_(count) {}
  std::optional<std::size_t> take() {
    std::lock_guard lock(mutex_);
    if (stop || next_ >= count_) return std::nullopt;
    return next_++;
  }
  std::atomic<bool> stop = false;

 private:
  std::mutex mutex_;
  std::size_t next_ = 0;
  std::size_t count_;
};

void dispatch_here(std::size_t count, std::size_t jobs,
                   const std::function<std::string(std::size_t)>& run, const TrialEvents& events) {
  Mailbox mailbox;
  TrialCounter counter(count);
  const std::function<std::optional<std::size_t>()> next = [&] { return counter.take(); };
  WorkerGroup workers(start_workers(jobs, mailbox, next, run), counter.stop);
  auto last_tick = std::chrono::steady_clock::now();
  for (;;) {
    {
      std::unique_lock lock(mailbox.mutex);
      mailbox.changed.wait_for(lock, std::chrono::milliseconds(500));
    }
    if (mailbox.drain(events, last_tick)) break;
  }
  workers.join();
}

#if MOSHAPE_WITH_MPI

enum Tag : int { request_tag = 1, body_tag = 2, reply_tag = 3, done_tag = 4 };

// A worker's message to rank 0: the trial it finished (no_trial: none yet) and its failure.
void send_request(std::uint64_t finished, const std::string& failure) {
  std::uint64_t header[2] = {finished, failure.size()};
  MPI_Send(header, 2, MPI_UINT64_T, 0, request_tag, MPI_COMM_WORLD);
  if (!failure.empty()) {
    MPI_Send(failure.data(), static_cast<int>(failure.size()), MPI_CHAR, 0, body_tag,
             MPI_COMM_WORLD);
  }
}

// Rank > 0: local workers ask through the main thread, which asks rank 0.
void dispatch_worker_rank(std::size_t jobs, const std::function<std::string(std::size_t)>& run) {
  struct Ask {
    std::uint64_t finished;
    std::string failure;
    std::optional<std::uint64_t> answer;
  };
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Ask*> asks;
  // Each worker's last finished trial travels with its next request.
  auto next_for = [&](Ask& ask) -> std::optional<std::size_t> {
    std::unique_lock lock(mutex);
    ask.answer.reset();
    asks.push_back(&ask);
    changed.notify_all();
    changed.wait(lock, [&] { return ask.answer.has_value(); });
    if (*ask.answer == no_trial) return std::nullopt;
    return static_cast<std::size_t>(*ask.answer);
  };
  std::size_t workers_left = jobs;
  std::vector<std::thread> workers;
  for (std::size_t w = 0; w < jobs; ++w) {
    workers.emplace_back([&] {
      Ask ask{no_trial, "", std::nullopt};
      while (const std::optional<std::size_t> index = next_for(ask)) {
        ask.failure = run_guarded(run, *index);
        ask.finished = *index;
      }
      std::lock_guard lock(mutex);
      --workers_left;
      changed.notify_all();
    });
  }
  for (;;) {
    Ask* ask = nullptr;
    {
      std::unique_lock lock(mutex);
      changed.wait(lock, [&] { return !asks.empty() || workers_left == 0; });
      if (asks.empty()) break;
      ask = asks.front();
      asks.pop_front();
    }
    send_request(ask->finished, ask->failure);
    std::uint64_t answer = no_trial;
    MPI_Recv(&answer, 1, MPI_UINT64_T, 0, reply_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    {
      std::lock_guard lock(mutex);
      ask->answer = answer;
    }
    changed.notify_all();
  }
  for (std::thread& worker : workers)
    worker.join();
  MPI_Send(nullptr, 0, MPI_UINT64_T, 0, done_tag, MPI_COMM_WORLD);
}

// Rank 0: local workers and remote requests share one counter; the main thread serves MPI.
void dispatch_root(std::size_t count, std::size_t jobs,
                   const std::function<std::string(std::size_t)>& run, const TrialEvents& events,
                   int ranks) {
  Mailbox mailbox;
  TrialCounter counter(count);
  const std::function<std::optional<std::size_t>()> next = [&] { return counter.take(); };
  WorkerGroup workers(start_workers(jobs, mailbox, next, run), counter.stop);
  int ranks_done = 0;
  auto last_tick = std::chrono::steady_clock::now();
  for (;;) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag && status.MPI_TAG == done_tag) {
      MPI_Recv(nullptr, 0, MPI_UINT64_T, status.MPI_SOURCE, done_tag, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      ++ranks_done;
    } else if (flag && status.MPI_TAG == request_tag) {
      const int source = status.MPI_SOURCE;
      std::uint64_t header[2] = {0, 0};
      MPI_Recv(header, 2, MPI_UINT64_T, source, request_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::string failure(header[1], '\0');
      if (header[1] > 0) {
        MPI_Recv(failure.data(), static_cast<int>(header[1]), MPI_CHAR, source, body_tag,
                 MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      }
      if (header[0] != no_trial) {
        std::lock_guard lock(mailbox.mutex);
        mailbox.finished.emplace_back(header[0], std::move(failure));
      }
      const std::optional<std::size_t> index = counter.take();
      const std::uint64_t answer = index ? *index : no_trial;
      if (index) {
        std::lock_guard lock(mailbox.mutex);
        mailbox.started.push_back(*index);
      }
      MPI_Send(&answer, 1, MPI_UINT64_T, source, reply_tag, MPI_COMM_WORLD);
    } else {
      std::unique_lock lock(mailbox.mutex);
      mailbox.changed.wait_for(lock, std::chrono::milliseconds(2));
    }
    if (mailbox.drain(events, last_tick) && ranks_done == ranks - 1) break;
  }
  workers.join();
}

// Started by mpirun: OpenMPI, or any launcher of the PMI family.
bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
         std::getenv("PMI_RANK") != nullptr;
}

struct MpiSession {
  MpiWorld world;
  bool initialised_here = false;
  bool threads_supported = true;
  MpiSession() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      if (!launched_by_mpirun()) return;
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      initialised_here = true;
      threads_supported = provided >= MPI_THREAD_FUNNELED;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  }
  ~MpiSession() {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (initialised_here && !finalised) MPI_Finalize();
  }
};

const MpiSession& session() {
  static const MpiSession instance;
  return instance;
}

#endif

}  // namespace

bool mpi_threads_supported() {
#if MOSHAPE_WITH_MPI
  return session().threads_supported;
#else
  return true;
#endif
}

const MpiWorld& mpi_world() {
#if MOSHAPE_WITH_MPI
  return session().world;
#else
  static const MpiWorld alone;
  return alone;
#endif
}

std::string agree_on_failure(const std::string& local) {
#if MOSHAPE_WITH_MPI
  const MpiWorld& world = mpi_world();
  if (world.size > 1) {
    // The lowest failing rank speaks for all.
    int mine = local.empty() ? world.size : world.rank;
    int first = world.size;
    MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (first == world.size) return "";
    std::uint64_t size = local.size();
    MPI_Bcast(&size, 1, MPI_UINT64_T, first, MPI_COMM_WORLD);
    std::string message = world.rank == first ? local : std::string(size, '\0');
    if (size > 0)
      MPI_Bcast(message.data(), static_cast<int>(size), MPI_CHAR, first, MPI_COMM_WORLD);
    return world.rank == first ? message : "rank " + std::to_string(first) + ": " + message;
  }
#endif
  return local;
}

std::vector<std::uint64_t> broadcast_values(const std::vector<std::uint64_t>& values) {
#if MOSHAPE_WITH_MPI
  if (mpi_world().size > 1) {
    std::uint64_t size = values.size();
    MPI_Bcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    std::vector<std::uint64_t> received =
        mpi_world().rank == 0 ? values : std::vector<std::uint64_t>(size);
    if (size > 0) {
      MPI_Bcast(received.data(), static_cast<int>(size), MPI_UINT64_T, 0, MPI_COMM_WORLD);
    }
    return received;
  }
#endif
  return values;
}

std::size_t sum_over_ranks(std::size_t value) {
#if MOSHAPE_WITH_MPI
  if (mpi_world().size > 1) {
    std::uint64_t mine = value;
    std::uint64_t total = 0;
    MPI_Allreduce(&mine, &total, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
    return static_cast<std::size_t>(total);
  }
#endif
  return value;
}

void dispatch_trials(std::size_t count, std::size_t jobs,
                     const std::function<std::string(std::size_t)>& run,
                     const TrialEvents& events) {
  jobs = std::max<std::size_t>(jobs, 1);
#if MOSHAPE_WITH_MPI
  const MpiWorld& world = mpi_world();
  if (world.size > 1) {
    // No rank starts more workers than its share of the trials could keep busy.
    const std::size_t ranks = static_cast<std::size_t>(world.size);
    jobs = std::min(jobs, std::max<std::size_t>(1, (count + ranks - 1) / ranks));
    if (world.rank == 0) {
      dispatch_root(count, jobs, run, events, world.size);
    } else {
      dispatch_worker_rank(jobs, run);
    }
    return;
  }
#endif
  dispatch_here(count, std::min(jobs, std::max<std::size_t>(count, 1)), run, events);
}

}  // namespace moshape::detail
