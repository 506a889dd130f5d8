#pragma once
/// \file
/// Behaviour descriptors: fixed-length vectors with finite bounds that say where an individual's
/// behaviour lies, e.g. the final positions of a rover team. Problem domains offer them (the
/// registry's `descriptors` hook) and archive methods such as MOME key their cells on one; the
/// type lives in core because both problems and algorithms name it.

#include <functional>
#include <string>
#include <vector>

#include <moshape/core/problem.hpp>
#include <moshape/core/types.hpp>

namespace moshape {

/// A fixed-length description of one individual's behaviour with finite bounds, e.g. the final
/// positions of a rover team: what an archive method keys its cells on.
struct BehaviourDescriptor {
  std::string name;                     ///< as specs name it, e.g. "final-positions"
  std::string summary;                  ///< one line for `moshape problems`
  std::vector<std::string> components;  ///< one name per value, e.g. "rover0.x"
  Vector lower;                         ///< finite, one per component
  Vector upper;                         ///< finite, >= lower
  /// The descriptor of one evaluated individual (its genome and evaluation, objectives in the
  /// problem's own sense); values outside [lower, upper] are clamped by whoever bins them.
  std::function<Vector(const Vector& genome, const Evaluation& evaluation)> describe;

  /// Empty when usable (a name, one finite lower <= upper pair per component, components
  /// named once each, a describe function), else what is wrong.
  std::string validation_error() const;
  void validate() const;  ///< throws InvalidArgument(validation_error())
};

}  // namespace moshape
