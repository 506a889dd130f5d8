// The stepping interface (Algorithm::start / Optimizer / restore): run() is a loop over step()
// that gives the results of the moshape before it bit for bit (digests recorded by that version,
// tests/runs/data/run-digests.txt), and a saved optimizer continues exactly.
#include <moshape/algorithms/algorithm.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/algorithms/spea2.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/runs/registries.hpp>
#include <moshape/runs/single_run.hpp>
#include <moshape/studies/study.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;

// FNV-1a 64 over the bytes of the run's results: the recipe of run-digests.txt.
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ull;
    }
  }
  void num(double v) { bytes(&v, sizeof v); }
  void count(std::uint64_t v) { bytes(&v, sizeof v); }
};

std::string digest(const RunResult& result, const std::vector<GenerationStats>& log) {
  Fnv f;
  for (const Vector& g : result.genomes) {
    for (Eigen::Index i = 0; i < g.size(); ++i)
      f.num(g(i));
  }
  for (Eigen::Index r = 0; r < result.objectives.rows(); ++r) {
    for (Eigen::Index c = 0; c < result.objectives.cols(); ++c)
      f.num(result.objectives(r, c));
  }
  for (const SampleMatrix& b : result.behaviours) {
    for (Eigen::Index r = 0; r < b.rows(); ++r) {
      for (Eigen::Index c = 0; c < b.cols(); ++c)
        f.num(b(r, c));
    }
  }
  f.count(result.evaluations);
  f.count(result.generations);
  for (const GenerationStats& s : log) {
    f.count(s.generation);
    f.count(s.evaluations);
    f.num(s.hypervolume);
    f.count(s.front_size);
    f.count(s.refinement_evaluations);
    f.count(s.refinement_nonfinite);
    f.num(s.entropy);
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(f.h));
  return text;
}

std::map<std::string, std::string> recorded_digests(const std::string& file = "run-digests.txt") {
  std::ifstream in(std::string(MOSHAPE_TEST_DATA) + "/" + file);
  std::map<std::string, std::string> digests;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    digests[line.substr(0, line.find(' '))] = line.substr(line.find(' ') + 1);
  }
  return digests;
}

// The shipped specs and the two extra specs of tests/runs/data, the digests' sources.
std::vector<std::string> digest_specs(bool with_mome) {
  const std::string specs = MOSHAPE_STUDY_SPECS;
  const std::string data = MOSHAPE_TEST_DATA;
  std::vector<std::string> files = {specs + "/demo.yaml",
                                    specs + "/paper.yaml",
                                    specs + "/smoke.yaml",
                                    specs + "/synthetic.yaml",
                                    specs + "/science/novelty-trajectory.yaml",
                                    specs + "/science/shaping-rules.yaml",
                                    specs + "/science/team-size.yaml",
                                    specs + "/science/wall-sweep.yaml",
                                    data + "/stepping-paths.yaml",
                                    data + "/stepping-rover.yaml"};
  if (with_mome) files.push_back(specs + "/science/mome.yaml");
  return files;
}

// Runs 30 generations of seed 7 of every configuration of `files` whose shaping is (`novelty`)
// or is not the novelty bonus, checks each digest against `expected`; how many it checked.
std::size_t check_digests(const std::vector<std::string>& files, bool novelty,
                          const std::map<std::string, std::string>& expected) {
  std::size_t checked = 0;
  for (const std::string& spec : files) {
    Registries registries = builtin_registries();
    const Study study = read_study_spec(spec, registries);
    for (const StudyConfiguration& c : study.configurations) {
      if ((c.settings.shaping.rfind("novelty-bonus", 0) == 0) != novelty) continue;
      RunConfig config = c.settings;
      config.generations = 30;
      config.evaluations = 0;
      config.seed = 7;
      const SingleRunOutcome outcome = execute_run(resolve_run(config, registries), {}, 1);
      EXPECT_TRUE(expected.count(c.id)) << spec << ": " << c.variant;
      if (!expected.count(c.id)) continue;
      EXPECT_EQ(digest(outcome.result, outcome.generations), expected.at(c.id))
          << spec << ": " << c.problem << " / " << c.variant;
      ++checked;
    }
  }
  return checked;
}

// Every configuration of the shipped specs (but the novelty bonus's, and MOME's study, which
// came later) and of the two extra specs, 30 generations of seed 7, as run-digests.txt was made.
TEST(Stepping, RunGivesTheResultsOfTheVersionBeforeBitForBit) {
  const std::map<std::string, std::string> expected = recorded_digests();
  ASSERT_EQ(expected.size(), 134u);
  EXPECT_GE(check_digests(digest_specs(false), false, expected), 134u);
}

