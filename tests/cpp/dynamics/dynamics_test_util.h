// Shared fixtures of the dynamics tests: seeded random configurations and a Table 4-like
// sequence of bang-bang rotation segments.
#pragma once

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "dynamics/hub_dynamics.h"
#include "dynamics/prescribed_motion.h"

namespace gimbalkit::testing {

//! Debug (and Debug + sanitizer) builds run Eigen unoptimised, ~1000x slower: the long runs
//! are shortened there; the Release suite runs them in full.
#ifdef NDEBUG
inline constexpr bool kSlowBuild = false;
#else
inline constexpr bool kSlowBuild = true;
#endif

inline Vec3 randomVec(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return scale * Vec3(u(rng), u(rng), u(rng));
}

inline Mat3 randomDcm(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  return euler3ToDcm(3, 2, 1, Vec3(u(rng), 0.5 * u(rng), u(rng)));
}

//! Random physical inertia: principal moments in [lo, 2 lo] (triangle inequality holds).
inline Mat3 randomInertia(std::mt19937& rng, double lo) {
  std::uniform_real_distribution<double> u(lo, 2.0 * lo);
  const Mat3 R = randomDcm(rng);
  return R * Vec3(u(rng), u(rng), u(rng)).asDiagonal() * R.transpose();
}

//! One body on the hub (bodies[0]) carrying a thruster (thrusters[0], its force
//! HubInputs::thrusterForces[0]); offsets everywhere, non-identity mount.
inline HubDynamicsConfig randomConfig(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  HubDynamicsConfig c;
  c.hub.mHub = 500.0 + 500.0 * u(rng);
  c.hub.IHubPntBc_B = randomInertia(rng, 400.0);
  c.hub.r_BcB_B = randomVec(rng, 0.3);
  PrescribedBodyConfig& b = c.bodies.emplace_back();
  b.mass = 20.0 + 80.0 * u(rng);
  b.IPntPc_P = randomInertia(rng, 5.0);
  b.r_PcP_P = randomVec(rng, 0.4);
  b.r_MB_B = randomVec(rng, 1.5);
  b.sigma_MB = dcmToMrp(randomDcm(rng));
  ThrusterConfig& t = c.thrusters.emplace_back();
  t.body = 0;
  t.thrLoc_P = randomVec(rng, 0.5);
  t.thrDir_P = randomVec(rng, 1.0).normalized();
  return c;
}

//! A random body for a tree (parent kHub): mass in [5, 45] kg, principal moments in [2, 4]
//! kg m^2, offsets everywhere, non-identity mount.
inline PrescribedBodyConfig randomTreeBody(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PrescribedBodyConfig b;
  b.mass = 5.0 + 40.0 * u(rng);
  b.IPntPc_P = randomInertia(rng, 2.0);
  b.r_PcP_P = randomVec(rng, 0.4);
  b.r_MB_B = randomVec(rng, 1.0);
  b.sigma_MB = dcmToMrp(randomDcm(rng));
  return b;
}

//! The fixed spacecraft of the integration tests: an 800 kg hub with an offset, rotated
//! inertia and one 50 kg body (non-identity mount) carrying the gimbaled thruster
//! (thrusters[0], firing along -z of P).
inline HubDynamicsConfig referenceSpacecraft() {
  HubDynamicsConfig c;
  c.hub.mHub = 800.0;
  const Mat3 R = euler3ToDcm(3, 2, 1, Vec3(0.2, -0.1, 0.35));
  c.hub.IHubPntBc_B = R * Vec3(900.0, 800.0, 600.0).asDiagonal() * R.transpose();
  c.hub.r_BcB_B = Vec3(0.1, -0.05, 0.2);
  PrescribedBodyConfig& b = c.bodies.emplace_back();
  b.mass = 50.0;
  const Mat3 Q = euler3ToDcm(1, 2, 3, Vec3(-0.3, 0.4, 0.1));
  b.IPntPc_P = Q * Vec3(6.0, 5.0, 3.0).asDiagonal() * Q.transpose();
  b.r_PcP_P = Vec3(0.05, 0.02, 0.4);
  b.r_MB_B = Vec3(0.3, -0.2, 1.1);
  b.sigma_MB = Vec3(0.1, 0.2, -0.15);
  ThrusterConfig& t = c.thrusters.emplace_back();
  t.body = 0;
  t.thrLoc_P = Vec3(0.0, 0.0, 0.6);
  t.thrDir_P = Vec3(0.0, 0.0, -1.0);
  return c;
}

//! A smooth two-axis rotation with a translation (unnormalised axes; the source normalises
//! them); tests derive their variants from it.
inline SmoothMotionParams smoothMotion() {
  SmoothMotionParams p;
  p.dcm_P0M = euler3ToDcm(3, 2, 1, Vec3(0.3, -0.5, 1.1));
  p.axis1 = Vec3(0.2, 1.0, -0.4);
  p.amplitude1 = 0.7;
  p.frequency1 = 1.3;
  p.phase1 = 0.2;
  p.axis2 = Vec3(-0.6, 0.1, 0.8);
  p.amplitude2 = 0.4;
  p.frequency2 = 2.1;
  p.phase2 = -0.9;
  p.r0_PM_M = Vec3(0.1, -0.2, 0.3);
  p.rAmplitude_PM_M = Vec3(0.05, 0.02, -0.03);
  p.rFrequency = 1.7;
  return p;
}

//! A hub of the default HubConfig carrying one body of the default PrescribedBodyConfig.
inline HubDynamicsConfig oneDefaultBody() {
  HubDynamicsConfig c;
  c.bodies.resize(1);
  return c;
}

//! The force and torque about B (B components) of thruster j of the model at kinematics k with
//! force magnitude thrust.
struct ThrustLoad {
  Vec3 force_B{Vec3::Zero()};
  Vec3 torque_B{Vec3::Zero()};
};
inline ThrustLoad thrustLoad(const HubDynamics& model, const TreeKinematics& k, std::size_t j,
                             double thrust) {
  const ThrusterModel& t = model.thrusterModels()[j];
  ThrustLoad out;
  if (t.body == kHub) {
    out.force_B = thrust * t.thrDir_P;
    out.torque_B = t.thrLoc_P.cross(out.force_B);
  } else {
    const BodyKinematics& b = k.body(static_cast<std::size_t>(t.body));
    out.force_B = thrust * (b.dcm_BP * t.thrDir_P);
    out.torque_B = (b.r_PB_B + b.dcm_BP * t.thrLoc_P).cross(out.force_B);
  }
  return out;
}

inline HubState randomState(std::mt19937& rng) {
  HubState x;
  x.r_BN_N = randomVec(rng, 1000.0);
  x.v_BN_N = randomVec(rng, 10.0);
  x.sigma_BN = dcmToMrp(randomDcm(rng));
  x.omega_BN_B = randomVec(rng, 0.05);
  return x;
}

inline PrescribedState randomPrescribed(std::mt19937& rng) {
  PrescribedState p;
  p.dcm_PM = randomDcm(rng);
  p.sigma_PM = dcmToMrp(p.dcm_PM);
  p.omega_PM_P = randomVec(rng, 0.3);
  p.omegaPrime_PM_P = randomVec(rng, 0.5);
  p.r_PM_M = randomVec(rng, 0.3);
  p.rPrime_PM_M = randomVec(rng, 0.1);
  p.rPrimePrime_PM_M = randomVec(rng, 0.2);
  return p;
}

//! p at rest (every rate +0) at its pose.
inline PrescribedState resting(PrescribedState p) {
  p.omega_PM_P.setZero();
  p.omegaPrime_PM_P.setZero();
  p.rPrime_PM_M.setZero();
  p.rPrimePrime_PM_M.setZero();
  return p;
}

//! The hub of randomConfig with five bodies: 0 and 3 on the hub, 1 on 0, 2 on 1, 4 on 2 (leaves
//! on the hub and nested chains), every mount turned and offset, a thruster on every body.
inline HubDynamicsConfig randomTree(std::mt19937& rng) {
  HubDynamicsConfig c = randomConfig(rng);
  for (int parent : {0, 1, kHub, 2}) {
    PrescribedBodyConfig b;
    b.mass = 5.0 + 20.0 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    b.IPntPc_P = randomInertia(rng, 2.0);
    b.r_PcP_P = randomVec(rng, 0.4);
    b.r_MB_B = randomVec(rng, 1.0);
    b.sigma_MB = dcmToMrp(randomDcm(rng));
    b.parent = parent;
    c.bodies.push_back(b);
  }
  for (int body = 1; body < 5; ++body) {
    ThrusterConfig t;
    t.body = body;
    t.thrLoc_P = randomVec(rng, 0.5);
    t.thrDir_P = randomVec(rng, 1.0).normalized();
    c.thrusters.push_back(t);
  }
  c.mu = 3.986004418e14;
  return c;
}

//! n1 one-second segments about axis1, then n2 about axis2 (P components), each turning by
//! stepAngle, starting at time tStart from dcm0.
inline std::vector<RotationSegment> makeSegments(const Mat3& dcm0, int n1, const Vec3& axis1,
                                                 int n2, const Vec3& axis2, double stepAngle,
                                                 double tStart = 0.0, double duration = 1.0) {
  std::vector<RotationSegment> segs;
  Mat3 dcm = dcm0;
  for (int i = 0; i < n1 + n2; ++i) {
    const Vec3 axis = (i < n1 ? axis1 : axis2).normalized();
    RotationSegment s;
    s.t0 = tStart + duration * i;
    s.tf = tStart + duration * (i + 1);
    s.dcm_P0M = dcm;
    s.axis_P = axis;
    s.phiRef = stepAngle;
    segs.push_back(s);
    dcm = principalRotationToDcm(axis, stepAngle) * dcm;
  }
  return segs;
}

//! The state difference used by the convergence tests (attitude through the DCM).
inline double stateError(const HubState& a, const HubState& b) {
  const double dr = (a.r_BN_N - b.r_BN_N).norm();
  const double dv = (a.v_BN_N - b.v_BN_N).norm();
  const double ds = (mrpToDcm(a.sigma_BN) - mrpToDcm(b.sigma_BN)).norm();
  const double dw = (a.omega_BN_B - b.omega_BN_B).norm();
  return dr + dv + ds + dw;
}

}  // namespace gimbalkit::testing
