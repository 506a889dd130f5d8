#include <moshape/studies/study.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>

#include "studies/study_test_support.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using testing_support::contents;
using testing_support::slurp;

class StudyRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("moshape_study_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string spec(const std::string& name, const std::string& text) {
    const fs::path path = root_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  StudyOutcome run(const std::string& spec_path, const std::string& dir,
                   StudyOptions options = {}) {
    if (options.jobs == 0) options.jobs = 1;
    std::ostringstream out;
    return run_study(spec_path, (root_ / dir).string(), options, out);
  }

  fs::path root_;
};

const std::string small_spec =
    "name: small\n"
    "problems:\n"
    "  - problem: zdt1\n"
    "    variables: 6\n"
    "shaping: [none, 'novelty-bonus:k=[3,5]']\n"
    "settings: {population: 8}\n"
    "budget: {generations: 12}\n"
    "seeds: 1..3\n"
    "baseline: none\n";

TEST_F(StudyRunner, ASpecExpandsToAGridOfConfigurations) {
  ShaperRegistry registry = builtin_shaper_registry();
  const Study study = read_study_spec(spec("small.yaml", small_spec), registry);
  EXPECT_EQ(study.name, "small");
  ASSERT_EQ(study.configurations.size(), 3u);
  EXPECT_EQ(study.configurations[0].variant, "none");
  // Default labels: the rule (the study has two) and the parameter that varies.
  EXPECT_EQ(study.configurations[1].variant, "novelty-bonus k = 3");
  EXPECT_EQ(study.configurations[2].variant, "novelty-bonus k = 5");
  EXPECT_EQ(study.configurations[1].settings.population, 8u);
  EXPECT_EQ(study.configurations[1].settings.variables, 6u);
  EXPECT_EQ(study.configurations[1].settings.generations, 12u);
  EXPECT_THAT(study.configurations[1].shaping, ::testing::StartsWith("novelty-bonus:k=3,"));
  EXPECT_EQ(study.seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(study.baseline, "none");
  // The identity does not depend on labels or order.
  const Study renamed =
      read_study_spec(spec("renamed.yaml",
                           "problems: [{problem: zdt1, variables: 6, name: other}]\n"
                           "shaping: ['novelty-bonus:k=5']\nsettings: {population: 8}\n"
                           "budget: {generations: 12}\n"),
                      registry);
  EXPECT_EQ(renamed.configurations[0].id, study.configurations[2].id);
  EXPECT_EQ(
      summary_columns(study),
      (std::vector<std::string>{"config", "problem", "algorithm", "variant", "shaping", "refine",
                                "k", "seed", "hypervolume", "evaluations", "generations", "seconds",
                                "front_size", "entropy", "moshape_version"}));
}

TEST_F(StudyRunner, EntriesNameTheirOwnShapingVariants) {
  ShaperRegistry registry = builtin_shaper_registry();
  // nsga2 replaces the study's list with its own; zdt2 keeps only `none`.
  const Study study = read_study_spec(
      spec("entries.yaml",
           "problems: [{problem: zdt1}, {problem: zdt2, shaping: none}]\n"
           "algorithms:\n"
           "  - {algorithm: nsga2, shaping: ['none', 'novelty-bonus:k=[3,5]']}\n"
           "  - spea2\n"
           "shaping: [none]\nsettings: {population: 8}\nbudget: {generations: 2}\n"),
      registry);
  std::vector<std::string> listed;
  for (const StudyConfiguration& c : study.configurations)
    listed.push_back(c.problem + " / " + c.variant);
  EXPECT_EQ(listed,
            (std::vector<std::string>{"zdt1 / nsga2 none", "zdt1 / nsga2 novelty-bonus k = 3",
                                      "zdt1 / nsga2 novelty-bonus k = 5", "zdt1 / spea2 none",
                                      "zdt2 / nsga2 none", "zdt2 / spea2 none"}));
  const std::string misspelt = spec(
      "misspelt.yaml", "problems: [{problem: zdt1, shaping: 'novelty:k=3'}]\nshaping: [none]\n");
  EXPECT_THAT([&] { read_study_spec(misspelt, registry); },
              testing::ThrowsMessage<ParseError>(HasSubstr(
                  misspelt + ":1: problem zdt1: shaping = 'novelty:k=3' is invalid; expected "
                             "variants the study's or an algorithm's `shaping:` names")));
  const std::string in_settings =
      spec("settings.yaml", "problems: [{problem: zdt1}]\nsettings:\n  shaping: none\n");
  EXPECT_THAT([&] { read_study_spec(in_settings, registry); },
              testing::ThrowsMessage<ParseError>(
                  HasSubstr(in_settings + ":3: settings: key 'shaping' is invalid here")));
}

// A shaping variant takes a display name; the name is its label (baseline:, the report) but not
// part of its identity.
TEST_F(StudyRunner, ShapingVariantsTakeNamesThatAreNotTheirIdentity) {
  ShaperRegistry registry = builtin_shaper_registry();
  const std::string body_end = "settings: {population: 8}\nbudget: {generations: 2}\n";
  const Study named =
      read_study_spec(spec("named.yaml",
                           "problems: [{problem: zdt1}]\n"
                           "shaping:\n"
                           "  - {name: no bonus, shaping: none}\n"
                           "  - {name: \"β = 0.05\", shaping: \"entropy-bonus:beta=0.05,k=5\"}\n"
                           "  - novelty-bonus:k=3\n"
                           "baseline: no bonus\n" +
                               body_end),
                      registry);
  ASSERT_EQ(named.configurations.size(), 3u);
  EXPECT_EQ(named.configurations[0].variant, "no bonus");
  EXPECT_EQ(named.configurations[1].variant, "β = 0.05");
  EXPECT_EQ(named.configurations[2].variant, "novelty-bonus");  // the one spec of its rule
  EXPECT_EQ(named.baseline, "no bonus");
  EXPECT_TRUE(named.baseline_given);
  EXPECT_THAT(named.configurations[1].shaping, HasSubstr("entropy-bonus:beta=0.05"));
  const Study plain =
      read_study_spec(spec("plain.yaml",
                           "problems: [{problem: zdt1}]\n"
                           "shaping: [none, \"entropy-bonus:beta=0.05,k=5\", novelty-bonus:k=3]\n" +
                               body_end),
                      registry);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(named.configurations[i].id, plain.configurations[i].id) << i;
  EXPECT_EQ(plain.baseline, "none");  // the first variant, taken because the spec names none
  EXPECT_FALSE(plain.baseline_given);

  const auto refused = [&](const std::string& file, const std::string& shaping,
                           const std::string& message) {
    const std::string path =
        spec(file, "problems: [{problem: zdt1}]\nshaping:\n" + shaping + body_end);
    EXPECT_THAT([&] { read_study_spec(path, registry); },
                testing::ThrowsMessage<Error>(HasSubstr(message)))
        << shaping;
  };
  refused("grid.yaml", "  - {name: many, shaping: \"novelty-bonus:k=[3,5]\"}\n",
          "shaping variant 'many': shaping = 'novelty-bonus:k=[3,5]' is invalid; expected one "
          "spec for one name (it expands to 2 variants)");
  refused("twice.yaml", "  - {name: a, shaping: none}\n  - {name: b, shaping: none}\n",
          "shaping variant 'b': 'none' is already named 'a'; expected one name per spec");
  refused("same-name.yaml",
          "  - {name: a, shaping: none}\n  - {name: a, shaping: novelty-bonus:k=3}\n",
          "configuration zdt1 / a: two different configurations have this variant name");
  refused("no-name.yaml", "  - {shaping: none}\n", "key 'name'");
  refused("extra.yaml", "  - {name: a, shaping: none, beta: 1}\n", "beta");
}

TEST(ShortShapingNames, NameTheParametersThatVaryAndTheRuleWhereThereAreSeveral) {
  const std::string bonus = "entropy-bonus:beta=0,schedule=constant,k=5,estimator=proxy";
  const std::string more = "entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy";
  const std::string kl = "entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=kl";
  EXPECT_EQ(short_shaping_names({bonus, more}), (std::vector<std::string>{"β = 0", "β = 0.05"}));
  EXPECT_EQ(short_shaping_names({bonus, kl}),
            (std::vector<std::string>{"β = 0, estimator = proxy", "β = 0.05, estimator = kl"}));
  EXPECT_EQ(short_shaping_names({"none", more, "novelty-bonus:k=15,weight=0.1"}),
            (std::vector<std::string>{"none", "entropy-bonus", "novelty-bonus"}));
  EXPECT_EQ(short_shaping_names({"none", bonus, more}),
            (std::vector<std::string>{"none", "entropy-bonus β = 0", "entropy-bonus β = 0.05"}));
  EXPECT_EQ(short_shaping_names({more}), (std::vector<std::string>{"entropy-bonus"}));
  // A label equal to a given name, or to another label, is the spec itself.
  EXPECT_EQ(short_shaping_names({bonus, more}, {"β = 0"}),
            (std::vector<std::string>{bonus, "β = 0.05"}));
  EXPECT_EQ(short_shaping_names({"x:a=1", "x:a=1,b=2"}),
            (std::vector<std::string>{"x:a=1", "b = 2"}));
}

TEST_F(StudyRunner, ABaselineMayBeTheShapingSpecOfOneVariant) {
  ShaperRegistry registry = builtin_shaper_registry();
  const std::string body =
      "problems: [{problem: zdt1}]\n"
      "shaping: ['entropy-bonus:beta=[0,0.05],k=5']\n"
      "settings: {population: 8}\nbudget: {generations: 2}\n";
  const Study study = read_study_spec(
      spec("by-spec.yaml", body + "baseline: entropy-bonus:beta=0.05,k=5\n"), registry);
  EXPECT_EQ(study.baseline, "β = 0.05");
  EXPECT_EQ(variant_label_of(study, "β = 0", registry, "baseline"), "β = 0");
  EXPECT_EQ(variant_label_of(study, "entropy-bonus:beta=0", registry, "baseline"), "β = 0");
  EXPECT_THAT([&] { variant_label_of(study, "none", registry, "--baseline"); },
              testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("--baseline = 'none' is invalid; expected one of the variants: β = 0, "
                            "β = 0.05")));
  const std::string two = spec("two.yaml",
                               "problems: [{problem: zdt1}]\nalgorithms: [nsga2, spea2]\n"
                               "shaping: [none]\nsettings: {population: 8}\n"
                               "budget: {generations: 2}\nbaseline: none\n");
  EXPECT_THAT([&] { read_study_spec(two, registry); },
              testing::ThrowsMessage<ParseError>(HasSubstr(
                  two + ":6: baseline = 'none' is invalid; expected one variant's label; that "
                        "shaping spec runs in nsga2 none, spea2 none")));
}

