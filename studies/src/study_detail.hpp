#pragma once
// Pieces of the study runner shared by its files (private to moshape_studies).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include <moshape/studies/study.hpp>

namespace moshape::detail {

// "entropy-bonus:beta=[0,0.05],k=5" -> one spec per value (several grids: their product, the
// first varying slowest). Throws InvalidArgument for an unclosed or empty grid.
std::vector<std::string> expand_grid(const std::string& spec);

// Writes the resolved study; scenario paths are replaced by their copies (relative to the file).
void write_study_yaml(const std::filesystem::path& path, const Study& study,
                      const std::map<std::string, std::string>& scenario_copies);

// Runs `count` trials, `jobs` at a time on this process (and, under MPI, on every rank): each
// call of `run` gets a trial index and returns "" or the failure's message. `report` is called
// from the calling thread with (index, message) as trials end, and `tick` every so often.
// Under MPI every rank calls it; only rank 0's `report` and `tick` are called.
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
// Rank 0's status after preparing the study, sent to every rank so all fail alike ("" = go on).
std::string broadcast_text(const std::string& text);
// Sum of `value` over the ranks, given to every rank.
std::size_t sum_over_ranks(std::size_t value);

}  // namespace moshape::detail
