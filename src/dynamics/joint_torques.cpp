#include "dynamics/joint_torques.h"

#include <Eigen/Geometry>

namespace gimbalkit {

JointTorques jointTorques(const PrescribedState& p, const Mat3& dcm_BP, const Vec3& r_PB_B,
                          const Vec3& mountForce_B, const Vec3& mountTorque_B) {
  JointTorques out;
  const Vec3 L_B = -mountTorque_B + r_PB_B.cross(mountForce_B);
  out.mountTorquePntP_P = dcm_BP.transpose() * L_B;
  out.motor1Torque = p.jointAxis1_P.dot(out.mountTorquePntP_P);
  out.motor2Torque = p.jointAxis2_P.dot(out.mountTorquePntP_P);
  out.motorPower = out.motor1Torque * p.jointRate1 + out.motor2Torque * p.jointRate2;
  out.jointPower = out.mountTorquePntP_P.dot(p.omega_PM_P);
  return out;
}

}  // namespace gimbalkit
