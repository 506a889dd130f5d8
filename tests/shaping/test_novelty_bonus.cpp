#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <sstream>

#include <moshape/core/binary_io.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/random.hpp>
#include <moshape/shaping/registry.hpp>
#include <moshape/shaping/state.hpp>

namespace moshape {
namespace {

// One-row behaviours on a line, like a synthetic problem's decision vector.
std::vector<SampleMatrix> points_on_a_line(const std::vector<double>& xs) {
  std::vector<SampleMatrix> behaviours;
  for (double x : xs) {
    SampleMatrix b(1, 2);
    b << x, 0.0;
    behaviours.push_back(b);
  }
  return behaviours;
}

TEST(NoveltyBonus, IsMeanDistanceToKNearestOthers) {
  const auto behaviours = points_on_a_line({0.0, 1.0, 3.0});
  const ObjectiveMatrix raw = ObjectiveMatrix::Zero(3, 1);
  const std::vector<Sense> senses{Sense::minimise};
  auto shaper = builtin_shaper_registry().make("novelty-bonus:k=2,weight=1,add=0");
  const ObjectiveMatrix shaped = shaper->shape({raw, behaviours, senses, 0, 0.0});
  EXPECT_DOUBLE_EQ(shaped(0, 0), -(1.0 + 3.0) / 2);
  EXPECT_DOUBLE_EQ(shaped(1, 0), -(1.0 + 2.0) / 2);
  EXPECT_DOUBLE_EQ(shaped(2, 0), -(2.0 + 3.0) / 2);
}

TEST(NoveltyBonus, ArchiveRemembersTheMostNovelBehaviours) {
  const ObjectiveMatrix raw = ObjectiveMatrix::Zero(3, 1);
  const std::vector<Sense> senses{Sense::minimise};
  auto shaper = builtin_shaper_registry().make("novelty-bonus:k=1,weight=1,add=1,archive=1");
  shaper->shape({raw, points_on_a_line({0.0, 1.0, 10.0}), senses, 0, 0.0});  // archives x = 10
  const ObjectiveMatrix next =
      shaper->shape({raw, points_on_a_line({9.0, 20.0, 30.0}), senses, 1, 0.5});
  EXPECT_DOUBLE_EQ(next(0, 0), -1.0);  // nearest is the archived 10, not a population member
}

TEST(NoveltyBonus, BehavioursOfDifferentSizesAreAnError) {
  auto behaviours = points_on_a_line({0.0, 1.0});
  behaviours[1] = SampleMatrix::Zero(1, 3);
  const ObjectiveMatrix raw = ObjectiveMatrix::Zero(2, 1);
  const std::vector<Sense> senses{Sense::minimise};
  auto shaper = builtin_shaper_registry().make("novelty-bonus");
  EXPECT_THAT(
      [&] {
        shaper->shape({raw, behaviours, senses, 0, 0.0});
      },
      testing::ThrowsMessage<InvalidArgument>(
          testing::HasSubstr("behaviours must all have the same size; got 3 values, expected 2")));
}

// The identities of the archived behaviours, oldest first, read from the rule's saved state.
std::vector<std::uint64_t> archived_ids(const Shaper& shaper) {
  std::stringstream bytes;
  BinaryWriter out(bytes);
  shaper_state(shaper)->save_state(out);
  BinaryReader in(bytes, "state");
  std::vector<std::uint64_t> ids;
  const std::uint64_t size = in.u64();
  for (std::uint64_t i = 0; i < size; ++i) {
    in.vector();
    ids.push_back(in.u64());
  }
  return ids;
}

// Generation g of an elitist run: the survivor (identity 0, far from the rest, so always the
// most novel) and two new offspring near the origin.
struct Generation {
  ObjectiveMatrix raw = ObjectiveMatrix::Zero(3, 1);
  std::vector<SampleMatrix> behaviours = points_on_a_line({10.0, 0.0, 1.0});
  std::vector<std::uint64_t> ids;
  std::vector<std::size_t> ages;
  std::vector<Sense> senses{Sense::minimise};
  explicit Generation(std::uint64_t g)
      : ids{0, 1 + 2 * g, 2 + 2 * g}, ages{static_cast<std::size_t>(g), 0, 0} {}
  PopulationView view(std::size_t g) const {
    return {raw, behaviours, senses, g, 0.0, {}, ids, ages};
  }
};

TEST(NoveltyBonus, AnIndividualKeptForTenGenerationsEntersTheArchiveOnce) {
  auto shaper = builtin_shaper_registry().make("novelty-bonus:k=1,weight=1,add=1,archive=100");
  for (std::uint64_t g = 0; g < 10; ++g) {
    const Generation generation(g);
    shaper->shape(generation.view(g));
  }
  const std::vector<std::uint64_t> ids = archived_ids(*shaper);
  ASSERT_EQ(ids.size(), 10u);  // one behaviour per generation, as add=1 says
  EXPECT_EQ(std::count(ids.begin(), ids.end(), 0u), 1) << "the survivor was archived again";
  EXPECT_EQ(ids.front(), 0u);  // the most novel of generation 0
}

TEST(NoveltyBonus, AnIndividualDoesNotCountItsOwnArchivedCopy) {
  auto shaper = builtin_shaper_registry().make("novelty-bonus:k=1,weight=1,add=1,archive=100");
  shaper->shape(Generation(0).view(0));  // archives the survivor's behaviour (x = 10)
  const ObjectiveMatrix next = shaper->shape(Generation(1).view(1));
  // Its nearest other behaviour is the offspring at x = 1, not its own copy at distance 0.
  EXPECT_DOUBLE_EQ(next(0, 0), -9.0);
}

TEST(NoveltyBonus, RowsWithoutIdentitiesAreNewEveryCall) {
  // A caller outside a run gives no identities: every call archives its most novel rows.
  auto shaper = builtin_shaper_registry().make("novelty-bonus:k=1,weight=1,add=1,archive=100");
  const Generation generation(0);
  for (std::size_t g = 0; g < 3; ++g)
    shaper->shape({generation.raw, generation.behaviours, generation.senses, g, 0.0});
  const std::vector<std::uint64_t> ids = archived_ids(*shaper);
  EXPECT_EQ(ids.size(), 3u);
  EXPECT_EQ(std::count(ids.begin(), ids.end(), std::numeric_limits<std::uint64_t>::max()), 3);
}

TEST(NoveltyBonus, SavesAndRestoresWhichIndividualsItArchived) {
  auto shaper = builtin_shaper_registry().make("novelty-bonus:k=1,weight=1,add=1,archive=100");
  shaper->shape(Generation(0).view(0));
  std::stringstream bytes;
  BinaryWriter out(bytes);
  shaper_state(*shaper)->save_state(out);
  auto restored = builtin_shaper_registry().make("novelty-bonus:k=1,weight=1,add=1,archive=100");
  BinaryReader in(bytes, "state");
  shaper_state(*restored)->restore_state(in);
  for (std::uint64_t g = 1; g < 4; ++g) {
    EXPECT_EQ(shaper->shape(Generation(g).view(g)), restored->shape(Generation(g).view(g)));
  }
  const std::vector<std::uint64_t> ids = archived_ids(*restored);
  EXPECT_EQ(archived_ids(*shaper), ids);
  EXPECT_EQ(std::count(ids.begin(), ids.end(), 0u), 1);
}

// Distances kept from the last call (for survivors and old archive entries) give the same bits
// as measuring everything again: each call is checked against a copy of the rule restored from
// the same state, which keeps no distances. Survivors stay with their behaviours, but for one
// that comes back with another behaviour under its identity, which must be measured again.
TEST(NoveltyBonus, KeptDistancesGiveTheBitsOfMeasuringAgain) {
  const std::string spec = "novelty-bonus:k=4,weight=1,add=3,archive=20";
  auto shaper = builtin_shaper_registry().make(spec);
  Engine engine = make_engine(11);
  const auto random_behaviour = [&] {
    SampleMatrix b(5, 3);
    for (Eigen::Index i = 0; i < b.size(); ++i)
      b.data()[i] = uniform01(engine);
    return b;
  };
  std::vector<SampleMatrix> behaviours;
  std::vector<std::uint64_t> ids;
  std::uint64_t next_id = 0;
  for (int i = 0; i < 12; ++i) {
    behaviours.push_back(random_behaviour());
    ids.push_back(next_id++);
  }
  const std::vector<Sense> senses{Sense::minimise};
  const ObjectiveMatrix raw = ObjectiveMatrix::Zero(12, 1);
  for (std::size_t g = 0; g < 12; ++g) {
    std::stringstream bytes;
    BinaryWriter out(bytes);
    shaper_state(*shaper)->save_state(out);
    auto fresh = builtin_shaper_registry().make(spec);
    BinaryReader in(bytes, "state");
    shaper_state(*fresh)->restore_state(in);
    const PopulationView view{raw, behaviours, senses, g, 0.0, {}, ids, {}};
    EXPECT_EQ(shaper->shape(view), fresh->shape(view)) << "generation " << g;
    // The next population: the first six survive (in another order), six are new, and
    // survivor 2 carries another behaviour under its identity.
    std::vector<SampleMatrix> next_behaviours;
    std::vector<std::uint64_t> next_ids;
    for (const std::size_t keep : {5, 0, 3, 1, 4, 2}) {
      next_behaviours.push_back(behaviours[keep]);
      next_ids.push_back(ids[keep]);
    }
    next_behaviours.back() = random_behaviour();
    for (int i = 0; i < 6; ++i) {
      next_behaviours.push_back(random_behaviour());
      next_ids.push_back(next_id++);
    }
    behaviours = std::move(next_behaviours);
    ids = std::move(next_ids);
  }
}

// Novelty computed the plain way: every distance by Eigen's norm, listed population first,
// then the archive (less the row's own archived copy), the k nearest by nth_element, summed.
Vector plain_novelty(const std::vector<SampleMatrix>& behaviours,
                     const std::vector<std::uint64_t>& ids,
                     const std::vector<std::pair<Eigen::RowVectorXd, std::uint64_t>>& archive,
                     std::size_t k) {
  const auto flat = [](const SampleMatrix& b) {
    return Eigen::RowVectorXd(Eigen::Map<const Eigen::RowVectorXd>(b.data(), b.size()));
  };
  Vector novelty(static_cast<Eigen::Index>(behaviours.size()));
  for (std::size_t i = 0; i < behaviours.size(); ++i) {
    std::vector<double> distances;
    for (std::size_t j = 0; j < behaviours.size(); ++j) {
      if (j != i) distances.push_back((flat(behaviours[i]) - flat(behaviours[j])).norm());
    }
    for (const auto& [descriptor, id] : archive) {
      if (id != ids[i]) distances.push_back((flat(behaviours[i]) - descriptor).norm());
    }
    std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k - 1),
                     distances.end());
    novelty[static_cast<Eigen::Index>(i)] =
        std::accumulate(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k),
                        0.0) /
        static_cast<double>(k);
  }
  return novelty;
}

