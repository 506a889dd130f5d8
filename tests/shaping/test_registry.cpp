#include <moshape/shaping/registry.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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
  EXPECT_THAT([&] { registry.make("entropy-bonus:beta=-1"); },
              ThrowsMessage<InvalidArgument>(
                  HasSubstr("beta = '-1' is out of range; expected a number >= 0")));
  EXPECT_THAT([&] { registry.make("entropy-bonus:k=2.5"); },
              ThrowsMessage<InvalidArgument>(HasSubstr("k = '2.5' is not an integer")));
  EXPECT_THAT([&] { registry.make("entropy-bonus:k=0"); },
              ThrowsMessage<InvalidArgument>(HasSubstr("expected an integer >= 1")));
  EXPECT_THAT([&] { registry.make("entropy-bonus:estimator=fast"); },
              ThrowsMessage<InvalidArgument>(HasSubstr("is not one of: proxy, kl")));
  EXPECT_THAT([&] { registry.make("entropy-bonus:beta"); },
              ThrowsMessage<InvalidArgument>(HasSubstr("'beta' is not of the form key=value")));
  EXPECT_THAT([&] { registry.make("entropy-bonus:beta=1,beta=2"); },
              ThrowsMessage<InvalidArgument>(HasSubstr("gives 'beta' twice")));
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

TEST(ShaperRegistry, DescribeListsRulesAndDefaults) {
  const std::string text = builtin_shaper_registry().describe();
  EXPECT_THAT(text, HasSubstr("entropy-bonus: the paper's rule"));
  EXPECT_THAT(text, HasSubstr("beta=0.05"));
  EXPECT_THAT(text, HasSubstr("(constant, linear)"));
}

}  // namespace
}  // namespace moshape
