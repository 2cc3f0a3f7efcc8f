# Sources of src/framework (paths relative to src/).
set(GK_FRAMEWORK_SOURCES
  framework/sys_model.cpp
  framework/sim_time.cpp
  framework/scheduler.cpp
)
