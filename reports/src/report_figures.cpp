// The figures of a report: every plotted number is computed here and written to figures.json;
// scripts/report-figures.py only draws it, scripts/render-rover.py draws rover trajectories.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>
#include <moshape/problems/rover/scenario.hpp>
#include <moshape/reports/process.hpp>
#include <moshape/runs/output_files.hpp>
#include <moshape/statistics/eaf.hpp>
#include <moshape/statistics/statistics.hpp>

#include "report_model.hpp"

namespace moshape::detail {
namespace {

namespace fs = std::filesystem;

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_number(double value) {
  return std::isfinite(value) ? shortest_text(value) : "null";
}

std::string json_numbers(const std::vector<double>& values) {
  std::vector<std::string> texts;
  for (double value : values)
    texts.push_back(json_number(value));
  return "[" + join(texts, ",") + "]";
}

// One JSON object built key by key.
class JsonObject {
 public:
  JsonObject& text(const std::string& key, const std::string& value) {
    return raw(key, json_string(value));
  }
  JsonObject& numbers(const std::string& key, const std::vector<double>& values) {
    return raw(key, json_numbers(values));
  }
  JsonObject& raw(const std::string& key, const std::string& json) {
    fields_.push_back(json_string(key) + ":" + json);
    return *this;
  }
  std::string str() const { return "{" + join(fields_, ",") + "}"; }

