# gimbalkit_bsk: gimbalkit's stepper motor, step controller and gimbal profiler as a Basilisk
# extension built with bsk-sdk (SWIG). Its own CMake project; it compiles gimbalkit's layer
# libraries from ../src with the Eigen that bsk-sdk bundles. See docs/basilisk.md.
#
#   cmake -S swig -B build/bsk-ext -Dbsk-sdk_DIR="$(python -c 'import bsk_sdk; print(bsk_sdk.cmake_config_dir())')"
#   cmake --build build/bsk-ext        # -> build/bsk-ext/pkg/gimbalkit_bsk
cmake_minimum_required(VERSION 3.18)
project(gimbalkit_bsk VERSION 0.1.0 LANGUAGES C CXX)  # C: the SDK runtime has C sources

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(GK_BSK_PACKAGE_DIR "${CMAKE_BINARY_DIR}/pkg/gimbalkit_bsk" CACHE PATH
    "Where the gimbalkit_bsk Python package is assembled")
option(GK_WERROR "Treat warnings of gimbalkit's own sources as errors" OFF)

# bsk-sdk: SWIG helpers, the Basilisk headers and runtime sources, and Eigen3::Eigen (3.4).
find_package(bsk-sdk CONFIG REQUIRED)

# bsk-sdk compiles ~180 runtime sources (spacecraft, gravity, atmosphere, every C message
# interface) into each extension. These modules and message types need only the SysModel base,
# the module-ID generator and the logger; defining the SDK's runtime target first (bsk-sdk uses
# an existing one) cuts the build by about two thirds. OFF gives the SDK's full runtime.
option(GK_BSK_MINIMAL_RUNTIME "Link only the parts of the bsk-sdk runtime gimbalkit_bsk uses" ON)
set(_gk_bsk_runtime_sources
  "${BSK_SDK_ARCH_MIN_DIR}/sys_model.cpp"
  "${BSK_SDK_ARCH_MIN_DIR}/moduleIdGenerator.cpp"
  "${BSK_SDK_ARCH_UTILITIES_DIR}/bskLogging.cpp"
)
if(GK_BSK_MINIMAL_RUNTIME AND NOT TARGET bsk_sdk_runtime_static)
  add_library(bsk_sdk_runtime_static STATIC ${_gk_bsk_runtime_sources})
  add_library(bsk::sdk_runtime ALIAS bsk_sdk_runtime_static)
  target_link_libraries(bsk_sdk_runtime_static PUBLIC bsk::sdk_headers Eigen3::Eigen)
  target_include_directories(bsk_sdk_runtime_static PUBLIC
    "${BSK_SDK_INCLUDE_DIR}/Basilisk/architecture/utilities"
    "${BSK_SDK_INCLUDE_DIR}/Basilisk/architecture/utilities/moduleIdGenerator")
endif()

