// Problems and shaping rules written in Python, registered into the module's registries so that
// run(), Optimizer and study() name them like built-in ones. They run under the GIL and one at
// a time (a Python problem is not thread-safe, so its population is evaluated serially, as one
// batch); an exception they raise comes back to the caller as itself.

#include <cmath>
#include <cstring>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include <moshape/core/errors.hpp>
#include <moshape/core/parameters.hpp>
#include <moshape/core/problem.hpp>
#include <moshape/shaping/shaper.hpp>
#include <moshape/shaping/state.hpp>

#include "arrays.hpp"
#include "bindings.hpp"

namespace moshape::python {

// ---------------------------------------------------------------------------------------------
// Shared state

namespace {

std::mutex& errors_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::optional<py::error_already_set>& kept_error() {
  static std::optional<py::error_already_set> error;
  return error;
}

std::set<std::string>& component_names() {
  static std::set<std::string> names;
  return names;
}

std::optional<Registries>& registries_holder() {
  static std::optional<Registries> registries;
  return registries;
}

}  // namespace

Registries& module_registries() {
  std::optional<Registries>& registries = registries_holder();
  if (!registries) registries = builtin_registries();
  return *registries;
}

const std::set<std::string>& python_component_names() {
  return component_names();
}

void release_python_components() {
  registries_holder().reset();
  component_names().clear();
  PythonErrors::clear();
}

SharedObject::SharedObject(py::object object)
    : object_(new py::object(std::move(object)), [](py::object* held) {
        if (Py_IsInitialized() != 0) {
          py::gil_scoped_acquire gil;
          delete held;
        } else {
          held->release();  // the interpreter is gone: nothing left to decrement
          delete held;
        }
      }) {}

Error PythonErrors::keep(py::error_already_set& error, const std::string& where) {
  const std::string what = where + " raised " + error.what();
  std::lock_guard<std::mutex> lock(errors_mutex());
  if (!kept_error()) kept_error().emplace(std::move(error));
  return Error(what);
}

void PythonErrors::raise_kept() {
  std::optional<py::error_already_set> error;
  {
    std::lock_guard<std::mutex> lock(errors_mutex());
    error.swap(kept_error());
  }
  if (error) throw *error;
}

void PythonErrors::clear() {
  std::optional<py::error_already_set> error;
  std::lock_guard<std::mutex> lock(errors_mutex());
  error.swap(kept_error());
}

namespace {

// ---------------------------------------------------------------------------------------------
// Parameters: a dict of defaults declares them; the factory is called with their values

std::vector<ParameterSpec> declared_parameters(const py::dict& defaults, const std::string& owner) {
  std::vector<ParameterSpec> specs;
  for (const auto& [key, value] : defaults) {
    const std::string name = py::str(key);
    if (py::isinstance<py::bool_>(value)) {
      throw py::value_error(owner + ": parameter " + name +
                            " has a bool default; expected an int or a float");
    }
    if (py::isinstance<py::int_>(value)) {
      specs.push_back(integer_parameter(name, std::string(py::str(value)), "an integer"));
    } else if (py::isinstance<py::float_>(value)) {
      specs.push_back(real_parameter(name, std::string(py::repr(value)), "a number"));
    } else {
      throw py::value_error(owner + ": parameter " + name + " has default " +
                            std::string(py::repr(value)) + "; expected an int or a float");
    }
  }
  return specs;
}

template <class Values>
py::dict parameter_kwargs(const std::vector<ParameterSpec>& specs, const Values& values) {
  py::dict kwargs;
  for (const ParameterSpec& spec : specs) {
    if (spec.kind == ParameterKind::integer) {
      kwargs[py::str(spec.name)] = values.integer(spec.name);
    } else {
      kwargs[py::str(spec.name)] = values.real(spec.name);
    }
  }
  return kwargs;
}

// A class or a function is called with the parameters for every run; any other object is
// used as it is.
py::object instance_of(const py::object& given, const py::dict& kwargs) {
  if (py::isinstance<py::type>(given) || py::isinstance<py::function>(given)) {
    return given(**kwargs);
  }
  return given;
}

std::vector<Sense> senses_of(const py::object& object, const std::string& owner) {
  std::vector<Sense> senses;
  for (const py::handle sense : object.attr("senses")) {
    try {
      senses.push_back(sense_from_string(py::str(sense)));
    } catch (const InvalidArgument&) {
      throw py::value_error(owner + ": senses holds " + std::string(py::repr(sense)) +
                            "; expected 'min' or 'max' for each objective");
    }
  }
  return senses;
}

// ---------------------------------------------------------------------------------------------
// Problems

// A Python object with `bounds` (lower, upper), `senses` and `evaluate(X)` on a batch, as a
// ProblemType: evaluate(X) gets an (n, d) array and returns F, an (n, m) array in the problem's
// own sense, or (F, B) with B the behaviours: an (n, samples, features) array or a list of n
// 2-D arrays. Without B each individual's behaviour is its decision vector (one sample).
class PythonProblem {
 public:
  PythonProblem(py::object object, std::string name) : name_(std::move(name)) {
    const std::string owner = "problem '" + name_ + "'";
    for (const char* required : {"bounds", "senses", "evaluate"}) {
      if (!py::hasattr(object, required)) {
        throw py::value_error(owner + ": the object has no `" + std::string(required) +
                              "`; a problem has bounds, senses and evaluate(X)");
      }
    }
    const py::tuple bounds = py::tuple(object.attr("bounds"));
    if (bounds.size() != 2) {
      throw py::value_error(owner + ": bounds is " + std::string(py::repr(object.attr("bounds"))) +
                            "; expected (lower, upper), two arrays of one value per variable");
    }
    const Eigen::Index d = array_argument(bounds[0], 1, owner, "bounds[0]", "(d,)").dim(0);
    bounds_.lower = vector_argument(bounds[0], d, owner, "bounds[0] (lower)", "(d variables,)");
    bounds_.upper = vector_argument(bounds[1], d, owner, "bounds[1] (upper)", "(d variables,)");
    senses_ = senses_of(object, owner);
    if (py::hasattr(object, "objective_names")) {
      for (const py::handle name : object.attr("objective_names"))
        objective_names_.push_back(py::str(name));
    }
    if (py::hasattr(object, "reference_point")) {
      reference_point_ = object.attr("reference_point").cast<std::vector<double>>();
    }
    object_ = SharedObject(std::move(object));
  }

