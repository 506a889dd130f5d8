#pragma once
/// \file
/// moshape problems inside pagmo2: PagmoProblem is a pagmo2 user-defined problem (UDP) holding
/// any moshape Problem (a registered problem, a rover scenario) and, optionally, a shaping rule
/// applied to each individual, so pagmo's algorithms see shaped fitness while moshape's
/// indicators keep the raw values (raw_fitness). pagmo2 populations should start from the
/// problem's own sample_initial (make_population): a rover genome lives in a ±1e6 box, where
/// pagmo's uniform initialisation would make every comparison meaningless. This component
/// (`moshape::pagmo`) is the only part of moshape, with the benchmarks, that links pagmo2.

#include <concepts>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include <moshape/core/problem.hpp>
#include <moshape/shaping/shaper.hpp>

namespace moshape {

/// A moshape Problem as a pagmo2 UDP: fitness minimised (maximised objectives negated), the
/// bounds, the objective count (plus the columns a shaping rule adds), batch_fitness through
/// the problem's evaluate_batch, thread safety `constant` for a thread-safe problem, else
/// `none`. Copies share the problem and the rule's prototype; each call shapes with a clone.
class PagmoProblem {
 public:
  /// An empty problem (pagmo2 needs UDPs to be default-constructible): fitness() refuses.
  PagmoProblem() = default;
  /// `problem` alone, or shaped by `shaping`, a rule that needs neither the whole population
  /// nor the run's progress (ShaperScope); any other rule is refused by name (InvalidArgument):
  /// pagmo2 evaluates one individual at a time and a problem does not know the run.
  /// (A template taking exactly a Problem: a constructor from any Problem would make pagmo2's
  /// copy checks try to convert a PagmoProblem into a Problem.)
  template <class P>
  requires std::same_as<std::remove_cvref_t<P>, Problem>
  explicit PagmoProblem(P&& problem, std::shared_ptr<const Shaper> shaping = nullptr) {
    init(std::forward<P>(problem), std::move(shaping));
  }

  /// The (shaped) objectives of `x`, minimised. Throws InvalidArgument for a wrong size.
  pagmo::vector_double fitness(const pagmo::vector_double& x) const;
  /// fitness() of every decision vector in `xs` (concatenated), through evaluate_batch.
  pagmo::vector_double batch_fitness(const pagmo::vector_double& xs) const;
  bool has_batch_fitness() const { return true; }  ///< batch_fitness is always offered
  /// The problem's bounds.
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const;
  /// The problem's objectives plus the shaping rule's extra columns (entropy-objective: 1).
  pagmo::vector_double::size_type get_nobj() const { return objectives_; }
  std::string get_name() const;        ///< "moshape <problem>" (and the rule's spec)
  std::string get_extra_info() const;  ///< the senses and the shaping rule
  /// `constant` when the problem is thread-safe (each call shapes with its own clone).
  pagmo::thread_safety get_thread_safety() const;

  /// The raw objectives of `x` in the internal, minimised sense, unshaped: what hypervolume and
  /// moshape's other indicators measure.
  pagmo::vector_double raw_fitness(const pagmo::vector_double& x) const;
  const Problem& problem() const;                           ///< throws Error when empty
  const Shaper* shaping() const { return shaping_.get(); }  ///< null when unshaped

 private:
  void init(Problem problem, std::shared_ptr<const Shaper> shaping);
  pagmo::vector_double shaped(const std::vector<Evaluation>& evaluations) const;

  std::shared_ptr<const Problem> problem_;
  std::shared_ptr<const Shaper> shaping_;
  pagmo::vector_double::size_type objectives_ = 0;
};

/// A pagmo2 population of `size` individuals on `problem` (a pagmo::problem holding a
/// PagmoProblem), each drawn by the moshape problem's sample_initial from an engine seeded by
/// `seed` (make_engine(seed)), evaluated through pagmo (counted in its fevals). The
/// population's own seed (for algorithms that draw from it) is `seed` too.
pagmo::population make_population(const pagmo::problem& problem, std::size_t size,
                                  std::uint64_t seed);

}  // namespace moshape
