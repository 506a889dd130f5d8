// moshape report: the tables, tests and figures of a study directory (studies/report.hpp).

#include <filesystem>
#include <ostream>

#include <moshape/core/errors.hpp>
#include <moshape/core/point_set.hpp>
#include <moshape/reports/process.hpp>
#include <moshape/reports/report.hpp>

#include <moshape/core/text.hpp>

#include "options.hpp"
#include "scripts.hpp"

namespace po = boost::program_options;

namespace moshape::cli {
namespace {

namespace fs = std::filesystem;

}  // namespace

int run_report(const std::vector<std::string>& args, Streams streams) {
  po::options_description options("options");
  options.add_options()("baseline", po::value<std::string>(),
                        "the variant every other one is compared with: its label, or its "
                        "shaping spec (default: the study's baseline)")(
      "out", po::value<std::string>(), "report.md to write (default: DIR/report/report.md)")(
      "no-figures", "write the tables only")(
      "latex",
      "also write tables.tex beside report.md: the final values and the tests in "
      "booktabs form")(
      "reference", po::value<std::vector<std::string>>()->composing(),
      "PROBLEM=POINT, e.g. exp1-wall=\"-1,-1\" (one per problem, repeatable): recompute that "
      "problem's final hypervolumes from each trial's front.csv with this reference point, in "
      "the problem's own sense, without rerunning")(
      "directory", po::value<std::vector<std::string>>(), "the study directory (positional)");
  const ParsedOptions parsed = parse_options(args, options, "directory");
  if (parsed.help) {
    print_help(streams.out,
               "moshape report DIR [--baseline VARIANT] [--out FILE] [--reference PROBLEM=POINT]",
               "Writes the report of the study in DIR (made by `moshape study`): report.md with\n"
               "what was run, per problem the final-hypervolume table, two-sided Mann-Whitney U\n"
               "and paired Wilcoxon signed-rank tests against the baseline (Holm-adjusted),\n"
               "Vargha-Delaney A12 with its direction, Friedman's test and, for three or more\n"
               "variants, Nemenyi's and pairwise Wilcoxon post-hoc tests; stats.csv with every\n"
               "number of the tables; PNG figures beside them (python3 with matplotlib). A\n"
               "partial study is reported as such.",
               options);
    return 0;
  }
  const po::variables_map& values = parsed.values;
  const std::vector<std::string> directories =
      values.count("directory") ? values["directory"].as<std::vector<std::string>>()
                                : std::vector<std::string>{};
  if (directories.size() != 1) throw Error("expected one study directory (see --help)");
  ReportOptions report_options;
  if (values.count("baseline")) report_options.baseline = values["baseline"].as<std::string>();
  if (values.count("out")) report_options.out = values["out"].as<std::string>();
  report_options.latex = values.count("latex") > 0;
  if (values.count("reference")) {
    for (const std::string& given : values["reference"].as<std::vector<std::string>>()) {
      const std::size_t at = given.find('=');
      if (at == std::string::npos || at == 0) {
        throw Error("--reference = '" + given +
                    "' is invalid; expected PROBLEM=POINT, e.g. exp1-wall=\"-1,-1\"");
      }
      const std::string problem = given.substr(0, at);
      if (report_options.references.count(problem)) {
        throw Error("--reference: problem '" + problem + "' is given twice; expected one each");
      }
      const Vector point = parse_point(given.substr(at + 1), "--reference " + problem);
      report_options.references[problem] = std::vector<double>(point.begin(), point.end());
    }
  }
  report_options.python = script_interpreter();
  if (!values.count("no-figures")) {  // else both stay empty: no figures
    report_options.figures_script = shipped_script("report-figures.py");
    report_options.render_script = shipped_script("render-rover.py");
  }
  const bool figures = !values.count("no-figures");
  if (figures && report_options.figures_script.empty()) {
    streams.err << "moshape report: cannot find report-figures.py (looked at "
                << join(script_locations("report-figures.py"), " and ") << "); no figures drawn\n";
  }
  const ReportOutcome outcome = write_report(directories[0], report_options);
  if (figures && !report_options.figures_script.empty() && !outcome.figure_problems.empty())
    streams.err << "moshape report: " << outcome.figure_problems << '\n';
  streams.out << "report: " << outcome.report << " (" << outcome.finished << " of "
              << outcome.trials << " trials, " << outcome.figures.size() << " figures)\n"
              << "stats: " << outcome.stats << '\n'
              << "html: " << outcome.html << '\n';
  if (!outcome.latex.empty()) streams.out << "latex: " << outcome.latex << '\n';
  return 0;
}

}  // namespace moshape::cli
