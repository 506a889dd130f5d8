#include <moshape/core/entropy.hpp>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <span>
#include <string>

#include <boost/math/special_functions/digamma.hpp>
#include <nanoflann.hpp>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>

#include "entropy_detail.hpp"

namespace moshape {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// Input checks
// ---------------------------------------------------------------------------------------------

// A NaN or infinite coordinate would silently poison every distance of its row.
void check_samples_finite(SampleView samples) {
  const double* data = samples.data();
  const Eigen::Index size = samples.size();
  bool all_finite = true;
  for (Eigen::Index i = 0; i < size; ++i)
    all_finite &= std::isfinite(data[i]);
  if (all_finite) return;
  for (Eigen::Index row = 0; row < samples.rows(); ++row) {
    for (Eigen::Index col = 0; col < samples.cols(); ++col) {
      const double value = samples(row, col);
      if (!std::isfinite(value)) {
        throw InvalidArgument("entropy: samples(" + std::to_string(row) + ", " +
                              std::to_string(col) + ") = " + std::to_string(value) +
                              " is invalid; expected every sample coordinate to be finite");
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Sum of logarithms
// ---------------------------------------------------------------------------------------------

// Sum of log(values[i]). Multiplies mantissas (in [1, 2)) and adds binary exponents, so only one
// log per chunk of 512 values is taken: 512 mantissas multiply to less than 2^512, far from
// overflow. The relative rounding error of the product is about 512 ulp per chunk, i.e. ~1e-13
// absolute in the log: well below any statistical meaning of an entropy estimate.
constexpr std::uint64_t mantissa_mask = (std::uint64_t{1} << 52) - 1;
constexpr std::uint64_t exponent_of_one = std::uint64_t{1023} << 52;

double sum_of_logs_of_normals(std::span<const double> values) {
  constexpr std::size_t chunk = 512;
  double total = 0.0;
  for (std::size_t start = 0; start < values.size(); start += chunk) {
    const std::size_t end = std::min(values.size(), start + chunk);
    double product = 1.0;
    std::int64_t exponents = 0;
    for (std::size_t i = start; i < end; ++i) {
      const auto bits = std::bit_cast<std::uint64_t>(values[i]);
      exponents += static_cast<std::int64_t>(bits >> 52) - 1023;
      product *= std::bit_cast<double>((bits & mantissa_mask) | exponent_of_one);
    }
    total += std::log(product) + static_cast<double>(exponents) * std::numbers::ln2;
  }
  return total;
}

// Any value: zero (log = -inf), subnormal or huge values fall back to std::log.
double sum_of_logs(std::span<const double> values) {
  bool all_normal_positive = true;
  for (const double value : values) {
    all_normal_positive &= value >= std::numeric_limits<double>::min();
    all_normal_positive &= value <= std::numeric_limits<double>::max();
  }
  if (all_normal_positive) return sum_of_logs_of_normals(values);
  double total = 0.0;
  for (const double value : values)
    total += std::log(value);
  return total;
}

// ---------------------------------------------------------------------------------------------
// Brute-force kernel (small N)
// ---------------------------------------------------------------------------------------------

// Inserts `value` into the ascending list best[0..k) (whose last entry is larger than value).
inline void insert_sorted(double* best, int k, double value) {
  int position = k - 1;
  while (position > 0 && best[position - 1] > value) {
    best[position] = best[position - 1];
    --position;
  }
  best[position] = value;
}

// Layout of the brute-force scratch memory inside the workspace's buffer.
struct BruteForceScratch {
  double* columns;  // d x N: the samples transposed, so the distance loop runs over contiguous j
  double* row;      // N: squared distances from sample i to samples j > i
  double* best;     // N x k: ascending k smallest squared distances of each sample
};

// Squared distances from sample i to every sample j > i, written to row[j].
template <int D>
inline void squared_distances_after(const double* columns, Eigen::Index n, Eigen::Index d,
                                    Eigen::Index i, double* row) {
  const Eigen::Index dims = D > 0 ? D : d;
  {
    const double* column = columns;
    const double x = column[i];
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double diff = column[j] - x;
      row[j] = diff * diff;
    }
  }
  for (Eigen::Index c = 1; c < dims; ++c) {
    const double* column = columns + c * n;
    const double x = column[i];
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double diff = column[j] - x;
      row[j] += diff * diff;
    }
  }
}

// Writes the squared k-th nearest-other distance of every sample to `kth`. Each pair's distance
// is computed once (upper triangle) and offered to both rows' k-best lists.
template <int D>
void brute_force_kth_squared(SampleView samples, int k, BruteForceScratch scratch, double* kth) {
  const Eigen::Index n = samples.rows();
  const Eigen::Index d = samples.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index c = 0; c < d; ++c)
      scratch.columns[c * n + i] = samples(i, c);
  }
  std::fill(scratch.best, scratch.best + n * k, infinity);
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    squared_distances_after<D>(scratch.columns, n, d, i, scratch.row);
    double* best_i = scratch.best + i * k;
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double distance = scratch.row[j];
      if (distance < best_i[k - 1]) insert_sorted(best_i, k, distance);
      double* best_j = scratch.best + j * k;
      if (distance < best_j[k - 1]) insert_sorted(best_j, k, distance);
    }
  }
  for (Eigen::Index i = 0; i < n; ++i)
    kth[i] = scratch.best[i * k + k - 1];
}

