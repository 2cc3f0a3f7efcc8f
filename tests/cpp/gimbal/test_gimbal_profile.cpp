#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "gimbal_test_util.h"
#include "profiles/gimbal_profile.h"

namespace gimbalkit {
namespace {

using namespace test;  // kDeg, maxAbs, motion, ns, rest, stepsInsideCells

constexpr double kTolClosedForm = 1e-15;
constexpr double kTolEquivalence = 1e-14;  // ERRATA item 5: step profile vs table slerp at theta(t)
constexpr double kTolContinuity = 1e-15;   // attitude across a step boundary
constexpr double kFdStep = 1e-6;           // [s] central-difference step
constexpr double kTolFdOmega = 1e-9;       // [rad/s] omega vs central differences of the DCM
constexpr double kTolFdOmegaPrime = 1e-8;  // [rad/s^2] omegaPrime vs central differences of omega
constexpr double kTolFdAngleRates = 1e-9;  // [rad/s] tipDot/tiltDot vs central differences

// evaluateGimbal at a test time in seconds.
GimbalState gimbalAt(const LookupTable& t, const StepperMotion& m1, const StepperMotion& m2,
                     double time, Limit limit = Limit::kRight) {
  return evaluateGimbal(t, m1, m2, ns(time), limit);
}

// omega_FM_F from central differences: d[FM]/dt = -[omega~][FM].
Vec3 fdOmega(const LookupTable& t, const StepperMotion& m1, const StepperMotion& m2, double time) {
  const Mat3 cp = gimbalAt(t, m1, m2, time + kFdStep).rotation.dcm_PM;
  const Mat3 cm = gimbalAt(t, m1, m2, time - kFdStep).rotation.dcm_PM;
  const Mat3 c = gimbalAt(t, m1, m2, time).rotation.dcm_PM;
  const Mat3 w = -(cp - cm) / (2.0 * kFdStep) * c.transpose();
  return vee(Mat3(0.5 * (w - w.transpose())));
}

TEST(GimbalProfile, StepInsideACellEqualsTableSlerpAtTheta) {
  const LookupTable& t = test::defaultTable();
  // Four steps that start on nodes and divide the 2 deg cell (ERRATA item 5); the last case
  // moves motor 2 while motor 1 rests off the grid (two-stage interpolation, still a geodesic in
  // u2).
  for (const NamedMotions& c : stepsInsideCells(4, 1.0)) {
    SCOPED_TRACE(c.name);
    const StepperMotion& mv = c.m1.stepsRemaining ? c.m1 : c.m2;
    const double start = 1e-9 * static_cast<double>(mv.stepStartTime);
    const double end = 1e-9 * static_cast<double>(motionEndTime(mv));
    for (int k = 0; k <= 80; ++k) {
      const double time = start + k * (end - start) / 80.0;
      const GimbalState g = gimbalAt(t, c.m1, c.m2, time);
      const Mat3 want = t.dcm(g.theta1, g.theta2);
      EXPECT_LE(maxAbs(g.rotation.dcm_PM - want), kTolEquivalence) << time;
      EXPECT_LE((g.rotation.sigma_PM - dcmToMrp(want)).norm(), kTolEquivalence) << time;
    }
  }
}

TEST(GimbalProfile, RatesMatchNumericalDerivatives) {
  const LookupTable& t = test::defaultTable();
  // A step that crosses a cell boundary (0.75 deg steps on the 2 deg grid), motor 2 off-grid.
  const StepperMotion m1 = motion(2.0, 1.3, 1.0 * kDeg, 0.75 * kDeg, 5);
  const StepperMotion m2 = rest(33.3 * kDeg);
  for (double time : {2.1, 2.4, 3.0, 3.7, 5.05, 7.9}) {
    const GimbalState g = gimbalAt(t, m1, m2, time);
    EXPECT_EQ(g.movingMotor, 1);
    EXPECT_LE((g.rotation.omega_PM_P - fdOmega(t, m1, m2, time)).norm(), kTolFdOmega) << time;
    const Vec3 wp = gimbalAt(t, m1, m2, time + kFdStep).rotation.omega_PM_P;
    const Vec3 wm = gimbalAt(t, m1, m2, time - kFdStep).rotation.omega_PM_P;
    EXPECT_LE((g.rotation.omegaPrime_PM_P - (wp - wm) / (2.0 * kFdStep)).norm(), kTolFdOmegaPrime)
        << time;
    const GimbalState gp = gimbalAt(t, m1, m2, time + kFdStep);
    const GimbalState gm = gimbalAt(t, m1, m2, time - kFdStep);
    EXPECT_NEAR(g.tipDot, (gp.tip - gm.tip) / (2.0 * kFdStep), kTolFdAngleRates) << time;
    EXPECT_NEAR(g.tiltDot, (gp.tilt - gm.tilt) / (2.0 * kFdStep), kTolFdAngleRates) << time;
    EXPECT_GT(g.rotation.omega_PM_P.norm(), 0.0);
  }
}

TEST(GimbalProfile, AngleRatesInEverySequence) {
  const int seqs[6][2] = {{1, 2}, {1, 3}, {2, 1}, {2, 3}, {3, 1}, {3, 2}};
  for (const auto& s : seqs) {
    SCOPED_TRACE(std::to_string(s[0]) + "-" + std::to_string(s[1]));
    const LookupTable t = test::randomSmoothTable(11, s[0], s[1]);
    const double a0 = t.motor1Nodes()[1], b0 = t.motor2Nodes()[2];
    for (int motor = 1; motor <= 2; ++motor) {
      const StepperMotion mv = motion(0.0, 2.0, motor == 1 ? a0 : b0, 0.9 * kDeg, 3);
      const StepperMotion m1 = motor == 1 ? mv : rest(a0 + 0.3 * kDeg);
      const StepperMotion m2 = motor == 2 ? mv : rest(b0 + 0.4 * kDeg);
      for (double time : {0.3, 1.7, 3.2, 5.9}) {
        const GimbalState g = gimbalAt(t, m1, m2, time);
        const GimbalState gp = gimbalAt(t, m1, m2, time + kFdStep);
        const GimbalState gm = gimbalAt(t, m1, m2, time - kFdStep);
        EXPECT_NEAR(g.tipDot, (gp.tip - gm.tip) / (2.0 * kFdStep), kTolFdAngleRates) << time;
        EXPECT_NEAR(g.tiltDot, (gp.tilt - gm.tilt) / (2.0 * kFdStep), kTolFdAngleRates) << time;
        EXPECT_LE((g.rotation.omega_PM_P - fdOmega(t, m1, m2, time)).norm(), kTolFdOmega) << time;
      }
    }
  }
}

TEST(GimbalProfile, EulerRatesReduceToTheTwoAxisKinematics) {
  // Exact two-axis attitude: omega = tiltDot e_j + C_j(tilt) tipDot e_i.
  const int seqs[6][2] = {{1, 2}, {1, 3}, {2, 1}, {2, 3}, {3, 1}, {3, 2}};
  for (const auto& s : seqs) {
    const double tip = 0.3, tilt = -0.45, tipDot = 0.02, tiltDot = -0.07;
    const Vec3 w =
        tiltDot * Vec3::Unit(s[1] - 1) + singleAxisDcm(s[1], tilt) * Vec3::Unit(s[0] - 1) * tipDot;
    const Vec2 r = euler2Rates(s[0], s[1], euler2ToDcm(s[0], s[1], tip, tilt), w);
    EXPECT_NEAR(r(0), tipDot, kTolClosedForm) << s[0] << "-" << s[1];
    EXPECT_NEAR(r(1), tiltDot, kTolClosedForm) << s[0] << "-" << s[1];
  }
  // (1-2): tipDot = w1 cos(tilt) + w3 sin(tilt), tiltDot = w2.
  const Vec3 w(0.3, -0.2, 0.7);
  const double tilt = 0.4;
  const Vec2 r = euler2Rates(1, 2, euler2ToDcm(1, 2, -0.2, tilt), w);
  EXPECT_NEAR(r(0), w(0) * std::cos(tilt) + w(2) * std::sin(tilt), kTolClosedForm);
  EXPECT_NEAR(r(1), w(1), kTolClosedForm);
  EXPECT_THROW(euler2Rates(2, 2, Mat3::Identity(), w), std::invalid_argument);
}

TEST(GimbalProfile, ContinuousAcrossStepBoundaries) {
  const LookupTable& t = test::defaultTable();
  const StepperMotion m1 = motion(0.0, 1.0, 0.0, 0.5 * kDeg, 6);
  const StepperMotion m2 = motion(6.0, 1.0, 0.0, -0.5 * kDeg, 0);
  for (int k = 1; k <= 6; ++k) {
    const double tb = k * 1.0;
    const GimbalState l = gimbalAt(t, m1, m2, tb, Limit::kLeft);
    const GimbalState r = gimbalAt(t, m1, m2, tb, Limit::kRight);
    EXPECT_LE(maxAbs(l.rotation.dcm_PM - r.rotation.dcm_PM), kTolContinuity) << tb;
    EXPECT_EQ(l.rotation.omega_PM_P.norm(), 0.0);
    EXPECT_EQ(r.rotation.omega_PM_P.norm(), 0.0);
    if (k < 6) {  // -a e_k before, +a e_(k+1) after
      EXPECT_LT(l.rotation.omegaPrime_PM_P.dot(r.rotation.omegaPrime_PM_P), 0.0) << tb;
    } else {  // the last step ends at rest
      EXPECT_EQ(r.rotation.omegaPrime_PM_P.norm(), 0.0);
      EXPECT_GT(l.rotation.omegaPrime_PM_P.norm(), 0.0);
    }
    EXPECT_EQ(l.theta1, r.theta1);
    // At the end of a step the attitude is the table's at the new angle.
    EXPECT_LE(maxAbs(l.rotation.dcm_PM - t.dcm(k * 0.5 * kDeg, 0.0)), kTolContinuity);
  }
  // Rest after the last step: exactly the table.
  const GimbalState end = gimbalAt(t, m1, m2, 10.0);
  EXPECT_EQ(maxAbs(end.rotation.dcm_PM - t.dcm(3 * kDeg, 0.0)), 0.0);
  EXPECT_EQ(end.rotation.omegaPrime_PM_P.norm(), 0.0);
  EXPECT_EQ(end.movingMotor, 0);
}

TEST(GimbalProfile, MotionPhaseAndPendingSteps) {
  // One step in progress then 3 pending backward steps.
  const StepperMotion m = motion(10.0, 2.0, 1.0, 0.01, 1, -3);
  EXPECT_EQ(describedSteps(m), 4);
  EXPECT_DOUBLE_EQ(describedStep(m, 3).thetaEnd, 1.0 + 0.01 - 0.03);
  MotionPhase p = motionPhaseAt(m, ns(9.0));
  EXPECT_FALSE(p.moving);
  EXPECT_EQ(p.theta, 1.0);
  p = motionPhaseAt(m, ns(13.0));
  EXPECT_TRUE(p.moving);
  EXPECT_EQ(p.step.index, 1);
  EXPECT_DOUBLE_EQ(p.step.thetaStart, 1.01);
  EXPECT_DOUBLE_EQ(p.step.thetaEnd, 1.0);
  EXPECT_EQ(p.tau, ns(1.0));
  p = motionPhaseAt(m, ns(12.0), Limit::kLeft);
  EXPECT_EQ(p.step.index, 0);
  EXPECT_EQ(p.tau, ns(2.0));
  p = motionPhaseAt(m, ns(12.0), Limit::kRight);
  EXPECT_EQ(p.step.index, 1);
  EXPECT_EQ(p.tau, 0u);
  // One ns either side of a boundary is inside the step there, whatever the limit.
  p = motionPhaseAt(m, ns(12.0) - 1, Limit::kRight);
  EXPECT_EQ(p.step.index, 0);
  EXPECT_EQ(p.tau, ns(2.0) - 1);
  p = motionPhaseAt(m, ns(12.0) + 1, Limit::kLeft);
  EXPECT_EQ(p.step.index, 1);
  p = motionPhaseAt(m, ns(18.0), Limit::kRight);
  EXPECT_FALSE(p.moving);
  EXPECT_DOUBLE_EQ(p.theta, 0.98);
  p = motionPhaseAt(m, ns(18.0), Limit::kLeft);
  EXPECT_TRUE(p.moving);
  EXPECT_EQ(p.step.index, 3);
  const StepperMotion noSize = motion(0, 1, 0, 0.0, 1, 2);
  EXPECT_THROW(describedSteps(noSize), std::invalid_argument);
  EXPECT_THROW(describedSteps(motion(0, 0, 0, 0.1, 1)), std::invalid_argument);
  EXPECT_THROW(describedSteps(motion(0, 1, std::nan(""), 0.1, 1)), std::invalid_argument);
  EXPECT_THROW(describedStep(m, 4), std::invalid_argument);
}

TEST(GimbalProfile, SimultaneousMotionIsRejected) {
  const LookupTable& t = test::defaultTable();
  const StepperMotion m1 = motion(0.0, 1.0, 0.0, 0.5 * kDeg, 4);
  const StepperMotion overlapping = motion(3.5, 1.0, 0.0, 0.5 * kDeg, 2);
  const StepperMotion after = motion(4.0, 1.0, 0.0, 0.5 * kDeg, 2);
  try {
    gimbalAt(t, m1, overlapping, 0.5);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sequential actuation only"), std::string::npos);
  }
  EXPECT_THROW(gimbalStepsInWindow(t, m1, overlapping, 0.0, 1.0), std::invalid_argument);
  EXPECT_NO_THROW(gimbalAt(t, m1, after, 4.0));
  const GimbalState g = gimbalAt(t, m1, after, 4.5);
  EXPECT_EQ(g.movingMotor, 2);
  EXPECT_DOUBLE_EQ(g.theta1, 2.0 * kDeg);
}

TEST(GimbalProfile, StepsInWindow) {
  const LookupTable& t = test::defaultTable();
  const StepperMotion m1 = motion(0.0, 1.0, 0.0, 0.5 * kDeg, 3);
  const StepperMotion m2 = motion(4.0, 1.0, 0.0, 0.5 * kDeg, 3);
  EXPECT_EQ(stepsMeeting(m1, ns(0.5), ns(1.5)).count(), 2);
  // Closed window: the steps ending at 1 and starting at 2 too.
  EXPECT_EQ(stepsMeeting(m1, ns(1.0), ns(2.0)).count(), 3);
  EXPECT_EQ(stepsMeeting(m1, ns(1.0) + 1, ns(2.0) - 1).count(), 1);
  EXPECT_EQ(stepsMeeting(m1, ns(3.5), ns(9.0)).count(), 0);
  EXPECT_EQ(stepsMeeting(m1, ns(3.0), ns(9.0)).count(), 1);
  const std::vector<GimbalStep> s = gimbalStepsInWindow(t, m1, m2, ns(2.5), ns(5.5));
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].motor, 1);
  EXPECT_EQ(s[0].step.index, 2);
  EXPECT_EQ(s[1].motor, 2);
  EXPECT_EQ(s[1].step.index, 0);
  EXPECT_EQ(s[1].step.t0, ns(4.0));
  EXPECT_EQ(s[2].step.tf(), ns(6.0));
  EXPECT_EQ(s[2].segment.t0, 0.0);  // local time of the step
  EXPECT_EQ(s[2].segment.tf, 1.0);
  // Motor 2 steps from where motor 1 stopped (1.5 deg), the segments chain end to start.
  const Mat3 end0 =
      principalRotationToDcm(s[0].segment.axis_P, s[0].segment.phiRef) * s[0].segment.dcm_P0M;
  EXPECT_LE(maxAbs(end0 - s[1].segment.dcm_P0M), kTolContinuity);
  EXPECT_EQ(maxAbs(s[1].segment.dcm_P0M - t.dcm(1.5 * kDeg, 0.0)), 0.0);
}

