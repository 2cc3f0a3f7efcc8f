// How ExactPrescribedMotionStateEffector and svIntegratorSplitRK4 talk: through a property of the
// spacecraft's DynParamManager (Basilisk's own channel between a spacecraft's parts), not through
// C++ types, so the two SWIG modules need no shared RTTI or registry.
//
// Each effector creates one property named kJumpPropertyPrefix + <unique id>, an n x 1 matrix:
//   row 0         [s] the start of the (sub)step being integrated: the effector writes the step
//                 start in modifyStates (and when it is linked); the splitting integrator
//                 overwrites it before each sub-step. The effector takes the right limit at a
//                 stage on that instant and the left limit elsewhere.
//   rows 1..n-1   [s] the jump instants of the motion cached for the current step (ascending),
//                 the exact doubles the motion jumps at.
#pragma once

namespace gkbsk {

constexpr const char* kJumpPropertyPrefix = "gimbalkit.accelerationJumps.";

}  // namespace gkbsk
