#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <moshape/core/errors.hpp>
#include <moshape/shaping/registry.hpp>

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

}  // namespace
}  // namespace moshape