TEST_F(StudyRunner, SpecErrorsNameFileLineAndWhatWasExpected) {
  ShaperRegistry registry = builtin_shaper_registry();
  const std::string unknown = spec("unknown.yaml", "problems: [{problem: zdt1}]\nseed: 1..3\n");
  EXPECT_THAT(
      [&] { read_study_spec(unknown, registry); },
      testing::ThrowsMessage<ParseError>(HasSubstr(
          unknown + ":2: study spec: unknown key 'seed'; expected one of: name, problems")));
  const std::string setting = spec("setting.yaml", "problems: [{problem: zdt1, populaton: 8}]\n");
  EXPECT_THAT([&] { read_study_spec(setting, registry); },
              testing::ThrowsMessage<ParseError>(
                  HasSubstr(setting + ":1: key 'populaton': unknown setting; expected one of:")));
  const std::string seeds = spec("seeds.yaml", "problems: [{problem: zdt1}]\nseeds: 5..2\n");
  EXPECT_THAT([&] { read_study_spec(seeds, registry); },
              testing::ThrowsMessage<ParseError>(HasSubstr(
                  seeds + ":2: seeds = '5..2' is invalid; expected a range first..last")));
  const std::string baseline =
      spec("baseline.yaml", "problems: [{problem: zdt1}]\nshaping: [none]\nbaseline: nope\n");
  EXPECT_THAT([&] { read_study_spec(baseline, registry); },
              testing::ThrowsMessage<ParseError>(HasSubstr(
                  baseline + ":3: baseline = 'nope' is invalid; expected one of the variants: "
                             "none")));
  const std::string rule =
      spec("rule.yaml", "problems: [{problem: zdt1}]\nshaping: ['entropy-bonus:beta=[0,-1]']\n");
  EXPECT_THAT([&] { read_study_spec(rule, registry); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr(
                  rule + ": configuration zdt1 / nsga2 / entropy-bonus:beta=-1: shaping rule "
                         "'entropy-bonus': beta = '-1'")));
  const std::string same =
      spec("same.yaml", "problems: [{problem: zdt1}]\nshaping: ['none', 'none:']\n");
  EXPECT_ANY_THROW(read_study_spec(same, registry));
  const std::string twice = spec("twice.yaml", "problems: [{problem: zdt1}, {problem: zdt1}]\n");
  EXPECT_THAT([&] { read_study_spec(twice, registry); },
              testing::ThrowsMessage<ParseError>(HasSubstr(
                  "problems: two entries are labelled 'zdt1'; give each a distinct `name:`")));
}

