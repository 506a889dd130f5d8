#include <moshape/algorithms/nsga2.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <moshape/core/errors.hpp>
#include <moshape/core/pareto.hpp>

#include "messages.hpp"
#include "run_support.hpp"

namespace moshape {
namespace {

// Crowded comparison (Deb et al. 2002): lower rank wins, then larger crowding distance; a tie
// is broken by a coin flip.
std::size_t crowded_winner(const CrowdedRanking& ranking, std::size_t a, std::size_t b,
                           Engine& engine) {
  if (ranking.rank[a] != ranking.rank[b]) return ranking.rank[a] < ranking.rank[b] ? a : b;
  if (ranking.crowding[a] != ranking.crowding[b]) {
    return ranking.crowding[a] > ranking.crowding[b] ? a : b;
  }
  return uniform01(engine) < 0.5 ? a : b;
}

// The mating pool as in Deb's reference code (and pagmo2): two random permutations of the
// population, each split into consecutive pairs that meet in a tournament. Every individual
// enters exactly two tournaments, which keeps selection noise lower than drawing pairs with
// replacement.
std::vector<std::size_t> tournament_winners(const CrowdedRanking& ranking, Engine& engine) {
  const std::size_t size = ranking.rank.size();
  std::vector<std::size_t> winners;
  winners.reserve(size);
  std::vector<std::size_t> order(size);
  for (int round = 0; round < 2; ++round) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    for (std::size_t i = size - 1; i > 0; --i)
      std::swap(order[i], order[uniform_index(engine, i + 1)]);
    for (std::size_t i = 0; i + 1 < size; i += 2) {
      winners.push_back(crowded_winner(ranking, order[i], order[i + 1], engine));
    }
  }
  return winners;
}

}  // namespace

const std::vector<std::string>& nsga2_survival_names() {
  static const std::vector<std::string> names = {"crowding", "pruning-crowding"};
  return names;
}

std::string nsga2_survival_name(Nsga2Survival survival) {
  return survival == Nsga2Survival::pruning_crowding ? "pruning-crowding" : "crowding";
}

std::optional<Nsga2Survival> nsga2_survival_from_name(const std::string& name) {
  if (name == "crowding") return Nsga2Survival::crowding;
  if (name == "pruning-crowding") return Nsga2Survival::pruning_crowding;
  return std::nullopt;
}

const std::vector<std::string>& nsga2_duplicates_names() {
  static const std::vector<std::string> names = {"keep", "last"};
  return names;
}

std::string nsga2_duplicates_name(Nsga2Duplicates duplicates) {
  return duplicates == Nsga2Duplicates::last ? "last" : "keep";
}

std::optional<Nsga2Duplicates> nsga2_duplicates_from_name(const std::string& name) {
  if (name == "keep") return Nsga2Duplicates::keep;
  if (name == "last") return Nsga2Duplicates::last;
  return std::nullopt;
}

std::string Nsga2Settings::validation_error() const {
  // Odd sizes are fine (the paper's Table 1 uses 75): the last pair's second child is dropped.
  if (population < 4) {
    return detail::invalid_field("nsga2", "population", population, "a number >= 4");
  }
  if (survival != Nsga2Survival::crowding && survival != Nsga2Survival::pruning_crowding) {
    return detail::invalid_field("nsga2", "survival", static_cast<int>(survival),
                                 "crowding or pruning-crowding");
  }
  if (duplicates != Nsga2Duplicates::keep && duplicates != Nsga2Duplicates::last) {
    return detail::invalid_field("nsga2", "duplicates", static_cast<int>(duplicates),
                                 "keep or last");
  }
  return detail::in_run_refinement_error("nsga2", refinement);
}

void Nsga2Settings::validate() const {
  if (auto error = validation_error(); !error.empty()) throw InvalidArgument(error);
}

Nsga2::Nsga2(Nsga2Settings settings) : settings_(std::move(settings)) {
  settings_.validate();
}

std::string Nsga2::description() const {
  // The default survival is left out, so descriptions of earlier runs stay as they were.
  const std::string survival = settings_.survival == Nsga2Survival::crowding
                                   ? ""
                                   : ",survival=" + nsga2_survival_name(settings_.survival);
  const std::string duplicates = settings_.duplicates == Nsga2Duplicates::keep
                                     ? ""
                                     : ",duplicates=" + nsga2_duplicates_name(settings_.duplicates);
  return "nsga2:population=" + std::to_string(settings_.population) + survival + duplicates + ";" +
         settings_.variation.description() + detail::refinement_description(settings_.refinement);
}

