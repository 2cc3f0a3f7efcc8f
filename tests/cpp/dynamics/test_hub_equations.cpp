// Eqs. 27-28 against an independent formulation: Newton-Euler of the hub and the platform written
// separately in N components, with the mount force and torque as unknowns (12 x 12 solve).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "dynamics/hub_dynamics.h"
#include "dynamics_test_util.h"

namespace gimbalkit {
namespace {

using testing::randomConfig;
using testing::randomPrescribed;
using testing::randomState;
using testing::randomVec;

constexpr double kTolEquations = 1e-12;  // relative to the size of the compared quantity
// Central difference over +-kFdStep on a smooth motion: truncation ~ kFdStep^2 |third derivative|.
constexpr double kFdStep = 1e-4;               // [s]
constexpr double kTolFiniteDifference = 1e-7;  // relative
constexpr int kFuzzCases = 200;
constexpr double kMuEarth = 3.986004418e14;  // [m^3/s^2]

struct NewtonEulerSolution {
  Vec3 a_B_N;      // inertial acceleration of B
  Vec3 alpha_B_N;  // angular acceleration of B
  Vec3 F_m_N;      // force of the mount on the platform
  Vec3 T_m_N;      // torque of the mount on the platform about Pc
  Vec3 rho_PcB_N;  // platform centre of mass relative to B
};

// Both bodies' Newton-Euler equations, every vector in N components.
NewtonEulerSolution solveNewtonEuler(const HubDynamicsConfig& cfg, const HubState& x,
                                     const PrescribedState& p, const HubInputs& in) {
  const Mat3 NB = mrpToDcm(x.sigma_BN).transpose();
  const Mat3 MB = mrpToDcm(cfg.bodies[0].sigma_MB);
  const Mat3 NM = NB * MB.transpose();
  const Mat3 NP = NM * p.dcm_PM.transpose();
  const Vec3 wB = NB * x.omega_BN_B;
  const Vec3 wPM = NP * p.omega_PM_P;
  const Vec3 wP = wB + wPM;
  const Vec3 rhoBc = NB * cfg.hub.r_BcB_B;
  const Vec3 rhoM = NB * cfg.bodies[0].r_MB_B;
  const Vec3 q = NM * p.r_PM_M;
  const Vec3 qPrime = NM * p.rPrime_PM_M;  // M-frame derivative, N components
  const Vec3 qPP = NM * p.rPrimePrime_PM_M;
  const Vec3 s = NP * cfg.bodies[0].r_PcP_P;
  // Positions relative to B (small differences, no cancellation against |r_BN|).
  const Vec3 rhoP = rhoM + q, rhoPc = rhoM + q + s;
  const Mat3 IHub = NB * cfg.hub.IHubPntBc_B * NB.transpose();
  const Mat3 IP = NP * cfg.bodies[0].IPntPc_P * NP.transpose();
  const double mH = cfg.hub.mHub, mP = cfg.bodies[0].mass;

  // Applied loads.
  const Vec3 Fext = in.force_N + NB * in.force_B;  // at B
  const Vec3 Text = NB * in.torque_B;              // about B
  // The thruster on the body (thrusters[0]).
  const double thrust = in.thrusterForces.empty() ? 0.0 : in.thrusterForces[0];
  const Vec3 Fthr = thrust * (NP * cfg.thrusters[0].thrDir_P.normalized());
  const Vec3 rhoThr = rhoP + NP * cfg.thrusters[0].thrLoc_P;
  auto grav = [&](double m, const Vec3& r) -> Vec3 {
    return cfg.mu == 0.0 ? Vec3::Zero() : Vec3(-cfg.mu * m * r / std::pow(r.norm(), 3));
  };
  const Vec3 gHub = grav(mH, x.r_BN_N + rhoBc), gP = grav(mP, x.r_BN_N + rhoPc);

  // Residual of the 12 equations for unknowns z = (a_B, alpha_B, F_m, T_m); affine in z.
  using Vec12 = Eigen::Matrix<double, 12, 1>;
  auto residual = [&](const Vec12& z) -> Vec12 {
    const Vec3 aB = z.segment<3>(0), alB = z.segment<3>(3), Fm = z.segment<3>(6),
               Tm = z.segment<3>(9);
    const Vec3 aBc = aB + alB.cross(rhoBc) + wB.cross(wB.cross(rhoBc));
    const Vec3 aM = aB + alB.cross(rhoM) + wB.cross(wB.cross(rhoM));
    const Vec3 qDDot = qPP + 2.0 * wB.cross(qPrime) + alB.cross(q) + wB.cross(wB.cross(q));
    const Vec3 alP = alB + NP * p.omegaPrime_PM_P + wP.cross(wPM);
    const Vec3 aPc = aM + qDDot + alP.cross(s) + wP.cross(wP.cross(s));
    Vec12 r;
    r.segment<3>(0) = mH * aBc - (Fext + gHub - Fm);
    r.segment<3>(3) = IHub * alB + wB.cross(IHub * wB) -
                      (Text - rhoBc.cross(Fext) - Tm - (rhoPc - rhoBc).cross(Fm));
    r.segment<3>(6) = mP * aPc - (Fm + Fthr + gP);
    r.segment<3>(9) = IP * alP + wP.cross(IP * wP) - (Tm + (rhoThr - rhoPc).cross(Fthr));
    return r;
  };
  const Vec12 r0 = residual(Vec12::Zero());
  Eigen::Matrix<double, 12, 12> A;
  for (int j = 0; j < 12; ++j) A.col(j) = residual(Vec12::Unit(j)) - r0;
  const Vec12 z = A.fullPivLu().solve(-r0);
  return {z.segment<3>(0), z.segment<3>(3), z.segment<3>(6), z.segment<3>(9), rhoPc};
}

double relErr(const Vec3& a, const Vec3& b) { return (a - b).norm() / std::max(1.0, b.norm()); }

TEST(HubEquations, MatchNewtonEulerOfBothBodiesWithFuzzedFrames) {
  std::mt19937 rng(20240611);
  for (int n = 0; n < kFuzzCases; ++n) {
    HubDynamicsConfig cfg = randomConfig(rng);
    HubState x = randomState(rng);
    if (n % 2) {  // every other case in low Earth orbit with gravity
      cfg.mu = kMuEarth;
      x.r_BN_N = 7.0e6 * x.r_BN_N.normalized();
    }
    const PrescribedState p = randomPrescribed(rng);
    HubInputs in;
    in.force_N = randomVec(rng, 5.0);
    in.force_B = randomVec(rng, 5.0);
    in.torque_B = randomVec(rng, 2.0);
    in.thrusterForces = {3.0 * (n % 3)};
    const HubDynamics model(cfg);
    const HubOutputs o = model.outputs(x, p, in);
    const NewtonEulerSolution ref = solveNewtonEuler(cfg, x, p, in);
    const Mat3 NB = mrpToDcm(x.sigma_BN).transpose();
    EXPECT_LT(relErr(NB * o.accel.rDDot_BN_B, ref.a_B_N), kTolEquations) << "case " << n;
    EXPECT_LT(relErr(NB * o.accel.omegaDot_BN_B, ref.alpha_B_N), kTolEquations) << "case " << n;
    // The mount's reaction on the hub: -F_m, and about B -(T_m + r_PcB x F_m).
    EXPECT_LT(relErr(NB * o.bodies[0].mountForce_B, -ref.F_m_N), kTolEquations) << "case " << n;
    const Vec3 torqueOnHubAboutB = -(ref.T_m_N + ref.rho_PcB_N.cross(ref.F_m_N));
    EXPECT_LT(relErr(NB * o.bodies[0].mountTorque_B, torqueOnHubAboutB), kTolEquations)
        << "case " << n;
  }
}

TEST(HubEquations, RigidlyHeldPlatformMakesOneRigidBody) {
  // omega_PM = 0 and a fixed r_PM: the system is one rigid body; with a torque L about its
  // centre of mass C and omega = 0, omegaDot = I_C^-1 L and the CM accelerates as F / m.
  std::mt19937 rng(7);
  const HubDynamicsConfig cfg = randomConfig(rng);
  HubState x = randomState(rng);
  x.omega_BN_B.setZero();
  PrescribedState p = randomPrescribed(rng);
  p.omega_PM_P.setZero();
  p.omegaPrime_PM_P.setZero();
  p.rPrime_PM_M.setZero();
  p.rPrimePrime_PM_M.setZero();
  const HubDynamics model(cfg);
  const TreeKinematics k = model.kinematics(p);
  const double m = cfg.hub.mHub + cfg.bodies[0].mass;
  const Vec3 c = (cfg.hub.mHub * cfg.hub.r_BcB_B + cfg.bodies[0].mass * k.body(0).r_PcB_B) / m;
  const Vec3 dH = cfg.hub.r_BcB_B - c, dP = k.body(0).r_PcB_B - c;
  const Mat3 IC = cfg.hub.IHubPntBc_B + k.body(0).IPntPc_B +
                  cfg.hub.mHub * (dH.squaredNorm() * Mat3::Identity() - dH * dH.transpose()) +
                  cfg.bodies[0].mass * (dP.squaredNorm() * Mat3::Identity() - dP * dP.transpose());
  HubInputs in;
  in.force_B = Vec3(1.0, -2.0, 0.5);
  in.torque_B = Vec3(0.3, 0.1, -0.2);
  const HubAccelerations a = model.accelerations(x, p, in);
  const Vec3 L_C = in.torque_B + (Vec3::Zero() - c).cross(in.force_B);  // force acts at B
  const Vec3 wDot = IC.ldlt().solve(L_C);
  EXPECT_LT(relErr(a.omegaDot_BN_B, wDot), kTolEquations);
  const Vec3 aC = a.rDDot_BN_B + a.omegaDot_BN_B.cross(c);
  EXPECT_LT(relErr(aC, in.force_B / m), kTolEquations);
}

TEST(HubEquations, PlatformTermsAreTheMassPropertiesAndTheirRates) {
  // The terms kinematics shares between stages, against their definitions: the system
  // inertia about B built body by body, its B-frame derivative by central differences along a
  // smooth motion, the inverse about C, the platform's relative angular momentum about B.
  std::mt19937 rng(5);
  SmoothMotionParams sm;
  sm.dcm_P0M = euler3ToDcm(3, 2, 1, Vec3(0.4, -0.3, 0.2));
  sm.axis1 = Vec3(1.0, 0.2, -0.3);
  sm.amplitude1 = 0.7;
  sm.frequency1 = 1.3;
  sm.phase1 = 0.2;
  sm.axis2 = Vec3(-0.1, 1.0, 0.4);
  sm.amplitude2 = 0.5;
  sm.frequency2 = 0.8;
  sm.r0_PM_M = Vec3(0.1, -0.2, 0.05);
  sm.rAmplitude_PM_M = Vec3(0.03, 0.02, -0.04);
  sm.rFrequency = 1.7;
  const SmoothPrescribedSource src(sm);
  auto parallelAxis = [](double mass, const Vec3& d) -> Mat3 {
    return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  };
  for (int n = 0; n < 20; ++n) {
    const HubDynamicsConfig cfg = randomConfig(rng);
    const HubDynamics model(cfg);
    const double t = 0.37 * n, mH = cfg.hub.mHub, mP = cfg.bodies[0].mass, m = mH + mP;
    const TreeKinematics k = model.kinematics(src.at(t, Limit::kRight));
    const Vec3 rBc = cfg.hub.r_BcB_B, r = k.body(0).r_PcB_B;
    const Mat3 IB =
        cfg.hub.IHubPntBc_B + parallelAxis(mH, rBc) + k.body(0).IPntPc_B + parallelAxis(mP, r);
    EXPECT_LT((k.IScPntB_B - IB).norm(), kTolEquations * IB.norm()) << n;
    const Vec3 c = (mH * rBc + mP * r) / m;
    EXPECT_LT((k.r_CB_B - c).norm(), kTolEquations * (c.norm() + 1.0)) << n;
    const Mat3 IC = IB - parallelAxis(m, c);
    EXPECT_LT((k.IScPntCInv_B * IC - Mat3::Identity()).norm(), kTolEquations) << n;
    const Vec3 h = k.body(0).IPntPc_B * k.body(0).omega_PB_B + mP * r.cross(k.body(0).rPrime_PcB_B);
    EXPECT_LT((k.hRel_B - h).norm(), kTolEquations * (h.norm() + 1.0)) << n;
    const TreeKinematics kPlus = model.kinematics(src.at(t + kFdStep, Limit::kRight));
    const TreeKinematics kMinus = model.kinematics(src.at(t - kFdStep, Limit::kRight));
    const Mat3 IPrime = (kPlus.IScPntB_B - kMinus.IScPntB_B) / (2.0 * kFdStep);
    EXPECT_LT((k.IScPntBPrime_B - IPrime).norm(), kTolFiniteDifference * IB.norm()) << n;
    const Vec3 cPrime = (kPlus.r_CB_B - kMinus.r_CB_B) / (2.0 * kFdStep);
    EXPECT_LT((k.rPrime_CB_B - cPrime).norm(), kTolFiniteDifference) << n;
  }
}

}  // namespace
}  // namespace gimbalkit
