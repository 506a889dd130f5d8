// Refinement of non-dominated members by NLopt on an augmented Chebyshev function (the formula
// is in refinement.hpp).
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <new>
#include <nlopt.hpp>
#include <numeric>
#include <stdexcept>

#include <moshape/algorithms/refinement.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/random.hpp>

#include "refinement_detail.hpp"
#include "run_support.hpp"

namespace moshape {
namespace {

// Lower bound of a normalised coordinate in the weights, so a boundary member (u_i = 0) gets
// a large finite weight that pins that objective instead of dividing by zero.
constexpr double weight_floor = 1e-4;

// Ideal point and range of the non-dominated rows of `points`.
struct FrontExtent {
  Vector ideal;
  Vector range;
};

FrontExtent front_extent(const ObjectiveMatrix& points) {
  const std::vector<std::size_t> front = non_dominated_indices(points);
  const Eigen::Index m = points.cols();
  FrontExtent extent{Vector::Constant(m, std::numeric_limits<double>::infinity()),
                     Vector::Constant(m, -std::numeric_limits<double>::infinity())};
  Vector nadir = extent.range;
  for (const std::size_t i : front) {
    const auto row = points.row(static_cast<Eigen::Index>(i)).transpose();
    extent.ideal = extent.ideal.cwiseMin(row);
    nadir = nadir.cwiseMax(row);
  }
  extent.range = nadir - extent.ideal;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (!(extent.range[i] > 0.0)) extent.range[i] = 1.0;  // no extent: leave the scale alone
  }
  return extent;
}

Scalarisation scalarisation_from(const FrontExtent& extent, const Vector& member, double rho) {
  Scalarisation s{extent.ideal, extent.range, Vector(member.size()), rho};
  for (Eigen::Index i = 0; i < member.size(); ++i) {
    const double u = (member[i] - extent.ideal[i]) / extent.range[i];
    s.weights[i] = 1.0 / std::max(u, weight_floor);
  }
  return s;
}

Vector to_minimisation(Vector objectives, const std::vector<Sense>& senses) {
  for (Eigen::Index i = 0; i < objectives.size(); ++i) {
    if (senses[static_cast<std::size_t>(i)] == Sense::maximise) objectives[i] = -objectives[i];
  }
  return objectives;
}

// Selection objectives of `raw` under a fresh clone of `shaper` (see RefinementRequest).
ObjectiveMatrix shape_with(const Shaper& shaper, const ObjectiveMatrix& raw,
                           const std::vector<SampleMatrix>& behaviours,
                           const std::vector<Sense>& senses, std::size_t generation,
                           double progress) {
  const PopulationView view{raw, behaviours, senses, generation, progress};
  ObjectiveMatrix shaped = shaper.clone()->shape(view);
  if (shaped.rows() != raw.rows() || shaped.cols() < raw.cols()) {
    throw InvalidArgument("refinement: shaper '" + shaper.spec() + "' returned a " +
                          std::to_string(shaped.rows()) + " x " + std::to_string(shaped.cols()) +
                          " matrix for " + std::to_string(raw.rows()) + " x " +
                          std::to_string(raw.cols()) + " raw objectives");
  }
  return shaped;
}

// One member's optimisation: NLopt's callback state. Every candidate NLopt asks for is clamped
// into the bounds, evaluated, counted and remembered if best so far.
class MemberSearch {
 public:
  MemberSearch(const RefinementRequest& request, const RefinementSettings& settings,
               std::size_t member, Scalarisation scalarisation, std::size_t budget)
      : request_(request),
        settings_(settings),
        member_(static_cast<Eigen::Index>(member)),
        scalarisation_(std::move(scalarisation)),
        budget_(budget) {
    if (settings.objectives == RefinementObjectives::shaped) {
      raw_work_ = request.raw;
      behaviours_work_ = request.behaviours;
    }
  }

  static double callback(unsigned n, const double* x, double* gradient, void* data) {
    auto& search = *static_cast<MemberSearch*>(data);
    // Nothing may leave this function: NLopt's C++ wrapper would turn it into a bare
    // "nlopt failure". The exception is kept and rethrown after optimize() returns.
    try {
      return search.value_and_gradient(n, x, gradient);
    } catch (...) {
      search.error_ = std::current_exception();
      search.stop();
      return std::numeric_limits<double>::max();
    }
  }

