#pragma once
// Private interface shared by the hypervolume translation units (not installed).
//
// Conventions: all objectives are minimised; a point "is inside" when it strictly dominates the
// reference point, i.e. its box [p, ref] has positive volume. Kernels named *_presorted expect
// inside points already sorted by ascending last coordinate; the others skip outside points
// themselves. A k-objective kernel reads the first k values of each row.

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include <moshape/core/types.hpp>

namespace moshape::hv_detail {

// n rows of `stride` doubles, row-major (an ObjectiveMatrix's storage, or a scratch buffer).
struct PointsView {
  const double* data = nullptr;
  std::size_t size = 0;
  std::size_t stride = 0;
  const double* operator[](std::size_t i) const { return data + i * stride; }
};

inline bool is_inside(const double* point, const double* reference, std::size_t dim) {
  for (std::size_t k = 0; k < dim; ++k) {
    if (!(point[k] < reference[k])) return false;
  }
  return true;
}

// Replaces `out` with the first `dim` values of the rows strictly inside the reference box (the
// only ones with a volume); returns how many there are.
inline std::size_t copy_inside(PointsView points, std::size_t dim, const double* reference,
                               std::vector<double>& out) {
  out.clear();
  std::size_t n = 0;
  for (std::size_t i = 0; i < points.size; ++i) {
    if (!is_inside(points[i], reference, dim)) continue;
    out.insert(out.end(), points[i], points[i] + dim);
    ++n;
  }
  return n;
}

// Volume of the box [point, reference] in the first `dim` coordinates.
inline double box_volume(const double* point, const double* reference, std::size_t dim) {
  double volume = 1.0;
  for (std::size_t k = 0; k < dim; ++k)
    volume *= reference[k] - point[k];
  return volume;
}

// ---------------------------------------------------------------------------------------------
// Sorting: an LSD radix sort on 64-bit keys that order like the doubles they come from. It is
// several times faster than std::sort on the 10^5..10^6 element inputs the sweeps see.

// Monotone map double -> uint64 (so -x < x and -0.0 == +0.0).
inline std::uint64_t order_key(double value) {
  const auto bits = std::bit_cast<std::uint64_t>(value + 0.0);
  constexpr std::uint64_t sign = 1ULL << 63;
  return (bits & sign) != 0 ? ~bits : bits | sign;
}

// The LSD passes of a radix sort with kBits-bit digits, stable: `counts[pass]` (zeroed) receives
// the histogram of each pass's digit.
template <int kBits>
inline constexpr int kRadixPasses = (64 + kBits - 1) / kBits;

template <int kBits, class Item, class Counts>
void radix_passes(std::vector<Item>& items, std::vector<Item>& scratch, Counts& counts) {
  constexpr int kPasses = kRadixPasses<kBits>;
  constexpr std::uint64_t kMask = (std::uint64_t{1} << kBits) - 1;
  const std::size_t n = items.size();
  for (const Item& item : items) {
    for (int pass = 0; pass < kPasses; ++pass) {
      ++counts[pass][(item.key >> (pass * kBits)) & kMask];
    }
  }
  scratch.resize(n);
  for (int pass = 0; pass < kPasses; ++pass) {
    auto& count = counts[pass];
    // A digit shared by every key leaves the order unchanged: skip the pass.
    if (count[(items[0].key >> (pass * kBits)) & kMask] == n) continue;
    std::uint32_t offset = 0;
    for (auto& c : count) {
      const std::uint32_t here = c;
      c = offset;
      offset += here;
    }
    for (const Item& item : items) {
      scratch[count[(item.key >> (pass * kBits)) & kMask]++] = item;
    }
    items.swap(scratch);
  }
}

// Below 256 items: a merge sort whose merges choose by arithmetic, not a branch (on
// distinct random keys std::sort mispredicts about every other comparison, most of a 100-point
// 2-D hypervolume). Bottom-up, ping-ponging between `out` and a stack buffer, stable; `items` is
// left as it was. Returns whether all keys are distinct.
inline constexpr std::size_t kRadixMinItems = 256;

// Merges the runs [low, middle) and [middle, high) of `in` into `out`. Equal keys take the left
// run's first (stable). The picks are arithmetic: GCC compiles a `?:` here into the branch this
// sort exists to avoid.
template <class Item>
void merge_runs(const Item* in, Item* out, std::size_t low, std::size_t middle, std::size_t high) {
  std::size_t i = low, j = middle, k = low;
  if (middle - low == high - middle) {
    // Equal runs: the smallest half from the fronts and the largest from the backs at once, two
    // independent chains of dependent loads instead of one. After t < half steps each side has
    // taken t values, so no read leaves its run.
    std::size_t back_i = middle - 1, back_j = high - 1, back_k = high - 1;
    for (std::size_t step = middle - low; step > 0; --step) {
      const std::size_t right = in[j].key < in[i].key;
      out[k++] = in[i + (j - i) * right];
      j += right;
      i += 1 - right;
      const std::size_t left = in[back_j].key < in[back_i].key;
      out[back_k--] = in[back_j - (back_j - back_i) * left];
      back_i -= left;
      back_j -= 1 - left;
    }
    return;
  }
  while (i < middle && j < high) {
    const std::size_t right = in[j].key < in[i].key;
    out[k++] = in[i + (j - i) * right];
    j += right;
    i += 1 - right;
  }
  while (i < middle)
    out[k++] = in[i++];
  while (j < high)
    out[k++] = in[j++];
}

template <class Item>
void merge_pass(const Item* in, Item* out, std::size_t n, std::size_t width) {
  for (std::size_t low = 0; low < n; low += 2 * width)
    merge_runs(in, out, low, std::min(low + width, n), std::min(low + 2 * width, n));
}

template <class Item>
bool small_merge_sort(const std::vector<Item>& items, std::vector<Item>& out) {
  const std::size_t n = items.size();
  out.resize(n);
  Item buffer[kRadixMinItems];
  const Item* in = items.data();
  // An even number of passes ends in `out`, an odd number in the buffer (copied over at the end).
  Item* target = out.data();
  Item* other = buffer;
  for (std::size_t width = 1; width < n; width *= 2) {
    merge_pass(in, target, n, width);
    in = target;
    std::swap(target, other);
  }
  if (in != out.data()) std::copy(in, in + n, out.data());
  std::uint64_t ties = 0;
  for (std::size_t k = 1; k < n; ++k)
    ties |= static_cast<std::uint64_t>(out[k].key == out[k - 1].key);
  return ties == 0;
}

// Sorts `items` (each with a member `std::uint64_t key`) by ascending key; `scratch` is reused.
// Stable from 256 items. Below, distinct keys go through small_merge_sort; with equal keys the
// order std::sort by key alone gives is kept (the order of such ties decides the last bits of a
// 2-D or 3-D sweep's sum, and every value logged before this sort existed came from it). From
// 256 items a radix sort: it makes no comparison, so no mispredicted branch, unlike std::sort
// on random keys: 8-bit digits with the counts on the stack (8 KB) up to a few thousand items,
// where the wider digits' counts cost more than they save (the more so in a first call, where
// each newly touched page is a page fault), 11-bit digits above.
inline constexpr std::size_t kByteRadixMaxItems = 4096;

template <class Item>
void radix_sort(std::vector<Item>& items, std::vector<Item>& scratch) {
  if (items.size() < kRadixMinItems) {
    if (small_merge_sort(items, scratch)) {
      items.swap(scratch);
    } else {
      std::sort(items.begin(), items.end(),
                [](const Item& a, const Item& b) { return a.key < b.key; });
    }
  } else if (items.size() <= kByteRadixMaxItems) {
    std::array<std::array<std::uint32_t, 256>, kRadixPasses<8>> counts{};
    radix_passes<8>(items, scratch, counts);
  } else {
    constexpr int kBits = 11;
    std::vector<std::array<std::uint32_t, std::size_t{1} << kBits>> counts(kRadixPasses<kBits>);
    for (auto& c : counts)
      c.fill(0);
    radix_passes<kBits>(items, scratch, counts);
  }
}

// Throws InvalidArgument unless the reference matches the columns (>= 1), the reference is
// finite and no point value is NaN or -inf. `caller` prefixes the message.
void validate_input(ObjectiveView points, const Vector& reference, const char* caller);
PointsView view_of(ObjectiveView points);

// ---------------------------------------------------------------------------------------------
// Kernels.

double hv_2d(PointsView points, const double* reference);
double hv_3d(PointsView points, const double* reference);
double hv_4d(PointsView points, const double* reference);
double hv_wfg(PointsView points, std::size_t dim, const double* reference);
double hv_qhv(PointsView points, std::size_t dim, const double* reference);
// The same for n rows (n x dim, row-major) known to lie strictly inside the reference box.
double hv_qhv_inside(const double* rows, std::size_t n, std::size_t dim, const double* reference);

// The calling thread's `Buffers` of a kernel, kept between its calls until released.
template <class Buffers>
Buffers& thread_buffers() {
  thread_local Buffers buffers;
  return buffers;
}

// Free the calling thread's buffers of the kernels above (see release_thread_caches()).
void release_hv_2d_buffers();
void release_hv_3d_buffers();  // also those of contributions_3d
void release_hvc3d_buffers();
void release_hv_4d_buffers();
void release_wfg_buffers();
void release_qhv_buffers();
double hv_brute_force(PointsView points, std::size_t dim, const double* reference);

// Volume of the union of the boxes [row, reference] of n rows by inclusion-exclusion over their
// subsets, exact for dominated or equal rows too, for the sets is_few() accepts: the leaves of
// the WFG and QHV recursions.
inline constexpr std::size_t kFewMaxPoints = 7;
inline constexpr std::size_t kFewMaxDim = 16;
inline bool is_few(std::size_t n, std::size_t dim) {
  return n >= 1 && (n <= 3 || (n <= kFewMaxPoints && dim <= kFewMaxDim));
}
double union_of_few(const double* rows, std::size_t n, std::size_t dim, const double* reference);

// Largest input hv_brute_force accepts (it enumerates all 2^n subsets).
inline constexpr std::size_t kBruteForceMaxPoints = 20;

// Reusable storage of the 3-D sweep (a hierarchical bit set over x ranks).
class RankSet {
 public:
  static constexpr std::size_t npos = ~std::size_t{0};
  void reset(std::size_t universe);
  void insert(std::size_t rank);
  void erase(std::size_t rank);
  // Smallest member > rank / largest member < rank, or npos.
  std::size_t next(std::size_t rank) const;
  std::size_t previous(std::size_t rank) const;

