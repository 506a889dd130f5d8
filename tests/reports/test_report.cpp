// The report of a study directory: the smoke study's tables and figures, a partial study, a
// three-variant study with Friedman's test, baselines and output folders.
#include <moshape/reports/report.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>
#include <moshape/reports/process.hpp>
#include <moshape/runs/output_files.hpp>
#include <moshape/statistics/statistics.hpp>
#include <moshape/studies/study.hpp>

#include "studies/study_test_support.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path source_root = fs::path(MOSHAPE_ROVER_SCENARIOS) / ".." / ".." / "..";

using testing_support::slurp;

ReportOptions with_figures() {
  ReportOptions options;
  options.figures_script = (source_root / "scripts" / "report-figures.py").string();
  options.render_script = (source_root / "scripts" / "render-rover.py").string();
  return options;
}

// The files report.md links as images: ![title](file). (Scanned by hand: GCC 12's
// -Wmaybe-uninitialized misfires inside <regex> in sanitizer builds.)
std::vector<std::string> linked_files(const std::string& markdown) {
  std::vector<std::string> files;
  for (std::size_t at = markdown.find("!["); at != std::string::npos;
       at = markdown.find("![", at + 2)) {
    const std::size_t close = markdown.find("](", at);
    if (close == std::string::npos) break;
    const std::size_t end = markdown.find(')', close + 2);
    if (end == std::string::npos) break;
    files.push_back(markdown.substr(close + 2, end - close - 2));
  }
  return files;
}

class Report : public ::testing::Test {
 protected:
  // studies/specs/smoke.yaml, run once for every test of the suite.
  static void SetUpTestSuite() {
    // One per process: ctest runs the tests of this suite side by side.
    smoke_ = new fs::path(fs::temp_directory_path() /
                          ("moshape_report_smoke_" + std::to_string(::getpid())));
    fs::remove_all(*smoke_);
    StudyOptions options;
    options.jobs = 2;
    std::ostringstream ignored;
    run_study((source_root / "studies" / "specs" / "smoke.yaml").string(), smoke_->string(),
              options, ignored);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*smoke_);
    delete smoke_;
  }
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("moshape_report_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A copy of the smoke study to change.
  fs::path smoke_copy() const {
    const fs::path copy = dir_ / "smoke";
    fs::copy(*smoke_, copy, fs::copy_options::recursive);
    fs::remove_all(copy / "report");
    return copy;
  }

  static fs::path* smoke_;
  fs::path dir_;
};

fs::path* Report::smoke_ = nullptr;

TEST_F(Report, FailingFigureScriptsAreToldByNameAndTheReportIsStillWritten) {
  const fs::path study = smoke_copy();
  const fs::path failing = dir_ / "fail.py";
  {
    std::ofstream script(failing);
    script << "import sys\nprint('drawing', flush=True)\n"
              "sys.stderr.write('fail.py: no display\\n')\nsys.exit(3)\n";
  }
  ReportOptions options;
  options.python = script_interpreter();
  options.figures_script = failing.string();
  options.render_script = failing.string();
  const ReportOutcome outcome = write_report(study.string(), options);
  EXPECT_THAT(outcome.figure_problems,
              HasSubstr("fail.py failed (exit status 3): fail.py: no display (see figures.log)"));
  EXPECT_THAT(outcome.figure_problems,
              HasSubstr("fail.py failed (exit status 3): fail.py: no display (for "
                        "exp1-wall-none-trajectories.png)"));
  EXPECT_TRUE(fs::exists(outcome.report));
  // The log keeps both streams of every attempt.
  const std::string log = slurp(study / "report" / "figures.log");
  EXPECT_THAT(log, HasSubstr("drawing\nfail.py: no display\n"));
  // An interpreter that cannot start is told the same way.
  options.python = "/nonexistent/moshape-python";
  EXPECT_THAT(write_report(study.string(), options).figure_problems,
              HasSubstr("fail.py failed: cannot start /nonexistent/moshape-python: No such file "
                        "or directory"));
}