  std::string name() const { return name_; }
  Bounds bounds() const { return bounds_; }
  std::vector<Sense> senses() const { return senses_; }
  std::vector<std::string> objective_names() const {
    if (!objective_names_.empty()) return objective_names_;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < senses_.size(); ++k)
      names.push_back("f" + std::to_string(k + 1));
    return names;
  }
  bool thread_safe() const { return false; }
  std::size_t batch_size() const { return std::size_t{1} << 20; }  // a population at once
  const std::vector<double>& reference_point() const { return reference_point_; }

  Evaluation evaluate(const Vector& x) const {
    return std::move(evaluate_batch(std::span<const Vector>(&x, 1)).front());
  }

  std::vector<Evaluation> evaluate_batch(std::span<const Vector> xs) const {
    const std::string owner = "problem '" + name_ + "'";
    return with_python(owner + ": evaluate", [&] {
      const auto n = static_cast<py::ssize_t>(xs.size());
      const auto d = static_cast<py::ssize_t>(bounds_.lower.size());
      py::array_t<double> genomes({n, d});
      double* out = genomes.mutable_data();
      for (const Vector& x : xs) {
        std::memcpy(out, x.data(), static_cast<std::size_t>(d) * sizeof(double));
        out += d;
      }
      py::object returned = object_.get().attr("evaluate")(genomes);
      py::object objectives = returned;
      py::object behaviours = py::none();
      if (py::isinstance<py::tuple>(returned)) {
        const py::tuple pair(returned);
        if (pair.size() != 2) {
          throw py::value_error(owner + ": evaluate returned a tuple of " +
                                std::to_string(pair.size()) +
                                " items; expected F or (F, behaviours)");
        }
        objectives = pair[0];
        behaviours = pair[1];
      }
      const auto m = static_cast<py::ssize_t>(senses_.size());
      const std::string expected = "(" + std::to_string(n) + ", " + std::to_string(m) + ")";
      const ArrayArgument f = array_argument(objectives, 2, owner + ": evaluate", "F", expected);
      if (f.dim(0) != n || f.dim(1) != m) {
        throw py::value_error(owner + ": evaluate returned F of shape " + shape_text(f.array) +
                              "; expected " + expected + " (one row per genome, one column " +
                              "per sense)");
      }
      std::vector<Evaluation> results(xs.size());
      for (py::ssize_t i = 0; i < n; ++i) {
        results[static_cast<std::size_t>(i)].objectives =
            Eigen::Map<const Vector>(f.data() + i * m, m);
      }
      fill_behaviours(results, xs, behaviours, owner);
      return results;
    });
  }

