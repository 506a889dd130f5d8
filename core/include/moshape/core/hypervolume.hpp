#pragma once
/// \file
/// Exact hypervolume of a point set (all objectives minimised) with respect to a reference
/// point, choosing the fastest algorithm per dimension. Points that do not strictly dominate the
/// reference point contribute nothing; dominated and duplicate points are handled.

#include <cstddef>
#include <string>
#include <vector>

#include <moshape/core/types.hpp>

namespace moshape {

/// Which exact hypervolume algorithm runs; all give the same value up to rounding.
enum class HypervolumeAlgorithm {
  automatic,   ///< pick per dimension (the default)
  sweep_2d,    ///< O(n log n)
  sweep_3d,    ///< O(n log n), in the manner of Beume et al. / HV3D
  hv4d,        ///< O(n^2), HV4D+-style incremental 3-D contributions
  wfg,         ///< WFG recursion (any dimension >= 2), with the fast 3-D/4-D cases as base
  qhv,         ///< QHV-II divide and conquer around pivot points (any dimension >= 2)
  brute_force  ///< inclusion-exclusion over boxes; tiny inputs only, for tests
};

std::string to_string(HypervolumeAlgorithm algorithm);  ///< the enumerator's name, e.g. "hv4d"

/// Hypervolume of `points` (rows) w.r.t. `reference`. Throws InvalidArgument when the
/// dimensions disagree or a value is NaN.
double hypervolume(ObjectiveView points, const Vector& reference,
                   HypervolumeAlgorithm algorithm = HypervolumeAlgorithm::automatic);

/// Exclusive contribution of every point: HV(all) - HV(all but that point). Exact for any
/// dimension; fast dedicated algorithms in 2-D and 3-D. Duplicated points contribute 0.
/// O(n log n) in 2-D and 3-D.
Vector hypervolume_contributions(ObjectiveView points, const Vector& reference);

/// Row indices of the min(k, rows) points with the smallest exclusive contributions, ascending
/// by contribution, ties by index (what an SMS-EMOA-style truncation step removes first).
/// Throws like hypervolume_contributions.
std::vector<Eigen::Index> smallest_contributors(ObjectiveView points, const Vector& reference,
                                                std::size_t k);

/// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
inline double hypervolume(const ObjectiveMatrix& points, const Vector& reference,
                          HypervolumeAlgorithm algorithm = HypervolumeAlgorithm::automatic) {
  return hypervolume(ObjectiveView(points), reference, algorithm);
}
/// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
inline Vector hypervolume_contributions(const ObjectiveMatrix& points, const Vector& reference) {
  return hypervolume_contributions(ObjectiveView(points), reference);
}
/// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
inline std::vector<Eigen::Index> smallest_contributors(const ObjectiveMatrix& points,
                                                       const Vector& reference, std::size_t k) {
  return smallest_contributors(ObjectiveView(points), reference, k);
}

}  // namespace moshape
