#pragma once
/// \file
/// The Shaper interface: a fitness-shaping rule sits between evaluation and selection. It sees
/// the whole evaluated population and returns the objectives selection will use. Raw objectives
/// are never modified: every indicator and report uses them. Besides shape(), a rule says what
/// its output depends on (scope(): a host that evaluates individuals one at a time, a pagmo2
/// problem, can apply only rules that need no population), may declare metrics of its own
/// (core/metrics.hpp) and may publish the behaviour entropies it estimated, so a run's logged
/// entropy costs no second estimate.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <moshape/core/entropy.hpp>
#include <moshape/core/metrics.hpp>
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
  /// The decision vectors, one per individual; empty when the caller has none to give.
  std::span<const Vector> genomes = {};
  /// Row identities: the order in which the run evaluated each individual (an individual keeps
  /// its identity while it survives, so a returning survivor is told from a new offspring);
  /// empty when unknown, e.g. outside a run.
  std::span<const std::uint64_t> ids = {};
  /// Generations each individual has survived: 0 = evaluated this generation; empty = unknown.
  std::span<const std::size_t> ages = {};
};

/// What a rule's output for one individual depends on besides that individual's own raw
/// objectives and behaviour. The default is the most a rule may use.
struct ShaperScope {
  bool population = true;  ///< the other individuals (or an archive of earlier ones)
  bool progress = true;    ///< the generation or the run's progress (a schedule)
};

/// Behaviour entropies a rule estimated in its last shape() call: one per row of that call's
/// view, with the settings used.
struct PublishedEntropies {
  EntropySettings settings;  ///< the estimator, k and floor they were made with
  Vector values;             ///< one per individual of the last view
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

  /// What the output depends on; the default claims everything (see ShaperScope).
  virtual ShaperScope scope() const { return {}; }

  /// Metrics this rule declares (e.g. its archive's size): extra columns of generations.csv and
  /// summary.csv, sections of the report. None by default.
  virtual std::vector<MetricSpec> metrics() const { return {}; }
  /// Their values after the last shape() call, by name (absent = not measured).
  virtual MetricValues metric_values() const { return {}; }

  /// The behaviour entropies the last shape() call estimated, or null (the default) when it
  /// estimated none. A run whose logged entropy uses the same settings takes the survivors'
  /// values from here instead of estimating them again; they must equal knn_entropy() of each
  /// behaviour exactly.
  virtual const PublishedEntropies* published_entropies() const { return nullptr; }
};

}  // namespace moshape
