// 1-D and 2-D hypervolume and exclusive contributions.

#include <algorithm>
#include <array>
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
  std::vector<std::uint32_t> indices, index_scratch;  // for the contributions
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

// LSD radix sort of point indices by order_key(x), the keys recomputed from the points at each
// pass: 4-byte items instead of 16 keep the fresh pages of a first call few (on a VM each page
// fault costs about as much as sorting a hundred items). Equal keys keep ascending index order.
void sort_indices_by_x(PointsView points, std::vector<std::uint32_t>& items,
                       std::vector<std::uint32_t>& scratch) {
  constexpr int kBits = 11;
  constexpr int kPasses = (64 + kBits - 1) / kBits;
  constexpr std::size_t kBuckets = std::size_t{1} << kBits;
  const std::size_t n = items.size();
  const auto key = [&](std::uint32_t i) { return order_key(points[i][0]); };
  if (n < 256) {
    std::sort(items.begin(), items.end(), [&](std::uint32_t a, std::uint32_t b) {
      const std::uint64_t ka = key(a);
      const std::uint64_t kb = key(b);
      return ka < kb || (ka == kb && a < b);
    });
    return;
  }
  std::array<std::array<std::uint32_t, kBuckets>, kPasses> counts{};
  for (std::uint32_t i : items) {
    const std::uint64_t k = key(i);
    for (int pass = 0; pass < kPasses; ++pass) {
      ++counts[pass][(k >> (pass * kBits)) & (kBuckets - 1)];
    }
  }
  scratch.resize(n);
  const std::uint64_t first_key = key(items[0]);
  for (int pass = 0; pass < kPasses; ++pass) {
    auto& count = counts[pass];
    if (count[(first_key >> (pass * kBits)) & (kBuckets - 1)] == n) continue;
    std::uint32_t offset = 0;
    for (auto& c : count) {
      const std::uint32_t here = c;
      c = offset;
      offset += here;
    }
    for (std::uint32_t i : items) {
      scratch[count[(key(i) >> (pass * kBits)) & (kBuckets - 1)]++] = i;
    }
    items.swap(scratch);
  }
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
  auto& buffers = thread_buffers<Buffers2d>();
  std::vector<std::uint32_t>& items = buffers.indices;
  items.clear();
  items.reserve(points.size);
  for (std::size_t i = 0; i < points.size; ++i) {
    const double* p = points[i];
    if (p[0] < rx && p[1] < ry) items.push_back(static_cast<std::uint32_t>(i));
  }
  sort_indices_by_x(points, items, buffers.index_scratch);
  // Equal x in any y order is fine: a staircase point followed by one with the same x and a
  // lower y closes with zero area, and its y then bounds the newcomer (its box covers above it).
  bool open = false;
  std::uint32_t owner = 0;
  double cy = ry;       // the current staircase point's y (the best y so far)
  double strips = 0.0;  // its exclusive area left of kx
  double kx = 0.0;      // the x and y of its region's current upper-right step
  double ky = ry;
  for (const std::uint32_t index : items) {
    const double x = points[index][0] + 0.0;  // -0.0 as +0.0, like the sort's keys
    const double y = points[index][1];
    if (y < cy) {
      if (open) result[static_cast<Eigen::Index>(owner)] = strips + (x - kx) * (ky - cy);
      open = true;
      owner = index;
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