TEST_F(StudyRunner, ATrialDirectoryThatIsNotAFinishedTrialIsRefusedByName) {
  const std::string path = spec("small.yaml", small_spec);
  ASSERT_EQ(run(path, "dir").failed, 0u);
  const Study study = read_study((root_ / "dir").string());
  // An empty directory where a later seed's trial would go, as a cut copy leaves.
  const fs::path empty = root_ / "dir" / trial_path(study.configurations[0].id, 4);
  fs::create_directories(empty);
  std::string extended = small_spec;
  extended.replace(extended.find("seeds: 1..3"), 11, "seeds: 1..4");
  const std::string grown = spec("grown.yaml", extended);
  for (const bool dry : {true, false}) {
    StudyOptions options;
    options.jobs = 1;
    options.extend = true;
    options.dry_run = dry;
    std::ostringstream out;
    EXPECT_THAT([&] { run_study(grown, (root_ / "dir").string(), options, out); },
                testing::ThrowsMessage<InvalidArgument>(
                    empty.string() + " is not a finished trial (no run.yaml, no generations.csv, "
                                     "no front.csv); trial directories appear only when complete, "
                                     "so this one was made by something else: remove it and "
                                     "rerun, and the trial runs again"))
        << (dry ? "dry run" : "run");
  }
  // Removed, the trial runs, and the summary holds it.
  fs::remove(empty);
  StudyOptions options;
  options.jobs = 1;
  options.extend = true;
  std::ostringstream out;
  EXPECT_EQ(run_study(grown, (root_ / "dir").string(), options, out).summary.size(), 12u);
}