// Default variant names reach the figures' file names, their Greek letters spelt out.
TEST_F(Report, FigureFilesAreNamedAfterTheVariantsNames) {
  const fs::path spec = dir_ / "names.yaml";
  std::ofstream(spec) << "name: names\n"
                         "problems:\n"
                         "  - name: wall\n"
                         "    scenario: "
                      << (fs::path(MOSHAPE_ROVER_SCENARIOS) / "exp1-wall-short.yaml").string()
                      << "\n"
                         "shaping: ['entropy-bonus:beta=[0,0.05],k=5']\n"
                         "budget: {generations: 2}\nseeds: [1]\nsettings: {population: 8}\n";
  std::ostringstream ignored;
  run_study(spec.string(), (dir_ / "study").string(), StudyOptions{.jobs = 1}, ignored);
  const ReportOutcome outcome = write_report((dir_ / "study").string(), with_figures());
  ASSERT_EQ(outcome.figure_problems, "");
  const std::string md = slurp(outcome.report);
  EXPECT_THAT(md, HasSubstr("| β = 0 (baseline) | 1 | "));
  EXPECT_THAT(md, HasSubstr("(wall-beta-0-trajectories.png)"));
  EXPECT_THAT(md, HasSubstr("(wall-beta-0.05-trajectories.png)"));
  EXPECT_TRUE(fs::exists(dir_ / "study" / "report" / "wall-beta-0.05-trajectories.png"));
}

TEST_F(Report, SmokeStudyHasItsTablesAndEveryFigureItLinks) {
  const fs::path study = smoke_copy();
  const ReportOutcome outcome = write_report(study.string(), with_figures());
  EXPECT_EQ(outcome.report, (study / "report" / "report.md").string());
  EXPECT_EQ(outcome.trials, 6u);
  EXPECT_EQ(outcome.finished, 6u);
  EXPECT_EQ(outcome.figure_problems, "");
  const std::string md = slurp(outcome.report);
  EXPECT_THAT(md, HasSubstr("# Study report: smoke\n"));
  EXPECT_THAT(md, Not(HasSubstr("trials finished.**")));  // complete: no partial banner
  EXPECT_THAT(md, HasSubstr("- seeds: 1..3 (3 per configuration"));
  EXPECT_THAT(md, HasSubstr("- baseline: `none`"));
  EXPECT_THAT(md, HasSubstr("| exp1-wall | reward-a (maximise), reward-b (maximise) | [-1, -1] |"));
  EXPECT_THAT(md, HasSubstr("| exp1-wall | none | nsga2 | `none` | – | 75 | 200 generations | "
                            "3 of 3 |"));
  EXPECT_THAT(md, HasSubstr("### Final hypervolume\n\n| variant | n | mean ± s.e. "
                            "| sd | median | IQR | best | worst |"));
  // The sentences to take away come first, from the numbers: 3 against 3 trials cannot reach
  // p < 0.05, and no trial escaped.
  EXPECT_THAT(md, HasSubstr("## exp1-wall\n\n**In short** (generated from the numbers below):\n\n"
                            "- Highest mean final hypervolume: `"));
  EXPECT_THAT(md, HasSubstr("- Too few trials for any test against the baseline `none` to reach "
                            "p < 0.05.\n"));
  EXPECT_THAT(md, HasSubstr("- Escape from the local optimum: no trial of any variant (none 0 of "
                            "3 (0 counting all it kept), entropy-bonus 0 of 3 (0 "
                            "counting all it kept)). Every front stays with the near POIs, "
                            "before the wall: a difference in hypervolume between these "
                            "variants is a denser or wider near trade-off, not a way past the "
                            "wall.\n"));
  // Every effect says which way it points, and that the test cannot reach significance.
  EXPECT_THAT(md, ::testing::ContainsRegex(" better, (negligible|small|medium|large); too few "
                                           "trials for p < 0.05 \\(3 and 3: the smallest p any "
                                           "data give is 0.1\\) \\|"));
  EXPECT_THAT(md, HasSubstr("| none (baseline) | 3 | "));
  EXPECT_THAT(md, HasSubstr("### Against the baseline `none`"));
  EXPECT_THAT(md, HasSubstr("| entropy-bonus | 3 | "));
  EXPECT_THAT(md, HasSubstr("Mann-Whitney U, two-sided"));
  EXPECT_THAT(md, HasSubstr("Wilcoxon signed-rank, two-sided"));
  EXPECT_THAT(md, HasSubstr("report by moshape "));

  // Every linked figure exists, and every figure kind of a two-objective rover problem is there.
  const std::vector<std::string> files = linked_files(md);
  for (const std::string& file : files)
    EXPECT_TRUE(fs::exists(study / "report" / file)) << file;
  EXPECT_THAT(files, ::testing::IsSupersetOf({"exp1-wall-hypervolume.png", "exp1-wall-final.png",
                                              "exp1-wall-attainment.png", "exp1-wall-eafdiff.png",
                                              "exp1-wall-none-trajectories.png",
                                              "exp1-wall-entropy-bonus-trajectories.png"}));
  EXPECT_EQ(outcome.figures.size(), files.size());
}

