// Declared metrics: what a name may be, and the refusal of a name declared twice.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <moshape/core/errors.hpp>
#include <moshape/core/metrics.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;

MetricSpec metric(const std::string& name, const std::string& description = "a value") {
  return {name, description, Better::lower};
}

TEST(MetricSpec, AcceptsLowerCaseNamesWithDigitsAndUnderscores) {
  EXPECT_EQ(metric("igd_plus").validation_error(), "");
  EXPECT_EQ(metric("moqd2").validation_error(), "");
  EXPECT_EQ(to_string(Better::higher), "higher");
  EXPECT_EQ(to_string(Better::lower), "lower");
}

TEST(MetricSpec, RefusesMalformedNamesNamingTheRule) {
  for (const std::string& name :
       std::vector<std::string>{"", "IGD", "2igd", "igd-plus", "igd plus", std::string(41, 'a')}) {
    EXPECT_THAT(metric(name).validation_error(),
                HasSubstr("metric: name = '" + name + "' is invalid; expected a lower-case letter"))
        << name;
  }
  EXPECT_THROW(metric("IGD").validate(), InvalidArgument);
}

TEST(MetricSpec, RefusesTheColumnsEveryRunHas) {
  for (const std::string& name : reserved_metric_names()) {
    EXPECT_THAT(metric(name).validation_error(),
                HasSubstr("expected a name that is not a column every run has"))
        << name;
  }
  EXPECT_THAT(metric("hypervolume").validation_error(), HasSubstr("'hypervolume'"));
}

TEST(MetricSpec, NeedsAOneLineDescription) {
  EXPECT_THAT(metric("coverage", "").validation_error(),
              HasSubstr("metric 'coverage': description = '' is invalid; expected one non-empty "
                        "line"));
  EXPECT_THAT(metric("coverage", "two\nlines").validation_error(),
              HasSubstr("expected one non-empty line"));
}

TEST(MetricDeclarations, RefuseANameDeclaredTwiceNamingBothDeclarers) {
  EXPECT_NO_THROW(check_metric_declarations({metric("igd"), metric("coverage")},
                                            {"problem 'zdt1'", "algorithm 'mome'"}));
  try {
    check_metric_declarations({metric("igd"), metric("coverage"), metric("igd")},
                              {"problem 'zdt1'", "algorithm 'mome'", "shaping rule 'mine'"});
    FAIL() << "a name declared twice was accepted";
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(),
                 "metric 'igd' is declared by problem 'zdt1' and by shaping rule 'mine'; expected "
                 "one declaration per name");
  }
  EXPECT_THAT(
      [] { check_metric_declarations({metric("Bad")}, {"shaping rule 'mine'"}); },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("shaping rule 'mine': metric: name")));
}

}  // namespace
}  // namespace moshape
