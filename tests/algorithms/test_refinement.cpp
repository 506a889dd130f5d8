#include <moshape/algorithms/refinement.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/algorithms/spea2.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/indicators.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/problems/zdt.hpp>

#include "algorithms/test_support.hpp"

namespace moshape {
namespace {

using ::testing::HasSubstr;
using testing_support::identical;
using testing_support::IdentityShaper;
using testing_support::ObserverLog;
using testing_support::PoisonedShaper;

// ZDT1 that counts its evaluations, records whether any left the bounds, and can be told to
// throw or return NaN at a given (1-based) evaluation. Copies share the record.
struct Record {
  std::atomic<std::size_t> evaluations{0};
  std::atomic<bool> out_of_bounds{false};
  std::size_t throw_at = 0;
  std::size_t nan_at = 0;
};

class InstrumentedZdt1 {
 public:
  explicit InstrumentedZdt1(std::shared_ptr<Record> record, std::size_t variables = 30)
      : zdt_(ZdtFunction::zdt1, variables), record_(std::move(record)) {}
  std::string name() const { return "instrumented-zdt1"; }
  Bounds bounds() const { return zdt_.bounds(); }
  std::vector<Sense> senses() const { return zdt_.senses(); }
  Evaluation evaluate(const Vector& x) const {
    const std::size_t count = ++record_->evaluations;
    const Bounds box = zdt_.bounds();
    if ((x.array() < box.lower.array()).any() || (x.array() > box.upper.array()).any()) {
      record_->out_of_bounds = true;
    }
    if (count == record_->throw_at) {
      throw std::domain_error("simulator crashed at evaluation " + std::to_string(count));
    }
    Evaluation evaluation = zdt_.evaluate(x);
    if (count == record_->nan_at) evaluation.objectives[1] = std::nan("");
    return evaluation;
  }

 private:
  ZdtProblem zdt_;
  std::shared_ptr<Record> record_;
};

// Selection objectives = 2 * raw: the scalarisation is normalised by the front's range and
// doubling is exact in floating point, so refining on these gives what the raw ones give.
class DoublingShaper final : public Shaper {
 public:
  explicit DoublingShaper(std::shared_ptr<std::size_t> calls) : calls_(std::move(calls)) {}
  std::string spec() const override { return "doubling"; }
  ObjectiveMatrix shape(const PopulationView& population) override {
    ++*calls_;
    return 2.0 * population.raw;
  }
  std::unique_ptr<Shaper> clone() const override { return std::make_unique<DoublingShaper>(*this); }

