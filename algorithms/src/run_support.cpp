#include "run_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>

#include <moshape/core/entropy.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/text.hpp>
#include <moshape/shaping/state.hpp>

namespace moshape::detail {

Population concatenate(const Population& first, const Population& second) {
  Population merged;
  merged.genomes = first.genomes;
  merged.genomes.insert(merged.genomes.end(), second.genomes.begin(), second.genomes.end());
  merged.raw.resize(first.raw.rows() + second.raw.rows(),
                    std::max(first.raw.cols(), second.raw.cols()));
  merged.raw.topRows(first.raw.rows()) = first.raw;
  merged.raw.bottomRows(second.raw.rows()) = second.raw;
  merged.behaviours = first.behaviours;
  merged.behaviours.insert(merged.behaviours.end(), second.behaviours.begin(),
                           second.behaviours.end());
  merged.ids = first.ids;
  merged.ids.insert(merged.ids.end(), second.ids.begin(), second.ids.end());
  return merged;
}

Population concatenate(Population&& first, Population&& second) {
  Population merged;
  merged.genomes = std::move(first.genomes);
  merged.genomes.reserve(merged.genomes.size() + second.genomes.size());
  std::move(second.genomes.begin(), second.genomes.end(), std::back_inserter(merged.genomes));
  merged.raw.resize(first.raw.rows() + second.raw.rows(),
                    std::max(first.raw.cols(), second.raw.cols()));
  merged.raw.topRows(first.raw.rows()) = first.raw;
  merged.raw.bottomRows(second.raw.rows()) = second.raw;
  merged.behaviours = std::move(first.behaviours);
  merged.behaviours.reserve(merged.behaviours.size() + second.behaviours.size());
  std::move(second.behaviours.begin(), second.behaviours.end(),
            std::back_inserter(merged.behaviours));
  merged.ids = std::move(first.ids);
  merged.ids.insert(merged.ids.end(), second.ids.begin(), second.ids.end());
  return merged;
}

ObjectiveMatrix select_rows(const ObjectiveMatrix& matrix, const std::vector<std::size_t>& rows) {
  ObjectiveMatrix selected(static_cast<Eigen::Index>(rows.size()), matrix.cols());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    selected.row(static_cast<Eigen::Index>(r)) = matrix.row(static_cast<Eigen::Index>(rows[r]));
  }
  return selected;
}

Population select(const Population& population, const std::vector<std::size_t>& indices) {
  Population selected;
  selected.raw = select_rows(population.raw, indices);
  for (const std::size_t i : indices) {
    selected.genomes.push_back(population.genomes[i]);
    selected.behaviours.push_back(population.behaviours[i]);
    selected.ids.push_back(population.ids[i]);
  }
  return selected;
}

Population select(Population&& population, const std::vector<std::size_t>& indices) {
  // Strictly ascending indices (as survivor lists are) are compacted in place: indices[r] >= r,
  // so every move reads an element not yet overwritten. Anything else is copied.
  if (!std::is_sorted(indices.begin(), indices.end(), std::less_equal<>()) ||
      (!indices.empty() && indices.back() >= population.size())) {
    return select(static_cast<const Population&>(population), indices);
  }
  Population selected;
  selected.raw = select_rows(population.raw, indices);
  selected.genomes = std::move(population.genomes);
  selected.behaviours = std::move(population.behaviours);
  selected.ids = std::move(population.ids);
  for (std::size_t r = 0; r < indices.size(); ++r) {
    if (indices[r] == r) continue;
    selected.genomes[r] = std::move(selected.genomes[indices[r]]);
    selected.behaviours[r] = std::move(selected.behaviours[indices[r]]);
    selected.ids[r] = selected.ids[indices[r]];
  }
  selected.genomes.resize(indices.size());
  selected.behaviours.resize(indices.size());
  selected.ids.resize(indices.size());
  return selected;
}

