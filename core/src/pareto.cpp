#include <moshape/core/pareto.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <string>

#include <moshape/core/errors.hpp>

namespace moshape {

namespace {

// NaN compares false with everything, which would make dominance intransitive and the sorts
// below meaningless; reject it at the boundary.
void check_no_nan(ObjectiveView points, const char* function) {
  const double* data = points.data();
  bool any_nan = false;
  for (Eigen::Index i = 0; i < points.size(); ++i)
    any_nan |= std::isnan(data[i]);
  if (!any_nan) return;
  for (Eigen::Index row = 0; row < points.rows(); ++row) {
    for (Eigen::Index col = 0; col < points.cols(); ++col) {
      if (std::isnan(points(row, col))) {
        throw InvalidArgument(std::string(function) + ": points(" + std::to_string(row) + ", " +
                              std::to_string(col) +
                              ") is NaN; expected every objective value to be a number");
      }
    }
  }
}

// Point indices in lexicographic order of their objective vectors (ties by index). In this
// order a point can only be dominated by points before it, and duplicates are adjacent.
std::vector<std::size_t> lexicographic_order(ObjectiveView points) {
  std::vector<std::size_t> order(static_cast<std::size_t>(points.rows()));
  std::iota(order.begin(), order.end(), std::size_t{0});
  const Eigen::Index m = points.cols();
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double* pa = points.row(static_cast<Eigen::Index>(a)).data();
    const double* pb = points.row(static_cast<Eigen::Index>(b)).data();
    for (Eigen::Index i = 0; i < m; ++i) {
      if (pa[i] != pb[i]) return pa[i] < pb[i];
    }
    return a < b;
  });
  return order;
}

void sort_each_front(std::vector<std::vector<std::size_t>>& fronts) {
  for (auto& front : fronts)
    std::sort(front.begin(), front.end());
}

// Two objectives, O(N log N) (Jensen 2003): in (f1, f2) lexicographic order a front's members
// have strictly decreasing f2 (duplicates aside), so a point is dominated by a front iff the
// front's last member has f2 <= its own. The fronts' last f2 values are non-decreasing in the
// front index, so the first front that does not dominate the point is found by binary search.
std::vector<std::vector<std::size_t>> sort_two_objectives(ObjectiveView points) {
  struct Point {
    double f1, f2;
    std::size_t index;
  };
  const auto n = static_cast<std::size_t>(points.rows());
  std::vector<Point> sorted(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    sorted[i] = {points(row, 0), points(row, 1), i};
  }
  std::sort(sorted.begin(), sorted.end(), [](const Point& a, const Point& b) {
    if (a.f1 != b.f1) return a.f1 < b.f1;
    if (a.f2 != b.f2) return a.f2 < b.f2;
    return a.index < b.index;
  });

  std::vector<std::vector<std::size_t>> fronts;
  std::vector<double> last_f2;  // f2 of the last member of each front
  std::size_t previous_front = 0;
  for (std::size_t s = 0; s < n; ++s) {
    const Point& p = sorted[s];
    std::size_t front = 0;
    const bool duplicate = s > 0 && sorted[s - 1].f1 == p.f1 && sorted[s - 1].f2 == p.f2;
    if (duplicate) {
      front = previous_front;  // identical points never dominate each other
    } else {
      front = static_cast<std::size_t>(std::upper_bound(last_f2.begin(), last_f2.end(), p.f2) -
                                       last_f2.begin());
    }
    if (front == fronts.size()) {
      fronts.emplace_back();
      last_f2.push_back(p.f2);
    }
    fronts[front].push_back(p.index);
    last_f2[front] = p.f2;
    previous_front = front;
  }
  return fronts;
}

// Does any member of `front` dominate point p? Scans the most recently added members first:
// they are the lexicographically closest to p, hence the likeliest dominators.
bool front_dominates(ObjectiveView points, const std::vector<std::size_t>& front, std::size_t p) {
  const double* target = points.row(static_cast<Eigen::Index>(p)).data();
  const Eigen::Index m = points.cols();
  for (auto it = front.rbegin(); it != front.rend(); ++it) {
    if (dominates(points.row(static_cast<Eigen::Index>(*it)).data(), target, m)) return true;
  }
  return false;
}

// Any number of objectives: efficient non-dominated sort with binary search (ENS-BS, Zhang et
// al. 2015). Points arrive in lexicographic order, so all dominators of a point are already
// placed. "Front j holds a dominator of p" is monotone in j (a dominator in front j has its own
// dominator in front j - 1, which dominates p too), so p's front is found by binary search.
// Worst case O(M N^2) comparisons, typically far fewer than Deb's fast non-dominated sort.
std::vector<std::vector<std::size_t>> sort_any_objectives(ObjectiveView points) {
  std::vector<std::vector<std::size_t>> fronts;
  for (const std::size_t p : lexicographic_order(points)) {
    std::size_t low = 0;  // invariant: fronts before `low` dominate p, fronts from `high` do not
    std::size_t high = fronts.size();
    while (low < high) {
      const std::size_t middle = low + (high - low) / 2;
      if (front_dominates(points, fronts[middle], p)) {
        low = middle + 1;
      } else {
        high = middle;
      }
    }
    if (low == fronts.size()) fronts.emplace_back();
    fronts[low].push_back(p);
  }
  return fronts;
}

