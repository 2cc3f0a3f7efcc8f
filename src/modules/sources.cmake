# Sources of src/modules (paths relative to src/).
set(GK_MODULES_SOURCES
  modules/stepper_motor.cpp
  modules/step_controller.cpp
  modules/prescribed_profile.cpp
  modules/profile_stage_motion.cpp
  modules/gimbal_profiler.cpp
  modules/single_axis_profiler.cpp
  modules/hub_dynamics_module.cpp
)
