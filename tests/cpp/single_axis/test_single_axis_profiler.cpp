// The SingleAxisProfiler module in the scheduler: StepperMotor -> SingleAxisProfiler, outputs at
// every tick against the pure core, the profile payload against the core inside its window,
// motor-state input, limits, consistency and config errors.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "../common_test_util.h"
#include "framework/scheduler.h"
#include "framework/sim_time.h"
#include "modules/prescribed_profile.h"
#include "modules/single_axis_profiler.h"
#include "modules/stepper_motor.h"

namespace gimbalkit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr uint64_t kSec = 1000000000ULL;
constexpr double kTolProfile = 1e-14;  // profile payload vs the core at the same time

Vec3 vec(const double (&a)[3]) { return Vec3(a[0], a[1], a[2]); }

// A solar-array drive: 1.8 deg motor steps through a 50:1 gear about a tilted hinge, a step
// time that is no multiple of the tasks' periods.
struct Rig {
  Simulation sim;
  StepperMotor motor;
  SingleAxisProfiler profiler;
  Message<MotorStepCommandMsgPayload> cmd;

  explicit Rig(uint64_t period = 100'000'000, bool motorState = true,
               SingleAxisProfiler::MotorInput input = SingleAxisProfiler::MotorInput::kProfile) {
    motor.ModelTag = "saMotor";
    motor.config.stepAngle = 1.8 * kDeg;
    motor.config.stepTime = 0.730000013;
    motor.config.thetaInit = 3.0 * kDeg;
    motor.motorStepCommandInMsg.subscribeTo(&cmd);
    profiler.ModelTag = "arrayDrive";
    profiler.config.hingeAxis_M = Vec3(0.0, 2.0, 1.0);
    profiler.config.gearRatio = 50.0;
    profiler.config.sigma_P0M = Vec3(0.1, 0.2, -0.3);
    profiler.config.profileHorizon = 1e-9 * static_cast<double>(period);
    profiler.config.motorInput = input;
    if (input == SingleAxisProfiler::MotorInput::kProfile) {
      profiler.motorProfileInMsg.subscribeTo(&motor.stepperMotorProfileOutMsg);
    }
    if (motorState) profiler.motorInMsg.subscribeTo(&motor.stepperMotorOutMsg);
    sim.CreateNewProcess("fsw", 10).addTask(sim.CreateNewTask("drive", period));
    sim.AddModelToTask("drive", &motor, 20);
    sim.AddModelToTask("drive", &profiler, 10);
  }
  void runTo(uint64_t t) {
    sim.ConfigureStopTime(t);
    sim.ExecuteSimulation();
  }
  StepperMotion motion() const { return motionFromPayload(motor.stepperMotorProfileOutMsg.read()); }
};

