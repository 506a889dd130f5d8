#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "cli/cli_test_support.hpp"

namespace moshape::cli {
namespace {

using ::testing::HasSubstr;
using testing::run;

TEST(CliEntropy, ProxyEstimatePerSet) {
  // k = 1 on the line {0, 1, 3, 6}: nearest-other distances 1, 1, 2, 3.
  const auto result = run({"entropy", "-k", "1"}, "0\n1\n3\n6\n\n0\n5\n");
  ASSERT_EQ(result.status, 0) << result.err;
  const double expected = (2 * std::log(1 + 1e-12) + std::log(2 + 1e-12) + std::log(3 + 1e-12)) / 4;
  std::istringstream values(result.out);
  double first = 0, second = 0;
  values >> first >> second;
  EXPECT_NEAR(first, expected, 1e-15);
  EXPECT_NEAR(second, std::log(5 + 1e-12), 1e-15);
}

TEST(CliEntropy, TooFewSamplesGiveZero) {
  EXPECT_EQ(run({"entropy"}, "0 0\n1 1\n2 2\n").out, "0\n");  // N = 3 <= k = 5
}

TEST(CliEntropy, OneWarningNamesEverySetWithTooFewSamples) {
  const auto result = run({"entropy", "-k", "2"}, "0\n1\n\n0\n1\n3\n\n5\n");
  EXPECT_EQ(result.status, 0);
  EXPECT_EQ(result.err,
            "moshape entropy: warning: estimate 0 for <stdin> set 1 (line 1); <stdin> set 3 "
            "(line 8): no more than k = 2 samples\n");
  EXPECT_EQ(run({"entropy", "-k", "1"}, "0\n1\n").err, "");
}

TEST(CliEntropy, InputWithoutAnySetIsAnError) {
  const auto result = run({"entropy"}, "# nothing\n");
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(result.err,
            "moshape entropy: <stdin>: no point set (the input is empty or holds only blank lines "
            "and comments)\n");
}

TEST(CliEntropy, KlEstimatorDiffersFromProxy) {
  const std::string samples = "0\n1\n3\n6\n10\n15\n";
  const auto proxy = run({"entropy", "-k", "2"}, samples);
  const auto kl = run({"entropy", "-k", "2", "--estimator", "kl"}, samples);
  ASSERT_EQ(kl.status, 0) << kl.err;
  EXPECT_NE(proxy.out, kl.out);
}

// One form for every option, the text as typed, and the command's prefix once (the library's
// "entropy: " prefix made "moshape entropy: entropy: k = 0 ...").
TEST(CliEntropy, BadSettingsAreErrorsNamingTheField) {
  const auto k = run({"entropy", "-k", "0"}, "0\n");
  EXPECT_EQ(k.status, 1);
  EXPECT_EQ(k.err,
            "moshape entropy: --k = '0' is invalid; expected an integer in [1, 2147483647]\n");
  EXPECT_THAT(run({"entropy", "-k", "2.5"}, "0\n").err,
              HasSubstr("--k = '2.5' is invalid; expected an integer in [1, 2147483647]"));
  const auto estimator = run({"entropy", "--estimator", "fast"}, "0\n");
  EXPECT_EQ(estimator.status, 1);
  EXPECT_EQ(estimator.err,
            "moshape entropy: --estimator = 'fast' is invalid; expected one of: proxy, kl\n");
  EXPECT_EQ(run({"entropy", "--search", "octree"}, "0\n").err,
            "moshape entropy: --search = 'octree' is invalid; expected one of: auto, "
            "brute-force, kd-tree\n");
  EXPECT_EQ(run({"entropy", "--floor", "-1"}, "0\n").err,
            "moshape entropy: --floor = '-1' is invalid; expected a finite number >= 0\n");
  EXPECT_EQ(run({"entropy", "--floor", "inf"}, "0\n").err,
            "moshape entropy: --floor = 'inf' is invalid; expected a finite number\n");
}

TEST(CliEntropy, ANonFiniteSampleIsNamedBeforeAnyOutput) {
  // Set 1 is fine, set 2 (starting on line 4) holds a NaN: nothing is printed for set 1 either.
  const auto result = run({"entropy", "-k", "1"}, "0 0\n1 1\n\n0 0\n1 nan\n2 2\n");
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(result.out, "");
  EXPECT_EQ(result.err,
            "moshape entropy: <stdin>:4: sample 2 of the set starting here has coordinate 2 = "
            "nan; expected finite numbers\n");
}

TEST(CliEntropy, NonNumberNamesLine) {
  const auto result = run({"entropy"}, "1 2\n3 four\n");
  EXPECT_EQ(result.status, 1);
  EXPECT_THAT(result.err, HasSubstr("<stdin>:2: 'four' is not a number"));
}

TEST(CliEntropy, HelpDocumentsEveryOption) {
  const auto result = run({"entropy", "--help"});
  for (const char* option : {"-k", "--estimator", "--floor", "--search", "--time"}) {
    EXPECT_THAT(result.out, HasSubstr(option));
  }
}

}  // namespace
}  // namespace moshape::cli