 private:
  std::shared_ptr<std::size_t> calls_;
};

RunLimits zdt_limits(std::size_t generations) {
  RunLimits limits{.generations = generations};
  limits.reference_point = Vector::Constant(2, 1.1);
  return limits;
}

// The final population of a short ZDT1 run (population 100, 50 generations).
RunResult short_zdt1_run(const Problem& problem) {
  IdentityShaper shaper;
  return Nsga2(Nsga2Settings{.population = 100}).run(problem, shaper, zdt_limits(50), 1, {});
}

double distance_to(const ObjectiveMatrix& front, const Vector& point) {
  return (front.rowwise() - point.transpose()).rowwise().norm().minCoeff();
}

RefinementSettings quick(std::string algorithm = "bobyqa") {
  RefinementSettings settings;
  settings.algorithm = std::move(algorithm);
  settings.members = 4;
  settings.budget = 80;
  return settings;
}

TEST(RefinementSpec, ParsesShortAndNloptNamesAndRoundTrips) {
  const RefinementSettings after = parse_refinement_spec("bobyqa:members=10,budget=200");
  EXPECT_EQ(after.algorithm, "bobyqa");
  EXPECT_EQ(after.every, 0u);
  EXPECT_EQ(after.members, 10u);
  EXPECT_EQ(after.budget, 200u);
  EXPECT_EQ(after.to_spec(),
            "bobyqa:every=0,members=10,budget=200,rho=0.001,step=0.005,objectives=raw");

  const RefinementSettings inside =
      parse_refinement_spec("LN_SBPLX:every=25,members=5,budget=100,rho=0.01,objectives=shaped");
  EXPECT_EQ(inside.algorithm, "sbplx");
  EXPECT_EQ(inside.every, 25u);
  EXPECT_EQ(inside.objectives, RefinementObjectives::shaped);
  const RefinementSettings again = parse_refinement_spec(inside.to_spec());
  EXPECT_EQ(again.to_spec(), inside.to_spec());
  EXPECT_EQ(parse_refinement_spec("ln_praxis").to_spec().substr(0, 10), "LN_PRAXIS:");
  EXPECT_EQ(parse_refinement_spec("LD_MMA").algorithm, "LD_MMA");
}

TEST(RefinementSpec, ErrorsListWhatExists) {
  try {
    parse_refinement_spec("simplex:members=3");
    FAIL() << "no exception";
  } catch (const InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("algorithm = 'simplex' is unknown"));
    EXPECT_THAT(error.what(), HasSubstr("bobyqa, sbplx, neldermead, cobyla"));
    EXPECT_THAT(error.what(), HasSubstr("LN_PRAXIS"));
    EXPECT_THAT(error.what(), HasSubstr("LD_MMA"));
  }
  try {
    parse_refinement_spec("bobyqa:members=3,iterations=5");
    FAIL() << "no exception";
  } catch (const InvalidArgument& error) {
    EXPECT_THAT(error.what(), HasSubstr("unknown parameter 'iterations'"));
    EXPECT_THAT(error.what(), HasSubstr("every, members, budget, rho, step, objectives"));
  }
  EXPECT_THROW(parse_refinement_spec("LN_AUGLAG"), InvalidArgument);  // needs a sub-optimiser
  EXPECT_THROW(parse_refinement_spec("GN_ISRES"), InvalidArgument);   // global
  EXPECT_THAT([] { parse_refinement_spec("cobyla:members=x"); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("members = 'x' is invalid; expected a non-negative integer")));
}

// The grammar of shaping specs (core's parse_spec): blanks trimmed, a key given twice refused.
TEST(RefinementSpec, SpecsTrimBlanksAndRefuseRepeatedKeys) {
  const RefinementSettings trimmed = parse_refinement_spec(" bobyqa : every = 5 , budget=40 ");
  EXPECT_EQ(trimmed.to_spec(),
            "bobyqa:every=5,members=10,budget=40,rho=0.001,step=0.005,objectives=raw");
  EXPECT_EQ(parse_refinement_spec("sbplx:objectives= shaped").objectives,
            RefinementObjectives::shaped);
  EXPECT_THAT([] { parse_refinement_spec("bobyqa:budget=10,budget=20"); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  "refinement spec 'bobyqa:budget=10,budget=20' gives 'budget' twice"));
  EXPECT_THAT([] { parse_refinement_spec("bobyqa:every=5, every=6"); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  "refinement spec 'bobyqa:every=5, every=6' gives 'every' twice"));
  EXPECT_THAT([] { parse_refinement_spec("bobyqa:every"); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  "refinement spec 'bobyqa:every': 'every' is not of the form key=value"));
  EXPECT_THAT([] { parse_refinement_spec("bobyqa:members="); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  "refinement: members = '' is invalid; expected a non-negative integer"));
}

TEST(RefinementSpec, ValidationNamesFieldValueAndRule) {
  RefinementSettings settings;
  settings.budget = 0;
  EXPECT_EQ(settings.validation_error(),
            "refinement: budget = 0 is invalid; expected a number >= 1");
  settings = {};
  settings.step = 0.75;
  EXPECT_EQ(settings.validation_error(),
            "refinement: step = 0.75 is invalid; expected a number in (0, 0.5]");
  EXPECT_THAT([] { parse_refinement_spec("bobyqa:members=0"); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("members = 0 is invalid")));
  EXPECT_THAT([] { parse_refinement_spec("bobyqa:objectives=both"); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("expected one of: raw, shaped")));
  Nsga2Settings nsga2;
  nsga2.refinement = RefinementSettings{};
  EXPECT_THAT(nsga2.validation_error(), HasSubstr("nsga2: refinement.every = 0 is invalid"));
  nsga2.refinement->every = 5;
  EXPECT_EQ(nsga2.validation_error(), "");
  EXPECT_THAT(Nsga2(nsga2).description(), HasSubstr(";refine=bobyqa:every=5,"));
}

// Hand-worked: points (0,1), (0.25,0.5), (1,0) give ideal (0,0) and range (1,1); the middle
// member sits at u = (0.25, 0.5), so w = (4, 2) and s(member) = max(1, 1) + rho (1 + 1).
// (0.25, 0.5) lies on ZDT1's front f2 = 1 - sqrt(f1), and the ray from the ideal through it
// meets the front there, so over the true front s is smallest at the member itself.
TEST(Scalarisation, HandWorkedWeightsKeepTheMemberInItsPlace) {
  ObjectiveMatrix points(3, 2);
  points << 0, 1, 0.25, 0.5, 1, 0;
  const Scalarisation s = member_scalarisation(points, 1, 0.01);
  EXPECT_EQ(s.ideal, Vector::Zero(2));
  EXPECT_EQ(s.range, Vector::Ones(2));
  EXPECT_DOUBLE_EQ(s.weights[0], 4.0);
  EXPECT_DOUBLE_EQ(s.weights[1], 2.0);
  EXPECT_DOUBLE_EQ(s(points.row(1).transpose()), 1.0 + 0.01 * 2.0);
  // A boundary member's zero coordinate gets the floor 1e-4: weight 1e4 pins it.
  EXPECT_DOUBLE_EQ(member_scalarisation(points, 0, 0.0).weights[0], 1e4);

  const ObjectiveMatrix front = ZdtProblem(ZdtFunction::zdt1).pareto_front(4001);
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < front.rows(); ++i) {
    if (s(front.row(i).transpose()) < s(front.row(best).transpose())) best = i;
  }
  EXPECT_NEAR(front(best, 0), 0.25, 1e-3);
  EXPECT_NEAR(front(best, 1), 0.5, 1e-3);
}

