#include <moshape/runs/single_run.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

#include <moshape/core/binary_io.hpp>
#include <moshape/core/entropy.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/text.hpp>
#include <moshape/core/version.hpp>
#include <moshape/runs/output_files.hpp>
#include <moshape/shaping/plugin.hpp>
#include <moshape/shaping/state.hpp>

#include <moshape/runs/yaml_settings.hpp>
#include "run_specs.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;

constexpr const char* scenario_copy = "scenario.yaml";

// The reference point in the internal (minimised) sense.
Vector internal_reference(const std::vector<double>& reference, const std::vector<Sense>& senses) {
  Vector internal(static_cast<Eigen::Index>(reference.size()));
  for (std::size_t i = 0; i < reference.size(); ++i) {
    internal[static_cast<Eigen::Index>(i)] =
        senses[i] == Sense::maximise ? -reference[i] : reference[i];
  }
  return internal;
}

std::string number(double value) {
  std::ostringstream out;
  out << std::setprecision(17) << value;
  return out.str();
}

// One row per distinct non-dominated objective vector: its lowest member, its objectives and
// `count`, the number of members of the final population that share it.
std::string front_csv(const SingleRunOutcome& outcome, const DistinctFront& front) {
  std::ostringstream out;
  out << std::setprecision(17) << "member";
  for (const std::string& name : outcome.objective_names)
    out << ',' << csv_field(name);
  out << ",count\n";
  for (std::size_t i = 0; i < front.members.size(); ++i) {
    const std::size_t member = front.members[i];
    out << member;
    for (std::size_t j = 0; j < outcome.senses.size(); ++j) {
      const double internal = outcome.result.objectives(static_cast<Eigen::Index>(member),
                                                        static_cast<Eigen::Index>(j));
      out << ',' << (outcome.senses[j] == Sense::maximise ? -internal : internal);
    }
    out << ',' << front.counts[i] << '\n';
  }
  return out.str();
}

// Genomes are long (a rover policy has ~1000 weights per member): each number is written as
// the shortest text that reads back to the same double (std::to_chars), several times faster
// than a stream at 17 digits, which kept a study's per-trial writing above 2 % of a trial.
std::string genomes_csv(const SingleRunOutcome& outcome, const std::vector<std::size_t>& front) {
  std::string out = "member";
  const Eigen::Index dimension = front.empty() ? 0 : outcome.result.genomes[front[0]].size();
  for (Eigen::Index i = 0; i < dimension; ++i)
    out += ",x" + std::to_string(i);
  out += '\n';
  for (std::size_t member : front) {
    out += std::to_string(member);
    const Vector& genome = outcome.result.genomes[member];
    for (Eigen::Index i = 0; i < genome.size(); ++i) {
      out += ',';
      out += shortest_text(genome[i]);
    }
    out += '\n';
  }
  return out;
}

// archive.csv: every member of an archive over cells, its cell, descriptor and objectives.
std::string archive_csv(const SingleRunOutcome& outcome, const ArchiveCells& archive) {
  std::string out = "member,cell";
  for (const std::string& name : archive.components)
    out += ',' + csv_field(name);
  for (const std::string& name : outcome.objective_names)
    out += ',' + csv_field(name);
  out += '\n';
  const ObjectiveMatrix& objectives = outcome.result.objectives;
  for (Eigen::Index member = 0; member < objectives.rows(); ++member) {
    out += std::to_string(member) + ',' +
           std::to_string(archive.cells[static_cast<std::size_t>(member)]);
    for (Eigen::Index j = 0; j < archive.descriptors.cols(); ++j)
      out += ',' + shortest_text(archive.descriptors(member, j));
    for (Eigen::Index j = 0; j < objectives.cols(); ++j) {
      const double internal = objectives(member, j);
      const bool maximised = outcome.senses[static_cast<std::size_t>(j)] == Sense::maximise;
      out += ',' + shortest_text(maximised ? -internal : internal);
    }
    out += '\n';
  }
  return out;
}

// centroids.csv: the cells' centres, so the archive's binning is known without recomputing it.
std::string centroids_csv(const ArchiveCells& archive) {
  std::string out = "cell";
  for (const std::string& name : archive.components)
    out += ',' + csv_field(name);
  out += '\n';
  for (Eigen::Index cell = 0; cell < archive.centroids.rows(); ++cell) {
    out += std::to_string(cell);
    for (Eigen::Index j = 0; j < archive.centroids.cols(); ++j)
      out += ',' + shortest_text(archive.centroids(cell, j));
    out += '\n';
  }
  return out;
}

