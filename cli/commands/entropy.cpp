// moshape entropy: kNN entropy estimates of sample sets.

#include <chrono>
#include <iomanip>
#include <limits>
#include <ostream>

#include <moshape/core/entropy.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>

#include "inputs.hpp"
#include "options.hpp"

namespace po = boost::program_options;

namespace moshape::cli {
namespace {

NeighbourSearch search_from_string(const std::string& text) {
  if (text == "brute-force") return NeighbourSearch::brute_force;
  if (text == "kd-tree") return NeighbourSearch::kd_tree;
  return NeighbourSearch::automatic;
}

}  // namespace

int run_entropy(const std::vector<std::string>& args, Streams streams) {
  po::options_description options("options");
  options.add_options()("k,k", po::value<std::string>()->default_value("5"),
                        "neighbour rank: distance to the k-th nearest "
                        "other sample")(
      "estimator", po::value<std::string>()->default_value("proxy"),
      "proxy: mean log k-th distance (the paper's); kl: Kozachenko-Leonenko")(
      "floor", po::value<std::string>()->default_value("1e-12"),
      "added to each k-th distance before the log, so duplicates stay finite")(
      "search", po::value<std::string>()->default_value("auto"),
      "neighbour search: auto, brute-force or kd-tree")(
      "time", po::bool_switch(), "print 'seconds: <s>' to stderr: computation only")(
      "input", po::value<std::vector<std::string>>(), "sample-set files ('-' = stdin)");
  const ParsedOptions parsed = parse_options(args, options, "input");
  if (parsed.help) {
    print_help(streams.out, "moshape entropy [-k K] [--estimator proxy|kl] [--floor F] [FILE...]",
               "kNN entropy estimate of each sample set (one sample per line, sets separated\n"
               "by blank lines, '#' comments; stdin when no FILE or '-'). A set with no more\n"
               "than k samples has estimate 0. Prints one value per set, 17 significant digits.",
               options);
    return 0;
  }
  const po::variables_map& values = parsed.values;
  // Every option is checked here, in the command line's terms (the library's own messages start
  // "entropy: ", which the command's prefix would double).
  EntropySettings settings;
  settings.k = static_cast<int>(integer_value(values, "k", 1, std::numeric_limits<int>::max()));
  settings.estimator =
      entropy_estimator_from_string(choice_value(values, "estimator", {"proxy", "kl"}));
  settings.floor = number_value(values, "floor");
  if (settings.floor < 0.0) {
    throw InvalidArgument(
        invalid_option("floor", values["floor"].as<std::string>(), "a finite number >= 0"));
  }
  settings.search =
      search_from_string(choice_value(values, "search", {"auto", "brute-force", "kd-tree"}));
  settings.validate();

  const std::vector<InputSets> inputs = read_inputs(input_files(values, "input"), streams);
  // Every set is checked before anything is printed, so a bad set 3 leaves no output behind.
  for (const InputSets& input : inputs) {
    for (const PointSet& set : input.sets)
      refuse_nonfinite(set, input.source, "sample", "coordinate");
  }
  // Sets with N <= k have no k-th neighbour: their estimate is 0. One warning names them all.
  std::vector<std::string> too_small;
  for (const InputSets& input : inputs) {
    for (std::size_t i = 0; i < input.sets.size(); ++i) {
      if (input.sets[i].points.rows() <= settings.k) too_small.push_back(set_name(input, i));
    }
  }
  if (!too_small.empty()) {
    streams.err << "moshape entropy: warning: estimate 0 for " << join(too_small, "; ")
                << ": no more than k = " << settings.k << " samples\n";
  }
  std::chrono::duration<double> seconds{0};
  streams.out << std::setprecision(17);
  for (const InputSets& input : inputs) {
    for (const PointSet& set : input.sets) {
      const auto start = std::chrono::steady_clock::now();
      const double value = knn_entropy(set.points, settings);
      seconds += std::chrono::steady_clock::now() - start;
      streams.out << value << '\n';
    }
  }
  if (values["time"].as<bool>()) streams.err << "seconds: " << seconds.count() << '\n';
  return 0;
}

}  // namespace moshape::cli
