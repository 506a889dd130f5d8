#pragma once
/// \file
/// The parameters shared by the entropy-based rules, and reading them from a spec.

#include <vector>

#include <moshape/core/entropy.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {

/// k, estimator and floor, declared the same way by every rule that estimates entropy.
std::vector<ParameterSpec> entropy_parameter_specs();
/// The EntropySettings of a spec whose rule declared entropy_parameter_specs().
EntropySettings entropy_settings_from(const ShaperParameters& parameters);

/// Entropy estimate of every individual's behaviour, in population order.
Vector behaviour_entropies(const std::vector<SampleMatrix>& behaviours,
                           const EntropySettings& settings, EntropyWorkspace& workspace);

}  // namespace moshape
