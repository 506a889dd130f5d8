#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <moshape/core/errors.hpp>
#include <moshape/core/spec.hpp>
#include <moshape/core/text.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& spec) {
  try {
    parse_spec(spec, "shaping spec");
  } catch (const InvalidArgument& error) {
    return error.what();
  }
  return "";
}

TEST(Spec, NameAloneHasNoParameters) {
  const ParsedSpec parsed = parse_spec("  none ", "shaping spec");
  EXPECT_EQ(parsed.name, "none");
  EXPECT_TRUE(parsed.parameters.empty());
}

TEST(Spec, ParametersKeepTheirOrderAndAreTrimmed) {
  const ParsedSpec parsed = parse_spec("entropy-bonus: beta = 0.05 ,k=5", "shaping spec");
  EXPECT_EQ(parsed.name, "entropy-bonus");
  ASSERT_EQ(parsed.parameters.size(), 2u);
  EXPECT_EQ(parsed.parameters[0], std::make_pair(std::string("beta"), std::string("0.05")));
  EXPECT_EQ(parsed.parameters[1], std::make_pair(std::string("k"), std::string("5")));
}

TEST(Spec, RefusesRepeatedKeysMissingNamesAndBareItems) {
  EXPECT_EQ(error_of("bobyqa:budget=10,budget=20"),
            "shaping spec 'bobyqa:budget=10,budget=20' gives 'budget' twice");
  EXPECT_EQ(error_of(":k=5"),
            "shaping spec ':k=5' has no name; expected name or name:key=value,...");
  EXPECT_EQ(error_of("rule:k"), "shaping spec 'rule:k': 'k' is not of the form key=value");
  EXPECT_EQ(error_of("rule:k=1,"), "shaping spec 'rule:k=1,': '' is not of the form key=value");
  EXPECT_EQ(error_of("rule:=3"), "shaping spec 'rule:=3': '=3' is not of the form key=value");
}

TEST(Text, JoinAndInvalidFieldWordRulesOneWay) {
  EXPECT_EQ(join({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(join({}), "");
  EXPECT_EQ(invalid_field("nsga2", "population", 3, "an even number >= 4"),
            "nsga2: population = 3 is invalid; expected an even number >= 4");
  EXPECT_EQ(invalid_text("", "--seed", "-3", "a non-negative integer"),
            "--seed = '-3' is invalid; expected a non-negative integer");
  EXPECT_EQ(shortest_text(0.9), "0.9");
  EXPECT_EQ(trim(" \tx y \t"), "x y");
}

}  // namespace
}  // namespace moshape
