#pragma once
// What a report knows about a study once it has read it (private to moshape_studies): per
// problem, its objectives and reference point, and per variant the finished trials with their
// logs and fronts. report.cpp builds it and writes the tables; report_figures.cpp draws it.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <moshape/core/types.hpp>
#include <moshape/reports/report.hpp>
#include <moshape/runs/single_run.hpp>
#include <moshape/statistics/statistics.hpp>
#include <moshape/studies/study.hpp>

namespace moshape::detail {

struct ReportTrial {
  std::uint64_t seed = 0;
  std::filesystem::path directory;
  TrialSummary summary;
  std::vector<GenerationStats> log;
  ObjectiveMatrix front;  // minimised sense (flip_to_minimisation of front.csv)
};

// A quantity variants are compared by: the final hypervolume, or a metric the trials declared
// (metrics.csv), whose final values are in the summary and whose curve is in the log.
struct ReportMeasure {
  std::string name;  // "hypervolume" or the metric's name
  std::string description;
  Better better = Better::higher;
  bool declared = false;  // a declared metric: its stats.csv quantities are prefixed "<name>_"
  double final_value(const ReportTrial& trial) const;
  double at(const GenerationStats& generation) const;  // NaN where not measured
};

struct ReportVariant {
  const StudyConfiguration* configuration = nullptr;
  std::vector<ReportTrial> trials;  // in seed order
  std::vector<double> hypervolumes() const;
  std::vector<double> finals(const ReportMeasure& measure) const;  // trials' final values
  std::vector<std::string> warnings;        // ResolvedRun::warnings of its configuration
  const ReportTrial* median_trial() const;  // the lower median by hypervolume; null if none
};

// The tests after Friedman's of one measure (three or more variants, two or more seeds every
// variant finished): Nemenyi's over the mean ranks and the Wilcoxon signed-rank test of every
// pair over the same seeds, Holm-adjusted over the problem's pairs. Index v is problem.variants[v].
struct PostHoc {
  std::size_t seeds = 0;
  NemenyiOutcome nemenyi;                          // mean rank 1 = best in the measure's direction
  std::vector<std::vector<TestResult>> wilcoxon;   // [i][j], i < j: variant i against j
  std::vector<std::vector<double>> wilcoxon_holm;  // [i][j], i < j
  double smallest_wilcoxon_holm = 1.0;             // the least adjusted p any data could give
  // Variant indices from the best mean rank to the worst (ties in variant order).
  std::vector<std::size_t> rank_order() const {
    std::vector<std::size_t> order(nemenyi.mean_ranks.size());
    for (std::size_t v = 0; v < order.size(); ++v)
      order[v] = v;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return nemenyi.mean_ranks[a] < nemenyi.mean_ranks[b];
    });
    return order;
  }
  // Whether any pair could reach p < alpha by either test.
  bool can_reach(double alpha) const {
    return smallest_nemenyi_p(nemenyi.mean_ranks.size(), seeds) < alpha ||
           smallest_wilcoxon_holm < alpha;
  }
};
struct ReportProblem {
  std::string name;
  std::string slug;  // file-name form of the name
  std::vector<std::string> objective_names;
  std::vector<Sense> senses;
  std::vector<double> reference_point;  // the problem's own sense; empty if unknown
  // Non-empty when ReportOptions::references replaced reference_point: the trials' own, which
  // their logs (the curves over generations) were computed with.
  std::vector<double> run_reference_point;
  std::string scenario;                // rover problems: the scenario file
  std::vector<TrialOutcome> outcomes;  // its domain's yes/no criteria (TrialOutcome)
  std::vector<MetricSpec> metrics;     // declared by its trials, in order of first appearance
  std::vector<ReportMeasure> measures() const;  // hypervolume, then each metric
  std::vector<ReportVariant> variants;          // in configuration order
  std::size_t baseline = 0;                     // index into variants
  std::size_t best = npos;  // the non-baseline variant of highest mean hypervolume, or npos
  // post_hoc_of the final hypervolume, computed once by write_report for its text and figures.
  std::optional<PostHoc> hypervolume_post_hoc;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

// One variant against the baseline of its problem, by one measure.
struct Comparison {
  std::size_t problem = 0;  // index into the report's problems
  std::size_t variant = 0;  // index into the problem's variants
  std::string skipped;      // why there is no test, "" when there is
  TestResult mann_whitney;
  double a12 = std::numeric_limits<double>::quiet_NaN();  // P(the variant is better)
  std::optional<TestResult> wilcoxon;                     // when the two share seeds
  double mann_whitney_holm = std::numeric_limits<double>::quiet_NaN();
  double wilcoxon_holm = std::numeric_limits<double>::quiet_NaN();
};

// The variant of the best mean final value by `measure` (its own direction) and that mean;
// npos and NaN when no variant has a value.
std::pair<std::size_t, double> best_by_mean(const ReportProblem& problem,
                                            const ReportMeasure& measure);

// What the trials' logs say about behaviour entropy: nothing (NaN throughout), 0 throughout
// (behaviours of one sample, e.g. a synthetic problem's decision vector), or a curve worth a
// figure.
enum class EntropyLog { none, all_zero, varying };
EntropyLog entropy_log(const ReportProblem& problem);

// Which way an A12 points and how far: "<winner> better, large"; "negligible" near 0.5.
std::string effect_text(double a12, const std::string& variant, const std::string& baseline);

// Comparisons per measure name, Holm-adjusted over the report (report.cpp).
using Comparisons = std::map<std::string, std::vector<Comparison>>;

// The --latex tables (booktabs) of every problem and measure: the final values and the tests
// against the baseline, the best mean in bold (report_latex.cpp).
std::string latex_tables(const std::vector<ReportProblem>& problems,
                         const Comparisons& comparisons);

// report/index.html from report.md's text: self-contained (the figures in `folder` embedded as
// data: URIs, no network), tables sortable by a click, and a self-test the page runs when opened
// as index.html#selftest, writing "selftest: ok, ..." or "selftest: failed: ..." into a
// <pre id="selftest"> (report_html.cpp).
std::string html_report(const std::string& markdown, const std::filesystem::path& folder);

std::optional<PostHoc> post_hoc_of(const ReportProblem& problem, const ReportMeasure& measure);

// A figure a report links: its file (beside report.md), its title and a caption saying how to
// read it.
struct ReportFigure {
  std::string file;
  std::string title;
  std::string caption;
};

struct DrawnFigures {
  std::vector<std::vector<ReportFigure>> per_problem;  // only figures whose file exists
  std::string problems;                                // what went wrong, "" when nothing
};

// Writes figures.json into `folder`, runs the scripts and returns the figures that exist.
DrawnFigures draw_report_figures(const std::vector<ReportProblem>& problems,
                                 const std::filesystem::path& folder, const ReportOptions& options);

// Lower-case letters, digits, '.', '_' and '-'; every other run of characters becomes one '-'.
std::string file_slug(const std::string& label);

}  // namespace moshape::detail
