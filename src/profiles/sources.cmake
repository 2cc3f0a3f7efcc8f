# Sources of src/profiles (paths relative to src/).
set(GK_PROFILES_SOURCES
  profiles/stepper_profile.cpp
  profiles/table_csv.cpp
  profiles/lookup_table.cpp
  profiles/table_spline.cpp
  profiles/table_inverse.cpp
  profiles/gimbal_profile.cpp
  profiles/table_kinematics.cpp
  profiles/gimbal_motion_plan.cpp
  profiles/single_axis_profile.cpp
  profiles/thrust_alignment.cpp
)
