#include "inputs.hpp"

#include <fstream>
#include <utility>

#include <cmath>

#include <moshape/core/errors.hpp>
#include <moshape/core/paths.hpp>
#include <moshape/core/text.hpp>

namespace moshape::cli {

void for_each_input_set(
    const std::vector<std::string>& files, Streams streams,
    const std::function<void(const std::string& source, std::size_t index, PointSet& set)>& each) {
  for (const std::string& file : files) {
    const std::string source = file == "-" ? "<stdin>" : file;
    std::size_t index = 0;
    const auto next = [&](PointSet& set) { each(source, index++, set); };
    std::size_t sets = 0;
    if (file == "-") {
      sets = for_each_point_set(streams.in, source, next);
    } else {
      refuse_directory(file, "a file of point sets");
      std::ifstream in(file);
      if (!in) throw InvalidArgument(file + ": cannot open file for reading");
      sets = for_each_point_set(in, source, next);
    }
    if (sets == 0) {
      throw Error(source +
                  ": no point set (the input is empty or holds only blank lines and "
                  "comments)");
    }
  }
}

std::vector<InputSets> read_inputs(const std::vector<std::string>& files, Streams streams) {
  std::vector<InputSets> inputs;
  for_each_input_set(files, streams,
                     [&](const std::string& source, std::size_t index, PointSet& set) {
                       if (index == 0) inputs.push_back({source, {}});
                       inputs.back().sets.push_back(std::move(set));
                     });
  return inputs;
}

std::string set_name(const std::string& source, std::size_t index, const PointSet& set) {
  return source + " set " + std::to_string(index + 1) + " (line " + std::to_string(set.first_line) +
         ")";
}

std::string set_name(const InputSets& input, std::size_t index) {
  return set_name(input.source, index, input.sets[index]);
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
