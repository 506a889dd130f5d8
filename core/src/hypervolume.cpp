// Public entry points: argument checks and the choice of algorithm per dimension.

#include <moshape/core/hypervolume.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <moshape/core/errors.hpp>

#include "hypervolume_detail.hpp"

namespace moshape {
namespace {

std::string describe(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return std::to_string(value);
}

}  // namespace

namespace hv_detail {

void validate_input(ObjectiveView points, const Vector& reference, const char* caller) {
  const std::string where = std::string(caller) + ": ";
  if (points.cols() < 1) {
    throw InvalidArgument(where + "points must have at least 1 objective column, got " +
                          std::to_string(points.cols()));
  }
  if (reference.size() != points.cols()) {
    throw InvalidArgument(where + "reference point has " + std::to_string(reference.size()) +
                          " values but the points have " + std::to_string(points.cols()) +
                          " objective columns; they must be equal");
  }
  for (Eigen::Index k = 0; k < reference.size(); ++k) {
    if (!std::isfinite(reference[k])) {
      throw InvalidArgument(where + "reference[" + std::to_string(k) + "] is " +
                            describe(reference[k]) + "; reference values must be finite");
    }
  }
  const double* data = points.data();
  const auto total = static_cast<std::size_t>(points.size());
  for (std::size_t i = 0; i < total; ++i) {
    // +inf is allowed (such a point lies outside the box); NaN and -inf have no volume.
    if (std::isnan(data[i]) || data[i] == -std::numeric_limits<double>::infinity()) {
      const auto cols = static_cast<std::size_t>(points.cols());
      throw InvalidArgument(where + "point " + std::to_string(i / cols) + ", objective " +
                            std::to_string(i % cols) + " is " + describe(data[i]) +
                            "; values must be numbers other than NaN and -inf");
    }
  }
}

PointsView view_of(ObjectiveView points) {
  return {points.data(), static_cast<std::size_t>(points.rows()),
          static_cast<std::size_t>(points.cols())};
}

}  // namespace hv_detail

std::string to_string(HypervolumeAlgorithm algorithm) {
  switch (algorithm) {
    case HypervolumeAlgorithm::automatic:
      return "automatic";
    case HypervolumeAlgorithm::sweep_2d:
      return "sweep_2d";
    case HypervolumeAlgorithm::sweep_3d:
      return "sweep_3d";
    case HypervolumeAlgorithm::hv4d:
      return "hv4d";
    case HypervolumeAlgorithm::wfg:
      return "wfg";
    case HypervolumeAlgorithm::qhv:
      return "qhv";
    case HypervolumeAlgorithm::brute_force:
      return "brute_force";
  }
  return "unknown";
}

namespace {

double hv_1d(hv_detail::PointsView points, const double* reference) {
  double best = reference[0];
  for (std::size_t i = 0; i < points.size; ++i)
    best = std::min(best, points[i][0]);
  return reference[0] - best;
}

void require_dimension(HypervolumeAlgorithm algorithm, std::size_t required, std::size_t dim) {
  if (dim != required) {
    throw InvalidArgument("hypervolume: algorithm " + to_string(algorithm) + " needs exactly " +
                          std::to_string(required) + " objectives, got " + std::to_string(dim));
  }
}

HypervolumeAlgorithm automatic_choice(std::size_t dim) {
  switch (dim) {
    case 2:
      return HypervolumeAlgorithm::sweep_2d;
    case 3:
      return HypervolumeAlgorithm::sweep_3d;
    case 4:
      return HypervolumeAlgorithm::hv4d;
    default:  // 1.4-10x faster than WFG in 5-10 objectives (docs/results/performance.md)
      return HypervolumeAlgorithm::qhv;
  }
}

}  // namespace

double hypervolume(ObjectiveView points, const Vector& reference, HypervolumeAlgorithm algorithm) {
  hv_detail::validate_input(points, reference, "hypervolume");
  const hv_detail::PointsView view = hv_detail::view_of(points);
  const std::size_t dim = view.stride;
  const double* ref = reference.data();
  if (algorithm == HypervolumeAlgorithm::automatic) {
    if (dim == 1) return hv_1d(view, ref);
    algorithm = automatic_choice(dim);
  }
  switch (algorithm) {
    case HypervolumeAlgorithm::sweep_2d:
      require_dimension(algorithm, 2, dim);
      return hv_detail::hv_2d(view, ref);
    case HypervolumeAlgorithm::sweep_3d:
      require_dimension(algorithm, 3, dim);
      return hv_detail::hv_3d(view, ref);
    case HypervolumeAlgorithm::hv4d:
      require_dimension(algorithm, 4, dim);
      return hv_detail::hv_4d(view, ref);
    case HypervolumeAlgorithm::wfg:
      if (dim == 1) return hv_1d(view, ref);
      return hv_detail::hv_wfg(view, dim, ref);
    case HypervolumeAlgorithm::qhv:
      if (dim == 1) return hv_1d(view, ref);
      return hv_detail::hv_qhv(view, dim, ref);
    case HypervolumeAlgorithm::brute_force:
      return hv_detail::hv_brute_force(view, dim, ref);
    case HypervolumeAlgorithm::automatic:
      break;
  }
  return 0.0;
}

Vector hypervolume_contributions(ObjectiveView points, const Vector& reference) {
  hv_detail::validate_input(points, reference, "hypervolume_contributions");
  const hv_detail::PointsView view = hv_detail::view_of(points);
  const double* ref = reference.data();
  switch (view.stride) {
    case 1:
      return hv_detail::contributions_1d(view, ref);
    case 2:
      return hv_detail::contributions_2d(view, ref);
    case 3:
      return hv_detail::contributions_3d(view, ref);
    default:
      return hv_detail::contributions_qhv(view, view.stride, ref);
  }
}

std::vector<Eigen::Index> smallest_contributors(ObjectiveView points, const Vector& reference,
                                                std::size_t k) {
  const Vector contributions = hypervolume_contributions(points, reference);
  std::vector<Eigen::Index> order(static_cast<std::size_t>(contributions.size()));
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = static_cast<Eigen::Index>(i);
  const auto middle = order.begin() + static_cast<std::ptrdiff_t>(std::min(k, order.size()));
  const auto smaller = [&](Eigen::Index a, Eigen::Index b) {
    return contributions[a] < contributions[b] || (contributions[a] == contributions[b] && a < b);
  };
  // O(n + k log k): select, then sort only the k selected.
  if (middle != order.end()) std::nth_element(order.begin(), middle, order.end(), smaller);
  std::sort(order.begin(), middle, smaller);
  order.erase(middle, order.end());
  return order;
}

}  // namespace moshape
