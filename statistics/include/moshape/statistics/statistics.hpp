#pragma once
/// \file
/// The statistics of a study report: descriptive summaries of a sample, the rank tests that
/// compare two variants (Mann-Whitney U, Wilcoxon signed-rank), Friedman's test over several,
/// the Nemenyi post-hoc test after it (with the critical difference of Demsar's diagrams), the
/// Vargha-Delaney A12 effect size, Holm's correction of many p-values and the smallest p-value
/// each test can reach with a given number of trials.
///
/// The tests follow R's wilcox.test and friedman.test (R 4.x, default arguments) in every rule:
/// which cases use the exact distribution, the tie and continuity corrections, how the two-sided
/// p-value is formed, so a report's p-values can be checked against R. Every TestResult says in
/// `method` which test and which approximation produced its p-value.
///
/// Every input value must be finite; InvalidArgument otherwise, naming the function and the rule.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace moshape {

/// Descriptive statistics of one sample. Mean and variance are Boost.Accumulators' running
/// statistics (the variance rescaled to the unbiased n - 1 form); median and interquartile
/// range are Boost.Math's (boost::math::statistics::median / interquartile_range: the quartiles
/// are the medians of the lower and upper halves, the median itself left out of both when n is
/// odd; q1 and q3 are those medians, by Boost's median). Undefined values (sd and se of one
/// value) are NaN.
struct DescriptiveStatistics {
  std::size_t n = 0;                ///< sample size
  double mean = 0.0;                ///< arithmetic mean
  double standard_deviation = 0.0;  ///< sample (n - 1) form
  double standard_error = 0.0;      ///< standard_deviation / sqrt(n)
  double median = 0.0;              ///< middle value (mean of the two middle ones for even n)
  double q1 = 0.0;                  ///< median of the lower half (n = 1: the value)
  double q3 = 0.0;                  ///< median of the upper half
  double iqr = 0.0;      ///< q3 - q1; n = 2: the difference of the two values (halves of one value)
  double minimum = 0.0;  ///< smallest value
  double maximum = 0.0;  ///< largest value
};

/// Throws InvalidArgument for an empty sample.
DescriptiveStatistics describe(std::span<const double> values);

/// The outcome of one rank test.
struct TestResult {
  double statistic = 0.0;  ///< W = U of the first sample; V = positive rank sum; Friedman chi^2
  double p_value = 1.0;    ///< two-sided
  std::size_t n = 0;       ///< pairs (Wilcoxon: after dropping zero differences) or blocks
  std::string method;      ///< test, alternative and approximation, e.g. "..., exact"
};

/// Two-sided Mann-Whitney U (Wilcoxon rank-sum) test of x against y. statistic = W = the number
/// of pairs (x_i, y_j) with x_i > y_j plus half the tied pairs. Exact distribution when both
/// samples have fewer than 50 values and no value is tied; otherwise the normal approximation
/// with tie correction of the variance and continuity correction of 1/2. Both samples must be
/// non-empty.
TestResult mann_whitney_u(std::span<const double> x, std::span<const double> y);

/// Two-sided Wilcoxon signed-rank test of the paired differences x_i - y_i (equal lengths).
/// Zero differences are dropped (Wilcoxon's original rule, R's default) and n counts the rest.
/// statistic = V = the sum of the ranks of |d| over positive d. Exact distribution when n < 50,
/// no |d| is tied and no difference was zero; otherwise the normal approximation with tie and
/// continuity corrections. When every difference is zero the p-value is 1.
TestResult wilcoxon_signed_rank(std::span<const double> x, std::span<const double> y);

/// Friedman's rank test: blocks[b][t] is treatment t's value in block b (here: variant t's
/// value for seed b). Ranks within each block (ties averaged), chi-square with k - 1 degrees of
/// freedom (Boost.Math), tie-corrected as R does. At least 2 treatments and 1 block, every
/// block of the same size. When every block is wholly tied the p-value is 1.
TestResult friedman_test(const std::vector<std::vector<double>>& blocks);

