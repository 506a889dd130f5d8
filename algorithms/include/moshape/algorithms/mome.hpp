#pragma once
/// \file
/// MOME, Multi-Objective MAP-Elites (Pierrot, Richard, Beguir and Cully, "Multi-Objective
/// Quality Diversity Optimization", GECCO 2022), the multi-objective quality-diversity baseline:
/// an archive over a behaviour descriptor's space, cut into cells by a centroidal Voronoi
/// tessellation, each cell holding a non-dominated set of at most `front` members. A generation
/// picks each parent uniformly among the filled cells and then uniformly within the cell, varies
/// them with the run's operators and inserts every child into its descriptor's cell.
///
/// Insertion follows QDax's MOMERepertoire: a child that no member of its cell dominates enters
/// and removes the members it dominates; when that would leave more than `front` members (it
/// dominated none and the cell was full), the child is dropped and the cell stays as it was.
/// Objectives are the raw ones (the archive is the method's own diversity mechanism), so MOME
/// takes no shaping rule. The run's population, result and statistics are the whole archive:
/// front.csv is the non-dominated set of the union of its cells, the hypervolume column the
/// global hypervolume. It declares two metrics: `moqd_score` (the sum over cells of each cell's
/// hypervolume w.r.t. the run's reference point) and `coverage` (the fraction of filled cells).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/algorithms/executor.hpp>
#include <moshape/algorithms/variation.hpp>
#include <moshape/core/descriptor.hpp>
#include <moshape/core/random.hpp>

namespace moshape {

/// Centroids of a centroidal Voronoi tessellation of the box [lower, upper] (one row each):
/// k-means over `samples` points drawn uniformly in the box from `engine`, started by
/// k-means++ and refined by Lloyd's iterations until no sample changes cell or `iterations`
/// rounds have run. Throws InvalidArgument unless 1 <= cells <= samples and the box is finite
/// with lower <= upper.
ObjectiveMatrix cvt_centroids(std::size_t cells, const Vector& lower, const Vector& upper,
                              std::size_t samples, Engine& engine, std::size_t iterations = 100);

/// The row of `centroids` nearest to `point` (Euclidean; ties to the lower row). Throws
/// InvalidArgument when the point's size is not the centroids'.
std::size_t nearest_centroid(const ObjectiveMatrix& centroids, const Vector& point);

/// One member of a MOME archive.
struct MomeMember {
  Vector genome;           ///< decision vector
  Vector objectives;       ///< raw objectives, internal (minimised) sense
  SampleMatrix behaviour;  ///< as the problem returned it
  Vector descriptor;       ///< where its behaviour lies (not clamped)
  std::uint64_t id = 0;    ///< row identity: the order the run evaluated it in
};

/// MOME's archive: cells over a descriptor space, each a non-dominated set of at most `front`
/// members (see the top of this file for the insertion rule).
class MomeArchive {
 public:
  /// `centroids`: one row per cell, in the descriptor's space, whose bounds are `lower` and
  /// `upper` (descriptors are clamped into them before binning). Throws InvalidArgument when a
  /// size is 0 or the sizes disagree.
  MomeArchive(ObjectiveMatrix centroids, Vector lower, Vector upper, std::size_t front);

  /// The cell a descriptor falls in (clamped to the bounds, then the nearest centroid).
  std::size_t cell_of(const Vector& descriptor) const;
  /// Inserts `member` into its descriptor's cell by the rule above; whether it entered.
  bool insert(MomeMember member);
  /// Puts `member` into `cell` as it is (restoring a saved archive); checks nothing but sizes.
  void place(std::size_t cell, MomeMember member);

