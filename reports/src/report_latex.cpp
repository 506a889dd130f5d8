// The --latex tables of a report: booktabs tables of the final values and of the tests against
// the baseline, the way papers print them, from the numbers report.md shows.
#include <cmath>
#include <iomanip>
#include <sstream>

#include <moshape/core/text.hpp>
#include <moshape/statistics/statistics.hpp>

#include "report_model.hpp"

namespace moshape::detail {
namespace {

// Text in LaTeX: its special characters escaped.
std::string latex_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '\\':
        out += "\\textbackslash{}";
        break;
      case '~':
        out += "\\textasciitilde{}";
        break;
      case '^':
        out += "\\textasciicircum{}";
        break;
      case '&':
      case '%':
      case '$':
      case '#':
      case '_':
      case '{':
      case '}':
        out += '\\';
        out += c;
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string variant_cell(const std::string& label) {
  return "\\texttt{" + latex_text(label) + "}";
}

// 4 significant digits in math mode; below 1e-3 (p-values) as m \times 10^{e}.
std::string latex_number(double value, int digits = 4) {
  if (std::isnan(value)) return "--";
  std::ostringstream out;
  if (value != 0.0 && std::abs(value) < 1e-3) {
    const int exponent = static_cast<int>(std::floor(std::log10(std::abs(value))));
    out << std::setprecision(2) << value / std::pow(10.0, exponent) << " \\times 10^{" << exponent
        << "}";
  } else {
    out << std::setprecision(digits) << value;
  }
  return "$" + out.str() + "$";
}

std::string values_table(const ReportProblem& problem, const ReportMeasure& measure) {
  const std::string what = measure.declared ? measure.name : std::string("hypervolume");
  const auto [best, best_mean] = best_by_mean(problem, measure);
  std::ostringstream tex;
  tex << "\\begin{table}[ht]\n\\centering\n\\caption{" << latex_text(problem.name) << ": final "
      << latex_text(what) << " (" << to_string(measure.better)
      << " is better), mean $\\pm$ standard error, median and interquartile range over the "
         "trials of each variant; the best mean in bold.}\n"
      << "\\begin{tabular}{lrrrr}\n\\toprule\nVariant & $n$ & Mean $\\pm$ s.e. & Median & IQR "
         "\\\\\n\\midrule\n";
  for (std::size_t v = 0; v < problem.variants.size(); ++v) {
    const std::string& label = problem.variants[v].configuration->variant;
    const std::vector<double> values = problem.variants[v].finals(measure);
    tex << variant_cell(label) << (v == problem.baseline ? " (baseline)" : "") << " & "
        << values.size() << " & ";
    if (values.empty()) {
      tex << "-- & -- & -- \\\\\n";
      continue;
    }
    const DescriptiveStatistics d = describe(values);
    const std::string mean = latex_number(d.mean) + " $\\pm$ " + latex_number(d.standard_error, 2);
    tex << (v == best ? "\\textbf{" + mean + "}" : mean) << " & " << latex_number(d.median) << " & "
        << latex_number(d.iqr, 3) << " \\\\\n";
  }
  tex << "\\bottomrule\n\\end{tabular}\n\\end{table}\n\n";
  return tex.str();
}

std::string tests_table(const ReportProblem& problem, std::size_t p, const ReportMeasure& measure,
                        const std::vector<Comparison>& comparisons) {
  if (problem.baseline == ReportProblem::npos) return "";
  const std::string& base = problem.variants[problem.baseline].configuration->variant;
  const std::string what = measure.declared ? measure.name : std::string("hypervolume");
  std::ostringstream tex;
  tex << "\\begin{table}[ht]\n\\centering\n\\caption{" << latex_text(problem.name) << ": final "
      << latex_text(what) << " against the baseline " << variant_cell(base)
      << ". Two-sided Mann--Whitney U and Wilcoxon signed-rank (paired by seed) tests, $p$ "
         "Holm-adjusted over the report's comparisons; $A_{12}$: the probability that a trial of "
         "the variant beats one of the baseline.}\n"
      << "\\begin{tabular}{lrrrl}\n\\toprule\nVariant & $p$ (Mann--Whitney) & $p$ (Wilcoxon) & "
         "$A_{12}$ & Effect \\\\\n\\midrule\n";
  for (const Comparison& c : comparisons) {
    if (c.problem != p) continue;
    const std::string& label = problem.variants[c.variant].configuration->variant;
    tex << variant_cell(label) << " & ";
    if (!c.skipped.empty()) {
      tex << "\\multicolumn{4}{l}{" << latex_text(c.skipped) << "} \\\\\n";
      continue;
    }
    tex << latex_number(c.mann_whitney_holm, 3) << " & "
        << (c.wilcoxon ? latex_number(c.wilcoxon_holm, 3) : std::string("--")) << " & "
        << latex_number(c.a12, 3) << " & " << latex_text(effect_text(c.a12, "variant", "baseline"))
        << " \\\\\n";
  }
  tex << "\\bottomrule\n\\end{tabular}\n\\end{table}\n\n";
  return tex.str();
}

}  // namespace

std::string latex_tables(const std::vector<ReportProblem>& problems,
                         const Comparisons& comparisons) {
  std::ostringstream tex;
  tex << "% moshape report tables (booktabs): \\usepackage{booktabs} in the preamble, then "
         "\\input{tables.tex}.\n\n";
  for (std::size_t p = 0; p < problems.size(); ++p) {
    for (const ReportMeasure& measure : problems[p].measures()) {
      tex << values_table(problems[p], measure);
      const auto found = comparisons.find(measure.name);
      if (found != comparisons.end()) tex << tests_table(problems[p], p, measure, found->second);
    }
  }
  return tex.str();
}

}  // namespace moshape::detail
