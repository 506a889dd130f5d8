#include <moshape/algorithms/mome.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <moshape/algorithms/conformance.hpp>
#include <moshape/algorithms/registry.hpp>
#include <moshape/core/entropy.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/random.hpp>
#include <moshape/problems/registry.hpp>
#include <moshape/problems/zdt.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;

// The unit square as a descriptor: the first two decision variables.
BehaviourDescriptor square_descriptor() {
  BehaviourDescriptor d;
  d.name = "first-two";
  d.components = {"x1", "x2"};
  d.lower = Vector::Zero(2);
  d.upper = Vector::Ones(2);
  d.describe = [](const Vector& genome, const Evaluation&) { return Vector(genome.head(2)); };
  return d;
}

MomeMember random_member(Engine& engine, std::uint64_t id) {
  MomeMember member;
  member.objectives = Vector(2);
  // Coarse values, so duplicates and ties occur.
  member.objectives << std::floor(uniform01(engine) * 8), std::floor(uniform01(engine) * 8);
  member.descriptor = Vector(2);
  member.descriptor << uniform01(engine) * 1.2 - 0.1, uniform01(engine) * 1.2 - 0.1;
  member.genome = member.descriptor;
  member.id = id;
  return member;
}

// 2-D hypervolume by sorting, independent of moshape's kernels.
double plain_hypervolume_2d(std::vector<std::pair<double, double>> points, double r1, double r2) {
  std::sort(points.begin(), points.end());
  double volume = 0.0;
  double best_second = r2;
  for (const auto& [first, second] : points) {
    if (first >= r1 || second >= best_second) continue;
    volume += (r1 - first) * (best_second - second);
    best_second = second;
  }
  return volume;
}

TEST(Mome, CentroidsTileTheBoxReproducibly) {
  Engine engine = make_engine(3);
  Engine again = make_engine(3);
  const Vector lower = Vector::Constant(2, -1.0);
  const Vector upper = Vector::Constant(2, 3.0);
  const ObjectiveMatrix centroids = cvt_centroids(16, lower, upper, 4000, engine);
  EXPECT_EQ(centroids, cvt_centroids(16, lower, upper, 4000, again));
  ASSERT_EQ(centroids.rows(), 16);
  for (Eigen::Index c = 0; c < 16; ++c) {
    EXPECT_TRUE((centroids.row(c).array() >= -1.0).all() &&
                (centroids.row(c).array() <= 3.0).all());
  }
  // A CVT spreads its cells: every quarter of the square holds about a quarter of them.
  std::vector<int> quarters(4, 0);
  for (Eigen::Index c = 0; c < 16; ++c)
    ++quarters[(centroids(c, 0) > 1.0 ? 1 : 0) + (centroids(c, 1) > 1.0 ? 2 : 0)];
  for (const int count : quarters)
    EXPECT_NEAR(count, 4, 1);
  EXPECT_THAT([&] { cvt_centroids(0, lower, upper, 10, engine); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("expected 1 <= cells <= samples")));
  EXPECT_THAT([&] { cvt_centroids(20, lower, upper, 10, engine); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("cells = 20 and samples = 10")));
  EXPECT_THROW(cvt_centroids(2, upper, lower, 10, engine), InvalidArgument);
}

