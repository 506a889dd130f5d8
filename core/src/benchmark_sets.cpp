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

const std::vector<std::string>& point_set_kinds() {
  static const std::vector<std::string> kinds = {"sphere", "gaussian", "uniform"};
  return kinds;
}

ObjectiveMatrix point_set_of_kind(const std::string& kind, Eigen::Index n, Eigen::Index m,
                                  Engine& engine) {
  if (kind == "sphere") return sphere_front_sample(n, m, engine);
  if (kind != "gaussian" && kind != "uniform") {
    throw InvalidArgument("point set kind '" + kind + "' is unknown; expected one of: sphere, " +
                          "gaussian, uniform");
  }
  if (n < 0 || m < 1) {
    throw InvalidArgument("point_set_of_kind: expected n >= 0 and m >= 1, got n = " +
                          std::to_string(n) + ", m = " + std::to_string(m));
  }
  ObjectiveMatrix points(n, m);
  const bool gaussian = kind == "gaussian";
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < m; ++j)
      points(i, j) = gaussian ? standard_normal(engine) : uniform01(engine);
  }
  return points;
}

}  // namespace moshape
