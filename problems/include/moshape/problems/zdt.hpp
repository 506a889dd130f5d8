#pragma once
/// \file
/// The ZDT test problems (Zitzler, Deb and Thiele 2000): two minimised objectives, a box of
/// decision variables, and an analytic Pareto front (reached when g = 1).

#include <cstddef>
#include <string>
#include <vector>

#include <moshape/core/problem.hpp>
#include <moshape/core/types.hpp>

namespace moshape {

/// Which ZDT problem (ZDT5 is binary-coded and not included).
enum class ZdtFunction { zdt1, zdt2, zdt3, zdt4, zdt6 };

std::string to_string(ZdtFunction function);  ///< "zdt1", ...

/// The standard number of decision variables: 30 for ZDT1-3, 10 for ZDT4 and ZDT6.
std::size_t zdt_standard_variables(ZdtFunction function);

/// One ZDT problem; satisfies moshape::ProblemType.
class ZdtProblem {
 public:
  /// `variables` = 0 means the standard count; otherwise at least 2 (throws InvalidArgument).
  explicit ZdtProblem(ZdtFunction function, std::size_t variables = 0);

  ZdtFunction function() const { return function_; }    ///< which ZDT problem
  std::size_t variables() const { return variables_; }  ///< decision variables

  std::string name() const;                                                  ///< "zdt1", ...
  std::vector<std::string> objective_names() const { return {"f1", "f2"}; }  ///< f1, f2
  std::vector<Sense> senses() const {
    return {Sense::minimise, Sense::minimise};
  }                       ///< both minimised
  Bounds bounds() const;  ///< [0,1]^n; ZDT4: x1 in [0,1], the others in [-5,5]
  /// Objectives, and the decision vector as the single behaviour row.
  Evaluation evaluate(const Vector& x) const;
  Vector objectives(const Vector& x) const;  ///< (f1, f2) of x alone

  /// `points` points (at least 2) of the true Pareto front, ordered by f1. For ZDT3 (whose
  /// front is disconnected) they are evenly picked from the non-dominated part of a dense sample
  /// of the g = 1 curve, so every returned point is non-dominated.
  ObjectiveMatrix pareto_front(std::size_t points) const;

  /// Reference point for hypervolume: nadir + 0.1 * (nadir - ideal) of the true front, so
  /// boundary points contribute. ZDT1, ZDT2, ZDT4: (1.1, 1.1).
  Vector reference_point() const;

 private:
  ZdtFunction function_;
  std::size_t variables_;
};

}  // namespace moshape
