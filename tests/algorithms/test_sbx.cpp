#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include <moshape/algorithms/variation.hpp>
#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

Bounds unit_box(Eigen::Index n) {
  return {Vector::Zero(n), Vector::Ones(n)};
}

TEST(Sbx, DefaultsAreDebs) {
  const SbxCrossover sbx;
  EXPECT_EQ(sbx.settings().probability, 0.9);
  EXPECT_EQ(sbx.settings().eta, 20.0);
  EXPECT_EQ(sbx.description(), "sbx:probability=0.9,eta=20");
}

TEST(Sbx, ChildrenStayInBoundsEvenNearThem) {
  Engine engine = make_engine(1);
  const Bounds box = unit_box(10);
  for (int trial = 0; trial < 2000; ++trial) {
    Vector a = Vector::Zero(10);
    Vector b = Vector::Ones(10);
    for (Eigen::Index i = 0; i < 10; ++i) {
      a[i] = uniform01(engine) * 1e-3;  // hugging the lower bound
      b[i] = 1.0 - uniform01(engine) * 1e-3;
    }
    SbxCrossover({.probability = 1.0, .eta = 0.5}).cross(a, b, box, engine);
    EXPECT_TRUE((a.array() >= 0.0).all() && (a.array() <= 1.0).all());
    EXPECT_TRUE((b.array() >= 0.0).all() && (b.array() <= 1.0).all());
  }
}

TEST(Sbx, ChildrenAreSymmetricAroundTheParentsAndSpreadShrinksWithEta) {
  // Far from the bounds, bounded SBX is nearly symmetric: the children's mean is the
  // parents' mean, and their spread |c2 - c1| / |p2 - p1| has mean ~1 and falls with eta.
  const Bounds box{Vector::Constant(1, -100.0), Vector::Constant(1, 100.0)};
  const auto spread_stats = [&](double eta) {
    Engine engine = make_engine(7);
    const SbxCrossover sbx({.probability = 1.0, .eta = eta});
    double mean_offset = 0.0;
    double mean_deviation = 0.0;  // mean |beta - 1|
    int changed = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      Vector a = Vector::Constant(1, -0.5);
      Vector b = Vector::Constant(1, 0.5);
      sbx.cross(a, b, box, engine);
      if (a[0] == -0.5 && b[0] == 0.5) continue;  // the variable was not chosen (p = 1/2)
      ++changed;
      mean_offset += 0.5 * (a[0] + b[0]);
      mean_deviation += std::abs(std::abs(b[0] - a[0]) - 1.0);
    }
    EXPECT_NEAR(changed / 20000.0, 0.5, 0.02);
    EXPECT_NEAR(mean_offset / changed, 0.0, 1e-3);
    return mean_deviation / changed;
  };
  const double wide = spread_stats(2.0);
  const double narrow = spread_stats(20.0);
  EXPECT_GT(wide, 2.0 * narrow);
  // For eta = 20, E|beta - 1| = about 0.047 (integral of the SBX spread density).
  EXPECT_NEAR(narrow, 0.047, 0.006);
}

TEST(Sbx, ProbabilityZeroNeverChangesAnything) {
  Engine engine = make_engine(3);
  Vector a = Vector::Constant(5, 0.2);
  Vector b = Vector::Constant(5, 0.8);
  for (int trial = 0; trial < 100; ++trial) {
    SbxCrossover({.probability = 0.0}).cross(a, b, unit_box(5), engine);
  }
  EXPECT_EQ(a, Vector::Constant(5, 0.2));
  EXPECT_EQ(b, Vector::Constant(5, 0.8));
}

TEST(Sbx, SameEngineStateSameChildren) {
  Engine first = make_engine(11);
  Engine second = make_engine(11);
  Vector a1 = Vector::LinSpaced(6, 0.0, 1.0), b1 = Vector::LinSpaced(6, 1.0, 0.0);
  Vector a2 = a1, b2 = b1;
  SbxCrossover().cross(a1, b1, unit_box(6), first);
  SbxCrossover().cross(a2, b2, unit_box(6), second);
  EXPECT_EQ(a1, a2);
  EXPECT_EQ(b1, b2);
}

TEST(Sbx, InvalidSettingsNameFieldValueAndRule) {
  EXPECT_EQ((SbxSettings{.probability = 1.5}).validation_error(),
            "sbx: probability = 1.5 is invalid; expected a value in [0, 1]");
  EXPECT_EQ((SbxSettings{.eta = -1.0}).validation_error(),
            "sbx: eta = -1 is invalid; expected a finite value >= 0");
  EXPECT_EQ(SbxSettings{}.validation_error(), "");
  EXPECT_THROW(SbxCrossover({.probability = -0.1}), InvalidArgument);
}

TEST(BlockSbx, CrossesBlocksIndependentlyAndLeavesOtherIndicesAlone) {
  Engine engine = make_engine(5);
  const BlockSbxCrossover crossover({{0, 3}, {5, 8}}, {.probability = 1.0});
  EXPECT_EQ(crossover.description(), "sbx-per-block:probability=1,eta=20,blocks=0-3 5-8");
  int changed_outside = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Vector a = Vector::Constant(10, 0.2);
    Vector b = Vector::Constant(10, 0.8);
    crossover.cross(a, b, unit_box(10), engine);
    changed_outside += (a[3] != 0.2) + (a[4] != 0.2) + (a[8] != 0.2) + (a[9] != 0.2);
  }
  EXPECT_EQ(changed_outside, 0);
}

TEST(BlockSbx, BadBlocksAreRejectedWithTheirIndex) {
  try {
    BlockSbxCrossover({{0, 4}, {3, 6}});
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "sbx-per-block: block 1 = [3, 6) is invalid; expected blocks ascending and "
                 "disjoint");
  }
  try {
    BlockSbxCrossover({{2, 2}});
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(), "sbx-per-block: block 0 = [2, 2) is invalid; expected begin < end");
  }
  Engine engine = make_engine(1);
  Vector a = Vector::Zero(4), b = Vector::Ones(4);
  try {
    BlockSbxCrossover({{0, 5}}).cross(a, b, unit_box(4), engine);
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(), "sbx-per-block: block [0, 5) exceeds the genome's 4 variables");
  }
}

}  // namespace
}  // namespace moshape