 private:
  std::vector<std::string> fields_;
};

std::string json_list(const std::vector<std::string>& items) {
  return "[" + join(items, ",\n") + "]";
}

// Mean +- standard error of a per-generation quantity over a variant's trials.
struct Band {
  std::vector<double> x, mean, lower, upper;
  bool empty() const { return x.empty(); }
};

template <class Quantity>
Band band_over_generations(const ReportVariant& variant, Quantity quantity) {
  std::map<std::size_t, std::vector<double>> by_generation;
  for (const ReportTrial& trial : variant.trials) {
    for (const GenerationStats& g : trial.log) {
      const double value = quantity(g);
      if (std::isfinite(value)) by_generation[g.generation].push_back(value);
    }
  }
  Band band;
  for (const auto& [generation, values] : by_generation) {
    const DescriptiveStatistics d = describe(values);
    const double error = d.n > 1 ? d.standard_error : 0.0;
    band.x.push_back(static_cast<double>(generation));
    band.mean.push_back(d.mean);
    band.lower.push_back(d.mean - error);
    band.upper.push_back(d.mean + error);
  }
  return band;
}

std::string axis_label(const ReportProblem& problem, std::size_t objective) {
  return problem.objective_names[objective] + " (" +
         (problem.senses[objective] == Sense::maximise ? "maximised" : "minimised") + ")";
}

double shown_sense(double value, Sense sense) {
  return sense == Sense::maximise ? -value : value;
}

// The staircase of an attainment surface (corners minimised, x ascending) from the reference
// point's y down to its x, as a polyline in the problem's own sense.
std::pair<std::vector<double>, std::vector<double>> staircase(const ObjectiveMatrix& corners,
                                                              const Vector& upper,
                                                              const ReportProblem& problem) {
  std::vector<double> xs, ys;
  auto add = [&](double x, double y) {
    xs.push_back(shown_sense(x, problem.senses[0]));
    ys.push_back(shown_sense(y, problem.senses[1]));
  };
  double previous_y = upper[1];
  for (Eigen::Index i = 0; i < corners.rows(); ++i) {
    if (!(corners(i, 0) < upper[0] && corners(i, 1) < upper[1])) continue;
    add(corners(i, 0), previous_y);
    add(corners(i, 0), corners(i, 1));
    previous_y = corners(i, 1);
  }
  if (!xs.empty()) add(upper[0], previous_y);
  return {xs, ys};
}

std::vector<ObjectiveMatrix> fronts(const ReportVariant& variant) {
  std::vector<ObjectiveMatrix> runs;
  for (const ReportTrial& trial : variant.trials)
    runs.push_back(trial.front);
  return runs;
}

std::string label_of(const ReportVariant& variant) {
  return variant.configuration->variant;
}

std::string line_series(const std::string& label, std::size_t colour,
                        const std::pair<std::vector<double>, std::vector<double>>& line) {
  return JsonObject()
      .text("label", label)
      .raw("colour", std::to_string(colour))
      .numbers("x", line.first)
      .numbers("y", line.second)
      .str();
}

// Figures of one problem, as JSON objects, and what the report says about each.
struct ProblemFigures {
  std::vector<std::string> json;
  std::vector<ReportFigure> figures;
};

void add_bands(ProblemFigures& out, const ReportProblem& problem, const std::string& file,
               const std::string& title, const std::string& ylabel, const std::string& caption,
               const std::function<double(const GenerationStats&)>& quantity) {
  std::vector<std::string> series;
  for (std::size_t v = 0; v < problem.variants.size(); ++v) {
    const Band band = band_over_generations(problem.variants[v], quantity);
    if (band.empty()) continue;
    series.push_back(JsonObject()
                         .text("label", label_of(problem.variants[v]))
                         .raw("colour", std::to_string(v))
                         .numbers("x", band.x)
                         .numbers("y", band.mean)
                         .numbers("lower", band.lower)
                         .numbers("upper", band.upper)
                         .str());
  }
  if (series.empty()) return;
  out.json.push_back(JsonObject()
                         .text("kind", "bands")
                         .text("file", file)
                         .text("title", title)
                         .text("xlabel", "generation")
                         .text("ylabel", ylabel)
                         .raw("series", json_list(series))
                         .str());
  out.figures.push_back({file, title, caption});
}

// Demsar's critical-difference diagram of the final hypervolume (three or more variants): each
// variant at its mean rank, bars joining the variants Nemenyi's test does not tell apart (runs of
// the rank order spanning less than CD; a run inside a longer one is not drawn).
void add_critical_difference(ProblemFigures& out, const ReportProblem& problem) {
  const std::optional<PostHoc>& post = problem.hypervolume_post_hoc;
  if (!post) return;
  const NemenyiOutcome& n = post->nemenyi;
  const std::vector<std::size_t> order = post->rank_order();
  std::vector<std::string> ranks, groups;
  for (std::size_t v : order) {
    ranks.push_back(JsonObject()
                        .text("label", label_of(problem.variants[v]))
                        .raw("colour", std::to_string(v))
                        .raw("rank", json_number(n.mean_ranks[v]))
                        .str());
  }
  std::size_t reached = 0;  // the last position a drawn group covers, plus one
  for (std::size_t first = 0; first < order.size(); ++first) {
    std::size_t last = first;
    while (last + 1 < order.size() &&
           n.mean_ranks[order[last + 1]] - n.mean_ranks[order[first]] < n.critical_difference)
      ++last;
    if (last > first && last + 1 > reached) {
      groups.push_back(json_numbers({n.mean_ranks[order[first]], n.mean_ranks[order[last]]}));
      reached = last + 1;
    }
  }
  const std::string file = problem.slug + "-cd.png";
  const std::string title = problem.name + ": mean ranks of the final hypervolume";
  out.json.push_back(
      JsonObject()
          .text("kind", "cd")
          .text("file", file)
          .text("title", title)
          .text("xlabel", "mean rank over " + std::to_string(post->seeds) + " seeds (1 = best)")
          .text("ylabel", "")
          .raw("ranks", json_list(ranks))
          .raw("groups", json_list(groups))
          .raw("cd", json_number(n.critical_difference))
          .raw("k", std::to_string(order.size()))
          .str());
  out.figures.push_back(
      {file, title,
       "Critical-difference diagram (Demšar 2006): each variant at its mean rank of the final "
       "hypervolume over the seeds every variant finished; a thick bar joins variants whose mean "
       "ranks differ by less than Nemenyi's critical difference (CD = " +
           shortest_text(std::round(n.critical_difference * 1000) / 1000) +
           ", the scale bar at the top, α = 0.05), which the test does not tell apart."});
}

ProblemFigures problem_figures(const ReportProblem& problem) {
  ProblemFigures out;
  const std::string& slug = problem.slug;
  const auto reference_text = [](const std::vector<double>& point) {
    if (point.empty()) return std::string("the problem's default reference point");
    std::vector<std::string> t;
    for (double v : point)
      t.push_back(shortest_text(v));
    return "reference point [" + join(t) + "]";
  };
  const std::string reference = reference_text(problem.reference_point);
  // The logs were computed with the trials' own reference point, also when the report's differs.
  const bool changed = !problem.run_reference_point.empty();
  add_bands(
      out, problem, slug + "-hypervolume.png", problem.name + ": hypervolume over generations",
      "hypervolume (" +
          reference_text(changed ? problem.run_reference_point : problem.reference_point) + ")",
      "Hypervolume of the non-dominated raw objectives over generations, mean over the "
      "trials with a shaded band of ± one standard error." +
          (changed ? " These curves keep the trials' own reference point; the final "
                     "values of the tables use " +
                         reference + "."
                   : std::string()),
      [](const GenerationStats& g) { return g.hypervolume; });

  std::vector<std::string> boxes;
  for (std::size_t v = 0; v < problem.variants.size(); ++v) {
    if (problem.variants[v].trials.empty()) continue;
    const std::vector<double> values = problem.variants[v].hypervolumes();
    const DescriptiveStatistics d = describe(values);
    // Tukey's whiskers: the furthest values within 1.5 IQR of the quartiles.
    double low = d.median, high = d.median;
    for (double value : values) {
      if (value >= d.q1 - 1.5 * d.iqr) low = std::min(low, value);
      if (value <= d.q3 + 1.5 * d.iqr) high = std::max(high, value);
    }
    boxes.push_back(JsonObject()
                        .text("label", label_of(problem.variants[v]))
                        .raw("colour", std::to_string(v))
                        .numbers("values", values)
                        .numbers("box", {low, d.q1, d.median, d.q3, high})
                        .str());
  }
  if (!boxes.empty()) {
    const std::string file = slug + "-final.png";
    out.json.push_back(JsonObject()
                           .text("kind", "box")
                           .text("file", file)
                           .text("title", problem.name + ": final hypervolume")
                           .text("xlabel", "variant")
                           .text("ylabel", "final hypervolume (" + reference + ")")
                           .raw("series", json_list(boxes))
                           .str());
    out.figures.push_back({file, problem.name + ": final hypervolume",
                           "Final hypervolume per variant: the box spans the quartiles of the "
                           "table (medians of the lower and upper halves) with the median, the "
                           "whiskers reach the furthest trials within 1.5 IQR, and every trial "
                           "is a point."});
  }

  add_critical_difference(out, problem);

  if (entropy_log(problem) == EntropyLog::varying) {
    add_bands(out, problem, slug + "-entropy.png",
              problem.name + ": behaviour entropy of the population",
              "mean kNN entropy of the behaviours (k = 5)",
              "Mean kNN entropy (the paper's proxy, k = 5) of the population's behaviours over "
              "generations, mean over the trials ± one standard error: is diversity kept?",
              [](const GenerationStats& g) { return g.entropy; });
  }

  for (const ReportMeasure& measure : problem.measures()) {
    if (!measure.declared) continue;
    add_bands(out, problem, slug + "-" + measure.name + ".png",
              problem.name + ": " + measure.name + " over generations",
              measure.name + " (" + to_string(measure.better) + " is better)",
              measure.description +
                  ", over generations, mean over the trials with a shaded band "
                  "of ± one standard error.",
              [&measure](const GenerationStats& g) { return measure.at(g); });
  }

  if (problem.senses.size() != 2 || problem.reference_point.size() != 2) return out;
  Vector upper(2);
  for (int i = 0; i < 2; ++i)
    upper[i] = shown_sense(problem.reference_point[static_cast<std::size_t>(i)],
                           problem.senses[static_cast<std::size_t>(i)]);
  std::vector<std::string> surfaces;
  std::map<std::size_t, std::string> surface_of;  // variant -> its series
  for (std::size_t v = 0; v < problem.variants.size(); ++v) {
    const std::vector<ObjectiveMatrix> runs = fronts(problem.variants[v]);
    if (runs.empty()) continue;
    const ObjectiveMatrix corners = attainment_surface(runs, median_level(runs.size()));
    const auto line = staircase(corners, upper, problem);
    if (line.first.empty()) continue;
    surface_of[v] = line_series(label_of(problem.variants[v]) + " (median)", v, line);
    surfaces.push_back(surface_of[v]);
  }
  if (!surfaces.empty()) {
    const std::string file = slug + "-attainment.png";
    out.json.push_back(JsonObject()
                           .text("kind", "lines")
                           .text("file", file)
                           .text("title", problem.name + ": median attainment surfaces")
                           .text("xlabel", axis_label(problem, 0))
                           .text("ylabel", axis_label(problem, 1))
                           .raw("series", json_list(surfaces))
                           .str());
    out.figures.push_back({file, problem.name + ": median attainment surfaces",
                           "Median (50 %) attainment surface of each variant: the boundary of the "
                           "objective region that at least half of its trials' final fronts "
                           "reach, drawn to the reference point."});
  }
  const bool diff = problem.best != ReportProblem::npos &&
                    problem.baseline != ReportProblem::npos && surface_of.count(problem.best) &&
                    surface_of.count(problem.baseline);
  if (!diff) return out;
  const ReportVariant& best = problem.variants[problem.best];
  const ReportVariant& base = problem.variants[problem.baseline];
  std::vector<std::string> rectangles;
  for (const EafRectangle& r : eaf_difference(fronts(best), fronts(base), upper)) {
    double x0 = shown_sense(r.x_lower, problem.senses[0]);
    double x1 = shown_sense(r.x_upper, problem.senses[0]);
    double y0 = shown_sense(r.y_lower, problem.senses[1]);
    double y1 = shown_sense(r.y_upper, problem.senses[1]);
    rectangles.push_back(json_numbers(
        {std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1), r.difference}));
  }
  // "best" is the best of the variants other than the baseline, which may still be worse.
  const double best_mean = describe(best.hypervolumes()).mean;
  const double base_mean = describe(base.hypervolumes()).mean;
  const std::string best_words =
      best_mean > base_mean
          ? "the variant of highest mean hypervolume (" + label_of(best) + ")"
          : "the non-baseline variant of highest mean hypervolume (" + label_of(best) +
                ", whose mean is " + (best_mean == base_mean ? "equal to" : "below") +
                " the baseline's)";
  const std::string file = slug + "-eafdiff.png";
  out.json.push_back(
      JsonObject()
          .text("kind", "eafdiff")
          .text("file", file)
          .text("title",
                problem.name + ": EAF difference, " + label_of(best) + " − " + label_of(base))
          .text("xlabel", axis_label(problem, 0))
          .text("ylabel", axis_label(problem, 1))
          .text("colorbar", "EAF(first) − EAF(second), as titled")
          .raw("rectangles", json_list(rectangles))
          .raw("series", json_list({surface_of[problem.best], surface_of[problem.baseline]}))
          .str());
  out.figures.push_back(
      {file, problem.name + ": EAF difference, " + label_of(best) + " − " + label_of(base),
       "Empirical attainment function of " + best_words + " minus that of the baseline (" +
           label_of(base) + "): red where " + label_of(best) +
           "'s trials reach a region more often, blue where the baseline's do; lines: the two "
           "median attainment surfaces." +
           (rectangles.empty() ? " The two EAFs are equal everywhere below the reference point."
                               : "")});
  return out;
}

// Runs a script with its stdout and stderr appended to `log`; returns "" when it succeeded,
// else what went wrong in one line, naming the script.
std::string run_logged(std::vector<std::string> args, const fs::path& log) {
  const std::string script = fs::path(args.at(1)).filename().string();
  try {
    const ProcessResult result = run_process(std::move(args), log);
    if (!result.errors.empty()) {
      std::ofstream out(log, std::ios::app);
      out << result.errors;
    }
    if (result.succeeded()) return "";
    const std::string how = result.exited ? "exit status " + std::to_string(result.code)
                                          : "signal " + std::to_string(result.code);
    const std::string said = last_line_of(result.errors);
    return script + " failed (" + how + ")" + (said.empty() ? "" : ": " + said);
  } catch (const Error& error) {
    return script + " failed: " + error.what();
  }
}

std::string trajectories_caption(const ReportTrial& trial) {
  return "seed " + std::to_string(trial.seed) + " (the median-hypervolume trial, hypervolume " +
         shortest_text(trial.summary.hypervolume) +
         "): the paths of its front members; the legend explains the marks.";
}

}  // namespace

