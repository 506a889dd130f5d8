#pragma once
/// \file
/// SPEA2 (Zitzler, Laumanns and Thiele 2001): strength and raw fitness, density from the k-th
/// nearest neighbour, an archive of the non-dominated members filled up by fitness or truncated
/// by iterative nearest-neighbour removal, binary tournament on the archive; all on the shaped
/// objectives.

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

/// SPEA2's parameters (defaults: SBX and polynomial mutation, archive = population).
struct Spea2Settings {
  std::size_t population = 100;  ///< offspring per generation, >= 2
  std::size_t archive = 0;       ///< archive size; 0 = population
  std::size_t threads = 1;       ///< evaluation threads; 0 = every hardware thread
  /// When set, evaluation runs on this executor, shared with other runs (`threads` is then
  /// ignored); results are the same for any executor. Not part of description().
  std::shared_ptr<const Executor> executor = nullptr;
  VariationSettings variation{};  ///< default: SBX (0.9, 20) + polynomial mutation (1/n, 20)
  /// Memetic run: every `every` (>= 1) generations, the non-dominated members of offspring +
  /// archive are refined and the improved points join them before environmental selection.
  std::optional<RefinementSettings> refinement = std::nullopt;

  std::size_t archive_size() const { return archive == 0 ? population : archive; }  ///< in use
  std::string validation_error() const;  ///< empty when valid
  void validate() const;                 ///< throws InvalidArgument(validation_error())
};

/// The SPEA2 algorithm (see the top of this file).
class Spea2 final : public Algorithm {
 public:
  explicit Spea2(Spea2Settings settings = {});                 ///< validates
  const Spea2Settings& settings() const { return settings_; }  ///< as validated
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
  Spea2Settings settings_;
};

// Building blocks, public for tests and for algorithms that reuse them.

/// F(i) = R(i) + D(i): raw fitness R(i) = sum of the strengths S(j) = #{dominated by j} of
/// every j dominating i, density D(i) = 1 / (sigma_i^k + 2) with sigma_i^k the Euclidean
/// distance to the k-th nearest other point (k clamped to N - 1). F < 1 iff non-dominated.
std::vector<double> spea2_fitness(const ObjectiveMatrix& points, std::size_t k);

/// Removes members of `candidates` one at a time, each time the one whose ascending list of
/// distances to the remaining members is lexicographically smallest (ties: the lower index),
/// until `target` remain; returns them ascending.
std::vector<std::size_t> spea2_truncate(const ObjectiveMatrix& points,
                                        std::vector<std::size_t> candidates, std::size_t target);

/// The next archive (ascending indices): every point with fitness < 1, truncated to
/// `archive_size` if more, filled up with the best (fitness, then index) others if fewer.
std::vector<std::size_t> spea2_environmental_selection(const ObjectiveMatrix& points,
                                                       const std::vector<double>& fitness,
                                                       std::size_t archive_size);

}  // namespace moshape