set(GK_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/..")
list(APPEND CMAKE_MODULE_PATH "${GK_ROOT}/cmake")
include(GimbalkitWarnings)
add_subdirectory("${GK_ROOT}/src" "${CMAKE_BINARY_DIR}/gimbalkit")
# The prescribed-effector terms with Eigen as Basilisk computes: gimbalkit compiles Eigen scalar
# (EIGEN_DONT_VECTORIZE, a PUBLIC definition of gk_math, faster for its 3-vectors), Basilisk
# vectorised, and the two round some products differently in the last bit. Only
# ExactPrescribedMotionStateEffector uses this file; vectorised, the effector holding a platform
# at rest is bit for bit Basilisk's prescribedMotionStateEffector (scalar, its rotational
# momentum differed in the last bit now and then). The other modules keep gimbalkit's scalar
# build, bit for bit gimbalkit's standalone results. Vectorisation does not change Eigen's layout.
set_source_files_properties("${GK_ROOT}/src/dynamics/prescribed_effector_terms.cpp"
                            DIRECTORY "${GK_ROOT}/src"
                            PROPERTIES COMPILE_OPTIONS "-UEIGEN_DONT_VECTORIZE")

# The extension's own payloads as Basilisk message types (gimbalkit_bsk.messaging).
set(GK_BSK_PAYLOADS
  "${CMAKE_CURRENT_SOURCE_DIR}/msgPayloadDefC/StepperMotorProfileMsgPayload.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/msgPayloadDefC/GimbalAnglesMsgPayload.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/msgPayloadDefC/MotorStepCountsMsgPayload.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/msgPayloadDefC/GimbalTipTiltRefMsgPayload.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/msgPayloadDefC/PrescribedRotationProfileMsgPayload.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/msgPayloadDefC/MountReactionMsgPayload.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/msgPayloadDefC/GimbalMotionProfileMsgPayload.h"
)
bsk_generate_messages(
  OUTPUT_DIR "${GK_BSK_PACKAGE_DIR}/messaging"
  MSG_HEADERS ${GK_BSK_PAYLOADS}
  OUT_VAR GK_BSK_MESSAGE_TARGETS
)

# The exact effector and the splitting integrator subclass Basilisk's StateEffector and
# svIntegratorRK4 and drive Basilisk's DynParamManager and state vectors: they need those parts of
# the SDK runtime too (Basilisk's own classes' layout, which the exact bsk == bsk-sdk pin and the
# import-time ABI check keep equal to the installed Basilisk's; docs/basilisk.md).
set(_gk_bsk_dynamics_runtime_sources
  "${BSK_SDK_RUNTIME_MIN_DIR}/stateEffector.cpp"
  "${BSK_SDK_RUNTIME_MIN_DIR}/dynamicEffector.cpp"
  "${BSK_SDK_RUNTIME_MIN_DIR}/dynParamManager.cpp"
  "${BSK_SDK_RUNTIME_MIN_DIR}/stateData.cpp"
  "${BSK_SDK_RUNTIME_MIN_DIR}/extendedStateVector.cpp"
  "${BSK_SDK_RUNTIME_MIN_DIR}/stateVecIntegrator.cpp"
  "${BSK_SDK_RUNTIME_MIN_DIR}/svIntegratorRK4.cpp"
)
add_library(gk_bsk_dynamics_runtime STATIC ${_gk_bsk_dynamics_runtime_sources})
target_link_libraries(gk_bsk_dynamics_runtime PUBLIC bsk::sdk_runtime bsk::sdk_headers Eigen3::Eigen)
target_include_directories(gk_bsk_dynamics_runtime PUBLIC
  "${BSK_SDK_COMPAT_INCLUDE_DIR}"
  "${BSK_SDK_INCLUDE_DIR}/Basilisk/simulation/dynamics/_GeneralModuleFiles")

# One SWIG module per adapter, as Basilisk has one per module (gimbalkit_bsk.stepperMotor, ...):
# "<module>:<source>[:<extra link library>]".
set(GK_BSK_MODULES
  "stepperMotor:stepper_motor_bsk.cpp"
  "stepController:step_controller_bsk.cpp"
  "gimbalProfiler:gimbal_profiler_bsk.cpp"
  "singleAxisProfiler:single_axis_profiler_bsk.cpp"
  "exactPrescribedMotionStateEffector:exact_prescribed_effector_bsk.cpp:gk_bsk_dynamics_runtime"
  "svIntegratorSplitRK4:split_rk4_bsk.cpp:gk_bsk_dynamics_runtime"
)
foreach(entry IN LISTS GK_BSK_MODULES)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 module)
  list(GET parts 1 source)
  set(extra_libs "")
  list(LENGTH parts nparts)
  if(nparts GREATER 2)
    list(GET parts 2 extra_libs)
  endif()
  bsk_add_swig_module(
    TARGET ${module}
    INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/${module}.i"
    SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/src/${source}"
    INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/src" "${CMAKE_CURRENT_SOURCE_DIR}"
    SWIG_INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/src" "${CMAKE_CURRENT_SOURCE_DIR}"
    LINK_LIBS gk_modules ${extra_libs}
    DEPENDS ${GK_BSK_MESSAGE_TARGETS}
    OUTPUT_DIR "${GK_BSK_PACKAGE_DIR}"
  )
  # gimbalkit's warnings for the adapter (not -Wshadow: Basilisk's messaging.h trips it).
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/src/${source}" PROPERTIES
                                COMPILE_OPTIONS "-Wall;-Wextra;-Wpedantic")
  endif()
endforeach()

# Runtime check that the installed Basilisk is the one bsk-sdk was synced from.
bsk_add_extension_compatibility_guard(EXTENSION_NAME gimbalkit_bsk OUTPUT_DIR "${GK_BSK_PACKAGE_DIR}")
foreach(py IN ITEMS __init__.py host.py)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/gimbalkit_bsk/${py}" "${GK_BSK_PACKAGE_DIR}/${py}"
                 COPYONLY)
endforeach()
