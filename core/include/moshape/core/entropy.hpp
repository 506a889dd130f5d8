#pragma once
/// \file
/// k-nearest-neighbour entropy estimates of a sample matrix (rows = samples).

#include <string>
#include <vector>

#include <moshape/core/types.hpp>

namespace moshape {

/// Which formula turns the k-th neighbour distances eps_n of N samples in d dimensions into
/// an entropy.
enum class EntropyEstimator {
  proxy,  ///< the paper's: (1/N) sum_n log(eps_n + floor)
  kl      ///< Kozachenko-Leonenko: psi(N) - psi(k) + log V_d + (d/N) sum_n log(eps_n + floor)
};

std::string to_string(EntropyEstimator estimator);  ///< "proxy" or "kl"
/// "proxy" or "kl"; throws InvalidArgument listing both otherwise.
EntropyEstimator entropy_estimator_from_string(const std::string& text);

/// How the k-th nearest neighbours are found; every choice gives the same distances.
enum class NeighbourSearch {
  automatic,    ///< brute force for small N, KD-tree above a measured crossover
  brute_force,  ///< exact O(N^2 d) kernel
  kd_tree       ///< nanoflann
};

/// The estimator and its parameters (defaults: the paper's proxy with k = 5).
struct EntropySettings {
  int k = 5;                                             ///< k-th nearest *other* sample
  EntropyEstimator estimator = EntropyEstimator::proxy;  ///< the formula
  /// Added to every k-th distance before the log, so duplicated samples give a finite value;
  /// 1e-12 and the same formula as the paper authors' code, so their numbers are reproduced.
  double floor = 1e-12;
  NeighbourSearch search = NeighbourSearch::automatic;  ///< the search (a speed choice only)

  /// Empty when valid; else one message naming the field, the value and the rule.
  std::string validation_error() const;
  void validate() const;  ///< throws InvalidArgument with validation_error()
};

/// Entropy estimate of `samples`. Returns 0 when N <= k (too few samples to estimate); samples
/// with no column and N > k are refused (InvalidArgument naming the shape).
double knn_entropy(SampleView samples, const EntropySettings& settings = {});
/// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
inline double knn_entropy(const SampleMatrix& samples, const EntropySettings& settings = {}) {
  return knn_entropy(SampleView(samples), settings);
}

/// Reusable scratch memory so that repeated small estimates (one per individual per
/// generation) do not allocate. Not thread-safe: use one per thread.
class EntropyWorkspace {
 public:
  /// knn_entropy(samples, settings), reusing this workspace's memory.
  double estimate(SampleView samples, const EntropySettings& settings);
  /// The same for a matrix, or an expression evaluated into one (a matrix is not copied).
  double estimate(const SampleMatrix& samples, const EntropySettings& settings) {
    return estimate(SampleView(samples), settings);
  }
  /// Frees the scratch memory (the next estimate allocates it again).
  void release();

 private:
  std::vector<double> scratch_;
};

/// The mean of knn_entropy over sample sets (e.g. a population's behaviours): the diversity
/// statistic runs and studies log whatever rule shapes them; NaN for no set.
double mean_knn_entropy(const std::vector<SampleMatrix>& sets,
                        const EntropySettings& settings = {});

namespace detail {

// The brute-force kernels, forced by tests that compare them bit for bit (every one computes
// each squared distance in the same order, without fused multiply-add, and selects the same
// k-th value). The network kernels run only for k <= 8 and 1 <= d <= 4; elsewhere the sorted
// lists do. Process-wide; `automatic` (the default) picks the widest the processor runs.
enum class EntropyKernel { automatic, sorted_lists, network_sse2, network_avx2, network_avx512 };
void force_entropy_kernel(EntropyKernel kernel);  // InvalidArgument if the processor lacks it
EntropyKernel entropy_kernel();                   // the kernel that runs when the network applies

}  // namespace detail

}  // namespace moshape
