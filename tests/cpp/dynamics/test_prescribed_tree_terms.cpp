// A tree of prescribed bodies as one Basilisk StateEffector (dynamics/prescribed_tree_terms.h)
// against HubDynamics, which composes the same tree its own way (TreeKinematics): every body's
// terms relative to B, the sums the spacecraft takes (mass properties, back substitution, with the
// thrusters' loads), every subtree's mount reaction and joint torques, and the hub's velocity jump,
// on fuzzed trees with bodies on bodies, non-identity mounts and thrusters on bodies.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "dynamics/hub_dynamics.h"
#include "dynamics/joint_torques.h"
#include "dynamics/prescribed_tree_terms.h"
#include "dynamics/velocity_jump.h"
#include "dynamics_test_util.h"

namespace gimbalkit {
namespace {

using testing::randomDcm;
using testing::randomInertia;
using testing::randomPrescribed;
using testing::randomState;
using testing::randomVec;

constexpr double kTolClosedForm = 1e-12;  // relative to the size of the compared quantity
constexpr int kFuzzCases = 50;

void expectNear(const Vec3& a, const Vec3& b, double scale, const char* what) {
  EXPECT_LE((a - b).norm(), kTolClosedForm * scale)
      << what << ": " << a.transpose() << " vs " << b.transpose();
}

void expectNear(const Mat3& a, const Mat3& b, double scale, const char* what) {
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), kTolClosedForm * scale) << what;
}

// Five bodies: 0 on the hub, 1 on 0, 2 on the hub, 3 on 1, 4 on 3 (depth 4); a thruster on the
// deepest body, one on body 1 and one on the hub (which the effector does not carry).
HubDynamicsConfig nestedTree(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  HubDynamicsConfig c;
  c.hub.mHub = 500.0 + 500.0 * u(rng);
  c.hub.IHubPntBc_B = randomInertia(rng, 400.0);
  c.hub.r_BcB_B = randomVec(rng, 0.3);
  for (int parent : {kHub, 0, kHub, 1, 3}) {
    PrescribedBodyConfig b = testing::randomTreeBody(rng);
    b.parent = parent;
    c.bodies.push_back(b);
  }
  for (int body : {4, 1, kHub}) {
    ThrusterConfig t;
    t.body = body;
    t.thrLoc_P = randomVec(rng, 0.5);
    t.thrDir_P = randomVec(rng, 1.0).normalized();
    c.thrusters.push_back(t);
  }
  return c;
}

std::vector<PrescribedState> randomStates(std::mt19937& rng, std::size_t n) {
  std::vector<PrescribedState> p;
  for (std::size_t i = 0; i < n; ++i) {
    PrescribedState s = randomPrescribed(rng);
    s.jointAxis1_P = randomVec(rng, 1.0);
    s.jointAxis2_P = randomVec(rng, 1.0);
    s.jointRate1 = 0.2;
    s.jointRate2 = -0.1;
    p.push_back(s);
  }
  return p;
}

std::vector<PrescribedTreeBody> treeOf(const HubDynamics& model) {
  std::vector<PrescribedTreeBody> tree;
  for (std::size_t i = 0; i < model.numBodies(); ++i) {
    tree.push_back({model.bodyModel(i).config, model.bodyModel(i).dcm_FM});
  }
  return tree;
}

TEST(PrescribedTreeTerms, EveryBodyEqualsHubDynamicsKinematics) {
  std::mt19937 rng(2301);
  for (int trial = 0; trial < kFuzzCases; ++trial) {
    const HubDynamics model(nestedTree(rng));
    const std::vector<PrescribedState> p = randomStates(rng, model.numBodies());
    const TreeKinematics k = model.kinematics(p);
    std::vector<PrescribedEffectorTerms> terms;
    prescribedTreeTerms(treeOf(model), p.data(), terms);
    ASSERT_EQ(terms.size(), model.numBodies());
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const BodyKinematics& b = k.body(i);
      expectNear(terms[i].dcm_BP, b.dcm_BP, 1.0, "dcm_BP");
      expectNear(terms[i].dcm_BM, b.dcm_BM, 1.0, "dcm_BM");
      expectNear(terms[i].r_PB_B, b.r_PB_B, b.r_PB_B.norm(), "r_PB_B");
      expectNear(terms[i].r_PcB_B, b.r_PcB_B, b.r_PcB_B.norm(), "r_PcB_B");
      expectNear(terms[i].rPrime_PcB_B, b.rPrime_PcB_B, b.rPrime_PcB_B.norm(), "rPrime_PcB_B");
      expectNear(terms[i].rPrimePrime_PcB_B, b.rPrimePrime_PcB_B, b.rPrimePrime_PcB_B.norm(),
                 "rPrimePrime_PcB_B");
      expectNear(terms[i].omega_PB_B, b.omega_PB_B, b.omega_PB_B.norm(), "omega_PB_B");
      expectNear(terms[i].omegaPrime_PB_B, b.omegaPrime_PB_B, b.omegaPrime_PB_B.norm(),
                 "omegaPrime_PB_B");
      expectNear(terms[i].IPntPc_B, b.IPntPc_B, b.IPntPc_B.norm(), "IPntPc_B");
    }
  }
}