TEST(Refinement, FinalFrontOfAShortZdt1RunMovesEveryRefinedMemberCloser) {
  auto record = std::make_shared<Record>();
  const Problem problem = InstrumentedZdt1(record);
  const RunResult before = short_zdt1_run(problem);
  const ObjectiveMatrix truth = ZdtProblem(ZdtFunction::zdt1).pareto_front(2001);
  RefinementSettings settings;  // bobyqa, 10 members, 200 evaluations each

  const RefinementRound round =
      refine_members(settings, {problem, before.genomes, before.objectives, before.behaviours,
                                nullptr, 50, 1.0, 7, std::nullopt});
  EXPECT_EQ(round.report.members, 10u);
  EXPECT_EQ(round.report.improved, 10u);
  ASSERT_EQ(round.points.size(), 10u);
  for (const RefinedPoint& point : round.points) {
    const Vector start = before.objectives.row(static_cast<Eigen::Index>(point.origin));
    EXPECT_LT(distance_to(truth, point.raw), distance_to(truth, start)) << point.origin;
    EXPECT_LT(point.value, point.start_value);
    EXPECT_EQ(problem.evaluate(point.genome).objectives, point.raw);
  }

  const std::size_t counted = record->evaluations;
  const RunResult after = refine_result(problem, before, settings, 7);
  EXPECT_EQ(after.evaluations, before.evaluations + after.refinement.evaluations);
  EXPECT_EQ(record->evaluations - counted, after.refinement.evaluations);
  EXPECT_LE(after.refinement.evaluations, 10u * 200u);
  const auto front_of = [](const RunResult& r) {
    ObjectiveMatrix front(0, 2);
    for (const std::size_t i : non_dominated_indices(r.objectives)) {
      front.conservativeResize(front.rows() + 1, 2);
      front.row(front.rows() - 1) = r.objectives.row(static_cast<Eigen::Index>(i));
    }
    return front;
  };
  EXPECT_LT(igd(front_of(after), truth), igd(front_of(before), truth));
}

