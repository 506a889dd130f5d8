// The HTML report (report/index.html): self-contained, its tables sortable, and checked in a
// real headless browser (Debian's chromium, driven by its own --dump-dom): the page's self-test
// finds every figure shown, a click that sorts, and no script error.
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
using ::testing::Not;
using testing_support::slurp;

const fs::path source_root = fs::path(MOSHAPE_ROVER_SCENARIOS) / ".." / ".." / "..";

class ReportHtml : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("moshape_report_html_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Three variants of ZDT1 (so every kind of table, Friedman's and the post-hoc tests, and a
  // critical-difference diagram), 3 seeds, with figures.
  ReportOutcome report() {
    const fs::path spec = dir_ / "three.yaml";
    std::ofstream(spec) << "name: three\n"
                           "problems: [{name: zdt1, problem: zdt1, reference_point: [1.1, 10]}]\n"
                           "shaping:\n"
                           "  - {name: plain, shaping: none}\n"
                           "  - novelty-bonus:k=3\n"
                           "  - \"entropy-bonus:beta=0.05,k=3\"\n"
                           "budget: {generations: 4}\nseeds: 1..3\nsettings: {population: 8}\n";
    StudyOptions options;
    options.jobs = 2;
    std::ostringstream ignored;
    run_study(spec.string(), (dir_ / "study").string(), options, ignored);
    ReportOptions report_options;
    report_options.figures_script = (source_root / "scripts" / "report-figures.py").string();
    return write_report((dir_ / "study").string(), report_options);
  }

  // What the page's self-test wrote, read back from the DOM chromium dumps.
  std::string browser_selftest(const fs::path& page) {
    const fs::path dom = dir_ / "dom.html";
    const ProcessResult result = run_process(
        {"/usr/bin/chromium", "--headless", "--no-sandbox", "--disable-gpu",
         "--user-data-dir=" + (dir_ / "profile").string(), "--virtual-time-budget=10000",
         "--dump-dom", "file://" + fs::absolute(page).string() + "#selftest"},
        dom);
    EXPECT_TRUE(result.succeeded()) << result.errors;
    const std::string text = slurp(dom);
    const std::string open = "<pre id=\"selftest\">";
    const std::size_t at = text.find(open);
    if (at == std::string::npos) return "no self-test result in the DOM";
    return text.substr(at + open.size(), text.find("</pre>", at) - at - open.size());
  }

  fs::path dir_;
};

TEST_F(ReportHtml, IsOnePageThatNeedsNoNetwork) {
  const ReportOutcome outcome = report();
  ASSERT_EQ(outcome.html, (dir_ / "study" / "report" / "index.html").string());
  const std::string html = slurp(outcome.html);
  EXPECT_THAT(html, ::testing::StartsWith("<!DOCTYPE html>"));
  EXPECT_THAT(html, HasSubstr("<title>Study report: three</title>"));
  // Every figure report.md links is embedded, none is referenced by file or URL.
  std::size_t embedded = 0;
  for (std::size_t at = html.find("src=\"data:image/png;base64,"); at != std::string::npos;
       at = html.find("src=\"data:image/png;base64,", at + 1))
    ++embedded;
  EXPECT_EQ(embedded, outcome.figures.size());
  EXPECT_GE(embedded, 4u);
  EXPECT_THAT(html, HasSubstr("data-file=\"zdt1-cd.png\""));
  EXPECT_THAT(html, Not(HasSubstr("src=\"zdt1")));
  EXPECT_THAT(html, Not(HasSubstr("http://")));
  EXPECT_THAT(html, Not(HasSubstr("https://")));
  // report.md's tables, names and markup, escaped where HTML needs it.
  EXPECT_THAT(html, HasSubstr("<table class=\"sortable\"><thead><tr><th>variant</th><th>n</th>"));
  EXPECT_THAT(html, HasSubstr("<td>plain (baseline)</td>"));
  EXPECT_THAT(html, HasSubstr("<h3>Which variants differ</h3>"));
  EXPECT_THAT(html, HasSubstr("<strong>In short</strong>"));
  EXPECT_THAT(html, HasSubstr("<code>entropy-bonus</code>"));
}

TEST_F(ReportHtml, PassesItsSelfTestInAHeadlessBrowser) {
  const ReportOutcome outcome = report();
  const std::string verdict = browser_selftest(outcome.html);
  EXPECT_THAT(verdict,
              ::testing::StartsWith("selftest: ok, " + std::to_string(outcome.figures.size()) +
                                    " figures shown, "));
  EXPECT_THAT(verdict, ::testing::EndsWith(" tables sorted"));
}

// The self-test can fail: a figure whose data is damaged is not shown, and it says which.
TEST_F(ReportHtml, SelfTestNamesAFigureThatIsNotShown) {
  const ReportOutcome outcome = report();
  std::string html = slurp(outcome.html);
  const std::string marker = "data-file=\"zdt1-final.png\" src=\"data:image/png;base64,";
  const std::size_t at = html.find(marker);
  ASSERT_NE(at, std::string::npos);
  html.replace(at + marker.size(), 40, std::string(40, 'A'));
  const fs::path damaged = dir_ / "damaged.html";
  std::ofstream(damaged) << html;
  EXPECT_THAT(browser_selftest(damaged),
              HasSubstr("selftest: failed: figure not shown: zdt1: final hypervolume"));
}

}  // namespace
}  // namespace moshape
