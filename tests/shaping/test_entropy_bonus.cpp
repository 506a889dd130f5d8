#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <moshape/core/entropy.hpp>
#include <moshape/shaping/conformance.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {
namespace {

PopulationView view(const ConformancePopulation& p, double progress) {
  return {p.raw, p.behaviours, p.senses, 0, progress};
}

TEST(EntropyBonus, SubtractsBetaTimesEntropyFromEveryMinimisedObjective) {
  const ConformancePopulation population = make_conformance_population(6, 3);
  auto shaper = builtin_shaper_registry().make("entropy-bonus:beta=0.5,k=3");
  const ObjectiveMatrix shaped = shaper->shape(view(population, 0.0));
  EntropySettings settings;
  settings.k = 3;
  for (Eigen::Index i = 0; i < 6; ++i) {
    const double h = knn_entropy(population.behaviours[static_cast<std::size_t>(i)], settings);
    for (Eigen::Index j = 0; j < 3; ++j) {
      // Internally minimised: the bonus lowers the value, whatever the user's sense.
      EXPECT_DOUBLE_EQ(shaped(i, j), population.raw(i, j) - 0.5 * h);
    }
  }
}

TEST(EntropyBonus, MoreDiverseBehaviourAlwaysLooksBetter) {
  ConformancePopulation population = make_conformance_population(2, 2);
  population.raw.setZero();
  population.behaviours[1] = 0.01 * population.behaviours[0];  // same shape, far less spread
  auto shaper = builtin_shaper_registry().make("entropy-bonus:beta=1");
  const ObjectiveMatrix shaped = shaper->shape(view(population, 0.0));
  EXPECT_LT(shaped(0, 0), shaped(1, 0));
  EXPECT_LT(shaped(0, 1), shaped(1, 1));  // the maximised objective too
}

TEST(EntropyBonus, BetaZeroEqualsNoneExactlyEvenWithInfiniteEntropy) {
  ConformancePopulation population = make_conformance_population(4, 2);
  population.behaviours[0].setZero();  // all samples equal: log(0) with floor = 0
  const ShaperRegistry registry = builtin_shaper_registry();
  auto zero = registry.make("entropy-bonus:beta=0,floor=0");
  auto none = registry.make("none");
  EXPECT_EQ(zero->shape(view(population, 0.3)), none->shape(view(population, 0.3)));
}

TEST(EntropyBonus, LinearScheduleDecaysToZero) {
  const ConformancePopulation population = make_conformance_population(5, 2);
  const ShaperRegistry registry = builtin_shaper_registry();
  auto linear = registry.make("entropy-bonus:beta=0.2,schedule=linear");
  auto half = registry.make("entropy-bonus:beta=0.1");
  EXPECT_EQ(linear->shape(view(population, 1.0)), population.raw);
  const ObjectiveMatrix a = linear->shape(view(population, 0.5));
  const ObjectiveMatrix b = half->shape(view(population, 0.5));
  EXPECT_TRUE(a.isApprox(b, 1e-14));
}

}  // namespace
}  // namespace moshape
