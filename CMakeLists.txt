cmake_minimum_required(VERSION 3.18)
project(gimbalkit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# The libraries are linked into one extension: no symbol of theirs is interposed, so calls
# between their functions may be inlined (-fPIC alone forbids it). Paper run: -0.8 % instructions.
# Nothing reads errno: the math functions need not set it (same results, fewer branches).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-fno-semantic-interposition -fno-math-errno)
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GK_BUILD_PYTHON "Build the gimbalkit._core Python extension" OFF)
option(GK_BUILD_TESTS "Build the GoogleTest suites" OFF)
option(GK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GK_WERROR "Treat warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GimbalkitWarnings)
include(GimbalkitSanitizers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(src)

if(GK_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(GK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
