#include <moshape/algorithms/mome.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <moshape/core/entropy.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/pareto.hpp>

#include "messages.hpp"
#include "run_support.hpp"

namespace moshape {
namespace {

double squared_distance(const double* a, const double* b, Eigen::Index d) {
  double sum = 0.0;
  for (Eigen::Index k = 0; k < d; ++k) {
    const double difference = a[k] - b[k];
    sum += difference * difference;
  }
  return sum;
}

// The row of `centroids` nearest to the point at `point` (centroids.cols() values).
std::size_t nearest_row(const ObjectiveMatrix& centroids, const double* point) {
  std::size_t best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < centroids.rows(); ++c) {
    const double distance = squared_distance(centroids.row(c).data(), point, centroids.cols());
    if (distance < best_distance) {
      best_distance = distance;
      best = static_cast<std::size_t>(c);
    }
  }
  return best;
}

// A member whose behaviour entropy is not computed yet (MomeArchive::mean_entropy).
constexpr double unknown_entropy = std::numeric_limits<double>::quiet_NaN();

// The seed every tessellation is drawn from: fixed, so runs with other seeds bin alike.
constexpr std::uint64_t tessellation_seed = 0x4d4f4d45;  // "MOME"

// k-means++: the first centre uniform among the samples, each next one with probability
// proportional to the squared distance to the nearest centre so far.
ObjectiveMatrix kmeans_plus_plus(const ObjectiveMatrix& samples, std::size_t cells,
                                 Engine& engine) {
  const Eigen::Index n = samples.rows();
  const Eigen::Index d = samples.cols();
  ObjectiveMatrix centres(static_cast<Eigen::Index>(cells), d);
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  Eigen::Index chosen =
      static_cast<Eigen::Index>(uniform_index(engine, static_cast<std::uint64_t>(n)));
  for (std::size_t c = 0; c < cells; ++c) {
    centres.row(static_cast<Eigen::Index>(c)) = samples.row(chosen);
    double total = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      double& to_nearest = nearest[static_cast<std::size_t>(i)];
      to_nearest = std::min(to_nearest,
                            squared_distance(samples.row(i).data(), samples.row(chosen).data(), d));
      total += to_nearest;
    }
    if (total == 0.0) {  // every sample is a centre already: take the next sample in order
      chosen = (chosen + 1) % n;
      continue;
    }
    double target = uniform01(engine) * total;
    chosen = n - 1;
    for (Eigen::Index i = 0; i < n; ++i) {
      target -= nearest[static_cast<std::size_t>(i)];
      if (target < 0.0) {
        chosen = i;
        break;
      }
    }
  }
  return centres;
}

}  // namespace

ObjectiveMatrix cvt_centroids(std::size_t cells, const Vector& lower, const Vector& upper,
                              std::size_t samples, Engine& engine, std::size_t iterations) {
  if (cells == 0 || samples < cells) {
    throw InvalidArgument("cvt_centroids: cells = " + std::to_string(cells) + " and samples = " +
                          std::to_string(samples) + " are invalid; expected 1 <= cells <= samples");
  }
  if (lower.size() == 0 || lower.size() != upper.size() || !lower.allFinite() ||
      !upper.allFinite() || (lower.array() > upper.array()).any()) {
    throw InvalidArgument(
        "cvt_centroids: the box is invalid; expected finite bounds with lower "
        "<= upper in every one of at least one dimension");
  }
  const Eigen::Index d = lower.size();
  ObjectiveMatrix points(static_cast<Eigen::Index>(samples), d);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    for (Eigen::Index k = 0; k < d; ++k)
      points(i, k) = lower[k] + uniform01(engine) * (upper[k] - lower[k]);
  }
  ObjectiveMatrix centres = kmeans_plus_plus(points, cells, engine);
  std::vector<std::size_t> cell(static_cast<std::size_t>(points.rows()), cells);
  for (std::size_t round = 0; round < iterations; ++round) {
    bool changed = false;
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      const std::size_t nearest = nearest_row(centres, points.row(i).data());
      changed = changed || nearest != cell[static_cast<std::size_t>(i)];
      cell[static_cast<std::size_t>(i)] = nearest;
    }
    if (!changed) break;
    ObjectiveMatrix sums = ObjectiveMatrix::Zero(centres.rows(), d);
    std::vector<std::size_t> counts(cells, 0);
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      const std::size_t c = cell[static_cast<std::size_t>(i)];
      sums.row(static_cast<Eigen::Index>(c)) += points.row(i);
      ++counts[c];
    }
    for (std::size_t c = 0; c < cells; ++c) {
      // An empty cell keeps its centre (k-means++ starts make that rare).
      if (counts[c] > 0)
        centres.row(static_cast<Eigen::Index>(c)) =
            sums.row(static_cast<Eigen::Index>(c)) / static_cast<double>(counts[c]);
    }
  }
  return centres;
}

