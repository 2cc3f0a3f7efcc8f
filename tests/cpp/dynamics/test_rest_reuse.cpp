// Bodies at rest on their joints: HubDynamics::kinematics reuses what it computed for them while
// their pose and their parent stay the same, bit for bit equal to computing it afresh, and the
// stages' joint powers skip the reactions of bodies still all the way up to the hub.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "dynamics/hub_dynamics.h"
#include "dynamics_test_util.h"

namespace gimbalkit {
namespace {

using testing::randomDcm;
using testing::randomInertia;
using testing::randomPrescribed;
using testing::randomVec;
using testing::resting;
using testing::randomTree;

template <typename M>
bool sameBits(const M& a, const M& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// Every field kinematics writes, compared bit for bit (the sign of a zero included).
void expectSameKinematics(const TreeKinematics& a, const TreeKinematics& b, int call) {
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const BodyKinematics &x = a.body(i), &y = b.body(i);
    const bool same =
        sameBits(x.dcm_BP, y.dcm_BP) && sameBits(x.dcm_BM, y.dcm_BM) &&
        sameBits(x.r_PB_B, y.r_PB_B) && sameBits(x.rPrime_PB_B, y.rPrime_PB_B) &&
        sameBits(x.rPrimePrime_PB_B, y.rPrimePrime_PB_B) && sameBits(x.r_PcB_B, y.r_PcB_B) &&
        sameBits(x.rPrime_PcB_B, y.rPrime_PcB_B) &&
        sameBits(x.rPrimePrime_PcB_B, y.rPrimePrime_PcB_B) &&
        sameBits(x.omega_PB_B, y.omega_PB_B) && sameBits(x.omegaPrime_PB_B, y.omegaPrime_PB_B) &&
        sameBits(x.IPntPc_B, y.IPntPc_B) && sameBits(x.omega_PM_B, y.omega_PM_B) &&
        sameBits(x.rPrime_PM_B, y.rPrime_PM_B) && sameBits(x.leaf.mu, y.leaf.mu) &&
        sameBits(x.leaf.q, y.leaf.q) && sameBits(x.leaf.Iw, y.leaf.Iw) &&
        sameBits(x.leaf.wxIw, y.leaf.wxIw) && x.leaf.a0 == y.leaf.a0 &&
        x.leaf.rmu == y.leaf.rmu && x.leaf.c1 == y.leaf.c1 && x.rest.still == y.rest.still;
    EXPECT_TRUE(same) << "body " << i << " at call " << call;
  }
  EXPECT_TRUE(sameBits(a.r_CB_B, b.r_CB_B) && sameBits(a.rPrime_CB_B, b.rPrime_CB_B) &&
              sameBits(a.IScPntB_B, b.IScPntB_B) && sameBits(a.IScPntBPrime_B, b.IScPntBPrime_B) &&
              sameBits(a.IScPntCInv_B, b.IScPntCInv_B) && sameBits(a.hRel_B, b.hRel_B) &&
              sameBits(a.eq27Platform, b.eq27Platform) && sameBits(a.eq28Platform, b.eq28Platform))
      << "system sums at call " << call;
}

// n random poses at rest.
std::vector<PrescribedState> restingStates(std::mt19937& rng, std::size_t n) {
  std::vector<PrescribedState> p(n);
  for (PrescribedState& s : p) s = resting(randomPrescribed(rng));
  return p;
}

// Each call, each body: moving, at rest where it was, or at rest at a new pose.
std::vector<PrescribedState> nextStates(std::mt19937& rng, std::vector<PrescribedState> p) {
  for (PrescribedState& s : p) {
    const unsigned mode = rng() % 4;
    if (mode == 0) s = randomPrescribed(rng);
    if (mode == 1) s = resting(randomPrescribed(rng));
    if (mode >= 2) s = resting(s);
  }
  return p;
}

TEST(RestReuse, KinematicsOfBodiesAtRestEqualTheFreshOnesBitForBit) {
  std::mt19937 rng(2026);
  const HubDynamics model(randomTree(rng));
  std::vector<PrescribedState> p = restingStates(rng, model.numBodies());
  TreeKinematics kept;
  int hits = 0;
  for (int call = 0; call < 400; ++call) {
    p = nextStates(rng, p);
    model.kinematics(p.data(), kept);
    expectSameKinematics(kept, model.kinematics(p), call);
    for (const BodyKinematics& b : kept.bodies) hits += b.rest.hit ? 1 : 0;
  }
  EXPECT_GT(hits, 200);  // bodies at rest under bodies at rest were reused
}

TEST(RestReuse, ABodyAtRestOnAMovingParentIsRecomputed) {
  std::mt19937 rng(7);
  const HubDynamics model(randomTree(rng));
  std::vector<PrescribedState> p = restingStates(rng, model.numBodies());
  TreeKinematics kept;
  model.kinematics(p.data(), kept);
  p[0] = randomPrescribed(rng);  // bodies 1, 2 and 4 hang on it, at rest on their joints
  model.kinematics(p.data(), kept);
  expectSameKinematics(kept, model.kinematics(p), 1);
  EXPECT_FALSE(kept.body(1).rest.hit || kept.body(2).rest.hit || kept.body(4).rest.hit);
  EXPECT_TRUE(kept.body(3).rest.hit);  // on the hub, unchanged
  EXPECT_FALSE(kept.body(1).rest.still);  // its parent moves: its reaction is needed
}

TEST(RestReuse, AnotherModelNeverReusesTheKinematicsOfTheFirst) {
  std::mt19937 rng(11);
  const HubDynamicsConfig a = randomTree(rng);
  HubDynamicsConfig b = a;
  for (PrescribedBodyConfig& body : b.bodies) {
    body.mass *= 1.5;
    body.r_MB_B += Vec3(0.1, -0.2, 0.3);
  }
  const HubDynamics modelA(a), modelB(b);
  std::vector<PrescribedState> p = restingStates(rng, modelA.numBodies());
  TreeKinematics kept;
  modelA.kinematics(p.data(), kept);
  modelB.kinematics(p.data(), kept);
  expectSameKinematics(kept, modelB.kinematics(p), 1);
  HubDynamics copyOfA = modelA;  // a copy describes the same system: it may reuse A's
  copyOfA.kinematics(p.data(), kept);
  expectSameKinematics(kept, modelA.kinematics(p), 2);
}

TEST(RestReuse, StagePowersSkipStillBodiesAndMatchTheFullReactions) {
  std::mt19937 rng(3);
  const HubDynamics model(randomTree(rng));
  HubInputs in;
  in.thrusterForces.assign(model.config().thrusters.size(), 2.0);
  in.force_B = randomVec(rng, 3.0);
  in.torque_B = randomVec(rng, 1.0);
  const std::size_t n = model.numBodies();
  for (int call = 0; call < 200; ++call) {
    std::vector<PrescribedState> p(n);
    for (PrescribedState& s : p) {
      s = rng() % 2 == 0 ? resting(randomPrescribed(rng)) : randomPrescribed(rng);
    }
    const HubState x = testing::randomState(rng);
    const TreeKinematics k = model.kinematics(p);
    const Mat3 dcm_NB = mrpToDcm(x.sigma_BN).transpose();
    const HubAccelerations acc = model.accelerations(x, k, in, dcm_NB);
    std::vector<Vec3> f(n), t(n), fFull(n), tFull(n);
    std::vector<double> power(n), full(n);
    model.jointPowers(x.r_BN_N, x.omega_BN_B, k, in, dcm_NB, acc, f.data(), t.data(), power.data(),
                      false);
    model.jointPowers(x.r_BN_N, x.omega_BN_B, k, in, dcm_NB, acc, fFull.data(), tFull.data(),
                      full.data(), true);
    for (std::size_t i = 0; i < n; ++i) {
      if (k.body(i).rest.still) {
        EXPECT_EQ(power[i], 0.0) << "body " << i;
        EXPECT_EQ(full[i], 0.0) << "body " << i << ": still, yet its joint did work";
      }
      const double scale = 1.0 + fFull[i].norm() + tFull[i].norm();
      EXPECT_NEAR(power[i], full[i], 1e-12 * scale) << "body " << i << " at call " << call;
    }
  }
}

// A segment source keeps the rest state past a segment's end: past each segment in turn, in the
// gaps and after the last, from either side of its end, it equals a fresh source's (bit for bit).
TEST(RestReuse, ASegmentSourceAtRestPastEachSegmentEqualsAFreshOne) {
  std::mt19937 rng(5);
  const Mat3 dcm0 = randomDcm(rng);
  std::vector<RotationSegment> segs =
      testing::makeSegments(dcm0, 2, Vec3(0.3, 1.0, -0.2), 2, Vec3(1.0, 0.1, 0.4), 0.05, 1.0, 2.0);
  for (std::size_t k = 0; k < segs.size(); ++k) {  // one-second gaps between the segments
    segs[k].t0 += static_cast<double>(k);
    segs[k].tf = segs[k].t0 + 1.0;
  }
  const SegmentRotationSource kept(dcm0, segs);
  for (double t : {2.5, 2.0, 3.5, 3.5, 5.0, 5.5, 7.5, 9.0, 2.5, 12.0}) {
    for (Limit side : {Limit::kLeft, Limit::kRight}) {
      PrescribedState a, b;
      kept.atInto(t, side, a);
      SegmentRotationSource(dcm0, segs).atInto(t, side, b);
      EXPECT_TRUE(sameBits(a.dcm_PM, b.dcm_PM) && sameBits(a.sigma_PM, b.sigma_PM) &&
                  sameBits(a.omega_PM_P, b.omega_PM_P))
          << "t = " << t;
    }
  }
}

}  // namespace
}  // namespace gimbalkit
