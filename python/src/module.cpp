// The psd extension module (imported as psd._psd; the package psd re-exports it).
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "psd/core/error.hpp"
#include "psd/experiments/builtin_environments.hpp"

namespace py = pybind11;

namespace psd::python {

ReleasedGil::ReleasedGil()
    : check_([] {
        py::gil_scoped_acquire acquire;
        // runs the Python-level handlers: the default SIGINT handler raises KeyboardInterrupt
        if (PyErr_CheckSignals() == 0) return false;
        PyErr_Clear();
        return true;
      }) {}

}  // namespace psd::python

PYBIND11_MODULE(_psd, m) {
  m.doc() = "C++ core of the psd package (see help(psd)).";
  psd::experiments::register_builtin_environments();  // psd.envs.make looks them up by id
  // psd.InputError(ValueError): a malformed user file, with .file, .line and
  // .column (1-based, 0 when unknown) and the CLI's one-line message.
  static py::exception<psd::InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() = "A malformed input file: str(e) is 'FILE:LINE:COLUMN: message', as the CLI prints it; "
                      "e.file, e.line and e.column give the place (1-based, 0 when unknown).";
  // psd.OutputError(OSError): an output that could not be written (full disk,
  // no write permission), with .file; the CLI exits with 3 for it.
  static py::exception<psd::OutputError> output_error(m, "OutputError", PyExc_OSError);
  output_error.doc() = "An output that could not be written: str(e) is 'FILE: message'; e.file names the file.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const psd::InputError& e) {
      const py::object type = input_error;  // py::exception's own call operator only sets the error
      py::object error = type(py::str(e.what()));
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      error.attr("column") = e.column();
      PyErr_SetObject(input_error.ptr(), error.ptr());
    } catch (const psd::OutputError& e) {
      const py::object type = output_error;
      py::object error = type(py::str(e.what()));
      error.attr("file") = e.file();
      PyErr_SetObject(output_error.ptr(), error.ptr());
    } catch (const psd::Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);  // Ctrl-C during a long call (ReleasedGil)
    }
    // psd::InvalidArgument derives from std::invalid_argument: pybind11 raises ValueError
  });
  psd::python::bind_sample_set(m);
  psd::python::bind_transport(m);
  psd::python::bind_dominance(m);
  psd::python::bind_learning(m);
  psd::python::bind_policy(m);
  psd::python::bind_stats(m);
}
