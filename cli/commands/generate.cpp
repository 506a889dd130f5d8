// moshape generate: reproducible point sets for benchmarks and demos.

#include <unistd.h>

#include <limits>
#include <ostream>

#include <moshape/core/benchmark_sets.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/point_set.hpp>
#include <moshape/core/random.hpp>

#include "options.hpp"

namespace po = boost::program_options;

namespace moshape::cli {
namespace {

// The sets are held in memory before they are written: refuse, up front and by name, sizes that
// cannot fit (instead of std::bad_alloc after a long wait).
void check_memory(unsigned long long n, unsigned long long m, unsigned long long sets) {
  const unsigned long long limit = static_cast<unsigned long long>(sysconf(_SC_PHYS_PAGES)) *
                                   static_cast<unsigned long long>(sysconf(_SC_PAGE_SIZE));
  const auto overflows = [](unsigned long long a, unsigned long long b) {
    return b != 0 && a > std::numeric_limits<unsigned long long>::max() / b;
  };
  const bool huge = overflows(n, m) || overflows(n * m, sets) || overflows(n * m * sets, 8);
  const unsigned long long bytes = huge ? 0 : n * m * sets * 8;
  if (huge || bytes > limit) {
    throw InvalidArgument("--points " + std::to_string(n) + " x --dimension " + std::to_string(m) +
                          " x --sets " + std::to_string(sets) + " values need " +
                          (huge ? std::string("more than 2^64 bytes")
                                : std::to_string(bytes / (1ull << 20)) + " MiB") +
                          " of memory, more than this machine's " +
                          std::to_string(limit / (1ull << 20)) + " MiB; expected fewer points");
  }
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
  const std::string& kind = choice_value(values, "kind", point_set_kinds());
  const auto n = static_cast<Eigen::Index>(integer_value(values, "points", 1));
  const auto m = static_cast<Eigen::Index>(integer_value(values, "dimension", 1));
  const long long sets = integer_value(values, "sets", 1);
  check_memory(static_cast<unsigned long long>(n), static_cast<unsigned long long>(m),
               static_cast<unsigned long long>(sets));
  Engine engine = make_engine(unsigned_value(values, "seed"));
  std::vector<ObjectiveMatrix> output;
  for (long long s = 0; s < sets; ++s)
    output.push_back(point_set_of_kind(kind, n, m, engine));
  write_point_sets(streams.out, output);
  return 0;
}

}  // namespace moshape::cli
