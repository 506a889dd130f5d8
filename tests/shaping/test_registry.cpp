#include <moshape/shaping/registry.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include <moshape/core/errors.hpp>
#include <moshape/shaping/conformance.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::ThrowsMessage;

TEST(ShaperRegistry, BuiltInsAreRegistered) {
  const ShaperRegistry registry = builtin_shaper_registry();
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"entropy-bonus", "entropy-objective",
                                                        "none", "novelty-bonus"}));
}

TEST(ShaperRegistry, SpecsBecomeCanonicalWithEveryParameter) {
  const ShaperRegistry registry = builtin_shaper_registry();
  EXPECT_EQ(registry.make("none")->spec(), "none");
  EXPECT_EQ(registry.make("entropy-bonus:beta=0.05,k=5")->spec(),
            "entropy-bonus:beta=0.05,schedule=constant,k=5,estimator=proxy,floor=1e-12");
  EXPECT_EQ(registry.make(" novelty-bonus : k = 15 , weight=0.1")->spec(),
            "novelty-bonus:k=15,weight=0.1,archive=500,add=2");
}

TEST(ShaperRegistry, UnknownRuleListsTheKnownOnes) {
  const ShaperRegistry registry = builtin_shaper_registry();
  EXPECT_THAT([&] { registry.make("entropy"); },
              ThrowsMessage<InvalidArgument>(
                  HasSubstr("unknown shaping rule 'entropy'; known rules: entropy-bonus, "
                            "entropy-objective, none, novelty-bonus")));
}

TEST(ShaperRegistry, UnknownParameterListsTheRulesParameters) {
  const ShaperRegistry registry = builtin_shaper_registry();
  EXPECT_THAT([&] { registry.make("entropy-bonus:gamma=1"); },
              ThrowsMessage<InvalidArgument>(HasSubstr(
                  "shaping rule 'entropy-bonus' has no parameter 'gamma'; its parameters: "
                  "beta, schedule, k, estimator, floor")));
  EXPECT_THAT([&] { registry.make("none:beta=1"); },
              ThrowsMessage<InvalidArgument>(HasSubstr("it takes no parameters")));
}

