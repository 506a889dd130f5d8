// moshape run: one optimisation run, written to an output directory.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <optional>
#include <ostream>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>
#include <moshape/runs/registries.hpp>
#include <moshape/runs/single_run.hpp>
#include <moshape/shaping/plugin.hpp>

#include "options.hpp"
#include "signals.hpp"

namespace po = boost::program_options;

namespace moshape::cli {
namespace {

// The options of `moshape run`: --config, --out, and one flag per run setting (run_fields()).
po::options_description run_options() {
  po::options_description options("options");
  options.add_options()("config", po::value<std::string>(),
                        "start from this run.yaml (e.g. a previous run's); flags given here "
                        "override it")("out", po::value<std::string>(),
                                       "output directory (required; must not hold a run)")(
      "log-every", po::value<std::string>(),
      "keep every N-th generation in generations.csv (and the last); the entropy and the "
      "declared metrics are then computed only for those (default: 1, every generation)");
  const RunConfig defaults;
  for (const RunField& field : run_fields()) {
    std::string help = field.help;
    const std::vector<std::string> value = field.get(defaults);
    if (!field.list && !value[0].empty()) help += " (default: " + value[0] + ")";
    if (field.list && field.flag == "plugin") {
      options.add_options()(field.flag.c_str(), po::value<std::vector<std::string>>(),
                            help.c_str());
    } else {
      options.add_options()(field.flag.c_str(), po::value<std::string>(), help.c_str());
    }
  }
  options.add_options()("input", po::value<std::vector<std::string>>(),
                        "(no positional arguments)");
  return options;
}

// Numbers separated by blanks or commas, as --reference takes them.
std::vector<std::string> split_numbers(const std::string& text) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  while ((begin = text.find_first_not_of(" \t,", begin)) != std::string::npos) {
    const std::size_t end = std::min(text.find_first_of(" \t,", begin), text.size());
    items.push_back(text.substr(begin, end - begin));
    begin = end;
  }
  return items;
}

// Copies every flag the user gave onto `config`. An evaluation budget alone replaces the
// default generation limit, but not one that a --config file set.
// Returns the run.yaml keys of the flags given.
std::vector<std::string> apply_flags(const po::variables_map& v, RunConfig& config,
                                     bool from_file) {
  std::vector<std::string> given;
  for (const RunField& field : run_fields()) {
    if (!v.count(field.flag)) continue;
    given.push_back(field.key);
    std::vector<std::string> items;
    if (field.list && field.flag == "plugin") {
      items = v[field.flag].as<std::vector<std::string>>();
    } else if (field.list) {
      items = split_numbers(v[field.flag].as<std::string>());
    } else {
      items = {v[field.flag].as<std::string>()};
    }
    field.set(config, items, "--" + field.flag);
  }
  if (v.count("evaluations") && !v.count("generations") && !from_file) config.generations = 0;
  return given;
}

// A one-line progress display, redrawn at most five times a second.
class ProgressLine {
 public:
  ProgressLine(std::ostream& err, std::size_t generations)
      : err_(err), generations_(generations), start_(std::chrono::steady_clock::now()) {}

  void operator()(const GenerationStats& stats) {
    best_ = std::max(best_, stats.hypervolume);
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(200) && stats.generation != generations_) return;
    last_ = now;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    err_ << "\rgeneration " << stats.generation;
    if (generations_ > 0) err_ << '/' << generations_;
    err_ << "  evaluations " << stats.evaluations << "  best hypervolume " << std::setprecision(6)
         << best_ << "  " << std::setprecision(3)
         << (seconds > 0 ? stats.generation / seconds : 0.0) << " gen/s   " << std::flush;
  }
  void finish() { err_ << '\n'; }

 private:
  std::ostream& err_;
  std::size_t generations_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_{};
  double best_ = -1.0;
};

// `moshape shapers / algorithms / problems [--plugin PATH...]`: loads the plug-ins into the
// built-in registries and prints what `describe` gives of them.
int list_components(const std::vector<std::string>& args, Streams streams,
                    const std::string& command, const std::string& about,
                    const std::function<std::string(const Registries&)>& describe) {
  po::options_description options("options");
  options.add_options()("plugin", po::value<std::vector<std::string>>(),
                        "also load this plug-in (repeatable)");
  const ParsedOptions parsed = parse_options(args, options, "plugin");
  if (parsed.help) {
    print_help(streams.out, "moshape " + command + " [--plugin PATH...]", about, options);
    return 0;
  }
  Registries registries = builtin_registries();
  if (parsed.values.count("plugin")) {
    for (const auto& path : parsed.values["plugin"].as<std::vector<std::string>>())
      load_plugin(path, registries);
  }
  streams.out << describe(registries);
  return 0;
}

}  // namespace

