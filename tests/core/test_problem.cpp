#include <moshape/core/problem.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace moshape {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The minimum a user type must provide.
struct Minimal {
  Bounds bounds() const { return {Vector::Zero(2), Vector::Ones(2)}; }
  std::vector<Sense> senses() const { return {Sense::minimise, Sense::maximise}; }
  Evaluation evaluate(const Vector& x) const {
    Evaluation e;
    e.objectives = Vector(2);
    e.objectives << x[0], x[0] + x[1];
    e.behaviour = x.transpose();
    return e;
  }
};

struct Described : Minimal {
  std::string name() const { return "described"; }
  std::vector<std::string> objective_names() const { return {"cost", "reward"}; }
  bool thread_safe() const { return false; }
};

struct BadBounds : Minimal {
  Bounds bounds() const {
    Vector lower(2), upper(2);
    lower << 0, 2;
    upper << 1, 1;
    return {lower, upper};
  }
  std::string name() const { return "bad-bounds"; }
};

struct WrongObjectiveCount : Minimal {
  Evaluation evaluate(const Vector& x) const { return {Vector::Zero(3), x.transpose()}; }
};

// Evaluates several at once; `short_by` drops results to test the holder's check.
struct Batched : Minimal {
  std::size_t short_by = 0;
  std::size_t batch_size() const { return 3; }
  std::vector<Evaluation> evaluate_batch(std::span<const Vector> xs) const {
    std::vector<Evaluation> results;
    for (std::size_t i = 0; i + short_by < xs.size(); ++i) {
      Evaluation e = evaluate(xs[i]);
      e.objectives[0] += 100.0;  // tells the batch path from evaluate() in the test
      results.push_back(std::move(e));
    }
    return results;
  }
};

TEST(Problem, OptionalMethodsHaveDefaults) {
  const Problem problem = Minimal{};
  EXPECT_EQ(problem.name(), "unnamed problem");
  EXPECT_EQ(problem.objective_names(), (std::vector<std::string>{"f1", "f2"}));
  EXPECT_TRUE(problem.thread_safe());
  EXPECT_EQ(problem.dimension(), 2);
  EXPECT_EQ(problem.objective_count(), 2u);
}

TEST(Problem, WithoutABatchMethodABatchIsEvaluateInALoop) {
  const Problem problem = Minimal{};
  EXPECT_EQ(problem.batch_size(), 1u);
  const std::vector<Vector> xs = {Vector::Constant(2, 0.25), Vector::Constant(2, 0.5)};
  const std::vector<Evaluation> results = problem.evaluate_batch(xs);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[1].objectives, problem.evaluate(xs[1]).objectives);
}

TEST(Problem, TheBatchMethodIsUsedAndChecked) {
  const Problem problem = Batched{};
  EXPECT_EQ(problem.batch_size(), 3u);
  const std::vector<Vector> xs = {Vector::Constant(2, 0.25), Vector::Constant(2, 0.5)};
  EXPECT_DOUBLE_EQ(problem.evaluate_batch(xs)[1].objectives[0], 100.5);
  const std::vector<Vector> wrong = {Vector::Zero(2), Vector::Zero(3)};
  EXPECT_THAT([&] { problem.evaluate_batch(wrong); },
              ThrowsMessage<InvalidArgument>(HasSubstr("decision vector has 3 entries")));
  Batched lossy;
  lossy.short_by = 1;
  const Problem short_problem = lossy;
  EXPECT_THAT([&] { short_problem.evaluate_batch(xs); },
              ThrowsMessage<InvalidArgument>(
                  HasSubstr("evaluate_batch returned 1 evaluations for 2 genomes")));
}

TEST(Problem, OptionalMethodsAreUsedWhenPresent) {
  const Problem problem = Described{};
  EXPECT_EQ(problem.name(), "described");
  EXPECT_EQ(problem.objective_names()[1], "reward");
  EXPECT_FALSE(problem.thread_safe());
  ASSERT_NE(problem.extract<Described>(), nullptr);
  EXPECT_EQ(problem.extract<Minimal>(), nullptr);
}

TEST(Problem, EvaluatesAndCopiesByValue) {
  const Problem original = Minimal{};
  const Problem copy = original;  // NOLINT(performance-unnecessary-copy-initialization)
  Vector x(2);
  x << 0.25, 0.5;
  EXPECT_DOUBLE_EQ(copy.evaluate(x).objectives[1], 0.75);
  EXPECT_EQ(copy.evaluate(x).behaviour.cols(), 2);
}