// The rule's distances, however it batches them, are Eigen's to the bit, for behaviour sizes
// that end on a whole group of four values, on a pair and on a single value.
TEST(NoveltyBonus, IsThePlainComputationToTheBit) {
  for (const Eigen::Index rows : {26, 7, 5, 1}) {
    auto shaper = builtin_shaper_registry().make("novelty-bonus:k=5,weight=1,add=4,archive=30");
    Engine engine = make_engine(static_cast<std::uint64_t>(rows));
    const std::vector<Sense> senses{Sense::minimise};
    std::vector<std::uint64_t> ids;
    const auto population = [&](std::uint64_t first) {
      std::vector<SampleMatrix> behaviours;
      ids.clear();
      for (std::uint64_t i = 0; i < 11; ++i) {
        SampleMatrix b(rows, 3);
        for (Eigen::Index v = 0; v < b.size(); ++v)
          b.data()[v] = uniform01(engine) * 10.0;
        behaviours.push_back(b);
        ids.push_back(first + i);
      }
      return behaviours;
    };
    const ObjectiveMatrix raw = ObjectiveMatrix::Zero(11, 1);
    for (std::uint64_t g = 0; g < 4; ++g) {
      const std::vector<SampleMatrix> behaviours = population(100 * g);
      std::stringstream bytes;
      BinaryWriter out(bytes);
      shaper_state(*shaper)->save_state(out);
      BinaryReader in(bytes, "state");
      std::vector<std::pair<Eigen::RowVectorXd, std::uint64_t>> archive(in.u64());
      for (auto& [descriptor, id] : archive) {
        descriptor = in.vector().transpose();
        id = in.u64();
      }
      const ObjectiveMatrix shaped = shaper->shape({raw, behaviours, senses, g, 0.0, {}, ids, {}});
      EXPECT_EQ(Vector(-shaped.col(0)), plain_novelty(behaviours, ids, archive, 5))
          << rows << " rows, generation " << g;
    }
  }
}

}  // namespace
}  // namespace moshape
