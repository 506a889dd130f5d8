// moshape report: reads a study directory, computes the tables and tests, writes stats.csv and
// report.md (figures: report_figures.cpp).
#include <moshape/reports/report.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include <moshape/core/errors.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/spec.hpp>
#include <moshape/core/text.hpp>
#include <moshape/core/version.hpp>
#include <moshape/runs/output_files.hpp>
#include <moshape/runs/single_run.hpp>
#include <moshape/statistics/statistics.hpp>

#include "report_model.hpp"

namespace moshape {
namespace detail {

namespace fs = std::filesystem;

std::vector<double> ReportVariant::hypervolumes() const {
  std::vector<double> values;
  for (const ReportTrial& trial : trials)
    values.push_back(trial.summary.hypervolume);
  return values;
}

double ReportMeasure::final_value(const ReportTrial& trial) const {
  if (!declared) return trial.summary.hypervolume;
  const auto found = trial.summary.metrics.find(name);
  return found == trial.summary.metrics.end() ? std::numeric_limits<double>::quiet_NaN()
                                              : found->second;
}

double ReportMeasure::at(const GenerationStats& generation) const {
  if (!declared) return generation.hypervolume;
  const auto found = generation.metrics.find(name);
  return found == generation.metrics.end() ? std::numeric_limits<double>::quiet_NaN()
                                           : found->second;
}

std::vector<double> ReportVariant::finals(const ReportMeasure& measure) const {
  std::vector<double> values;
  for (const ReportTrial& trial : trials) {
    const double value = measure.final_value(trial);
    if (!std::isnan(value)) values.push_back(value);
  }
  return values;
}

std::vector<ReportMeasure> ReportProblem::measures() const {
  std::vector<ReportMeasure> all = {{"hypervolume",
                                     "hypervolume of the final non-dominated raw objectives",
                                     Better::higher, false}};
  for (const MetricSpec& metric : metrics)
    all.push_back({metric.name, metric.description, metric.better, true});
  return all;
}

const ReportTrial* ReportVariant::median_trial() const {
  if (trials.empty()) return nullptr;
  std::vector<const ReportTrial*> sorted;
  for (const ReportTrial& trial : trials)
    sorted.push_back(&trial);
  std::stable_sort(sorted.begin(), sorted.end(), [](const ReportTrial* a, const ReportTrial* b) {
    return a->summary.hypervolume < b->summary.hypervolume;
  });
  return sorted[(sorted.size() - 1) / 2];
}

std::string file_slug(const std::string& label) {
  // The Greek letters of default variant names are spelt out: "β = 0.05" -> "beta-0.05".
  static const std::pair<std::string_view, std::string_view> greek[] = {
      {"α", "alpha"}, {"β", "beta"},  {"γ", "gamma"}, {"λ", "lambda"},
      {"ρ", "rho"},   {"σ", "sigma"}, {"τ", "tau"},   {"ε", "epsilon"}};
  std::string text;
  for (std::size_t i = 0; i < label.size(); ++i) {
    bool spelt = false;
    for (const auto& [letter, name] : greek) {
      if (label.compare(i, letter.size(), letter) == 0) {
        text += name;
        i += letter.size() - 1;
        spelt = true;
        break;
      }
    }
    if (!spelt) text += label[i];
  }
  std::string slug;
  for (char c : text) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_';
    if (plain) {
      slug += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!slug.empty() && slug.back() != '-') {
      slug += '-';
    }
  }
  while (!slug.empty() && slug.back() == '-')
    slug.pop_back();
  return slug.empty() ? "problem" : slug;
}

namespace {

// The seeds every variant of the problem finished with a value of `measure`: blocks[b][v] is
// variant v's final value in the b-th such seed.
std::vector<std::vector<double>> complete_blocks(const ReportProblem& problem,
                                                 const ReportMeasure& measure) {
  std::map<std::uint64_t, std::vector<double>> by_seed;
  for (const ReportVariant& variant : problem.variants) {
    for (const ReportTrial& trial : variant.trials) {
      const double value = measure.final_value(trial);
      if (!std::isnan(value)) by_seed[trial.seed].push_back(value);
    }
  }
  std::vector<std::vector<double>> blocks;
  for (const auto& entry : by_seed) {
    if (entry.second.size() == problem.variants.size()) blocks.push_back(entry.second);
  }
  return blocks;
}

}  // namespace

std::optional<PostHoc> post_hoc_of(const ReportProblem& problem, const ReportMeasure& measure) {
  const std::size_t k = problem.variants.size();
  std::vector<std::vector<double>> blocks = complete_blocks(problem, measure);
  if (k < 3 || blocks.size() < 2) return std::nullopt;
  if (measure.better == Better::lower) {
    for (std::vector<double>& block : blocks) {
      for (double& value : block)
        value = -value;
    }
  }
  PostHoc post;
  post.seeds = blocks.size();
  post.nemenyi = nemenyi_test(blocks);
  post.wilcoxon.assign(k, std::vector<TestResult>(k));
  post.wilcoxon_holm.assign(k, std::vector<double>(k, 1.0));
  std::vector<double> p_values;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      std::vector<double> x, y;
      for (const std::vector<double>& block : blocks) {
        x.push_back(block[i]);
        y.push_back(block[j]);
      }
      post.wilcoxon[i][j] = wilcoxon_signed_rank(x, y);
      p_values.push_back(post.wilcoxon[i][j].p_value);
    }
  }
  const std::vector<double> adjusted = holm_adjust(p_values);
  std::size_t at = 0;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j)
      post.wilcoxon_holm[i][j] = adjusted[at++];
  }
  post.smallest_wilcoxon_holm =
      std::min(1.0, static_cast<double>(p_values.size()) * smallest_wilcoxon_p(blocks.size()));
  return post;
}

std::pair<std::size_t, double> best_by_mean(const ReportProblem& problem,
                                            const ReportMeasure& measure) {
  std::size_t best = ReportProblem::npos;
  double best_mean = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t v = 0; v < problem.variants.size(); ++v) {
    const std::vector<double> values = problem.variants[v].finals(measure);
    if (values.empty()) continue;
    const double mean = describe(values).mean;
    const bool better = measure.better == Better::higher ? mean > best_mean : mean < best_mean;
    if (best == ReportProblem::npos || better) {
      best = v;
      best_mean = mean;
    }
  }
  return {best, best_mean};
}

