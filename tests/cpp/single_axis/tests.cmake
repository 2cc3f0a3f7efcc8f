# GoogleTest files of the single-axis drive (paths relative to tests/cpp/): the pure core, the
# module and the chain into the hub dynamics.
gimbalkit_add_test_suite(gk_test_single_axis LIBS gk_modules SOURCES
  single_axis/test_single_axis_profile.cpp
  single_axis/test_single_axis_profiler.cpp
  single_axis/test_single_axis_coupling.cpp
)
