#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <moshape/algorithms/variation.hpp>
#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

TEST(PolicyMutation, DefaultsAreThePapers) {
  const PolicyMutation mutation;
  EXPECT_EQ(mutation.settings().rate, 0.75);
  EXPECT_EQ(mutation.settings().scale, 0.5);
  EXPECT_EQ(mutation.description(), "policy:rate=0.75,scale=0.5");
}

TEST(PolicyMutation, RateAndNoiseRangeMatchTheSettings) {
  const PolicyMutation mutation({.rate = 0.75, .scale = 0.5});
  Engine engine = make_engine(9);
  const Bounds wide{Vector::Constant(50, -100.0), Vector::Constant(50, 100.0)};
  std::size_t mutated = 0;
  double noise_sum = 0.0;
  double largest = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    Vector x = Vector::Zero(50);
    mutation.mutate(x, wide, engine);
    mutated += static_cast<std::size_t>((x.array() != 0.0).count());
    noise_sum += x.sum();
    largest = std::max(largest, x.cwiseAbs().maxCoeff());
  }
  EXPECT_NEAR(static_cast<double>(mutated) / 100000.0, 0.75, 0.01);
  EXPECT_NEAR(noise_sum / static_cast<double>(mutated), 0.0, 0.01);  // uniform in +-0.5
  EXPECT_LE(largest, 0.5);
  EXPECT_GT(largest, 0.49);
}

TEST(PolicyMutation, ClampsIntoTheBounds) {
  const PolicyMutation mutation({.rate = 1.0, .scale = 5.0});
  Engine engine = make_engine(10);
  const Bounds box{Vector::Constant(4, -1.0), Vector::Constant(4, 1.0)};
  for (int trial = 0; trial < 1000; ++trial) {
    Vector x = Vector::Constant(4, 0.9);
    mutation.mutate(x, box, engine);
    EXPECT_TRUE((x.array() >= -1.0).all() && (x.array() <= 1.0).all());
  }
}

// Mutating into a fresh child equals copying the parent and mutating it, draw for draw.
TEST(PolicyMutation, MutateCopyEqualsCopyThenMutate) {
  const PolicyMutation mutation({0.75, 0.5});
  const Bounds bounds{Vector::Constant(1029, -1.0), Vector::Constant(1029, 1.0)};
  Engine source = make_engine(4);
  Vector parent(1029);
  for (Eigen::Index i = 0; i < parent.size(); ++i)
    parent[i] = uniform(source, -1.0, 1.0);
  Engine a = make_engine(5);
  Engine b = a;
  Vector copied = parent;
  mutation.mutate(copied, bounds, a);
  Vector child;
  mutation.mutate_copy(parent, child, bounds, b);
  EXPECT_EQ(child, copied);
  EXPECT_EQ(a, b);
  EXPECT_NE(child, parent);
}

TEST(PolicyMutation, InvalidSettingsNameFieldValueAndRule) {
  EXPECT_EQ((PolicyMutationSettings{.rate = 1.2}).validation_error(),
            "policy mutation: rate = 1.2 is invalid; expected a value in [0, 1]");
  EXPECT_EQ((PolicyMutationSettings{.scale = -0.5}).validation_error(),
            "policy mutation: scale = -0.5 is invalid; expected a finite value >= 0");
  EXPECT_THROW(PolicyMutation({.rate = -1.0}), InvalidArgument);
}

TEST(PolicyVariation, BuildsTheChosenCrossover) {
  EXPECT_EQ(policy_variation().description(), "crossover=none;mutation=policy:rate=0.75,scale=0.5");
  EXPECT_EQ(policy_variation({}, PolicyCrossover::sbx).description(),
            "crossover=sbx:probability=0.9,eta=20;mutation=policy:rate=0.75,scale=0.5");
  EXPECT_EQ(policy_variation({.rate = 0.5}, PolicyCrossover::sbx_per_block, {{0, 2}, {2, 4}})
                .description(),
            "crossover=sbx-per-block:probability=0.9,eta=20,blocks=0-2 2-4;mutation=policy:"
            "rate=0.5,scale=0.5");
  EXPECT_EQ(VariationSettings{}.description(),
            "crossover=sbx:probability=0.9,eta=20;mutation=polynomial:probability=1/n,eta=20");
}

TEST(PolicyVariation, CrossoverNamesRoundTripAndUnknownNamesListTheKnownOnes) {
  for (const auto kind :
       {PolicyCrossover::none, PolicyCrossover::sbx, PolicyCrossover::sbx_per_block}) {
    EXPECT_EQ(policy_crossover_from_string(to_string(kind)), kind);
  }
  try {
    policy_crossover_from_string("uniform");
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "unknown policy crossover 'uniform'; expected one of: none, sbx, sbx-per-block");
  }
}

}  // namespace
}  // namespace moshape
