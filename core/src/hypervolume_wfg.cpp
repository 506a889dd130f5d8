// Hypervolume in any dimension by the WFG recursion (While, Bradstreet & Barone 2012), run as a
// sweep along the last objective: with the points in ascending last objective, each point adds
// (ref_d - p_d) times its exclusive (d-1)-D contribution against the points before it, and that
// contribution is inclhv(p) - HV(nondominated(limit set)). Only the (d-1)-D non-dominated points
// seen so far are kept for the limit sets (the others cannot change the union). Below the top
// level the recursion stops at the fast 4-D, 3-D and 2-D kernels.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <vector>

#include "hypervolume_detail.hpp"

namespace moshape::hv_detail {

void sort_rows_by_last(const double* points, std::size_t n, std::size_t dim,
                       std::vector<std::uint32_t>& order, std::vector<double>& out) {
  order.resize(n);
  std::iota(order.begin(), order.end(), 0U);
  const std::size_t last = dim - 1;
  std::sort(order.begin(), order.end(), [points, dim, last](std::uint32_t a, std::uint32_t b) {
    const double* p = points + a * dim;
    const double* q = points + b * dim;
    if (p[last] != q[last]) return p[last] < q[last];
    for (std::size_t k = 0; k < last; ++k) {
      if (p[k] != q[k]) return p[k] < q[k];
    }
    return false;
  });
  out.resize(n * dim);
  for (std::size_t k = 0; k < n; ++k) {
    std::memcpy(out.data() + k * dim, points + order[k] * dim, dim * sizeof(double));
  }
}

namespace {

// True when q <= p in the first `count` coordinates.
inline bool weakly_dominates(const double* q, const double* p, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) {
    if (q[k] > p[k]) return false;
  }
  return true;
}

}  // namespace

std::size_t keep_nondominated_sorted(const double* sorted, std::size_t n, std::size_t dim,
                                     std::vector<double>& kept) {
  kept.resize(n * dim);
  double* out = kept.data();
  std::size_t count = 0;
  std::size_t hint = 0;
  const std::size_t last = dim - 1;  // already in order: only the other coordinates decide
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = sorted + i * dim;
    // The row that dominated the previous one is the likeliest to dominate this one too.
    if (hint < count && weakly_dominates(out + hint * dim, p, last)) continue;
    bool dominated = false;
    for (std::size_t j = count; j-- > 0;) {
      if (weakly_dominates(out + j * dim, p, last)) {
        dominated = true;
        hint = j;
        break;
      }
    }
    if (dominated) continue;
    // Kept rows tied with p in the last coordinate may be dominated by p.
    std::size_t tie = count;
    while (tie > 0 && out[(tie - 1) * dim + last] == p[last])
      --tie;
    std::size_t write = tie;
    for (std::size_t j = tie; j < count; ++j) {
      const double* q = out + j * dim;
      if (weakly_dominates(p, q, last)) continue;
      if (write != j) std::memcpy(out + write * dim, q, dim * sizeof(double));
      ++write;
    }
    std::memcpy(out + write * dim, p, dim * sizeof(double));
    count = write + 1;
  }
  return count;
}

namespace {

// Most deep limit sets hold one to three points: inclusion-exclusion is exact (dominated or
// equal points included) and far cheaper than filtering and recursing.
double small_union(const double* points, std::size_t n, std::size_t dim, const double* reference) {
  const double* a = points;
  const double* b = points + dim;
  const double* c = points + 2 * dim;
  double va = 1.0;
  double vb = 1.0;
  double vc = 1.0;
  double ab = 1.0;
  double ac = 1.0;
  double bc = 1.0;
  double abc = 1.0;
  for (std::size_t k = 0; k < dim; ++k) {
    const double r = reference[k];
    va *= r - a[k];
    if (n == 1) continue;
    vb *= r - b[k];
    const double mab = std::max(a[k], b[k]);
    ab *= r - mab;
    if (n == 2) continue;
    vc *= r - c[k];
    ac *= r - std::max(a[k], c[k]);
    bc *= r - std::max(b[k], c[k]);
    abc *= r - std::max(mab, c[k]);
  }
  if (n == 1) return va;
  if (n == 2) return va + vb - ab;
  return va + vb + vc - ab - ac - bc + abc;
}

}  // namespace

WfgSolver::Level& WfgSolver::level(std::size_t depth) {
  while (levels_.size() <= depth)
    levels_.emplace_back();
  return levels_[depth];
}

