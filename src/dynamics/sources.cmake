# Sources of src/dynamics (paths relative to src/).
set(GK_DYNAMICS_SOURCES
  dynamics/prescribed_motion.cpp
  dynamics/hub_dynamics.cpp
  dynamics/hub_outputs.cpp
  dynamics/hub_step.cpp
  dynamics/prescribed_effector_terms.cpp
  dynamics/prescribed_tree_terms.cpp
  dynamics/velocity_jump.cpp
  dynamics/joint_torques.cpp
)
