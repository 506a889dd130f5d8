// run() and Optimizer: one run from the settings `moshape run` takes (the run.yaml keys, as
// keyword arguments), in memory or into a run directory, and the stepping interface.

#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <moshape/core/errors.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/text.hpp>
#include <moshape/runs/run_config.hpp>
#include <moshape/runs/single_run.hpp>

#include "arrays.hpp"
#include "bindings.hpp"

namespace moshape::python {
namespace {

// A keyword argument's value as the text items RunField::set reads.
std::vector<std::string> setting_items(const py::handle value) {
  const auto item = [](const py::handle v) -> std::string {
    if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::float_>(v)) return py::repr(v);
    return py::str(v);
  };
  std::vector<std::string> items;
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) ||
      py::isinstance<py::array>(value)) {
    for (const py::handle v : value)
      items.push_back(item(v));
  } else {
    items.push_back(item(value));
  }
  return items;
}

// The run's settings: `moshape run`'s defaults (Table 1's for a rover scenario), then each
// keyword argument by its run.yaml key.
RunConfig config_of(const std::string& function, const py::kwargs& settings) {
  RunConfig config;
  if (settings.contains("scenario")) {
    config = RunConfig::rover_defaults(py::str(settings["scenario"]));
  }
  std::vector<std::string> given;
  for (const auto& [key, value] : settings) {
    const std::string name = py::str(key);
    const RunField* field = find_run_field(name);
    if (field == nullptr) {
      throw py::type_error(function + "() got an unknown setting '" + name +
                           "'; expected one of: " + join(run_field_keys()));
    }
    field->set(config, setting_items(value), name);
    given.push_back(name);
  }
  if (const std::string clash = spec_setting_conflict(config, given); !clash.empty()) {
    throw py::value_error(function + ": " + clash);
  }
  return config;
}

ResolvedRun resolved_of(const std::string& function, const py::kwargs& settings) {
  const RunConfig config = config_of(function, settings);
  Registries& registries = module_registries();
  ResolvedRun run;
  PythonErrors::clear();
  try {
    load_run_plugins(config, registries);
    run = resolve_run(config, registries);
  } catch (const Error&) {
    PythonErrors::raise_kept();  // a user factory's own exception first
    throw;
  }
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const std::string& warning : run.warnings)
    warn(function + ": " + warning);
  return run;
}

py::dict stats_dict(const GenerationStats& stats) {
  py::dict d;
  d["generation"] = stats.generation;
  d["evaluations"] = stats.evaluations;
  d["hypervolume"] = stats.hypervolume;
  d["front_size"] = stats.front_size;
  d["seconds"] = stats.seconds;
  d["refinement_evaluations"] = stats.refinement_evaluations;
  d["refinement_nonfinite"] = stats.refinement_nonfinite;
  d["entropy"] = stats.entropy;
  for (const auto& [name, value] : stats.metrics)
    d[py::str(name)] = value;
  return d;
}

// generations.csv's columns as arrays: the fixed ones, then each declared metric (NaN where
// not measured).
py::dict generations_table(const std::vector<GenerationStats>& rows,
                           const std::vector<MetricSpec>& metrics) {
  const auto column = [&](auto read) {
    py::array_t<double> values(static_cast<py::ssize_t>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i)
      values.mutable_data()[i] = read(rows[i]);
    return values;
  };
  const auto counts = [&](auto read) {
    py::array_t<std::int64_t> values(static_cast<py::ssize_t>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i)
      values.mutable_data()[i] = static_cast<std::int64_t>(read(rows[i]));
    return values;
  };
  py::dict table;
  table["generation"] = counts([](const GenerationStats& s) { return s.generation; });
  table["evaluations"] = counts([](const GenerationStats& s) { return s.evaluations; });
  table["hypervolume"] = column([](const GenerationStats& s) { return s.hypervolume; });
  table["front_size"] = counts([](const GenerationStats& s) { return s.front_size; });
  table["seconds"] = column([](const GenerationStats& s) { return s.seconds; });
  table["refinement_evaluations"] =
      counts([](const GenerationStats& s) { return s.refinement_evaluations; });
  table["refinement_nonfinite"] =
      counts([](const GenerationStats& s) { return s.refinement_nonfinite; });
  table["entropy"] = column([](const GenerationStats& s) { return s.entropy; });
  for (const MetricSpec& metric : metrics) {
    table[py::str(metric.name)] = column([&](const GenerationStats& s) {
      const auto found = s.metrics.find(metric.name);
      return found == s.metrics.end() ? std::numeric_limits<double>::quiet_NaN() : found->second;
    });
  }
  return table;
}

