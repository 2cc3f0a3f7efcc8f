// The prescribed-effector terms (Basilisk's StateEffector split of Eqs. 27-28) against
// HubDynamics, which solves the same equations its own way: every platform term, the
// back-substitution vectors and the mount reaction, on fuzzed frames and states.
#include <gtest/gtest.h>

#include <vector>

#include "dynamics/hub_dynamics.h"
#include "dynamics/prescribed_effector_terms.h"
#include "dynamics/prescribed_motion.h"
#include "dynamics_test_util.h"

namespace gimbalkit {
namespace {

constexpr double kTolClosedForm = 1e-12;

void expectNear(const Vec3& a, const Vec3& b, double scale, const char* what) {
  EXPECT_LE((a - b).norm(), kTolClosedForm * scale)
      << what << ": " << a.transpose() << " vs " << b.transpose();
}

void expectNear(const Mat3& a, const Mat3& b, double scale, const char* what) {
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), kTolClosedForm * scale) << what;
}

HubDynamicsConfig fuzzedConfig() {
  HubDynamicsConfig c;
  c.hub.mHub = 800.0;
  c.hub.IHubPntBc_B << 900.0, 10.0, -5.0, 10.0, 800.0, 3.0, -5.0, 3.0, 600.0;
  c.hub.r_BcB_B = Vec3::Zero();  // so the hub's inertia about B is IHubPntBc_B
  PrescribedBodyConfig& b = c.bodies.emplace_back();
  b.mass = 50.0;
  b.IPntPc_P << 10.0, 0.5, 0.2, 0.5, 9.0, -0.3, 0.2, -0.3, 5.0;
  b.r_PcP_P = Vec3(0.05, 0.1, 0.3);
  b.r_MB_B = Vec3(0.3, -0.4, -1.0);
  b.sigma_MB = Vec3(0.2, 0.1, -0.3);
  return c;
}

std::vector<PrescribedState> fuzzedStates() {
  SmoothMotionParams p = testing::smoothMotion();
  p.axis1 = p.axis1.normalized();
  p.phase1 = 0.0;
  p.axis2 = p.axis2.normalized();
  const SmoothPrescribedSource src(p);
  std::vector<PrescribedState> out;
  for (double t : {0.0, 0.37, 1.9, 4.2, 7.7}) out.push_back(src.at(t, Limit::kRight));
  return out;
}

TEST(PrescribedEffectorTerms, EqualHubDynamicsPlatformTerms) {
  const HubDynamicsConfig cfg = fuzzedConfig();
  const HubDynamics model(cfg);
  const Vec3 omega_BN_B(0.01, -0.02, 0.015);
  for (const PrescribedState& p : fuzzedStates()) {
    const TreeKinematics k = model.kinematics(p);
    const PrescribedEffectorTerms e =
        prescribedEffectorTerms(cfg.bodies[0], model.bodyModel(0).dcm_FM, p);
    const double r = k.body(0).r_PcB_B.norm(), I = cfg.bodies[0].IPntPc_P.norm();
    expectNear(e.r_PcB_B, k.body(0).r_PcB_B, r, "r_PcB_B");
    expectNear(e.rPrime_PcB_B, k.body(0).rPrime_PcB_B, k.body(0).rPrime_PcB_B.norm(),
               "rPrime_PcB_B");
    expectNear(e.rPrimePrime_PcB_B, k.body(0).rPrimePrime_PcB_B, k.body(0).rPrimePrime_PcB_B.norm(),
               "rPrimePrime_PcB_B");
    expectNear(e.omega_PB_B, k.body(0).omega_PB_B, k.body(0).omega_PB_B.norm(), "omega_PB_B");
    expectNear(e.IPntPc_B, k.body(0).IPntPc_B, I, "IPntPc_B");
    // The effector's mass properties are the system's minus the hub's (about B).
    const double mr2 = cfg.bodies[0].mass * r * r;
    expectNear(e.IEffPntB_B, Mat3(k.IScPntB_B - cfg.hub.IHubPntBc_B), I + mr2, "IEffPntB_B");
    expectNear(e.IEffPrimePntB_B, k.IScPntBPrime_B, k.IScPntBPrime_B.norm(), "IEffPrimePntB_B");
    expectNear(e.vecTrans, k.eq27Platform, k.eq27Platform.norm(), "vecTrans");
    // HubDynamics: R28 = L + eq28Platform - I'_sc w - w x (I_sc w + hRel); the spacecraft adds
    // -I'_sc w - w x I_sc w itself, so the effector's vector is eq28Platform - w x hRel.
    const Vec3 expected = k.eq28Platform - omega_BN_B.cross(k.hRel_B);
    expectNear(prescribedEffectorVecRot(e, omega_BN_B), expected,
               k.eq28Platform.norm() + omega_BN_B.norm() * k.hRel_B.norm(), "vecRot");
  }
}

