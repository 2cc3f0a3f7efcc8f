// The whole single-axis chain in the scheduler: StepperMotor -> SingleAxisProfiler ->
// SpacecraftHubDynamics (the existing single prescribed body) in kExact through
// prescribedRotationProfileOutMsg, free hub, fuzzed frames: momentum conserved to round-off
// while the drive turns back and forth, where sampled coupling drifts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "../dynamics/dynamics_test_util.h"
#include "../dynamics/module_test_util.h"
#include "framework/scheduler.h"
#include "modules/hub_dynamics_module.h"
#include "modules/single_axis_profiler.h"
#include "modules/stepper_motor.h"

namespace gimbalkit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kTolMomentum = 1e-11;  // relative to the peak momentum exchanged

struct Chain {
  Simulation sim;
  StepperMotor motor;
  SingleAxisProfiler drive;
  SpacecraftHubDynamics hub;
  Message<MotorStepCommandMsgPayload> cmd;

  Chain(unsigned seed, CouplingMode mode, uint64_t profilerPeriod, uint64_t dynamicsPeriod) {
    std::mt19937 rng(seed);
    HubDynamicsConfig c = testing::randomConfig(rng);  // non-identity mount, offsets everywhere
    c.mu = 0.0;
    motor.config.stepAngle = 1.8 * kDeg;
    motor.config.stepTime = 0.5300000017;  // [s] no multiple of either period
    motor.config.thetaInit = 0.7;
    motor.motorStepCommandInMsg.subscribeTo(&cmd);
    drive.config.hingeAxis_M = testing::randomVec(rng, 1.0);
    drive.config.gearRatio = 4.0;
    drive.config.sigma_P0M = Vec3(0.2, -0.1, 0.3);
    drive.config.profileHorizon = 1e-9 * static_cast<double>(profilerPeriod + dynamicsPeriod);
    drive.motorProfileInMsg.subscribeTo(&motor.stepperMotorProfileOutMsg);
    testing::addBodies(hub, c);
    hub.config.couplingMode = mode;
    hub.config.sigma_BNInit = Vec3(0.1, -0.2, 0.3);
    PrescribedBodyPorts& platform = hub.body(0);
    platform.prescribedRotationProfileInMsg.subscribeTo(&drive.prescribedRotationProfileOutMsg);
    platform.prescribedRotationInMsg.subscribeTo(&drive.prescribedRotationOutMsg);
    platform.prescribedTranslationInMsg.subscribeTo(&drive.prescribedTranslationOutMsg);
    sim.CreateNewProcess("fsw", 10).addTask(sim.CreateNewTask("drive", profilerPeriod));
    sim.CreateNewProcess("dyn", 0).addTask(sim.CreateNewTask("dynamics", dynamicsPeriod));
    sim.AddModelToTask("drive", &motor, 20);
    sim.AddModelToTask("drive", &drive, 10);
    sim.AddModelToTask("dynamics", &hub);
  }
};

struct Drift {
  double h{0.0}, p{0.0};          // max |H_N(t) - H_N(0)|, |P_N(t) - P_N(0)|
  double hPeak{0.0}, pPeak{0.0};  // peak hub momentum (it starts at rest): the exchange
  // The hinge torque h_P . L the outputs report (actuatorTorque) against it computed here, and
  // its power against the joint power L . omega_PM_P.
  double torqueGap{0.0}, torquePeak{0.0}, powerGap{0.0}, powerPeak{0.0};
};

Drift runChain(CouplingMode mode, uint64_t dynamicsPeriod) {
  Chain c(1307, mode, 50'000'000, dynamicsPeriod);
  c.cmd.write({8}, 0, 0);
  c.sim.InitializeSimulation();
  const HubOutputs o0 = c.hub.state().outputs;
  Drift d;
  const uint64_t reverse = 5'000'000'000, end = 8'000'000'000;
  for (uint64_t t = 50'000'000; t <= end; t += 50'000'000) {
    if (t == reverse) c.cmd.write({-5}, 0, t);  // back, from rest
    c.sim.ConfigureStopTime(t);
    c.sim.ExecuteSimulation();
    const HubOutputs& o = c.hub.state().outputs;
    const BodyOutputs& platform = o.bodies[0];
    const HubConfig& hc = c.hub.model().config().hub;
    d.h = std::max(d.h, (o.H_N - o0.H_N).norm());
    d.p = std::max(d.p, (o.P_N - o0.P_N).norm());
    d.hPeak = std::max(d.hPeak, (hc.IHubPntBc_B * c.hub.state().hub.omega_BN_B).norm());
    d.pPeak = std::max(d.pPeak, hc.mHub * c.hub.state().hub.v_BN_N.norm());
    const Mat3 dcm_P0M = mrpToDcm(c.drive.config.sigma_P0M);
    const Vec3 h_P = dcm_P0M * c.drive.config.hingeAxis_M.normalized();  // fixed in P and P0
    const double hinge = h_P.dot(platform.jointTorquePntP_P);
    d.torqueGap = std::max(d.torqueGap, std::abs(platform.actuatorTorque - hinge));
    d.torquePeak = std::max(d.torquePeak, std::abs(hinge));
    d.powerGap = std::max(d.powerGap, std::abs(platform.jointTorquePower - platform.jointPower));
    d.powerPeak = std::max(d.powerPeak, std::abs(platform.jointPower));
  }
  EXPECT_EQ(c.hub.state().sampledFallbackSteps, 0u);
  // The drive ended where the motor says: (0.7 + 3 * 1.8 deg) / 4.
  EXPECT_NEAR(c.drive.state().output.theta, (0.7 + 3 * 1.8 * kDeg) / 4.0, 1e-14);
  return d;
}

TEST(SingleAxisCoupling, ExactCouplingConservesMomentumThroughTheDrive) {
  const Drift exact = runChain(CouplingMode::kExact, 5'000'000);
  EXPECT_GT(exact.hPeak, 1e-3);
  EXPECT_GT(exact.pPeak, 1e-4);
  EXPECT_LE(exact.h, kTolMomentum * exact.hPeak);
  EXPECT_LE(exact.p, kTolMomentum * exact.pPeak);
  // The drive's segments name the hinge as the joint: its torque and power reach the outputs.
  constexpr double kTolTorque = 1e-12;  // relative to the peak
  EXPECT_GT(exact.torquePeak, 0.0);
  EXPECT_LE(exact.torqueGap, kTolTorque * exact.torquePeak);
  EXPECT_GT(exact.powerPeak, 0.0);
  EXPECT_LE(exact.powerGap, kTolTorque * exact.powerPeak);
  std::printf("single-axis chain, kExact at 5 ms: |dH| = %.2e of %.2e, |dP| = %.2e of %.2e\n",
              exact.h, exact.hPeak, exact.p, exact.pPeak);
  // The same chain sampled: the steps' jumps fall inside the dynamics steps.
  const Drift sampled = runChain(CouplingMode::kSampled, 5'000'000);
  EXPECT_GT(sampled.h, 1e3 * exact.h);
  std::printf("single-axis chain, kSampled at 5 ms: |dH| = %.2e of %.2e\n", sampled.h,
              sampled.hPeak);
}

}  // namespace
}  // namespace gimbalkit
