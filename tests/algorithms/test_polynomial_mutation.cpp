#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <moshape/algorithms/variation.hpp>
#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

TEST(PolynomialMutation, DefaultRateIsOneOverN) {
  const PolynomialMutation mutation;
  EXPECT_EQ(mutation.description(), "polynomial:probability=1/n,eta=20");
  Engine engine = make_engine(2);
  const Bounds box{Vector::Zero(20), Vector::Ones(20)};
  std::size_t mutated = 0;
  const int trials = 20000;
  for (int trial = 0; trial < trials; ++trial) {
    Vector x = Vector::Constant(20, 0.5);
    mutation.mutate(x, box, engine);
    mutated += static_cast<std::size_t>((x.array() != 0.5).count());
  }
  // Expected 1 mutated variable per genome; binomial sd of the mean ~0.007.
  EXPECT_NEAR(static_cast<double>(mutated) / trials, 1.0, 0.03);
}

TEST(PolynomialMutation, RateMatchesAnExplicitProbability) {
  const PolynomialMutation mutation({.probability = 0.3});
  Engine engine = make_engine(3);
  const Bounds box{Vector::Zero(10), Vector::Ones(10)};
  std::size_t mutated = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    Vector x = Vector::Constant(10, 0.25);
    mutation.mutate(x, box, engine);
    mutated += static_cast<std::size_t>((x.array() != 0.25).count());
  }
  EXPECT_NEAR(static_cast<double>(mutated) / 100000.0, 0.3, 0.01);
}

TEST(PolynomialMutation, StaysInBoundsAtTheBoundsAndIsCentredInside) {
  const PolynomialMutation mutation({.probability = 1.0, .eta = 1.0});
  Engine engine = make_engine(4);
  const Bounds box{Vector::Constant(3, -2.0), Vector::Constant(3, 3.0)};
  double shift = 0.0;
  for (int trial = 0; trial < 20000; ++trial) {
    Vector x(3);
    x << -2.0, 3.0, 0.5;
    mutation.mutate(x, box, engine);
    EXPECT_TRUE((x.array() >= -2.0).all() && (x.array() <= 3.0).all());
    shift += x[2] - 0.5;
  }
  // At the centre of the box the perturbation is symmetric.
  EXPECT_NEAR(shift / 20000.0, 0.0, 0.03);
}

TEST(PolynomialMutation, FixedVariablesAreLeftAlone) {
  const PolynomialMutation mutation({.probability = 1.0});
  Engine engine = make_engine(5);
  Vector x = Vector::Constant(2, 0.7);
  mutation.mutate(x, {Vector::Constant(2, 0.7), Vector::Constant(2, 0.7)}, engine);
  EXPECT_EQ(x, Vector::Constant(2, 0.7));
}

TEST(PolynomialMutation, InvalidSettingsNameFieldValueAndRule) {
  EXPECT_EQ((PolynomialMutationSettings{.probability = 2.0}).validation_error(),
            "polynomial mutation: probability = 2 is invalid; expected a value in [0, 1] (or "
            "unset for 1/n)");
  EXPECT_EQ((PolynomialMutationSettings{.eta = -3.0}).validation_error(),
            "polynomial mutation: eta = -3 is invalid; expected a finite value >= 0");
  EXPECT_THROW(PolynomialMutation({.eta = -3.0}), InvalidArgument);
}

}  // namespace
}  // namespace moshape
