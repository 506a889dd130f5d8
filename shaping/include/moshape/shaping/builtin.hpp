#pragma once
// Registration functions of the built-in shaping rules. Adding a rule to moshape is one source
// file defining such a function plus one line in builtin_shaper_registry().

#include <moshape/shaping/registry.hpp>

namespace moshape {

void register_none(ShaperRegistry& registry);
void register_entropy_bonus(ShaperRegistry& registry);
void register_entropy_objective(ShaperRegistry& registry);
void register_novelty_bonus(ShaperRegistry& registry);

}  // namespace moshape
