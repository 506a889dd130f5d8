#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/cli_test_support.hpp"

namespace moshape::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::run;
using testing::slurp;

class CliRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("moshape_cli_run_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliRun, WritesTheFourFilesWithHeaders) {
  const auto result = run({"run", "--problem", "zdt1", "--population", "20", "--generations", "10",
                           "--seed", "1", "--out", (dir_ / "a").string()});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("hypervolume "));
  EXPECT_THAT(slurp(dir_ / "a/front.csv"), ::testing::StartsWith("member,f1,f2,count\n"));
  EXPECT_THAT(slurp(dir_ / "a/generations.csv"),
              HasSubstr("generation,evaluations,hypervolume,front_size,seconds,"
                        "refinement_evaluations,refinement_nonfinite,entropy,igd,igd_plus,"
                        "epsilon\n0,20,"));
  // The problem's metrics are declared beside the log, with which way is better.
  EXPECT_THAT(slurp(dir_ / "a/metrics.csv"),
              ::testing::StartsWith("name,better,description\nigd,lower,IGD: mean distance "));
  EXPECT_THAT(slurp(dir_ / "a/genomes.csv"), HasSubstr("member,x0,x1,"));
  const std::string yaml = slurp(dir_ / "a/run.yaml");
  EXPECT_THAT(yaml, HasSubstr("problem: zdt1"));
  EXPECT_THAT(yaml, HasSubstr("shaping: none"));
  EXPECT_THAT(yaml, HasSubstr("reference_point: [1.1, 1.1]"));
  // 10 generations after the initial population: 11 rows plus the header.
  std::istringstream lines(slurp(dir_ / "a/generations.csv"));
  int count = 0;
  for (std::string line; std::getline(lines, line);)
    ++count;
  EXPECT_EQ(count, 12);
}

TEST_F(CliRun, ConfigFromRunYamlRepeatsTheRunExactly) {
  ASSERT_EQ(run({"run", "--problem", "dtlz2", "--population", "12", "--generations", "5",
                 "--shaping", "novelty-bonus:k=3", "--seed", "9", "--out", (dir_ / "a").string()})
                .status,
            0);
  const auto again = run({"run", "--config", (dir_ / "a/run.yaml").string(), "--threads", "2",
                          "--out", (dir_ / "b").string()});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(slurp(dir_ / "a/front.csv"), slurp(dir_ / "b/front.csv"));
  EXPECT_EQ(slurp(dir_ / "a/genomes.csv"), slurp(dir_ / "b/genomes.csv"));
}

TEST_F(CliRun, SurvivalIsRecordedAndRepeated) {
  ASSERT_EQ(run({"run", "--population", "12", "--generations", "5", "--survival",
                 "pruning-crowding", "--seed", "4", "--out", (dir_ / "a").string()})
                .status,
            0);
  EXPECT_THAT(slurp(dir_ / "a/run.yaml"),
              HasSubstr("algorithm: nsga2:survival=pruning-crowding,duplicates=keep\n"));
  const auto again =
      run({"run", "--config", (dir_ / "a/run.yaml").string(), "--out", (dir_ / "b").string()});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(slurp(dir_ / "a/genomes.csv"), slurp(dir_ / "b/genomes.csv"));
  ASSERT_EQ(run({"run", "--population", "12", "--generations", "5", "--seed", "4", "--out",
                 (dir_ / "c").string()})
                .status,
            0);
  EXPECT_THAT(slurp(dir_ / "c/run.yaml"),
              HasSubstr("algorithm: nsga2:survival=crowding,duplicates=keep\n"));
  EXPECT_NE(slurp(dir_ / "a/genomes.csv"), slurp(dir_ / "c/genomes.csv"));
}

TEST_F(CliRun, BadSurvivalNamesTheOptionAndTheAllowedValues) {
  const std::string out = (dir_ / "a").string();
  const auto unknown = run({"run", "--survival", "pcd", "--out", out});
  EXPECT_EQ(unknown.status, 1);
  EXPECT_THAT(unknown.err, HasSubstr("moshape run: --survival = 'pcd' is invalid; expected one of: "
                                     "crowding, pruning-crowding"));
  const auto spea2 =
      run({"run", "--algorithm", "spea2", "--survival", "pruning-crowding", "--out", out});
  EXPECT_EQ(spea2.status, 1);
  EXPECT_THAT(spea2.err,
              HasSubstr("survival = 'pruning-crowding' is not a parameter of algorithm 'spea2'"));
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliRun, EvaluationBudgetStopsTheRun) {
  const auto result =
      run({"run", "--population", "10", "--evaluations", "55", "--out", (dir_ / "a").string()});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("evaluations 50\n"));
}