void check_front_indices(ObjectiveView points, const std::vector<std::size_t>& front) {
  const auto n = static_cast<std::size_t>(points.rows());
  for (std::size_t i = 0; i < front.size(); ++i) {
    if (front[i] >= n) {
      throw InvalidArgument(
          "crowding_distance: front[" + std::to_string(i) + "] = " + std::to_string(front[i]) +
          " is invalid; expected an index < points.rows() = " + std::to_string(n));
    }
  }
}

}  // namespace

bool dominates(const double* a, const double* b, Eigen::Index m) {
  bool strictly_better = false;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (a[i] > b[i]) return false;
    strictly_better |= a[i] < b[i];
  }
  return strictly_better;
}

std::vector<std::vector<std::size_t>> non_dominated_sort(ObjectiveView points) {
  check_no_nan(points, "non_dominated_sort");
  if (points.rows() == 0) return {};
  if (points.cols() == 0) {
    // Without objectives no point dominates another: one front of everything.
    std::vector<std::size_t> all(static_cast<std::size_t>(points.rows()));
    std::iota(all.begin(), all.end(), std::size_t{0});
    return {all};
  }
  auto fronts = points.cols() == 2 ? sort_two_objectives(points) : sort_any_objectives(points);
  sort_each_front(fronts);
  return fronts;
}

std::vector<std::size_t> non_domination_ranks(ObjectiveView points) {
  std::vector<std::size_t> ranks(static_cast<std::size_t>(points.rows()));
  const auto fronts = non_dominated_sort(points);
  for (std::size_t f = 0; f < fronts.size(); ++f) {
    for (const std::size_t i : fronts[f])
      ranks[i] = f;
  }
  return ranks;
}

std::vector<std::size_t> non_dominated_indices(ObjectiveView points) {
  check_no_nan(points, "non_dominated_indices");
  // In lexicographic order a dominated point is dominated by some non-dominated point found
  // earlier, so comparing against the non-dominated set so far is enough.
  std::vector<std::size_t> front;
  for (const std::size_t p : lexicographic_order(points)) {
    if (!front_dominates(points, front, p)) front.push_back(p);
  }
  std::sort(front.begin(), front.end());
  return front;
}

DistinctFront distinct_non_dominated(ObjectiveView points) {
  DistinctFront distinct;
  std::map<std::vector<double>, std::size_t> position;  // vector -> its place in `distinct`
  for (const std::size_t p : non_dominated_indices(points)) {
    std::vector<double> key(static_cast<std::size_t>(points.cols()));
    for (Eigen::Index j = 0; j < points.cols(); ++j)
      key[static_cast<std::size_t>(j)] = points(static_cast<Eigen::Index>(p), j);
    const auto [found, inserted] = position.emplace(std::move(key), distinct.members.size());
    if (inserted) {
      distinct.members.push_back(p);
      distinct.counts.push_back(1);
    } else {
      ++distinct.counts[found->second];
    }
  }
  return distinct;
}

std::vector<double> crowding_distance(ObjectiveView points, const std::vector<std::size_t>& front) {
  check_front_indices(points, front);
  check_no_nan(points, "crowding_distance");
  const std::size_t size = front.size();
  constexpr double infinity = std::numeric_limits<double>::infinity();
  if (size <= 2) return std::vector<double>(size, infinity);

  std::vector<double> distance(size, 0.0);
  std::vector<std::size_t> order(size);  // positions within `front`
  for (Eigen::Index objective = 0; objective < points.cols(); ++objective) {
    auto value = [&](std::size_t position) {
      return points(static_cast<Eigen::Index>(front[position]), objective);
    };
    std::iota(order.begin(), order.end(), std::size_t{0});
    // Stable: equal values keep their order in `front`, so the result is deterministic.
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return value(a) < value(b); });
    const double range = value(order.back()) - value(order.front());
    // A zero range contributes nothing, not even boundary infinities: with every value tied the
    // "boundary" members would only be an artefact of the tie-break.
    if (!(range > 0.0)) continue;
    distance[order.front()] = infinity;
    distance[order.back()] = infinity;
    for (std::size_t s = 1; s + 1 < size; ++s) {
      distance[order[s]] += (value(order[s + 1]) - value(order[s - 1])) / range;
    }
  }
  return distance;
}

}  // namespace moshape