TEST_F(StudyRunner, ASummaryIsNeverReplacedByASmallerOne) {
  const std::string path = spec("small.yaml", small_spec);
  ASSERT_EQ(run(path, "dir").failed, 0u);
  const Study study = read_study((root_ / "dir").string());
  const std::string before = slurp(root_ / "dir" / "summary.csv");
  const std::string gone = trial_path(study.configurations[1].id, 2);
  fs::remove_all(root_ / "dir" / gone);
  EXPECT_THAT(
      [&] { rebuild_summary((root_ / "dir").string(), study); },
      testing::ThrowsMessage<Error>(HasSubstr("summary.csv lists " + gone +
                                              ", which the study directory no longer holds; the "
                                              "summary is not replaced by a smaller one")));
  EXPECT_EQ(slurp(root_ / "dir" / "summary.csv"), before);
  // The study runs the trial again, and the summary is whole again.
  EXPECT_EQ(run(path, "dir").ran, 1u);
  const std::string after = slurp(root_ / "dir" / "summary.csv");
  EXPECT_EQ(std::count(after.begin(), after.end(), '\n'),
            std::count(before.begin(), before.end(), '\n'));
}

TEST_F(StudyRunner, TheSummaryWaitsForTrialsAnotherRankReportedFinished) {
  const std::string path = spec("small.yaml", small_spec);
  ASSERT_EQ(run(path, "dir").failed, 0u);
  const Study study = read_study((root_ / "dir").string());
  const std::string late = trial_path(study.configurations[2].id, 3);
  const fs::path hidden = root_ / "hidden";
  fs::rename(root_ / "dir" / late, hidden);
  const std::string before = slurp(root_ / "dir" / "summary.csv");
  // Never visible: named after the wait, and the summary kept.
  EXPECT_THAT(
      [&] {
        rebuild_summary_when_visible((root_ / "dir").string(), study, {late},
                                     std::chrono::milliseconds(300));
      },
      testing::ThrowsMessage<Error>(
          HasSubstr("trials reported finished are not visible in " + (root_ / "dir").string() +
                    " after 300 ms (a network file system's cache?): " + late)));
  EXPECT_EQ(slurp(root_ / "dir" / "summary.csv"), before);
  // Visible half a second later: the rebuild waits for it and holds every trial.
  std::thread arrives([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    fs::rename(hidden, root_ / "dir" / late);
  });
  const std::vector<TrialSummary> rows = rebuild_summary_when_visible(
      (root_ / "dir").string(), study, {late}, std::chrono::seconds(10));
  arrives.join();
  EXPECT_EQ(rows.size(), 9u);
}

