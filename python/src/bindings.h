// Registration functions of gimbalkit._core, one per component; module.cpp calls them in order.
#pragma once

#include <pybind11/pybind11.h>

namespace gimbalkit::python {

void bindErrors(pybind11::module_& m);  // C++ exceptions -> Python, messages escaped
void bindMath(pybind11::module_& m);
void bindFramework(pybind11::module_& m);  // scheduler, messages, recorders
void bindStepper(pybind11::module_& m);    // stepper profile, StepperMotor, step controller
void bindGimbal(pybind11::module_& m);     // lookup table, gimbal profile, GimbalProfiler
void bindSingleAxis(pybind11::module_& m);  // single-axis drive core, SingleAxisProfiler
void bindDynamics(pybind11::module_& m);   // hub + prescribed body dynamics
//! Last: property setters name themselves and the expected type on a wrong-type value.
void nameSetterErrors(pybind11::module_& m);

}  // namespace gimbalkit::python
