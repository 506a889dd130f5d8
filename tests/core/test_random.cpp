#include <moshape/core/random.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

TEST(Random, SameSeedAndStreamGiveTheSameSequence) {
  Engine a = make_engine(42, 7);
  Engine b = make_engine(42, 7);
  for (int i = 0; i < 100; ++i)
    EXPECT_EQ(a(), b());
}

TEST(Random, DistinctStreamsAndSeedsDiffer) {
  EXPECT_NE(make_engine(1, 0)(), make_engine(1, 1)());
  EXPECT_NE(make_engine(1, 0)(), make_engine(2, 0)());
  // Neighbouring (seed, stream) pairs must not alias each other.
  EXPECT_NE(make_engine(1, 2)(), make_engine(2, 1)());
}

TEST(Random, Uniform01StaysInRangeWithMeanOneHalf) {
  Engine engine = make_engine(3);
  double sum = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(engine);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  // Standard error of the mean is 1/sqrt(12 n) ~ 6.5e-4; allow 5 standard errors.
  EXPECT_NEAR(sum / n, 0.5, 5 * 6.5e-4);
}

TEST(Random, StandardNormalHasUnitVariance) {
  Engine engine = make_engine(4);
  double sum = 0.0;
  double squares = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = standard_normal(engine);
    sum += z;
    squares += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.012);      // 5 standard errors
  EXPECT_NEAR(squares / n, 1.0, 0.016);  // sd of z^2 is sqrt(2)
}

TEST(Random, UniformIndexCoversEveryValueEvenly) {
  Engine engine = make_engine(5);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i)
    ++counts[uniform_index(engine, 7)];
  for (int c : counts)
    EXPECT_NEAR(c, 10000, 500);
}

TEST(Random, UniformIndexOfZeroIsAnError) {
  Engine engine = make_engine(6);
  EXPECT_THAT([&] { uniform_index(engine, 0); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("n must be positive")));
}

}  // namespace
}  // namespace moshape

namespace moshape {
namespace {

static_assert(std::uniform_random_bit_generator<Engine>);

TEST(Random, EngineCopiesContinueIdentically) {
  Engine a = make_engine(8);
  a();
  Engine b = a;
  EXPECT_EQ(a, b);
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(a(), b());
}

TEST(Random, EngineBitsAreBalanced) {
  // Each of the 64 output bits is set about half the time.
  Engine engine = make_engine(9);
  std::vector<int> ones(64, 0);
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t x = engine();
    for (int b = 0; b < 64; ++b)
      ones[b] += static_cast<int>((x >> b) & 1u);
  }
  for (int count : ones)
    EXPECT_NEAR(count, n / 2, 5 * 71);  // sd = sqrt(n)/2 ~ 71
}

}  // namespace
// Lane l of the side-by-side engines is exactly the single engine seeded with the parent's
// l-th draw, whatever the count asked for at a time.
TEST(Random, SideBySideStreamsEqualSingleEnginesSeededFromTheParent) {
  moshape::Engine parent = moshape::make_engine(17);
  moshape::Engine copy = parent;
  moshape::Xoshiro256ppLanes lanes(parent);
  constexpr std::size_t L = moshape::Xoshiro256ppLanes::lanes;
  std::vector<moshape::Engine> singles;
  for (std::size_t l = 0; l < L; ++l)
    singles.emplace_back(copy());
  std::vector<std::uint64_t> out(5 * L);
  lanes.generate(out.data(), 2 * L);
  lanes.generate(out.data() + 2 * L, 3 * L);
  for (std::size_t i = 0; i < 5; ++i)
    for (std::size_t l = 0; l < L; ++l)
      EXPECT_EQ(out[i * L + l], singles[l]()) << "draw " << i << " lane " << l;
  EXPECT_EQ(parent, copy);  // the parent advanced by exactly one draw per lane
  std::vector<std::uint64_t> partial(3);
  lanes.generate(partial.data(), 3);  // a partial group is cut short
  EXPECT_EQ(partial[2], singles[2]());
}

}  // namespace moshape
