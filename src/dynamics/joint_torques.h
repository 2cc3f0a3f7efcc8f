// The gimbal motors' torques from the mount's reaction on the hub, for a consumer that has the
// reaction about B (gimbalkit_bsk's ExactPrescribedMotionStateEffector, whose reaction comes from
// prescribedEffectorMountReaction). Pure.
//
// The mount's force on the platform is -mountForce_B; its torque on the platform about Pc is
// L_Pc = -mountTorque_B - r_PcB x F_P (mountTorque_B = -(L_Pc + r_PcB x F_P)), so about the pivot
// P (r_PB = r_PcB - r_PcP):
//     L_P = L_Pc + r_PcP x F_P = -mountTorque_B + r_PB x mountForce_B     (B components),
// mountTorquePntP_P = [PB] L_P, and with omega_PM_P = jointAxis1_P jointRate1 + jointAxis2_P
// jointRate2 (the gimbal plan's Jacobian columns J_i and motor rates) the motor torques are
// tau_i = J_i . L_P (issue 14), motorPower = tau1 thetaDot1 + tau2 thetaDot2 and jointPower =
// L_P . omega_PM_P (equal to motorPower by construction; docs/gimbal.md, "Motor torques").
#pragma once

#include "dynamics/prescribed_motion.h"
#include "math/attitude.h"

namespace gimbalkit {

struct JointTorques {
  Vec3 mountTorquePntP_P{Vec3::Zero()};  //!< [N m] mount's torque on the platform about P, P
  double motor1Torque{0.0};              //!< [N m] J1 . mountTorquePntP_P
  double motor2Torque{0.0};              //!< [N m] J2 . mountTorquePntP_P
  double motorPower{0.0};                //!< [W] motor1Torque jointRate1 + motor2Torque jointRate2
  double jointPower{0.0};                //!< [W] mountTorquePntP_P . omega_PM_P
};

//! p: the prescribed state (its joint columns and rates, omega_PM_P); dcm_BP and r_PB_B = r_PcB_B
//! - r_PcP_B of that state; mountForce_B, mountTorque_B: the mount's reaction on the hub (about B).
JointTorques jointTorques(const PrescribedState& p, const Mat3& dcm_BP, const Vec3& r_PB_B,
                          const Vec3& mountForce_B, const Vec3& mountTorque_B);

}  // namespace gimbalkit
