// Exact integer-ns time in the gimbal: property tests over random step times (1 ms to 10 s, any
// ns value) and handover times up to 1e7 s, and a scheduler run of 10^6 motor steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "gimbal_test_util.h"
#include "modules/gimbal_profiler.h"
#include "modules/hub_dynamics_module.h"
#include "modules/step_controller.h"
#include "modules/stepper_motor.h"
#include "profiles/gimbal_profile.h"

namespace gimbalkit {
namespace {

using test::kDeg;
using test::maxAbs;

constexpr double kTolClosedForm = 1e-12;  // relative, accelerations against a = 4 Phi / D^2
constexpr double kTolAttitude = 1e-14;    // attitude at a boundary against the table's
// Sampled vs exact coupling with a fresh sample at every acceleration jump: only sigma_PM's RK4
// integration differs (relative, hub rate and attitude after 22000 steps; measured 2.2e-13).
constexpr double kTolSampledVsExact = 1e-11;
constexpr uint64_t kMs = 1000000ULL;
// The scheduler runs below are sized for an optimized build; the Debug + sanitizer build (Eigen
// at -O0 is some hundred times slower) runs the same checks on shorter runs.
#ifdef NDEBUG
constexpr bool kFullSize = true;
#else
constexpr bool kFullSize = false;
#endif
constexpr uint64_t kSec = 1000000000ULL;

StepperMotion run(uint64_t start, uint64_t duration, double theta0, double stepAngle,
                  int64_t steps) {
  return test::motionNs(start, duration, theta0, stepAngle, steps);
}

// Closed form of the geodesic of one step: +a e over the first half, -a e over the second,
// a = 4 Phi_ref / D^2 (Eqs. 20-22, ERRATA item 3), e and Phi_ref from the table attitudes.
struct StepClosedForm {
  Vec3 axis{Vec3::Zero()};
  double accel{0.0};  // [rad/s^2]
  Mat3 dcm_start{Mat3::Identity()}, dcm_end{Mat3::Identity()};
};

StepClosedForm closedForm(const LookupTable& t, int motor, const MotionStep& s, double other) {
  StepClosedForm c;
  c.dcm_start = motor == 1 ? t.dcm(s.thetaStart, other) : t.dcm(other, s.thetaStart);
  c.dcm_end = motor == 1 ? t.dcm(s.thetaEnd, other) : t.dcm(other, s.thetaEnd);
  const Vec3 prv = dcmToPrv(Mat3(c.dcm_end * c.dcm_start.transpose()));
  const double phi = prv.norm();
  const double d = static_cast<double>(s.duration) * 1e-9;
  c.axis = prv / phi;
  c.accel = 4.0 * phi / (d * d);
  return c;
}

void expectAccel(const Vec3& got, const Vec3& want, const std::string& where) {
  EXPECT_LE((got - want).norm(), kTolClosedForm * want.norm()) << where;
}

// At every boundary of a sequential two-motor plan: the left limit is the ending step's -a e,
// the right limit the starting step's +a e (or 0 at rest), the attitude the table's, and one ns
// either side lies inside the neighbouring step; the handover is never taken for simultaneous
// motion.
void checkBoundaries(const LookupTable& table, const StepperMotion& m1, const StepperMotion& m2,
                     int64_t stride, const std::string& name) {
  struct Boundary {
    uint64_t t;
    int motorBefore, motorAfter;  // 0: at rest on that side
    MotionStep before, after;
  };
  std::vector<Boundary> bs;
  const int64_t n1 = describedSteps(m1), n2 = describedSteps(m2);
  const auto add = [&](int motor, const StepperMotion& m, int64_t n) {
    for (int64_t k = 0; k <= n; k += (k + stride < n || k == n) ? stride : n - k) {
      Boundary b{};
      b.t = m.stepStartTime + static_cast<uint64_t>(k) * m.stepDuration;
      if (k > 0) {
        b.motorBefore = motor;
        b.before = describedStep(m, k - 1);
      }
      if (k < n) {
        b.motorAfter = motor;
        b.after = describedStep(m, k);
      }
      bs.push_back(b);
      if (k == n) break;
    }
  };
  add(1, m1, n1);
  add(2, m2, n2);
  for (const Boundary& b : bs) {
    const std::string where = name + " at t = " + std::to_string(b.t) + " ns";
    const GimbalState left = evaluateGimbal(table, m1, m2, b.t, Limit::kLeft);
    const GimbalState right = evaluateGimbal(table, m1, m2, b.t, Limit::kRight);
    EXPECT_EQ(left.rotation.omega_PM_P.norm(), 0.0) << where;
    EXPECT_EQ(right.rotation.omega_PM_P.norm(), 0.0) << where;
    EXPECT_LE(maxAbs(left.rotation.dcm_PM - table.dcm(left.theta1, left.theta2)), kTolAttitude)
        << where;
    EXPECT_LE(maxAbs(left.rotation.dcm_PM - right.rotation.dcm_PM), kTolAttitude) << where;
    const GimbalState atRest = evaluateGimbal(table, m1, m2, b.t, Limit::kRight);
    if (b.motorBefore != 0 && right.movingMotor != b.motorBefore) {
      // The motor ending here: its deceleration from the left.
      const StepperMotion& other = b.motorBefore == 1 ? m2 : m1;
      const double otherTheta = motionPhaseAt(other, b.t, Limit::kLeft).theta;
      const StepClosedForm c = closedForm(table, b.motorBefore, b.before, otherTheta);
      expectAccel(left.rotation.omegaPrime_PM_P, -c.accel * c.axis, where + " (left)");
      const GimbalState inside = evaluateGimbal(table, m1, m2, b.t - 1, Limit::kRight);
      EXPECT_EQ(inside.movingMotor, b.motorBefore) << where;
      expectAccel(inside.rotation.omegaPrime_PM_P, -c.accel * c.axis, where + " (1 ns before)");
    }
    if (b.motorAfter != 0) {
      const StepperMotion& other = b.motorAfter == 1 ? m2 : m1;
      const double otherTheta = motionPhaseAt(other, b.t, Limit::kRight).theta;
      const StepClosedForm c = closedForm(table, b.motorAfter, b.after, otherTheta);
      EXPECT_EQ(right.movingMotor, b.motorAfter) << where;
      expectAccel(right.rotation.omegaPrime_PM_P, c.accel * c.axis, where + " (right)");
      const GimbalState inside = evaluateGimbal(table, m1, m2, b.t + 1, Limit::kLeft);
      expectAccel(inside.rotation.omegaPrime_PM_P, c.accel * c.axis, where + " (1 ns after)");
      EXPECT_LE(maxAbs(right.rotation.dcm_PM - c.dcm_start), kTolAttitude) << where;
    } else if (b.motorBefore != 0 && atRest.movingMotor == 0) {
      EXPECT_EQ(right.rotation.omegaPrime_PM_P.norm(), 0.0) << where;
    }
  }
}

TEST(GimbalTime, RandomStepTimesAndHandoversUpTo1e7Seconds) {
  const LookupTable& table = test::defaultTable();
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> logStep(std::log(1e6), std::log(1e10));  // 1 ms .. 10 s
  std::uniform_int_distribution<uint64_t> handover(0, 10000000ULL * kSec);        // .. 1e7 s
  std::uniform_int_distribution<int> count(1, 40);
  for (int trial = 0; trial < (kFullSize ? 60 : 15); ++trial) {
    const uint64_t d1 = static_cast<uint64_t>(std::exp(logStep(rng))) | 1;  // odd: half-ns switch
    const uint64_t d2 = static_cast<uint64_t>(std::exp(logStep(rng)));
    const int s1 = count(rng), s2 = count(rng);
    const uint64_t t1 = handover(rng);
    const double step = 0.5 * kDeg;
    const StepperMotion m1 = run(t1, d1, 10 * kDeg, step, s1);
    // Motor 2 starts exactly where motor 1 ends: a handover, never simultaneous motion.
    const StepperMotion m2 = run(motionEndTime(m1), d2, 20 * kDeg, -step, s2);
    const std::string name = "trial " + std::to_string(trial) + " (d1 = " + std::to_string(d1) +
                             " ns, d2 = " + std::to_string(d2) + " ns, t1 = " + std::to_string(t1) +
                             " ns)";
    ASSERT_NO_THROW(requireSequential(m1, m2)) << name;
    checkBoundaries(table, m1, m2, 1, name);
    // One ns of overlap is simultaneous motion.
    const StepperMotion early = run(motionEndTime(m1) - 1, d2, 20 * kDeg, -step, s2);
    EXPECT_THROW(requireSequential(m1, early), std::invalid_argument) << name;
  }
}

TEST(GimbalTime, TenMillisecondStepsNearT109s) {
  // The case the seconds copy got wrong: 10 ms steps, boundary at t = 109.32 s.
  const LookupTable& table = test::defaultTable();
  const StepperMotion m1 = run(0, 10 * kMs, 0.0, 0.01 * kDeg, 12000);
  const StepperMotion m2 = test::rest(0.0);
  const uint64_t tb = 109320 * kMs;
  const MotionPhase right = motionPhaseAt(m1, tb, Limit::kRight);
  EXPECT_EQ(right.step.index, 10932);
  EXPECT_EQ(right.tau, 0u);
  const GimbalState g = evaluateGimbal(table, m1, m2, tb, Limit::kRight);
  const StepClosedForm c = closedForm(table, 1, describedStep(m1, 10932), 0.0);
  expectAccel(g.rotation.omegaPrime_PM_P, c.accel * c.axis, "t = 109.32 s");
  checkBoundaries(table, m1, m2, 997, "10 ms steps");
}

TEST(GimbalTime, ProfileSegmentsAreTheMotorsExactStepTimes) {
  // Steps of 0.77 s from 37.1 ms (not multiples of the 0.1 s period); the payload's segment
  // times are the steps' own ns, in every window.
  constexpr uint64_t kStep = 770 * kMs, kStart = 37100000ULL;
  const LookupTable& table = test::defaultTable();
  const StepperMotion m1 = run(kStart, kStep, 0.0, 0.5 * kDeg, 9);
  const StepperMotion m2 = run(kStart + 9 * kStep, kStep, 0.0, 0.5 * kDeg, 3);
  for (uint64_t t = 0; t < 10 * kSec; t += 100 * kMs) {
    for (const GimbalStep& s : gimbalStepsInWindow(table, m1, m2, t, t + kSec)) {
      const StepperMotion& m = s.motor == 1 ? m1 : m2;
      EXPECT_EQ(s.step.t0, m.stepStartTime + static_cast<uint64_t>(s.step.index) * kStep);
      EXPECT_EQ(s.step.tf(), s.step.t0 + kStep);
      EXPECT_LE(s.step.t0, t + kSec);
      EXPECT_GE(s.step.tf(), t);
    }
  }
}

// The chain on the scheduler's update order: controller, motors, profiler.
struct Chain {
  StepperMotor motor1, motor2;
  StepController controller;
  GimbalProfiler profiler;

