// Exclusive 3-D contribution of one point p against a set S in O(|S|) (after the set's two
// sorted orders are available), the kernel of the 4-D algorithm and of 3-D contributions.
//
// The sweep runs along z inside p's box [p, ref]. At each height, the part of the box's x-y
// section not covered by S is [p.x, xlim) x [p.y, ylim) minus the boxes of a 2-D staircase of
// points lying strictly inside the section: points of S to the left of p only lower ylim, points
// below p only lower xlim. The base section (z = p.z) comes from one scan of S in x order; each
// point of S above p.z then updates the section in O(1) amortised, except points p dominates,
// which are inserted into the staircase (they are rare: each one leaves S right after).

#include <emmintrin.h>

#include <algorithm>
#include <cstdint>
#include <limits>

#include "hypervolume_detail.hpp"

namespace moshape::hv_detail {

void OrderedSet3d::Column::clear() {
  x.clear();
  y.clear();
  z.clear();
  id.clear();
}

void OrderedSet3d::Column::reserve(std::size_t n) {
  x.reserve(n);
  y.reserve(n);
  z.reserve(n);
  id.reserve(n);
}

void OrderedSet3d::Column::push_back(double px, double py, double pz, std::uint32_t pid) {
  x.push_back(px);
  y.push_back(py);
  z.push_back(pz);
  id.push_back(pid);
}

void OrderedSet3d::Column::insert(std::size_t at, double px, double py, double pz,
                                  std::uint32_t pid) {
  const auto offset = static_cast<std::ptrdiff_t>(at);
  x.insert(x.begin() + offset, px);
  y.insert(y.begin() + offset, py);
  z.insert(z.begin() + offset, pz);
  id.insert(id.begin() + offset, pid);
}

void OrderedSet3d::clear() {
  by_x.clear();
  by_z.clear();
}

void OrderedSet3d::reserve(std::size_t n) {
  by_x.reserve(n);
  by_z.reserve(n);
}

// The staircase operations shared with contributions_3d (see hypervolume_detail.hpp).
double staircase_lower_ylim(std::vector<ContributionWorkspace::Step>& steps, std::size_t& head,
                            double px, double xlim, double ylim, double y) {
  double lost = ((head < steps.size() ? steps[head].x : xlim) - px) * (ylim - y);
  while (head < steps.size() && steps[head].y >= y) {
    const double right = head + 1 < steps.size() ? steps[head + 1].x : xlim;
    lost += (right - steps[head].x) * (steps[head].y - y);
    ++head;
  }
  return lost;
}

double staircase_lower_xlim(std::vector<ContributionWorkspace::Step>& steps, std::size_t head,
                            double py, double xlim, double ylim, double x) {
  double right = xlim;
  double lost = 0.0;
  while (steps.size() > head && steps.back().x >= x) {
    lost += (right - steps.back().x) * (steps.back().y - py);
    right = steps.back().x;
    steps.pop_back();
  }
  const double height = steps.size() > head ? steps.back().y : ylim;
  return lost + (right - x) * (height - py);
}

double staircase_insert(std::vector<ContributionWorkspace::Step>& steps, std::size_t head,
                        double xlim, double ylim, double x, double y) {
  using Step = ContributionWorkspace::Step;
  const auto first = steps.begin() + static_cast<std::ptrdiff_t>(head);
  auto at = std::lower_bound(first, steps.end(), x,
                             [](const Step& s, double value) { return s.x < value; });
  if (at != first && std::prev(at)->y <= y) return 0.0;  // already covered
  if (at != steps.end() && at->x == x && at->y <= y) return 0.0;
  double left = x;
  double height = at != first ? std::prev(at)->y : ylim;
  double covered = 0.0;
  auto end = at;
  while (end != steps.end() && end->y >= y) {
    covered += (end->x - left) * (height - y);
    left = end->x;
    height = end->y;
    ++end;
  }
  covered += ((end != steps.end() ? end->x : xlim) - left) * (height - y);
  if (end != at) {
    *at = {x, y};
    steps.erase(at + 1, end);
  } else {
    steps.insert(at, {x, y});
  }
  return covered;
}

namespace {

using Step = ContributionWorkspace::Step;

// The uncovered part of p's x-y section: [px, xlim) x [py, ylim) minus the quadrants of the
// steps (x increasing, y decreasing, all strictly inside). `area` is kept up to date by every
// update, each a sum of non-negative terms so no cancellation creeps in.
class Section {
 public:
  Section(double px, double py, double xlim, double ylim, std::vector<Step>& steps)
      : px_(px), py_(py), xlim_(xlim), ylim_(ylim), steps_(steps) {}

