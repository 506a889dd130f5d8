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
  EXPECT_THAT(run({"generate", "-n", "0"}).err,
              ::testing::HasSubstr("--points = 0 is invalid; expected >= 1"));
  EXPECT_THAT(run({"generate", "--seed", "-1"}).err,
              ::testing::HasSubstr(
                  "--seed = '-1' is invalid; expected an integer in [0, 18446744073709551615]"));
  EXPECT_THAT(run({"generate", "--kind", "torus"}).err,
              ::testing::HasSubstr("'torus' is not one of: sphere, gaussian, uniform"));
}

}  // namespace
}  // namespace moshape::cli