double WfgSolver::base_case(const double* sorted, std::size_t n, std::size_t dim,
                            const double* reference) {
  switch (dim) {
    case 1:
      return reference[0] - sorted[0];
    case 2: {
      // Rows ascend in y: vertical strips, each new lowest x adds one.
      double best_x = reference[0];
      double area = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double x = sorted[2 * i];
        if (x < best_x) {
          area += (reference[1] - sorted[2 * i + 1]) * (best_x - x);
          best_x = x;
        }
      }
      return area;
    }
    case 3:
      return hv_3d_presorted({sorted, n, 3}, reference, sweep3d_);
    default:
      return hv_4d_presorted({sorted, n, 4}, reference, hv4d_);
  }
}

double WfgSolver::recurse(const double* sorted, std::size_t n, std::size_t dim,
                          const double* reference, std::size_t depth, bool allow_base) {
  if (n == 0) return 0.0;
  if (n == 1) return box_volume(sorted, reference, dim);
  if (n <= 3) return small_union(sorted, n, dim, reference);
  if (dim == 1 || (allow_base && dim <= 4)) return base_case(sorted, n, dim, reference);

  const std::size_t low = dim - 1;  // dimension of the slices
  Level& here = level(depth);       // stable: levels_ is a deque
  here.front.resize(n * low);
  here.limits.resize(n * low);
  std::size_t front_size = 0;
  double total = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double* p = sorted + k * dim;
    double* front = here.front.data();
    double* limits = here.limits.data();
    // Limit set: the front points clipped to p's box. A limit point equal to p means a front
    // point weakly dominates p, which then adds nothing.
    bool covered = false;
    for (std::size_t j = 0; j < front_size && !covered; ++j) {
      const double* q = front + j * low;
      double* out = limits + j * low;
      bool same = true;
      for (std::size_t c = 0; c < low; ++c) {
        const double v = q[c] > p[c] ? q[c] : p[c];
        out[c] = v;
        same = same && v == p[c];
      }
      covered = same;
    }
    if (covered) continue;
    double exclusive = box_volume(p, reference, low);
    if (front_size > 0) {
      // The front is kept in ascending last coordinate, so the limit set is in that order too
      // (max with p is monotone) and needs no sort before the non-dominated filter.
      // The cheap 2-D/3-D kernels skip dominated points themselves; the others get less work.
      if (front_size <= 3) {
        exclusive -= small_union(here.limits.data(), front_size, low, reference);
      } else if (low <= 3) {
        exclusive -= base_case(here.limits.data(), front_size, low, reference);
      } else {
        const std::size_t kept =
            keep_nondominated_sorted(here.limits.data(), front_size, low, here.kept);
        exclusive -= recurse(here.kept.data(), kept, low, reference, depth + 1, true);
      }
    }
    total += exclusive * (reference[dim - 1] - p[dim - 1]);
    front_size = add_to_front(p, low, here.front.data(), front_size);
  }
  return total;
}

std::size_t WfgSolver::add_to_front(const double* p, std::size_t dim, double* front,
                                    std::size_t size) {
  // p is not weakly dominated by the front: drop the points it weakly dominates and insert p
  // where it keeps the front in ascending last coordinate.
  const std::size_t last = dim - 1;
  std::size_t out = 0;
  std::size_t at = 0;  // points before `at` (in the output) have last coordinate <= p's
  for (std::size_t j = 0; j < size; ++j) {
    const double* q = front + j * dim;
    if (weakly_dominates(p, q, dim)) continue;
    if (out != j) std::memmove(front + out * dim, q, dim * sizeof(double));
    ++out;
    if (q[last] <= p[last]) at = out;
  }
  double* slot = front + at * dim;
  std::memmove(slot + dim, slot, (out - at) * dim * sizeof(double));
  std::memcpy(slot, p, dim * sizeof(double));
  return out + 1;
}

double WfgSolver::hypervolume(PointsView points, std::size_t dim, const double* reference) {
  input_.clear();
  std::size_t n = 0;
  for (std::size_t i = 0; i < points.size; ++i) {
    if (!is_inside(points[i], reference, dim)) continue;
    input_.insert(input_.end(), points[i], points[i] + dim);
    ++n;
  }
  sort_rows_by_last(input_.data(), n, dim, input_order_, input_sorted_);
  return recurse(input_sorted_.data(), n, dim, reference, 0, false);
}

double WfgSolver::hypervolume_of_any(const double* points, std::size_t n, std::size_t dim,
                                     const double* reference) {
  sort_rows_by_last(points, n, dim, input_order_, input_sorted_);
  const std::size_t kept = keep_nondominated_sorted(input_sorted_.data(), n, dim, input_);
  return recurse(input_.data(), kept, dim, reference, 0, true);
}

double hv_wfg(PointsView points, std::size_t dim, const double* reference) {
  WfgSolver solver;
  return solver.hypervolume(points, dim, reference);
}

}  // namespace moshape::hv_detail