TEST_F(StudyRunner, SizesAScenarioFixesAreBlankInTheSummary) {
  const std::string path = spec("mixed.yaml",
                                "name: mixed\n"
                                "problems:\n"
                                "  - problem: zdt1\n"
                                "    variables: 6\n"
                                "  - name: wall\n"
                                "    scenario: " +
                                    std::string(MOSHAPE_ROVER_SCENARIOS) +
                                    "/exp1-wall.yaml\n"
                                    "    reference_point: [-1, -1]\n"
                                    "shaping: [none]\n"
                                    "settings: {population: 8}\n"
                                    "budget: {generations: 2}\n"
                                    "seeds: [1]\n");
  ASSERT_EQ(run(path, "mixed").failed, 0u);
  std::ifstream summary(root_ / "mixed/summary.csv");
  std::string header, zdt, wall;
  std::getline(summary, header);
  std::getline(summary, zdt);
  std::getline(summary, wall);
  EXPECT_THAT(header, HasSubstr(",objectives,variables,"));
  EXPECT_THAT(zdt, HasSubstr(",2,6,"));
  EXPECT_THAT(wall, HasSubstr(",,,"));  // not "0,0"
  EXPECT_THAT(wall, Not(HasSubstr(",0,0,")));
}

TEST_F(StudyRunner, RunsResumesAndWritesATidySummary) {
  const std::string path = spec("small.yaml", small_spec);
  const StudyOutcome first = run(path, "dir");
  EXPECT_EQ(first.trials, 9u);
  EXPECT_EQ(first.ran, 9u);
  EXPECT_EQ(first.failed, 0u);
  ASSERT_EQ(first.summary.size(), 9u);
  const Study study = read_study((root_ / "dir").string());
  for (const StudyConfiguration& c : study.configurations) {
    for (std::uint64_t seed : study.seeds)
      EXPECT_TRUE(fs::exists(root_ / "dir" / trial_path(c.id, seed) / "run.yaml"));
  }
  std::ifstream summary(root_ / "dir/summary.csv");
  std::string header;
  std::getline(summary, header);
  EXPECT_EQ(header,
            "config,problem,algorithm,variant,shaping,refine,k,seed,hypervolume,evaluations,"
            "generations,seconds,front_size,entropy,moshape_version,igd,igd_plus,epsilon");
  const auto before = contents(root_ / "dir");
  const StudyOutcome again = run(path, "dir");
  EXPECT_EQ(again.finished, 9u);
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(contents(root_ / "dir"), before);
  // summary.csv is rebuilt from the trial directories.
  fs::remove(root_ / "dir/summary.csv");
  run(path, "dir");
  EXPECT_EQ(contents(root_ / "dir"), before);
}

TEST_F(StudyRunner, ResultsAreIdenticalForAnyNumberOfJobs) {
  const std::string path = spec("small.yaml", small_spec);
  run(path, "one", StudyOptions{.jobs = 1});
  run(path, "two", StudyOptions{.jobs = 2});
  EXPECT_EQ(contents(root_ / "one"), contents(root_ / "two"));
}

