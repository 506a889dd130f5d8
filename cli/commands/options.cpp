#include "options.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <ostream>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>

namespace po = boost::program_options;

namespace moshape::cli {

ParsedOptions parse_options(const std::vector<std::string>& args, po::options_description& options,
                            const std::string& positional_name) {
  options.add_options()("help,h", "show this help and exit");
  po::positional_options_description positional;
  positional.add(positional_name.c_str(), -1);
  ParsedOptions parsed;
  try {
    // Negative numbers such as -r "-1 -2" must reach the option as a value, not as a flag.
    const auto style = po::command_line_style::unix_style ^ po::command_line_style::allow_guessing;
    po::store(
        po::command_line_parser(args).options(options).positional(positional).style(style).run(),
        parsed.values);
    parsed.help = parsed.values.count("help") > 0;
    if (!parsed.help) po::notify(parsed.values);
  } catch (const po::error& error) {
    throw Error(std::string(error.what()) + " (see --help)");
  }
  return parsed;
}

void print_help(std::ostream& out, const std::string& synopsis, const std::string& about,
                const po::options_description& options) {
  // The positional collectors are plumbing, not options a user types: the synopsis shows them.
  po::options_description visible("options", 80, 40);
  for (const auto& option : options.options()) {
    const std::string& name = option->long_name();
    if (name == "input" || name == "spec" || name == "directory") continue;
    visible.add(option);
  }
  out << "usage: " << synopsis << "\n\n" << about << "\n\n" << visible;
}

std::string invalid_option(const std::string& option, const std::string& text,
                           const std::string& rule) {
  return invalid_text("", "--" + option, text, rule);
}

std::uint64_t unsigned_value(const po::variables_map& values, const std::string& name) {
  const std::string text = values[name].as<std::string>();
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) {
    throw InvalidArgument(invalid_option(
        name, text,
        "an integer in [0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]"));
  }
  return value;
}

long long integer_value(const po::variables_map& values, const std::string& name, long long minimum,
                        long long maximum) {
  const std::string& text = values[name].as<std::string>();
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || value < minimum || value > maximum) {
    const std::string rule =
        maximum == std::numeric_limits<long long>::max()
            ? "an integer >= " + std::to_string(minimum)
            : "an integer in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "]";
    throw InvalidArgument(invalid_option(name, text, rule));
  }
  return value;
}

double number_value(const po::variables_map& values, const std::string& name) {
  const std::string& text = values[name].as<std::string>();
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || !std::isfinite(value))
    throw InvalidArgument(invalid_option(name, text, "a finite number"));
  return value;
}

const std::string& choice_value(const po::variables_map& values, const std::string& name,
                                const std::vector<std::string>& choices) {
  const std::string& text = values[name].as<std::string>();
  if (std::find(choices.begin(), choices.end(), text) == choices.end())
    throw InvalidArgument(invalid_option(name, text, "one of: " + join(choices)));
  return text;
}

std::vector<std::string> input_files(const po::variables_map& values,
                                     const std::string& positional_name) {
  if (values.count(positional_name) == 0) return {"-"};
  return values[positional_name].as<std::vector<std::string>>();
}

}  // namespace moshape::cli
