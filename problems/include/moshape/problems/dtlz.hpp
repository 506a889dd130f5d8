#pragma once
/// \file
/// The DTLZ test problems (Deb, Thiele, Laumanns and Zitzler 2005) for any number M >= 2 of
/// minimised objectives. n = M + k - 1 decision variables in [0,1], with the standard
/// k = 5 (DTLZ1), 10 (DTLZ2-6), 20 (DTLZ7).

#include <cstddef>
#include <string>
#include <vector>

#include <moshape/core/problem.hpp>
#include <moshape/core/types.hpp>

namespace moshape {

/// The standard variable count M + k - 1 of DTLZ`number` (1..7) with `objectives` objectives.
std::size_t dtlz_standard_variables(int number, std::size_t objectives);

/// One DTLZ problem; satisfies moshape::ProblemType.
class DtlzProblem {
 public:
  /// number in 1..7, objectives >= 2, variables = 0 for the standard count, else >= objectives.
  /// Throws InvalidArgument naming the rule broken.
  DtlzProblem(int number, std::size_t objectives = 3, std::size_t variables = 0);

  int number() const { return number_; }                       ///< 1..7
  std::size_t objective_count() const { return objectives_; }  ///< M
  std::size_t variables() const { return variables_; }         ///< n

  std::string name() const;                          ///< "dtlz2", ...
  std::vector<std::string> objective_names() const;  ///< f1 .. fM
  std::vector<Sense> senses() const;                 ///< all minimise
  Bounds bounds() const;                             ///< [0,1]^n
  /// Objectives, and the decision vector as the single behaviour row.
  Evaluation evaluate(const Vector& x) const;
  Vector objectives(const Vector& x) const;  ///< f1 .. fM of x alone

  /// About `points` points of the true Pareto front:
  ///  DTLZ1     the Das-Dennis lattice on the simplex sum(f) = 0.5,
  ///  DTLZ2-4   the same lattice projected onto the unit sphere,
  ///  DTLZ5-6   `points` points along the degenerate curve,
  ///  DTLZ7     a grid over the non-dominated part of the first M-1 coordinates (disconnected).
  /// The lattice uses the largest number of divisions that gives at most `points` points (for
  /// M = 2 exactly `points`); a DTLZ7 grid has floor(points^(1/(M-1))) values per axis.
  ObjectiveMatrix pareto_front(std::size_t points) const;

  /// Reference point for hypervolume: nadir + 0.1 * (nadir - ideal) of the true front
  /// (DTLZ1: 0.55 per objective; DTLZ2-4: 1.1; DTLZ5-7 from the front's extremes).
  Vector reference_point() const;

 private:
  int number_;
  std::size_t objectives_;
  std::size_t variables_;
};

}  // namespace moshape