TEST_F(StudyRunner, AChangedSpecIsRefusedAndExtendingEqualsTheLargerStudy) {
  const std::string path = spec("small.yaml", small_spec);
  run(path, "dir");
  std::string changed = small_spec;
  changed.replace(changed.find("population: 8"), 13, "population: 10");
  EXPECT_THAT([&] { run(spec("changed.yaml", changed), "dir"); },
              testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("the spec changes configuration zdt1 / none (")));
  EXPECT_THAT([&] { run(spec("changed.yaml", changed), "dir"); },
              testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("population: '8' -> '10'; a study's configurations cannot change")));
  std::string more = small_spec;
  more.replace(more.find("seeds: 1..3"), 11, "seeds: 1..5");
  const std::string more_path = spec("more.yaml", more);
  EXPECT_THAT([&] { run(more_path, "dir"); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr(
                  "the spec adds seed 4, seed 5 to the existing study; rerun with --extend")));
  const StudyOutcome extended = run(more_path, "dir", StudyOptions{.extend = true});
  EXPECT_EQ(extended.finished, 9u);
  EXPECT_EQ(extended.ran, 6u);
  run(more_path, "at-once");
  EXPECT_EQ(contents(root_ / "dir"), contents(root_ / "at-once"));
}

TEST_F(StudyRunner, DryRunListsTrialsAndWritesNothing) {
  const std::string path = spec("small.yaml", small_spec);
  std::ostringstream out;
  run_study(path, (root_ / "dry").string(), StudyOptions{.jobs = 1, .dry_run = true}, out);
  EXPECT_FALSE(fs::exists(root_ / "dry"));
  EXPECT_THAT(out.str(), HasSubstr("0 done, 9 to run; estimated time unknown"));
  run(path, "dir");
  std::ostringstream after;
  run_study(path, (root_ / "dir").string(), StudyOptions{.jobs = 2, .dry_run = true}, after);
  EXPECT_THAT(after.str(), HasSubstr("done    trials/"));
  EXPECT_THAT(after.str(), HasSubstr("9 done, 0 to run; estimated time 0s with 2 jobs"));
}

// The study of the kill test: 24 short rover trials, each writing six files.
const std::string kill_spec =
    "problems:\n"
    "  - scenario: " MOSHAPE_ROVER_SCENARIOS
    "/exp1-wall.yaml\n"
    "    reference_point: [-1, -1]\n"
    "shaping: [none, 'entropy-bonus:beta=0.05,k=5']\n"
    "budget: {generations: 20}\n"
    "seeds: 1..12\n";

// A whole number from the environment variable `name`, or `fallback` when it is not set.
std::uint64_t environment_number(const char* name, std::uint64_t fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  const char* end = text + std::strlen(text);
  std::uint64_t value = 0;
  const auto [stop, error] = std::from_chars(text, end, value);
  if (error != std::errc() || stop != end) {
    throw std::invalid_argument(std::string(name) + " = '" + text +
                                "' is invalid; expected a whole number");
  }
  return value;
}

// run_study in a child process, which the test may kill at any moment.
pid_t start_study(const std::string& spec_path, const fs::path& dir) {
  const pid_t child = fork();
  if (child == 0) {
    std::ostringstream quiet;
    try {
      run_study(spec_path, dir.string(), StudyOptions{.jobs = 1}, quiet);
    } catch (...) {
      _exit(2);
    }
    _exit(0);
  }
  return child;
}

// What the study was doing when it was killed, read from what it left behind that the kill
// before had not: a trial's staging directory holding only its generation log (the trial was
// computing), one holding more files (they were being written), a temporary of a file being
// replaced (summary.csv, study.yaml, a scenario copy), or nothing new (starting, between trials).
struct KillMoments {
  std::size_t computing = 0;
  std::size_t writing = 0;
  std::size_t replacing = 0;
  std::size_t nothing_in_flight = 0;
  std::set<fs::path> seen;

