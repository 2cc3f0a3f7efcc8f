// StepMotion on a gimbal motion profile (both motors, table kinematics, absolute local time) as
// gimbalkit_bsk's exact effector evaluates it at Basilisk's stage times, and the pure helpers the
// effector uses with it: the hub's velocity jump at a node crossing and the motor torques.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynamics/joint_torques.h"
#include "dynamics/prescribed_effector_terms.h"
#include "dynamics/velocity_jump.h"
#include "gimbal_test_util.h"
#include "modules/profile_stage_motion.h"
#include "modules/stepper_motor.h"
#include "profiles/gimbal_motion_plan.h"

namespace gimbalkit {
namespace {

using test::kDeg;

constexpr double kTolClosedForm = 1e-12;
constexpr double kTolMomentum = 1e-13;  // relative to the momentum jump of the platform

std::shared_ptr<const LookupTable> table() {
  static const auto t = std::make_shared<const LookupTable>(test::defaultTable());
  return t;
}

// Both motors at once from off-node angles: 0.5-degree steps of 1 s (motor 1 crosses the node at
// 4 deg in its 4th step, motor 2 the node at 2 deg in its 4th), window [0, 6] s.
GimbalMotionProfileMsgPayload crossingProfile() {
  GimbalMotionProfileMsgPayload p;
  p.validFrom = 0;
  p.validUntil = test::ns(6.0);
  p.kinematics = static_cast<int>(GimbalKinematics::kTable);
  p.tableFingerprint = tableFingerprint(*table());
  p.motor1 = toProfilePayload(test::motion(0.0, 1.0, 2.3 * kDeg, 0.5 * kDeg, 5));
  p.motor2 = toProfilePayload(test::motion(0.0, 1.0, 3.65 * kDeg, -0.5 * kDeg, 5));
  return p;
}

StepMotion crossingMotion() {
  StepMotion m;
  m.setGimbalProfile(crossingProfile(), table(), tableFingerprint(*table()), "in");
  return m;
}

TEST(StepMotionGimbal, NodeCrossingsAreVelocityJumpsAndBreakpoints) {
  const StepMotion m = crossingMotion();
  ASSERT_EQ(m.velocityJumps().size(), 2u);
  for (double c : m.velocityJumps()) {
    EXPECT_GT(c, 3.0);  // both in the 4th step, inside it
    EXPECT_LT(c, 4.0);
    std::vector<double> jumps;
    m.jumps(c - 0.01, c + 0.01, jumps);
    ASSERT_EQ(jumps.size(), 1u);
    EXPECT_EQ(jumps[0], c);
  }
  std::vector<double> all;
  m.jumps(0.0, 6.0, all);  // 0.5, 1, ..., 5 s (the start 0 is an end point) and the crossings
  EXPECT_EQ(all.size(), 2u * 5u + 2u);
}

TEST(StepMotionGimbal, AStageAnUlpOffACrossingTakesTheCrossingsOwnLimits) {
  const StepMotion m = crossingMotion();
  const double c = m.velocityJumps().front();
  const GimbalMotionPlan& plan = *m.plan();
  const Vec3 left = plan.at(c, Limit::kLeft).rotation.omega_PM_P;
  const Vec3 right = plan.at(c, Limit::kRight).rotation.omega_PM_P;
  ASSERT_GT((right - left).norm(), 1e-6 * right.norm());  // the velocity jumps there
  for (double tau : {std::nextafter(c, 0.0), c, std::nextafter(c, 10.0)}) {
    EXPECT_EQ(m.velocityJumpAt(tau), std::optional<double>(c));
    // Closing a sub-step at c: the left limit; starting one there: the right limit.
    EXPECT_EQ(m.at(tau, c - 0.003, "t").omega_PM_P, left);
    EXPECT_EQ(m.at(tau, tau, "t").omega_PM_P, right);
  }
  EXPECT_FALSE(m.velocityJumpAt(c + 1e-6).has_value());
  // Joint columns and rates: omega = J1 thetaDot1 + J2 thetaDot2.
  const PrescribedState s = m.at(c + 0.1, c, "t");
  const Vec3 w = s.jointAxis1_P * s.jointRate1 + s.jointAxis2_P * s.jointRate2;
  EXPECT_LE((w - s.omega_PM_P).norm(), kTolClosedForm * s.omega_PM_P.norm());
}

TEST(StepMotionGimbal, RefusesAnotherTableAStageOutsideTheWindowAndABadModel) {
  StepMotion m;
  const auto other = std::make_shared<const LookupTable>(test::randomSmoothTable(3));
  try {
    m.setGimbalProfile(crossingProfile(), other, tableFingerprint(*other), "eff.in");
    FAIL() << "another table was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("eff.in: the profiler's table (fingerprint " +
                        std::to_string(tableFingerprint(*table()))),
              std::string::npos)
        << what;
    EXPECT_NE(what.find(std::to_string(tableFingerprint(*other))), std::string::npos) << what;
  }
  GimbalMotionProfileMsgPayload bad = crossingProfile();
  bad.kinematics = 2;
  EXPECT_THROW(m.setGimbalProfile(bad, table(), tableFingerprint(*table()), "in"),
               std::invalid_argument);
  const StepMotion ok = crossingMotion();
  EXPECT_THROW(ok.at(6.01, 6.0, "eff"), std::runtime_error);
  EXPECT_NO_THROW(ok.at(6.0 + 1e-11, 6.0, "eff"));
}

