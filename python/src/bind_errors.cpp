// Translation of C++ exceptions into Python ones for every binding of gimbalkit._core.
//
// pybind11's own translation hands e.what() to Python as UTF-8; a message quoting bytes that
// are not UTF-8 (a path or a field from a Latin-1 file, reaching us from C++ callers that do
// not escape) then turns into a UnicodeDecodeError that names neither the input nor the
// problem. Here every message is escaped first (profiles/table_csv.h escapeForMessage, without
// a length cut), and the exception classes map as pybind11 documents them:
// std::invalid_argument, std::domain_error, std::length_error -> ValueError, std::out_of_range
// -> IndexError, std::bad_alloc -> MemoryError, std::overflow_error -> OverflowError, any other
// std::exception -> RuntimeError.
#include <pybind11/pybind11.h>

#include <limits>
#include <new>
#include <stdexcept>
#include <string>

#include "bindings.h"
#include "profiles/table_csv.h"

namespace py = pybind11;

namespace gimbalkit::python {
namespace {

void raise(PyObject* type, const char* what) {
  const std::string text(what);
  if (firstInvalidUtf8(text) == std::string::npos) {
    PyErr_SetString(type, text.c_str());
  } else {
    PyErr_SetString(type, escapeForMessage(text, std::numeric_limits<std::size_t>::max()).c_str());
  }
}

}  // namespace

void bindErrors(py::module_& /*m*/) {
  py::register_local_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::error_already_set&) {
      throw;  // a Python exception passing through C++: already translated
    } catch (const py::builtin_exception&) {
      throw;  // py::type_error and friends: pybind11 sets them
    } catch (const std::bad_alloc& e) {
      raise(PyExc_MemoryError, e.what());
    } catch (const std::invalid_argument& e) {
      raise(PyExc_ValueError, e.what());
    } catch (const std::domain_error& e) {
      raise(PyExc_ValueError, e.what());
    } catch (const std::length_error& e) {
      raise(PyExc_ValueError, e.what());
    } catch (const std::out_of_range& e) {
      raise(PyExc_IndexError, e.what());
    } catch (const std::overflow_error& e) {
      raise(PyExc_OverflowError, e.what());
    } catch (const std::exception& e) {
      raise(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace gimbalkit::python