  void add(const fs::path& dir) {
    bool computed = false;
    bool wrote = false;
    bool replaced = false;
    if (fs::exists(dir)) {
      for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        const bool staging = entry.is_directory() && name.find(".partial-") != std::string::npos;
        const bool temporary = name.find(".tmp-") != std::string::npos;
        if ((!staging && !temporary) || !seen.insert(entry.path()).second) continue;
        if (temporary) {
          replaced = true;
        } else if (std::distance(fs::directory_iterator(entry.path()), {}) > 1) {
          wrote = true;
        } else {
          computed = true;
        }
      }
    }
    ++(wrote ? writing : replaced ? replacing : computed ? computing : nothing_in_flight);
  }
};

// A study killed with SIGKILL at random moments, again and again, loses at most its running
// trials; resumed, it ends byte-identical to one that was never interrupted (the seconds
// columns aside). The moments come from an engine with a fixed seed, spread over the first half
// of the clean run's measured time: each kill loses the running trial's work, so every kill
// lands on a running study (should the machine speed up so much that the study ends first, the
// killed sequence is repeated with the moments halved, up to three times). The default suite kills
// 4 times; MOSHAPE_KILL_COUNT=20 runs the 20 in a row, MOSHAPE_KILL_SEED=S draws other
// moments.
TEST_F(StudyRunner, AKilledStudyResumesToTheSameResult) {
  const std::uint64_t kills = environment_number("MOSHAPE_KILL_COUNT", 4);
  const std::uint64_t seed = environment_number("MOSHAPE_KILL_SEED", 14);
  const std::string path = spec("kill.yaml", kill_spec);
  const auto started = std::chrono::steady_clock::now();
  const pid_t clean = start_study(path, root_ / "clean");
  ASSERT_GE(clean, 0);
  int status = 0;
  waitpid(clean, &status, 0);
  const auto clean_time = std::chrono::steady_clock::now() - started;
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);

  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> share(0.0, 0.5);
  std::vector<double> moments(kills);
  for (double& moment : moments)
    moment = share(engine);
  std::sort(moments.begin(), moments.end());
  const fs::path dir = root_ / "killed";
  // A machine that speeds up after the clean run (a neighbouring test ending) can let the
  // study finish before a kill: then the killed sequence starts over, its moments halved.
  KillMoments observed;
  bool every_kill_hit = false;
  int attempts = 0;
  for (double scale = 1.0; attempts < 4 && !every_kill_hit; scale /= 2, ++attempts) {
    fs::remove_all(dir);
    observed = KillMoments{};
    every_kill_hit = true;
    double previous = 0.0;
    for (std::uint64_t round = 0; round < kills && every_kill_hit; ++round) {
      const auto delay = std::chrono::duration_cast<std::chrono::microseconds>(
          clean_time * scale * (moments[round] - previous));
      previous = moments[round];
      const pid_t child = start_study(path, dir);
      ASSERT_GE(child, 0);
      std::this_thread::sleep_for(delay);
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        every_kill_hit = false;  // finished first
        break;
      }
      ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
          << "kill " << round + 1 << " of " << kills << ": the study neither ended nor was killed";
      observed.add(dir);
    }
  }
  ASSERT_TRUE(every_kill_hit) << "in each of " << attempts << " attempts the study ended before "
                              << "one of its kills (moments down to 1/8 of the clean run's time)";
  const StudyOutcome resumed = run(path, "killed");
  EXPECT_EQ(resumed.failed, 0u);
  EXPECT_EQ(contents(root_ / "killed"), contents(root_ / "clean"));
  std::cout << "killed " << kills << " times (seed " << seed << ", clean run "
            << std::chrono::duration_cast<std::chrono::milliseconds>(clean_time).count()
            << " ms): " << observed.computing << " while a trial computed, " << observed.writing
            << " while a trial wrote its files, " << observed.replacing
            << " while a file was replaced, " << observed.nothing_in_flight
            << " with nothing in flight; attempts " << attempts
            << "; the resumed study matched the clean one\n";
}

