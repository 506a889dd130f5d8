#pragma once
// Counts given on the benchmark programs' command lines. Boost.program_options reads "-3" into an
// unsigned variable as a huge number, so counts are read signed and checked here.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace moshape::benchmarks {

// `value` of option --`name` as a count; throws naming the option and value unless it is >= 1.
inline std::size_t positive_count(const char* name, long long value) {
  if (value < 1) {
    throw std::invalid_argument(std::string("--") + name + " " + std::to_string(value) +
                                " is invalid; expected a positive integer");
  }
  return static_cast<std::size_t>(value);
}

}  // namespace moshape::benchmarks
