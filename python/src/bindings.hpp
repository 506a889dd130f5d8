#pragma once
// What the parts of the extension module share: the registries every call resolves names in,
// the Python errors raised by user code while C++ was running, and the way a long C++ call
// runs so that Ctrl-C (KeyboardInterrupt) stops it at the next generation.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <future>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <utility>

#include <moshape/runs/registries.hpp>
#include <moshape/runs/single_run.hpp>

namespace moshape::python {

namespace py = pybind11;

void bind_indicators(py::module_& m);
void bind_components(py::module_& m);
void bind_runs(py::module_& m);
void bind_studies(py::module_& m);

/// The registries of this process: the built-ins (pagmo2's algorithms too when the bridge is
/// installed), plus the problems and shaping rules Python code registered.
Registries& module_registries();

/// Names of the problems and shaping rules registered from Python: they run under the GIL, so a
/// study naming one runs its trials one at a time.
const std::set<std::string>& python_component_names();

/// Forgets the Python components (at interpreter exit, before Python objects become invalid).
void release_python_components();

/// A Python object that C++ may copy and destroy without the GIL: copies share one reference,
/// and the last one takes the GIL to drop it (or leaks it once the interpreter has finalised).
class SharedObject {
 public:
  SharedObject() = default;
  explicit SharedObject(py::object object);           ///< call with the GIL held
  const py::object& get() const { return *object_; }  ///< use with the GIL held

 private:
  std::shared_ptr<py::object> object_;
};

/// The first exception Python user code raised during a C++ call: the call raises it again,
/// traceback and all, whatever the C++ code between made of it.
class PythonErrors {
 public:
  /// Keeps `error` unless one is kept already, and returns the C++ error to throw on.
  static Error keep(py::error_already_set& error, const std::string& where);
  /// Raises the kept error, if any (with the GIL held).
  static void raise_kept();
  static void clear();
};

/// Runs `work` (calls into Python) under the GIL. An exception it raises is kept for the caller
/// of the C++ call (PythonErrors) and a moshape::Error naming `where` unwinds the C++ code in
/// between.
template <class Work>
auto with_python(const std::string& where, Work work) -> decltype(work()) {
  py::gil_scoped_acquire gil;
  try {
    return work();
  } catch (py::error_already_set& error) {
    throw PythonErrors::keep(error, where);
  } catch (const py::builtin_exception& error) {
    error.set_error();
    py::error_already_set raised;
    throw PythonErrors::keep(raised, where);
  }
}

/// Runs `work` on another thread with the GIL released, while the calling thread checks for
/// signals every 50 ms. A KeyboardInterrupt (SIGINT) requests `cancel`, waits for `work` to
/// stop and is then raised; an error user code raised is raised again; else work's own result
/// or C++ exception comes back. Call with the GIL held.
template <class Work>
auto run_interruptible(Work work, CancelToken& cancel) -> decltype(work()) {
  using Result = decltype(work());
  PythonErrors::clear();
  std::packaged_task<Result()> task(std::move(work));
  std::future<Result> done = task.get_future();
  std::optional<py::error_already_set> interrupt;
  std::thread worker;
  {
    py::gil_scoped_release release;
    worker = std::thread(std::move(task));
  }
  for (;;) {
    {
      py::gil_scoped_release release;
      if (done.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready) break;
    }
    if (!interrupt && PyErr_CheckSignals() != 0) {
      interrupt.emplace();  // takes the KeyboardInterrupt (or whatever the handler raised)
      cancel.request();
    }
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  if (interrupt) throw *interrupt;
  PythonErrors::raise_kept();
  return done.get();
}

}  // namespace moshape::python
