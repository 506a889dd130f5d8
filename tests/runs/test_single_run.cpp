#include <moshape/runs/single_run.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <moshape/core/errors.hpp>
#include <moshape/runs/output_files.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

RunConfig small_run(const std::string& problem, const std::string& shaping) {
  RunConfig config;
  config.problem = problem;
  config.population = 16;
  config.generations = 15;
  config.shaping = shaping;
  config.seed = 5;
  return config;
}

std::vector<double> hypervolumes(const SingleRunOutcome& outcome) {
  std::vector<double> values;
  for (const GenerationStats& g : outcome.generations)
    values.push_back(g.hypervolume);
  return values;
}

TEST(SingleRun, SameSeedGivesTheSameLogAndFrontForAnyThreadCount) {
  ShaperRegistry registry = builtin_shaper_registry();
  RunConfig config = small_run("zdt2", "novelty-bonus:k=4");
  const SingleRunOutcome one = execute_run(config, registry);
  config.threads = 2;
  const SingleRunOutcome two = execute_run(config, registry);
  EXPECT_EQ(hypervolumes(one), hypervolumes(two));
  EXPECT_EQ(one.result.objectives, two.result.objectives);
}

TEST(SingleRun, ResolvesTheShapingSpecAndReferencePoint) {
  ShaperRegistry registry = builtin_shaper_registry();
  const SingleRunOutcome outcome = execute_run(small_run("zdt1", "entropy-bonus"), registry);
  EXPECT_EQ(outcome.resolved.shaping,
            "entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12");
  EXPECT_EQ(outcome.resolved.reference_point, (std::vector<double>{1.1, 1.1}));
  EXPECT_EQ(outcome.generations.size(), 16u);
  EXPECT_EQ(outcome.generations.back().evaluations, 16u * 16u);
}

std::vector<fs::path> entries(const fs::path& dir) {
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(dir))
    found.push_back(entry.path().filename());
  return found;
}

TEST(SingleRun, OutputsAreStagedAndAFailedWriteLeavesNothing) {
  ShaperRegistry registry = builtin_shaper_registry();
  const SingleRunOutcome outcome = execute_run(small_run("zdt1", "none"), registry);
  const fs::path parent = fs::temp_directory_path() / "moshape_single_run_outputs";
  fs::remove_all(parent);
  const fs::path dir = parent / "run";
  write_run_outputs(dir.string(), outcome);
  for (const char* file : {"front.csv", "genomes.csv", "generations.csv", "run.yaml"}) {
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  }
  EXPECT_EQ(entries(parent), std::vector<fs::path>{"run"});  // no staging directory left
  // An ordinary directory, not mkdtemp's private one.
  const mode_t mask = ::umask(022);
  ::umask(mask);
  EXPECT_EQ(static_cast<unsigned>(fs::status(dir).permissions() & fs::perms::mask),
            0777u & ~static_cast<unsigned>(mask));
  EXPECT_THAT([&] { write_run_outputs(dir.string(), outcome); },
              testing::ThrowsMessage<Error>("output directory '" + dir.string() +
                                            "' already exists and is not empty; choose another "
                                            "one (runs are never overwritten)"));
  // A parent that is a file: nothing can be made, nothing is left behind.
  const fs::path file = parent / "afile";
  std::ofstream(file) << "x";
  EXPECT_THAT([&] { write_run_outputs((file / "sub").string(), outcome); },
              testing::ThrowsMessage<Error>("output directory '" + (file / "sub").string() +
                                            "' cannot be created: '" + file.string() +
                                            "' is a file, not a directory"));
  EXPECT_THAT([&] { write_run_outputs(file.string(), outcome); },
              testing::ThrowsMessage<Error>("output directory '" + file.string() +
                                            "' is an existing file; expected a directory that "
                                            "does not exist yet"));
  fs::remove(file);
  EXPECT_EQ(entries(parent), std::vector<fs::path>{"run"});
  fs::remove_all(parent);
}

TEST(SingleRun, AResolvedRunExecutesAgainWithIdenticalResults) {
  ShaperRegistry registry = builtin_shaper_registry();
  const ResolvedRun run = resolve_run(small_run("zdt2", "novelty-bonus:k=4"), registry);
  const SingleRunOutcome one = execute_run(run);
  const SingleRunOutcome two = execute_run(run);  // the novelty archive starts afresh
  EXPECT_EQ(hypervolumes(one), hypervolumes(two));
  EXPECT_EQ(one.result.objectives, two.result.objectives);
  EXPECT_EQ(one.identity, run_identity(run.config));
  EXPECT_THAT(run.config.shaping, ::testing::StartsWith("novelty-bonus:k=4,weight=0.1,"));
}

