# The private extension gimbalkit._core; one binding file per component.
find_package(Python 3.8 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

# Build time is the quick start's long step (README "Install time"): the bindings are pybind11
# templates, run once per Python call, so they are compiled at -O1 and without pybind11's default
# LTO (which re-optimises them all at the link: about 80 s of CPU on this code), and the five
# largest share one precompiled header. The core libraries keep the build type's -O3.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
# Longest compile first (ninja starts them in this order): the two cores stay busy to the end.
pybind11_add_module(_core MODULE
  src/bind_framework.cpp
  src/bind_dynamics.cpp
  src/bind_gimbal.cpp
  src/bind_stepper.cpp
  src/bind_single_axis.cpp
  src/bind_math.cpp
  src/bind_errors.cpp
  src/module.cpp)
target_link_libraries(_core PRIVATE gimbalkit)
target_compile_options(_core PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O1>)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # GCC's false positives on Eigen temporaries at -O1
  target_compile_options(_core PRIVATE $<$<NOT:$<CONFIG:Debug>>:-Wno-maybe-uninitialized>)
endif()
target_precompile_headers(_core PRIVATE <pybind11/pybind11.h> <pybind11/eigen.h>
                          <pybind11/numpy.h> <pybind11/stl.h>)
set_source_files_properties(src/module.cpp src/bind_errors.cpp src/bind_math.cpp
                            PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
gimbalkit_set_warnings(_core)

if(NOT GK_PYTHON_OUTPUT_DIR)
  set(GK_PYTHON_OUTPUT_DIR "${CMAKE_BINARY_DIR}/gimbalkit")
endif()
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${GK_PYTHON_OUTPUT_DIR}")
