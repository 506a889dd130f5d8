// The registries of algorithms and problems, plug-ins adding to them, and what stays compatible:
// the configuration ids of the shipped specs and study directories written before them.
#include <moshape/runs/registries.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <moshape/algorithms/conformance.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/version.hpp>
#include <moshape/problems/conformance.hpp>
#include <moshape/reports/report.hpp>
#include <moshape/runs/single_run.hpp>
#include <moshape/studies/study.hpp>

#include "studies/study_test_support.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using testing_support::slurp;

class Registry : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("moshape_registries_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(root_ / name) << text;
    return (root_ / name).string();
  }
  StudyOutcome study(const std::string& spec, const std::string& dir) {
    std::ostringstream out;
    return run_study(spec, (root_ / dir).string(), StudyOptions{.jobs = 1}, out);
  }
  fs::path root_;
};

TEST_F(Registry, AlgorithmSpecsAreCheckedAndCanonical) {
  const AlgorithmRegistry registry = builtin_algorithm_registry();
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"mome", "nsga2", "spea2"}));
  EXPECT_EQ(registry.parse("nsga2:survival=pruning-crowding").canonical_spec(),
            "nsga2:survival=pruning-crowding,duplicates=keep");
  AlgorithmContext context;
  context.population = 40;
  EXPECT_EQ(registry.canonical_spec("spea2", context), "spea2:archive=40");
  EXPECT_EQ(registry.canonical_spec("spea2:archive=7", context), "spea2:archive=7");
  EXPECT_THAT([&] { registry.parse("moead"); },
              testing::ThrowsMessage<InvalidArgument>(
                  "algorithm = 'moead' is unknown; expected one of: mome, nsga2, spea2"));
  EXPECT_THAT([&] { registry.parse("nsga2:archive=3"); },
              testing::ThrowsMessage<InvalidArgument>(
                  "algorithm 'nsga2' has no parameter 'archive'; its parameters: survival, "
                  "duplicates"));
  EXPECT_THAT([&] { registry.parse("spea2:archive=-1"); },
              testing::ThrowsMessage<InvalidArgument>(
                  "algorithm 'spea2': archive = '-1' is invalid; expected an integer in [0, "
                  "2147483647]"));
  EXPECT_THAT(registry.describe(), HasSubstr("      survival=crowding  truncation"));
  AlgorithmRegistry mine;
  EXPECT_THAT(
      [&] {
        mine.add({"bad name", "", {}, nullptr, false, {}});
      },
      testing::ThrowsMessage<InvalidArgument>(HasSubstr("algorithm name 'bad name'")));
  EXPECT_THAT(
      [&] {
        mine.add({"x", "", {}, nullptr, false, {}});
      },
      testing::ThrowsMessage<InvalidArgument>("algorithm 'x' has no factory"));
}

TEST_F(Registry, ProblemSpecsAreCheckedAndTheBuiltInsConform) {
  const ProblemRegistry registry = builtin_problem_registry();
  EXPECT_TRUE(registry.contains("ZDT1"));
  EXPECT_EQ(registry.parse("DTLZ2:objectives=4").canonical_spec(),
            "dtlz2:objectives=4,variables=0");
  EXPECT_EQ(registry.make("dtlz2:objectives=4").objective_count(), 4u);
  EXPECT_THAT([&] { registry.parse("zdt5"); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr(
                  "problem = 'zdt5' is unknown; expected one of: dtlz1, dtlz2, dtlz3, dtlz4, "
                  "dtlz5, dtlz6, dtlz7, rover, zdt1")));
  EXPECT_THAT([&] { registry.make("rover"); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("is read from a file")));
  for (const char* name : {"zdt1", "zdt4", "zdt6", "dtlz1", "dtlz7"}) {
    EXPECT_THAT(check_problem_conformance(registry.domain(name), registry.make(name)), IsEmpty())
        << name;
  }
  const std::string scenario = std::string(MOSHAPE_ROVER_SCENARIOS) + "/exp1-wall.yaml";
  std::ifstream in(scenario);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Problem rover = registry.make("rover", scenario, text);
  EXPECT_THAT(check_problem_conformance(registry.domain("rover"), rover, 4), IsEmpty());
  const std::vector<BehaviourDescriptor> descriptors = registry.domain("rover").descriptors(rover);
  ASSERT_EQ(descriptors.size(), 2u);
  EXPECT_EQ(descriptors[0].name, "final-positions");
  EXPECT_EQ(descriptors[0].components.front(), "rover0.x");
  EXPECT_THAT(registry.describe(), HasSubstr("  rover: the paper's multi-rover domain"));
}