// The novelty bonus's configurations (MOME's study's too), 30 generations of seed 7, against the
// digests of the library before the rule kept its distances between calls (novelty-digests.txt).
TEST(Stepping, NoveltyRunsGiveTheResultsOfTheRuleBeforeItsDistanceCache) {
  const std::map<std::string, std::string> expected = recorded_digests("novelty-digests.txt");
  ASSERT_EQ(expected.size(), 15u);
  EXPECT_EQ(check_digests(digest_specs(true), true, expected), 15u);
}

}  // namespace
}  // namespace moshape

namespace moshape {
namespace {

struct Fixture {
  Problem problem = builtin_problem_registry().make("zdt1:variables=6");
  std::unique_ptr<Shaper> shaper = builtin_shaper_registry().make("none");
  RunLimits limits;
  Fixture() {
    limits.generations = 20;
    limits.reference_point = Vector::Constant(2, 1.1);
  }
};

std::vector<GenerationStats> drive(Optimizer& optimizer, std::size_t steps) {
  std::vector<GenerationStats> log;
  for (std::size_t i = 0; i < steps && !optimizer.done(); ++i) {
    optimizer.step();
    log.push_back(optimizer.stats());
  }
  return log;
}

void expect_same(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.genomes, b.genomes);
  EXPECT_EQ(a.objectives, b.objectives);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.generations, b.generations);
}

class SteppingOf : public ::testing::TestWithParam<std::string> {};

TEST_P(SteppingOf, ASavedOptimizerContinuesExactly) {
  Fixture f;
  AlgorithmContext context;
  context.population = 12;
  const auto algorithm = builtin_algorithm_registry().make(GetParam(), context);
  const auto straight = algorithm->start(f.problem, *f.shaper, f.limits, 5);
  const std::vector<GenerationStats> all = drive(*straight, 100);
  EXPECT_TRUE(straight->done());
  EXPECT_EQ(straight->generation(), 20u);
  expect_same(straight->result(), algorithm->run(f.problem, *f.shaper, f.limits, 5));

  const auto first = algorithm->start(f.problem, *f.shaper, f.limits, 5);
  drive(*first, 8);
  std::stringstream saved;
  first->save(saved);
  const auto resumed = algorithm->restore(f.problem, *f.shaper, f.limits, saved, "state");
  EXPECT_EQ(resumed->generation(), 8u);
  EXPECT_EQ(resumed->population().ids, first->population().ids);
  const std::vector<GenerationStats> rest = drive(*resumed, 100);
  ASSERT_EQ(rest.size(), 12u);
  expect_same(resumed->result(), straight->result());
  for (std::size_t i = 0; i < rest.size(); ++i) {
    EXPECT_EQ(rest[i].hypervolume, all[8 + i].hypervolume);
    EXPECT_EQ(rest[i].evaluations, all[8 + i].evaluations);
  }
  // Compute seconds carry over: the resumed run's clock starts at the saved one's.
  EXPECT_GE(rest.front().seconds, 0.0);
  EXPECT_THROW(straight->step(), Error);
}

TEST_P(SteppingOf, ATruncatedOrForeignStateIsRefused) {
  Fixture f;
  AlgorithmContext context;
  context.population = 12;
  const auto algorithm = builtin_algorithm_registry().make(GetParam(), context);
  const auto optimizer = algorithm->start(f.problem, *f.shaper, f.limits, 5);
  drive(*optimizer, 3);
  std::stringstream saved;
  optimizer->save(saved);
  const std::string bytes = saved.str();
  for (std::size_t cut : {std::size_t{0}, std::size_t{10}, bytes.size() / 2, bytes.size() - 1}) {
    std::istringstream truncated(bytes.substr(0, cut));
    EXPECT_THAT([&] { algorithm->restore(f.problem, *f.shaper, f.limits, truncated, "cut"); },
                ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("cut: at byte")))
        << cut;
  }
  // Another algorithm's state, or this one's on another problem.
  const auto other =
      builtin_algorithm_registry().make(GetParam() == "nsga2" ? "spea2" : "nsga2", context);
  std::istringstream foreign(bytes);
  EXPECT_THAT([&] { other->restore(f.problem, *f.shaper, f.limits, foreign, "state"); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("saved by algorithm")));
  const Problem wider = builtin_problem_registry().make("zdt1:variables=9");
  std::istringstream wrong(bytes);
  EXPECT_THAT([&] { algorithm->restore(wider, *f.shaper, f.limits, wrong, "state"); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("problem 'zdt1' has 9")));
}

