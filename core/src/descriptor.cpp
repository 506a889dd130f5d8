#include <moshape/core/descriptor.hpp>

#include <cmath>
#include <string>

#include <moshape/core/errors.hpp>

namespace moshape {

std::string BehaviourDescriptor::validation_error() const {
  const std::string who = "descriptor '" + name + "': ";
  if (name.empty()) return "descriptor: name = '' is invalid; expected a name";
  if (lower.size() == 0) return who + "it has no components; expected at least one";
  if (lower.size() != upper.size() || components.size() != static_cast<std::size_t>(lower.size())) {
    return who + std::to_string(components.size()) + " component names, " +
           std::to_string(lower.size()) + " lower and " + std::to_string(upper.size()) +
           " upper bounds; expected one of each per component";
  }
  for (Eigen::Index k = 0; k < lower.size(); ++k) {
    const std::string& component = components[static_cast<std::size_t>(k)];
    if (!std::isfinite(lower[k]) || !std::isfinite(upper[k]) || !(lower[k] <= upper[k])) {
      return who + "bounds of " + component + " = [" + std::to_string(lower[k]) + ", " +
             std::to_string(upper[k]) + "] are invalid; expected finite lower <= upper";
    }
  }
  if (!describe) return who + "it has no describe function";
  return "";
}

void BehaviourDescriptor::validate() const {
  if (const std::string error = validation_error(); !error.empty()) throw InvalidArgument(error);
}

}  // namespace moshape
