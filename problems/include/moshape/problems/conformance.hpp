#pragma once
/// \file
/// Conformance check of a problem and its domain hooks, for moshape's problems and for users'
/// own (a plug-in's): run it from any test framework, e.g.
///   EXPECT_THAT(check_problem_conformance(domain, problem), testing::IsEmpty());

#include <cstdint>
#include <string>
#include <vector>

#include <moshape/problems/registry.hpp>

namespace moshape {

/// Draws `samples` genomes with the problem's sample_initial() and checks:
///  - finite bounds and initial genomes inside them;
///  - evaluate(): one finite objective per sense, as many names as objectives, a non-empty
///    behaviour with the same number of columns for every genome, and the same result when
///    called twice (evaluation is pure);
///  - evaluate_batch() equals evaluate() genome by genome;
///  - the domain's hooks, where it has them: a finite reference point with one value per
///    objective; agent blocks non-empty, ascending, disjoint and inside the genome; descriptors
///    with one name per component, finite bounds lower <= upper, and a value of that length for
///    every sampled individual; extra outputs with names and no directory in them.
/// Returns one message per violation; empty means the problem conforms.
std::vector<std::string> check_problem_conformance(const ProblemDomain& domain,
                                                   const Problem& problem, std::size_t samples = 8,
                                                   std::uint64_t seed = 1);

}  // namespace moshape
