# GoogleTest files of the stepper component (paths relative to tests/cpp/).
gimbalkit_add_test_suite(gk_test_stepper LIBS gk_modules SOURCES
  stepper/test_stepper_profile.cpp
  stepper/test_stepper_motor.cpp
  stepper/test_step_controller.cpp
  stepper/test_step_controller_simultaneous.cpp
)