CrowdedRanking crowded_ranking(const ObjectiveMatrix& points) {
  const auto size = static_cast<std::size_t>(points.rows());
  CrowdedRanking ranking{std::vector<std::size_t>(size, 0), std::vector<double>(size, 0.0)};
  const auto fronts = non_dominated_sort(points);
  for (std::size_t f = 0; f < fronts.size(); ++f) {
    const std::vector<double> distances = crowding_distance(points, fronts[f]);
    for (std::size_t j = 0; j < fronts[f].size(); ++j) {
      ranking.rank[fronts[f][j]] = f;
      ranking.crowding[fronts[f][j]] = distances[j];
    }
  }
  return ranking;
}

std::vector<std::size_t> duplicate_rows(const ObjectiveMatrix& points) {
  const auto size = static_cast<std::size_t>(points.rows());
  const Eigen::Index columns = points.cols();
  // A total order on doubles: NaN after every number, all NaNs equal.
  auto less = [](double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return !std::isnan(a) && std::isnan(b);
    return a < b;
  };
  auto equal = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  std::vector<std::size_t> order(size);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    for (Eigen::Index c = 0; c < columns; ++c) {
      const double x = points(static_cast<Eigen::Index>(a), c);
      const double y = points(static_cast<Eigen::Index>(b), c);
      if (less(x, y)) return true;
      if (less(y, x)) return false;
    }
    return a < b;  // equal rows: lower index first, so it is the one kept
  });
  std::vector<std::size_t> copies;
  for (std::size_t i = 1; i < size; ++i) {
    bool same = true;
    for (Eigen::Index c = 0; c < columns && same; ++c) {
      same = equal(points(static_cast<Eigen::Index>(order[i]), c),
                   points(static_cast<Eigen::Index>(order[i - 1]), c));
    }
    if (same) copies.push_back(order[i]);
  }
  std::sort(copies.begin(), copies.end());
  return copies;
}

std::vector<std::size_t> nsga2_survivors(const ObjectiveMatrix& points, std::size_t count,
                                         Nsga2Survival survival, Nsga2Duplicates duplicates) {
  if (duplicates == Nsga2Duplicates::last) {
    const std::vector<std::size_t> copies = duplicate_rows(points);
    if (!copies.empty()) {
      std::vector<std::size_t> distinct;
      const auto size = static_cast<std::size_t>(points.rows());
      for (std::size_t i = 0, c = 0; i < size; ++i) {
        if (c < copies.size() && copies[c] == i) {
          ++c;
        } else {
          distinct.push_back(i);
        }
      }
      // Survival on the distinct rows, then on the copies for the places left; indices mapped
      // back (both lists ascending, so each part's ascending order is kept).
      std::vector<std::size_t> survivors;
      for (std::size_t i : nsga2_survivors(detail::select_rows(points, distinct),
                                           std::min(count, distinct.size()), survival))
        survivors.push_back(distinct[i]);
      if (survivors.size() < count) {
        for (std::size_t i : nsga2_survivors(detail::select_rows(points, copies),
                                             count - survivors.size(), survival))
          survivors.push_back(copies[i]);
      }
      std::sort(survivors.begin(), survivors.end());
      return survivors;
    }
  }
  std::vector<std::size_t> survivors;
  for (const std::vector<std::size_t>& front : non_dominated_sort(points)) {
    if (survivors.size() + front.size() <= count) {
      survivors.insert(survivors.end(), front.begin(), front.end());
      if (survivors.size() == count) break;
      continue;
    }
    if (survival == Nsga2Survival::pruning_crowding) {
      const std::vector<std::size_t> kept =
          prune_by_crowding(points, front, count - survivors.size());
      survivors.insert(survivors.end(), kept.begin(), kept.end());
      break;
    }
    const std::vector<double> distances = crowding_distance(points, front);
    std::vector<std::size_t> order(front.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    // Stable: equal distances keep the front's ascending index order.
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return distances[a] > distances[b]; });
    for (std::size_t j = 0; survivors.size() < count; ++j)
      survivors.push_back(front[order[j]]);
    break;
  }
  std::sort(survivors.begin(), survivors.end());
  return survivors;
}

namespace {

// NSGA-II driven a generation at a time: the population with its ranking (whose crowding
// distances the next tournaments see) and the run's context.
class Nsga2Optimizer final : public Optimizer {
 public:
  Nsga2Optimizer(const Nsga2Settings& settings, std::string description, const Problem& problem,
                 const Shaper& prototype, const RunLimits& limits, std::uint64_t seed)
      : settings_(settings),
        description_(std::move(description)),
        context_(problem, prototype, limits, seed, settings.threads, settings.executor),
        seed_(seed) {}

