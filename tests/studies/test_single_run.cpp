#include <moshape/studies/single_run.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

namespace fs = std::filesystem;

RunConfig small_run(const std::string& problem, const std::string& shaping) {
  RunConfig config;
  config.problem = problem;
  config.population = 16;
  config.generations = 15;
  config.shaping = shaping;
  config.seed = 5;
  return config;
}

std::vector<double> hypervolumes(const SingleRunOutcome& outcome) {
  std::vector<double> values;
  for (const GenerationStats& g : outcome.generations)
    values.push_back(g.hypervolume);
  return values;
}

TEST(SingleRun, SameSeedGivesTheSameLogAndFrontForAnyThreadCount) {
  ShaperRegistry registry = builtin_shaper_registry();
  RunConfig config = small_run("zdt2", "novelty-bonus:k=4");
  const SingleRunOutcome one = execute_run(config, registry);
  config.threads = 2;
  const SingleRunOutcome two = execute_run(config, registry);
  EXPECT_EQ(hypervolumes(one), hypervolumes(two));
  EXPECT_EQ(one.result.objectives, two.result.objectives);
}

TEST(SingleRun, ResolvesTheShapingSpecAndReferencePoint) {
  ShaperRegistry registry = builtin_shaper_registry();
  const SingleRunOutcome outcome = execute_run(small_run("zdt1", "entropy-bonus"), registry);
  EXPECT_EQ(outcome.resolved.shaping,
            "entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12");
  EXPECT_EQ(outcome.resolved.reference_point, (std::vector<double>{1.1, 1.1}));
  EXPECT_EQ(outcome.generations.size(), 16u);
  EXPECT_EQ(outcome.generations.back().evaluations, 16u * 16u);
}

TEST(SingleRun, OutputsAreStagedAndAFailedWriteLeavesNothing) {
  ShaperRegistry registry = builtin_shaper_registry();
  const SingleRunOutcome outcome = execute_run(small_run("zdt1", "none"), registry);
  const fs::path dir = fs::temp_directory_path() / "moshape_single_run_outputs";
  fs::remove_all(dir);
  write_run_outputs(dir.string(), outcome);
  for (const char* file : {"front.csv", "genomes.csv", "generations.csv", "run.yaml"}) {
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  }
  EXPECT_FALSE(fs::exists(dir.string() + ".partial"));
  EXPECT_THAT([&] { write_run_outputs(dir.string(), outcome); },
              testing::ThrowsMessage<Error>(testing::HasSubstr("already exists and is not empty")));
  fs::remove_all(dir);
  // A parent that is a file: the staging directory cannot be made, nothing is left behind.
  const fs::path file = fs::temp_directory_path() / "moshape_single_run_file";
  std::ofstream(file) << "x";
  EXPECT_ANY_THROW(write_run_outputs((file / "run").string(), outcome));
  EXPECT_FALSE(fs::exists(file.string() + "/run.partial"));
  fs::remove(file);
}

}  // namespace
}  // namespace moshape
