#include <moshape/core/errors.hpp>

#include <utility>

namespace moshape {

ParseError::ParseError(std::string source, std::size_t line, const std::string& problem)
    : Error(source + ":" + std::to_string(line) + ": " + problem),
      source_(std::move(source)),
      line_(line) {}

}  // namespace moshape