 private:
  void fill_behaviours(std::vector<Evaluation>& results, std::span<const Vector> xs,
                       const py::object& behaviours, const std::string& owner) const {
    const auto n = static_cast<py::ssize_t>(xs.size());
    if (behaviours.is_none()) {
      for (std::size_t i = 0; i < xs.size(); ++i)
        results[i].behaviour = xs[i].transpose();
      return;
    }
    if (array_rank(behaviours) == 3) {
      const ArrayArgument b = array_argument(behaviours, 3, owner + ": evaluate", "behaviours",
                                             "(n genomes, samples, features)");
      if (b.dim(0) != n) {
        throw py::value_error(owner + ": evaluate returned behaviours of shape " +
                              shape_text(b.array) + "; expected " + std::to_string(n) +
                              " rows, one per genome");
      }
      const py::ssize_t size = b.dim(1) * b.dim(2);
      for (py::ssize_t i = 0; i < n; ++i) {
        results[static_cast<std::size_t>(i)].behaviour =
            SampleView(b.data() + i * size, b.dim(1), b.dim(2));
      }
      return;
    }
    const py::list list(behaviours);
    if (static_cast<py::ssize_t>(list.size()) != n) {
      throw py::value_error(owner + ": evaluate returned " + std::to_string(list.size()) +
                            " behaviours; expected " + std::to_string(n) + ", one per genome");
    }
    for (py::ssize_t i = 0; i < n; ++i) {
      const ArrayArgument b =
          array_argument(list[static_cast<std::size_t>(i)], 2, owner + ": evaluate",
                         "behaviours[" + std::to_string(i) + "]", "(samples, features)");
      results[static_cast<std::size_t>(i)].behaviour = rows_of(b);
    }
  }