RunResult to_result(Population population, std::size_t evaluations, std::size_t generations) {
  RunResult result;
  result.genomes = std::move(population.genomes);
  result.objectives = std::move(population.raw);
  result.behaviours = std::move(population.behaviours);
  result.evaluations = evaluations;
  result.generations = generations;
  return result;
}

OptimizerPopulation to_optimizer_population(const Population& population) {
  return OptimizerPopulation{population.genomes, population.raw, population.behaviours,
                             population.ids};
}

void save_population(BinaryWriter& out, const Population& population) {
  out.vectors(population.genomes);
  out.matrix(population.raw);
  out.sample_sets(population.behaviours);
  out.u64s(population.ids);
}

Population restore_population(BinaryReader& in, const Problem& problem) {
  Population population;
  population.genomes = in.vectors();
  population.raw = in.matrix();
  population.behaviours = in.sample_sets();
  population.ids = in.u64s();
  const std::size_t size = population.genomes.size();
  if (static_cast<std::size_t>(population.raw.rows()) != size ||
      population.behaviours.size() != size || population.ids.size() != size ||
      (size > 0 && static_cast<std::size_t>(population.raw.cols()) != problem.objective_count())) {
    in.fail("a saved population of " + std::to_string(size) + " genomes, " +
            std::to_string(population.raw.rows()) + " x " + std::to_string(population.raw.cols()) +
            " objectives, " + std::to_string(population.behaviours.size()) + " behaviours and " +
            std::to_string(population.ids.size()) + " ids; expected one of each per genome and " +
            std::to_string(problem.objective_count()) + " objectives");
  }
  for (const Vector& genome : population.genomes) {
    if (genome.size() != problem.dimension()) {
      in.fail("a saved genome of " + std::to_string(genome.size()) + " values; problem '" +
              problem.name() + "' has " + std::to_string(problem.dimension()));
    }
  }
  return population;
}

void check_run_arguments(const std::string& who, const Problem& problem, const RunLimits& limits,
                         std::size_t initial_size) {
  limits.validate();
  const auto objectives = static_cast<Eigen::Index>(problem.objective_count());
  if (limits.reference_point.size() != 0 && limits.reference_point.size() != objectives) {
    throw InvalidArgument(who + ": reference_point has " +
                          std::to_string(limits.reference_point.size()) +
                          " values; expected one per objective of '" + problem.name() + "' (" +
                          std::to_string(objectives) + ")");
  }
  if (limits.evaluations != 0 && limits.evaluations < initial_size) {
    throw InvalidArgument(who + ": evaluations = " + std::to_string(limits.evaluations) +
                          " is invalid; expected at least the initial population (" +
                          std::to_string(initial_size) + ")");
  }
}

std::string in_run_refinement_error(const std::string& who,
                                    const std::optional<RefinementSettings>& settings) {
  if (!settings) return {};
  if (settings->every == 0) {
    return who +
           ": refinement.every = 0 is invalid; expected >= 1 inside a run (refine a "
           "finished run with refine_result)";
  }
  const std::string error = settings->validation_error();
  return error.empty() ? error : who + ": " + error;
}

std::string refinement_description(const std::optional<RefinementSettings>& settings) {
  return settings ? ";refine=" + settings->to_spec() : std::string();
}

namespace {

PopulationEvaluator make_evaluator(const Problem& problem, std::size_t threads,
                                   std::shared_ptr<const Executor> executor) {
  if (executor) return PopulationEvaluator(problem, std::move(executor));
  return PopulationEvaluator(problem, threads);
}

}  // namespace

void check_finite_selection(const std::string& who, const ObjectiveMatrix& shaped,
                            std::size_t generation) {
  if (shaped.allFinite()) return;
  for (Eigen::Index i = 0; i < shaped.rows(); ++i) {
    for (Eigen::Index j = 0; j < shaped.cols(); ++j) {
      if (std::isfinite(shaped(i, j))) continue;
      throw InvalidArgument(who + ": generation " + std::to_string(generation) + ", individual " +
                            std::to_string(i) + ", selection objective " + std::to_string(j) +
                            " = " + format_value(shaped(i, j)) + "; expected finite values");
    }
  }
}

