#pragma once
/// \file
/// Local refinement of non-dominated members: an NLopt local optimiser minimises, from each
/// chosen member, a scalarised objective that keeps the member in its place on the front.
///
/// Scalarisation (augmented Chebyshev / achievement function, all objectives minimised). With
/// F the non-dominated members of the population, ideal z_i = min_F f_i, nadir n_i = max_F f_i,
/// range r_i = n_i - z_i (1 when zero) and the member a at normalised position
/// u_i = (f_i(a) - z_i) / r_i, the weights are w_i = 1 / max(u_i, 1e-4) and
///   s(f) = max_i w_i (f_i - z_i) / r_i  +  rho * sum_i w_i (f_i - z_i) / r_i.
/// s(a) = 1 + rho * sum_i w_i u_i; the level set through a has its corner on the ray from z
/// through a, so minimising s moves the member towards the front along that ray (its place),
/// and rho > 0 makes every minimiser Pareto optimal rather than weakly so.
///
/// Modes: after a run, on its final front (refine_result), or every `every` generations inside
/// NSGA-II / SPEA2 (Nsga2Settings::refinement, Spea2Settings::refinement). Every evaluation is
/// counted in the run's evaluation budget.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/core/problem.hpp>
#include <moshape/core/types.hpp>
#include <moshape/shaping/shaper.hpp>

namespace moshape {

/// Which objectives the scalarisation sees: the raw ones, or the shaper's selection objectives
/// (a candidate is shaped as the member's replacement in the population, see refine_members).
enum class RefinementObjectives { raw, shaped };
std::string to_string(RefinementObjectives objectives);  ///< "raw" or "shaped"
/// "raw" or "shaped"; throws InvalidArgument listing them otherwise.
RefinementObjectives refinement_objectives_from_string(const std::string& text);

/// One refinement variant: the NLopt algorithm, when and whom it refines, and its budget.
struct RefinementSettings {
  /// NLopt local algorithm: "bobyqa", "sbplx", "neldermead", "cobyla", or any NLopt LN_* / LD_*
  /// name (case-insensitive, e.g. "LN_PRAXIS", "LD_MMA"). LD_* use forward-difference
  /// gradients, each costing one evaluation per variable.
  std::string algorithm = "bobyqa";
  std::size_t every = 0;     ///< 0 = after the run on its final front; K >= 1 = every K generations
  std::size_t members = 10;  ///< >= 1: non-dominated members refined per round
  std::size_t budget = 200;  ///< >= 1: evaluations per member (NLopt maxeval)
  double rho = 1e-3;         ///< augmentation coefficient, finite, >= 0
  /// Initial step as a fraction of each variable's range, in (0, 0.5]. Small by default:
  /// BOBYQA moves a start coordinate closer than one step to a bound onto the bound (or one
  /// step away), which spoils members whose variables sit near a bound, as on ZDT/DTLZ.
  double step = 0.005;
  RefinementObjectives objectives = RefinementObjectives::raw;  ///< what is scalarised

