#include <moshape/core/point_set.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string_view>
#include <utility>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>

namespace moshape {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Parses one number token fully; std::from_chars is locale-independent and fast.
bool parse_number(std::string_view token, double& value) {
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') ++first;  // from_chars rejects a leading '+'
  auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last;
}

// Accumulates the rows of the set being read.
struct SetBuilder {
  std::vector<double> values;
  Eigen::Index dimension = 0;
  std::size_t first_line = 0;

  bool empty() const { return values.empty(); }
  PointSet finish() {
    PointSet set;
    const Eigen::Index rows = static_cast<Eigen::Index>(values.size()) / dimension;
    set.points = Eigen::Map<ObjectiveMatrix>(values.data(), rows, dimension);
    set.first_line = first_line;
    values.clear();
    first_line = 0;
    return set;
  }
};

// Calls `line(begin, end)` for every line of `in`, without its '\n', reading 64 KiB at a time
// into one reused buffer: a getline per line was most of `moshape hv`'s time on a file of
// small sets, and reading the whole file into one growing string paid a page fault per new page.
template <class Line>
void for_each_line(std::istream& in, Line&& line) {
  std::vector<char> buffer(std::size_t{1} << 16);
  std::size_t kept = 0;  // the start of an unfinished line, at the buffer's front
  for (;;) {
    if (kept == buffer.size()) buffer.resize(2 * buffer.size());
    in.read(buffer.data() + kept, static_cast<std::streamsize>(buffer.size() - kept));
    const auto got = static_cast<std::size_t>(in.gcount());
    const char* cursor = buffer.data();
    const char* const end = cursor + kept + got;
    if (got == 0) {
      if (kept > 0) line(cursor, end);
      return;
    }
    while (const char* newline = static_cast<const char*>(
               std::memchr(cursor, '\n', static_cast<std::size_t>(end - cursor)))) {
      line(cursor, newline);
      cursor = newline + 1;
    }
    kept = static_cast<std::size_t>(end - cursor);
    std::memmove(buffer.data(), cursor, kept);
  }
}

}  // namespace

std::vector<PointSet> read_point_sets(std::istream& in, const std::string& source) {
  std::vector<PointSet> sets;
  for_each_point_set(in, source, [&](PointSet& set) { sets.push_back(std::move(set)); });
  return sets;
}

std::size_t for_each_point_set(std::istream& in, const std::string& source,
                               const std::function<void(PointSet&)>& each) {
  std::size_t sets = 0;
  SetBuilder current;
  const auto hand_over = [&] {
    PointSet set = current.finish();
    ++sets;
    each(set);
  };
  Eigen::Index dimension = 0;  // of the first point read; every point must match it
  std::size_t line_number = 0;
  for_each_line(in, [&](const char* begin, const char* line_end) {
    ++line_number;
    const char* hash = static_cast<const char*>(
        std::memchr(begin, '#', static_cast<std::size_t>(line_end - begin)));
    const char* end = hash ? hash : line_end;
    Eigen::Index size = 0;
    for (const char* pos = begin;;) {
      while (pos < end && is_space(*pos))
        ++pos;
      if (pos == end) break;
      const char* token_end = pos;
      while (token_end < end && !is_space(*token_end))
        ++token_end;
      double value = 0.0;
      if (!parse_number({pos, static_cast<std::size_t>(token_end - pos)}, value)) {
        throw ParseError(source, line_number,
                         "'" + std::string(pos, token_end) + "' is not a number");
      }
      current.values.push_back(value);
      ++size;
      pos = token_end;
    }
    if (size == 0) {
      // A blank line ends a set; a comment-only line does not.
      const bool blank = hash == nullptr && std::all_of(begin, line_end, is_space);
      if (blank && !current.empty()) hand_over();
      return;
    }
    if (dimension == 0) dimension = size;
    if (size != dimension) {
      throw ParseError(source, line_number,
                       "point has " + std::to_string(size) + " values, expected " +
                           std::to_string(dimension) + " like the first point");
    }
    if (current.first_line == 0) {
      current.dimension = dimension;
      current.first_line = line_number;
    }
  });
  if (in.bad()) throw ParseError(source, line_number, "read error");
  if (!current.empty()) hand_over();
  return sets;
}

std::vector<PointSet> read_point_sets_file(const std::string& path) {
  if (path == "-") return read_point_sets(std::cin, "<stdin>");
  std::ifstream file(path);
  if (!file) throw InvalidArgument(path + ": cannot open file for reading");
  return read_point_sets(file, path);
}

void write_point_sets(std::ostream& out, const std::vector<ObjectiveMatrix>& sets) {
  const auto old_precision = out.precision(std::numeric_limits<double>::max_digits10);
  for (std::size_t s = 0; s < sets.size(); ++s) {
    if (s > 0) out << '\n';
    const ObjectiveMatrix& points = sets[s];
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      for (Eigen::Index j = 0; j < points.cols(); ++j)
        out << (j ? " " : "") << points(i, j);
      out << '\n';
    }
  }
  out.precision(old_precision);
}

Vector parse_point(const std::string& text, const std::string& option) {
  const std::string point_rule = "numbers separated by blanks or commas";
  std::string spaced = text;
  for (char& c : spaced) {
    if (c == ',') c = ' ';
  }
  std::istringstream in(spaced);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    double value = 0.0;
    if (!parse_number(token, value)) {
      // from_chars says which: a number beyond double's range, or not a number at all.
      const char* first = token.data() + (!token.empty() && token[0] == '+' ? 1 : 0);
      const bool out_of_range = std::from_chars(first, token.data() + token.size(), value).ec ==
                                std::errc::result_out_of_range;
      throw InvalidArgument(invalid_text(
          "", option, text,
          point_rule + (out_of_range ? " within double's range ('" + token + "' is out of range)"
                                     : " ('" + token + "' is not a number)")));
    }
    if (!std::isfinite(value)) {
      throw InvalidArgument(
          invalid_text("", option, text, point_rule + " ('" + token + "' is not finite)"));
    }
    values.push_back(value);
  }
  if (values.empty()) throw InvalidArgument(invalid_text("", option, text, point_rule));
  return Eigen::Map<Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace moshape
