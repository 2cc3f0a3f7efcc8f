# GoogleTest files of src/math (paths relative to tests/cpp/).
gimbalkit_add_test_suite(gk_test_math LIBS gk_math SOURCES
  math/test_attitude.cpp
  math/test_bang_bang.cpp
)
