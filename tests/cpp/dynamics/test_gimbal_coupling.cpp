// The whole chain in the scheduler with the gimbal motion profile (issue 14): StepController
// (simultaneous or sequential) -> StepperMotor x2 -> GimbalProfiler (table or step-geodesic
// kinematics) -> SpacecraftHubDynamics, exactly coupled through GimbalMotionProfileMsgPayload.
// Momentum conservation (free hub, fuzzed frames), the paper's maneuver done simultaneously, node
// crossings while turning (velocity jumps), and the motor torques' power.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <utility>

#include "../gimbal/gimbal_test_util.h"
#include "dynamics_test_util.h"
#include "module_test_util.h"
#include "framework/scheduler.h"
#include "modules/gimbal_profiler.h"
#include "modules/hub_dynamics_module.h"
#include "modules/step_controller.h"
#include "modules/stepper_motor.h"

namespace gimbalkit {
namespace {

using test::kDeg;

constexpr double kTolMomentum = 1e-11;  // relative to the platform's peak relative momentum
constexpr double kTolPower = 1e-12;     // motor power vs joint power, relative to the peak
constexpr double kTolEndAttitude = 1e-14;

struct ChainOptions {
  GimbalKinematics kinematics{GimbalKinematics::kTable};
  StepController::MotorOrder order{StepController::MotorOrder::kSimultaneous};
  std::shared_ptr<const LookupTable> table{};
  std::shared_ptr<const LookupTable> hubTable{};  // the dynamics' table (default: table)
  double stepAngle{0.5 * kDeg};
  double stepTime{1.0};  // [s]
  double theta0[2]{0.0, 0.0};
  int steps[2]{256, 256};
  uint64_t profilerPeriod{100'000'000};
  uint64_t dynamicsPeriod{50'000'000};
  HubDynamicsConfig dynamics{testing::oneDefaultBody()};  // its body 0 is the platform
  Vec3 sigma_BN{Vec3::Zero()};
  bool viaSegments{false};  // the dynamics reads the segment profile (step geodesic only)
};

struct Chain {
  Simulation sim;
  StepController controller;
  StepperMotor motor1, motor2;
  GimbalProfiler profiler;
  SpacecraftHubDynamics hub;

