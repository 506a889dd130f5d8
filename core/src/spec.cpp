#include <moshape/core/spec.hpp>

#include <algorithm>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>

namespace moshape {

ParsedSpec parse_spec(const std::string& spec, const std::string& what) {
  ParsedSpec parsed;
  const auto colon = spec.find(':');
  parsed.name = trim(spec.substr(0, colon));
  if (parsed.name.empty()) {
    throw InvalidArgument(what + " '" + spec +
                          "' has no name; expected name or name:key=value,...");
  }
  if (colon == std::string::npos) return parsed;
  const std::string list = spec.substr(colon + 1);
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t comma = std::min(list.find(',', begin), list.size());
    const std::string item = list.substr(begin, comma - begin);
    begin = comma + 1;
    const auto equals = item.find('=');
    const std::string key = trim(item.substr(0, equals));
    if (equals == std::string::npos || key.empty()) {
      throw InvalidArgument(what + " '" + spec + "': '" + item + "' is not of the form key=value");
    }
    const bool repeated =
        std::any_of(parsed.parameters.begin(), parsed.parameters.end(),
                    [&](const std::pair<std::string, std::string>& p) { return p.first == key; });
    if (repeated) throw InvalidArgument(what + " '" + spec + "' gives '" + key + "' twice");
    parsed.parameters.emplace_back(key, trim(item.substr(equals + 1)));
  }
  return parsed;
}

}  // namespace moshape
