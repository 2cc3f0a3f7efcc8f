// The motor-state input: gimbalFromMotorStates (pure) and GimbalProfiler with
// config.motorInput = kState (motor1InMsg/motor2InMsg alone).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/sim_time.h"
#include "gimbal_test_util.h"
#include "modules/gimbal_profiler.h"
#include "modules/stepper_motor.h"
#include "profiles/gimbal_profile.h"

namespace gimbalkit {
namespace {

using namespace test;  // kDeg, maxAbs, motion, ns, rest, stepsInsideCells

constexpr double kTolStateVsProfile = 1e-12;  // kState vs kProfile inside one cell (ERRATA 5)
constexpr double kTolClosedForm = 1e-15;      // the same formula evaluated two ways
constexpr double kFdAngle = 1e-7;             // [rad] central-difference step in a motor angle
constexpr double kTolFdAxis = 1e-8;           // [rad/rad] rate axis vs central differences
// kState vs kProfile on motor 1 steps with motor 2 off the grid (the cell chord; sums of the
// sigma, omega, omegaPrime differences; measured about 2e-10 on the default table).
constexpr double kTolChordLeg = 1e-9;
constexpr uint64_t kSec = 1000000000ULL;

std::shared_ptr<const LookupTable> defaultTablePtr() {
  static const auto table = std::make_shared<const LookupTable>(test::defaultTable());
  return table;
}

Vec3 vec(const double (&a)[3]) { return Vec3(a[0], a[1], a[2]); }

// d[C]/dtheta_k of the table attitude by central differences, as w with dC = -[w~] C dtheta.
Vec3 fdAxis(const LookupTable& t, int motor, double th1, double th2) {
  const double d1 = motor == 1 ? kFdAngle : 0.0, d2 = motor == 2 ? kFdAngle : 0.0;
  const Mat3 cp = t.dcm(th1 + d1, th2 + d2), cm = t.dcm(th1 - d1, th2 - d2);
  const Mat3 w = -(cp - cm) / (2.0 * kFdAngle) * t.dcm(th1, th2).transpose();
  return vee(Mat3(0.5 * (w - w.transpose())));
}

// Rate axis of the cell [lo, hi] of motor `motor` at the other motor's angle, independently.
Vec3 cellAxis(const LookupTable& t, int motor, double lo, double hi, double other) {
  const Mat3 a = motor == 1 ? t.dcm(lo, other) : t.dcm(other, lo);
  const Mat3 b = motor == 1 ? t.dcm(hi, other) : t.dcm(other, hi);
  return dcmToPrv(Mat3(b * a.transpose())) / (hi - lo);
}

GimbalState fromStates(const LookupTable& t, const StepperKinematics& p1,
                       const StepperKinematics& p2) {
  return gimbalFromMotorStates(t, p1.theta, p1.thetaDot, p1.thetaDDot, p2.theta, p2.thetaDot,
                               p2.thetaDDot);
}

TEST(GimbalMotorState, EqualsTheAnalyticStepInsideACell) {
  const LookupTable& t = test::defaultTable();
  // Six steps of 0.5 deg on the 2 deg grid (motor 1 forward across nodes): each lies in one cell
  // (ERRATA item 5). Motor 1 moves with motor 2 on a node (its table curve is a geodesic only
  // then); motor 2 also with motor 1 off the grid.
  std::vector<NamedMotions> cases = stepsInsideCells(6, 0.8);
  cases.push_back({"motor 2 backward, motor 1 off the grid", rest(71.3 * kDeg),
                   motion(0.0, 1.3, 90 * kDeg, -0.5 * kDeg, 6)});
  for (const NamedMotions& c : cases) {
    SCOPED_TRACE(c.name);
    const StepperMotion& mv = c.m1.stepsRemaining ? c.m1 : c.m2;
    int moving = 0;
    const uint64_t start = mv.stepStartTime, end = motionEndTime(mv);
    for (uint64_t k = 0; k <= 240; ++k) {
      const uint64_t time = start + k * (end - start) / 240;
      const GimbalState want = evaluateGimbal(t, c.m1, c.m2, time, Limit::kRight);
      const GimbalState got = fromStates(t, evaluateMotion(c.m1, time), evaluateMotion(c.m2, time));
      EXPECT_LE((got.rotation.sigma_PM - want.rotation.sigma_PM).norm(), kTolStateVsProfile)
          << time;
      EXPECT_LE((got.rotation.omega_PM_P - want.rotation.omega_PM_P).norm(), kTolStateVsProfile)
          << time;
      EXPECT_LE((got.rotation.omegaPrime_PM_P - want.rotation.omegaPrime_PM_P).norm(),
                kTolStateVsProfile)
          << time;
      EXPECT_LE(std::abs(got.tip - want.tip) + std::abs(got.tilt - want.tilt), kTolStateVsProfile);
      EXPECT_LE(std::abs(got.tipDot - want.tipDot) + std::abs(got.tiltDot - want.tiltDot),
                kTolStateVsProfile);
      EXPECT_EQ(got.movingMotor, want.movingMotor) << time;
      if (want.rotation.omega_PM_P.norm() > 0.0) ++moving;
    }
    EXPECT_GT(moving, 200);  // the comparison covered the motion, not only rest
  }
}

TEST(GimbalMotorState, RateAxisIsTheTableDerivativeWhereTheCurveIsAGeodesic) {
  const LookupTable& t = test::defaultTable();
  // Motor 2 at any motor-1 angle; motor 1 with motor 2 on a node.
  for (double th1 : {0.7, 33.1, 100.3}) {
    for (double th2 : {5.3, 64.9, 127.2}) {
      const Vec3 w = tableRateAxis(t, 2, th1 * kDeg, th2 * kDeg, 1);
      EXPECT_LE((w - fdAxis(t, 2, th1 * kDeg, th2 * kDeg)).norm(), kTolFdAxis) << th1 << th2;
    }
    const Vec3 w1 = tableRateAxis(t, 1, th1 * kDeg, 64 * kDeg, -1);
    EXPECT_LE((w1 - fdAxis(t, 1, th1 * kDeg, 64 * kDeg)).norm(), kTolFdAxis) << th1;
  }
}

TEST(GimbalMotorState, MotorOneWithMotorTwoOffTheGridUsesTheCellChord) {
  // The two-stage slerp is not a geodesic in theta1 when theta2 is off a node: the rate axis is
  // the chord of the cell at theta2, close to but not the table's derivative. Worst difference
  // measured over the samples below: 4.4e-9 rad/rad on the default table (2 deg cells,
  // |w| ~ 0.3) and 6.3e-5 on a random table with 2-8 deg cells (printed).
  const auto worstChordError = [](const LookupTable& t, const std::vector<double>& fractions) {
    const std::vector<double>& n1 = t.motor1Nodes();
    const std::vector<double>& n2 = t.motor2Nodes();
    double worst = 0.0;
    for (std::size_t a = 0; a + 1 < n1.size(); a += 3) {
      for (std::size_t b = 0; b + 1 < n2.size(); b += 3) {
        for (double f1 : fractions) {
          for (double f2 : fractions) {
            const double th1 = n1[a] + f1 * (n1[a + 1] - n1[a]);
            const double th2 = n2[b] + f2 * (n2[b + 1] - n2[b]);
            const Vec3 w = tableRateAxis(t, 1, th1, th2, 1);
            EXPECT_LE((w - cellAxis(t, 1, n1[a], n1[a + 1], th2)).norm(), kTolClosedForm);
            worst = std::max(worst, (w - fdAxis(t, 1, th1, th2)).norm());
          }
        }
      }
    }
    return worst;
  };
  const double onDefault = worstChordError(test::defaultTable(), {0.2, 0.5, 0.9});
  EXPECT_LT(onDefault, 1e-8);
  const double onRandom = worstChordError(test::randomSmoothTable(7), {0.2, 0.5, 0.9});
  EXPECT_GT(onRandom, 100.0 * kTolFdAxis);  // really not the derivative
  std::printf("chord vs table derivative [rad/rad]: default table %.3g, random table %.3g\n",
              onDefault, onRandom);
}

TEST(GimbalMotorState, AtANodeTheCellOfTheMotionIsUsed) {
  const LookupTable& t = test::defaultTable();
  const double th2 = 37.7 * kDeg;
  const double a = 4.0 * kDeg;  // [rad/s^2]
  const Vec3 up = cellAxis(t, 1, 20 * kDeg, 22 * kDeg, th2);
  const Vec3 down = cellAxis(t, 1, 18 * kDeg, 20 * kDeg, th2);
  ASSERT_GT((up - down).norm(), 1e-4);  // a visible kink at the node
  struct Case {
    double theta, thetaDot, thetaDDot;
    const Vec3* axis;
  };
  const double node = 20 * kDeg;
  const std::vector<Case> cases{
      {node, 0.01, 0.0, &up},      {node, -0.01, a, &down},         // rate decides
      {node, 0.0, a, &up},         {node, 0.0, -a, &down},          // else acceleration
      {node - 1e-12, 0.0, a, &up}, {node + 1e-12, 0.0, -a, &down},  // snapped to the node
  };
  for (const Case& c : cases) {
    const GimbalState g = gimbalFromMotorStates(t, c.theta, c.thetaDot, c.thetaDDot, th2, 0, 0);
    EXPECT_LE((g.rotation.omega_PM_P - *c.axis * c.thetaDot).norm(), kTolClosedForm) << c.theta;
    EXPECT_LE((g.rotation.omegaPrime_PM_P - *c.axis * c.thetaDDot).norm(), kTolClosedForm);
    EXPECT_EQ(g.movingMotor, 1);
    EXPECT_LE(maxAbs(g.rotation.dcm_PM - t.dcm(c.theta, th2)), 0.0);
  }
  // Motor 2 at its node 64 deg, motor 1 off the grid.
  const GimbalState g2 = gimbalFromMotorStates(t, 13.3 * kDeg, 0, 0, 64 * kDeg, 0, -a);
  EXPECT_LE(
      (g2.rotation.omegaPrime_PM_P + a * cellAxis(t, 2, 62 * kDeg, 64 * kDeg, 13.3 * kDeg)).norm(),
      kTolClosedForm);
  EXPECT_EQ(g2.movingMotor, 2);
}

TEST(GimbalMotorState, RestAndBothAccelerating) {
  const LookupTable& t = test::defaultTable();
  const GimbalState r = gimbalFromMotorStates(t, 64 * kDeg, 0, 0, 0, 0, 0);
  EXPECT_EQ(r.rotation.omega_PM_P.norm(), 0.0);
  EXPECT_EQ(r.rotation.omegaPrime_PM_P.norm(), 0.0);
  EXPECT_EQ(r.tip, t.tipTilt(64 * kDeg, 0)(0));  // the node's value, bit for bit
  EXPECT_EQ(r.movingMotor, 0);
  // Both at rest but accelerating (one starting as the other's stale deceleration is reported):
  // the accelerations add, each along its own motion's cell.
  const double th1 = 9.1 * kDeg, th2 = 50 * kDeg;
  const GimbalState g = gimbalFromMotorStates(t, th1, 0, -0.03, th2, 0, 0.02);
  const Vec3 want = -0.03 * cellAxis(t, 1, 8 * kDeg, 10 * kDeg, th2) +
                    0.02 * cellAxis(t, 2, 50 * kDeg, 52 * kDeg, th1);
  EXPECT_LE((g.rotation.omegaPrime_PM_P - want).norm(), kTolClosedForm);
  EXPECT_EQ(g.rotation.omega_PM_P.norm(), 0.0);
}

TEST(GimbalMotorState, RejectsSimultaneousMotionAndNonFiniteValues) {
  const LookupTable& t = test::defaultTable();
  try {
    gimbalFromMotorStates(t, 0.1, 0.01, 0, 0.2, -0.02, 0);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sequential actuation"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("thetaDot2 = -0.02"), std::string::npos) << e.what();
  }
  const char* names[6] = {"theta1", "thetaDot1", "thetaDDot1", "theta2", "thetaDot2", "thetaDDot2"};
  for (int k = 0; k < 6; ++k) {
    for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
      double v[6] = {0.1, 0.0, 0.0, 0.2, 0.0, 0.0};
      v[k] = bad;
      try {
        gimbalFromMotorStates(t, v[0], v[1], v[2], v[3], v[4], v[5]);
        ADD_FAILURE() << names[k];
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(std::string(names[k]) + " ["), std::string::npos)
            << e.what();
      }
    }
  }
  EXPECT_THROW(tableRateAxis(t, 3, 0.1, 0.1, 1), std::invalid_argument);
  EXPECT_THROW(tableRateAxis(t, 1, 0.1, 0.1, 0), std::invalid_argument);
}