EntropyLog entropy_log(const ReportProblem& problem) {
  EntropyLog log = EntropyLog::none;
  for (const ReportVariant& variant : problem.variants) {
    for (const ReportTrial& trial : variant.trials) {
      for (const GenerationStats& g : trial.log) {
        if (!std::isfinite(g.entropy)) continue;
        if (g.entropy != 0.0) return EntropyLog::varying;
        log = EntropyLog::all_zero;
      }
    }
  }
  return log;
}

std::string effect_text(double a12, const std::string& variant, const std::string& baseline) {
  if (std::isnan(a12)) return "–";
  const std::string magnitude = a12_magnitude(a12);
  if (magnitude == "negligible") return "negligible";
  return (a12 > 0.5 ? variant : baseline) + " better, " + magnitude;
}

}  // namespace detail

namespace {

namespace fs = std::filesystem;
using detail::best_by_mean;
using detail::Comparison;
using detail::effect_text;
using detail::ReportMeasure;
using detail::ReportProblem;
using detail::ReportTrial;
using detail::ReportVariant;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// front.csv: a header, then member,objective... in the problem's own sense.
ObjectiveMatrix read_front(const fs::path& path, std::size_t objectives) {
  std::ifstream in(path);
  if (!in) throw InvalidArgument(path.string() + ": cannot open file for reading");
  std::string line;
  std::getline(in, line);
  // The last column is `count` (members sharing the point) in runs that record it.
  const bool has_count = line.size() >= 6 && line.compare(line.size() - 6, 6, ",count") == 0;
  std::vector<double> values;
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (has_count) line.erase(std::min(line.rfind(','), line.size()));
    std::istringstream fields(line);
    std::string field;
    std::getline(fields, field, ',');  // member
    std::size_t count = 0;
    while (std::getline(fields, field, ',')) {
      try {
        values.push_back(std::stod(field));
      } catch (const std::exception&) {
        throw ParseError(path.string(), number, "expected a number, got '" + field + "'");
      }
      ++count;
    }
    if (count != objectives) {
      throw ParseError(path.string(), number,
                       "expected " + std::to_string(objectives) + " objective values");
    }
  }
  ObjectiveMatrix front(
      static_cast<Eigen::Index>(values.size() / std::max<std::size_t>(1, objectives)),
      static_cast<Eigen::Index>(objectives));
  for (std::size_t i = 0; i < values.size(); ++i)
    front(static_cast<Eigen::Index>(i / objectives), static_cast<Eigen::Index>(i % objectives)) =
        values[i];
  return front;
}

std::vector<ReportProblem> load_problems(const fs::path& directory, const Study& study,
                                         const std::vector<TrialSummary>& summary,
                                         const std::string& baseline, const Registries* given) {
  // A plug-in's problems are built by its code: the study's plug-ins are loaded when a problem
  // is not built in (a study of shaping plug-ins alone needs none of them here).
  Registries registries = given != nullptr ? *given : builtin_registries();
  const bool foreign = std::any_of(
      study.configurations.begin(), study.configurations.end(), [&](const StudyConfiguration& c) {
        return c.settings.scenario.empty() &&
               !registries.problems.contains(parse_spec(c.settings.problem, "problem spec").name);
      });
  if (foreign) {
    RunConfig plugins;
    plugins.plugins = study.plugins;
    load_run_plugins(plugins, registries);
  }
  std::vector<ReportProblem> problems;
  std::set<std::string> slugs;
  for (const StudyConfiguration& c : study.configurations) {
    auto found = std::find_if(problems.begin(), problems.end(),
                              [&](const ReportProblem& p) { return p.name == c.problem; });
    if (found == problems.end()) {
      ReportProblem problem;
      problem.name = c.problem;
      problem.slug = detail::file_slug(c.problem);
      for (int i = 2; slugs.count(problem.slug); ++i)
        problem.slug = detail::file_slug(c.problem) + "-" + std::to_string(i);
      slugs.insert(problem.slug);
      const Problem built = make_run_problem(c.settings, registries.problems);
      problem.objective_names = built.objective_names();
      problem.senses = built.senses();
      problem.reference_point = c.settings.reference_point;
      problem.scenario = c.settings.scenario;
      const ProblemDomain& domain = run_problem_domain(c.settings, registries.problems);
      if (domain.outcomes) problem.outcomes = domain.outcomes(built);
      problems.push_back(std::move(problem));
      found = problems.end() - 1;
    }
    ReportVariant variant;
    variant.configuration = &c;
    try {
      // What `moshape run` and `moshape study` warned about (a rule that changes nothing here).
      variant.warnings = resolve_run(c.settings, registries).warnings;
    } catch (const Error&) {
      // A configuration that no longer resolves (a scenario moved) has nothing to add here.
    }
    for (const TrialSummary& row : summary) {
      if (row.config != c.id) continue;
      ReportTrial trial;
      trial.seed = row.seed;
      trial.directory = directory / trial_path(c.id, row.seed);
      trial.summary = row;
      trial.log = read_generations((trial.directory / "generations.csv").string());
      trial.front = read_front(trial.directory / "front.csv", found->senses.size());
      flip_to_minimisation(trial.front, found->senses);
      for (MetricSpec& metric : read_run_metrics(trial.directory.string())) {
        const bool known = std::any_of(found->metrics.begin(), found->metrics.end(),
                                       [&](const MetricSpec& m) { return m.name == metric.name; });
        if (!known) found->metrics.push_back(std::move(metric));
      }
      variant.trials.push_back(std::move(trial));
    }
    if (found->reference_point.empty() && !variant.trials.empty()) {
      // The resolved reference point (the problem's default) is in the trial's run.yaml.
      found->reference_point =
          read_run_config((variant.trials.front().directory / "run.yaml").string()).reference_point;
    }
    found->variants.push_back(std::move(variant));
  }
  for (ReportProblem& problem : problems) {
    problem.baseline = ReportProblem::npos;
    double best_mean = -std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < problem.variants.size(); ++v) {
      const ReportVariant& variant = problem.variants[v];
      if (variant.configuration->variant == baseline) {
        problem.baseline = v;
        continue;
      }
      if (variant.trials.empty()) continue;
      const double mean = describe(variant.hypervolumes()).mean;
      if (mean > best_mean) {
        best_mean = mean;
        problem.best = v;
      }
    }
  }
  return problems;
}

// Values whose larger is better: a lower-is-better measure's negated, so A12 reads one way.
std::vector<double> oriented(std::vector<double> values, Better better) {
  if (better == Better::lower) {
    for (double& value : values)
      value = -value;
  }
  return values;
}

