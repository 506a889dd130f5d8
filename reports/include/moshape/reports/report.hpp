#pragma once
/// \file
/// The report of a study directory (study.hpp): tables, tests against a baseline variant,
/// effect sizes and figures, all numbers computed here in C++ (statistics.hpp, eaf.hpp); Python
/// only draws them.
///
/// A report directory (default DIR/report/, else the folder of ReportOptions::out) holds:
/// \verbatim
///   report.md      readable on its own: what was run (spec name, configurations, budgets, seeds,
///                  reference points, moshape versions, wall time), "k of n trials finished"
///                  when the study is partial, then per problem "In short" (sentences
///                  generated from the numbers: the best variant, what differs from the
///                  baseline after Holm, Nemenyi's top group, the domain's outcomes), the
///                  final-hypervolume table, the tests against the baseline, Friedman's test and
///                  the post-hoc tests with three or more variants, and the figures; written
///                  last, so every file it links exists
///   index.html     the same report as one self-contained page: figures embedded, tables
///                  sortable by a click on a header, no network needed (a file:// URL works);
///                  index.html#selftest checks itself (figures shown, a sort that sorts, no
///                  script error) and writes the verdict into <pre id="selftest">
///   stats.csv      every number of the tables, tidy: problem,variant,baseline,quantity,value,note
///                  (note: the method of a p-value, the label of an effect size)
///   tables.tex     with ReportOptions::latex: the final-value tables and the tests against the
///                  baseline of every problem and measure in booktabs form, best mean in bold
///   figures.json   every number a figure plots, for scripts/report-figures.py
///   <problem>-hypervolume.png  hypervolume over generations, mean +- standard error per variant
///   <problem>-final.png        final hypervolume per variant, box and points
///   <problem>-entropy.png      mean behaviour entropy over generations (when logged and not 0
///                              throughout, as for behaviours of one sample; the text says so)
///   <problem>-attainment.png   two objectives: each variant's median attainment surface
///   <problem>-eafdiff.png      two objectives: EAF of the best non-baseline variant minus the
///                              baseline's (the caption says when it is the worse of the two)
///   <problem>-cd.png           three or more variants: Demsar's critical-difference diagram
///   <problem>-<variant>-trajectories.png  rover problems: the median-hypervolume trial's front
///   <problem>-geometry.json    rover problems: the scenario as scripts/render-rover.py reads it
/// \endverbatim
/// Each file is written whole under a temporary name and renamed into place, so a reader never
/// sees half a file; files of an earlier report are replaced.
///
/// Comparisons are per problem: each variant against the baseline, Mann-Whitney U over all their
/// trials and Wilcoxon signed-rank over the seeds both have; Holm's correction runs over every
/// comparison of the report, once for the Mann-Whitney and once for the Wilcoxon p-values. Every
/// effect says which way it points ("X better, large"), and a test that cannot reach p < 0.05
/// with the trials at hand says so (statistics.hpp: the smallest p each test can give). With
/// three or more variants, after Friedman's test over the seeds every variant finished: mean
/// ranks, Nemenyi's critical difference and p of every pair, and the Wilcoxon signed-rank test
/// of every pair, Holm-adjusted over the problem's pairs; a verdict per pair at alpha = 0.05.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace moshape {

struct Registries;  // runs/registries.hpp

/// What write_report() compares against and how it draws figures.
struct ReportOptions {
  /// A variant label, or one variant's shaping spec (variant_label_of); empty = the study's
  /// baseline.
  std::string baseline;
  std::string out;  ///< path of report.md; empty = DIR/report/report.md
  /// Problem name -> a reference point in the problem's own sense: that problem's final
  /// hypervolumes are recomputed from each trial's front.csv with it, without rerunning (the
  /// report says so; curves over generations keep the trials' own reference point, and
  /// summary.csv is never rewritten). One coordinate per objective.
  std::map<std::string, std::vector<double>> references;
  bool latex = false;  ///< also write tables.tex (booktabs)
  /// Figures: the interpreter and the two drawing scripts. An empty figures_script draws no
  /// figures (the report says so); an empty render_script draws no rover trajectories.
  std::string python = "/usr/bin/python3";
  std::string figures_script;  ///< scripts/report-figures.py
  std::string render_script;   ///< scripts/render-rover.py
  /// Where the study's problems are built from (for their names, senses and hooks): a caller's
  /// own components, such as the Python package's; null = the built-ins and the study's
  /// plug-ins.
  const Registries* registries = nullptr;
};

/// What write_report() wrote.
struct ReportOutcome {
  std::string report;                ///< path of report.md
  std::string stats;                 ///< path of stats.csv
  std::string latex;                 ///< path of tables.tex; empty without ReportOptions::latex
  std::string html;                  ///< path of index.html
  std::size_t trials = 0;            ///< in the study
  std::size_t finished = 0;          ///< of which have finished (the report covers these)
  std::vector<std::string> figures;  ///< the PNG files written, paths
  std::string figure_problems;       ///< why figures are missing ("" when all were drawn)
};

/// Writes the report of the study in `directory`, from its trial directories as they are (it
/// never writes summary.csv, which only `moshape study` rebuilds). Throws
/// InvalidArgument when `directory` has no study.yaml, the baseline is not a variant of the
/// study (naming the variants), or a reference names a problem the study lacks or has the
/// wrong number of coordinates, and what read_study throws for a damaged study.yaml. A failing
/// drawing script does not stop the report: its tables are written and report.md says which figures
/// are missing and why.
ReportOutcome write_report(const std::string& directory, const ReportOptions& options = {});

}  // namespace moshape