DrawnFigures draw_report_figures(const std::vector<ReportProblem>& problems, const fs::path& folder,
                                 const ReportOptions& options) {
  DrawnFigures drawn;
  drawn.per_problem.resize(problems.size());
  std::vector<std::string> all_json;
  std::vector<ProblemFigures> planned;
  for (const ReportProblem& problem : problems) {
    planned.push_back(problem_figures(problem));
    all_json.insert(all_json.end(), planned.back().json.begin(), planned.back().json.end());
  }
  std::vector<std::string> problems_text;
  const fs::path log = folder / "figures.log";
  std::error_code ignored;
  fs::remove(log, ignored);
  // Old figures go first, so a failed drawing cannot leave a stale picture behind a new table.
  for (const ProblemFigures& p : planned) {
    for (const ReportFigure& figure : p.figures)
      fs::remove(folder / figure.file, ignored);
  }
  replace_whole_file(folder / "figures.json", "{\"figures\": " + json_list(all_json) + "}\n");
  const std::string figures_failure =
      run_logged({options.python, options.figures_script, (folder / "figures.json").string(),
                  "--out-dir", folder.string()},
                 log);
  if (!figures_failure.empty()) problems_text.push_back(figures_failure + " (see figures.log)");
  for (std::size_t p = 0; p < problems.size(); ++p) {
    const ReportProblem& problem = problems[p];
    for (const ReportFigure& figure : planned[p].figures) {
      if (fs::exists(folder / figure.file)) drawn.per_problem[p].push_back(figure);
    }
    if (problem.scenario.empty() || options.render_script.empty()) continue;
    const fs::path geometry = folder / (problem.slug + "-geometry.json");
    replace_whole_file(geometry,
                       rover::scenario_geometry_json(rover::load_rover_scenario(problem.scenario)));
    std::set<std::string> used;
    for (const ReportVariant& variant : problem.variants) {
      const ReportTrial* trial = variant.median_trial();
      if (trial == nullptr || !fs::exists(trial->directory / "trajectories.csv")) continue;
      std::string name = problem.slug + "-" + file_slug(label_of(variant));
      for (int i = 2; used.count(name); ++i)
        name = problem.slug + "-" + file_slug(label_of(variant)) + "-" + std::to_string(i);
      used.insert(name);
      const std::string file = name + "-trajectories.png";
      const std::string title =
          problem.name + ": " + label_of(variant) + ", seed " + std::to_string(trial->seed);
      const fs::path temporary = folder / (name + ".tmp-" + std::to_string(::getpid()) + ".png");
      fs::remove(folder / file, ignored);
      const std::string failure =
          run_logged({options.python, options.render_script, geometry.string(), "--trajectories",
                      (trial->directory / "trajectories.csv").string(), "--title", title, "--out",
                      temporary.string()},
                     log);
      if (failure.empty() && fs::exists(temporary)) {
        fs::rename(temporary, folder / file);
        drawn.per_problem[p].push_back({file, title, trajectories_caption(*trial)});
      } else {
        fs::remove(temporary, ignored);
        problems_text.push_back(
            (failure.empty()
                 ? fs::path(options.render_script).filename().string() + " wrote no picture"
                 : failure) +
            " (for " + file + ")");
      }
    }
  }
  if (problems_text.empty()) fs::remove(log, ignored);
  drawn.problems = join(problems_text, "; ");
  return drawn;
}

}  // namespace moshape::detail
