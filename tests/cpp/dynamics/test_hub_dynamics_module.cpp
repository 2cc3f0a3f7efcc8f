// SpacecraftHubDynamics in the scheduler: timing (no lag), exact vs sampled coupling through
// messages, inputs, outputs and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../common_test_util.h"
#include "dynamics/hub_dynamics.h"
#include "dynamics_test_util.h"
#include "module_test_util.h"
#include "framework/scheduler.h"
#include "framework/sim_time.h"
#include "modules/hub_dynamics_module.h"
#include "modules/prescribed_profile.h"

namespace gimbalkit {
namespace {

using testing::makeSegments;
using testing::stateError;

constexpr double kTolSameComputation = 1e-13;  // module vs core with the same stage times
constexpr double kTolConservationStrongMotion = 1e-10;
constexpr double kTolClosedForm = 1e-12;
constexpr uint64_t kPeriod = 10'000'000;   // [ns] 10 ms
constexpr uint64_t kHorizon = 50'000'000;  // [ns] profile window

// Segments with whole-ns times that fall inside steps: start 37.1 ms, duration 770 ms.
std::vector<RotationSegment> offGridSegments() {
  const Mat3 dcm0 = euler3ToDcm(3, 1, 3, Vec3(0.5, 0.3, -0.2));
  std::vector<RotationSegment> segs =
      makeSegments(dcm0, 2, Vec3(1.0, 0.5, 0.0), 2, Vec3(0.0, 0.3, 1.0), 0.4);
  for (std::size_t i = 0; i < segs.size(); ++i) {
    segs[i].t0 = nano2sec(37'100'000 + 770'000'000 * i);
    segs[i].tf = nano2sec(37'100'000 + 770'000'000 * (i + 1));
  }
  return segs;
}

// A stand-in for the gimbal profiler: writes the profile of [t, t + horizon] and the sampled
// prescribed states at t.
class ProfileWriter : public SysModel {
 public:
  explicit ProfileWriter(std::vector<RotationSegment> segs)
      : segs_(segs), source_(segs.front().dcm_P0M, segs) {}
  void Reset(uint64_t t) override { UpdateState(t); }
  void UpdateState(uint64_t t) override {
    const double t0 = nano2sec(t), t1 = nano2sec(t + horizon);
    std::vector<RotationSegment> window;
    for (const RotationSegment& s : segs_) {
      if (s.tf > t0 && s.t0 < t1) window.push_back(s);
    }
    profileOutMsg.write(
        makePrescribedProfile(window, t, t + horizon, source_.at(t0, Limit::kRight).dcm_PM),
        moduleID, t);
    const PrescribedState p = source_.at(t0, Limit::kRight);
    PrescribedRotationMsgPayload r;
    for (int i = 0; i < 3; ++i) {
      r.sigma_PM[i] = p.sigma_PM(i);
      r.omega_PM_P[i] = p.omega_PM_P(i);
      r.omegaPrime_PM_P[i] = p.omegaPrime_PM_P(i);
    }
    rotationOutMsg.write(r, moduleID, t);
  }
  const SegmentRotationSource& source() const { return source_; }

  uint64_t horizon{kHorizon};
  Message<PrescribedRotationProfileMsgPayload> profileOutMsg;
  Message<PrescribedRotationMsgPayload> rotationOutMsg;