// Every variant against its problem's baseline by `measure` (a problem lacking the measure gets
// no rows); Holm over all of them, one family per test.
std::vector<Comparison> compare(const std::vector<ReportProblem>& problems,
                                const std::string& measure_name) {
  std::vector<Comparison> comparisons;
  for (std::size_t p = 0; p < problems.size(); ++p) {
    const ReportProblem& problem = problems[p];
    const std::vector<ReportMeasure> measures = problem.measures();
    const auto measure =
        std::find_if(measures.begin(), measures.end(),
                     [&](const ReportMeasure& m) { return m.name == measure_name; });
    if (measure == measures.end()) continue;
    for (std::size_t v = 0; v < problem.variants.size(); ++v) {
      if (v == problem.baseline) continue;
      Comparison c;
      c.problem = p;
      c.variant = v;
      const ReportVariant& variant = problem.variants[v];
      if (problem.baseline == ReportProblem::npos) {
        c.skipped = "the problem has no baseline variant";
      } else if (variant.finals(*measure).empty() ||
                 problem.variants[problem.baseline].finals(*measure).empty()) {
        c.skipped = "no finished trials on one side";
      }
      if (!c.skipped.empty()) {
        comparisons.push_back(c);
        continue;
      }
      const ReportVariant& base = problem.variants[problem.baseline];
      c.mann_whitney = mann_whitney_u(variant.finals(*measure), base.finals(*measure));
      c.a12 = vargha_delaney_a12(oriented(variant.finals(*measure), measure->better),
                                 oriented(base.finals(*measure), measure->better));
      std::vector<double> x, y;
      for (const ReportTrial& trial : variant.trials) {
        for (const ReportTrial& other : base.trials) {
          if (other.seed != trial.seed) continue;
          const double a = measure->final_value(trial), b = measure->final_value(other);
          if (std::isnan(a) || std::isnan(b)) continue;
          x.push_back(a);
          y.push_back(b);
        }
      }
      if (!x.empty()) c.wilcoxon = wilcoxon_signed_rank(x, y);
      comparisons.push_back(c);
    }
  }
  // Holm over every comparison of the report, one family per test.
  std::vector<double> mw, wsr;
  for (const Comparison& c : comparisons) {
    mw.push_back(c.skipped.empty() ? c.mann_whitney.p_value : nan);
    wsr.push_back(c.wilcoxon ? c.wilcoxon->p_value : nan);
  }
  const std::vector<double> mw_holm = holm_adjust(mw);
  const std::vector<double> wsr_holm = holm_adjust(wsr);
  for (std::size_t i = 0; i < comparisons.size(); ++i) {
    comparisons[i].mann_whitney_holm = mw_holm[i];
    comparisons[i].wilcoxon_holm = wsr_holm[i];
  }
  return comparisons;
}

// Friedman over the seeds every variant of the problem has, with three or more variants.
struct FriedmanOutcome {
  std::optional<TestResult> test;
  std::string skipped;
};

FriedmanOutcome friedman_of(const ReportProblem& problem, const ReportMeasure& measure) {
  FriedmanOutcome outcome;
  if (problem.variants.size() < 3) return outcome;
  const std::vector<std::vector<double>> blocks = detail::complete_blocks(problem, measure);
  if (blocks.size() < 2) {
    outcome.skipped = "fewer than 2 seeds finished for every variant";
  } else {
    outcome.test = friedman_test(blocks);
  }
  return outcome;
}

// Numbers as tables show them: `digits` significant digits, "–" for NaN.
std::string shown(double value, int digits = 6) {
  if (std::isnan(value)) return "–";
  std::ostringstream out;
  out << std::setprecision(digits) << value;
  return out.str();
}

std::string cell(const std::string& text) {
  std::string escaped;
  for (char c : text)
    escaped += c == '|' ? std::string("\\|") : std::string(1, c);
  return escaped;
}

std::string seed_list(const std::vector<std::uint64_t>& seeds) {
  bool consecutive = seeds.size() > 2;
  for (std::size_t i = 1; i < seeds.size(); ++i)
    consecutive = consecutive && seeds[i] == seeds[i - 1] + 1;
  if (consecutive) return std::to_string(seeds.front()) + ".." + std::to_string(seeds.back());
  std::vector<std::string> texts;
  for (std::uint64_t seed : seeds)
    texts.push_back(std::to_string(seed));
  return join(texts);
}

std::string duration(double seconds) {
  std::ostringstream out;
  if (seconds < 120) {
    out << std::fixed << std::setprecision(1) << seconds << " s";
  } else if (seconds < 7200) {
    out << std::fixed << std::setprecision(1) << seconds / 60 << " min";
  } else {
    out << std::fixed << std::setprecision(2) << seconds / 3600 << " h";
  }
  return out.str();
}

std::string budget(const RunConfig& settings) {
  return settings.evaluations > 0 ? std::to_string(settings.evaluations) + " evaluations"
                                  : std::to_string(settings.generations) + " generations";
}

std::string point_text(const std::vector<double>& point) {
  if (point.empty()) return "(the problem's default)";
  std::vector<std::string> texts;
  for (double value : point)
    texts.push_back(shortest_text(value));
  return "[" + join(texts) + "]";
}

// Footnotes: each distinct method once, numbered.
class Methods {
 public:
  std::string mark(const std::string& method) {
    auto found = std::find(methods_.begin(), methods_.end(), method);
    if (found == methods_.end()) found = methods_.insert(methods_.end(), method);
    return " [" + std::to_string(found - methods_.begin() + 1) + "]";
  }
  std::string notes() const {
    std::string text;
    for (std::size_t i = 0; i < methods_.size(); ++i)
      text += "[" + std::to_string(i + 1) + "] " + methods_[i] + "  \n";
    return text;
  }

 private:
  std::vector<std::string> methods_;
};

