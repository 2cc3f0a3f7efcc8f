// gimbalkit._core: the compiled part of the gimbalkit package.
#include <pybind11/pybind11.h>

#include <string>

#include "bindings.h"
#include "framework/sys_model.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "gimbalkit compiled core (private; import gimbalkit instead)";
  gimbalkit::python::bindErrors(m);  // std::invalid_argument -> ValueError, messages escaped
  gimbalkit::python::bindMath(m);
  gimbalkit::python::bindFramework(m);
  gimbalkit::python::bindStepper(m);
  gimbalkit::python::bindGimbal(m);
  gimbalkit::python::bindSingleAxis(m);
  gimbalkit::python::bindDynamics(m);
  // Module warnings (SysModel::warn) become Python RuntimeWarnings, filterable as usual.
  gimbalkit::SysModel::setWarningHandler([](const std::string& message) {
    namespace py = pybind11;
    py::gil_scoped_acquire gil;
    py::module_::import("warnings")
        .attr("warn")(py::str("gimbalkit: " + message),
                      py::module_::import("builtins").attr("RuntimeWarning"), 2);
  });
  gimbalkit::python::nameSetterErrors(m);
}
