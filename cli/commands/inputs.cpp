#include "inputs.hpp"

#include <fstream>

#include <cmath>

#include <moshape/core/errors.hpp>
#include <moshape/core/paths.hpp>
#include <moshape/core/text.hpp>

namespace moshape::cli {

std::vector<InputSets> read_inputs(const std::vector<std::string>& files, Streams streams) {
  std::vector<InputSets> inputs;
  for (const std::string& file : files) {
    if (file == "-") {
      inputs.push_back({"<stdin>", read_point_sets(streams.in, "<stdin>")});
      continue;
    }
    refuse_directory(file, "a file of point sets");
    std::ifstream in(file);
    if (!in) throw InvalidArgument(file + ": cannot open file for reading");
    inputs.push_back({file, read_point_sets(in, file)});
  }
  for (const InputSets& input : inputs) {
    if (input.sets.empty()) {
      throw Error(input.source +
                  ": no point set (the input is empty or holds only blank lines and "
                  "comments)");
    }
  }
  return inputs;
}

std::string set_name(const InputSets& input, std::size_t index) {
  return input.source + " set " + std::to_string(index + 1) + " (line " +
         std::to_string(input.sets[index].first_line) + ")";
}

void refuse_nonfinite(const PointSet& set, const std::string& source, const std::string& row,
                      const std::string& column) {
  if (set.points.allFinite()) return;
  for (Eigen::Index p = 0; p < set.points.rows(); ++p) {
    for (Eigen::Index j = 0; j < set.points.cols(); ++j) {
      if (std::isfinite(set.points(p, j))) continue;
      throw Error(source + ":" + std::to_string(set.first_line) + ": " + row + " " +
                  std::to_string(p + 1) + " of the set starting here has " + column + " " +
                  std::to_string(j + 1) + " = " + format_value(set.points(p, j)) +
                  "; expected finite numbers");
    }
  }
}

}  // namespace moshape::cli
