// Python bindings of the gimbal component.
#include "bindings.h"

namespace gimbalkit::python {

void bindGimbal(pybind11::module_& /*m*/) {}

}  // namespace gimbalkit::python