  Chain(uint64_t stepNanos, double stepAngle, int steps1, int steps2, double horizon) {
    for (StepperMotor* m : {&motor1, &motor2}) {
      m->config.stepAngle = stepAngle;
      m->config.stepTime = static_cast<double>(stepNanos) * 1e-9;
    }
    controller.config.motor1Steps = steps1;
    controller.config.motor2Steps = steps2;
    controller.motor1ProfileInMsg.subscribeTo(&motor1.stepperMotorProfileOutMsg);
    controller.motor2ProfileInMsg.subscribeTo(&motor2.stepperMotorProfileOutMsg);
    motor1.motorStepCommandInMsg.subscribeTo(&controller.motor1StepCommandOutMsg);
    motor2.motorStepCommandInMsg.subscribeTo(&controller.motor2StepCommandOutMsg);
    profiler.config.table = std::make_shared<const LookupTable>(test::defaultTable());
    profiler.config.profileHorizon = horizon;
    profiler.motor1ProfileInMsg.subscribeTo(&motor1.stepperMotorProfileOutMsg);
    profiler.motor2ProfileInMsg.subscribeTo(&motor2.stepperMotorProfileOutMsg);
  }
  void reset() { test::resetInOrder(0, motor1, motor2, controller, profiler); }
  void update(uint64_t t) { test::updateInOrder(t, controller, motor1, motor2, profiler); }
};

TEST(GimbalTime, SchedulerRunOfAMillionMotorSteps) {
  // 10^6 steps of 1.000037 ms (not a multiple of the 20 ms period) on motor 1, then 300 on
  // motor 2: the handover is exact and the angles land on whole steps.
  constexpr uint64_t kStep = 1000037ULL, kPeriod = 20 * kMs;
  constexpr int kSteps1 = kFullSize ? 1000000 : 5000, kSteps2 = 300;
  const double stepAngle = 1e-4 * kDeg;
  Chain c(kStep, stepAngle, kSteps1, kSteps2, 0.02);
  c.reset();
  const uint64_t end1 = kSteps1 * kStep;
  const uint64_t start2 = (end1 + kPeriod - 1) / kPeriod * kPeriod;  // first update at or after
  int64_t checked = 0;
  for (uint64_t t = 0; t <= start2 + kSteps2 * kStep + kPeriod; t += kPeriod) {
    c.update(t);
    if (t % ((kFullSize ? 5000 : 25) * kPeriod) == 0) {  // the published state is the core's
      const StepperMotion m1 = motionFromPayload(c.motor1.stepperMotorProfileOutMsg.read());
      const StepperMotion m2 = motionFromPayload(c.motor2.stepperMotorProfileOutMsg.read());
      const GimbalState g = evaluateGimbal(*c.profiler.config.table, m1, m2, t);
      EXPECT_EQ(c.profiler.state().output.rotation.sigma_PM, g.rotation.sigma_PM) << t;
      ++checked;
    }
  }
  EXPECT_GT(checked, 5);
  const StepperMotorMsgPayload s1 = c.motor1.stepperMotorOutMsg.read();
  const StepperMotorMsgPayload s2 = c.motor2.stepperMotorOutMsg.read();
  EXPECT_EQ(s1.stepCount, kSteps1);
  EXPECT_EQ(s2.stepCount, kSteps2);
  EXPECT_EQ(s1.theta, kSteps1 * stepAngle);
  EXPECT_EQ(s2.theta, kSteps2 * stepAngle);
  // Motor 2 started at the first update at or after motor 1's end (its last step below).
  const StepperMotion m2 = motionFromPayload(c.motor2.stepperMotorProfileOutMsg.read());
  EXPECT_EQ(m2.stepStartTime, start2 + kStep * (kSteps2 - 1));
}

TEST(GimbalTime, IssueTwelveConfigHandsOverAtExactly512_3s) {
  // step_angle 0.01 deg, step time 0.1 s, steps (5123, 300), every rate 10 ms: motor 2 starts
  // at exactly 512.3 s, where motor 1 ends; the old seconds check called it simultaneous.
  // (Debug build: steps (523, 30), the handover at 52.3 s.)
  const int steps1 = kFullSize ? 5123 : 523, steps2 = kFullSize ? 300 : 30;
  const uint64_t handover = static_cast<uint64_t>(steps1) * 100 * kMs;
  Chain c(100 * kMs, 0.01 * kDeg, steps1, steps2, 0.02);
  c.reset();
  for (uint64_t t = 0; t <= handover + (steps2 + 1) * 100 * kMs; t += 10 * kMs) {
    ASSERT_NO_THROW(c.update(t)) << t;
  }
  const StepperMotion m2 = motionFromPayload(c.motor2.stepperMotorProfileOutMsg.read());
  EXPECT_EQ(c.motor2.stepperMotorOutMsg.read().stepCount, steps2);
  EXPECT_EQ(m2.stepStartTime, handover + (steps2 - 1) * 100 * kMs);  // its last step
}

TEST(GimbalTime, SampledAgreesWithExactWhenEveryJumpIsSampled) {
  // 10 ms steps of 0.01 deg, every rate 5 ms: each step's start, switch and end is a tick, so
  // the sampled coupling holds the right acceleration over every piece. Near t = 109.32 s the
  // seconds copy published the previous step's deceleration there, which sampling held for a
  // whole step.
  constexpr uint64_t kPeriod = 5 * kMs;
  const int steps = kFullSize ? 11000 : 400;  // through t = 110 s (Debug: 4 s)
  Chain c(10 * kMs, 0.01 * kDeg, steps, 0, 0.1);
  SpacecraftHubDynamics exact, sampled;
  for (SpacecraftHubDynamics* h : {&exact, &sampled}) {
    h->config.dynamics.hub.mHub = 800.0;
    h->config.dynamics.hub.IHubPntBc_B = Vec3(900.0, 800.0, 600.0).asDiagonal();
    PrescribedBodyConfig platform;
    platform.mass = 30.0;
    platform.IPntPc_P = Vec3(10.0, 10.0, 5.0).asDiagonal();
    platform.r_PcP_P = Vec3(0.01, -0.02, 0.3);
    platform.r_MB_B = Vec3(0.1, 0.2, -1.0);
    platform.sigma_MB = Vec3(0.1, -0.2, 0.05);
    h->addPrescribedBody(platform);
    h->config.omega_BN_BInit = Vec3(0.001, -0.002, 0.0005);
    h->body(0).prescribedRotationInMsg.subscribeTo(&c.profiler.prescribedRotationOutMsg);
    h->body(0).prescribedTranslationInMsg.subscribeTo(&c.profiler.prescribedTranslationOutMsg);
  }
  exact.body(0).prescribedRotationProfileInMsg.subscribeTo(
      &c.profiler.prescribedRotationProfileOutMsg);
  sampled.config.couplingMode = CouplingMode::kSampled;
  c.reset();
  exact.Reset(0);
  sampled.Reset(0);
  for (uint64_t t = kPeriod; t <= static_cast<uint64_t>(steps) * 10 * kMs + 100 * kMs;
       t += kPeriod) {
    c.update(t);
    exact.UpdateState(t);
    sampled.UpdateState(t);
  }
  const HubState& a = exact.state().hub;
  const HubState& b = sampled.state().hub;
  EXPECT_LE((a.omega_BN_B - b.omega_BN_B).norm(), kTolSampledVsExact * a.omega_BN_B.norm());
  EXPECT_LE((a.sigma_BN - b.sigma_BN).norm(), kTolSampledVsExact * a.sigma_BN.norm());
  EXPECT_EQ(sampled.state().sampledFallbackSteps, 0u);
  EXPECT_EQ(c.motor1.stepperMotorOutMsg.read().stepCount, steps);
}

TEST(GimbalTime, AProfileWrittenInsideADynamicsStepWarnsOnce) {
  // Profiler every 0.1 s, dynamics every 0.03 s: the issue's multi-rate case.
  std::vector<std::string> warnings;
  SysModel::setWarningHandler([&](const std::string& m) { warnings.push_back(m); });
  Chain c(kSec, 0.5 * kDeg, 4, 4, 1.0);
  SpacecraftHubDynamics hub;
  hub.ModelTag = "hub";
  hub.addPrescribedBody(PrescribedBodyConfig{});
  hub.body(0).prescribedRotationInMsg.subscribeTo(&c.profiler.prescribedRotationOutMsg);
  hub.body(0).prescribedRotationProfileInMsg.subscribeTo(
      &c.profiler.prescribedRotationProfileOutMsg);
  c.reset();
  hub.Reset(0);
  for (uint64_t t = 0; t <= 2 * kSec; t += 10 * kMs) {
    if (t % (100 * kMs) == 0) c.update(t);
    if (t % (30 * kMs) == 0 && t > 0) hub.UpdateState(t);
  }
  SysModel::setWarningHandler({});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(
      warnings[0].find("hub: body(0).prescribedRotationProfileInMsg was rewritten at t = 0.1 s"),
      std::string::npos)
      << warnings[0];
}

}  // namespace
}  // namespace gimbalkit
