// 4-D hypervolume in O(n^2), in the manner of HV4D+ (Guerreiro & Fonseca 2017): a sweep along
// the fourth objective that keeps the 3-D non-dominated projections S of the points seen so far
// and their 3-D volume V, updated by each new point's exclusive 3-D contribution.

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "hypervolume_detail.hpp"

namespace moshape::hv_detail {
namespace {

// Rewrites `values` (old size n) without the entries at `removed` (k >= 1, ascending) and with
// `value` inserted before old index `at`, in one pass of block moves.
template <class T>
void erase_and_insert(std::vector<T>& values, const std::uint32_t* removed, std::size_t k,
                      std::size_t at, T value) {
  const std::size_t n = values.size();
  T* v = values.data();
  std::size_t out = 0;
  std::size_t in = 0;
  std::size_t t = 0;
  if (at <= removed[0]) {
    // Open the slot by moving [at, removed[0]) one to the right over the first removed entry.
    std::copy_backward(v + at, v + removed[0], v + removed[0] + 1);
    v[at] = value;
    out = removed[0] + 1;
    in = removed[0] + 1;
    t = 1;
  } else {
    out = removed[0];
    in = removed[0] + 1;
    t = 1;
    // Entries before the insertion point: one removal already happened, so `out` < `in`.
    for (; t < k && removed[t] < at; ++t) {
      std::copy(v + in, v + removed[t], v + out);
      out += removed[t] - in;
      in = removed[t] + 1;
    }
    std::copy(v + in, v + at, v + out);
    out += at - in;
    in = at;
    v[out++] = value;
  }
  for (; t < k; ++t) {
    if (in != out) std::copy(v + in, v + removed[t], v + out);  // not onto itself
    out += removed[t] - in;
    in = removed[t] + 1;
  }
  // With exactly one entry removed, the tail is already in place.
  if (in != out) std::copy(v + in, v + n, v + out);
  values.resize(out + (n - in));
}

// Adds p (not weakly dominated by S) to S before old index `at`, dropping the points of S it
// weakly dominates (ascending indices `removed`).
void insert_into_front(const double* p, OrderedSet3d& set,
                       const std::vector<std::uint32_t>& removed, std::size_t at) {
  std::vector<double>* columns[] = {&set.x, &set.y, &set.z};
  for (std::size_t k = 0; k < 3; ++k) {
    std::vector<double>& column = *columns[k];
    if (removed.empty()) {
      column.insert(column.begin() + static_cast<std::ptrdiff_t>(at), p[k]);
    } else {
      erase_and_insert(column, removed.data(), removed.size(), at, p[k]);
    }
  }
}

}  // namespace

namespace {

// The sweep of hv_4d_presorted over n points given by point(k), k = 0..n-1.
template <class PointAt>
double sweep_4d(std::size_t n, PointAt point, const double* reference, Hv4dWorkspace& work) {
  OrderedSet3d& set = work.set;
  set.clear();
  set.reserve(n);
  double volume_3d = 0.0;
  double volume = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double* p = point(k);
    const Contribution3d c = contribution_3d(p, set, reference, work.contribution, work.removed);
    if (!c.dominated) {
      volume_3d += c.volume;
      insert_into_front(p, set, work.removed, work.contribution.z_rank);
    }
    const double w_next = k + 1 < n ? point(k + 1)[3] : reference[3];
    volume += volume_3d * (w_next - p[3]);
  }
  return volume;
}

}  // namespace

double hv_4d_presorted(PointsView points, const double* reference, Hv4dWorkspace& work) {
  return sweep_4d(
      points.size, [points](std::size_t k) { return points[k]; }, reference, work);
}

namespace {

// The uncovered part of a point's x-y section [px, rx) x [py, ry) under a 2-D staircase of
// clipped points (x ascending, y descending, none weakly dominating another).
struct SmallStaircase {
  std::array<double, kSmall4dMaxPoints> x, y;
  std::size_t size = 0;

  // Adds (qx, qy) (both already clipped to >= px, py) unless a step weakly dominates it.
  void add(double qx, double qy) {
    std::size_t at = 0;
    while (at < size && x[at] <= qx) {
      if (y[at] <= qy) return;  // weakly dominated
      ++at;
    }
    // Steps from `at` on have x > qx; those with y >= qy are dominated by (qx, qy).
    std::size_t end = at;
    while (end < size && y[end] >= qy)
      ++end;
    if (end == at) {
      for (std::size_t i = size; i > at; --i) {
        x[i] = x[i - 1];
        y[i] = y[i - 1];
      }
      ++size;
    } else {
      const std::size_t gap = end - at - 1;
      for (std::size_t i = end; i < size; ++i) {
        x[i - gap] = x[i];
        y[i - gap] = y[i];
      }
      size -= gap;
    }
    x[at] = qx;
    y[at] = qy;
  }

