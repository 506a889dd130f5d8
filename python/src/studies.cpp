// study() and report(): `moshape study` and `moshape report` as calls, their progress written
// to Python's sys.stderr, Ctrl-C stopping a study between generations with its checkpoints.

#include <pybind11/stl.h>

#include <map>
#include <ostream>
#include <set>
#include <streambuf>
#include <string>
#include <vector>

#include <moshape/core/spec.hpp>
#include <moshape/core/text.hpp>
#include <moshape/reports/report.hpp>
#include <moshape/studies/study.hpp>

#include "bindings.hpp"

namespace moshape::python {
namespace {

// A stream whose lines go to sys.stdout or sys.stderr as they end (from any thread: each write
// takes the GIL).
class PythonStreamBuffer : public std::streambuf {
 public:
  explicit PythonStreamBuffer(const char* stream) : stream_(stream) {}
  ~PythonStreamBuffer() override { flush(); }
  PythonStreamBuffer(const PythonStreamBuffer&) = delete;
  PythonStreamBuffer& operator=(const PythonStreamBuffer&) = delete;

 protected:
  int_type overflow(int_type c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    line_.push_back(static_cast<char>(c));
    if (c == '\n' || c == '\r') flush();
    return c;
  }
  int sync() override {
    flush();
    return 0;
  }

 private:
  void flush() {
    if (line_.empty()) return;
    py::gil_scoped_acquire gil;
    const py::object stream = py::module_::import("sys").attr(stream_);
    stream.attr("write")(line_);
    stream.attr("flush")();
    line_.clear();
  }

  const char* stream_;
  std::string line_;
};

// The Python components a study spec names, by name.
std::vector<std::string> python_components_in(const std::string& spec) {
  Registries registries = module_registries();
  const Study study = read_study_spec(spec, registries);
  std::set<std::string> named;
  const std::set<std::string>& python = python_component_names();
  for (const StudyConfiguration& c : study.configurations) {
    for (const std::string& name : {parse_spec(c.settings.problem, "problem spec").name,
                                    parse_spec(c.settings.shaping, "shaping spec").name}) {
      if (python.count(name) > 0) named.insert(name);
    }
  }
  return {named.begin(), named.end()};
}

py::dict run_study_from(const std::string& spec, const std::string& out, std::size_t jobs,
                        bool progress, bool extend, bool dry_run) {
  PythonErrors::clear();
  const std::vector<std::string> python = python_components_in(spec);
  if (!python.empty() && jobs != 1) {
    py::module_::import("warnings")
        .attr("warn")("study: the spec names components written in Python (" + join(python) +
                      "), which run under the GIL: its trials run one at a time (jobs = 1 " +
                      "instead of " +
                      (jobs == 0 ? std::string("one per core") : std::to_string(jobs)) + ")");
    jobs = 1;
  }
  CancelToken cancel;
  StudyOptions options;
  options.jobs = jobs;
  options.extend = extend;
  options.dry_run = dry_run;
  options.cancel = &cancel;
  options.registries = &module_registries();
  const StudyOutcome outcome = run_interruptible(
      [&] {
        PythonStreamBuffer errors("stderr");
        PythonStreamBuffer output("stdout");
        std::ostream progress_stream(&errors);
        std::ostream out_stream(&output);
        options.progress = progress ? &progress_stream : nullptr;
        StudyOutcome result = run_study(spec, out, options, out_stream);
        progress_stream.flush();
        out_stream.flush();
        return result;
      },
      cancel);
  py::dict result;
  result["trials"] = outcome.trials;
  result["finished_before"] = outcome.finished;
  result["ran"] = outcome.ran;
  result["failed"] = outcome.failed;
  result["cancelled"] = outcome.cancelled;
  result["directory"] = out;
  return result;
}

py::dict report_of(const std::string& directory, const std::string& baseline, bool latex,
                   const std::string& python, const std::string& figures_script,
                   const std::string& render_script,
                   const std::map<std::string, std::vector<double>>& references) {
  ReportOptions options;
  options.baseline = baseline;
  options.latex = latex;
  options.python = python;
  options.figures_script = figures_script;
  options.render_script = render_script;
  options.references = references;
  options.registries = &module_registries();
  ReportOutcome outcome;
  {
    py::gil_scoped_release release;
    outcome = write_report(directory, options);
  }
  py::dict result;
  result["report"] = outcome.report;
  result["stats"] = outcome.stats;
  result["html"] = outcome.html;
  result["latex"] = outcome.latex.empty() ? py::object(py::none()) : py::str(outcome.latex);
  result["trials"] = outcome.trials;
  result["finished"] = outcome.finished;
  result["figures"] = outcome.figures;
  result["figures_missing"] = outcome.figure_problems;
  return result;
}

}  // namespace

void bind_studies(py::module_& m) {
  m.def("_study", &run_study_from, py::arg("spec"), py::arg("out"), py::arg("jobs"),
        py::arg("progress"), py::arg("extend"), py::arg("dry_run"));
  m.def("_report", &report_of, py::arg("directory"), py::arg("baseline"), py::arg("latex"),
        py::arg("python"), py::arg("figures_script"), py::arg("render_script"),
        py::arg("references"));
}

}  // namespace moshape::python
