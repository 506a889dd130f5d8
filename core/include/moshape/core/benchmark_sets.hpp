#pragma once
/// \file
/// Standard point sets for benchmarks and the `moshape generate` command.

#include <Eigen/Core>
#include <string>
#include <vector>

#include <moshape/core/random.hpp>
#include <moshape/core/types.hpp>

namespace moshape {

/// n mutually non-dominated points in m objectives on the concave unit-sphere front: each point
/// is 1 - x / ||x|| with x a vector of |N(0, 1)| draws. Every coordinate lies in [0, 1], so the
/// reference point 1.1 in every objective encloses the set. Throws InvalidArgument unless
/// n >= 0 and m >= 1.
ObjectiveMatrix sphere_front_sample(Eigen::Index n, Eigen::Index m, Engine& engine);

/// The kinds point_set_of_kind() draws, as `moshape generate --kind` and the Python package's
/// generate() name them: "sphere", "gaussian", "uniform".
const std::vector<std::string>& point_set_kinds();

/// n points of m values of a named kind, drawn from `engine`: "sphere" (sphere_front_sample),
/// "gaussian" (N(0, 1) values, row by row) or "uniform" (U[0, 1) values, row by row). Throws
/// InvalidArgument naming an unknown kind and the known ones, or sizes as sphere_front_sample.
ObjectiveMatrix point_set_of_kind(const std::string& kind, Eigen::Index n, Eigen::Index m,
                                  Engine& engine);

}  // namespace moshape