TEST(GimbalMotorState, OutsideTheTableThrowsOrClampsToAHardStop) {
  const LookupTable& t = test::defaultTable();
  const double beyond = 130 * kDeg, edge = 128 * kDeg;
  try {
    gimbalFromMotorStates(t, beyond, 0.01, 0, 3 * kDeg, 0, 0);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("theta1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("outside the table's range"), std::string::npos);
  }
  const GimbalState c = gimbalFromMotorStates(t, beyond, 0.01, 0.02, 3 * kDeg, 0, 0, true);
  EXPECT_LE(maxAbs(c.rotation.dcm_PM - t.dcm(edge, 3 * kDeg)), 0.0);
  EXPECT_EQ(c.rotation.omega_PM_P.norm(), 0.0);  // held at the edge
  // At the edge: moving outward does not move the attitude, moving inward does.
  const GimbalState out = gimbalFromMotorStates(t, 3 * kDeg, 0, 0, edge, 0.01, 0);
  EXPECT_EQ(out.rotation.omega_PM_P.norm(), 0.0);
  const GimbalState in = gimbalFromMotorStates(t, 3 * kDeg, 0, 0, edge, -0.01, 0);
  EXPECT_LE((in.rotation.omega_PM_P + 0.01 * cellAxis(t, 2, 126 * kDeg, edge, 3 * kDeg)).norm(),
            kTolClosedForm);
}

// ---- the module ---------------------------------------------------------------------------

// Two stepper motors driving a kProfile and a kState profiler side by side.
struct PairRig {
  StepperMotor motor1, motor2;
  GimbalProfiler profile, state;
  Message<MotorStepCommandMsgPayload> cmd1, cmd2;

  PairRig() {
    for (StepperMotor* m : {&motor1, &motor2}) {
      m->config.stepAngle = 0.5 * kDeg;
      m->config.stepTime = 1.0;
    }
    motor1.motorStepCommandInMsg.subscribeTo(&cmd1);
    motor2.motorStepCommandInMsg.subscribeTo(&cmd2);
    profile.config.table = defaultTablePtr();
    profile.motor1ProfileInMsg.subscribeTo(&motor1.stepperMotorProfileOutMsg);
    profile.motor2ProfileInMsg.subscribeTo(&motor2.stepperMotorProfileOutMsg);
    state.config.table = defaultTablePtr();
    state.config.motorInput = GimbalProfiler::MotorInput::kState;
    state.motor1InMsg.subscribeTo(&motor1.stepperMotorOutMsg);
    state.motor2InMsg.subscribeTo(&motor2.stepperMotorOutMsg);
  }
  void reset() { test::resetInOrder(0, motor1, motor2, profile, state); }
  void update(uint64_t t) { test::updateInOrder(t, motor1, motor2, profile, state); }
};

TEST(GimbalProfilerMotorState, ResetNamesTheMissingInputOfTheChosenMode) {
  {
    GimbalProfiler p;
    p.ModelTag = "gimbal";
    p.config.table = defaultTablePtr();
    p.config.motorInput = GimbalProfiler::MotorInput::kState;
    Message<StepperMotorMsgPayload> m1;
    p.motor1InMsg.subscribeTo(&m1);
    try {
      p.Reset(0);
      ADD_FAILURE();
    } catch (const std::runtime_error& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find("gimbal.motor2InMsg is not connected"), std::string::npos) << w;
      EXPECT_NE(w.find("config.motorInput = kState"), std::string::npos) << w;
    }
  }
  {
    GimbalProfiler p;
    p.ModelTag = "gimbal";
    p.config.table = defaultTablePtr();
    Message<StepperMotorMsgPayload> m1, m2;
    p.motor1InMsg.subscribeTo(&m1);
    p.motor2InMsg.subscribeTo(&m2);
    try {
      p.Reset(0);  // kProfile (the default) with only the state inputs
      ADD_FAILURE();
    } catch (const std::runtime_error& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find("gimbal.motor1ProfileInMsg is not connected"), std::string::npos) << w;
      EXPECT_NE(w.find("set kState"), std::string::npos) << w;
    }
    p.config.motorInput = static_cast<GimbalProfiler::MotorInput>(7);
    EXPECT_THROW(p.Reset(0), std::invalid_argument);
    p.config.motorInput = GimbalProfiler::MotorInput::kState;
    p.Reset(0);  // the state inputs suffice; not written yet, so nothing is published
    EXPECT_FALSE(p.prescribedRotationOutMsg.isWritten());
    EXPECT_THROW(p.UpdateState(0), std::runtime_error);  // motor1InMsg has not been written
  }
  {
    PairRig rig;
    rig.reset();
    rig.state.config.motorInput = GimbalProfiler::MotorInput::kProfile;
    EXPECT_THROW(rig.update(kSec), std::runtime_error);  // config is read-only after Reset
  }
}

