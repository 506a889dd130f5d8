#include <moshape/statistics/statistics.hpp>

#include <algorithm>
#include <boost/accumulators/accumulators.hpp>
#include <boost/accumulators/statistics/count.hpp>
#include <boost/accumulators/statistics/max.hpp>
#include <boost/accumulators/statistics/mean.hpp>
#include <boost/accumulators/statistics/min.hpp>
#include <boost/accumulators/statistics/stats.hpp>
#include <boost/accumulators/statistics/variance.hpp>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/binomial.hpp>
#include <boost/math/statistics/univariate_statistics.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <limits>
#include <numeric>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>

namespace moshape {
namespace {

namespace acc = boost::accumulators;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void check_finite(std::span<const double> values, const std::string& who, const std::string& name) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw InvalidArgument(
          invalid_field(who, name + "[" + std::to_string(i) + "]", values[i], "a finite number"));
    }
  }
}

void check_not_empty(std::span<const double> values, const std::string& who,
                     const std::string& name) {
  if (values.empty()) {
    throw InvalidArgument(invalid_field(who, "size of " + name, 0, "at least 1 value"));
  }
  check_finite(values, who, name);
}

// Average ranks (1-based) of `values`, and the sizes of the groups of tied values.
struct Ranking {
  std::vector<double> ranks;
  std::vector<std::size_t> ties;  // only groups of two or more
  double tie_sum() const {        // sum of t^3 - t over the groups, as the corrections use it
    double sum = 0.0;
    for (std::size_t t : ties)
      sum += static_cast<double>(t) * static_cast<double>(t) * static_cast<double>(t) -
             static_cast<double>(t);
    return sum;
  }
};

Ranking rank(std::span<const double> values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  Ranking ranking;
  ranking.ranks.resize(values.size());
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first + 1;
    while (last < order.size() && values[order[last]] == values[order[first]])
      ++last;
    // Positions first..last-1 hold ranks first+1..last: their mean.
    const double average = (static_cast<double>(first + 1) + static_cast<double>(last)) / 2.0;
    for (std::size_t i = first; i < last; ++i)
      ranking.ranks[order[i]] = average;
    if (last - first > 1) ranking.ties.push_back(last - first);
    first = last;
  }
  return ranking;
}

// Two-sided p-value of a normal approximation, with the continuity correction of 1/2 towards
// the mean (R: z - sign(z) / 2). A zero variance (every value tied) gives 1.
double normal_two_sided(double deviation, double variance) {
  if (!(variance > 0.0)) return 1.0;
  const double corrected = deviation - (deviation > 0 ? 0.5 : deviation < 0 ? -0.5 : 0.0);
  const double z = corrected / std::sqrt(variance);
  const boost::math::normal standard;
  return std::min(1.0, 2.0 * std::min(boost::math::cdf(standard, z),
                                      boost::math::cdf(boost::math::complement(standard, z))));
}

// Two-sided exact p-value from the counts of a discrete null distribution over 0..max
// (R: P(S >= s) when s lies above the centre, else P(S <= s), doubled, at most 1). Boost.Math
// has no rank-sum or signed-rank distribution, so the counts come from the dynamic programmes
// below, which only add non-negative numbers (no cancellation in the tails).
double exact_two_sided(const std::vector<double>& counts, double statistic, double centre) {
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  const auto s = static_cast<std::size_t>(std::llround(statistic));
  double tail = 0.0;
  if (statistic > centre) {
    for (std::size_t u = s; u < counts.size(); ++u)
      tail += counts[u];
  } else {
    for (std::size_t u = 0; u <= s && u < counts.size(); ++u)
      tail += counts[u];
  }
  return std::min(1.0, 2.0 * tail / total);
}

// counts[u] = number of the C(m + n, m) arrangements of m x's and n y's in which u pairs have
// the x above the y. f(a, b, u) = f(a - 1, b, u - b) + f(a, b - 1, u): the largest of a x's and
// b y's is an x (above all b y's) or a y.
std::vector<double> rank_sum_counts(std::size_t m, std::size_t n) {
  const std::size_t max_u = m * n;
  std::vector<std::vector<double>> f(m + 1, std::vector<double>(max_u + 1, 0.0));
  for (std::size_t a = 0; a <= m; ++a)
    f[a][0] = 1.0;  // b = 0: the only arrangement has U = 0
  for (std::size_t b = 1; b <= n; ++b) {
    for (std::size_t a = 1; a <= m; ++a) {
      // f[a] holds f(a, b - 1, .); f[a - 1] already holds f(a - 1, b, .).
      for (std::size_t u = a * b; u >= b; --u)
        f[a][u] += f[a - 1][u - b];
    }
  }
  return f[m];
}

