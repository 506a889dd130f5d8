#include <moshape/shaping/plugin.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include <moshape/core/errors.hpp>
#include <moshape/shaping/conformance.hpp>

namespace moshape {
namespace {

using ::testing::IsEmpty;

// The message of the Error `action` throws ("" when it throws none).
template <class Action>
std::string error_of(Action&& action) {
  try {
    action();
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

// The refusal of a plug-in whose `field` is `built` where this moshape has `host`.
std::string abi_refusal(const std::string& path, const std::string& field, const std::string& built,
                        const std::string& host) {
  return "plugin '" + path + "': built with " + field + " = " + built + " (moshape " +
         MOSHAPE_VERSION_STRING + "), this moshape " + MOSHAPE_VERSION_STRING + " with " + host +
         "; incompatible: rebuild it against this moshape with the same compiler and Eigen "
         "settings";
}

TEST(ShapingPlugin, RegistersItsRulesNextToTheBuiltIns) {
  ShaperRegistry registry = builtin_shaper_registry();
  load_shaping_plugin(MOSHAPE_TEST_PLUGIN_RULES, registry);
  ASSERT_TRUE(registry.contains("scaled"));
  ASSERT_TRUE(registry.contains("entropy-bonus"));
  auto shaper = registry.make("scaled:factor=3");
  EXPECT_EQ(shaper->spec(), "scaled:factor=3");
  const ConformancePopulation population = make_conformance_population();
  EXPECT_THAT(check_shaper_conformance(*shaper, population, &registry), IsEmpty());
  const PopulationView view{population.raw, population.behaviours, population.senses, 0, 0.0};
  EXPECT_EQ(shaper->shape(view), 3.0 * population.raw);
}

TEST(ShapingPlugin, LoadingThePluginTwiceIsHarmless) {
  ShaperRegistry registry = builtin_shaper_registry();
  load_shaping_plugin(MOSHAPE_TEST_PLUGIN_RULES, registry);
  const std::vector<std::string> names = registry.names();
  EXPECT_NO_THROW(load_shaping_plugin(MOSHAPE_TEST_PLUGIN_RULES, registry));
  EXPECT_EQ(registry.names(), names);
  EXPECT_EQ(registry.make("scaled:factor=2")->spec(), "scaled:factor=2");
  // And into a second registry, as a study's runs would.
  ShaperRegistry other;
  load_shaping_plugin(MOSHAPE_TEST_PLUGIN_RULES, other);
  EXPECT_EQ(other.names(), std::vector<std::string>{"scaled"});
}

TEST(ShapingPlugin, ForeignAbiIsRefusedNamingTheFieldAndBothValues) {
  ShaperRegistry registry = builtin_shaper_registry();
  const std::string path = MOSHAPE_TEST_PLUGIN_FOREIGN_ABI;
  EXPECT_EQ(
      error_of([&] { load_shaping_plugin(path, registry); }),
      abi_refusal(path, "MOSHAPE_ABI_VERSION", "999999", std::to_string(MOSHAPE_ABI_VERSION)));
  EXPECT_FALSE(registry.contains("scaled"));
}

TEST(ShapingPlugin, OtherEigenAlignmentIsRefused) {
  // Built with EIGEN_MAX_ALIGN_BYTES=0: its matrices would be freed through another path.
  static_assert(EIGEN_MAX_ALIGN_BYTES != 0, "the test needs an aligning host build");
  ShaperRegistry registry = builtin_shaper_registry();
  const std::string path = MOSHAPE_TEST_PLUGIN_UNALIGNED;
  EXPECT_EQ(error_of([&] { load_shaping_plugin(path, registry); }),
            abi_refusal(path, "EIGEN_MAX_ALIGN_BYTES", "0", std::to_string(EIGEN_MAX_ALIGN_BYTES)));
  EXPECT_FALSE(registry.contains("scaled"));
}

TEST(ShapingPlugin, AnotherLayoutIsRefusedFromItsSizeAlone) {
  // moshape 0.1.0's layout began with the ABI version (1); its registration would abort.
  ShaperRegistry registry;
  const std::string path = MOSHAPE_TEST_PLUGIN_OLD_LAYOUT;
  EXPECT_EQ(error_of([&] { load_shaping_plugin(path, registry); }),
            "plugin '" + path + "': ShapingPluginInfo size = 1 differs from this moshape's " +
                std::to_string(sizeof(ShapingPluginInfo)) +
                ": built against another moshape version; rebuild it against this one");
  EXPECT_THAT(registry.names(), IsEmpty());
}

TEST(ShapingPlugin, AFailingSecondRuleLeavesTheRegistryUnchanged) {
  ShaperRegistry registry = builtin_shaper_registry();
  const std::vector<std::string> names = registry.names();
  const std::string path = MOSHAPE_TEST_PLUGIN_INVALID_SECOND;
  // The registry's own message for the rule the plug-in adds second.
  ShaperRegistry probe;
  const std::string why = error_of([&] {
    probe.add({"second:of-two", "", {}, [](const ShaperParameters&) {
                 return std::unique_ptr<Shaper>();
               }});
  });
  ASSERT_FALSE(why.empty());
  EXPECT_EQ(error_of([&] { load_shaping_plugin(path, registry); }),
            "plugin '" + path + "': registering its rules failed: " + why +
                "; none of the plug-in's rules were added");
  EXPECT_EQ(registry.names(), names);
}

TEST(ShapingPlugin, ANameClashLeavesTheRegistryUnchanged) {
  ShaperRegistry registry = builtin_shaper_registry();
  const std::vector<std::string> names = registry.names();
  const std::string path = MOSHAPE_TEST_PLUGIN_CLASHING_SECOND;
  EXPECT_EQ(error_of([&] { load_shaping_plugin(path, registry); }),
            "plugin '" + path +
                "': rule 'entropy-bonus' clashes with a rule of that name already registered; "
                "none of the plug-in's rules were added");
  EXPECT_EQ(registry.names(), names);
  EXPECT_EQ(registry.make("entropy-bonus")->spec().rfind("entropy-bonus:", 0), 0U);
  // Into an empty registry nothing clashes.
  ShaperRegistry empty;
  load_shaping_plugin(path, empty);
  EXPECT_EQ(empty.names(), (std::vector<std::string>{"entropy-bonus", "first-of-two"}));
}

TEST(ShapingPlugin, MissingFileIsAnErrorNamingIt) {
  ShaperRegistry registry;
  EXPECT_THAT(error_of([&] { load_shaping_plugin("/nonexistent/librules.so", registry); }),
              ::testing::StartsWith("plugin '/nonexistent/librules.so': cannot be loaded: "));
}

}  // namespace
}  // namespace moshape
