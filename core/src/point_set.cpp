#include <moshape/core/point_set.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string_view>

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
    return set;
  }
};

}  // namespace

std::vector<PointSet> read_point_sets(std::istream& in, const std::string& source) {
  std::vector<PointSet> sets;
  SetBuilder current;
  Eigen::Index dimension = 0;  // of the first point read; every point must match it
  std::string line;
  std::size_t line_number = 0;
  std::vector<double> row;
  while (std::getline(in, line)) {
    ++line_number;
    std::string_view text(line);
    if (auto hash = text.find('#'); hash != std::string_view::npos) text = text.substr(0, hash);
    row.clear();
    std::size_t pos = 0;
    while (pos < text.size()) {
      while (pos < text.size() && is_space(text[pos]))
        ++pos;
      if (pos == text.size()) break;
      std::size_t end = pos;
      while (end < text.size() && !is_space(text[end]))
        ++end;
      const std::string_view token = text.substr(pos, end - pos);
      double value = 0.0;
      if (!parse_number(token, value)) {
        throw ParseError(source, line_number, "'" + std::string(token) + "' is not a number");
      }
      row.push_back(value);
      pos = end;
    }
    if (row.empty()) {
      // A blank line ends a set; a comment-only line does not.
      const bool blank = line.find_first_not_of(" \t\r\v\f") == std::string::npos;
      if (blank && !current.empty()) sets.push_back(current.finish());
      continue;
    }
    const auto size = static_cast<Eigen::Index>(row.size());
    if (dimension == 0) dimension = size;
    if (size != dimension) {
      throw ParseError(source, line_number,
                       "point has " + std::to_string(size) + " values, expected " +
                           std::to_string(dimension) + " like the first point");
    }
    if (current.empty()) {
      current.dimension = dimension;
      current.first_line = line_number;
    }
    current.values.insert(current.values.end(), row.begin(), row.end());
  }
  if (in.bad()) throw ParseError(source, line_number, "read error");
  if (!current.empty()) sets.push_back(current.finish());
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