TEST(Refinement, EveryAlgorithmStaysInsideTheBounds) {
  for (const std::string name : {"bobyqa", "sbplx", "neldermead", "cobyla", "LN_PRAXIS",
                                 "LN_NEWUOA", "LD_MMA", "LD_LBFGS"}) {
    auto record = std::make_shared<Record>();
    const Problem problem = InstrumentedZdt1(record, 6);
    const RunResult before = short_zdt1_run(problem);
    record->evaluations = 0;
    RefinementSettings settings = quick(name);
    settings.step = 0.5;  // big steps push against the bounds
    const RunResult after = refine_result(problem, before, settings, 3);
    EXPECT_FALSE(record->out_of_bounds) << name;
    EXPECT_EQ(record->evaluations, after.refinement.evaluations) << name;
    EXPECT_LE(after.refinement.evaluations, 4u * 80u) << name;
    for (const Vector& genome : after.genomes) {
      EXPECT_TRUE((genome.array() >= 0.0).all() && (genome.array() <= 1.0).all()) << name;
    }
  }
}

TEST(Refinement, AnExceptionInsideNloptComesOutWithItsOwnMessage) {
  auto record = std::make_shared<Record>();
  const Problem problem = InstrumentedZdt1(record, 6);
  const RunResult before = short_zdt1_run(problem);
  for (const std::string name : {"bobyqa", "LD_MMA"}) {
    record->evaluations = 0;
    record->throw_at = 100;  // inside the second member's optimisation
    try {
      refine_result(problem, before, quick(name), 3);
      FAIL() << "no exception from " << name;
    } catch (const std::domain_error& error) {
      EXPECT_STREQ(error.what(), "simulator crashed at evaluation 100");
    }
    EXPECT_EQ(record->evaluations, 100u) << "NLopt was not stopped (" << name << ")";
  }
}

TEST(Refinement, NanEndsThatMemberKeepsItAndIsCounted) {
  auto record = std::make_shared<Record>();
  const Problem problem = InstrumentedZdt1(record, 6);
  const RunResult before = short_zdt1_run(problem);
  record->evaluations = 0;
  record->nan_at = 1;  // the first member's first candidate
  const RefinementRound round =
      refine_members(quick(), {problem, before.genomes, before.objectives, before.behaviours,
                               nullptr, 50, 1.0, 3, std::nullopt});
  EXPECT_EQ(round.report.nonfinite, 1u);
  EXPECT_EQ(round.report.members, 4u);
  const std::vector<std::size_t> chosen = refinement_members(before.objectives, 4);
  for (const RefinedPoint& point : round.points)
    EXPECT_NE(point.origin, chosen[0]);
  EXPECT_EQ(round.report.evaluations, record->evaluations);

  // Inside a run: evaluation 20 + 5 * 20 + 1 is the first of the first refinement round.
  auto in_run = std::make_shared<Record>();
  in_run->nan_at = 121;
  const Problem counted = InstrumentedZdt1(in_run, 6);
  Nsga2Settings settings{.population = 20};
  settings.refinement = quick();
  settings.refinement->every = 5;
  IdentityShaper shaper;
  ObserverLog log;
  std::vector<std::size_t> nonfinite;
  const RunResult result = Nsga2(settings).run(
      counted, shaper, zdt_limits(12), 5,
      [&](const GenerationStats& stats) { nonfinite.push_back(stats.refinement_nonfinite); });
  EXPECT_EQ(result.generations, 12u);
  EXPECT_EQ(result.refinement.nonfinite, 1u);
  EXPECT_EQ(nonfinite[4], 0u);
  EXPECT_EQ(nonfinite[5], 1u);
  EXPECT_EQ(nonfinite.back(), 1u);
  EXPECT_TRUE(result.objectives.allFinite());
}

TEST(Refinement, SameSeedSameRefinedFront) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1, 6);
  const RunResult before = short_zdt1_run(problem);
  for (const std::string name : {"bobyqa", "LN_PRAXIS"}) {  // PRAXIS draws random numbers
    const RunResult a = refine_result(problem, before, quick(name), 11);
    const RunResult b = refine_result(problem, before, quick(name), 11);
    EXPECT_TRUE(identical(a, b)) << name;
    EXPECT_FALSE(identical(a, before)) << name;
  }
}

