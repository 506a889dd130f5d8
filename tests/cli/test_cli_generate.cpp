#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include <moshape/core/pareto.hpp>
#include <moshape/core/point_set.hpp>

#include "cli/cli_test_support.hpp"

namespace moshape::cli {
namespace {

using testing::run;

TEST(CliGenerate, SphereSetsAreMutuallyNonDominatedAndReproducible) {
  const auto first = run({"generate", "-n", "200", "-m", "3", "--seed", "7", "--sets", "2"});
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_EQ(first.out, run({"generate", "-n", "200", "-m", "3", "--seed", "7", "--sets", "2"}).out);
  std::istringstream in(first.out);
  const auto sets = read_point_sets(in, "generated");
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].points.rows(), 200);
  EXPECT_EQ(non_dominated_indices(sets[0].points).size(), 200u);
  EXPECT_NE(sets[0].points, sets[1].points);
}

TEST(CliGenerate, BadArgumentsAreErrors) {
  EXPECT_EQ(run({"generate", "-n", "0"}).err,
            "moshape generate: --points = '0' is invalid; expected an integer >= 1\n");
  EXPECT_EQ(run({"generate", "-m", "two"}).err,
            "moshape generate: --dimension = 'two' is invalid; expected an integer >= 1\n");
  EXPECT_EQ(run({"generate", "--sets", "-1"}).err,
            "moshape generate: --sets = '-1' is invalid; expected an integer >= 1\n");
  EXPECT_EQ(run({"generate", "--seed", "-1"}).err,
            "moshape generate: --seed = '-1' is invalid; expected an integer in [0, "
            "18446744073709551615]\n");
  EXPECT_EQ(run({"generate", "--kind", "torus"}).err,
            "moshape generate: --kind = 'torus' is invalid; expected one of: sphere, gaussian, "
            "uniform\n");
}

}  // namespace
}  // namespace moshape::cli

namespace moshape::cli {
namespace {

TEST(CliGenerateMemory, SizesBeyondTheMachinesMemoryAreRefusedUpFront) {
  const auto overflow = testing::run({"generate", "-n", "100000000000", "-m", "100000000"});
  EXPECT_EQ(overflow.status, 1);
  EXPECT_EQ(overflow.out, "");
  EXPECT_THAT(overflow.err,
              ::testing::HasSubstr("--points 100000000000 x --dimension 100000000 x --sets 1 "
                                   "values need more than 2^64 bytes of memory"));
  // Fits in 64 bits, not in any machine this runs on (2^61 bytes).
  const auto huge = testing::run({"generate", "-n", "268435456", "-m", "1073741824"});
  EXPECT_THAT(huge.err, ::testing::HasSubstr("MiB of memory, more than this machine's"));
}

}  // namespace
}  // namespace moshape::cli
