#pragma once
// NSGA-II (Deb, Pratap, Agarwal and Meyarivan 2002): parents and offspring merged, survival by
// non-domination rank then crowding distance, binary tournaments on the crowded comparison over
// two random permutations (every member enters two, as in Deb's reference code), all
// on the shaped objectives.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/algorithms/refinement.hpp>
#include <moshape/algorithms/variation.hpp>

namespace moshape {

struct Nsga2Settings {
  std::size_t population = 100;   // >= 4 (odd sizes allowed)
  std::size_t threads = 1;        // evaluation threads; 0 = every hardware thread
  VariationSettings variation{};  // default: SBX (0.9, 20) + polynomial mutation (1/n, 20)
  // Memetic run: every `every` (>= 1) generations, the non-dominated members of parents +
  // offspring are refined and the improved points join them before survival.
  std::optional<RefinementSettings> refinement = std::nullopt;

  std::string validation_error() const;  // empty when valid
  void validate() const;                 // throws InvalidArgument(validation_error())
};

class Nsga2 final : public Algorithm {
 public:
  explicit Nsga2(Nsga2Settings settings = {});  // validates
  const Nsga2Settings& settings() const { return settings_; }
  std::string description() const override;
  RunResult run(const Problem& problem, Shaper& shaper, const RunLimits& limits, std::uint64_t seed,
                const Observer& observer = {}) const override;

 private:
  Nsga2Settings settings_;
};

// Building blocks, public for tests and for algorithms that reuse them.

// Rank (front index) and crowding distance of every point.
struct CrowdedRanking {
  std::vector<std::size_t> rank;
  std::vector<double> crowding;
};
CrowdedRanking crowded_ranking(const ObjectiveMatrix& points);

// The `count` survivors (ascending indices) of NSGA-II's environmental selection: whole fronts
// while they fit, then the most crowding-distant members of the next front (ties: lower index).
std::vector<std::size_t> nsga2_survivors(const ObjectiveMatrix& points, std::size_t count);

}  // namespace moshape