constexpr const char* generations_header =
    "generation,evaluations,hypervolume,front_size,seconds,refinement_evaluations,"
    "refinement_nonfinite,entropy";
// Logs written before the entropy column existed.
constexpr const char* generations_header_without_entropy =
    "generation,evaluations,hypervolume,front_size,seconds,refinement_evaluations,"
    "refinement_nonfinite";

// The header line: the standard columns, then the declared metrics'.
std::string generations_header_line(const std::vector<MetricSpec>& metrics) {
  std::string line = generations_header;
  for (const MetricSpec& metric : metrics)
    line += ',' + metric.name;
  return line + '\n';
}

std::string generation_row(const GenerationStats& g, const std::vector<MetricSpec>& metrics) {
  std::string row = std::to_string(g.generation) + ',' + std::to_string(g.evaluations) + ',' +
                    number(g.hypervolume) + ',' + std::to_string(g.front_size) + ',' +
                    number(g.seconds) + ',' + std::to_string(g.refinement_evaluations) + ',' +
                    std::to_string(g.refinement_nonfinite) + ',' + number(g.entropy);
  for (const MetricSpec& metric : metrics) {
    const auto found = g.metrics.find(metric.name);
    row += ',' + number(found == g.metrics.end() ? std::numeric_limits<double>::quiet_NaN()
                                                 : found->second);
  }
  return row + '\n';
}

std::string metrics_csv(const std::vector<MetricSpec>& metrics) {
  std::string out = "name,better,description\n";
  for (const MetricSpec& metric : metrics)
    out +=
        metric.name + ',' + to_string(metric.better) + ',' + csv_field(metric.description) + '\n';
  return out;
}

// Rows of a log thinned to every `every`-th generation, always ending with the last one. The
// newest row is held back until the next arrives, because the run's last row is only known at
// the end (and gets the final population's entropy then).
class ThinnedLog {
 public:
  ThinnedLog(OutputFile& file, std::size_t every, const std::vector<MetricSpec>& metrics)
      : file_(file), every_(std::max<std::size_t>(every, 1)), metrics_(metrics) {}
  void add(const GenerationStats& stats) {
    if (pending_ && pending_->generation % every_ == 0) {
      file_.write(generation_row(*pending_, metrics_));
    }
    pending_ = stats;
  }
  // `refined`: `last` is the after-run refinement's row, so the pending row is the algorithm's
  // last generation and is logged too.
  void finish(const GenerationStats& last, bool refined) {
    if (pending_ && pending_->generation != last.generation &&
        (refined || pending_->generation % every_ == 0)) {
      file_.write(generation_row(*pending_, metrics_));
    }
    file_.write(generation_row(last, metrics_));
    pending_.reset();
  }

 private:
  OutputFile& file_;
  std::size_t every_;
  const std::vector<MetricSpec>& metrics_;
  std::optional<GenerationStats> pending_;
};

template <class Number>
bool parse_number(const std::string& text, Number& value) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  return !text.empty() && error == std::errc() && stop == end;
}

// The statistics of the final population after an after-run refinement, as one more row.
GenerationStats refined_row(const GenerationStats& last, const RunResult& result,
                            const Vector& reference, double seconds) {
  GenerationStats row = last;
  row.generation = last.generation + 1;
  row.evaluations = result.evaluations;
  const std::vector<std::size_t> front = distinct_non_dominated(result.objectives).members;
  ObjectiveMatrix points(static_cast<Eigen::Index>(front.size()), result.objectives.cols());
  for (std::size_t i = 0; i < front.size(); ++i) {
    points.row(static_cast<Eigen::Index>(i)) =
        result.objectives.row(static_cast<Eigen::Index>(front[i]));
  }
  row.hypervolume = hypervolume(points, reference);
  row.front_size = front.size();
  row.seconds = seconds;
  row.refinement_evaluations = result.refinement.evaluations;
  row.refinement_nonfinite = result.refinement.nonfinite;
  return row;
}

// run.yaml of the outcome: the scenario is the copy beside it.
std::string run_yaml(const SingleRunOutcome& outcome) {
  RunConfig recorded = outcome.resolved;
  if (!recorded.scenario.empty()) recorded.scenario = scenario_copy;
  std::ostringstream out;
  write_run_config(out, recorded,
                   RunRecord{version_string, outcome.identity, outcome.scenario_digest});
  return out.str();
}