TEST_F(Registry, TheBuiltInAlgorithmsConform) {
  const Problem problem = builtin_problem_registry().make("zdt1:variables=5");
  RunLimits limits;
  limits.generations = 4;
  limits.reference_point = Vector::Constant(2, 11.0);
  AlgorithmContext context;
  context.population = 12;
  for (const char* spec : {"nsga2", "nsga2:survival=pruning-crowding", "spea2:archive=6"}) {
    const auto algorithm = builtin_algorithm_registry().make(spec, context);
    EXPECT_THAT(check_algorithm_conformance(*algorithm, problem, limits), IsEmpty()) << spec;
  }
  limits.generations = 0;
  limits.evaluations = 50;
  const auto budgeted = builtin_algorithm_registry().make("nsga2", context);
  EXPECT_THAT(check_algorithm_conformance(*budgeted, problem, limits), IsEmpty());
}

TEST_F(Registry, APluginAddsAnAlgorithmAndAProblemThatConform) {
  Registries registries = builtin_registries();
  const std::size_t bundled = registries.loaded_plugins.size();  // the pagmo2 bridge, if built
  load_plugin(MOSHAPE_TEST_PLUGIN_COMPONENTS, registries);
  load_plugin(MOSHAPE_TEST_PLUGIN_COMPONENTS, registries);  // a second load is harmless
  ASSERT_TRUE(registries.algorithms.contains("random-search"));
  ASSERT_TRUE(registries.problems.contains("two-spheres"));
  EXPECT_EQ(registries.loaded_plugins.size(), bundled + 1);
  const Problem problem = registries.problems.make("two-spheres:variables=4");
  EXPECT_EQ(problem.dimension(), 4);
  EXPECT_THAT(check_problem_conformance(registries.problems.domain("two-spheres"), problem),
              IsEmpty());
  AlgorithmContext context;
  context.population = 10;
  context.variation.crossover = nullptr;
  const auto algorithm = registries.algorithms.make("random-search:restart=0.2", context);
  RunLimits limits;
  limits.generations = 5;
  limits.reference_point = Vector::Constant(2, 16.0);
  EXPECT_THAT(check_algorithm_conformance(*algorithm, problem, limits), IsEmpty());
  // The algorithm cannot refine inside a run, and says so.
  context.refinement = RefinementSettings{};
  context.refinement->every = 5;
  EXPECT_THAT([&] { registries.algorithms.make("random-search", context); },
              testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("algorithm 'random-search' does not refine inside a run")));
  // A shaping plug-in of the older kind loads through the same function.
  load_plugin(MOSHAPE_TEST_PLUGIN_RULES, registries);
  EXPECT_GT(registries.shapers.names().size(), builtin_shaper_registry().names().size());
  EXPECT_THAT([&] { load_plugin("/nonexistent/libnothing.so", registries); },
              testing::ThrowsMessage<Error>(
                  HasSubstr("plugin '/nonexistent/libnothing.so': cannot be loaded")));
}

// A plug-in named by its bare file name in the current directory loads (dlopen alone would search
// only the system's library paths).
TEST_F(Registry, APluginInTheCurrentDirectoryLoadsByItsBareName) {
  const fs::path plugin(MOSHAPE_TEST_PLUGIN_COMPONENTS);
  const fs::path before = fs::current_path();
  fs::copy_file(plugin, root_ / "libmine.so");
  fs::current_path(root_);
  Registries registries = builtin_registries();
  std::string failure;
  try {
    load_plugin("libmine.so", registries);
  } catch (const Error& error) {
    failure = error.what();
  }
  fs::current_path(before);
  EXPECT_EQ(failure, "");
  EXPECT_TRUE(registries.problems.contains("two-spheres"));
}

