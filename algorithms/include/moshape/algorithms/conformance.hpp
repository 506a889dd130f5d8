#pragma once
/// \file
/// Conformance check of an Algorithm, for moshape's and for users' own (a plug-in's): run it from
/// any test framework, e.g.
///   EXPECT_THAT(check_algorithm_conformance(algorithm, problem, limits), testing::IsEmpty());

#include <cstdint>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>

namespace moshape {

/// Runs `algorithm` on `problem` (with raw objectives as selection objectives) and checks:
///  - a non-empty description();
///  - the observer sees generations 0, 1, ... in order, the last being the result's count,
///    with evaluations never decreasing, never above the budget, and ending at the result's;
///  - the limits hold: no more generations than limits.generations, no more evaluations than
///    limits.evaluations (when set);
///  - the result is consistent: as many genomes as objective rows and behaviours, one column per
///    objective, every genome inside the bounds, every objective finite, and every row equal to
///    what the problem gives for that genome (in the internal, minimised sense);
///  - metrics: the algorithm's and the limits' declarations are valid and distinct, and every
///    metric value the observer sees is of one of them;
///  - determinism: a second run with the same seed gives the identical result and log (but for
///    seconds), and a run with another seed is allowed to differ.
/// Returns one message per violation; empty means the algorithm conforms.
std::vector<std::string> check_algorithm_conformance(const Algorithm& algorithm,
                                                     const Problem& problem,
                                                     const RunLimits& limits,
                                                     std::uint64_t seed = 1);

}  // namespace moshape