TEST(SingleAxisProfiler, OutputsEqualTheCoreAtEveryTickAndTheProfileBetween) {
  Rig rig;
  rig.cmd.write({37}, 0, 0);
  rig.sim.InitializeSimulation();
  ASSERT_TRUE(rig.profiler.prescribedRotationOutMsg.isWritten());  // by Reset
  const SingleAxisDrive& drive = rig.profiler.drive();
  EXPECT_EQ(drive.hingeAxis_M(), Vec3(0.0, 2.0, 1.0).normalized());
  int checked = 0;
  for (uint64_t t = 0; t <= 30 * kSec; t += 100'000'000) {
    rig.runTo(t);
    const StepperMotion m = rig.motion();
    const SingleAxisState s = evaluateSingleAxis(drive, m, t);
    const PrescribedRotationMsgPayload& rot = rig.profiler.prescribedRotationOutMsg.read();
    EXPECT_EQ(vec(rot.sigma_PM), s.rotation.sigma_PM) << t;
    EXPECT_EQ(vec(rot.omega_PM_P), s.rotation.omega_PM_P) << t;
    EXPECT_EQ(vec(rot.omegaPrime_PM_P), s.rotation.omegaPrime_PM_P) << t;
    EXPECT_EQ(vec(rig.profiler.prescribedTranslationOutMsg.read().r_PM_M).norm(), 0.0);
    const HingedRigidBodyMsgPayload& joint = rig.profiler.hingedRigidBodyOutMsg.read();
    const StepperMotorMsgPayload& mot = rig.motor.stepperMotorOutMsg.read();
    // (the motor's state comes from its history, the profiler's from the description: the
    // same angle to the last bit or so)
    EXPECT_NEAR(joint.theta, mot.theta / 50.0, kTolProfile) << t;
    EXPECT_NEAR(joint.thetaDot, mot.thetaDot / 50.0, kTolProfile) << t;
    EXPECT_EQ(joint.theta, s.theta) << t;
    EXPECT_EQ(joint.thetaDot, s.thetaDot) << t;
    EXPECT_EQ(rig.profiler.hingedRigidBodyOutMsg.timeWritten(), t);
    const PrescribedRotationProfileMsgPayload& prof =
        rig.profiler.prescribedRotationProfileOutMsg.read();
    EXPECT_EQ(prof.validFrom, t);
    EXPECT_EQ(prof.validUntil, t + 100'000'000);
    for (const double frac : {0.0, 0.21, 0.5, 0.93, 1.0}) {
      const uint64_t tq = t + static_cast<uint64_t>(frac * 1e8);
      const RotationState p = evaluatePrescribedProfile(prof, nano2sec(tq));
      const SingleAxisState c = evaluateSingleAxis(drive, m, tq);
      EXPECT_LE((p.dcm_PM - c.rotation.dcm_PM).cwiseAbs().maxCoeff(), kTolProfile) << tq;
      EXPECT_LE((p.omega_PM_P - c.rotation.omega_PM_P).norm(), kTolProfile) << tq;
      EXPECT_LE((p.omegaPrime_PM_P - c.rotation.omegaPrime_PM_P).norm(), kTolProfile) << tq;
    }
    for (int k = 0; k < prof.numSegments; ++k) {  // the motor's own step times, in ns
      const PrescribedRotationSegmentPayload& seg = prof.segments[k];
      EXPECT_EQ(seg.tf - seg.t0, 730000013u);
      EXPECT_EQ((seg.t0 - 0) % 730000013u, 0u);
      EXPECT_EQ(vec(seg.axis_P), drive.hingeAxis_P());
      EXPECT_EQ(seg.phiRef, 1.8 * kDeg / 50.0);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 301);
  // 37 steps end at 37 * 0.730000013 s; the joint rests at (3 + 37 * 1.8) deg / 50.
  EXPECT_NEAR(rig.profiler.state().output.theta, (3.0 * kDeg + 37 * (1.8 * kDeg)) / 50.0,
              kTolProfile);
  EXPECT_EQ(rig.profiler.state().output.thetaDot, 0.0);
  EXPECT_EQ(rig.profiler.prescribedRotationProfileOutMsg.read().numSegments, 0);
}

TEST(SingleAxisProfiler, MotorStateInputGivesTheSameSamples) {
  Rig exact;
  Rig sampled(100'000'000, true, SingleAxisProfiler::MotorInput::kState);
  for (Rig* r : {&exact, &sampled}) {
    r->cmd.write({-9}, 0, 0);
    r->sim.InitializeSimulation();
  }
  for (uint64_t t = 0; t <= 8 * kSec; t += 100'000'000) {
    exact.runTo(t);
    sampled.runTo(t);
    const auto& a = exact.profiler.prescribedRotationOutMsg.read();
    const auto& b = sampled.profiler.prescribedRotationOutMsg.read();
    EXPECT_LE((vec(a.sigma_PM) - vec(b.sigma_PM)).norm(), kTolProfile) << t;
    EXPECT_LE((vec(a.omega_PM_P) - vec(b.omega_PM_P)).norm(), kTolProfile) << t;
    EXPECT_LE((vec(a.omegaPrime_PM_P) - vec(b.omegaPrime_PM_P)).norm(), kTolProfile) << t;
  }
  EXPECT_TRUE(exact.profiler.prescribedRotationProfileOutMsg.isWritten());
  EXPECT_FALSE(sampled.profiler.prescribedRotationProfileOutMsg.isWritten());  // no analytic motion
}

std::string resetError(Rig& rig) {
  try {
    rig.sim.InitializeSimulation();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SingleAxisProfiler, ResetNamesTheBadConfigValue) {
  {
    Rig rig;
    rig.profiler.config.hingeAxis_M = Vec3::Zero();
    const std::string e = resetError(rig);
    EXPECT_NE(e.find("arrayDrive config: hingeAxis_M"), std::string::npos) << e;
    EXPECT_NE(e.find("[0, 0, 0]"), std::string::npos) << e;
  }
  for (const double g : {0.0, -50.0, static_cast<double>(INFINITY), std::nan("")}) {
    Rig rig;
    rig.profiler.config.gearRatio = g;
    const std::string e = resetError(rig);
    EXPECT_NE(e.find("gearRatio"), std::string::npos) << e;
  }
  for (const double h : {0.0, -1.0, std::nan(""), 1e-12}) {
    Rig rig;
    rig.profiler.config.profileHorizon = h;
    const std::string e = resetError(rig);
    EXPECT_NE(e.find("profileHorizon"), std::string::npos) << e;
  }
  {
    Rig rig;
    rig.profiler.config.limits = {1.0, 0.0};
    EXPECT_NE(resetError(rig).find("thetaMin <= thetaMax"), std::string::npos);
  }
  {
    Rig rig;
    rig.profiler.config.sigma_P0M = Vec3(0.0, 0.0, std::nan(""));
    EXPECT_NE(resetError(rig).find("sigma_P0M"), std::string::npos);
  }
  {
    SingleAxisProfiler p;
    p.config.hingeAxis_M = Vec3::UnitZ();
    try {
      p.Reset(0);
      ADD_FAILURE() << "an unconnected profile input must throw";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("motorProfileInMsg"), std::string::npos) << e.what();
    }
    p.config.motorInput = SingleAxisProfiler::MotorInput::kState;
    EXPECT_THROW(p.Reset(0), std::runtime_error);  // motorInMsg not connected
    EXPECT_THROW(p.drive(), std::runtime_error);   // never reset
  }
  {
    Rig rig;
    rig.sim.InitializeSimulation();
    rig.profiler.config.gearRatio = 10.0;
    EXPECT_THROW(rig.runTo(kSec), std::runtime_error);  // config is read-only after Reset
  }
}

TEST(SingleAxisProfiler, HorizonShorterThanThePeriodOrTooManyStepsThrows) {
  {
    Rig rig;
    rig.profiler.config.profileHorizon = 0.05;  // the task runs every 0.1 s
    rig.sim.InitializeSimulation();
    try {
      rig.runTo(kSec);
      ADD_FAILURE() << "a window short of the next update must throw";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("beyond the profileHorizon"), std::string::npos);
    }
  }
  {
    Rig rig;
    rig.motor.config.stepTime = 0.01;
    rig.profiler.config.profileHorizon = 1.0;  // 100 steps > kMaxProfileSegments
    rig.cmd.write({200}, 0, 0);
    try {
      rig.sim.InitializeSimulation();
      rig.runTo(kSec);
      ADD_FAILURE() << "a window of more than 64 steps must throw";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("kMaxProfileSegments"), std::string::npos);
    }
  }
}

