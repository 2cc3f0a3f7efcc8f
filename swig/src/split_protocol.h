// How ExactPrescribedMotionStateEffector and svIntegratorSplitRK4 talk: through properties of the
// spacecraft's DynParamManager (Basilisk's own channel between a spacecraft's parts), not through
// C++ types, so the two SWIG modules need no shared RTTI or registry.
//
// Acceleration jumps. Each effector creates one property named kJumpPropertyPrefix + <unique id>,
// an n x 1 matrix:
//   row 0         [s] the start of the (sub)step being integrated: the effector writes the step
//                 start in modifyStates (and when it is linked); the splitting integrator
//                 overwrites it before each sub-step. The effector takes the right limit at a
//                 stage on that instant and the left limit elsewhere.
//   rows 1..n-1   [s] the jump instants of the motion cached for the current step (ascending),
//                 the exact doubles the motion jumps at.
//
// Velocity jumps (the hub's impulse). Where the prescribed velocity itself jumps (the gimbal in
// table kinematics, a motor crossing a table node while turning) the effector also creates a
// property named
//   kVelocityJumpPropertyPrefix + <unique id> + "|" + <hub velocity state> + "|" + <hub omega
//   state> + "|" + <hub sigma state>
// (the names of the spacecraft's hub states it was given, so that the integrator finds the states
// to change by name), an n x kVelocityJumpColumns matrix, one row per velocity-jump instant of the
// motion cached for the current step:
//   col 0         [s] the instant (the double also listed among the acceleration jumps)
//   col 1         1 when cols 2..7 hold the jump, computed by the effector at the stage that closes
//                 a (sub)step at that instant (left limit, the spacecraft's mass properties of that
//                 stage), else 0
//   cols 2..4     [m/s] dv_BN_B, the jump of the hub's v_BN in B components
//   cols 5..7     [rad/s] dOmega_BN_B
// After a sub-step ending at such an instant the splitting integrator adds [NB] dv_BN_B to the
// hub's velocity state and dOmega_BN_B to its omega state, and sets col 1 back to 0.
#pragma once

namespace gkbsk {

constexpr const char* kJumpPropertyPrefix = "gimbalkit.accelerationJumps.";
constexpr const char* kVelocityJumpPropertyPrefix = "gimbalkit.velocityJumps.";
constexpr char kVelocityJumpNameSeparator = '|';
constexpr int kVelocityJumpColumns = 8;

}  // namespace gkbsk