  void set_optimiser(nlopt::opt* optimiser) { optimiser_ = optimiser; }
  std::size_t used() const { return used_; }
  bool nonfinite() const { return nonfinite_; }
  const std::exception_ptr& error() const { return error_; }
  const std::optional<RefinedPoint>& best() const { return best_; }

 private:
  void stop() {
    stopped_ = true;
    if (optimiser_ != nullptr) optimiser_->force_stop();
  }

  double fallback() const { return best_ ? best_->value : std::numeric_limits<double>::max(); }

  double value_and_gradient(unsigned n, const double* x, double* gradient) {
    Vector genome = Eigen::Map<const Vector>(x, static_cast<Eigen::Index>(n));
    const Bounds& bounds = request_.problem.bounds();
    genome = genome.cwiseMax(bounds.lower).cwiseMin(bounds.upper);
    if (stopped_ || used_ >= budget_) {
      stop();
      return fallback();
    }
    const double value = evaluate(genome);
    if (gradient == nullptr || stopped_) return value;
    // Forward differences (backwards at the upper bound), one evaluation per variable.
    if (used_ + n > budget_) {
      std::fill(gradient, gradient + n, 0.0);
      stop();
      return value;
    }
    for (unsigned i = 0; i < n; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      double h = 1e-7 * std::max(1.0, bounds.upper[k] - bounds.lower[k]);
      if (genome[k] + h > bounds.upper[k]) h = -h;
      Vector moved = genome;
      moved[k] += h;
      const double shifted = evaluate(moved);
      if (stopped_) return value;
      gradient[i] = (shifted - value) / h;
    }
    return value;
  }

  double evaluate(const Vector& genome) {
    Evaluation evaluation = request_.problem.evaluate(genome);
    ++used_;
    Vector raw = to_minimisation(std::move(evaluation.objectives), request_.problem.senses());
    const Vector objectives = refinement_objectives(raw, evaluation.behaviour);
    const double value = scalarisation_(objectives);
    if (!raw.allFinite() || !objectives.allFinite() || !std::isfinite(value)) {
      nonfinite_ = true;
      stop();
      return std::numeric_limits<double>::max();
    }
    if (!best_ || value < best_->value) {
      best_ = RefinedPoint{static_cast<std::size_t>(member_),
                           genome,
                           std::move(raw),
                           std::move(evaluation.behaviour),
                           0.0,
                           value,
                           objectives};
    }
    return value;
  }

  // Raw objectives, or the shaped ones of the population with the candidate in the member's
  // slot: the candidate is judged as the member's replacement, against the same others.
  Vector refinement_objectives(const Vector& raw, SampleMatrix& behaviour) {
    if (settings_.objectives == RefinementObjectives::raw) return raw;
    raw_work_.row(member_) = raw.transpose();
    std::swap(behaviours_work_[static_cast<std::size_t>(member_)], behaviour);
    ObjectiveMatrix shaped;
    try {
      shaped = shape_with(*request_.shaper, raw_work_, behaviours_work_, request_.problem.senses(),
                          request_.generation, request_.progress);
    } catch (...) {
      restore(behaviour);
      throw;
    }
    restore(behaviour);
    return shaped.row(member_).transpose();
  }

  // Swaps the candidate's behaviour back out of the work population.
  void restore(SampleMatrix& behaviour) {
    std::swap(behaviours_work_[static_cast<std::size_t>(member_)], behaviour);
    raw_work_.row(member_) = request_.raw.row(member_);
  }