  std::string name_;
  Bounds bounds_;
  std::vector<Sense> senses_;
  std::vector<std::string> objective_names_;
  std::vector<double> reference_point_;
  SharedObject object_;
};

std::string register_problem(const std::string& name, py::object problem,
                             const std::string& summary, const py::dict& parameters) {
  const std::string owner = "register_problem('" + name + "')";
  ProblemDomain domain;
  domain.name = name;
  domain.summary = summary.empty() ? "a problem written in Python" : summary;
  domain.parameters = declared_parameters(parameters, owner);
  const SharedObject given(std::move(problem));
  const std::vector<ParameterSpec> specs = domain.parameters;
  domain.make = [given, specs, name](const ProblemSource& source) {
    return with_python("problem '" + name + "'", [&] {
      py::object instance = instance_of(given.get(), parameter_kwargs(specs, source.parameters));
      return Problem(PythonProblem(std::move(instance), name));
    });
  };
  domain.default_reference_point = [name](const Problem& built) {
    const PythonProblem* held = built.extract<PythonProblem>();
    if (held == nullptr || held->reference_point().empty()) {
      throw InvalidArgument("problem '" + name +
                            "' has no reference_point attribute; give reference_point= to the "
                            "run or the study");
    }
    return held->reference_point();
  };
  module_registries().problems.add(std::move(domain));
  component_names().insert(name);
  return name;
}

// ---------------------------------------------------------------------------------------------
// Shaping rules

// What a Python rule's shape(view) sees: copies of what the C++ rules see, so the rule may keep
// any of it.
py::object python_view(const PopulationView& population) {
  py::object namespace_type = py::module_::import("types").attr("SimpleNamespace");
  py::list behaviours;
  for (const SampleMatrix& b : population.behaviours)
    behaviours.append(to_numpy(b));
  py::list senses;
  for (const Sense sense : population.senses)
    senses.append(sense == Sense::minimise ? "min" : "max");
  py::array_t<std::uint64_t> ids(static_cast<py::ssize_t>(population.ids.size()));
  for (std::size_t i = 0; i < population.ids.size(); ++i)
    ids.mutable_data()[i] = population.ids[i];
  std::vector<std::size_t> ages(population.ages.begin(), population.ages.end());
  return namespace_type(
      py::arg("raw") = to_numpy(population.raw), py::arg("behaviours") = behaviours,
      py::arg("senses") = senses, py::arg("generation") = population.generation,
      py::arg("progress") = population.progress,
      py::arg("genomes") =
          rows_to_numpy(std::vector<Vector>(population.genomes.begin(), population.genomes.end())),
      py::arg("ids") = ids, py::arg("ages") = to_numpy(ages));
}

// Its memory is the rule object itself, saved in checkpoints with pickle.
class PythonShaper : public Shaper, public ShaperState {
 public:
  PythonShaper(SharedObject rule, std::string spec, ShaperScope scope)
      : rule_(std::move(rule)), spec_(std::move(spec)), scope_(scope) {}

  std::string spec() const override { return spec_; }
  ShaperScope scope() const override { return scope_; }

  ObjectiveMatrix shape(const PopulationView& population) override {
    const std::string owner = "shaping rule '" + spec_ + "'";
    return with_python(owner + ": shape", [&] {
      const py::object shaped = rule_.get().attr("shape")(python_view(population));
      const auto n = population.raw.rows();
      const std::string expected =
          "(" + std::to_string(n) + ", >= " + std::to_string(population.raw.cols()) + ")";
      const ArrayArgument values =
          array_argument(shaped, 2, owner + ": shape", "its result", expected);
      if (values.dim(0) != n || values.dim(1) < population.raw.cols()) {
        throw py::value_error(owner + ": shape returned an array of shape " +
                              shape_text(values.array) + "; expected " + expected +
                              ": one row per individual, at least the raw objectives' columns");
      }
      return ObjectiveMatrix(rows_of(values));
    });
  }

  void save_state(BinaryWriter& out) const override {
    out.text(with_python("shaping rule '" + spec_ + "': pickle.dumps", [&] {
      return std::string(py::bytes(py::module_::import("pickle").attr("dumps")(rule_.get())));
    }));
  }

  void restore_state(BinaryReader& in) override {
    const std::string saved = in.text();
    rule_ = with_python("shaping rule '" + spec_ + "': pickle.loads", [&] {
      return SharedObject(py::module_::import("pickle").attr("loads")(py::bytes(saved)));
    });
  }

  std::unique_ptr<Shaper> clone() const override {
    return with_python("shaping rule '" + spec_ + "': copy.deepcopy", [&] {
      py::object copy = py::module_::import("copy").attr("deepcopy")(rule_.get());
      return std::make_unique<PythonShaper>(SharedObject(std::move(copy)), spec_, scope_);
    });
  }

