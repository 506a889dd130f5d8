// moshape run --scenario, --refine and moshape render, end to end.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "cli/cli_test_support.hpp"

namespace moshape::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::run;
using testing::slurp;

const std::string exp1 = std::string(MOSHAPE_ROVER_SCENARIOS) + "/exp1-wall.yaml";

std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// Sets an environment variable for its lifetime, then puts the old value (or its absence) back.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
    const char* old = std::getenv(name);
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnvironment() {
    if (had_) {
      setenv(name_, old_.c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

class CliRover : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("moshape_cli_rover_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliRover, ScenarioRunUsesTable1DefaultsAndWritesTrajectories) {
  const auto result = run({"run", "--scenario", exp1, "--generations", "3", "--shaping",
                           "entropy-bonus:beta=0.05,k=5", "--out", (dir_ / "a").string()});
  ASSERT_EQ(result.status, 0) << result.err;
  const std::string yaml = slurp(dir_ / "a/run.yaml");
  EXPECT_THAT(yaml, HasSubstr("population: 75"));
  EXPECT_THAT(yaml, HasSubstr("mutation: policy"));
  EXPECT_THAT(yaml, HasSubstr("crossover: none"));
  EXPECT_THAT(yaml, HasSubstr("reference_point: [0, 0]"));
  EXPECT_THAT(slurp(dir_ / "a/front.csv"),
              ::testing::StartsWith("member,reward-a,reward-b,count\n"));
  const std::string trajectories = slurp(dir_ / "a/trajectories.csv");
  ASSERT_THAT(trajectories, ::testing::StartsWith("member,step,rover,x,y\n"));
  // 26 positions (25 steps + the final one) x 2 rovers per front member.
  const std::size_t members = line_count(slurp(dir_ / "a/front.csv")) - 1;
  EXPECT_EQ(line_count(trajectories) - 1, members * 26 * 2);
  // Each distinct objective vector once, and front_size counts exactly those rows.
  std::istringstream rows(slurp(dir_ / "a/front.csv"));
  std::string row;
  std::getline(rows, row);
  std::set<std::string> points;
  while (std::getline(rows, row))
    EXPECT_TRUE(points.insert(row.substr(row.find(',') + 1)).second) << row;
  EXPECT_THAT(result.out, HasSubstr("front_size " + std::to_string(members) + "\n"));
  EXPECT_EQ(line_count(slurp(dir_ / "a/genomes.csv")) - 1, members);
}

TEST_F(CliRover, EntropyRulesOnOneSampleBehavioursWarnBeforeTheRun) {
  const auto result = run({"run", "--problem", "zdt1", "--population", "8", "--generations", "1",
                           "--shaping", "entropy-objective", "--out", (dir_ / "a").string()});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err,
            "moshape run: warning: shaping 'entropy-objective:k=5,estimator=proxy,floor=1e-12' "
            "changes nothing on problem 'zdt1': its behaviour has one sample per individual, so "
            "the kNN entropy is 0; novelty-bonus compares behaviours across the population "
            "instead\n");
  const auto rover = run({"run", "--scenario", exp1, "--generations", "1", "--population", "8",
                          "--shaping", "entropy-bonus", "--out", (dir_ / "b").string()});
  ASSERT_EQ(rover.status, 0) << rover.err;
  EXPECT_EQ(rover.err, "");
  const auto novelty = run({"run", "--problem", "zdt1", "--population", "8", "--generations", "1",
                            "--shaping", "novelty-bonus", "--out", (dir_ / "c").string()});
  EXPECT_EQ(novelty.err, "");
}

TEST_F(CliRover, RerunFromRunYamlIsIdentical) {
  ASSERT_EQ(
      run({"run", "--scenario", exp1, "--population", "12", "--generations", "4", "--crossover",
           "sbx-per-agent", "--crossover-eta", "15", "--out", (dir_ / "a").string()})
          .status,
      0);
  const auto again =
      run({"run", "--config", (dir_ / "a/run.yaml").string(), "--out", (dir_ / "b").string()});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(slurp(dir_ / "a/trajectories.csv"), slurp(dir_ / "b/trajectories.csv"));
}

TEST_F(CliRover, AfterRunRefinementAddsOneRowAndCountsItsEvaluations) {
  const auto result =
      run({"run", "--problem", "zdt1", "--population", "20", "--generations", "10", "--refine",
           "bobyqa:members=3,budget=20", "--out", (dir_ / "a").string()});
  ASSERT_EQ(result.status, 0) << result.err;
  const std::string log = slurp(dir_ / "a/generations.csv");
  EXPECT_THAT(log, HasSubstr("refinement_evaluations,refinement_nonfinite,entropy,igd,igd_plus,"
                             "epsilon\n"));
  EXPECT_EQ(line_count(log), 1u + 11u + 1u);  // header, generations 0..10, the refined row
  EXPECT_THAT(slurp(dir_ / "a/run.yaml"), HasSubstr("refine: bobyqa:every=0,members=3,budget=20"));
}

TEST_F(CliRover, BadSpecsAndFilesAreErrorsNamingThem) {
  const std::string out = (dir_ / "a").string();
  EXPECT_THAT(run({"run", "--refine", "newton", "--out", out}).err, HasSubstr("refine: "));
  EXPECT_THAT(run({"run", "--crossover", "sbx-per-agent", "--generations", "1", "--out", out}).err,
              HasSubstr("crossover = 'sbx-per-agent' needs a multi-agent problem (a rover "
                        "scenario, --scenario)"));
  std::ofstream(dir_ / "bad.yaml") << "world:\n  size: [20, x]\n";
  const auto bad = run({"run", "--scenario", (dir_ / "bad.yaml").string(), "--out", out});
  EXPECT_EQ(bad.status, 1);
  EXPECT_THAT(bad.err, HasSubstr("bad.yaml"));
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliRover, RenderDrawsTheScenarioAndARunsPaths) {
  ASSERT_EQ(run({"run", "--scenario", exp1, "--population", "8", "--generations", "2", "--out",
                 (dir_ / "a").string()})
                .status,
            0);
  const auto result = run({"render", "--scenario", exp1, "--run", (dir_ / "a").string(), "--out",
                           (dir_ / "map.png").string()});
  ASSERT_EQ(result.status, 0) << result.err;
  std::ifstream png(dir_ / "map.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_EQ(run({"render", "--scenario", exp1, "--run", dir_.string(), "--out", "x.png"}).err,
            "moshape render: --run = '" + dir_.string() +
                "' is invalid; expected the directory of a rover run (" +
                (dir_ / "trajectories.csv").string() + " does not exist)\n");
  // The picture's format and title are checked before the script runs.
  EXPECT_EQ(run({"render", "--scenario", exp1, "--out", "x.txt"}).err,
            "moshape render: --out = 'x.txt' is invalid; expected a file ending in .png, .svg or "
            ".pdf (no extension: PNG)\n");
  EXPECT_EQ(
      run({"render", "--scenario", exp1, "--title", std::string(5000, 't'), "--out", "x.png"}).err,
      "moshape render: --title = '" + std::string(57, 't') +
          "...' is invalid; expected one line of at most 200 characters\n");
  EXPECT_FALSE(fs::exists("x.txt"));
  // SVG and PDF by the extension, as --help says.
  const fs::path svg = dir_ / "map.SVG";
  ASSERT_EQ(run({"render", "--scenario", exp1, "--out", svg.string()}).status, 0);
  EXPECT_THAT(slurp(svg), HasSubstr("<svg"));
  EXPECT_EQ(run({"render", "--scenario", exp1, "--members", "1,x", "--out", "x.png"}).err,
            "moshape render: --members = '1,x' is invalid; expected comma-separated front member "
            "indices, e.g. 0,3,7\n");
  // Members the run's front does not hold, and a scenario that is not the run's, are refused
  // before the script runs.
  const std::string a = (dir_ / "a").string();
  const auto members = run({"render", "--scenario", exp1, "--run", a, "--members", "9999", "--out",
                            (dir_ / "m.png").string()});
  EXPECT_EQ(members.status, 1);
  EXPECT_THAT(members.err, ::testing::StartsWith("moshape render: --members = '9999' is invalid; "
                                                 "expected members of the run's front: "));
  const std::string exp2 = std::string(MOSHAPE_ROVER_SCENARIOS) + "/exp2-temporal.yaml";
  EXPECT_EQ(run({"render", "--scenario", exp2, "--run", a, "--out", (dir_ / "m.png").string()}).err,
            "moshape render: --scenario = '" + exp2 +
                "' is invalid; expected the scenario of run '" + a + "' (it differs from " +
                (dir_ / "a" / "scenario.yaml").string() + ")\n");
  EXPECT_FALSE(fs::exists(dir_ / "m.png"));
}

// The geometry file gets a fresh name (mkstemps) and is removed on every path: a link planted at
// the name it used to have (moshape-geometry-<pid>.json) is neither followed nor removed.
TEST_F(CliRover, RenderWritesAFreshTemporaryFileAndRemovesIt) {
  const fs::path tmp = dir_ / "tmp";
  fs::create_directories(tmp);
  const fs::path victim = dir_ / "victim.txt";
  std::ofstream(victim) << "keep";
  const fs::path planted = tmp / ("moshape-geometry-" + std::to_string(getpid()) + ".json");
  fs::create_symlink(victim, planted);
  testing::CliResult drawn;
  testing::CliResult failed;
  {
    const ScopedEnvironment temporary_directory("TMPDIR", tmp.string());
    drawn = run({"render", "--scenario", exp1, "--out", (dir_ / "map.png").string()});
    failed =
        run({"render", "--scenario", exp1, "--out", (dir_ / "no-such-dir" / "map.png").string()});
  }
  EXPECT_EQ(drawn.status, 0) << drawn.err;
  EXPECT_EQ(failed.status, 1);
  EXPECT_EQ(failed.err, "moshape render: --out = '" + (dir_ / "no-such-dir" / "map.png").string() +
                            "' is invalid; expected a picture file in an existing directory ('" +
                            (dir_ / "no-such-dir").string() + "' is not one)\n");
  EXPECT_EQ(slurp(victim), "keep");
  std::vector<fs::path> left;
  for (const auto& entry : fs::directory_iterator(tmp))
    left.push_back(entry.path());
  EXPECT_EQ(left, std::vector<fs::path>{planted});
}

}  // namespace
}  // namespace moshape::cli

