// moshape problems as pagmo2 UDPs: the fitness of moshape's ZDT and DTLZ equals pagmo2's own,
// pagmo2's NSGA-II does as well on the bridge as on pagmo's ZDT1, shaping inside the UDP, the
// problem's own initial sampler, thread safety, batch fitness and refusals.
#include <moshape/pagmo/problem.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/problems/dtlz.hpp>
#include <pagmo/problems/zdt.hpp>

#include <moshape/core/entropy.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/random.hpp>
#include <moshape/problems/rover/rover_problem.hpp>
#include <moshape/problems/rover/scenario.hpp>
#include <moshape/problems/synthetic.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;

// Uniform points in the problem's bounds.
std::vector<pagmo::vector_double> random_points(const Problem& problem, std::size_t count,
                                                std::uint64_t seed) {
  Engine engine = make_engine(seed);
  std::vector<pagmo::vector_double> points;
  for (std::size_t i = 0; i < count; ++i) {
    pagmo::vector_double x;
    for (Eigen::Index j = 0; j < problem.dimension(); ++j)
      x.push_back(uniform(engine, problem.bounds().lower[j], problem.bounds().upper[j]));
    points.push_back(x);
  }
  return points;
}

void expect_same_fitness(const pagmo::problem& ours, const pagmo::problem& theirs,
                         const std::vector<pagmo::vector_double>& points, const std::string& name) {
  ASSERT_EQ(ours.get_nobj(), theirs.get_nobj()) << name;
  ASSERT_EQ(ours.get_bounds(), theirs.get_bounds()) << name;
  for (const pagmo::vector_double& x : points) {
    const pagmo::vector_double a = ours.fitness(x), b = theirs.fitness(x);
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_NEAR(a[k], b[k], 1e-14 * std::max(1.0, std::abs(b[k]))) << name << " objective " << k;
    }
  }
}

TEST(PagmoProblem, ZdtFitnessEqualsPagmosZdt) {
  for (const unsigned id : {1u, 2u, 3u, 4u, 6u}) {
    const Problem problem = make_synthetic_problem("zdt" + std::to_string(id));
    const unsigned variables = static_cast<unsigned>(problem.dimension());
    expect_same_fitness(pagmo::problem(PagmoProblem(problem)),
                        pagmo::problem(pagmo::zdt(id, variables)), random_points(problem, 200, id),
                        "zdt" + std::to_string(id));
  }
}

TEST(PagmoProblem, DtlzFitnessEqualsPagmosDtlz) {
  for (const unsigned id : {1u, 2u, 3u, 4u, 5u, 6u, 7u}) {
    const Problem problem = make_synthetic_problem("dtlz" + std::to_string(id));
    expect_same_fitness(
        pagmo::problem(PagmoProblem(problem)),
        pagmo::problem(
            pagmo::dtlz(id, static_cast<pagmo::vector_double::size_type>(problem.dimension()), 3u)),
        random_points(problem, 200, 10 + id), "dtlz" + std::to_string(id));
  }
}

// Mean final hypervolume of pagmo2's NSGA-II over 10 seeds, populations made by pagmo.
double mean_nsga2_hypervolume(const pagmo::problem& problem) {
  const Vector reference = Vector::Constant(2, 11.0);
  double sum = 0.0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    pagmo::population population(problem, 40u, seed);
    pagmo::algorithm nsga2(pagmo::nsga2(60u, 0.9, 20.0, 1.0 / 30.0, 20.0, seed));
    population = nsga2.evolve(population);
    ObjectiveMatrix points(static_cast<Eigen::Index>(population.size()), 2);
    for (std::size_t i = 0; i < population.size(); ++i) {
      points(static_cast<Eigen::Index>(i), 0) = population.get_f()[i][0];
      points(static_cast<Eigen::Index>(i), 1) = population.get_f()[i][1];
    }
    sum += hypervolume(points, reference);
  }
  return sum / 10.0;
}

TEST(PagmoProblem, PagmosNsga2DoesAsWellOnTheBridgeAsOnPagmosOwnZdt1) {
  const double ours =
      mean_nsga2_hypervolume(pagmo::problem(PagmoProblem(make_synthetic_problem("zdt1"))));
  const double theirs = mean_nsga2_hypervolume(pagmo::problem(pagmo::zdt(1u, 30u)));
  EXPECT_NEAR(ours, theirs, 0.005 * theirs);
}

