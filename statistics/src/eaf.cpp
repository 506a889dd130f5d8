#include <moshape/statistics/eaf.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>

namespace moshape {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// One point of one run.
struct RunPoint {
  double x;
  double y;
  std::size_t run;
};

std::vector<RunPoint> pooled_points(const std::vector<ObjectiveMatrix>& runs,
                                    const std::string& who) {
  std::vector<RunPoint> points;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (runs[r].cols() != 2) {
      throw InvalidArgument(invalid_field(who, "columns of run " + std::to_string(r),
                                          runs[r].cols(), "2 (two objectives)"));
    }
    for (Eigen::Index i = 0; i < runs[r].rows(); ++i) {
      const double x = runs[r](i, 0);
      const double y = runs[r](i, 1);
      if (!std::isfinite(x) || !std::isfinite(y)) {
        throw InvalidArgument(
            invalid_field(who, "point " + std::to_string(i) + " of run " + std::to_string(r),
                          shortest_text(x) + " " + shortest_text(y), "finite values"));
      }
      points.push_back({x, y, r});
    }
  }
  return points;
}

// The k-th smallest (1-based) of `values`, or infinity when fewer are finite.
double kth_smallest(std::vector<double> values, std::size_t k) {
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k - 1),
                   values.end());
  return values[k - 1];
}

}  // namespace

double attained_fraction(const std::vector<ObjectiveMatrix>& runs, double x, double y) {
  if (runs.empty()) return 0.0;
  std::size_t attained = 0;
  for (const ObjectiveMatrix& run : runs) {
    for (Eigen::Index i = 0; i < run.rows(); ++i) {
      if (run(i, 0) <= x && run(i, 1) <= y) {
        ++attained;
        break;
      }
    }
  }
  return static_cast<double>(attained) / static_cast<double>(runs.size());
}

std::size_t median_level(std::size_t runs) {
  return std::max<std::size_t>(1, (runs + 1) / 2);
}

ObjectiveMatrix attainment_surface(const std::vector<ObjectiveMatrix>& runs, std::size_t level) {
  if (level < 1 || level > runs.size()) {
    throw InvalidArgument(
        invalid_field("attainment_surface", "level", level,
                      "1 to the number of runs (" + std::to_string(runs.size()) + ")"));
  }
  std::vector<RunPoint> points = pooled_points(runs, "attainment_surface");
  std::sort(points.begin(), points.end(),
            [](const RunPoint& a, const RunPoint& b) { return a.x < b.x; });
  // Sweep the first objective upwards; best[r] = the lowest second objective of run r among
  // the points seen so far, so (x, kth-lowest best) is attained by `level` runs.
  std::vector<double> best(runs.size(), infinity);
  std::vector<double> corners;
  double last = infinity;
  for (std::size_t i = 0; i < points.size();) {
    const double x = points[i].x;
    for (; i < points.size() && points[i].x == x; ++i)
      best[points[i].run] = std::min(best[points[i].run], points[i].y);
    const double y = kth_smallest(best, level);
    if (y < last) {
      corners.insert(corners.end(), {x, y});
      last = y;
    }
  }
  ObjectiveMatrix surface(static_cast<Eigen::Index>(corners.size() / 2), 2);
  for (std::size_t i = 0; i < corners.size(); ++i)
    surface(static_cast<Eigen::Index>(i / 2), static_cast<Eigen::Index>(i % 2)) = corners[i];
  return surface;
}

std::vector<EafRectangle> eaf_difference(const std::vector<ObjectiveMatrix>& a,
                                         const std::vector<ObjectiveMatrix>& b,
                                         const Vector& upper) {
  if (a.empty() || b.empty()) {
    throw InvalidArgument(
        invalid_field("eaf_difference", a.empty() ? "runs of A" : "runs of B", 0, "at least 1"));
  }
  if (upper.size() != 2) {
    throw InvalidArgument(
        invalid_field("eaf_difference", "size of upper", upper.size(), "2 (two objectives)"));
  }
  // Runs 0..|A|-1 are A's, the rest B's.
  std::vector<ObjectiveMatrix> runs = a;
  runs.insert(runs.end(), b.begin(), b.end());
  std::vector<RunPoint> points;
  for (const RunPoint& p : pooled_points(runs, "eaf_difference")) {
    if (p.x < upper[0] && p.y < upper[1]) points.push_back(p);
  }
  std::sort(points.begin(), points.end(),
            [](const RunPoint& p, const RunPoint& q) { return p.y < q.y; });
  const double weight_a = 1.0 / static_cast<double>(a.size());
  const double weight_b = 1.0 / static_cast<double>(b.size());
  // Row by row of the second objective: on [y_j, y_j+1) run r attains exactly the x at or above
  // first[r], the lowest first objective among its points with y <= y_j.
  std::vector<double> first(runs.size(), infinity);
  std::vector<EafRectangle> done;
  std::vector<EafRectangle> open;  // the previous row's rectangles, still growing upwards
  for (std::size_t i = 0; i < points.size();) {
    const double y = points[i].y;
    for (; i < points.size() && points[i].y == y; ++i)
      first[points[i].run] = std::min(first[points[i].run], points[i].x);
    const double y_next = i < points.size() ? points[i].y : upper[1];
    // Walk the row's breakpoints left to right, accumulating the difference.
    std::vector<std::size_t> order;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (first[r] < infinity) order.push_back(r);
    }
    std::sort(order.begin(), order.end(),
              [&](std::size_t p, std::size_t q) { return first[p] < first[q]; });
    std::vector<EafRectangle> row;
    long count_a = 0;
    long count_b = 0;
    for (std::size_t j = 0; j < order.size();) {
      const double x = first[order[j]];
      for (; j < order.size() && first[order[j]] == x; ++j)
        (order[j] < a.size() ? count_a : count_b) += 1;
      const double x_next = j < order.size() ? first[order[j]] : upper[0];
      const double difference =
          static_cast<double>(count_a) * weight_a - static_cast<double>(count_b) * weight_b;
      if (difference == 0.0 || x_next == x) continue;
      if (!row.empty() && row.back().x_upper == x && row.back().difference == difference) {
        row.back().x_upper = x_next;
      } else {
        row.push_back({x, y, x_next, y_next, difference});
      }
    }
    const bool same = row.size() == open.size() &&
                      std::equal(row.begin(), row.end(), open.begin(),
                                 [](const EafRectangle& p, const EafRectangle& q) {
                                   return p.x_lower == q.x_lower && p.x_upper == q.x_upper &&
                                          p.difference == q.difference;
                                 });
    if (same) {
      for (EafRectangle& rectangle : open)
        rectangle.y_upper = y_next;
    } else {
      done.insert(done.end(), open.begin(), open.end());
      open = std::move(row);
    }
  }
  done.insert(done.end(), open.begin(), open.end());
  return done;
}

}  // namespace moshape
