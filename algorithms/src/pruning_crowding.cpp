// Iterative crowding-distance pruning of one front (Kukkonen and Deb 2006; pymoo's "pcd").
// Deb et al.'s one-shot truncation drops the k least crowded members at once, although each
// removal widens its neighbours' gaps: a run of close members can go together and leave a hole.
// Removing one member at a time and updating only its neighbours keeps the survivors spread.

#include <moshape/algorithms/nsga2.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <utility>

#include <moshape/core/pareto.hpp>

namespace moshape {
namespace {

constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
constexpr double infinity = std::numeric_limits<double>::infinity();

// The members of a front (by position in `front`) along each objective as doubly linked lists
// in the stable order crowding_distance() sorts them in. Unlinking a member leaves the others in
// the order crowding_distance() would give the remaining set, so every distance computed here
// equals crowding_distance() of the remaining members, bit for bit.
class FrontPruner {
 public:
  FrontPruner(const ObjectiveMatrix& points, const std::vector<std::size_t>& front)
      : points_(points),
        front_(front),
        n_(front.size()),
        m_(static_cast<std::size_t>(points.cols())),
        previous_(n_ * m_, none),
        next_(n_ * m_, none),
        head_(m_, none),
        tail_(m_, none),
        range_(m_, 0.0),
        distance_(crowding_distance(points, front)),  // also validates `front`
        alive_(n_, true),
        remaining_(n_) {
    if (n_ == 0) return;
    std::vector<std::size_t> order(n_);
    for (std::size_t j = 0; j < m_; ++j) {
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return value(j, a) < value(j, b); });
      for (std::size_t s = 0; s < n_; ++s) {
        previous_[j * n_ + order[s]] = s > 0 ? order[s - 1] : none;
        next_[j * n_ + order[s]] = s + 1 < n_ ? order[s + 1] : none;
      }
      head_[j] = order.front();
      tail_[j] = order.back();
    }
    update_ranges();
    for (std::size_t p = 0; p < n_; ++p)
      queue_.insert(key(p));
  }

  // Removes the least crowded member until `keep` remain.
  void prune_to(std::size_t keep) {
    std::vector<std::size_t> neighbours;
    while (remaining_ > keep) {
      const std::size_t victim = queue_.begin()->second;
      queue_.erase(queue_.begin());
      const bool boundary = std::isinf(distance_[victim]);
      alive_[victim] = false;
      --remaining_;
      neighbours.clear();
      for (std::size_t j = 0; j < m_; ++j) {
        const std::size_t before = previous_[j * n_ + victim];
        const std::size_t after = next_[j * n_ + victim];
        (before == none ? head_[j] : next_[j * n_ + before]) = after;
        (after == none ? tail_[j] : previous_[j * n_ + after]) = before;
        if (before != none) neighbours.push_back(before);
        if (after != none) neighbours.push_back(after);
      }
      if (boundary || remaining_ <= 2) {
        // Only when every member left is a boundary one: the ranges (and so every distance)
        // may change. Rare (at most about 2m times), so recompute everything.
        update_ranges();
        queue_.clear();
        for (std::size_t p = 0; p < n_; ++p) {
          if (!alive_[p]) continue;
          distance_[p] = distance_of(p);
          queue_.insert(key(p));
        }
        continue;
      }
      // A finite victim is no extreme of an objective with a positive range, so the ranges
      // stay; only the distances of its neighbours along each objective change.
      for (const std::size_t p : neighbours) {
        queue_.erase(key(p));
        distance_[p] = distance_of(p);
        queue_.insert(key(p));
      }
    }
  }

  std::vector<std::size_t> survivors() const {
    std::vector<std::size_t> kept;
    kept.reserve(remaining_);
    for (std::size_t p = 0; p < n_; ++p) {
      if (alive_[p]) kept.push_back(front_[p]);
    }
    std::sort(kept.begin(), kept.end());
    return kept;
  }

 private:
  // Smallest distance first; equal distances: the later position first, so the earlier (lower
  // index) member survives, as in the one-shot truncation.
  struct LeastCrowdedFirst {
    bool operator()(const std::pair<double, std::size_t>& a,
                    const std::pair<double, std::size_t>& b) const {
      return a.first != b.first ? a.first < b.first : a.second > b.second;
    }
  };

  double value(std::size_t objective, std::size_t position) const {
    return points_(static_cast<Eigen::Index>(front_[position]),
                   static_cast<Eigen::Index>(objective));
  }

  // A NaN distance (only from infinite objective values) would break the ordering; it counts 0.
  std::pair<double, std::size_t> key(std::size_t position) const {
    const double distance = distance_[position];
    return {std::isnan(distance) ? 0.0 : distance, position};
  }

  void update_ranges() {
    if (remaining_ == 0) return;
    for (std::size_t j = 0; j < m_; ++j)
      range_[j] = value(j, tail_[j]) - value(j, head_[j]);
  }

  // crowding_distance() of one remaining member, summed over the objectives in the same order.
  double distance_of(std::size_t p) const {
    if (remaining_ <= 2) return infinity;
    double distance = 0.0;
    for (std::size_t j = 0; j < m_; ++j) {
      if (!(range_[j] > 0.0)) continue;
      if (p == head_[j] || p == tail_[j]) return infinity;
      distance += (value(j, next_[j * n_ + p]) - value(j, previous_[j * n_ + p])) / range_[j];
    }
    return distance;
  }

  const ObjectiveMatrix& points_;
  const std::vector<std::size_t>& front_;
  std::size_t n_;
  std::size_t m_;
  std::vector<std::size_t> previous_;  // [objective * n + position]
  std::vector<std::size_t> next_;
  std::vector<std::size_t> head_;
  std::vector<std::size_t> tail_;
  std::vector<double> range_;
  std::vector<double> distance_;
  std::vector<bool> alive_;
  std::size_t remaining_;
  std::set<std::pair<double, std::size_t>, LeastCrowdedFirst> queue_;
};

}  // namespace

std::vector<std::size_t> prune_by_crowding(const ObjectiveMatrix& points,
                                           const std::vector<std::size_t>& front,
                                           std::size_t keep) {
  FrontPruner pruner(points, front);
  pruner.prune_to(keep);
  return pruner.survivors();
}

}  // namespace moshape