// counts[v] = number of the 2^n sign patterns of ranks 1..n whose positive ranks sum to v.
std::vector<double> signed_rank_counts(std::size_t n) {
  const std::size_t max_v = n * (n + 1) / 2;
  std::vector<double> counts(max_v + 1, 0.0);
  counts[0] = 1.0;
  for (std::size_t r = 1; r <= n; ++r) {
    for (std::size_t v = r * (r + 1) / 2; v >= r; --v)
      counts[v] += counts[v - r];
  }
  return counts;
}

}  // namespace

DescriptiveStatistics describe(std::span<const double> values) {
  check_not_empty(values, "describe", "values");
  acc::accumulator_set<double, acc::stats<acc::tag::count, acc::tag::mean, acc::tag::variance,
                                          acc::tag::min, acc::tag::max>>
      running;
  for (double value : values)
    running(value);
  DescriptiveStatistics result;
  result.n = acc::count(running);
  const auto n = static_cast<double>(result.n);
  result.mean = acc::mean(running);
  // Boost's variance divides by n; the sample variance divides by n - 1.
  result.standard_deviation = result.n > 1 ? std::sqrt(acc::variance(running) * n / (n - 1)) : nan;
  result.standard_error = result.standard_deviation / std::sqrt(n);
  result.minimum = acc::min(running);
  result.maximum = acc::max(running);
  std::vector<double> copy(values.begin(), values.end());  // median and IQR reorder
  result.median = boost::math::statistics::median(copy);
  // The halves Boost's interquartile_range takes the medians of (the median left out).
  std::sort(copy.begin(), copy.end());
  const auto half = static_cast<std::ptrdiff_t>(std::max<std::size_t>(1, result.n / 2));
  result.q1 = boost::math::statistics::median(copy.begin(), copy.begin() + half);
  result.q3 = boost::math::statistics::median(copy.end() - half, copy.end());
  // Boost's interquartile_range needs 3 values; with 1 or 2 the halves are single values.
  result.iqr = result.n >= 3 ? boost::math::statistics::interquartile_range(copy)
                             : result.maximum - result.minimum;
  return result;
}

TestResult mann_whitney_u(std::span<const double> x, std::span<const double> y) {
  check_not_empty(x, "mann_whitney_u", "x");
  check_not_empty(y, "mann_whitney_u", "y");
  std::vector<double> pooled(x.begin(), x.end());
  pooled.insert(pooled.end(), y.begin(), y.end());
  const Ranking ranking = rank(pooled);
  const auto m = static_cast<double>(x.size());
  const auto n = static_cast<double>(y.size());
  double rank_sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    rank_sum += ranking.ranks[i];
  TestResult result;
  result.statistic = rank_sum - m * (m + 1) / 2;
  result.n = x.size() + y.size();
  const bool small = x.size() < 50 && y.size() < 50;
  if (small && ranking.ties.empty()) {
    result.p_value =
        exact_two_sided(rank_sum_counts(x.size(), y.size()), result.statistic, m * n / 2);
    result.method = "Mann-Whitney U, two-sided, exact distribution";
    return result;
  }
  const double variance = m * n / 12 * ((m + n + 1) - ranking.tie_sum() / ((m + n) * (m + n - 1)));
  result.p_value = normal_two_sided(result.statistic - m * n / 2, variance);
  result.method = std::string(
                      "Mann-Whitney U, two-sided, normal approximation with tie and "
                      "continuity corrections (") +
                  (small ? "tied values" : "a sample of 50 or more") + ")";
  return result;
}

TestResult wilcoxon_signed_rank(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) {
    throw InvalidArgument(
        invalid_field("wilcoxon_signed_rank", "size of y", y.size(),
                      "the size of x (" + std::to_string(x.size()) + "): the samples are paired"));
  }
  check_finite(x, "wilcoxon_signed_rank", "x");
  check_finite(y, "wilcoxon_signed_rank", "y");
  std::vector<double> magnitudes;
  std::vector<bool> positive;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = x[i] - y[i];
    if (d == 0.0) continue;  // zero differences are dropped
    magnitudes.push_back(std::abs(d));
    positive.push_back(d > 0);
  }
  const bool zeros = magnitudes.size() < x.size();
  TestResult result;
  result.n = magnitudes.size();
  const std::string name = "Wilcoxon signed-rank, two-sided, zero differences dropped";
  if (magnitudes.empty()) {
    result.statistic = 0.0;
    result.p_value = 1.0;
    result.method = name + ", every difference zero";
    return result;
  }
  const Ranking ranking = rank(magnitudes);
  result.statistic = 0.0;
  for (std::size_t i = 0; i < magnitudes.size(); ++i) {
    if (positive[i]) result.statistic += ranking.ranks[i];
  }
  const auto n = static_cast<double>(result.n);
  const double centre = n * (n + 1) / 4;
  const bool small = result.n < 50;
  if (small && ranking.ties.empty() && !zeros) {
    result.p_value = exact_two_sided(signed_rank_counts(result.n), result.statistic, centre);
    result.method = name + ", exact distribution";
    return result;
  }
  const double variance = n * (n + 1) * (2 * n + 1) / 24 - ranking.tie_sum() / 48;
  result.p_value = normal_two_sided(result.statistic - centre, variance);
  std::vector<std::string> reasons;
  if (!small) reasons.push_back("50 or more pairs");
  if (!ranking.ties.empty()) reasons.push_back("tied differences");
  if (zeros) reasons.push_back("zero differences");
  result.method =
      name + ", normal approximation with tie and continuity corrections (" + join(reasons) + ")";
  return result;
}

