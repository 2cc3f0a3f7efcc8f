# GoogleTest files of the dynamics component (paths relative to tests/cpp/).
gimbalkit_add_test_suite(gk_test_dynamics LIBS gk_modules SOURCES
)
