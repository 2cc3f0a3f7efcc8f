#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "modules/step_controller.h"
#include "profiles/lookup_table.h"
#include "modules/stepper_motor.h"
#include "stepper_test_util.h"

namespace gimbalkit {
namespace {

using namespace test;  // resetError, kDeg, kSec, kMs, kTolClosedForm

// Controller and two motors wired as in the paper's Fig. 6 scenario; tick() runs them in
// priority order (controller first), as the scheduler does.
struct Chain {
  StepController ctrl{};
  StepperMotor m1{};
  StepperMotor m2{};
  std::vector<uint64_t> ticks{};
  Message<MotorStepCountsMsgPayload> requests{};

  Chain(double stepAngle, double stepTime) {
    ctrl.ModelTag = "ctrl";
    m1.ModelTag = "motor1";
    m2.ModelTag = "motor2";
    for (StepperMotor* m : {&m1, &m2}) {
      m->config.stepAngle = stepAngle;
      m->config.stepTime = stepTime;
    }
    m1.motorStepCommandInMsg.subscribeTo(&ctrl.motor1StepCommandOutMsg);
    m2.motorStepCommandInMsg.subscribeTo(&ctrl.motor2StepCommandOutMsg);
    ctrl.motor1ProfileInMsg.subscribeTo(&m1.stepperMotorProfileOutMsg);
    ctrl.motor2ProfileInMsg.subscribeTo(&m2.stepperMotorProfileOutMsg);
  }
  void reset() { test::resetInOrder(0, ctrl, m1, m2); }
  void tick(uint64_t t) { test::updateInOrder(t, ctrl, m1, m2); }
  void run(uint64_t until, uint64_t period) {
    for (uint64_t t = 0; t <= until; t += period) tick(t);
  }
  //! Subscribes ctrl.stepCountsInMsg to `requests` and writes the counts there at t.
  void request(int motor1Steps, int motor2Steps, uint64_t t) {
    ctrl.stepCountsInMsg.subscribeTo(&requests);
    MotorStepCountsMsgPayload p;
    p.motor1Steps = motor1Steps;
    p.motor2Steps = motor2Steps;
    requests.write(p, 0, t);
  }
  //! The controller's step counts, Reset, then run(until, period).
  void start(int motor1Steps, int motor2Steps, uint64_t until, uint64_t period) {
    ctrl.config.motor1Steps = motor1Steps;
    ctrl.config.motor2Steps = motor2Steps;
    reset();
    run(until, period);
  }
};

// Start of a motor's first step and end of its last (from its motion history).
uint64_t firstStart(const StepperMotor& m) {
  for (const auto& r : m.profile().runs()) {
    if (r.steps != 0) return r.start;
  }
  return UINT64_MAX;
}
uint64_t lastEnd(const StepperMotor& m) { return m.profile().motionEndTime(); }

TEST(StepController, Motor1ThenMotor2WithoutGap) {
  Chain c(0.5 * kDeg, 1.0);
  c.start(10, 10, 25 * kSec, 100 * kMs);
  EXPECT_EQ(firstStart(c.m1), 0u);
  EXPECT_EQ(lastEnd(c.m1), 10 * kSec);
  EXPECT_EQ(firstStart(c.m2), 10 * kSec);  // the step time is a multiple of the period: no gap
  EXPECT_EQ(lastEnd(c.m2), 20 * kSec);
  EXPECT_NEAR(c.m1.stepperMotorOutMsg.read().theta, 5.0 * kDeg, kTolClosedForm);
  EXPECT_NEAR(c.m2.stepperMotorOutMsg.read().theta, 5.0 * kDeg, kTolClosedForm);
  EXPECT_EQ(c.ctrl.state().phase, StepController::Phase::kIdle);
  EXPECT_EQ(c.ctrl.state().commandsWritten, 2);
}

TEST(StepController, OrderIsConfigurable) {
  Chain c(0.5 * kDeg, 1.0);
  c.ctrl.config.motor1Steps = 3;
  c.ctrl.config.motor2Steps = -4;
  c.ctrl.config.firstMotor = 2;
  c.reset();
  c.run(10 * kSec, 250 * kMs);
  EXPECT_EQ(firstStart(c.m2), 0u);
  EXPECT_EQ(lastEnd(c.m2), 4 * kSec);
  EXPECT_EQ(firstStart(c.m1), 4 * kSec);
  EXPECT_EQ(lastEnd(c.m1), 7 * kSec);
  EXPECT_NEAR(c.m2.stepperMotorOutMsg.read().theta, -2.0 * kDeg, kTolClosedForm);
}

TEST(StepController, GapBelowOnePeriodWhenStepTimeIsNotAMultiple) {
  for (uint64_t period : {70 * kMs, 130 * kMs, 299 * kMs}) {
    Chain c(0.1 * kDeg, 0.3);
    c.start(7, -5, 6 * kSec, period);
    const uint64_t end1 = lastEnd(c.m1), start2 = firstStart(c.m2);
    EXPECT_EQ(end1, 7 * 300 * kMs);
    EXPECT_GE(start2, end1) << period;           // never overlapping
    EXPECT_LT(start2 - end1, period) << period;  // gap below one period
    EXPECT_EQ(start2 % period, 0u);              // it starts at a tick
  }
}

TEST(StepController, ZeroStepsForTheFirstMotorStartsTheSecondAtOnce) {
  Chain c(0.5 * kDeg, 1.0);
  c.start(0, 2, 3 * kSec, 100 * kMs);
  EXPECT_EQ(firstStart(c.m2), 0u);
  EXPECT_EQ(lastEnd(c.m2), 2 * kSec);
  EXPECT_EQ(c.m1.stepperMotorOutMsg.read().theta, 0.0);
}

TEST(StepController, RequestsFromAMessageSupersedeTheOneInProgress) {
  Chain c(0.5 * kDeg, 1.0);
  c.request(4, 4, 0);  // before the first tick: counts
  c.reset();
  constexpr uint64_t kPeriod = 100 * kMs;
  for (uint64_t t = 0; t <= 20 * kSec; t += kPeriod) {
    if (t == 5500 * kMs) {  // motor 2 is in its second step (4..8 s)
      c.request(-2, 1, t);
    }
    c.tick(t);
  }
  // Motor 2 finished the step in progress (ends at 6 s) and stopped; then motor 1 took -2
  // steps from 6 s, then motor 2 one more step.
  EXPECT_NEAR(c.m2.stepperMotorOutMsg.read().theta, 3 * 0.5 * kDeg, kTolClosedForm);
  EXPECT_NEAR(c.m1.stepperMotorOutMsg.read().theta, 2 * 0.5 * kDeg, kTolClosedForm);
  const auto& runs1 = c.m1.profile().runs();
  EXPECT_EQ(runs1.back().commanded, -2);
  EXPECT_EQ(runs1.back().start, 6 * kSec);
  EXPECT_EQ(c.m2.profile().runs().back().start, 8 * kSec);
  EXPECT_EQ(c.m2.profile().motionEndTime(), 9 * kSec);
  EXPECT_EQ(c.ctrl.state().phase, StepController::Phase::kIdle);
}

TEST(StepController, NewRequestWhileTheFirstMotorMovesHasNoGap) {
  Chain c(0.5 * kDeg, 1.0);
  c.request(6, 6, 0);
  c.reset();
  for (uint64_t t = 0; t <= 12 * kSec; t += 100 * kMs) {
    if (t == 2300 * kMs) {  // motor 1 in step 2: it finishes at 3 s, then -1 step
      c.request(-1, 2, t);
    }
    c.tick(t);
  }
  EXPECT_EQ(c.m1.profile().runs().back().start, 3 * kSec);
  EXPECT_EQ(lastEnd(c.m1), 4 * kSec);
  EXPECT_EQ(firstStart(c.m2), 4 * kSec);
  EXPECT_NEAR(c.m1.stepperMotorOutMsg.read().theta, 2 * 0.5 * kDeg, kTolClosedForm);
  EXPECT_NEAR(c.m2.stepperMotorOutMsg.read().theta, 2 * 0.5 * kDeg, kTolClosedForm);
}

TEST(StepController, ResetValidates) {
  Chain c(0.5 * kDeg, 1.0);
  c.ctrl.config.firstMotor = 3;
  EXPECT_NE(resetError(c.ctrl).find("firstMotor"), std::string::npos);
  c.ctrl.config.firstMotor = 1;
  Message<MotorStepCountsMsgPayload> req;
  Message<GimbalTipTiltRefMsgPayload> ref;
  c.ctrl.stepCountsInMsg.subscribeTo(&req);
  c.ctrl.tipTiltRefInMsg.subscribeTo(&ref);
  EXPECT_NE(resetError(c.ctrl).find("at most one"), std::string::npos);
  c.ctrl.stepCountsInMsg.unsubscribe();
  EXPECT_NE(resetError(c.ctrl).find("table"), std::string::npos);
  c.ctrl.tipTiltRefInMsg.unsubscribe();
  c.ctrl.stepCountsInMsg.subscribeTo(&req);
  c.ctrl.config.motor1Steps = 3;
  EXPECT_NE(resetError(c.ctrl).find("motor1Steps"), std::string::npos);
  c.ctrl.config.motor1Steps = 0;
  EXPECT_EQ(resetError(c.ctrl), "no throw");
  c.ctrl.config.firstMotor = 2;
  EXPECT_THROW(c.ctrl.UpdateState(0), std::runtime_error);  // config changed after Reset

  StepController lone;
  lone.ModelTag = "lone";
  const std::string e = resetError(lone);
  EXPECT_NE(e.find("lone.motor1ProfileInMsg"), std::string::npos) << e;
}

TEST(StepController, TipTiltReferenceThroughTheInverseLookup) {
  // A 2-degree grid with tip and tilt linear in the motor angles (nodes' values exact).
  std::vector<double> nodes;
  for (int k = 0; k <= 10; ++k) nodes.push_back(2.0 * k);
  Eigen::MatrixXd tip(11, 11), tilt(11, 11);
  for (int a = 0; a <= 10; ++a) {
    for (int b = 0; b <= 10; ++b) {
      tip(a, b) = 10.0 - 0.8 * nodes[static_cast<size_t>(a)];
      tilt(a, b) = 0.5 * nodes[static_cast<size_t>(b)];
    }
  }
  auto table = std::make_shared<const LookupTable>(LookupTable::fromGrid(nodes, nodes, tip, tilt));
  const double dtheta = 0.5 * kDeg;
  Chain c(dtheta, 1.0);
  Message<GimbalTipTiltRefMsgPayload> ref;
  c.ctrl.tipTiltRefInMsg.subscribeTo(&ref);
  c.ctrl.config.table = table;
  c.ctrl.config.stepAngle = dtheta;
  // Target on a node: motor angles (6, 4) deg -> 12 and 8 steps.
  const Vec2 target = table->tipTilt(6.0 * kDeg, 4.0 * kDeg);
  GimbalTipTiltRefMsgPayload r;
  r.tipRef = target(0);
  r.tiltRef = target(1);
  ref.write(r, 0, 0);
  c.reset();
  c.run(25 * kSec, 100 * kMs);
  ASSERT_TRUE(c.ctrl.state().hasSolution);
  EXPECT_EQ(c.ctrl.state().solution.steps1, 12);
  EXPECT_EQ(c.ctrl.state().solution.steps2, 8);
  EXPECT_LT(std::abs(c.ctrl.state().solution.pointingResidual), 1e-9);
  EXPECT_NEAR(c.m1.stepperMotorOutMsg.read().theta, 6.0 * kDeg, kTolClosedForm);
  EXPECT_NEAR(c.m2.stepperMotorOutMsg.read().theta, 4.0 * kDeg, kTolClosedForm);
  EXPECT_EQ(lastEnd(c.m1), 12 * kSec);
  EXPECT_EQ(firstStart(c.m2), 12 * kSec);
  // A second reference, from the angles reached: back to (1, 7) deg -> -10 and +6 steps.
  const Vec2 back = table->tipTilt(1.0 * kDeg, 7.0 * kDeg);
  r.tipRef = back(0);
  r.tiltRef = back(1);
  ref.write(r, 0, 30 * kSec);
  for (uint64_t t = 30 * kSec; t <= 50 * kSec; t += 100 * kMs) c.tick(t);
  EXPECT_EQ(c.ctrl.state().solution.steps1, -10);
  EXPECT_EQ(c.ctrl.state().solution.steps2, 6);
  EXPECT_NEAR(c.m1.stepperMotorOutMsg.read().theta, 1.0 * kDeg, kTolClosedForm);
  EXPECT_NEAR(c.m2.stepperMotorOutMsg.read().theta, 7.0 * kDeg, kTolClosedForm);
  // An unreachable reference is an error naming the module.
  r.tipRef = 1.0;
  ref.write(r, 0, 60 * kSec);
  try {
    c.tick(60 * kSec);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ctrl: tip/tilt reference"), std::string::npos)
        << e.what();
  }
}

std::shared_ptr<const LookupTable> shippedTable() {
  static const auto table = std::make_shared<const LookupTable>(LookupTable::fromFile(
      std::string(GK_SOURCE_DIR) + "/python/gimbalkit/data/default_gimbal_table.csv"));
  return table;
}

TEST(StepController, WholePlanIsCheckedAgainstTheLimitsBeforeAnyMotion) {
  // The paper's 256 + 256 steps: motor 1 alone tilts the gimbal to about 30 deg.
  Chain c(0.5 * kDeg, 1.0);
  c.ctrl.config.motor1Steps = 256;
  c.ctrl.config.motor2Steps = 256;
  c.ctrl.config.table = shippedTable();
  c.ctrl.config.stepAngle = 0.5 * kDeg;
  c.ctrl.config.limits.tiltMax = 20 * kDeg;
  c.reset();
  const std::string what = test::thrownMessage([&] { c.tick(0); });
  EXPECT_NE(what.find("before it starts"), std::string::npos) << what;
  EXPECT_NE(what.find("of motor 1"), std::string::npos) << what;
  EXPECT_NE(what.find("tilt [-inf, 20] deg"), std::string::npos) << what;  // as written
  EXPECT_EQ(c.ctrl.state().commandsWritten, 0);
  EXPECT_FALSE(c.m1.stepperMotorProfileOutMsg.read().moving);
  // The second motor's part of the plan is checked too, from where the first one ends.
  Chain d(0.5 * kDeg, 1.0);
  d.ctrl.config.motor1Steps = 256;
  d.ctrl.config.motor2Steps = 256;
  d.ctrl.config.table = shippedTable();
  d.ctrl.config.stepAngle = 0.5 * kDeg;
  d.ctrl.config.limits.tipMin = -20 * kDeg;  // motor 2's steps take tip below -20 deg
  d.reset();
  try {
    d.tick(0);
    FAIL() << "a plan leaving the limits was started";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("of motor 2"), std::string::npos) << e.what();
  }
  // Within the limits the plan runs; without a table or step angle, limits are refused.
  Chain ok(0.5 * kDeg, 1.0);
  ok.ctrl.config.motor1Steps = 4;
  ok.ctrl.config.table = shippedTable();
  ok.ctrl.config.stepAngle = 0.5 * kDeg;
  ok.ctrl.config.limits.tiltMax = 20 * kDeg;
  ok.reset();
  EXPECT_NO_THROW(ok.run(5 * kSec, 100 * kMs));
  EXPECT_EQ(ok.m1.stepperMotorOutMsg.read().stepCount, 4);
  Chain bad(0.5 * kDeg, 1.0);
  bad.ctrl.config.limits.tiltMax = 20 * kDeg;
  EXPECT_THROW(bad.reset(), std::invalid_argument);
}

TEST(StepController, SimultaneousCommandsBothAtOnceWithUnequalCountsAndTimes) {
  Chain c(0.5 * kDeg, 1.0);
  c.m2.config.stepTime = 0.7;  // the motors' steps need not have equal times
  c.ctrl.config.order = StepController::MotorOrder::kSimultaneous;
  c.start(10, -6, 3 * kSec, 100 * kMs);
  EXPECT_EQ(c.ctrl.state().phase, StepController::Phase::kBoth);
  for (uint64_t t = 3 * kSec + 100 * kMs; t <= 15 * kSec; t += 100 * kMs) c.tick(t);
  EXPECT_EQ(firstStart(c.m1), 0u);
  EXPECT_EQ(firstStart(c.m2), 0u);
  EXPECT_EQ(lastEnd(c.m1), 10 * kSec);
  EXPECT_EQ(lastEnd(c.m2), 6 * 700 * kMs);
  EXPECT_NEAR(c.m1.stepperMotorOutMsg.read().theta, 5.0 * kDeg, kTolClosedForm);
  EXPECT_NEAR(c.m2.stepperMotorOutMsg.read().theta, -3.0 * kDeg, kTolClosedForm);
  EXPECT_EQ(c.ctrl.state().phase, StepController::Phase::kIdle);
  EXPECT_EQ(c.ctrl.state().commandsWritten, 2);
}

TEST(StepController, SimultaneousPlanIsCheckedAlongTheActualPath) {
  // Sequentially, motor 1 alone tilts the gimbal to about 30 deg; together the motors keep the
  // tilt near 0 on the default table: a 10 deg tilt limit passes simultaneously only.
  TipTiltLimits limits;
  limits.tiltMin = -10 * kDeg;
  limits.tiltMax = 10 * kDeg;
  for (const auto order :
       {StepController::MotorOrder::kSimultaneous, StepController::MotorOrder::kSequential}) {
    Chain c(0.5 * kDeg, 1.0);
    c.ctrl.config.order = order;
    c.ctrl.config.motor1Steps = 256;
    c.ctrl.config.motor2Steps = 256;
    c.ctrl.config.table = shippedTable();
    c.ctrl.config.stepAngle = 0.5 * kDeg;
    c.ctrl.config.limits = limits;
    c.reset();
    if (order == StepController::MotorOrder::kSimultaneous) {
      EXPECT_NO_THROW(c.tick(0));
      EXPECT_EQ(c.ctrl.state().commandsWritten, 2);
    } else {
      EXPECT_THROW(c.tick(0), std::invalid_argument);
      EXPECT_EQ(c.ctrl.state().commandsWritten, 0);
    }
  }
  // A limit the simultaneous path crosses is named there.
  Chain c(0.5 * kDeg, 1.0);
  c.ctrl.config.order = StepController::MotorOrder::kSimultaneous;
  c.ctrl.config.motor1Steps = 256;
  c.ctrl.config.motor2Steps = 256;
  c.ctrl.config.table = shippedTable();
  c.ctrl.config.stepAngle = 0.5 * kDeg;
  limits.tipMin = 0.0;
  c.ctrl.config.limits = limits;
  c.reset();
  try {
    c.tick(0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("both motors at once"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("leaves the limits"), std::string::npos) << e.what();
  }
  EXPECT_EQ(c.ctrl.state().commandsWritten, 0);
}

TEST(StepController, SimultaneousTipTiltReference) {
  Chain c(0.5 * kDeg, 1.0);
  Message<GimbalTipTiltRefMsgPayload> ref;
  GimbalTipTiltRefMsgPayload r;
  r.tipRef = -20.0 * kDeg;
  r.tiltRef = 3.0 * kDeg;
  ref.write(r, 0, 0);
  c.ctrl.tipTiltRefInMsg.subscribeTo(&ref);
  c.ctrl.config.order = StepController::MotorOrder::kSimultaneous;
  c.ctrl.config.table = shippedTable();
  c.ctrl.config.stepAngle = 0.5 * kDeg;
  c.reset();
  c.run(260 * kSec, kSec);
  const StepCountSolution& sol = c.ctrl.state().solution;
  ASSERT_TRUE(c.ctrl.state().hasSolution);
  EXPECT_GT(sol.steps1, 0);
  EXPECT_GT(sol.steps2, 0);
  EXPECT_EQ(firstStart(c.m2), 0u);
  EXPECT_NEAR(c.m1.stepperMotorOutMsg.read().theta, sol.theta1Final, kTolClosedForm);
  EXPECT_NEAR(c.m2.stepperMotorOutMsg.read().theta, sol.theta2Final, kTolClosedForm);
}

}  // namespace
}  // namespace gimbalkit
