#pragma once
/// \file
/// The Shaper interface: a fitness-shaping rule sits between evaluation and selection. It sees
/// the whole evaluated population and returns the objectives selection will use. Raw objectives
/// are never modified: every indicator and report uses them.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <moshape/core/types.hpp>

namespace moshape {

/// What a shaper sees of one evaluated population. Objectives are in the internal (minimised)
/// sense, so "better" is always "smaller" here.
struct PopulationView {
  const ObjectiveMatrix& raw;                   ///< one row per individual
  const std::vector<SampleMatrix>& behaviours;  ///< one sample matrix per individual
  const std::vector<Sense>& senses;             ///< each objective's sense for the user
  std::size_t generation = 0;                   ///< 0-based index of the current generation
  double progress = 0.0;                        ///< fraction of the run's budget used, in [0, 1]
};

/// A fitness-shaping rule; see the top of this file. Built by a ShaperRegistry from a spec.
class Shaper {
 public:
  virtual ~Shaper() = default;

  /// The canonical spec string, e.g. "entropy-bonus:beta=0.05,k=5"; parsing it gives an equal
  /// shaper, so run.yaml can record it.
  virtual std::string spec() const = 0;

  /// Selection objectives: one row per individual, raw.cols() columns or more (a rule may add
  /// objectives). Must not depend on anything but the view and the shaper's own state.
  virtual ObjectiveMatrix shape(const PopulationView& population) = 0;

  /// A fresh copy with the same parameters and state (e.g. a novelty archive).
  virtual std::unique_ptr<Shaper> clone() const = 0;
};

}  // namespace moshape
