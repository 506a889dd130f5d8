#pragma once
/// \file
/// Distance-based quality indicators against a reference set (all objectives minimised).

#include <moshape/core/types.hpp>

namespace moshape {

/// Inverted generational distance: mean over reference points of the Euclidean distance to
/// the nearest point of `approximation`.
double igd(ObjectiveView approximation, ObjectiveView reference_set);

/// IGD+ (Ishibuchi et al. 2015): as IGD with d+(z, a) = ||max(a - z, 0)||.
double igd_plus(ObjectiveView approximation, ObjectiveView reference_set);

/// Additive epsilon indicator: the smallest eps such that every reference point is weakly
/// dominated by some approximation point translated by -eps.
double additive_epsilon(ObjectiveView approximation, ObjectiveView reference_set);

/// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
inline double igd(const ObjectiveMatrix& approximation, const ObjectiveMatrix& reference_set) {
  return igd(ObjectiveView(approximation), ObjectiveView(reference_set));
}
/// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
inline double igd_plus(const ObjectiveMatrix& approximation, const ObjectiveMatrix& reference_set) {
  return igd_plus(ObjectiveView(approximation), ObjectiveView(reference_set));
}
/// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
inline double additive_epsilon(const ObjectiveMatrix& approximation,
                               const ObjectiveMatrix& reference_set) {
  return additive_epsilon(ObjectiveView(approximation), ObjectiveView(reference_set));
}

}  // namespace moshape
