#pragma once
/// \file
/// Standard point sets for benchmarks and the `moshape generate` command.

#include <Eigen/Core>

#include <moshape/core/random.hpp>
#include <moshape/core/types.hpp>

namespace moshape {

/// n mutually non-dominated points in m objectives on the concave unit-sphere front: each point
/// is 1 - x / ||x|| with x a vector of |N(0, 1)| draws. Every coordinate lies in [0, 1], so the
/// reference point 1.1 in every objective encloses the set. Throws InvalidArgument unless
/// n >= 0 and m >= 1.
ObjectiveMatrix sphere_front_sample(Eigen::Index n, Eigen::Index m, Engine& engine);

}  // namespace moshape
