#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

#include "modules/stepper_motor.h"
#include "stepper_reference.h"
#include "stepper_test_util.h"

namespace gimbalkit {
namespace {

using namespace test;  // RefSchedule, RefKin, resetError, kDeg, kSec, kMs, kTolClosedForm

// A motor with its command message, driven tick by tick as a scheduler would.
struct Rig {
  StepperMotor motor{};
  Message<MotorStepCommandMsgPayload> cmd{};

  Rig(double theta0, double stepAngle, double stepTime) {
    motor.ModelTag = "motor";
    motor.config.thetaInit = theta0;
    motor.config.stepAngle = stepAngle;
    motor.config.stepTime = stepTime;
    motor.motorStepCommandInMsg.subscribeTo(&cmd);
  }
  void send(int steps, uint64_t t) {
    MotorStepCommandMsgPayload p;
    p.stepsCommanded = steps;
    cmd.write(p, 0, t);
  }
};

void expectOutput(const StepperMotor& motor, const RefKin& r, uint64_t t) {
  const StepperMotorMsgPayload& out = motor.stepperMotorOutMsg.read();
  ASSERT_EQ(motor.stepperMotorOutMsg.timeWritten(), t);
  EXPECT_NEAR(out.theta, r.theta, kTolClosedForm) << "t = " << t << " ns";
  EXPECT_NEAR(out.thetaDot, r.thetaDot, kTolClosedForm) << "t = " << t << " ns";
  EXPECT_NEAR(out.thetaDDot, r.thetaDDot, kTolClosedForm) << "t = " << t << " ns";
  const StepperMotorProfileMsgPayload& prof = motor.stepperMotorProfileOutMsg.read();
  EXPECT_EQ(prof.stepPosition, r.position) << "t = " << t << " ns";
  EXPECT_EQ(prof.moving, r.moving ? 1 : 0) << "t = " << t << " ns";
}

// ---- configuration ----------------------------------------------------------------------------

TEST(StepperMotor, ResetValidatesConfigAndPort) {
  Rig rig(0.0, 0.5 * kDeg, 1.0);
  rig.motor.ModelTag = "m1";
  rig.motor.config.stepAngle = -0.1;
  EXPECT_NE(resetError(rig.motor).find("m1 config: stepAngle"), std::string::npos);
  rig.motor.config.stepAngle = 0.5 * kDeg;
  rig.motor.config.thetaDDotMax = 2.0 * kDeg;  // both set
  EXPECT_NE(resetError(rig.motor).find("exactly one of stepTime"), std::string::npos);
  rig.motor.config.stepTime = 0.0;
  EXPECT_EQ(resetError(rig.motor), "no throw");
  EXPECT_EQ(rig.motor.params().stepNanos(), kSec);  // Eq. 2, Table 4
  rig.motor.config.thetaDDotMax = 0.0;
  EXPECT_NE(resetError(rig.motor).find("exactly one"), std::string::npos);
  rig.motor.config.stepTime = NAN;
  EXPECT_NE(resetError(rig.motor).find("stepTime"), std::string::npos);
  rig.motor.config.stepTime = 1.0;
  rig.motor.config.thetaInit = INFINITY;
  EXPECT_NE(resetError(rig.motor).find("thetaInit"), std::string::npos);

  StepperMotor loose;
  loose.ModelTag = "loose";
  loose.config.stepAngle = 0.01;
  loose.config.stepTime = 1.0;
  const std::string e = resetError(loose);
  EXPECT_NE(e.find("loose.motorStepCommandInMsg"), std::string::npos) << e;
  EXPECT_THROW(loose.UpdateState(0), std::runtime_error);  // never reset
}

TEST(StepperMotor, ConfigIsReadOnlyAfterReset) {
  Rig rig(0.0, 0.5 * kDeg, 1.0);
  rig.motor.Reset(0);
  rig.motor.UpdateState(0);
  rig.motor.config.stepTime = 2.0;
  EXPECT_THROW(rig.motor.UpdateState(kSec), std::runtime_error);
  rig.motor.config.stepTime = 1.0;
  EXPECT_NO_THROW(rig.motor.UpdateState(kSec));
  EXPECT_THROW(rig.motor.UpdateState(kSec / 2), std::invalid_argument);  // time went back
}

TEST(StepperMotor, ResetWritesTheRestStateAndCommandsBeforeTheFirstTickCount) {
  Rig rig(3.0 * kDeg, 0.5 * kDeg, 1.0);
  rig.send(2, 0);  // before Reset and the first tick
  rig.motor.Reset(0);
  EXPECT_TRUE(rig.motor.stepperMotorOutMsg.isWritten());
  EXPECT_EQ(rig.motor.stepperMotorOutMsg.read().theta, 3.0 * kDeg);
  const StepperMotorProfileMsgPayload p0 = rig.motor.stepperMotorProfileOutMsg.read();
  EXPECT_EQ(p0.stepDuration, kSec);
  EXPECT_EQ(p0.stepsRemaining, 0);
  EXPECT_EQ(p0.moving, 0);
  rig.motor.UpdateState(0);
  EXPECT_EQ(rig.motor.stepperMotorOutMsg.read().stepsCommanded, 2);
  EXPECT_GT(rig.motor.stepperMotorOutMsg.read().thetaDDot, 0.0);  // right limit at t = 0
  // The same message seen again is not a new command.
  rig.motor.UpdateState(kSec / 2);
  rig.motor.UpdateState(2 * kSec);
  EXPECT_EQ(rig.motor.stepperMotorOutMsg.read().theta, 3.0 * kDeg + 2 * (0.5 * kDeg));
  EXPECT_EQ(rig.motor.stepperMotorOutMsg.read().stepCount, 2);
  EXPECT_EQ(rig.motor.stepperMotorOutMsg.read().thetaDDot, 0.0);
}

TEST(StepperMotor, ProfileMessageFields) {
  Rig rig(0.0, 0.5 * kDeg, 1.0);
  rig.motor.Reset(0);
  rig.send(-4, 0);
  rig.motor.UpdateState(0);
  rig.motor.UpdateState(1500 * kMs);
  const StepperMotorProfileMsgPayload p = rig.motor.stepperMotorProfileOutMsg.read();
  EXPECT_EQ(p.stepPosition, -1);
  EXPECT_EQ(p.moving, 1);
  EXPECT_EQ(p.stepStartTime, kSec);
  EXPECT_EQ(p.stepDuration, kSec);
  EXPECT_EQ(p.thetaStepStart, -0.5 * kDeg);
  EXPECT_EQ(p.stepAngle, -0.5 * kDeg);
  EXPECT_EQ(p.stepsRemaining, 3);
  EXPECT_EQ(p.stepsPending, 0);
  rig.send(2, 1700 * kMs);  // mid step: pending until 2 s
  rig.motor.UpdateState(1700 * kMs);
  const StepperMotorProfileMsgPayload q = rig.motor.stepperMotorProfileOutMsg.read();
  EXPECT_EQ(q.stepsRemaining, 1);
  EXPECT_EQ(q.stepsPending, 2);
  EXPECT_EQ(motionEndTime(motionFromPayload(q)), 4 * kSec);
  // Round trip payload <-> description.
  const StepperMotorProfileMsgPayload r = toProfilePayload(motionFromPayload(q));
  EXPECT_EQ(r.stepStartTime, q.stepStartTime);
  EXPECT_EQ(r.thetaStepStart, q.thetaStepStart);
  EXPECT_EQ(r.stepsPending, q.stepsPending);
  EXPECT_EQ(r.stepPosition, q.stepPosition);
}

// ---- the full matrix -------------------------------------------------------------------------

// (initial angle [deg], first command, second command, step angle [deg], step time [s])
using MatrixCase = std::tuple<double, int, int, double, double>;

class StepperMotorMatrix : public ::testing::TestWithParam<MatrixCase> {};

TEST_P(StepperMotorMatrix, MatchesClosedFormAtEveryTick) {
  const auto [theta0Deg, n1, n2, stepDeg, stepTime] = GetParam();
  const double theta0 = theta0Deg * kDeg, dtheta = stepDeg * kDeg;
  constexpr uint64_t kPeriod = 50 * kMs;  // hits every start, switch and end: right limits
  const uint64_t dt = static_cast<uint64_t>(std::llround(stepTime * 1e9));
  // Second command: mid step (2 ticks into step |n1|/2) and after the first motion and a rest.
  for (bool midStep : {true, false}) {
    Rig rig(theta0, dtheta, stepTime);
    RefSchedule ref(theta0, dtheta, dt);
    const uint64_t arrival = (midStep && n1 != 0)
                                 ? static_cast<uint64_t>(std::abs(n1) / 2) * dt + 2 * kPeriod
                                 : static_cast<uint64_t>(std::abs(n1)) * dt + 10 * kPeriod;
    rig.send(n1, 0);
    ref.command(n1, 0);
    rig.motor.Reset(0);
    bool sent = false;
    uint64_t stop = 0;
    for (uint64_t t = 0; !sent || t <= stop; t += kPeriod) {
      if (!sent && t == arrival) {
        rig.send(n2, t);
        ref.command(n2, t);
        sent = true;
        stop = ref.end() + 4 * kPeriod;
        if (midStep && n1 != 0) {  // the new command waits for the step in progress
          EXPECT_GT(ref.steps().empty() ? 0 : ref.end(), t);
        }
      }
      rig.motor.UpdateState(t);
      expectOutput(rig.motor, ref.at(t), t);
      if (HasFailure()) return;
    }
    const StepperMotorMsgPayload out = rig.motor.stepperMotorOutMsg.read();
    const int taken1 = (midStep && n1 != 0) ? std::abs(n1) / 2 + 1 : std::abs(n1);
    const int sign1 = n1 < 0 ? -1 : 1;
    EXPECT_NEAR(out.theta, theta0 + (sign1 * taken1 + n2) * dtheta, kTolClosedForm);
    EXPECT_EQ(out.thetaDot, 0.0);
    EXPECT_EQ(out.thetaDDot, 0.0);
    EXPECT_EQ(out.stepsCommanded, n2);
    EXPECT_EQ(out.stepCount, n2);
  }
}

INSTANTIATE_TEST_SUITE_P(AllCombinations, StepperMotorMatrix,
                         ::testing::Combine(::testing::Values(0.0, 10.0, -5.0),
                                            ::testing::Values(0, 10, -15),
                                            ::testing::Values(0, 10, -15),
                                            ::testing::Values(0.1, 0.5, 1.0),
                                            ::testing::Values(0.3, 0.5, 1.0)));

// ---- interruptions and sampling ---------------------------------------------------------------

TEST(StepperMotor, InterruptionAtFractionsOfAStep) {
  const double dtheta = 0.5 * kDeg;
  constexpr uint64_t kPeriod = 250 * kMs;  // a quarter step
  for (int q = 0; q <= 4; ++q) {           // fractions 0, 0.25, 0.5, 0.75, 1 of step 2
    Rig rig(0.0, dtheta, 1.0);
    RefSchedule ref(0.0, dtheta, kSec);
    rig.motor.Reset(0);
    rig.send(6, 0);
    ref.command(6, 0);
    const uint64_t arrival = 2 * kSec + static_cast<uint64_t>(q) * kPeriod;
    for (uint64_t t = 0; t <= 12 * kSec; t += kPeriod) {
      if (t == arrival) {
        rig.send(-2, t);
        ref.command(-2, t);
      }
      rig.motor.UpdateState(t);
      expectOutput(rig.motor, ref.at(t), t);
    }
    const int taken = q == 0 ? 2 : 3;
    EXPECT_NEAR(rig.motor.stepperMotorOutMsg.read().theta, (taken - 2) * dtheta, kTolClosedForm);
    // The second command starts at the arrival on a boundary, else at the end of step 2 (3 s).
    const StepperProfile::Run& second = rig.motor.profile().runs().back();
    EXPECT_EQ(second.start, (q == 0 || q == 4) ? arrival : 3 * kSec) << q;
  }
}

TEST(StepperMotor, ZeroCommandStopsAtTheEndOfTheStepInProgress) {
  Rig rig(0.0, 1.0 * kDeg, 1.0);
  rig.motor.Reset(0);
  rig.send(5, 0);
  rig.motor.UpdateState(0);
  rig.send(0, 2300 * kMs);
  rig.motor.UpdateState(2300 * kMs);
  EXPECT_EQ(rig.motor.stepperMotorOutMsg.read().stepsCommanded, 5);  // still stepping
  EXPECT_NE(rig.motor.stepperMotorOutMsg.read().thetaDot, 0.0);
  rig.motor.UpdateState(2900 * kMs);
  EXPECT_NE(rig.motor.stepperMotorOutMsg.read().thetaDot, 0.0);
  rig.motor.UpdateState(3 * kSec);
  const StepperMotorMsgPayload out = rig.motor.stepperMotorOutMsg.read();
  EXPECT_EQ(out.theta, 3.0 * kDeg);
  EXPECT_EQ(out.thetaDot, 0.0);
  EXPECT_EQ(out.thetaDDot, 0.0);
  EXPECT_EQ(out.stepsCommanded, 0);
  rig.motor.UpdateState(10 * kSec);
  EXPECT_EQ(rig.motor.stepperMotorOutMsg.read().theta, 3.0 * kDeg);
}

TEST(StepperMotor, StepTimeNotAMultipleOfTheTaskPeriod) {
  // 0.3 s steps on a 0.07 s task: the second command starts at the step's end (0.6 s), not at
  // the next tick (0.63 s), and every output is the closed form at its tick.
  const double dtheta = 0.1 * kDeg;
  constexpr uint64_t kPeriod = 70 * kMs;
  Rig rig(10.0 * kDeg, dtheta, 0.3);
  RefSchedule ref(10.0 * kDeg, dtheta, 300 * kMs);
  rig.motor.Reset(0);
  rig.send(10, 0);
  ref.command(10, 0);
  for (uint64_t t = 0; t <= 6 * kSec; t += kPeriod) {
    if (t == 7 * kPeriod) {
      rig.send(-7, t);
      ref.command(-7, t);
    }
    rig.motor.UpdateState(t);
    expectOutput(rig.motor, ref.at(t), t);
  }
  EXPECT_EQ(rig.motor.profile().runs().back().start, 600 * kMs);
  EXPECT_NEAR(rig.motor.stepperMotorOutMsg.read().theta, 10.0 * kDeg - 5 * dtheta, kTolClosedForm);
}

// ---- time-tagged commands ---------------------------------------------------------------------

TEST(StepperMotor, ACommandWrittenForALaterTimeStartsThenExactly) {
  // 0.3 s steps on a 0.1 s task; a command tagged 12345678 ns between ticks: it waits as the
  // pending run (described from the first update on) and starts at its tag, not at a tick.
  const double dtheta = 0.5 * kDeg, theta0 = 2.0 * kDeg;
  constexpr uint64_t kPeriod = 100 * kMs;
  const uint64_t tag = 12345678, dt = 300 * kMs;
  Rig rig(theta0, dtheta, 0.3);
  RefSchedule ref(theta0, dtheta, dt);
  rig.send(4, tag);  // written before the run, for its start
  ref.command(4, tag);
  rig.motor.Reset(0);
  for (uint64_t t = 0; t <= 2 * kSec; t += kPeriod) {
    rig.motor.UpdateState(t);
    expectOutput(rig.motor, ref.at(t), t);
  }
  EXPECT_EQ(rig.motor.profile().runs().back().start, tag);
  // The description written at t = 0 holds the whole motion: the first step's switch at
  // tag + dt / 2 is half a step on (the closed form, Eq. 4a).
  Rig again(theta0, dtheta, 0.3);
  again.send(4, tag);
  again.motor.Reset(0);
  again.motor.UpdateState(0);
  const StepperMotorProfileMsgPayload p = again.motor.stepperMotorProfileOutMsg.read();
  EXPECT_EQ(p.stepsRemaining, 0);
  EXPECT_EQ(p.stepsPending, 4);
  EXPECT_EQ(p.stepsPendingStart, tag);
  const StepperMotion m = motionFromPayload(p);
  EXPECT_NEAR(evaluateMotion(m, tag + dt / 2).theta, theta0 + dtheta / 2.0, kTolClosedForm);
  EXPECT_EQ(evaluateMotion(m, tag, Limit::kLeft).thetaDDot, 0.0);
  EXPECT_EQ(motionEndTime(m), tag + 4 * dt);
  EXPECT_EQ(toProfilePayload(m).stepsPendingStart, tag);               // round trip
  EXPECT_EQ(again.motor.stepperMotorOutMsg.read().stepsCommanded, 0);  // not started yet
}

TEST(StepperMotor, ANewerCommandWithdrawsTheWaitingOne) {
  const double dtheta = 0.5 * kDeg;
  constexpr uint64_t kPeriod = 100 * kMs;
  Rig rig(0.0, dtheta, 1.0);
  RefSchedule ref(0.0, dtheta, kSec);
  rig.motor.Reset(0);
  rig.send(3, 0);
  ref.command(3, 0);
  for (uint64_t t = 0; t <= 8 * kSec; t += kPeriod) {
    if (t == 500 * kMs) rig.send(5, 4 * kSec + 1234);  // waits past the run in progress
    if (t == 1500 * kMs) {                             // withdraws it: a tagged -2 instead
      rig.send(-2, 2 * kSec + 50 * kMs);
      ref.command(-2, 2 * kSec + 50 * kMs);
    }
    rig.motor.UpdateState(t);
    expectOutput(rig.motor, ref.at(t), t);
    if (HasFailure()) return;
  }
  // 3 steps, stopped after 2 when -2 arrived mid step 2, then back 2: at the start.
  EXPECT_NEAR(rig.motor.stepperMotorOutMsg.read().theta, (3 - 2) * dtheta, kTolClosedForm);
  EXPECT_EQ(rig.motor.profile().motionEndTime(), 5 * kSec);
}

TEST(StepperMotor, ACommandTaggedNowOrEarlierArrivesAtTheUpdate) {
  // timeWritten at or before the update time: the untagged behaviour (arrival = update time).
  for (uint64_t written : {700 * kMs, 650 * kMs}) {
    Rig rig(0.0, 0.5 * kDeg, 0.3);
    RefSchedule ref(0.0, 0.5 * kDeg, 300 * kMs);
    rig.motor.Reset(0);
    rig.send(3, 0);
    ref.command(3, 0);
    rig.motor.UpdateState(0);
    rig.send(-1, written);
    ref.command(-1, 700 * kMs);
    for (uint64_t t = 700 * kMs; t <= 3 * kSec; t += 50 * kMs) {
      rig.motor.UpdateState(t);
      expectOutput(rig.motor, ref.at(t), t);
    }
    EXPECT_EQ(rig.motor.profile().runs().back().start, 900 * kMs) << written;
  }
}

TEST(StepperMotor, AScheduleNoDescriptionHoldsNamesTheModuleAndPort) {
  Rig rig(0.0, 0.5 * kDeg, 1.0);
  rig.motor.ModelTag = "arrayMotor";
  rig.motor.Reset(0);
  rig.send(3, 0);
  rig.motor.UpdateState(0);
  rig.send(2, 500 * kMs);  // pending from 1 s
  rig.motor.UpdateState(500 * kMs);
  rig.send(1, 1500 * kMs);  // tagged after that pending start: three runs
  try {
    rig.motor.UpdateState(600 * kMs);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("arrayMotor: motorStepCommandInMsg: "), std::string::npos) << what;
    EXPECT_NE(what.find("1500000000 ns"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace gimbalkit