TEST(ShaperRegistry, BadValuesNameParameterValueAndRule) {
  const ShaperRegistry registry = builtin_shaper_registry();
  const auto message = [&](const std::string& spec) {
    try {
      registry.make(spec);
    } catch (const InvalidArgument& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("entropy-bonus:beta=-1"),
            "shaping rule 'entropy-bonus': beta = '-1' is invalid; expected a number >= 0");
  EXPECT_EQ(message("entropy-bonus:beta=fast"),
            "shaping rule 'entropy-bonus': beta = 'fast' is invalid; expected a number >= 0");
  EXPECT_EQ(message("entropy-bonus:k=2.5"),
            "shaping rule 'entropy-bonus': k = '2.5' is invalid; expected an integer in [1, "
            "2147483647]");
  EXPECT_EQ(message("entropy-bonus:k=0"),
            "shaping rule 'entropy-bonus': k = '0' is invalid; expected an integer in [1, "
            "2147483647]");
  EXPECT_EQ(message("entropy-bonus:estimator=fast"),
            "shaping rule 'entropy-bonus': estimator = 'fast' is invalid; expected one of: "
            "proxy, kl");
  EXPECT_EQ(message("entropy-bonus:beta"),
            "shaping spec 'entropy-bonus:beta': 'beta' is not of the form key=value");
  EXPECT_EQ(message("entropy-bonus:beta=1,beta=2"),
            "shaping spec 'entropy-bonus:beta=1,beta=2' gives 'beta' twice");
  EXPECT_EQ(message("entropy-bonus: beta=1 , beta =2"),
            "shaping spec 'entropy-bonus: beta=1 , beta =2' gives 'beta' twice");
}

// Integers are read exactly and must fit an int: archive=3000000000 was converted from a double
// with static_cast<int>, which is undefined behaviour.
TEST(ShaperRegistry, IntegerParametersFitAnIntAndAreReadExactly) {
  const ShaperRegistry registry = builtin_shaper_registry();
  EXPECT_THAT([&] { registry.make("novelty-bonus:archive=3000000000"); },
              ThrowsMessage<InvalidArgument>(
                  "shaping rule 'novelty-bonus': archive = '3000000000' is invalid; expected an "
                  "integer in [0, 2147483647]"));
  for (const char* text : {"1e3", "5.0", "0x10", "", "+", "9223372036854775808", " 5x"}) {
    EXPECT_THROW(registry.make(std::string("novelty-bonus:archive=") + text), InvalidArgument)
        << text;
  }
  EXPECT_EQ(registry.parse("novelty-bonus:archive=2147483647").integer("archive"), 2147483647);
  EXPECT_EQ(registry.parse("novelty-bonus:archive=+12").integer("archive"), 12);
  // 2^53 + 1 is not a double: read through one it became 2^53 and passed a range check.
  ShaperRegistry wide;
  wide.add({"wide",
            "an integer without bounds",
            {integer_parameter("n", "0", "any int")},
            [](const ShaperParameters&) { return builtin_shaper_registry().make("none"); }});
  EXPECT_EQ(wide.parse("wide:n=-2147483648").integer("n"), std::numeric_limits<int>::min());
  EXPECT_THAT([&] { wide.parse("wide:n=9007199254740993"); },
              ThrowsMessage<InvalidArgument>(
                  "shaping rule 'wide': n = '9007199254740993' is invalid; expected an integer "
                  "in [-2147483648, 2147483647]"));
  // Parameters built by hand are checked when read.
  const ShaperParameters by_hand("wide", {integer_parameter("n", "0", "any int")},
                                 {{"n", "3000000000"}});
  EXPECT_THAT([&] { by_hand.integer("n"); },
              ThrowsMessage<InvalidArgument>(
                  "shaping rule 'wide': n = '3000000000' is invalid; expected an integer in "
                  "[-2147483648, 2147483647]"));
}

TEST(ShaperRegistry, AddingATakenOrMalformedNameIsRefused) {
  ShaperRegistry registry = builtin_shaper_registry();
  ShapingRule rule{"none", "again", {}, [](const ShaperParameters&) {
                     return builtin_shaper_registry().make("none");
                   }};
  EXPECT_THAT([&] { registry.add(rule); },
              ThrowsMessage<InvalidArgument>(HasSubstr("'none' is already registered")));
  rule.name = "a:b";
  EXPECT_THAT([&] { registry.add(rule); },
              ThrowsMessage<InvalidArgument>(HasSubstr("name 'a:b' is invalid")));
}

TEST(ShaperRegistry, EveryBuiltInConforms) {
  const ShaperRegistry registry = builtin_shaper_registry();
  const ConformancePopulation population = make_conformance_population();
  for (const std::string spec :
       {"none", "entropy-bonus", "entropy-bonus:schedule=linear,estimator=kl",
        "entropy-objective:k=3", "novelty-bonus:k=5,add=3,archive=4"}) {
    EXPECT_THAT(check_shaper_conformance(*registry.make(spec), population, &registry), IsEmpty())
        << spec;
  }
}

TEST(ShaperRegistry, BuiltInsSayWhatTheirOutputDependsOn) {
  const ShaperRegistry registry = builtin_shaper_registry();
  const auto scope = [&](const std::string& spec) { return registry.make(spec)->scope(); };
  // The entropy rules need only the individual (a pagmo2 problem can apply them); a schedule
  // also reads the run's progress; novelty compares across the population and its archive.
  EXPECT_FALSE(scope("none").population);
  EXPECT_FALSE(scope("none").progress);
  EXPECT_FALSE(scope("entropy-bonus").population);
  EXPECT_FALSE(scope("entropy-bonus").progress);
  EXPECT_TRUE(scope("entropy-bonus:schedule=linear").progress);
  EXPECT_FALSE(scope("entropy-objective").population);
  EXPECT_TRUE(scope("novelty-bonus").population);
  EXPECT_FALSE(scope("novelty-bonus").progress);
}

TEST(ShaperRegistry, EntropyRulesPublishWhatTheyEstimated) {
  const ShaperRegistry registry = builtin_shaper_registry();
  std::vector<SampleMatrix> behaviours;
  for (int i = 0; i < 3; ++i) {
    SampleMatrix samples(8, 2);
    for (Eigen::Index r = 0; r < 8; ++r)
      samples.row(r) << static_cast<double>(r * (i + 1)), static_cast<double>(r * r);
    behaviours.push_back(samples);
  }
  const ObjectiveMatrix raw = ObjectiveMatrix::Zero(3, 2);
  const std::vector<Sense> senses(2, Sense::minimise);
  for (const std::string spec : {"entropy-bonus:k=3", "entropy-objective:k=3"}) {
    auto shaper = registry.make(spec);
    EXPECT_EQ(shaper->published_entropies(), nullptr) << spec << ": nothing before a call";
    shaper->shape({raw, behaviours, senses, 0, 0.0});
    const PublishedEntropies* published = shaper->published_entropies();
    ASSERT_NE(published, nullptr) << spec;
    EXPECT_EQ(published->settings.k, 3);
    ASSERT_EQ(published->values.size(), 3);
    EntropySettings settings;
    settings.k = 3;
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(published->values[i],
                knn_entropy(behaviours[static_cast<std::size_t>(i)], settings));
  }
  // beta = 0 estimates nothing, so it publishes nothing.
  auto off = registry.make("entropy-bonus:beta=0");
  off->shape({raw, behaviours, senses, 0, 0.0});
  EXPECT_EQ(off->published_entropies(), nullptr);
}

TEST(ShaperRegistry, DescribeListsRulesAndDefaults) {
  const std::string text = builtin_shaper_registry().describe();
  EXPECT_THAT(text, HasSubstr("entropy-bonus: the paper's rule"));
  EXPECT_THAT(text, HasSubstr("beta=0.05"));
  EXPECT_THAT(text, HasSubstr("(constant, linear)"));
}

}  // namespace
}  // namespace moshape