TEST(SingleRun, ResolveChecksEveryComponentBeforeAnythingRuns) {
  const ShaperRegistry registry = builtin_shaper_registry();
  RunConfig config = small_run("zdt1", "entropy-bonus:beta=-1");
  EXPECT_THAT([&] { resolve_run(config, registry); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("beta = '-1'")));
  config = small_run("zdt1", "none");
  config.population = 3;
  EXPECT_THAT([&] { resolve_run(config, registry); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("population = 3 is invalid")));
  config = small_run("zdt1", "none");
  config.mutation_rate = 7;
  config.mutation = "policy";
  EXPECT_THAT([&] { resolve_run(config, registry); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("rate = 7")));
  config = small_run("zdt1", "none");
  config.evaluations = 1000;
  config.refine = "bobyqa:members=4294967296,budget=4294967296";
  EXPECT_THAT([&] { resolve_run(config, registry); },
              testing::ThrowsMessage<InvalidArgument>(
                  "refine members x budget = 4294967296 x 4294967296 overflows; expected a "
                  "product below 2^64"));
  config = small_run("zdt1", "none");
  config.scenario = "/nonexistent/scenario.yaml";
  EXPECT_THAT([&] { resolve_run(config, registry); },
              testing::ThrowsMessage<InvalidArgument>(
                  "/nonexistent/scenario.yaml: cannot open file for reading"));
}

TEST(SingleRun, TheLogIsStreamedAndReadsBack) {
  const ShaperRegistry registry = builtin_shaper_registry();
  const ResolvedRun run = resolve_run(small_run("zdt1", "none"), registry);
  const fs::path dir = fs::temp_directory_path() / "moshape_single_run_streamed";
  fs::remove_all(dir);
  std::size_t seen = 0;
  const SingleRunOutcome outcome =
      run_into_directory(run, dir.string(), [&](const GenerationStats&) {
        // While the run goes, the target does not exist yet: only the staging directory does.
        EXPECT_FALSE(fs::exists(dir));
        ++seen;
      });
  EXPECT_EQ(seen, outcome.generations.size());
  const std::vector<GenerationStats> back = read_generations((dir / "generations.csv").string());
  ASSERT_EQ(back.size(), outcome.generations.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].generation, outcome.generations[i].generation);
    EXPECT_EQ(back[i].evaluations, outcome.generations[i].evaluations);
    EXPECT_EQ(back[i].hypervolume, outcome.generations[i].hypervolume);
    EXPECT_EQ(back[i].front_size, outcome.generations[i].front_size);
  }
  std::ofstream(dir / "bad.csv") << "generation,evaluations,hypervolume,front_size,seconds,"
                                    "refinement_evaluations,refinement_nonfinite\n0,1,2,x\n";
  EXPECT_THAT([&] { read_generations((dir / "bad.csv").string()); },
              testing::ThrowsMessage<ParseError>(HasSubstr(
                  (dir / "bad.csv").string() + ":2: expected 7 comma-separated numbers")));
  fs::remove_all(dir);
}

