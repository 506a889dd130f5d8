// Population-sized hypervolume: the 50-200 point sets an algorithm computes inside its loop.
// Each case cycles through 300 distinct sets of one (n, m) cell, one set per iteration, so no
// input repeats within 300 calls (a repeated set lets the processor learn it: see
// docs/results/performance.md). The sets are those of `moshape generate --kind sphere -n N -m M
// --sets 300 --seed 1`, reference 1.1 in every objective.
//
// Where the time of `moshape hv` goes on such a file, per part:
//   BM_small_kernel   the hypervolume of one set (the library call, checks included);
//   BM_small_parse    reading the file's text of 300 sets into matrices;
//   BM_small_print    writing 300 values as `moshape hv` prints them, by std::to_chars;
//   BM_small_command  the whole command in-process on that text (parse, checks, kernel, output);
//                     process start-up is the rest of a launch.
// The last three time all 300 sets per iteration.
// With -DMOSHAPE_MOOCORE_DIR=<a checkout's c/ directory, built by its Makefile> the binary also
// times moocore's fpli_hv on the same sets in the same run (BM_small_moocore), and every moocore
// case fails unless both values agree to 1e-12 relative. moocore is no dependency: its objects
// are linked from the user's own build, never copied here.

#include <benchmark/benchmark.h>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <moshape/cli/cli.hpp>
#include <moshape/core/benchmark_sets.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/point_set.hpp>
#include <moshape/core/random.hpp>

#ifdef MOSHAPE_HAVE_MOOCORE
extern "C" double fpli_hv(const double* data, std::size_t n, std::uint_fast8_t dim,
                          const double* ref);
#endif

namespace {

constexpr int kSets = 300;

struct Cell {
  std::vector<moshape::ObjectiveMatrix> sets;
  moshape::Vector reference;
  std::string text;  // the sets as `moshape generate` writes them
  std::string reference_text;
  std::vector<double> values;  // moshape's hypervolume of each set
};

const Cell& cell(std::int64_t n, std::int64_t m) {
  static std::map<std::pair<std::int64_t, std::int64_t>, std::unique_ptr<Cell>> cache;
  auto& slot = cache[{n, m}];
  if (!slot) {
    slot = std::make_unique<Cell>();
    moshape::Engine engine = moshape::make_engine(1);
    for (int s = 0; s < kSets; ++s)
      slot->sets.push_back(moshape::point_set_of_kind("sphere", n, m, engine));
    slot->reference = moshape::Vector::Constant(m, 1.1);
    std::ostringstream text;
    moshape::write_point_sets(text, slot->sets);
    slot->text = text.str();
    for (std::int64_t k = 0; k < m; ++k)
      slot->reference_text += (k ? " 1.1" : "1.1");
    for (const auto& set : slot->sets)
      slot->values.push_back(moshape::hypervolume(set, slot->reference));
  }
  return *slot;
}

void label(benchmark::State& state) {
  state.counters["n"] = static_cast<double>(state.range(0));
  state.counters["m"] = static_cast<double>(state.range(1));
}

void BM_small_kernel(benchmark::State& state) {
  const Cell& data = cell(state.range(0), state.range(1));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(moshape::hypervolume(data.sets[i], data.reference));
    i = i + 1 == data.sets.size() ? 0 : i + 1;
  }
  label(state);
}

void BM_small_parse(benchmark::State& state) {
  const Cell& data = cell(state.range(0), state.range(1));
  for (auto _ : state) {
    std::istringstream in(data.text);
    benchmark::DoNotOptimize(moshape::read_point_sets(in, "bench"));
  }
  state.SetItemsProcessed(state.iterations() * kSets);
  label(state);
}

void BM_small_print(benchmark::State& state) {
  const Cell& data = cell(state.range(0), state.range(1));
  for (auto _ : state) {
    std::string out;
    char digits[32];
    for (double value : data.values) {
      out.append(
          digits,
          std::to_chars(digits, digits + sizeof digits, value, std::chars_format::general, 17).ptr);
      out += '\n';
    }
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations() * kSets);
  label(state);
}

void BM_small_command(benchmark::State& state) {
  const Cell& data = cell(state.range(0), state.range(1));
  const std::vector<std::string> args = {"moshape", "hv", "-r", data.reference_text};
  for (auto _ : state) {
    std::istringstream in(data.text);
    std::ostringstream out, err;
    if (moshape::cli::run_cli(args, {in, out, err}) != 0) {
      state.SkipWithError(("moshape hv failed: " + err.str()).c_str());
      break;
    }
    benchmark::DoNotOptimize(out.str());
  }
  state.SetItemsProcessed(state.iterations() * kSets);
  label(state);
}

#ifdef MOSHAPE_HAVE_MOOCORE
void BM_small_moocore(benchmark::State& state) {
  const Cell& data = cell(state.range(0), state.range(1));
  const auto m = static_cast<std::uint_fast8_t>(state.range(1));
  for (std::size_t s = 0; s < data.sets.size(); ++s) {
    const double theirs = fpli_hv(data.sets[s].data(), static_cast<std::size_t>(state.range(0)), m,
                                  data.reference.data());
    if (!(std::abs(theirs - data.values[s]) <= 1e-12 * std::abs(theirs))) {
      state.SkipWithError(("set " + std::to_string(s) + ": moocore " + std::to_string(theirs) +
                           " against moshape " + std::to_string(data.values[s]))
                              .c_str());
      return;
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fpli_hv(data.sets[i].data(), static_cast<std::size_t>(state.range(0)),
                                     m, data.reference.data()));
    i = i + 1 == data.sets.size() ? 0 : i + 1;
  }
  label(state);
}
#endif

void cells(benchmark::internal::Benchmark* bench) {
  bench->ArgNames({"n", "m"});
  for (std::int64_t n : {50, 100, 200}) {
    for (std::int64_t m : {2, 3, 4, 5, 6})
      bench->Args({n, m});
  }
}

}  // namespace

BENCHMARK(BM_small_kernel)->Apply(cells);
#ifdef MOSHAPE_HAVE_MOOCORE
BENCHMARK(BM_small_moocore)->Apply(cells);
#endif
BENCHMARK(BM_small_parse)->Apply(cells);
BENCHMARK(BM_small_print)->Apply(cells);
BENCHMARK(BM_small_command)->Apply(cells);

BENCHMARK_MAIN();