int run_run(const std::vector<std::string>& args, Streams streams) {
  po::options_description options = run_options();
  const ParsedOptions parsed = parse_options(args, options, "input");
  if (parsed.help) {
    print_help(streams.out,
               "moshape run --problem zdt1 --algorithm nsga2 --population 100 --generations 250 "
               "--seed 1 --shaping none --threads 1 --out DIR",
               "One optimisation run. Writes DIR/front.csv (final non-dominated set, raw\n"
               "objectives in the problem's sense), DIR/genomes.csv (their decision vectors),\n"
               "DIR/generations.csv (generation,evaluations,hypervolume,front_size,seconds,\n"
               "refinement_evaluations,refinement_nonfinite,entropy; written as the run goes;\n"
               "front_size counts distinct objective vectors; front.csv lists each once) and\n"
               "DIR/run.yaml (the resolved configuration: `--config DIR/run.yaml` reruns it from\n"
               "anywhere), and for rover scenarios DIR/trajectories.csv (member,step,rover,x,y of\n"
               "the front) and DIR/scenario.yaml (a copy of the scenario file). DIR is checked\n"
               "before the run starts and appears only when the run is complete.\n"
               "Shows progress on stderr when it is a terminal.",
               options);
    return 0;
  }
  const po::variables_map& values = parsed.values;
  if (values.count("input")) throw Error("run takes no positional arguments (see --help)");
  if (values.count("out") == 0) throw Error("missing --out DIR: where the run's files go");
  // A run.yaml holds everything; otherwise a rover scenario starts from the paper's settings.
  const bool from_file = values.count("config") > 0;
  RunConfig config = from_file ? read_run_config(values["config"].as<std::string>())
                     : values.count("scenario")
                         ? RunConfig::rover_defaults(values["scenario"].as<std::string>())
                         : RunConfig{};
  const std::vector<std::string> given = apply_flags(values, config, from_file);
  if (const std::string clash = spec_setting_conflict(config, given); !clash.empty()) {
    // Name the settings as they were typed: --population, not population.
    std::string worded = clash;
    for (const std::string& key : given) {
      const std::string flag = "--" + find_run_field(key)->flag;
      if (const auto at = worded.find(" and " + key + " = "); at != std::string::npos)
        worded.replace(at + 5, key.size(), flag);
    }
    throw Error(worded);
  }

  const auto log_every = static_cast<std::size_t>(
      values.count("log-every") ? integer_value(values, "log-every", 1) : 1);
  Registries registries = builtin_registries();
  load_run_plugins(config, registries);
  const ResolvedRun run = resolve_run(config, registries);
  for (const std::string& warning : run.warnings)
    streams.err << "moshape run: warning: " << warning << '\n';
  ProgressLine progress(streams.err, config.generations);
  const std::string out = values["out"].as<std::string>();
  const RunCheckpoints checkpoints{checkpoint_path(out), run.config.checkpoint_every,
                                   &cancel_on_signals()};
  if (std::filesystem::exists(checkpoints.path) && !std::filesystem::exists(out))
    streams.err << "moshape run: resuming from " << checkpoints.path << '\n';
  SingleRunOutcome outcome;
  try {
    outcome = run_into_directory(run, out,
                                 streams.interactive ? Observer(std::ref(progress)) : Observer{},
                                 log_every, checkpoints);
  } catch (const RunCancelled& cancelled) {
    if (streams.interactive) progress.finish();
    streams.err << "moshape run: " << cancelled.what() << '\n';
    return cancelled_status;
  }
  if (streams.interactive) progress.finish();
  const GenerationStats& last = outcome.generations.back();
  streams.out << std::setprecision(17) << "hypervolume " << last.hypervolume << "\nfront_size "
              << last.front_size << "\nevaluations " << last.evaluations << "\ngenerations "
              << last.generation << '\n';
  return 0;
}

int run_shapers(const std::vector<std::string>& args, Streams streams) {
  return list_components(
      args, streams, "shapers",
      "Lists the fitness-shaping rules with their parameters and defaults. A spec "
      "is\nname:key=value,key=value, e.g. entropy-bonus:beta=0.05,k=5.",
      [](const Registries& r) { return r.shapers.describe(); });
}

int run_algorithms(const std::vector<std::string>& args, Streams streams) {
  return list_components(
      args, streams, "algorithms",
      "Lists the algorithms with their parameters and defaults. A spec is\n"
      "name:key=value,key=value, e.g. nsga2:survival=pruning-crowding; every algorithm\n"
      "also takes population=N (the run's --population; give one of the two).",
      [](const Registries& r) { return r.algorithms.describe(); });
}

int run_problems(const std::vector<std::string>& args, Streams streams) {
  return list_components(
      args, streams, "problems",
      "Lists the problems with their parameters, defaults and hooks. A spec is\n"
      "name:key=value,key=value, e.g. dtlz2:objectives=3 (--problem); the rover domain\n"
      "is read from a scenario file (--scenario).",
      [](const Registries& r) { return r.problems.describe(); });
}

}  // namespace moshape::cli