// The impulse keeps the total linear and angular momentum (about B) of hub + platform.
TEST(HubVelocityJump, ConservesLinearAndAngularMomentum) {
  const StepMotion m = crossingMotion();
  const double c = m.velocityJumps().back();
  PrescribedBodyConfig body;
  body.mass = 50.0;
  body.IPntPc_P << 10.0, 0.5, 0.2, 0.5, 9.0, -0.3, 0.2, -0.3, 5.0;
  body.r_PcP_P = Vec3(0.05, 0.1, 0.3);
  body.r_MB_B = Vec3(0.3, -0.4, -1.0);
  const Mat3 dcm_BM = mrpToDcm(Vec3(0.2, 0.1, -0.3)).transpose();
  const PrescribedEffectorTerms before = prescribedEffectorTerms(body, dcm_BM, m.at(c, 0.0, "t"));
  const PrescribedEffectorTerms after = prescribedEffectorTerms(body, dcm_BM, m.at(c, c, "t"));
  // Spacecraft: a hub of 800 kg with its centre of mass off B, plus the platform.
  const double mHub = 800.0;
  const Vec3 r_BcB(0.05, -0.02, 0.1);
  Mat3 IHub;
  IHub << 900.0, 10.0, -5.0, 10.0, 800.0, 3.0, -5.0, 3.0, 600.0;
  const double mSc = mHub + body.mass;
  const Vec3 c_B = (mHub * r_BcB + body.mass * after.r_PcB_B) / mSc;
  const Mat3 ISc_B = IHub - mHub * tilde(r_BcB) * tilde(r_BcB) + after.IEffPntB_B;
  const HubVelocityJump j = hubVelocityJump(before, after, body.mass, mSc, c_B, ISc_B);
  const Vec3 dRPrime = after.rPrime_PcB_B - before.rPrime_PcB_B;
  const Vec3 dOmega = after.omega_PB_B - before.omega_PB_B;
  ASSERT_GT(dOmega.norm(), 0.0);
  const double scale = body.mass * dRPrime.norm() + (after.IPntPc_B * dOmega).norm();
  const Vec3 dP = mSc * (j.dv_BN_B + j.dOmega_BN_B.cross(c_B)) + body.mass * dRPrime;
  const Vec3 dH = ISc_B * j.dOmega_BN_B + mSc * c_B.cross(j.dv_BN_B) +
                  body.mass * after.r_PcB_B.cross(dRPrime) + after.IPntPc_B * dOmega;
  EXPECT_LE(dP.norm(), kTolMomentum * scale);
  EXPECT_LE(dH.norm(), kTolMomentum * scale);
  EXPECT_THROW(hubVelocityJump(before, after, body.mass, 0.0, c_B, ISc_B), std::invalid_argument);
}

TEST(JointTorques, TorqueAboutThePivotAndPower) {
  PrescribedState p;
  p.jointAxis1_P = Vec3(0.0, 0.0, 1.0);
  p.jointAxis2_P = Vec3(0.0, 0.6, 0.8);
  p.jointRate1 = 0.3;
  p.jointRate2 = -0.2;
  p.omega_PM_P = p.jointAxis1_P * p.jointRate1 + p.jointAxis2_P * p.jointRate2;
  const Mat3 dcm_BP = mrpToDcm(Vec3(0.1, -0.2, 0.3)).transpose();
  const Vec3 r_PB(0.3, -0.4, -1.0), force(1.0, 2.0, -3.0), torque(0.5, -0.1, 0.2);
  const JointTorques t = jointTorques(p, dcm_BP, r_PB, force, torque);
  // The platform's torque about P: minus the hub's about B, moved from B to P with the force on
  // the platform (-force).
  const Vec3 L_B = -torque - r_PB.cross(-force);
  EXPECT_LE((dcm_BP * t.mountTorquePntP_P - L_B).norm(), kTolClosedForm * L_B.norm());
  EXPECT_NEAR(t.motor1Torque, p.jointAxis1_P.dot(t.mountTorquePntP_P), kTolClosedForm);
  EXPECT_NEAR(t.motorPower, t.jointPower, kTolClosedForm * std::abs(t.jointPower));
}

}  // namespace
}  // namespace gimbalkit
