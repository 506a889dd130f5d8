#include <gtest/gtest.h>

#include <moshape/core/entropy.hpp>
#include <moshape/shaping/conformance.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {
namespace {

TEST(EntropyObjective, AppendsNegatedEntropyAndKeepsTheRawColumns) {
  const ConformancePopulation population = make_conformance_population(5, 2);
  auto shaper = builtin_shaper_registry().make("entropy-objective:k=4,estimator=kl");
  const ObjectiveMatrix shaped =
      shaper->shape({population.raw, population.behaviours, population.senses, 0, 0.0});
  ASSERT_EQ(shaped.cols(), 3);
  EXPECT_EQ(shaped.leftCols(2), population.raw);
  EntropySettings settings;
  settings.k = 4;
  settings.estimator = EntropyEstimator::kl;
  for (Eigen::Index i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(shaped(i, 2),
                     -knn_entropy(population.behaviours[static_cast<std::size_t>(i)], settings));
  }
}

}  // namespace
}  // namespace moshape