// Every file but generations.csv.
void write_result_files(const fs::path& dir, const SingleRunOutcome& outcome) {
  // One row per distinct non-dominated objective vector (the lowest-index member holding it).
  const DistinctFront distinct = distinct_non_dominated(outcome.result.objectives);
  const std::vector<std::size_t>& front = distinct.members;
  write_whole_file(dir / "front.csv", front_csv(outcome, distinct));
  write_whole_file(dir / "genomes.csv", genomes_csv(outcome, front));
  if (const std::optional<ArchiveCells>& archive = outcome.result.archive) {
    write_whole_file(dir / "archive.csv", archive_csv(outcome, *archive));
    write_whole_file(dir / "centroids.csv", centroids_csv(*archive));
  }
  for (const RunFile& file : outcome.extra_files)
    write_whole_file(dir / file.name, file.content);
  if (!outcome.resolved.scenario.empty()) {
    write_whole_file(dir / scenario_copy, outcome.scenario_text);
  }
  if (!outcome.metrics.empty()) write_whole_file(dir / "metrics.csv", metrics_csv(outcome.metrics));
  write_whole_file(dir / "run.yaml", run_yaml(outcome));
}

std::size_t checked_product(std::size_t a, std::size_t b, const std::string& what) {
  if (a != 0 && b > std::numeric_limits<std::size_t>::max() / a) {
    throw InvalidArgument(what + " = " + std::to_string(a) + " x " + std::to_string(b) +
                          " overflows; expected a product below 2^64");
  }
  return a * b;
}

// Sizes whose 0 means "the problem's standard count" get that count written out, so equal runs
// have equal identities: for a domain whose spec takes them (the synthetic problems).
void canonicalise_sizes(RunConfig& config, const Problem& problem, const ProblemDomain& domain) {
  const auto declares = [&](const std::string& key) {
    return std::any_of(domain.parameters.begin(), domain.parameters.end(),
                       [&](const ParameterSpec& p) { return p.name == key; });
  };
  if (declares("objectives")) config.objectives = problem.objective_count();
  if (declares("variables")) config.variables = static_cast<std::size_t>(problem.dimension());
}

}  // namespace

void load_run_plugins(const RunConfig& config, Registries& registries) {
  for (const std::string& plugin : config.plugins)
    load_plugin(plugin, registries);
}

void load_run_plugins(const RunConfig& config, ShaperRegistry& registry) {
  for (const std::string& plugin : config.plugins)
    load_shaping_plugin(plugin, registry);
}

ResolvedRun with_seed(ResolvedRun run, std::uint64_t seed) {
  run.config.seed = seed;
  run.identity = run_identity(run.config, run.scenario_digest);
  return run;
}

// The algorithm's, the problem's and the shaping rule's metrics, in that order; a name declared
// twice is refused naming both declarers.
static std::vector<MetricSpec> declared_metrics(const ResolvedRun& run,
                                                const ProblemDomain& domain) {
  std::vector<MetricSpec> metrics;
  std::vector<std::string> owners;
  const auto add = [&](std::vector<MetricSpec> specs, const std::string& owner) {
    for (MetricSpec& spec : specs) {
      metrics.push_back(std::move(spec));
      owners.push_back(owner);
    }
  };
  add(run.algorithm->metrics(), "algorithm '" + run.algorithm->description() + "'");
  std::vector<MetricSpec> problem_metrics;
  for (const ObjectiveMetric& metric : run.limits.metrics)
    problem_metrics.push_back(metric.spec);
  add(std::move(problem_metrics), "problem '" + domain.name + "'");
  add(run.shaper->metrics(), "shaping rule '" + run.shaper->spec() + "'");
  check_metric_declarations(metrics, owners);
  return metrics;
}

// The kNN entropy of a one-sample behaviour is 0 (a single point has no neighbour), so the
// entropy rules leave selection as it is on such problems (ZDT, DTLZ): one warning says so.
static std::optional<std::string> entropy_rule_warning(const ResolvedRun& run) {
  const std::string& spec = run.config.shaping;
  const std::string rule = spec.substr(0, spec.find(':'));
  if (rule != "entropy-bonus" && rule != "entropy-objective") return std::nullopt;
  const Bounds& bounds = run.problem->bounds();
  const Vector middle = (bounds.lower + bounds.upper) / 2.0;
  if (!middle.allFinite() || run.problem->evaluate(middle).behaviour.rows() > 1) {
    return std::nullopt;
  }
  return "shaping '" + spec + "' changes nothing on problem '" + run.problem->name() +
         "': its behaviour has one sample per individual, so the kNN entropy is 0; "
         "novelty-bonus compares behaviours across the population instead";
}