py::list sense_words(const std::vector<Sense>& senses) {
  py::list words;
  for (const Sense sense : senses)
    words.append(sense == Sense::minimise ? "min" : "max");
  return words;
}

// Raw objectives (minimised) in the problem's own sense.
ObjectiveMatrix in_problem_sense(ObjectiveMatrix values, const std::vector<Sense>& senses) {
  flip_to_minimisation(values, senses);
  return values;
}

py::list behaviour_list(const std::vector<SampleMatrix>& behaviours) {
  py::list list;
  for (const SampleMatrix& b : behaviours)
    list.append(to_numpy(b));
  return list;
}

// What run() returns.
struct RunOutcome {
  SingleRunOutcome outcome;
  std::string directory;  // "" when the run was kept in memory
};

// Thrown by the observer between generations after a cancel request.
class Interrupted : public Error {
 public:
  Interrupted() : Error("interrupted") {}
};

RunOutcome run_settings(py::object out, std::size_t log_every, py::object callback,
                        const py::kwargs& settings) {
  if (log_every == 0) throw py::value_error("run: log_every = 0; expected >= 1");
  const ResolvedRun run = resolved_of("run", settings);
  const std::string directory = out.is_none() ? "" : std::string(py::str(out));
  const bool has_callback = !callback.is_none();
  const SharedObject on_generation(std::move(callback));
  CancelToken cancel;
  // A run into a directory stops itself at a cancel request, leaving DIR.checkpoint to resume
  // from (as `moshape run` does); otherwise the observer stops it between generations.
  const bool stops_itself = !directory.empty() && run.algorithm->steps();
  const Observer observer = [&](const GenerationStats& stats) {
    if (!stops_itself && cancel.requested()) throw Interrupted();
    if (!has_callback) return;
    with_python("run: the callback", [&] { on_generation.get()(stats_dict(stats)); });
  };
  RunOutcome result;
  result.directory = directory;
  result.outcome = run_interruptible(
      [&] {
        if (directory.empty()) return execute_run(run, observer, log_every);
        const RunCheckpoints checkpoints{checkpoint_path(directory), run.config.checkpoint_every,
                                         &cancel};
        return run_into_directory(run, directory, observer, log_every, checkpoints);
      },
      cancel);
  return result;
}

py::dict population_dict(const OptimizerPopulation& population, const std::vector<Sense>& senses) {
  py::dict d;
  d["genomes"] = rows_to_numpy(population.genomes);
  d["objectives"] = to_numpy(in_problem_sense(population.objectives, senses));
  d["behaviours"] = behaviour_list(population.behaviours);
  py::array_t<std::uint64_t> ids(static_cast<py::ssize_t>(population.ids.size()));
  for (std::size_t i = 0; i < population.ids.size(); ++i)
    ids.mutable_data()[i] = population.ids[i];
  d["ids"] = ids;
  return d;
}

// The stepping interface over a resolved run.
class PythonOptimizer {
 public:
  explicit PythonOptimizer(const py::kwargs& settings) : run_(resolved_of("Optimizer", settings)) {
    if (!run_.algorithm->steps()) {
      throw py::value_error("Optimizer: algorithm '" + run_.config.algorithm +
                            "' runs only to completion; use run() for it");
    }
    call([&] {
      optimizer_ =
          run_.algorithm->start(*run_.problem, *run_.shaper, run_.limits, run_.config.seed);
    });
  }

  void step() {
    if (optimizer_->done()) {
      throw py::value_error("Optimizer.step: the run is done (generation " +
                            std::to_string(optimizer_->generation()) + " of its limits)");
    }
    call([&] { optimizer_->step(); });
  }
  bool done() const { return optimizer_->done(); }
  std::size_t generation() const { return optimizer_->generation(); }
  py::dict population() const { return population_dict(optimizer_->population(), run_.senses); }
  py::dict stats() const { return stats_dict(optimizer_->stats()); }
  const ResolvedRun& run() const { return run_; }

 private:
  // C++ work with the GIL released; an exception user code raised comes back as itself.
  template <class Work>
  void call(Work work) {
    PythonErrors::clear();
    try {
      py::gil_scoped_release release;
      work();
    } catch (const Error&) {
      PythonErrors::raise_kept();
      throw;
    }
    PythonErrors::raise_kept();
  }

  ResolvedRun run_;
  std::unique_ptr<Optimizer> optimizer_;
};

std::string run_yaml(const RunConfig& config) {
  std::ostringstream text;
  write_run_config(text, config);
  return text.str();
}

}  // namespace