  std::string validation_error() const;  ///< empty when valid
  void validate() const;                 ///< throws InvalidArgument(validation_error())
  /// Canonical spec with every parameter, e.g.
  /// "bobyqa:every=0,members=10,budget=200,rho=0.001,step=0.005,objectives=raw";
  /// parse_refinement_spec(to_spec()) gives equal settings.
  std::string to_spec() const;
};

/// Parses "algorithm" or "algorithm:key=value,...", keys every, members, budget, rho, step,
/// objectives; unspecified keys keep their defaults. Throws InvalidArgument for an unknown
/// algorithm (listing those that exist), an unknown parameter (listing the parameters), a bad
/// value or settings that fail validate().
RefinementSettings parse_refinement_spec(const std::string& spec);

/// Algorithm names accepted: the short names, then every NLopt LN_* / LD_* name usable alone.
std::vector<std::string> refinement_algorithm_names();
/// The keys parse_refinement_spec() accepts, in canonical order.
std::vector<std::string> refinement_parameter_names();

/// The augmented Chebyshev function of one member (formula at the top of this file).
struct Scalarisation {
  Vector ideal;                                       ///< z
  Vector range;                                       ///< r
  Vector weights;                                     ///< w
  double rho = 0.0;                                   ///< augmentation coefficient
  double operator()(const Vector& objectives) const;  ///< s(objectives)
};

/// Scalarisation of row `member` of `points`, with ideal and range from the non-dominated
/// rows of `points`.
Scalarisation member_scalarisation(const ObjectiveMatrix& points, Eigen::Index member, double rho);

/// Rows refined in one round: the non-dominated rows of `points`, the `count` with the largest
/// crowding distance (ties: lower row), ascending.
std::vector<std::size_t> refinement_members(const ObjectiveMatrix& points, std::size_t count);

/// One member's refined point: better scalarised value than the member, finite objectives.
struct RefinedPoint {
  std::size_t origin = 0;    ///< row of the member it started from
  Vector genome;             ///< the refined decision vector
  Vector raw;                ///< raw objectives, internal (minimised) sense
  SampleMatrix behaviour;    ///< its evaluation's behaviour samples
  double start_value = 0.0;  ///< s(member)
  double value = 0.0;        ///< s(refined point) < start_value
  Vector objectives;         ///< in the refinement's objectives (raw, or shaped as replacement)
};

/// What one refine_members() call found and spent.
struct RefinementRound {
  std::vector<RefinedPoint> points;  ///< improved members only, ascending origin
  RefinementReport report;           ///< evaluations used, members tried and improved
  ObjectiveMatrix objectives;  ///< the population's objectives the round scalarised (raw/shaped)
};

/// A population and what refinement may use on it.
struct RefinementRequest {
  const Problem& problem;                       ///< evaluates the candidates
  const std::vector<Vector>& genomes;           ///< one per member
  const ObjectiveMatrix& raw;                   ///< internal (minimised) sense
  const std::vector<SampleMatrix>& behaviours;  ///< one per member, for shaping
  /// Needed when objectives = shaped. Never called itself: every shaping (the population's and
  /// each candidate's) is done by a fresh clone, so a stateful rule (e.g. a novelty archive)
  /// gives a candidate the same selection objectives whatever was evaluated before it.
  const Shaper* shaper = nullptr;
  std::size_t generation = 0;  ///< passed to the shaper's view
  double progress = 1.0;       ///< passed to the shaper's view
  std::uint64_t seed = 0;      ///< seeds NLopt's RNG before each member's optimisation
  /// Evaluations this round may use in all; empty = no cap beyond members * budget.
  std::optional<std::size_t> max_evaluations = std::nullopt;
};

/// Refines the chosen members one after the other (serially, so nlopt::srand, which is global
/// state, is seeded right before each member's optimisation, in the calling thread).
/// A candidate is evaluated inside the bounds (NLopt's point is clamped into them). When a
/// candidate's objectives (or its scalarised value) are NaN or infinite, that member's
/// refinement ends, the member is kept unchanged and report.nonfinite counts it. An exception
/// from the problem or the shaper stops NLopt and is rethrown unchanged.
RefinementRound refine_members(const RefinementSettings& settings,
                               const RefinementRequest& request);

/// After-run mode: refines `result`'s non-dominated members (settings.every is ignored). Each
/// refined point that no member of `result` dominates (in the refinement's objectives) takes
/// its origin's place. The evaluations are added to result.evaluations and result.refinement.
/// With a budget, at most `max_evaluations` are used. `shaper` is needed for shaped objectives;
/// it is only cloned, never changed (pass the run's prototype). Shaped objectives of `result`
/// that are not finite are refused (InvalidArgument naming the shaper, generation, individual
/// and objective). An archive layout (RunResult::archive) is dropped: refined members may have
/// left their cells.
RunResult refine_result(const Problem& problem, RunResult result,
                        const RefinementSettings& settings, std::uint64_t seed,
                        const Shaper* shaper = nullptr,
                        std::optional<std::size_t> max_evaluations = std::nullopt);

}  // namespace moshape