  const RefinementRequest& request_;
  const RefinementSettings& settings_;
  Eigen::Index member_;
  Scalarisation scalarisation_;
  std::size_t budget_;
  ObjectiveMatrix raw_work_;
  std::vector<SampleMatrix> behaviours_work_;
  nlopt::opt* optimiser_ = nullptr;
  std::size_t used_ = 0;
  bool stopped_ = false;
  bool nonfinite_ = false;
  std::exception_ptr error_;
  std::optional<RefinedPoint> best_;
};

bool is_gradient_based(nlopt_algorithm algorithm) {
  return std::string(nlopt_algorithm_to_string(algorithm)).rfind("LD_", 0) == 0;
}

// Runs NLopt from the member; the search holds the outcome.
void optimise_member(MemberSearch& search, nlopt_algorithm algorithm, const Vector& start,
                     const RefinementSettings& settings, const Bounds& bounds, std::size_t budget,
                     std::uint64_t seed) {
  const auto n = static_cast<unsigned>(start.size());
  nlopt::opt optimiser(static_cast<nlopt::algorithm>(algorithm), n);
  const Vector width = bounds.upper - bounds.lower;
  optimiser.set_lower_bounds(std::vector<double>(bounds.lower.begin(), bounds.lower.end()));
  optimiser.set_upper_bounds(std::vector<double>(bounds.upper.begin(), bounds.upper.end()));
  std::vector<double> step(n);
  for (unsigned i = 0; i < n; ++i)
    step[i] = std::max(settings.step * width[static_cast<Eigen::Index>(i)], 1e-12);
  optimiser.set_initial_step(step);
  // A gradient call costs n + 1 evaluations; MemberSearch also stops at the exact budget.
  const std::size_t calls =
      is_gradient_based(algorithm) ? std::max<std::size_t>(1, budget / (n + 1)) : budget;
  optimiser.set_maxeval(static_cast<int>(
      std::min<std::size_t>(calls, static_cast<std::size_t>(std::numeric_limits<int>::max()))));
  optimiser.set_min_objective(&MemberSearch::callback, &search);
  search.set_optimiser(&optimiser);

  Vector clamped = start.cwiseMax(bounds.lower).cwiseMin(bounds.upper);
  std::vector<double> x(clamped.begin(), clamped.end());
  double value = 0.0;
  // nlopt::srand seeds NLopt's RNG, global (per-thread) state: seeded right here, in the
  // thread that optimises, so the stochastic algorithms repeat for the same run seed.
  nlopt::srand(static_cast<unsigned long>(seed));
  try {
    optimiser.optimize(x, value);
  } catch (const nlopt::forced_stop&) {
    // We stopped it: budget, NaN/infinity or an exception (rethrown by the caller).
  } catch (const nlopt::roundoff_limited&) {
    // Converged as far as floating point allows: a normal end.
  } catch (const std::invalid_argument& failure) {
    // NLopt rejects the set-up (e.g. the algorithm's dimension limits): a configuration error.
    if (!search.error()) {
      throw InvalidArgument("refinement: NLopt " +
                            std::string(nlopt_algorithm_to_string(algorithm)) +
                            " rejected the problem: " + failure.what());
    }
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::runtime_error&) {
    // NLOPT_FAILURE: the algorithm gave up (e.g. a line search on the non-smooth max); the
    // best point evaluated so far still counts.
  }
  search.set_optimiser(nullptr);
}

}  // namespace

double Scalarisation::operator()(const Vector& objectives) const {
  double worst = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < objectives.size(); ++i) {
    const double term = weights[i] * (objectives[i] - ideal[i]) / range[i];
    worst = std::max(worst, term);
    sum += term;
  }
  return worst + rho * sum;
}

Scalarisation member_scalarisation(const ObjectiveMatrix& points, Eigen::Index member, double rho) {
  if (member < 0 || member >= points.rows()) {
    throw InvalidArgument("refinement: member = " + std::to_string(member) +
                          " is invalid; expected a row of the " + std::to_string(points.rows()) +
                          " points");
  }
  return scalarisation_from(front_extent(points), points.row(member).transpose(), rho);
}

std::vector<std::size_t> refinement_members(const ObjectiveMatrix& points, std::size_t count) {
  const std::vector<std::size_t> front = non_dominated_indices(points);
  const std::vector<double> distances = crowding_distance(points, front);
  std::vector<std::size_t> order(front.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return distances[a] > distances[b]; });
  order.resize(std::min(count, order.size()));
  std::vector<std::size_t> chosen;
  for (const std::size_t j : order)
    chosen.push_back(front[j]);
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

