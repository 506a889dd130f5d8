#include <moshape/core/types.hpp>

#include <moshape/core/errors.hpp>

namespace moshape {

std::string to_string(Sense sense) {
  return sense == Sense::minimise ? "minimise" : "maximise";
}

Sense sense_from_string(const std::string& text) {
  if (text == "min" || text == "minimise" || text == "minimize") return Sense::minimise;
  if (text == "max" || text == "maximise" || text == "maximize") return Sense::maximise;
  throw InvalidArgument("objective sense '" + text + "' is not one of: minimise, maximise");
}

void flip_to_minimisation(ObjectiveMatrix& values, const std::vector<Sense>& senses) {
  if (static_cast<std::size_t>(values.cols()) != senses.size()) {
    throw InvalidArgument("flip_to_minimisation: " + std::to_string(values.cols()) +
                          " objective columns but " + std::to_string(senses.size()) + " senses");
  }
  for (Eigen::Index j = 0; j < values.cols(); ++j) {
    if (senses[static_cast<std::size_t>(j)] == Sense::maximise) values.col(j) = -values.col(j);
  }
}

}  // namespace moshape