// Compile-time dimensions let the compiler unroll the coordinate loop for the common small d.
void brute_force_dispatch(SampleView samples, int k, BruteForceScratch scratch, double* kth) {
  switch (samples.cols()) {
    case 1:
      return brute_force_kth_squared<1>(samples, k, scratch, kth);
    case 2:
      return brute_force_kth_squared<2>(samples, k, scratch, kth);
    case 3:
      return brute_force_kth_squared<3>(samples, k, scratch, kth);
    case 4:
      return brute_force_kth_squared<4>(samples, k, scratch, kth);
    case 6:
      return brute_force_kth_squared<6>(samples, k, scratch, kth);
    case 8:
      return brute_force_kth_squared<8>(samples, k, scratch, kth);
    case 16:
      return brute_force_kth_squared<16>(samples, k, scratch, kth);
    default:
      return brute_force_kth_squared<0>(samples, k, scratch, kth);
  }
}

// Branch-free kernel for small k: W rows at once in vector lanes, each lane keeping its k
// smallest squared distances in registers through a min/max insertion network. The search
// for a row's neighbours is data-independent, so clustered samples (trajectories that stand
// still) cost no branch mispredictions. It computes every squared distance as the kernel above
// (coordinates in order, (x_j - x_i)^2 is the same for either order) and selects the same k-th
// value, so both give identical estimates.
constexpr int network_max_k = 8;

template <class V, int W, int D, int K>
[[gnu::always_inline]] inline void network_kth_squared(const double* columns, Eigen::Index n,
                                                       Eigen::Index stride, double* kth) {
  const V inf = V{} + infinity;
  V index;
  for (int w = 0; w < W; ++w)
    index[w] = static_cast<double>(w);
  for (Eigen::Index i0 = 0; i0 < n; i0 += W) {
    V x[D];
    for (int c = 0; c < D; ++c)
      std::memcpy(&x[c], columns + c * stride + i0, sizeof(V));
    V best[K];
    for (int m = 0; m < K; ++m)
      best[m] = inf;
    const V self = index + static_cast<double>(i0);
    for (Eigen::Index j = 0; j < n; ++j) {
      V d2 = (columns[j] - x[0]) * (columns[j] - x[0]);
      for (int c = 1; c < D; ++c) {
        const V diff = columns[c * stride + j] - x[c];
        d2 += diff * diff;
      }
      V t = self == static_cast<double>(j) ? inf : d2;
      for (int m = 0; m < K; ++m) {
        const V low = t < best[m] ? t : best[m];
        t = t < best[m] ? best[m] : t;
        best[m] = low;
      }
    }
    for (int w = 0; w < W && i0 + w < n; ++w)
      kth[i0 + w] = best[K - 1][w];
  }
}