// f1 = x, f2 = 1 - x on [0, 1]: a problem that code in the process registers.
ProblemDomain line_domain() {
  ProblemDomain line;
  line.name = "line";
  line.summary = "f1 = x, f2 = 1 - x";
  line.make = [](const ProblemSource&) -> Problem {
    struct Line {
      Bounds bounds() const { return {Vector::Zero(1), Vector::Ones(1)}; }
      std::vector<Sense> senses() const { return {Sense::minimise, Sense::minimise}; }
      Evaluation evaluate(const Vector& x) const {
        Evaluation e;
        e.objectives = Vector(2);
        e.objectives << x(0), 1 - x(0);
        e.behaviour = x.transpose();
        return e;
      }
    };
    return Line{};
  };
  return line;
}

TEST_F(Registry, CodeInTheProcessRegistersWithoutASharedLibrary) {
  Registries registries = builtin_registries();
  const ProblemDomain line = line_domain();
  registries.problems.add(line);
  RunConfig config;
  config.problem = "line";
  config.population = 8;
  config.generations = 3;
  EXPECT_THAT([&] { resolve_run(config, registries); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr(
                  "problem 'line' has no default reference point; expected reference_point")));
  config.reference_point = {2, 2};
  const ResolvedRun run = resolve_run(config, registries);
  EXPECT_EQ(run.config.problem, "line");
  EXPECT_EQ(run.config.algorithm, "nsga2:survival=crowding,duplicates=keep");
  EXPECT_EQ(execute_run(run).generations.size(), 4u);
}

TEST_F(Registry, ARunsDescriptorReachesMomeAndStaysOutOfOtherIdentities) {
  const Registries registries = builtin_registries();
  RunConfig config;
  config.problem = "zdt1";
  config.algorithm = "mome:cells=8,cvt_samples=200";
  config.population = 10;
  config.generations = 3;
  const ResolvedRun mome = resolve_run(config, registries);
  EXPECT_EQ(mome.config.descriptor, "first-two-variables");  // the problem's first, written out
  config.descriptor = "variables";
  EXPECT_NE(resolve_run(config, registries).identity, mome.identity);
  config.descriptor = "nope";
  EXPECT_THAT([&] { resolve_run(config, registries); },
              testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("descriptor = 'nope' is invalid; expected one problem 'zdt1' offers: "
                            "first-two-variables, variables")));
  RunConfig nsga2 = config;
  nsga2.algorithm = "nsga2";
  const ResolvedRun with = resolve_run(nsga2, registries);
  nsga2.descriptor.clear();
  EXPECT_EQ(with.config.descriptor, "");
  EXPECT_EQ(with.identity, resolve_run(nsga2, registries).identity);
  RunConfig line;
  line.problem = "zdt1";
  line.algorithm = "mome";
  line.scenario = "";
  const std::vector<std::string> outputs = {"moqd_score", "coverage"};
  std::vector<std::string> declared;
  for (const MetricSpec& metric : resolve_run(line, registries).metrics)
    declared.push_back(metric.name);
  for (const std::string& name : outputs)
    EXPECT_NE(std::find(declared.begin(), declared.end(), name), declared.end()) << name;
}