TEST(PrescribedEffectorTerms, MountReactionEqualsHubDynamicsOutputs) {
  const HubDynamicsConfig cfg = fuzzedConfig();
  const HubDynamics model(cfg);
  HubState x;
  x.sigma_BN = Vec3(0.1, -0.2, 0.3);
  x.omega_BN_B = Vec3(0.01, -0.02, 0.015);
  x.r_BN_N = Vec3(100.0, -50.0, 20.0);
  x.v_BN_N = Vec3(1.0, 2.0, -0.5);
  HubInputs in;
  in.torque_B = Vec3(0.3, -0.1, 0.2);  // the hub accelerates: omegaDot and rDDot matter
  in.force_B = Vec3(-1.0, 0.5, 2.0);
  for (const PrescribedState& p : fuzzedStates()) {
    const HubOutputs out = model.outputs(x, p, in);
    const PrescribedEffectorTerms e =
        prescribedEffectorTerms(cfg.bodies[0], model.bodyModel(0).dcm_FM, p);
    const MountReaction r = prescribedEffectorMountReaction(
        e, x.omega_BN_B, out.accel.omegaDot_BN_B, out.accel.rDDot_BN_B, Vec3::Zero());
    expectNear(r.mountForce_B, out.bodies[0].mountForce_B, out.bodies[0].mountForce_B.norm() + 1.0,
               "mountForce_B");
    expectNear(r.mountTorque_B, out.bodies[0].mountTorque_B,
               out.bodies[0].mountTorque_B.norm() + 1.0, "mountTorque_B");
  }
}

TEST(PrescribedEffectorTerms, MomentumAboutBOfThePlatform) {
  // rotAngMomPntB = I_Pc w_PN + m r_PcB x rDot_PcB, energy 1/2 w.I w + 1/2 m |rDot|^2, from the
  // definitions with rDot_PcB = r'_PcB + w_BN x r_PcB and w_PN = w_BN + w_PB.
  const HubDynamicsConfig cfg = fuzzedConfig();
  const HubDynamics model(cfg);
  const Vec3 w(0.01, -0.02, 0.015);
  for (const PrescribedState& p : fuzzedStates()) {
    const PrescribedEffectorTerms e =
        prescribedEffectorTerms(cfg.bodies[0], model.bodyModel(0).dcm_FM, p);
    const PrescribedEffectorMomentum h = prescribedEffectorMomentum(e, w);
    const Vec3 wPN = w + e.omega_PB_B;
    const Vec3 rDot = e.rPrime_PcB_B + w.cross(e.r_PcB_B);
    const Vec3 H = e.IPntPc_B * wPN + cfg.bodies[0].mass * e.r_PcB_B.cross(rDot);
    expectNear(h.rotAngMomPntB_B, H, H.norm(), "rotAngMomPntB_B");
    const double T = 0.5 * wPN.dot(e.IPntPc_B * wPN) + 0.5 * cfg.bodies[0].mass * rDot.dot(rDot);
    EXPECT_NEAR(h.rotEnergy, T, kTolClosedForm * T);
  }
}

}  // namespace
}  // namespace gimbalkit
