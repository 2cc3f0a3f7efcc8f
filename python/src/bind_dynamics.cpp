// Python bindings of the dynamics component.
#include "bindings.h"

namespace gimbalkit::python {

void bindDynamics(pybind11::module_& /*m*/) {}

}  // namespace gimbalkit::python
