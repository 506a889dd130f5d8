// Statistics of the report against published or independently computed values. Sources:
//  [R-doc]  the examples of R's ?wilcox.test and ?friedman.test (data from Hollander and Wolfe,
//           "Nonparametric Statistical Methods", 1973, pp. 29, 69, 140), whose printed results
//           are reproduced here;
//  [scipy]  SciPy 1.10.1 (Debian 12 python3-scipy), run once by hand: mannwhitneyu(method=
//           "exact" | "asymptotic", use_continuity=True), wilcoxon(zero_method="wilcox",
//           correction=True, method="exact" | "approx"), friedmanchisquare, numpy mean/std;
//           these follow R's corrections formula for formula;
//  [hand]   worked by hand in the comment beside the test.
#include <moshape/statistics/statistics.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

template <class F>
std::string message_of(F&& call) {
  try {
    call();
  } catch (const InvalidArgument& error) {
    return error.what();
  }
  return "(no exception)";
}

TEST(Describe, MeanDeviationAndErrorOfEightValues) {
  // [scipy] numpy mean, std(ddof=1), std/sqrt(n), median; [hand] IQR: halves 1,1,2,3 and
  // 4,5,6,9 have medians 1.5 and 5.5.
  const std::vector<double> v = {3, 1, 4, 1, 5, 9, 2, 6};
  const DescriptiveStatistics d = describe(v);
  EXPECT_EQ(d.n, 8u);
  EXPECT_DOUBLE_EQ(d.mean, 3.875);
  EXPECT_NEAR(d.standard_deviation, 2.748376143938713, 1e-14);
  EXPECT_NEAR(d.standard_error, 0.9716977043151993, 1e-14);
  EXPECT_DOUBLE_EQ(d.median, 3.5);
  EXPECT_DOUBLE_EQ(d.q1, 1.5);
  EXPECT_DOUBLE_EQ(d.q3, 5.5);
  EXPECT_DOUBLE_EQ(d.iqr, 4.0);
  EXPECT_DOUBLE_EQ(d.minimum, 1.0);
  EXPECT_DOUBLE_EQ(d.maximum, 9.0);
}

TEST(Describe, OddSampleLeavesTheMedianOutOfBothHalves) {
  // [hand] 1 3 | 5 | 7 9: quartiles 2 and 8.
  const DescriptiveStatistics d = describe(std::vector<double>{7, 1, 3, 5, 9});
  EXPECT_DOUBLE_EQ(d.median, 5.0);
  EXPECT_DOUBLE_EQ(d.q1, 2.0);
  EXPECT_DOUBLE_EQ(d.q3, 8.0);
  EXPECT_DOUBLE_EQ(d.iqr, 6.0);
}

TEST(Describe, QuartilesAreThoseOfBoostsInterquartileRange) {
  // [hand] 1 2 3 | 4 5 6: quartiles 2 and 5; 1 2 3 | 4 | 5 6 7: 2 and 6.
  const DescriptiveStatistics six = describe(std::vector<double>{6, 5, 4, 3, 2, 1});
  EXPECT_DOUBLE_EQ(six.q1, 2.0);
  EXPECT_DOUBLE_EQ(six.q3, 5.0);
  EXPECT_DOUBLE_EQ(six.iqr, 3.0);
  const DescriptiveStatistics seven = describe(std::vector<double>{7, 6, 5, 4, 3, 2, 1});
  EXPECT_DOUBLE_EQ(seven.q1, 2.0);
  EXPECT_DOUBLE_EQ(seven.q3, 6.0);
  EXPECT_DOUBLE_EQ(seven.iqr, 4.0);
}

TEST(Describe, OneAndTwoValues) {
  const DescriptiveStatistics one = describe(std::vector<double>{2.5});
  EXPECT_EQ(one.n, 1u);
  EXPECT_DOUBLE_EQ(one.mean, 2.5);
  EXPECT_TRUE(std::isnan(one.standard_deviation));
  EXPECT_TRUE(std::isnan(one.standard_error));
  EXPECT_DOUBLE_EQ(one.iqr, 0.0);
  EXPECT_DOUBLE_EQ(one.q1, 2.5);
  EXPECT_DOUBLE_EQ(one.q3, 2.5);
  const DescriptiveStatistics two = describe(std::vector<double>{4, 1});
  EXPECT_DOUBLE_EQ(two.median, 2.5);
  EXPECT_DOUBLE_EQ(two.iqr, 3.0);
  EXPECT_DOUBLE_EQ(two.q1, 1.0);
  EXPECT_DOUBLE_EQ(two.q3, 4.0);
  EXPECT_DOUBLE_EQ(two.standard_deviation, std::sqrt(4.5));
}

