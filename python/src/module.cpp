// The extension module moshape._moshape: what the Python package `moshape` is built on. Its
// errors: moshape's InvalidArgument and ParseError become ValueError, any other moshape error
// moshape.Error (a RuntimeError).

#include <pybind11/pybind11.h>

#include <moshape/core/errors.hpp>
#include <moshape/core/version.hpp>

#include "bindings.hpp"

PYBIND11_MODULE(_moshape, m) {
  namespace py = pybind11;
  m.doc() = "moshape's C++ library: indicators, runs, studies and reports (see `moshape`).";
  m.attr("__version__") = moshape::version_string;

  static py::exception<moshape::Error> error(m, "Error", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr raised) {
    try {
      if (raised) std::rethrow_exception(raised);
    } catch (const moshape::InvalidArgument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const moshape::ParseError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const moshape::Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });

  moshape::python::bind_indicators(m);
  moshape::python::bind_components(m);
  moshape::python::bind_runs(m);
  moshape::python::bind_studies(m);

  // Python objects held by the registries are dropped while the interpreter still runs.
  py::module_::import("atexit").attr("register")(
      py::cpp_function([] { moshape::python::release_python_components(); }));
}