 private:
  SharedObject rule_;
  std::string spec_;
  ShaperScope scope_;
};

ShaperScope scope_of(const py::object& rule) {
  ShaperScope scope;
  if (py::hasattr(rule, "scope")) {
    const py::dict declared = rule.attr("scope");
    if (declared.contains("population")) scope.population = declared["population"].cast<bool>();
    if (declared.contains("progress")) scope.progress = declared["progress"].cast<bool>();
  }
  return scope;
}

std::string register_shaping(const std::string& name, py::object rule, const std::string& summary,
                             const py::dict& parameters) {
  const std::string owner = "register_shaping('" + name + "')";
  ShapingRule entry;
  entry.name = name;
  entry.summary = summary.empty() ? "a shaping rule written in Python" : summary;
  entry.parameters = declared_parameters(parameters, owner);
  const SharedObject given(std::move(rule));
  const std::vector<ParameterSpec> specs = entry.parameters;
  entry.make = [given, specs, name](const ShaperParameters& values) -> std::unique_ptr<Shaper> {
    return with_python("shaping rule '" + name + "'", [&]() -> std::unique_ptr<Shaper> {
      py::object instance = instance_of(given.get(), parameter_kwargs(specs, values));
      if (!py::hasattr(instance, "shape")) {
        throw py::value_error("shaping rule '" + name + "': the object has no shape(view) method");
      }
      const ShaperScope scope = scope_of(instance);
      return std::make_unique<PythonShaper>(SharedObject(std::move(instance)),
                                            values.canonical_spec(), scope);
    });
  };
  module_registries().shapers.add(std::move(entry));
  component_names().insert(name);
  return name;
}

}  // namespace

void bind_components(py::module_& m) {
  m.def("register_problem", &register_problem, py::arg("name"), py::arg("problem"),
        py::arg("summary") = "", py::arg("parameters") = py::dict(),
        R"(Registers a problem written in Python under `name`, for run(), Optimizer and study().

`problem` is an object, or a class (or factory) called with the spec's parameters as keyword
arguments for every run. It has:
  bounds            (lower, upper): two arrays of one value per decision variable
  senses            one of 'min' / 'max' per objective
  evaluate(X)       X an (n, d) array of genomes -> F, an (n, m) array in the problem's own
                    sense, or (F, B) with B the behaviours: an (n, samples, features) array or
                    a list of n 2-D arrays (without B the decision vector is the behaviour)
  objective_names   optional, for front.csv's header
  reference_point   optional, the default hypervolume reference point (problem's sense)
`parameters` declares the spec's parameters by their defaults, e.g. {"n": 10, "scale": 1.0}
(ints and floats): the spec "name:n=20" calls problem(n=20, scale=1.0). Python problems run
under the GIL: a population is evaluated as one batch on one thread, and a study naming one
runs its trials one at a time. Returns `name`.)");
  m.def("register_shaping", &register_shaping, py::arg("name"), py::arg("rule"),
        py::arg("summary") = "", py::arg("parameters") = py::dict(),
        R"(Registers a fitness-shaping rule written in Python under `name`, for the `shaping`
of run(), Optimizer and study().

`rule` is an object, or a class (or factory) called with the spec's parameters as keyword
arguments, with shape(view) -> an (n, >= m) array of selection objectives, all minimised. The
view holds copies of what C++ rules see: raw (the (n, m) raw objectives, minimised), behaviours
(a list of n (samples, features) arrays), senses ('min'/'max' per objective as the problem
states them), generation, progress (the fraction of the budget used), genomes ((n, d)), ids
(row identities: the order of evaluation) and ages (generations survived). Each run works on a
copy.deepcopy of the rule, so state kept on it starts afresh every run. An optional `scope`
dict ({"population": False, "progress": False}) says the result depends on neither.
`parameters` as for register_problem. Returns `name`.)");
  m.def(
      "problems", [] { return module_registries().problems.describe(); },
      "The problems run() can name, with their parameters (as `moshape problems` lists them).");
  m.def(
      "shapers", [] { return module_registries().shapers.describe(); },
      "The shaping rules, with their parameters (as `moshape shapers` lists them).");
  m.def(
      "algorithms", [] { return module_registries().algorithms.describe(); },
      "The algorithms, with their parameters (as `moshape algorithms` lists them).");
}

}  // namespace moshape::python