 private:
  std::size_t next_in_level(std::size_t level, std::size_t index) const;
  std::size_t previous_in_level(std::size_t level, std::size_t index) const;
  std::vector<std::vector<std::uint64_t>> levels_;
};

struct Sweep3dWorkspace {
  struct KeyIndex {
    std::uint64_t key;
    std::uint32_t index;
  };
  std::vector<KeyIndex> order, scratch;
  std::vector<std::uint32_t> rank_of;  // point index -> x rank
  std::vector<double> x_by_rank, y_by_rank;
  RankSet staircase;
  std::vector<double> steps_x, steps_y;  // the small sets' staircase, by ascending x
};

// Up to this many points, hv_3d_presorted keeps the staircase as two sorted arrays (a
// branch-free count and a block move per point) instead of ranking by x first.
inline constexpr std::size_t kSmall3dMaxPoints = 512;

// 3-D volume of inside points sorted by ascending third coordinate.
double hv_3d_presorted(PointsView points, const double* reference, Sweep3dWorkspace& work);

// ---------------------------------------------------------------------------------------------
// Exclusive 3-D contribution of one point against a set, in time linear in the set's size.

// A set of 3-D points kept sorted by ascending z (structure of arrays). One order is enough: the
// base section of a contribution comes from one scan of the points at or below p.z, in whatever
// order.
struct OrderedSet3d {
  std::vector<double> x, y, z;
  std::size_t size() const { return z.size(); }
  void clear();
  void reserve(std::size_t n);
};

// Buffers of a contribution, reused between calls: the 2-D staircase inside the contributing
// point's box, and the base section's candidates for it.
struct ContributionWorkspace {
  struct Step {
    double x, y;
  };
  std::vector<Step> steps;
  std::vector<Step> candidates;  // points below p inside its x-y quadrant, before filtering
  // After a call that found p not dominated: how many points of the set have z <= p.z (where p
  // would be inserted).
  std::size_t z_rank = 0;
};

// A staircase of steps (from `head` on: x increasing, y decreasing) inside the region
// [px, xlim) x [py, ylim), its points' boxes cut out. Each operation returns the uncovered area
// it removes. lower_ylim: a point at y with x <= px (drops steps from the front); lower_xlim:
// a point at x with y <= py (pops from the back); insert: a point strictly inside the bounds.
double staircase_lower_ylim(std::vector<ContributionWorkspace::Step>& steps, std::size_t& head,
                            double px, double xlim, double ylim, double y);
double staircase_lower_xlim(std::vector<ContributionWorkspace::Step>& steps, std::size_t head,
                            double py, double xlim, double ylim, double x);
double staircase_insert(std::vector<ContributionWorkspace::Step>& steps, std::size_t head,
                        double xlim, double ylim, double x, double y);

struct Contribution3d {
  double volume = 0.0;
  bool dominated = false;  // some point of the set weakly dominates p (volume is then 0)
};

// Volume dominated by p (inside the box [p, reference]) and by no point of `set`, which must be
// an antichain of points strictly inside the reference box (the sweep relies on it to find the
// points p dominates). Unless p is dominated, `dominated_by_p` receives the ascending indices of
// the points of `set` that p weakly dominates.
Contribution3d contribution_3d(const double* p, const OrderedSet3d& set, const double* reference,
                               ContributionWorkspace& work,
                               std::vector<std::uint32_t>& dominated_by_p);

struct Hv4dWorkspace {
  OrderedSet3d set;
  ContributionWorkspace contribution;
  std::vector<std::uint32_t> removed;  // indices of the points the new point dominates
};

// 4-D volume of inside points sorted by ascending fourth coordinate.
double hv_4d_presorted(PointsView points, const double* reference, Hv4dWorkspace& work);

// The same for at most kSmall4dMaxPoints points, by a simpler O(n^3) sweep with no setup.
inline constexpr std::size_t kSmall4dMaxPoints = 32;
double hv_4d_small_presorted(PointsView points, const double* reference);

// ---------------------------------------------------------------------------------------------
// Exclusive contributions (points outside the reference box get 0).

Vector contributions_1d(PointsView points, const double* reference);
Vector contributions_2d(PointsView points, const double* reference);
Vector contributions_3d(PointsView points, const double* reference);
// 4+ objectives: each point's box minus the QHV volume of the other points clipped to it.
Vector contributions_qhv(PointsView points, std::size_t dim, const double* reference);

// The WFG recursion: its per-level buffers persist between calls.
class WfgSolver {
 public:
  // Volume of the inside points of `points` (first `dim` coordinates). The top level runs the
  // WFG recursion itself (so it is an independent check of the fast kernels) unless there are at
  // most 7 points (inclusion-exclusion); the levels below use the 4-D, 3-D and 2-D kernels.
  double hypervolume(PointsView points, std::size_t dim, const double* reference);

