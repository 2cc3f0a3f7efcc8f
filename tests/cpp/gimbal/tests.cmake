# GoogleTest files of the gimbal component (paths relative to tests/cpp/).
gimbalkit_add_test_suite(gk_test_gimbal LIBS gk_modules SOURCES
  gimbal/test_prescribed_profile.cpp
  gimbal/test_profile_stage_motion.cpp
  gimbal/test_stage_motion_gimbal.cpp
  gimbal/test_lookup_table.cpp
  gimbal/test_table_checks.cpp
  gimbal/test_table_corpus.cpp
  gimbal/test_gimbal_profile.cpp
  gimbal/test_gimbal_profiler.cpp
  gimbal/test_gimbal_motor_state.cpp
  gimbal/test_gimbal_time.cpp
  gimbal/test_table_kinematics.cpp
  gimbal/test_table_spline.cpp
  gimbal/test_thrust_alignment.cpp
)
