#include <moshape/core/entropy.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <boost/math/special_functions/digamma.hpp>

#include <moshape/core/errors.hpp>
#include <moshape/core/random.hpp>

namespace {

using moshape::EntropyEstimator;
using moshape::EntropySettings;
using moshape::NeighbourSearch;
using moshape::SampleMatrix;
using ::testing::HasSubstr;

SampleMatrix uniform_samples(Eigen::Index n, Eigen::Index d, std::uint64_t seed) {
  auto engine = moshape::make_engine(seed);
  SampleMatrix samples(n, d);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < d; ++j)
      samples(i, j) = moshape::uniform01(engine);
  }
  return samples;
}

SampleMatrix normal_samples(Eigen::Index n, Eigen::Index d, double sigma, std::uint64_t seed) {
  auto engine = moshape::make_engine(seed);
  SampleMatrix samples(n, d);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < d; ++j)
      samples(i, j) = sigma * moshape::standard_normal(engine);
  }
  return samples;
}

// Copies some rows over others so that the set holds exact duplicates.
void add_duplicates(SampleMatrix& samples, std::uint64_t seed) {
  auto engine = moshape::make_engine(seed, 1);
  const auto n = static_cast<std::uint64_t>(samples.rows());
  for (std::uint64_t c = 0; c < n / 4; ++c) {
    const auto from = static_cast<Eigen::Index>(moshape::uniform_index(engine, n));
    const auto to = static_cast<Eigen::Index>(moshape::uniform_index(engine, n));
    samples.row(to) = samples.row(from);
  }
}

// Plain reference: all distances to the other samples, sorted; the formulas written out.
double reference_entropy(const SampleMatrix& samples, const EntropySettings& settings) {
  const Eigen::Index n = samples.rows();
  const Eigen::Index d = samples.cols();
  if (n <= settings.k) return 0.0;
  double sum = 0.0;
  std::vector<double> distances;
  for (Eigen::Index i = 0; i < n; ++i) {
    distances.clear();
    for (Eigen::Index j = 0; j < n; ++j) {
      if (j == i) continue;
      const double* a = samples.data() + i * d;  // row-major rows
      const double* b = samples.data() + j * d;
      double squared = 0.0;
      for (Eigen::Index c = 0; c < d; ++c)
        squared += (a[c] - b[c]) * (a[c] - b[c]);
      distances.push_back(std::sqrt(squared));
    }
    std::sort(distances.begin(), distances.end());
    sum += std::log(distances[static_cast<std::size_t>(settings.k - 1)] + settings.floor);
  }
  const double mean = sum / static_cast<double>(n);
  if (settings.estimator == EntropyEstimator::proxy) return mean;
  const double half_d = 0.5 * static_cast<double>(d);
  const double log_volume = half_d * std::log(std::numbers::pi) - std::lgamma(half_d + 1.0);
  return boost::math::digamma(static_cast<double>(n)) -
         boost::math::digamma(static_cast<double>(settings.k)) + log_volume +
         static_cast<double>(d) * mean;
}

TEST(Entropy, MatchesPlainReferenceOnRandomSetsWithDuplicates) {
  std::uint64_t seed = 1;
  for (const Eigen::Index n : {2, 7, 25, 60, 110}) {
    for (const Eigen::Index d : {1, 2, 3, 4, 5, 8, 16}) {
      // k <= 8 with d <= 4 takes the min/max network kernel, the rest the insertion kernel.
      for (const int k : {1, 3, 5, 8, 10}) {
        for (const bool duplicates : {false, true}) {
          SampleMatrix samples = uniform_samples(n, d, ++seed);
          if (duplicates) add_duplicates(samples, seed);
          for (const auto estimator : {EntropyEstimator::proxy, EntropyEstimator::kl}) {
            EntropySettings settings;
            settings.k = k;
            settings.estimator = estimator;
            const double expected = reference_entropy(samples, settings);
            for (const auto search : {NeighbourSearch::brute_force, NeighbourSearch::kd_tree,
                                      NeighbourSearch::automatic}) {
              settings.search = search;
              EXPECT_NEAR(moshape::knn_entropy(samples, settings), expected,
                          1e-10 * (1.0 + std::abs(expected)))
                  << "n=" << n << " d=" << d << " k=" << k << " duplicates=" << duplicates
                  << " estimator=" << moshape::to_string(estimator)
                  << " search=" << static_cast<int>(search);
            }
          }
        }
      }
    }
  }
}

