// moshape generate: reproducible point sets for benchmarks and demos.

#include <ostream>

#include <moshape/core/benchmark_sets.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/point_set.hpp>
#include <moshape/core/random.hpp>

#include "options.hpp"

namespace po = boost::program_options;

namespace moshape::cli {
namespace {

ObjectiveMatrix sample_set(const std::string& kind, Eigen::Index n, Eigen::Index m,
                           Engine& engine) {
  if (kind == "sphere") return sphere_front_sample(n, m, engine);
  ObjectiveMatrix points(n, m);
  if (kind == "gaussian") {
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < m; ++j)
        points(i, j) = standard_normal(engine);
    }
  } else {
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < m; ++j)
        points(i, j) = uniform01(engine);
    }
  }
  return points;
}

}  // namespace

int run_generate(const std::vector<std::string>& args, Streams streams) {
  po::options_description options("options");
  options.add_options()(
      "kind", po::value<std::string>()->default_value("sphere"),
      "sphere: |N(0,1)| vectors x mapped to 1 - x/||x|| (mutually non-dominated, the\n"
      "hypervolume benchmark input); gaussian: N(0,1) samples; uniform: U[0,1) samples")(
      "points,n", po::value<std::string>()->default_value("1000"), "points per set")(
      "dimension,m", po::value<std::string>()->default_value("3"), "values per point")(
      "sets", po::value<std::string>()->default_value("1"), "number of sets")(
      "seed", po::value<std::string>()->default_value("1"), "random seed")(
      "input", po::value<std::vector<std::string>>(), "(no positional arguments)");
  const ParsedOptions parsed = parse_options(args, options, "input");
  if (parsed.help) {
    print_help(streams.out, "moshape generate [--kind K] [-n N] [-m M] [--sets S] [--seed S]",
               "Writes point sets to stdout in the moocore/WFG text format. The same seed\n"
               "always gives the same sets.",
               options);
    return 0;
  }
  const po::variables_map& values = parsed.values;
  if (values.count("input")) throw Error("generate takes no positional arguments");
  const std::string& kind = choice_value(values, "kind", {"sphere", "gaussian", "uniform"});
  const auto n = static_cast<Eigen::Index>(integer_value(values, "points", 1));
  const auto m = static_cast<Eigen::Index>(integer_value(values, "dimension", 1));
  const long long sets = integer_value(values, "sets", 1);
  Engine engine = make_engine(unsigned_value(values, "seed"));
  std::vector<ObjectiveMatrix> output;
  for (long long s = 0; s < sets; ++s)
    output.push_back(sample_set(kind, n, m, engine));
  write_point_sets(streams.out, output);
  return 0;
}

}  // namespace moshape::cli
