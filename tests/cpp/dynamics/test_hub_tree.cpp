// The hub carrying a tree of prescribed bodies: Eqs. 27-28 summed over the tree and the joint
// reactions against an independent Newton-Euler written per body (N components, the joint loads
// as unknowns), momentum and energy balance over long fuzzed runs, the tree of one against the
// single-body code path's recorded numbers, joint power, velocity jumps, bad trees.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynamics/hub_dynamics.h"
#include "dynamics_test_util.h"

namespace gimbalkit {
namespace {

using testing::kSlowBuild;
using testing::makeSegments;
using testing::randomDcm;
using testing::randomInertia;
using testing::randomPrescribed;
using testing::randomState;
using testing::randomVec;

constexpr double kTolTreeEquations = 1e-11;  // relative to the size of the compared quantity
constexpr double kTolConservation = 1e-11;   // relative momentum drift over a fuzzed run
constexpr double kTolEnergyBalance = 1e-10;  // relative energy balance residual
constexpr double kTolGolden = 1e-12;         // relative, tree of one vs the recorded numbers
constexpr double kTolSameModel = 1e-12;      // relative, two descriptions of one system
constexpr double kTolJointPower = 1e-10;     // [W] relative to the torques times the rates
constexpr double kMuEarth = 3.986004418e14;  // [m^3/s^2]
constexpr int kFuzzCases = 200;

double relErr(const Vec3& a, const Vec3& b) { return (a - b).norm() / std::max(1.0, b.norm()); }

// ---- fuzzed trees ----------------------------------------------------------------------------

// A random tree of n bodies of depth at most 3 (the hub is depth 0), every mount non-identity,
// offsets everywhere, with randomConfig's thruster on body 0 (thrusters[0]) and 0 to 3 further
// thrusters on random bodies or the hub.
HubDynamicsConfig randomTree(std::mt19937& rng, int n) {
  HubDynamicsConfig c = testing::randomConfig(rng);
  std::vector<int> depth{1};
  for (int i = 1; i < n; ++i) {
    PrescribedBodyConfig b = testing::randomTreeBody(rng);
    std::vector<int> allowed{kHub};
    for (int q = 0; q < i; ++q) {
      if (depth[static_cast<std::size_t>(q)] < 3) allowed.push_back(q);
    }
    b.parent = allowed[static_cast<std::size_t>(rng() % allowed.size())];
    depth.push_back(b.parent == kHub ? 1 : depth[static_cast<std::size_t>(b.parent)] + 1);
    c.bodies.push_back(b);
  }
  const int thrusters = static_cast<int>(rng() % 4);
  for (int j = 0; j < thrusters; ++j) {
    ThrusterConfig t;
    t.body = static_cast<int>(rng() % static_cast<unsigned>(n + 1)) - 1;
    t.thrLoc_P = randomVec(rng, 0.5);
    t.thrDir_P = randomVec(rng, 1.0).normalized();
    c.thrusters.push_back(t);
  }
  return c;
}

const PrescribedBodyConfig& bodyConfig(const HubDynamicsConfig& c, std::size_t i) {
  return c.bodies[i];
}

struct NewtonEulerTree {
  Vec3 a_B_N, alpha_B_N;
  std::vector<Vec3> F_N, T_N;  // joint force on body j and torque about P_j, N components
  std::vector<Mat3> dcm_NM;    // each body's mount frame
  std::vector<Vec3> rho_PM_N;  // P_j relative to M_j
};

// Every body's Newton-Euler equations in N components with the hub's accelerations and the joint
// loads (force on body j from its parent, torque about P_j) as unknowns: 6 + 6 n equations,
// affine in the unknowns, solved by columns.
NewtonEulerTree solveTree(const HubDynamicsConfig& cfg, const HubState& x,
                          const std::vector<PrescribedState>& p, const HubInputs& in) {
  const std::size_t n = p.size();
  const Mat3 NB = mrpToDcm(x.sigma_BN).transpose();
  const Vec3 wB = NB * x.omega_BN_B;
  // Per body: frames, positions relative to B, angular velocities (no unknowns in these).
  std::vector<Mat3> NM(n), NP(n);
  std::vector<Vec3> rhoP(n), rhoPc(n), wP(n), wRel(n), rhoM(n);
  for (std::size_t i = 0; i < n; ++i) {
    const PrescribedBodyConfig& b = bodyConfig(cfg, i);
    const Mat3 NF = b.parent == kHub ? NB : NP[static_cast<std::size_t>(b.parent)];
    const Vec3 rhoF = b.parent == kHub ? Vec3::Zero() : rhoP[static_cast<std::size_t>(b.parent)];
    const Vec3 wF = b.parent == kHub ? wB : wP[static_cast<std::size_t>(b.parent)];
    NM[i] = NF * mrpToDcm(b.sigma_MB).transpose();
    NP[i] = NM[i] * p[i].dcm_PM.transpose();
    rhoM[i] = rhoF + NF * b.r_MB_B;
    rhoP[i] = rhoM[i] + NM[i] * p[i].r_PM_M;
    rhoPc[i] = rhoP[i] + NP[i] * b.r_PcP_P;
    wRel[i] = NP[i] * p[i].omega_PM_P;
    wP[i] = wF + wRel[i];
  }
  auto grav = [&](double m, const Vec3& rho) -> Vec3 {
    const Vec3 r = x.r_BN_N + rho;
    return cfg.mu == 0.0 ? Vec3::Zero() : Vec3(-cfg.mu * m * r / std::pow(r.norm(), 3));
  };
  // Thrusters: point (relative to B) and force, N components, on body index (or -1: hub).
  struct Thrust {
    int body;
    Vec3 rho, F;
  };
  std::vector<Thrust> thrusts;
  for (std::size_t j = 0; j < cfg.thrusters.size() && j < in.thrusterForces.size(); ++j) {
    const ThrusterConfig& t = cfg.thrusters[j];
    const Mat3 N_ = t.body == kHub ? NB : NP[static_cast<std::size_t>(t.body)];
    const Vec3 o = t.body == kHub ? Vec3::Zero() : rhoP[static_cast<std::size_t>(t.body)];
    thrusts.push_back(
        {t.body, o + N_ * t.thrLoc_P, in.thrusterForces[j] * (N_ * t.thrDir_P.normalized())});
  }
  const Vec3 rhoBc = NB * cfg.hub.r_BcB_B;
  const Mat3 IHub = NB * cfg.hub.IHubPntBc_B * NB.transpose();
  const Vec3 Fext = in.force_N + NB * in.force_B;
  const Vec3 Text = NB * in.torque_B;

  const int dim = 6 + 6 * static_cast<int>(n);
  using VecX = Eigen::VectorXd;
  auto residual = [&](const VecX& z) -> VecX {
    const Vec3 aB = z.segment<3>(0), alB = z.segment<3>(3);
    auto F = [&](std::size_t j) -> Vec3 { return z.segment<3>(6 + 6 * static_cast<int>(j)); };
    auto T = [&](std::size_t j) -> Vec3 { return z.segment<3>(9 + 6 * static_cast<int>(j)); };
    std::vector<Vec3> aP(n), alP(n), aPc(n);
    for (std::size_t i = 0; i < n; ++i) {
      const PrescribedBodyConfig& b = bodyConfig(cfg, i);
      const bool hub = b.parent == kHub;
      const auto q = static_cast<std::size_t>(hub ? 0 : b.parent);
      const Vec3 aF = hub ? aB : aP[q], alF = hub ? alB : alP[q], wF = hub ? wB : wP[q];
      const Vec3 rhoF = hub ? Vec3::Zero() : rhoP[q];
      // P moves in the parent frame F (M fixed in F): acceleration of a point moving in a
      // rotating frame.
      const Vec3 d = rhoP[i] - rhoF;
      const Vec3 vRel = NM[i] * p[i].rPrime_PM_M, aRel = NM[i] * p[i].rPrimePrime_PM_M;
      aP[i] = aF + alF.cross(d) + wF.cross(wF.cross(d)) + 2.0 * wF.cross(vRel) + aRel;
      alP[i] = alF + NP[i] * p[i].omegaPrime_PM_P + wF.cross(wRel[i]);
      const Vec3 s = rhoPc[i] - rhoP[i];
      aPc[i] = aP[i] + alP[i].cross(s) + wP[i].cross(wP[i].cross(s));
    }
    VecX r(dim);
    // Hub.
    Vec3 force = Fext + grav(cfg.hub.mHub, rhoBc);
    Vec3 torque = Text + (-rhoBc).cross(Fext);
    for (const Thrust& t : thrusts) {
      if (t.body == kHub) {
        force += t.F;
        torque += (t.rho - rhoBc).cross(t.F);
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (bodyConfig(cfg, k).parent == kHub) {
        force -= F(k);
        torque -= T(k) + (rhoP[k] - rhoBc).cross(F(k));
      }
    }
    const Vec3 aBc = aB + alB.cross(rhoBc) + wB.cross(wB.cross(rhoBc));
    r.segment<3>(0) = cfg.hub.mHub * aBc - force;
    r.segment<3>(3) = IHub * alB + wB.cross(IHub * wB) - torque;
    // Bodies.
    for (std::size_t j = 0; j < n; ++j) {
      const PrescribedBodyConfig& b = bodyConfig(cfg, j);
      Vec3 f = F(j) + grav(b.mass, rhoPc[j]);
      Vec3 tq = T(j) + (rhoP[j] - rhoPc[j]).cross(F(j));
      for (const Thrust& t : thrusts) {
        if (t.body == static_cast<int>(j)) {
          f += t.F;
          tq += (t.rho - rhoPc[j]).cross(t.F);
        }
      }
      for (std::size_t k = j + 1; k < n; ++k) {
        if (bodyConfig(cfg, k).parent == static_cast<int>(j)) {
          f -= F(k);
          tq -= T(k) + (rhoP[k] - rhoPc[j]).cross(F(k));
        }
      }
      const Mat3 I = NP[j] * b.IPntPc_P * NP[j].transpose();
      r.segment<3>(6 + 6 * static_cast<int>(j)) = b.mass * aPc[j] - f;
      r.segment<3>(9 + 6 * static_cast<int>(j)) = I * alP[j] + wP[j].cross(I * wP[j]) - tq;
    }
    return r;
  };
  const VecX r0 = residual(VecX::Zero(dim));
  Eigen::MatrixXd A(dim, dim);
  for (int j = 0; j < dim; ++j) A.col(j) = residual(VecX::Unit(dim, j)) - r0;
  const VecX z = A.fullPivLu().solve(-r0);
  NewtonEulerTree out;
  out.a_B_N = z.segment<3>(0);
  out.alpha_B_N = z.segment<3>(3);
  for (std::size_t j = 0; j < n; ++j) {
    out.F_N.push_back(z.segment<3>(6 + 6 * static_cast<int>(j)));
    out.T_N.push_back(z.segment<3>(9 + 6 * static_cast<int>(j)));
    out.dcm_NM.push_back(NM[j]);
    out.rho_PM_N.push_back(rhoP[j] - rhoM[j]);
  }
  return out;
}

TEST(HubTree, MatchesNewtonEulerOfEveryBodyWithFuzzedTrees) {
  std::mt19937 rng(20250113);
  double worst = 0.0;
  for (int c = 0; c < kFuzzCases; ++c) {
    const int n = 1 + static_cast<int>(rng() % 6);
    HubDynamicsConfig cfg = randomTree(rng, n);
    HubState x = randomState(rng);
    if (c % 2) {  // every other case in low Earth orbit with gravity
      cfg.mu = kMuEarth;
      x.r_BN_N = 7.0e6 * x.r_BN_N.normalized();
    }
    std::vector<PrescribedState> p;
    for (int i = 0; i < n; ++i) p.push_back(randomPrescribed(rng));
    HubInputs in;
    in.force_N = randomVec(rng, 5.0);
    in.force_B = randomVec(rng, 5.0);
    in.torque_B = randomVec(rng, 2.0);
    in.thrusterForces.push_back(3.0 * (c % 3));  // randomConfig's thruster on body 0
    for (std::size_t j = 1; j < cfg.thrusters.size(); ++j) {
      in.thrusterForces.push_back(2.0 + (j - 1));
    }
    const HubDynamics model(cfg);
    const HubOutputs o = model.outputs(x, p, in);
    const NewtonEulerTree ref = solveTree(cfg, x, p, in);
    const Mat3 NB = mrpToDcm(x.sigma_BN).transpose();
    const double ea = relErr(NB * o.accel.rDDot_BN_B, ref.a_B_N);
    const double ew = relErr(NB * o.accel.omegaDot_BN_B, ref.alpha_B_N);
    EXPECT_LT(ea, kTolTreeEquations) << "case " << c;
    EXPECT_LT(ew, kTolTreeEquations) << "case " << c;
    worst = std::max({worst, ea, ew});
    for (int j = 0; j < n; ++j) {
      const auto js = static_cast<std::size_t>(j);
      const Mat3 MN = ref.dcm_NM[js].transpose();
      const Vec3 F_M = MN * ref.F_N[js];
      const Vec3 T_M = MN * (ref.T_N[js] + ref.rho_PM_N[js].cross(ref.F_N[js]));
      const double ef = relErr(o.bodies[js].jointForce_M, F_M);
      const double et = relErr(o.bodies[js].jointTorque_M, T_M);
      EXPECT_LT(ef, kTolTreeEquations) << "case " << c << " body " << j;
      EXPECT_LT(et, kTolTreeEquations) << "case " << c << " body " << j;
      worst = std::max({worst, ef, et});
    }
  }
  std::printf("worst relative difference to the per-body Newton-Euler: %.2e\n", worst);
}

// ---- fuzzed runs: momentum and energy --------------------------------------------------------

SmoothMotionParams randomSmooth(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SmoothMotionParams sm;
  sm.dcm_P0M = randomDcm(rng);
  sm.axis1 = randomVec(rng, 1.0).normalized();
  sm.amplitude1 = 0.2 + 0.5 * u(rng);
  sm.frequency1 = 0.3 + 1.0 * u(rng);
  sm.phase1 = 3.0 * u(rng);
  sm.axis2 = randomVec(rng, 1.0).normalized();
  sm.amplitude2 = 0.2 + 0.4 * u(rng);
  sm.frequency2 = 0.3 + 1.0 * u(rng);
  sm.phase2 = 3.0 * u(rng);
  sm.r0_PM_M = randomVec(rng, 0.2);
  sm.rAmplitude_PM_M = randomVec(rng, 0.05);
  sm.rFrequency = 0.5 + u(rng);
  return sm;
}

struct TreeRun {
  HubDynamicsConfig cfg;
  std::vector<std::unique_ptr<PrescribedMotionSource>> owned;
  std::vector<const PrescribedMotionSource*> sources;
};

// A fuzzed tree whose bodies follow smooth motions, or bang-bang segments off the step grid.
TreeRun randomRun(std::mt19937& rng, int n) {
  TreeRun r;
  r.cfg = randomTree(rng, n);
  for (int i = 0; i < n; ++i) {
    if (i % 3 == 2) {
      const Mat3 dcm0 = randomDcm(rng);
      r.owned.push_back(std::make_unique<SegmentRotationSource>(
          dcm0,
          makeSegments(dcm0, 3, randomVec(rng, 1.0), 3, randomVec(rng, 1.0), 0.3, 0.0371, 0.77),
          randomVec(rng, 0.2)));
    } else {
      r.owned.push_back(std::make_unique<SmoothPrescribedSource>(randomSmooth(rng)));
    }
    r.sources.push_back(r.owned.back().get());
  }
  return r;
}

// The energies and works that take part in the balance: the residual is relative to this. The
// kinetic energies enter whole: their round-off (and that of the momentum, ~1e-14 of P) bounds
// the residual, e.g. the orbital energy in orbit.
double energyScale(const HubOutputs& o0, const HubOutputs& o1, const HubState& x) {
  double s = o0.rotKineticEnergy + o1.rotKineticEnergy + o0.orbKineticEnergy + o1.orbKineticEnergy +
             std::abs(o1.potentialEnergy - o0.potentialEnergy) + std::abs(x.thrustWork) +
             std::abs(x.externalWork);
  for (double w : x.actuatorWork) s += std::abs(w);
  return s;
}

TEST(HubTree, FreeTreesConserveMomentumAndBalanceEnergy) {
  constexpr double kRunTime = kSlowBuild ? 1.0 : 20.0;  // [s]
  constexpr double h = 0.005;
  std::mt19937 rng(77);
  for (int c = 0; c < 6; ++c) {
    const int n = 1 + 3 * c % 8;
    TreeRun run = randomRun(rng, n);
    const HubInputs none{};
    // Momentum: a fuzzed state (moving centre of mass).
    const HubState xMoving = randomState(rng);
    HubPropagator prop(run.cfg, xMoving);
    const HubOutputs o0 = prop.outputs(run.sources, none);
    prop.propagate(kRunTime, h, run.sources, none);
    const HubOutputs o1 = prop.outputs(run.sources, none);
    const double dP = (o1.P_N - o0.P_N).norm() / o0.P_N.norm();
    const double dH = (o1.H_N - o0.H_N).norm() / o0.H_N.norm();
    EXPECT_LT(dP, kTolConservation) << c;
    EXPECT_LT(dH, kTolConservation) << c;
    // Energy: the same with B at rest initially, so that the balance is measured against the
    // energy the joints exchange rather than a large translational energy.
    HubState xSlow = xMoving;
    xSlow.v_BN_N.setZero();
    HubPropagator slow(run.cfg, xSlow);
    const HubOutputs s0 = slow.outputs(run.sources, none);
    const HubState x0 = slow.state();
    slow.propagate(kRunTime, h, run.sources, none);
    const HubOutputs s1 = slow.outputs(run.sources, none);
    const double residual = energyBalanceResidual(s0, x0, s1, slow.state());
    const double rel = std::abs(residual) / energyScale(s0, s1, slow.state());
    std::printf(
        "free tree of %d: drift P %.2e H_N %.2e, energy residual %.2e J (%.2e rel), "
        "actuator work %.3g J\n",
        n, dP, dH, residual, rel, accumulatedWork(slow.state()));
    EXPECT_LT(rel, kTolEnergyBalance) << c;
    // The actuators really do work (the balance is not trivially 0 = 0).
    EXPECT_GT(std::abs(accumulatedWork(slow.state())), 1e-3) << c;
  }
}

TEST(HubTree, LoadedTreesInOrbitBalanceEnergy) {
  // Thrusters on bodies and the hub, input force and torque, gravity as a potential.
  constexpr double kRunTime = kSlowBuild ? 1.0 : 20.0;  // [s]
  constexpr double h = 0.005;
  std::mt19937 rng(78);
  for (int c = 0; c < 4; ++c) {
    const int n = 2 + 2 * c;
    TreeRun run = randomRun(rng, n);
    run.cfg.mu = kMuEarth;
    HubState x = randomState(rng);
    x.r_BN_N = 7.0e6 * x.r_BN_N.normalized();
    x.v_BN_N = 7.5e3 * x.r_BN_N.cross(randomVec(rng, 1.0)).normalized();
    HubPropagator prop(run.cfg, x);
    HubInputs in;
    in.force_N = randomVec(rng, 5.0);
    in.force_B = randomVec(rng, 5.0);
    in.torque_B = randomVec(rng, 2.0);
    in.thrusterForces.assign(run.cfg.thrusters.size(), 3.0);
    in.thrusterForces[0] = 4.0;  // randomConfig's thruster on body 0
    const HubOutputs o0 = prop.outputs(run.sources, in);
    const HubState x0 = prop.state();
    prop.propagate(kRunTime, h, run.sources, in);
    const HubOutputs o1 = prop.outputs(run.sources, in);
    const HubState& x1 = prop.state();
    const double residual = energyBalanceResidual(o0, x0, o1, x1);
    const double rel = std::abs(residual) / energyScale(o0, o1, x1);
    std::printf(
        "loaded tree of %d in orbit: residual %.2e J (%.2e rel); thrust work %.4g J, "
        "external %.4g J, potential change %.4g J\n",
        n, residual, rel, x1.thrustWork, x1.externalWork, o1.potentialEnergy - o0.potentialEnergy);
    EXPECT_LT(rel, kTolEnergyBalance) << c;
    EXPECT_GT(std::abs(x1.thrustWork), 1.0) << c;
    EXPECT_GT(std::abs(x1.externalWork), 1e-3) << c;
  }
}

// ---- the tree of one and equivalent descriptions ----------------------------------------------

// The configuration, source and inputs of the recorded run (tests/cpp/dynamics, this file's
// golden values were printed by the single-body code path before the tree, commit ed5afb1).
HubDynamicsConfig goldenConfig() {
  HubDynamicsConfig c = testing::referenceSpacecraft();  // the thruster on body 0
  c.mu = kMuEarth;
  return c;
}

SmoothMotionParams goldenMotion() {
  SmoothMotionParams sm;
  sm.dcm_P0M = euler3ToDcm(3, 2, 1, Vec3(0.4, -0.3, 0.2));
  sm.axis1 = Vec3(1.0, 0.2, -0.3).normalized();
  sm.amplitude1 = 0.7;
  sm.frequency1 = 1.3;
  sm.phase1 = 0.2;
  sm.axis2 = Vec3(-0.1, 1.0, 0.4).normalized();
  sm.amplitude2 = 0.5;
  sm.frequency2 = 0.8;
  sm.r0_PM_M = Vec3(0.1, -0.2, 0.05);
  sm.rAmplitude_PM_M = Vec3(0.03, 0.02, -0.04);
  sm.rFrequency = 1.7;
  return sm;
}

HubState goldenInitial() {
  HubState x;
  x.r_BN_N = Vec3(7.0e6, 1.0e5, -2.0e5);
  x.v_BN_N = Vec3(10.0, 7500.0, 30.0);
  x.sigma_BN = Vec3(0.2, -0.1, 0.3);
  x.omega_BN_B = Vec3(0.01, -0.005, 0.02);
  return x;
}

HubInputs goldenInputs() {
  HubInputs in;
  in.force_N = Vec3(0.5, -0.2, 0.1);
  in.force_B = Vec3(0.1, 0.3, -0.2);
  in.torque_B = Vec3(0.02, 0.01, -0.03);
  in.thrusterForces = {5.0};
  return in;
}

struct Golden {
  Vec3 r_BN_N, v_BN_N, sigma_BN, omega_BN_B, dvCN, dvBdy, dvBN, H_N, P_N, mountForce_B,
      mountTorque_B, mountTorquePntP_P, sigma_PN, omega_PN_P;
  double rot, orb, jointPower;
};

// 3 s at 10 ms in orbit with thrust, force and torque inputs, printed by the single-body code.
const Golden kGoldenExact{{6999993.440956416, 122499.4815195048, -199909.01203715516},
                          {-14.368812989846989, 7499.63172825286, 30.675527712530318},
                          {0.22566064894429835, -0.08608627855573375, 0.3211356481403734},
                          {0.04617967677278383, 0.010005313542965933, 0.01808931561441424},
                          {-0.01495844228450608, 0.001885776970412952, -0.0033191607570053567},
                          {-0.006318741216533449, 0.012769138268877697, -0.005686595872935849},
                          {-0.001786842002896463, 0.00024228816291477939, -0.028076734694182412},
                          {1277549810784.2634, -180072425748.31418, 44624260701510.12},
                          {-12214.922657385727, 6374686.444854845, 26073.494673556706},
                          {1.20607134554146, 12.909904637747957, 6.15799300558227},
                          {-26.05533904145, -0.6792986124484368, 9.41596371229986},
                          {10.971112134797504, -0.5879102276963132, 0.39573888674643065},
                          {0.15993288566230257, 0.056849355112479946, 0.39713209030710195},
                          {-0.46426531121574577, -0.2966645924265071, -0.08468099674288215},
                          2.5767711648262965,
                          23904386059.80948,
                          -5.290470517414305};
const Golden kGoldenSampled{{6999993.440983951, 122499.48146408511, -199909.0119516388},
                            {-14.368791342134424, 7499.631772392133, 30.675452578281785},
                            {0.22561504624009182, -0.08608989681552812, 0.32114831831147433},
                            {0.04633676989149911, 0.010084571341210546, 0.018028335033749537},
                            {-0.01495782764964192, 0.0018859290681411723, -0.0033210661089560244},
                            {-0.006318845730172049, 0.012769000014220704, -0.005686769563230991},
                            {-0.001798273435705262, 0.00019623247338854593, -0.02815308084769525},
                            {1277549811150.8242, -180071852096.10196, 44624261092303.39},
                            {-12214.864424409381, 6374686.501700046, 26073.41105993246},
                            {1.2046121483689376, 12.91011489661065, 6.155341532042797},
                            {-26.054297622509505, -0.6801324614695277, 9.415269713833073},
                            {10.970964810854166, -0.5879621432777407, 0.39578062444351847},
                            {0.15988443332686456, 0.05684958427801557, 0.39713013265559566},
                            {-0.46409313918034184, -0.2965977522279979, -0.08465716701697981},
                            2.58052297839921,
                            23904386482.725845,
                            -5.290386780122928};

void expectNear(const Vec3& a, const Vec3& b, const char* what) {
  EXPECT_LT((a - b).norm(), kTolGolden * std::max(1.0, b.norm())) << what;
}

TEST(HubTree, TreeOfOneEqualsTheSingleBodyCodePath) {
  const SmoothPrescribedSource src(goldenMotion());
  for (CouplingMode mode : {CouplingMode::kExact, CouplingMode::kSampled}) {
    const Golden& g = mode == CouplingMode::kExact ? kGoldenExact : kGoldenSampled;
    HubPropagator prop(goldenConfig(), goldenInitial());
    prop.propagate(3.0, 0.01, src, goldenInputs(), {mode, true});
    const HubState& s = prop.state();
    const HubOutputs o = prop.outputs(src, goldenInputs());
    expectNear(s.r_BN_N, g.r_BN_N, "r_BN_N");
    expectNear(s.v_BN_N, g.v_BN_N, "v_BN_N");
    expectNear(s.sigma_BN, g.sigma_BN, "sigma_BN");
    expectNear(s.omega_BN_B, g.omega_BN_B, "omega_BN_B");
    expectNear(s.TotalAccumDV_CN_N, g.dvCN, "TotalAccumDV_CN_N");
    expectNear(s.TotalAccumDVBdy, g.dvBdy, "TotalAccumDVBdy");
    expectNear(s.TotalAccumDV_BN_B, g.dvBN, "TotalAccumDV_BN_B");
    expectNear(o.H_N, g.H_N, "H_N");
    expectNear(o.P_N, g.P_N, "P_N");
    ASSERT_EQ(o.bodies.size(), 1u);
    const BodyOutputs& b = o.bodies[0];
    expectNear(b.mountForce_B, g.mountForce_B, "mountForce_B");
    expectNear(b.mountTorque_B, g.mountTorque_B, "mountTorque_B");
    expectNear(b.jointTorquePntP_P, g.mountTorquePntP_P, "mountTorquePntP_P");
    expectNear(b.sigma_PN, g.sigma_PN, "sigma_PN");
    expectNear(b.omega_PN_P, g.omega_PN_P, "omega_PN_P");
    EXPECT_NEAR(o.rotKineticEnergy, g.rot, kTolGolden * g.rot);
    EXPECT_NEAR(o.orbKineticEnergy, g.orb, kTolGolden * g.orb);
    EXPECT_NEAR(b.jointPower, g.jointPower, kTolGolden * std::abs(g.jointPower));
  }
}

TEST(HubTree, ThrusterListEntryOnBodyZeroEqualsTheGimbaledThruster) {
  const SmoothPrescribedSource src(goldenMotion());
  // The same thruster on body 0 listed again after the golden one, the force on the second.
  HubDynamicsConfig listed = goldenConfig();
  ThrusterConfig t;
  t.body = 0;
  t.thrLoc_P = listed.thrusters[0].thrLoc_P;
  t.thrDir_P = listed.thrusters[0].thrDir_P;
  listed.thrusters.push_back(t);
  HubInputs a = goldenInputs(), b = goldenInputs();
  b.thrusterForces = {0.0, a.thrusterForces[0]};
  HubPropagator pa(goldenConfig(), goldenInitial()), pb(listed, goldenInitial());
  pa.propagate(2.0, 0.01, src, a);
  pb.propagate(2.0, 0.01, src, b);
  EXPECT_LT(testing::stateError(pa.state(), pb.state()), kTolSameModel);
  EXPECT_NEAR(pa.state().thrustWork, pb.state().thrustWork,
              kTolSameModel * std::abs(pa.state().thrustWork));
}

TEST(HubTree, BodyFixedToItsParentIsOneRigidBodyWithTheParent) {
  // Body 0 split in two: a core carrying a fixed (constant-source) part with non-identity mount
  // and offsets; their combined mass properties make the single body of the reference.
  std::mt19937 rng(11);
  HubDynamicsConfig split = goldenConfig();
  split.mu = 0.0;
  PrescribedBodyConfig part;
  part.mass = 12.0;
  part.IPntPc_P = randomInertia(rng, 1.0);
  part.r_PcP_P = Vec3(0.1, -0.2, 0.3);
  part.r_MB_B = Vec3(0.2, 0.3, -0.4);
  part.sigma_MB = Vec3(0.2, -0.3, 0.1);
  part.parent = 0;
  split.bodies.push_back(part);
  PrescribedState fixedState;
  fixedState.dcm_PM = euler3ToDcm(3, 1, 3, Vec3(0.3, 0.5, -0.2));
  fixedState.sigma_PM = dcmToMrp(fixedState.dcm_PM);
  fixedState.r_PM_M = Vec3(0.05, 0.0, -0.1);
  // The combined body in body 0's frame.
  const Mat3 dcm_P0P1 = mrpToDcm(part.sigma_MB).transpose() * fixedState.dcm_PM.transpose();
  const Vec3 r_P1P0 = part.r_MB_B + mrpToDcm(part.sigma_MB).transpose() * fixedState.r_PM_M;
  const Vec3 rPc1 = r_P1P0 + dcm_P0P1 * part.r_PcP_P;
  const PrescribedBodyConfig& core = split.bodies[0];
  const double m = core.mass + part.mass;
  const Vec3 rPc = (core.mass * core.r_PcP_P + part.mass * rPc1) / m;
  auto parallel = [](double mass, const Vec3& d) -> Mat3 {
    return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  };
  HubDynamicsConfig whole = split;
  whole.bodies.resize(1);
  whole.bodies[0].mass = m;
  whole.bodies[0].r_PcP_P = rPc;
  whole.bodies[0].IPntPc_P = core.IPntPc_P + parallel(core.mass, core.r_PcP_P - rPc) +
                             dcm_P0P1 * part.IPntPc_P * dcm_P0P1.transpose() +
                             parallel(part.mass, rPc1 - rPc);
  const SmoothPrescribedSource motion(goldenMotion());
  const ConstantPrescribedSource fixed(fixedState);
  const std::vector<const PrescribedMotionSource*> both{&motion, &fixed};
  HubInputs in = goldenInputs();
  HubPropagator ps(split, goldenInitial()), pw(whole, goldenInitial());
  ps.propagate(3.0, 0.01, both, in);
  pw.propagate(3.0, 0.01, motion, in);
  EXPECT_LT(testing::stateError(ps.state(), pw.state()), kTolSameModel);
  const HubOutputs os = ps.outputs(both, in), ow = pw.outputs(motion, in);
  EXPECT_LT(relErr(os.H_N, ow.H_N), kTolSameModel);
  // The joint of body 0 carries the whole: the same reaction and power.
  EXPECT_LT(relErr(os.bodies[0].jointForce_M, ow.bodies[0].jointForce_M), kTolSameModel);
  EXPECT_LT(relErr(os.bodies[0].jointTorque_M, ow.bodies[0].jointTorque_M), kTolSameModel);
  EXPECT_NEAR(os.actuatorPower, ow.actuatorPower, kTolSameModel * std::abs(ow.actuatorPower));
  EXPECT_EQ(os.bodies[1].actuatorPower, 0.0);  // a fixed joint does no work
  EXPECT_NEAR(ps.state().actuatorWork[0], pw.state().actuatorWork[0],
              kTolSameModel * std::abs(pw.state().actuatorWork[0]));
}

// ---- joint power -----------------------------------------------------------------------------

// SmoothPrescribedSource with the joint columns of its two rotations: omega_PM_P = J1 phi1Dot +
// J2 phi2Dot with J1 = [PI] axis1, J2 = axis2 (a two-joint drive), no translation.
class TwoJointSource final : public PrescribedMotionSource {
 public:
  explicit TwoJointSource(const SmoothMotionParams& p) : p_(p), smooth_(p) {}
  PrescribedState at(double t, Limit limit) const override {
    PrescribedState s = smooth_.at(t, limit);
    const double phi2 = p_.amplitude2 * std::sin(p_.frequency2 * t + p_.phase2);
    s.jointAxis1_P = principalRotationToDcm(p_.axis2, phi2) * p_.axis1;
    s.jointAxis2_P = p_.axis2;
    s.jointRate1 = p_.amplitude1 * p_.frequency1 * std::cos(p_.frequency1 * t + p_.phase1);
    s.jointRate2 = p_.amplitude2 * p_.frequency2 * std::cos(p_.frequency2 * t + p_.phase2);
    return s;
  }
  void breakpoints(double, double, std::vector<double>&) const override {}

 private:
  SmoothMotionParams p_;
  SmoothPrescribedSource smooth_;
};

TEST(HubTree, JointPowerIsTheSumOfActuatorTorquesTimesRates) {
  std::mt19937 rng(5);
  for (int c = 0; c < 10; ++c) {
    const int n = 1 + c % 5;
    HubDynamicsConfig cfg = randomTree(rng, n);
    std::vector<std::unique_ptr<TwoJointSource>> owned;
    std::vector<const PrescribedMotionSource*> sources;
    for (int i = 0; i < n; ++i) {
      SmoothMotionParams sm = randomSmooth(rng);
      sm.rAmplitude_PM_M.setZero();  // rotation only: the joints drive the whole motion
      owned.push_back(std::make_unique<TwoJointSource>(sm));
      sources.push_back(owned.back().get());
    }
    HubPropagator prop(cfg, randomState(rng));
    HubInputs in;
    in.thrusterForces.assign(cfg.thrusters.size(), 0.0);
    in.thrusterForces[0] = 2.0;  // randomConfig's thruster on body 0
    prop.propagate(0.37 * (c + 1), 0.01, sources, in);
    const HubOutputs o = prop.outputs(sources, in);
    for (int i = 0; i < n; ++i) {
      const auto is = static_cast<std::size_t>(i);
      const PrescribedState s = sources[is]->at(prop.time(), Limit::kRight);
      ASSERT_LT(
          (s.jointAxis1_P * s.jointRate1 + s.jointAxis2_P * s.jointRate2 - s.omega_PM_P).norm(),
          1e-14);  // the test source's columns are right
      const BodyOutputs& b = o.bodies[is];
      const double scale =
          std::abs(b.actuatorTorque * s.jointRate1) + std::abs(b.actuatorTorque2 * s.jointRate2);
      EXPECT_GT(scale, 1e-6) << c << " " << i;
      EXPECT_NEAR(b.actuatorPower, b.jointTorquePower, kTolJointPower * (1.0 + scale))
          << c << " " << i;
    }
  }
}

// ---- velocity jumps on any body --------------------------------------------------------------

// Rotation about a fixed axis whose rate switches from w0 to w1 at tJump (angle continuous): the
// prescribed velocity jumps there.
class RateJumpSource final : public PrescribedMotionSource {
 public:
  RateJumpSource(const Vec3& axis, double w0, double w1, double tJump)
      : axis_(axis.normalized()), w0_(w0), w1_(w1), tJump_(tJump) {}
  PrescribedState at(double t, Limit limit) const override {
    const bool after = t > tJump_ || (t == tJump_ && limit == Limit::kRight);
    const double w = after ? w1_ : w0_;
    const double angle = t <= tJump_ ? w0_ * t : w0_ * tJump_ + w1_ * (t - tJump_);
    PrescribedState s;
    s.dcm_PM = principalRotationToDcm(axis_, angle);
    s.sigma_PM = dcmToMrp(s.dcm_PM);
    s.omega_PM_P = w * axis_;
    return s;
  }
  void breakpoints(double t0, double t1, std::vector<double>& out) const override {
    if (tJump_ > t0 && tJump_ < t1) out.push_back(tJump_);
  }

 private:
  Vec3 axis_;
  double w0_, w1_, tJump_;
};

TEST(HubTree, VelocityJumpOfANestedBodyConservesMomentumAndBalancesEnergy) {
  std::mt19937 rng(3);
  for (int c = 0; c < 6; ++c) {
    const int n = 3;
    HubDynamicsConfig cfg = randomTree(rng, n);
    cfg.thrusters.clear();
    cfg.bodies[1].parent = 0;  // body 1 on body 0, body 2 on body 1 or the hub
    cfg.bodies[2].parent = c % 2 ? 1 : kHub;
    const SmoothPrescribedSource smooth(randomSmooth(rng));
    const RateJumpSource jumpy(randomVec(rng, 1.0), 0.2, -0.5, 0.1234 + 0.1 * c);
    const RateJumpSource jumpy2(randomVec(rng, 1.0), -0.1, 0.3, 0.3371);
    const std::vector<const PrescribedMotionSource*> sources{&smooth, &jumpy, &jumpy2};
    HubPropagator prop(cfg, randomState(rng));
    const HubOutputs o0 = prop.outputs(sources, {});
    const HubState x0 = prop.state();
    prop.propagate(1.0, 0.0025, sources, {});
    const HubOutputs o1 = prop.outputs(sources, {});
    EXPECT_EQ(prop.stats().velocityJumps, 2u);
    EXPECT_LT((o1.P_N - o0.P_N).norm() / o0.P_N.norm(), kTolConservation);
    EXPECT_LT((o1.H_N - o0.H_N).norm() / o0.H_N.norm(), kTolConservation);
    const double residual = energyBalanceResidual(o0, x0, o1, prop.state());
    const double rel = std::abs(residual) / energyScale(o0, o1, prop.state());
    EXPECT_LT(rel, kTolEnergyBalance) << c << ": " << residual << " J";
  }
}

TEST(HubTree, VelocityJumpWorkIsTheKineticEnergyChange) {
  // At one instant: the hub's jump, the joints' impulsive work, and T after minus T before.
  std::mt19937 rng(9);
  for (int c = 0; c < 20; ++c) {
    const int n = 1 + c % 5;
    HubDynamicsConfig cfg = randomTree(rng, n);
    const HubDynamics model(cfg);
    std::vector<PrescribedState> before, after;
    for (int i = 0; i < n; ++i) {
      before.push_back(randomPrescribed(rng));
      after.push_back(before.back());
      after.back().omega_PM_P += randomVec(rng, 0.2);
      after.back().rPrime_PM_M += randomVec(rng, 0.05);
    }
    const TreeKinematics k0 = model.kinematics(before), k1 = model.kinematics(after);
    const HubState x0 = randomState(rng);
    Vec3 dv, dw;
    model.velocityJump(k0, k1, dv, dw);
    HubState x1 = x0;
    x1.v_BN_N += mrpToDcm(x0.sigma_BN).transpose() * dv;
    x1.omega_BN_B += dw;
    std::vector<double> work(static_cast<std::size_t>(n), 0.0);
    model.velocityJumpWork(k0, k1, dv, dw, work.data());
    const HubOutputs o0 = model.outputs(x0, before, {}), o1 = model.outputs(x1, after, {});
    double w = 0.0;
    for (double e : work) w += e;
    const double dT = mechanicalEnergy(o1) - mechanicalEnergy(o0);
    EXPECT_NEAR(w, dT, 1e-9 * (std::abs(dT) + o0.rotKineticEnergy)) << c;
    EXPECT_LT(relErr(o1.H_N, o0.H_N), 1e-13) << c;
  }
}

// The balance of the motion relative to the centre of mass (issue 22): in orbit the absolute
// balance's floor is the round-off of the orbital energy (~1e-16 of 3e10 J), larger than the
// joints' work; the relative one is measured against the energies that take part.
double relativeEnergyScale(const HubOutputs& o0, const HubOutputs& o1, const HubState& x) {
  double s = o0.rotKineticEnergy + o1.rotKineticEnergy + std::abs(x.relativeLoadWork);
  for (double w : x.actuatorWork) s += std::abs(w);
  return s;
}

TEST(HubTree, RelativeEnergyBalanceChecksTheJointsInOrbit) {
  constexpr double kTolRelativeBalance = 1e-10;  // relative to the energies taking part
  constexpr double kRunTime = kSlowBuild ? 1.0 : 20.0;  // [s]
  constexpr double h = 0.005;
  std::mt19937 rng(79);
  for (int c = 0; c < 4; ++c) {
    const int n = 2 + 2 * c;
    TreeRun run = randomRun(rng, n);
    run.cfg.mu = kMuEarth;
    // A velocity jump on the last body, at a whole number of steps (a step's end) or inside one.
    run.owned.push_back(std::make_unique<RateJumpSource>(randomVec(rng, 1.0), 0.1, -0.2,
                                                          c % 2 ? 0.4 : 0.4 + 0.3 * h));
    run.sources.back() = run.owned.back().get();
    HubState x = randomState(rng);
    x.r_BN_N = 7.0e6 * x.r_BN_N.normalized();
    x.v_BN_N = 7.5e3 * x.r_BN_N.cross(randomVec(rng, 1.0)).normalized();
    HubPropagator prop(run.cfg, x);
    HubInputs in;
    in.force_N = randomVec(rng, 5.0);
    in.force_B = randomVec(rng, 5.0);
    in.torque_B = randomVec(rng, 2.0);
    in.thrusterForces.assign(run.cfg.thrusters.size(), 3.0);
    in.thrusterForces[0] = 4.0;  // randomConfig's thruster on body 0
    const HubOutputs o0 = prop.outputs(run.sources, in);
    const HubState x0 = prop.state();
    prop.propagate(kRunTime, h, run.sources, in);
    const HubOutputs o1 = prop.outputs(run.sources, in);
    const HubState& x1 = prop.state();
    const double residual = relativeEnergyBalanceResidual(o0, x0, o1, x1);
    const double scale = relativeEnergyScale(o0, o1, x1);
    std::printf(
        "tree of %d in orbit, relative balance: residual %.2e J (%.2e rel); actuator %.4g J, "
        "loads relative to C %.4g J, absolute balance %.2e J\n",
        n, residual, std::abs(residual) / scale, accumulatedWork(x1) - x1.thrustWork -
        x1.externalWork, x1.relativeLoadWork, energyBalanceResidual(o0, x0, o1, x1));
    EXPECT_EQ(prop.stats().velocityJumps, 1u) << c;
    EXPECT_LT(std::abs(residual), kTolRelativeBalance * scale) << c;
    EXPECT_GT(std::abs(x1.relativeLoadWork), 1e-6) << c;  // the loads do work relative to C
  }
}

// The relative load power is each load's force times its point's velocity relative to C, the
// gravity gradient included: against a direct sum over N-frame velocities at one instant.
TEST(HubTree, RelativeLoadPowerIsTheLoadsPowerRelativeToTheCentreOfMass) {
  std::mt19937 rng(81);
  for (int c = 0; c < 20; ++c) {
    const int n = 1 + c % 4;
    HubDynamicsConfig cfg = randomTree(rng, n);
    cfg.mu = c % 2 ? kMuEarth : 0.0;
    const HubDynamics model(cfg);
    std::vector<PrescribedState> p;
    for (int i = 0; i < n; ++i) p.push_back(randomPrescribed(rng));
    HubState x = randomState(rng);
    x.r_BN_N = 7.0e6 * x.r_BN_N.normalized();
    HubInputs in;
    in.force_N = randomVec(rng, 5.0);
    in.force_B = randomVec(rng, 5.0);
    in.torque_B = randomVec(rng, 2.0);
    in.thrusterForces.assign(cfg.thrusters.size(), 3.0);
    in.thrusterForces[0] = 4.0;  // randomConfig's thruster on body 0
    const HubOutputs o = model.outputs(x, p, in);
    // Independently: the total power of the loads minus the total force times v_C, with the
    // gravity power from each centre of mass's inertial velocity.
    const TreeKinematics k = model.kinematics(p);
    const Mat3 NB = mrpToDcm(x.sigma_BN).transpose();
    const Vec3 v_B = NB.transpose() * x.v_BN_N;
    auto vel = [&](const Vec3& r, const Vec3& rPrime) {
      return Vec3(v_B + x.omega_BN_B.cross(r) + rPrime);
    };
    const Vec3 vC = vel(k.r_CB_B, k.rPrime_CB_B);
    Vec3 Ftot = NB.transpose() * in.force_N + in.force_B;
    double power = Ftot.dot(v_B) + in.torque_B.dot(x.omega_BN_B) + o.thrustPower;
    Vec3 Fthr = Vec3::Zero();
    {
      // The thrusters' total force, from the model's own.
      for (const ThrusterModel& j : model.thrusterModels()) {
        const double f = in.thrusterForces[static_cast<std::size_t>(j.input)];
        const Mat3 BP = j.body == kHub ? Mat3::Identity() : k.body(static_cast<std::size_t>(j.body)).dcm_BP;
        Fthr += f * (BP * j.thrDir_P);
      }
    }
    Ftot += Fthr;
    if (cfg.mu != 0.0) {
      auto g = [&](double m, const Vec3& r) {
        const Vec3 rN = x.r_BN_N + NB * r;
        return Vec3(NB.transpose() * (-cfg.mu * m * rN / std::pow(rN.norm(), 3)));
      };
      const Vec3 gHub = g(cfg.hub.mHub, cfg.hub.r_BcB_B);
      power += gHub.dot(vel(cfg.hub.r_BcB_B, Vec3::Zero()));
      Ftot += gHub;
      for (int i = 0; i < n; ++i) {
        const BodyKinematics& b = k.body(static_cast<std::size_t>(i));
        const Vec3 gi = g(bodyConfig(cfg, static_cast<std::size_t>(i)).mass, b.r_PcB_B);
        power += gi.dot(vel(b.r_PcB_B, b.rPrime_PcB_B));
        Ftot += gi;
      }
    }
    const double expected = power - Ftot.dot(vC);
    const double scale = std::abs(power) + Ftot.norm() * vC.norm();
    EXPECT_NEAR(o.relativeLoadPower, expected, 1e-9 * scale) << c;
    EXPECT_GT(std::abs(o.relativeLoadPower), 1e-6) << c;
  }
}

// ---- sampled coupling ------------------------------------------------------------------------

TEST(HubTree, SampledTreeOfHeldMotionsEqualsExact) {
  // Constant-rate motions (omegaPrime = 0, rPrimePrime = 0): holding the accelerations is exact.
  std::mt19937 rng(21);
  const int n = 4;
  HubDynamicsConfig cfg = randomTree(rng, n);
  std::vector<std::unique_ptr<RateJumpSource>> owned;
  std::vector<const PrescribedMotionSource*> sources;
  for (int i = 0; i < n; ++i) {
    owned.push_back(
        std::make_unique<RateJumpSource>(randomVec(rng, 1.0), 0.2 + 0.1 * i, 0.2 + 0.1 * i, 100.0));
    sources.push_back(owned.back().get());
  }
  const HubState x = randomState(rng);
  HubPropagator exact(cfg, x), sampled(cfg, x);
  exact.propagate(2.0, 0.01, sources, {}, {CouplingMode::kExact, true});
  sampled.propagate(2.0, 0.01, sources, {}, {CouplingMode::kSampled, true});
  EXPECT_LT(testing::stateError(exact.state(), sampled.state()), 1e-9);
  EXPECT_GT(testing::stateError(exact.state(), x), 1e-3);  // it moved
}

// ---- bad trees and inputs --------------------------------------------------------------------

void expectInvalid(const HubDynamicsConfig& c, const std::string& needle) {
  try {
    validateConfig(c);
    ADD_FAILURE() << "accepted; expected an error naming " << needle;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(HubTree, BadTreesAreRefusedNamingTheField) {
  HubDynamicsConfig c;
  c.bodies.resize(3);
  c.bodies[1].parent = 1;  // itself
  expectInvalid(c, "bodies[1].parent");
  c.bodies[1].parent = 2;  // a later body
  expectInvalid(c, "bodies[1].parent");
  c.bodies[1].parent = -2;
  expectInvalid(c, "got -2");
  c.bodies[1].parent = 0;
  c.bodies[2].parent = 1;
  EXPECT_NO_THROW(validateConfig(c));
  c.bodies[0].parent = 0;
  expectInvalid(c, "bodies[0].parent");
  c.bodies[0].parent = kHub;
  c.bodies[2].mass = 0.0;
  expectInvalid(c, "bodies[2].mass");
  c.bodies[2].mass = 1.0;
  c.thrusters.resize(1);
  c.thrusters[0].body = 3;
  expectInvalid(c, "thrusters[0].body");
  c.thrusters[0].body = 2;
  c.thrusters[0].thrDir_P.setZero();
  expectInvalid(c, "thrusters[0].thrDir_P");
}

TEST(HubTree, BadInputsAndSourceCountsAreRefused) {
  HubDynamicsConfig c;
  c.bodies.resize(2);
  c.thrusters.resize(2);
  HubPropagator prop(c, HubState{});
  const ConstantPrescribedSource rest(PrescribedState{});
  const std::vector<const PrescribedMotionSource*> two{&rest, &rest};
  HubInputs in;
  in.thrusterForces = {1.0};  // not one per thruster
  EXPECT_THROW(prop.step(0.1, two, in), std::runtime_error);
  in.thrusterForces = {1.0, -1.0};
  EXPECT_THROW(prop.step(0.1, two, in), std::runtime_error);
  in.thrusterForces = {1.0, 2.0};
  EXPECT_THROW(prop.step(0.1, rest, in), std::invalid_argument);  // one source, two bodies
  EXPECT_NO_THROW(prop.step(0.1, two, in));
  EXPECT_EQ(prop.state().actuatorWork.size(), 2u);
}

}  // namespace
}  // namespace gimbalkit
