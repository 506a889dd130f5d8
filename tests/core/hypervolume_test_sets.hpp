#pragma once
// Random point sets shared by the hypervolume tests.

#include <moshape/core/random.hpp>
#include <moshape/core/types.hpp>

namespace moshape::testing_sets {

// Coordinates on a coarse grid {0, 0.2, ..., 1.2}: many ties, duplicates and points on or past
// a reference of 1.
inline ObjectiveMatrix grid_points(Engine& engine, Eigen::Index n, Eigen::Index m) {
  ObjectiveMatrix points(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index k = 0; k < m; ++k) {
      points(i, k) = 0.2 * static_cast<double>(uniform_index(engine, 7));
    }
  }
  return points;
}

// Uniform in [0, 1.05): mostly inside a unit reference box, some outside.
inline ObjectiveMatrix uniform_points(Engine& engine, Eigen::Index n, Eigen::Index m) {
  ObjectiveMatrix points(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index k = 0; k < m; ++k)
      points(i, k) = uniform(engine, 0.0, 1.05);
  }
  return points;
}

}  // namespace moshape::testing_sets
