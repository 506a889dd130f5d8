#pragma once
// Command lines of the benchmark programs, parsed with Boost.program_options.
#include <cstddef>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include <boost/program_options.hpp>

namespace moshape::benchmarks {

// Parses into the variables `description` binds and returns what was given; nothing after
// printing --help. Throws Boost's errors, which name the option and the bad value.
inline std::optional<boost::program_options::variables_map> parse_command_line(
    int argc, char** argv, const boost::program_options::options_description& description) {
  namespace po = boost::program_options;
  po::variables_map values;
  po::store(po::parse_command_line(argc, argv, description), values);
  if (values.count("help") != 0) {
    std::cout << description;
    return std::nullopt;
  }
  po::notify(values);
  return values;
}

// Counts: Boost reads "-3" into an unsigned variable as a huge number, so they are read signed
// and checked here. `value` of option --`name` as a count; throws naming the option and value
// unless it is in [1, largest].
inline std::size_t positive_count(const char* name, long long value,
                                  long long largest = std::numeric_limits<long long>::max()) {
  if (value < 1 || value > largest) {
    const std::string expected = largest == std::numeric_limits<long long>::max()
                                     ? "a positive integer"
                                     : "an integer in [1, " + std::to_string(largest) + "]";
    throw std::invalid_argument(std::string("--") + name + " " + std::to_string(value) +
                                " is invalid; expected " + expected);
  }
  return static_cast<std::size_t>(value);
}

}  // namespace moshape::benchmarks
