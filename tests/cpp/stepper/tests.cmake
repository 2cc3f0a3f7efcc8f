# GoogleTest files of the stepper component (paths relative to tests/cpp/).
gimbalkit_add_test_suite(gk_test_stepper LIBS gk_modules SOURCES
)