// stats.csv rows: problem,variant,baseline,quantity,value,note.
class StatsTable {
 public:
  void add(const std::string& problem, const std::string& variant, const std::string& baseline,
           const std::string& quantity, double value, const std::string& note = "") {
    text_ += csv_field(problem) + ',' + csv_field(variant) + ',' + csv_field(baseline) + ',' +
             quantity + ',' + (std::isnan(value) ? std::string("NA") : shortest_text(value)) + ',' +
             csv_field(note) + '\n';
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_ = "problem,variant,baseline,quantity,value,note\n";
};

struct WallTime {
  double compute = 0.0;  // sum of the trials' seconds
  double span = 0.0;     // first start to last end, from file times
};

WallTime wall_time(const std::vector<ReportProblem>& problems) {
  WallTime time;
  double first = std::numeric_limits<double>::infinity();
  double last = -first;
  for (const ReportProblem& problem : problems) {
    for (const ReportVariant& variant : problem.variants) {
      for (const ReportTrial& trial : variant.trials) {
        time.compute += trial.summary.seconds;
        const double end = std::chrono::duration<double>(
                               fs::last_write_time(trial.directory / "run.yaml").time_since_epoch())
                               .count();
        first = std::min(first, end - trial.summary.seconds);
        last = std::max(last, end);
      }
    }
  }
  time.span = last > first ? last - first : 0.0;
  return time;
}

std::string header_section(const fs::path& directory, const Study& study,
                           const std::vector<ReportProblem>& problems, const std::string& baseline,
                           std::size_t trials, std::size_t finished) {
  std::ostringstream md;
  md << "# Study report: " << study.name << "\n\n";
  if (finished < trials) {
    md << "**" << finished << " of " << trials
       << " trials finished.** The study is partial: every number below is of the finished "
          "trials only.\n\n";
  }
  std::set<std::string> versions;
  for (const ReportProblem& problem : problems) {
    for (const ReportVariant& variant : problem.variants) {
      for (const ReportTrial& trial : variant.trials) {
        const std::string& version = trial.summary.moshape_version;
        versions.insert(version.empty() ? "unknown" : version);
      }
    }
  }
  const WallTime time = wall_time(problems);
  md << "Study directory `" << directory.string() << "`; report by moshape " << version_string;
  if (!versions.empty())
    md << ", trials run by moshape "
       << join(std::vector<std::string>(versions.begin(), versions.end()));
  md << ".\n\n## What was run\n\n"
     << "- spec: `" << study.name << "` (resolved in `study.yaml` of the study directory: "
     << "every configuration with all its settings)\n"
     << "- seeds: " << seed_list(study.seeds) << " (" << study.seeds.size()
     << " per configuration, the same for every configuration, so comparisons are paired by "
        "seed)\n"
     << "- baseline: `" << baseline << "`"
     << (!study.baseline_given && baseline == study.baseline
             ? " (the spec names none, so the report takes the first variant; `baseline:` in "
               "the spec or `--baseline` choose another)"
             : "")
     << "\n"
     << "- trials: " << finished << " of " << trials << " finished; compute time "
     << duration(time.compute) << " (sum of the trials' times), wall time " << duration(time.span)
     << " (first trial's start to last trial's end)\n\n"
     << "| problem | variant | algorithm | shaping | refine | population | budget | finished |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const ReportProblem& problem : problems) {
    for (const ReportVariant& variant : problem.variants) {
      const StudyConfiguration& c = *variant.configuration;
      md << "| " << cell(c.problem) << " | " << cell(c.variant) << " | " << cell(c.algorithm)
         << " | `" << cell(c.shaping) << "` | "
         << (c.refine.empty() ? "–" : "`" + cell(c.refine) + "`") << " | " << c.settings.population
         << " | " << budget(c.settings) << " | " << variant.trials.size() << " of "
         << study.seeds.size() << " |\n";
    }
  }
  std::vector<std::string> warnings;
  for (const ReportProblem& problem : problems) {
    for (const ReportVariant& variant : problem.variants) {
      for (const std::string& warning : variant.warnings)
        warnings.push_back("- " + cell(problem.name) + ", `" +
                           cell(variant.configuration->variant) + "`: " + warning);
    }
  }
  if (!warnings.empty()) {
    md << "\n**Settings that change nothing** (warned about when the study ran):\n\n"
       << join(warnings, "\n") << "\n";
  }
  md << "\n| problem | objectives | hypervolume reference point |\n|---|---|---|\n";
  for (const ReportProblem& problem : problems) {
    std::vector<std::string> objectives;
    for (std::size_t i = 0; i < problem.senses.size(); ++i)
      objectives.push_back(problem.objective_names[i] + " (" + to_string(problem.senses[i]) + ")");
    md << "| " << cell(problem.name) << " | " << cell(join(objectives)) << " | "
       << point_text(problem.reference_point) << " |\n";
  }
  for (const ReportProblem& problem : problems) {
    if (problem.run_reference_point.empty()) continue;
    md << "\n**" << cell(problem.name) << ": reference point changed for this report.** Final "
       << "hypervolumes recomputed from each trial's front.csv with "
       << point_text(problem.reference_point) << " (the trials ran with "
       << point_text(problem.run_reference_point)
       << "); the curves over generations keep the trials' reference point; no trial was "
          "rerun and summary.csv is unchanged.\n";
  }
  md << "\nHypervolume is of the raw objectives of each trial's final non-dominated set "
        "(larger is better); \"best\" and \"worst\" are the largest and smallest.\n\n";
  return md.str();
}

