#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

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

// The shaper caches entropies by behaviour content (survivors recur every generation): over
// generations that keep some behaviours, change others, repeat some within one population and
// revisit old ones, every output must equal a fresh shaper's, bit for bit.
TEST(EntropyBonus, CachedEntropiesEqualRecomputedOnesExactly) {
  const ConformancePopulation a = make_conformance_population(12, 2, 25, 4, 1);
  const ConformancePopulation b = make_conformance_population(12, 2, 25, 4, 2);
  auto cached = builtin_shaper_registry().make("entropy-bonus:beta=0.05,k=5");
  for (int generation = 0; generation < 6; ++generation) {
    ConformancePopulation mixed = a;
    for (std::size_t i = 0; i < mixed.behaviours.size(); ++i) {
      if ((i + static_cast<std::size_t>(generation)) % 3 == 0)
        mixed.behaviours[i] = b.behaviours[i];
    }
    mixed.behaviours[1] = mixed.behaviours[0];  // a duplicate within one population
    if (generation == 4) {  // differs from an earlier behaviour in the last bit only
      double& value = mixed.behaviours[2](3, 1);
      value = std::nextafter(value, 10.0);
    }
    const auto fresh = builtin_shaper_registry().make("entropy-bonus:beta=0.05,k=5");
    const ObjectiveMatrix expected = fresh->shape(view(mixed, 0.0));
    const ObjectiveMatrix shaped = cached->shape(view(mixed, 0.0));
    EXPECT_EQ(std::memcmp(shaped.data(), expected.data(),
                          sizeof(double) * static_cast<std::size_t>(shaped.size())),
              0)
        << "generation " << generation;
    // A clone continues exactly like the original.
    const auto clone = cached->clone();
    EXPECT_EQ(clone->shape(view(a, 0.0)), fresh->shape(view(a, 0.0)));
  }
  EXPECT_THAT(check_shaper_conformance(*cached, make_conformance_population()), testing::IsEmpty());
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