TEST(GimbalProfilerMotorState, MatchesProfileModeDrivenByTheSameMotors) {
  PairRig rig;
  rig.reset();
  ASSERT_TRUE(rig.state.prescribedRotationOutMsg.isWritten());  // our motors write in Reset
  // Motor 1 +5 steps (0 -> 2.5 deg, across the 2 deg node, motor 2 on a node), then motor 2 +5
  // and -3 steps with motor 1 off the grid, then motor 1 back -5 (motor 2 at 1 deg, off the
  // grid: that leg is the known chord difference, compared loosely).
  const uint64_t dt = kSec / 10;
  int compared = 0;
  double worstChord = 0.0;
  for (uint64_t t = 0; t <= 25 * kSec; t += dt) {
    if (t == 0) rig.cmd1.write({5}, 0, t);
    if (t == 6 * kSec) rig.cmd2.write({5}, 0, t);
    if (t == 12 * kSec) rig.cmd2.write({-3}, 0, t);
    if (t == 16 * kSec) rig.cmd1.write({-5}, 0, t);
    rig.update(t);
    const PrescribedRotationMsgPayload& a = rig.profile.prescribedRotationOutMsg.read();
    const PrescribedRotationMsgPayload& b = rig.state.prescribedRotationOutMsg.read();
    const double d = (vec(a.sigma_PM) - vec(b.sigma_PM)).norm() +
                     (vec(a.omega_PM_P) - vec(b.omega_PM_P)).norm() +
                     (vec(a.omegaPrime_PM_P) - vec(b.omegaPrime_PM_P)).norm();
    if (t < 16 * kSec) {
      EXPECT_LE(d, kTolStateVsProfile) << nano2sec(t);
      const GimbalAnglesMsgPayload& ga = rig.profile.gimbalAnglesOutMsg.read();
      const GimbalAnglesMsgPayload& gb = rig.state.gimbalAnglesOutMsg.read();
      EXPECT_LE(std::abs(ga.tip - gb.tip) + std::abs(ga.tiltDot - gb.tiltDot), kTolStateVsProfile);
      ++compared;
    } else {
      worstChord = std::max(worstChord, d);
    }
    EXPECT_EQ(vec(rig.state.prescribedTranslationOutMsg.read().r_PM_M).norm(), 0.0);
  }
  EXPECT_EQ(compared, 160);
  EXPECT_GT(worstChord, 0.0);
  EXPECT_LT(worstChord, kTolChordLeg);
  EXPECT_EQ(rig.state.state().output.theta2, 1.0 * kDeg);
  EXPECT_FALSE(rig.state.prescribedRotationProfileOutMsg.isWritten());  // no analytic motion
}

