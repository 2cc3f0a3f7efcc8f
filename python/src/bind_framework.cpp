// Python bindings of the framework component.
#include "bindings.h"

namespace gimbalkit::python {

void bindFramework(pybind11::module_& /*m*/) {}

}  // namespace gimbalkit::python