template <class V, int W, int D>
[[gnu::always_inline]] inline void network_dispatch_k(const double* columns, Eigen::Index n,
                                                      Eigen::Index stride, int k, double* kth) {
  static_assert(network_max_k == 8);
  switch (k) {
    case 1:
      return network_kth_squared<V, W, D, 1>(columns, n, stride, kth);
    case 2:
      return network_kth_squared<V, W, D, 2>(columns, n, stride, kth);
    case 3:
      return network_kth_squared<V, W, D, 3>(columns, n, stride, kth);
    case 4:
      return network_kth_squared<V, W, D, 4>(columns, n, stride, kth);
    case 5:
      return network_kth_squared<V, W, D, 5>(columns, n, stride, kth);
    case 6:
      return network_kth_squared<V, W, D, 6>(columns, n, stride, kth);
    case 7:
      return network_kth_squared<V, W, D, 7>(columns, n, stride, kth);
    default:
      return network_kth_squared<V, W, D, 8>(columns, n, stride, kth);
  }
}

template <class V, int W>
[[gnu::always_inline]] inline void network_dispatch(const double* columns, Eigen::Index n,
                                                    Eigen::Index d, Eigen::Index stride, int k,
                                                    double* kth) {
  switch (d) {
    case 1:
      return network_dispatch_k<V, W, 1>(columns, n, stride, k, kth);
    case 2:
      return network_dispatch_k<V, W, 2>(columns, n, stride, k, kth);
    case 3:
      return network_dispatch_k<V, W, 3>(columns, n, stride, k, kth);
    default:
      return network_dispatch_k<V, W, 4>(columns, n, stride, k, kth);
  }
}

// Vectors no wider than the target's registers: wider ones have their conditionals lowered
// element by element.
using Double2 = double __attribute__((vector_size(16)));
using Double4 = double __attribute__((vector_size(32)));
constexpr Eigen::Index network_max_d = 4;
constexpr Eigen::Index network_row_multiple = 8;  // the widest W

using Double8 = double __attribute__((vector_size(64)));

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx512f,avx512vl"))) void network_avx512(const double* columns,
                                                                Eigen::Index n, Eigen::Index d,
                                                                Eigen::Index stride, int k,
                                                                double* kth) {
  network_dispatch<Double8, 8>(columns, n, d, stride, k, kth);
}
__attribute__((target("avx2"))) void network_avx2(const double* columns, Eigen::Index n,
                                                  Eigen::Index d, Eigen::Index stride, int k,
                                                  double* kth) {
  network_dispatch<Double4, 4>(columns, n, d, stride, k, kth);
}
#endif

bool network_applies(SampleView samples, int k) {
  return k <= network_max_k && samples.cols() >= 1 && samples.cols() <= network_max_d;
}

using detail::EntropyKernel;

EntropyKernel best_network_kernel() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const EntropyKernel best =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl")
          ? EntropyKernel::network_avx512
          : (__builtin_cpu_supports("avx2") ? EntropyKernel::network_avx2
                                            : EntropyKernel::network_sse2);
  return best;
#else
  return EntropyKernel::network_sse2;
#endif
}

std::atomic<EntropyKernel> forced_kernel{EntropyKernel::automatic};

// `columns`: d x stride, the samples transposed and padded to a multiple of
// network_row_multiple rows with copies of row 0 (their results are dropped).
void network_kth(EntropyKernel kernel, const double* columns, Eigen::Index n, Eigen::Index d,
                 Eigen::Index stride, int k, double* kth) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (kernel == EntropyKernel::network_avx512) return network_avx512(columns, n, d, stride, k, kth);
  if (kernel == EntropyKernel::network_avx2) return network_avx2(columns, n, d, stride, k, kth);
#endif
  network_dispatch<Double2, 2>(columns, n, d, stride, k, kth);
}

// ---------------------------------------------------------------------------------------------
// KD-tree kernel (large N)
// ---------------------------------------------------------------------------------------------

