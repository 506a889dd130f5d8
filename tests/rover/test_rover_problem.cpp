// RoverProblem as a moshape problem: shapes, bounds, initial genomes, the policy kernel,
// determinism of whole runs and independence of the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/thread_caches.hpp>
#include <moshape/problems/rover/rover.hpp>
#include <moshape/shaping/registry.hpp>

#include "scripted.hpp"

namespace moshape::rover {
namespace {

static_assert(ProblemType<RoverProblem>);

RoverProblem exp1() {
  return RoverProblem(load_rover_scenario(testing::scenario_path("exp1-wall.yaml")));
}

TEST(RoverProblem, ShapesBoundsAndBlocks) {
  const RoverProblem problem = exp1();
  // Per rover: (12 + 1) * 16 + (16 + 1) * 16 + (16 + 1) * 2 = 514 parameters.
  EXPECT_EQ(problem.dimension(), 1028u);
  const Problem erased(problem);
  EXPECT_EQ(erased.dimension(), 1028);
  EXPECT_EQ(erased.senses(), (std::vector<Sense>{Sense::maximise, Sense::maximise}));
  EXPECT_EQ(erased.objective_names(), (std::vector<std::string>{"reward-a", "reward-b"}));
  EXPECT_EQ(erased.name(), "rover:exp1-wall");
  EXPECT_EQ(erased.bounds().upper[0], 1e6);
  const auto blocks = problem.agent_blocks();
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0], (std::pair<std::size_t, std::size_t>{0, 514}));
  EXPECT_EQ(blocks[1], (std::pair<std::size_t, std::size_t>{514, 1028}));
}

TEST(RoverProblem, InitialGenomesAreUniformWithinTheInitLimits) {
  Engine engine = make_engine(3);
  const Vector genome = exp1().sample_initial(engine);
  EXPECT_LE(genome.cwiseAbs().maxCoeff(), 0.2);
  EXPECT_GT(genome.cwiseAbs().maxCoeff(), 0.19);
}

TEST(RoverProblem, EvaluationIsDeterministicAndRecordsPositionsBeforeEachMove) {
  const RoverProblem problem = exp1();
  Engine engine = make_engine(5);
  const Vector genome = problem.sample_initial(engine);
  const Evaluation a = problem.evaluate(genome);
  const Evaluation b = problem.evaluate(genome);
  EXPECT_EQ(a.objectives, b.objectives);
  EXPECT_EQ(a.behaviour, b.behaviour);
  ASSERT_EQ(a.behaviour.rows(), 25);
  ASSERT_EQ(a.behaviour.cols(), 4);
  EXPECT_EQ(a.behaviour(0, 0), 5.0);
  EXPECT_EQ(a.behaviour(0, 3), 10.5);
  const Rollout full = problem.trajectory(genome);
  EXPECT_EQ(full.positions.rows(), 26);
  EXPECT_EQ(full.positions.topRows(25), a.behaviour);
  EXPECT_EQ(full.objectives, a.objectives);
  // Every move has length max_step (rescale mode) unless a wall or the border stops it.
  for (Eigen::Index t = 0; t < 25; ++t) {
    const double dx = full.positions(t + 1, 0) - full.positions(t, 0);
    const double dy = full.positions(t + 1, 1) - full.positions(t, 1);
    EXPECT_LE(std::hypot(dx, dy), 1.0 + 1e-12);
  }
  EXPECT_THROW(problem.evaluate(Vector::Zero(3)), InvalidArgument);
}

TEST(RoverPolicy, FastTanhMatchesTanh) {
  for (double x = -10; x <= 10; x += 0.01) {
    EXPECT_NEAR(fast_tanh(static_cast<float>(x)), std::tanh(x), 2e-6) << x;
  }
  EXPECT_EQ(fast_tanh(0.0f), 0.0f);
  EXPECT_LE(fast_tanh(100.0f), 1.0f);
}

