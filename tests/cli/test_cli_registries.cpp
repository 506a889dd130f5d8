// moshape algorithms / problems, and `moshape run` naming algorithms and problems by spec
// strings, a plug-in's among them.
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

#include "cli/cli_test_support.hpp"

namespace moshape::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::run;
using testing::slurp;

class CliRegistries : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("moshape_cli_registries_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliRegistries, ListsAlgorithmsAndProblemsWithTheirParameters) {
  const auto algorithms = run({"algorithms"});
  EXPECT_EQ(algorithms.status, 0) << algorithms.err;
  EXPECT_THAT(algorithms.out, HasSubstr("  nsga2: NSGA-II"));
  EXPECT_THAT(algorithms.out, HasSubstr("      survival=crowding  "));
  EXPECT_THAT(algorithms.out, HasSubstr("      archive=0  archive size"));
  const auto problems = run({"problems"});
  EXPECT_EQ(problems.status, 0) << problems.err;
  EXPECT_THAT(problems.out, HasSubstr("  dtlz2: DTLZ benchmark"));
  EXPECT_THAT(problems.out, HasSubstr("      objectives=0  objectives (0 = 3)"));
  EXPECT_THAT(problems.out, HasSubstr("  rover: "));
  EXPECT_THAT(problems.out, HasSubstr("read from a file (--scenario)"));
  // A plug-in's are listed beside the built-ins.
  const auto more = run({"problems", "--plugin", MOSHAPE_TEST_PLUGIN_COMPONENTS});
  EXPECT_THAT(more.out, HasSubstr("  two-spheres: two shifted spheres"));
  EXPECT_THAT(run({"algorithms", "--plugin", MOSHAPE_TEST_PLUGIN_COMPONENTS}).out,
              HasSubstr("  random-search: "));
  EXPECT_THAT(run({"algorithms", "--help"}).out, HasSubstr("population=N"));
}

TEST_F(CliRegistries, RunTakesSpecStringsAndRefusesTwoWaysOfSayingOneThing) {
  const auto dtlz =
      run({"run", "--problem", "dtlz2:objectives=4", "--algorithm", "spea2:archive=6",
           "--population", "10", "--generations", "3", "--out", (dir_ / "a").string()});
  ASSERT_EQ(dtlz.status, 0) << dtlz.err;
  const std::string yaml = slurp(dir_ / "a/run.yaml");
  EXPECT_THAT(yaml, HasSubstr("problem: dtlz2\n"));
  EXPECT_THAT(yaml, HasSubstr("objectives: 4\n"));
  EXPECT_THAT(yaml, HasSubstr("algorithm: spea2:archive=6\n"));
  EXPECT_THAT(slurp(dir_ / "a/front.csv"), HasSubstr("member,f1,f2,f3,f4,count\n"));
  // The spec's population with --population: refused, naming both as typed.
  const auto both = run({"run", "--algorithm", "nsga2:population=20", "--population", "30", "--out",
                         (dir_ / "b").string()});
  EXPECT_EQ(both.status, 1);
  EXPECT_THAT(both.err, HasSubstr("algorithm 'nsga2:population=20' and --population = 30 both "
                                  "set population; give one of them"));
  EXPECT_FALSE(fs::exists(dir_ / "b"));
  const auto objectives = run({"run", "--problem", "dtlz2:objectives=4", "--objectives", "5",
                               "--out", (dir_ / "c").string()});
  EXPECT_THAT(objectives.err, HasSubstr("problem 'dtlz2:objectives=4' and --objectives = 5"));
  const auto unknown =
      run({"run", "--algorithm", "nsga2:survivl=crowding", "--out", (dir_ / "d").string()});
  EXPECT_THAT(unknown.err, HasSubstr("algorithm 'nsga2' has no parameter 'survivl'; its "
                                     "parameters: survival, duplicates"));
  EXPECT_FALSE(fs::exists(dir_ / "d"));
}

TEST_F(CliRegistries, RunsAPluginAlgorithmOnAPluginProblem) {
  const auto result = run({"run", "--plugin", MOSHAPE_TEST_PLUGIN_COMPONENTS, "--problem",
                           "two-spheres:variables=2", "--algorithm", "random-search:restart=0.5",
                           "--population", "6", "--generations", "4", "--mutation-probability",
                           "0.5", "--out", (dir_ / "a").string()});
  ASSERT_EQ(result.status, 0) << result.err;
  const std::string yaml = slurp(dir_ / "a/run.yaml");
  EXPECT_THAT(yaml, HasSubstr("problem: two-spheres\n"));
  EXPECT_THAT(yaml, HasSubstr("variables: 2\n"));
  EXPECT_THAT(yaml, HasSubstr("algorithm: random-search:restart=0.5\n"));
  EXPECT_THAT(yaml, HasSubstr("reference_point: [8, 8]\n"));
  // run.yaml repeats it, the plug-in recorded with it.
  const auto again =
      run({"run", "--config", (dir_ / "a/run.yaml").string(), "--out", (dir_ / "b").string()});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(slurp(dir_ / "a/genomes.csv"), slurp(dir_ / "b/genomes.csv"));
  // Without the plug-in the names are unknown, and the message lists what exists.
  const auto missing = run({"run", "--problem", "two-spheres", "--out", (dir_ / "c").string()});
  EXPECT_THAT(missing.err, HasSubstr("problem = 'two-spheres' is unknown; expected one of:"));
}

}  // namespace
}  // namespace moshape::cli

namespace moshape::cli {
namespace {

// Ctrl-C (SIGINT) on `moshape run`: it stops at the next generation, says what it kept and how
// to resume, and exits 130; the same command then resumes and ends with the files of a run that
// was never interrupted.
TEST_F(CliRegistries, InterruptedRunSaysWhatItKeptAndResumes) {
  const std::string scenario = std::string(MOSHAPE_ROVER_SCENARIOS) + "/exp1-wall.yaml";
  const std::vector<std::string> args = {
      "run", "--scenario", scenario, "--generations", "3000", "--checkpoint-every",
      "50",  "--seed",     "2",      "--out"};
  auto with_out = [&](const std::string& out) {
    std::vector<std::string> all = args;
    all.push_back((dir_ / out).string());
    return all;
  };
  ASSERT_EQ(run(with_out("clean")).status, 0);
  const fs::path err = dir_ / "stderr.txt";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const auto result = run(with_out("cut"));
    std::ofstream(err) << result.err;
    _exit(result.status);
  }
  // The first checkpoint shows the run is under way (its signal handlers are in place).
  const fs::path checkpoint = fs::path(dir_ / "cut").string() + ".checkpoint";
  for (int i = 0; i < 6000 && !fs::exists(checkpoint); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(checkpoint));
  kill(child, SIGINT);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_THAT(slurp(err), HasSubstr("moshape run: cancelled after generation "));
  EXPECT_THAT(slurp(err), HasSubstr((dir_ / "cut").string() + ".checkpoint resumes it"));
  EXPECT_FALSE(fs::exists(dir_ / "cut"));
  const auto resumed = run(with_out("cut"));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_THAT(resumed.err, HasSubstr("resuming from"));
  EXPECT_EQ(slurp(dir_ / "clean/genomes.csv"), slurp(dir_ / "cut/genomes.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "cut.checkpoint"));
}

}  // namespace
}  // namespace moshape::cli
