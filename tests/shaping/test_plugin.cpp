#include <moshape/shaping/plugin.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <moshape/core/errors.hpp>
#include <moshape/shaping/conformance.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;

TEST(ShapingPlugin, RegistersItsRulesNextToTheBuiltIns) {
  ShaperRegistry registry = builtin_shaper_registry();
  load_shaping_plugin(MOSHAPE_TEST_PLUGIN, registry);
  ASSERT_TRUE(registry.contains("scaled"));
  ASSERT_TRUE(registry.contains("entropy-bonus"));
  auto shaper = registry.make("scaled:factor=3");
  EXPECT_EQ(shaper->spec(), "scaled:factor=3");
  const ConformancePopulation population = make_conformance_population();
  EXPECT_THAT(check_shaper_conformance(*shaper, population, &registry), IsEmpty());
  const PopulationView view{population.raw, population.behaviours, population.senses, 0, 0.0};
  EXPECT_EQ(shaper->shape(view), 3.0 * population.raw);
}

TEST(ShapingPlugin, ForeignAbiIsRefusedWithBothVersions) {
  ShaperRegistry registry = builtin_shaper_registry();
  EXPECT_THAT([&] { load_shaping_plugin(MOSHAPE_TEST_FOREIGN_PLUGIN, registry); },
              testing::ThrowsMessage<Error>(testing::AllOf(
                  HasSubstr("(ABI 999999)"), HasSubstr("incompatible with this moshape"),
                  HasSubstr("rebuild it"))));
  EXPECT_FALSE(registry.contains("scaled"));
}

TEST(ShapingPlugin, MissingFileIsAnErrorNamingIt) {
  ShaperRegistry registry;
  EXPECT_THAT([&] { load_shaping_plugin("/nonexistent/librules.so", registry); },
              testing::ThrowsMessage<Error>(
                  HasSubstr("plugin '/nonexistent/librules.so': cannot be loaded")));
}

}  // namespace
}  // namespace moshape
