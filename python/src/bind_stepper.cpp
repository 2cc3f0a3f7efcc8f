// Python bindings of the stepper component.
#include "bindings.h"

namespace gimbalkit::python {

void bindStepper(pybind11::module_& /*m*/) {}

}  // namespace gimbalkit::python
