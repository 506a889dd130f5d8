#pragma once
/// \file
/// The rover domain as a registered problem: `rover`, read from a scenario file, with its hooks
/// (rewards above zero as reference point, one genome block per rover, trajectories.csv of the
/// front, and the team's final and mean positions as behaviour descriptors).

#include <moshape/problems/registry.hpp>

namespace moshape::rover {

/// Adds the `rover` domain to `registry`.
void register_rover_problem(ProblemRegistry& registry);

}  // namespace moshape::rover
