#pragma once
// Pieces of the study runner shared by its files (private to moshape_studies).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include <moshape/runs/single_run.hpp>
#include <moshape/studies/study.hpp>

namespace moshape::detail {

// read_study_spec that also gives each configuration resolved (seed: the study's first), so the
// runner neither reads the scenarios nor builds the problems a second time.
Study read_study_spec(const std::string& path, Registries& registries,
                      std::vector<ResolvedRun>& resolved);

// config_identity with the scenario's digest already known.
std::string config_identity(const RunConfig& settings, const std::string& scenario_digest);

// "entropy-bonus:beta=[0,0.05],k=5" -> one spec per value (several grids: their product, the
// first varying slowest). Throws InvalidArgument for an unclosed or empty grid.
std::vector<std::string> expand_grid(const std::string& spec);

// Writes the resolved study; scenario paths are replaced by their copies (relative to the file).
void write_study_yaml(std::ostream& out, const Study& study,
                      const std::map<std::string, std::string>& scenario_copies);

// Runs `count` trials, `jobs` at a time on this process (and, under MPI, on every rank): each
// call of `run` gets a trial index and returns "" or the failure's message. The events are
// called on the calling thread: `started` and `finished` (index, message) as trials start and
// end, `tick` every so often. Under MPI every rank calls it with the same `count`; only rank 0's
// events are called. The events must not throw (their exceptions end the process).
struct TrialEvents {
  std::function<void(std::size_t index)> started;
  std::function<void(std::size_t index, const std::string& failure)> finished;
  std::function<void()> tick;
};
void dispatch_trials(std::size_t count, std::size_t jobs,
                     const std::function<std::string(std::size_t)>& run, const TrialEvents& events);

// Process-wide MPI state: initialised when the process was started by mpirun (and moshape was
// built with MPI), finalised at exit. Rank 0 and size 1 otherwise.
struct MpiWorld {
  int rank = 0;
  int size = 1;
};
const MpiWorld& mpi_world();
// The first failure of any rank ("" = none), known to every rank, so that all fail alike
// instead of some waiting for the others forever. Without MPI: `local` itself.
std::string agree_on_failure(const std::string& local);
// Rank 0's `values`, given to every rank (so every rank works on rank 0's list of trials).
std::vector<std::uint64_t> broadcast_values(const std::vector<std::uint64_t>& values);
// Whether the MPI library gave the thread support the dispatcher needs (MPI_THREAD_FUNNELED).
bool mpi_threads_supported();
// Sum of `value` over the ranks, given to every rank.
std::size_t sum_over_ranks(std::size_t value);

}  // namespace moshape::detail