std::size_t nearest_centroid(const ObjectiveMatrix& centroids, const Vector& point) {
  if (point.size() != centroids.cols()) {
    throw InvalidArgument("nearest_centroid: a point of " + std::to_string(point.size()) +
                          " values; expected " + std::to_string(centroids.cols()));
  }
  return nearest_row(centroids, point.data());
}

MomeArchive::MomeArchive(ObjectiveMatrix centroids, Vector lower, Vector upper, std::size_t front)
    : centroids_(std::move(centroids)),
      lower_(std::move(lower)),
      upper_(std::move(upper)),
      front_(front),
      cells_(static_cast<std::size_t>(centroids_.rows())),
      points_(cells_.size()),
      entropies_(cells_.size()) {
  if (centroids_.rows() == 0 || front_ == 0 || lower_.size() != centroids_.cols() ||
      upper_.size() != centroids_.cols()) {
    throw InvalidArgument("MomeArchive: " + std::to_string(centroids_.rows()) + " cells of " +
                          std::to_string(centroids_.cols()) + " values, bounds of " +
                          std::to_string(lower_.size()) + " and " + std::to_string(upper_.size()) +
                          ", front " + std::to_string(front_) +
                          "; expected at least one cell, front >= 1 and bounds of the cells' size");
  }
}

std::size_t MomeArchive::cell_of(const Vector& descriptor) const {
  const Eigen::Index d = centroids_.cols();
  if (descriptor.size() != d) {
    throw InvalidArgument("MomeArchive: a descriptor of " + std::to_string(descriptor.size()) +
                          " values; expected " + std::to_string(d));
  }
  // The nearest centroid of the clamped descriptor, clamped once into a buffer on the stack
  // for the descriptors of this domain (a rover team's positions), on the heap past that.
  constexpr Eigen::Index on_stack = 16;
  std::array<double, on_stack> local;
  std::vector<double> large(d > on_stack ? static_cast<std::size_t>(d) : 0);
  double* clamped = d > on_stack ? large.data() : local.data();
  for (Eigen::Index k = 0; k < d; ++k)
    clamped[k] = std::clamp(descriptor[k], lower_[k], upper_[k]);
  return nearest_row(centroids_, clamped);
}

bool MomeArchive::insert(MomeMember member) {
  const std::size_t cell = cell_of(member.descriptor);
  check_objectives(member.objectives.size());
  std::vector<MomeMember>& members = cells_[cell];
  std::vector<double>& points = points_[cell];
  std::vector<double>& entropies = entropies_[cell];
  const double* mine = member.objectives.data();
  const auto m = static_cast<std::size_t>(member.objectives.size());
  // One pass over the cell's objectives, side by side in memory: is the newcomer dominated
  // (then it stays out), and how many does it dominate?
  std::size_t removed = 0;
  for (std::size_t i = 0; i < members.size(); ++i) {
    const double* theirs = points.data() + i * m;
    bool better = false;
    bool worse = false;
    for (std::size_t k = 0; k < m; ++k) {
      better = better || mine[k] < theirs[k];
      worse = worse || mine[k] > theirs[k];
    }
    if (worse && !better) return false;
    removed += better && !worse ? 1 : 0;
  }
  if (members.size() - removed + 1 > front_) return false;  // full: the newcomer is dropped
  // The members it dominates leave; the others keep their order.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < members.size(); ++i) {
    if (dominates(mine, points.data() + i * m, static_cast<Eigen::Index>(m))) continue;
    if (kept != i) {
      members[kept] = std::move(members[i]);
      std::copy_n(points.data() + i * m, m, points.data() + kept * m);
      entropies[kept] = entropies[i];
    }
    ++kept;
  }
  members.erase(members.begin() + static_cast<std::ptrdiff_t>(kept), members.end());
  points.resize(kept * m);
  entropies.resize(kept);
  points.insert(points.end(), mine, mine + m);
  entropies.push_back(unknown_entropy);
  members.push_back(std::move(member));
  // moqd_score() recomputes the changed cells; past one change per cell, all of them.
  if (changed_.size() < cells_.size()) {
    changed_.push_back(cell);
  } else {
    cell_volumes_.clear();
    changed_.clear();
  }
  return true;
}