  double area() const { return area_; }
  double xlim() const { return xlim_; }
  double ylim() const { return ylim_; }

  // Base staircase: appended in x order with decreasing y (points on xlim are dropped later).
  void append(double x, double y) { steps_.push_back({x, y}); }

  void compute_area() {
    while (!steps_.empty() && steps_.back().x >= xlim_)
      steps_.pop_back();
    double x = px_;
    double height = ylim_;
    double area = 0.0;
    for (const Step& s : steps_) {
      area += (s.x - x) * (height - py_);
      x = s.x;
      height = s.y;
    }
    area_ = area + (xlim_ - x) * (height - py_);
  }

  // A point left of p (x <= px) covers everything at or above y.
  void lower_ylim(double y) {
    area_ -= staircase_lower_ylim(steps_, head_, px_, xlim_, ylim_, y);
    ylim_ = y;
  }

  // A point below p (y <= py) covers everything at or right of x.
  void lower_xlim(double x) {
    area_ -= staircase_lower_xlim(steps_, head_, py_, xlim_, ylim_, x);
    xlim_ = x;
  }

  // A point strictly inside the section (px < x < xlim, py < y < ylim).
  void insert(double x, double y) { area_ -= staircase_insert(steps_, head_, xlim_, ylim_, x, y); }

