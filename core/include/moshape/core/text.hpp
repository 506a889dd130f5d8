#pragma once
/// \file
/// Text helpers every library's messages share, so a rule is always worded one way:
///   "<who>: <field> = <value> is invalid; expected <rule>"
/// and lists are always joined one way ("a, b, c").

#include <sstream>
#include <string>
#include <vector>

namespace moshape {

/// "a, b, c" (or with another separator).
std::string join(const std::vector<std::string>& items, const std::string& separator = ", ");

/// Shortest readable form of a value for a message: 0.9, 20, 1e-05, nan.
template <class T>
std::string format_value(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

/// The shortest text that reads back as the same double (0.9, not 0.90000000000000002).
std::string shortest_text(double value);

/// "<who>: <field> = <value> is invalid; expected <rule>"; without `who` when it is empty.
template <class T>
std::string invalid_field(const std::string& who, const std::string& field, const T& value,
                          const std::string& rule) {
  return (who.empty() ? std::string() : who + ": ") + field + " = " + format_value(value) +
         " is invalid; expected " + rule;
}

/// The same with the value quoted as the user typed it: "<field> = '<text>' is invalid; ...".
std::string invalid_text(const std::string& who, const std::string& field, const std::string& text,
                         const std::string& rule);

/// Leading and trailing blanks and tabs removed.
std::string trim(const std::string& text);

}  // namespace moshape