// One yes/no criterion of the problem's domain (TrialOutcome, e.g. the rover's escape from the
// local optimum): per variant, the trials that achieved it, with a Wilson 95 % interval.
std::string outcome_section(const ReportProblem& problem, const TrialOutcome& outcome,
                            StatsTable& stats, std::string& summary) {
  std::ostringstream md;
  std::vector<std::string> counts;
  std::size_t any = 0;
  const bool kept = static_cast<bool>(outcome.judge_kept);
  md << "### " << outcome.title << "\n\n"
     << outcome.explanation << (kept ? " " + outcome.kept_explanation : std::string())
     << " Interval: Wilson score, 95 %.\n\n"
     << "| variant | trials | " << outcome.achieved_column << " | " << outcome.rate_column
     << " | 95 % interval | " << outcome.members_column << " |";
  if (kept) {
    md << " kept: " << outcome.achieved_column << " | kept: " << outcome.rate_column
       << " | 95 % interval | " << outcome.kept_members_column << " |";
  }
  md << "\n|---|---|---|---|---|---|" << (kept ? "---|---|---|---|" : "") << "\n";
  // One judge over a variant's trials: the count, the members, or why it could not be made.
  struct Tally {
    std::size_t achieved = 0, members = 0, meeting = 0;
    std::string failure;
  };
  const auto tally = [](const ReportVariant& variant, const auto& judge) {
    Tally t;
    for (const ReportTrial& trial : variant.trials) {
      try {
        const FrontVerdict verdict = judge(trial.directory.string());
        t.achieved += verdict.achieved ? 1 : 0;
        t.members += verdict.members;
        t.meeting += verdict.members_meeting;
      } catch (const Error& error) {
        t.failure = error.what();
        break;
      }
    }
    return t;
  };
  const auto record = [&](const std::string& label, const std::string& key, const Tally& t,
                          std::size_t trials) {
    const Proportion rate = wilson_interval(t.achieved, trials);
    stats.add(problem.name, label, "", key + "_trials", static_cast<double>(rate.trials));
    stats.add(problem.name, label, "", key + "_count", static_cast<double>(t.achieved));
    stats.add(problem.name, label, "", key + "_rate", rate.rate);
    stats.add(problem.name, label, "", key + "_wilson_low", rate.low, "Wilson score, 95 %");
    stats.add(problem.name, label, "", key + "_wilson_high", rate.high, "Wilson score, 95 %");
    return " | " + std::to_string(t.achieved) + " | " + shown(rate.rate, 3) + " | [" +
           shown(rate.low, 3) + ", " + shown(rate.high, 3) + "] | " + std::to_string(t.meeting) +
           " of " + std::to_string(t.members) + " |";
  };
  for (const ReportVariant& variant : problem.variants) {
    const std::string& label = variant.configuration->variant;
    const std::size_t trials = variant.trials.size();
    const Tally front = tally(variant, outcome.judge);
    md << "| " << cell(label) << " | " << trials;
    if (!front.failure.empty()) {
      md << " | not computed: " << cell(front.failure) << " | | | |";
    } else {
      md << record(label, outcome.name, front, trials);
      counts.push_back(label + " " + std::to_string(front.achieved) + " of " +
                       std::to_string(trials));
      any += front.achieved;
    }
    if (kept) {
      const Tally all = tally(variant, outcome.judge_kept);
      if (!all.failure.empty()) {
        md << " not computed: " << cell(all.failure) << " | | | |";
      } else {
        md << " " << record(label, outcome.name + "_kept", all, trials).substr(3);
        any += all.achieved;
        if (front.failure.empty()) {
          counts.back() += " (" + std::to_string(all.achieved) + " counting all it kept)";
        }
      }
    }
    md << "\n";
  }
  md << "\n";
  summary = outcome.title + ": " +
            (any == 0 && !counts.empty() ? "no trial of any variant (" + join(counts) + ")"
                                         : join(counts)) +
            ".";
  if (any == 0 && !counts.empty() && !outcome.none_achieved.empty())
    summary += " " + outcome.none_achieved;
  return md.str();
}

// The level every verdict of a report is at.
constexpr double alpha = 0.05;

// "" when a two-sample test of n against n0 trials can reach p < alpha, else why it cannot.
std::string too_few_trials(std::size_t n, std::size_t n0) {
  const double smallest = smallest_mann_whitney_p(n, n0);
  if (smallest < alpha) return "";
  return "too few trials for p < " + shortest_text(alpha) + " (" + std::to_string(n) + " and " +
         std::to_string(n0) + ": the smallest p any data give is " + shown(smallest, 3) + ")";
}

// "<quantity>" for hypervolume (the names stats.csv always had), "<metric>_<quantity>" else.
std::string quantity_key(const ReportMeasure& measure, const std::string& quantity) {
  return measure.declared ? measure.name + "_" + quantity : quantity;
}

// What a variant ran, for stats.csv's note of its `n` row (a variant's label may be a name):
// its canonical shaping spec, and its refinement when it has one.
std::string spec_note(const ReportProblem& problem, std::size_t v) {
  const StudyConfiguration& c = *problem.variants[v].configuration;
  return "shaping " + c.shaping + (c.refine.empty() ? std::string() : "; refine " + c.refine);
}

// The final values per variant: n, mean, spread, and the best and worst trial in the measure's
// own direction.
std::string measure_table(const ReportProblem& problem, const ReportMeasure& measure,
                          StatsTable& stats) {
  std::ostringstream md;
  if (measure.declared) {
    md << "### Final " << measure.name << " (" << to_string(measure.better) << " is better)\n\n"
       << measure.description
       << ", declared by the trials (metrics.csv), of the final population.\n\n";
  } else {
    md << "### Final hypervolume\n\n";
  }
  md << "| variant | n | mean ± s.e. | sd | median | IQR | best | worst |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  const bool higher = measure.better == Better::higher;
  for (std::size_t v = 0; v < problem.variants.size(); ++v) {
    const std::string& label = problem.variants[v].configuration->variant;
    const std::string name = cell(label) + (v == problem.baseline ? " (baseline)" : "");
    const std::vector<double> values = problem.variants[v].finals(measure);
    if (values.empty()) {
      md << "| " << name << " | 0 | – | – | – | – | – | – |\n";
      stats.add(problem.name, label, "", quantity_key(measure, "n"), 0, spec_note(problem, v));
      continue;
    }
    const DescriptiveStatistics d = describe(values);
    const double best = higher ? d.maximum : d.minimum;
    const double worst = higher ? d.minimum : d.maximum;
    md << "| " << name << " | " << d.n << " | " << shown(d.mean) << " ± "
       << shown(d.standard_error, 4) << " | " << shown(d.standard_deviation, 4) << " | "
       << shown(d.median) << " | " << shown(d.iqr, 4) << " | " << shown(best) << " | "
       << shown(worst) << " |\n";
    const std::pair<const char*, double> rows[] = {{"n", static_cast<double>(d.n)},
                                                   {"mean", d.mean},
                                                   {"standard_error", d.standard_error},
                                                   {"standard_deviation", d.standard_deviation},
                                                   {"median", d.median},
                                                   {"iqr", d.iqr},
                                                   {"best", best},
                                                   {"worst", worst}};
    for (const auto& [quantity, value] : rows) {
      stats.add(problem.name, label, "", quantity_key(measure, quantity), value,
                std::string(quantity) == "n" ? spec_note(problem, v) : std::string());
    }
  }
  return md.str();
}