  void begin(const InitialPopulation& initial) {
    population_ = context_.initial_population(settings_.population, initial, "nsga2");
    ranking_ = crowded_ranking(context_.shape(population_, 0));
  }

  void resume(BinaryReader& in, const Problem& problem) {
    context_.restore(in);
    generation_ = in.u64();
    population_ = detail::restore_population(in, problem);
    ranking_.rank.clear();
    for (std::uint64_t rank : in.u64s())
      ranking_.rank.push_back(rank);
    ranking_.crowding = in.f64s();
    if (ranking_.rank.size() != population_.size() ||
        ranking_.crowding.size() != population_.size() ||
        population_.size() != settings_.population) {
      in.fail("a saved NSGA-II population of " + std::to_string(population_.size()) + " with " +
              std::to_string(ranking_.rank.size()) + " ranks; expected " +
              std::to_string(settings_.population) + " of each");
    }
  }

  bool done() const override { return !context_.may_run(generation_ + 1, settings_.population); }

  void step() override {
    if (done()) throw Error("nsga2: step() after the run's limits were reached");
    const std::size_t size = settings_.population;
    ++generation_;
    const std::vector<std::size_t> winners = tournament_winners(ranking_, context_.engine());
    std::size_t next = 0;
    std::vector<Vector> children = detail::make_offspring(
        population_.genomes, size, [&] { return winners[next++ % winners.size()]; },
        settings_.variation, context_.bounds(), context_.engine());
    // Genomes and behaviours are moved, never copied, from generation to generation.
    detail::Population merged =
        detail::concatenate(std::move(population_), context_.evaluate(std::move(children)));
    if (detail::RunContext::refinement_due(settings_.refinement, generation_)) {
      detail::Population refined = context_.refine(*settings_.refinement, merged, generation_);
      merged = detail::concatenate(std::move(merged), std::move(refined));
    }
    const ObjectiveMatrix shaped = context_.shape(merged, generation_);
    const std::vector<std::size_t> survivors =
        nsga2_survivors(shaped, size, settings_.survival, settings_.duplicates);
    population_ = detail::select(std::move(merged), survivors);
    // Crowding recomputed on the survivors: after pruning, the distances among those left, as
    // in pymoo's pruning survival.
    ranking_ = crowded_ranking(detail::select_rows(shaped, survivors));
  }

  std::size_t generation() const override { return generation_; }
  OptimizerPopulation population() const override {
    return detail::to_optimizer_population(population_);
  }
  GenerationStats stats() const override { return context_.stats(generation_, population_); }
  RunResult result() const override {
    RunResult result = detail::to_result(population_, context_.evaluations(), generation_);
    result.refinement = context_.refinement_report();
    return result;
  }

  void save(std::ostream& out) const override {
    BinaryWriter writer(out);
    detail::save_header(writer, description_, seed_);
    context_.save(writer);
    writer.u64(generation_);
    detail::save_population(writer, population_);
    writer.u64s(std::vector<std::uint64_t>(ranking_.rank.begin(), ranking_.rank.end()));
    writer.f64s(ranking_.crowding);
  }

 private:
  Nsga2Settings settings_;
  std::string description_;
  detail::RunContext context_;
  std::uint64_t seed_;
  std::size_t generation_ = 0;
  detail::Population population_;
  CrowdedRanking ranking_;
};

}  // namespace

std::unique_ptr<Optimizer> Nsga2::start(const Problem& problem, const Shaper& prototype,
                                        const RunLimits& limits, std::uint64_t seed,
                                        const InitialPopulation& initial) const {
  detail::check_run_arguments("nsga2", problem, limits, settings_.population);
  auto optimizer =
      std::make_unique<Nsga2Optimizer>(settings_, description(), problem, prototype, limits, seed);
  optimizer->begin(initial);
  return optimizer;
}

std::unique_ptr<Optimizer> Nsga2::restore(const Problem& problem, const Shaper& prototype,
                                          const RunLimits& limits, std::istream& in,
                                          const std::string& source) const {
  detail::check_run_arguments("nsga2", problem, limits, settings_.population);
  BinaryReader reader(in, source);
  const std::uint64_t seed = detail::restore_header(reader, description());
  auto optimizer =
      std::make_unique<Nsga2Optimizer>(settings_, description(), problem, prototype, limits, seed);
  optimizer->resume(reader, problem);
  return optimizer;
}

}  // namespace moshape