TEST_F(Report, StatsCsvHoldsTheTableNumbers) {
  const fs::path study = smoke_copy();
  ReportOptions options;  // no figures
  const ReportOutcome outcome = write_report(study.string(), options);
  const std::string csv = slurp(outcome.stats);
  EXPECT_THAT(csv, ::testing::StartsWith("problem,variant,baseline,quantity,value,note\n"));
  // The n row's note is what the variant ran: its label may be a display name.
  EXPECT_THAT(csv, HasSubstr("\nexp1-wall,none,,n,3,shaping none\n"));
  EXPECT_THAT(csv, HasSubstr("\nexp1-wall,entropy-bonus,,n,3,\"shaping entropy-bonus:beta="
                             "0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12\"\n"));
  // The mean of the baseline's final hypervolumes, from summary.csv's rows.
  const Study read = read_study(study.string());
  std::vector<double> values;
  for (const TrialSummary& row : rebuild_summary(study.string(), read)) {
    if (read.configuration(row.config).variant == "none") values.push_back(row.hypervolume);
  }
  std::ostringstream mean;
  mean << "\nexp1-wall,none,,mean," << shortest_text(describe(values).mean) << ",\n";
  EXPECT_THAT(csv, HasSubstr(mean.str()));
  // Labels holding commas are quoted (RFC 4180), and a p-value's note is its method.
  EXPECT_THAT(csv, HasSubstr("exp1-wall,entropy-bonus,none,mann_whitney_p,"));
  EXPECT_THAT(csv, HasSubstr("exp1-wall,entropy-bonus,none,wilcoxon_p_holm,"));
  EXPECT_THAT(csv, HasSubstr("exp1-wall,entropy-bonus,none,a12,"));
  // Without scripts the report says why it has no figures, and links none.
  const std::string md = slurp(outcome.report);
  EXPECT_THAT(md, HasSubstr("**Figures:** no figures were drawn (no drawing script was given)"));
  EXPECT_TRUE(linked_files(md).empty());
}

TEST_F(Report, PartialStudySaysSoAtTheTop) {
  const fs::path study = smoke_copy();
  const Study read = read_study(study.string());
  fs::remove_all(study / trial_path(read.configurations[1].id, 3));
  const ReportOutcome outcome = write_report(study.string());
  EXPECT_EQ(outcome.finished, 5u);
  const std::string md = slurp(outcome.report);
  EXPECT_THAT(md, ::testing::StartsWith("# Study report: smoke\n\n**5 of 6 trials finished.** "
                                        "The study is partial"));
  EXPECT_THAT(md, HasSubstr("| entropy-bonus | 2 | "));
  // The report reads the trials; it does not rewrite the study's summary.csv.
  EXPECT_EQ(slurp(study / "summary.csv"), slurp(*smoke_ / "summary.csv"));
}

TEST_F(Report, BaselineFromTheOptionsAndOutElsewhere) {
  const fs::path study = smoke_copy();
  ReportOptions options;
  options.baseline = "entropy-bonus:beta=0.05,k=5";
  options.out = (dir_ / "elsewhere" / "paper.md").string();
  const ReportOutcome outcome = write_report(study.string(), options);
  EXPECT_EQ(outcome.stats, (dir_ / "elsewhere" / "stats.csv").string());
  const std::string md = slurp(dir_ / "elsewhere" / "paper.md");
  EXPECT_THAT(md, HasSubstr("### Against the baseline `entropy-bonus`"));
  EXPECT_THAT(md, HasSubstr("| entropy-bonus (baseline) | 3 | "));
  EXPECT_FALSE(fs::exists(study / "report"));
}