TEST_F(Registry, AStudyAndItsReportResolveNamesInTheCallersRegistries) {
  Registries registries = builtin_registries();
  ProblemDomain line = line_domain();
  line.default_reference_point = [](const Problem&) { return std::vector<double>{2.0, 2.0}; };
  registries.problems.add(line);
  const std::string spec = write("line.yaml",
                                 "problems: [{name: line, problem: line}]\n"
                                 "shaping: [none]\n"
                                 "budget: {generations: 3}\n"
                                 "seeds: 1..2\n"
                                 "settings: {population: 8}\n");
  std::ostringstream out;
  EXPECT_THAT([&] { study(spec, "without"); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("line")));
  const StudyOutcome outcome = run_study(spec, (root_ / "study").string(),
                                         StudyOptions{.jobs = 2, .registries = &registries}, out);
  EXPECT_EQ(outcome.ran, 2u);
  EXPECT_EQ(outcome.failed, 0u);
  EXPECT_ANY_THROW(write_report((root_ / "study").string()));
  ReportOptions options;
  options.registries = &registries;
  const ReportOutcome report = write_report((root_ / "study").string(), options);
  EXPECT_THAT(slurp(report.report), HasSubstr("line"));
}

TEST_F(Registry, PluginComponentsRunInAStudyAndAReportNextToBuiltIns) {
  const std::string spec = write("plugin-study.yaml",
                                 "problems:\n"
                                 "  - {name: spheres, problem: 'two-spheres:variables=3'}\n"
                                 "  - {problem: zdt1, variables: 4}\n"
                                 "algorithms: [nsga2, 'random-search:restart=0.2', spea2]\n"
                                 "shaping: [none]\n"
                                 "budget: {generations: 4}\n"
                                 "seeds: 1..3\n"
                                 "plugins: ['" +
                                     std::string(MOSHAPE_TEST_PLUGIN_COMPONENTS) +
                                     "']\n"
                                     "settings: {population: 8, threads: 1}\n");
  const StudyOutcome outcome = study(spec, "study");
  EXPECT_EQ(outcome.trials, 18u);
  EXPECT_EQ(outcome.failed, 0u);
  const Study read = read_study((root_ / "study").string());
  ASSERT_EQ(read.configurations.size(), 6u);
  EXPECT_EQ(read.configurations[1].settings.algorithm, "random-search:restart=0.2");
  EXPECT_EQ(read.configurations[0].settings.problem, "two-spheres");
  EXPECT_EQ(read.configurations[0].settings.variables, 3u);
  const ReportOutcome report = write_report((root_ / "study").string());
  const std::string md = slurp(report.report);
  EXPECT_THAT(md, HasSubstr("random-search:restart=0.2 none"));
  EXPECT_THAT(md, HasSubstr("spheres"));
  // Rerunning resumes: nothing left to run.
  EXPECT_EQ(study(spec, "study").ran, 0u);
}