TEST(Refinement, MemeticRunsCountEveryEvaluationAndRepeat) {
  for (const bool spea2 : {false, true}) {
    auto record = std::make_shared<Record>();
    const Problem problem = InstrumentedZdt1(record, 6);
    RefinementSettings refinement = quick();
    refinement.every = 3;
    RunLimits limits = zdt_limits(0);
    limits.evaluations = 1500;
    IdentityShaper shaper;
    ObserverLog first, second;
    std::unique_ptr<Algorithm> algorithm;
    if (spea2) {
      algorithm =
          std::make_unique<Spea2>(Spea2Settings{.population = 20, .refinement = refinement});
    } else {
      algorithm =
          std::make_unique<Nsga2>(Nsga2Settings{.population = 20, .refinement = refinement});
    }
    const RunResult a = algorithm->run(problem, shaper, limits, 9, first.observer());
    EXPECT_EQ(a.evaluations, record->evaluations) << spea2;
    EXPECT_LE(a.evaluations, 1500u);
    EXPECT_GT(a.refinement.evaluations, 0u);
    EXPECT_EQ(first.rows.back().evaluations, a.evaluations);
    // Rounds at generations 3, 6, ...: each uses at most members * budget.
    EXPECT_LE(a.refinement.evaluations, a.generations / 3 * 4 * 80);
    const RunResult b = algorithm->run(problem, shaper, limits, 9, second.observer());
    EXPECT_TRUE(identical(a, b)) << spea2;
    EXPECT_EQ(first.rows, second.rows);
  }
}

TEST(Refinement, BudgetCapIsExact) {
  auto record = std::make_shared<Record>();
  const Problem problem = InstrumentedZdt1(record, 6);
  const RunResult before = short_zdt1_run(problem);
  for (const std::string name : {"bobyqa", "LD_MMA"}) {
    record->evaluations = 0;
    const RunResult after = refine_result(problem, before, quick(name), 3, nullptr, 150);
    EXPECT_LE(after.refinement.evaluations, 150u) << name;
    EXPECT_EQ(after.refinement.evaluations, record->evaluations) << name;
    EXPECT_EQ(after.evaluations, before.evaluations + record->evaluations) << name;
  }
}

TEST(Refinement, ShapedObjectivesAreShapedAsTheMembersReplacement) {
  const Problem problem = ZdtProblem(ZdtFunction::zdt1, 6);
  const RunResult before = short_zdt1_run(problem);
  auto calls = std::make_shared<std::size_t>(0);
  const DoublingShaper shaper(calls);
  RefinementSettings shaped = quick();
  shaped.objectives = RefinementObjectives::shaped;
  EXPECT_THAT([&] { refine_result(problem, before, shaped, 3); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("needs a shaper")));
  const RunResult on_shaped = refine_result(problem, before, shaped, 3, &shaper);
  const RunResult on_raw = refine_result(problem, before, quick(), 3);
  EXPECT_TRUE(identical(on_shaped, on_raw));
  // One shaping of the population, then one per candidate.
  EXPECT_EQ(*calls, 1 + on_shaped.refinement.evaluations);
}

TEST(Refinement, NonFiniteShapedObjectivesOfThePopulationAreRefused) {
  // Refining a final front scalarises the population's shaped objectives (generation 50 of the
  // run); an infinite one would give NaN crowding distances.
  const Problem problem = ZdtProblem(ZdtFunction::zdt1, 6);
  const RunResult before = short_zdt1_run(problem);
  RefinementSettings shaped = quick();
  shaped.objectives = RefinementObjectives::shaped;
  const PoisonedShaper shaper(50, 3, 1, std::numeric_limits<double>::infinity());
  EXPECT_THAT([&] { refine_result(problem, before, shaped, 3, &shaper); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  "refinement: shaper 'poisoned': generation 50, individual 3, selection "
                  "objective 1 = inf; expected finite values"));
  // In a memetic run the round's population is checked the same way.
  Nsga2Settings memetic{.population = 10};
  memetic.refinement = shaped;
  memetic.refinement->every = 2;
  EXPECT_THAT(
      [&] {
        Nsga2(memetic).run(problem,
                           PoisonedShaper(2, 0, 0, -std::numeric_limits<double>::infinity()),
                           zdt_limits(3), 1);
      },
      ::testing::ThrowsMessage<InvalidArgument>(
          "refinement: shaper 'poisoned': generation 2, individual 0, selection objective 0 = "
          "-inf; expected finite values"));
}

}  // namespace
}  // namespace moshape
