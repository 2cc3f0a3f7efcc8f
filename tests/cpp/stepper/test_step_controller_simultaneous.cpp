// The simultaneous StepController with one motor idle (issue 27): the request lasts until the
// moving motor ends, whichever motor it is, and the plan check gives each motor its own counts
// (a one-sided tilt limit tells motor 1's steps from motor 2's on the shipped table).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "modules/step_controller.h"
#include "modules/stepper_motor.h"
#include "profiles/lookup_table.h"

namespace gimbalkit {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr uint64_t kSec = 1000000000ULL;
constexpr uint64_t kMs = 1000000ULL;

// Controller and two motors, run in priority order (controller first) as the scheduler does.
struct SimultaneousChain {
  StepController ctrl{};
  StepperMotor m1{};
  StepperMotor m2{};

  SimultaneousChain(int steps1, int steps2) {
    ctrl.ModelTag = "ctrl";
    ctrl.config.order = StepController::MotorOrder::kSimultaneous;
    ctrl.config.motor1Steps = steps1;
    ctrl.config.motor2Steps = steps2;
    for (StepperMotor* m : {&m1, &m2}) {
      m->config.stepAngle = 0.5 * kDeg;
      m->config.stepTime = 1.0;
    }
    m1.motorStepCommandInMsg.subscribeTo(&ctrl.motor1StepCommandOutMsg);
    m2.motorStepCommandInMsg.subscribeTo(&ctrl.motor2StepCommandOutMsg);
    ctrl.motor1ProfileInMsg.subscribeTo(&m1.stepperMotorProfileOutMsg);
    ctrl.motor2ProfileInMsg.subscribeTo(&m2.stepperMotorProfileOutMsg);
  }
  void reset() {
    ctrl.Reset(0);
    m1.Reset(0);
    m2.Reset(0);
  }
  void tick(uint64_t t) {
    ctrl.UpdateState(t);
    m1.UpdateState(t);
    m2.UpdateState(t);
  }
};

std::shared_ptr<const LookupTable> shippedTable() {
  static const auto table = std::make_shared<const LookupTable>(LookupTable::fromFile(
      std::string(GK_SOURCE_DIR) + "/python/gimbalkit/data/default_gimbal_table.csv"));
  return table;
}

TEST(StepControllerSimultaneous, OneMotorIdleRequestLastsUntilTheOtherEnds) {
  // (10, 0) and (0, 10): 10 one-second steps of the moving motor, the other never moves.
  for (const int moving : {1, 2}) {
    SimultaneousChain c(moving == 1 ? 10 : 0, moving == 2 ? 10 : 0);
    c.reset();
    const StepperMotor& mover = moving == 1 ? c.m1 : c.m2;
    for (uint64_t t = 0; t < 10 * kSec; t += 100 * kMs) {
      c.tick(t);
      ASSERT_EQ(c.ctrl.state().phase, StepController::Phase::kBoth)
          << "motor " << moving << " moving, t = " << t << " ns";
      ASSERT_TRUE(mover.stepperMotorProfileOutMsg.read().moving) << "t = " << t << " ns";
    }
    c.tick(10 * kSec);  // the last step ends here
    EXPECT_EQ(c.ctrl.state().phase, StepController::Phase::kIdle) << "motor " << moving;
    EXPECT_EQ(mover.profile().motionEndTime(), 10 * kSec) << "motor " << moving;
    EXPECT_EQ(mover.stepperMotorOutMsg.read().stepCount, 10) << "motor " << moving;
  }
}

TEST(StepControllerSimultaneous, PlanCheckGivesEachMotorItsOwnCounts) {
  // On the shipped table motor 1's 256 steps alone tilt the gimbal to about +30 deg and motor
  // 2's alone to a negative tilt: a tilt limit of [-10, 60] deg accepts the first and rejects
  // the second, so the check cannot have the motors swapped.
  TipTiltLimits limits;
  limits.tiltMin = -10 * kDeg;
  limits.tiltMax = 60 * kDeg;
  for (const int moving : {1, 2}) {
    SimultaneousChain c(moving == 1 ? 256 : 0, moving == 2 ? 256 : 0);
    c.ctrl.config.table = shippedTable();
    c.ctrl.config.stepAngle = 0.5 * kDeg;
    c.ctrl.config.limits = limits;
    c.reset();
    if (moving == 1) {
      EXPECT_NO_THROW(c.tick(0));
      EXPECT_EQ(c.ctrl.state().commandsWritten, 2);
      EXPECT_EQ(c.ctrl.state().phase, StepController::Phase::kBoth);
    } else {
      try {
        c.tick(0);
        ADD_FAILURE() << "(0, 256) leaves the tilt limit [-10, 60] deg but was started";
      } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("steps (0, 256), both motors at once"), std::string::npos) << what;
        EXPECT_NE(what.find("leaves the limits"), std::string::npos) << what;
      }
      EXPECT_EQ(c.ctrl.state().commandsWritten, 0);
      EXPECT_FALSE(c.m2.stepperMotorProfileOutMsg.read().moving);
    }
  }
}

}  // namespace
}  // namespace gimbalkit