TEST(SingleRun, DeclaredMetricsAreColumnsOfTheLogAndReadBackByName) {
  const ShaperRegistry registry = builtin_shaper_registry();
  RunConfig config = small_run("zdt1", "none");
  const ResolvedRun run = resolve_run(config, registry);
  ASSERT_EQ(run.metrics.size(), 3u);  // the problem's IGD, IGD+ and additive epsilon
  EXPECT_EQ(run.metrics[0].name, "igd");
  const fs::path dir = fs::temp_directory_path() / "moshape_single_run_metrics";
  fs::remove_all(dir);
  const SingleRunOutcome outcome = run_into_directory(run, dir.string(), {}, 3);
  const std::vector<GenerationStats> back = read_generations((dir / "generations.csv").string());
  ASSERT_FALSE(back.empty());
  for (const GenerationStats& g : back) {
    // Thinned to every third generation, each logged row has every metric, as computed.
    ASSERT_EQ(g.metrics.size(), 3u) << g.generation;
    const auto same =
        std::find_if(outcome.generations.begin(), outcome.generations.end(),
                     [&](const GenerationStats& o) { return o.generation == g.generation; });
    ASSERT_NE(same, outcome.generations.end());
    EXPECT_EQ(g.metrics, same->metrics);
  }
  EXPECT_EQ(read_run_metrics(dir.string()).size(), 3u);
  EXPECT_EQ(read_run_metrics(dir.string())[1].description, run.metrics[1].description);
  // Without metrics.csv (an older run) there are none.
  EXPECT_TRUE(read_run_metrics((dir / "nowhere").string()).empty());
  // Logs of the layouts before metrics, and before entropy, still read.
  std::ofstream(dir / "old.csv")
      << "generation,evaluations,hypervolume,front_size,seconds,"
         "refinement_evaluations,refinement_nonfinite\n0,10,0.5,3,0.1,0,0\n";
  EXPECT_EQ(read_generations((dir / "old.csv").string()).at(0).evaluations, 10u);
  std::ofstream(dir / "empty-cells.csv")
      << "generation,evaluations,hypervolume,front_size,seconds,refinement_evaluations,"
         "refinement_nonfinite,entropy,coverage,moqd\n0,10,0.5,3,0.1,0,0,nan,nan,2.5\n";
  const GenerationStats cells = read_generations((dir / "empty-cells.csv").string()).at(0);
  EXPECT_EQ(cells.metrics, (MetricValues{{"moqd", 2.5}}));  // nan: not measured
  std::ofstream(dir / "bad-name.csv") << "generation,evaluations,hypervolume,front_size,seconds,"
                                         "refinement_evaluations,refinement_nonfinite,entropy,"
                                         "Bad Name\n";
  EXPECT_THAT([&] { read_generations((dir / "bad-name.csv").string()); },
              testing::ThrowsMessage<ParseError>(
                  HasSubstr("bad-name.csv:1: metric: name = 'Bad Name' is invalid")));
  std::ofstream(dir / "metrics.csv") << "name,better,description\nigd,sideways,IGD\n";
  EXPECT_THAT([&] { read_run_metrics(dir.string()); },
              testing::ThrowsMessage<ParseError>(HasSubstr(
                  "metrics.csv:2: better = 'sideways' is invalid; expected higher or lower")));
  fs::remove_all(dir);
}

TEST(SingleRun, ABudgetThatAllowsNoGenerationIsWarnedAbout) {
  const ShaperRegistry registry = builtin_shaper_registry();
  RunConfig config = small_run("zdt1", "none");
  config.generations = 0;
  config.population = 20;
  config.evaluations = 30;
  EXPECT_THAT(resolve_run(config, registry).warnings,
              ::testing::Contains("evaluations = 30 leaves 10 after the initial population of 20, "
                                  "fewer than one generation's offspring: the run ends at "
                                  "generation 0"));
  config.evaluations = 40;
  EXPECT_TRUE(resolve_run(config, registry).warnings.empty());
}

TEST(SingleRun, AMetricDeclaredTwiceIsRefusedNamingBothDeclarers) {
  // A plug-in-like rule claiming the problem's "igd".
  class Claiming final : public Shaper {
   public:
    std::string spec() const override { return "claiming"; }
    ObjectiveMatrix shape(const PopulationView& view) override { return view.raw; }
    std::unique_ptr<Shaper> clone() const override { return std::make_unique<Claiming>(); }
    std::vector<MetricSpec> metrics() const override {
      return {{"igd", "my own IGD", Better::lower}};
    }
  };
  ShaperRegistry registry = builtin_shaper_registry();
  registry.add({"claiming", "claims igd", {}, [](const ShaperParameters&) {
                  return std::make_unique<Claiming>();
                }});
  EXPECT_THAT([&] { resolve_run(small_run("zdt1", "claiming"), registry); },
              testing::ThrowsMessage<InvalidArgument>(
                  "metric 'igd' is declared by problem 'zdt1' and by shaping rule 'claiming'; "
                  "expected one declaration per name"));
}

