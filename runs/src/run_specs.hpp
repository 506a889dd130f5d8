#pragma once
// How a run's problem and algorithm specs become canonical (private to moshape_studies): the
// steps resolve_run() takes, shared with make_run_problem / make_run_algorithm.

#include <string>

#include <moshape/algorithms/registry.hpp>
#include <moshape/problems/registry.hpp>
#include <moshape/runs/run_config.hpp>

namespace moshape::detail {

// Whether config.problem names the domain that builds the problem (false: a scenario read by
// the rover domain while the spec names another problem, as hand-written run.yaml files do).
bool spec_names_domain(const RunConfig& config, const ProblemRegistry& problems);
// Moves the problem spec's `objectives=` / `variables=` into their fields (the spec wins over
// the defaults there) and writes the spec canonical: every other parameter, in order.
void fold_problem_spec(RunConfig& config, const ProblemRegistry& problems);
// What the run gives its algorithm: population, threads, variation for `problem`, refinement.
AlgorithmContext algorithm_context(const RunConfig& config, const Problem& problem,
                                   const ProblemDomain& domain);
// Moves the algorithm spec's `population=` into `population` and algorithm_settings into the
// spec (refusing a key given both ways, or a legacy setting the algorithm does not take at
// anything but its old default), and writes the spec canonical. Returns it.
std::string fold_algorithm_spec(RunConfig& config, const AlgorithmRegistry& algorithms,
                                const AlgorithmContext& context);

// For an algorithm that uses a behaviour descriptor (AlgorithmType::uses_descriptor): puts the
// problem's descriptor named by config.descriptor (empty = its first) into `context` and writes
// its name into config.descriptor; refuses a name the problem does not offer, or a problem with
// none. For any other algorithm, clears config.descriptor (it changes nothing there, so it stays
// out of the run's identity).
void attach_descriptor(RunConfig& config, AlgorithmContext& context,
                       const AlgorithmRegistry& algorithms, const Problem& problem,
                       const ProblemDomain& domain);

}  // namespace moshape::detail
