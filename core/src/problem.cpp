#include <moshape/core/problem.hpp>

#include <cmath>

namespace moshape {

Problem::Problem(const Problem& other)
    : impl_(other.impl_ ? other.impl_->clone() : nullptr),
      name_(other.name_),
      bounds_(other.bounds_),
      senses_(other.senses_),
      objective_names_(other.objective_names_),
      thread_safe_(other.thread_safe_),
      batch_size_(other.batch_size_) {}

Problem& Problem::operator=(const Problem& other) {
  if (this != &other) *this = Problem(other);
  return *this;
}

void Problem::cache_and_validate() {
  name_ = impl_->name();
  bounds_ = impl_->bounds();
  senses_ = impl_->senses();
  objective_names_ = impl_->objective_names();
  thread_safe_ = impl_->thread_safe();
  batch_size_ = impl_->batch_size();
  const std::string who = "problem '" + name_ + "': ";
  if (bounds_.lower.size() == 0) throw InvalidArgument(who + "the decision vector is empty");
  if (bounds_.lower.size() != bounds_.upper.size()) {
    throw InvalidArgument(who + "lower bounds have " + std::to_string(bounds_.lower.size()) +
                          " entries but upper bounds " + std::to_string(bounds_.upper.size()));
  }
  for (Eigen::Index i = 0; i < bounds_.lower.size(); ++i) {
    const double lo = bounds_.lower[i];
    const double hi = bounds_.upper[i];
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) {
      throw InvalidArgument(who + "bounds of variable " + std::to_string(i) + " are [" +
                            std::to_string(lo) + ", " + std::to_string(hi) +
                            "]; expected finite values with lower <= upper");
    }
  }
  if (senses_.empty()) throw InvalidArgument(who + "declares no objectives");
  if (batch_size_ == 0) throw InvalidArgument(who + "batch_size() is 0; expected >= 1");
  if (objective_names_.size() != senses_.size()) {
    throw InvalidArgument(who + std::to_string(objective_names_.size()) + " objective names for " +
                          std::to_string(senses_.size()) + " objectives");
  }
}

void Problem::check_input(const Vector& x) const {
  if (x.size() != dimension()) {
    throw InvalidArgument("problem '" + name_ + "': decision vector has " +
                          std::to_string(x.size()) + " entries, expected " +
                          std::to_string(dimension()));
  }
}

void Problem::check_output(const Evaluation& result) const {
  if (static_cast<std::size_t>(result.objectives.size()) != senses_.size()) {
    throw InvalidArgument("problem '" + name_ + "': evaluate returned " +
                          std::to_string(result.objectives.size()) + " objectives, expected " +
                          std::to_string(senses_.size()));
  }
}

const detail::ProblemInterface& Problem::held() const {
  if (!impl_) {
    throw InvalidArgument(
        "an empty Problem (one that was moved from) was asked to evaluate or sample; expected "
        "a Problem holding a problem");
  }
  return *impl_;
}

Evaluation Problem::evaluate(const Vector& x) const {
  check_input(x);
  Evaluation result = held().evaluate(x);
  check_output(result);
  return result;
}

std::vector<Evaluation> Problem::evaluate_batch(std::span<const Vector> xs) const {
  for (const Vector& x : xs)
    check_input(x);
  std::vector<Evaluation> results = held().evaluate_batch(xs);
  if (results.size() != xs.size()) {
    throw InvalidArgument("problem '" + name_ + "': evaluate_batch returned " +
                          std::to_string(results.size()) + " evaluations for " +
                          std::to_string(xs.size()) + " genomes");
  }
  for (const Evaluation& result : results)
    check_output(result);
  return results;
}

Vector Problem::sample_initial(Engine& engine) const {
  Vector x = held().sample_initial(engine, bounds_);
  if (x.size() != dimension()) {
    throw InvalidArgument("problem '" + name_ + "': sample_initial returned " +
                          std::to_string(x.size()) + " entries, expected " +
                          std::to_string(dimension()));
  }
  if ((x.array() < bounds_.lower.array()).any() || (x.array() > bounds_.upper.array()).any()) {
    throw InvalidArgument("problem '" + name_ +
                          "': sample_initial returned a genome outside "
                          "the bounds");
  }
  return x;
}

namespace detail {
Vector sample_uniform_in_bounds(Engine& engine, const Bounds& bounds) {
  Vector x(bounds.lower.size());
  for (Eigen::Index i = 0; i < x.size(); ++i)
    x[i] = uniform(engine, bounds.lower[i], bounds.upper[i]);
  return x;
}
}  // namespace detail

}  // namespace moshape