  explicit Chain(const ChainOptions& o) {
    controller.ModelTag = "ctrl";
    controller.config.order = o.order;
    controller.config.motor1Steps = o.steps[0];
    controller.config.motor2Steps = o.steps[1];
    StepperMotor* ms[2] = {&motor1, &motor2};
    for (int k = 0; k < 2; ++k) {
      ms[k]->config.thetaInit = o.theta0[k];
      ms[k]->config.stepAngle = o.stepAngle;
      ms[k]->config.stepTime = o.stepTime;
      ms[k]->motorStepCommandInMsg.subscribeTo(k == 0 ? &controller.motor1StepCommandOutMsg
                                                      : &controller.motor2StepCommandOutMsg);
    }
    controller.motor1ProfileInMsg.subscribeTo(&motor1.stepperMotorProfileOutMsg);
    controller.motor2ProfileInMsg.subscribeTo(&motor2.stepperMotorProfileOutMsg);
    profiler.config.table = o.table;
    profiler.config.kinematics = o.kinematics;
    profiler.config.profileHorizon =
        1e-9 * static_cast<double>(o.profilerPeriod + o.dynamicsPeriod);
    profiler.motor1ProfileInMsg.subscribeTo(&motor1.stepperMotorProfileOutMsg);
    profiler.motor2ProfileInMsg.subscribeTo(&motor2.stepperMotorProfileOutMsg);
    testing::addBodies(hub, o.dynamics, {o.hubTable ? o.hubTable : o.table});
    hub.config.sigma_BNInit = o.sigma_BN;
    PrescribedBodyPorts& platform = hub.body(0);
    if (o.viaSegments) {
      platform.prescribedRotationProfileInMsg.subscribeTo(
          &profiler.prescribedRotationProfileOutMsg);
    } else {
      platform.gimbalMotionProfileInMsg.subscribeTo(&profiler.gimbalMotionProfileOutMsg);
    }
    platform.prescribedTranslationInMsg.subscribeTo(&profiler.prescribedTranslationOutMsg);
    sim.CreateNewProcess("fsw", 10).addTask(sim.CreateNewTask("profiler", o.profilerPeriod));
    sim.CreateNewProcess("dyn", 0).addTask(sim.CreateNewTask("dynamics", o.dynamicsPeriod));
    sim.AddModelToTask("profiler", &controller, 40);
    sim.AddModelToTask("profiler", &motor1, 30);
    sim.AddModelToTask("profiler", &motor2, 29);
    sim.AddModelToTask("profiler", &profiler, 20);
    sim.AddModelToTask("dynamics", &hub);
    sim.InitializeSimulation();
  }
};

struct RunStats {
  double hDrift{0.0};     // max |H_N(t) - H_N(0)| [kg m^2/s]
  double pDrift{0.0};     // max |P_N(t) - P_N(0)| [kg m/s]
  double pPeak{0.0};      // peak |m_hub v_BN_N| (the hub starts at rest) [kg m/s]
  double hRelPeak{0.0};   // peak |I_hub omega_BN| (the hub starts at rest): momentum exchanged
  double powerGap{0.0};   // max |jointTorquePower - jointPower|: the motors vs the joint [W]
  double powerPeak{0.0};  // max |jointPower| [W]
  double torquePeak{0.0};
  double residualPeak{0.0};  // max |energyBalanceResidual| [J]
  double energyPeak{0.0};    // max rotational kinetic energy [J], for scale
  uint64_t jumps{0};         // velocity jumps the dynamics applied
};

// Runs the chain to tEnd [ns] in ticks of `every`, comparing the outputs with those at 0.
RunStats run(Chain& c, uint64_t tEnd, uint64_t every) {
  RunStats s;
  const HubOutputs o0 = c.hub.state().outputs;
  for (uint64_t t = every; t <= tEnd; t += every) {
    c.sim.ConfigureStopTime(t);
    c.sim.ExecuteSimulation();
    const HubOutputs& o = c.hub.state().outputs;
    const HubDynamicsMsgPayload& hd = c.hub.hubDynamicsOutMsg.read();
    const PrescribedBodyStateMsgPayload& platform = c.hub.body(0).prescribedBodyOutMsg.read();
    s.hDrift = std::max(s.hDrift, (o.H_N - o0.H_N).norm());
    s.pDrift = std::max(s.pDrift, (o.P_N - o0.P_N).norm());
    s.pPeak = std::max(s.pPeak, c.hub.model().config().hub.mHub * c.hub.state().hub.v_BN_N.norm());
    s.hRelPeak = std::max(
        s.hRelPeak, (c.hub.model().config().hub.IHubPntBc_B * c.hub.state().hub.omega_BN_B).norm());
    s.powerGap = std::max(s.powerGap, std::abs(platform.jointTorquePower - platform.jointPower));
    s.powerPeak = std::max(s.powerPeak, std::abs(platform.jointPower));
    s.torquePeak = std::max(
        {s.torquePeak, std::abs(platform.actuatorTorque), std::abs(platform.actuatorTorque2)});
    s.residualPeak = std::max(s.residualPeak, std::abs(hd.energyBalanceResidual));
    s.energyPeak = std::max(s.energyPeak, hd.rotKineticEnergy);
  }
  return s;
}

HubDynamicsConfig fuzzedFree(unsigned seed) {
  std::mt19937 rng(seed);
  HubDynamicsConfig c = testing::randomConfig(rng);
  c.mu = 0.0;
  return c;
}

TEST(GimbalCoupling, PaperManeuverSimultaneouslyEndsAt256sAndConservesMomentum) {
  ChainOptions o;
  o.table = std::make_shared<const LookupTable>(test::defaultTable());
  o.dynamics = fuzzedFree(3);
  o.sigma_BN = Vec3(0.1, -0.2, 0.3);
  o.dynamicsPeriod = 25'000'000;  // RK4's truncation: 1.9e-12 of the exchange at 50 ms
  // Debug builds (sanitizers) run Eigen unoptimised: the first 16 steps there.
  const int steps = testing::kSlowBuild ? 16 : 256;
  o.steps[0] = o.steps[1] = steps;
  Chain c(o);
  const uint64_t end = static_cast<uint64_t>(steps) * 1'000'000'000ull;
  const RunStats s = run(c, end + 1'000'000'000ull, 500'000'000ull);
  // Both motors end together, at 256 s, at the table's value at (128, 128) deg.
  EXPECT_EQ(motionEndTime(motionFromPayload(c.motor1.stepperMotorProfileOutMsg.read())), end);
  EXPECT_EQ(motionEndTime(motionFromPayload(c.motor2.stepperMotorProfileOutMsg.read())), end);
  const double thEnd = steps * 0.5 * kDeg;
  const GimbalState& g = c.profiler.state().output;
  EXPECT_EQ(g.theta1, thEnd);
  EXPECT_EQ(g.theta2, thEnd);
  EXPECT_LE(test::maxAbs(g.rotation.dcm_PM - o.table->dcm(thEnd, thEnd)), kTolEndAttitude);
  EXPECT_GT(s.hRelPeak, 1e-4);
  EXPECT_LE(s.hDrift, kTolMomentum * s.hRelPeak);
  EXPECT_GT(s.pPeak, 1e-5);
  EXPECT_LE(s.pDrift, kTolMomentum * s.pPeak);
  EXPECT_GT(s.powerPeak, 0.0);
  EXPECT_LE(s.powerGap, kTolPower * s.powerPeak + 1e-300);
  // Steps on nodes cross them at rest: the velocity is continuous, and rounding-level
  // differences of the two limits at the bang-bang switches are not jumps (issue 22).
  EXPECT_EQ(c.hub.state().stats.velocityJumps, 0u);
  EXPECT_TRUE(c.hub.velocityJumps().empty());
  std::printf(
      "simultaneous paper maneuver (%d steps): |dH| = %.2e (peak exchange %.2e), "
      "|dP| = %.2e, peak |tau| = %.3e N m, power gap %.2e of %.2e W\n",
      steps, s.hDrift, s.hRelPeak, s.pDrift, s.torquePeak, s.powerGap, s.powerPeak);
}

// The straddling run on table: steps of 1.3 deg (they do not divide the 2-8 deg cells, so the
// gimbal crosses node lines while turning) from near opposite corners of the grid.
ChainOptions straddlingOptions(LookupTable table) {
  ChainOptions o;
  o.table = std::make_shared<const LookupTable>(std::move(table));
  o.dynamics = fuzzedFree(7);
  o.sigma_BN = Vec3(-0.3, 0.2, 0.1);
  o.stepAngle = 1.3 * kDeg;
  o.stepTime = 0.37;
  o.theta0[0] = o.table->motor1Nodes().front() + 0.3 * kDeg;
  o.theta0[1] = o.table->motor2Nodes().back() - 0.2 * kDeg;
  o.steps[0] = 12;
  o.steps[1] = -9;
  o.profilerPeriod = 30'000'000;
  return o;
}

TEST(GimbalCoupling, StepsStraddlingNodesJumpTheHubVelocityAndConserveMomentum) {
  ChainOptions o = straddlingOptions(test::randomSmoothTable(41));
  o.dynamicsPeriod = 2'500'000;  // the motion is fast: RK4's truncation ~h^4
  Chain c(o);
  const RunStats s = run(c, 5'000'000'000ull, 100'000'000ull);
  EXPECT_EQ(c.hub.state().stats.velocityJumps, 5u);  // the crossings while turning, no more
  EXPECT_GT(s.hRelPeak, 1e-4);
  EXPECT_LE(s.hDrift, kTolMomentum * s.hRelPeak);
  EXPECT_LE(s.powerGap, kTolPower * s.powerPeak);
  std::printf("straddling nodes: %llu velocity jumps, |dH| = %.2e of %.2e\n",
              static_cast<unsigned long long>(c.hub.state().stats.velocityJumps), s.hDrift,
              s.hRelPeak);
}

// Issue 22: 4 deg steps on the default 2 deg table cross a node at their mid-angle, that is at
// the switch instant t0 + D/2, a whole ns that is often a dynamics tick (a step's end). Every
// step time conserves momentum and balances energy, whether the crossings fall on ticks, one ns
// off them or anywhere (before the fix, 0.4, 0.6 and 1.2 s lost 0.15 kg m/s).
RunStats nodeCrossingRun(const std::shared_ptr<const LookupTable>& table, uint64_t stepTime,
                         uint64_t dyn) {
  ChainOptions o;
  o.table = table;
  o.dynamics = fuzzedFree(static_cast<unsigned>(stepTime % 1000 + 7));
  o.sigma_BN = Vec3(0.2, -0.1, 0.3);
  o.stepAngle = 4.0 * kDeg;
  o.stepTime = 1e-9 * static_cast<double>(stepTime);
  o.steps[0] = o.steps[1] = 5;
  o.profilerPeriod = 100'000'000;
  o.dynamicsPeriod = dyn;
  Chain c(o);
  RunStats s = run(c, 5 * stepTime + 1'000'000'000ull, 100'000'000ull);
  s.jumps = c.hub.state().stats.velocityJumps;
  return s;
}

TEST(GimbalCoupling, NodeCrossingsOnTicksConserveMomentumForEveryStepTime) {
  constexpr double kTolEnergy = 1e-11;  // relative to the peak rotational kinetic energy
  const auto table = std::make_shared<const LookupTable>(test::defaultTable());
  const uint64_t stepTimes_ns[] = {400'000'000, 500'000'000, 600'000'000, 610'000'000,
                                   800'000'000, 1'000'000'000, 1'200'000'000, 2'000'000'000,
                                   600'000'001, 599'999'999, 400'000'001, 1'200'000'003};
  uint64_t jumps = 0;
  for (uint64_t stepTime : stepTimes_ns) {
    // At 5 ms RK4's truncation is below 1e-11 for the fastest of these motions.
    const RunStats s = nodeCrossingRun(table, stepTime, 5'000'000);
    const std::string what = "step time " + std::to_string(stepTime) + " ns";
    EXPECT_GT(s.hRelPeak, 1e-3) << what;
    EXPECT_LE(s.hDrift, kTolMomentum * s.hRelPeak) << what;
    EXPECT_LE(s.pDrift, kTolMomentum * s.pPeak) << what;
    EXPECT_LE(s.residualPeak, kTolEnergy * s.energyPeak) << what;
    jumps += s.jumps;
  }
  EXPECT_GT(jumps, 0u);  // crossings while turning happen
}

// At any dynamics step what is left is RK4's truncation: it falls at fourth order (a lost jump
// would not fall at all).
TEST(GimbalCoupling, NodeCrossingsOnTicksDriftAtRk4OrderAtAnyDynamicsStep) {
  const auto table = std::make_shared<const LookupTable>(test::defaultTable());
  for (uint64_t stepTime : {400'000'000ull, 600'000'000ull, 1'200'000'000ull}) {
    for (uint64_t dyn : {20'000'000ull, 12'500'000ull, 10'000'000ull}) {
      if (testing::kSlowBuild && dyn != 20'000'000ull) continue;
      const RunStats a = nodeCrossingRun(table, stepTime, dyn);
      const RunStats b = nodeCrossingRun(table, stepTime, dyn / 2);
      const std::string what =
          "step time " + std::to_string(stepTime) + " ns, dynamics " + std::to_string(dyn) + " ns";
      EXPECT_GT(a.hDrift / b.hDrift, 12.0) << what << ": " << a.hDrift << " " << b.hDrift;
      EXPECT_GT(a.pDrift / b.pDrift, 12.0) << what << ": " << a.pDrift << " " << b.pDrift;
      EXPECT_LE(a.hDrift, 1e-8 * a.hRelPeak) << what;
    }
  }
}

TEST(GimbalCoupling, CubicTableCrossesNodesWhileTurningWithoutVelocityJumps) {
  // The straddling run above on the cubic interpolation of the same table (issue 22): C2 across
  // node lines, so no velocity jump, no impulse, and momentum is conserved all the same.
  ChainOptions o =
      straddlingOptions(test::randomSmoothTable(41).withInterpolation(TableInterpolation::kCubic));
  // The splined attitude curves inside a cell (a slerp cell along one motor is a geodesic), so
  // its higher time derivatives, and RK4's h^4 truncation, are larger: |dH| 9.9e-11 at 2.5 ms,
  // 6.3e-12 at 1.25 ms (slerp: 5.2e-12, 3.2e-13).
  o.dynamicsPeriod = 1'250'000;
  Chain c(o);
  const RunStats s = run(c, 5'000'000'000ull, 100'000'000ull);
  EXPECT_EQ(c.hub.state().stats.velocityJumps, 0u);
  EXPECT_GT(s.hRelPeak, 1e-4);
  EXPECT_LE(s.hDrift, kTolMomentum * s.hRelPeak);
  EXPECT_LE(s.pDrift, kTolMomentum * s.pPeak);
  EXPECT_LE(s.powerGap, kTolPower * s.powerPeak);
  std::printf(
      "cubic table straddling nodes: %llu velocity jumps, |dH| = %.2e of %.2e, "
      "|dP| = %.2e of %.2e\n",
      static_cast<unsigned long long>(c.hub.state().stats.velocityJumps), s.hDrift, s.hRelPeak,
      s.pDrift, s.pPeak);
}

TEST(GimbalCoupling, SequentialStepGeodesicThroughTheMotionProfile) {
  ChainOptions o;
  o.table = std::make_shared<const LookupTable>(test::defaultTable());
  o.kinematics = GimbalKinematics::kStepGeodesic;
  o.order = StepController::MotorOrder::kSequential;
  o.dynamics = fuzzedFree(9);
  o.steps[0] = 6;
  o.steps[1] = 5;
  Chain c(o);
  const RunStats s = run(c, 12'000'000'000ull, 100'000'000ull);
  EXPECT_LE(s.hDrift, kTolMomentum * s.hRelPeak);
  EXPECT_GT(s.powerPeak, 0.0);
  EXPECT_LE(s.powerGap, kTolPower * s.powerPeak);
  EXPECT_EQ(c.hub.state().stats.velocityJumps, 0u);  // rest-to-rest geodesics: no jump
}

// The default sequential chain reads the segment profile (the paper's speed); its segments carry
// the moving motor and its angle, so the motor torques equal those of the motion-profile path.
TEST(GimbalCoupling, SegmentProfileGivesTheMotionProfilesMotorTorques) {
  constexpr double kTolPaths = 1e-12;  // relative to each quantity's peak over the run
  ChainOptions o;
  o.table = std::make_shared<const LookupTable>(test::defaultTable());
  o.kinematics = GimbalKinematics::kStepGeodesic;
  o.order = StepController::MotorOrder::kSequential;
  o.dynamics = fuzzedFree(11);
  o.sigma_BN = Vec3(0.1, -0.2, 0.3);
  o.steps[0] = 4;
  o.theta0[0] = 1.0 * kDeg;
  o.theta0[1] = 5.0 * kDeg;
  o.steps[1] = -3;
  o.stepTime = 0.7;
  Chain plan(o);
  o.viaSegments = true;
  Chain segs(o);
  double torquePeak = 0.0, torqueGap = 0.0, powerPeak = 0.0, powerGap = 0.0, hGap = 0.0;
  int moving[2] = {0, 0};
  for (uint64_t t = 50'000'000ull; t <= 8'000'000'000ull; t += 50'000'000ull) {
    for (Chain* c : {&plan, &segs}) {
      c->sim.ConfigureStopTime(t);
      c->sim.ExecuteSimulation();
    }
    const PrescribedBodyStateMsgPayload& a = plan.hub.body(0).prescribedBodyOutMsg.read();
    const PrescribedBodyStateMsgPayload& b = segs.hub.body(0).prescribedBodyOutMsg.read();
    for (int k = 0; k < 2; ++k) {
      const double ta = k == 0 ? a.actuatorTorque : a.actuatorTorque2;
      const double tb = k == 0 ? b.actuatorTorque : b.actuatorTorque2;
      torquePeak = std::max(torquePeak, std::abs(ta));
      torqueGap = std::max(torqueGap, std::abs(ta - tb));
      if (tb != 0.0) ++moving[k];
    }
    powerPeak = std::max(powerPeak, std::abs(a.jointTorquePower));
    powerGap = std::max(powerGap, std::abs(a.jointTorquePower - b.jointTorquePower));
    hGap = std::max(hGap, (plan.hub.state().outputs.H_N - segs.hub.state().outputs.H_N).norm());
  }
  EXPECT_GT(moving[0], 10);  // both motors' torques are reported on the segment path
  EXPECT_GT(moving[1], 10);
  EXPECT_GT(torquePeak, 0.0);
  EXPECT_LE(torqueGap, kTolPaths * torquePeak);
  EXPECT_LE(powerGap, kTolPaths * powerPeak);
  EXPECT_LE(hGap, kTolPaths * plan.hub.state().outputs.H_N.norm() + 1e-15);
}

TEST(GimbalCoupling, ATableOtherThanTheProfilersIsRejected) {
  ChainOptions o;
  o.table = std::make_shared<const LookupTable>(test::defaultTable());
  o.steps[0] = o.steps[1] = 2;
  o.hubTable = std::make_shared<const LookupTable>(test::randomSmoothTable(2));
  try {
    Chain c(o);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fingerprint"), std::string::npos) << e.what();
  }
}

TEST(GimbalCoupling, SimultaneousOrderWithTheStepGeodesicSaysToUseTheTable) {
  ChainOptions o;
  o.table = std::make_shared<const LookupTable>(test::defaultTable());
  o.kinematics = GimbalKinematics::kStepGeodesic;
  o.steps[0] = o.steps[1] = 2;
  Chain c(o);
  c.sim.ConfigureStopTime(100'000'000);
  try {
    c.sim.ExecuteSimulation();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kTable"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gimbalkit
