#include <moshape/algorithms/spea2.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <moshape/core/errors.hpp>
#include <moshape/core/pareto.hpp>

#include "messages.hpp"
#include "run_support.hpp"

namespace moshape {
namespace {

// Euclidean distances between all rows of `points`, row-major n x n. Computed once per
// generation and shared by density and truncation.
class DistanceMatrix {
 public:
  explicit DistanceMatrix(const ObjectiveMatrix& points)
      : size_(static_cast<std::size_t>(points.rows())), values_(size_ * size_, 0.0) {
    const auto m = static_cast<std::size_t>(points.cols());
    const double* data = points.data();  // row-major: row i starts at data + i * m
    for (std::size_t i = 0; i < size_; ++i) {
      for (std::size_t j = i + 1; j < size_; ++j) {
        double sum = 0.0;
        for (std::size_t c = 0; c < m; ++c) {
          const double d = data[i * m + c] - data[j * m + c];
          sum += d * d;
        }
        values_[i * size_ + j] = values_[j * size_ + i] = std::sqrt(sum);
      }
    }
  }
  double operator()(std::size_t i, std::size_t j) const { return values_[i * size_ + j]; }
  std::size_t size() const { return size_; }

 private:
  std::size_t size_;
  std::vector<double> values_;
};

std::vector<double> fitness_with(const ObjectiveMatrix& points, const DistanceMatrix& distances,
                                 std::size_t k) {
  const auto size = static_cast<std::size_t>(points.rows());
  const auto m = points.cols();
  const double* data = points.data();
  // dominated_by[i * size + j]: j dominates i.
  std::vector<char> dominated_by(size * size, 0);
  std::vector<std::size_t> strength(size, 0);
  for (std::size_t i = 0; i < size; ++i) {
    for (std::size_t j = i + 1; j < size; ++j) {
      // At most one of the two dominates the other.
      if (dominates(data + j * m, data + i * m, m)) {
        dominated_by[i * size + j] = 1;
        ++strength[j];
      } else if (dominates(data + i * m, data + j * m, m)) {
        dominated_by[j * size + i] = 1;
        ++strength[i];
      }
    }
  }
  std::vector<double> fitness(size, 0.0);
  for (std::size_t i = 0; i < size; ++i) {
    for (std::size_t j = 0; j < size; ++j) {
      if (dominated_by[i * size + j]) fitness[i] += static_cast<double>(strength[j]);
    }
  }
  if (size < 2) {
    for (double& value : fitness)
      value += 0.5;  // no neighbour: sigma = 0
    return fitness;
  }
  k = std::clamp<std::size_t>(k, 1, size - 1);
  std::vector<double> others;
  for (std::size_t i = 0; i < size; ++i) {
    others.clear();
    for (std::size_t j = 0; j < size; ++j) {
      if (j != i) others.push_back(distances(i, j));
    }
    std::nth_element(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(k - 1),
                     others.end());
    fitness[i] += 1.0 / (others[k - 1] + 2.0);
  }
  return fitness;
}

std::vector<std::size_t> truncate_with(const DistanceMatrix& distances,
                                       std::vector<std::size_t> candidates, std::size_t target) {
  std::sort(candidates.begin(), candidates.end());
  if (candidates.size() <= target) return candidates;
  const std::size_t size = candidates.size();

  // neighbours[i]: (distance, member) to every other member, ascending. Removed members are
  // skipped when lists are compared, so the lists never need re-sorting; `first[i]` advances
  // past removed entries at the front of list i once, which keeps each comparison short.
  std::vector<std::vector<std::pair<double, std::size_t>>> neighbours(size);
  for (std::size_t i = 0; i < size; ++i) {
    neighbours[i].reserve(size - 1);
    for (std::size_t j = 0; j < size; ++j) {
      if (j != i) neighbours[i].emplace_back(distances(candidates[i], candidates[j]), j);
    }
    std::sort(neighbours[i].begin(), neighbours[i].end());
  }
  std::vector<bool> removed(size, false);
  std::vector<std::size_t> first(size, 0);
  const auto next_alive = [&](std::size_t member, std::size_t position) {
    const auto& list = neighbours[member];
    while (position < list.size() && removed[list[position].second])
      ++position;
    return position;
  };
  // True when a's list of distances to the remaining members is lexicographically smaller.
  const auto closer = [&](std::size_t a, std::size_t b) {
    std::size_t ia = first[a];
    std::size_t ib = first[b];
    while (true) {
      ia = next_alive(a, ia);
      ib = next_alive(b, ib);
      if (ia == neighbours[a].size() || ib == neighbours[b].size()) return false;
      const double da = neighbours[a][ia].first;
      const double db = neighbours[b][ib].first;
      if (da != db) return da < db;
      ++ia;
      ++ib;
    }
  };

  for (std::size_t remaining = size; remaining > target; --remaining) {
    std::size_t victim = size;
    for (std::size_t i = 0; i < size; ++i) {
      if (removed[i]) continue;
      first[i] = next_alive(i, first[i]);
      if (victim == size || closer(i, victim)) victim = i;
    }
    removed[victim] = true;
  }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < size; ++i) {
    if (!removed[i]) kept.push_back(candidates[i]);
  }
  return kept;
}

std::vector<std::size_t> selection_with(const DistanceMatrix& distances,
                                        const std::vector<double>& fitness,
                                        std::size_t archive_size) {
  std::vector<std::size_t> non_dominated;
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    if (fitness[i] < 1.0) non_dominated.push_back(i);
  }
  if (non_dominated.size() >= archive_size) {
    return truncate_with(distances, std::move(non_dominated), archive_size);
  }
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return fitness[a] < fitness[b]; });
  order.resize(std::min(archive_size, order.size()));
  std::sort(order.begin(), order.end());
  return order;
}