TEST(GimbalProfile, LimitViolations) {
  const LookupTable& t = test::defaultTable();
  const double step = 0.5 * kDeg;
  const StepperMotion m1 = motion(0.0, 1.0, 0.0, step, 256);
  const StepperMotion m2 = motion(256.0, 1.0, 0.0, step, 256);
  TipTiltLimits paper;  // the paper's pointing range
  paper.tipMin = -25 * kDeg;
  paper.tipMax = 25 * kDeg;
  paper.tiltMin = -30 * kDeg;
  paper.tiltMax = 30 * kDeg;
  EXPECT_FALSE(findLimitViolation(t, m1, m2, paper).has_value());
  TipTiltLimits tight = paper;
  tight.tiltMax = 20 * kDeg;
  const auto v = findLimitViolation(t, m1, m2, tight);
  ASSERT_TRUE(v.has_value());
  EXPECT_NE(v->find("of motor 1"), std::string::npos) << *v;
  EXPECT_NE(v->find("tilt [-30, 20] deg"), std::string::npos) << *v;  // as the user wrote them
  EXPECT_NE(v->find("leaves the limits"), std::string::npos) << *v;
  // Leaving the table's motor range.
  const auto out = findLimitViolation(t, motion(0.0, 1.0, 127 * kDeg, step, 3), rest(0.0), paper);
  ASSERT_TRUE(out.has_value());
  EXPECT_NE(out->find("leave the table's range"), std::string::npos) << *out;
  TipTiltLimits bad;
  bad.tipMin = 1.0;
  bad.tipMax = 0.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = TipTiltLimits{};
  bad.tiltMax = std::nan("");
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(GimbalProfile, PaperScenarioEndsWhereTheTableSays) {
  const LookupTable& t = test::defaultTable();
  const double step = 0.5 * kDeg;
  const StepperMotion m1 = motion(0.0, 1.0, 0.0, step, 256);
  const StepperMotion m2 = motion(256.0, 1.0, 0.0, step, 256);
  const GimbalState start = gimbalAt(t, m1, m2, 0.0);
  EXPECT_EQ(start.tip, 25.0 * kDeg);
  const GimbalState mid = gimbalAt(t, m1, m2, 256.0);
  EXPECT_NEAR(mid.tilt, 30.0 * kDeg, 0.5 * kDeg);
  const GimbalState end = gimbalAt(t, m1, m2, 600.0);
  const Vec2 corner = t.tipTilt(128 * kDeg, 128 * kDeg);
  EXPECT_EQ(end.tip, corner(0));
  EXPECT_EQ(end.tilt, corner(1));
  EXPECT_NEAR(end.tip, -25.0 * kDeg, 0.5 * kDeg);
}

}  // namespace
}  // namespace gimbalkit