  // Uncovered area as a sum of non-negative strips (no cancellation).
  double uncovered(double px, double py, double rx, double ry) const {
    double left = px;
    double height = ry;
    double area = 0.0;
    for (std::size_t i = 0; i < size; ++i) {
      area += (x[i] - left) * (height - py);
      left = x[i];
      height = y[i];
    }
    return area + (rx - left) * (height - py);
  }
};

}  // namespace

double hv_4d_small_presorted(PointsView points, const double* reference) {
  // The same sweep along w as hv_4d_presorted, for a few points: the 3-D front is a small array
  // in ascending z, and each exclusive 3-D contribution is a z sweep over it with a 2-D
  // staircase in the point's x-y section. O(n^3) with no setup, allocation or index upkeep.
  const std::size_t n = points.size;
  std::array<double, 3 * kSmall4dMaxPoints> front;  // x, y, z rows in ascending z
  std::size_t size = 0;
  double volume_3d = 0.0;
  double volume = 0.0;
  const double rx = reference[0];
  const double ry = reference[1];
  const double rz = reference[2];
  for (std::size_t k = 0; k < n; ++k) {
    const double* p = points[k];
    const double px = p[0];
    const double py = p[1];
    const double pz = p[2];
    bool dominated = false;
    for (std::size_t j = 0; j < size && !dominated; ++j) {
      const double* q = front.data() + 3 * j;
      dominated = q[0] <= px && q[1] <= py && q[2] <= pz;
    }
    if (!dominated) {
      SmallStaircase stairs;
      std::size_t j = 0;
      for (; j < size && front[3 * j + 2] <= pz; ++j)
        stairs.add(std::max(front[3 * j], px), std::max(front[3 * j + 1], py));
      double area = stairs.uncovered(px, py, rx, ry);
      double z_previous = pz;
      double contribution = 0.0;
      for (; j < size && area > 0.0; ++j) {
        const double* q = front.data() + 3 * j;
        contribution += area * (q[2] - z_previous);
        z_previous = q[2];
        stairs.add(std::max(q[0], px), std::max(q[1], py));
        area = stairs.uncovered(px, py, rx, ry);
      }
      if (area > 0.0) contribution += area * (rz - z_previous);
      volume_3d += contribution;
      // Drop the front points p weakly dominates; insert p after the points with z <= p.z.
      std::size_t out = 0;
      std::size_t at = 0;
      for (std::size_t i = 0; i < size; ++i) {
        const double* q = front.data() + 3 * i;
        if (px <= q[0] && py <= q[1] && pz <= q[2]) continue;
        if (out != i) std::copy(q, q + 3, front.data() + 3 * out);
        ++out;
        if (q[2] <= pz) at = out;
      }
      for (std::size_t i = out; i > at; --i)
        std::copy(front.data() + 3 * (i - 1), front.data() + 3 * i, front.data() + 3 * i);
      std::copy(p, p + 3, front.data() + 3 * at);
      size = out + 1;
    }
    const double w_next = k + 1 < n ? points[k + 1][3] : reference[3];
    volume += volume_3d * (w_next - p[3]);
  }
  return volume;
}

namespace {

// Buffers persist between calls (per thread) until released, as in the 2-D and 3-D sweeps.
struct Buffers4d {
  std::vector<Sweep3dWorkspace::KeyIndex> by_w, scratch;
  Hv4dWorkspace work;
};

}  // namespace

void release_hv_4d_buffers() {
  thread_buffers<Buffers4d>() = {};
}

double hv_4d(PointsView points, const double* reference) {
  Buffers4d& buffers = thread_buffers<Buffers4d>();
  auto& by_w = buffers.by_w;
  by_w.clear();
  by_w.reserve(points.size);
  for (std::size_t i = 0; i < points.size; ++i) {
    if (is_inside(points[i], reference, 4)) {
      by_w.push_back({order_key(points[i][3]), static_cast<std::uint32_t>(i)});
    }
  }
  // Ties keep the input order: both sorts are stable.
  if (by_w.size() < kRadixMinItems) {
    small_merge_sort(by_w, buffers.scratch);
    by_w.swap(buffers.scratch);
  } else {
    radix_sort(by_w, buffers.scratch);
  }
  // The points are read in place, through the order (a sorted copy would be more memory to
  // touch for one pass).
  return sweep_4d(
      by_w.size(), [points, &by_w](std::size_t k) { return points[by_w[k].index]; }, reference,
      buffers.work);
}

}  // namespace moshape::hv_detail