// Binary tournament on fitness (lower wins; a tie goes to the first drawn).
std::size_t fitness_tournament(const std::vector<double>& fitness, Engine& engine) {
  const std::size_t a = uniform_index(engine, fitness.size());
  const std::size_t b = uniform_index(engine, fitness.size());
  return fitness[b] < fitness[a] ? b : a;
}

}  // namespace

std::string Spea2Settings::validation_error() const {
  if (population < 2) {
    return detail::invalid_field("spea2", "population", population, "a number >= 2");
  }
  return detail::in_run_refinement_error("spea2", refinement);
}

void Spea2Settings::validate() const {
  if (auto error = validation_error(); !error.empty()) throw InvalidArgument(error);
}

Spea2::Spea2(Spea2Settings settings) : settings_(std::move(settings)) {
  settings_.validate();
}

std::string Spea2::description() const {
  return "spea2:population=" + std::to_string(settings_.population) +
         ",archive=" + std::to_string(settings_.archive_size()) + ";" +
         settings_.variation.description() + detail::refinement_description(settings_.refinement);
}

std::vector<double> spea2_fitness(const ObjectiveMatrix& points, std::size_t k) {
  return fitness_with(points, DistanceMatrix(points), k);
}

std::vector<std::size_t> spea2_truncate(const ObjectiveMatrix& points,
                                        std::vector<std::size_t> candidates, std::size_t target) {
  return truncate_with(DistanceMatrix(points), std::move(candidates), target);
}

std::vector<std::size_t> spea2_environmental_selection(const ObjectiveMatrix& points,
                                                       const std::vector<double>& fitness,
                                                       std::size_t archive_size) {
  return selection_with(DistanceMatrix(points), fitness, archive_size);
}

namespace {

// SPEA2 driven a generation at a time: the archive with the fitness its tournaments use, and the
// run's context. A generation evaluates offspring of the archive, assigns fitness on offspring
// + archive, and selects the next archive from them.
class Spea2Optimizer final : public Optimizer {
 public:
  Spea2Optimizer(const Spea2Settings& settings, std::string description, const Problem& problem,
                 const Shaper& prototype, const RunLimits& limits, std::uint64_t seed)
      : settings_(settings),
        description_(std::move(description)),
        context_(problem, prototype, limits, seed, settings.threads, settings.executor),
        seed_(seed),
        archive_size_(settings.archive_size()),
        // k = sqrt of the sample size |population| + |archive| (Zitzler et al. 2001).
        k_(static_cast<std::size_t>(
            std::floor(std::sqrt(static_cast<double>(settings.population + archive_size_))))) {}