TEST(Mome, TheArchiveKeepsItsInvariantsAfterEveryInsertion) {
  Engine engine = make_engine(5);
  Engine cvt = make_engine(1);
  MomeArchive archive(cvt_centroids(9, Vector::Zero(2), Vector::Ones(2), 2000, cvt),
                      Vector::Zero(2), Vector::Ones(2), 4);
  std::size_t entered = 0;
  for (std::uint64_t id = 0; id < 3000; ++id) {
    const MomeMember member = random_member(engine, id);
    const std::size_t cell = archive.cell_of(member.descriptor);
    const std::vector<MomeMember> before = archive.cell(cell);
    const bool dominated = std::any_of(before.begin(), before.end(), [&](const MomeMember& m) {
      return dominates(m.objectives.data(), member.objectives.data(), 2);
    });
    const std::size_t beaten = static_cast<std::size_t>(
        std::count_if(before.begin(), before.end(), [&](const MomeMember& m) {
          return dominates(member.objectives.data(), m.objectives.data(), 2);
        }));
    const bool in = archive.insert(member);
    entered += in ? 1 : 0;
    // QDax's rule, exactly: in iff not dominated and there is room once the beaten leave.
    EXPECT_EQ(in, !dominated && before.size() - beaten + 1 <= 4) << id;
    if (!in) {
      EXPECT_EQ(archive.cell(cell).size(), before.size());
    } else {
      // The beaten leave, the others keep their order, the newcomer comes last.
      std::vector<std::uint64_t> expected;
      for (const MomeMember& m : before) {
        if (!dominates(member.objectives.data(), m.objectives.data(), 2)) expected.push_back(m.id);
      }
      expected.push_back(member.id);
      std::vector<std::uint64_t> now;
      for (const MomeMember& m : archive.cell(cell))
        now.push_back(m.id);
      EXPECT_EQ(now, expected) << id;
    }
    for (std::size_t c = 0; c < archive.cell_count(); ++c) {
      const std::vector<MomeMember>& members = archive.cell(c);
      ASSERT_LE(members.size(), 4u);
      for (const MomeMember& a : members) {
        EXPECT_EQ(archive.cell_of(a.descriptor), c);
        for (const MomeMember& b : members)
          EXPECT_FALSE(dominates(a.objectives.data(), b.objectives.data(), 2));
      }
    }
  }
  EXPECT_GT(entered, 20u);
  EXPECT_EQ(archive.filled_cells(), 9u);
  EXPECT_DOUBLE_EQ(archive.coverage(), 1.0);
  // Members of another objective count, and points of another size, are refused.
  MomeMember three = random_member(engine, 3000);
  three.objectives = Vector::Zero(3);
  EXPECT_THAT([&] { archive.insert(three); },
              testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("MomeArchive: a member with 3 objectives; expected 2")));
  EXPECT_THAT([&] { nearest_centroid(archive.centroids(), Vector::Zero(3)); },
              testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("nearest_centroid: a point of 3 values; expected 2")));
}

// The logged entropy of an archive is its members' mean, each member's value kept between
// calls: the same to the bit as computing every one again, as the archive changes.
TEST(Mome, TheArchivesMeanEntropyIsTheMembersMeanToTheBit) {
  Engine engine = make_engine(8);
  Engine cvt = make_engine(1);
  MomeArchive archive(cvt_centroids(9, Vector::Zero(2), Vector::Ones(2), 2000, cvt),
                      Vector::Zero(2), Vector::Ones(2), 4);
  EXPECT_TRUE(std::isnan(archive.mean_entropy()));
  for (std::uint64_t id = 0; id < 600; ++id) {
    MomeMember member = random_member(engine, id);
    member.behaviour = SampleMatrix(8, 2);
    for (Eigen::Index i = 0; i < member.behaviour.size(); ++i)
      member.behaviour.data()[i] = uniform01(engine);
    archive.insert(std::move(member));
    if (id % 50 != 49) continue;
    std::vector<SampleMatrix> behaviours;
    for (std::size_t c = 0; c < archive.cell_count(); ++c) {
      for (const MomeMember& kept : archive.cell(c))
        behaviours.push_back(kept.behaviour);
    }
    EXPECT_EQ(archive.mean_entropy(), mean_knn_entropy(behaviours)) << id;
  }
}

TEST(Mome, TheMoqdScoreIsTheSumOfTheCellsHypervolumes) {
  Engine engine = make_engine(8);
  Engine cvt = make_engine(2);
  MomeArchive archive(cvt_centroids(6, Vector::Zero(2), Vector::Ones(2), 1000, cvt),
                      Vector::Zero(2), Vector::Ones(2), 10);
  for (std::uint64_t id = 0; id < 400; ++id)
    archive.insert(random_member(engine, id));
  double expected = 0.0;
  for (std::size_t c = 0; c < archive.cell_count(); ++c) {
    std::vector<std::pair<double, double>> points;
    for (const MomeMember& m : archive.cell(c))
      points.emplace_back(m.objectives[0], m.objectives[1]);
    expected += plain_hypervolume_2d(points, 9.0, 9.0);
  }
  EXPECT_NEAR(archive.moqd_score(Vector::Constant(2, 9.0)), expected, 1e-12 * expected);
  EXPECT_GT(expected, 0.0);
  // The kept volumes follow later insertions and another reference point.
  for (std::uint64_t id = 400; id < 460; ++id)
    archive.insert(random_member(engine, id));
  for (const double r : {9.0, 7.5}) {
    double again = 0.0;
    for (std::size_t c = 0; c < archive.cell_count(); ++c) {
      std::vector<std::pair<double, double>> points;
      for (const MomeMember& m : archive.cell(c))
        points.emplace_back(m.objectives[0], m.objectives[1]);
      again += plain_hypervolume_2d(points, r, r);
    }
    EXPECT_NEAR(archive.moqd_score(Vector::Constant(2, r)), again, 1e-12 * again) << r;
  }
}