// A budget that holds the initial population but not one generation's offspring (one per
// member, for NSGA-II and SPEA2) ends the run at generation 0.
static std::optional<std::string> no_generation_warning(const ResolvedRun& run) {
  const std::size_t budget = run.limits.evaluations;
  const std::size_t population = run.config.population;
  if (budget == 0 || budget - std::min(budget, population) >= population) return std::nullopt;
  return "evaluations = " + std::to_string(budget) + " leaves " +
         std::to_string(budget - std::min(budget, population)) +
         " after the initial population of " + std::to_string(population) +
         ", fewer than one generation's offspring: the run ends at generation 0";
}

static std::vector<std::string> resolve_warnings(const ResolvedRun& run) {
  std::vector<std::string> warnings;
  for (const std::optional<std::string>& warning :
       {entropy_rule_warning(run), no_generation_warning(run)}) {
    if (warning) warnings.push_back(*warning);
  }
  return warnings;
}

ResolvedRun resolve_run(const RunConfig& config, const ShaperRegistry& shapers) {
  Registries registries = builtin_registries();
  registries.shapers = shapers;
  return resolve_run(config, registries);
}

ResolvedRun resolve_run(const RunConfig& config, const Registries& registries) {
  config.validate();
  ResolvedRun run;
  run.config = config;
  // Where a plug-in lies is recorded absolute, so run.yaml and study.yaml find it from anywhere.
  for (std::string& plugin : run.config.plugins)
    plugin = std::filesystem::absolute(plugin).lexically_normal().string();
  if (!config.scenario.empty()) {
    run.scenario_text = detail::read_text_file(config.scenario);
    run.scenario_digest = detail::text_digest(run.scenario_text);
  }
  const ProblemDomain& domain = run_problem_domain(config, registries.problems);
  run.domain = std::make_shared<const ProblemDomain>(domain);
  detail::fold_problem_spec(run.config, registries.problems);
  run.problem = std::make_shared<const Problem>(make_run_problem(run.config, registries.problems));
  const Problem& problem = *run.problem;
  run.objective_names = problem.objective_names();
  run.senses = problem.senses();
  const std::shared_ptr<const Shaper> shaper = registries.shapers.make(config.shaping);
  run.shaper = shaper;
  run.config.shaping = shaper->spec();
  if (run.config.reference_point.empty()) {
    if (!domain.default_reference_point) {
      throw InvalidArgument("problem '" + domain.name +
                            "' has no default reference point; expected reference_point (one "
                            "value per objective, in the problem's sense)");
    }
    run.config.reference_point = domain.default_reference_point(problem);
  }
  if (run.config.reference_point.size() != problem.objective_count()) {
    throw InvalidArgument("reference_point has " +
                          std::to_string(run.config.reference_point.size()) + " values; problem '" +
                          problem.name() + "' has " + std::to_string(problem.objective_count()) +
                          " objectives");
  }
  std::optional<RefinementSettings> refinement;
  if (!config.refine.empty()) {
    refinement = parse_refinement_spec(config.refine);
    run.config.refine = refinement->to_spec();
  }
  canonicalise_sizes(run.config, problem, domain);
  AlgorithmContext context = detail::algorithm_context(run.config, problem, domain);
  detail::fold_algorithm_spec(run.config, registries.algorithms, context);
  detail::attach_descriptor(run.config, context, registries.algorithms, problem, domain);
  context.population = run.config.population;
  run.algorithm = registries.algorithms.make(run.config.algorithm, context);

  run.limits.generations = config.generations;
  run.limits.evaluations = config.evaluations;
  // An after-run refinement spends its evaluations inside the run's budget: the run keeps
  // members x budget of it back for the refinement.
  if (refinement && refinement->every == 0) {
    run.after_run_refinement = refinement;
    if (config.evaluations > 0) {
      const std::size_t reserve =
          checked_product(refinement->members, refinement->budget, "refine members x budget");
      if (config.evaluations <= reserve) {
        throw InvalidArgument("evaluations = " + std::to_string(config.evaluations) +
                              " leaves nothing for the run after the refinement's reserve of " +
                              std::to_string(reserve) + " (members x budget); expected more");
      }
      run.limits.evaluations = config.evaluations - reserve;
    }
  }
  run.limits.reference_point = internal_reference(run.config.reference_point, run.senses);
  if (domain.metrics) run.limits.metrics = domain.metrics(problem);
  run.metrics = declared_metrics(run, domain);
  run.limits.validate();
  if (run.limits.evaluations != 0 && run.limits.evaluations < config.population) {
    throw InvalidArgument(invalid_field(
        "", "evaluations", run.limits.evaluations,
        "at least the initial population (" + std::to_string(config.population) + ")"));
  }
  run.identity = run_identity(run.config, run.scenario_digest);
  run.warnings = resolve_warnings(run);
  return run;
}