TEST(PagmoProblem, AShapingRuleOfTheIndividualShapesTheFitnessAndRawStaysRaw) {
  const Problem rover(rover::RoverProblem(
      rover::load_rover_scenario(std::string(MOSHAPE_ROVER_SCENARIOS) + "/exp1-wall.yaml")));
  const ShaperRegistry registry = builtin_shaper_registry();
  const std::shared_ptr<const Shaper> bonus = registry.make("entropy-bonus:beta=0.05,k=5");
  const std::shared_ptr<const Shaper> objective = registry.make("entropy-objective");
  const PagmoProblem shaped(rover, bonus);
  const PagmoProblem extra(rover, objective);
  EXPECT_EQ(shaped.get_nobj(), 2u);
  EXPECT_EQ(extra.get_nobj(), 3u);  // the entropy as one more objective
  Engine engine = make_engine(5);
  const Vector genome = rover.sample_initial(engine);
  const pagmo::vector_double x(genome.data(), genome.data() + genome.size());
  const Evaluation evaluation = rover.evaluate(genome);
  const double entropy = knn_entropy(evaluation.behaviour);
  // Rewards are maximised: minimised fitness is minus the reward, minus beta times entropy.
  const pagmo::vector_double f = shaped.fitness(x);
  EXPECT_DOUBLE_EQ(f[0], -evaluation.objectives[0] - 0.05 * entropy);
  EXPECT_DOUBLE_EQ(f[1], -evaluation.objectives[1] - 0.05 * entropy);
  const pagmo::vector_double raw = shaped.raw_fitness(x);
  EXPECT_DOUBLE_EQ(raw[0], -evaluation.objectives[0]);
  EXPECT_DOUBLE_EQ(extra.fitness(x)[2], -entropy);
  // A batch equals the calls one by one.
  pagmo::vector_double batch;
  std::vector<pagmo::vector_double> each;
  for (int i = 0; i < 9; ++i) {
    const Vector g = rover.sample_initial(engine);
    batch.insert(batch.end(), g.data(), g.data() + g.size());
    each.emplace_back(g.data(), g.data() + g.size());
  }
  const pagmo::vector_double together = shaped.batch_fitness(batch);
  ASSERT_EQ(together.size(), 18u);
  for (std::size_t i = 0; i < each.size(); ++i) {
    EXPECT_EQ(together[2 * i], shaped.fitness(each[i])[0]);
    EXPECT_EQ(together[2 * i + 1], shaped.fitness(each[i])[1]);
  }
  EXPECT_EQ(shaped.get_thread_safety(), pagmo::thread_safety::constant);
  EXPECT_THAT(shaped.get_name(), HasSubstr("shaped by entropy-bonus:beta=0.05"));
}

TEST(PagmoProblem, RulesThatNeedThePopulationOrTheRunAreRefusedByName) {
  const Problem zdt1 = make_synthetic_problem("zdt1");
  const ShaperRegistry registry = builtin_shaper_registry();
  EXPECT_THAT([&] { PagmoProblem(zdt1, registry.make("novelty-bonus")); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr(
                  "pagmo2 problem 'zdt1': shaping rule 'novelty-bonus:k=15,weight=0.1,archive=500,"
                  "add=2' needs the whole population; a pagmo2 problem shapes one individual at "
                  "a time")));
  EXPECT_THAT([&] { PagmoProblem(zdt1, registry.make("entropy-bonus:schedule=linear")); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("needs the run's progress")));
  EXPECT_THAT([&] { PagmoProblem().fitness({0.5}); },
              ::testing::ThrowsMessage<Error>(HasSubstr("empty (default-constructed)")));
  EXPECT_THAT([&] { PagmoProblem(zdt1).fitness({0.5}); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("decision vector size = 1 is invalid; expected 30")));
}

TEST(PagmoProblem, PopulationsStartFromTheProblemsOwnSampler) {
  const Problem rover(rover::RoverProblem(
      rover::load_rover_scenario(std::string(MOSHAPE_ROVER_SCENARIOS) + "/exp1-wall.yaml")));
  const pagmo::problem problem{PagmoProblem(rover)};
  const pagmo::population population = make_population(problem, 12, 3);
  ASSERT_EQ(population.size(), 12u);
  Engine engine = make_engine(3);
  for (std::size_t i = 0; i < population.size(); ++i) {
    const Vector expected = rover.sample_initial(engine);
    ASSERT_EQ(population.get_x()[i].size(), static_cast<std::size_t>(expected.size()));
    EXPECT_TRUE(std::equal(expected.data(), expected.data() + expected.size(),
                           population.get_x()[i].begin()));
  }
  // The rover's sampler draws weights in +-0.2, not across the +-1e6 box.
  for (const pagmo::vector_double& x : population.get_x()) {
    for (const double w : x)
      EXPECT_LE(std::abs(w), 0.2);
  }
  EXPECT_EQ(population.get_problem().get_fevals(), 12u);  // evaluated through pagmo
  EXPECT_THAT([] { make_population(pagmo::problem(pagmo::zdt(1u, 30u)), 4, 1); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("does not hold a moshape")));
}

}  // namespace
}  // namespace moshape