namespace moshape::cli {
namespace {

TEST(CliRefineBudget, AfterRunRefinementStaysInsideTheEvaluationBudget) {
  const auto dir = std::filesystem::temp_directory_path() / "moshape_cli_refine_budget";
  std::filesystem::remove_all(dir);
  const auto result =
      testing::run({"run", "--population", "20", "--evaluations", "1000", "--refine",
                    "bobyqa:members=4,budget=50", "--out", dir.string()});
  ASSERT_EQ(result.status, 0) << result.err;
  std::istringstream out(result.out);
  std::string line;
  std::size_t evaluations = 0;
  while (std::getline(out, line)) {
    if (line.rfind("evaluations ", 0) == 0) evaluations = std::stoul(line.substr(12));
  }
  EXPECT_GT(evaluations, 800u);
  EXPECT_LE(evaluations, 1000u);
  EXPECT_THAT(testing::run({"run", "--evaluations", "100", "--refine", "bobyqa:members=4,budget=50",
                            "--out", (dir / "x").string()})
                  .err,
              ::testing::HasSubstr("leaves nothing for the run after the refinement's reserve"));
  std::filesystem::remove_all(dir);
}

// The script's own failures (what C++ cannot check beforehand) come out as one line naming the
// script, never a traceback, with exit status 1: a full disk, a run directory whose
// trajectories.csv was damaged, a Python without matplotlib.
TEST_F(CliRover, RenderScriptFailuresComeOutAsOneLine) {
  if (fs::exists("/dev/full")) {
    const auto full = run({"render", "--scenario", exp1, "--out", "/dev/full"});
    EXPECT_EQ(full.status, 1);
    EXPECT_EQ(full.err,
              "moshape render: render-rover.py: /dev/full: cannot write the picture: No space "
              "left on device\n");
  }
  const fs::path a = dir_ / "a";
  ASSERT_EQ(run({"run", "--scenario", exp1, "--population", "8", "--generations", "2", "--out",
                 a.string()})
                .status,
            0);
  std::ofstream(a / "trajectories.csv") << "member,step,rover,x,y\n0,0,0,1.5,2\n0,1,0,1.5,abc\n";
  const auto damaged = run(
      {"render", "--scenario", exp1, "--run", a.string(), "--out", (dir_ / "map.png").string()});
  EXPECT_EQ(damaged.status, 1);
  EXPECT_EQ(damaged.err, "moshape render: render-rover.py: " + (a / "trajectories.csv").string() +
                             ":3: could not convert string to float: 'abc'; expected a row of "
                             "member,step,rover,x,y numbers\n");
  // A matplotlib that cannot be imported, first on Python's path.
  fs::create_directories(dir_ / "python/matplotlib");
  std::ofstream(dir_ / "python/matplotlib/__init__.py")
      << "raise ModuleNotFoundError(\"No module named 'matplotlib'\")\n";
  testing::CliResult missing;
  {
    const ScopedEnvironment python_path("PYTHONPATH", (dir_ / "python").string());
    missing = run({"render", "--scenario", exp1, "--out", (dir_ / "map.png").string()});
  }
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(missing.err,
            "moshape render: render-rover.py: needs matplotlib (Debian: python3-matplotlib): No "
            "module named 'matplotlib'\n");
  EXPECT_FALSE(fs::exists(dir_ / "map.png"));
}

}  // namespace
}  // namespace moshape::cli