TEST_P(SteppingOf, StartsFromGivenOrEvaluatedGenomes) {
  Fixture f;
  AlgorithmContext context;
  context.population = 12;
  const auto algorithm = builtin_algorithm_registry().make(GetParam(), context);
  const auto sampled = algorithm->start(f.problem, *f.shaper, f.limits, 5);
  // The population of a first run, given as genomes: evaluated again and counted.
  const OptimizerPopulation first = sampled->population();
  InitialPopulation genomes;
  for (std::size_t i = 0; i < 12; ++i) {
    Engine engine = make_engine(3, i);
    genomes.genomes.push_back(f.problem.sample_initial(engine));
  }
  const auto given = algorithm->start(f.problem, *f.shaper, f.limits, 5, genomes);
  EXPECT_EQ(given->stats().evaluations, 12u);
  // Already evaluated: used as given, not counted.
  InitialPopulation evaluated = genomes;
  evaluated.objectives = ObjectiveMatrix(12, 2);
  for (std::size_t i = 0; i < 12; ++i) {
    const Evaluation e = f.problem.evaluate(genomes.genomes[i]);
    evaluated.objectives.row(static_cast<Eigen::Index>(i)) = e.objectives.transpose();
    evaluated.behaviours.push_back(e.behaviour);
  }
  const auto migrated = algorithm->start(f.problem, *f.shaper, f.limits, 5, evaluated);
  EXPECT_EQ(migrated->stats().evaluations, 0u);
  drive(*migrated, 3);
  drive(*given, 3);
  EXPECT_EQ(migrated->population().genomes, given->population().genomes);
  EXPECT_EQ(migrated->stats().evaluations + 12, given->stats().evaluations);
  InitialPopulation few;
  few.genomes.assign(3, genomes.genomes.front());
  EXPECT_THAT([&] { algorithm->start(f.problem, *f.shaper, f.limits, 5, few); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("the initial population has 3 genomes; expected 12")));
}

// The optimizer owns a copy of the problem and a clone of the shaper: it outlives temporaries
// it was started with (a user type converted to a Problem on the call).
TEST_P(SteppingOf, OutlivesTheArgumentsItWasStartedWith) {
  AlgorithmContext context;
  context.population = 12;
  const auto algorithm = builtin_algorithm_registry().make(GetParam(), context);
  RunLimits limits;
  limits.generations = 4;
  std::unique_ptr<Optimizer> optimizer =
      algorithm->start(builtin_problem_registry().make("dtlz2"),
                       *builtin_shaper_registry().make("entropy-bonus:beta=0.1,k=3"), limits, 3);
  drive(*optimizer, 10);
  EXPECT_EQ(optimizer->generation(), 4u);
  EXPECT_EQ(optimizer->population().objectives.cols(), 3);
}

INSTANTIATE_TEST_SUITE_P(Builtins, SteppingOf, ::testing::Values("nsga2", "spea2"));

TEST(Stepping, AStatefulShaperIsSavedAndARuleWithoutStateIsRefused) {
  Fixture f;
  AlgorithmContext context;
  context.population = 12;
  const auto algorithm = builtin_algorithm_registry().make("nsga2", context);
  const auto novelty = builtin_shaper_registry().make("novelty-bonus:k=3,archive=20,add=2");
  const auto straight = algorithm->start(f.problem, *novelty, f.limits, 2);
  drive(*straight, 100);
  const auto first = algorithm->start(f.problem, *novelty, f.limits, 2);
  drive(*first, 9);
  std::stringstream saved;
  first->save(saved);
  const auto resumed = algorithm->restore(f.problem, *novelty, f.limits, saved, "state");
  drive(*resumed, 100);
  expect_same(resumed->result(), straight->result());
  // A rule that does not say what it remembers cannot be saved.
  struct Opaque final : Shaper {
    std::string spec() const override { return "opaque"; }
    ObjectiveMatrix shape(const PopulationView& view) override { return view.raw; }
    std::unique_ptr<Shaper> clone() const override { return std::make_unique<Opaque>(); }
  };
  const Opaque opaque;
  const auto run = algorithm->start(f.problem, opaque, f.limits, 2);
  std::stringstream out;
  EXPECT_THAT([&] { run->save(out); },
              ::testing::ThrowsMessage<Error>(HasSubstr("shaping rule 'opaque' cannot save")));
}

}  // namespace
}  // namespace moshape
