#pragma once
/// \file
/// The algorithm registry: turns a spec string such as "nsga2:survival=pruning-crowding" or
/// "spea2:archive=100" into an Algorithm, the way the shaping registry builds shapers. Each
/// algorithm declares its own typed parameters (ParameterSpec); what is the run's rather than
/// the algorithm's (population size, evaluation threads, the problem's variation operators, an
/// NLopt refinement inside the run) reaches every algorithm in an AlgorithmContext, so a
/// registered algorithm varies rover policies and real vectors exactly as the built-ins do.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/algorithms/refinement.hpp>
#include <moshape/algorithms/variation.hpp>
#include <moshape/core/descriptor.hpp>
#include <moshape/core/parameters.hpp>

namespace moshape {

/// What a run gives every algorithm it builds, beside the algorithm's own parameters.
struct AlgorithmContext {
  std::size_t population = 100;  ///< individuals per generation (the run's `population`)
  std::size_t threads = 1;       ///< evaluation threads, 0 = all; results must not depend on it
  std::size_t objectives = 0;    ///< the problem's objective count (0 when unknown)
  VariationSettings variation;   ///< the run's crossover and mutation for this problem
  /// NLopt refinement inside the run (every >= 1); set only for types with refines_inside.
  std::optional<RefinementSettings> refinement;
  /// The behaviour descriptor the run chose (RunConfig::descriptor) from its problem's; set
  /// only for types with uses_descriptor.
  std::optional<BehaviourDescriptor> descriptor;
};

/// A named algorithm: its parameters and how to build one from checked values.
struct AlgorithmType {
  std::string name;                       ///< the spec's name part; no ':' ',' '=' or blanks
  std::string summary;                    ///< one line for `moshape algorithms`
  std::vector<ParameterSpec> parameters;  ///< in the order canonical specs list them
  /// The factory; throws InvalidArgument when the values and the context do not fit together.
  std::function<std::unique_ptr<Algorithm>(const ParameterValues&, const AlgorithmContext&)> make;
  /// Whether it honours AlgorithmContext::refinement; a run that asks for refinement inside an
  /// algorithm that does not is refused, naming both.
  bool refines_inside = false;
  /// Optional: the values with those that depend on the run written out (spea2's archive = 0
  /// becomes the population size), so equal runs have equal records and identities.
  std::function<ParameterValues(const ParameterValues&, const AlgorithmContext&)> resolve;
  /// Whether it keys on a behaviour descriptor (an archive of behaviour niches, MOME): a run
  /// gives it the problem's descriptor named by RunConfig::descriptor, or the first one, and
  /// refuses a problem that offers none.
  bool uses_descriptor = false;
};

/// Algorithms by name: builds them from spec strings, checking every parameter.
class AlgorithmRegistry {
 public:
  /// An empty registry; builtin_algorithm_registry() holds moshape's.
  AlgorithmRegistry() = default;

  /// Adds a type. Throws InvalidArgument when the name is taken, empty or contains ':' ',' '='
  /// or a blank, when it has no factory, or when a default breaks its own parameter's rule.
  void add(AlgorithmType type);

  /// Parses "name" or "name:key=value,..." (core's parse_spec grammar) and checks it against the
  /// type's parameters, defaults filled in. Throws InvalidArgument listing the known algorithms
  /// (unknown name) or the type's parameters (unknown parameter), or naming the bad value.
  ParameterValues parse(const std::string& spec) const;
  /// parse() and the type's factory.
  std::unique_ptr<Algorithm> make(const std::string& spec, const AlgorithmContext& context) const;
  /// The canonical spec of `spec` run in `context`: every parameter in declaration order, those
  /// that depend on the run resolved (AlgorithmType::resolve).
  std::string canonical_spec(const std::string& spec, const AlgorithmContext& context) const;

  bool contains(const std::string& name) const { return types_.count(name) > 0; }  ///< a type
  std::vector<std::string> names() const;                                          ///< sorted
  /// The type called `name`; throws InvalidArgument listing the known algorithms otherwise.
  const AlgorithmType& type(const std::string& name) const;

  /// Help text: every algorithm with its parameters, defaults and ranges.
  std::string describe() const;

 private:
  std::map<std::string, AlgorithmType> types_;
};

/// Adds `nsga2` (population, survival, duplicates), `spea2` (archive) and `mome` (cells, front,
/// batch, cvt_samples).
void register_builtin_algorithms(AlgorithmRegistry& registry);
/// A registry holding the built-in algorithms.
AlgorithmRegistry builtin_algorithm_registry();

}  // namespace moshape
