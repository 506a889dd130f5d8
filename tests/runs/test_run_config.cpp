#include <moshape/runs/run_config.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <moshape/core/errors.hpp>
#include <moshape/runs/single_run.hpp>

namespace moshape {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / ("moshape_run_config_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(RunConfig, DefaultsAreValidAndMatchTheDocumentedRun) {
  const RunConfig config;
  EXPECT_EQ(config.validation_error(), "");
  EXPECT_EQ(config.problem, "zdt1");
  EXPECT_EQ(config.population, 100u);
  EXPECT_EQ(config.generations, 250u);
  EXPECT_EQ(config.shaping, "none");
}

TEST(RunConfig, ValidationNamesFieldValueAndRule) {
  RunConfig config;
  config.algorithm = "moead";
  // Names are the registries' to check (plug-ins add to them), when the run is resolved.
  EXPECT_EQ(config.validation_error(), "");
  EXPECT_THAT([&] { resolve_run(config, builtin_shaper_registry()); },
              testing::ThrowsMessage<Error>(
                  HasSubstr("algorithm = 'moead' is unknown; expected one of: mome, nsga2, ")));
  config.algorithm = "nsga2:survival";
  EXPECT_THAT(
      config.validation_error(),
      HasSubstr("algorithm spec 'nsga2:survival': 'survival' is not of the form key=value"));
  config = RunConfig{};
  config.generations = 0;
  EXPECT_THAT(config.validation_error(), HasSubstr("expected a limit"));
  config = RunConfig{};
  config.mutation = "gaussian";
  EXPECT_THAT(config.validation_error(), HasSubstr("mutation = 'gaussian' is unknown"));
  config = RunConfig{};
  config.mutation_probability = 2;
  EXPECT_THAT(config.validation_error(), HasSubstr("expected a value in [0, 1]"));
  EXPECT_THROW(config.validate(), InvalidArgument);
}

TEST(RunConfig, YamlRoundTripIsExact) {
  RunConfig config;
  config.problem = "dtlz2";
  config.objectives = 4;
  config.algorithm = "spea2";
  config.evaluations = 1234;
  config.crossover = "none";
  config.mutation = "policy";
  config.mutation_rate = 0.1 + 0.2;  // not exactly representable in short decimal
  config.shaping = "entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12";
  config.plugins = {"/tmp/librules.so"};
  config.seed = 18446744073709551615ULL;
  config.reference_point = {1.0 / 3.0, 2.0, 3.5};
  std::ostringstream yaml;
  write_run_config(yaml, config);
  const RunConfig back = read_run_config(write_file("roundtrip.yaml", yaml.str()).string());
  EXPECT_EQ(back.problem, config.problem);
  EXPECT_EQ(back.objectives, 4u);
  EXPECT_EQ(back.algorithm, "spea2");
  EXPECT_EQ(back.evaluations, 1234u);
  EXPECT_EQ(back.crossover, "none");
  EXPECT_EQ(back.mutation_rate, config.mutation_rate);
  EXPECT_EQ(back.shaping, config.shaping);
  EXPECT_EQ(back.plugins, config.plugins);
  EXPECT_EQ(back.seed, config.seed);
  EXPECT_EQ(back.reference_point, config.reference_point);
}

TEST(RunConfig, AlgorithmSpecRoundTripsAndReachesTheAlgorithm) {
  RunConfig config;
  config.algorithm = "nsga2:survival=pruning-crowding";
  std::ostringstream yaml;
  write_run_config(yaml, config);
  EXPECT_THAT(yaml.str(), HasSubstr("algorithm: nsga2:survival=pruning-crowding\n"));
  // The parameters live in the spec: no setting of their own is written.
  EXPECT_THAT(yaml.str(), Not(HasSubstr("survival: ")));
  const RunConfig back = read_run_config(write_file("survival.yaml", yaml.str()).string());
  EXPECT_EQ(back.algorithm, "nsga2:survival=pruning-crowding");
  EXPECT_THAT(make_run_algorithm(back, make_run_problem(back))->description(),
              ::testing::StartsWith("nsga2:population=100,survival=pruning-crowding;"));
  // Resolving writes every parameter out.
  EXPECT_EQ(resolve_run(back, builtin_shaper_registry()).config.algorithm,
            "nsga2:survival=pruning-crowding,duplicates=keep");
}

TEST(RunConfig, LegacySurvivalKeyIsFoldedIntoTheAlgorithmSpec) {
  const RunConfig old =
      read_run_config(write_file("old_survival.yaml", "survival: pruning-crowding\n").string());
  EXPECT_EQ(old.algorithm_settings.at("survival"), "pruning-crowding");
  const ResolvedRun run = resolve_run(old, builtin_shaper_registry());
  EXPECT_EQ(run.config.algorithm, "nsga2:survival=pruning-crowding,duplicates=keep");
  EXPECT_TRUE(run.config.algorithm_settings.empty());
  // The same run written the new way has the same identity.
  RunConfig spec;
  spec.algorithm = "nsga2:survival=pruning-crowding";
  EXPECT_EQ(resolve_run(spec, builtin_shaper_registry()).identity, run.identity);
}

TEST(RunConfig, SurvivalErrorsNameKeyValueAndWhatIsAllowed) {
  const std::string unknown =
      write_file("bad_survival.yaml", "seed: 2\nsurvival: fastest\n").string();
  EXPECT_THAT([&] { read_run_config(unknown); },
              testing::ThrowsMessage<Error>(HasSubstr(
                  unknown + ":2: survival = 'fastest' is invalid; expected one of: crowding, "
                            "pruning-crowding")));
  const std::string spea2 =
      write_file("spea2_survival.yaml", "algorithm: spea2\nsurvival: pruning-crowding\n").string();
  EXPECT_THAT([&] { resolve_run(read_run_config(spea2), builtin_shaper_registry()); },
              testing::ThrowsMessage<Error>(HasSubstr(
                  "survival = 'pruning-crowding' is not a parameter of algorithm 'spea2'; "
                  "expected survival = 'crowding' (the default) with algorithm = 'spea2'")));
  // At its old default, a legacy key an algorithm does not take is harmless (old spea2 files).
  RunConfig config;
  config.algorithm = "spea2";
  config.algorithm_settings["survival"] = "crowding";
  EXPECT_EQ(resolve_run(config, builtin_shaper_registry()).config.algorithm, "spea2:archive=100");
  // The spec and the key both naming it is refused, naming both.
  RunConfig both;
  both.algorithm = "nsga2:survival=crowding";
  both.algorithm_settings["survival"] = "pruning-crowding";
  EXPECT_THAT([&] { resolve_run(both, builtin_shaper_registry()); },
              testing::ThrowsMessage<Error>(
                  HasSubstr("algorithm 'nsga2:survival=crowding' and survival = "
                            "pruning-crowding both set survival; give one of them")));
}

TEST(RunConfig, DuplicatesReachesTheAlgorithmAndKeepsOldIdentities) {
  RunConfig config;
  config.algorithm = "nsga2:duplicates=last";
  EXPECT_THAT(make_run_algorithm(config, make_run_problem(config))->description(),
              ::testing::StartsWith("nsga2:population=100,duplicates=last;"));
  EXPECT_NE(run_identity(config), run_identity(RunConfig{}));
  EXPECT_EQ(find_run_field("duplicates")->flag, "duplicates");
  // A run.yaml moshape wrote before the setting existed (verbatim, from `moshape run
  // --generations 1`) is complete without it, reads as keep, and keeps its identity.
  const std::string before =
      "# moshape run configuration: `moshape run --config run.yaml` repeats it\n"
      "moshape_version: 0.1.0\n"
      "identity: 2765557b14a25b4d\n"
      "scenario: \"\"\n"
      "problem: zdt1\n"
      "objectives: 0\n"
      "variables: 0\n"
      "algorithm: nsga2\n"
      "population: 100\n"
      "archive: 0\n"
      "survival: crowding\n"
      "generations: 1\n"
      "evaluations: 0\n"
      "crossover: sbx\n"
      "crossover_probability: 0.9\n"
      "crossover_eta: 20\n"
      "mutation: polynomial\n"
      "mutation_probability: 0\n"
      "mutation_eta: 20\n"
      "mutation_rate: 0.75\n"
      "mutation_scale: 0.5\n"
      "shaping: none\n"
      "refine: \"\"\n"
      "plugins: []\n"
      "seed: 1\n"
      "threads: 1\n"
      "reference_point: [1.1, 1.1]\n";
  const RunConfig old = read_run_config(write_file("before_duplicates.yaml", before).string());
  EXPECT_EQ(run_identity(old), "2765557b14a25b4d");
  const ResolvedRun resolved = resolve_run(old, builtin_shaper_registry());
  EXPECT_EQ(resolved.config.algorithm, "nsga2:survival=crowding,duplicates=keep");

  // Errors name the key, the value and what is allowed; spea2 refuses `last`.
  const std::string unknown = write_file("bad_duplicates.yaml", "duplicates: drop\n").string();
  EXPECT_THAT([&] { read_run_config(unknown); },
              testing::ThrowsMessage<Error>(HasSubstr(
                  unknown + ":1: duplicates = 'drop' is invalid; expected one of: keep, last")));
  RunConfig spea2;
  spea2.algorithm = "spea2";
  spea2.algorithm_settings["duplicates"] = "last";
  EXPECT_THAT([&] { resolve_run(spea2, builtin_shaper_registry()); },
              testing::ThrowsMessage<Error>(
                  HasSubstr("duplicates = 'last' is not a parameter of algorithm 'spea2'; expected "
                            "duplicates = 'keep' (the default) with algorithm = 'spea2'")));
}

TEST(RunConfig, PartialFilesKeepDefaults) {
  const RunConfig config = read_run_config(write_file("partial.yaml", "population: 8\n").string());
  EXPECT_EQ(config.population, 8u);
  EXPECT_EQ(config.problem, "zdt1");
}

TEST(RunConfig, ReadErrorsNameFileLineKeyAndExpectation) {
  const std::string negative = write_file("negative.yaml", "seed: 1\nthreads: -2\n").string();
  EXPECT_THAT([&] { read_run_config(negative); },
              testing::ThrowsMessage<Error>(HasSubstr(
                  negative + ":2: threads = '-2' is invalid; expected an integer in [0, " +
                  std::to_string(std::numeric_limits<std::size_t>::max()) + "]")));
  const std::string list = write_file("list.yaml", "reference_point: 1.1\n").string();
  EXPECT_THAT([&] { read_run_config(list); },
              testing::ThrowsMessage<Error>(
                  HasSubstr(list + ":1: key 'reference_point': expected a list")));
  const std::string broken = write_file("broken.yaml", "problem: [zdt1\n").string();
  EXPECT_THAT([&] { read_run_config(broken); },
              testing::ThrowsMessage<Error>(HasSubstr("not valid YAML")));
  const std::string invalid = write_file("invalid.yaml", "algorithm: \"nsga2:=1\"\n").string();
  EXPECT_THAT([&] { read_run_config(invalid); },
              testing::ThrowsMessage<Error>(HasSubstr(invalid + ": algorithm spec 'nsga2:=1'")));
  EXPECT_THAT([] { read_run_config("/nonexistent/run.yaml"); },
              testing::ThrowsMessage<Error>(HasSubstr("/nonexistent/run.yaml: cannot open")));
}

TEST(RunConfig, EveryFieldOfTheTableRoundTripsThroughText) {
  RunConfig config = RunConfig::rover_defaults("/x/scenario.yaml");
  config.reference_point = {-1.0, 0.25};
  config.plugins = {"/a.so", "/b.so"};
  config.algorithm_settings = {{"archive", "7"}, {"survival", "crowding"}, {"duplicates", "last"}};
  for (const RunField& field : run_fields()) {
    RunConfig copy;
    field.set(copy, field.get(config), field.key);
    EXPECT_EQ(field.get(copy), field.get(config)) << field.key;
  }
  EXPECT_EQ(find_run_field("populaton"), nullptr);
  ASSERT_NE(find_run_field("reference_point"), nullptr);
  EXPECT_EQ(find_run_field("reference_point")->flag, "reference");
  EXPECT_EQ(find_run_field("crossover_probability")->flag, "crossover-probability");
  EXPECT_FALSE(find_run_field("threads")->identity);
}

TEST(RunConfig, FieldSettersNameTheSettingAsTheCallerCallsIt) {
  RunConfig config;
  EXPECT_THAT([&] { find_run_field("crossover_eta")->set(config, {"fast"}, "--crossover-eta"); },
              testing::ThrowsMessage<InvalidArgument>(
                  "--crossover-eta = 'fast' is invalid; expected a finite number"));
  EXPECT_THAT([&] { find_run_field("mutation_rate")->set(config, {"inf"}, "mutation_rate"); },
              testing::ThrowsMessage<InvalidArgument>(
                  "mutation_rate = 'inf' is invalid; expected a finite number"));
  EXPECT_THAT(
      [&] {
        find_run_field("seed")->set(config, {"1", "2"}, "seed");
      },
      testing::ThrowsMessage<InvalidArgument>("seed has 2 values; expected one"));
}

TEST(RunConfig, AFileMoshapeWroteMustBeComplete) {
  RunConfig config;
  config.shaping = "novelty-bonus:k=3";
  std::ostringstream yaml;
  write_run_config(yaml, config, RunRecord{"0.1.0", run_identity(config), ""});
  const std::string text = yaml.str();
  EXPECT_EQ(read_run_config(write_file("complete.yaml", text).string()).shaping, config.shaping);
  // Cut at a line boundary before `shaping:`: refused, naming what is missing.
  const std::string cut = text.substr(0, text.find("shaping:"));
  const std::string path = write_file("cut.yaml", cut).string();
  EXPECT_THAT([&] { read_run_config(path); },
              testing::ThrowsMessage<ParseError>(HasSubstr(
                  path + ":1: written by moshape (it has moshape_version) but incomplete: "
                         "missing shaping, refine, plugins, seed, threads, reference_point")));
}

TEST(RunConfig, NonScalarKeysAndRepeatedKeysAreParseErrors) {
  const std::string list_key = write_file("list_key.yaml", "seed: 1\n? [a, b]\n: 3\n").string();
  EXPECT_THAT([&] { read_run_config(list_key); },
              testing::ThrowsMessage<ParseError>(
                  HasSubstr(list_key + ":2: expected a key (a name), got a list or map")));
}

TEST(RunConfig, RelativePathsAreRelativeToTheFile) {
  const fs::path dir = fs::temp_directory_path() / "moshape_run_config_relative";
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  fs::copy_file(fs::path(MOSHAPE_ROVER_SCENARIOS) / "exp1-wall.yaml", dir / "sub/scenario.yaml");
  std::ofstream(dir / "sub/run.yaml") << "scenario: scenario.yaml\nplugins: [../lib.so]\n";
  const RunConfig config = read_run_config((dir / "sub/run.yaml").string());
  EXPECT_EQ(config.scenario, (dir / "sub/scenario.yaml").string());
  EXPECT_EQ(config.plugins, std::vector<std::string>{(dir / "lib.so").string()});
  fs::remove_all(dir);
}

TEST(RunConfig, IdentityIgnoresThreadsAndWhereTheScenarioLies) {
  RunConfig config;
  const std::string id = run_identity(config);
  EXPECT_EQ(id.size(), 16u);
  EXPECT_EQ(id.find_first_not_of("0123456789abcdef"), std::string::npos);
  config.threads = 2;
  EXPECT_EQ(run_identity(config), id);
  config.seed = 2;
  EXPECT_NE(run_identity(config), id);

  const fs::path dir = fs::temp_directory_path() / "moshape_run_config_identity";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path original = fs::path(MOSHAPE_ROVER_SCENARIOS) / "exp1-wall.yaml";
  fs::copy_file(original, dir / "copy.yaml");
  const RunConfig here = RunConfig::rover_defaults(original.string());
  const RunConfig there = RunConfig::rover_defaults((dir / "copy.yaml").string());
  EXPECT_EQ(run_identity(here), run_identity(there));
  std::ofstream(dir / "copy.yaml", std::ios::app) << "\n# edited\n";
  EXPECT_NE(run_identity(here), run_identity(there));
  EXPECT_EQ(file_digest(original.string()).size(), 32u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace moshape
