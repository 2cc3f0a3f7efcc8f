# Sources of src/modules (paths relative to src/).
set(GK_MODULES_SOURCES
  modules/prescribed_profile.cpp
)
