// moshape hv: exact hypervolume of point sets.

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <ostream>
#include <sstream>

#include <moshape/core/errors.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/text.hpp>

#include "inputs.hpp"
#include "options.hpp"

namespace po = boost::program_options;

namespace moshape::cli {
namespace {

constexpr HypervolumeAlgorithm all_algorithms[] = {
    HypervolumeAlgorithm::automatic,  HypervolumeAlgorithm::sweep_2d,
    HypervolumeAlgorithm::sweep_3d,   HypervolumeAlgorithm::hv4d,
    HypervolumeAlgorithm::wfg,        HypervolumeAlgorithm::qhv,
    HypervolumeAlgorithm::brute_force};

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (auto algorithm : all_algorithms)
    names.push_back(to_string(algorithm));
  return names;
}

HypervolumeAlgorithm algorithm_option(const po::variables_map& values) {
  const std::string& text = choice_value(values, "algorithm", algorithm_names());
  for (auto algorithm : all_algorithms) {
    if (to_string(algorithm) == text) return algorithm;
  }
  return HypervolumeAlgorithm::automatic;  // not reached: choice_value checked the name
}

void check_dimension(const PointSet& set, const std::string& source, const Vector& reference) {
  if (set.points.cols() != reference.size()) {
    throw ParseError(source, set.first_line,
                     "point has " + std::to_string(set.points.cols()) +
                         " values but the reference point has " + std::to_string(reference.size()));
  }
}

// Finite points and reference, but a volume beyond double's range (say 1e308 squared).
[[noreturn]] void refuse_overflow(const std::string& source, const PointSet& set,
                                  const std::string& what) {
  throw Error(source + ":" + std::to_string(set.first_line) + ": computing the " + what +
              " of this set overflows a double; expected objectives and a reference point whose "
              "box volumes stay below about 1.8e308 (rescale them)");
}

// `value` and a newline as `ostream << setprecision(17)` writes it (%.17g), by std::to_chars.
void append_value(std::string& out, double value) {
  char digits[32];
  const auto written =
      std::to_chars(digits, digits + sizeof digits, value, std::chars_format::general, 17);
  out.append(digits, written.ptr);
  out += '\n';
}

// True when some point is strictly better than the reference in every (minimised) objective,
// the only way a set gets a hypervolume above 0.
bool some_point_dominates(const ObjectiveMatrix& points, const Vector& reference) {
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if ((points.row(i).transpose().array() < reference.array()).all()) return true;
  }
  return false;
}

// --maximise: every objective when given alone, else one flag per objective (0/1, true/false,
// separated by blanks or commas), as moocore's Python package takes `maximise`.
std::vector<Sense> maximise_senses(const po::variables_map& values, Eigen::Index objectives) {
  const auto m = static_cast<std::size_t>(objectives);
  if (values.count("maximise") == 0) return std::vector<Sense>(m, Sense::minimise);
  const std::string text = values["maximise"].as<std::string>();
  if (text == "all") return std::vector<Sense>(m, Sense::maximise);
  std::vector<Sense> senses;
  std::string flags = text;
  for (char& c : flags) {
    if (c == ',') c = ' ';
  }
  std::istringstream words(flags);
  for (std::string word; words >> word;) {
    if (word == "1" || word == "true") {
      senses.push_back(Sense::maximise);
    } else if (word == "0" || word == "false") {
      senses.push_back(Sense::minimise);
    } else {
      senses.clear();
      break;
    }
  }
  if (senses.size() != m) {
    throw Error("--maximise = '" + text + "' is invalid; expected no value (every objective " +
                "maximised) or one flag per objective (" + std::to_string(m) +
                " here), each 0/1 or true/false, e.g. --maximise=0,1,0");
  }
  return senses;
}

// The wall and processor time of the computations alone, under --time. Off, it reads no clock:
// a processor-time reading is a system call of about a microsecond here, as long as a 50-point
// 2-D set takes.
class ComputeClock {
 public:
  explicit ComputeClock(bool on) : on_(on) {}
  void start() {
    if (!on_) return;
    wall_start_ = std::chrono::steady_clock::now();
    cpu_start_ = std::clock();
  }
  void stop() {
    if (!on_) return;
    wall_ += std::chrono::steady_clock::now() - wall_start_;
    cpu_ticks_ += std::clock() - cpu_start_;
  }
  void report(std::ostream& err) const {
    if (!on_) return;
    err << "seconds: " << wall_.count() << '\n'
        << "cpu_seconds: " << static_cast<double>(cpu_ticks_) / CLOCKS_PER_SEC << '\n';
  }

 private:
  bool on_;
  std::chrono::duration<double> wall_{0};
  std::chrono::steady_clock::time_point wall_start_;
  std::clock_t cpu_ticks_ = 0;
  std::clock_t cpu_start_ = 0;
};