namespace {

SingleRunOutcome outcome_header(const ResolvedRun& run) {
  SingleRunOutcome outcome;
  outcome.resolved = run.config;
  outcome.identity = run.identity;
  outcome.scenario_text = run.scenario_text;
  outcome.scenario_digest = run.scenario_digest;
  outcome.objective_names = run.objective_names;
  outcome.senses = run.senses;
  outcome.metrics = run.metrics;
  return outcome;
}

// What follows the algorithm's last generation: the after-run refinement (one more log row),
// the final population's entropy, the domain's extra files. `seconds`: compute time so far.
void finish_outcome(const ResolvedRun& run, SingleRunOutcome& outcome, const Observer& progress,
                    const std::function<double()>& seconds) {
  const Shaper& shaper = *run.shaper;
  if (run.after_run_refinement) {
    const std::size_t evaluations = run.config.evaluations;
    const std::optional<std::size_t> budget =
        evaluations > 0 ? std::optional<std::size_t>(evaluations - outcome.result.evaluations)
                        : std::nullopt;
    outcome.result = refine_result(*run.problem, std::move(outcome.result),
                                   *run.after_run_refinement, run.config.seed, &shaper, budget);
    outcome.generations.push_back(refined_row(outcome.generations.back(), outcome.result,
                                              run.limits.reference_point, seconds()));
    if (progress) progress(outcome.generations.back());
  }
  // The final population's diversity, whatever generations the log computed it for (the last
  // observed generation already has it when it was due and nothing refined the result since).
  GenerationStats& last = outcome.generations.back();
  if (run.after_run_refinement || std::isnan(last.entropy)) {
    last.entropy = mean_knn_entropy(outcome.result.behaviours);
  }
  // The same for the metrics of the raw objectives: the summary's final values.
  for (const ObjectiveMetric& metric : run.limits.metrics) {
    const auto found = last.metrics.find(metric.spec.name);
    if (run.after_run_refinement || found == last.metrics.end() || std::isnan(found->second))
      last.metrics[metric.spec.name] = metric.compute(outcome.result.objectives);
  }
  if (run.domain && run.domain->extra_outputs) {
    const std::vector<std::size_t> front =
        distinct_non_dominated(outcome.result.objectives).members;
    outcome.extra_files = run.domain->extra_outputs(
        *run.problem,
        FinalMembers{outcome.result.genomes, front, outcome.result.archive.has_value()});
  }
}

}  // namespace

SingleRunOutcome execute_run(const ResolvedRun& run, const Observer& progress,
                             std::size_t entropy_every) {
  const auto start = std::chrono::steady_clock::now();
  SingleRunOutcome outcome = outcome_header(run);
  // The algorithm and refine_result shape with clones of their own, so every execution starts
  // from the prototype's state.
  RunLimits limits = run.limits;
  limits.behaviour_entropy = entropy_every;
  limits.metrics_every = entropy_every;
  outcome.result = run.algorithm->run(*run.problem, *run.shaper, limits, run.config.seed,
                                      [&](const GenerationStats& stats) {
                                        outcome.generations.push_back(stats);
                                        if (progress) progress(stats);
                                      });
  finish_outcome(run, outcome, progress, [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  });
  return outcome;
}

SingleRunOutcome execute_run(const RunConfig& config, ShaperRegistry& registry,
                             const Observer& progress) {
  load_run_plugins(config, registry);
  return execute_run(resolve_run(config, registry), progress);
}

