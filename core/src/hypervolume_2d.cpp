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
struct KeyIndex {
  std::uint64_t key;  // order_key(x)
  std::uint32_t index;
};

struct Buffers2d {
  std::vector<KeyY> items, scratch;
  struct {
    std::vector<KeyIndex> items, scratch;  // 16 bytes: fewer fresh pages
  } indexed;                               // for the contributions
};

}  // namespace

void release_hv_2d_buffers() {
  thread_buffers<Buffers2d>() = {};
}

double hv_2d(PointsView points, const double* reference) {
  const double rx = reference[0];
  const double ry = reference[1];
  auto& buffers = thread_buffers<Buffers2d>();
  auto& items = buffers.items;
  auto& scratch = buffers.scratch;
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

// One sweep in x order (the hypervolume kernel's radix sort). Each staircase point c owns the
// rectangle [c.x, next.x) x [c.y, upper), upper being the previous staircase y; the points after
// it in x order, until the next staircase point, are the ones only c dominates. Their union is
// a staircase too, so c's exclusive area is the region below it, summed as positive strips
// (no "rectangle minus shadow" cancellation) and closed when the next staircase point appears.
Vector contributions_2d(PointsView points, const double* reference) {
  const double rx = reference[0];
  const double ry = reference[1];
  Vector result = Vector::Zero(static_cast<Eigen::Index>(points.size));
  auto& [items, scratch] = thread_buffers<Buffers2d>().indexed;
  items.clear();
  items.reserve(points.size);
  for (std::size_t i = 0; i < points.size; ++i) {
    const double* p = points[i];
    if (p[0] < rx && p[1] < ry) {
      items.push_back({order_key(p[0]), static_cast<std::uint32_t>(i)});
    }
  }
  radix_sort(items, scratch);
  // Equal x in any y order is fine: a staircase point followed by one with the same x and a
  // lower y closes with zero area, and its y then bounds the newcomer (its box covers above it).
  bool open = false;
  std::uint32_t owner = 0;
  double cy = ry;       // the current staircase point's y (the best y so far)
  double strips = 0.0;  // its exclusive area left of kx
  double kx = 0.0;      // the x and y of its region's current upper-right step
  double ky = ry;
  for (const KeyIndex& item : items) {
    const double x = from_order_key(item.key);
    const double y = points[item.index][1];
    if (y < cy) {
      if (open) result[static_cast<Eigen::Index>(owner)] = strips + (x - kx) * (ky - cy);
      open = true;
      owner = item.index;
      strips = 0.0;
      kx = x;
      ky = cy;
      cy = y;
    } else if (y < ky) {  // dominated by the current point only: a new step of its shadow
      strips += (x - kx) * (ky - cy);
      kx = x;
      ky = y;
    }
  }
  if (open) result[static_cast<Eigen::Index>(owner)] = strips + (rx - kx) * (ky - cy);
  return result;
}

}  // namespace moshape::hv_detail