TEST(Describe, RefusesEmptyAndNonFiniteSamples) {
  EXPECT_EQ(message_of([] { describe(std::vector<double>{}); }),
            "describe: size of values = 0 is invalid; expected at least 1 value");
  EXPECT_EQ(message_of([] {
              describe(std::vector<double>{1, nan});
            }),
            "describe: values[1] = nan is invalid; expected a finite number");
}

TEST(MannWhitney, ExactDistributionWithoutTies) {
  // [R-doc] wilcox.test(x, y, alternative = "g"): W = 35, p-value = 0.1272; two-sided [scipy]
  // 0.2544122544122544.
  const std::vector<double> x = {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y = {1.15, 0.88, 0.90, 0.74, 1.21};
  const TestResult r = mann_whitney_u(x, y);
  EXPECT_DOUBLE_EQ(r.statistic, 35.0);
  EXPECT_NEAR(r.p_value, 0.2544122544122544, 1e-13);
  EXPECT_EQ(r.method, "Mann-Whitney U, two-sided, exact distribution");
  // Swapping the samples gives U' = mn - U and the same p-value.
  const TestResult swapped = mann_whitney_u(y, x);
  EXPECT_DOUBLE_EQ(swapped.statistic, 15.0);
  EXPECT_NEAR(swapped.p_value, r.p_value, 1e-13);
}

TEST(MannWhitney, SmallestSamplesExactly) {
  // [hand] x = {2}, y = {1}: U = 1 of the 2 equally likely arrangements; P(U >= 1) = 1/2,
  // doubled: 1. x = {3, 4}, y = {1, 2}: U = 4, P(U >= 4) = 1/C(4,2) = 1/6, doubled: 1/3.
  EXPECT_DOUBLE_EQ(mann_whitney_u(std::vector<double>{2}, std::vector<double>{1}).p_value, 1.0);
  const TestResult r = mann_whitney_u(std::vector<double>{3, 4}, std::vector<double>{1, 2});
  EXPECT_DOUBLE_EQ(r.statistic, 4.0);
  EXPECT_NEAR(r.p_value, 1.0 / 3.0, 1e-15);
}

TEST(MannWhitney, ExactTailOfLargerSamples) {
  // [scipy] mannwhitneyu(method="exact"), x = 31, 33, ..., 109 (40 values), y = 2, 4, ..., 90
  // (45 values): U = 1335, p = 9.087519939909859e-05; the counts' tail keeps its precision.
  std::vector<double> x, y;
  for (int i = 0; i < 40; ++i)
    x.push_back(31 + 2 * i);
  for (int i = 1; i <= 45; ++i)
    y.push_back(2 * i);
  const TestResult r = mann_whitney_u(x, y);
  EXPECT_DOUBLE_EQ(r.statistic, 1335.0);
  EXPECT_NEAR(r.p_value / 9.087519939909859e-05, 1.0, 1e-10);
  EXPECT_EQ(r.method, "Mann-Whitney U, two-sided, exact distribution");
}

TEST(MannWhitney, NormalApproximationWithTies) {
  // [scipy] mannwhitneyu(method="asymptotic", use_continuity=True): U = 18.5, p = 0.29150936...
  const std::vector<double> x = {1, 2, 2, 3, 4, 5, 5, 5};
  const std::vector<double> y = {2, 3, 3, 4, 6, 6, 7};
  const TestResult r = mann_whitney_u(x, y);
  EXPECT_DOUBLE_EQ(r.statistic, 18.5);
  EXPECT_NEAR(r.p_value, 0.2915093621897107, 1e-12);
  EXPECT_EQ(r.method,
            "Mann-Whitney U, two-sided, normal approximation with tie and continuity corrections "
            "(tied values)");
}

TEST(MannWhitney, NormalApproximationForFiftyOrMoreValues) {
  // [scipy] 55 and 52 distinct values (numpy default_rng(3) normals rounded to 6 digits):
  // U = 1204, asymptotic p with continuity correction = 0.1598616623570508.
  const std::vector<double> x = {
      2.040919,  -2.555665, 0.418099,  -0.56777,  -0.452649, -0.215597, -2.019986, -0.231932,
      -0.865213, 3.323,     0.225787,  -0.352631, -0.281287, -0.668046, -1.055151, -0.390801,
      0.481945,  -0.238554, 0.957759,  -0.199802, 0.02426,   1.545821,  0.545106,  -0.505229,
      -0.182839, 0.540525,  1.935088,  -0.26962,  -0.243559, 1.002314,  -0.88646,  -0.29172,
      0.882539,  0.58035,   0.091517,  0.670104,  -2.828162, 1.021307,  -0.959645, -1.66862,
      0.276446,  0.700545,  -0.444767, -1.076406, 0.026125,  -0.052747, 1.405598,  0.747408,
      0.193816,  1.111633,  -0.205523, -0.9259,   0.584058,  0.582538,  -0.214829};
  const std::vector<double> y = {
      -0.382809, 0.629154,  -2.093894, 1.090125, 0.891368,  -1.238857, 0.461354,  -0.5641,
      1.157221,  -1.634167, -0.514495, 1.10958,  1.556401,  -1.758005, -0.09804,  0.72802,
      -0.209216, 1.99064,   -0.791227, 0.754532, -0.648406, 1.805963,  0.378349,  0.027749,
      -1.318185, 2.081826,  1.152779,  1.153564, 1.537881,  0.749227,  -0.239247, -0.400241,
      -0.4002,   1.770072,  -1.060381, -0.19637, 0.078756,  0.624619,  0.975349,  -0.849097,
      -1.330013, 0.395586,  1.613564,  1.157058, 0.615651,  0.082844,  0.693234,  0.156665,
      1.217207,  -0.394447, 0.53424,   0.28922};
  const TestResult r = mann_whitney_u(x, y);
  EXPECT_DOUBLE_EQ(r.statistic, 1204.0);
  EXPECT_NEAR(r.p_value, 0.1598616623570508, 1e-12);
  EXPECT_EQ(r.method,
            "Mann-Whitney U, two-sided, normal approximation with tie and continuity corrections "
            "(a sample of 50 or more)");
}

TEST(MannWhitney, AllValuesTiedGivesOne) {
  const TestResult r = mann_whitney_u(std::vector<double>{1, 1}, std::vector<double>{1, 1, 1});
  EXPECT_DOUBLE_EQ(r.statistic, 3.0);
  EXPECT_DOUBLE_EQ(r.p_value, 1.0);
}

TEST(MannWhitney, RefusesAnEmptySample) {
  EXPECT_EQ(message_of([] { mann_whitney_u(std::vector<double>{1}, std::vector<double>{}); }),
            "mann_whitney_u: size of y = 0 is invalid; expected at least 1 value");
}

TEST(Wilcoxon, ExactDistributionOfPairedDifferences) {
  // [R-doc] wilcox.test(x, y, paired = TRUE, alternative = "greater"): V = 40, p = 0.01953;
  // two-sided [scipy] 0.0390625 (= 20/512).
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const TestResult r = wilcoxon_signed_rank(x, y);
  EXPECT_DOUBLE_EQ(r.statistic, 40.0);
  EXPECT_EQ(r.n, 9u);
  EXPECT_DOUBLE_EQ(r.p_value, 20.0 / 512.0);
  EXPECT_EQ(r.method,
            "Wilcoxon signed-rank, two-sided, zero differences dropped, exact distribution");
}

TEST(Wilcoxon, NormalApproximationWithTiesAndZeros) {
  // Differences 2 0 3 2 -2 3 1 2 0 3: two zeros dropped, n = 8; ranks of |d|: 1 -> 1,
  // 2 -> 3.5 (four), 3 -> 7 (three); V = 36 - 3.5 = 32.5. [hand] z = (32.5 - 18 - 0.5) /
  // sqrt(8*9*17/24 - (60 + 24)/48); [scipy] wilcoxon(approx, correction): p = 0.046051889479114.
  const std::vector<double> x = {5, 3, 4, 6, 2, 8, 7, 7, 1, 9};
  const std::vector<double> y = {3, 3, 1, 4, 4, 5, 6, 5, 1, 6};
  const TestResult r = wilcoxon_signed_rank(x, y);
  EXPECT_DOUBLE_EQ(r.statistic, 32.5);
  EXPECT_EQ(r.n, 8u);
  EXPECT_NEAR(r.p_value, 0.046051889479114025, 1e-12);
  EXPECT_EQ(r.method,
            "Wilcoxon signed-rank, two-sided, zero differences dropped, normal approximation with "
            "tie and continuity corrections (tied differences, zero differences)");
}

TEST(Wilcoxon, EveryDifferenceZero) {
  const TestResult r = wilcoxon_signed_rank(std::vector<double>{1, 2}, std::vector<double>{1, 2});
  EXPECT_EQ(r.n, 0u);
  EXPECT_DOUBLE_EQ(r.p_value, 1.0);
  EXPECT_EQ(r.method,
            "Wilcoxon signed-rank, two-sided, zero differences dropped, every difference zero");
}

TEST(Wilcoxon, RefusesUnpairedSamples) {
  EXPECT_EQ(
      message_of([] {
        wilcoxon_signed_rank(std::vector<double>{1, 2}, std::vector<double>{1});
      }),
      "wilcoxon_signed_rank: size of y = 1 is invalid; expected the size of x (2): the samples "
      "are paired");
}

TEST(Friedman, RoundingTimes) {
  // [R-doc] friedman.test(RoundingTimes): Friedman chi-squared = 11.143, df = 2,
  // p-value = 0.003805; [scipy] friedmanchisquare: 11.142857142857132, 0.003805040775511383.
  const std::vector<std::vector<double>> blocks = {
      {5.40, 5.50, 5.55}, {5.85, 5.70, 5.75}, {5.20, 5.60, 5.50}, {5.55, 5.50, 5.40},
      {5.90, 5.85, 5.70}, {5.45, 5.55, 5.60}, {5.40, 5.40, 5.35}, {5.45, 5.50, 5.35},
      {5.25, 5.15, 5.00}, {5.85, 5.80, 5.70}, {5.25, 5.20, 5.10}, {5.65, 5.55, 5.45},
      {5.60, 5.35, 5.45}, {5.05, 5.00, 4.95}, {5.50, 5.50, 5.40}, {5.45, 5.55, 5.50},
      {5.55, 5.55, 5.35}, {5.45, 5.50, 5.55}, {5.50, 5.45, 5.25}, {5.65, 5.60, 5.40},
      {5.70, 5.65, 5.55}, {6.30, 6.30, 6.25}};
  const TestResult r = friedman_test(blocks);
  EXPECT_NEAR(r.statistic, 11.142857142857132, 1e-12);
  EXPECT_NEAR(r.p_value, 0.003805040775511383, 1e-14);
  EXPECT_EQ(r.n, 22u);
  EXPECT_EQ(r.method,
            "Friedman rank sum, chi-square approximation with 2 degrees of freedom, tie corrected");
}

TEST(Friedman, WhollyTiedBlocksAndBadShapes) {
  EXPECT_DOUBLE_EQ(friedman_test({{1, 1}, {2, 2}}).p_value, 1.0);
  EXPECT_EQ(message_of([] {
              friedman_test({{1, 2}, {1}});
            }),
            "friedman_test: size of block 1 = 1 is invalid; expected 2, the size of block 0");
  EXPECT_EQ(message_of([] { friedman_test({{1}}); }),
            "friedman_test: number of treatments = 1 is invalid; expected at least 2");
}

TEST(VarghaDelaney, CountsTiesAsHalf) {
  // [hand] 3 vs {1, 2, 3}: 1 + 1 + 0.5; 4 vs {1, 2, 3}: 3; 5.5 / 6.
  const double a = vargha_delaney_a12(std::vector<double>{3, 4}, std::vector<double>{1, 2, 3});
  EXPECT_DOUBLE_EQ(a, 5.5 / 6.0);
  EXPECT_EQ(a12_magnitude(a), "large");
  // [hand] 1 vs {2, 2}: 0; 2: 0.5 + 0.5; 3: 2; 3 / 6.
  EXPECT_DOUBLE_EQ(vargha_delaney_a12(std::vector<double>{1, 2, 3}, std::vector<double>{2, 2}),
                   0.5);
}

TEST(VarghaDelaney, MagnitudeThresholdsAreSymmetric) {
  EXPECT_EQ(a12_magnitude(0.5), "negligible");
  EXPECT_EQ(a12_magnitude(0.559), "negligible");
  EXPECT_EQ(a12_magnitude(0.56), "small");
  EXPECT_EQ(a12_magnitude(0.36), "medium");  // max(0.36, 0.64) = 0.64
  EXPECT_EQ(a12_magnitude(0.70), "medium");
  EXPECT_EQ(a12_magnitude(0.29), "large");
}

TEST(Holm, StepDownWithMonotonicity) {
  // [hand] sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1: 0.02, 0.03, 0.06, 0.04 -> running
  // maximum 0.02, 0.03, 0.06, 0.06 (R: p.adjust(c(0.01, 0.04, 0.03, 0.005), "holm")).
  const std::vector<double> adjusted = holm_adjust(std::vector<double>{0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_NEAR(adjusted[0], 0.03, 1e-15);
  EXPECT_NEAR(adjusted[1], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[2], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[3], 0.02, 1e-15);
}

TEST(Holm, NanDoesNotCountAndLargeValuesCapAtOne) {
  const std::vector<double> adjusted = holm_adjust(std::vector<double>{0.02, nan, 0.7});
  EXPECT_NEAR(adjusted[0], 0.04, 1e-15);
  EXPECT_TRUE(std::isnan(adjusted[1]));
  EXPECT_DOUBLE_EQ(adjusted[2], 0.7);
  EXPECT_DOUBLE_EQ(holm_adjust(std::vector<double>{0.6, 0.9})[0], 1.0);
  EXPECT_EQ(message_of([] { holm_adjust(std::vector<double>{1.5}); }),
            "holm_adjust: p_values[0] = 1.5 is invalid; expected a probability in [0, 1]");
}

// Demsar (2006), Table 5: q_alpha of the Nemenyi test for k = 2..10 at alpha 0.05 and 0.10. The
// table divides studentized-range quantiles printed to 3 decimals by sqrt(2) and rounds again,
// so its entries are within 1e-3 of the true values (k = 7: 4.170 / sqrt(2) = 2.9486 -> 2.949;
// computed 2.94832).
TEST(Nemenyi, QuantilesEqualDemsarsTable) {
  const double q05[] = {1.960, 2.343, 2.569, 2.728, 2.850, 2.949, 3.031, 3.102, 3.164};
  const double q10[] = {1.645, 2.052, 2.291, 2.459, 2.589, 2.693, 2.780, 2.855, 2.920};
  for (std::size_t k = 2; k <= 10; ++k) {
    EXPECT_NEAR(nemenyi_q(0.05, k), q05[k - 2], 1e-3) << k;
    EXPECT_NEAR(nemenyi_q(0.10, k), q10[k - 2], 1e-3) << k;
  }
  // k = 2 is the two-sided normal quantile exactly.
  EXPECT_NEAR(nemenyi_q(0.05, 2), 1.959964, 1e-6);
}

// Demsar's worked example (section 3.2.2): four variants of C4.5 on 14 data sets with mean ranks
// 3.143, 2.000, 2.893 and 1.964: CD = 1.25 at 0.05, 1.12 at 0.10, so C4.5 (3.143) differs from
// the two "+m" variants at 0.10 but not at 0.05, and no other pair differs.
TEST(Nemenyi, DemsarsWorkedExample) {
  EXPECT_NEAR(nemenyi_q(0.05, 4) * std::sqrt(4.0 * 5.0 / (6.0 * 14.0)), 1.25, 5e-3);
  EXPECT_NEAR(nemenyi_q(0.10, 4) * std::sqrt(4.0 * 5.0 / (6.0 * 14.0)), 1.12, 5e-3);
  for (double difference : {3.143 - 2.000, 3.143 - 1.964}) {
    EXPECT_GT(nemenyi_p(difference, 4, 14), 0.05) << difference;
    EXPECT_LT(nemenyi_p(difference, 4, 14), 0.10) << difference;
  }
  EXPECT_GT(nemenyi_p(2.893 - 1.964, 4, 14), 0.10);
  // At the critical difference the p-value is alpha.
  const double cd = nemenyi_q(0.05, 4) * std::sqrt(4.0 * 5.0 / (6.0 * 14.0));
  EXPECT_NEAR(nemenyi_p(cd, 4, 14), 0.05, 1e-9);
}

TEST(Nemenyi, RanksTheLargestFirstAndComparesEveryPair) {
  // Treatment 0 is largest in every block, 2 smallest; 1 and 3 swap places.
  const std::vector<std::vector<double>> blocks = {{9, 5, 1, 4}, {8, 4, 0, 5}, {9, 6, 2, 3},
                                                   {7, 3, 1, 4}, {9, 5, 0, 6}, {8, 5, 1, 2}};
  const NemenyiOutcome outcome = nemenyi_test(blocks);
  ASSERT_EQ(outcome.mean_ranks.size(), 4u);
  EXPECT_DOUBLE_EQ(outcome.mean_ranks[0], 1.0);
  EXPECT_DOUBLE_EQ(outcome.mean_ranks[2], 4.0);
  EXPECT_NEAR(outcome.mean_ranks[1] + outcome.mean_ranks[3], 5.0, 1e-12);
  EXPECT_EQ(outcome.blocks, 6u);
  EXPECT_NEAR(outcome.critical_difference, nemenyi_q(0.05, 4) * std::sqrt(20.0 / 36.0), 1e-12);
  EXPECT_DOUBLE_EQ(outcome.p_values[0][0], 1.0);
  EXPECT_DOUBLE_EQ(outcome.p_values[0][2], outcome.p_values[2][0]);
  EXPECT_LT(outcome.p_values[0][2], 0.05);  // rank difference 3 > CD 1.91
  EXPECT_GT(outcome.p_values[1][3], 0.5);   // ranks 2.5 apart by 0 on average
  EXPECT_THROW(nemenyi_test({{1.0}}), InvalidArgument);
  try {
    nemenyi_test({{1.0, 2.0}, {1.0}});
    ADD_FAILURE() << "a short block was accepted";
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "nemenyi_test: size of block 1 = 1 is invalid; expected 2, the size of block 0");
  }
  EXPECT_THROW(nemenyi_q(0.0, 4), InvalidArgument);
  EXPECT_THROW(nemenyi_q(0.05, 1), InvalidArgument);
}

TEST(SmallestP, WhatEachTestCanReach) {
  EXPECT_DOUBLE_EQ(smallest_mann_whitney_p(1, 2), 2.0 / 3.0);  // C(3, 1) = 3 orderings
  EXPECT_DOUBLE_EQ(smallest_mann_whitney_p(3, 3), 0.1);        // C(6, 3) = 20
  EXPECT_DOUBLE_EQ(smallest_mann_whitney_p(0, 3), 1.0);
  EXPECT_DOUBLE_EQ(smallest_wilcoxon_p(1), 1.0);
  EXPECT_DOUBLE_EQ(smallest_wilcoxon_p(5), 0.0625);
  // The exact tests reach their smallest p on perfectly separated samples.
  EXPECT_DOUBLE_EQ(
      mann_whitney_u(std::vector<double>{4, 5, 6}, std::vector<double>{1, 2, 3}).p_value,
      smallest_mann_whitney_p(3, 3));
  EXPECT_DOUBLE_EQ(
      wilcoxon_signed_rank(std::vector<double>{2, 3, 4, 5, 6}, std::vector<double>{1, 1, 1, 1, 1})
          .p_value,
      smallest_wilcoxon_p(5));
  // Nemenyi: 3 treatments over 2 blocks can never differ at 0.05.
  EXPECT_GT(smallest_nemenyi_p(3, 2), 0.05);
  EXPECT_LT(smallest_nemenyi_p(3, 20), 0.05);
}

}  // namespace
}  // namespace moshape
