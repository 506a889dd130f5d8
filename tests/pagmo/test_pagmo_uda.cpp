// moshape's algorithms as pagmo2 UDAs: an evolve equals a moshape run started from the same
// evaluated population, fevals count every evaluation, foreign pagmo2 problems work with the
// decision vector as behaviour, and a 4-island archipelago of thread islands migrates.
#include <moshape/pagmo/uda.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <pagmo/algorithm.hpp>
#include <pagmo/archipelago.hpp>
#include <pagmo/problems/zdt.hpp>
#include <pagmo/topologies/ring.hpp>
#include <pagmo/topology.hpp>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/pagmo/problem.hpp>
#include <moshape/problems/synthetic.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;

ObjectiveMatrix fitness_of(const pagmo::population& population) {
  ObjectiveMatrix f(static_cast<Eigen::Index>(population.size()), 2);
  for (std::size_t i = 0; i < population.size(); ++i)
    for (int j = 0; j < 2; ++j)
      f(static_cast<Eigen::Index>(i), j) = population.get_f()[i][static_cast<std::size_t>(j)];
  return f;
}

const Problem& zdt1() {
  static const Problem problem = make_synthetic_problem("zdt1", {.variables = 6});
  return problem;
}

TEST(MoshapeAlgorithm, AnEvolveIsAMoshapeRunFromTheHandedOverPopulation) {
  pagmo::population population = make_population(pagmo::problem(PagmoProblem(zdt1())), 12, 3);
  InitialPopulation initial;
  for (const pagmo::vector_double& x : population.get_x())
    initial.genomes.push_back(
        Eigen::Map<const Vector>(x.data(), static_cast<Eigen::Index>(x.size())));
  initial.objectives = fitness_of(population);
  for (const Vector& genome : initial.genomes)
    initial.behaviours.push_back(zdt1().evaluate(genome).behaviour);

  const pagmo::algorithm uda(MoshapeAlgorithm("nsga2", "none", 5, 9));
  population = uda.evolve(population);
  // 12 initial, 12 again for the behaviours at the hand-over, 5 generations of 12.
  EXPECT_EQ(population.get_problem().get_fevals(), 12u + 12u + 60u);

  RunLimits limits;
  limits.generations = 5;
  const auto shaper = builtin_shaper_registry().make("none");
  const std::unique_ptr<Optimizer> optimizer =
      Nsga2(Nsga2Settings{.population = 12}).start(zdt1(), *shaper, limits, 9, initial);
  while (!optimizer->done())
    optimizer->step();
  EXPECT_EQ(fitness_of(population), optimizer->result().objectives);
}

TEST(MoshapeAlgorithm, EvolvesAForeignPagmoProblemWithTheDecisionVectorAsBehaviour) {
  pagmo::population population(pagmo::problem(pagmo::zdt(1u, 30u)), 16u, 5u);
  const Vector reference = Vector::Constant(2, 11.0);
  const double before = hypervolume(fitness_of(population), reference);
  const pagmo::algorithm uda(MoshapeAlgorithm("nsga2", "novelty-bonus:k=3", 10, 1));
  population = uda.evolve(population);
  EXPECT_GT(hypervolume(fitness_of(population), reference), before);
  EXPECT_EQ(population.get_problem().get_fevals(), 16u + 160u);  // counted by pagmo itself
  EXPECT_EQ(uda.get_name(), "moshape nsga2 + novelty-bonus:k=3");
}

TEST(MoshapeAlgorithm, AnArchipelagoOfThreadIslandsMigrates) {
  pagmo::archipelago archipelago(pagmo::topology(pagmo::ring{}), 4u,
                                 pagmo::algorithm(MoshapeAlgorithm("nsga2", "none", 4, 2)),
                                 pagmo::problem(PagmoProblem(zdt1())), 12u, 7u);
  std::vector<double> before;
  const Vector reference = Vector::Constant(2, 11.0);
  for (const pagmo::island& island : archipelago)
    before.push_back(hypervolume(fitness_of(island.get_population()), reference));
  // The islands run in threads, and one may finish its evolutions before a neighbour has put
  // out emigrants (under a sanitizer on a busy machine it did): so at least three rounds of one
  // evolution each, then more until a migration has happened (ten at most).
  for (int round = 0; round < 3 || (round < 10 && archipelago.get_migration_log().empty());
       ++round) {
    archipelago.evolve(1);
    archipelago.wait_check();
  }
  EXPECT_FALSE(archipelago.get_migration_log().empty());
  std::size_t i = 0;
  for (const pagmo::island& island : archipelago)
    EXPECT_GT(hypervolume(fitness_of(island.get_population()), reference), before[i++]);
}

TEST(MoshapeAlgorithm, RefusesWhatItCannotEvolve) {
  EXPECT_THAT(
      [] { MoshapeAlgorithm("moead", "none", 1, 1); },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("algorithm = 'moead' is unknown")));
  EXPECT_THAT([] { MoshapeAlgorithm("nsga2", "none", 0, 1); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("generations = 0 is invalid")));
  const std::shared_ptr<const Shaper> bonus = builtin_shaper_registry().make("entropy-bonus");
  const pagmo::population shaped =
      make_population(pagmo::problem(PagmoProblem(zdt1(), bonus)), 8, 1);
  EXPECT_THAT([&] { MoshapeAlgorithm("nsga2", "none", 1, 1).evolve(shaped); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("is shaped inside pagmo2; shape here instead")));
}

}  // namespace
}  // namespace moshape
