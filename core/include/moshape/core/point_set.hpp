#pragma once
/// \file
/// Text I/O of point sets in the format moocore and the WFG tools read: whitespace-separated
/// numbers, one point per line, sets separated by one or more blank lines, '#' starts a comment.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <moshape/core/types.hpp>

namespace moshape {

/// One point set read from text.
struct PointSet {
  ObjectiveMatrix points;      ///< one row per point
  std::size_t first_line = 0;  ///< line of the set's first point, for messages
};

/// Reads every set from `in`. `source` names the input in messages ("file.txt", "<stdin>").
/// Throws ParseError("source:line: ...") on a non-number or a point whose dimension differs
/// from the first point read.
std::vector<PointSet> read_point_sets(std::istream& in, const std::string& source);

/// The same reading, handing each set to `each` as soon as its last line is read, so only one
/// set is held at a time (the memory of a file of many small sets is then reused, not touched
/// afresh page by page). Returns how many sets there were.
std::size_t for_each_point_set(std::istream& in, const std::string& source,
                               const std::function<void(PointSet&)>& each);

/// Reads a file by path; "-" means standard input.
std::vector<PointSet> read_point_sets_file(const std::string& path);

/// Writes sets in the same format with 17 significant digits, sets separated by a blank line.
void write_point_sets(std::ostream& out, const std::vector<ObjectiveMatrix>& sets);

/// Parses a reference point like "1.1 1.1 1.1" (spaces or commas). `option` names the flag:
/// errors read "--reference = '1 a' is invalid; expected numbers separated by blanks or commas
/// ('a' is not a number)".
Vector parse_point(const std::string& text, const std::string& option);

}  // namespace moshape