/// Nemenyi's post-hoc test after Friedman's (Demsar 2006, section 3.2.2): blocks as in
/// friedman_test, larger values better (negate a lower-is-better measure first). Treatments are
/// ranked within each block, 1 = the largest value (ties averaged); two treatments differ at
/// level alpha when their mean ranks differ by at least the critical difference
/// CD = q_alpha sqrt(k (k + 1) / (6 N)), q_alpha = nemenyi_q(alpha, k).
struct NemenyiOutcome {
  std::vector<double> mean_ranks;  ///< per treatment, in the blocks' order (1 = best)
  std::size_t blocks = 0;          ///< N
  double alpha = 0.05;             ///< level of critical_difference
  double critical_difference = 0.0;
  /// p_values[i][j]: the two-sided p of treatments i and j (1 on the diagonal), from the
  /// studentized range distribution of k means with infinite degrees of freedom.
  std::vector<std::vector<double>> p_values;
};
/// Throws InvalidArgument as friedman_test does, and for alpha outside (0, 1).
NemenyiOutcome nemenyi_test(const std::vector<std::vector<double>>& blocks, double alpha = 0.05);

/// Demsar's q_alpha for k treatments: the 1 - alpha quantile of the studentized range of k
/// standard normals (infinite degrees of freedom) divided by sqrt(2), computed by quadrature
/// (Boost.Math) rather than read from a table (k = 4, alpha = 0.05: 2.569). k >= 2.
double nemenyi_q(double alpha, std::size_t k);

/// The two-sided p-value of a mean-rank difference of `difference` between two of k treatments
/// over `blocks` blocks: the studentized range's upper tail at difference * sqrt(2) / se, se =
/// sqrt(k (k + 1) / (6 N)).
double nemenyi_p(double difference, std::size_t k, std::size_t blocks);

/// The smallest two-sided p-value each test can give with these sample sizes, whatever the
/// data: a test whose smallest p is above alpha cannot reach significance, and a report says so
/// instead of printing a verdict. Mann-Whitney with m and n values: 2 / C(m + n, m) (the exact
/// distribution, all values distinct) - above 50 values the normal approximation gives less.
/// Wilcoxon with n pairs: 2 / 2^n. Nemenyi: nemenyi_p at the largest difference, k - 1.
double smallest_mann_whitney_p(std::size_t m, std::size_t n);
double smallest_wilcoxon_p(std::size_t pairs);
double smallest_nemenyi_p(std::size_t k, std::size_t blocks);

/// Vargha and Delaney's A12: the probability that a value of x exceeds one of y, ties counted
/// one half; 0.5 = no difference. Both samples must be non-empty.
double vargha_delaney_a12(std::span<const double> x, std::span<const double> y);

/// Vargha and Delaney's (2000) magnitude of A12, from max(A, 1 - A): below 0.56 "negligible",
/// below 0.64 "small", below 0.71 "medium", else "large".
std::string a12_magnitude(double a12);

/// Holm's step-down adjustment (R's p.adjust(p, "holm")): the i-th smallest of m p-values
/// becomes max over j <= i of min(1, (m - j + 1) p_(j)). NaN entries stay NaN and do not count
/// in m. Values must lie in [0, 1].
std::vector<double> holm_adjust(std::span<const double> p_values);

/// A binomial proportion with its Wilson score interval (Wilson 1927): centre and half-width
/// from z = the standard normal's (1 + confidence) / 2 quantile (boost::math::normal). With no
/// trials the rate and bounds are NaN.
struct Proportion {
  std::size_t successes = 0;  ///< trials that succeeded
  std::size_t trials = 0;     ///< trials in all
  double rate = 0.0;          ///< successes / trials
  double low = 0.0;           ///< lower end of the interval
  double high = 0.0;          ///< upper end of the interval
};
/// The proportion successes / trials with its Wilson interval at `confidence`.
Proportion wilson_interval(std::size_t successes, std::size_t trials, double confidence = 0.95);

}  // namespace moshape