// What every set is computed with: the reference and senses (flipped to minimisation), the
// word for "better" in warnings, and the computation asked for.
struct SetJob {
  const Vector& reference;
  const std::vector<Sense>& senses;
  const char* better;
  bool contributions;
  HypervolumeAlgorithm algorithm;
};

// Checks one set, computes it and appends its value(s) to `results`; a hypervolume of 0 stays,
// with a word on why in `warnings` (a reference on the wrong side is a common slip).
void compute_set(const SetJob& job, const std::string& source, std::size_t index, PointSet& set,
                 ComputeClock& clock, std::string& results, std::string& warnings) {
  check_dimension(set, source, job.reference);
  refuse_nonfinite(set, source, "point", "objective");
  flip_to_minimisation(set.points, job.senses);
  if (!some_point_dominates(set.points, job.reference)) {
    warnings += "moshape hv: warning: " + set_name(source, index, set) +
                ": hypervolume 0: no point is strictly " + job.better +
                " than the reference point in every objective\n";
  }
  clock.start();
  if (job.contributions) {
    const Vector values_per_point = hypervolume_contributions(set.points, job.reference);
    clock.stop();
    if (!values_per_point.allFinite()) refuse_overflow(source, set, "contributions");
    for (Eigen::Index i = 0; i < values_per_point.size(); ++i)
      append_value(results, values_per_point[i]);
    results += '\n';
  } else {
    const double value = hypervolume(set.points, job.reference, job.algorithm);
    clock.stop();
    if (!std::isfinite(value)) refuse_overflow(source, set, "hypervolume");
    append_value(results, value);
  }
}

}  // namespace

int run_hv(const std::vector<std::string>& args, Streams streams) {
  po::options_description options("options");
  options.add_options()("reference,r", po::value<std::string>(),
                        "reference point, e.g. -r \"1.1 1.1\" (required)")(
      "maximise", po::value<std::string>()->implicit_value("all"),
      "objectives that are maximised (points and reference in their own sense): alone, every "
      "one; --maximise=0,1,0 one flag per objective; default: all minimised")(
      "contributions", po::bool_switch(),
      "print each point's exclusive contribution (one "
      "line per point) instead of one value per set")(
      "algorithm", po::value<std::string>()->default_value("automatic"),
      ("one of: " + join(algorithm_names())).c_str())(
      "time", po::bool_switch(),
      "print 'seconds: <s>' (wall) and 'cpu_seconds: <s>' (processor time, as "
      "moocore's hv reports it) to stderr: computation only, parsing excluded")(
      "input", po::value<std::vector<std::string>>(), "point-set files ('-' = stdin)");
  // A bare --maximise never takes the next word (a file) as its flags: those need '='.
  std::vector<std::string> words = args;
  std::replace(words.begin(), words.end(), std::string("--maximise"),
               std::string("--maximise=all"));
  const ParsedOptions parsed = parse_options(words, options, "input");
  if (parsed.help) {
    print_help(streams.out, "moshape hv -r \"R1 R2 ...\" [--maximise[=FLAGS]] [--time] [FILE...]",
               "Exact hypervolume of each point set. Input: whitespace-separated numbers, one\n"
               "point per line, sets separated by blank lines, '#' comments (moocore/WFG format);\n"
               "stdin when no FILE or '-'. Prints one value per set, 17 significant digits.",
               options);
    return 0;
  }
  const po::variables_map& values = parsed.values;
  if (values.count("reference") == 0) {
    throw Error("missing reference point: give -r \"R1 R2 ...\" with one value per objective");
  }
  Vector reference = parse_point(values["reference"].as<std::string>(), "--reference");
  const std::vector<Sense> senses = maximise_senses(values, reference.size());
  const auto maximised = [&](Sense sense) { return sense == Sense::maximise; };
  const char* better = std::all_of(senses.begin(), senses.end(), maximised)   ? "greater"
                       : std::any_of(senses.begin(), senses.end(), maximised) ? "better"
                                                                              : "less";
  for (Eigen::Index k = 0; k < reference.size(); ++k) {
    if (senses[static_cast<std::size_t>(k)] == Sense::maximise) reference[k] = -reference[k];
  }

  ComputeClock clock(values["time"].as<bool>());
  const SetJob job{reference, senses, better, values["contributions"].as<bool>(),
                   algorithm_option(values)};
  // Each set is checked and computed as soon as it is read, one held at a time (a file of many
  // small sets then reuses its memory instead of touching fresh pages), and everything is kept
  // until the end: a bad set anywhere prints nothing, not even the warnings before it.
  std::string results;
  std::string warnings;
  for_each_input_set(input_files(values, "input"), streams,
                     [&](const std::string& source, std::size_t index, PointSet& set) {
                       compute_set(job, source, index, set, clock, results, warnings);
                     });
  streams.err << warnings;
  streams.out << results;
  clock.report(streams.err);
  return 0;
}

}  // namespace moshape::cli