TEST_F(Report, RefusesAnUnknownBaselineAndADirectoryWithoutAStudy) {
  const fs::path study = smoke_copy();
  ReportOptions options;
  options.baseline = "beta=1";
  try {
    write_report(study.string(), options);
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "baseline = 'beta=1' is invalid; expected one of the variants: none, "
                 "entropy-bonus");
  }
  try {
    write_report(dir_.string());
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.what(), dir_.string() +
                                " is not a study directory (it has no study.yaml; `moshape study "
                                "SPEC --out DIR` makes one)");
  }
}

// The fields of every row of a CSV file.
std::vector<std::vector<std::string>> csv_rows(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line))
    rows.push_back(csv_fields(line));
  return rows;
}

TEST_F(Report, ThreeVariantsGetFriedmanAndHolmOverAllComparisons) {
  const fs::path spec = dir_ / "three.yaml";
  std::ofstream(spec) << "name: three\n"
                         "problems:\n"
                         "  - name: zdt1\n"
                         "    problem: zdt1\n"
                         "    reference_point: [1.1, 10]\n"
                         "shaping: [none, \"novelty-bonus:k=3\", \"entropy-bonus:beta=0.05,k=3\"]\n"
                         "budget: {generations: 4}\n"
                         "seeds: 1..4\n"
                         "settings: {population: 8}\n";
  StudyOptions study_options;
  study_options.jobs = 2;
  std::ostringstream ignored;
  run_study(spec.string(), (dir_ / "study").string(), study_options, ignored);
  const ReportOutcome outcome = write_report((dir_ / "study").string(), with_figures());
  const std::string md = slurp(outcome.report);
  EXPECT_THAT(md, HasSubstr("adjusted over all 2 comparisons of this report, per test"));
  EXPECT_THAT(md, HasSubstr("Friedman test over the 4 seeds every variant finished: χ² = "));
  EXPECT_THAT(md, HasSubstr("Friedman rank sum, chi-square approximation with 2 degrees of "
                            "freedom, tie corrected"));
  EXPECT_THAT(slurp(outcome.stats), HasSubstr("\nzdt1,,,friedman_blocks,4,\n"));
  // After Friedman: mean ranks (summing to k (k + 1) / 2), Nemenyi's CD and all three pairs.
  EXPECT_THAT(md, HasSubstr("### Which variants differ\n\nOver the 4 seeds every variant "
                            "finished"));
  EXPECT_THAT(md, HasSubstr("(k = 3, N = 4; Demšar 2006)"));
  EXPECT_THAT(md, ::testing::ContainsRegex("[0-3] of 3 pairs differ by at least one test"));
  EXPECT_THAT(md, HasSubstr("- Nemenyi's top group (mean rank within CD = "));
  double rank_sum = 0.0, cd = 0.0;
  int pairs = 0;
  for (const std::vector<std::string>& row : csv_rows(outcome.stats)) {
    if (row.size() < 5) continue;
    if (row[3] == "mean_rank") rank_sum += std::stod(row[4]);
    if (row[3] == "nemenyi_cd") cd = std::stod(row[4]);
    if (row[3] == "nemenyi_p") ++pairs;
  }
  EXPECT_NEAR(rank_sum, 6.0, 1e-12);
  EXPECT_NEAR(cd, nemenyi_q(0.05, 3) * std::sqrt(3.0 * 4.0 / (6.0 * 4.0)), 1e-9);
  EXPECT_EQ(pairs, 3);
  for (const std::string& file : linked_files(md))
    EXPECT_TRUE(fs::exists(dir_ / "study" / "report" / file)) << file;
  EXPECT_THAT(linked_files(md), ::testing::Contains("zdt1-eafdiff.png"));
  // ZDT1's behaviour is one sample per member: its entropy is 0 throughout, said in words
  // instead of a flat curve.
  EXPECT_THAT(md, HasSubstr("The logged behaviour entropy is 0 in every generation of every "
                            "trial: each member's behaviour is a single sample"));
  EXPECT_THAT(linked_files(md), Not(::testing::Contains("zdt1-entropy.png")));
  EXPECT_THAT(linked_files(md), ::testing::Contains("zdt1-cd.png"));
}