RefinementRound refine_members(const RefinementSettings& settings,
                               const RefinementRequest& request) {
  settings.validate();
  const auto algorithm = *detail::resolve_refinement_algorithm(settings.algorithm);
  const auto size = static_cast<std::size_t>(request.raw.rows());
  if (request.genomes.size() != size || request.behaviours.size() != size) {
    throw InvalidArgument("refinement: " + std::to_string(request.genomes.size()) + " genomes, " +
                          std::to_string(size) + " objective rows and " +
                          std::to_string(request.behaviours.size()) +
                          " behaviours; expected as many of each");
  }
  const bool shaped = settings.objectives == RefinementObjectives::shaped;
  if (shaped && request.shaper == nullptr) {
    throw InvalidArgument("refinement: objectives = shaped needs a shaper; none was given");
  }

  RefinementRound round;
  round.objectives =
      shaped ? shape_with(*request.shaper, request.raw, request.behaviours,
                          request.problem.senses(), request.generation, request.progress)
             : request.raw;
  // Crowding distances and sorts of the population's objectives need finite values.
  if (shaped) {
    detail::check_finite_selection("refinement: shaper '" + request.shaper->spec() + "'",
                                   round.objectives, request.generation);
  }
  if (size == 0) return round;
  const FrontExtent extent = front_extent(round.objectives);
  std::size_t remaining = request.max_evaluations.value_or(std::numeric_limits<std::size_t>::max());
  const std::vector<std::size_t> chosen = refinement_members(round.objectives, settings.members);
  for (std::size_t k = 0; k < chosen.size() && remaining > 0; ++k) {
    const std::size_t member = chosen[k];
    const Vector start = round.objectives.row(static_cast<Eigen::Index>(member)).transpose();
    if (!start.allFinite()) continue;
    const std::size_t budget = std::min(settings.budget, remaining);
    Scalarisation scalarisation = scalarisation_from(extent, start, settings.rho);
    const double start_value = scalarisation(start);
    MemberSearch search(request, settings, member, std::move(scalarisation), budget);
    optimise_member(search, algorithm, request.genomes[member], settings, request.problem.bounds(),
                    budget, make_engine(request.seed, k + 1)());
    round.report.evaluations += search.used();
    remaining -= search.used();
    ++round.report.members;
    if (search.error()) std::rethrow_exception(search.error());
    if (search.nonfinite()) {
      ++round.report.nonfinite;
      continue;
    }
    if (search.best() && search.best()->value < start_value) {
      RefinedPoint point = *search.best();
      point.start_value = start_value;
      round.points.push_back(std::move(point));
      ++round.report.improved;
    }
  }
  return round;
}

RunResult refine_result(const Problem& problem, RunResult result,
                        const RefinementSettings& settings, std::uint64_t seed,
                        const Shaper* shaper, std::optional<std::size_t> max_evaluations) {
  const RefinementRequest request{
      problem, result.genomes, result.objectives, result.behaviours, shaper, result.generations,
      1.0,     seed,           max_evaluations};
  RefinementRound round = refine_members(settings, request);
  const ObjectiveMatrix& points = round.objectives;
  for (RefinedPoint& point : round.points) {
    bool dominated = false;
    for (Eigen::Index i = 0; i < points.rows() && !dominated; ++i) {
      dominated = dominates(points.row(i).data(), point.objectives.data(), points.cols());
    }
    if (dominated) continue;
    const auto row = static_cast<Eigen::Index>(point.origin);
    result.genomes[point.origin] = std::move(point.genome);
    result.objectives.row(row) = point.raw.transpose();
    result.behaviours[point.origin] = std::move(point.behaviour);
  }
  result.evaluations += round.report.evaluations;
  result.refinement.evaluations += round.report.evaluations;
  result.refinement.members += round.report.members;
  result.refinement.improved += round.report.improved;
  result.refinement.nonfinite += round.report.nonfinite;
  result.archive.reset();  // a refined member's descriptor is no longer known
  return result;
}

}  // namespace moshape
