#include <moshape/core/text.hpp>

#include <charconv>

namespace moshape {

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i)
    text += (i == 0 ? "" : separator) + items[i];
  return text;
}

std::string shortest_text(double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return error == std::errc() ? std::string(buffer, end) : format_value(value);
}

std::string invalid_text(const std::string& who, const std::string& field, const std::string& text,
                         const std::string& rule) {
  return invalid_field(who, field, "'" + text + "'", rule);
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

}  // namespace moshape