// The tests of the measure's final values against the baseline, and Friedman's over all
// variants.
std::string measure_tests(const ReportProblem& problem, std::size_t p, const ReportMeasure& measure,
                          const std::vector<Comparison>& comparisons, const std::string& baseline,
                          Methods& methods, StatsTable& stats) {
  std::ostringstream md;
  const std::string base = problem.baseline == ReportProblem::npos
                               ? baseline
                               : problem.variants[problem.baseline].configuration->variant;
  const std::string what = measure.declared ? measure.name : std::string("hypervolume");
  md << "\n### " << (measure.declared ? measure.name + " against" : std::string("Against"))
     << " the baseline `" << base << "`\n\n"
     << "Two-sided tests of the final " << what << "; p (Holm): adjusted over "
     << (comparisons.size() == 1 ? std::string("the one comparison")
                                 : "all " + std::to_string(comparisons.size()) + " comparisons")
     << " of this report" << (measure.declared ? " by " + measure.name : std::string())
     << ", per test. A12: the probability that a trial of the variant beats one of the baseline "
     << (measure.declared ? "(" + to_string(measure.better) + " " + measure.name +
                                " is better; 0.5: no difference)"
                          : std::string("(0.5: no difference)"))
     << ".\n\n"
     << "| variant | n | W | p Mann–Whitney | p (Holm) | pairs | V | p Wilcoxon | p (Holm) | A12 "
        "| effect |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto key = [&](const std::string& quantity) { return quantity_key(measure, quantity); };
  for (const Comparison& c : comparisons) {
    if (c.problem != p) continue;
    const ReportVariant& variant = problem.variants[c.variant];
    const std::string& label = variant.configuration->variant;
    const std::size_t n = variant.finals(measure).size();
    if (!c.skipped.empty()) {
      md << "| " << cell(label) << " | " << n << " | " << c.skipped << " | | | | | | | | |\n";
      continue;
    }
    md << "| " << cell(label) << " | " << n << " | " << shown(c.mann_whitney.statistic) << " | "
       << shown(c.mann_whitney.p_value, 4) << methods.mark(c.mann_whitney.method) << " | "
       << shown(c.mann_whitney_holm, 4) << " | ";
    if (c.wilcoxon) {
      md << c.wilcoxon->n << " | " << shown(c.wilcoxon->statistic) << " | "
         << shown(c.wilcoxon->p_value, 4) << methods.mark(c.wilcoxon->method) << " | "
         << shown(c.wilcoxon_holm, 4) << " | ";
    } else {
      md << "0 | – | – | – | ";
    }
    const std::string effect = effect_text(c.a12, label, base);
    const std::string few =
        too_few_trials(n, problem.variants[problem.baseline].finals(measure).size());
    md << shown(c.a12, 3) << " | " << cell(effect) << (few.empty() ? "" : "; " + few) << " |\n";
    stats.add(problem.name, label, base, key("mann_whitney_w"), c.mann_whitney.statistic);
    stats.add(problem.name, label, base, key("mann_whitney_p"), c.mann_whitney.p_value,
              c.mann_whitney.method);
    stats.add(problem.name, label, base, key("mann_whitney_p_holm"), c.mann_whitney_holm);
    if (c.wilcoxon) {
      stats.add(problem.name, label, base, key("wilcoxon_pairs"),
                static_cast<double>(c.wilcoxon->n));
      stats.add(problem.name, label, base, key("wilcoxon_v"), c.wilcoxon->statistic);
      stats.add(problem.name, label, base, key("wilcoxon_p"), c.wilcoxon->p_value,
                c.wilcoxon->method);
      stats.add(problem.name, label, base, key("wilcoxon_p_holm"), c.wilcoxon_holm);
    }
    stats.add(problem.name, label, base, key("a12"), c.a12, effect);
  }
  md << "\n";
  const FriedmanOutcome friedman = friedman_of(problem, measure);
  if (friedman.test) {
    const TestResult& f = *friedman.test;
    md << "Friedman test" << (measure.declared ? " of " + measure.name : std::string())
       << " over the " << f.n << " seeds every variant finished: χ² = " << shown(f.statistic, 4)
       << ", " << problem.variants.size() - 1 << " degrees of freedom, p = " << shown(f.p_value, 4)
       << methods.mark(f.method) << ".\n\n";
    stats.add(problem.name, "", "", key("friedman_chi_square"), f.statistic);
    stats.add(problem.name, "", "", key("friedman_df"),
              static_cast<double>(problem.variants.size() - 1));
    stats.add(problem.name, "", "", key("friedman_blocks"), static_cast<double>(f.n));
    stats.add(problem.name, "", "", key("friedman_p"), f.p_value, f.method);
  } else if (!friedman.skipped.empty()) {
    md << "Friedman test" << (measure.declared ? " of " + measure.name : std::string())
       << ": not computed, " << friedman.skipped << ".\n\n";
  }
  return md.str();
}

// Replaces the reference point of each problem `references` names and recomputes its trials'
// final hypervolumes from their fronts with it; refuses unknown problems and wrong sizes.
void apply_references(std::vector<ReportProblem>& problems,
                      const std::map<std::string, std::vector<double>>& references) {
  std::vector<std::string> names;
  for (const ReportProblem& problem : problems)
    names.push_back(problem.name);
  for (const auto& entry : references) {
    const auto found = std::find_if(problems.begin(), problems.end(),
                                    [&](const ReportProblem& p) { return p.name == entry.first; });
    if (found == problems.end()) {
      throw InvalidArgument(
          invalid_text("", "--reference", entry.first, "a problem of the study: " + join(names)));
    }
    if (entry.second.size() != found->senses.size()) {
      throw InvalidArgument(invalid_text(
          "", "--reference " + entry.first, point_text(entry.second),
          std::to_string(found->senses.size()) + " coordinates, one per objective of the problem"));
    }
    found->run_reference_point = found->reference_point;
    found->reference_point = entry.second;
    Vector minimised(static_cast<Eigen::Index>(entry.second.size()));
    for (std::size_t i = 0; i < entry.second.size(); ++i)
      minimised[static_cast<Eigen::Index>(i)] =
          found->senses[i] == Sense::maximise ? -entry.second[i] : entry.second[i];
    for (ReportVariant& variant : found->variants) {
      for (ReportTrial& trial : variant.trials)
        trial.summary.hypervolume = hypervolume(trial.front, minimised);
    }
  }
}