// Eigen 3.4's generic_fast_tanh_float (Eigen/src/Core/MathFunctionsImpl.h) as compiled for FMA
// targets, transcribed step by step (pmin(a, b) is minps(b, a), as std::min(a, b): a NaN `a`
// passes through). fast_tanh runs the kernel's tanh in the baseline build (fmaf); the FMA builds
// are checked against it by RoverProblem.EveryKernelBuildComputesIdentically.
float eigen_fma_tanh(float a) {
  const float x = std::max(std::min(a, 7.99881172180175781f), -7.99881172180175781f);
  const float x2 = x * x;
  float p = std::fma(x2, -2.76076847742355e-16f, 2.00018790482477e-13f);
  p = std::fma(x2, p, -8.60467152213735e-11f);
  p = std::fma(x2, p, 5.12229709037114e-08f);
  p = std::fma(x2, p, 1.48572235717979e-05f);
  p = std::fma(x2, p, 6.37261928875436e-04f);
  p = std::fma(x2, p, 4.89352455891786e-03f);
  p = x * p;
  float q = std::fma(x2, 1.19825839466702e-06f, 1.18534705686654e-04f);
  q = std::fma(x2, q, 2.26843463243900e-03f);
  q = std::fma(x2, q, 4.89352518554385e-03f);
  return std::abs(a) < 0.0004f ? x : p / q;
}

