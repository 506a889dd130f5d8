// Exclusive 3-D contribution of one point p against a set S in O(|S|) (after the set's two
// sorted orders are available), the kernel of the 4-D algorithm and of 3-D contributions.
//
// The sweep runs along z inside p's box [p, ref]. At each height, the part of the box's x-y
// section not covered by S is [p.x, xlim) x [p.y, ylim) minus the boxes of a 2-D staircase of
// points lying strictly inside the section: points of S to the left of p only lower ylim, points
// below p only lower xlim. The base section (z = p.z) comes from one scan of S in x order; each
// point of S above p.z then updates the section in O(1) amortised, except points p dominates,
// which are inserted into the staircase (they are rare: each one leaves S right after).

#include <algorithm>
#include <cstdint>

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
    double lost = (first_x() - px_) * (ylim_ - y);
    while (head_ < steps_.size() && steps_[head_].y >= y) {
      const double right = head_ + 1 < steps_.size() ? steps_[head_ + 1].x : xlim_;
      lost += (right - steps_[head_].x) * (steps_[head_].y - y);
      ++head_;
    }
    ylim_ = y;
    area_ -= lost;
  }

  // A point below p (y <= py) covers everything at or right of x.
  void lower_xlim(double x) {
    double right = xlim_;
    double lost = 0.0;
    while (steps_.size() > head_ && steps_.back().x >= x) {
      lost += (right - steps_.back().x) * (steps_.back().y - py_);
      right = steps_.back().x;
      steps_.pop_back();
    }
    const double height = steps_.size() > head_ ? steps_.back().y : ylim_;
    lost += (right - x) * (height - py_);
    xlim_ = x;
    area_ -= lost;
  }

  // A point strictly inside the section (px < x < xlim, py < y < ylim).
  void insert(double x, double y) {
    const auto first = steps_.begin() + static_cast<std::ptrdiff_t>(head_);
    auto at = std::lower_bound(first, steps_.end(), x,
                               [](const Step& s, double value) { return s.x < value; });
    if (at != first && std::prev(at)->y <= y) return;  // already covered
    if (at != steps_.end() && at->x == x && at->y <= y) return;
    double left = x;
    double height = at != first ? std::prev(at)->y : ylim_;
    double covered = 0.0;
    auto end = at;
    while (end != steps_.end() && end->y >= y) {
      covered += (end->x - left) * (height - y);
      left = end->x;
      height = end->y;
      ++end;
    }
    covered += ((end != steps_.end() ? end->x : xlim_) - left) * (height - y);
    area_ -= covered;
    if (end != at) {
      *at = {x, y};
      steps_.erase(at + 1, end);
    } else {
      steps_.insert(at, {x, y});
    }
  }

 private:
  double first_x() const { return head_ < steps_.size() ? steps_[head_].x : xlim_; }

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
  for (std::size_t j = from; j < bz.size(); ++j) {
    if (bz.x[j] >= px && bz.y[j] >= py) out.push_back(static_cast<std::uint32_t>(j));
  }
}

}  // namespace

Contribution3d contribution_3d(const double* p, const OrderedSet3d& set, std::uint32_t skip,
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
  double ylim = reference[1];
  std::size_t i = 0;
  for (; i < n && xs[i] <= px; ++i) {
    if (zs[i] > pz || ids[i] == skip) continue;
    if (ys[i] <= py) return {0.0, true};
    ylim = std::min(ylim, ys[i]);
  }
  work.steps.clear();
  double xlim = reference[0];
  double lowest_y = ylim;
  std::vector<Step>& steps = work.steps;
  for (; i < n; ++i) {
    if (zs[i] > pz || ids[i] == skip) continue;
    const double y = ys[i];
    if (y <= py) {
      xlim = xs[i];
      break;
    }
    if (y < lowest_y) {
      steps.push_back({xs[i], y});
      lowest_y = y;
    }
  }
  Section section(px, py, xlim, ylim, steps);
  section.compute_area();

  // Sweep upwards through the points above p.z.
  const auto& bz = set.by_z;
  const double* zz = bz.z.data();
  const double* zx = bz.x.data();
  const double* zy = bz.y.data();
  const std::uint32_t* zid = bz.id.data();
  std::size_t j = static_cast<std::size_t>(std::lower_bound(zz, zz + n, pz) - zz);
  if (dominated_by_p != nullptr) {
    dominated_by_p->clear();
    for (; j < n && zz[j] == pz; ++j) {
      if (zx[j] >= px && zy[j] >= py && zid[j] != skip) {
        dominated_by_p->push_back(static_cast<std::uint32_t>(j));
      }
    }
  } else {
    j = static_cast<std::size_t>(std::upper_bound(zz + j, zz + n, pz) - zz);
  }
  double volume = 0.0;
  double z_previous = pz;
  for (; j < n; ++j) {
    if (zid[j] == skip) continue;
    const double z = zz[j];
    volume += section.area() * (z - z_previous);
    z_previous = z;
    const double x = zx[j];
    const double y = zy[j];
    if (x <= px) {
      if (y <= py) {
        // The rest of p's box is covered; only the points p dominates remain to be listed
        // (this one too if it equals p in x and y).
        if (dominated_by_p != nullptr) list_dominated(set, j, px, py, *dominated_by_p);
        return {volume, false};
      }
      if (x == px && dominated_by_p != nullptr) dominated_by_p->push_back(j);
      if (y < section.ylim()) section.lower_ylim(y);
    } else if (y <= py) {
      if (y == py && dominated_by_p != nullptr) dominated_by_p->push_back(j);
      if (x < section.xlim()) section.lower_xlim(x);
    } else {
      if (dominated_by_p != nullptr) dominated_by_p->push_back(j);
      if (x < section.xlim() && y < section.ylim()) section.insert(x, y);
    }
  }
  return {volume + section.area() * (reference[2] - z_previous), false};
}

}  // namespace moshape::hv_detail