SingleRunOutcome execute_run(const RunConfig& config, Registries& registries,
                             const Observer& progress) {
  load_run_plugins(config, registries);
  return execute_run(resolve_run(config, registries), progress);
}

void write_run_outputs(const std::string& directory, const SingleRunOutcome& outcome) {
  StagedDirectory staged(directory);
  std::string log = generations_header_line(outcome.metrics);
  for (const GenerationStats& g : outcome.generations)
    log += generation_row(g, outcome.metrics);
  write_whole_file(staged.path() / "generations.csv", log);
  write_result_files(staged.path(), outcome);
  staged.commit();
}

std::string checkpoint_path(const std::string& run_directory) {
  std::string path = fs::path(run_directory).lexically_normal().string();
  while (path.size() > 1 && path.back() == '/')
    path.pop_back();
  return path + ".checkpoint";
}

RunCancelled::RunCancelled(std::size_t generation, std::string checkpoint)
    : Error("cancelled after generation " + std::to_string(generation) +
            (checkpoint.empty() ? std::string("; no checkpoint was written")
                                : "; " + checkpoint + " resumes it (run it again)")),
      generation_(generation),
      checkpoint_(std::move(checkpoint)) {}

namespace {

constexpr const char* checkpoint_magic = "moshape run checkpoint 2";

void save_stats(BinaryWriter& out, const GenerationStats& g) {
  out.u64(g.generation);
  out.u64(g.evaluations);
  out.f64(g.hypervolume);
  out.u64(g.front_size);
  out.f64(g.seconds);
  out.u64(g.refinement_evaluations);
  out.u64(g.refinement_nonfinite);
  out.f64(g.entropy);
  out.u64(g.metrics.size());
  for (const auto& [name, value] : g.metrics) {
    out.text(name);
    out.f64(value);
  }
}

GenerationStats restore_stats(BinaryReader& in) {
  GenerationStats g;
  g.generation = in.u64();
  g.evaluations = in.u64();
  g.hypervolume = in.f64();
  g.front_size = in.u64();
  g.seconds = in.f64();
  g.refinement_evaluations = in.u64();
  g.refinement_nonfinite = in.u64();
  g.entropy = in.f64();
  const std::uint64_t metrics = in.u64();
  for (std::uint64_t i = 0; i < metrics; ++i) {
    std::string name = in.text();  // a damaged count ends at the file's end, refused
    g.metrics[std::move(name)] = in.f64();
  }
  return g;
}

// The checkpoint: who wrote it, of which run, the log so far, then the optimizer's state; written
// whole to a temporary file and renamed over the previous one.
void write_checkpoint(const std::string& path, const ResolvedRun& run,
                      const std::vector<GenerationStats>& log, const Optimizer& optimizer) {
  std::ostringstream bytes(std::ios::binary);
  BinaryWriter out(bytes);
  out.text(checkpoint_magic);
  out.text(version_string);
  out.text(run.identity);
  out.u64(log.size());
  for (const GenerationStats& g : log)
    save_stats(out, g);
  optimizer.save(bytes);
  replace_whole_file(path, bytes.str());
}

// The run the checkpoint at `path` holds: its log and the optimizer continuing it. Anything but
// a complete checkpoint of this very run is refused, naming the file and what is wrong.
std::unique_ptr<Optimizer> read_checkpoint(const std::string& path, const ResolvedRun& run,
                                           const RunLimits& limits,
                                           std::vector<GenerationStats>& log) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error(path + ": cannot open the checkpoint for reading");
  const std::string advice = "; delete it to start the run afresh";
  try {
    BinaryReader in(file, path);
    if (in.text() != checkpoint_magic) in.fail("not a moshape run checkpoint");
    const std::string version = in.text();
    if (version != version_string) {
      throw InvalidArgument(path + ": written by moshape " + version + ", this is moshape " +
                            version_string + "; a checkpoint resumes only with the moshape " +
                            "that wrote it");
    }
    const std::string identity = in.text();
    if (identity != run.identity) {
      throw InvalidArgument(path + ": a checkpoint of run " + identity + ", not of this run (" +
                            run.identity + ")");
    }
    log.clear();
    const std::uint64_t rows = in.u64();
    for (std::uint64_t i = 0; i < rows; ++i)
      log.push_back(restore_stats(in));  // a damaged count ends at the file's end, refused
    auto optimizer = run.algorithm->restore(*run.problem, *run.shaper, limits, file, path);
    if (log.empty() || log.back().generation != optimizer->generation()) {
      throw InvalidArgument(
          path + ": its log ends at generation " +
          (log.empty() ? std::string("none") : std::to_string(log.back().generation)) +
          " but its state is at generation " + std::to_string(optimizer->generation()));
    }
    return optimizer;
  } catch (const InvalidArgument& error) {
    throw InvalidArgument(std::string(error.what()) + advice);
  }
}

