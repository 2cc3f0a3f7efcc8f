// Integration of the hub + prescribed body: invariants, convergence order, exact coupling,
// thruster impulse, configuration and run-time errors.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common_test_util.h"
#include "dynamics/hub_dynamics.h"
#include "dynamics_test_util.h"

namespace gimbalkit {
namespace {

using testing::kSlowBuild;
using testing::makeSegments;
using testing::stateError;

constexpr double kTolConservation = 1e-11;    // relative momentum drift over the maneuver
constexpr double kTolRecoveredOmega = 1e-12;  // [rad/s] omega from H_C vs integrated, h = 5 ms
constexpr double kTolImpulse = 1e-10;         // relative, impulse vs momentum change
constexpr double kTolClosedForm = 1e-12;
constexpr double kOrderFourLow = 13.0, kOrderFourHigh = 19.5;  // error ratio when h halves
constexpr double kDeg = M_PI / 180.0;

// The hub and gimbaled platform of these tests, its thruster on the platform.
HubDynamicsConfig spacecraftConfig() { return testing::referenceSpacecraft(); }

HubState initialState() {
  HubState x;
  x.r_BN_N = Vec3(100.0, -50.0, 20.0);
  x.v_BN_N = Vec3(1.0, 2.0, -0.5);
  x.sigma_BN = Vec3(0.2, -0.1, 0.3);
  x.omega_BN_B = Vec3(0.01, -0.005, 0.02);
  return x;
}

// Table 4-like maneuver: 256 one-second steps of the tip axis, then 256 of the tilt axis
// (2 + 2 in slow builds).
constexpr int kStepsPerAxis = kSlowBuild ? 2 : 256;
constexpr double kManeuverTime = 2.0 * kStepsPerAxis;  // [s]

SegmentRotationSource table4Source() {
  const Mat3 dcm0 = euler2ToDcm(1, 2, 25.0 * kDeg, 0.0);
  return SegmentRotationSource(dcm0, makeSegments(dcm0, kStepsPerAxis, -Vec3::UnitX(),
                                                  kStepsPerAxis, Vec3::UnitY(), 0.195 * kDeg));
}

struct Drift {
  double P{0.0}, H_N{0.0}, H_C{0.0};
};

Drift runManeuver(CouplingMode mode, double h, double* seconds = nullptr) {
  const SegmentRotationSource src = table4Source();
  HubPropagator prop(spacecraftConfig(), initialState());
  const HubInputs none{};
  const HubOutputs o0 = prop.outputs(src, none);
  const auto start = std::chrono::steady_clock::now();
  prop.propagate(kManeuverTime, h, src, none, {mode, true});
  const auto stop = std::chrono::steady_clock::now();
  if (seconds) *seconds = std::chrono::duration<double>(stop - start).count();
  const HubOutputs o1 = prop.outputs(src, none);
  return {(o1.P_N - o0.P_N).norm() / o0.P_N.norm(), (o1.H_N - o0.H_N).norm() / o0.H_N.norm(),
          (o1.H_C_N - o0.H_C_N).norm() / o0.H_C_N.norm()};
}

TEST(HubIntegration, Table4ManeuverConservesMomentum) {
  double seconds = 0.0;
  const Drift exact = runManeuver(CouplingMode::kExact, 0.01, &seconds);
  const Drift sampled = runManeuver(CouplingMode::kSampled, 0.01);
  std::printf(
      "%.0f s at 10 ms: exact drift P %.3g H_N %.3g H_C %.3g (%.3f s); "
      "sampled drift P %.3g H_N %.3g H_C %.3g\n",
      kManeuverTime, exact.P, exact.H_N, exact.H_C, seconds, sampled.P, sampled.H_N, sampled.H_C);
  EXPECT_LE(exact.P, kTolConservation);
  EXPECT_LE(exact.H_N, kTolConservation);
  EXPECT_LE(exact.H_C, kTolConservation);
  // kSampled holds only the accelerations (as Basilisk's effector): with a fresh sample at
  // every step and every acceleration jump on a step boundary (Table 4: 1 s steps, 10 ms
  // steps) that hold is exact, so it conserves too. Off-grid jumps are where it loses (the
  // convergence test below); stale samples are the other case (tests/python/test_basilisk_*).
  EXPECT_LE(sampled.P, kTolConservation);
  EXPECT_LE(sampled.H_N, kTolConservation);
  EXPECT_LE(sampled.H_C, kTolConservation);
}

TEST(HubIntegration, RotationalEnergyIsNotConservedButOrbitalIs) {
  // ERRATA item 8: the prescribed motion does work on the system; the CM moves uniformly.
  const SegmentRotationSource src = table4Source();
  HubPropagator prop(spacecraftConfig(), initialState());
  const HubOutputs o0 = prop.outputs(src, {});
  prop.propagate(0.75, 0.01, src, {});
  const HubOutputs o1 = prop.outputs(src, {});
  EXPECT_GT(std::abs(o1.rotKineticEnergy - o0.rotKineticEnergy), 1e-6 * o0.rotKineticEnergy);
  EXPECT_NEAR(o1.orbKineticEnergy, o0.orbKineticEnergy, kTolClosedForm * o0.orbKineticEnergy);
}

double convergenceRatio(const PrescribedMotionSource& src, double tEnd, double h,
                        const IntegrationOptions& opt, double* error = nullptr) {
  auto run = [&](double step) {
    HubPropagator prop(spacecraftConfig(), initialState());
    prop.propagate(tEnd, step, src, {}, opt);
    return prop.state();
  };
  // The reference's error is 8^4 times smaller than run(h)'s: the ratio is good to ~0.5 %.
  const HubState ref = run(h / 8.0);
  const double e1 = stateError(run(h), ref), e2 = stateError(run(h / 2.0), ref);
  if (error) *error = e1;
  return e1 / e2;
}

SmoothMotionParams strongSmoothMotion() {
  SmoothMotionParams p = testing::smoothMotion();
  p.amplitude1 = 0.9;
  p.phase1 = 0.0;
  p.amplitude2 = 0.6;
  p.r0_PM_M = Vec3::Zero();
  return p;
}

TEST(HubIntegration, FourthOrderOnSmoothPrescribedMotion) {
  const SmoothPrescribedSource src(strongSmoothMotion());
  const std::vector<double> steps =
      kSlowBuild ? std::vector<double>{0.2} : std::vector<double>{0.2, 0.1};
  for (double h : steps) {
    const double ratio = convergenceRatio(src, kSlowBuild ? 2.0 : 4.0, h, {});
    EXPECT_GT(ratio, kOrderFourLow) << "h = " << h;
    EXPECT_LT(ratio, kOrderFourHigh) << "h = " << h;
  }
}

// Large, short bang-bang segments whose start, switch and end times fall inside steps.
SegmentRotationSource offGridSegments() {
  const Mat3 dcm0 = euler3ToDcm(3, 1, 3, Vec3(0.5, 0.3, -0.2));
  return SegmentRotationSource(
      dcm0, makeSegments(dcm0, 2, Vec3(1.0, 0.5, 0.0), 2, Vec3(0.0, 0.3, 1.0), 0.4, 0.0371, 0.77));
}

TEST(HubIntegration, FourthOrderWithSwitchesInsideStepsThanksToSplitting) {
  const SegmentRotationSource src = offGridSegments();
  const double tEnd = kSlowBuild ? 1.7 : 3.5;  // past two (slow builds) or all four segments
  double splitError = 0.0, unsplitError = 0.0;
  const std::vector<double> steps =
      kSlowBuild ? std::vector<double>{0.1} : std::vector<double>{0.1, 0.05};
  for (double h : steps) {
    const double ratio = convergenceRatio(src, tEnd, h, {}, &splitError);
    EXPECT_GT(ratio, kOrderFourLow) << "h = " << h;
    EXPECT_LT(ratio, kOrderFourHigh) << "h = " << h;
  }
  // Without splitting, the jumps of the prescribed acceleration inside steps cost two orders.
  const double unsplitRatio =
      convergenceRatio(src, tEnd, steps.back(), {CouplingMode::kExact, false}, &unsplitError);
  EXPECT_LT(unsplitRatio, 8.0);
  EXPECT_GT(unsplitError, 100.0 * splitError);
  // Sampled: first order at best.
  EXPECT_LT(convergenceRatio(src, tEnd, steps.back(), {CouplingMode::kSampled, true}), 4.0);
}

// omega_BN from the conserved H_C (in N) and the integrated attitude, independent of omega.
Vec3 omegaFromMomentum(const HubDynamicsConfig& cfg, const HubState& x, const PrescribedState& p,
                       const Vec3& H_C_N) {
  const Mat3 BN = mrpToDcm(x.sigma_BN);
  const Mat3 BM = mrpToDcm(cfg.bodies[0].sigma_MB).transpose();
  const Mat3 BP = BM * p.dcm_PM.transpose();
  const double mH = cfg.hub.mHub, mP = cfg.bodies[0].mass, m = mH + mP;
  const Vec3 s = BP * cfg.bodies[0].r_PcP_P;
  const Vec3 wPB = BP * p.omega_PM_P;
  const Vec3 rPc = cfg.bodies[0].r_MB_B + BM * p.r_PM_M + s;
  const Vec3 rPcPrime = BM * p.rPrime_PM_M + wPB.cross(s);
  const Vec3 c = (mH * cfg.hub.r_BcB_B + mP * rPc) / m;
  const Vec3 cPrime = mP / m * rPcPrime;
  const Vec3 dH = cfg.hub.r_BcB_B - c, dP = rPc - c;
  const Mat3 IP = BP * cfg.bodies[0].IPntPc_P * BP.transpose();
  const Mat3 IC = cfg.hub.IHubPntBc_B + IP +
                  mH * (dH.squaredNorm() * Mat3::Identity() - dH * dH.transpose()) +
                  mP * (dP.squaredNorm() * Mat3::Identity() - dP * dP.transpose());
  // H_C = I_C omega + I_P omega_PB + sum m_i rho_i x rho_i' (rho' relative to B).
  const Vec3 rest = IP * wPB + mH * dH.cross(-cPrime) + mP * dP.cross(rPcPrime - cPrime);
  return IC.ldlt().solve(BN * H_C_N - rest);
}

TEST(HubIntegration, OmegaRecoveredFromAngularMomentumMatchesIntegratedOmega) {
  const HubDynamicsConfig cfg = spacecraftConfig();
  const SegmentRotationSource src = offGridSegments();
  HubPropagator prop(cfg, initialState());
  const Vec3 H0 = prop.outputs(src, {}).H_C_N;
  double worst = 0.0;
  const std::vector<double> times =
      kSlowBuild ? std::vector<double>{0.4, 1.1} : std::vector<double>{0.4, 1.1, 1.9, 2.6, 3.5};
  for (double t : times) {
    prop.propagate(t, 0.005, src, {});
    const PrescribedState p = src.at(t, Limit::kRight);
    const Vec3 w = omegaFromMomentum(cfg, prop.state(), p, H0);
    worst = std::max(worst, (w - prop.state().omega_BN_B).norm());
  }
  EXPECT_LT(worst, kTolRecoveredOmega);
  // The motion does move the hub: the rate differs from the initial one by far more.
  EXPECT_GT((prop.state().omega_BN_B - initialState().omega_BN_B).norm(), 1e6 * kTolRecoveredOmega);
}

TEST(HubIntegration, MrpSwitchesAfterStepsAndCountsThem) {
  // Everything at B, identity inertias: a pure spin about b3 persists.
  HubDynamicsConfig cfg = testing::oneDefaultBody();
  cfg.hub.IHubPntBc_B = Vec3(2.0, 2.0, 3.0).asDiagonal();
  HubState x;
  x.omega_BN_B = Vec3(0.0, 0.0, 2.0);
  HubPropagator prop(cfg, x);
  const ConstantPrescribedSource held(PrescribedState{});
  prop.propagate(5.0, 0.01, held, {});
  // The rotation angle 2 t crosses pi at t = pi / 2 and 3 pi / 2.
  EXPECT_EQ(prop.stats().mrpSwitchCount, 2u);
  EXPECT_LE(prop.state().sigma_BN.norm(), 1.0);
  EXPECT_LT((mrpToDcm(prop.state().sigma_BN) - c3(10.0)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_EQ(prop.stats().rkSteps, 500u);
}

TEST(HubIntegration, StepsSplitAtEveryBreakpoint) {
  const SegmentRotationSource src = offGridSegments();
  HubPropagator prop(spacecraftConfig(), initialState());
  prop.step(0.1, src, {});  // contains t0 = 0.0371 only
  EXPECT_EQ(prop.stats().rkSteps, 2u);
  prop.propagate(1.0, 0.9, src, {});  // (0.1, 1.0) holds 0.4221, 0.8071
  EXPECT_EQ(prop.stats().rkSteps, 5u);
}

// ---- thruster ------------------------------------------------------------------------------

TEST(GimbaledThruster, ThrustThroughTheCentreOfMassOnlyTranslates) {
  HubDynamicsConfig cfg = spacecraftConfig();
  PrescribedState p;
  p.dcm_PM = euler2ToDcm(1, 2, 0.2, -0.3);
  p.sigma_PM = dcmToMrp(p.dcm_PM);
  // Put the thrust line through C: point = C - 2 * direction.
  const HubDynamics probe(cfg);
  const BodyKinematics k = probe.kinematics(p).body(0);
  const double m = probe.systemMass();
  const Vec3 c = (cfg.hub.mHub * cfg.hub.r_BcB_B + cfg.bodies[0].mass * k.r_PcB_B) / m;
  const Vec3 dir_B = k.dcm_BP * cfg.thrusters[0].thrDir_P.normalized();
  cfg.thrusters[0].thrLoc_P = k.dcm_BP.transpose() * (c - 2.0 * dir_B - k.r_PB_B);
  HubState x = initialState();
  x.omega_BN_B.setZero();
  HubPropagator prop(cfg, x);
  const ConstantPrescribedSource held(p);
  HubInputs in;
  in.thrusterForces = {20.0};
  const HubOutputs o0 = prop.outputs(held, in);
  prop.propagate(10.0, 0.1, held, in);
  const HubOutputs o1 = prop.outputs(held, in);
  EXPECT_LT(prop.state().omega_BN_B.norm(), kTolClosedForm);
  const Vec3 F_N = mrpToDcm(x.sigma_BN).transpose() * (20.0 * dir_B);
  EXPECT_LT((o1.v_CN_N - o0.v_CN_N - F_N * 10.0 / m).norm(), kTolClosedForm * 10.0);
  EXPECT_LT((prop.state().TotalAccumDV_CN_N - F_N * 10.0 / m).norm(), kTolClosedForm * 10.0);
  const testing::ThrustLoad thrust0 =
      testing::thrustLoad(prop.model(), prop.model().kinematics(p), 0, 20.0);
  EXPECT_LT((o0.accel.forceNonConservative_B - thrust0.force_B).norm(), kTolClosedForm);
  EXPECT_LT((thrust0.torque_B - c.cross(thrust0.force_B)).norm(), kTolClosedForm);
}

TEST(GimbaledThruster, OffsetThrustGivesItsTorqueAboutTheCentreOfMass) {
  const HubDynamicsConfig cfg = spacecraftConfig();
  PrescribedState p;
  p.dcm_PM = euler2ToDcm(1, 2, 0.2, -0.3);
  p.sigma_PM = dcmToMrp(p.dcm_PM);
  HubState x = initialState();
  x.omega_BN_B.setZero();
  const HubDynamics model(cfg);
  HubInputs in;
  in.thrusterForces = {20.0};
  const HubOutputs o = model.outputs(x, p, in);
  const TreeKinematics tree = model.kinematics(p);
  const BodyKinematics& k = tree.body(0);
  const double mH = cfg.hub.mHub, mP = cfg.bodies[0].mass, m = mH + mP;
  const Vec3 c = (mH * cfg.hub.r_BcB_B + mP * k.r_PcB_B) / m;
  const Vec3 F = 20.0 * (k.dcm_BP * cfg.thrusters[0].thrDir_P);
  const Vec3 rThr = k.r_PB_B + k.dcm_BP * cfg.thrusters[0].thrLoc_P;
  const Vec3 dH = cfg.hub.r_BcB_B - c, dP = k.r_PcB_B - c;
  const Mat3 IC = cfg.hub.IHubPntBc_B + k.IPntPc_B +
                  mH * (dH.squaredNorm() * Mat3::Identity() - dH * dH.transpose()) +
                  mP * (dP.squaredNorm() * Mat3::Identity() - dP * dP.transpose());
  const Vec3 expected = IC.ldlt().solve((rThr - c).cross(F));
  EXPECT_GT(expected.norm(), 1e-4);  // a real torque
  EXPECT_LT((o.accel.omegaDot_BN_B - expected).norm(), kTolClosedForm * expected.norm());
  // The thrust is the only non-conservative force here.
  EXPECT_LT((o.accel.forceNonConservative_B - F).norm(), kTolClosedForm);
  const testing::ThrustLoad thrust = testing::thrustLoad(model, tree, 0, 20.0);
  EXPECT_LT((thrust.force_B - F).norm(), kTolClosedForm);
  EXPECT_LT((thrust.torque_B - rThr.cross(F)).norm(), kTolClosedForm);
}

TEST(GimbaledThruster, MomentumChangesByTheImpulseWhileThePlatformMoves) {
  const SmoothPrescribedSource src(strongSmoothMotion());
  HubPropagator prop(spacecraftConfig(), initialState());
  HubInputs in;
  in.thrusterForces = {15.0};
  in.force_N = Vec3(0.5, -0.2, 0.1);
  in.torque_B = Vec3(0.02, 0.01, -0.03);
  constexpr int kSteps = kSlowBuild ? 200 : 2000;  // even, for Simpson's rule
  constexpr double h = 1e-3;
  std::vector<Vec3> force, torque;  // N components; torque about N's origin
  std::vector<Vec3> thrustForce_B;  // B components
  auto sample = [&]() {
    const HubOutputs o = prop.outputs(src, in);
    const Mat3 NB = mrpToDcm(prop.state().sigma_BN).transpose();
    const testing::ThrustLoad thrust = testing::thrustLoad(
        prop.model(), prop.model().kinematics(src.at(prop.time(), Limit::kRight)), 0, 15.0);
    const Vec3 F = NB * thrust.force_B + in.force_N;
    const Vec3 L_B = NB * (thrust.torque_B + in.torque_B);  // about B
    force.push_back(F);
    torque.push_back(L_B + prop.state().r_BN_N.cross(F));
    thrustForce_B.push_back(thrust.force_B);
    return o;
  };
  const HubOutputs o0 = sample();
  for (int i = 0; i < kSteps; ++i) {
    prop.step(h, src, in);
    sample();
  }
  const HubOutputs o1 = prop.outputs(src, in);
  Vec3 impulse = Vec3::Zero(), angularImpulse = Vec3::Zero();
  for (int i = 0; i + 2 <= kSteps; i += 2) {
    impulse += h / 3.0 * (force[i] + 4.0 * force[i + 1] + force[i + 2]);
    angularImpulse += h / 3.0 * (torque[i] + 4.0 * torque[i + 1] + torque[i + 2]);
  }
  EXPECT_LT((o1.P_N - o0.P_N - impulse).norm(), kTolImpulse * impulse.norm());
  EXPECT_LT((o1.H_N - o0.H_N - angularImpulse).norm(), kTolImpulse * angularImpulse.norm());
  EXPECT_LT((prop.model().systemMass() * prop.state().TotalAccumDV_CN_N - impulse).norm(),
            kTolImpulse * impulse.norm());
  // The thrust direction did turn with the platform.
  EXPECT_GT((thrustForce_B.back() - thrustForce_B.front()).norm(), 1.0);
}

// ---- errors --------------------------------------------------------------------------------

void expectInvalid(const HubDynamicsConfig& cfg, const std::string& fragment) {
  try {
    HubDynamics{cfg};
    ADD_FAILURE() << "accepted a config with a bad " << fragment;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(HubConfigValidation, RejectsBadValuesNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  HubDynamicsConfig c = spacecraftConfig();
  c.hub.mHub = 0.0;
  expectInvalid(c, "hub.mHub");
  c = spacecraftConfig();
  c.bodies[0].mass = nan;
  expectInvalid(c, "bodies[0].mass");
  c = spacecraftConfig();
  c.hub.IHubPntBc_B(0, 1) += 1.0;
  expectInvalid(c, "hub.IHubPntBc_B must be symmetric");
  c = spacecraftConfig();
  c.bodies[0].IPntPc_P = Vec3(1.0, -1.0, 1.0).asDiagonal();
  expectInvalid(c, "positive definite");
  c = spacecraftConfig();
  c.bodies[0].IPntPc_P = Vec3(1.0, 1.0, 2.5).asDiagonal();
  expectInvalid(c, "not physically possible");
  c = spacecraftConfig();
  c.bodies[0].IPntPc_P = Vec3(1.0, 1.5, 2.5).asDiagonal();  // thin plate: allowed
  EXPECT_NO_THROW(HubDynamics{c});
  c = spacecraftConfig();
  c.bodies[0].IPntPc_P = Vec3(1e-9, 1.0, 1.0).asDiagonal();  // condition number 1e9
  expectInvalid(c, "bodies[0].IPntPc_P is near-singular: its condition number");
  c = spacecraftConfig();
  c.bodies[0].IPntPc_P = Vec3(1e-4, 1.0, 1.0).asDiagonal();  // a long thin rod: allowed
  EXPECT_NO_THROW(HubDynamics{c});
  c = spacecraftConfig();
  c.bodies[0].r_MB_B(1) = nan;
  expectInvalid(c, "bodies[0].r_MB_B");
  c = spacecraftConfig();
  c.thrusters[0].thrDir_P = Vec3::Zero();
  expectInvalid(c, "thrusters[0].thrDir_P");
  c = spacecraftConfig();
  c.mu = -1.0;
  expectInvalid(c, "mu");
  HubState x;
  x.omega_BN_B(2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(HubPropagator(spacecraftConfig(), x), std::invalid_argument);
}

TEST(HubRunErrors, NonFinitePrescribedStateStopsTheRunNamingTimeAndQuantity) {
  const FunctionPrescribedSource src([](double t, Limit) {
    PrescribedState p;
    if (t >= 0.5) p.omega_PM_P(1) = std::numeric_limits<double>::quiet_NaN();
    return p;
  });
  HubPropagator prop(spacecraftConfig(), initialState());
  const std::string msg =
      test::thrownMessage<std::runtime_error>([&] { prop.propagate(1.0, 0.1, src, {}); });
  EXPECT_NE(msg.find("omega_PM_P"), std::string::npos) << msg;
  EXPECT_NE(msg.find("t = 0.5"), std::string::npos) << msg;
  EXPECT_TRUE(prop.state().omega_BN_B.allFinite());
}

TEST(HubRunErrors, NonFiniteStateStopsTheRunNamingTimeAndQuantity) {
  HubDynamicsConfig cfg = spacecraftConfig();
  cfg.hub.r_BcB_B.setZero();
  cfg.mu = 3.986004418e14;
  HubState x;  // at the centre of the attracting body: gravity is 0/0
  HubPropagator prop(cfg, x);
  const ConstantPrescribedSource held(PrescribedState{});
  const std::string msg =
      test::thrownMessage<std::runtime_error>([&] { prop.step(0.25, held, {}); });
  EXPECT_NE(msg.find("non-finite gravity force"), std::string::npos) << msg;
  EXPECT_NE(msg.find("t = 0 s"), std::string::npos) << msg;
  EXPECT_TRUE(prop.state().v_BN_N.allFinite());
  // A torque that overflows: the angular acceleration is infinite within the step.
  HubPropagator spin(spacecraftConfig(), initialState());
  HubInputs huge;
  huge.torque_B = Vec3(1e308, 1e308, 0.0);
  const std::string overflow =
      test::thrownMessage<std::runtime_error>([&] { spin.step(0.5, held, huge); });
  EXPECT_NE(overflow.find("non-finite"), std::string::npos) << overflow;
  EXPECT_NE(overflow.find("t = 0"), std::string::npos) << overflow;
  HubInputs bad;
  bad.thrusterForces = {-1.0};
  HubPropagator ok(spacecraftConfig(), initialState());
  EXPECT_THROW(ok.step(0.1, held, bad), std::runtime_error);
  bad = HubInputs{};
  bad.torque_B(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ok.step(0.1, held, bad), std::runtime_error);
}

}  // namespace
}  // namespace gimbalkit

namespace gimbalkit {
namespace {

// First same as last: a step given the accelerations the outputs computed at t0 equals the
// step that evaluates them itself, in both coupling modes and across a switch inside the step.
TEST(HubIntegration, FirstStageReuseGivesTheSameStep) {
  constexpr double kTolSameStep = 1e-15;
  const SegmentRotationSource src = table4Source();
  const HubDynamics model(spacecraftConfig());
  const HubInputs none{};
  for (CouplingMode mode : {CouplingMode::kExact, CouplingMode::kSampled}) {
    for (double t0 : {0.0, 0.495, 3.2}) {
      const HubState x0 = initialState();
      const HubOutputs o = model.outputs(x0, src.at(t0, Limit::kRight), none);
      IntegrationStats a, b;
      const HubState plain = hubStep(model, x0, t0, t0 + 0.01, src, none, {mode, true}, a);
      const HubState reused =
          hubStep(model, x0, t0, t0 + 0.01, src, none, {mode, true}, b, &o.accel);
      EXPECT_LT(stateError(plain, reused), kTolSameStep) << t0;
      EXPECT_EQ(a.rkSteps, b.rkSteps);
      HubAccelerations wrong = o.accel;  // and the given accelerations are really used
      wrong.omegaDot_BN_B += Vec3(1e-3, 0.0, 0.0);
      const HubState off = hubStep(model, x0, t0, t0 + 0.01, src, none, {mode, true}, b, &wrong);
      EXPECT_GT(stateError(plain, off), 1e3 * kTolSameStep);
    }
  }
}

}  // namespace
}  // namespace gimbalkit