void MomeArchive::check_objectives(Eigen::Index count) {
  if (objectives_ == 0 && count > 0) objectives_ = count;
  if (count != objectives_) {
    throw InvalidArgument("MomeArchive: a member with " + std::to_string(count) +
                          " objectives; expected " + std::to_string(objectives_));
  }
}

void MomeArchive::place(std::size_t cell, MomeMember member) {
  if (cell >= cells_.size() || cells_[cell].size() >= front_) {
    throw InvalidArgument("MomeArchive: cannot place a member in cell " + std::to_string(cell) +
                          " of " + std::to_string(cells_.size()) + " (front " +
                          std::to_string(front_) + ")");
  }
  check_objectives(member.objectives.size());
  points_[cell].insert(points_[cell].end(), member.objectives.data(),
                       member.objectives.data() + member.objectives.size());
  entropies_[cell].push_back(unknown_entropy);
  cells_[cell].push_back(std::move(member));
  cell_volumes_.clear();
}

std::size_t MomeArchive::size() const {
  std::size_t total = 0;
  for (const auto& members : cells_)
    total += members.size();
  return total;
}

std::size_t MomeArchive::filled_cells() const {
  return static_cast<std::size_t>(std::count_if(
      cells_.begin(), cells_.end(), [](const auto& members) { return !members.empty(); }));
}

double MomeArchive::coverage() const {
  return static_cast<double>(filled_cells()) / static_cast<double>(cells_.size());
}

double MomeArchive::mean_entropy() const {
  const std::size_t members = size();
  if (members == 0) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    for (std::size_t i = 0; i < cells_[c].size(); ++i) {
      double& entropy = entropies_[c][i];
      if (std::isnan(entropy)) entropy = knn_entropy(cells_[c][i].behaviour);
      sum += entropy;
    }
  }
  return sum / static_cast<double>(members);
}

double MomeArchive::cell_volume(std::size_t cell, const Vector& reference) const {
  const std::size_t members = cells_[cell].size();
  if (members == 0) return 0.0;
  return hypervolume(
      ObjectiveView(points_[cell].data(), static_cast<Eigen::Index>(members), objectives_),
      reference);
}

double MomeArchive::moqd_score(const Vector& reference) const {
  // Each cell's volume is kept and recomputed only for the cells insertions changed since the
  // last call with the same reference point: a generation changes a few cells of many.
  if (reference.size() != volumes_reference_.size() || reference != volumes_reference_) {
    cell_volumes_.clear();
    volumes_reference_ = reference;
  }
  if (cell_volumes_.size() != cells_.size()) {
    cell_volumes_.assign(cells_.size(), 0.0);
    for (std::size_t c = 0; c < cells_.size(); ++c)
      cell_volumes_[c] = cell_volume(c, reference);
  } else {
    for (const std::size_t c : changed_)
      cell_volumes_[c] = cell_volume(c, reference);
  }
  changed_.clear();
  double score = 0.0;
  for (const double volume : cell_volumes_)
    score += volume;
  return score;
}

std::string MomeSettings::validation_error() const {
  if (population < 1)
    return detail::invalid_field("mome", "population", population, "a number >= 1");
  if (cells < 1 || cells > 1000000) {
    return detail::invalid_field("mome", "cells", cells, "a number in [1, 1000000]");
  }
  if (front < 1) return detail::invalid_field("mome", "front", front, "a number >= 1");
  if (batch < 1) return detail::invalid_field("mome", "batch", batch, "a number >= 1");
  if (cvt_samples < cells) {
    return detail::invalid_field("mome", "cvt_samples", cvt_samples,
                                 "at least the cells (" + std::to_string(cells) + ")");
  }
  return descriptor.validation_error();
}

void MomeSettings::validate() const {
  if (auto error = validation_error(); !error.empty()) throw InvalidArgument(error);
}

Mome::Mome(MomeSettings settings) : settings_(std::move(settings)) {
  settings_.validate();
  // Once per algorithm (a study builds one per configuration), not per run.
  Engine engine = make_engine(tessellation_seed);
  centroids_ = cvt_centroids(settings_.cells, settings_.descriptor.lower,
                             settings_.descriptor.upper, settings_.cvt_samples, engine);
}