RunContext::RunContext(const Problem& problem, const Shaper& prototype, const RunLimits& limits,
                       std::uint64_t seed, std::size_t threads,
                       std::shared_ptr<const Executor> executor)
    : problem_(problem),
      shaper_(prototype.clone()),
      limits_(limits),
      evaluator_(make_evaluator(problem_, threads, std::move(executor))),
      engine_(make_engine(seed, 0)),
      seed_(seed),
      start_(std::chrono::steady_clock::now()) {}

Population RunContext::initial_population(std::size_t size, const InitialPopulation& initial,
                                          const std::string& who) {
  if (initial.genomes.empty()) {
    // The problem's own sampler when it has one (a policy network's initialisation), else
    // uniform in the bounds; serial draws from the run's engine.
    std::vector<Vector> genomes;
    genomes.reserve(size);
    for (std::size_t i = 0; i < size; ++i)
      genomes.push_back(problem_.sample_initial(engine_));
    return evaluate(std::move(genomes));
  }
  if (initial.genomes.size() != size) {
    throw InvalidArgument(who + ": the initial population has " +
                          std::to_string(initial.genomes.size()) + " genomes; expected " +
                          std::to_string(size) + " (the population size)");
  }
  for (const Vector& genome : initial.genomes) {
    if (genome.size() != problem_.dimension()) {
      throw InvalidArgument(who + ": an initial genome has " + std::to_string(genome.size()) +
                            " values; problem '" + problem_.name() + "' has " +
                            std::to_string(problem_.dimension()));
    }
  }
  const bool evaluated = initial.objectives.rows() > 0 || !initial.behaviours.empty();
  if (!evaluated) return evaluate(initial.genomes);
  if (static_cast<std::size_t>(initial.objectives.rows()) != size ||
      static_cast<std::size_t>(initial.objectives.cols()) != problem_.objective_count() ||
      initial.behaviours.size() != size) {
    throw InvalidArgument(who + ": an evaluated initial population needs " + std::to_string(size) +
                          " x " + std::to_string(problem_.objective_count()) + " objectives and " +
                          std::to_string(size) + " behaviours; got " +
                          std::to_string(initial.objectives.rows()) + " x " +
                          std::to_string(initial.objectives.cols()) + " and " +
                          std::to_string(initial.behaviours.size()));
  }
  Population population{initial.genomes, initial.objectives, initial.behaviours, {}};
  for (std::size_t i = 0; i < size; ++i)
    population.ids.push_back(next_id_++);
  return population;
}

namespace {

// A problem's NaN or infinite objective is the problem's to answer for, not the shaping rule's
// that would meet it next: named here, with the evaluation and the objective.
void check_finite_objectives(const Problem& problem, const ObjectiveMatrix& raw,
                             std::size_t first_evaluation) {
  if (raw.allFinite()) return;
  for (Eigen::Index i = 0; i < raw.rows(); ++i) {
    for (Eigen::Index j = 0; j < raw.cols(); ++j) {
      if (std::isfinite(raw(i, j))) continue;
      const double value =
          problem.senses()[static_cast<std::size_t>(j)] == Sense::maximise ? -raw(i, j) : raw(i, j);
      throw InvalidArgument("problem '" + problem.name() + "': evaluation " +
                            std::to_string(first_evaluation + static_cast<std::size_t>(i) + 1) +
                            " of the run gave objective " + std::to_string(j + 1) + " (" +
                            problem.objective_names()[static_cast<std::size_t>(j)] +
                            ") = " + format_value(value) + "; expected finite objectives");
    }
  }
}

}  // namespace

