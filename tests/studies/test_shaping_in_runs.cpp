// Shaping inside whole runs: beta = 0 is exactly "none", and a positive beta changes what
// selection keeps. The test problem's behaviour has many rows (like a trajectory), so the
// entropy bonus really acts.
#include <gtest/gtest.h>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/algorithms/spea2.hpp>
#include <moshape/problems/synthetic.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {
namespace {

// ZDT1 whose behaviour is the decision vector folded into 10 samples of 3 features.
struct FoldedZdt1 {
  Problem zdt1 = make_synthetic_problem("zdt1");
  Bounds bounds() const { return zdt1.bounds(); }
  std::vector<Sense> senses() const { return zdt1.senses(); }
  Evaluation evaluate(const Vector& x) const {
    Evaluation e = zdt1.evaluate(x);
    e.behaviour = Eigen::Map<const SampleMatrix>(x.data(), 10, 3);
    return e;
  }
};

RunResult run_with(const Algorithm& algorithm, const std::string& shaping) {
  auto shaper = builtin_shaper_registry().make(shaping);
  RunLimits limits;
  limits.generations = 20;
  limits.reference_point = Vector::Constant(2, 1.1);
  return algorithm.run(Problem(FoldedZdt1{}), *shaper, limits, 11, {});
}

TEST(ShapingInRuns, BetaZeroEqualsNoneAndPositiveBetaActsInNsga2) {
  Nsga2Settings settings;
  settings.population = 20;
  const Nsga2 nsga2(settings);
  const RunResult none = run_with(nsga2, "none");
  EXPECT_EQ(run_with(nsga2, "entropy-bonus:beta=0").objectives, none.objectives);
  EXPECT_EQ(run_with(nsga2, "entropy-bonus:beta=0,schedule=linear").objectives, none.objectives);
  EXPECT_NE(run_with(nsga2, "entropy-bonus:beta=0.5").objectives, none.objectives);
}

TEST(ShapingInRuns, BetaZeroEqualsNoneInSpea2) {
  Spea2Settings settings;
  settings.population = 20;
  const Spea2 spea2(settings);
  EXPECT_EQ(run_with(spea2, "entropy-bonus:beta=0").objectives, run_with(spea2, "none").objectives);
}

}  // namespace
}  // namespace moshape