 private:
  struct Level {
    std::vector<double> front, kept;      // the (d-1)-D front so far; the current limit set
    std::vector<std::uint64_t> masks;     // per kept row (see limit_set)
    std::vector<std::uint8_t> dominated;  // per front row: weakly dominated by the new point
    std::vector<double> columns;          // with 4-D slices: kept x, y, z column-wise
    std::size_t rows = 0;                 // front rows this visit has room for (column stride)
  };
  struct LimitSet {
    std::size_t size;
    bool covered;  // the new point is weakly dominated by the front
  };
  double recurse(const double* sorted, std::size_t n, std::size_t dim, const double* reference,
                 std::size_t depth, bool allow_base);
  double base_case(const double* sorted, std::size_t n, std::size_t dim, const double* reference);
  // The non-dominated limit set of p (dim values) against the level's front, into `kept`.
  static LimitSet limit_set(const double* p, std::size_t dim, std::size_t front_size, Level& here);
  template <std::size_t kDim>  // 0: any dimension
  static LimitSet limit_set_of(const double* p, std::size_t runtime_dim, std::size_t front_size,
                               Level& here);
  static std::size_t add_to_front(const double* p, std::size_t dim, std::size_t size, Level& here);
  template <std::size_t kDim>  // 0: any dimension
  static std::size_t add_to_front_of(const double* p, std::size_t runtime_dim, std::size_t size,
                                     Level& here);
  Level& level(std::size_t depth);

  std::deque<Level> levels_;  // a deque: growing it keeps references to shallower levels valid
  std::vector<double> input_, input_sorted_;
  std::vector<std::uint32_t> input_order_;
  Sweep3dWorkspace sweep3d_;
  Hv4dWorkspace hv4d_;
};

// Sorts the rows of `points` (n x dim) by ascending last coordinate, ties broken
// lexicographically from the first coordinate, so a weakly dominating row comes first.
void sort_rows_by_last(const double* points, std::size_t n, std::size_t dim,
                       std::vector<std::uint32_t>& order, std::vector<double>& out);

}  // namespace moshape::hv_detail
