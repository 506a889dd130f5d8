#pragma once
// Text helpers for validation messages (private to moshape_algorithms).

#include <sstream>
#include <string>

namespace moshape::detail {

// Shortest readable form: 0.9, 20, 1e-05, nan.
template <class T>
std::string format_value(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// "<who>: <field> = <value> is invalid; expected <rule>"
template <class T>
std::string invalid_field(const std::string& who, const std::string& field, const T& value,
                          const std::string& rule) {
  return who + ": " + field + " = " + format_value(value) + " is invalid; expected " + rule;
}

}  // namespace moshape::detail