TEST_F(CliRun, ExistingRunIsNeverOverwritten) {
  const std::string out = (dir_ / "a").string();
  ASSERT_EQ(run({"run", "--generations", "2", "--population", "8", "--out", out}).status, 0);
  const std::string before = slurp(dir_ / "a/front.csv");
  const auto second = run({"run", "--generations", "3", "--population", "8", "--out", out});
  EXPECT_EQ(second.status, 1);
  EXPECT_THAT(second.err, HasSubstr("already exists and is not empty"));
  EXPECT_EQ(slurp(dir_ / "a/front.csv"), before);
}

TEST_F(CliRun, BadInputLeavesNothingBehind) {
  const std::string out = (dir_ / "a").string();
  const auto shaping = run({"run", "--shaping", "entropy-bonus:gamma=1", "--out", out});
  EXPECT_EQ(shaping.status, 1);
  EXPECT_THAT(shaping.err, HasSubstr("has no parameter 'gamma'"));
  const auto problem = run({"run", "--problem", "zdt5", "--out", out});
  EXPECT_THAT(problem.err, HasSubstr("problem = 'zdt5' is unknown; expected one of: dtlz1"));
  const auto algorithm = run({"run", "--algorithm", "moead", "--out", out});
  EXPECT_THAT(algorithm.err,
              HasSubstr("algorithm = 'moead' is unknown; expected one of: mome, nsga2, "));
  EXPECT_THAT(algorithm.err, HasSubstr("spea2\n"));
  const auto reference = run({"run", "--reference", "1 1 1", "--generations", "1", "--out", out});
  EXPECT_THAT(reference.err, HasSubstr("reference_point has 3 values"));
  EXPECT_THAT(run({"run"}).err, HasSubstr("missing --out DIR"));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(dir_));  // no staging directory either
}

TEST_F(CliRun, ABadOutFailsBeforeTheRunWithOneMessage) {
  std::ofstream(dir_ / "afile") << "x";
  const auto file = run({"run", "--generations", "100000", "--out", (dir_ / "afile").string()});
  EXPECT_EQ(file.status, 1);
  EXPECT_EQ(file.err, "moshape run: output directory '" + (dir_ / "afile").string() +
                          "' is an existing file; expected a directory that does not exist yet\n");
  const auto sub = run({"run", "--generations", "100000", "--out", (dir_ / "afile/sub").string()});
  EXPECT_EQ(sub.err, "moshape run: output directory '" + (dir_ / "afile/sub").string() +
                         "' cannot be created: '" + (dir_ / "afile").string() +
                         "' is a file, not a directory\n");
  const auto proc = run({"run", "--generations", "100000", "--out", "/proc/moshape-x"});
  EXPECT_EQ(proc.status, 1);
  EXPECT_THAT(proc.err, ::testing::StartsWith("moshape run: output directory '/proc/moshape-x' "
                                              "cannot be created: "));
  EXPECT_THAT(proc.err, ::testing::Not(HasSubstr("partial")));
}

TEST_F(CliRun, AnEvaluationBudgetKeepsTheGenerationLimitOfAConfigFile) {
  const std::string first = (dir_ / "a").string();
  ASSERT_EQ(run({"run", "--population", "8", "--generations", "3", "--out", first}).status, 0);
  const auto again = run({"run", "--config", first + "/run.yaml", "--evaluations", "1000", "--out",
                          (dir_ / "b").string()});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("generations 3\n"));  // the file's limit still holds
}