// Zero-copy nanoflann dataset over row-major samples. `data` is re-pointed after the tree is
// built (see kd_tree_kth_squared).
struct RowMajorCloud {
  const double* data;
  std::size_t n;
  std::size_t d;

  std::size_t kdtree_get_point_count() const { return n; }
  double kdtree_get_pt(std::size_t index, std::size_t dim) const { return data[index * d + dim]; }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox& /*unused*/) const {
    return false;
  }
};

// Keeps only the ascending `capacity` smallest squared distances: the indices are never needed.
class KSmallestDistances {
 public:
  KSmallestDistances(double* dists, std::size_t capacity) : dists_(dists), capacity_(capacity) {
    dists_[capacity_ - 1] = infinity;
  }
  bool addPoint(double dist, std::uint32_t /*index*/) {
    std::size_t i = count_;
    while (i > 0 && dists_[i - 1] > dist) {
      if (i < capacity_) dists_[i] = dists_[i - 1];
      --i;
    }
    if (i < capacity_) dists_[i] = dist;
    if (count_ < capacity_) ++count_;
    return true;
  }
  double worstDist() const { return dists_[capacity_ - 1]; }
  bool full() const { return count_ == capacity_; }

 private:
  double* dists_;
  std::size_t capacity_;
  std::size_t count_ = 0;
};

// Leaf size 10 is nanoflann's default; 16 measured the same within noise and 32 about 1.4x
// slower (N = 1e5, d = 3, k = 5), so the default is kept.
constexpr std::size_t kd_leaf_size = 10;

// Squared k-th nearest-other distance of every sample (in tree order, which does not matter for
// a sum). Two measured speed-ups over a plain query loop: after building, the samples are copied
// in the tree's leaf order and the tree's index array is made the identity, so a leaf scan reads
// contiguous memory; and the queries run in that same order, so consecutive queries walk the
// same branches (warm caches). The tree stores only index ranges, cuts and boxes, so it stays
// valid under this relabelling.
template <int DIM>
void kd_tree_kth_squared(SampleView samples, int k, double* reordered, double* kth) {
  using Metric = nanoflann::L2_Simple_Adaptor<double, RowMajorCloud, double, std::uint32_t>;
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<Metric, RowMajorCloud, DIM, std::uint32_t>;
  const auto n = static_cast<std::size_t>(samples.rows());
  const auto d = static_cast<std::size_t>(samples.cols());
  RowMajorCloud cloud{samples.data(), n, d};
  Tree tree(static_cast<int>(d), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kd_leaf_size));

  for (std::size_t position = 0; position < n; ++position) {
    const double* source = samples.data() + std::size_t{tree.vAcc[position]} * d;
    std::copy(source, source + d, reordered + position * d);
    tree.vAcc[position] = static_cast<std::uint32_t>(position);
  }
  cloud.data = reordered;

  const std::size_t neighbours = static_cast<std::size_t>(k) + 1;  // the query itself is one
  double nearest[64];
  std::vector<double> nearest_heap;
  double* dists = nearest;
  if (neighbours > std::size(nearest)) {
    nearest_heap.resize(neighbours);
    dists = nearest_heap.data();
  }
  const nanoflann::SearchParams params;
  for (std::size_t position = 0; position < n; ++position) {
    KSmallestDistances result(dists, neighbours);
    tree.findNeighbors(result, reordered + position * d, params);
    kth[position] = result.worstDist();
  }
}

void kd_tree_dispatch(SampleView samples, int k, double* reordered, double* kth) {
  switch (samples.cols()) {
    case 1:
      return kd_tree_kth_squared<1>(samples, k, reordered, kth);
    case 2:
      return kd_tree_kth_squared<2>(samples, k, reordered, kth);
    case 3:
      return kd_tree_kth_squared<3>(samples, k, reordered, kth);
    case 4:
      return kd_tree_kth_squared<4>(samples, k, reordered, kth);
    default:
      return kd_tree_kth_squared<-1>(samples, k, reordered, kth);
  }
}

// ---------------------------------------------------------------------------------------------
// Choice of neighbour search
// ---------------------------------------------------------------------------------------------

