#pragma once
/// \file
/// The one grammar of rule specs: "name" or "name:key=value,key=value". Shaping rules
/// ("entropy-bonus:beta=0.05,k=5") and refinements ("bobyqa:every=25,budget=100") are both
/// written in it, so both trim blanks around names, keys and values and refuse a key given twice.

#include <string>
#include <utility>
#include <vector>

namespace moshape {

/// A spec split into its name and its key=value items.
struct ParsedSpec {
  std::string name;  ///< before the ':', trimmed, non-empty
  /// In the order given; keys are unique and non-empty, values may be empty.
  std::vector<std::pair<std::string, std::string>> parameters;
};

/// Throws InvalidArgument naming `what` (e.g. "shaping spec") and the spec when the name is
/// empty, an item is not key=value, or a key repeats.
ParsedSpec parse_spec(const std::string& spec, const std::string& what);

}  // namespace moshape