void bind_runs(py::module_& m) {
  py::class_<RunOutcome>(m, "RunResult",
                         "What run() returns: the final population, its front and the log.")
      .def_property_readonly(
          "genomes", [](const RunOutcome& r) { return rows_to_numpy(r.outcome.result.genomes); },
          "The final population's (or archive's) decision vectors, an (N, d) array.")
      .def_property_readonly(
          "objectives",
          [](const RunOutcome& r) {
            return to_numpy(in_problem_sense(r.outcome.result.objectives, r.outcome.senses));
          },
          "Their raw objectives in the problem's own sense (as front.csv), an (N, m) array.")
      .def_property_readonly(
          "front",
          [](const RunOutcome& r) {
            return to_numpy(distinct_non_dominated(r.outcome.result.objectives).members);
          },
          "Row indices of front.csv's members: one per distinct non-dominated objective vector "
          "(its lowest index), so objectives[front] is front.csv.")
      .def_property_readonly(
          "behaviours",
          [](const RunOutcome& r) { return behaviour_list(r.outcome.result.behaviours); },
          "The final population's behaviours, one (samples, features) array each.")
      .def_property_readonly(
          "archive",
          [](const RunOutcome& r) -> py::object {
            const std::optional<ArchiveCells>& archive = r.outcome.result.archive;
            if (!archive) return py::none();
            py::dict cells;
            cells["descriptor"] = archive->descriptor;
            cells["components"] = archive->components;
            cells["centroids"] = to_numpy(archive->centroids);
            cells["cells"] = to_numpy(archive->cells);
            cells["descriptors"] = to_numpy(archive->descriptors);
            return cells;
          },
          "For an archive over behaviour cells (MOME), archive.csv and centroids.csv as a dict: "
          "descriptor (its name), components, centroids (C, d), cells (each member's, N) and "
          "descriptors (N, d), row for row with `genomes`; None for other algorithms.")
      .def_property_readonly(
          "generations_table",
          [](const RunOutcome& r) {
            return generations_table(r.outcome.generations, r.outcome.metrics);
          },
          "Every generation's statistics (generations.csv's columns) as a dict of arrays; "
          "`generations` is the same as a pandas DataFrame when pandas is installed.")
      .def_property_readonly("objective_names",
                             [](const RunOutcome& r) { return r.outcome.objective_names; })
      .def_property_readonly(
          "senses", [](const RunOutcome& r) { return sense_words(r.outcome.senses); },
          "'min' or 'max' per objective: the sense `objectives` are given in.")
      .def_property_readonly("evaluations",
                             [](const RunOutcome& r) { return r.outcome.result.evaluations; })
      .def_property_readonly(
          "hypervolume",
          [](const RunOutcome& r) { return r.outcome.generations.back().hypervolume; },
          "The final hypervolume, as generations.csv's last row has it.")
      .def_property_readonly(
          "identity", [](const RunOutcome& r) { return r.outcome.identity; },
          "The run's identity (as run.yaml records it).")
      .def_property_readonly(
          "config", [](const RunOutcome& r) { return run_yaml(r.outcome.resolved); },
          "The resolved settings as run.yaml text: moshape run --config repeats the run.")
      .def_property_readonly(
          "directory",
          [](const RunOutcome& r) -> py::object {
            if (r.directory.empty()) return py::none();
            return py::str(r.directory);
          },
          "The run directory, or None for a run kept in memory.");

  m.def("_run", &run_settings, py::arg("out") = py::none(), py::arg("log_every") = 1,
        py::arg("callback") = py::none());

  py::class_<PythonOptimizer>(m, "Optimizer", R"(A run driven one generation at a time.

Optimizer(**settings) takes the settings of run() (run.yaml's keys); the population is at
generation 0. step() runs one generation (variation, evaluation, shaping, selection); `done`
says whether the limits allow no further one. The same settings and seed give the same
states as run(), for any thread count.)")
      .def(py::init<const py::kwargs&>())
      .def("step", &PythonOptimizer::step,
           "One generation. Raises ValueError when the run is done.")
      .def_property_readonly("done", &PythonOptimizer::done,
                             "Whether the limits allow no further generation.")
      .def_property_readonly("generation", &PythonOptimizer::generation,
                             "Generations completed after the initial population.")
      .def_property_readonly(
          "population", &PythonOptimizer::population,
          "The current population (or archive): a dict of genomes (N, d), objectives (N, m, "
          "the problem's own sense), behaviours (a list of arrays) and ids (row identities).")
      .def_property_readonly(
          "stats", &PythonOptimizer::stats,
          "This generation's statistics as a dict: generation, evaluations, hypervolume, "
          "front_size, seconds, ..., entropy and the declared metrics.")
      .def_property_readonly(
          "config", [](const PythonOptimizer& o) { return run_yaml(o.run().config); },
          "The resolved settings as run.yaml text.");
}

}  // namespace moshape::python
