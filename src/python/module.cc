// The extension module gelnet._gelnet (docs/python.md): the bindings of the
// bind_*.cc files and the translation of gelnet's C++ exceptions. The
// public API is the package gelnet (gelnet/__init__.py), which wraps it.
#include <stdexcept>

#include "experiment/analyze.h"
#include "experiment/config.h"
#include "experiment/runner.h"
#include "experiment/tasks.h"
#include "io/files.h"
#include "python/common.h"
#include "util/version.h"

namespace gelnet {
namespace python {
namespace {

// The exception types, created once at import (owned by the module).
PyObject* g_option_error = nullptr;
PyObject* g_input_file_error = nullptr;
PyObject* g_run_setup_error = nullptr;

PyObject* NewException(py::module_& m, const char* name, PyObject* bases,
                       const char* doc) {
  const std::string qualified = std::string("gelnet.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases,
                                             nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.attr(name) = py::reinterpret_borrow<py::object>(type);
  return type;
}

void SetError(PyObject* type, const std::string& message) {
  PyErr_SetString(type, message.c_str());
}

}  // namespace
}  // namespace python
}  // namespace gelnet

PYBIND11_MODULE(_gelnet, m) {
  namespace py = pybind11;
  using namespace gelnet::python;
  m.doc() = "The C++ core of the Python package gelnet (docs/python.md).";

  g_option_error = NewException(
      m, "OptionError", PyExc_ValueError,
      "A bad option (keyword option, configuration key or --set value): the "
      "message names the key and what is allowed. Attributes key and problem "
      "when raised by the configuration layer.");
  {
    py::tuple bases = py::make_tuple(
        py::reinterpret_borrow<py::object>(PyExc_OSError),
        py::reinterpret_borrow<py::object>(PyExc_ValueError));
    g_input_file_error = NewException(
        m, "InputFileError", bases.ptr(),
        "An input file that cannot be used (unreadable, malformed, "
        "truncated, damaged): the message names the file. Both an OSError "
        "and a ValueError.");
  }
  g_run_setup_error = NewException(
      m, "RunSetupError", PyExc_ValueError,
      "A run refused before anything was written (the output directory holds "
      "another experiment, a task that does not exist, ...).");

  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) std::rethrow_exception(pointer);
    } catch (const gelnet::ConfigError& e) {
      // An instance with the parts of the message as attributes.
      py::object type = py::reinterpret_borrow<py::object>(g_option_error);
      py::object error = type(e.what());
      error.attr("source") = e.source();
      error.attr("line") = e.line();
      error.attr("key") = e.key();
      error.attr("problem") = e.problem();
      PyErr_SetObject(g_option_error, error.ptr());
    } catch (const gelnet::InputFileError& e) {
      SetError(g_input_file_error, e.what());
    } catch (const gelnet::CorruptFileError& e) {
      SetError(g_input_file_error, e.what());
    } catch (const gelnet::RunSetupError& e) {
      SetError(g_run_setup_error, e.what());
    } catch (const gelnet::TaskSelectionError& e) {
      SetError(g_run_setup_error, e.what());
    }
  });

  RegisterOptions(m);
  RegisterNetwork(m);
  RegisterRelax(m);
  RegisterAnalysis(m);
  RegisterIo(m);
  RegisterExperiment(m);

  m.attr("__version__") = gelnet::GelnetVersion();
  m.attr("commit") = gelnet::GelnetCommit();
}
