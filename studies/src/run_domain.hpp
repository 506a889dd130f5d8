#pragma once
// What a kind of problem adds to a run (private to moshape_studies): how its problem is built
// from a configuration, its default hypervolume reference point, its agents' genome blocks and
// the files a run of it writes beside the standard ones. The run step asks the domain of a
// configuration instead of testing for problem types.

#include <cstddef>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/algorithms/variation.hpp>
#include <moshape/core/problem.hpp>
#include <moshape/studies/run_config.hpp>
#include <moshape/studies/single_run.hpp>

namespace moshape::detail {

class RunDomain {
 public:
  virtual ~RunDomain() = default;
  // `scenario_text`: the content of config.scenario, read once by the caller (empty when the
  // configuration names no scenario).
  virtual Problem make_problem(const RunConfig& config, const std::string& scenario_text) const = 0;
  // In the problem's own sense, one value per objective.
  virtual std::vector<double> default_reference_point(const Problem& problem) const = 0;
  // Genome index blocks of the agents (sbx-per-agent); empty = not a multi-agent problem.
  virtual std::vector<IndexRange> agent_blocks(const Problem& problem) const = 0;
  // Files about the final non-dominated members `front` of `result`.
  virtual std::vector<RunFile> extra_outputs(const Problem& problem, const RunResult& result,
                                             const std::vector<std::size_t>& front) const = 0;
};

// The rover domain when the configuration names a scenario, else the synthetic one.
const RunDomain& run_domain_of(const RunConfig& config);

}  // namespace moshape::detail
