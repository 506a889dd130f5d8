#pragma once
/// \file
/// NSGA-II (Deb, Pratap, Agarwal and Meyarivan 2002): parents and offspring merged, survival by
/// non-domination rank then crowding distance, binary tournaments on the crowded comparison over
/// two random permutations (every member enters two, as in Deb's reference code), all
/// on the shaped objectives. The front that does not fit is truncated by one-shot crowding
/// distance (the paper's) or, optionally, by iterative crowding-distance pruning.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/algorithms/executor.hpp>
#include <moshape/algorithms/refinement.hpp>
#include <moshape/algorithms/variation.hpp>

namespace moshape {

/// How survival truncates the last front that fits only in part.
enum class Nsga2Survival {
  crowding,          ///< Deb et al. 2002: keep the largest crowding distances, computed once
  pruning_crowding,  ///< Kukkonen and Deb 2006: remove the least crowded one at a time, updating
                     ///< its neighbours' distances after each removal
};

/// Names as specs, run.yaml and the CLI write them: "crowding", "pruning-crowding".
std::string nsga2_survival_name(Nsga2Survival survival);
const std::vector<std::string>& nsga2_survival_names();  ///< every survival rule's name
/// The rule called `name`; nullopt when unknown.
std::optional<Nsga2Survival> nsga2_survival_from_name(const std::string& name);

/// What survival does with members whose objective vector (the shaped one selection sees; the
/// raw one under `none`) equals that of a member of lower index in the merged population.
enum class Nsga2Duplicates {
  keep,  ///< Deb et al. 2002: copies are ranked like any member (a copy has crowding distance 0
         ///< next to its twin, but a whole front of copies may survive)
  last,  ///< copies are ranked after every distinct member of the merged population: survival
         ///< runs on the distinct vectors first (non-domination, then the `survival` rule), and
         ///< copies fill only the places left, chosen among themselves by the same rule. The
         ///< effect of eliminating duplicates (pymoo's default, Blank and Deb 2020) whenever
         ///< enough distinct members exist, without discarding evaluations. Tournaments are
         ///< unchanged (they see the survivors' ranks and crowding distances).
};
std::string nsga2_duplicates_name(Nsga2Duplicates duplicates);  ///< "keep", "last"
const std::vector<std::string>& nsga2_duplicates_names();       ///< every duplicates rule's name
/// The rule called `name`; nullopt when unknown.
std::optional<Nsga2Duplicates> nsga2_duplicates_from_name(const std::string& name);

/// NSGA-II's parameters (defaults: Deb et al. 2002 with SBX and polynomial mutation).
struct Nsga2Settings {
  std::size_t population = 100;  ///< >= 4 (odd sizes allowed)
  std::size_t threads = 1;       ///< evaluation threads; 0 = every hardware thread
  /// When set, evaluation runs on this executor, shared with other runs (`threads` is then
  /// ignored); results are the same for any executor. Not part of description().
  std::shared_ptr<const Executor> executor = nullptr;
  VariationSettings variation{};  ///< default: SBX (0.9, 20) + polynomial mutation (1/n, 20)
  /// Memetic run: every `every` (>= 1) generations, the non-dominated members of parents +
  /// offspring are refined and the improved points join them before survival.
  std::optional<RefinementSettings> refinement = std::nullopt;
  /// Tournaments always see the crowding distances of the survivors, recomputed on them.
  Nsga2Survival survival = Nsga2Survival::crowding;
  Nsga2Duplicates duplicates = Nsga2Duplicates::keep;  ///< what survival does with copies

  std::string validation_error() const;  ///< empty when valid
  void validate() const;                 ///< throws InvalidArgument(validation_error())
};

/// The NSGA-II algorithm (see the top of this file).
class Nsga2 final : public Algorithm {
 public:
  explicit Nsga2(Nsga2Settings settings = {});                 ///< validates
  const Nsga2Settings& settings() const { return settings_; }  ///< as validated
  std::string description() const override;
  std::unique_ptr<Optimizer> start(const Problem& problem, const Shaper& prototype,
                                   const RunLimits& limits, std::uint64_t seed,
                                   const InitialPopulation& initial = {}) const override;
  std::unique_ptr<Optimizer> restore(const Problem& problem, const Shaper& prototype,
                                     const RunLimits& limits, std::istream& in,
                                     const std::string& source) const override;
  bool steps() const override { return true; }
  using Algorithm::run;

 private:
  Nsga2Settings settings_;
};

// Building blocks, public for tests and for algorithms that reuse them.

/// Rank (front index) and crowding distance of every point.
struct CrowdedRanking {
  std::vector<std::size_t> rank;  ///< 0 = non-dominated
  std::vector<double> crowding;   ///< within its front; infinite at the front's extremes
};
/// Ranks `points` (rows, minimised) and computes every crowding distance.
CrowdedRanking crowded_ranking(const ObjectiveMatrix& points);

/// The `count` survivors (ascending indices) of NSGA-II's environmental selection: whole fronts
/// while they fit, then members of the next front chosen by `survival`: crowding keeps the most
/// crowding-distant (ties: lower index); pruning-crowding is prune_by_crowding. With
/// duplicates = last, the same on the distinct rows first (a row equal to one of lower index is a
/// copy; NaN equals NaN here), then on the copies for the places left (see Nsga2Duplicates).
std::vector<std::size_t> nsga2_survivors(const ObjectiveMatrix& points, std::size_t count,
                                         Nsga2Survival survival = Nsga2Survival::crowding,
                                         Nsga2Duplicates duplicates = Nsga2Duplicates::keep);

/// Indices (ascending) of the rows equal to a row of lower index (NaN equals NaN).
std::vector<std::size_t> duplicate_rows(const ObjectiveMatrix& points);

/// The `keep` members (ascending indices) left of `front` after removing, one at a time, the
/// member of smallest crowding distance among those remaining (ties: the later one in `front`
/// goes), each distance being crowding_distance() of the remaining members. Boundary (infinite)
/// members go only when no finite one is left. O(n m log n + removals * m^2), with m objectives.
std::vector<std::size_t> prune_by_crowding(const ObjectiveMatrix& points,
                                           const std::vector<std::size_t>& front, std::size_t keep);

}  // namespace moshape