 private:
  std::vector<RotationSegment> segs_;
  SegmentRotationSource source_;
};

SpacecraftHubDynamics::Config moduleConfig() {
  SpacecraftHubDynamics::Config c;
  std::mt19937 rng(11);
  c.dynamics = testing::randomConfig(rng);
  c.r_BN_NInit = Vec3(100.0, -50.0, 20.0);
  c.v_BN_NInit = Vec3(1.0, 2.0, -0.5);
  c.sigma_BNInit = Vec3(0.2, -0.1, 0.3);
  c.omega_BN_BInit = Vec3(0.01, -0.005, 0.02);
  return c;
}

HubState initial(const SpacecraftHubDynamics::Config& c) {
  HubState x;
  x.r_BN_N = c.r_BN_NInit;
  x.v_BN_N = c.v_BN_NInit;
  x.sigma_BN = c.sigma_BNInit;
  x.omega_BN_B = c.omega_BN_BInit;
  return x;
}

// Profiler task before dynamics task at every tick (process priority), as in a scenario.
struct Scenario {
  ProfileWriter writer;
  SpacecraftHubDynamics hub;
  Simulation sim;
  explicit Scenario(const SpacecraftHubDynamics::Config& cfg, bool linkProfile = true,
                    std::vector<RotationSegment> segs = offGridSegments())
      : writer(std::move(segs)) {
    hub.ModelTag = "hub";
    testing::configure(hub, cfg);
    if (linkProfile) hub.body(0).prescribedRotationProfileInMsg.subscribeTo(&writer.profileOutMsg);
    hub.body(0).prescribedRotationInMsg.subscribeTo(&writer.rotationOutMsg);
    sim.CreateNewProcess("fsw", 10).addTask(sim.CreateNewTask("profiler", kPeriod));
    sim.CreateNewProcess("dyn", 0).addTask(sim.CreateNewTask("dynamics", kPeriod));
    sim.AddModelToTask("profiler", &writer);
    sim.AddModelToTask("dynamics", &hub);
    sim.InitializeSimulation();
  }
  void runTo(uint64_t t) {
    sim.ConfigureStopTime(t);
    sim.ExecuteSimulation();
  }
};

// The core with the module's stage times (nano2sec of each tick).
HubState coreRun(const SpacecraftHubDynamics::Config& cfg, const PrescribedMotionSource& src,
                 uint64_t tEnd, CouplingMode mode) {
  const HubDynamics model(cfg.dynamics);
  HubState x = initial(cfg);
  IntegrationStats stats;
  for (uint64_t t = kPeriod; t <= tEnd; t += kPeriod) {
    x = hubStep(model, x, nano2sec(t - kPeriod), nano2sec(t), src, {}, {mode, true}, stats);
  }
  return x;
}

Vec3 v3(const double (&a)[3]) { return Vec3(a[0], a[1], a[2]); }

TEST(ModulePrescribedSource, AgreesWithTheProfileAndJumpsAtItsBreakpoints) {
  const std::vector<RotationSegment> segs = offGridSegments();
  const uint64_t from = 500'000'000, until = 2'400'000'000;
  std::vector<RotationSegment> window;
  for (const RotationSegment& s : segs) {
    if (s.tf > nano2sec(from) && s.t0 < nano2sec(until)) window.push_back(s);
  }
  const SegmentRotationSource ref(segs.front().dcm_P0M, segs);
  const PrescribedRotationProfileMsgPayload profile =
      makePrescribedProfile(window, from, until, ref.at(nano2sec(from), Limit::kRight).dcm_PM);
  PrescribedTranslationMsgPayload translation;
  translation.r_PM_M[0] = 0.1;
  translation.rPrime_PM_M[1] = 0.2;
  translation.rPrimePrime_PM_M[2] = -0.4;
  const ModulePrescribedSource src =
      ModulePrescribedSource::fromProfile(profile, translation, from);
  // The source's time is local: seconds since the instant it was read at (from).
  EXPECT_EQ(src.local(from), 0.0);
  EXPECT_EQ(src.local(from + 1'500'000'000), 1.5);
  EXPECT_EQ(src.local(from - 250'000'000), -0.25);
  for (double t = nano2sec(from); t <= nano2sec(until); t += 0.0123) {
    const double tl = t - nano2sec(from);
    const PrescribedState a = src.at(tl, Limit::kRight);
    const RotationState b = evaluatePrescribedProfile(profile, t, Limit::kRight);
    EXPECT_LT((a.dcm_PM - b.dcm_PM).cwiseAbs().maxCoeff(), kTolClosedForm) << t;
    EXPECT_LT((a.omega_PM_P - b.omega_PM_P).norm(), kTolClosedForm) << t;
    EXPECT_LT((a.omegaPrime_PM_P - b.omegaPrime_PM_P).norm(), kTolClosedForm) << t;
    EXPECT_LT((a.r_PM_M - Vec3(0.1, 0.2 * tl, -0.2 * tl * tl)).norm(), kTolClosedForm);
  }
  std::vector<double> b;
  src.breakpoints(0.0, src.local(until), b);
  const std::vector<double> want = profileBreakpoints(profile, nano2sec(from), nano2sec(until));
  ASSERT_EQ(b.size(), want.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    EXPECT_LT(std::abs(b[k] - (want[k] - nano2sec(from))), kTolClosedForm);
  }
  for (double t : b) {  // each breakpoint is a switch or a segment boundary: the limits differ
    EXPECT_GT(
        (src.at(t, Limit::kLeft).omegaPrime_PM_P - src.at(t, Limit::kRight).omegaPrime_PM_P).norm(),
        1.0)
        << t;
  }
  EXPECT_THROW(src.at(src.local(until) + 1e-3, Limit::kLeft), std::runtime_error);
}

TEST(SpacecraftHubDynamics, ExactModeMatchesTheCoreWithNoLag) {
  const SpacecraftHubDynamics::Config cfg = moduleConfig();
  Scenario s(cfg);
  constexpr uint64_t kEnd = 2'000'000'000;
  s.runTo(kEnd);
  const HubState ref = coreRun(cfg, s.writer.source(), kEnd, CouplingMode::kExact);
  EXPECT_LT(stateError(s.hub.state().hub, ref), kTolSameComputation);
  EXPECT_EQ(s.hub.scStateOutMsg.timeWritten(), kEnd);
  EXPECT_EQ(s.hub.state().sampledFallbackSteps, 0u);
  // Outputs at t are the state at t, with the platform attitude of t.
  const SCStatesMsgPayload sc = s.hub.scStateOutMsg.read();
  EXPECT_LT((v3(sc.sigma_BN) - ref.sigma_BN).norm(), kTolSameComputation);
  const Mat3 dcm_PN = s.writer.source().at(nano2sec(kEnd), Limit::kRight).dcm_PM *
                      mrpToDcm(cfg.dynamics.bodies[0].sigma_MB) * mrpToDcm(ref.sigma_BN);
  const Vec3 sigma_PN = v3(s.hub.body(0).prescribedBodyOutMsg.read().sigma_PN);
  EXPECT_LT((mrpToDcm(sigma_PN) - dcm_PN).cwiseAbs().maxCoeff(), kTolClosedForm);
}

TEST(SpacecraftHubDynamics, OutputsReusingTheLastStageEqualFreshOnes) {
  // Where the motion is continuous at a tick the outputs reuse the step's last stage; at a
  // switch or a segment boundary (on the tick grid here) they must not. Either way they equal
  // the outputs computed from scratch with the right-hand limit at the tick.
  const SpacecraftHubDynamics::Config cfg = moduleConfig();
  std::vector<RotationSegment> segs = offGridSegments();
  // Starts at 0.53 s + i s: switches and boundaries on the dynamics grid, between profile writes.
  for (std::size_t i = 0; i < segs.size(); ++i) {
    segs[i].t0 = nano2sec(530'000'000 + 1'000'000'000 * i);
    segs[i].tf = nano2sec(1'530'000'000 + 1'000'000'000 * i);
  }
  for (const uint64_t tEnd : {1'030'000'000ull, 1'530'000'000ull, 1'230'000'000ull}) {
    // The profile written every 10th tick, as at the paper's rates: 9 ticks in 10 keep it.
    ProfileWriter writer(segs);
    writer.horizon = 110'000'000;
    SpacecraftHubDynamics hub;
    testing::configure(hub, cfg);
    hub.body(0).prescribedRotationProfileInMsg.subscribeTo(&writer.profileOutMsg);
    Simulation sim;
    sim.CreateNewProcess("fsw", 10).addTask(sim.CreateNewTask("profiler", 10 * kPeriod));
    sim.CreateNewProcess("dyn", 0).addTask(sim.CreateNewTask("dynamics", kPeriod));
    sim.AddModelToTask("profiler", &writer);
    sim.AddModelToTask("dynamics", &hub);
    sim.InitializeSimulation();
    sim.ConfigureStopTime(tEnd);
    sim.ExecuteSimulation();
    const HubDynamics model(cfg.dynamics);
    const HubOutputs ref =
        model.outputs(hub.state().hub, writer.source().at(nano2sec(tEnd), Limit::kRight), {});
    const HubDynamicsMsgPayload out = hub.hubDynamicsOutMsg.read();
    const PrescribedBodyStateMsgPayload body = hub.body(0).prescribedBodyOutMsg.read();
    auto close = [](const Vec3& a, const Vec3& b) {
      return (a - b).norm() <= kTolSameComputation * (b.norm() + 1.0);
    };
    EXPECT_TRUE(close(v3(body.mountTorque_B), ref.bodies[0].mountTorque_B)) << tEnd;
    EXPECT_TRUE(close(v3(body.mountForce_B), ref.bodies[0].mountForce_B)) << tEnd;
    EXPECT_TRUE(close(v3(out.H_N), ref.H_N)) << tEnd;
    EXPECT_TRUE(close(v3(hub.scStateOutMsg.read().omegaDot_BN_B), ref.accel.omegaDot_BN_B)) << tEnd;
  }
}

TEST(SpacecraftHubDynamics, SampledModeHoldsTheStatesOfTheStepStart) {
  SpacecraftHubDynamics::Config cfg = moduleConfig();
  cfg.couplingMode = CouplingMode::kSampled;
  Scenario s(cfg);
  constexpr uint64_t kEnd = 1'000'000'000;
  s.runTo(kEnd);
  // The core's kSampled mode seeds each step with source.at(t_prev): the module seeds it with
  // the message written at t_prev, so the two agree.
  const HubState ref = coreRun(cfg, s.writer.source(), kEnd, CouplingMode::kSampled);
  EXPECT_LT(stateError(s.hub.state().hub, ref), kTolSameComputation);
  // And the test discriminates: the segments' jumps fall inside steps, where sampling differs
  // from exact coupling.
  const HubState exact = coreRun(cfg, s.writer.source(), kEnd, CouplingMode::kExact);
  EXPECT_GT(stateError(s.hub.state().hub, exact), 1e4 * kTolSameComputation);
}

// Relative drifts through messages over 3.5 s of the violent off-grid motion (0.4 rad per
// 0.77 s segment): RK4 truncation at 10 ms, falling as h^4 (the 512-s Table 4 maneuver of the
// core tests stays below 1e-13).
double momentumDrift(CouplingMode mode) {
  SpacecraftHubDynamics::Config cfg = moduleConfig();
  cfg.couplingMode = mode;
  Scenario s(cfg);
  const HubDynamicsMsgPayload h0 = s.hub.hubDynamicsOutMsg.read();  // written by Reset
  s.runTo(3'500'000'000);
  const HubDynamicsMsgPayload h1 = s.hub.hubDynamicsOutMsg.read();
  return std::max((v3(h1.P_N) - v3(h0.P_N)).norm() / v3(h0.P_N).norm(),
                  (v3(h1.H_N) - v3(h0.H_N)).norm() / v3(h0.H_N).norm());
}

TEST(SpacecraftHubDynamics, ExactCouplingConservesMomentumThroughMessages) {
  const double exact = momentumDrift(CouplingMode::kExact);
  const double sampled = momentumDrift(CouplingMode::kSampled);
  EXPECT_LT(exact, kTolConservationStrongMotion);
  EXPECT_GT(sampled, 1e5 * exact);
}

TEST(SpacecraftHubDynamics, WithoutAProfileExactModeIntegratesAsSampledAndWarnsOnce) {
  std::vector<std::string> warnings;
  SysModel::setWarningHandler([&](const std::string& m) { warnings.push_back(m); });
  SpacecraftHubDynamics::Config cfg = moduleConfig();
  Scenario s(cfg, /*linkProfile=*/false);
  s.runTo(100'000'000);
  SysModel::setWarningHandler({});
  EXPECT_EQ(s.hub.state().sampledFallbackSteps, 10u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("as kSampled"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find(s.hub.displayName()), std::string::npos) << warnings[0];
  // The same steps as kSampled proper: the attitude is integrated, never frozen with a rate.
  cfg.couplingMode = CouplingMode::kSampled;
  Scenario sampled(cfg, /*linkProfile=*/false);
  sampled.runTo(100'000'000);
  EXPECT_EQ(stateError(s.hub.state().hub, sampled.hub.state().hub), 0.0);
  EXPECT_EQ(sampled.hub.state().sampledFallbackSteps, 0u);
}

TEST(SpacecraftHubDynamics, ProfileWindowShorterThanTheStepThrows) {
  const SpacecraftHubDynamics::Config cfg = moduleConfig();
  Scenario s(cfg);
  s.writer.horizon = kPeriod / 2;
  s.sim.InitializeSimulation();
  try {
    s.runTo(kPeriod);
    FAIL() << "a profile that does not cover the step was used";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("profileHorizon"), std::string::npos) << e.what();
  }
}

TEST(SpacecraftHubDynamics, ExternalForceAndThrustMoveTheCentreOfMass) {
  SpacecraftHubDynamics::Config cfg;  // platform fixed at identity, no rotation input
  cfg.dynamics = testing::oneDefaultBody();
  ThrusterConfig& thruster = cfg.dynamics.thrusters.emplace_back();  // on the platform
  thruster.body = 0;
  thruster.thrDir_P = Vec3(0.0, 0.0, 1.0);  // line of action through B = C
  cfg.thrusterForces = {2.0};
  SpacecraftHubDynamics hub;
  testing::configure(hub, cfg);
  Message<ExtForceTorqueMsgPayload> ext;
  ExtForceTorqueMsgPayload f;
  f.forceRequestInertial[0] = 3.0;
  f.forceRequestBody[1] = -1.0;
  ext.write(f, 0, 0);
  hub.extForceTorqueInMsg.subscribeTo(&ext);
  hub.Reset(0);
  for (uint64_t t = kPeriod; t <= 1'000'000'000; t += kPeriod) hub.UpdateState(t);
  const SCStatesMsgPayload sc = hub.scStateOutMsg.read();
  const double m = cfg.dynamics.hub.mHub + cfg.dynamics.bodies[0].mass;
  EXPECT_LT((v3(sc.v_CN_N) - Vec3(3.0, -1.0, 2.0) / m).norm(), kTolClosedForm);
  EXPECT_LT((v3(sc.TotalAccumDV_CN_N) - Vec3(3.0, -1.0, 2.0) / m).norm(), kTolClosedForm);
  EXPECT_LT((v3(sc.nonConservativeAccelpntB_B) - Vec3(3.0, -1.0, 2.0) / m).norm(), kTolClosedForm);
  EXPECT_EQ(sc.MRPSwitchCount, 0u);
}

TEST(SpacecraftHubDynamics, ConfigIsValidatedAndReadOnly) {
  SpacecraftHubDynamics hub;
  hub.ModelTag = "sc";
  hub.addPrescribedBody(PrescribedBodyConfig{});
  hub.config.dynamics.hub.mHub = -5.0;
  const std::string msg = test::thrownMessage([&] { hub.Reset(0); });
  EXPECT_NE(msg.find("sc config: hub.mHub"), std::string::npos) << msg;
  EXPECT_NE(msg.find("-5"), std::string::npos) << msg;
  EXPECT_THROW(hub.UpdateState(0), std::runtime_error);
  hub.config.dynamics.hub = HubConfig{};  // the default config, its one body added above
  hub.config.dynamics.thrusters.resize(1);
  hub.config.dynamics.thrusters[0].body = 0;
  hub.config.thrusterForces = {-1.0};
  EXPECT_THROW(hub.Reset(0), std::invalid_argument);
  hub.config.thrusterForces = {0.0};
  hub.config.omega_BN_BInit(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(hub.Reset(0), std::invalid_argument);
  hub.config.omega_BN_BInit.setZero();
  hub.Reset(0);
  hub.UpdateState(kPeriod);
  EXPECT_THROW(hub.UpdateState(0), std::runtime_error);  // backwards in time
  hub.config.dynamics.mu = 1.0;
  EXPECT_THROW(hub.UpdateState(2 * kPeriod), std::runtime_error);  // changed after Reset
}

TEST(SpacecraftHubDynamics, NonFiniteInputIsRejectedNamingThePort) {
  SpacecraftHubDynamics hub;
  hub.ModelTag = "sc";
  hub.addPrescribedBody(PrescribedBodyConfig{});
  Message<ExtForceTorqueMsgPayload> ext;
  ExtForceTorqueMsgPayload f;
  f.torqueRequestBody[2] = std::numeric_limits<double>::infinity();
  ext.write(f, 0, 0);
  hub.extForceTorqueInMsg.subscribeTo(&ext);
  try {
    hub.Reset(0);
    FAIL() << "infinite torque accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sc.extForceTorqueInMsg"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gimbalkit

namespace gimbalkit {
namespace {

// A profile rewritten at the same time (as the profiler does at Reset and again at the first
// tick) must replace the one the module read first.
TEST(SpacecraftHubDynamicsModule, TakesAProfileRewrittenAtTheSameTime) {
  const SpacecraftHubDynamics::Config cfg = moduleConfig();
  const Mat3 dcm0 = euler3ToDcm(3, 1, 3, Vec3(0.5, 0.3, -0.2));
  RotationSegment seg;
  seg.t0 = 0.0;
  seg.tf = 0.04;
  seg.dcm_P0M = dcm0;
  seg.axis_P = Vec3(0.0, 0.6, 0.8);
  seg.phiRef = 0.3;
  const PrescribedRotationProfileMsgPayload rest = makePrescribedProfile({}, 0, kHorizon, dcm0);
  const PrescribedRotationProfileMsgPayload moving =
      makePrescribedProfile({seg}, 0, kHorizon, dcm0);

  auto run = [&](bool restFirst) {
    Message<PrescribedRotationProfileMsgPayload> msg;
    SpacecraftHubDynamics hub;
    testing::configure(hub, cfg);
    hub.body(0).prescribedRotationProfileInMsg.subscribeTo(&msg);
    msg.write(restFirst ? rest : moving, 0, 0);
    hub.Reset(0);
    msg.write(moving, 0, 0);
    for (uint64_t t = 0; t <= 4 * kPeriod; t += kPeriod) hub.UpdateState(t);
    return hub.state().hub;
  };
  const HubState rewritten = run(true), direct = run(false);
  EXPECT_LT(stateError(rewritten, direct), kTolSameComputation);
  EXPECT_GT((rewritten.omega_BN_B - cfg.omega_BN_BInit).norm(), 1e-6);  // the motion acted
}

}  // namespace
}  // namespace gimbalkit
