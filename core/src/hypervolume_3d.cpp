// 3-D hypervolume: a sweep along z over the 2-D staircase of the points seen so far (Beume et
// al. 2009, HV3D). The staircase is a hierarchical bit set over x ranks, so predecessor and
// successor queries cost a few word operations instead of a balanced-tree walk.

#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "hypervolume_detail.hpp"

namespace moshape::hv_detail {

void RankSet::reset(std::size_t universe) {
  std::size_t words = (universe + 63) / 64;
  std::size_t level = 0;
  do {
    if (levels_.size() <= level) levels_.emplace_back();
    levels_[level].assign(std::max<std::size_t>(words, 1), 0);
    ++level;
    words = (words + 63) / 64;
  } while (levels_[level - 1].size() > 1);
  levels_.resize(level);
}

void RankSet::insert(std::size_t rank) {
  for (auto& words : levels_) {
    words[rank >> 6] |= 1ULL << (rank & 63);
    rank >>= 6;
  }
}

void RankSet::erase(std::size_t rank) {
  for (auto& words : levels_) {
    std::uint64_t& word = words[rank >> 6];
    word &= ~(1ULL << (rank & 63));
    if (word != 0) return;
    rank >>= 6;
  }
}

std::size_t RankSet::next_in_level(std::size_t level, std::size_t index) const {
  const auto& words = levels_[level];
  const std::size_t word = index >> 6;
  const unsigned bit = index & 63;
  const std::uint64_t above = bit == 63 ? 0 : words[word] & (~0ULL << (bit + 1));
  if (above != 0) return (word << 6) + static_cast<std::size_t>(std::countr_zero(above));
  if (level + 1 == levels_.size()) return npos;
  const std::size_t next_word = next_in_level(level + 1, word);
  if (next_word == npos) return npos;
  return (next_word << 6) + static_cast<std::size_t>(std::countr_zero(words[next_word]));
}

std::size_t RankSet::previous_in_level(std::size_t level, std::size_t index) const {
  const auto& words = levels_[level];
  const std::size_t word = index >> 6;
  const unsigned bit = index & 63;
  const std::uint64_t below = words[word] & ((1ULL << bit) - 1);
  if (below != 0) return (word << 6) + 63 - static_cast<std::size_t>(std::countl_zero(below));
  if (level + 1 == levels_.size()) return npos;
  const std::size_t previous_word = previous_in_level(level + 1, word);
  if (previous_word == npos) return npos;
  return (previous_word << 6) + 63 -
         static_cast<std::size_t>(std::countl_zero(words[previous_word]));
}

std::size_t RankSet::next(std::size_t rank) const {
  return next_in_level(0, rank);
}
std::size_t RankSet::previous(std::size_t rank) const {
  return previous_in_level(0, rank);
}

namespace {

// Ranks every point by x: the staircase is then a set of ranks.
void rank_by_x(PointsView points, Sweep3dWorkspace& work) {
  const std::size_t n = points.size;
  work.order.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    work.order[i] = {order_key(points[i][0]), static_cast<std::uint32_t>(i)};
  }
  radix_sort(work.order, work.scratch);
  work.rank_of.resize(n);
  work.x_by_rank.resize(n);
  work.y_by_rank.resize(n);
  for (std::size_t r = 0; r < n; ++r) {
    const std::uint32_t i = work.order[r].index;
    work.rank_of[i] = static_cast<std::uint32_t>(r);
    work.x_by_rank[r] = points[i][0];
    work.y_by_rank[r] = points[i][1];
  }
}

// The first position of the ascending `values[0, size)` not below `x`: a count, with no branch
// on the comparisons (a binary search's chain of dependent loads was slower on these sizes).
std::size_t lower_bound_of(const double* values, std::size_t size, double x) {
  std::size_t below = 0;
  for (std::size_t k = 0; k < size; ++k)
    below += static_cast<std::size_t>(values[k] < x);
  return below;
}

// The sweep below for small sets, the staircase in two sorted arrays. It does the same
// arithmetic in the same order, so it gives the same bits, as long as no point shares its x
// with a step of the staircase when it arrives (there the ranks' order among equal x, which
// this version does not have, decides): then it returns false and the caller sweeps by ranks.
bool small_sweep(PointsView points, const double* reference, Sweep3dWorkspace& work,
                 double& result) {
  const std::size_t n = points.size;
  std::vector<double>& steps_x = work.steps_x;
  std::vector<double>& steps_y = work.steps_y;
  steps_x.resize(n + 1);
  steps_y.resize(n + 1);
  double* xs = steps_x.data();
  double* ys = steps_y.data();
  std::size_t steps = 0;
  const double rx = reference[0];
  const double ry = reference[1];
  double area = 0.0;
  double volume = 0.0;
  double z_previous = points[0][2];
  for (std::size_t k = 0; k < n; ++k) {
    const double* p = points[k];
    const double z = p[2];
    volume += area * (z - z_previous);
    z_previous = z;
    const double px = p[0];
    const double py = p[1];
    const std::size_t after_first = lower_bound_of(xs, steps, px);  // steps before it: x < px
    if (after_first < steps && xs[after_first] == px) return false;
    if (after_first > 0 && ys[after_first - 1] <= py) continue;  // p is weakly dominated
    double x = px;
    double height = after_first > 0 ? ys[after_first - 1] : ry;
    double added = 0.0;
    std::size_t after = after_first;
    while (after < steps && ys[after] >= py) {
      added += (xs[after] - x) * (height - py);
      x = xs[after];
      height = ys[after];
      ++after;
    }
    added += ((after < steps ? xs[after] : rx) - x) * (height - py);
    area += added;
    // [after_first, after) leave (p dominates them); p takes their place.
    const std::size_t removed = after - after_first;
    if (removed != 1) {
      const std::size_t tail = steps - after;
      std::memmove(xs + after_first + 1, xs + after, tail * sizeof(double));
      std::memmove(ys + after_first + 1, ys + after, tail * sizeof(double));
      steps = steps + 1 - removed;
    }
    xs[after_first] = px;
    ys[after_first] = py;
  }
  result = volume + area * (reference[2] - z_previous);
  return true;
}

}  // namespace