  std::size_t cell_count() const { return cells_.size(); }  ///< cells, filled or not
  std::size_t front_limit() const { return front_; }        ///< members per cell at most
  /// The members of cell `index`, in the order they entered.
  const std::vector<MomeMember>& cell(std::size_t index) const { return cells_.at(index); }
  const ObjectiveMatrix& centroids() const { return centroids_; }  ///< one row per cell
  std::size_t size() const;                                        ///< members in all cells
  std::size_t filled_cells() const;  ///< cells with at least one member
  double coverage() const;           ///< filled_cells() / cell_count()
  /// The mean over the members, in cell order, of each behaviour's kNN entropy (knn_entropy with
  /// the default settings: the paper's proxy, k = 5), the same to the bit as mean_knn_entropy()
  /// of the members' behaviours; NaN for an empty archive. Each member's value is computed once
  /// and kept, so calls on one archive must not overlap.
  double mean_entropy() const;
  /// Sum over the cells of each cell's hypervolume w.r.t. `reference` (minimised sense). It
  /// keeps the cells' volumes between calls and recomputes those insertions changed, so calls
  /// on one archive must not overlap.
  double moqd_score(const Vector& reference) const;

 private:
  double cell_volume(std::size_t cell, const Vector& reference) const;
  // Refuses a member whose objective count differs from the archive's first member's.
  void check_objectives(Eigen::Index count);

  ObjectiveMatrix centroids_;
  Vector lower_;
  Vector upper_;
  std::size_t front_;
  std::vector<std::vector<MomeMember>> cells_;
  // Per cell, its members' objectives side by side (objectives_ values each, in member order):
  // insertion's dominance checks read them without chasing each member's own allocation.
  std::vector<std::vector<double>> points_;
  Eigen::Index objectives_ = 0;                         // per member, fixed by the first one
  mutable std::vector<std::vector<double>> entropies_;  // per member; NaN: not computed yet
  mutable std::vector<double> cell_volumes_;            // at volumes_reference_; empty: none known
  mutable Vector volumes_reference_;
  mutable std::vector<std::size_t> changed_;  // cells changed since the volumes were computed
};

/// Settings of MOME. The defaults are those of QDax's MOME example (64 cells, fronts of 50,
/// batches of 100, 20 000 samples for the tessellation).
struct MomeSettings {
  std::size_t population = 100;     ///< the initial population, sampled and inserted, >= 1
  std::size_t cells = 64;           ///< CVT cells, in [1, 1000000]
  std::size_t front = 50;           ///< members per cell at most, >= 1
  std::size_t batch = 100;          ///< offspring per generation, >= 1
  std::size_t cvt_samples = 20000;  ///< uniform samples k-means runs on, >= cells
  std::size_t threads = 1;          ///< evaluation threads; 0 = every hardware thread
  /// When set, evaluation runs on this executor (`threads` is then ignored); results are the
  /// same for any executor. Not part of description().
  std::shared_ptr<const Executor> executor = nullptr;
  VariationSettings variation{};     ///< the run's crossover and mutation
  BehaviourDescriptor descriptor{};  ///< what the cells are keyed on (a problem's descriptor)

  std::string validation_error() const;  ///< empty when valid
  void validate() const;                 ///< throws InvalidArgument(validation_error())
};

/// The MOME algorithm (see the top of this file). The tessellation is drawn from a fixed seed,
/// not the run's, so every run of the same cells, samples and descriptor bounds bins alike.
class Mome final : public Algorithm {
 public:
  explicit Mome(MomeSettings settings);  ///< validates, then computes the tessellation
  const MomeSettings& settings() const { return settings_; }  ///< as validated
  std::string description() const override;
  std::vector<MetricSpec> metrics() const override;
  std::unique_ptr<Optimizer> start(const Problem& problem, const Shaper& prototype,
                                   const RunLimits& limits, std::uint64_t seed,
                                   const InitialPopulation& initial = {}) const override;
  std::unique_ptr<Optimizer> restore(const Problem& problem, const Shaper& prototype,
                                     const RunLimits& limits, std::istream& in,
                                     const std::string& source) const override;
  bool steps() const override { return true; }
  using Algorithm::run;

  /// The tessellation every run of this algorithm uses (computed once, at construction).
  const ObjectiveMatrix& centroids() const { return centroids_; }

 private:
  MomeSettings settings_;
  ObjectiveMatrix centroids_;
};

}  // namespace moshape