namespace {

// The rules of a blocks x treatments table (friedman_test, nemenyi_test), refused naming `who`.
void check_blocks(const std::vector<std::vector<double>>& blocks, const std::string& who) {
  if (blocks.empty()) {
    throw InvalidArgument(invalid_field(who, "number of blocks", 0, "at least 1"));
  }
  const std::size_t k = blocks.front().size();
  if (k < 2) throw InvalidArgument(invalid_field(who, "number of treatments", k, "at least 2"));
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (blocks[b].size() != k) {
      throw InvalidArgument(invalid_field(who, "size of block " + std::to_string(b),
                                          blocks[b].size(),
                                          std::to_string(k) + ", the size of block 0"));
    }
    check_finite(blocks[b], who, "block " + std::to_string(b));
  }
}

}  // namespace

TestResult friedman_test(const std::vector<std::vector<double>>& blocks) {
  check_blocks(blocks, "friedman_test");
  const std::size_t k = blocks.front().size();
  std::vector<double> rank_sums(k, 0.0);
  double tie_sum = 0.0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Ranking ranking = rank(blocks[b]);
    for (std::size_t t = 0; t < k; ++t)
      rank_sums[t] += ranking.ranks[t];
    tie_sum += ranking.tie_sum();
  }
  const auto n = static_cast<double>(blocks.size());
  const auto kk = static_cast<double>(k);
  double deviations = 0.0;
  for (double sum : rank_sums)
    deviations += (sum - n * (kk + 1) / 2) * (sum - n * (kk + 1) / 2);
  const double denominator = n * kk * (kk + 1) - tie_sum / (kk - 1);
  TestResult result;
  result.n = blocks.size();
  result.method = "Friedman rank sum, chi-square approximation with " + std::to_string(k - 1) +
                  " degrees of freedom, tie corrected";
  if (!(denominator > 0.0)) {  // every block wholly tied
    result.statistic = 0.0;
    result.p_value = 1.0;
    result.method += ", every block tied";
    return result;
  }
  result.statistic = 12 * deviations / denominator;
  result.p_value =
      boost::math::cdf(boost::math::complement(boost::math::chi_squared(kk - 1), result.statistic));
  return result;
}

namespace {

// P(range of k independent standard normals <= w): k times the integral over z of phi(z)
// (Phi(z) - Phi(z - w))^(k - 1) (the largest at z, the others within w below it).
double normal_range_cdf(double w, std::size_t k) {
  if (!(w > 0.0)) return 0.0;
  const boost::math::normal standard;
  const auto integrand = [&](double z) {
    const double inside = boost::math::cdf(standard, z) - boost::math::cdf(standard, z - w);
    return boost::math::pdf(standard, z) * std::pow(inside, static_cast<double>(k - 1));
  };
  // The density is negligible outside [-9, 9 + w]; adaptive Gauss-Kronrod to 1e-13.
  const double integral = boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
      integrand, -9.0, 9.0 + w, 20, 1e-13);
  return std::min(1.0, static_cast<double>(k) * integral);
}

void check_treatments(std::size_t k, const std::string& who) {
  if (k < 2) throw InvalidArgument(invalid_field(who, "number of treatments", k, "at least 2"));
}

double rank_standard_error(std::size_t k, std::size_t blocks) {
  const auto kk = static_cast<double>(k);
  return std::sqrt(kk * (kk + 1) / (6.0 * static_cast<double>(blocks)));
}

}  // namespace

double nemenyi_q(double alpha, std::size_t k) {
  check_treatments(k, "nemenyi_q");
  if (!(alpha > 0.0 && alpha < 1.0)) {
    throw InvalidArgument(invalid_field("nemenyi_q", "alpha", alpha, "a value in (0, 1)"));
  }
  const auto gap = [&](double w) { return normal_range_cdf(w, k) - (1.0 - alpha); };
  double high = 1.0;
  while (gap(high) < 0.0)
    high *= 2.0;
  std::uintmax_t iterations = 200;
  const auto [low, up] = boost::math::tools::toms748_solve(
      gap, 0.0, high, boost::math::tools::eps_tolerance<double>(50), iterations);
  return (low + up) / 2.0 / std::sqrt(2.0);
}

