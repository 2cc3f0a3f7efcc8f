# The private extension gimbalkit._core; one binding file per component.
find_package(Python 3.8 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_core MODULE
  src/module.cpp
  src/bind_errors.cpp
  src/bind_math.cpp
  src/bind_framework.cpp
  src/bind_stepper.cpp
  src/bind_gimbal.cpp
  src/bind_single_axis.cpp
  src/bind_dynamics.cpp)
target_link_libraries(_core PRIVATE gimbalkit)
gimbalkit_set_warnings(_core)

if(NOT GK_PYTHON_OUTPUT_DIR)
  set(GK_PYTHON_OUTPUT_DIR "${CMAKE_BINARY_DIR}/gimbalkit")
endif()
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${GK_PYTHON_OUTPUT_DIR}")
