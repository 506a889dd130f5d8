#include <moshape/core/benchmark_sets.hpp>

#include <cmath>
#include <string>

#include <moshape/core/errors.hpp>

namespace moshape {

ObjectiveMatrix sphere_front_sample(Eigen::Index n, Eigen::Index m, Engine& engine) {
  if (n < 0) {
    throw InvalidArgument("sphere_front_sample: n must be >= 0, got " + std::to_string(n));
  }
  if (m < 1) {
    throw InvalidArgument("sphere_front_sample: m must be >= 1, got " + std::to_string(m));
  }
  ObjectiveMatrix points(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    double norm = 0.0;
    // A zero vector has no direction: draw again (probability zero in exact arithmetic).
    while (norm == 0.0) {
      for (Eigen::Index k = 0; k < m; ++k)
        points(i, k) = std::abs(standard_normal(engine));
      norm = points.row(i).norm();
    }
    points.row(i) = (1.0 - points.row(i).array() / norm).matrix();
  }
  return points;
}

}  // namespace moshape
