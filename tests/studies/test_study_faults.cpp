// Faults in a study: a shaping plug-in that throws or returns NaN / infinity fails its own
// trials (recorded in failures.csv with the rule, generation and individual) and the rest of
// the study goes on.
#include <moshape/studies/study.hpp>

#include "studies/study_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace moshape {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using testing_support::slurp;

TEST(StudyFaults, AFailingPluginRuleFailsItsTrialsAndTheRestFinish) {
  const fs::path root = fs::temp_directory_path() / "moshape_study_faults";
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path spec = root / "faults.yaml";
  std::ofstream(spec) << "name: faults\n"
                         "problems:\n"
                         "  - problem: zdt1\n"
                         "    variables: 5\n"
                         "shaping: [none, throwing-rule, nan-rule, inf-rule]\n"
                         "settings: {population: 8}\n"
                         "budget: {generations: 4}\n"
                         "seeds: 1..2\n"
                         "baseline: none\n"
                         "plugins: ['" MOSHAPE_TEST_PLUGIN_FAULTY "']\n";
  StudyOptions options;
  options.jobs = 2;
  std::ostringstream progress;
  options.progress = &progress;
  const StudyOutcome outcome =
      run_study(spec.string(), (root / "study").string(), options, progress);
  EXPECT_EQ(outcome.trials, 8u);
  EXPECT_EQ(outcome.ran, 8u);
  EXPECT_EQ(outcome.failed, 6u);
  ASSERT_EQ(outcome.summary.size(), 2u);  // the two seeds of `none`
  for (const TrialSummary& row : outcome.summary)
    EXPECT_GE(row.hypervolume, 0.0);  // finished, with a finite value

  const std::string failures = slurp(root / "study" / "failures.csv");
  std::istringstream lines(failures);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "config,problem,variant,seed,message");
  std::vector<std::string> rows;
  while (std::getline(lines, line))
    rows.push_back(line);
  ASSERT_EQ(rows.size(), 6u) << failures;
  for (std::uint64_t seed : {1, 2}) {
    const std::string s = std::to_string(seed);
    EXPECT_THAT(failures, HasSubstr(",zdt1,throwing-rule," + s +
                                    ",shaper 'throwing-rule': generation 2: deliberate failure\n"));
    EXPECT_THAT(failures, HasSubstr(",zdt1,nan-rule," + s +
                                    ",\"shaper 'nan-rule': generation 1, individual 3, selection "
                                    "objective 0 = nan; expected finite values\"\n"));
    EXPECT_THAT(failures, HasSubstr(",zdt1,inf-rule," + s +
                                    ",\"shaper 'inf-rule': generation 1, individual 3, selection "
                                    "objective 0 = inf; expected finite values\"\n"));
  }
  // A failed trial leaves no trial directory behind; the finished ones are complete.
  std::size_t trial_directories = 0;
  for (const auto& config : fs::directory_iterator(root / "study" / "trials")) {
    for (const auto& seed : fs::directory_iterator(config.path())) {
      ++trial_directories;
      EXPECT_TRUE(fs::exists(seed.path() / "run.yaml")) << seed.path();
    }
  }
  EXPECT_EQ(trial_directories, 2u);
  EXPECT_THAT(progress.str(), HasSubstr("failed: shaper 'throwing-rule': generation 2"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace moshape