double hv_3d_presorted(PointsView points, const double* reference, Sweep3dWorkspace& work) {
  const std::size_t n = points.size;
  if (n == 0) return 0.0;
  if (double small = 0.0; n <= kSmall3dMaxPoints && small_sweep(points, reference, work, small)) {
    return small;
  }
  rank_by_x(points, work);
  RankSet& staircase = work.staircase;
  staircase.reset(n);
  const double* xs = work.x_by_rank.data();
  const double* ys = work.y_by_rank.data();
  const double rx = reference[0];
  const double ry = reference[1];
  constexpr std::size_t none = RankSet::npos;

  double area = 0.0;  // of the staircase's union, inside the reference box
  double volume = 0.0;
  double z_previous = points[0][2];
  for (std::size_t k = 0; k < n; ++k) {
    const double z = points[k][2];
    volume += area * (z - z_previous);
    z_previous = z;
    const std::size_t r = work.rank_of[k];
    const double px = xs[r];
    const double py = ys[r];
    const std::size_t before = staircase.previous(r);  // x <= px
    if (before != none && ys[before] <= py) continue;  // p is weakly dominated
    std::size_t after = staircase.next(r);             // x >= px
    if (after != none && xs[after] == px && ys[after] <= py) continue;
    double x = px;
    double height = before != none ? ys[before] : ry;
    if (before != none && xs[before] == px) staircase.erase(before);  // p dominates it
    // Area p adds: the part of its quadrant above the current staircase. Points p dominates
    // leave the staircase on the way.
    double added = 0.0;
    while (after != none && ys[after] >= py) {
      added += (xs[after] - x) * (height - py);
      x = xs[after];
      height = ys[after];
      staircase.erase(after);
      after = staircase.next(after);
    }
    added += ((after != none ? xs[after] : rx) - x) * (height - py);
    area += added;
    staircase.insert(r);
  }
  return volume + area * (reference[2] - z_previous);
}

namespace {

// Per-thread buffers (grow-only until released): fresh pages cost more than the sweep on large
// inputs.
struct Buffers3d {
  Sweep3dWorkspace work;
  std::vector<Sweep3dWorkspace::KeyIndex> by_z;
  std::vector<double> sorted;
};

}  // namespace

void release_hv_3d_buffers() {
  thread_buffers<Buffers3d>() = {};
  release_hvc3d_buffers();
}

double hv_3d(PointsView points, const double* reference) {
  auto& [work, by_z, sorted] = thread_buffers<Buffers3d>();
  by_z.clear();
  by_z.reserve(points.size);
  for (std::size_t i = 0; i < points.size; ++i) {
    if (is_inside(points[i], reference, 3)) {
      by_z.push_back({order_key(points[i][2]), static_cast<std::uint32_t>(i)});
    }
  }
  radix_sort(by_z, work.scratch);
  sorted.resize(by_z.size() * 3);
  for (std::size_t k = 0; k < by_z.size(); ++k) {
    const double* p = points[by_z[k].index];
    std::copy(p, p + 3, sorted.data() + 3 * k);
  }
  return hv_3d_presorted({sorted.data(), by_z.size(), 3}, reference, work);
}

}  // namespace moshape::hv_detail