// Which pairs of variants differ, after Friedman's test: mean ranks, Nemenyi's critical
// difference and every pair by Nemenyi and by Holm-adjusted Wilcoxon signed-rank tests.
std::string post_hoc_section(const ReportProblem& problem, const ReportMeasure& measure,
                             const detail::PostHoc& post, Methods& methods, StatsTable& stats) {
  const auto key = [&](const std::string& quantity) { return quantity_key(measure, quantity); };
  const auto label = [&](std::size_t v) -> const std::string& {
    return problem.variants[v].configuration->variant;
  };
  const NemenyiOutcome& nemenyi = post.nemenyi;
  const std::size_t k = nemenyi.mean_ranks.size();
  std::ostringstream md;
  md << "### Which variants differ" << (measure.declared ? " by " + measure.name : std::string())
     << "\n\n"
     << "Over the " << post.seeds << " seeds every variant finished, ranked within each seed (1 = "
     << (measure.declared ? "the best " + measure.name : std::string("the highest hypervolume"))
     << "). Nemenyi's test: two variants differ at α = " << shortest_text(alpha)
     << " when their mean ranks differ by at least the critical difference CD = q·√(k(k+1)/(6N)) "
        "= "
     << shown(nemenyi.critical_difference, 3) << " (k = " << k << ", N = " << post.seeds
     << "; Demšar 2006). Wilcoxon: the signed-rank test of each pair over the same seeds, "
        "Holm-adjusted over the problem's "
     << k * (k - 1) / 2 << " pairs.\n\n";
  stats.add(problem.name, "", "", key("nemenyi_cd"), nemenyi.critical_difference,
            "alpha " + shortest_text(alpha));
  md << "| variant | mean rank |\n|---|---|\n";
  for (std::size_t v : post.rank_order()) {
    md << "| " << cell(label(v)) << " | " << shown(nemenyi.mean_ranks[v], 3) << " |\n";
    stats.add(problem.name, label(v), "", key("mean_rank"), nemenyi.mean_ranks[v]);
  }
  md << "\n";
  const bool reachable = post.can_reach(alpha);
  if (!reachable) {
    md << "**Too few seeds for a verdict:** with " << post.seeds << " seeds and " << k
       << " variants the smallest p Nemenyi's test can give is "
       << shown(smallest_nemenyi_p(k, post.seeds), 3)
       << " and the smallest Holm-adjusted Wilcoxon p " << shown(post.smallest_wilcoxon_holm, 3)
       << ", both at or above " << shortest_text(alpha)
       << "; the pairs are listed without one.\n\n";
  }
  struct Pair {
    std::size_t better, worse;
    double difference;
  };
  std::vector<Pair> pairs;
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t b = a + 1; b < k; ++b) {
      const bool a_first = nemenyi.mean_ranks[a] <= nemenyi.mean_ranks[b];
      pairs.push_back({a_first ? a : b, a_first ? b : a,
                       std::abs(nemenyi.mean_ranks[a] - nemenyi.mean_ranks[b])});
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& x, const Pair& y) { return x.difference > y.difference; });
  md << "| pair (better-ranked first) | rank difference | p Nemenyi | p Wilcoxon (Holm) | verdict "
        "|\n|---|---|---|---|---|\n";
  std::size_t differing = 0;
  for (const Pair& pair : pairs) {
    const std::size_t i = std::min(pair.better, pair.worse), j = std::max(pair.better, pair.worse);
    const double p_nemenyi = nemenyi.p_values[i][j];
    const double p_wilcoxon = post.wilcoxon_holm[i][j];
    const bool by_nemenyi = p_nemenyi < alpha, by_wilcoxon = p_wilcoxon < alpha;
    std::string verdict = "–";
    if (reachable) {
      verdict = by_nemenyi && by_wilcoxon ? label(pair.better) + " better (both tests)"
                : by_nemenyi              ? label(pair.better) + " better (Nemenyi only)"
                : by_wilcoxon             ? label(pair.better) + " better (Wilcoxon only)"
                                          : "no difference shown";
    }
    differing += by_nemenyi || by_wilcoxon ? 1 : 0;
    md << "| " << cell(label(pair.better)) << " – " << cell(label(pair.worse)) << " | "
       << shown(pair.difference, 3) << " | " << shown(p_nemenyi, 4) << " | " << shown(p_wilcoxon, 4)
       << methods.mark(post.wilcoxon[i][j].method) << " | " << cell(verdict) << " |\n";
    stats.add(problem.name, label(pair.better), label(pair.worse), key("nemenyi_p"), p_nemenyi,
              "Nemenyi, studentized range, infinite degrees of freedom");
    stats.add(problem.name, label(pair.better), label(pair.worse), key("pairwise_wilcoxon_p"),
              post.wilcoxon[i][j].p_value, post.wilcoxon[i][j].method);
    stats.add(problem.name, label(pair.better), label(pair.worse), key("pairwise_wilcoxon_p_holm"),
              p_wilcoxon);
  }
  md << "\n" << differing << " of " << pairs.size() << " pairs differ by at least one test.\n\n";
  return md.str();
}

// The sentences a reader should take away from a problem, from the numbers: the best variant,
// what differs from the baseline after Holm, the top group of Nemenyi's ranks, the domain's
// outcomes.
std::string in_short(const ReportProblem& problem, std::size_t p, const ReportMeasure& measure,
                     const std::vector<Comparison>& comparisons,
                     const std::optional<detail::PostHoc>& post,
                     const std::vector<std::string>& outcomes) {
  const auto label = [&](std::size_t v) -> const std::string& {
    return problem.variants[v].configuration->variant;
  };
  std::vector<std::string> sentences;
  const auto [best, best_mean] = best_by_mean(problem, measure);
  if (best == ReportProblem::npos) return "";
  const std::string what = measure.declared ? measure.name : std::string("hypervolume");
  sentences.push_back(std::string(measure.better == Better::higher ? "Highest" : "Lowest") +
                      " mean final " + what + ": `" + label(best) + "` (" + shown(best_mean, 4) +
                      (best == problem.baseline ? ", the baseline" : "") + ").");
  if (problem.baseline != ReportProblem::npos) {
    std::vector<std::string> better, worse;
    std::size_t tested = 0, unreachable = 0;
    for (const Comparison& c : comparisons) {
      if (c.problem != p || !c.skipped.empty()) continue;
      ++tested;
      const std::size_t n = problem.variants[c.variant].finals(measure).size();
      const std::size_t n0 = problem.variants[problem.baseline].finals(measure).size();
      if (!too_few_trials(n, n0).empty()) ++unreachable;
      if (!(c.mann_whitney_holm < alpha)) continue;
      const std::string text =
          "`" + label(c.variant) + "` (" + a12_magnitude(c.a12) + ", A12 " + shown(c.a12, 2) + ")";
      (c.a12 > 0.5 ? better : worse).push_back(text);
    }
    const std::string base = "`" + label(problem.baseline) + "`";
    if (unreachable == tested && tested > 0) {
      sentences.push_back("Too few trials for any test against the baseline " + base +
                          " to reach p < " + shortest_text(alpha) + ".");
    } else if (better.empty() && worse.empty()) {
      sentences.push_back("No variant differs from the baseline " + base +
                          " after Holm's correction (Mann–Whitney, α = " + shortest_text(alpha) +
                          ").");
    } else {
      std::string sentence = "Against the baseline " + base +
                             " after Holm's correction (Mann–Whitney, α = " + shortest_text(alpha) +
                             "): ";
      if (!better.empty()) sentence += "better " + join(better);
      if (!better.empty() && !worse.empty()) sentence += "; ";
      if (!worse.empty()) sentence += "worse " + join(worse);
      const std::size_t rest = tested - better.size() - worse.size();
      if (rest > 0)
        sentence += "; " + std::to_string(rest) + " other" + (rest == 1 ? "" : "s") +
                    " not shown to differ";
      sentences.push_back(sentence + ".");
    }
  }
  if (post && post->can_reach(alpha)) {
    const NemenyiOutcome& n = post->nemenyi;
    const double top = *std::min_element(n.mean_ranks.begin(), n.mean_ranks.end());
    std::vector<std::string> group;
    for (std::size_t v = 0; v < n.mean_ranks.size(); ++v) {
      if (n.mean_ranks[v] - top < n.critical_difference) group.push_back("`" + label(v) + "`");
    }
    sentences.push_back("Nemenyi's top group (mean rank within CD = " +
                        shown(n.critical_difference, 3) + " of the best): " + join(group) + ".");
  }
  for (const std::string& outcome : outcomes)
    sentences.push_back(outcome);
  std::string md = "**In short** (generated from the numbers below):\n\n";
  for (const std::string& sentence : sentences)
    md += "- " + sentence + "\n";
  return md + "\n";
}

}  // namespace