TEST(Entropy, EachSetOfABatchIsReadInPlaceThroughAView) {
  const SampleMatrix batch = uniform_samples(10 * 25, 4, 9);  // 10 sets of 25, one after another
  moshape::EntropyWorkspace workspace;
  for (Eigen::Index s = 0; s < 10; ++s) {
    const SampleMatrix set = batch.middleRows(s * 25, 25);
    const moshape::SampleView view(batch.data() + s * 25 * 4, 25, 4);
    EXPECT_EQ(workspace.estimate(view, {}), moshape::knn_entropy(set));
    EXPECT_EQ(moshape::knn_entropy(view), moshape::knn_entropy(set));
  }
}

TEST(Entropy, ZeroFloorWithDuplicatesGivesMinusInfinity) {
  SampleMatrix samples(3, 2);
  samples << 0, 0, 0, 0, 1, 1;
  EntropySettings settings;
  settings.k = 1;
  settings.floor = 0.0;
  EXPECT_EQ(moshape::knn_entropy(samples, settings), -std::numeric_limits<double>::infinity());
}

TEST(Entropy, ProxyOfTwoPointsIsLogOfTheirDistance) {
  SampleMatrix samples(2, 2);
  samples << 0, 0, 3, 4;
  EntropySettings settings;
  settings.k = 1;
  EXPECT_NEAR(moshape::knn_entropy(samples, settings), std::log(5.0 + 1e-12), 1e-15);
}

TEST(Entropy, TooFewSamplesGiveZero) {
  EntropySettings settings;
  settings.k = 5;
  for (const Eigen::Index n : {0, 1, 3, 5}) {
    EXPECT_EQ(moshape::knn_entropy(uniform_samples(n, 3, 9), settings), 0.0) << n;
  }
  settings.estimator = EntropyEstimator::kl;
  EXPECT_EQ(moshape::knn_entropy(uniform_samples(5, 3, 9), settings), 0.0);
}

TEST(Entropy, BruteForceAndKdTreeAgreeOnTwoThousandSamples) {
  for (const Eigen::Index d : {2, 3, 6}) {
    SampleMatrix samples = normal_samples(2000, d, 1.0, 40 + static_cast<std::uint64_t>(d));
    add_duplicates(samples, 3);
    EntropySettings settings;
    settings.search = NeighbourSearch::brute_force;
    const double brute = moshape::knn_entropy(samples, settings);
    settings.search = NeighbourSearch::kd_tree;
    EXPECT_NEAR(moshape::knn_entropy(samples, settings), brute, 1e-12) << d;
  }
}

TEST(Entropy, WorkspaceReuseAcrossSizesGivesTheSameValues) {
  moshape::EntropyWorkspace workspace;
  EntropySettings settings;
  for (const Eigen::Index n : {200, 25, 3000, 40}) {
    const SampleMatrix samples = uniform_samples(n, 4, static_cast<std::uint64_t>(n));
    EXPECT_EQ(workspace.estimate(samples, settings), moshape::knn_entropy(samples, settings));
  }
}

// Kozachenko-Leonenko is consistent, but at N = 20000 it still has a bias. Tolerances below
// were set from the errors measured on three seeds (in parentheses) with about 1.5x headroom:
// - uniform on [0,1]^d (H = 0): the cube's boundary cuts the balls of points near it, so the
//   k-th distances are too long and H is biased upwards, growing with d
//   (d = 1: -0.005, d = 2: +0.014, d = 3: +0.060);
// - Gaussian (H = d/2 log(2 pi e sigma^2)): no boundary, a small downward bias from the tails
//   that grows with d (d <= 3: |err| <= 0.025, d = 5: -0.063).
// A wrong constant (log V_d, the psi terms or the d factor) is off by >= 0.3 at these d.
TEST(Entropy, KlEstimatorMatchesAnalyticEntropyOfUniformSamples) {
  EntropySettings settings;
  settings.estimator = EntropyEstimator::kl;
  const std::pair<Eigen::Index, double> cases[] = {{1, 0.01}, {2, 0.025}, {3, 0.09}};
  for (const auto& [d, tolerance] : cases) {
    const SampleMatrix samples = uniform_samples(20000, d, 100 + static_cast<std::uint64_t>(d));
    EXPECT_NEAR(moshape::knn_entropy(samples, settings), 0.0, tolerance) << d;
  }
}