double nemenyi_p(double difference, std::size_t k, std::size_t blocks) {
  check_treatments(k, "nemenyi_p");
  if (blocks == 0) {
    throw InvalidArgument(invalid_field("nemenyi_p", "number of blocks", 0, "at least 1"));
  }
  const double w = std::abs(difference) / rank_standard_error(k, blocks) * std::sqrt(2.0);
  return std::clamp(1.0 - normal_range_cdf(w, k), 0.0, 1.0);
}

NemenyiOutcome nemenyi_test(const std::vector<std::vector<double>>& blocks, double alpha) {
  check_blocks(blocks, "nemenyi_test");
  const std::size_t k = blocks.front().size();
  NemenyiOutcome outcome;
  outcome.blocks = blocks.size();
  outcome.alpha = alpha;
  outcome.mean_ranks.assign(k, 0.0);
  for (const std::vector<double>& block : blocks) {
    const Ranking ranking = rank(block);  // 1 = the smallest
    for (std::size_t t = 0; t < k; ++t)
      outcome.mean_ranks[t] += static_cast<double>(k) + 1.0 - ranking.ranks[t];
  }
  for (double& r : outcome.mean_ranks)
    r /= static_cast<double>(blocks.size());
  outcome.critical_difference = nemenyi_q(alpha, k) * rank_standard_error(k, blocks.size());
  outcome.p_values.assign(k, std::vector<double>(k, 1.0));
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      outcome.p_values[i][j] = outcome.p_values[j][i] =
          nemenyi_p(outcome.mean_ranks[i] - outcome.mean_ranks[j], k, blocks.size());
    }
  }
  return outcome;
}

double smallest_mann_whitney_p(std::size_t m, std::size_t n) {
  if (m == 0 || n == 0) return 1.0;
  return std::min(1.0, 2.0 / boost::math::binomial_coefficient<double>(static_cast<unsigned>(m + n),
                                                                       static_cast<unsigned>(m)));
}

double smallest_wilcoxon_p(std::size_t pairs) {
  return std::min(1.0, 2.0 / std::pow(2.0, static_cast<double>(pairs)));
}

double smallest_nemenyi_p(std::size_t k, std::size_t blocks) {
  return nemenyi_p(static_cast<double>(k) - 1.0, k, blocks);
}

double vargha_delaney_a12(std::span<const double> x, std::span<const double> y) {
  check_not_empty(x, "vargha_delaney_a12", "x");
  check_not_empty(y, "vargha_delaney_a12", "y");
  double wins = 0.0;
  for (double a : x) {
    for (double b : y)
      wins += a > b ? 1.0 : a == b ? 0.5 : 0.0;
  }
  return wins / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

std::string a12_magnitude(double a12) {
  const double scaled = std::max(a12, 1.0 - a12);
  if (scaled < 0.56) return "negligible";
  if (scaled < 0.64) return "small";
  if (scaled < 0.71) return "medium";
  return "large";
}

std::vector<double> holm_adjust(std::span<const double> p_values) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p_values.size(); ++i) {
    if (std::isnan(p_values[i])) continue;
    if (p_values[i] < 0.0 || p_values[i] > 1.0) {
      throw InvalidArgument(invalid_field("holm_adjust", "p_values[" + std::to_string(i) + "]",
                                          p_values[i], "a probability in [0, 1]"));
    }
    order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p_values[a] < p_values[b]; });
  std::vector<double> adjusted(p_values.begin(), p_values.end());
  const std::size_t m = order.size();
  double running = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - j) * p_values[order[j]]));
    adjusted[order[j]] = running;
  }
  return adjusted;
}

Proportion wilson_interval(std::size_t successes, std::size_t trials, double confidence) {
  if (successes > trials) {
    throw InvalidArgument("wilson_interval: " + std::to_string(successes) + " successes of " +
                          std::to_string(trials) + " trials; expected at most as many as trials");
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw InvalidArgument("wilson_interval: confidence " + std::to_string(confidence) +
                          "; expected a value in (0, 1)");
  }
  Proportion result;
  result.successes = successes;
  result.trials = trials;
  if (trials == 0) {
    result.rate = result.low = result.high = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  const double z = boost::math::quantile(boost::math::normal(), (1.0 + confidence) / 2.0);
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  result.rate = p;
  // Exact at the ends (0 and 1 are inside the interval whenever they are the estimate).
  result.low = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  result.high = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return result;
}

}  // namespace moshape
