// Exclusive contributions in 3 and more dimensions (1-D and 2-D live in hypervolume_2d.cpp).
// A point's contribution is the volume only it dominates: removing a duplicate or a weakly
// dominated point changes nothing, so those get 0, but dominated points still shrink the
// contributions of the points dominating them.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hypervolume_detail.hpp"

namespace moshape::hv_detail {
namespace {

std::vector<std::uint32_t> inside_indices(PointsView points, std::size_t dim,
                                          const double* reference) {
  std::vector<std::uint32_t> inside;
  for (std::size_t i = 0; i < points.size; ++i) {
    if (is_inside(points[i], reference, dim)) inside.push_back(static_cast<std::uint32_t>(i));
  }
  return inside;
}

void fill_sorted_by(PointsView points, std::vector<std::uint32_t> order, std::size_t axis,
                    OrderedSet3d::Column& column) {
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return points[a][axis] < points[b][axis]; });
  column.clear();
  column.reserve(order.size());
  for (std::uint32_t i : order)
    column.push_back(points[i][0], points[i][1], points[i][2], i);
}

}  // namespace

Vector contributions_3d(PointsView points, const double* reference) {
  Vector result = Vector::Zero(static_cast<Eigen::Index>(points.size));
  const std::vector<std::uint32_t> inside = inside_indices(points, 3, reference);
  OrderedSet3d set;
  fill_sorted_by(points, inside, 0, set.by_x);
  fill_sorted_by(points, inside, 2, set.by_z);
  ContributionWorkspace work;
  for (std::uint32_t i : inside) {
    result[i] = contribution_3d(points[i], set, i, reference, work).volume;
  }
  return result;
}

Vector contributions_wfg(PointsView points, std::size_t dim, const double* reference) {
  Vector result = Vector::Zero(static_cast<Eigen::Index>(points.size));
  const std::vector<std::uint32_t> inside = inside_indices(points, dim, reference);
  WfgSolver solver;
  std::vector<double> limits(inside.size() * dim);
  for (std::uint32_t i : inside) {
    const double* p = points[i];
    // Contribution = box(p) - HV(the other points clipped to p's box).
    std::size_t count = 0;
    bool covered = false;
    for (std::uint32_t j : inside) {
      if (j == i) continue;
      const double* q = points[j];
      double* out = limits.data() + count * dim;
      bool same = true;
      for (std::size_t k = 0; k < dim; ++k) {
        out[k] = std::max(p[k], q[k]);
        same = same && out[k] == p[k];
      }
      if (same) {
        covered = true;
        break;
      }
      ++count;
    }
    if (covered) continue;
    result[i] = box_volume(p, reference, dim) -
                solver.hypervolume_of_any(limits.data(), count, dim, reference);
  }
  return result;
}

}  // namespace moshape::hv_detail
