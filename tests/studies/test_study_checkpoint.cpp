// A study with checkpoint_every: a trial killed mid-way (SIGKILL) or cancelled resumes from its
// checkpoint (trials/<id>/seed-<r>.checkpoint) and the study ends with the files of an
// uninterrupted one, timing columns aside.
#include <moshape/studies/study.hpp>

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

#include <moshape/core/random.hpp>

#include "studies/study_test_support.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;
using testing_support::contents;

class StudyCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("moshape_study_checkpoint_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    spec_ = (root_ / "long.yaml").string();
    std::ofstream(spec_) << "problems:\n"
                            "  - scenario: " MOSHAPE_ROVER_SCENARIOS
                            "/exp1-wall.yaml\n"
                            "shaping: ['entropy-bonus:beta=0.05,k=5']\n"
                            "budget: {generations: 1500}\n"
                            "seeds: [3]\n"
                            "log_every: 10\n"
                            "checkpoint_every: 100\n";
  }
  void TearDown() override { fs::remove_all(root_); }
  StudyOutcome run(const std::string& dir, const CancelToken* cancel = nullptr) {
    std::ostringstream out;
    StudyOptions options;
    options.jobs = 1;
    options.cancel = cancel;
    return run_study(spec_, (root_ / dir).string(), options, out);
  }
  fs::path checkpoint_of(const std::string& dir) {
    const Study study = read_study((root_ / dir).string());
    return root_ / dir / (trial_path(study.configurations[0].id, 3) + ".checkpoint");
  }
  fs::path root_;
  std::string spec_;
};

// Killed at 60 % of its one long trial, the study resumes from the trial's checkpoint (it does
// not start the trial again: the checkpoint is there, and the resumed trial's log continues it).
TEST_F(StudyCheckpoint, KilledAtSixtyPercentOfALongTrialItResumesFromTheCheckpoint) {
  const auto started = std::chrono::steady_clock::now();
  ASSERT_EQ(run("clean").ran, 1u);
  const double clean_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      run("killed");
    } catch (...) {
      _exit(2);
    }
    _exit(0);
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(0.6 * clean_seconds));
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, WNOHANG), 0) << "the study ended before 60 % of its time";
  kill(child, SIGKILL);
  waitpid(child, &status, 0);
  const fs::path checkpoint = checkpoint_of("killed");
  ASSERT_TRUE(fs::exists(checkpoint));
  EXPECT_EQ(run("killed").ran, 1u);
  EXPECT_FALSE(fs::exists(checkpoint));
  EXPECT_EQ(contents(root_ / "clean"), contents(root_ / "killed"));
}

// Killed with SIGKILL at 5 random moments (a fixed-seed engine, each in the first sixth of the
// clean study's time, so each lands), every attempt resuming the trial from its checkpoint.
TEST_F(StudyCheckpoint, KilledAtRandomMomentsItEndsWithTheUninterruptedFiles) {
  const auto started = std::chrono::steady_clock::now();
  run("clean");
  const double clean_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  Engine engine = make_engine(41);
  std::size_t landed = 0;
  for (int k = 0; k < 5; ++k) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        run("killed");
      } catch (...) {
        _exit(2);
      }
      _exit(0);
    }
    std::this_thread::sleep_for(
        std::chrono::duration<double>(clean_seconds * uniform(engine, 0.03, 0.16)));
    int status = 0;
    if (waitpid(child, &status, WNOHANG) != 0) break;  // it finished first
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
    ++landed;
  }
  EXPECT_EQ(landed, 5u);
  run("killed");
  EXPECT_EQ(contents(root_ / "clean"), contents(root_ / "killed"));
}

TEST_F(StudyCheckpoint, ACancelledStudyReportsItAndResumes) {
  run("clean");
  CancelToken cancel;
  // Cancelled once the trial has written its first checkpoint (it is surely under way).
  std::thread canceller([&] {
    for (int i = 0; i < 6000; ++i) {
      try {
        if (fs::exists(root_ / "cut" / "study.yaml") && fs::exists(checkpoint_of("cut"))) break;
      } catch (const std::exception&) {
        // study.yaml is being written: look again
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    cancel.request();
  });
  const StudyOutcome cancelled = run("cut", &cancel);
  canceller.join();
  EXPECT_EQ(cancelled.cancelled, 1u);
  EXPECT_EQ(cancelled.failed, 0u);
  EXPECT_TRUE(fs::exists(checkpoint_of("cut")));
  EXPECT_FALSE(fs::exists(root_ / "cut" / "failures.csv"));
  const StudyOutcome resumed = run("cut");
  EXPECT_EQ(resumed.cancelled, 0u);
  EXPECT_EQ(resumed.ran, 1u);
  EXPECT_EQ(contents(root_ / "clean"), contents(root_ / "cut"));
}

}  // namespace
}  // namespace moshape
