// pagmo2's algorithms as moshape algorithms: registered with the built-ins, run by moshape runs
// with the budget, observer and seeds of a native run, refused before a trial when the
// population does not fit, and one-generation evolves equal to one long evolve.
#include <moshape/pagmo/algorithms.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nspso.hpp>

#include <moshape/algorithms/conformance.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/pagmo/problem.hpp>
#include <moshape/problems/synthetic.hpp>
#include <moshape/runs/registries.hpp>
#include <moshape/runs/single_run.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;

const std::vector<std::string> pagmo_names = {"pagmo-ihs", "pagmo-maco", "pagmo-moead",
                                              "pagmo-nsga2", "pagmo-nspso"};

// A population each algorithm takes with its defaults (MOEA/D: more than 20 neighbours; MACO:
// at least ker = 63).
std::size_t population_for(const std::string& name) {
  if (name == "pagmo-maco") return 64;
  if (name == "pagmo-moead") return 24;
  return 8;
}

RunConfig zdt1_run(const std::string& algorithm, std::size_t population = 8) {
  RunConfig config;
  config.problem = "zdt1";
  config.variables = 6;
  config.algorithm = algorithm;
  config.population = population;
  config.generations = 5;
  config.seed = 4;
  return config;
}

TEST(PagmoAlgorithms, AreAmongTheBuiltInAlgorithms) {
  const Registries registries = builtin_registries();
  for (const std::string& name : pagmo_names)
    EXPECT_TRUE(registries.algorithms.contains(name)) << name;
  EXPECT_THAT(registries.algorithms.describe(),
              HasSubstr("cr=0.95  crossover probability (a number in [0, 1])"));
}

TEST(PagmoAlgorithms, RunLikeNativeAlgorithms) {
  Registries registries = builtin_registries();
  for (const std::string& name : pagmo_names) {
    const std::size_t population = population_for(name);
    RunConfig config = zdt1_run(name, population);
    const ResolvedRun run = resolve_run(config, registries);
    const SingleRunOutcome first = execute_run(run);
    ASSERT_EQ(first.generations.size(), 6u) << name;
    for (std::size_t g = 0; g < first.generations.size(); ++g) {
      EXPECT_EQ(first.generations[g].generation, g) << name;
      EXPECT_EQ(first.generations[g].evaluations, population * (g + 1)) << name;
      EXPECT_EQ(first.generations[g].metrics.size(), 3u) << name << ": igd, igd_plus, epsilon";
    }
    // The result's objectives are the problem's for its genomes, minimised.
    for (std::size_t i = 0; i < first.result.genomes.size(); ++i) {
      const Vector f = run.problem->evaluate(first.result.genomes[i]).objectives;
      EXPECT_EQ(first.result.objectives.row(static_cast<Eigen::Index>(i)), f.transpose()) << name;
    }
    EXPECT_EQ(first.result.behaviours.size(), first.result.genomes.size());
    // The same seed gives the same run.
    EXPECT_EQ(execute_run(run).result.objectives, first.result.objectives) << name;
    EXPECT_NE(execute_run(with_seed(run, 5)).result.objectives, first.result.objectives) << name;
  }
}

TEST(PagmoAlgorithms, StayWithinTheEvaluationBudget) {
  Registries registries = builtin_registries();
  RunConfig config = zdt1_run("pagmo-nsga2");
  config.generations = 0;
  config.evaluations = 44;  // the initial 8, then 4 generations of 8; 4 left over
  const SingleRunOutcome outcome = execute_run(resolve_run(config, registries));
  EXPECT_EQ(outcome.result.evaluations, 40u);
  EXPECT_EQ(outcome.result.generations, 4u);
}

TEST(PagmoAlgorithms, ConformToTheAlgorithmContract) {
  Registries registries = builtin_registries();
  const Problem problem = make_synthetic_problem("zdt1", {.variables = 6});
  RunLimits limits;
  limits.generations = 3;
  for (const std::string& name : pagmo_names) {
    AlgorithmContext context;
    context.population = population_for(name);
    context.objectives = 2;
    const auto algorithm = registries.algorithms.make(name, context);
    EXPECT_THAT(check_algorithm_conformance(*algorithm, problem, limits), ::testing::IsEmpty())
        << name;
  }
}

// With `memory`, NSPSO's gen = 1 evolves continue one another exactly: one long evolve. (MACO's
// memory keeps its archive but its runs still differ from one long evolve, and NSGA-II and
// MOEA/D have no such option: a moshape generation of them is one pagmo2 evolve of one
// generation, not a cut of one long run.)
TEST(PagmoAlgorithms, OneGenerationEvolvesWithMemoryEqualOneLongEvolve) {
  const pagmo::problem problem{PagmoProblem(make_synthetic_problem("zdt1", {.variables = 6}))};
  const auto compare = [&](const auto& make, std::size_t size, const std::string& name) {
    pagmo::population long_run = make_population(problem, size, 2);
    long_run = pagmo::algorithm(make(5u)).evolve(long_run);
    pagmo::population stepped = make_population(problem, size, 2);
    pagmo::algorithm one(make(1u));
    for (int g = 0; g < 5; ++g)
      stepped = one.evolve(stepped);
    EXPECT_EQ(stepped.get_f(), long_run.get_f()) << name;
  };
  compare(
      [](unsigned gen) {
        return pagmo::nspso(gen, 0.6, 2.0, 2.0, 1.0, 0.5, 60u, "crowding distance", true, 7u);
      },
      8, "nspso");
}

TEST(PagmoAlgorithms, RefuseWhatPagmoCannotTakeBeforeATrialRuns) {
  Registries registries = builtin_registries();
  EXPECT_THAT([&] { resolve_run(zdt1_run("pagmo-nsga2", 10), registries); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr(
                  "algorithm 'pagmo-nsga2': population = 10 is invalid; expected a multiple of 4 "
                  "of at least 8 (pagmo2's NSGA-II)")));
  RunConfig dtlz = zdt1_run("pagmo-moead", 100);
  dtlz.problem = "dtlz2";
  dtlz.variables = 0;
  EXPECT_THAT([&] { resolve_run(dtlz, registries); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr(
                  "population = 100 is invalid; expected a size pagmo2's grid weights give for 3 "
                  "objectives")));
  dtlz.population = 91;  // C(13 + 2, 2)
  EXPECT_NO_THROW(resolve_run(dtlz, registries));
  EXPECT_THAT([&] { resolve_run(zdt1_run("pagmo-moead:weights=grid"), registries); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("weight_generation")));
  RunConfig shaped = zdt1_run("pagmo-nsga2");
  shaped.shaping = "novelty-bonus";
  EXPECT_THAT([&] { execute_run(resolve_run(shaped, registries)); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr(
                  "algorithm 'pagmo-nsga2': shaping = 'novelty-bonus:k=15,weight=0.1,archive=500,"
                  "add=2' is invalid; expected none")));
}

}  // namespace
}  // namespace moshape
