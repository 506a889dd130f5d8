#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <moshape/core/benchmark_sets.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/random.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;

TEST(BenchmarkSets, EachKindDrawsItsOwnValuesReproducibly) {
  for (const std::string& kind : point_set_kinds()) {
    Engine first = make_engine(7);
    Engine second = make_engine(7);
    const ObjectiveMatrix a = point_set_of_kind(kind, 50, 3, first);
    EXPECT_EQ(a, point_set_of_kind(kind, 50, 3, second)) << kind;
    EXPECT_EQ(a.rows(), 50);
    EXPECT_EQ(a.cols(), 3);
  }
  Engine engine = make_engine(1);
  const ObjectiveMatrix uniform = point_set_of_kind("uniform", 2000, 2, engine);
  EXPECT_GE(uniform.minCoeff(), 0.0);
  EXPECT_LT(uniform.maxCoeff(), 1.0);
  EXPECT_NEAR(uniform.mean(), 0.5, 0.02);
  const ObjectiveMatrix gaussian = point_set_of_kind("gaussian", 2000, 2, engine);
  EXPECT_LT(gaussian.minCoeff(), 0.0);
  EXPECT_NEAR(gaussian.mean(), 0.0, 0.05);
  // The sphere kind is sphere_front_sample itself: mutually non-dominated points in [0, 1].
  Engine sphere_engine = make_engine(3);
  Engine same = make_engine(3);
  const ObjectiveMatrix sphere = point_set_of_kind("sphere", 100, 4, sphere_engine);
  EXPECT_EQ(sphere, sphere_front_sample(100, 4, same));
  EXPECT_EQ(non_dominated_indices(sphere).size(), 100u);
}

TEST(BenchmarkSets, AnUnknownKindOrSizeIsRefusedByName) {
  Engine engine = make_engine(1);
  EXPECT_THAT([&] { point_set_of_kind("cube", 3, 2, engine); },
              testing::ThrowsMessage<InvalidArgument>(
                  "point set kind 'cube' is unknown; expected one of: sphere, gaussian, uniform"));
  EXPECT_THAT([&] { point_set_of_kind("uniform", 3, 0, engine); },
              testing::ThrowsMessage<InvalidArgument>(HasSubstr("expected n >= 0 and m >= 1")));
}

}  // namespace
}  // namespace moshape