TEST_F(Report, ARuleThatChangesNothingIsWarnedAboutByTheStudyAndTheReport) {
  const fs::path spec = dir_ / "noop.yaml";
  std::ofstream(spec) << "name: noop\n"
                         "problems: [zdt1]\n"
                         "shaping: [none, entropy-bonus]\n"
                         "budget: {generations: 2}\n"
                         "seeds: 1..2\n"
                         "settings: {population: 8}\n";
  StudyOptions study_options;
  std::ostringstream progress;
  study_options.progress = &progress;
  std::ostringstream ignored;
  study_options.dry_run = true;
  run_study(spec.string(), (dir_ / "study").string(), study_options, ignored);
  EXPECT_THAT(progress.str(), HasSubstr("moshape study: warning: zdt1 / entropy-bonus: shaping "
                                        "'entropy-bonus:beta=0.05,schedule=constant,k=5,"
                                        "estimator=proxy,floor=1e-12' changes nothing on problem "
                                        "'zdt1'"));
  study_options.dry_run = false;
  run_study(spec.string(), (dir_ / "study").string(), study_options, ignored);
  const std::string md = slurp(write_report((dir_ / "study").string()).report);
  EXPECT_THAT(md, HasSubstr("**Settings that change nothing** (warned about when the study "
                            "ran):\n\n- zdt1, `entropy-bonus`: shaping 'entropy-bonus:"));
  EXPECT_THAT(md, HasSubstr("its behaviour has one sample per individual"));
}

TEST_F(Report, ASyntheticStudyComparesIgdPlusAsItComparesHypervolume) {
  const fs::path spec = dir_ / "zdt1.yaml";
  std::ofstream(spec) << "name: zdt1-igd\n"
                         "problems: [zdt1]\n"
                         "shaping: [none, \"novelty-bonus:k=3\"]\n"
                         "budget: {generations: 8}\n"
                         "seeds: 1..6\n"
                         "settings: {population: 10}\n"
                         "log_every: 2\n";
  StudyOptions study_options;
  study_options.jobs = 2;
  std::ostringstream ignored;
  run_study(spec.string(), (dir_ / "study").string(), study_options, ignored);
  // summary.csv: the final IGD, IGD+ and epsilon of every trial.
  const auto summary = csv_rows(dir_ / "study" / "summary.csv");
  ASSERT_EQ(summary.size(), 13u);
  const auto& header = summary.front();
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  ASSERT_LT(column("igd_plus"), header.size());
  ASSERT_LT(column("epsilon"), header.size());
  std::vector<double> none, novelty;
  for (std::size_t r = 1; r < summary.size(); ++r) {
    const double value = std::stod(summary[r][column("igd_plus")]);
    EXPECT_GT(value, 0.0);  // eight generations do not reach the true front
    (summary[r][column("variant")] == "none" ? none : novelty).push_back(value);
  }
  ASSERT_EQ(none.size(), 6u);
  const ReportOutcome outcome = write_report((dir_ / "study").string(), with_figures());
  const std::string md = slurp(outcome.report);
  EXPECT_THAT(md, HasSubstr("### Final igd_plus (lower is better)\n\nIGD+: "));
  EXPECT_THAT(md, HasSubstr("### igd_plus against the baseline `none`"));
  EXPECT_THAT(md, HasSubstr("Two-sided tests of the final igd_plus; p (Holm): adjusted over the "
                            "one comparison of this report by igd_plus, per test."));
  EXPECT_THAT(md, HasSubstr("(lower igd_plus is better; 0.5: no difference)"));
  EXPECT_THAT(md, HasSubstr("### Final epsilon (lower is better)"));
  // The curve over generations is drawn and linked.
  EXPECT_THAT(linked_files(md), ::testing::Contains("zdt1-igd_plus.png"));
  EXPECT_TRUE(fs::exists(dir_ / "study" / "report" / "zdt1-igd_plus.png"));
  // A12 says how often the variant is better: here, lower.
  double better = 0.0;
  for (double x : novelty) {
    for (double y : none)
      better += x < y ? 1.0 : (x == y ? 0.5 : 0.0);
  }
  const double a12 = better / static_cast<double>(novelty.size() * none.size());
  bool found = false;
  for (const auto& row : csv_rows(outcome.stats)) {
    if (row.size() < 5 || row[3] != "igd_plus_a12") continue;
    found = true;
    EXPECT_NEAR(std::stod(row[4]), a12, 1e-12);
  }
  EXPECT_TRUE(found);
  // The table's best is the smallest value.
  const std::string stats = slurp(outcome.stats);
  EXPECT_THAT(stats, HasSubstr("zdt1,none,,igd_plus_best," +
                               shortest_text(*std::min_element(none.begin(), none.end()))));
}

}  // namespace
}  // namespace moshape
