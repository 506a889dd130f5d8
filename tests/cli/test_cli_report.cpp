// moshape report: options, errors and a report of a small study, end to end.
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

class CliReport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("moshape_cli_report_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A two-variant study of ZDT1, 2 seeds, run by `moshape study`.
  std::string small_study() {
    const fs::path spec = dir_ / "small.yaml";
    std::ofstream(spec) << "name: small\n"
                           "problems:\n"
                           "  - name: zdt1\n"
                           "    problem: zdt1\n"
                           "    reference_point: [1.1, 10]\n"
                           "shaping: [none, \"novelty-bonus:k=3\"]\n"
                           "budget: {generations: 3}\n"
                           "seeds: [1, 2]\n"
                           "settings: {population: 8}\n";
    const std::string study = (dir_ / "study").string();
    const auto result = run({"study", spec.string(), "--out", study, "--jobs", "1"});
    EXPECT_EQ(result.status, 0) << result.err;
    return study;
  }

  fs::path dir_;
};

TEST_F(CliReport, HelpAndUsageErrors) {
  const auto help = run({"report", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out,
              ::testing::StartsWith("usage: moshape report DIR [--baseline VARIANT] [--out FILE]"));
  const auto none = run({"report"});
  EXPECT_EQ(none.status, 1);
  EXPECT_EQ(none.err, "moshape report: expected one study directory (see --help)\n");
  const auto not_a_study = run({"report", dir_.string()});
  EXPECT_EQ(not_a_study.status, 1);
  EXPECT_EQ(not_a_study.err, "moshape report: " + dir_.string() +
                                 " is not a study directory (it has no study.yaml; `moshape "
                                 "study SPEC --out DIR` makes one)\n");
}

TEST_F(CliReport, WritesTheReportAndSaysWhere) {
  const std::string study = small_study();
  const auto result = run({"report", study});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_THAT(result.out, HasSubstr("report: " + study + "/report/report.md (4 of 4 trials, "));
  EXPECT_THAT(result.out, HasSubstr("stats: " + study + "/report/stats.csv\n"));
  EXPECT_TRUE(fs::exists(fs::path(study) / "report" / "zdt1-hypervolume.png"));
  EXPECT_TRUE(fs::exists(fs::path(study) / "report" / "zdt1-attainment.png"));
}

TEST_F(CliReport, BaselineOutAndNoFigures) {
  const std::string study = small_study();
  const std::string out = (dir_ / "elsewhere" / "report.md").string();
  const auto result =
      run({"report", study, "--baseline", "novelty-bonus:k=3", "--out", out, "--no-figures"});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_THAT(result.out, HasSubstr("(4 of 4 trials, 0 figures)"));
  std::ifstream in(out);
  std::stringstream md;
  md << in.rdbuf();
  EXPECT_THAT(md.str(), HasSubstr("### Against the baseline `novelty-bonus:k=3`"));
  const auto unknown = run({"report", study, "--baseline", "nsga2"});
  EXPECT_EQ(unknown.status, 1);
  EXPECT_EQ(unknown.err,
            "moshape report: baseline = 'nsga2' is invalid; expected a variant of the study: none, "
            "novelty-bonus:k=3\n");
}

}  // namespace
}  // namespace moshape::cli