// Measured crossover (bench_entropy BM_Crossover*: uniform samples in [0,1]^d, k = 5, one core
// of a 2.1 GHz AMD EPYC, Release, medians of 3). The KD-tree becomes faster than the O(N^2 d)
// kernel at about
//   d <= 2: N ~ 50,   d = 3..4: N ~ 120,   d = 5..6: N ~ 1000,   d = 7..8: N ~ 1600,
//   d = 9..16: beyond N = 6400 (brute force still 2x (d = 12) to 4x (d = 16) faster there).
// In high dimensions a KD-tree visits most leaves, so its cost approaches brute force plus
// tree overhead; for d > 8 the limit is an extrapolation, kept large on purpose. Clustered data
// (real trajectories) may favour the tree earlier; force NeighbourSearch::kd_tree if measured so.
Eigen::Index brute_force_limit(Eigen::Index d) {
  if (d <= 2) return 50;
  if (d <= 4) return 120;
  if (d <= 6) return 1000;
  if (d <= 8) return 1600;
  if (d <= 16) return 16000;
  return 30000;
}

bool use_brute_force(SampleView samples, NeighbourSearch search) {
  switch (search) {
    case NeighbourSearch::brute_force:
      return true;
    case NeighbourSearch::kd_tree:
      return false;
    case NeighbourSearch::automatic:
      break;
  }
  return samples.rows() < brute_force_limit(samples.cols());
}

// log of the volume of the d-dimensional unit ball, pi^(d/2) / Gamma(d/2 + 1).
double log_unit_ball_volume(Eigen::Index d) {
  const double half = 0.5 * static_cast<double>(d);
  return half * std::log(std::numbers::pi) - std::lgamma(half + 1.0);
}

// Turns squared k-th distances into the estimate (in place: kth becomes eps + floor).
double estimate_from_kth_squared(std::span<double> kth, SampleView samples,
                                 const EntropySettings& settings) {
  for (double& value : kth)
    value = std::sqrt(value) + settings.floor;
  const double n = static_cast<double>(samples.rows());
  const double mean_log = sum_of_logs(kth) / n;
  if (settings.estimator == EntropyEstimator::proxy) return mean_log;
  const double d = static_cast<double>(samples.cols());
  return boost::math::digamma(n) - boost::math::digamma(static_cast<double>(settings.k)) +
         log_unit_ball_volume(samples.cols()) + d * mean_log;
}

}  // namespace

std::string to_string(EntropyEstimator estimator) {
  switch (estimator) {
    case EntropyEstimator::proxy:
      return "proxy";
    case EntropyEstimator::kl:
      return "kl";
  }
  throw InvalidArgument("to_string: EntropyEstimator value " +
                        std::to_string(static_cast<int>(estimator)) + " is not an estimator");
}

EntropyEstimator entropy_estimator_from_string(const std::string& text) {
  if (text == "proxy") return EntropyEstimator::proxy;
  if (text == "kl") return EntropyEstimator::kl;
  throw InvalidArgument("entropy estimator '" + text + "' is not one of: proxy, kl");
}

std::string EntropySettings::validation_error() const {
  if (k < 1) {
    return "entropy: k = " + std::to_string(k) + " is invalid; expected k >= 1";
  }
  if (!std::isfinite(floor) || floor < 0.0) {
    return "entropy: floor = " + std::to_string(floor) +
           " is invalid; expected a finite floor >= 0";
  }
  if (estimator != EntropyEstimator::proxy && estimator != EntropyEstimator::kl) {
    return "entropy: estimator = " + std::to_string(static_cast<int>(estimator)) +
           " is invalid; expected one of: proxy, kl";
  }
  if (search != NeighbourSearch::automatic && search != NeighbourSearch::brute_force &&
      search != NeighbourSearch::kd_tree) {
    return "entropy: search = " + std::to_string(static_cast<int>(search)) +
           " is invalid; expected one of: automatic, brute_force, kd_tree";
  }
  return {};
}