// Counts and seeds are unsigned: "-3" must not wrap around to 2^64 - 3 (a run that never ends).
TEST_F(CliRun, NegativeOrMalformedCountsAreRefusedByName) {
  const std::string out = (dir_ / "a").string();
  const std::string range = "expected an integer in [0, 18446744073709551615]";
  const auto population = run({"run", "--population", "-3", "--out", out});
  EXPECT_EQ(population.status, 1);
  EXPECT_THAT(population.err, HasSubstr("--population = '-3' is invalid; " + range));
  EXPECT_THAT(run({"run", "--generations", "-1", "--out", out}).err,
              HasSubstr("--generations = '-1' is invalid; " + range));
  EXPECT_THAT(run({"run", "--threads", "2x", "--out", out}).err,
              HasSubstr("--threads = '2x' is invalid; " + range));
  EXPECT_THAT(run({"run", "--seed", "-1", "--out", out}).err,
              HasSubstr("--seed = '-1' is invalid; " + range));
  EXPECT_THAT(run({"run", "--evaluations", "99999999999999999999", "--out", out}).err,
              HasSubstr("--evaluations = '99999999999999999999' is invalid; " + range));
  EXPECT_FALSE(fs::exists(out));
  // The largest seed is a seed.
  EXPECT_EQ(run({"run", "--population", "8", "--generations", "1", "--seed", "18446744073709551615",
                 "--out", out})
                .status,
            0);
}

TEST_F(CliRun, LogEveryThinsTheLogAndChangesNoResult) {
  const std::vector<std::string> args = {"run", "--problem",     "zdt1", "--population",
                                         "12",  "--generations", "10",   "--seed",
                                         "3",   "--out"};
  std::vector<std::string> every = args, thinned = args;
  every.push_back((dir_ / "every").string());
  thinned.push_back((dir_ / "thinned").string());
  thinned.insert(thinned.end(), {"--log-every", "4"});
  ASSERT_EQ(run(every).status, 0);
  ASSERT_EQ(run(thinned).status, 0);
  EXPECT_EQ(slurp(dir_ / "thinned/front.csv"), slurp(dir_ / "every/front.csv"));
  std::vector<std::string> generations;
  std::istringstream lines(slurp(dir_ / "thinned/generations.csv"));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line))
    generations.push_back(line.substr(0, line.find(',')));
  EXPECT_EQ(generations, (std::vector<std::string>{"0", "4", "8", "10"}));  // and the last
  const auto zero =
      run({"run", "--problem", "zdt1", "--log-every", "0", "--out", (dir_ / "zero").string()});
  EXPECT_EQ(zero.status, 1);
  EXPECT_THAT(zero.err, HasSubstr("--log-every = '0' is invalid; expected an integer >= 1\n"));
  EXPECT_FALSE(fs::exists(dir_ / "zero"));
}

TEST_F(CliRun, BadConfigFileNamesFileLineAndKey) {
  std::ofstream(dir_ / "bad.yaml") << "problem: zdt1\npopulation: many\n";
  const auto result =
      run({"run", "--config", (dir_ / "bad.yaml").string(), "--out", (dir_ / "a").string()});
  EXPECT_EQ(result.status, 1);
  EXPECT_THAT(result.err, HasSubstr("bad.yaml:2: population = 'many' is invalid; expected an "
                                    "integer in [0, 18446744073709551615]"));
  std::ofstream(dir_ / "unknown.yaml") << "populaton: 10\n";
  EXPECT_THAT(
      run({"run", "--config", (dir_ / "unknown.yaml").string(), "--out", (dir_ / "a").string()})
          .err,
      HasSubstr("unknown.yaml:1: key 'populaton': unknown setting; expected one of:"));
}

TEST(CliShapers, ListsTheBuiltInRules) {
  const auto result = run({"shapers"});
  EXPECT_EQ(result.status, 0);
  EXPECT_THAT(result.out, HasSubstr("entropy-bonus"));
  EXPECT_THAT(result.out, HasSubstr("novelty-bonus"));
}

TEST(CliRunHelp, DocumentsEveryOption) {
  const auto result = run({"run", "--help"});
  for (const char* option :
       {"--problem", "--algorithm", "--population", "--generations", "--evaluations", "--shaping",
        "--plugin", "--seed", "--threads", "--out", "--config", "--mutation", "--crossover",
        "--survival", "pruning-crowding"}) {
    EXPECT_THAT(result.out, HasSubstr(option));
  }
}

}  // namespace
}  // namespace moshape::cli
