// docs/tutorials/shaping-rule.md: a complete shaping rule as a run-time plug-in. Every
// objective gets `weight` times the fraction of grid cells the team's joint trajectory visits
// (cells of side `cell` over a `width` x `height` map), so selection prefers teams that explore.
// Built as a MODULE library against moshape::shaping; `moshape shapers --plugin` lists it.
// [tutorial:includes]
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <moshape/shaping/plugin.hpp>
// [tutorial:includes]

namespace {

// [tutorial:rule]
class CoverageBonus final : public moshape::Shaper {
 public:
  CoverageBonus(std::string spec, double weight, double cell, double width, double height)
      : spec_(std::move(spec)),
        weight_(weight),
        cell_(cell),
        columns_(cells_along(width, cell)),
        rows_(cells_along(height, cell)) {}

  std::string spec() const override { return spec_; }

  moshape::ObjectiveMatrix shape(const moshape::PopulationView& population) override {
    moshape::ObjectiveMatrix shaped = population.raw;
    for (Eigen::Index i = 0; i < shaped.rows(); ++i) {
      const double bonus = weight_ * coverage(population.behaviours[static_cast<std::size_t>(i)]);
      // Internally every objective is minimised, so a bonus is subtracted.
      shaped.row(i).array() -= bonus;
    }
    return shaped;
  }

  std::unique_ptr<moshape::Shaper> clone() const override {
    return std::make_unique<CoverageBonus>(*this);
  }

 private:
  static long cells_along(double length, double cell) {
    return std::max(1L, static_cast<long>(std::ceil(length / cell)));  // <= 1e12: see the ranges
  }

  // Fraction of the grid's cells that any rover visits. A behaviour row holds every rover's
  // (x, y), so the columns come in pairs; positions outside the map count in the border cells.
  double coverage(const moshape::SampleMatrix& trajectory) const {
    std::vector<std::pair<long, long>> cells;
    for (Eigen::Index t = 0; t < trajectory.rows(); ++t) {
      for (Eigen::Index c = 0; c + 1 < trajectory.cols(); c += 2)
        cells.emplace_back(index(trajectory(t, c), columns_), index(trajectory(t, c + 1), rows_));
    }
    std::sort(cells.begin(), cells.end());
    const auto distinct = std::unique(cells.begin(), cells.end()) - cells.begin();
    return static_cast<double>(distinct) /
           (static_cast<double>(columns_) * static_cast<double>(rows_));
  }

  long index(double coordinate, long cells) const {
    const double scaled = std::floor(coordinate / cell_);
    if (!(scaled > 0)) return 0;  // also NaN
    return static_cast<long>(std::min(scaled, static_cast<double>(cells - 1)));
  }

  std::string spec_;
  double weight_;
  double cell_;
  long columns_;
  long rows_;
};
// [tutorial:rule]

// [tutorial:registration]
void register_coverage_bonus(moshape::ShaperRegistry& registry) {
  registry.add({"coverage-bonus",
                "objectives + weight * fraction of map cells the team's trajectory visits",
                {moshape::real_parameter("weight", "1", "weight of the bonus", 0),
                 moshape::real_parameter("cell", "1", "side of a grid cell", 1e-3),
                 moshape::real_parameter("width", "20", "map width", 1e-3, 1e9),
                 moshape::real_parameter("height", "20", "map height", 1e-3, 1e9)},
                [](const moshape::ShaperParameters& p) {
                  return std::make_unique<CoverageBonus>(p.canonical_spec(), p.real("weight"),
                                                         p.real("cell"), p.real("width"),
                                                         p.real("height"));
                }});
}

}  // namespace

MOSHAPE_SHAPING_PLUGIN(register_coverage_bonus)
// [tutorial:registration]
