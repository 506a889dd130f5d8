// kNN entropy: the small-N kernel of the rover case (one estimate per individual per
// generation), the large-N KD-tree path against a plain nanoflann query loop, and the
// brute-force / KD-tree crossover behind NeighbourSearch::automatic.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include <nanoflann.hpp>

#include <moshape/core/entropy.hpp>
#include <moshape/core/random.hpp>

namespace {

using moshape::SampleMatrix;

// Built once per (n, d) and cached: the smoke test runs every case with a tiny min-time.
const SampleMatrix& uniform_samples(Eigen::Index n, Eigen::Index d) {
  static std::map<std::pair<Eigen::Index, Eigen::Index>, SampleMatrix> cache;
  auto [it, inserted] = cache.try_emplace({n, d});
  if (inserted) {
    auto engine = moshape::make_engine(static_cast<std::uint64_t>(n * 131 + d));
    it->second.resize(n, d);
    for (Eigen::Index i = 0; i < it->second.size(); ++i) {
      it->second.data()[i] = moshape::uniform01(engine);
    }
  }
  return it->second;
}

// The rover case: N = 25..200 samples of d = 2..16 features, k = 5, the paper's proxy.
void BM_EntropySmall(benchmark::State& state) {
  const SampleMatrix& samples = uniform_samples(state.range(0), state.range(1));
  moshape::EntropyWorkspace workspace;
  const moshape::EntropySettings settings;
  for (auto _ : state)
    benchmark::DoNotOptimize(workspace.estimate(samples, settings));
  state.SetItemsProcessed(state.iterations());  // items_per_second = estimates per second
}
BENCHMARK(BM_EntropySmall)->ArgsProduct({{25, 50, 100, 200}, {2, 4, 8, 16}});

// Same through knn_entropy (thread-local workspace), to show the convenience costs nothing.
void BM_EntropySmallFreeFunction(benchmark::State& state) {
  const SampleMatrix& samples = uniform_samples(state.range(0), state.range(1));
  const moshape::EntropySettings settings;
  for (auto _ : state)
    benchmark::DoNotOptimize(moshape::knn_entropy(samples, settings));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EntropySmallFreeFunction)->Args({25, 4});

void BM_EntropyLarge(benchmark::State& state) {
  const SampleMatrix& samples = uniform_samples(state.range(0), state.range(1));
  moshape::EntropyWorkspace workspace;
  moshape::EntropySettings settings;
  settings.k = 5;
  for (auto _ : state)
    benchmark::DoNotOptimize(workspace.estimate(samples, settings));
  state.SetItemsProcessed(state.iterations() * state.range(0));  // points per second
}
BENCHMARK(BM_EntropyLarge)->Args({10000, 3})->Args({100000, 3})->Unit(benchmark::kMillisecond);

// Baseline: a straightforward nanoflann KD-tree (default leaf size 10, runtime dimension) over
// the same row-major data, one knnSearch of k + 1 neighbours per point, summing the logs of the
// k-th other distances. Tree construction is timed too, as it is in moshape's estimate.
struct PlainCloud {
  const SampleMatrix* samples;
  std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(samples->rows()); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return (*samples)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(dim));
  }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox& /*unused*/) const {
    return false;
  }
};

double plain_nanoflann_proxy(const SampleMatrix& samples, int k) {
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PlainCloud>,
                                                   PlainCloud>;
  const PlainCloud cloud{&samples};
  Tree tree(static_cast<int>(samples.cols()), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  const auto neighbours = static_cast<std::size_t>(k) + 1;
  std::vector<std::uint32_t> indices(neighbours);
  std::vector<double> squared(neighbours);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < samples.rows(); ++i) {
    tree.knnSearch(samples.row(i).data(), neighbours, indices.data(), squared.data());
    sum += std::log(std::sqrt(squared[neighbours - 1]) + 1e-12);
  }
  return sum / static_cast<double>(samples.rows());
}

void BM_PlainNanoflannLarge(benchmark::State& state) {
  const SampleMatrix& samples = uniform_samples(state.range(0), state.range(1));
  for (auto _ : state)
    benchmark::DoNotOptimize(plain_nanoflann_proxy(samples, 5));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_PlainNanoflannLarge)
    ->Args({10000, 3})
    ->Args({100000, 3})
    ->Unit(benchmark::kMicrosecond);

// Crossover of the two searches (the measurement behind NeighbourSearch::automatic).
void crossover_case(benchmark::State& state, moshape::NeighbourSearch search) {
  const SampleMatrix& samples = uniform_samples(state.range(0), state.range(1));
  moshape::EntropyWorkspace workspace;
  moshape::EntropySettings settings;
  settings.search = search;
  for (auto _ : state)
    benchmark::DoNotOptimize(workspace.estimate(samples, settings));
  state.SetItemsProcessed(state.iterations());
}
void BM_CrossoverBruteForce(benchmark::State& state) {
  crossover_case(state, moshape::NeighbourSearch::brute_force);
}
void BM_CrossoverKdTree(benchmark::State& state) {
  crossover_case(state, moshape::NeighbourSearch::kd_tree);
}
void crossover_arguments(benchmark::internal::Benchmark* benchmark) {
  for (const int d : {2, 3, 4}) {
    for (const int n : {25, 50, 100, 200, 400})
      benchmark->Args({n, d});
  }
  for (const int d : {5, 6, 8, 12, 16}) {
    for (const int n : {400, 1600, 6400})
      benchmark->Args({n, d});
  }
}
BENCHMARK(BM_CrossoverBruteForce)->Apply(crossover_arguments)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CrossoverKdTree)->Apply(crossover_arguments)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