ReportOutcome write_report(const std::string& directory, const ReportOptions& options) {
  const fs::path dir(directory);
  if (!fs::exists(dir / "study.yaml")) {
    throw InvalidArgument(directory +
                          " is not a study directory (it has no study.yaml; `moshape study SPEC "
                          "--out DIR` makes one)");
  }
  const Study study = read_study(directory);
  const std::vector<TrialSummary> summary = read_trial_summaries(directory, study);
  // --baseline names a label, or the shaping spec of one variant.
  const std::string baseline =
      options.baseline.empty() ? study.baseline
                               : variant_label_of(study, options.baseline,
                                                  options.registries ? options.registries->shapers
                                                                     : builtin_shaper_registry(),
                                                  "baseline");
  std::vector<ReportProblem> problems =
      load_problems(dir, study, summary, baseline, options.registries);
  apply_references(problems, options.references);
  for (ReportProblem& problem : problems)
    problem.hypervolume_post_hoc = detail::post_hoc_of(problem, problem.measures().front());
  ReportOutcome outcome;
  outcome.trials = study.configurations.size() * study.seeds.size();
  outcome.finished = summary.size();
  const fs::path report =
      options.out.empty() ? dir / "report" / "report.md" : fs::path(options.out);
  const fs::path folder = report.has_parent_path() ? report.parent_path() : fs::path(".");
  fs::create_directories(folder);
  outcome.report = report.string();
  outcome.stats = (folder / "stats.csv").string();

  detail::DrawnFigures figures;
  if (options.figures_script.empty()) {
    figures.per_problem.resize(problems.size());
    figures.problems = "no figures were drawn (no drawing script was given)";
  } else {
    figures = detail::draw_report_figures(problems, folder, options);
  }
  outcome.figure_problems = figures.problems;

  StatsTable stats;
  std::ostringstream md;
  md << header_section(dir, study, problems, baseline, outcome.trials, outcome.finished);
  if (!figures.problems.empty()) md << "**Figures:** " << figures.problems << "\n\n";
  Methods methods;
  // Comparisons by every measure a problem has, Holm-adjusted per measure and test.
  detail::Comparisons comparisons;
  for (const ReportProblem& problem : problems) {
    for (const ReportMeasure& measure : problem.measures()) {
      if (!comparisons.count(measure.name))
        comparisons[measure.name] = compare(problems, measure.name);
    }
  }
  for (std::size_t p = 0; p < problems.size(); ++p) {
    const ReportProblem& problem = problems[p];
    md << "## " << problem.name << "\n\n";
    std::ostringstream body;
    const std::vector<ReportMeasure> measures = problem.measures();
    for (const ReportMeasure& measure : measures) {
      body << measure_table(problem, measure, stats)
           << measure_tests(problem, p, measure, comparisons[measure.name], baseline, methods,
                            stats);
      const std::optional<detail::PostHoc> post =
          measure.declared ? detail::post_hoc_of(problem, measure) : problem.hypervolume_post_hoc;
      if (post) body << post_hoc_section(problem, measure, *post, methods, stats);
    }
    std::vector<std::string> outcome_summaries;
    for (const TrialOutcome& outcome : problem.outcomes) {
      std::string summary;
      body << outcome_section(problem, outcome, stats, summary);
      outcome_summaries.push_back(summary);
    }
    if (!measures.empty()) {
      md << in_short(problem, p, measures.front(), comparisons[measures.front().name],
                     problem.hypervolume_post_hoc, outcome_summaries);
    }
    md << body.str();
    const detail::EntropyLog entropy = detail::entropy_log(problem);
    if (entropy == detail::EntropyLog::none) {
      md << "The trials logged no behaviour entropy (the entropy column of generations.csv is "
            "nan), so there is no entropy figure.\n\n";
    } else if (entropy == detail::EntropyLog::all_zero) {
      md << "The logged behaviour entropy is 0 in every generation of every trial: each member's "
            "behaviour is a single sample, which has no spread to measure, so there is no "
            "entropy figure.\n\n";
    }
    if (p < figures.per_problem.size() && !figures.per_problem[p].empty()) {
      md << "### Figures\n\n";
      for (const detail::ReportFigure& figure : figures.per_problem[p])
        md << "![" << figure.title << "](" << figure.file << ")\n\n*" << figure.caption << "*\n\n";
    }
  }
  if (!methods.notes().empty()) md << "## Methods\n\n" << methods.notes();
  replace_whole_file(outcome.stats, stats.text());
  outcome.html = (folder / "index.html").string();
  replace_whole_file(outcome.html, detail::html_report(md.str(), folder));
  if (options.latex) {
    outcome.latex = (folder / "tables.tex").string();
    replace_whole_file(outcome.latex, detail::latex_tables(problems, comparisons));
  }
  replace_whole_file(report, md.str());  // last: everything it links exists
  for (const auto& list : figures.per_problem) {
    for (const detail::ReportFigure& figure : list)
      outcome.figures.push_back((folder / figure.file).string());
  }
  return outcome;
}

}  // namespace moshape
