// summary.csv: one tidy row per finished trial, always rebuilt from the trial directories.
#include <boost/accumulators/accumulators.hpp>
#include <boost/accumulators/statistics/mean.hpp>
#include <boost/accumulators/statistics/stats.hpp>
#include <boost/accumulators/statistics/variance.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <moshape/algorithms/refinement.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/spec.hpp>
#include <moshape/core/text.hpp>
#include <moshape/runs/output_files.hpp>
#include <moshape/runs/single_run.hpp>
#include <moshape/studies/study.hpp>

namespace moshape {
namespace {

namespace fs = std::filesystem;

// Settings that have columns of their own or describe the problem rather than the variant.
const std::set<std::string> fixed_settings = {"scenario", "problem", "algorithm",
                                              "shaping",  "refine",  "plugins",
                                              "seed",     "threads", "reference_point"};

// A varying column: its name and each configuration's value.
struct VaryingColumn {
  std::string name;
  std::map<std::string, std::string> values;  // config id -> text
};

std::map<std::string, std::string> spec_parameters(const std::string& spec) {
  std::map<std::string, std::string> values;
  if (spec.empty()) return values;
  for (const auto& [key, value] : parse_spec(spec, "spec").parameters)
    values[key] = value;
  return values;
}

std::vector<VaryingColumn> varying_columns(const Study& study) {
  std::vector<VaryingColumn> columns;
  // A column when the configurations that have the setting give it two values or more (a
  // parameter of one rule only, e.g. beta, is empty for the others).
  auto add_if_varying = [&](const std::string& name, const std::map<std::string, std::string>& v) {
    std::set<std::string> distinct;
    for (const auto& [id, value] : v)
      distinct.insert(value);
    if (distinct.size() > 1) columns.push_back({name, v});
  };
  for (const RunField& field : run_fields()) {
    if (fixed_settings.count(field.key)) continue;
    std::map<std::string, std::string> values;
    for (const StudyConfiguration& c : study.configurations) {
      // A scenario fixes the sizes: its 0 ("the problem's own") would read as a count.
      const bool sized_by_scenario =
          (field.key == "objectives" || field.key == "variables") && !c.settings.scenario.empty();
      values[c.id] = sized_by_scenario ? "" : join(field.get(c.settings), " ");
    }
    add_if_varying(field.key, values);
  }
  // Parameters of the shaping and refinement specs (beta, k, ...), in order of appearance.
  for (const bool shaping : {true, false}) {
    std::vector<std::string> names;
    std::map<std::string, std::map<std::string, std::string>> values;
    for (const StudyConfiguration& c : study.configurations) {
      for (const auto& [key, value] : spec_parameters(shaping ? c.shaping : c.refine)) {
        if (!values.count(key)) names.push_back(key);
        values[key][c.id] = value;
      }
    }
    for (const std::string& name : names) {
      const bool taken = find_run_field(name) != nullptr || !shaping;
      add_if_varying(taken ? (shaping ? "shaping_" : "refine_") + name : name, values[name]);
    }
  }
  return columns;
}

std::size_t distinct_front_points(const fs::path& front) {
  std::ifstream in(front);
  if (!in) throw InvalidArgument(front.string() + ": cannot open file for reading");
  std::string line;
  std::getline(in, line);  // header
  // The objectives are the columns between `member` and a last `count` column (older runs:
  // everything after `member`, possibly with repeated points).
  const bool has_count = line.size() >= 6 && line.compare(line.size() - 6, 6, ",count") == 0;
  std::set<std::string> points;
  while (std::getline(in, line)) {
    if (has_count) line.erase(std::min(line.rfind(','), line.size()));
    const auto comma = line.find(',');
    if (comma != std::string::npos) points.insert(line.substr(comma + 1));
  }
  return points.size();
}

// The moshape_version line of a run.yaml, "" when there is none (a hand-written file).
std::string recorded_version(const fs::path& run_yaml) {
  std::ifstream in(run_yaml);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("moshape_version:", 0) == 0) return trim(line.substr(16));
  }
  return "";
}