TEST(Entropy, KlEstimatorMatchesAnalyticEntropyOfGaussianSamples) {
  EntropySettings settings;
  settings.estimator = EntropyEstimator::kl;
  const double sigma = 0.7;
  const std::pair<Eigen::Index, double> cases[] = {{1, 0.04}, {2, 0.04}, {3, 0.04}, {5, 0.1}};
  for (const auto& [d, tolerance] : cases) {
    const SampleMatrix samples =
        normal_samples(20000, d, sigma, 200 + static_cast<std::uint64_t>(d));
    const double expected = 0.5 * static_cast<double>(d) *
                            std::log(2.0 * std::numbers::pi * std::numbers::e * sigma * sigma);
    EXPECT_NEAR(moshape::knn_entropy(samples, settings), expected, tolerance) << d;
  }
}

TEST(Entropy, SettingsValidationNamesFieldValueAndRule) {
  EntropySettings settings;
  EXPECT_EQ(settings.validation_error(), "");
  settings.k = 0;
  EXPECT_EQ(settings.validation_error(), "entropy: k = 0 is invalid; expected k >= 1");
  EXPECT_THROW(settings.validate(), moshape::InvalidArgument);
  settings.k = 3;
  settings.floor = -1.0;
  EXPECT_THAT(settings.validation_error(), HasSubstr("floor = -1"));
  EXPECT_THAT(settings.validation_error(), HasSubstr("expected a finite floor >= 0"));
  settings.floor = std::numeric_limits<double>::infinity();
  EXPECT_THAT(settings.validation_error(), HasSubstr("floor = inf"));
  settings.floor = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(settings.validation_error(), HasSubstr("floor"));
}

TEST(Entropy, InvalidSettingsAndSamplesThrowFromTheEstimate) {
  EntropySettings settings;
  settings.k = -2;
  try {
    moshape::knn_entropy(uniform_samples(10, 2, 1), settings);
    FAIL() << "expected InvalidArgument";
  } catch (const moshape::InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("k = -2"));
  }
  SampleMatrix samples = uniform_samples(10, 3, 1);
  samples(4, 2) = std::numeric_limits<double>::quiet_NaN();
  try {
    moshape::knn_entropy(samples, {});
    FAIL() << "expected InvalidArgument";
  } catch (const moshape::InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("samples(4, 2)"));
    EXPECT_THAT(error.what(), HasSubstr("finite"));
  }
}

TEST(Entropy, EstimatorNamesRoundTripAndUnknownNamesListTheChoices) {
  for (const auto estimator : {EntropyEstimator::proxy, EntropyEstimator::kl}) {
    EXPECT_EQ(moshape::entropy_estimator_from_string(moshape::to_string(estimator)), estimator);
  }
  try {
    moshape::entropy_estimator_from_string("shannon");
    FAIL() << "expected InvalidArgument";
  } catch (const moshape::InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("'shannon'"));
    EXPECT_THAT(error.what(), HasSubstr("proxy, kl"));
  }
}

