// The algorithm conformance check, on NSGA-II with a problem's metrics and on an algorithm
// that reports a metric nobody declared.
#include <moshape/algorithms/conformance.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/problems/synthetic.hpp>

#include "test_support.hpp"

namespace moshape {
namespace {

using ::testing::Contains;
using ::testing::IsEmpty;

// NSGA-II, whose observer calls also carry a value of a metric it does not declare.
class Sneaky final : public Algorithm {
 public:
  std::string description() const override { return "sneaky"; }
  RunResult run(const Problem& problem, const Shaper& prototype, const RunLimits& limits,
                std::uint64_t seed, const Observer& observer) const override {
    return inner_.run(problem, prototype, limits, seed, [&](const GenerationStats& stats) {
      GenerationStats with = stats;
      with.metrics["sneaky"] = 1.0;
      if (observer) observer(with);
    });
  }

 private:
  Nsga2 inner_{Nsga2Settings{.population = 8}};
};

RunLimits with_problem_metrics(const Problem& problem) {
  RunLimits limits;
  limits.generations = 3;
  limits.metrics = true_front_metrics(problem);
  return limits;
}

TEST(AlgorithmConformance, Nsga2ReportsTheProblemsMetricsAndConforms) {
  const Problem problem = make_synthetic_problem("zdt1", {.variables = 5});
  const RunLimits limits = with_problem_metrics(problem);
  EXPECT_THAT(check_algorithm_conformance(Nsga2(Nsga2Settings{.population = 8}), problem, limits),
              IsEmpty());
  std::vector<GenerationStats> log;
  Nsga2(Nsga2Settings{.population = 8})
      .run(problem, testing_support::IdentityShaper(), limits, 1,
           [&](const GenerationStats& stats) { log.push_back(stats); });
  ASSERT_EQ(log.size(), 4u);
  for (const GenerationStats& stats : log)
    EXPECT_EQ(stats.metrics.size(), 3u);
}

TEST(AlgorithmConformance, FindsAMetricNothingDeclares) {
  const Problem problem = make_synthetic_problem("zdt1", {.variables = 5});
  EXPECT_THAT(check_algorithm_conformance(Sneaky(), problem, with_problem_metrics(problem)),
              Contains("generation 0 reports metric 'sneaky', which nothing declares"));
}

}  // namespace
}  // namespace moshape
