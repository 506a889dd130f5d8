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

// All sets of every input, in order. Throws ParseError naming file and line, and an Error naming
// the input when it holds no point set (empty, or only blank lines and comments).
std::vector<InputSets> read_inputs(const std::vector<std::string>& files, Streams streams);

// "<source> set <i> (line <l>)", the set's 1-based index in its input and its first line, for
// warnings.
std::string set_name(const InputSets& input, std::size_t index);

}  // namespace moshape::cli