  void begin(const InitialPopulation& initial) {
    // The first candidates are the initial population alone (no archive yet).
    select_archive(context_.initial_population(settings_.population, initial, "spea2"));
  }

  void resume(BinaryReader& in, const Problem& problem) {
    context_.restore(in);
    generation_ = in.u64();
    archive_ = detail::restore_population(in, problem);
    archive_fitness_ = in.f64s();
    if (archive_fitness_.size() != archive_.size() || archive_.size() > archive_size_) {
      in.fail("a saved SPEA2 archive of " + std::to_string(archive_.size()) + " members with " +
              std::to_string(archive_fitness_.size()) + " fitness values; expected at most " +
              std::to_string(archive_size_) + " of each");
    }
  }

  bool done() const override { return !context_.may_run(generation_ + 1, settings_.population); }

  void step() override {
    if (done()) throw Error("spea2: step() after the run's limits were reached");
    ++generation_;
    const std::vector<Vector> children = detail::make_offspring(
        archive_.genomes, settings_.population,
        [&] { return fitness_tournament(archive_fitness_, context_.engine()); },
        settings_.variation, context_.bounds(), context_.engine());
    detail::Population candidates = detail::concatenate(context_.evaluate(children), archive_);
    if (detail::RunContext::refinement_due(settings_.refinement, generation_)) {
      candidates = detail::concatenate(
          candidates, context_.refine(*settings_.refinement, candidates, generation_));
    }
    select_archive(candidates);
  }

  std::size_t generation() const override { return generation_; }
  OptimizerPopulation population() const override {
    return detail::to_optimizer_population(archive_);
  }
  GenerationStats stats() const override { return context_.stats(generation_, archive_); }
  RunResult result() const override {
    RunResult result = detail::to_result(archive_, context_.evaluations(), generation_);
    result.refinement = context_.refinement_report();
    return result;
  }

  void save(std::ostream& out) const override {
    BinaryWriter writer(out);
    detail::save_header(writer, description_, seed_);
    context_.save(writer);
    writer.u64(generation_);
    detail::save_population(writer, archive_);
    writer.f64s(archive_fitness_);
  }

 private:
  void select_archive(const detail::Population& candidates) {
    const ObjectiveMatrix shaped = context_.shape(candidates, generation_);
    const DistanceMatrix distances(shaped);
    const std::vector<double> fitness = fitness_with(shaped, distances, k_);
    const std::vector<std::size_t> kept = selection_with(distances, fitness, archive_size_);
    archive_ = detail::select(candidates, kept);
    archive_fitness_.clear();
    for (const std::size_t i : kept)
      archive_fitness_.push_back(fitness[i]);
  }

  Spea2Settings settings_;
  std::string description_;
  detail::RunContext context_;
  std::uint64_t seed_;
  std::size_t archive_size_;
  std::size_t k_;
  std::size_t generation_ = 0;
  detail::Population archive_;
  std::vector<double> archive_fitness_;
};

}  // namespace

std::unique_ptr<Optimizer> Spea2::start(const Problem& problem, const Shaper& prototype,
                                        const RunLimits& limits, std::uint64_t seed,
                                        const InitialPopulation& initial) const {
  detail::check_run_arguments("spea2", problem, limits, settings_.population);
  auto optimizer =
      std::make_unique<Spea2Optimizer>(settings_, description(), problem, prototype, limits, seed);
  optimizer->begin(initial);
  return optimizer;
}

std::unique_ptr<Optimizer> Spea2::restore(const Problem& problem, const Shaper& prototype,
                                          const RunLimits& limits, std::istream& in,
                                          const std::string& source) const {
  detail::check_run_arguments("spea2", problem, limits, settings_.population);
  BinaryReader reader(in, source);
  const std::uint64_t seed = detail::restore_header(reader, description());
  auto optimizer =
      std::make_unique<Spea2Optimizer>(settings_, description(), problem, prototype, limits, seed);
  optimizer->resume(reader, problem);
  return optimizer;
}

}  // namespace moshape