Population RunContext::evaluate(std::vector<Vector> genomes) {
  EvaluatedPopulation evaluated = evaluator_.evaluate(genomes);
  check_finite_objectives(problem_, evaluated.raw, evaluations_);
  evaluations_ += genomes.size();
  std::vector<std::uint64_t> ids(genomes.size());
  for (std::uint64_t& id : ids)
    id = next_id_++;
  return Population{std::move(genomes), std::move(evaluated.raw), std::move(evaluated.behaviours),
                    std::move(ids)};
}

bool RunContext::may_run(std::size_t generation, std::size_t offspring) const {
  if (limits_.generations != 0 && generation > limits_.generations) return false;
  return limits_.evaluations == 0 || evaluations_ + offspring <= limits_.evaluations;
}

double RunContext::progress(std::size_t generation) const {
  double fraction = 0.0;
  if (limits_.generations != 0) {
    fraction = static_cast<double>(generation) / static_cast<double>(limits_.generations);
  }
  if (limits_.evaluations != 0) {
    fraction = std::max(
        fraction, static_cast<double>(evaluations_) / static_cast<double>(limits_.evaluations));
  }
  return std::clamp(fraction, 0.0, 1.0);
}

std::vector<std::size_t> RunContext::ages(const Population& population,
                                          std::size_t generation) const {
  std::vector<std::size_t> ages;
  ages.reserve(population.size());
  for (const std::uint64_t id : population.ids) {
    const auto born = std::upper_bound(births_.begin(), births_.end(), id);
    const auto birth = static_cast<std::size_t>(
        std::max<std::ptrdiff_t>(0, std::distance(births_.begin(), born) - 1));
    ages.push_back(generation > birth ? generation - birth : 0);
  }
  return ages;
}

namespace {

// The estimate GenerationStats::entropy logs (the paper's proxy with k = 5); the search method
// changes no value.
bool logged_entropy_settings(const EntropySettings& settings) {
  const EntropySettings logged;
  return settings.k == logged.k && settings.estimator == logged.estimator &&
         settings.floor == logged.floor;
}

}  // namespace

void RunContext::keep_published_entropies(const Population& population) {
  published_entropies_.clear();
  const PublishedEntropies* published = shaper_->published_entropies();
  if (published == nullptr || !logged_entropy_settings(published->settings) ||
      static_cast<std::size_t>(published->values.size()) != population.size()) {
    return;
  }
  published_entropies_.reserve(population.size());
  for (std::size_t i = 0; i < population.size(); ++i)
    published_entropies_.emplace(population.ids[i],
                                 published->values[static_cast<Eigen::Index>(i)]);
}

ObjectiveMatrix RunContext::shape(const Population& population, std::size_t generation) {
  while (births_.size() <= generation)
    births_.push_back(born_before_);
  born_before_ = next_id_;
  const std::vector<std::size_t> row_ages = ages(population, generation);
  const PopulationView view{
      population.raw,       population.behaviours, problem_.senses(), generation,
      progress(generation), population.genomes,    population.ids,    row_ages};
  const std::string who = "shaper '" + shaper_->spec() + "'";
  ObjectiveMatrix shaped;
  try {
    shaped = shaper_->shape(view);
  } catch (const InvalidArgument& error) {
    throw InvalidArgument(who + ": generation " + std::to_string(generation) + ": " + error.what());
  } catch (const std::exception& error) {
    // A rule (perhaps a plug-in's) that throws stops the run; the message says which and when.
    throw Error(who + ": generation " + std::to_string(generation) + ": " + error.what());
  }
  if (shaped.rows() != population.raw.rows()) {
    throw InvalidArgument(who + ": returned " + std::to_string(shaped.rows()) + " rows for " +
                          std::to_string(population.raw.rows()) + " individuals");
  }
  if (shaped.cols() < population.raw.cols()) {
    throw InvalidArgument(who + ": returned " + std::to_string(shaped.cols()) +
                          " objectives; expected at least the " +
                          std::to_string(population.raw.cols()) + " raw ones");
  }
  check_finite_selection(who, shaped, generation);
  keep_published_entropies(population);
  return shaped;
}