std::string Mome::description() const {
  return "mome:population=" + std::to_string(settings_.population) +
         ",cells=" + std::to_string(settings_.cells) + ",front=" + std::to_string(settings_.front) +
         ",batch=" + std::to_string(settings_.batch) +
         ",cvt_samples=" + std::to_string(settings_.cvt_samples) +
         ",descriptor=" + settings_.descriptor.name + ";" + settings_.variation.description();
}

std::vector<MetricSpec> Mome::metrics() const {
  return {{"moqd_score",
           "MOQD score: the sum over MOME's cells of each cell's hypervolume (the run's "
           "reference point)",
           Better::higher},
          {"coverage", "the fraction of MOME's cells holding at least one member", Better::higher}};
}

namespace {

// MOME driven a generation at a time: the archive and the run's context.
class MomeOptimizer final : public Optimizer {
 public:
  MomeOptimizer(const MomeSettings& settings, std::string description, const Problem& problem,
                const Shaper& prototype, const RunLimits& limits, std::uint64_t seed,
                ObjectiveMatrix centroids)
      : settings_(settings),
        description_(std::move(description)),
        senses_(problem.senses()),
        context_(problem, prototype, limits, seed, settings.threads, settings.executor),
        seed_(seed),
        archive_(std::move(centroids), settings.descriptor.lower, settings.descriptor.upper,
                 settings.front) {}

  void begin(const InitialPopulation& initial) {
    insert_all(context_.initial_population(settings_.population, initial, "mome"));
  }

  void resume(BinaryReader& in) {
    context_.restore(in);
    generation_ = in.u64();
    const std::uint64_t count = in.u64();
    for (std::uint64_t i = 0; i < count; ++i) {
      const std::uint64_t cell = in.u64();
      MomeMember member;
      member.genome = in.vector();
      member.objectives = in.vector();
      member.behaviour = in.samples();
      member.descriptor = in.vector();
      member.id = in.u64();
      if (cell >= archive_.cell_count() ||
          archive_.cell(static_cast<std::size_t>(cell)).size() >= archive_.front_limit()) {
        in.fail("a saved MOME member in cell " + std::to_string(cell) +
                ", which this archive cannot hold");
      }
      archive_.place(static_cast<std::size_t>(cell), std::move(member));
    }
  }

  bool done() const override { return !context_.may_run(generation_ + 1, settings_.batch); }

  void step() override {
    if (done()) throw Error("mome: step() after the run's limits were reached");
    ++generation_;
    // Parents: a filled cell uniformly, then a member of it uniformly (each pair drawn before its
    // variation).
    std::vector<std::size_t> filled;
    for (std::size_t c = 0; c < archive_.cell_count(); ++c) {
      if (!archive_.cell(c).empty()) filled.push_back(c);
    }
    Engine& engine = context_.engine();
    std::vector<Vector> children = detail::make_offspring(
        settings_.batch,
        [&]() -> const Vector& {
          const std::vector<MomeMember>& members =
              archive_.cell(filled[uniform_index(engine, filled.size())]);
          return members[uniform_index(engine, members.size())].genome;
        },
        settings_.variation, context_.bounds(), engine);
    insert_all(context_.evaluate(std::move(children)));
  }

  std::size_t generation() const override { return generation_; }
  OptimizerPopulation population() const override {
    return detail::to_optimizer_population(members(true));
  }
  GenerationStats stats() const override {
    const RunLimits& limits = context_.limits();
    const bool entropy_due =
        limits.behaviour_entropy != 0 && generation_ % limits.behaviour_entropy == 0;
    // The archive's objectives only: its mean entropy comes from the members' kept values.
    GenerationStats stats = context_.stats(generation_, members(false));
    if (entropy_due) stats.entropy = archive_.mean_entropy();
    stats.metrics["coverage"] = archive_.coverage();
    stats.metrics["moqd_score"] = limits.reference_point.size() == 0
                                      ? std::numeric_limits<double>::quiet_NaN()
                                      : archive_.moqd_score(limits.reference_point);
    return stats;
  }
  RunResult result() const override {
    RunResult result = detail::to_result(members(true), context_.evaluations(), generation_);
    result.archive = layout();
    return result;
  }

  void save(std::ostream& out) const override {
    BinaryWriter writer(out);
    detail::save_header(writer, description_, seed_);
    context_.save(writer);
    writer.u64(generation_);
    writer.u64(archive_.size());
    for (std::size_t c = 0; c < archive_.cell_count(); ++c) {
      for (const MomeMember& member : archive_.cell(c)) {
        writer.u64(c);
        writer.vector(member.genome);
        writer.vector(member.objectives);
        writer.samples(member.behaviour);
        writer.vector(member.descriptor);
        writer.u64(member.id);
      }
    }
  }

