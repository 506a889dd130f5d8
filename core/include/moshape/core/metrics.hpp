#pragma once
/// \file
/// Declared metrics: named per-generation values that an algorithm, a problem or a shaping rule
/// adds to what a run measures (IGD+ against a true front, a rule's archive size, MOME's
/// coverage). A declaration says what the value is and which way is better, so generations.csv,
/// summary.csv and the report give every declared metric the columns, tables, tests and curves
/// hypervolume has, without knowing it.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <moshape/core/types.hpp>

namespace moshape {

/// Which values of a metric are better.
enum class Better { higher, lower };

std::string to_string(Better better);  ///< "higher" or "lower"

/// One declared metric.
struct MetricSpec {
  /// Its column name: a lower-case letter, then lower-case letters, digits and '_' (at most 40),
  /// and none of the columns every run has (generation, hypervolume, entropy, ...).
  std::string name;
  std::string description;        ///< one line for listings and the report
  Better better = Better::lower;  ///< which way is better

  /// Empty when valid; else one message naming the metric, the value and the rule.
  std::string validation_error() const;
  void validate() const;  ///< throws InvalidArgument with validation_error()
};

/// One generation's values of declared metrics, by name (a metric not measured at a generation
/// is absent, or NaN).
using MetricValues = std::map<std::string, double, std::less<>>;

/// A metric of the raw objectives alone (internal, minimised sense): what a problem declares
/// for indicators against its true front. `compute` gets the population's (or archive's)
/// objective matrix, all rows, and must be a pure function of it.
struct ObjectiveMetric {
  MetricSpec spec;                                            ///< what it is
  std::function<double(const ObjectiveMatrix& raw)> compute;  ///< its value for a population
};

/// The column names every run's generations.csv or summary.csv already has; a declared metric
/// may not take one.
const std::vector<std::string>& reserved_metric_names();

/// Throws InvalidArgument when two declarations share a name, naming it and both declarers
/// (`owners[i]` declared `metrics[i]`, e.g. "problem 'zdt1'"), or when one is invalid.
void check_metric_declarations(const std::vector<MetricSpec>& metrics,
                               const std::vector<std::string>& owners);

}  // namespace moshape