namespace {

// The mean of the rows' published entropies, summed in row order as mean_knn_entropy() sums
// (so the value is the same to the bit); NaN when one is missing.
double mean_of_published(const std::unordered_map<std::uint64_t, double>& published,
                         const std::vector<std::uint64_t>& ids) {
  if (ids.empty() || published.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (const std::uint64_t id : ids) {
    const auto found = published.find(id);
    if (found == published.end()) return std::numeric_limits<double>::quiet_NaN();
    sum += found->second;
  }
  return sum / static_cast<double>(ids.size());
}

}  // namespace

GenerationStats RunContext::stats(std::size_t generation, const Population& population) const {
  const ObjectiveMatrix& raw = population.raw;
  GenerationStats stats;
  stats.generation = generation;
  stats.evaluations = evaluations_;
  stats.hypervolume = limits_.reference_point.size() == 0
                          ? std::numeric_limits<double>::quiet_NaN()
                          : hypervolume(raw, limits_.reference_point);
  stats.front_size = distinct_non_dominated(raw).members.size();  // distinct points
  stats.seconds = seconds_before_ +
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  stats.refinement_evaluations = refinement_.evaluations;
  stats.refinement_nonfinite = refinement_.nonfinite;
  if (limits_.behaviour_entropy != 0 && generation % limits_.behaviour_entropy == 0) {
    stats.entropy = mean_of_published(published_entropies_, population.ids);
    if (std::isnan(stats.entropy)) stats.entropy = mean_knn_entropy(population.behaviours);
  }
  if (limits_.metrics_every != 0 && generation % limits_.metrics_every == 0) {
    for (const ObjectiveMetric& metric : limits_.metrics)
      stats.metrics[metric.spec.name] = metric.compute(raw);
  }
  // The rule's own values cost nothing to read, so every generation has them (the last one too).
  for (const auto& [name, value] : shaper_->metric_values())
    stats.metrics[name] = value;
  return stats;
}

bool RunContext::refinement_due(const std::optional<RefinementSettings>& settings,
                                std::size_t generation) {
  return settings && settings->every != 0 && generation % settings->every == 0;
}

Population RunContext::refine(const RefinementSettings& settings, const Population& population,
                              std::size_t generation) {
  std::optional<std::size_t> left;
  if (limits_.evaluations != 0)
    left = limits_.evaluations - std::min(evaluations_, limits_.evaluations);
  // Stream 1 + generation of the run seed: each round's NLopt seeds differ and repeat.
  const RefinementRequest request{
      problem_,      population.genomes, population.raw,       population.behaviours,
      shaper_.get(), generation,         progress(generation), make_engine(seed_, 1 + generation)(),
      left};
  RefinementRound round = refine_members(settings, request);
  evaluations_ += round.report.evaluations;
  refinement_.evaluations += round.report.evaluations;
  refinement_.members += round.report.members;
  refinement_.improved += round.report.improved;
  refinement_.nonfinite += round.report.nonfinite;
  Population points;
  points.raw.resize(static_cast<Eigen::Index>(round.points.size()), population.raw.cols());
  for (std::size_t i = 0; i < round.points.size(); ++i) {
    points.raw.row(static_cast<Eigen::Index>(i)) = round.points[i].raw.transpose();
    points.genomes.push_back(std::move(round.points[i].genome));
    points.behaviours.push_back(std::move(round.points[i].behaviour));
    points.ids.push_back(next_id_++);
  }
  return points;
}

namespace {
constexpr const char* optimizer_magic = "moshape optimizer state 2";
}  // namespace

void save_header(BinaryWriter& out, const std::string& description, std::uint64_t seed) {
  out.text(optimizer_magic);
  out.text(description);
  out.u64(seed);
}

std::uint64_t restore_header(BinaryReader& in, const std::string& description) {
  if (in.text() != optimizer_magic) in.fail("not a saved moshape optimizer");
  const std::string saved = in.text();
  if (saved != description) {
    in.fail("saved by algorithm '" + saved + "'; this one is '" + description + "'");
  }
  return in.u64();
}

void RunContext::save(BinaryWriter& out) const {
  const ShaperState* state = shaper_state(*shaper_);
  if (state == nullptr) {
    throw Error("shaping rule '" + shaper_->spec() +
                "' cannot save its state (it implements neither ShaperState nor "
                "StatelessShaper, shaping/state.hpp); a run of it cannot be saved or resumed");
  }
  for (std::uint64_t word : engine_.state())
    out.u64(word);
  out.u64(evaluations_);
  out.u64(next_id_);
  out.u64(refinement_.evaluations);
  out.u64(refinement_.members);
  out.u64(refinement_.improved);
  out.u64(refinement_.nonfinite);
  out.f64(seconds_before_ +
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  out.u64s(births_);
  out.u64(born_before_);
  out.text(shaper_->spec());
  state->save_state(out);
}

void RunContext::restore(BinaryReader& in) {
  std::array<std::uint64_t, 4> words{};
  for (std::uint64_t& word : words)
    word = in.u64();
  try {
    engine_ = Engine::from_state(words);
  } catch (const InvalidArgument& error) {
    in.fail(error.what());
  }
  evaluations_ = in.u64();
  next_id_ = in.u64();
  refinement_.evaluations = in.u64();
  refinement_.members = in.u64();
  refinement_.improved = in.u64();
  refinement_.nonfinite = in.u64();
  seconds_before_ = in.f64();
  start_ = std::chrono::steady_clock::now();
  births_ = in.u64s();
  born_before_ = in.u64();
  published_entropies_.clear();
  const std::string spec = in.text();
  if (spec != shaper_->spec()) {
    in.fail("saved with shaping rule '" + spec + "'; this run's is '" + shaper_->spec() + "'");
  }
  ShaperState* state = shaper_state(*shaper_);
  if (state == nullptr) {
    in.fail("shaping rule '" + spec + "' cannot restore a saved state (shaping/state.hpp)");
  }
  state->restore_state(in);
}

std::vector<Vector> make_offspring(std::size_t count,
                                   const std::function<const Vector&()>& next_parent,
                                   const VariationSettings& variation, const Bounds& bounds,
                                   Engine& engine) {
  std::vector<Vector> children;
  children.reserve(count + 1);
  while (children.size() < count) {
    // Both parents are drawn before any variation draw, so the order of draws is fixed.
    const Vector& a = next_parent();
    const Vector& b = next_parent();
    Vector first;
    Vector second;
    if (variation.crossover) {
      first = a;
      second = b;
      variation.crossover->cross(first, second, bounds, engine);
      if (variation.mutation) {
        variation.mutation->mutate(first, bounds, engine);
        variation.mutation->mutate(second, bounds, engine);
      }
    } else if (variation.mutation) {
      // Mutated straight from the parents: no copy first.
      variation.mutation->mutate_copy(a, first, bounds, engine);
      variation.mutation->mutate_copy(b, second, bounds, engine);
    } else {
      first = a;
      second = b;
    }
    children.push_back(std::move(first));
    children.push_back(std::move(second));
  }
  children.resize(count);
  return children;
}

std::vector<Vector> make_offspring(const std::vector<Vector>& parents, std::size_t count,
                                   const std::function<std::size_t()>& pick_parent,
                                   const VariationSettings& variation, const Bounds& bounds,
                                   Engine& engine) {
  return make_offspring(
      count, [&]() -> const Vector& { return parents[pick_parent()]; }, variation, bounds, engine);
}

}  // namespace moshape::detail