 private:
  // Each evaluated individual into its cell, in evaluation order.
  void insert_all(detail::Population population) {
    for (std::size_t i = 0; i < population.size(); ++i) {
      MomeMember member;
      member.objectives = population.raw.row(static_cast<Eigen::Index>(i)).transpose();
      Evaluation evaluation;
      evaluation.objectives = member.objectives;  // the problem's own sense for describe()
      for (std::size_t k = 0; k < senses_.size(); ++k) {
        if (senses_[k] == Sense::maximise)
          evaluation.objectives[static_cast<Eigen::Index>(k)] *= -1.0;
      }
      evaluation.behaviour = std::move(population.behaviours[i]);
      member.descriptor = settings_.descriptor.describe(population.genomes[i], evaluation);
      if (member.descriptor.size() != settings_.descriptor.lower.size()) {
        throw InvalidArgument("mome: descriptor '" + settings_.descriptor.name + "' gave " +
                              std::to_string(member.descriptor.size()) + " values; expected " +
                              std::to_string(settings_.descriptor.lower.size()));
      }
      member.genome = std::move(population.genomes[i]);
      member.behaviour = std::move(evaluation.behaviour);
      member.id = population.ids[i];
      archive_.insert(std::move(member));
    }
  }

  // The archive's members in cell order; genomes and behaviours only when asked for.
  detail::Population members(bool everything) const {
    detail::Population all;
    all.raw = ObjectiveMatrix(static_cast<Eigen::Index>(archive_.size()),
                              static_cast<Eigen::Index>(senses_.size()));
    Eigen::Index row = 0;
    for (std::size_t c = 0; c < archive_.cell_count(); ++c) {
      for (const MomeMember& member : archive_.cell(c)) {
        all.raw.row(row++) = member.objectives.transpose();
        all.ids.push_back(member.id);
        if (!everything) continue;
        all.genomes.push_back(member.genome);
        all.behaviours.push_back(member.behaviour);
      }
    }
    return all;
  }

  // Each member's cell and descriptor, in members()' order.
  ArchiveCells layout() const {
    ArchiveCells cells;
    cells.descriptor = settings_.descriptor.name;
    cells.components = settings_.descriptor.components;
    cells.centroids = archive_.centroids();
    cells.descriptors =
        ObjectiveMatrix(static_cast<Eigen::Index>(archive_.size()), archive_.centroids().cols());
    Eigen::Index row = 0;
    for (std::size_t c = 0; c < archive_.cell_count(); ++c) {
      for (const MomeMember& member : archive_.cell(c)) {
        cells.cells.push_back(c);
        cells.descriptors.row(row++) = member.descriptor.transpose();
      }
    }
    return cells;
  }

  MomeSettings settings_;
  std::string description_;
  std::vector<Sense> senses_;
  detail::RunContext context_;
  std::uint64_t seed_;
  MomeArchive archive_;
  std::size_t generation_ = 0;
};

void check_no_shaping(const Shaper& prototype) {
  if (prototype.spec() != "none") {
    throw InvalidArgument("mome: shaping = '" + prototype.spec() +
                          "' is invalid; expected none (MOME keeps raw objectives in each "
                          "cell: its archive is its diversity mechanism)");
  }
}

}  // namespace

std::unique_ptr<Optimizer> Mome::start(const Problem& problem, const Shaper& prototype,
                                       const RunLimits& limits, std::uint64_t seed,
                                       const InitialPopulation& initial) const {
  detail::check_run_arguments("mome", problem, limits, settings_.population);
  check_no_shaping(prototype);
  auto optimizer = std::make_unique<MomeOptimizer>(settings_, description(), problem, prototype,
                                                   limits, seed, centroids());
  optimizer->begin(initial);
  return optimizer;
}

std::unique_ptr<Optimizer> Mome::restore(const Problem& problem, const Shaper& prototype,
                                         const RunLimits& limits, std::istream& in,
                                         const std::string& source) const {
  detail::check_run_arguments("mome", problem, limits, settings_.population);
  check_no_shaping(prototype);
  BinaryReader reader(in, source);
  const std::uint64_t seed = detail::restore_header(reader, description());
  auto optimizer = std::make_unique<MomeOptimizer>(settings_, description(), problem, prototype,
                                                   limits, seed, centroids());
  optimizer->resume(reader);
  return optimizer;
}

}  // namespace moshape
