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
#include <regex>
#include <set>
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

// "a number" for pybind11's typing names of scalars, else the name itself.
std::string expectedText(const std::string& type) {
  if (type.find("SupportsFloat") != std::string::npos) return "a number";
  if (type.find("SupportsInt") != std::string::npos) return "an integer";
  if (type == "bool") return "a bool";
  if (type == "str") return "a str";
  return "a " + type;
}

std::string typeNameOf(py::handle v) {
  const py::handle t = py::type::handle_of(v);
  const std::string mod = py::str(t.attr("__module__"));
  const std::string name = py::str(t.attr("__qualname__"));
  return mod == "builtins" ? name : mod + "." + name;
}

// Replaces property `name` of `cls` by one whose setter reports a wrong type as
// "<Class>.<name>: expected <type>, got <type>" instead of pybind11's "(): incompatible function
// arguments ... arg0". The getter is kept; the setter keeps the original's docstring (and so
// its signature in the stubs).
void nameSetter(py::handle cls, const std::string& name, py::handle prop) {
  const py::object fset = prop.attr("fset");
  if (fset.is_none()) return;
  const std::string doc = py::str(fset.attr("__doc__"));
  std::smatch m;
  static const std::regex kArg(R"(^\((?:self|arg\d+): [^,]+, arg\d+: (.*)\) -> None)");
  if (!std::regex_search(doc, m, kArg)) return;
  const std::string where = std::string(py::str(cls.attr("__qualname__"))) + "." + name;
  const std::string expected = expectedText(m[1].str());
  py::options options;
  options.disable_function_signatures();
  py::cpp_function setter(
      [fset, where, expected](py::object self, py::object value) {
        try {
          fset(self, value);
        } catch (py::error_already_set& e) {
          if (!e.matches(PyExc_TypeError) ||
              std::string(e.what()).find("incompatible function arguments") == std::string::npos) {
            throw;
          }
          throw py::type_error(where + ": expected " + expected + ", got " + typeNameOf(value));
        }
      },
      py::name(name.c_str()), py::doc(doc.c_str()));
  const py::object property = py::module_::import("builtins").attr("property");
  py::setattr(cls, name.c_str(),
              property(prop.attr("fget"), setter, prop.attr("fdel"), prop.attr("__doc__")));
}

void nameSettersOf(py::handle cls, std::set<PyObject*>& seen) {
  if (!seen.insert(cls.ptr()).second) return;
  const py::handle propertyType = reinterpret_cast<PyObject*>(&PyProperty_Type);
  // A type's __dict__ is a mappingproxy: take its items as a list (setattr changes it).
  const py::list members(cls.attr("__dict__").attr("items")());
  for (const py::handle item : members) {
    const py::tuple pair = py::reinterpret_borrow<py::tuple>(item);
    const py::object key = pair[0], value = pair[1];
    if (Py_TYPE(value.ptr()) == reinterpret_cast<PyTypeObject*>(propertyType.ptr())) {
      nameSetter(cls, py::str(key), value);
    } else if (PyType_Check(value.ptr()) &&
               std::string(py::str(value.attr("__module__"))) == "gimbalkit._core") {
      nameSettersOf(value, seen);
    }
  }
}

}  // namespace

void nameSetterErrors(py::module_& m) {
  std::set<PyObject*> seen;
  for (const auto& [key, value] : m.attr("__dict__").cast<py::dict>()) {
    if (PyType_Check(value.ptr())) nameSettersOf(value, seen);
  }
}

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