namespace kernels {

using moshape::detail::EntropyKernel;

// Restores automatic choice however the test ends.
struct ForcedKernel {
  explicit ForcedKernel(EntropyKernel kernel) { moshape::detail::force_entropy_kernel(kernel); }
  ~ForcedKernel() { moshape::detail::force_entropy_kernel(EntropyKernel::automatic); }
  ForcedKernel(const ForcedKernel&) = delete;
  ForcedKernel& operator=(const ForcedKernel&) = delete;
};

// Sets whose coordinates round differently when a multiply and an add are fused: unit-scale
// uniform ones, Gaussians far from the origin, and integer grids (ties and duplicates).
std::vector<SampleMatrix> kernel_inputs(Eigen::Index n, Eigen::Index d, std::uint64_t seed) {
  std::vector<SampleMatrix> sets;
  sets.push_back(uniform_samples(n, d, seed));
  SampleMatrix far = normal_samples(n, d, 3.7, seed + 1);
  far.array() += 1234.5678;
  sets.push_back(far);
  SampleMatrix grid = uniform_samples(n, d, seed + 2);
  grid = (grid.array() * 4.0).floor();
  add_duplicates(grid, seed);
  sets.push_back(grid);
  return sets;
}

// Every network kernel the processor runs gives the sorted-list kernel's bits, for every k <= 8
// and d <= 4 they serve (and the sorted lists alone beyond), proxy and KL.
TEST(EntropyKernels, EveryKernelGivesTheSortedListsBitsExactly) {
  std::vector<EntropyKernel> kernels;
  for (const auto kernel :
       {EntropyKernel::network_sse2, EntropyKernel::network_avx2, EntropyKernel::network_avx512}) {
    try {
      ForcedKernel forced(kernel);
      kernels.push_back(kernel);
    } catch (const moshape::InvalidArgument&) {
      // this processor cannot run it
    }
  }
  ASSERT_FALSE(kernels.empty());
  std::size_t compared = 0;
  std::uint64_t seed = 100;
  for (const Eigen::Index d : {1, 2, 3, 4, 5, 6}) {
    for (const int k : {1, 2, 3, 4, 5, 6, 7, 8, 9, 12}) {
      for (const Eigen::Index n : {Eigen::Index{k} + 1, Eigen::Index{9}, Eigen::Index{17},
                                   Eigen::Index{40}, Eigen::Index{119}}) {
        for (const SampleMatrix& samples : kernel_inputs(n, d, ++seed)) {
          for (const auto estimator : {EntropyEstimator::proxy, EntropyEstimator::kl}) {
            EntropySettings settings;
            settings.k = k;
            settings.estimator = estimator;
            settings.search = NeighbourSearch::brute_force;
            double expected = 0.0;
            {
              ForcedKernel forced(EntropyKernel::sorted_lists);
              expected = moshape::knn_entropy(samples, settings);
            }
            for (const auto kernel : kernels) {
              ForcedKernel forced(kernel);
              EXPECT_EQ(moshape::knn_entropy(samples, settings), expected)
                  << "kernel " << static_cast<int>(kernel) << " d " << d << " k " << k << " n " << n
                  << " seed " << seed;
              ++compared;
            }
          }
        }
      }
    }
  }
  RecordProperty("kernels_compared", static_cast<int>(kernels.size()));
  EXPECT_GT(compared, 0u);
}

TEST(EntropyKernels, AutomaticRunsTheWidestAndForcingIsReported) {
  const EntropyKernel best = moshape::detail::entropy_kernel();
  EXPECT_NE(best, EntropyKernel::automatic);
  {
    ForcedKernel forced(EntropyKernel::sorted_lists);
    EXPECT_EQ(moshape::detail::entropy_kernel(), EntropyKernel::sorted_lists);
  }
  EXPECT_EQ(moshape::detail::entropy_kernel(), best);
  if (best != EntropyKernel::network_avx512) {
    try {
      moshape::detail::force_entropy_kernel(EntropyKernel::network_avx512);
      FAIL() << "expected InvalidArgument";
    } catch (const moshape::InvalidArgument& error) {
      EXPECT_THAT(error.what(),
                  HasSubstr("force_entropy_kernel: kernel = network-avx512 is invalid; expected a "
                            "kernel this processor runs (up to "));
    }
  }
}

}  // namespace kernels

// No column: no distance to measure; refused rather than read from scratch memory.
TEST(Entropy, ZeroColumnSamplesAreRefusedNamingTheShape) {
  moshape::EntropyWorkspace workspace;
  EntropySettings settings;
  workspace.estimate(uniform_samples(300, 6, 1), settings);  // leaves scratch memory behind
  for (const auto search :
       {NeighbourSearch::automatic, NeighbourSearch::brute_force, NeighbourSearch::kd_tree}) {
    settings.search = search;
    try {
      workspace.estimate(SampleMatrix(10, 0), settings);
      FAIL() << "expected InvalidArgument";
    } catch (const moshape::InvalidArgument& error) {
      EXPECT_STREQ(error.what(),
                   "entropy: samples = 10 rows x 0 columns is invalid; expected at least one "
                   "column when there are more rows than k = 5");
    }
  }
  EXPECT_EQ(workspace.estimate(SampleMatrix(5, 0), settings), 0.0);  // N <= k: 0 as for any d
}

}  // namespace
