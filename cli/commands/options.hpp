#pragma once
// Shared Boost.program_options plumbing for the moshape commands.

#include <boost/program_options.hpp>
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include <moshape/cli/cli.hpp>

namespace moshape::cli {

struct ParsedOptions {
  boost::program_options::variables_map values;
  bool help = false;  // --help was given; the caller prints usage and returns 0
};

// Parses args against `options` (a --help flag is added) with `positional_name` collecting
// the remaining arguments. Unknown options and bad values throw an Error naming the option.
ParsedOptions parse_options(const std::vector<std::string>& args,
                            boost::program_options::options_description& options,
                            const std::string& positional_name);

// Usage text: one synopsis line, a paragraph, then every option but the positional collectors
// ("input", "spec", "directory": the synopsis shows those arguments).
void print_help(std::ostream& out, const std::string& synopsis, const std::string& about,
                const boost::program_options::options_description& options);

// The one form of every option error: "--<option> = '<text>' is invalid; expected <rule>",
// `text` as the user typed it (e.g. invalid_option("seed", "-3", "an integer in [0, 2^64)")).
std::string invalid_option(const std::string& option, const std::string& text,
                           const std::string& rule);

// Option `name`, declared as po::value<std::string>(), as a non-negative integer. Counts and seeds
// are read as text and parsed here because Boost reads "-3" into an unsigned variable as
// 2^64 - 3. Throws an Error naming the option, the value and what was expected.
std::uint64_t unsigned_value(const boost::program_options::variables_map& values,
                             const std::string& name);

// Option `name`, declared as po::value<std::string>(), as an integer in [minimum, maximum],
// read exactly (no "1e3", no "5.0"). Throws InvalidArgument in the form of invalid_option.
long long integer_value(const boost::program_options::variables_map& values,
                        const std::string& name, long long minimum,
                        long long maximum = std::numeric_limits<long long>::max());

// Option `name` (a string option) as a finite number.
double number_value(const boost::program_options::variables_map& values, const std::string& name);

// Option `name` (a string option) when it is one of `choices`.
const std::string& choice_value(const boost::program_options::variables_map& values,
                                const std::string& name, const std::vector<std::string>& choices);

// The input files of a command: the positional list, or "-" (stdin) when it is empty.
std::vector<std::string> input_files(const boost::program_options::variables_map& values,
                                     const std::string& positional_name);

}  // namespace moshape::cli
