#pragma once
/// \file
/// Pareto dominance, non-dominated sorting and crowding distance (all objectives minimised).

#include <cstddef>
#include <vector>

#include <moshape/core/types.hpp>

namespace moshape {

/// a dominates b: a is no worse in every objective and better in at least one.
bool dominates(const double* a, const double* b, Eigen::Index m);
/// Row a of `points` dominates row b.
inline bool dominates(const ObjectiveMatrix& points, Eigen::Index a, Eigen::Index b) {
  return dominates(points.row(a).data(), points.row(b).data(), points.cols());
}

/// Fronts of non-dominated sorting: fronts[0] is the non-dominated set, fronts[1] the
/// non-dominated set of the rest, ... Indices within a front are ascending.
/// O(N log N) for two objectives; a general algorithm for more.
std::vector<std::vector<std::size_t>> non_dominated_sort(ObjectiveView points);

/// rank[i] = index of the front that holds point i.
std::vector<std::size_t> non_domination_ranks(ObjectiveView points);

/// Indices (ascending) of the points no other point dominates. Duplicates are all kept.
std::vector<std::size_t> non_dominated_indices(ObjectiveView points);

/// The distinct non-dominated objective vectors: members[i] is the lowest index holding the i-th
/// one (ascending), counts[i] how many points hold exactly that vector. A front of 75 members of
/// which 66 share one vector has 10 distinct points.
struct DistinctFront {
  std::vector<std::size_t> members;  ///< lowest index holding each distinct vector
  std::vector<std::size_t> counts;   ///< points holding it
};
/// The distinct non-dominated vectors of `points` (rows, minimised).
DistinctFront distinct_non_dominated(ObjectiveView points);

/// Crowding distance (Deb et al. 2002) of the members of one front, in the order of `front`.
/// Boundary members get +infinity; each objective's contribution is normalised by its range in
/// the front (a zero range contributes nothing).
std::vector<double> crowding_distance(ObjectiveView points, const std::vector<std::size_t>& front);

/// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
inline std::vector<std::vector<std::size_t>> non_dominated_sort(const ObjectiveMatrix& points) {
  return non_dominated_sort(ObjectiveView(points));
}
/// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
inline std::vector<std::size_t> non_domination_ranks(const ObjectiveMatrix& points) {
  return non_domination_ranks(ObjectiveView(points));
}
/// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
inline std::vector<std::size_t> non_dominated_indices(const ObjectiveMatrix& points) {
  return non_dominated_indices(ObjectiveView(points));
}
/// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
inline DistinctFront distinct_non_dominated(const ObjectiveMatrix& points) {
  return distinct_non_dominated(ObjectiveView(points));
}
/// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
inline std::vector<double> crowding_distance(const ObjectiveMatrix& points,
                                             const std::vector<std::size_t>& front) {
  return crowding_distance(ObjectiveView(points), front);
}

}  // namespace moshape
