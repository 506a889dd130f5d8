// Checkpoints of a run into a directory: cancelled or killed at any moment, the same run into
// the same directory resumes and ends with the files of an uninterrupted run, byte for byte but
// for the seconds column; a checkpoint of another run, another version or a cut one is refused.
#include <moshape/runs/single_run.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <moshape/core/errors.hpp>
#include <moshape/core/random.hpp>
#include <moshape/runs/registries.hpp>

#include "studies/study_test_support.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing_support::slurp;

class Checkpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("moshape_checkpoint_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

ResolvedRun synthetic_run(const std::string& shaping = "novelty-bonus:k=3,archive=30,add=3",
                          std::size_t every = 7) {
  RunConfig config;
  config.problem = "zdt1:variables=6";
  config.population = 12;
  config.generations = 40;
  config.shaping = shaping;
  config.checkpoint_every = every;
  config.seed = 4;
  return resolve_run(config, builtin_registries());
}

// The seconds column is the only part allowed to differ.
void expect_same_run(const fs::path& a, const fs::path& b) {
  for (const char* file : {"front.csv", "genomes.csv", "run.yaml"})
    EXPECT_EQ(slurp(a / file), slurp(b / file)) << file;
  EXPECT_EQ(testing_support::without_timing(a / "generations.csv"),
            testing_support::without_timing(b / "generations.csv"));
}

TEST_F(Checkpoint, ACancelledRunLeavesItsCheckpointAndResumesExactly) {
  const ResolvedRun run = synthetic_run();
  run_into_directory(run, (root_ / "clean").string(), {}, 3, {});
  const std::string dir = (root_ / "cut").string();
  const std::string checkpoint = checkpoint_path(dir);
  EXPECT_EQ(checkpoint, dir + ".checkpoint");
  // Cancelled three times, at generations 5, 18 and 31, between checkpoints and on one.
  for (std::size_t at : {5u, 18u, 31u}) {
    CancelToken cancel;
    const Observer stop = [&](const GenerationStats& stats) {
      if (stats.generation == at) cancel.request();
    };
    try {
      run_into_directory(run, dir, stop, 3, {checkpoint, run.config.checkpoint_every, &cancel});
      FAIL() << "not cancelled at " << at;
    } catch (const RunCancelled& cancelled) {
      EXPECT_EQ(cancelled.generation(), at);
      EXPECT_EQ(cancelled.checkpoint(), checkpoint);
      EXPECT_THAT(cancelled.what(), HasSubstr("resumes it"));
    }
    EXPECT_TRUE(fs::exists(checkpoint));
    EXPECT_FALSE(fs::exists(dir));  // nothing half-written
  }
  const SingleRunOutcome outcome =
      run_into_directory(run, dir, {}, 3, {checkpoint, run.config.checkpoint_every, nullptr});
  EXPECT_EQ(outcome.generations.size(), 41u);
  EXPECT_FALSE(fs::exists(checkpoint));  // done with once the run is in place
  expect_same_run(root_ / "clean", dir);
  // Nothing else is left beside the run.
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(root_)) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 2u);
}

TEST_F(Checkpoint, AForeignOrCutCheckpointIsRefusedAndKept) {
  const ResolvedRun run = synthetic_run("none", 5);
  const std::string dir = (root_ / "run").string();
  const std::string checkpoint = checkpoint_path(dir);
  CancelToken cancel;
  const Observer stop = [&](const GenerationStats& stats) {
    if (stats.generation == 12) cancel.request();
  };
  EXPECT_THROW(run_into_directory(run, dir, stop, 1, {checkpoint, 5, &cancel}), RunCancelled);
  const std::string bytes = slurp(checkpoint);
  // Another run (another seed) into the same directory.
  const ResolvedRun other = with_seed(run, 99);
  EXPECT_THAT(
      [&] {
        run_into_directory(other, dir, {}, 1, {checkpoint, 5, nullptr});
      },
      ::testing::ThrowsMessage<InvalidArgument>(
          HasSubstr(checkpoint + ": a checkpoint of run " + run.identity + ", not of this run (" +
                    other.identity + "); delete it to start the run afresh")));
  EXPECT_TRUE(fs::exists(checkpoint));
  EXPECT_FALSE(fs::exists(dir));
  // Cut anywhere: refused, never used.
  for (std::size_t cut : {std::size_t{3}, bytes.size() / 3, bytes.size() - 8}) {
    std::ofstream(checkpoint, std::ios::binary) << bytes.substr(0, cut);
    EXPECT_THAT(
        [&] {
          run_into_directory(run, dir, {}, 1, {checkpoint, 5, nullptr});
        },
        ::testing::ThrowsMessage<InvalidArgument>(HasSubstr(checkpoint + ": at byte")))
        << cut;
    EXPECT_FALSE(fs::exists(dir));
  }
  // Not a checkpoint at all.
  std::ofstream(checkpoint) << "hello";
  EXPECT_THAT(
      [&] {
        run_into_directory(run, dir, {}, 1, {checkpoint, 5, nullptr});
      },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr(checkpoint + ": at byte")));
}

