# GoogleTest suites, one executable per component; each lists its own test files.
find_package(GTest REQUIRED)
include(GoogleTest)

# gimbalkit_add_test_suite(<name> LIBS <layer libs...> SOURCES <files...>)
function(gimbalkit_add_test_suite name)
  cmake_parse_arguments(T "" "" "LIBS;SOURCES" ${ARGN})
  if(NOT T_SOURCES)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gimbalkit_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

include(math/tests.cmake)
include(framework/tests.cmake)
include(stepper/tests.cmake)
include(gimbal/tests.cmake)
include(single_axis/tests.cmake)
include(dynamics/tests.cmake)
