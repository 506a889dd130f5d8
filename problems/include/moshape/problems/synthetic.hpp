#pragma once
/// \file
/// Name-based access to the synthetic problems (ZDT, DTLZ): the factory the CLI and study specs
/// use, and the true front / reference point of a type-erased synthetic Problem.

#include <cstddef>
#include <string>
#include <vector>

#include <moshape/core/metrics.hpp>
#include <moshape/core/problem.hpp>
#include <moshape/core/types.hpp>

namespace moshape {

/// The sizes of a synthetic problem.
struct SyntheticOptions {
  std::size_t objectives = 0;  ///< 0 = standard (2 for ZDT, 3 for DTLZ); ZDT accepts only 2
  std::size_t variables = 0;   ///< 0 = the problem's standard count
};

/// "zdt1", "zdt2", "zdt3", "zdt4", "zdt6", "dtlz1", ..., "dtlz7".
std::vector<std::string> synthetic_problem_names();

/// The problem called `name` (case-insensitive). Throws InvalidArgument for an unknown name
/// (the message lists the names that exist) or options the problem does not accept.
Problem make_synthetic_problem(const std::string& name, const SyntheticOptions& options = {});

/// True when `problem` holds a ZdtProblem or a DtlzProblem.
bool is_synthetic(const Problem& problem);

/// About `points` points of the true front of a synthetic problem (ZdtProblem::pareto_front,
/// DtlzProblem::pareto_front). Throws InvalidArgument when `problem` is not synthetic.
ObjectiveMatrix synthetic_pareto_front(const Problem& problem, std::size_t points);
/// How many points the true-front sample behind a synthetic problem's IGD, IGD+ and additive
/// epsilon metrics asks for (synthetic_pareto_front: ZDT exactly this many; DTLZ's lattice the
/// largest with at most this many, e.g. 990 for three objectives).
inline constexpr std::size_t true_front_sample_points = 1000;

/// The sample of the true front those metrics measure against:
/// synthetic_pareto_front(problem, true_front_sample_points). problems/fronts/ holds it for
/// each problem's standard sizes (see problems/fronts/README.md).
ObjectiveMatrix true_front_sample(const Problem& problem);

/// IGD, IGD+ and additive epsilon of a population's non-dominated members against
/// true_front_sample (all lower is better): the metrics the synthetic problems declare.
std::vector<ObjectiveMetric> true_front_metrics(const Problem& problem);

/// The default hypervolume reference point of a synthetic problem (reference_point() of
/// ZdtProblem / DtlzProblem). Throws InvalidArgument when `problem` is not synthetic.
Vector synthetic_reference_point(const Problem& problem);

}  // namespace moshape
