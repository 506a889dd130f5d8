#pragma once
// Reading the point-set inputs of a command: files by path, "-" from the command's stdin.

#include <functional>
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

// The same sets handed to `each(source, index, set)` (index 0-based within its input) as each
// is read, one held at a time; an input without a set is refused once it ends.
void for_each_input_set(
    const std::vector<std::string>& files, Streams streams,
    const std::function<void(const std::string& source, std::size_t index, PointSet& set)>& each);

// "<source> set <i> (line <l>)", the set's 1-based index in its input and its first line, for
// warnings.
std::string set_name(const std::string& source, std::size_t index, const PointSet& set);
std::string set_name(const InputSets& input, std::size_t index);

// Throws Error naming the file, the set's first line, the point (`row`, e.g. "point" or
// "sample") and its coordinate (`column`, e.g. "objective") of the first NaN or infinite value,
// as given in the file; a command calls it for every set before it computes or prints anything.
void refuse_nonfinite(const PointSet& set, const std::string& source, const std::string& row,
                      const std::string& column);

}  // namespace moshape::cli
