// docs/shaping.md, "Writing a rule": a shaping rule in one file, registered in one line, checked
// by the conformance helper and used in a run. Compiled and run by ctest.
#include <iostream>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/problems/synthetic.hpp>
#include <moshape/shaping/conformance.hpp>
#include <moshape/shaping/registry.hpp>

namespace {

// Penalises crowding in objective space: each objective gets `weight` times the distance to
// the nearest other individual subtracted (internally objectives are minimised).
class SpreadBonus final : public moshape::Shaper {
 public:
  SpreadBonus(std::string spec, double weight) : spec_(std::move(spec)), weight_(weight) {}
  std::string spec() const override { return spec_; }
  moshape::ObjectiveMatrix shape(const moshape::PopulationView& population) override {
    const moshape::ObjectiveMatrix& raw = population.raw;
    moshape::ObjectiveMatrix shaped = raw;
    for (Eigen::Index i = 0; i < raw.rows(); ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (Eigen::Index j = 0; j < raw.rows(); ++j) {
        if (j != i) nearest = std::min(nearest, (raw.row(i) - raw.row(j)).norm());
      }
      if (std::isfinite(nearest)) shaped.row(i).array() -= weight_ * nearest;
    }
    return shaped;
  }
  std::unique_ptr<moshape::Shaper> clone() const override {
    return std::make_unique<SpreadBonus>(*this);
  }

 private:
  std::string spec_;
  double weight_;
};

void register_spread_bonus(moshape::ShaperRegistry& registry) {
  registry.add({"spread-bonus",
                "objectives + weight * distance to the nearest neighbour",
                {moshape::real_parameter("weight", "0.01", "weight of the bonus", 0)},
                [](const moshape::ShaperParameters& p) {
                  return std::make_unique<SpreadBonus>(p.canonical_spec(), p.real("weight"));
                }});
}

}  // namespace

int main() {
  moshape::ShaperRegistry registry = moshape::builtin_shaper_registry();
  register_spread_bonus(registry);  // the one registration line
  auto shaper = registry.make("spread-bonus:weight=0.02");

  // The checks moshape runs on its own rules: shape, raw untouched, determinism, spec round trip.
  const auto problems =
      moshape::check_shaper_conformance(*shaper, moshape::make_conformance_population(), &registry);
  for (const std::string& problem : problems)
    std::cerr << problem << '\n';

  moshape::Nsga2Settings settings;
  settings.population = 40;
  moshape::RunLimits limits;
  limits.generations = 50;
  limits.reference_point = moshape::Vector::Constant(2, 1.1);
  const moshape::RunResult result =
      moshape::Nsga2(settings).run(moshape::make_synthetic_problem("zdt1"), *shaper, limits,
                                   /*seed=*/1, {});
  std::cout << shaper->spec() << ": " << result.evaluations << " evaluations\n";
  return problems.empty() && result.evaluations == 40u * 51u ? 0 : 1;
}
