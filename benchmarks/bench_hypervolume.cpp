// Exact hypervolume: moshape against pagmo2 on the table of (n, m) cells; exclusive
// contributions and the k smallest contributors on the contributions' table. Input: n
// points on the unit-sphere front (sphere_front_sample), reference 1.1 in every objective.
// The pagmo2 cases run on identical points and fail (SkipWithError) if the values disagree.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include <moshape/core/benchmark_sets.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/random.hpp>

#ifdef MOSHAPE_HAVE_PAGMO
#include <pagmo/utils/hypervolume.hpp>
#endif

namespace {

constexpr double kReference = 1.1;

struct Input {
  moshape::ObjectiveMatrix points;
  moshape::Vector reference;
};

// Inputs are built once per (n, m), outside every timed loop (the smoke test runs each case
// once, so generating the data dominates otherwise).
const Input& input(std::int64_t n, std::int64_t m) {
  static std::map<std::pair<std::int64_t, std::int64_t>, std::unique_ptr<Input>> cache;
  auto& slot = cache[{n, m}];
  if (!slot) {
    moshape::Engine engine = moshape::make_engine(static_cast<std::uint64_t>(1000 * n + m));
    slot = std::make_unique<Input>(Input{moshape::sphere_front_sample(n, m, engine),
                                         moshape::Vector::Constant(m, kReference)});
  }
  return *slot;
}

void set_counters(benchmark::State& state, double value) {
  state.counters["hv"] = value;
  state.counters["n"] = static_cast<double>(state.range(0));
  state.counters["m"] = static_cast<double>(state.range(1));
}

void BM_moshape(benchmark::State& state) {
  const Input& data = input(state.range(0), state.range(1));
  double value = 0.0;
  for (auto _ : state) {
    value = moshape::hypervolume(data.points, data.reference);
    benchmark::DoNotOptimize(value);
  }
  set_counters(state, value);
}

// Exclusive contributions of every point (moocore's `hv -c` is the peer, timed outside this
// binary: see docs/results/performance.md). The counter is the sum of the contributions.
void BM_moshape_contributions(benchmark::State& state) {
  const Input& data = input(state.range(0), state.range(1));
  double sum = 0.0;
  for (auto _ : state) {
    const moshape::Vector c = moshape::hypervolume_contributions(data.points, data.reference);
    sum = c.sum();
    benchmark::DoNotOptimize(sum);
  }
  set_counters(state, sum);
}

// The k = n / 10 smallest contributors, one SMS-EMOA-style truncation query.
void BM_moshape_smallest_contributors(benchmark::State& state) {
  const Input& data = input(state.range(0), state.range(1));
  const auto k = static_cast<std::size_t>(state.range(0) / 10);
  for (auto _ : state) {
    auto smallest = moshape::smallest_contributors(data.points, data.reference, k);
    benchmark::DoNotOptimize(smallest.data());
  }
  set_counters(state, static_cast<double>(k));
}

#ifdef MOSHAPE_HAVE_PAGMO
void BM_pagmo2(benchmark::State& state) {
  const Input& data = input(state.range(0), state.range(1));
  std::vector<pagmo::vector_double> points(static_cast<std::size_t>(data.points.rows()));
  for (Eigen::Index i = 0; i < data.points.rows(); ++i) {
    points[static_cast<std::size_t>(i)].assign(data.points.row(i).data(),
                                               data.points.row(i).data() + data.points.cols());
  }
  const pagmo::hypervolume hv(points, false);
  const pagmo::vector_double reference(data.reference.data(),
                                       data.reference.data() + data.reference.size());
  double value = 0.0;
  for (auto _ : state) {
    value = hv.compute(reference);
    benchmark::DoNotOptimize(value);
  }
  const double ours = moshape::hypervolume(data.points, data.reference);
  if (std::abs(value - ours) > 1e-10 * std::abs(ours)) {
    state.SkipWithError("pagmo2 and moshape hypervolumes differ by more than 1e-10 relative");
  }
  set_counters(state, value);
}
#endif

// The table: (n, m), and a population-sized 4-D set (100, 4), where fixed costs count.
void table(benchmark::internal::Benchmark* bench) {
  const std::vector<std::pair<std::int64_t, std::int64_t>> cells = {
      {10000, 2}, {100000, 2}, {1000000, 2}, {10000, 3}, {100000, 3}, {100, 4},
      {1000, 4},  {10000, 4},  {1000, 5},    {100, 8},   {100, 10}};
  bench->ArgNames({"n", "m"})->Unit(benchmark::kMillisecond);
  for (const auto& [n, m] : cells)
    bench->Args({n, m});
}

// The contributions' table (the issue's): (n, m).
void contribution_table(benchmark::internal::Benchmark* bench) {
  const std::vector<std::pair<std::int64_t, std::int64_t>> cells = {
      {10000, 2}, {100000, 2}, {10000, 3}, {1000, 4}, {300, 5}};
  bench->ArgNames({"n", "m"})->Unit(benchmark::kMillisecond);
  for (const auto& [n, m] : cells)
    bench->Args({n, m});
}

}  // namespace

BENCHMARK(BM_moshape)->Apply(table);
BENCHMARK(BM_moshape_contributions)->Apply(contribution_table);
BENCHMARK(BM_moshape_smallest_contributors)->Apply(contribution_table);
#ifdef MOSHAPE_HAVE_PAGMO
BENCHMARK(BM_pagmo2)->Apply(table);
#endif

BENCHMARK_MAIN();