std::string number(double value) {
  std::ostringstream out;
  out << std::setprecision(17) << value;
  return out.str();
}

// The trials (config/seed-r) an existing summary.csv lists; none when there is none.
std::set<std::string> listed_trials(const fs::path& summary) {
  std::set<std::string> trials;
  std::ifstream in(summary);
  std::string line;
  if (!in || !std::getline(in, line)) return trials;
  const std::vector<std::string> header = csv_fields(line);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t config = column("config"), seed = column("seed");
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = csv_fields(line);
    if (config < fields.size() && seed < fields.size())
      trials.insert(fields[config] + "/seed-" + fields[seed]);
  }
  return trials;
}

}  // namespace

std::vector<std::string> summary_columns(const Study& study) {
  std::vector<std::string> columns = {"config",  "problem", "algorithm",
                                      "variant", "shaping", "refine"};
  for (const VaryingColumn& column : varying_columns(study))
    columns.push_back(column.name);
  for (const char* name : {"seed", "hypervolume", "evaluations", "generations", "seconds",
                           "front_size", "entropy", "moshape_version"})
    columns.push_back(name);
  return columns;
}

std::vector<std::string> summary_metric_names(const std::vector<TrialSummary>& summary) {
  std::vector<std::string> names;
  for (const TrialSummary& row : summary) {
    for (const std::string& name : row.metric_names) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

TrialSummary summarise_trial(const std::string& trial_directory, const std::string& config,
                             std::uint64_t seed, bool refined_after) {
  const fs::path dir(trial_directory);
  const std::vector<GenerationStats> log = read_generations((dir / "generations.csv").string());
  if (log.empty()) {
    throw ParseError((dir / "generations.csv").string(), 1, "expected at least one generation");
  }
  const GenerationStats& last = log.back();
  TrialSummary summary;
  summary.config = config;
  summary.seed = seed;
  summary.hypervolume = last.hypervolume;
  summary.evaluations = last.evaluations;
  // An after-run refinement's row comes after the algorithm's last generation.
  summary.generations =
      refined_after && last.generation > 0 ? last.generation - 1 : last.generation;
  summary.seconds = last.seconds;
  summary.front_size = distinct_front_points(dir / "front.csv");
  summary.entropy = last.entropy;
  summary.metrics = last.metrics;
  summary.moshape_version = recorded_version(dir / "run.yaml");
  for (const MetricSpec& metric : read_run_metrics(trial_directory))
    summary.metric_names.push_back(metric.name);
  for (const auto& [name, value] : last.metrics) {
    if (std::find(summary.metric_names.begin(), summary.metric_names.end(), name) ==
        summary.metric_names.end())
      summary.metric_names.push_back(name);
  }
  return summary;
}

std::vector<TrialSummary> read_trial_summaries(const std::string& directory, const Study& study) {
  std::vector<TrialSummary> rows;
  for (const StudyConfiguration& c : study.configurations) {
    for (std::uint64_t seed : study.seeds) {
      const fs::path trial = fs::path(directory) / trial_path(c.id, seed);
      if (fs::exists(trial)) {
        const bool refined_after = !c.refine.empty() && parse_refinement_spec(c.refine).every == 0;
        rows.push_back(summarise_trial(trial.string(), c.id, seed, refined_after));
      }
    }
  }
  return rows;
}

std::vector<TrialSummary> rebuild_summary(const std::string& directory, const Study& study) {
  const std::vector<TrialSummary> rows = read_trial_summaries(directory, study);
  const std::vector<VaryingColumn> varying = varying_columns(study);
  const std::vector<std::string> metrics = summary_metric_names(rows);
  std::vector<std::string> columns = summary_columns(study);
  columns.insert(columns.end(), metrics.begin(), metrics.end());
  std::ostringstream out;
  out << join(columns, ",") << '\n';
  for (const TrialSummary& row : rows) {
    const StudyConfiguration& c = study.configuration(row.config);
    out << c.id << ',' << csv_field(c.problem) << ',' << csv_field(c.algorithm) << ','
        << csv_field(c.variant) << ',' << csv_field(c.shaping) << ',' << csv_field(c.refine);
    for (const VaryingColumn& column : varying) {
      const auto found = column.values.find(c.id);
      out << ',' << csv_field(found == column.values.end() ? "" : found->second);
    }
    out << ',' << row.seed << ',' << number(row.hypervolume) << ',' << row.evaluations << ','
        << row.generations << ',' << number(row.seconds) << ',' << row.front_size << ','
        << number(row.entropy) << ',' << csv_field(row.moshape_version);
    for (const std::string& name : metrics) {
      const auto found = row.metrics.find(name);
      out << ',' << (found == row.metrics.end() ? std::string() : number(found->second));
    }
    out << '\n';
  }
  // A summary is only ever replaced by one at least as complete: a trial it lists whose
  // directory is gone (or not visible) is named, and the file kept.
  std::set<std::string> now;
  for (const TrialSummary& row : rows)
    now.insert(row.config + "/seed-" + std::to_string(row.seed));
  std::vector<std::string> lost;
  for (const std::string& trial : listed_trials(fs::path(directory) / "summary.csv")) {
    if (!now.count(trial)) lost.push_back("trials/" + trial);
  }
  if (!lost.empty()) {
    throw Error((fs::path(directory) / "summary.csv").string() + " lists " + join(lost) +
                ", which the study directory no longer holds; the summary is not replaced by a "
                "smaller one: rerun the study to run those trials again (or remove their rows "
                "from summary.csv if they were removed on purpose)");
  }
  replace_whole_file(fs::path(directory) / "summary.csv", out.str());
  return rows;
}

std::vector<TrialSummary> rebuild_summary_when_visible(const std::string& directory,
                                                       const Study& study,
                                                       const std::vector<std::string>& expected,
                                                       std::chrono::milliseconds wait) {
  const auto deadline = std::chrono::steady_clock::now() + wait;
  for (;;) {
    std::vector<std::string> missing;
    for (const std::string& trial : expected) {
      std::error_code error;
      if (!fs::exists(fs::path(directory) / trial / "run.yaml", error)) missing.push_back(trial);
    }
    if (missing.empty()) return rebuild_summary(directory, study);
    if (std::chrono::steady_clock::now() >= deadline) {
      throw Error("trials reported finished are not visible in " + directory + " after " +
                  std::to_string(wait.count()) +
                  " ms (a network file system's cache?): " + join(missing) +
                  "; summary.csv was left as it was: rerun the same command to " + "rebuild it");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

std::string study_overview(const Study& study, const std::vector<TrialSummary>& summary) {
  namespace acc = boost::accumulators;
  using Statistics = acc::accumulator_set<double, acc::stats<acc::tag::mean, acc::tag::variance>>;
  std::ostringstream out;
  std::vector<std::string> problems;
  for (const StudyConfiguration& c : study.configurations) {
    if (std::find(problems.begin(), problems.end(), c.problem) == problems.end())
      problems.push_back(c.problem);
  }
  for (const std::string& problem : problems) {
    out << problem << ": final hypervolume, mean +- standard error\n";
    for (const StudyConfiguration& c : study.configurations) {
      if (c.problem != problem) continue;
      Statistics statistics;
      std::size_t n = 0;
      for (const TrialSummary& row : summary) {
        if (row.config != c.id) continue;
        statistics(row.hypervolume);
        ++n;
      }
      out << "  " << c.variant << (c.variant == study.baseline ? " (baseline)" : "") << "  n " << n;
      if (n > 0) {
        // Sample variance (n - 1), from the accumulator's population variance.
        const double variance =
            n > 1 ? acc::variance(statistics) * static_cast<double>(n) / static_cast<double>(n - 1)
                  : 0.0;
        out << "  " << std::setprecision(6) << acc::mean(statistics) << " +- "
            << std::sqrt(variance / static_cast<double>(n));
      }
      out << '\n';
    }
  }
  return out.str();
}

}  // namespace moshape
