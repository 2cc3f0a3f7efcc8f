# GoogleTest files of the framework component (paths relative to tests/cpp/).
gimbalkit_add_test_suite(gk_test_framework LIBS gk_framework SOURCES
  framework/test_sim_time.cpp
  framework/test_message_recorder.cpp
  framework/test_scheduler.cpp
)
if(TARGET gk_test_framework AND GK_SANITIZE)
  target_compile_definitions(gk_test_framework PRIVATE GK_SANITIZE_BUILD)
endif()
