# GoogleTest files of the dynamics component (paths relative to tests/cpp/). The pure core's
# suite links only gk_dynamics; the module's suite needs the whole stack.
gimbalkit_add_test_suite(gk_test_dynamics LIBS gk_dynamics SOURCES
  dynamics/test_rk4.cpp
  dynamics/test_prescribed_motion.cpp
  dynamics/test_hub_equations.cpp
  dynamics/test_hub_integration.cpp
  dynamics/test_prescribed_effector.cpp
  dynamics/test_prescribed_tree_terms.cpp
  dynamics/test_hub_tree.cpp
  dynamics/test_velocity_jumps.cpp
  dynamics/test_rest_reuse.cpp
  dynamics/test_carried_motion.cpp
  dynamics/test_free_space_balance.cpp
)
gimbalkit_add_test_suite(gk_test_hub_dynamics_module LIBS gk_modules SOURCES
  dynamics/test_hub_dynamics_module.cpp
  dynamics/test_gimbal_coupling.cpp
)