// The run is in place: its checkpoint has done its work, and so have the temporaries of
// checkpoints that killed attempts were writing (replace_whole_file's ".<name>.tmp-XXXXXX").
void remove_checkpoint(const std::string& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
  const fs::path file(path);
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  const std::string prefix = "." + file.filename().string() + ".tmp-";
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ignored)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove(entry.path(), ignored);
  }
}

// Whether checkpoints can hold the run's state: an algorithm that steps, a shaping rule that
// says what it remembers.
bool can_checkpoint(const ResolvedRun& run) {
  return run.algorithm->steps() && shaper_state(*run.shaper->clone()) != nullptr;
}

// The run driven a generation at a time, with its checkpoints: fills the outcome's log (through
// `record`) and result.
void step_with_checkpoints(const ResolvedRun& run, const RunLimits& limits,
                           const RunCheckpoints& checkpoints, SingleRunOutcome& outcome,
                           const std::function<void(const GenerationStats&)>& record) {
  const bool resume = !checkpoints.path.empty() && fs::exists(checkpoints.path);
  std::unique_ptr<Optimizer> optimizer;
  if (resume) {
    std::vector<GenerationStats> saved;
    optimizer = read_checkpoint(checkpoints.path, run, limits, saved);
    for (const GenerationStats& stats : saved)
      record(stats);
  } else {
    optimizer = run.algorithm->start(*run.problem, *run.shaper, limits, run.config.seed);
    record(optimizer->stats());
  }
  while (!optimizer->done()) {
    if (checkpoints.cancel != nullptr && checkpoints.cancel->requested()) {
      const bool saved = !checkpoints.path.empty() && can_checkpoint(run);
      if (saved) write_checkpoint(checkpoints.path, run, outcome.generations, *optimizer);
      throw RunCancelled(optimizer->generation(), saved ? checkpoints.path : std::string());
    }
    optimizer->step();
    record(optimizer->stats());
    if (!checkpoints.path.empty() && checkpoints.every > 0 &&
        optimizer->generation() % checkpoints.every == 0 && !optimizer->done()) {
      write_checkpoint(checkpoints.path, run, outcome.generations, *optimizer);
    }
  }
  outcome.result = optimizer->result();
}

// Refuses checkpoints every N generations that the run cannot give, before anything is written.
void check_checkpoints(const ResolvedRun& run, const RunCheckpoints& checkpoints) {
  if (checkpoints.every == 0) return;
  if (!run.algorithm->steps()) {
    throw InvalidArgument("checkpoint_every = " + std::to_string(checkpoints.every) +
                          " needs an algorithm that steps; '" + run.algorithm->description() +
                          "' implements only run(); expected checkpoint_every = 0");
  }
  if (!can_checkpoint(run)) {
    throw InvalidArgument("checkpoint_every = " + std::to_string(checkpoints.every) +
                          " needs a shaping rule that can save its state; '" + run.shaper->spec() +
                          "' implements neither ShaperState nor StatelessShaper "
                          "(shaping/state.hpp); expected checkpoint_every = 0");
  }
}

}  // namespace

