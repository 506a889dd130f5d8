// moshape run: one optimisation run, written to an output directory.

#include <chrono>
#include <iomanip>
#include <optional>
#include <ostream>

#include <moshape/core/errors.hpp>
#include <moshape/core/point_set.hpp>
#include <moshape/shaping/plugin.hpp>
#include <moshape/studies/single_run.hpp>

#include "options.hpp"

namespace po = boost::program_options;

namespace moshape::cli {
namespace {

po::options_description run_options(const RunConfig& d) {
  po::options_description options("options");
  options.add_options()("config", po::value<std::string>(),
                        "start from this run.yaml (e.g. a previous run's); "
                        "flags given here override it")(
      "out", po::value<std::string>(), "output directory (required; must not hold a run)")(
      "scenario", po::value<std::string>(),
      "rover scenario YAML (moshape's or the paper authors' format); rover runs default to\n"
      "the paper's Table 1: population 75, 10000 generations, policy mutation 0.75/0.5, no\n"
      "crossover, and also write trajectories.csv")(
      "problem", po::value<std::string>()->default_value(d.problem),
      "zdt1, zdt2, zdt3, zdt4, zdt6, dtlz1 ... dtlz7 (without --scenario)")(
      "objectives", po::value<std::string>()->default_value(std::to_string(d.objectives)),
      "objectives of a DTLZ problem (0 = 3)")(
      "variables", po::value<std::string>()->default_value(std::to_string(d.variables)),
      "decision variables (0 = the problem's standard count)")(
      "algorithm", po::value<std::string>()->default_value(d.algorithm), "nsga2 or spea2")(
      "population", po::value<std::string>()->default_value(std::to_string(d.population)),
      "population size (offspring per generation)")(
      "archive", po::value<std::string>()->default_value(std::to_string(d.archive)),
      "SPEA2 archive size (0 = population)")(
      "survival", po::value<std::string>()->default_value(nsga2_survival_name(d.survival)),
      "NSGA-II's truncation of the last front: crowding (Deb et al. 2002, at once) or\n"
      "pruning-crowding (Kukkonen and Deb 2006: the least crowded one at a time)")(
      "generations", po::value<std::string>()->default_value(std::to_string(d.generations)),
      "generations after the initial population")(
      "evaluations", po::value<std::string>()->default_value(std::to_string(d.evaluations)),
      "stop at this evaluation budget instead (then generations only limits if also given)")(
      "crossover", po::value<std::string>()->default_value(d.crossover),
      "sbx, none, or sbx-per-agent (rover: SBX on each rover's policy as a block)")(
      "crossover-probability", po::value<double>()->default_value(d.crossover_probability, "0.9"),
      "SBX: chance a pair is recombined")("crossover-eta",
                                          po::value<double>()->default_value(d.crossover_eta, "20"),
                                          "SBX distribution index")(
      "mutation", po::value<std::string>()->default_value(d.mutation),
      "polynomial, or policy (the paper's: uniform noise in +-scale with probability rate)")(
      "mutation-probability", po::value<double>()->default_value(d.mutation_probability, "0"),
      "polynomial: per-variable probability (0 = 1/n)")(
      "mutation-eta", po::value<double>()->default_value(d.mutation_eta, "20"),
      "polynomial distribution index")("mutation-rate",
                                       po::value<double>()->default_value(d.mutation_rate, "0.75"),
                                       "policy: per-parameter probability")(
      "mutation-scale", po::value<double>()->default_value(d.mutation_scale, "0.5"),
      "policy: noise half-width")(
      "shaping", po::value<std::string>()->default_value(d.shaping),
      "fitness-shaping rule spec, e.g. entropy-bonus:beta=0.05,k=5 (see `moshape shapers`)")(
      "refine", po::value<std::string>(),
      "NLopt refinement of front members: bobyqa:members=10,budget=200 (after the run) or\n"
      "bobyqa:every=25,members=5,budget=100 (inside); algorithms bobyqa, sbplx, neldermead,\n"
      "cobyla or any NLopt LN_*/LD_* name; parameters every, members, budget, rho, step,\n"
      "objectives=raw|shaped; refinement evaluations count in the budget")(
      "plugin", po::value<std::vector<std::string>>(),
      "shared library adding shaping rules (repeatable)")(
      "seed", po::value<std::string>()->default_value(std::to_string(d.seed)), "random seed")(
      "threads", po::value<std::string>()->default_value(std::to_string(d.threads)),
      "evaluation threads (0 = all); results do not depend on it")(
      "reference", po::value<std::string>(),
      "hypervolume reference point in the problem's sense (default: the problem's)")(
      "input", po::value<std::vector<std::string>>(), "(no positional arguments)");
  return options;
}

// Copies every flag the user actually gave onto `config`.
void apply_flags(const po::variables_map& v, RunConfig& config) {
  auto given = [&](const char* name) { return v.count(name) && !v[name].defaulted(); };
  auto text = [&](const char* name, std::string& field) {
    if (given(name)) field = v[name].as<std::string>();
  };
  auto count = [&](const char* name, std::size_t& field) {
    if (given(name)) field = static_cast<std::size_t>(unsigned_value(v, name));
  };
  auto real = [&](const char* name, double& field) {
    if (given(name)) field = v[name].as<double>();
  };
  text("scenario", config.scenario);
  text("problem", config.problem);
  text("refine", config.refine);
  count("objectives", config.objectives);
  count("variables", config.variables);
  text("algorithm", config.algorithm);
  count("population", config.population);
  count("archive", config.archive);
  if (given("survival")) {
    const std::string name = v["survival"].as<std::string>();
    const std::optional<Nsga2Survival> survival = nsga2_survival_from_name(name);
    if (!survival) {
      std::string allowed;
      for (const std::string& known : nsga2_survival_names())
        allowed += (allowed.empty() ? "" : ", ") + known;
      throw Error("--survival '" + name + "' is unknown; expected one of: " + allowed);
    }
    config.survival = *survival;
  }
  count("evaluations", config.evaluations);
  // An evaluation budget alone replaces the default generation limit.
  if (given("evaluations") && !given("generations")) config.generations = 0;
  count("generations", config.generations);
  text("crossover", config.crossover);
  real("crossover-probability", config.crossover_probability);
  real("crossover-eta", config.crossover_eta);
  text("mutation", config.mutation);
  real("mutation-probability", config.mutation_probability);
  real("mutation-eta", config.mutation_eta);
  real("mutation-rate", config.mutation_rate);
  real("mutation-scale", config.mutation_scale);
  text("shaping", config.shaping);
  if (v.count("plugin")) config.plugins = v["plugin"].as<std::vector<std::string>>();
  if (given("seed")) config.seed = unsigned_value(v, "seed");
  count("threads", config.threads);
  if (v.count("reference")) {
    const Vector reference = parse_point(v["reference"].as<std::string>(), "--reference");
    config.reference_point.assign(reference.data(), reference.data() + reference.size());
  }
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

}  // namespace

int run_run(const std::vector<std::string>& args, Streams streams) {
  po::options_description options = run_options(RunConfig{});
  const ParsedOptions parsed = parse_options(args, options, "input");
  if (parsed.help) {
    print_help(
        streams.out,
        "moshape run --problem zdt1 --algorithm nsga2 --population 100 --generations 250 "
        "--seed 1 --shaping none --threads 1 --out DIR",
        "One optimisation run. Writes DIR/front.csv (final non-dominated set, raw\n"
        "objectives in the problem's sense), DIR/genomes.csv (their decision vectors),\n"
        "DIR/generations.csv (generation,evaluations,hypervolume,front_size,seconds) and\n"
        "DIR/run.yaml (the resolved configuration: `--config DIR/run.yaml` reruns it),\n"
        "and for rover scenarios DIR/trajectories.csv (member,step,rover,x,y of the front).\n"
        "Shows progress on stderr when it is a terminal.",
        options);
    return 0;
  }
  const po::variables_map& values = parsed.values;
  if (values.count("input")) throw Error("run takes no positional arguments (see --help)");
  if (values.count("out") == 0) throw Error("missing --out DIR: where the run's files go");
  // A run.yaml holds everything; otherwise a rover scenario starts from the paper's settings.
  RunConfig config = values.count("config") ? read_run_config(values["config"].as<std::string>())
                     : values.count("scenario")
                         ? RunConfig::rover_defaults(values["scenario"].as<std::string>())
                         : RunConfig{};
  apply_flags(values, config);
  if (const std::string why = config.validation_error(); !why.empty()) throw Error(why);

  ShaperRegistry registry = builtin_shaper_registry();
  ProgressLine progress(streams.err, config.generations);
  const SingleRunOutcome outcome = execute_run(
      config, registry, streams.interactive ? Observer(std::ref(progress)) : Observer{});
  if (streams.interactive) progress.finish();
  write_run_outputs(values["out"].as<std::string>(), outcome);
  const GenerationStats& last = outcome.generations.back();
  streams.out << std::setprecision(17) << "hypervolume " << last.hypervolume << "\nfront_size "
              << last.front_size << "\nevaluations " << last.evaluations << "\ngenerations "
              << last.generation << '\n';
  return 0;
}

int run_shapers(const std::vector<std::string>& args, Streams streams) {
  po::options_description options("options");
  options.add_options()("plugin", po::value<std::vector<std::string>>(),
                        "also load the rules of this plug-in (repeatable)");
  const ParsedOptions parsed = parse_options(args, options, "plugin");
  if (parsed.help) {
    print_help(streams.out, "moshape shapers [--plugin PATH...]",
               "Lists the fitness-shaping rules with their parameters and defaults. A spec is\n"
               "name:key=value,key=value, e.g. entropy-bonus:beta=0.05,k=5.",
               options);
    return 0;
  }
  ShaperRegistry registry = builtin_shaper_registry();
  if (parsed.values.count("plugin")) {
    for (const auto& path : parsed.values["plugin"].as<std::vector<std::string>>()) {
      load_shaping_plugin(path, registry);
    }
  }
  streams.out << registry.describe();
  return 0;
}

}  // namespace moshape::cli
