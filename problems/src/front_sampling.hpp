#pragma once
// Helpers the analytic front samplers share (private to moshape_problems).

#include <cstddef>
#include <functional>
#include <vector>

#include <moshape/core/types.hpp>

namespace moshape::detail {

// Das-Dennis lattice on the unit simplex in `dimension` coordinates, with the largest number
// of divisions that gives at most `points` points (at least one division: the corners).
ObjectiveMatrix simplex_lattice(std::size_t dimension, std::size_t points);

// The t in [0,1] of a dense uniform sample at which `cost(t)` is lower than at every smaller
// sampled t: the non-dominated part of the curve (t, cost(t)) when both are minimised.
std::vector<double> non_dominated_parameters(const std::function<double(double)>& cost,
                                             std::size_t dense_count);

// `count` values picked at evenly spaced indices (first and last included) of `values`; all of
// them when there are fewer.
std::vector<double> pick_evenly(const std::vector<double>& values, std::size_t count);

// nadir + 0.1 * (nadir - ideal) of a front sample: the default hypervolume reference point.
Vector padded_nadir(const ObjectiveMatrix& front);

}  // namespace moshape::detail