TEST(PrescribedTreeTerms, SumsAreTheSystemsMinusTheHubs) {
  std::mt19937 rng(2302);
  for (int trial = 0; trial < kFuzzCases; ++trial) {
    const HubDynamicsConfig cfg = nestedTree(rng);
    const HubDynamics model(cfg);
    const std::vector<PrescribedState> p = randomStates(rng, model.numBodies());
    const TreeKinematics k = model.kinematics(p);
    std::vector<PrescribedEffectorTerms> terms;
    prescribedTreeTerms(treeOf(model), p.data(), terms);
    const PrescribedTreeSums s = prescribedTreeSums(terms, {});
    const double mHub = cfg.hub.mHub, mSc = model.systemMass(), mTree = mSc - mHub;
    EXPECT_NEAR(s.mEff, mTree, kTolClosedForm * mTree);
    const Mat3 rTilde = tilde(cfg.hub.r_BcB_B);
    const Mat3 IHubPntB = cfg.hub.IHubPntBc_B - mHub * rTilde * rTilde;
    expectNear(s.IEffPntB_B, Mat3(k.IScPntB_B - IHubPntB), k.IScPntB_B.norm(), "IEffPntB_B");
    const Vec3 rEff = (mSc * k.r_CB_B - mHub * cfg.hub.r_BcB_B) / mTree;
    expectNear(s.rEff_CB_B, rEff, rEff.norm() + cfg.hub.r_BcB_B.norm(), "rEff_CB_B");
    expectNear(s.rEffPrime_CB_B, Vec3(mSc * k.rPrime_CB_B / mTree), k.rPrime_CB_B.norm(),
               "rEffPrime_CB_B");
    expectNear(s.IEffPrimePntB_B, k.IScPntBPrime_B, k.IScPntBPrime_B.norm(), "IEffPrimePntB_B");
    expectNear(s.vecTrans, k.eq27Platform, k.eq27Platform.norm(), "vecTrans");
    // The spacecraft adds -I'_sc w - w x I_sc w itself: the tree's vector is eq28 - w x hRel.
    const Vec3 w = randomVec(rng, 0.05);
    const Vec3 expected = k.eq28Platform - w.cross(k.hRel_B);
    expectNear(prescribedTreeVecRot(terms, s, w), expected,
               k.eq28Platform.norm() + w.norm() * k.hRel_B.norm(), "vecRot");
  }
}

TEST(PrescribedTreeTerms, TreeOfOneIsTheBodysTermsBitForBit) {
  std::mt19937 rng(2303);
  HubDynamicsConfig cfg = nestedTree(rng);
  cfg.bodies.resize(1);
  cfg.thrusters.clear();
  const HubDynamics model(cfg);
  const std::vector<PrescribedState> p = randomStates(rng, 1);
  std::vector<PrescribedEffectorTerms> terms;
  prescribedTreeTerms(treeOf(model), p.data(), terms);
  const PrescribedEffectorTerms one =
      prescribedEffectorTerms(cfg.bodies[0], model.bodyModel(0).dcm_FM, p[0]);
  const PrescribedTreeSums s = prescribedTreeSums(terms, {});
  EXPECT_EQ(s.mEff, one.mEff);
  EXPECT_EQ(s.rEff_CB_B, one.r_PcB_B);
  EXPECT_EQ(s.rEffPrime_CB_B, one.rPrime_PcB_B);
  EXPECT_EQ(s.IEffPntB_B, one.IEffPntB_B);
  EXPECT_EQ(s.IEffPrimePntB_B, one.IEffPrimePntB_B);
  EXPECT_EQ(s.vecTrans, one.vecTrans);
  const Vec3 w(0.01, -0.02, 0.015);
  EXPECT_EQ(prescribedTreeVecRot(terms, s, w), prescribedEffectorVecRot(one, w));
  EXPECT_EQ(prescribedTreeMomentum(terms, w).rotAngMomPntB_B,
            prescribedEffectorMomentum(one, w).rotAngMomPntB_B);
}

