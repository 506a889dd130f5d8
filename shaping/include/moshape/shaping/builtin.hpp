#pragma once
/// \file
/// Registration functions of the built-in shaping rules. Adding a rule to moshape is one source
/// file defining such a function plus one line in builtin_shaper_registry().

#include <moshape/shaping/registry.hpp>

namespace moshape {

/// Adds `none`: selection sees the raw objectives.
void register_none(ShaperRegistry& registry);
/// Adds `entropy-bonus`, the paper's rule: every objective plus beta times the kNN entropy of
/// the behaviour.
void register_entropy_bonus(ShaperRegistry& registry);
/// Adds `entropy-objective`: the raw objectives plus the kNN entropy as one more objective.
void register_entropy_objective(ShaperRegistry& registry);
/// Adds `novelty-bonus`: every objective plus weight times the behaviour's mean distance to
/// its k nearest behaviours in the population and an archive.
void register_novelty_bonus(ShaperRegistry& registry);

}  // namespace moshape