TEST(SingleRun, ARoverRunDirectoryRepeatsFromAnywhere) {
  ShaperRegistry registry = builtin_shaper_registry();
  RunConfig config =
      RunConfig::rover_defaults(std::string(MOSHAPE_ROVER_SCENARIOS) + "/exp1-wall.yaml");
  config.generations = 3;
  config.population = 8;
  const fs::path root = fs::temp_directory_path() / "moshape_single_run_anywhere";
  fs::remove_all(root);
  const SingleRunOutcome first =
      run_into_directory(resolve_run(config, registry), (root / "a").string());
  EXPECT_TRUE(fs::exists(root / "a/scenario.yaml"));
  EXPECT_TRUE(fs::exists(root / "a/trajectories.csv"));
  // The sizes a scenario fixes are not counts of 0.
  std::ifstream yaml(root / "a/run.yaml");
  const std::string text((std::istreambuf_iterator<char>(yaml)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("objectives: 0  # fixed by the scenario\nvariables: 0  # fixed by "
                              "the scenario\n"));
  fs::rename(root / "a", root / "moved");
  const RunConfig again = read_run_config((root / "moved/run.yaml").string());
  EXPECT_EQ(again.scenario, (root / "moved/scenario.yaml").string());
  const SingleRunOutcome second = execute_run(again, registry);
  EXPECT_EQ(second.identity, first.identity);
  EXPECT_EQ(second.result.objectives, first.result.objectives);
  // The copy records its digest: an edited copy is refused, not silently rerun.
  std::ofstream(root / "moved/scenario.yaml", std::ios::app) << "\n# edited\n";
  EXPECT_THAT([&] { read_run_config((root / "moved/run.yaml").string()); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("has changed since the run")));
  fs::remove_all(root);
}

// The rows of a CSV file of numbers, its header first as text.
std::vector<std::vector<double>> numeric_rows(const fs::path& path, std::string& header) {
  std::ifstream in(path);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');)
      row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

TEST(SingleRun, AnArchiveRunRecordsEveryMembersCellDescriptorAndTheCentroids) {
  RunConfig config = small_run("zdt1", "none");
  config.algorithm = "mome:cells=6,front=4,batch=12,cvt_samples=300";
  config.population = 12;
  const fs::path root = fs::temp_directory_path() / "moshape_single_run_archive";
  fs::remove_all(root);
  const SingleRunOutcome outcome =
      run_into_directory(resolve_run(config, builtin_shaper_registry()), (root / "run").string());
  ASSERT_TRUE(outcome.result.archive.has_value());
  std::string header;
  const std::vector<std::vector<double>> centroids =
      numeric_rows(root / "run/centroids.csv", header);
  EXPECT_EQ(header, "cell,x1,x2");
  ASSERT_EQ(centroids.size(), 6u);
  const std::vector<std::vector<double>> archive = numeric_rows(root / "run/archive.csv", header);
  EXPECT_EQ(header, "member,cell,x1,x2,f1,f2");
  const RunResult& result = outcome.result;
  ASSERT_EQ(archive.size(), result.genomes.size());
  std::vector<std::size_t> per_cell(centroids.size(), 0);
  for (std::size_t i = 0; i < archive.size(); ++i) {
    const std::vector<double>& row = archive[i];
    EXPECT_EQ(row[0], static_cast<double>(i));
    // The descriptor is the genome's first two values, and its cell the nearest centroid.
    EXPECT_EQ(row[2], result.genomes[i][0]);
    EXPECT_EQ(row[3], result.genomes[i][1]);
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < centroids.size(); ++c) {
      const double d =
          std::pow(centroids[c][1] - row[2], 2) + std::pow(centroids[c][2] - row[3], 2);
      if (d < best) best = d, nearest = c;
    }
    EXPECT_EQ(row[1], static_cast<double>(nearest)) << "member " << i;
    ++per_cell[nearest];
    EXPECT_EQ(row[4], result.objectives(static_cast<Eigen::Index>(i), 0));
    EXPECT_EQ(row[5], result.objectives(static_cast<Eigen::Index>(i), 1));
  }
  for (const std::size_t members : per_cell)
    EXPECT_LE(members, 4u);
  // A population algorithm has no cells; a refined archive's cells are no longer known.
  config.algorithm = "nsga2";
  run_into_directory(resolve_run(config, builtin_shaper_registry()), (root / "nsga2").string());
  EXPECT_FALSE(fs::exists(root / "nsga2/archive.csv"));
  EXPECT_FALSE(fs::exists(root / "nsga2/centroids.csv"));
  config.algorithm = "mome:cells=6,front=4,batch=12,cvt_samples=300";
  config.refine = "bobyqa:members=2,budget=10";
  const SingleRunOutcome refined = run_into_directory(
      resolve_run(config, builtin_shaper_registry()), (root / "refined").string());
  EXPECT_FALSE(refined.result.archive.has_value());
  EXPECT_FALSE(fs::exists(root / "refined/archive.csv"));
  fs::remove_all(root);
}

TEST(SingleRun, ObjectiveNamesAreQuotedInCsvHeaders) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
}

}  // namespace
}  // namespace moshape
