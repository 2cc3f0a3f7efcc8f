# GoogleTest files of the framework component (paths relative to tests/cpp/).
gimbalkit_add_test_suite(gk_test_framework LIBS gk_framework SOURCES
)
