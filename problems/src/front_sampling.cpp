#include "front_sampling.hpp"

#include <algorithm>
#include <limits>

namespace moshape::detail {
namespace {

// C(divisions + dimension - 1, dimension - 1) as a double, so it cannot overflow.
double lattice_size(std::size_t dimension, std::size_t divisions) {
  double size = 1.0;
  for (std::size_t i = 1; i < dimension; ++i) {
    size *= static_cast<double>(divisions + i) / static_cast<double>(i);
  }
  return size;
}

// Appends every composition of `remaining` into the coordinates from `position` on.
void append_compositions(std::vector<std::size_t>& parts, std::size_t position,
                         std::size_t remaining, std::vector<std::vector<std::size_t>>& out) {
  if (position + 1 == parts.size()) {
    parts[position] = remaining;
    out.push_back(parts);
    return;
  }
  for (std::size_t value = 0; value <= remaining; ++value) {
    parts[position] = remaining - value;
    append_compositions(parts, position + 1, value, out);
  }
}

}  // namespace

ObjectiveMatrix simplex_lattice(std::size_t dimension, std::size_t points) {
  std::size_t divisions = 1;
  while (lattice_size(dimension, divisions + 1) <= static_cast<double>(points))
    ++divisions;
  std::vector<std::vector<std::size_t>> compositions;
  std::vector<std::size_t> parts(dimension, 0);
  append_compositions(parts, 0, divisions, compositions);
  ObjectiveMatrix lattice(static_cast<Eigen::Index>(compositions.size()),
                          static_cast<Eigen::Index>(dimension));
  for (std::size_t row = 0; row < compositions.size(); ++row) {
    for (std::size_t col = 0; col < dimension; ++col) {
      lattice(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(col)) =
          static_cast<double>(compositions[row][col]) / static_cast<double>(divisions);
    }
  }
  return lattice;
}

std::vector<double> non_dominated_parameters(const std::function<double(double)>& cost,
                                             std::size_t dense_count) {
  std::vector<double> kept;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < dense_count; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(dense_count - 1);
    const double value = cost(t);
    if (value < best) {
      best = value;
      kept.push_back(t);
    }
  }
  return kept;
}

std::vector<double> pick_evenly(const std::vector<double>& values, std::size_t count) {
  if (values.size() <= count || count < 2) return values;
  std::vector<double> picked(count);
  for (std::size_t i = 0; i < count; ++i) {
    // Rounded position i * (size - 1) / (count - 1), in integers so the ends are exact.
    const std::size_t index = (i * (values.size() - 1) + (count - 1) / 2) / (count - 1);
    picked[i] = values[index];
  }
  return picked;
}

Vector padded_nadir(const ObjectiveMatrix& front) {
  const Vector nadir = front.colwise().maxCoeff().transpose();
  const Vector ideal = front.colwise().minCoeff().transpose();
  return nadir + 0.1 * (nadir - ideal);
}

}  // namespace moshape::detail