TEST_F(Registry, MetricsAPluginDeclaresGetTheirColumnsAndReportSections) {
  const std::string spec = write("metrics-study.yaml",
                                 "problems: ['zdt1:variables=4']\n"
                                 "algorithms: [nsga2, spea2, 'random-search:restart=0.2']\n"
                                 "shaping: [duplicate-share]\n"
                                 "budget: {generations: 5}\n"
                                 "seeds: 1..4\n"
                                 "baseline: nsga2 duplicate-share\n"
                                 "plugins: ['" +
                                     std::string(MOSHAPE_TEST_PLUGIN_COMPONENTS) +
                                     "']\n"
                                     "settings: {population: 8}\n");
  const StudyOutcome outcome = study(spec, "study");
  ASSERT_EQ(outcome.failed, 0u);
  // The problem's, the rule's and (in its own rows) the algorithm's metric, in that order.
  std::ifstream summary(root_ / "study" / "summary.csv");
  std::string header;
  std::getline(summary, header);
  EXPECT_THAT(header, testing::EndsWith(",entropy,moshape_version,igd,igd_plus,epsilon,"
                                        "duplicate_share,archive_fill"));
  std::string row;
  while (std::getline(summary, row)) {
    const bool random = row.find("random-search") != std::string::npos;
    EXPECT_EQ(row.back() != ',', random) << row;  // archive_fill only where it was declared
  }
  const Study read = read_study((root_ / "study").string());
  const std::vector<MetricSpec> declared =
      read_run_metrics((root_ / "study" / trial_path(read.configurations[2].id, 1)).string());
  // The algorithm's, the problem's, the shaping rule's.
  ASSERT_EQ(declared.size(), 5u);
  EXPECT_EQ(declared[0].name, "archive_fill");
  EXPECT_EQ(declared[0].better, Better::higher);
  EXPECT_EQ(declared[1].name, "igd");
  EXPECT_EQ(declared[4].name, "duplicate_share");
  EXPECT_EQ(declared[4].better, Better::lower);
  const std::vector<GenerationStats> log = read_generations(
      (root_ / "study" / trial_path(read.configurations[0].id, 2) / "generations.csv").string());
  ASSERT_EQ(log.size(), 6u);
  for (const GenerationStats& g : log) {
    ASSERT_TRUE(g.metrics.count("duplicate_share")) << g.generation;
    EXPECT_GE(g.metrics.at("duplicate_share"), 0.0);
    EXPECT_LT(g.metrics.at("duplicate_share"), 1.0);
  }
  const ReportOutcome report = write_report((root_ / "study").string());
  const std::string md = slurp(report.report);
  EXPECT_THAT(md, HasSubstr("### Final duplicate_share (lower is better)\n\nshare of the shaped "
                            "rows repeating an earlier row's objectives, declared by the trials"));
  EXPECT_THAT(md, HasSubstr("### duplicate_share against the baseline `nsga2 duplicate-share`"));
  EXPECT_THAT(md, HasSubstr("### Final archive_fill (higher is better)"));
  EXPECT_THAT(md, HasSubstr("| random-search:restart=0.2 duplicate-share | 4 | no finished trials "
                            "on one side |"));  // nsga2 declares no archive_fill
  const std::string stats = slurp(report.stats);
  EXPECT_THAT(stats, HasSubstr("zdt1:variables=4,spea2 duplicate-share,nsga2 duplicate-share,"
                               "duplicate_share_mann_whitney_p,"));
  EXPECT_THAT(stats, HasSubstr("zdt1:variables=4,random-search:restart=0.2 duplicate-share,,"
                               "duplicate_share_n,4,"));
  EXPECT_THAT(stats, HasSubstr("zdt1:variables=4,random-search:restart=0.2 duplicate-share,,"
                               "archive_fill_mean,"));
}

TEST_F(Registry, AnAlgorithmGridStudyRunsOneConfigurationPerValue) {
  const std::string spec = write("grid.yaml",
                                 "problems: ['zdt1:variables=4']\n"
                                 "algorithms: ['nsga2:survival=[crowding,pruning-crowding]']\n"
                                 "budget: {generations: 3}\n"
                                 "seeds: [1]\n"
                                 "settings: {population: 8}\n");
  const StudyOutcome outcome = study(spec, "grid");
  EXPECT_EQ(outcome.trials, 2u);
  const Study read = read_study((root_ / "grid").string());
  EXPECT_EQ(read.configurations[0].problem, "zdt1:variables=4");
  EXPECT_EQ(read.configurations[0].settings.problem, "zdt1");
  EXPECT_EQ(read.configurations[0].settings.variables, 4u);
  EXPECT_EQ(read.configurations[0].algorithm, "nsga2:survival=crowding");
  EXPECT_EQ(read.configurations[1].algorithm, "nsga2:survival=pruning-crowding");
  EXPECT_EQ(read.configurations[1].settings.algorithm,
            "nsga2:survival=pruning-crowding,duplicates=keep");
}

TEST_F(Registry, ASpecStringAndASettingNamingOneThingAreRefused) {
  const std::string spec = write("both.yaml",
                                 "problems: [{problem: zdt1}]\n"
                                 "algorithms: ['nsga2:population=20']\n"
                                 "settings: {population: 50}\n");
  EXPECT_THAT([&] { study(spec, "both"); },
              testing::ThrowsMessage<Error>(HasSubstr(
                  "algorithm 'nsga2:population=20' and population = 50 both set population; "
                  "give one of them")));
  // Over a default (the scenario's Table 1 population of 75) the spec string wins.
  const std::string over =
      write("over.yaml", "problems: [{scenario: '" + std::string(MOSHAPE_ROVER_SCENARIOS) +
                             "/exp1-wall.yaml'}]\n"
                             "algorithms: ['nsga2:population=20']\n"
                             "budget: {generations: 1}\n");
  Registries registries = builtin_registries();
  const Study read = read_study_spec(over, registries);
  EXPECT_EQ(read.configurations[0].settings.population, 20u);
  EXPECT_EQ(read.configurations[0].settings.algorithm, "nsga2:survival=crowding,duplicates=keep");
}

