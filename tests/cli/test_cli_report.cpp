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

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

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
  // The spec names no baseline: the report says which variant it took.
  EXPECT_THAT(slurp(fs::path(study) / "report" / "report.md"),
              HasSubstr("- baseline: `none` (the spec names none, so the report takes the first "
                        "variant; `baseline:` in the spec or `--baseline` choose another)\n"));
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
  EXPECT_THAT(md.str(), HasSubstr("### Against the baseline `novelty-bonus`"));
  EXPECT_THAT(md.str(), HasSubstr("- baseline: `novelty-bonus`\n"));
  const auto unknown = run({"report", study, "--baseline", "nsga2"});
  EXPECT_EQ(unknown.status, 1);
  EXPECT_EQ(unknown.err,
            "moshape report: baseline = 'nsga2' is invalid; expected one of the variants: none, "
            "novelty-bonus\n");
}

// A wrong reference point costs no rerun: the final values are recomputed from the fronts.
TEST_F(CliReport, ReferenceRecomputesFinalHypervolumesFromTheFronts) {
  const std::string study = small_study();
  const fs::path report = fs::path(study) / "report";
  ASSERT_EQ(run({"report", study, "--no-figures"}).status, 0);
  const std::string stats = slurp(report / "stats.csv");
  const std::string summary = slurp(fs::path(study) / "summary.csv");
  // The trials' own point: every number is the same as from summary.csv's values.
  const auto same = run({"report", study, "--no-figures", "--reference", "zdt1=1.1,10"});
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_EQ(slurp(report / "stats.csv"), stats);
  EXPECT_THAT(slurp(report / "report.md"),
              HasSubstr("**zdt1: reference point changed for this report.** Final hypervolumes "
                        "recomputed from each trial's front.csv with [1.1, 10] (the trials ran "
                        "with [1.1, 10]); the curves over generations keep the trials' reference "
                        "point; no trial was rerun and summary.csv is unchanged."));
  // A point no front reaches: every final hypervolume is 0. A larger box: more.
  ASSERT_EQ(run({"report", study, "--no-figures", "--reference", "zdt1=0,0"}).status, 0);
  EXPECT_THAT(slurp(report / "stats.csv"), HasSubstr("\nzdt1,none,,mean,0,\n"));
  ASSERT_EQ(run({"report", study, "--reference", "zdt1=2 20"}).status, 0);
  const std::string md = slurp(report / "report.md");
  EXPECT_THAT(md, HasSubstr("with [2, 20] (the trials ran with [1.1, 10])"));
  EXPECT_THAT(md, HasSubstr("These curves keep the trials' own reference point; the final values "
                            "of the tables use reference point [2, 20]."));
  EXPECT_EQ(slurp(fs::path(study) / "summary.csv"), summary);

  const auto unknown = run({"report", study, "--no-figures", "--reference", "zdt9=1,1"});
  EXPECT_EQ(unknown.status, 1);
  EXPECT_EQ(unknown.err,
            "moshape report: --reference = 'zdt9' is invalid; expected a problem of the study: "
            "zdt1\n");
  const auto short_point = run({"report", study, "--no-figures", "--reference", "zdt1=1"});
  EXPECT_EQ(short_point.status, 1);
  EXPECT_EQ(short_point.err,
            "moshape report: --reference zdt1 = '[1]' is invalid; expected 2 coordinates, one per "
            "objective of the problem\n");
  const auto no_problem = run({"report", study, "--reference", "1,1"});
  EXPECT_EQ(no_problem.status, 1);
  EXPECT_EQ(no_problem.err,
            "moshape report: --reference = '1,1' is invalid; expected PROBLEM=POINT, e.g. "
            "exp1-wall=\"-1,-1\"\n");
  const auto twice = run({"report", study, "--reference", "zdt1=1,1", "--reference", "zdt1=2,2"});
  EXPECT_EQ(twice.status, 1);
  EXPECT_THAT(twice.err, HasSubstr("problem 'zdt1' is given twice"));
  const auto not_numbers = run({"report", study, "--reference", "zdt1=a,1"});
  EXPECT_EQ(not_numbers.status, 1);
  EXPECT_THAT(not_numbers.err, HasSubstr("--reference zdt1 = 'a,1' is invalid"));
}

TEST_F(CliReport, LatexTablesInBooktabsForm) {
  const std::string study = small_study();
  const auto result = run({"report", study, "--no-figures", "--latex"});
  ASSERT_EQ(result.status, 0) << result.err;
  const fs::path tex_path = fs::path(study) / "report" / "tables.tex";
  EXPECT_THAT(result.out, HasSubstr("latex: " + tex_path.string() + "\n"));
  const std::string tex = slurp(tex_path);
  EXPECT_THAT(tex,
              HasSubstr("\\begin{tabular}{lrrrr}\n\\toprule\nVariant & $n$ & Mean $\\pm$ "
                        "s.e. & Median & IQR \\\\\n\\midrule\n\\texttt{none} (baseline) & 2 & "));
  EXPECT_THAT(tex, HasSubstr("\\caption{zdt1: final hypervolume (higher is better)"));
  // A declared metric's name is escaped for LaTeX; the test table names the baseline.
  EXPECT_THAT(tex, HasSubstr("final igd\\_plus (lower is better)"));
  EXPECT_THAT(tex, HasSubstr("against the baseline \\texttt{none}."));
  EXPECT_THAT(tex, HasSubstr("\\texttt{novelty-bonus} & $"));
  // One bold best mean per table of final values, and every environment closed.
  const auto count = [&](const std::string& word) {
    std::size_t n = 0;
    for (std::size_t at = tex.find(word); at != std::string::npos; at = tex.find(word, at + 1))
      ++n;
    return n;
  };
  EXPECT_EQ(count("\\textbf{"), count("\\begin{tabular}{lrrrr}"));
  EXPECT_EQ(count("\\begin{table}"), count("\\end{table}"));
  EXPECT_EQ(count("\\toprule"), count("\\bottomrule"));
  EXPECT_EQ(count("{"), count("}"));
  // Without --latex there is none.
  fs::remove(tex_path);
  ASSERT_EQ(run({"report", study, "--no-figures"}).status, 0);
  EXPECT_FALSE(fs::exists(tex_path));
}

}  // namespace
}  // namespace moshape::cli
