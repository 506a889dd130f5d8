// Exclusive 3-D contribution of one point p against a set S, the kernel of the 4-D algorithm. S
// is an antichain (no point weakly dominates another) of points strictly inside the reference
// box, kept sorted by z; the time is O(|S|) plus sorting the few points of the base section's
// staircase.
//
// The sweep runs along z inside p's box [p, ref]. At each height, the part of the box's x-y
// section not covered by S is [p.x, xlim) x [p.y, ylim) minus the boxes of a 2-D staircase of
// points lying strictly inside the section: points of S left of p (x <= p.x) only lower ylim,
// points with y <= p.y only lower xlim. The base section (z = p.z) comes from one branch-free
// scan of the points at or below p.z, which also collects those inside p's x-y quadrant for the
// staircase; each point of S above p.z then updates the section in O(1) amortised, except points
// p dominates, which are inserted into the staircase (they are rare: each one leaves S right
// after).

#include <emmintrin.h>

#include <algorithm>
#include <cstdint>
#include <limits>

#include "hypervolume_detail.hpp"

namespace moshape::hv_detail {

using Step = ContributionWorkspace::Step;

void OrderedSet3d::clear() {
  x.clear();
  y.clear();
  z.clear();
}

void OrderedSet3d::reserve(std::size_t n) {
  x.reserve(n);
  y.reserve(n);
  z.reserve(n);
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

  // The steps are strictly inside the bounds.
  void compute_area() {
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

// What the points at or below p.z (the first `count` of the set) make of p's base section: the
// lowest x of those with y <= py and the lowest y of those with x <= px, both capped by the
// reference, and which lie strictly inside p's x-y quadrant (written to `candidates`, which has
// room for `count`). p is weakly dominated when a point has both.
struct BaseScan {
  double xlim, ylim;
  bool dominated;
  std::size_t candidate_count;
};

static_assert(sizeof(Step) == 2 * sizeof(double), "a Step is stored as one pair of doubles");

inline constexpr std::size_t kScanCountMax = 64;

inline double lowest_of(__m128d pair) {
  return _mm_cvtsd_f64(_mm_min_sd(pair, _mm_unpackhi_pd(pair, pair)));
}

BaseScan scan_base(const double* xs, const double* ys, std::size_t count, double px, double py,
                   double rx, double ry, Step* candidates) {
  const __m128d vpx = _mm_set1_pd(px);
  const __m128d vpy = _mm_set1_pd(py);
  const __m128d inf = _mm_set1_pd(std::numeric_limits<double>::infinity());
  __m128d lowest_x = _mm_set1_pd(rx);
  __m128d lowest_y = _mm_set1_pd(ry);
  __m128d dominated = _mm_setzero_pd();
  std::size_t found = 0;
  std::size_t i = 0;
  // Branch-free, two entries at a time: a masked-out entry counts as +inf.
  for (; i + 2 <= count; i += 2) {
    const __m128d x2 = _mm_loadu_pd(xs + i);
    const __m128d y2 = _mm_loadu_pd(ys + i);
    const __m128d left = _mm_cmple_pd(x2, vpx);
    const __m128d below = _mm_cmple_pd(y2, vpy);
    dominated = _mm_or_pd(dominated, _mm_and_pd(left, below));
    lowest_x = _mm_min_pd(lowest_x, _mm_or_pd(_mm_and_pd(below, x2), _mm_andnot_pd(below, inf)));
    lowest_y = _mm_min_pd(lowest_y, _mm_or_pd(_mm_and_pd(left, y2), _mm_andnot_pd(left, inf)));
    // Both entries are written; only those inside the quadrant advance the count.
    const int outside = _mm_movemask_pd(_mm_or_pd(left, below));
    _mm_storeu_pd(reinterpret_cast<double*>(candidates + found), _mm_unpacklo_pd(x2, y2));
    found += static_cast<std::size_t>(~outside & 1);
    _mm_storeu_pd(reinterpret_cast<double*>(candidates + found), _mm_unpackhi_pd(x2, y2));
    found += static_cast<std::size_t>((~outside >> 1) & 1);
  }
  BaseScan scan{lowest_of(lowest_x), lowest_of(lowest_y), _mm_movemask_pd(dominated) != 0, found};
  if (i < count) {
    const double x = xs[i];
    const double y = ys[i];
    if (x <= px && y <= py) scan.dominated = true;
    if (x <= px) {
      scan.ylim = std::min(scan.ylim, y);
    } else if (y <= py) {
      scan.xlim = std::min(scan.xlim, x);
    } else {
      candidates[scan.candidate_count++] = {x, y};
    }
  }
  return scan;
}

// The number of values <= key in ascending `values`. A short array is counted by a scan, whose
// steps do not wait on each other; a long one by a binary search without branches (written as
// a mask: GCC compiles the equivalent ?: into a branch that mispredicts half the steps).
inline std::size_t count_at_most(const double* values, std::size_t n, double key) {
  if (n <= kScanCountMax) {
    const __m128d k2 = _mm_set1_pd(key);
    std::size_t count = 0;
    std::size_t i = 0;
    for (; i + 2 <= n; i += 2) {
      const int bits = _mm_movemask_pd(_mm_cmple_pd(_mm_loadu_pd(values + i), k2));
      count += static_cast<std::size_t>((bits & 1) + (bits >> 1));
    }
    return count + static_cast<std::size_t>(i < n && values[i] <= key);
  }
  const double* base = values;
  while (n > 1) {
    const std::size_t half = n / 2;
    base += half & (std::size_t{0} - static_cast<std::size_t>(base[half - 1] <= key));
    n -= half;
  }
  return static_cast<std::size_t>(base - values) + (n == 1 && *base <= key ? 1 : 0);
}

// Sorts steps by x, then y: insertion sort for the few a base section usually has.
void sort_by_x(Step* steps, std::size_t n) {
  const auto less = [](const Step& a, const Step& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  };
  if (n > 16) {
    std::sort(steps, steps + n, less);
    return;
  }
  for (std::size_t i = 1; i < n; ++i) {
    const Step s = steps[i];
    std::size_t j = i;
    for (; j > 0 && less(s, steps[j - 1]); --j)
      steps[j] = steps[j - 1];
    steps[j] = s;
  }
}

}  // namespace

Contribution3d contribution_3d(const double* p, const OrderedSet3d& set, const double* reference,
                               ContributionWorkspace& work,
                               std::vector<std::uint32_t>& dominated_by_p) {
  const double px = p[0];
  const double py = p[1];
  const double pz = p[2];
  const std::size_t n = set.size();
  const double* xs = set.x.data();
  const double* ys = set.y.data();
  const double* zs = set.z.data();

  // The base section: the points at or below p.z, [0, above); those level with p from `level`.
  const std::size_t above = count_at_most(zs, n, pz);
  std::size_t level = above;
  while (level > 0 && zs[level - 1] == pz)
    --level;
  // Grown only as far as needed: fresh pages cost more than the scan in a first call.
  if (work.candidates.size() < above)
    work.candidates.resize(std::max(above, 2 * work.candidates.size()));
  const BaseScan base =
      scan_base(xs, ys, above, px, py, reference[0], reference[1], work.candidates.data());
  if (base.dominated) return {0.0, true};
  dominated_by_p.clear();
  for (std::size_t j = level; j < above; ++j) {
    if (xs[j] >= px && ys[j] >= py) dominated_by_p.push_back(static_cast<std::uint32_t>(j));
  }
  work.z_rank = above;
  // Its staircase: the candidates inside the section's bounds (kept without branches: about one
  // in ten is), by x, each lowering the lowest y.
  Step* const inside = work.candidates.data();
  std::size_t kept = 0;
  for (std::size_t k = 0; k < base.candidate_count; ++k) {
    const Step s = inside[k];
    inside[kept] = s;
    kept += static_cast<std::size_t>((s.x < base.xlim) & (s.y < base.ylim));
  }
  sort_by_x(inside, kept);
  std::vector<Step>& steps = work.steps;
  steps.clear();
  double lowest_y = base.ylim;
  for (std::size_t k = 0; k < kept; ++k) {
    if (inside[k].y < lowest_y) {
      steps.push_back(inside[k]);
      lowest_y = inside[k].y;
    }
  }
  Section section(px, py, base.xlim, base.ylim, steps);
  section.compute_area();

  // Sweep upwards through the points above p.z. Only points inside the uncovered section's
  // bounds (x < xlim and y < ylim) change it: the others are skipped, two at a time, the area
  // being constant over them, and the lane of an event comes from the mask. The points p
  // dominates (x >= px and y >= py), which must leave the set, are all among those inside: one
  // at or beyond a bound would be weakly dominated by the point that set the bound (left of or
  // below p, not above it in z), and the set holds no such pair.
  __m128d vxlim = _mm_set1_pd(section.xlim());
  __m128d vylim = _mm_set1_pd(section.ylim());
  double volume = 0.0;
  double z_previous = pz;
  std::size_t j = above;
  while (true) {
    int bits = 0;
    for (; j + 2 <= n; j += 2) {
      const __m128d inner = _mm_and_pd(_mm_cmplt_pd(_mm_loadu_pd(xs + j), vxlim),
                                       _mm_cmplt_pd(_mm_loadu_pd(ys + j), vylim));
      bits = _mm_movemask_pd(inner);
      if (bits != 0) break;
    }
    if (bits != 0) {
      j += static_cast<std::size_t>(~bits & 1);
    } else if (j == n || !(xs[j] < section.xlim() && ys[j] < section.ylim())) {
      break;
    }
    const double x = xs[j];
    const double y = ys[j];
    const double z = zs[j];
    volume += section.area() * (z - z_previous);
    z_previous = z;
    if (x <= px) {
      if (y <= py) {
        // The rest of p's box is covered. No later point is dominated by p: this one would
        // weakly dominate it. This one is if it equals p in x and y.
        if (x == px && y == py) dominated_by_p.push_back(static_cast<std::uint32_t>(j));
        return {volume, false};
      }
      if (x == px) dominated_by_p.push_back(static_cast<std::uint32_t>(j));
      section.lower_ylim(y);
    } else if (y <= py) {
      if (y == py) dominated_by_p.push_back(static_cast<std::uint32_t>(j));
      section.lower_xlim(x);
    } else {
      dominated_by_p.push_back(static_cast<std::uint32_t>(j));
      section.insert(x, y);
    }
    ++j;
    vxlim = _mm_set1_pd(section.xlim());
    vylim = _mm_set1_pd(section.ylim());
  }
  return {volume + section.area() * (reference[2] - z_previous), false};
}

}  // namespace moshape::hv_detail