namespace detail {

void force_entropy_kernel(EntropyKernel kernel) {
  // The enumerators are ordered by the instructions they need.
  const EntropyKernel best = best_network_kernel();
  if (kernel > best) {
    const char* names[] = {"automatic", "sorted-lists", "network-sse2", "network-avx2",
                           "network-avx512"};
    const auto index = static_cast<std::size_t>(kernel);
    throw InvalidArgument(invalid_field(
        "force_entropy_kernel", "kernel", index < std::size(names) ? names[index] : "?",
        std::string("a kernel this processor runs (up to ") + names[static_cast<int>(best)] + ")"));
  }
  forced_kernel.store(kernel, std::memory_order_relaxed);
}

EntropyKernel entropy_kernel() {
  const EntropyKernel forced = forced_kernel.load(std::memory_order_relaxed);
  return forced == EntropyKernel::automatic ? best_network_kernel() : forced;
}

}  // namespace detail

void EntropySettings::validate() const {
  std::string error = validation_error();
  if (!error.empty()) throw InvalidArgument(error);
}

double EntropyWorkspace::estimate(SampleView samples, const EntropySettings& settings) {
  settings.validate();
  check_samples_finite(samples);
  const Eigen::Index n = samples.rows();
  const Eigen::Index d = samples.cols();
  if (n <= settings.k) return 0.0;
  if (d == 0) {
    // No coordinate to measure a distance with (the kernels would read scratch memory).
    throw InvalidArgument(invalid_field(
        "entropy", "samples", std::to_string(n) + " rows x 0 columns",
        "at least one column when there are more rows than k = " + std::to_string(settings.k)));
  }
  const Eigen::Index k = settings.k;

  double* kth = nullptr;
  const bool brute_force = use_brute_force(samples, settings.search);
  const EntropyKernel kernel = detail::entropy_kernel();
  if (brute_force && kernel != EntropyKernel::sorted_lists &&
      network_applies(samples, settings.k)) {
    const Eigen::Index stride =
        (n + network_row_multiple - 1) / network_row_multiple * network_row_multiple;
    scratch_.resize(static_cast<std::size_t>(stride * d + n));
    double* columns = scratch_.data();
    for (Eigen::Index c = 0; c < d; ++c) {
      for (Eigen::Index i = 0; i < stride; ++i)
        columns[c * stride + i] = samples(i < n ? i : 0, c);
    }
    kth = scratch_.data() + stride * d;
    network_kth(kernel, columns, n, d, stride, settings.k, kth);
  } else if (brute_force) {
    scratch_.resize(static_cast<std::size_t>(n * (d + 2 + k)));
    BruteForceScratch scratch{scratch_.data(), scratch_.data() + d * n,
                              scratch_.data() + (d + 1) * n};
    kth = scratch_.data() + (d + 1 + k) * n;
    brute_force_dispatch(samples, settings.k, scratch, kth);
  } else {
    scratch_.resize(static_cast<std::size_t>(n * (d + 1)));
    kth = scratch_.data() + d * n;
    kd_tree_dispatch(samples, settings.k, scratch_.data(), kth);
  }
  return estimate_from_kth_squared(std::span<double>(kth, static_cast<std::size_t>(n)), samples,
                                   settings);
}

void EntropyWorkspace::release() {
  std::vector<double>().swap(scratch_);
}

namespace {

EntropyWorkspace& thread_workspace() {
  thread_local EntropyWorkspace workspace;
  return workspace;
}

}  // namespace

void detail::release_entropy_workspace() {
  thread_workspace().release();
}

double knn_entropy(SampleView samples, const EntropySettings& settings) {
  return thread_workspace().estimate(samples, settings);
}

double mean_knn_entropy(const std::vector<SampleMatrix>& sets, const EntropySettings& settings) {
  if (sets.empty()) return std::numeric_limits<double>::quiet_NaN();
  EntropyWorkspace& workspace = thread_workspace();
  double sum = 0.0;
  for (SampleView samples : sets)
    sum += workspace.estimate(samples, settings);
  return sum / static_cast<double>(sets.size());
}

}  // namespace moshape
