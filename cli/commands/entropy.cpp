// moshape entropy: kNN entropy estimates of sample sets.

#include <chrono>
#include <iomanip>
#include <ostream>

#include <moshape/core/entropy.hpp>
#include <moshape/core/errors.hpp>

#include "inputs.hpp"
#include "options.hpp"

namespace po = boost::program_options;

namespace moshape::cli {
namespace {

NeighbourSearch search_from_string(const std::string& text) {
  if (text == "auto") return NeighbourSearch::automatic;
  if (text == "brute-force") return NeighbourSearch::brute_force;
  if (text == "kd-tree") return NeighbourSearch::kd_tree;
  throw Error("--search: '" + text + "' is not one of: auto, brute-force, kd-tree");
}

}  // namespace

int run_entropy(const std::vector<std::string>& args, Streams streams) {
  po::options_description options("options");
  options.add_options()("k,k", po::value<int>()->default_value(5),
                        "neighbour rank: distance to the k-th nearest "
                        "other sample")(
      "estimator", po::value<std::string>()->default_value("proxy"),
      "proxy: mean log k-th distance (the paper's); kl: Kozachenko-Leonenko")(
      "floor", po::value<double>()->default_value(1e-12),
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
  EntropySettings settings;
  settings.k = values["k"].as<int>();
  settings.estimator = entropy_estimator_from_string(values["estimator"].as<std::string>());
  settings.floor = values["floor"].as<double>();
  settings.search = search_from_string(values["search"].as<std::string>());
  if (const std::string why = settings.validation_error(); !why.empty()) throw Error(why);

  const std::vector<InputSets> inputs = read_inputs(input_files(values, "input"), streams);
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
