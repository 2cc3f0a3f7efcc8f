// The hub's velocity jump when a prescribed body's velocity jumps (the gimbal in table kinematics:
// a motor crossing a table node while turning, docs/gimbal.md), for a consumer that has the whole
// spacecraft's mass properties about B from elsewhere (gimbalkit_bsk's
// ExactPrescribedMotionStateEffector reads Basilisk's m_SC, centerOfMassSC, inertiaSC). Pure.
//
// The equations of motion integrated across the instant keep only the terms with a delta
// (HubDynamics::velocityJump, docs/dynamics.md "Velocity jumps"):
//     m_sc dv - m_sc [c~] dw = -m_P dr'_PcB                                  (linear momentum)
//     m_sc [c~] dv + [I_sc,B] dw = -m_P r_PcB x dr'_PcB - [I_P,Pc] domega_PB   (about B)
// so dw = [I_sc,C]^-1 (R28 - c x R27) with [I_sc,C] = [I_sc,B] + m_sc [c~][c~], and dv = R27 / m_sc
// + c x dw: the hub's v_BN (B components) and omega_BN_B jump by dv, dw, and the total linear and
// angular momentum are the same on both sides.
//
// A tree of bodies (several bodies, some on others: prescribed_tree_terms.h) sums the right-hand
// sides over its bodies, each from its own terms relative to B on either side (a body whose
// parent's velocity jumps jumps with it through the composition):
//     R27 = -sum m_P dr'_PcB,   R28 = -sum (m_P r_PcB x dr'_PcB + [I_P,Pc] domega_PB).
// Positions do not jump, so the mass properties are those of both sides, and the jumps of
// several such trees at one instant add up.
#pragma once

#include <vector>

#include "dynamics/prescribed_effector_terms.h"
#include "math/attitude.h"

namespace gimbalkit {

struct HubVelocityJump {
  Vec3 dv_BN_B{Vec3::Zero()};      //!< [m/s] jump of v_BN, B components
  Vec3 dOmega_BN_B{Vec3::Zero()};  //!< [rad/s] jump of omega_BN_B
};

//! before / after: the body's terms on either side of the instant (same configuration);
//! mBody its mass; mSc, c_B, ISc_B the spacecraft's mass, centre of mass relative to B and
//! inertia about B there (B components). Throws std::invalid_argument if mSc <= 0 or the
//! inertia about C is singular.
HubVelocityJump hubVelocityJump(const PrescribedEffectorTerms& before,
                                const PrescribedEffectorTerms& after, double mBody, double mSc,
                                const Vec3& c_B, const Mat3& ISc_B);

//! A tree's: before[i], after[i] body i's terms on either side (their masses mEff).
HubVelocityJump hubVelocityJump(const std::vector<PrescribedEffectorTerms>& before,
                                const std::vector<PrescribedEffectorTerms>& after, double mSc,
                                const Vec3& c_B, const Mat3& ISc_B);

}  // namespace gimbalkit
