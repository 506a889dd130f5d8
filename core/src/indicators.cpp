#include <moshape/core/indicators.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <moshape/core/errors.hpp>

namespace moshape {

namespace {

void check_set(ObjectiveView set, const char* function, const char* argument) {
  if (set.rows() == 0) {
    throw InvalidArgument(std::string(function) + ": " + argument +
                          " is empty; expected at least one point");
  }
  for (Eigen::Index row = 0; row < set.rows(); ++row) {
    for (Eigen::Index col = 0; col < set.cols(); ++col) {
      if (std::isnan(set(row, col))) {
        throw InvalidArgument(std::string(function) + ": " + argument + "(" + std::to_string(row) +
                              ", " + std::to_string(col) +
                              ") is NaN; expected every objective value to be a number");
      }
    }
  }
}

void check_sets(ObjectiveView approximation, ObjectiveView reference_set, const char* function) {
  check_set(approximation, function, "approximation");
  check_set(reference_set, function, "reference_set");
  if (approximation.cols() != reference_set.cols()) {
    throw InvalidArgument(
        std::string(function) + ": approximation has " + std::to_string(approximation.cols()) +
        " objectives but reference_set has " + std::to_string(reference_set.cols()) +
        "; expected the same number of objectives");
  }
  if (approximation.cols() == 0) {
    throw InvalidArgument(std::string(function) +
                          ": the point sets have 0 objectives; expected at least one");
  }
}

// Squared Euclidean distance from reference point z to approximation point a.
double squared_distance(const double* z, const double* a, Eigen::Index m) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double diff = a[i] - z[i];
    sum += diff * diff;
  }
  return sum;
}

// Squared IGD+ distance: only the objectives where a is worse than z count.
double squared_plus_distance(const double* z, const double* a, Eigen::Index m) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double excess = std::max(a[i] - z[i], 0.0);
    sum += excess * excess;
  }
  return sum;
}

// Mean over reference points z of sqrt(min_a distance2(z, a)).
template <class SquaredDistance>
double mean_nearest_distance(ObjectiveView approximation, ObjectiveView reference_set,
                             SquaredDistance distance2) {
  const Eigen::Index m = reference_set.cols();
  double total = 0.0;
  for (Eigen::Index r = 0; r < reference_set.rows(); ++r) {
    const double* z = reference_set.row(r).data();
    double nearest = std::numeric_limits<double>::infinity();
    for (Eigen::Index a = 0; a < approximation.rows(); ++a) {
      nearest = std::min(nearest, distance2(z, approximation.row(a).data(), m));
    }
    total += std::sqrt(nearest);  // one sqrt per reference point, not per pair
  }
  return total / static_cast<double>(reference_set.rows());
}

}  // namespace

double igd(ObjectiveView approximation, ObjectiveView reference_set) {
  check_sets(approximation, reference_set, "igd");
  return mean_nearest_distance(approximation, reference_set, squared_distance);
}

double igd_plus(ObjectiveView approximation, ObjectiveView reference_set) {
  check_sets(approximation, reference_set, "igd_plus");
  return mean_nearest_distance(approximation, reference_set, squared_plus_distance);
}

double additive_epsilon(ObjectiveView approximation, ObjectiveView reference_set) {
  check_sets(approximation, reference_set, "additive_epsilon");
  const Eigen::Index m = reference_set.cols();
  double epsilon = -std::numeric_limits<double>::infinity();
  for (Eigen::Index r = 0; r < reference_set.rows(); ++r) {
    const double* z = reference_set.row(r).data();
    double best = std::numeric_limits<double>::infinity();  // min over a of max_i (a_i - z_i)
    for (Eigen::Index a = 0; a < approximation.rows() && best > epsilon; ++a) {
      // A point whose shift already exceeds `best` cannot improve it: stop its scan early.
      const double* point = approximation.row(a).data();
      double shift = -std::numeric_limits<double>::infinity();
      for (Eigen::Index i = 0; i < m && shift < best; ++i)
        shift = std::max(shift, point[i] - z[i]);
      best = std::min(best, shift);
    }
    epsilon = std::max(epsilon, best);
  }
  return epsilon;
}

}  // namespace moshape
