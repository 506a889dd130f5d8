// Non-dominated sorting: moshape (Jensen-style O(N log N) for two objectives, ENS-BS above)
// against pagmo2's fast non-dominated sorting (Deb 2002) on the same uniform random points.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include <moshape/core/pareto.hpp>
#include <moshape/core/random.hpp>

#ifdef MOSHAPE_HAVE_PAGMO
#include <pagmo/types.hpp>
#include <pagmo/utils/multi_objective.hpp>
#endif

namespace {

using moshape::ObjectiveMatrix;

// Uniform points in [0, 1]^m, built once per (n, m) outside the timed loops.
const ObjectiveMatrix& uniform_points(Eigen::Index n, Eigen::Index m) {
  static std::map<std::pair<Eigen::Index, Eigen::Index>, ObjectiveMatrix> cache;
  auto [it, inserted] = cache.try_emplace({n, m});
  if (inserted) {
    auto engine = moshape::make_engine(static_cast<std::uint64_t>(n * 17 + m));
    it->second.resize(n, m);
    for (Eigen::Index i = 0; i < it->second.size(); ++i) {
      it->second.data()[i] = moshape::uniform01(engine);
    }
  }
  return it->second;
}

void sort_arguments(benchmark::internal::Benchmark* benchmark) {
  benchmark->ArgNames({"N", "m"});
  for (const int m : {2, 3, 5}) {
    for (const int n : {200, 1000, 10000})
      benchmark->Args({n, m});
  }
}

void BM_NonDominatedSort(benchmark::State& state) {
  const ObjectiveMatrix& points = uniform_points(state.range(0), state.range(1));
  for (auto _ : state)
    benchmark::DoNotOptimize(moshape::non_dominated_sort(points));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_NonDominatedSort)->Apply(sort_arguments)->Unit(benchmark::kMicrosecond);

void BM_CrowdingDistanceOfFirstFront(benchmark::State& state) {
  const ObjectiveMatrix& points = uniform_points(state.range(0), state.range(1));
  const auto front = moshape::non_dominated_sort(points).front();
  for (auto _ : state)
    benchmark::DoNotOptimize(moshape::crowding_distance(points, front));
  state.counters["front_size"] = static_cast<double>(front.size());
}
BENCHMARK(BM_CrowdingDistanceOfFirstFront)->Apply(sort_arguments)->Unit(benchmark::kMicrosecond);

#ifdef MOSHAPE_HAVE_PAGMO
const std::vector<pagmo::vector_double>& pagmo_points(Eigen::Index n, Eigen::Index m) {
  static std::map<std::pair<Eigen::Index, Eigen::Index>, std::vector<pagmo::vector_double>> cache;
  auto [it, inserted] = cache.try_emplace({n, m});
  if (inserted) {
    const ObjectiveMatrix& points = uniform_points(n, m);
    for (Eigen::Index i = 0; i < n; ++i) {
      it->second.emplace_back(points.row(i).data(), points.row(i).data() + m);
    }
  }
  return it->second;
}

void BM_PagmoFastNonDominatedSorting(benchmark::State& state) {
  const auto& points = pagmo_points(state.range(0), state.range(1));
  for (auto _ : state)
    benchmark::DoNotOptimize(pagmo::fast_non_dominated_sorting(points));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_PagmoFastNonDominatedSorting)->Apply(sort_arguments)->Unit(benchmark::kMicrosecond);
#endif

}  // namespace

BENCHMARK_MAIN();