 private:
  double px_, py_, xlim_, ylim_;
  std::vector<Step>& steps_;
  std::size_t head_ = 0;  // steps before head_ were dropped from the front
  double area_ = 0.0;
};

}  // namespace

namespace {

// Appends the z-order indices from `from` on of the points weakly dominated by (px, py, *)
// (all of them lie above p in z).
void list_dominated(const OrderedSet3d& set, std::size_t from, double px, double py,
                    std::vector<std::uint32_t>& out) {
  const auto& bz = set.by_z;
  const std::size_t n = bz.size();
  const double* xs = bz.x.data();
  const double* ys = bz.y.data();
  const __m128d vpx = _mm_set1_pd(px);
  const __m128d vpy = _mm_set1_pd(py);
  std::size_t j = from;
  // Two at a time: such points are rare.
  for (; j + 2 <= n; j += 2) {
    const __m128d hit = _mm_and_pd(_mm_cmpge_pd(_mm_loadu_pd(xs + j), vpx),
                                   _mm_cmpge_pd(_mm_loadu_pd(ys + j), vpy));
    const int bits = _mm_movemask_pd(hit);
    if ((bits & 1) != 0) out.push_back(static_cast<std::uint32_t>(j));
    if ((bits & 2) != 0) out.push_back(static_cast<std::uint32_t>(j + 1));
  }
  if (j < n && xs[j] >= px && ys[j] >= py) out.push_back(static_cast<std::uint32_t>(j));
}

}  // namespace

namespace {

// Branch-free binary searches: the number of values < key (lower) or <= key (upper).
inline std::size_t count_below(const double* values, std::size_t n, double key) {
  const double* base = values;
  while (n > 1) {
    const std::size_t half = n / 2;
    base = base[half - 1] < key ? base + half : base;
    n -= half;
  }
  return static_cast<std::size_t>(base - values) + (n == 1 && *base < key ? 1 : 0);
}

inline std::size_t count_at_most(const double* values, std::size_t n, double key) {
  const double* base = values;
  while (n > 1) {
    const std::size_t half = n / 2;
    base = base[half - 1] <= key ? base + half : base;
    n -= half;
  }
  return static_cast<std::size_t>(base - values) + (n == 1 && *base <= key ? 1 : 0);
}

// Base section, first part: the lowest y of the points at or below p.z left of p (x <= px), the
// first `left` entries in x order. Returns it (capped by ylim); p is weakly dominated when it is
// <= py.
template <bool kSkip>
double lowest_left_y(const double* ys, const double* zs, const std::uint32_t* ids, std::size_t left,
                     double pz, std::uint32_t skip, double ylim) {
  if constexpr (kSkip) {
    for (std::size_t i = 0; i < left; ++i) {
      if (zs[i] > pz || ids[i] == skip) continue;
      ylim = std::min(ylim, ys[i]);
    }
    return ylim;
  } else {
    static_cast<void>(ids);
    static_cast<void>(skip);
    // Branch-free, two entries at a time: entries above p.z count as +inf.
    const __m128d vz = _mm_set1_pd(pz);
    const __m128d inf = _mm_set1_pd(std::numeric_limits<double>::infinity());
    __m128d low0 = _mm_set1_pd(ylim);
    __m128d low1 = low0;
    std::size_t i = 0;
    for (; i + 4 <= left; i += 4) {
      const __m128d m0 = _mm_cmple_pd(_mm_loadu_pd(zs + i), vz);
      const __m128d m1 = _mm_cmple_pd(_mm_loadu_pd(zs + i + 2), vz);
      const __m128d y0 = _mm_or_pd(_mm_and_pd(m0, _mm_loadu_pd(ys + i)), _mm_andnot_pd(m0, inf));
      const __m128d y1 =
          _mm_or_pd(_mm_and_pd(m1, _mm_loadu_pd(ys + i + 2)), _mm_andnot_pd(m1, inf));
      low0 = _mm_min_pd(low0, y0);
      low1 = _mm_min_pd(low1, y1);
    }
    low0 = _mm_min_pd(low0, low1);
    low0 = _mm_min_sd(low0, _mm_unpackhi_pd(low0, low0));
    double result = _mm_cvtsd_f64(low0);
    for (; i < left; ++i) {
      if (zs[i] <= pz) result = std::min(result, ys[i]);
    }
    return result;
  }
}

template <bool kSkip>
Contribution3d contribution_3d_impl(const double* p, const OrderedSet3d& set, std::uint32_t skip,
                                    const double* reference, ContributionWorkspace& work,
                                    std::vector<std::uint32_t>* dominated_by_p) {
  const double px = p[0];
  const double py = p[1];
  const double pz = p[2];
  const auto& bx = set.by_x;
  const std::size_t n = bx.size();
  const double* xs = bx.x.data();
  const double* ys = bx.y.data();
  const double* zs = bx.z.data();
  const std::uint32_t* ids = bx.id.data();

  // Base section: points at or below p.z, scanned in x order.
  std::size_t i = count_at_most(xs, n, px);
  const double ylim = lowest_left_y<kSkip>(ys, zs, ids, i, pz, skip, reference[1]);
  if (ylim <= py) return {0.0, true};
  work.x_rank = i;
  work.steps.clear();
  double xlim = reference[0];
  double lowest_y = ylim;
  std::vector<Step>& steps = work.steps;
  // The staircase: entries at or below p.z that lower the running lowest y, until one at or
  // below p.y closes the section. Only those matter; pairs without one are skipped.
  const __m128d vz = _mm_set1_pd(pz);
  __m128d vlow = _mm_set1_pd(lowest_y);
  bool closed = false;
  while (!closed) {
    if constexpr (!kSkip) {
      while (i + 2 <= n) {
        const __m128d hit = _mm_and_pd(_mm_cmple_pd(_mm_loadu_pd(zs + i), vz),
                                       _mm_cmplt_pd(_mm_loadu_pd(ys + i), vlow));
        if (_mm_movemask_pd(hit) != 0) break;
        i += 2;
      }
    }
    const std::size_t stop = kSkip ? n : std::min(n, i + 2);
    if (i >= stop) break;
    for (; i < stop; ++i) {
      if (zs[i] > pz || (kSkip && ids[i] == skip)) continue;
      const double y = ys[i];
      if (y <= py) {
        xlim = xs[i];
        closed = true;
        break;
      }
      if (y < lowest_y) {
        steps.push_back({xs[i], y});
        lowest_y = y;
      }
    }
    vlow = _mm_set1_pd(lowest_y);
  }
  Section section(px, py, xlim, ylim, steps);
  section.compute_area();

  // Sweep upwards through the points above p.z. Only points inside the uncovered section's
  // bounds (x < xlim and y < ylim) change it, and only points with x >= px and y >= py may be
  // dominated by p: pairs with neither are skipped (the area is constant over them).
  const auto& bz = set.by_z;
  const double* zz = bz.z.data();
  const double* zx = bz.x.data();
  const double* zy = bz.y.data();
  const std::uint32_t* zid = bz.id.data();
  const bool listing = dominated_by_p != nullptr;
  std::size_t j = count_below(zz, n, pz);
  if (listing) {
    dominated_by_p->clear();
    for (; j < n && zz[j] == pz; ++j) {
      if (zx[j] >= px && zy[j] >= py && zid[j] != skip) {
        dominated_by_p->push_back(static_cast<std::uint32_t>(j));
      }
    }
  } else {
    j += count_at_most(zz + j, n - j, pz);
  }
  work.z_rank = j;
  const __m128d vpx = _mm_set1_pd(px);
  const __m128d vpy = _mm_set1_pd(py);
  // Without a list to fill, the second test never passes.
  const __m128d list_mask = listing ? _mm_castsi128_pd(_mm_set1_epi32(-1)) : _mm_setzero_pd();
  __m128d vxlim = _mm_set1_pd(section.xlim());
  __m128d vylim = _mm_set1_pd(section.ylim());
  double volume = 0.0;
  double z_previous = pz;
  while (true) {
    while (j + 2 <= n) {
      const __m128d x2 = _mm_loadu_pd(zx + j);
      const __m128d y2 = _mm_loadu_pd(zy + j);
      const __m128d inner = _mm_and_pd(_mm_cmplt_pd(x2, vxlim), _mm_cmplt_pd(y2, vylim));
      const __m128d above =
          _mm_and_pd(_mm_and_pd(_mm_cmpge_pd(x2, vpx), _mm_cmpge_pd(y2, vpy)), list_mask);
      if (_mm_movemask_pd(_mm_or_pd(inner, above)) != 0) break;
      j += 2;
    }
    const std::size_t stop = std::min(n, j + 2);
    if (j >= stop) break;
    for (; j < stop; ++j) {
      if (kSkip && zid[j] == skip) continue;
      const double x = zx[j];
      const double y = zy[j];
      const bool inner = x < section.xlim() && y < section.ylim();
      if (!inner && !(listing && x >= px && y >= py)) continue;
      const double z = zz[j];
      volume += section.area() * (z - z_previous);
      z_previous = z;
      if (x <= px) {
        if (y <= py) {
          // The rest of p's box is covered; only the points p dominates remain to be listed
          // (this one too if it equals p in x and y).
          if (listing) list_dominated(set, j, px, py, *dominated_by_p);
          return {volume, false};
        }
        if (x == px && listing) dominated_by_p->push_back(static_cast<std::uint32_t>(j));
        if (y < section.ylim()) section.lower_ylim(y);
      } else if (y <= py) {
        if (y == py && listing) dominated_by_p->push_back(static_cast<std::uint32_t>(j));
        if (x < section.xlim()) section.lower_xlim(x);
      } else {
        if (listing) dominated_by_p->push_back(static_cast<std::uint32_t>(j));
        if (inner) section.insert(x, y);
      }
    }
    vxlim = _mm_set1_pd(section.xlim());
    vylim = _mm_set1_pd(section.ylim());
  }
  return {volume + section.area() * (reference[2] - z_previous), false};
}

}  // namespace

Contribution3d contribution_3d(const double* p, const OrderedSet3d& set, std::uint32_t skip,
                               const double* reference, ContributionWorkspace& work,
                               std::vector<std::uint32_t>* dominated_by_p) {
  return skip == kNoId ? contribution_3d_impl<false>(p, set, skip, reference, work, dominated_by_p)
                       : contribution_3d_impl<true>(p, set, skip, reference, work, dominated_by_p);
}

}  // namespace moshape::hv_detail
