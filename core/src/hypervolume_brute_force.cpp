// Reference hypervolume by inclusion-exclusion over all subsets of the points: the volume of
// a union of boxes [p, ref] is the alternating sum of the volumes of their intersections. It
// shares nothing with the fast kernels, which makes it the tests' yardstick. Sums run in long
// double because the alternating terms cancel heavily.

#include <limits>
#include <string>
#include <vector>

#include <moshape/core/errors.hpp>

#include "hypervolume_detail.hpp"

namespace moshape::hv_detail {
namespace {

struct InclusionExclusion {
  const std::vector<const double*>& points;
  std::size_t dim;
  const double* reference;
  std::vector<long double> corners;  // one intersection corner per depth
  long double total = 0.0L;

  // Adds the signed volumes of every subset extending the one whose corner is at `depth`.
  void extend(std::size_t start, std::size_t depth, long double sign) {
    const long double* corner = corners.data() + depth * dim;
    long double* next = corners.data() + (depth + 1) * dim;
    for (std::size_t i = start; i < points.size(); ++i) {
      long double volume = 1.0L;
      for (std::size_t k = 0; k < dim; ++k) {
        next[k] = std::max(corner[k], static_cast<long double>(points[i][k]));
        volume *= static_cast<long double>(reference[k]) - next[k];
      }
      total += sign * volume;
      extend(i + 1, depth + 1, -sign);
    }
  }
};

}  // namespace

double hv_brute_force(PointsView points, std::size_t dim, const double* reference) {
  std::vector<const double*> inside;
  for (std::size_t i = 0; i < points.size; ++i) {
    if (is_inside(points[i], reference, dim)) inside.push_back(points[i]);
  }
  if (inside.size() > kBruteForceMaxPoints) {
    throw InvalidArgument("hypervolume: algorithm brute_force handles at most " +
                          std::to_string(kBruteForceMaxPoints) +
                          " points inside the reference box, got " + std::to_string(inside.size()));
  }
  InclusionExclusion sum{inside, dim, reference, {}};
  sum.corners.assign((inside.size() + 1) * dim, -std::numeric_limits<long double>::infinity());
  sum.extend(0, 0, 1.0L);
  return static_cast<double>(sum.total);
}

}  // namespace moshape::hv_detail