TEST(Problem, InvalidBoundsAreRejectedAtConstruction) {
  EXPECT_THAT([] { Problem p = BadBounds{}; },
              ThrowsMessage<InvalidArgument>(HasSubstr(
                  "problem 'bad-bounds': bounds of variable 1 are [2.000000, 1.000000]")));
}

TEST(Problem, WrongDecisionVectorSizeIsRejected) {
  const Problem problem = Minimal{};
  EXPECT_THAT(
      [&] { problem.evaluate(Vector::Zero(3)); },
      ThrowsMessage<InvalidArgument>(HasSubstr("decision vector has 3 entries, expected 2")));
}

TEST(Problem, WrongObjectiveCountFromEvaluateIsRejected) {
  const Problem problem = WrongObjectiveCount{};
  EXPECT_THAT(
      [&] { problem.evaluate(Vector::Zero(2)); },
      ThrowsMessage<InvalidArgument>(HasSubstr("evaluate returned 3 objectives, expected 2")));
}

TEST(Senses, ConvertToAndFromText) {
  EXPECT_EQ(sense_from_string("max"), Sense::maximise);
  EXPECT_EQ(sense_from_string("minimize"), Sense::minimise);
  EXPECT_EQ(to_string(Sense::maximise), "maximise");
  EXPECT_THAT([] { sense_from_string("up"); },
              ThrowsMessage<InvalidArgument>(HasSubstr("'up' is not one of: minimise, maximise")));
}

TEST(Senses, FlipNegatesOnlyMaximisedColumns) {
  ObjectiveMatrix values(1, 2);
  values << 1.0, 2.0;
  flip_to_minimisation(values, {Sense::minimise, Sense::maximise});
  EXPECT_EQ(values(0, 0), 1.0);
  EXPECT_EQ(values(0, 1), -2.0);
}

}  // namespace
}  // namespace moshape

namespace moshape {
namespace {

struct WithSampler : Minimal {
  Vector sample_initial(Engine&) const { return Vector::Constant(2, 0.25); }
};
struct SamplerOutOfBounds : Minimal {
  Vector sample_initial(Engine&) const { return Vector::Constant(2, 7.0); }
  std::string name() const { return "wild"; }
};

TEST(ProblemSampling, DefaultIsUniformInTheBoundsAndReproducible) {
  const Problem problem = Minimal{};
  Engine a = make_engine(3);
  Engine b = make_engine(3);
  for (int i = 0; i < 100; ++i) {
    const Vector x = problem.sample_initial(a);
    ASSERT_TRUE((x.array() >= 0.0).all() && (x.array() < 1.0).all());
    EXPECT_EQ(x, problem.sample_initial(b));
  }
}

TEST(ProblemSampling, TheProblemsOwnSamplerIsUsedAndChecked) {
  Engine engine = make_engine(1);
  EXPECT_EQ(Problem(WithSampler{}).sample_initial(engine), Vector::Constant(2, 0.25));
  EXPECT_THAT([&] { Problem(SamplerOutOfBounds{}).sample_initial(engine); },
              ThrowsMessage<InvalidArgument>(HasSubstr(
                  "problem 'wild': sample_initial returned a genome outside the bounds")));
}

}  // namespace
}  // namespace moshape

namespace moshape {
namespace {

struct Tiny {
  Bounds bounds() const { return {Vector::Zero(1), Vector::Ones(1)}; }
  std::vector<Sense> senses() const { return {Sense::minimise}; }
  Evaluation evaluate(const Vector& x) const { return {x, x.transpose()}; }
};

TEST(ProblemMovedFrom, IsEmptyCopiesAsEmptyAndRefusesToEvaluate) {
  Problem problem = Tiny{};
  Problem taken = std::move(problem);
  EXPECT_FALSE(taken.empty());
  EXPECT_TRUE(problem.empty());  // NOLINT(bugprone-use-after-move): the documented state
  const Problem copy = problem;  // NOLINT(bugprone-use-after-move)
  EXPECT_TRUE(copy.empty());
  EXPECT_THAT([&] { copy.evaluate(Vector::Zero(copy.dimension())); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("an empty Problem (one that was moved from)")));
  Engine engine = make_engine(1);
  EXPECT_THROW(copy.sample_initial(engine), InvalidArgument);
  problem = taken;
  EXPECT_EQ(problem.evaluate(Vector::Constant(1, 0.5)).objectives(0), 0.5);
}

}  // namespace
}  // namespace moshape
