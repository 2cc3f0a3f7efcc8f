#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "framework/sim_time.h"
#include "gimbal_test_util.h"
#include "modules/gimbal_profiler.h"
#include "modules/prescribed_profile.h"
#include "modules/stepper_motor.h"

namespace gimbalkit {
namespace {

using test::kDeg;
using test::maxAbs;
using test::thrownMessage;

constexpr double kTolProfile = 1e-14;  // profile payload vs the core at the same time
constexpr uint64_t kSec = 1000000000ULL;

std::shared_ptr<const LookupTable> defaultTablePtr() {
  static const auto table = std::make_shared<const LookupTable>(test::defaultTable());
  return table;
}

Vec3 vec(const double (&a)[3]) { return Vec3(a[0], a[1], a[2]); }

// Two stepper motors (0.5 deg steps of 1 s) wired to a GimbalProfiler, updated by hand.
struct Rig {
  StepperMotor motor1, motor2;
  GimbalProfiler profiler;
  Message<MotorStepCommandMsgPayload> cmd1, cmd2;

  explicit Rig(double stepTime = 1.0, bool basiliskInputs = true) {
    for (StepperMotor* m : {&motor1, &motor2}) {
      m->config.stepAngle = 0.5 * kDeg;
      m->config.stepTime = stepTime;
    }
    motor1.motorStepCommandInMsg.subscribeTo(&cmd1);
    motor2.motorStepCommandInMsg.subscribeTo(&cmd2);
    profiler.config.table = defaultTablePtr();
    profiler.motor1ProfileInMsg.subscribeTo(&motor1.stepperMotorProfileOutMsg);
    profiler.motor2ProfileInMsg.subscribeTo(&motor2.stepperMotorProfileOutMsg);
    if (basiliskInputs) {
      profiler.motor1InMsg.subscribeTo(&motor1.stepperMotorOutMsg);
      profiler.motor2InMsg.subscribeTo(&motor2.stepperMotorOutMsg);
    }
  }
  void reset(uint64_t t = 0) { test::resetInOrder(t, motor1, motor2, profiler); }
  void update(uint64_t t) { test::updateInOrder(t, motor1, motor2, profiler); }
  StepperMotion motion(int k) const {
    return motionFromPayload(k == 1 ? motor1.stepperMotorProfileOutMsg.read()
                                    : motor2.stepperMotorProfileOutMsg.read());
  }
};

TEST(GimbalProfiler, PaperScenarioWithStepperMotors) {
  Rig rig;
  rig.reset();
  ASSERT_TRUE(rig.profiler.gimbalAnglesOutMsg.isWritten());  // written by Reset
  EXPECT_EQ(rig.profiler.gimbalAnglesOutMsg.read().tip, 25.0 * kDeg);
  rig.cmd1.write({256}, 0, 0);
  const LookupTable& table = *defaultTablePtr();
  const uint64_t dt = kSec / 2;
  int checked = 0;
  for (uint64_t t = 0; t <= 520 * kSec; t += dt) {
    if (t == 256 * kSec) rig.cmd2.write({256}, 0, t);
    rig.update(t);
    const StepperMotion m1 = rig.motion(1), m2 = rig.motion(2);
    const double ts = nano2sec(t);
    const GimbalState g = evaluateGimbal(table, m1, m2, t);
    const PrescribedRotationMsgPayload& rot = rig.profiler.prescribedRotationOutMsg.read();
    EXPECT_EQ((vec(rot.sigma_PM) - g.rotation.sigma_PM).norm(), 0.0);
    EXPECT_EQ((vec(rot.omegaPrime_PM_P) - g.rotation.omegaPrime_PM_P).norm(), 0.0);
    EXPECT_EQ(vec(rig.profiler.prescribedTranslationOutMsg.read().r_PM_M).norm(), 0.0);
    if (t % (37 * dt) == 0) {  // the profile payload against the core inside its window
      const PrescribedRotationProfileMsgPayload& prof =
          rig.profiler.prescribedRotationProfileOutMsg.read();
      EXPECT_EQ(prof.validFrom, t);
      EXPECT_EQ(prof.validUntil, t + kSec);
      for (double frac : {0.0, 0.13, 0.5, 0.77, 1.0}) {
        const double tq = ts + frac;
        const RotationState p = evaluatePrescribedProfile(prof, tq);
        const GimbalState c = evaluateGimbal(table, m1, m2, sec2nano(tq));
        EXPECT_LE(maxAbs(p.dcm_PM - c.rotation.dcm_PM), kTolProfile) << tq;
        EXPECT_LE((p.omega_PM_P - c.rotation.omega_PM_P).norm(), kTolProfile) << tq;
        EXPECT_LE((p.omegaPrime_PM_P - c.rotation.omegaPrime_PM_P).norm(), kTolProfile) << tq;
      }
      const std::vector<double> bp = profileBreakpoints(prof, ts, ts + 1.0);
      if (ts < 511.0) {
        ASSERT_EQ(bp.size(), 1u) << ts;  // a switch or a step boundary, half a second ahead
        EXPECT_EQ(bp[0], ts + 0.5);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 25);
  const GimbalAnglesMsgPayload& end = rig.profiler.gimbalAnglesOutMsg.read();
  const Vec2 corner = table.tipTilt(128 * kDeg, 128 * kDeg);
  EXPECT_EQ(end.tip, corner(0));
  EXPECT_EQ(end.tilt, corner(1));
  EXPECT_EQ(rig.profiler.state().limitViolationCount, 0);
}

TEST(GimbalProfiler, ResetValidatesConfigAndInputs) {
  {
    Rig rig;
    rig.profiler.config.table = nullptr;
    EXPECT_THROW(rig.reset(), std::invalid_argument);
  }
  for (double h : {0.0, -1.0, std::nan("")}) {
    Rig rig;
    rig.profiler.config.profileHorizon = h;
    EXPECT_THROW(rig.reset(), std::invalid_argument) << h;
  }
  {
    Rig rig;
    rig.profiler.config.limits.tipMin = 1.0;
    rig.profiler.config.limits.tipMax = -1.0;
    EXPECT_THROW(rig.reset(), std::invalid_argument);
  }
  {
    GimbalProfiler p;
    p.config.table = defaultTablePtr();
    EXPECT_THROW(p.Reset(0), std::runtime_error);  // profile inputs not connected
  }
  {
    Rig rig;
    rig.reset();
    rig.profiler.config.profileHorizon = 2.0;
    EXPECT_THROW(rig.update(kSec), std::runtime_error);  // config is read-only after Reset
  }
  {  // profiler reset before the motors: nothing written yet; the first update needs them
    Rig rig;
    rig.profiler.Reset(0);
    EXPECT_FALSE(rig.profiler.gimbalAnglesOutMsg.isWritten());
    EXPECT_THROW(rig.profiler.UpdateState(0), std::runtime_error);
  }
}

TEST(GimbalProfiler, HorizonMustCoverTheUpdatePeriod) {
  Rig rig;
  rig.profiler.config.profileHorizon = 0.5;
  rig.reset();
  rig.update(kSec / 2);
  const std::string w = thrownMessage([&] { rig.update(2 * kSec); });
  EXPECT_NE(w.find("profileHorizon"), std::string::npos) << w;
}

TEST(GimbalProfiler, TooManyStepsInTheHorizon) {
  Rig rig(0.01);
  rig.reset();
  rig.cmd1.write({200}, 0, 0);
  const std::string w = thrownMessage([&] { rig.update(0); });
  EXPECT_NE(w.find("kMaxProfileSegments"), std::string::npos) << w;
  EXPECT_NE(w.find("use profileHorizon <= 0.62 s"), std::string::npos) << w;
  Rig ok(0.01);
  ok.profiler.config.profileHorizon = 0.6;
  ok.reset();
  ok.cmd1.write({200}, 0, 0);
  ok.update(0);
  EXPECT_EQ(ok.profiler.prescribedRotationProfileOutMsg.read().numSegments, 61);
}

TEST(GimbalProfiler, LimitsRejectOrFlag) {
  {
    Rig rig;
    rig.profiler.config.limits.tiltMax = 10 * kDeg;
    rig.reset();
    rig.cmd1.write({100}, 0, 0);
    const std::string w = thrownMessage([&] { rig.update(0); });
    EXPECT_NE(w.find("rejected"), std::string::npos) << w;
    EXPECT_NE(w.find("leaves the limits"), std::string::npos) << w;
  }
  {
    Rig rig;
    rig.profiler.config.limits.tiltMax = 10 * kDeg;
    rig.profiler.config.limitAction = GimbalProfiler::LimitAction::kFlag;
    rig.reset();
    rig.cmd1.write({100}, 0, 0);
    for (uint64_t t = 0; t <= 5 * kSec; t += kSec / 2) rig.update(t);
    EXPECT_EQ(rig.profiler.state().limitViolationCount, 1);  // once per command
    EXPECT_NE(rig.profiler.state().lastLimitViolation.find("tilt"), std::string::npos);
    rig.cmd1.write({-3}, 0, 6 * kSec);
    rig.update(6 * kSec);
    EXPECT_EQ(rig.profiler.state().limitViolationCount, 1);  // back inside: not counted
  }
  {  // leaving the table: flagged, the gimbal stops at the table's edge (clamped)
    Rig rig;
    rig.profiler.config.limitAction = GimbalProfiler::LimitAction::kFlag;
    rig.reset();
    rig.cmd1.write({260}, 0, 0);
    for (uint64_t t = 0; t <= 262 * kSec; t += kSec) rig.update(t);
    EXPECT_EQ(rig.profiler.state().limitViolationCount, 1);
    EXPECT_NE(rig.profiler.state().lastLimitViolation.find("leave the table's range"),
              std::string::npos);
    const Vec2 edge = defaultTablePtr()->tipTilt(128 * kDeg, 0.0);
    EXPECT_EQ(rig.profiler.gimbalAnglesOutMsg.read().tilt, edge(1));
  }
}

TEST(GimbalProfiler, RejectsSimultaneousMotionAndCrossedWires) {
  {
    Rig rig;
    rig.reset();
    rig.cmd1.write({4}, 0, 0);
    rig.cmd2.write({4}, 0, 0);
    const std::string w = thrownMessage([&] { rig.update(0); });
    EXPECT_NE(w.find("sequential actuation"), std::string::npos);
  }
  {
    Rig rig(1.0, false);
    rig.profiler.motor1InMsg.subscribeTo(&rig.motor2.stepperMotorOutMsg);  // crossed
    rig.reset();
    rig.cmd1.write({4}, 0, 0);
    rig.update(0);  // both at 0 rad: agree
    const std::string w = thrownMessage([&] { rig.update(kSec / 2); });
    EXPECT_NE(w.find("motor1InMsg.theta"), std::string::npos) << w;
  }
  {  // without the Basilisk inputs the profile inputs suffice
    Rig rig(1.0, false);
    rig.reset();
    rig.cmd1.write({4}, 0, 0);
    for (uint64_t t = 0; t <= 5 * kSec; t += kSec / 2) rig.update(t);
    EXPECT_EQ(rig.profiler.state().output.theta1, 2.0 * kDeg);
  }
}

}  // namespace
}  // namespace gimbalkit