TEST(RoverPolicy, FastTanhTakesEigensFmaSteps) {
  constexpr float infinity = std::numeric_limits<float>::infinity();
  constexpr float largest = std::numeric_limits<float>::max();
  std::vector<float> inputs = {0.0f,    -0.0f,    0.0004f,  -0.0004f, 0.00039999f, 1e-30f,
                               7.9988f, 7.999f,   -7.999f,  8.0f,     50.0f,       -50.0f,
                               largest, -largest, infinity, -infinity};
  for (int i = 0; i <= 40000; ++i)
    inputs.push_back(-10.0f + 0.0005f * static_cast<float>(i));
  int mismatches = 0;
  for (const float x : inputs) {
    const float expected = eigen_fma_tanh(x);
    if (std::bit_cast<std::uint32_t>(fast_tanh(x)) != std::bit_cast<std::uint32_t>(expected)) {
      if (++mismatches <= 5)
        ADD_FAILURE() << "x = " << x << ": " << fast_tanh(x) << " != " << expected;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_TRUE(std::isnan(fast_tanh(std::numeric_limits<float>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(eigen_fma_tanh(std::numeric_limits<float>::quiet_NaN())));
}

// Input c of lane l sits at c * policy_lanes + l.
std::vector<float> in_lanes(const std::vector<std::vector<float>>& per_lane) {
  std::size_t inputs = 0;
  for (const auto& lane : per_lane)
    inputs = std::max(inputs, lane.size());
  std::vector<float> out(inputs * policy_lanes, 0.0f);
  for (std::size_t l = 0; l < per_lane.size(); ++l)
    for (std::size_t c = 0; c < per_lane[l].size(); ++c)
      out[c * policy_lanes + l] = per_lane[l][c];
  return out;
}

TEST(RoverPolicy, NetworkMatchesAReferenceForwardPass) {
  PolicySettings settings;
  settings.hidden = {5, 3};
  const NetworkShape shape = network_shape(4, settings);
  const PolicyNetworks networks({shape});
  Engine engine = make_engine(9);
  const Vector genome = sample_policy_genome({shape}, settings, engine) * 4.0;
  std::vector<float> storage(networks.storage_size(), 0.0f);
  networks.load(genome.data(), 3, storage.data());
  const std::vector<float> input = {0.5f, -0.25f, 1.0f, 0.0f};
  const std::vector<float> lanes = in_lanes({{}, {}, {}, input});
  float output[2 * policy_lanes];
  networks.forward(0, storage.data(), lanes.data(), output);
  // Reference: genome layout is per layer W[out][in] then b, double precision, std::tanh.
  std::vector<double> x(input.begin(), input.end());
  std::size_t k = 0;
  for (std::size_t l = 0; l + 1 < shape.sizes.size(); ++l) {
    const std::size_t in = shape.sizes[l], out = shape.sizes[l + 1];
    std::vector<double> y(out, 0.0);
    for (std::size_t o = 0; o < out; ++o)
      for (std::size_t i = 0; i < in; ++i)
        y[o] += genome[static_cast<Eigen::Index>(k + o * in + i)] * x[i];
    k += in * out;
    for (std::size_t o = 0; o < out; ++o)
      y[o] = std::tanh(y[o] + genome[static_cast<Eigen::Index>(k + o)]);
    k += out;
    x = y;
  }
  EXPECT_NEAR(output[3], x[0], 1e-5);
  EXPECT_NEAR(output[policy_lanes + 3], x[1], 1e-5);
}

// A lane's outputs do not depend on what the other lanes hold.
TEST(RoverPolicy, LanesAreIndependentBitForBit) {
  for (const std::vector<std::size_t>& hidden :
       std::vector<std::vector<std::size_t>>{{16, 16}, {5, 3}, {8}, {}, {24, 9}}) {
    PolicySettings settings;
    settings.hidden = hidden;
    const std::vector<NetworkShape> shapes = {network_shape(12, settings),
                                              network_shape(7, settings)};
    const PolicyNetworks networks(shapes);
    Engine engine = make_engine(21);
    std::vector<Vector> genomes;
    std::vector<std::vector<float>> inputs;
    for (std::size_t l = 0; l < policy_lanes; ++l) {
      genomes.push_back(sample_policy_genome(shapes, settings, engine) * 5.0);
      std::vector<float> input(12);
      for (float& v : input)
        v = static_cast<float>(uniform(engine, -1.0, 1.0));
      inputs.push_back(input);
    }
    std::vector<float> all(networks.storage_size());
    for (std::size_t l = 0; l < policy_lanes; ++l)
      networks.load(genomes[l].data(), l, all.data());
    for (std::size_t rover = 0; rover < 2; ++rover) {
      std::vector<std::vector<float>> rover_inputs = inputs;
      for (auto& input : rover_inputs)
        input.resize(networks.layers(rover).front().inputs);
      const std::vector<float> together_in = in_lanes(rover_inputs);
      float together[2 * policy_lanes];
      networks.forward(rover, all.data(), together_in.data(), together);
      for (std::size_t l = 0; l < policy_lanes; ++l) {
        // Lane l alone, in lane 0, next to zeros.
        std::vector<float> alone(networks.storage_size(), 0.0f);
        networks.load(genomes[l].data(), 0, alone.data());
        const std::vector<float> alone_in = in_lanes({rover_inputs[l]});
        float single[2 * policy_lanes];
        networks.forward(rover, alone.data(), alone_in.data(), single);
        EXPECT_EQ(together[l], single[0]) << "lane " << l;
        EXPECT_EQ(together[policy_lanes + l], single[policy_lanes]) << "lane " << l;
      }
    }
  }
}

// evaluate_batch runs episodes side by side; each equals its evaluate() exactly.
TEST(RoverProblem, BatchEvaluationEqualsSingleEvaluations) {
  Engine engine = make_engine(5);
  std::vector<Vector> genomes;
  for (std::size_t i = 0; i < policy_lanes + 3; ++i)  // a full batch and a partial one
    genomes.push_back(exp1().sample_initial(engine) * (1.0 + static_cast<double>(i % 4)));
  const std::vector<Evaluation> batch = exp1().evaluate_batch(genomes);
  ASSERT_EQ(batch.size(), genomes.size());
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    const Evaluation single = exp1().evaluate(genomes[i]);
    EXPECT_EQ(batch[i].objectives, single.objectives) << i;
    EXPECT_EQ(batch[i].behaviour, single.behaviour) << i;
  }
  EXPECT_EQ(exp1().batch_size(), policy_lanes);
  const Problem erased(exp1());
  EXPECT_EQ(erased.batch_size(), policy_lanes);
  EXPECT_EQ(erased.evaluate_batch(genomes)[3].behaviour, batch[3].behaviour);
}

// Every build of the episode kernel the processor can run gives the same bits (baseline x86-64
// with the C library's fmaf, AVX2 + FMA, AVX-512 + FMA), on both shipped scenarios.
// release_thread_caches() frees the episode buffers (the rover library registers them) and a
// later batch, which allocates them again, gives the same bits.
TEST(RoverProblem, ReleasingThreadCachesBetweenBatchesChangesNothing) {
  const RoverProblem problem(load_rover_scenario(testing::scenario_path("exp1-wall.yaml")));
  Engine engine = make_engine(21);
  std::vector<Vector> genomes;
  for (std::size_t i = 0; i < policy_lanes + 5; ++i)
    genomes.push_back(problem.sample_initial(engine));
  const std::vector<Evaluation> first = problem.evaluate_batch(genomes);
  release_thread_caches();
  const std::vector<Evaluation> again = problem.evaluate_batch(genomes);
  ASSERT_EQ(again.size(), first.size());
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    EXPECT_EQ(again[i].objectives, first[i].objectives) << i;
    EXPECT_EQ(again[i].behaviour, first[i].behaviour) << i;
  }
}

TEST(RoverProblem, EveryKernelBuildComputesIdentically) {
  for (const char* file : {"exp1-wall.yaml", "exp2-temporal.yaml"}) {
    const RoverProblem problem(load_rover_scenario(testing::scenario_path(file)));
    Engine engine = make_engine(8);
    std::vector<Vector> genomes;
    for (std::size_t i = 0; i < policy_lanes + 3; ++i)
      genomes.push_back(problem.sample_initial(engine) * (1.0 + 3.0 * static_cast<double>(i % 3)));
    detail::force_kernel_isa(detail::KernelIsa::baseline);
    const std::vector<Evaluation> reference = problem.evaluate_batch(genomes);
    std::size_t compared = 0;
    for (const auto isa : {detail::KernelIsa::avx2, detail::KernelIsa::avx512}) {
      try {
        detail::force_kernel_isa(isa);
      } catch (const InvalidArgument&) {
        continue;  // this processor cannot run it
      }
      EXPECT_EQ(detail::kernel_isa(), isa);
      const std::vector<Evaluation> results = problem.evaluate_batch(genomes);
      for (std::size_t i = 0; i < genomes.size(); ++i) {
        EXPECT_EQ(results[i].objectives, reference[i].objectives) << file << " genome " << i;
        EXPECT_EQ(results[i].behaviour, reference[i].behaviour) << file << " genome " << i;
      }
      ++compared;
    }
    detail::force_kernel_isa(detail::KernelIsa::automatic);
    RecordProperty(std::string("builds_compared_") + file, static_cast<int>(compared));
  }
}

RunResult short_run(std::size_t threads, std::uint64_t seed) {
  Nsga2Settings settings;
  settings.population = 8;
  settings.threads = threads;
  settings.variation = policy_variation({0.75, 0.5});
  RunLimits limits;
  limits.generations = 4;
  const auto shaper = builtin_shaper_registry().make("entropy-bonus:beta=0.05,k=5");
  return Nsga2(settings).run(exp1(), *shaper, limits, seed, {});
}

TEST(RoverProblem, WholeRunsAreDeterministicForAnyThreadCount) {
  const RunResult one = short_run(1, 11);
  const RunResult again = short_run(1, 11);
  const RunResult two = short_run(2, 11);
  EXPECT_EQ(one.objectives, again.objectives);
  EXPECT_EQ(one.objectives, two.objectives);
  ASSERT_EQ(one.genomes.size(), two.genomes.size());
  for (std::size_t i = 0; i < one.genomes.size(); ++i) {
    EXPECT_EQ(one.genomes[i], two.genomes[i]);
    EXPECT_EQ(one.behaviours[i], two.behaviours[i]);
  }
}

}  // namespace
}  // namespace moshape::rover