TEST(SingleAxisProfiler, JointLimitsRejectOrFlagTheCommand) {
  const JointAngleLimits limits{-0.1, 20.0 * kDeg / 50.0};  // 20 deg of motor
  {
    Rig rig;
    rig.profiler.config.limits = limits;
    rig.sim.InitializeSimulation();
    rig.runTo(kSec);
    rig.cmd.write({30}, 0, kSec);  // 3 + 54 deg of motor: beyond at step 9
    const std::string w = test::thrownMessage([&] { rig.runTo(2 * kSec); });
    EXPECT_NE(w.find("arrayDrive: the commanded motion is rejected"), std::string::npos) << w;
    EXPECT_NE(w.find("step 9 "), std::string::npos) << w;
  }
  {
    Rig rig;
    rig.profiler.config.limits = limits;
    rig.profiler.config.limitAction = SingleAxisProfiler::LimitAction::kFlag;
    rig.sim.InitializeSimulation();
    rig.cmd.write({30}, 0, kSec);
    rig.runTo(10 * kSec);
    EXPECT_EQ(rig.profiler.state().limitViolationCount, 1);  // once per command
    EXPECT_NE(rig.profiler.state().lastLimitViolation.find("step 9 "), std::string::npos);
    rig.cmd.write({-2}, 0, 40 * kSec);  // a new command, still outside: counted again
    rig.runTo(42 * kSec);
    EXPECT_EQ(rig.profiler.state().limitViolationCount, 2);
  }
  {  // kState: each excursion counts once
    Rig rig(100'000'000, true, SingleAxisProfiler::MotorInput::kState);
    rig.profiler.config.limits = limits;
    rig.profiler.config.limitAction = SingleAxisProfiler::LimitAction::kFlag;
    rig.sim.InitializeSimulation();
    rig.cmd.write({30}, 0, 0);
    rig.runTo(30 * kSec);
    EXPECT_EQ(rig.profiler.state().limitViolationCount, 1);
    EXPECT_TRUE(rig.profiler.state().outsideLimits);
  }
}

TEST(SingleAxisProfiler, AMotorStateFromAnotherMotorIsCaught) {
  Rig rig(100'000'000, /*motorState=*/false);
  StepperMotor other;
  other.config.stepAngle = 1.8 * kDeg;
  other.config.stepTime = 0.5;
  Message<MotorStepCommandMsgPayload> otherCmd;
  other.motorStepCommandInMsg.subscribeTo(&otherCmd);
  rig.profiler.motorInMsg.subscribeTo(&other.stepperMotorOutMsg);
  rig.sim.AddModelToTask("drive", &other, 30);
  otherCmd.write({5}, 0, 0);
  try {
    rig.sim.InitializeSimulation();  // 0 rad against the drive motor's 3 deg
    rig.runTo(kSec);
    ADD_FAILURE() << "crossed wires must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("disagrees with motorProfileInMsg"), std::string::npos);
  }
}

}  // namespace
}  // namespace gimbalkit
