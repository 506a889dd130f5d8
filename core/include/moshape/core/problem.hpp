#pragma once
/// \file
/// The Problem concept and its type-erased holder.
///
/// A user problem is any copyable type with
/// \code
///   Bounds bounds() const;                          // box of the decision vector
///   std::vector<Sense> senses() const;              // one entry per objective
///   Evaluation evaluate(const Vector& x) const;     // objectives in the problem's own sense
/// and optionally
///   std::string name() const;                       // default: "unnamed problem"
///   std::vector<std::string> objective_names() const;  // default: f1, f2, ...
///   bool thread_safe() const;                       // default: true
///   Vector sample_initial(Engine& engine) const;    // default: uniform in the bounds
///   std::vector<Evaluation> evaluate_batch(std::span<const Vector> xs) const;
///   std::size_t batch_size() const;                 // genomes evaluate_batch prefers at once
/// \endcode
/// A problem that evaluates several genomes faster together (the rover domain runs episodes side
/// by side in vector lanes) provides the last two; each result must equal what evaluate() gives
/// for that genome alone. Without them, a batch is evaluate() in a loop and batch_size() is 1.
/// Problem checks the shapes at construction and at every evaluate() call, so a faulty user type
/// fails early with a message naming it.

#include <concepts>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <moshape/core/errors.hpp>
#include <moshape/core/random.hpp>
#include <moshape/core/types.hpp>

namespace moshape {

/// The box of a problem's decision vectors.
struct Bounds {
  Vector lower;  ///< one entry per variable
  Vector upper;  ///< one entry per variable, >= lower
};

/// What one evaluation returns: objectives in the problem's own sense, and behaviour samples
/// (rows = samples) for shaping rules. Synthetic problems use one row; a rover policy T rows.
struct Evaluation {
  Vector objectives;       ///< one entry per objective
  SampleMatrix behaviour;  ///< rows = samples, for entropy and novelty rules
};

template <class T>
concept ProblemType = std::copy_constructible<T> && requires(const T& p, const Vector& x) {
  { p.bounds() } -> std::convertible_to<Bounds>;
  { p.senses() } -> std::convertible_to<std::vector<Sense>>;
  { p.evaluate(x) } -> std::convertible_to<Evaluation>;
};

namespace detail {
template <class T>
concept HasName = requires(const T& p) {
  { p.name() } -> std::convertible_to<std::string>;
};
template <class T>
concept HasObjectiveNames = requires(const T& p) {
  { p.objective_names() } -> std::convertible_to<std::vector<std::string>>;
};
template <class T>
concept HasInitialSampler = requires(const T& p, Engine& engine) {
  { p.sample_initial(engine) } -> std::convertible_to<Vector>;
};
template <class T>
concept HasThreadSafety = requires(const T& p) {
  { p.thread_safe() } -> std::convertible_to<bool>;
};
template <class T>
concept HasBatchEvaluation = requires(const T& p, std::span<const Vector> xs) {
  { p.evaluate_batch(xs) } -> std::convertible_to<std::vector<Evaluation>>;
  { p.batch_size() } -> std::convertible_to<std::size_t>;
};

struct ProblemInterface {
  virtual ~ProblemInterface() = default;
  virtual std::unique_ptr<ProblemInterface> clone() const = 0;
  virtual Bounds bounds() const = 0;
  virtual std::vector<Sense> senses() const = 0;
  virtual Evaluation evaluate(const Vector& x) const = 0;
  virtual std::vector<Evaluation> evaluate_batch(std::span<const Vector> xs) const = 0;
  virtual std::size_t batch_size() const = 0;
  virtual std::string name() const = 0;
  virtual std::vector<std::string> objective_names() const = 0;
  virtual bool thread_safe() const = 0;
  virtual Vector sample_initial(Engine& engine, const Bounds& bounds) const = 0;
};

// Uniform in the box: the initial genome of a problem that does not say otherwise.
Vector sample_uniform_in_bounds(Engine& engine, const Bounds& bounds);

template <ProblemType T>
struct ProblemModel final : ProblemInterface {
  explicit ProblemModel(T value) : problem(std::move(value)) {}
  std::unique_ptr<ProblemInterface> clone() const override {
    return std::make_unique<ProblemModel>(problem);
  }
  Bounds bounds() const override { return problem.bounds(); }
  std::vector<Sense> senses() const override { return problem.senses(); }
  Evaluation evaluate(const Vector& x) const override { return problem.evaluate(x); }
  std::vector<Evaluation> evaluate_batch(std::span<const Vector> xs) const override {
    if constexpr (HasBatchEvaluation<T>) {
      return problem.evaluate_batch(xs);
    } else {
      std::vector<Evaluation> results;
      results.reserve(xs.size());
      for (const Vector& x : xs)
        results.push_back(problem.evaluate(x));
      return results;
    }
  }
  std::size_t batch_size() const override {
    if constexpr (HasBatchEvaluation<T>) {
      return problem.batch_size();
    } else {
      return 1;
    }
  }
  std::string name() const override {
    if constexpr (HasName<T>) {
      return problem.name();
    } else {
      return "unnamed problem";
    }
  }
  std::vector<std::string> objective_names() const override {
    if constexpr (HasObjectiveNames<T>) {
      return problem.objective_names();
    } else {
      std::vector<std::string> names;
      for (std::size_t i = 1; i <= problem.senses().size(); ++i)
        names.push_back("f" + std::to_string(i));
      return names;
    }
  }
  bool thread_safe() const override {
    if constexpr (HasThreadSafety<T>) {
      return problem.thread_safe();
    } else {
      return true;
    }
  }
  Vector sample_initial(Engine& engine, const Bounds& bounds) const override {
    if constexpr (HasInitialSampler<T>) {
      return problem.sample_initial(engine);
    } else {
      return sample_uniform_in_bounds(engine, bounds);
    }
  }
  T problem;
};
}  // namespace detail

/// Value-semantic holder of any ProblemType. Caches the shape facts checked at construction.
class Problem {
 public:
  /// Wraps a copy of `problem` and checks its shapes; throws InvalidArgument naming the problem.
  // "Not a Problem" is checked first: checking ProblemType<Problem> would ask whether Problem is
  // copy constructible, which considers this constructor again (clang stops the recursion with
  // an error; the conjunction short-circuits before it).
  template <class T>
  requires(!std::same_as<std::remove_cvref_t<T>, Problem> && ProblemType<T>)
      Problem(T problem)  // NOLINT(google-explicit-constructor): implicit like pagmo::problem
      : impl_(std::make_unique<detail::ProblemModel<T>>(std::move(problem))) {
    cache_and_validate();
  }
  Problem(const Problem& other);             ///< copies the held problem
  Problem& operator=(const Problem& other);  ///< copies the held problem
  /// Leaves the source empty: it may be copied (giving another empty one), assigned to or
  /// destroyed; evaluating or sampling it throws InvalidArgument.
  Problem(Problem&&) noexcept = default;
  Problem& operator=(Problem&&) noexcept = default;  ///< leaves the source empty (see above)
  bool empty() const { return impl_ == nullptr; }    ///< a moved-from Problem
  ~Problem() = default;

