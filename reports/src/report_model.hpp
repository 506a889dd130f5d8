#pragma once
// What a report knows about a study once it has read it (private to moshape_studies): per
// problem, its objectives and reference point, and per variant the finished trials with their
// logs and fronts. report.cpp builds it and writes the tables; report_figures.cpp draws it.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <moshape/core/types.hpp>
#include <moshape/reports/report.hpp>
#include <moshape/runs/single_run.hpp>
#include <moshape/studies/study.hpp>

namespace moshape::detail {

struct ReportTrial {
  std::uint64_t seed = 0;
  std::filesystem::path directory;
  TrialSummary summary;
  std::vector<GenerationStats> log;
  ObjectiveMatrix front;  // minimised sense (flip_to_minimisation of front.csv)
};

struct ReportVariant {
  const StudyConfiguration* configuration = nullptr;
  std::vector<ReportTrial> trials;  // in seed order
  std::vector<double> hypervolumes() const;
  const ReportTrial* median_trial() const;  // the lower median by hypervolume; null if none
};

struct ReportProblem {
  std::string name;
  std::string slug;  // file-name form of the name
  std::vector<std::string> objective_names;
  std::vector<Sense> senses;
  std::vector<double> reference_point;  // the problem's own sense; empty if unknown
  std::string scenario;                 // rover problems: the scenario file
  std::vector<TrialOutcome> outcomes;   // its domain's yes/no criteria (TrialOutcome)
  std::vector<ReportVariant> variants;  // in configuration order
  std::size_t baseline = 0;             // index into variants
  std::size_t best = npos;  // the non-baseline variant of highest mean hypervolume, or npos
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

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