// The ids of every configuration of the shipped specs, as the moshape before the registries
// computed them (tests/studies/data/shipped-spec-ids.txt): trials of studies run before keep
// their directories.
TEST_F(Registry, TheShippedSpecsKeepTheirConfigurationIds) {
  std::ifstream in(std::string(MOSHAPE_TEST_DATA) + "/shipped-spec-ids.txt");
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> expected;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto first = line.find('|');
    const auto last = line.rfind('|');
    expected[line.substr(0, first)].push_back(
        {line.substr(first + 1, last - first - 1), line.substr(last + 1)});
  }
  ASSERT_EQ(expected.size(), 8u);
  for (const auto& [file, ids] : expected) {
    Registries registries = builtin_registries();
    const Study read = read_study_spec(std::string(MOSHAPE_STUDY_SPECS) + "/" + file, registries);
    ASSERT_EQ(read.configurations.size(), ids.size()) << file;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const StudyConfiguration& c = read.configurations[i];
      EXPECT_EQ(c.problem + " / " + c.variant, ids[i].first) << file;
      EXPECT_EQ(c.id, ids[i].second) << file << ": " << ids[i].first;
    }
  }
}

// A study directory written by the moshape before the registries (nsga2 with survival and
// duplicates keys, spea2 with archive) resumes with nothing to run and reports.
TEST_F(Registry, AStudyWrittenBeforeTheRegistriesResumesAndReports) {
  fs::copy(std::string(MOSHAPE_TEST_DATA) + "/old-study", root_ / "old",
           fs::copy_options::recursive);
  fs::copy(std::string(MOSHAPE_TEST_DATA) + "/old-study.yaml", root_ / "old.yaml");
  // Its trials were run by moshape 0.1.0: refused unless the caller allows the change.
  std::ostringstream out;
  EXPECT_THAT([&] { run_study((root_ / "old.yaml").string(), (root_ / "old").string(), {}, out); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr(
                  "the study's trials so far were run by moshape 0.1.0, this is moshape " +
                  std::string(version_string) + "; results of the two may differ")));
  std::ostringstream progress;
  const StudyOutcome outcome =
      run_study((root_ / "old.yaml").string(), (root_ / "old").string(),
                StudyOptions{.jobs = 1, .allow_version_change = true, .progress = &progress}, out);
  EXPECT_THAT(progress.str(), HasSubstr("continuing as --allow-version-change asks"));
  EXPECT_EQ(outcome.trials, 6u);
  EXPECT_EQ(outcome.finished, 6u);
  EXPECT_EQ(outcome.ran, 0u);
  const Study read = read_study((root_ / "old").string());
  // The resumed study.yaml is written the new way: the parameters in the algorithm spec.
  EXPECT_EQ(read.configurations[1].settings.algorithm,
            "nsga2:survival=pruning-crowding,duplicates=last");
  EXPECT_EQ(read.configurations[2].settings.algorithm, "spea2:archive=8");
  const ReportOutcome report = write_report((root_ / "old").string());
  EXPECT_THAT(slurp(report.report), HasSubstr("nsga2-pcd none"));
  // Each trial's version is in the summary.
  EXPECT_THAT(slurp(root_ / "old" / "summary.csv"), HasSubstr(",0.1.0\n"));
  // Its resolved study.yaml, read back as a spec, gives the same ids.
  Registries registries = builtin_registries();
  const Study again = read_study_spec((root_ / "old" / "study.yaml").string(), registries);
  for (std::size_t i = 0; i < again.configurations.size(); ++i)
    EXPECT_EQ(again.configurations[i].id, read.configurations[i].id);
}

}  // namespace
}  // namespace moshape