  const std::string& name() const { return name_; }  ///< the problem's or "unnamed problem"
  const Bounds& bounds() const { return bounds_; }   ///< checked: same sizes, lower <= upper
  Eigen::Index dimension() const { return bounds_.lower.size(); }  ///< decision variables
  const std::vector<Sense>& senses() const { return senses_; }     ///< one per objective
  std::size_t objective_count() const { return senses_.size(); }   ///< senses().size()
  /// The problem's or f1, f2, ...
  const std::vector<std::string>& objective_names() const { return objective_names_; }
  bool thread_safe() const { return thread_safe_; }  ///< may evaluate() run concurrently?
  /// Genomes evaluate_batch() works on best at once (>= 1).
  std::size_t batch_size() const { return batch_size_; }

  /// Evaluates x (checked against the dimension) and checks the returned shapes.
  Evaluation evaluate(const Vector& x) const;
  /// Evaluates every x as evaluate() would, through the problem's batch path when it has one.
  std::vector<Evaluation> evaluate_batch(std::span<const Vector> xs) const;

  /// A genome for an initial population: the problem's own sampler (e.g. a policy network's
  /// initialisation) or uniform in the bounds; checked against the dimension and the bounds.
  Vector sample_initial(Engine& engine) const;

  /// The held object when it is of type T, else nullptr.
  template <class T>
  const T* extract() const {
    auto* model = dynamic_cast<const detail::ProblemModel<T>*>(impl_.get());
    return model ? &model->problem : nullptr;
  }

 private:
  void cache_and_validate();
  const detail::ProblemInterface& held() const;  // throws InvalidArgument when empty
  void check_input(const Vector& x) const;
  void check_output(const Evaluation& result) const;

  std::unique_ptr<detail::ProblemInterface> impl_;
  std::string name_;
  Bounds bounds_;
  std::vector<Sense> senses_;
  std::vector<std::string> objective_names_;
  bool thread_safe_ = true;
  std::size_t batch_size_ = 1;
};

}  // namespace moshape
