// pagmo2's algorithms as moshape algorithms: registered with the built-ins, run by moshape runs
// with the budget, observer and seeds of a native run, refused before a trial when the
// population does not fit, and one-generation evolves equal to one long evolve.
#include <moshape/pagmo/algorithms.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/maco.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/nspso.hpp>
#include <pagmo/bfe.hpp>

#include <map>
#include <memory>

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

// ZDT1 counting the sizes of the batches it is handed (shared by its copies).
struct BatchCountingZdt1 {
  Problem zdt1 = make_synthetic_problem("zdt1", {.variables = 6});
  std::shared_ptr<std::map<std::size_t, int>> batches =
      std::make_shared<std::map<std::size_t, int>>();
  Bounds bounds() const { return zdt1.bounds(); }
  std::vector<Sense> senses() const { return zdt1.senses(); }
  Evaluation evaluate(const Vector& x) const { return zdt1.evaluate(x); }
  bool thread_safe() const { return false; }
  std::vector<Evaluation> evaluate_batch(std::span<const Vector> xs) const {
    ++(*batches)[xs.size()];
    return zdt1.evaluate_batch(xs);
  }
  std::size_t batch_size() const { return 8; }
};

TEST(PagmoAlgorithms, NsgaNspsoAndMacoEvaluateAGenerationAsOneBatch) {
  Registries registries = builtin_registries();
  for (const std::string name : {"pagmo-nsga2", "pagmo-nspso", "pagmo-maco", "pagmo-moead"}) {
    const BatchCountingZdt1 counting;
    const Problem problem(counting);
    AlgorithmContext context;
    context.population = population_for(name);
    context.objectives = 2;
    RunLimits limits;
    limits.generations = 3;
    registries.algorithms.make(name, context)
        ->run(problem, *registries.shapers.make("none"), limits, 3, {});
    const int whole = (*counting.batches)[context.population];
    if (name == "pagmo-moead") {
      EXPECT_EQ(whole, 0) << name << ": MOEA/D has no batch path in pagmo2";
    } else {
      EXPECT_EQ(whole, 3) << name << ": one batch of the population per generation";
    }
  }
}

// The batch path changes how pagmo2 evaluates, not what it computes.
TEST(PagmoAlgorithms, BatchedEvolvesEqualOneAtATimeEvolves) {
  const pagmo::problem problem{PagmoProblem(make_synthetic_problem("zdt1", {.variables = 6}))};
  const auto compare = [&](auto uda, std::size_t size, const std::string& name) {
    pagmo::population one_at_a_time = make_population(problem, size, 2);
    pagmo::population batched = one_at_a_time;
    pagmo::algorithm plain(uda);
    uda.set_bfe(pagmo::bfe{});
    pagmo::algorithm with_bfe(uda);
    for (int g = 0; g < 4; ++g) {
      one_at_a_time = plain.evolve(one_at_a_time);
      batched = with_bfe.evolve(batched);
    }
    EXPECT_EQ(batched.get_f(), one_at_a_time.get_f()) << name;
  };
  compare(pagmo::nsga2(1u, 0.95, 10., 0.01, 50., 7u), 8, "nsga2");
  compare(pagmo::nspso(1u, 0.6, 2.0, 2.0, 1.0, 0.5, 60u, "crowding distance", true, 7u), 8,
          "nspso");
  compare(pagmo::maco(1u, 63u, 1.0, 1u, 7u, 100000u, 0., true, 7u), 64, "maco");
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
