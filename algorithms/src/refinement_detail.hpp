#pragma once
// The NLopt algorithm table behind RefinementSettings::algorithm (private to
// moshape_algorithms; keeps nlopt.h out of the public headers).

#include <nlopt.h>

#include <optional>
#include <string>

namespace moshape::detail {

// The NLopt algorithm a short or NLopt name (case-insensitive) selects, if usable alone.
std::optional<nlopt_algorithm> resolve_refinement_algorithm(const std::string& name);

// The short name when there is one ("bobyqa"), else NLopt's name ("LN_PRAXIS").
std::string canonical_algorithm_name(nlopt_algorithm algorithm);

}  // namespace moshape::detail
