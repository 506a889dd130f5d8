// 4-D hypervolume in O(n^2), in the manner of HV4D+ (Guerreiro & Fonseca 2017): a sweep along
// the fourth objective that keeps the 3-D non-dominated projections S of the points seen so far
// and their 3-D volume V, updated by each new point's exclusive 3-D contribution.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hypervolume_detail.hpp"

namespace moshape::hv_detail {
namespace {

// Removes the entries at `removed` (ascending) by sliding the gaps shut.
void erase_sorted_indices(OrderedSet3d::Column& c, const std::vector<std::uint32_t>& removed) {
  if (removed.empty()) return;
  const std::size_t n = c.size();
  std::size_t out = removed[0];
  for (std::size_t t = 0; t < removed.size(); ++t) {
    const std::size_t begin = removed[t] + 1;
    const std::size_t end = t + 1 < removed.size() ? removed[t + 1] : n;
    if (begin < end) {
      std::copy(c.x.begin() + begin, c.x.begin() + end, c.x.begin() + out);
      std::copy(c.y.begin() + begin, c.y.begin() + end, c.y.begin() + out);
      std::copy(c.z.begin() + begin, c.z.begin() + end, c.z.begin() + out);
      std::copy(c.id.begin() + begin, c.id.begin() + end, c.id.begin() + out);
      out += end - begin;
    }
  }
  c.x.resize(out);
  c.y.resize(out);
  c.z.resize(out);
  c.id.resize(out);
}

// Adds p (not weakly dominated by S, id `id`) to S and drops the points of S it weakly
// dominates, given by their by_z indices.
void insert_into_front(const double* p, std::uint32_t id, OrderedSet3d& set,
                       std::vector<std::uint32_t>& removed) {
  const double px = p[0];
  const double py = p[1];
  const double pz = p[2];
  auto& bx = set.by_x;
  auto& bz = set.by_z;
  if (!removed.empty()) {
    erase_sorted_indices(bz, removed);
    // The same points in x order: find each by its x and id (ids are unique).
    for (std::uint32_t& r : removed)
      r = 0;
    std::size_t count = 0;
    for (std::size_t j = static_cast<std::size_t>(std::lower_bound(bx.x.begin(), bx.x.end(), px) -
                                                  bx.x.begin());
         j < bx.size(); ++j) {
      if (bx.y[j] >= py && bx.z[j] >= pz) removed[count++] = static_cast<std::uint32_t>(j);
      if (count == removed.size()) break;
    }
    removed.resize(count);
    erase_sorted_indices(bx, removed);
  }
  const auto at_x =
      static_cast<std::size_t>(std::upper_bound(bx.x.begin(), bx.x.end(), px) - bx.x.begin());
  bx.insert(at_x, px, py, pz, id);
  const auto at_z =
      static_cast<std::size_t>(std::upper_bound(bz.z.begin(), bz.z.end(), pz) - bz.z.begin());
  bz.insert(at_z, px, py, pz, id);
}

}  // namespace

double hv_4d_presorted(PointsView points, const double* reference, Hv4dWorkspace& work) {
  const std::size_t n = points.size;
  OrderedSet3d& set = work.set;
  set.clear();
  set.reserve(n);
  double volume_3d = 0.0;
  double volume = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double* p = points[k];
    const Contribution3d c =
        contribution_3d(p, set, kNoId, reference, work.contribution, &work.removed);
    if (!c.dominated) {
      volume_3d += c.volume;
      insert_into_front(p, static_cast<std::uint32_t>(k), set, work.removed);
    }
    const double w_next = k + 1 < n ? points[k + 1][3] : reference[3];
    volume += volume_3d * (w_next - p[3]);
  }
  return volume;
}

double hv_4d(PointsView points, const double* reference) {
  std::vector<Sweep3dWorkspace::KeyIndex> by_w, scratch;
  by_w.reserve(points.size);
  for (std::size_t i = 0; i < points.size; ++i) {
    if (is_inside(points[i], reference, 4)) {
      by_w.push_back({order_key(points[i][3]), static_cast<std::uint32_t>(i)});
    }
  }
  radix_sort(by_w, scratch);
  std::vector<double> sorted(by_w.size() * 4);
  for (std::size_t k = 0; k < by_w.size(); ++k) {
    const double* p = points[by_w[k].index];
    std::copy(p, p + 4, sorted.data() + 4 * k);
  }
  Hv4dWorkspace work;
  return hv_4d_presorted({sorted.data(), by_w.size(), 4}, reference, work);
}

}  // namespace moshape::hv_detail