TEST_F(Checkpoint, WhatCannotBeCheckpointedIsRefusedByName) {
  struct Opaque final : Shaper {
    std::string spec() const override { return "opaque"; }
    ObjectiveMatrix shape(const PopulationView& view) override { return view.raw; }
    std::unique_ptr<Shaper> clone() const override { return std::make_unique<Opaque>(); }
  };
  Registries registries = builtin_registries();
  registries.shapers.add({"opaque",
                          "raw objectives, no word on its memory",
                          {},
                          [](const ShaperParameters&) -> std::unique_ptr<Shaper> {
                            return std::make_unique<Opaque>();
                          }});
  RunConfig config;
  config.population = 8;
  config.generations = 5;
  config.shaping = "opaque";
  const ResolvedRun run = resolve_run(config, registries);
  const std::string dir = (root_ / "run").string();
  EXPECT_THAT(
      [&] {
        run_into_directory(run, dir, {}, 1, {checkpoint_path(dir), 2, nullptr});
      },
      ::testing::ThrowsMessage<InvalidArgument>(
          HasSubstr("checkpoint_every = 2 needs a shaping rule that can save its state; "
                    "'opaque' implements neither")));
  EXPECT_FALSE(fs::exists(dir));
  // Without checkpoints every N generations it runs (a cancel would leave no checkpoint).
  run_into_directory(run, dir, {}, 1, {checkpoint_path(dir), 0, nullptr});
  EXPECT_TRUE(fs::exists(fs::path(dir) / "front.csv"));
}

// A 2 000-generation rover run (Table 1 settings but the length) killed with SIGKILL at random
// moments — 5 by default, MOSHAPE_KILL_COUNT=N for more — each attempt resuming from the last
// checkpoint, ends with the uninterrupted run's files byte for byte (seconds aside). The moments
// come from a fixed-seed engine, spread over the first sixth of the clean run's time, so that
// each lands while the run is still going.
TEST_F(Checkpoint, ARoverRunKilledAtRandomMomentsResumesToTheSameFiles) {
  const char* count = std::getenv("MOSHAPE_KILL_COUNT");
  const std::size_t kills = count ? std::stoul(count) : 5;
  RunConfig config =
      RunConfig::rover_defaults(std::string(MOSHAPE_ROVER_SCENARIOS) + "/exp1-wall.yaml");
  config.generations = 2000;
  config.shaping = "entropy-bonus:beta=0.05,k=5";
  config.checkpoint_every = 50;
  config.seed = 11;
  const ResolvedRun run = resolve_run(config, builtin_registries());
  const auto started = std::chrono::steady_clock::now();
  run_into_directory(run, (root_ / "clean").string(), {}, 10, {});
  const double clean_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  const std::string dir = (root_ / "killed").string();
  const RunCheckpoints checkpoints{checkpoint_path(dir), 50, nullptr};
  Engine engine = make_engine(23);
  std::size_t landed = 0;
  for (std::size_t k = 0; k < kills; ++k) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        run_into_directory(run, dir, {}, 10, checkpoints);
      } catch (...) {
        _exit(2);
      }
      _exit(0);
    }
    const double moment = clean_seconds * uniform(engine, 0.02, 0.16);
    std::this_thread::sleep_for(std::chrono::duration<double>(moment));
    int status = 0;
    if (waitpid(child, &status, WNOHANG) == 0) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      ++landed;
    } else {
      ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
      break;  // it finished first
    }
    EXPECT_FALSE(fs::exists(fs::path(dir) / "front.csv"));
  }
  EXPECT_EQ(landed, kills);
  EXPECT_TRUE(fs::exists(checkpoints.path));
  run_into_directory(run, dir, {}, 10, checkpoints);
  expect_same_run(root_ / "clean", dir);
  EXPECT_EQ(slurp(root_ / "clean" / "trajectories.csv"), slurp(fs::path(dir) / "trajectories.csv"));
  EXPECT_FALSE(fs::exists(checkpoints.path));
  // The killed attempts' staging directories are gone once the run is in place.
  for (const auto& entry : fs::directory_iterator(root_))
    EXPECT_EQ(entry.path().filename().string().find(".partial-"), std::string::npos);
}

}  // namespace
}  // namespace moshape
