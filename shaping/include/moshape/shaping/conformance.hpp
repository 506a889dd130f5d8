#pragma once
/// \file
/// Conformance check of a Shaper, for moshape's rules and for users' own: run it from any test
/// framework, e.g.  EXPECT_THAT(check_shaper_conformance(rule, make_conformance_population()),
///                              testing::IsEmpty());

#include <cstdint>
#include <string>
#include <vector>

#include <moshape/shaping/registry.hpp>
#include <moshape/shaping/shaper.hpp>

namespace moshape {

/// A synthetic evaluated population: raw objectives in [0, 1), one random behaviour sample
/// matrix per individual (samples x features), and the senses of the objectives.
struct ConformancePopulation {
  ObjectiveMatrix raw;                   ///< individuals x objectives
  std::vector<SampleMatrix> behaviours;  ///< one per individual
  std::vector<Sense> senses;             ///< one per objective
};

/// A population of the given shape, drawn from `seed`.
ConformancePopulation make_conformance_population(Eigen::Index individuals = 20,
                                                  Eigen::Index objectives = 2,
                                                  Eigen::Index samples = 25,
                                                  Eigen::Index features = 4,
                                                  std::uint64_t seed = 1);

/// Checks, over several generations with progress from 0 to 1:
///  - one output row per individual, at least as many columns as raw objectives, all finite;
///  - the raw objectives and behaviours it was given are unchanged;
///  - determinism: two clones fed the same calls give identical outputs, and a clone taken
///    mid-run continues exactly like the original (state is copied);
///  - what it declares: valid, distinct metric names, and values only of declared metrics;
///    published entropies (one per individual) equal to knn_entropy() with their settings;
///  - its scope: a rule that needs no population shapes each individual alone as among the
///    others, one that reads no progress gives the same output at progress 0 and 1;
///  - with a registry: spec() parses back to a rule with the same spec and the same output.
/// The views carry row identities (the same individuals every generation, as survivors) and
/// ages, no genomes.
/// Returns one message per violation; empty means the shaper conforms.
std::vector<std::string> check_shaper_conformance(const Shaper& shaper,
                                                  const ConformancePopulation& population,
                                                  const ShaperRegistry* registry = nullptr);

}  // namespace moshape