TEST(GimbalProfilerMotorState, LimitsRejectOrFlagEachExcursion) {
  {
    PairRig rig;
    rig.state.config.limits.tiltMax = 1.0 * kDeg;
    rig.reset();
    rig.cmd1.write({10}, 0, 0);
    try {
      for (uint64_t t = 0; t <= 10 * kSec; t += kSec / 10) {
        rig.motor1.UpdateState(t);
        rig.motor2.UpdateState(t);
        rig.state.UpdateState(t);
      }
      ADD_FAILURE();
    } catch (const std::invalid_argument& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find("the motor state is rejected"), std::string::npos) << w;
      EXPECT_NE(w.find("leaves the limits"), std::string::npos) << w;
    }
  }
  {  // flag: once per excursion; beyond the table: clamped at its edge
    Message<StepperMotorMsgPayload> m1, m2;
    GimbalProfiler p;
    p.config.table = defaultTablePtr();
    p.config.motorInput = GimbalProfiler::MotorInput::kState;
    p.config.limitAction = GimbalProfiler::LimitAction::kFlag;
    p.config.limits.tiltMax = 20.0 * kDeg;
    p.motor1InMsg.subscribeTo(&m1);
    p.motor2InMsg.subscribeTo(&m2);
    p.Reset(0);
    const double path[] = {60, 70, 80, 70, 60, 80, 131};  // deg of motor 1, motor 2 at 0
    uint64_t t = 0;
    for (double th : path) {
      m1.write({th * kDeg, 0, 0, 0, 0}, 0, t);
      m2.write({}, 0, t);
      p.UpdateState(t);
      t += kSec;
    }
    EXPECT_EQ(p.state().limitViolationCount, 2);  // 70-80 (and back), then 80 and 131
    EXPECT_NE(p.state().lastLimitViolation.find("leave the table's range"), std::string::npos);
    EXPECT_EQ(p.gimbalAnglesOutMsg.read().tilt, defaultTablePtr()->tipTilt(128 * kDeg, 0)(1));
  }
}

TEST(GimbalProfilerMotorState, RejectsNonFiniteAndSimultaneousSamples) {
  Message<StepperMotorMsgPayload> m1, m2;
  GimbalProfiler p;
  p.ModelTag = "gimbal";
  p.config.table = defaultTablePtr();
  p.config.motorInput = GimbalProfiler::MotorInput::kState;
  p.motor1InMsg.subscribeTo(&m1);
  p.motor2InMsg.subscribeTo(&m2);
  p.Reset(0);
  m1.write({0.1, 0, 0, 0, 0}, 0, 0);
  m2.write({0.2, 0, std::nan(""), 0, 0}, 0, 0);
  try {
    p.UpdateState(0);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gimbal: motor2InMsg.thetaDDot must be finite"),
              std::string::npos)
        << e.what();
  }
  m2.write({0.2, 0.01, 0, 0, 0}, 0, kSec);
  m1.write({0.1, 0.01, 0, 0, 0}, 0, kSec);
  try {
    p.UpdateState(kSec);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sequential actuation"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gimbal (motor1InMsg, motor2InMsg"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gimbalkit
