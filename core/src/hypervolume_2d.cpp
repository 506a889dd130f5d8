// 1-D and 2-D hypervolume and exclusive contributions.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hypervolume_detail.hpp"

namespace moshape::hv_detail {
namespace {

// Inverse of order_key.
double from_order_key(std::uint64_t key) {
  constexpr std::uint64_t sign = 1ULL << 63;
  return std::bit_cast<double>((key & sign) != 0 ? key & ~sign : ~key);
}

struct KeyY {
  std::uint64_t key;  // order_key(x)
  double y;
};

// Per-thread buffers: at 10^6 points, fresh pages for the two 16 MB arrays cost as much as
// the sort itself. They are kept (grow-only) for the thread's next call, until released.
struct Buffers2d {
  std::vector<KeyY> items, scratch;
};

}  // namespace

void release_hv_2d_buffers() {
  thread_buffers<Buffers2d>() = {};
}

double hv_2d(PointsView points, const double* reference) {
  const double rx = reference[0];
  const double ry = reference[1];
  auto& [items, scratch] = thread_buffers<Buffers2d>();
  items.clear();
  items.reserve(points.size);
  for (std::size_t i = 0; i < points.size; ++i) {
    const double* p = points[i];
    if (p[0] < rx && p[1] < ry) items.push_back({order_key(p[0]), p[1]});
  }
  radix_sort(items, scratch);
  // Horizontal strips: each point that lowers the best y so far adds the strip between the two
  // y values, spanning from its x to the reference. The order among equal x does not matter.
  double best_y = ry;
  double area = 0.0;
  for (const KeyY& item : items) {
    if (item.y < best_y) {
      area += (rx - from_order_key(item.key)) * (best_y - item.y);
      best_y = item.y;
    }
  }
  return area;
}

Vector contributions_1d(PointsView points, const double* reference) {
  Vector result = Vector::Zero(static_cast<Eigen::Index>(points.size));
  double lowest = reference[0];
  double second = reference[0];
  std::size_t lowest_index = points.size;
  for (std::size_t i = 0; i < points.size; ++i) {
    const double v = points[i][0];
    if (v < lowest) {
      second = lowest;
      lowest = v;
      lowest_index = i;
    } else if (v < second) {
      second = v;
    }
  }
  if (lowest_index < points.size) {
    result[static_cast<Eigen::Index>(lowest_index)] = second - lowest;
  }
  return result;
}

namespace {

// One point of the non-dominated staircase and the points only it dominates.
struct FrontEntry {
  std::size_t index;
  bool duplicated = false;
  std::vector<std::size_t> shadowed;  // in (x, y) order
};

// Area of the union of the boxes [p, corner] of `shadowed` (sorted by x, then y).
double shadow_area(PointsView points, const std::vector<std::size_t>& shadowed,
                   const double* corner) {
  double best_y = corner[1];
  double area = 0.0;
  for (std::size_t i : shadowed) {
    const double* p = points[i];
    if (p[1] < best_y) {
      area += (corner[0] - p[0]) * (best_y - p[1]);
      best_y = p[1];
    }
  }
  return area;
}

}  // namespace

Vector contributions_2d(PointsView points, const double* reference) {
  Vector result = Vector::Zero(static_cast<Eigen::Index>(points.size));
  std::vector<std::size_t> order;
  order.reserve(points.size);
  for (std::size_t i = 0; i < points.size; ++i) {
    if (is_inside(points[i], reference, 2)) order.push_back(i);
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double* p = points[a];
    const double* q = points[b];
    return p[0] < q[0] || (p[0] == q[0] && p[1] < q[1]);
  });
  // Split into the staircase and, for each staircase point, the points dominated by it alone:
  // those are the only ones that cut into its exclusive region.
  std::vector<FrontEntry> front;
  double best_y = reference[1];
  for (std::size_t i : order) {
    const double* p = points[i];
    if (p[1] < best_y) {
      front.push_back({i, false, {}});
      best_y = p[1];
      continue;
    }
    FrontEntry& owner = front.back();  // non-empty: p is dominated by an earlier point
    const double* q = points[owner.index];
    if (p[0] == q[0] && p[1] == q[1]) {
      owner.duplicated = true;
      continue;
    }
    const double upper = front.size() > 1 ? points[front[front.size() - 2].index][1] : reference[1];
    if (p[1] < upper) owner.shadowed.push_back(i);
  }
  for (std::size_t k = 0; k < front.size(); ++k) {
    if (front[k].duplicated) continue;
    const double* p = points[front[k].index];
    const double corner[2] = {k + 1 < front.size() ? points[front[k + 1].index][0] : reference[0],
                              k > 0 ? points[front[k - 1].index][1] : reference[1]};
    const double region = (corner[0] - p[0]) * (corner[1] - p[1]);
    result[static_cast<Eigen::Index>(front[k].index)] =
        region - shadow_area(points, front[k].shadowed, corner);
  }
  return result;
}

}  // namespace moshape::hv_detail
