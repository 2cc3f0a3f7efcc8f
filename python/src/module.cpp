// gimbalkit._core: the compiled part of the gimbalkit package.
#include <pybind11/pybind11.h>

#include "bindings.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "gimbalkit compiled core (private; import gimbalkit instead)";
  gimbalkit::python::bindErrors(m);  // std::invalid_argument -> ValueError, messages escaped
  gimbalkit::python::bindMath(m);
  gimbalkit::python::bindFramework(m);
  gimbalkit::python::bindStepper(m);
  gimbalkit::python::bindGimbal(m);
  gimbalkit::python::bindDynamics(m);
  gimbalkit::python::nameSetterErrors(m);
}
