# One static library per layer; each layer lists its own sources (no globbing). Link
# dependencies follow the layering: math <- profiles, dynamics <- framework <- modules.
include(math/sources.cmake)
include(profiles/sources.cmake)
include(dynamics/sources.cmake)
include(framework/sources.cmake)
include(modules/sources.cmake)

function(gimbalkit_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS" ${ARGN})
  if(L_SOURCES)
    add_library(${name} STATIC ${L_SOURCES})
    target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${L_DEPS})
    target_compile_features(${name} PUBLIC cxx_std_17)
    gimbalkit_set_warnings(${name})
  else()  # a layer with no sources yet is an interface target
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${L_DEPS})
  endif()
endfunction()

gimbalkit_layer(gk_math SOURCES ${GK_MATH_SOURCES} DEPS Eigen3::Eigen)
# Scalar Eigen everywhere (PUBLIC: every target that sees our headers compiles Eigen the same
# way). The work here is 3-vectors and 3x3 matrices, which SSE2 splits into a packet and a
# scalar with shuffles: the scalar code runs an RK4 step 10-30 % faster
# (benchmarks/bench_dynamics.py). Alignment, hence layout, is unchanged.
target_compile_definitions(gk_math PUBLIC EIGEN_DONT_VECTORIZE)
gimbalkit_layer(gk_profiles SOURCES ${GK_PROFILES_SOURCES} DEPS gk_math)
gimbalkit_layer(gk_dynamics SOURCES ${GK_DYNAMICS_SOURCES} DEPS gk_math)
gimbalkit_layer(gk_framework SOURCES ${GK_FRAMEWORK_SOURCES} DEPS gk_math)
gimbalkit_layer(gk_modules SOURCES ${GK_MODULES_SOURCES}
                DEPS gk_framework gk_profiles gk_dynamics)

add_library(gimbalkit INTERFACE)
target_link_libraries(gimbalkit INTERFACE gk_modules)
