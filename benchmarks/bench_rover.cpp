// The rover domain's speed: one rollout, one NSGA-II generation with the entropy-bonus shaper,
// the split of a generation (rollouts, entropy, selection), and a whole 10,000-generation trial
// of Table 1 settings on exp1-wall.yaml (the target: at most 5 s on one core).
#include <benchmark/benchmark.h>

#include <chrono>
#include <exception>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <moshape/algorithms/mome.hpp>
#include <moshape/algorithms/nsga2.hpp>
#include <moshape/algorithms/variation.hpp>
#include <moshape/core/entropy.hpp>
#include <moshape/core/problem.hpp>
#include <moshape/problems/registry.hpp>
#include <moshape/problems/rover/registration.hpp>
#include <moshape/problems/rover/rover.hpp>
#include <moshape/runs/output_files.hpp>
#include <moshape/shaping/registry.hpp>

namespace {

using moshape::rover::RoverProblem;

const RoverProblem& exp1() {
  static const RoverProblem problem(moshape::rover::load_rover_scenario(
      std::string(MOSHAPE_ROVER_SCENARIOS) + "/exp1-wall.yaml"));
  return problem;
}

std::vector<moshape::Vector> genomes(std::size_t count) {
  moshape::Engine engine = moshape::make_engine(7);
  std::vector<moshape::Vector> out;
  for (std::size_t i = 0; i < count; ++i)
    out.push_back(exp1().sample_initial(engine));
  return out;
}

moshape::Nsga2 table1_nsga2() {
  moshape::Nsga2Settings settings;
  // Table 1: population 75 (NSGA-II accepts odd sizes: the last pair's second child is dropped).
  settings.population = moshape::rover::rover_defaults.population;
  settings.threads = 1;
  settings.variation = moshape::policy_variation({moshape::rover::rover_defaults.mutation_rate,
                                                  moshape::rover::rover_defaults.mutation_scale});
  return moshape::Nsga2(settings);
}

void BM_RoverRollout(benchmark::State& state) {
  const auto population = genomes(64);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(exp1().evaluate(population[i++ % population.size()]));
  }
  const double rover_steps =
      static_cast<double>(exp1().scenario().steps * exp1().scenario().rovers.size());
  state.counters["ns_per_rover_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * rover_steps,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}
BENCHMARK(BM_RoverRollout);

// One batch: policy_lanes episodes side by side (how PopulationEvaluator calls the problem), per
// build of the kernel (0: baseline x86-64, 1: AVX2 + FMA, 2: AVX-512 + FMA; all compute the
// same numbers).
void BM_RoverBatch(benchmark::State& state) {
  using moshape::rover::detail::KernelIsa;
  const KernelIsa isa = state.range(0) == 0   ? KernelIsa::baseline
                        : state.range(0) == 1 ? KernelIsa::avx2
                                              : KernelIsa::avx512;
  try {
    moshape::rover::detail::force_kernel_isa(isa);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const auto population = genomes(moshape::rover::policy_lanes);
  for (auto _ : state)
    benchmark::DoNotOptimize(exp1().evaluate_batch(population));
  moshape::rover::detail::force_kernel_isa(KernelIsa::automatic);
  const double rover_steps = static_cast<double>(
      exp1().scenario().steps * exp1().scenario().rovers.size() * moshape::rover::policy_lanes);
  state.counters["ns_per_rover_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * rover_steps,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}
BENCHMARK(BM_RoverBatch)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// Split of one generation: the 75 offspring rollouts, in batches as PopulationEvaluator runs
// them...
void BM_RoverGenerationRollouts(benchmark::State& state) {
  const auto population = genomes(75);
  for (auto _ : state)
    benchmark::DoNotOptimize(exp1().evaluate_batch(population));
}
BENCHMARK(BM_RoverGenerationRollouts)->Unit(benchmark::kMicrosecond);

// ...the entropy bonus of the merged 150 (one kNN entropy per individual). As in a run, the
// 75 survivors come back unchanged (the shaper's cache knows their entropies) while the 75
// offspring are new: two offspring sets alternate, so every offspring is a cache miss.
void BM_RoverGenerationEntropy(benchmark::State& state) {
  const auto population = genomes(225);
  std::vector<moshape::Vector> objectives;
  std::vector<moshape::SampleMatrix> all;
  for (const auto& genome : population) {
    moshape::Evaluation e = exp1().evaluate(genome);
    objectives.push_back(-e.objectives);
    all.push_back(std::move(e.behaviour));
  }
  moshape::ObjectiveMatrix raw(150, 2);
  std::vector<moshape::SampleMatrix> behaviours[2];
  for (std::size_t set = 0; set < 2; ++set) {
    for (std::size_t i = 0; i < 150; ++i) {
      const std::size_t source = i < 75 ? i : 75 * (set + 1) + (i - 75);
      raw.row(static_cast<Eigen::Index>(i)) = objectives[source].transpose();
      behaviours[set].push_back(all[source]);
    }
  }
  const std::vector<moshape::Sense> senses = exp1().senses();
  const auto shaper = moshape::builtin_shaper_registry().make("entropy-bonus:beta=0.05,k=5");
  std::size_t iteration = 0;
  for (auto _ : state) {
    const moshape::PopulationView view{raw, behaviours[iteration++ % 2], senses, 1, 0.5};
    benchmark::DoNotOptimize(shaper->shape(view));
  }
}
BENCHMARK(BM_RoverGenerationEntropy)->Unit(benchmark::kMicrosecond);

// The same without the cache's help: a fresh shaper, so all 150 entropies are computed.
void BM_RoverGenerationEntropyUncached(benchmark::State& state) {
  const auto population = genomes(150);
  moshape::ObjectiveMatrix raw(150, 2);
  std::vector<moshape::SampleMatrix> behaviours;
  for (std::size_t i = 0; i < population.size(); ++i) {
    const moshape::Evaluation e = exp1().evaluate(population[i]);
    raw.row(static_cast<Eigen::Index>(i)) = -e.objectives.transpose();
    behaviours.push_back(e.behaviour);
  }
  const std::vector<moshape::Sense> senses = exp1().senses();
  const auto prototype = moshape::builtin_shaper_registry().make("entropy-bonus:beta=0.05,k=5");
  for (auto _ : state) {
    const auto shaper = prototype->clone();
    const moshape::PopulationView view{raw, behaviours, senses, 1, 0.5};
    benchmark::DoNotOptimize(shaper->shape(view));
  }
}
BENCHMARK(BM_RoverGenerationEntropyUncached)->Unit(benchmark::kMicrosecond);

// ...the variation of the 75 offspring (policy mutation of copies of their parents)...
void BM_RoverGenerationVariation(benchmark::State& state) {
  const auto parents = genomes(75);
  const moshape::VariationSettings variation =
      moshape::policy_variation({moshape::rover::rover_defaults.mutation_rate,
                                 moshape::rover::rover_defaults.mutation_scale});
  const moshape::Bounds bounds = moshape::Problem(exp1()).bounds();
  moshape::Engine engine = moshape::make_engine(3);
  for (auto _ : state) {
    for (const auto& parent : parents) {
      moshape::Vector child = parent;
      variation.mutation->mutate(child, bounds, engine);
      benchmark::DoNotOptimize(child.data());
    }
  }
}
BENCHMARK(BM_RoverGenerationVariation)->Unit(benchmark::kMicrosecond);

// ...and NSGA-II's survival selection and ranking of the merged 150.
void BM_RoverGenerationSelection(benchmark::State& state) {
  const auto population = genomes(150);
  moshape::ObjectiveMatrix shaped(150, 2);
  for (std::size_t i = 0; i < population.size(); ++i) {
    shaped.row(static_cast<Eigen::Index>(i)) =
        -exp1().evaluate(population[i]).objectives.transpose();
    shaped(static_cast<Eigen::Index>(i), 0) -= 0.01 * static_cast<double>(i % 7);
  }
  for (auto _ : state) {
    const auto survivors = moshape::nsga2_survivors(shaped, 75);
    moshape::ObjectiveMatrix kept(75, 2);
    for (std::size_t i = 0; i < survivors.size(); ++i)
      kept.row(static_cast<Eigen::Index>(i)) = shaped.row(static_cast<Eigen::Index>(survivors[i]));
    benchmark::DoNotOptimize(moshape::crowded_ranking(kept));
  }
}
BENCHMARK(BM_RoverGenerationSelection)->Unit(benchmark::kMicrosecond);

// Whole generations of a Table 1 run (entropy-bonus shaping), averaged over `range(0)`.
void run_trial(benchmark::State& state, std::size_t generations) {
  const moshape::Nsga2 nsga2 = table1_nsga2();
  moshape::RunLimits limits;
  limits.generations = generations;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const auto shaper = moshape::builtin_shaper_registry().make("entropy-bonus:beta=0.05,k=5");
    benchmark::DoNotOptimize(nsga2.run(exp1(), *shaper, limits, seed++, {}));
  }
  state.counters["seconds_per_generation"] =
      benchmark::Counter(static_cast<double>(state.iterations() * generations),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_RoverGeneration(benchmark::State& state) {
  run_trial(state, 100);
}
BENCHMARK(BM_RoverGeneration)->Unit(benchmark::kMillisecond);

// MOME's bookkeeping in one generation of a Table 1-sized rover run (batch 75, QDax's 64 cells
// and fronts of 50, the team's final positions as descriptor), without the rollouts: /0 all of
// it, /1 drawing the 76 parents (a filled cell, then a member), /2 inserting 75 evaluated
// children (cell lookup and the cell's dominance checks), /3 the statistics MOME adds (MOQD
// score, coverage). The archive was filled by 2 000 random policies' evaluations; each iteration
// inserts the next 75 of 3 000 more (as children, they are moved in). Compare with
// BM_RoverGeneration's seconds_per_generation: the bound is 10 %.
void BM_MomeBookkeeping(benchmark::State& state) {
  moshape::ProblemRegistry problems;
  moshape::rover::register_rover_problem(problems);
  const moshape::Problem problem = exp1();
  const moshape::BehaviourDescriptor descriptor =
      problems.domain("rover").descriptors(problem).front();
  moshape::Engine cvt = moshape::make_engine(1);
  const moshape::ObjectiveMatrix centroids =
      moshape::cvt_centroids(64, descriptor.lower, descriptor.upper, 20000, cvt);
  const auto evaluated = [&](std::size_t count, std::uint64_t seed) {
    moshape::Engine engine = moshape::make_engine(seed);
    std::vector<moshape::MomeMember> members;
    for (std::size_t i = 0; i < count; ++i) {
      moshape::MomeMember member;
      member.genome = problem.sample_initial(engine);
      const moshape::Evaluation evaluation = problem.evaluate(member.genome);
      member.objectives = -evaluation.objectives;  // rewards, maximised
      member.descriptor = descriptor.describe(member.genome, evaluation);
      member.behaviour = evaluation.behaviour;
      members.push_back(std::move(member));
    }
    return members;
  };
  moshape::MomeArchive archive(centroids, descriptor.lower, descriptor.upper, 50);
  for (moshape::MomeMember& member : evaluated(2000, 3))
    archive.insert(std::move(member));
  const std::size_t filled = archive.size();
  // 40 generations' children, inserted in turn: the archive evolves as a run's does.
  const std::vector<moshape::MomeMember> pool = evaluated(40 * 75, 4);
  const moshape::Vector reference = moshape::Vector::Constant(2, 1.0);
  benchmark::DoNotOptimize(archive.moqd_score(reference));  // a run's archive knows its volumes
  moshape::Engine engine = moshape::make_engine(5);
  const int part = static_cast<int>(state.range(0));  // 0 all, 1 parents, 2 insertion, 3 metrics
  std::vector<moshape::MomeMember> batch;
  std::size_t next = 0;
  for (auto _ : state) {
    // Copies of the next 75 children, outside the timing (a run moves its children in).
    state.PauseTiming();
    batch.assign(pool.begin() + static_cast<std::ptrdiff_t>(next),
                 pool.begin() + static_cast<std::ptrdiff_t>(next + 75));
    next = (next + 75) % pool.size();
    state.ResumeTiming();
    if (part == 0 || part == 1) {
      std::vector<std::size_t> cells;
      for (std::size_t c = 0; c < archive.cell_count(); ++c) {
        if (!archive.cell(c).empty()) cells.push_back(c);
      }
      for (int i = 0; i < 76; ++i) {
        const auto& members = archive.cell(cells[moshape::uniform_index(engine, cells.size())]);
        benchmark::DoNotOptimize(&members[moshape::uniform_index(engine, members.size())].genome);
      }
    }
    if (part == 0 || part == 2) {
      for (moshape::MomeMember& child : batch)
        archive.insert(std::move(child));
    }
    if (part == 0 || part == 3) {
      benchmark::DoNotOptimize(archive.moqd_score(reference) + archive.coverage());
    }
  }
  state.counters["archive_members"] = static_cast<double>(filled);
}
BENCHMARK(BM_MomeBookkeeping)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

// One checkpoint of a Table 1 run (entropy-bonus shaping) at generation 20, as
// run_into_directory writes it: the optimizer's whole state serialised, then replaced atomically
// on disk (a temporary file, fsync, rename). `share_of_500_generations` divides its time by that
// of 500 generations of the same run, measured beside it (one checkpoint per 500 generations).
void BM_RoverCheckpoint(benchmark::State& state) {
  const moshape::Nsga2 nsga2 = table1_nsga2();
  moshape::RunLimits limits;
  limits.generations = 10000;
  const auto shaper = moshape::builtin_shaper_registry().make("entropy-bonus:beta=0.05,k=5");
  const auto optimizer = nsga2.start(exp1(), *shaper, limits, 1);
  for (int g = 0; g < 10; ++g)
    optimizer->step();
  const auto before = std::chrono::steady_clock::now();
  for (int g = 0; g < 10; ++g)
    optimizer->step();
  const double generation_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count() / 10.0;
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "moshape-bench-rover.checkpoint";
  std::size_t bytes = 0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    std::ostringstream out(std::ios::binary);
    optimizer->save(out);
    bytes = out.str().size();
    moshape::replace_whole_file(path, out.str());
  }
  const double checkpoint_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
      static_cast<double>(state.iterations());
  std::filesystem::remove(path);
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["share_of_500_generations"] = checkpoint_seconds / (500.0 * generation_seconds);
}
BENCHMARK(BM_RoverCheckpoint)->Unit(benchmark::kMillisecond);

// The target: one 10,000-generation trial, one iteration.
void BM_RoverTrial10k(benchmark::State& state) {
  run_trial(state, 10000);
}
BENCHMARK(BM_RoverTrial10k)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
