// The report's figures as drawn by scripts/report-figures.py: checked at the image level
// (check_layout, matplotlib's renderer): every text inside the saved image and no legend over a
// plotting area, for a study whose variants have long names and whose figures include every
// kind; and the check itself flags a legend drawn over the data.
#include <moshape/reports/report.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <moshape/reports/process.hpp>
#include <moshape/studies/study.hpp>

#include "studies/study_test_support.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing_support::slurp;

const fs::path source_root = fs::path(MOSHAPE_ROVER_SCENARIOS) / ".." / ".." / "..";
const std::string script = (source_root / "scripts" / "report-figures.py").string();

class ReportFigures : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("moshape_report_figures_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ReportFigures, LongNamesStayInsideTheImageAndLegendsOffTheData) {
  const fs::path spec = dir_ / "long.yaml";
  std::ofstream(spec)
      << "name: long\n"
         "problems: [{name: zdt1, problem: zdt1, reference_point: [1.1, 10]}]\n"
         "shaping:\n"
         "  - {name: the baseline without any shaping at all, shaping: none}\n"
         "  - {name: a novelty bonus with three neighbours, shaping: novelty-bonus:k=3}\n"
         "  - {name: \"the entropy bonus, beta 0.05, three neighbours\", shaping: "
         "\"entropy-bonus:beta=0.05,k=3\"}\n"
         "budget: {generations: 4}\nseeds: 1..3\nsettings: {population: 8}\n";
  StudyOptions options;
  options.jobs = 2;
  std::ostringstream ignored;
  run_study(spec.string(), (dir_ / "study").string(), options, ignored);
  ReportOptions report_options;
  report_options.figures_script = script;
  const ReportOutcome outcome = write_report((dir_ / "study").string(), report_options);
  ASSERT_EQ(outcome.figure_problems, "");
  const fs::path folder = dir_ / "study" / "report";
  // bands, box, critical differences, lines and the EAF difference: every kind is drawn.
  for (const std::string file : {"zdt1-hypervolume.png", "zdt1-final.png", "zdt1-cd.png",
                                 "zdt1-attainment.png", "zdt1-eafdiff.png"})
    EXPECT_TRUE(fs::exists(folder / file)) << file;
  fs::create_directories(dir_ / "checked");
  const ProcessResult checked =
      run_process({"/usr/bin/python3", script, (folder / "figures.json").string(), "--out-dir",
                   (dir_ / "checked").string(), "--check-layout"},
                  dir_ / "check.out");
  EXPECT_TRUE(checked.succeeded()) << checked.errors;
}

TEST_F(ReportFigures, TheCheckFlagsALegendOverTheData) {
  const std::string code =
      "import importlib.util, matplotlib\n"
      "matplotlib.use('Agg')\n"
      "import matplotlib.pyplot as plt\n"
      "spec = importlib.util.spec_from_file_location('figures', '" +
      script +
      "')\n"
      "figures = importlib.util.module_from_spec(spec)\n"
      "spec.loader.exec_module(figures)\n"
      "fig, ax = plt.subplots()\n"
      "ax.plot([0, 1], [0, 1], label='a curve')\n"
      "ax.legend(loc='center')\n"
      "print(figures.check_layout(fig))\n"
      "fig2, ax2 = plt.subplots()\n"
      "ax2.plot([0, 1], [0, 1], label='a curve')\n"
      "figures.outside_legend(ax2)\n"
      "print(figures.check_layout(fig2))\n";
  const ProcessResult result = run_process({"/usr/bin/python3", "-c", code}, dir_ / "out.txt");
  ASSERT_TRUE(result.succeeded()) << result.errors;
  EXPECT_EQ(slurp(dir_ / "out.txt"), "['a legend covers the plotting area']\n[]\n");
}

}  // namespace
}  // namespace moshape