class MomeRuns : public ::testing::Test {
 protected:
  MomeSettings settings() const {
    MomeSettings s;
    s.population = 20;
    s.cells = 16;
    s.front = 8;
    s.batch = 20;
    s.cvt_samples = 2000;
    s.descriptor = square_descriptor();
    return s;
  }
  RunLimits limits(std::size_t generations) const {
    RunLimits l;
    l.generations = generations;
    l.reference_point = Vector::Constant(2, 11.0);
    return l;
  }
  const Problem problem_ = ZdtProblem(ZdtFunction::zdt1, 6);
  const std::unique_ptr<Shaper> none_ = builtin_shaper_registry().make("none");
};

TEST_F(MomeRuns, ConformsAndIsTheSameForAnyThreadCount) {
  const Mome mome(settings());
  EXPECT_THAT(check_algorithm_conformance(mome, problem_, limits(15)), IsEmpty());
  MomeSettings threaded = settings();
  threaded.threads = 2;
  const RunResult one = mome.run(problem_, *none_, limits(15), 4);
  const RunResult two = Mome(threaded).run(problem_, *none_, limits(15), 4);
  EXPECT_EQ(one.objectives, two.objectives);
  EXPECT_EQ(one.genomes, two.genomes);
  EXPECT_EQ(one.evaluations, 20u + 15u * 20u);
  EXPECT_LE(static_cast<std::size_t>(one.objectives.rows()), 16u * 8u);
}

TEST_F(MomeRuns, ItsMetricsAreLoggedAndTheArchiveGrows) {
  const Mome mome(settings());
  std::vector<GenerationStats> log;
  mome.run(problem_, *none_, limits(20), 2, [&](const GenerationStats& s) { log.push_back(s); });
  ASSERT_EQ(log.size(), 21u);
  for (const GenerationStats& s : log) {
    ASSERT_TRUE(s.metrics.count("moqd_score") && s.metrics.count("coverage"));
    EXPECT_GT(s.metrics.at("coverage"), 0.0);
    EXPECT_LE(s.metrics.at("coverage"), 1.0);
  }
  // An elitist archive: the score never falls.
  for (std::size_t g = 1; g < log.size(); ++g)
    EXPECT_GE(log[g].metrics.at("moqd_score"), log[g - 1].metrics.at("moqd_score") - 1e-9);
  EXPECT_GT(log.back().metrics.at("moqd_score"), log.front().metrics.at("moqd_score"));
}

TEST_F(MomeRuns, ASavedRunContinuesExactly) {
  const Mome mome(settings());
  const RunResult whole = mome.run(problem_, *none_, limits(12), 9);
  auto first = mome.start(problem_, *none_, limits(12), 9);
  for (int g = 0; g < 5; ++g)
    first->step();
  std::stringstream saved;
  first->save(saved);
  auto second = mome.restore(problem_, *none_, limits(12), saved, "saved");
  while (!second->done())
    second->step();
  const RunResult resumed = second->result();
  EXPECT_EQ(resumed.objectives, whole.objectives);
  EXPECT_EQ(resumed.genomes, whole.genomes);
}

TEST_F(MomeRuns, BadSettingsAndShapingAreRefusedByName) {
  MomeSettings zero = settings();
  zero.cells = 0;
  EXPECT_THAT([&] { Mome{zero}; }, testing::ThrowsMessage<InvalidArgument>(HasSubstr("cells")));
  MomeSettings few = settings();
  few.cvt_samples = 8;
  EXPECT_THAT([&] { Mome{few}; },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("cvt_samples")));
  MomeSettings unbounded = settings();
  unbounded.descriptor.upper[1] = std::numeric_limits<double>::infinity();
  EXPECT_THAT([&] { Mome{unbounded}; },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("bounds of x2")));
  const auto bonus = builtin_shaper_registry().make("entropy-bonus:beta=0.05,k=5");
  EXPECT_THAT([&] { Mome(settings()).start(problem_, *bonus, limits(3), 1); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("expected none")));
}

TEST(MomeRegistry, IsRegisteredWithQDaxsDefaults) {
  const AlgorithmRegistry registry = builtin_algorithm_registry();
  const AlgorithmType& mome = registry.type("mome");
  EXPECT_TRUE(mome.uses_descriptor);
  EXPECT_EQ(registry.parse("mome").canonical_spec(),
            "mome:cells=64,front=50,batch=100,cvt_samples=20000");
  AlgorithmContext context;
  EXPECT_THAT([&] { registry.make("mome", context); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("behaviour descriptor")));
  context.descriptor = square_descriptor();
  EXPECT_EQ(registry.make("mome:cells=4,cvt_samples=100", context)->description().substr(0, 48),
            "mome:population=100,cells=4,front=50,batch=100,c");
}

}  // namespace
}  // namespace moshape