TEST_F(StudyRunner, ItsResolvedStudyYamlRerunsTheStudyIntoItsOwnDirectory) {
  const std::string path = spec("kill.yaml",
                                "problems:\n"
                                "  - scenario: " MOSHAPE_ROVER_SCENARIOS
                                "/exp1-wall.yaml\n"
                                "shaping: [none]\n"
                                "budget: {generations: 5}\n"
                                "settings: {population: 8, threads: 0}\n"
                                "seeds: 1..2\n");
  run(path, "dir", StudyOptions{.jobs = 2});
  const auto before = contents(root_ / "dir");
  // The resolved file as the spec: nothing to run, no second copy of the scenario.
  const StudyOutcome again = run((root_ / "dir/study.yaml").string(), "dir");
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(contents(root_ / "dir"), before);
  std::size_t copies = 0;
  for (const auto& entry : fs::directory_iterator(root_ / "dir/scenarios"))
    copies += entry.is_regular_file();
  EXPECT_EQ(copies, 1u);
  // Deleting the copies is allowed too: they are written anew from the spec.
  fs::remove_all(root_ / "dir/scenarios");
  EXPECT_EQ(run(path, "dir").ran, 0u);
  EXPECT_EQ(contents(root_ / "dir"), before);
}

TEST_F(StudyRunner, TrialsWithoutTheirStudyYamlAreNotReused) {
  const std::string path = spec("orphan.yaml",
                                "problems: [{problem: zdt1}]\nshaping: [none]\n"
                                "settings: {population: 8}\nbudget: {generations: 2}\n"
                                "seeds: 1..2\nlog_every: 1\n");
  run(path, "dir");
  fs::remove(root_ / "dir/study.yaml");
  // With log_every 2 the finished trials' logs would no longer be what the spec says.
  const std::string changed = spec("orphan2.yaml",
                                   "problems: [{problem: zdt1}]\nshaping: [none]\n"
                                   "settings: {population: 8}\nbudget: {generations: 2}\n"
                                   "seeds: 1..2\nlog_every: 2\n");
  std::ostringstream out;
  try {
    run_study(changed, (root_ / "dir").string(), StudyOptions{}, out);
    FAIL() << "no error";
  } catch (const InvalidArgument& error) {
    EXPECT_THAT(std::string(error.what()),
                HasSubstr("dir holds trials but no study.yaml (deleted?): their settings cannot "
                          "be checked against the spec; restore study.yaml or use a new "
                          "directory"));
  }
  EXPECT_FALSE(fs::exists(root_ / "dir/study.yaml"));  // nothing written
  StudyOptions dry;
  dry.dry_run = true;
  EXPECT_THROW(run_study(changed, (root_ / "dir").string(), dry, out), InvalidArgument);
}

TEST_F(StudyRunner, EqualRunsWrittenDifferentlyHaveOneIdentity) {
  ShaperRegistry registry = builtin_shaper_registry();
  const Study lower = read_study_spec(
      spec("lower.yaml", "problems: [{problem: dtlz2}]\nshaping: [none]\n"), registry);
  const Study upper = read_study_spec(
      spec("upper.yaml", "problems: [{problem: DTLZ2, objectives: 3}]\nshaping: [none]\n"),
      registry);
  EXPECT_EQ(lower.configurations[0].id, upper.configurations[0].id);
  EXPECT_EQ(lower.configurations[0].settings.objectives, 3u);
}

TEST_F(StudyRunner, WarnsOnceForAConfigurationWhoseRuleChangesNothing) {
  std::ostringstream progress;
  std::ostringstream out;
  run_study(spec("warn.yaml",
                 "problems: [{problem: zdt1}]\nshaping: ['entropy-bonus:beta=0.05']\n"
                 "settings: {population: 8}\nbudget: {generations: 2}\nseeds: 1..2\n"),
            (root_ / "dir").string(), StudyOptions{.jobs = 1, .progress = &progress}, out);
  EXPECT_THAT(progress.str(), HasSubstr("moshape study: warning: zdt1 / entropy-bonus: shaping '"));
  const std::string text = progress.str();
  EXPECT_EQ(text.find("moshape study: warning:"), text.rfind("moshape study: warning:"));
}

}  // namespace
}  // namespace moshape
