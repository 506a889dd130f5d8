#pragma once
// Reading the point-set inputs of a command: files by path, "-" from the command's stdin.

#include <string>
#include <vector>

#include <moshape/cli/cli.hpp>
#include <moshape/core/point_set.hpp>

namespace moshape::cli {

struct InputSets {
  std::string source;  // file name or "<stdin>", for messages
  std::vector<PointSet> sets;
};

// All sets of every input, in order. Throws ParseError naming file and line.
std::vector<InputSets> read_inputs(const std::vector<std::string>& files, Streams streams);

}  // namespace moshape::cli