SingleRunOutcome run_into_directory(const ResolvedRun& run, const std::string& directory,
                                    const Observer& progress, std::size_t log_every,
                                    const RunCheckpoints& checkpoints) {
  check_checkpoints(run, checkpoints);
  // An algorithm that only runs to completion cannot be checkpointed or cancelled mid-way.
  const bool stepping =
      run.algorithm->steps() && (!checkpoints.path.empty() || checkpoints.cancel != nullptr);
  StagedDirectory staged(directory);
  OutputFile log(staged.path() / "generations.csv");
  log.write(generations_header_line(run.metrics));
  ThinnedLog thinned(log, log_every, run.metrics);
  SingleRunOutcome outcome;
  if (!stepping) {
    outcome = execute_run(
        run,
        [&](const GenerationStats& stats) {
          thinned.add(stats);
          if (progress) progress(stats);
        },
        log_every);
  } else {
    outcome = outcome_header(run);
    RunLimits limits = run.limits;
    limits.behaviour_entropy = log_every;
    limits.metrics_every = log_every;
    step_with_checkpoints(run, limits, checkpoints, outcome, [&](const GenerationStats& stats) {
      outcome.generations.push_back(stats);
      thinned.add(stats);
      if (progress) progress(stats);
    });
    const double before = outcome.generations.back().seconds;
    const auto start = std::chrono::steady_clock::now();
    finish_outcome(run, outcome, progress, [&] {
      return before +
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
  }
  thinned.finish(outcome.generations.back(), run.after_run_refinement.has_value());
  log.close();
  write_result_files(staged.path(), outcome);
  staged.commit();
  if (!checkpoints.path.empty()) remove_checkpoint(checkpoints.path);
  return outcome;
}

std::vector<GenerationStats> read_generations(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InvalidArgument(path + ": cannot open file for reading");
  std::string line;
  std::size_t number = 1;
  const bool has_header = static_cast<bool>(std::getline(in, line));
  const std::string standard = generations_header;
  const bool with_entropy = has_header && (line == standard || line.rfind(standard + ',', 0) == 0);
  if (!with_entropy && !(has_header && line == generations_header_without_entropy)) {
    throw ParseError(path, 1,
                     "expected the header '" + standard + "', optionally followed by metric names");
  }
  // Columns after the standard ones are declared metrics, by name.
  std::vector<std::string> metrics;
  if (with_entropy && line.size() > standard.size()) {
    metrics = csv_fields(line.substr(standard.size() + 1));
    for (const std::string& name : metrics) {
      const std::string error = MetricSpec{name, "a metric", Better::lower}.validation_error();
      if (!error.empty()) throw ParseError(path, 1, error);
    }
  }
  const std::size_t columns = (with_entropy ? 8 : 7) + metrics.size();
  std::vector<GenerationStats> rows;
  while (std::getline(in, line)) {
    ++number;
    const std::vector<std::string> fields = csv_fields(line);
    GenerationStats g;
    bool ok = fields.size() == columns && parse_number(fields[0], g.generation) &&
              parse_number(fields[1], g.evaluations) && parse_number(fields[2], g.hypervolume) &&
              parse_number(fields[3], g.front_size) && parse_number(fields[4], g.seconds) &&
              parse_number(fields[5], g.refinement_evaluations) &&
              parse_number(fields[6], g.refinement_nonfinite);
    if (ok && with_entropy) ok = parse_number(fields[7], g.entropy);
    for (std::size_t m = 0; ok && m < metrics.size(); ++m) {
      double value = 0.0;
      ok = parse_number(fields[8 + m], value);
      if (ok && !std::isnan(value)) g.metrics[metrics[m]] = value;
    }
    if (!ok) {
      throw ParseError(
          path, number,
          "expected " + std::to_string(columns) + " comma-separated numbers, got '" + line + "'");
    }
    rows.push_back(g);
  }
  return rows;
}

std::vector<MetricSpec> read_run_metrics(const std::string& run_directory) {
  const fs::path path = fs::path(run_directory) / "metrics.csv";
  std::vector<MetricSpec> metrics;
  if (!fs::exists(path)) return metrics;
  std::ifstream in(path);
  if (!in) throw InvalidArgument(path.string() + ": cannot open file for reading");
  std::string line;
  std::size_t number = 1;
  if (!std::getline(in, line) || line != "name,better,description") {
    throw ParseError(path.string(), 1, "expected the header 'name,better,description'");
  }
  while (std::getline(in, line)) {
    ++number;
    const std::vector<std::string> fields = csv_fields(line);
    if (fields.size() != 3) {
      throw ParseError(path.string(), number,
                       "expected name,better,description, got '" + line + "'");
    }
    MetricSpec metric;
    metric.name = fields[0];
    const std::string& better = fields[1];
    if (better != "higher" && better != "lower") {
      throw ParseError(path.string(), number,
                       "better = '" + better + "' is invalid; expected higher or lower");
    }
    metric.better = better == "higher" ? Better::higher : Better::lower;
    metric.description = fields[2];
    const std::string error = metric.validation_error();
    if (!error.empty()) throw ParseError(path.string(), number, error);
    metrics.push_back(std::move(metric));
  }
  return metrics;
}

}  // namespace moshape