// The thrusters the tree carries (HubDynamics's, on bodies) with force magnitudes f.
std::vector<TreeThruster> treeThrusters(const HubDynamics& model, const std::vector<double>& f) {
  std::vector<TreeThruster> out;
  for (const ThrusterModel& t : model.thrusterModels()) {
    if (t.body == kHub) continue;
    out.push_back({t.body, t.thrLoc_P, t.thrDir_P, f[static_cast<std::size_t>(t.input)]});
  }
  return out;
}

TEST(PrescribedTreeTerms, MountReactionsAndJointTorquesEqualHubDynamicsOutputs) {
  std::mt19937 rng(2304);
  for (int trial = 0; trial < kFuzzCases; ++trial) {
    const HubDynamics model(nestedTree(rng));
    const std::vector<PrescribedState> p = randomStates(rng, model.numBodies());
    const HubState x = randomState(rng);
    HubInputs in;
    in.thrusterForces = {3.0, 1.5, 2.0};
    in.torque_B = randomVec(rng, 0.5);  // the hub accelerates: omegaDot and rDDot matter
    in.force_B = randomVec(rng, 2.0);
    const HubOutputs out = model.outputs(x, p, in);
    std::vector<PrescribedEffectorTerms> terms;
    const std::vector<PrescribedTreeBody> tree = treeOf(model);
    prescribedTreeTerms(tree, p.data(), terms);
    const std::vector<TreeThruster> thr = treeThrusters(model, in.thrusterForces);
    std::vector<TreeLoad> loads;
    for (const TreeThruster& t : thr) {
      loads.push_back(treeThrusterLoad(t, terms[static_cast<std::size_t>(t.body)]));
    }
    std::vector<MountReaction> r;
    prescribedTreeMountReactions(tree, terms, thr, loads, x.omega_BN_B, out.accel.omegaDot_BN_B,
                                 out.accel.rDDot_BN_B, Vec3::Zero(), r);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const BodyOutputs& b = out.bodies[i];
      const double scale = b.mountForce_B.norm() + b.mountTorque_B.norm() + 1.0;
      expectNear(r[i].mountForce_B, b.mountForce_B, scale, "mountForce_B");
      expectNear(r[i].mountTorque_B, b.mountTorque_B, scale, "mountTorque_B");
      const JointTorques t = jointTorques(p[i], terms[i].dcm_BP, terms[i].r_PB_B, r[i].mountForce_B,
                                          r[i].mountTorque_B);
      expectNear(t.mountTorquePntP_P, b.jointTorquePntP_P, scale, "jointTorquePntP_P");
      EXPECT_NEAR(t.motor1Torque, b.actuatorTorque, kTolClosedForm * scale);
      EXPECT_NEAR(t.motor2Torque, b.actuatorTorque2, kTolClosedForm * scale);
    }
  }
}

TEST(PrescribedTreeTerms, VelocityJumpEqualsHubDynamics) {
  std::mt19937 rng(2305);
  for (int trial = 0; trial < kFuzzCases; ++trial) {
    const HubDynamics model(nestedTree(rng));
    const std::vector<PrescribedState> before = randomStates(rng, model.numBodies());
    // Body 1's rates jump (bodies 3 and 4, on it, jump with it), and body 2's.
    std::vector<PrescribedState> after = before;
    for (std::size_t i : {1, 2}) {
      after[i].omega_PM_P += randomVec(rng, 0.1);
      after[i].rPrime_PM_M += randomVec(rng, 0.05);
    }
    const TreeKinematics kb = model.kinematics(before), ka = model.kinematics(after);
    Vec3 dv, dw;
    model.velocityJump(kb, ka, dv, dw);
    std::vector<PrescribedEffectorTerms> tb, ta;
    prescribedTreeTerms(treeOf(model), before.data(), tb);
    prescribedTreeTerms(treeOf(model), after.data(), ta);
    const HubVelocityJump j = hubVelocityJump(tb, ta, model.systemMass(), kb.r_CB_B, kb.IScPntB_B);
    expectNear(j.dv_BN_B, dv, dv.norm(), "dv_BN_B");
    expectNear(j.dOmega_BN_B, dw, dw.norm(), "dOmega_BN_B");
  }
  EXPECT_THROW(
      hubVelocityJump(std::vector<PrescribedEffectorTerms>(2),
                      std::vector<PrescribedEffectorTerms>(1), 1.0, Vec3::Zero(), Mat3::Identity()),
      std::invalid_argument);
}

}  // namespace
}  // namespace gimbalkit
