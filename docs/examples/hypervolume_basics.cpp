// docs/indicators.md, "Hypervolume": a front read from text, its hypervolume and the exclusive
// contribution of each point. Compiled and run by ctest, so the snippet cannot go stale.
#include <cmath>
#include <iostream>
#include <sstream>

#include <moshape/core/hypervolume.hpp>
#include <moshape/core/point_set.hpp>

int main() {
  // Two sets in the moocore/WFG text format; the second repeats a point and adds a dominated one.
  std::istringstream text(
      "# f1 f2\n"
      "1 3\n2 2\n3 1\n"
      "\n"
      "1 3\n2 2\n3 1\n2 2\n3 3\n");
  const std::vector<moshape::PointSet> sets = moshape::read_point_sets(text, "example");
  const moshape::Vector reference = moshape::Vector::Constant(2, 4.0);

  for (const moshape::PointSet& set : sets) {
    std::cout << "hypervolume " << moshape::hypervolume(set.points, reference) << '\n';
  }
  // Dominated and duplicated points change nothing: both sets have hypervolume 6.
  const double first = moshape::hypervolume(sets[0].points, reference);
  const double second = moshape::hypervolume(sets[1].points, reference);

  // Each point of the first set owns exactly one unit square.
  const moshape::Vector contributions =
      moshape::hypervolume_contributions(sets[0].points, reference);
  std::cout << "contributions " << contributions.transpose() << '\n';

  const bool ok = first == 6.0 && second == 6.0 && (contributions.array() == 1.0).all();
  return ok ? 0 : 1;
}
