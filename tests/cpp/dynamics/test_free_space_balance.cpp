// Outputs checked where nothing large hides them (issue 27): the energy balance in free space,
// B starting at rest, with an input force and torque and thrusters on the hub and on turning
// bodies (in orbit the orbital energy's round-off exceeds the work of the torque), and the
// Delta-V accumulators across velocity jumps against the jump's own Delta-v, and (in orbit)
// nonConservativeAccelpntB_B without gravity in it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "dynamics/hub_dynamics.h"
#include "dynamics_test_util.h"

namespace gimbalkit {
namespace {

using testing::kSlowBuild;
using testing::randomDcm;
using testing::randomInertia;
using testing::randomVec;

constexpr double kTolEnergyBalance = 1e-10;  // relative to the energies and works taking part
// [-] relative to |Delta-v| of the jump: what the smooth motion adds over the 2 us around it
// (accelerations of 1e-2 m/s^2 against a jump of 1e-3 m/s: 2e-5 at most).
constexpr double kTolAcrossJump = 1e-4;

// Offsets everywhere and non-identity mounts, no gravity, each body turning and sliding
// smoothly, a thruster on the hub and one on each body. Shape 0: body 1 on body 0 on the hub;
// 1: one body on the hub (the tree of one, the gimbal's platform: its own code path); 2: two
// leaves on the hub.
HubDynamicsConfig turningTree(std::mt19937& rng, int shape) {
  HubDynamicsConfig c;
  c.hub.mHub = 600.0;
  c.hub.IHubPntBc_B = randomInertia(rng, 300.0);
  c.hub.r_BcB_B = randomVec(rng, 0.3);
  const int n = shape == 1 ? 1 : 2;
  for (int i = 0; i < n; ++i) {
    PrescribedBodyConfig& b = c.bodies.emplace_back();
    b.mass = 40.0 - 15.0 * i;
    b.IPntPc_P = randomInertia(rng, 4.0);
    b.r_PcP_P = randomVec(rng, 0.4);
    b.r_MB_B = randomVec(rng, 1.2);
    b.sigma_MB = dcmToMrp(randomDcm(rng));
    b.parent = i == 0 || shape == 2 ? kHub : 0;
  }
  for (int body = kHub; body < n; ++body) {
    ThrusterConfig& t = c.thrusters.emplace_back();
    t.body = body;
    t.thrLoc_P = randomVec(rng, 0.5);
    t.thrDir_P = randomVec(rng, 1.0).normalized();
  }
  return c;
}

SmoothMotionParams turning(std::mt19937& rng) {
  SmoothMotionParams p;
  p.dcm_P0M = randomDcm(rng);
  p.axis1 = randomVec(rng, 1.0).normalized();
  p.amplitude1 = 0.6;
  p.frequency1 = 0.9;
  p.phase1 = 0.4;
  p.axis2 = randomVec(rng, 1.0).normalized();
  p.amplitude2 = 0.4;
  p.frequency2 = 1.3;
  p.phase2 = 1.1;
  p.r0_PM_M = randomVec(rng, 0.2);
  p.rAmplitude_PM_M = randomVec(rng, 0.05);
  p.rFrequency = 0.7;
  return p;
}

double energyScale(const HubOutputs& o0, const HubOutputs& o1, const HubState& x) {
  double s = o0.rotKineticEnergy + o1.rotKineticEnergy + o0.orbKineticEnergy + o1.orbKineticEnergy +
             std::abs(x.thrustWork) + std::abs(x.externalWork);
  for (double w : x.actuatorWork) s += std::abs(w);
  return s;
}

TEST(FreeSpaceBalance, LoadsOnTurningBodiesBalanceEnergy) {
  constexpr double kRunTime = kSlowBuild ? 1.0 : 10.0;  // [s]
  constexpr double h = 0.005;                           // [s]
  std::mt19937 rng(2701);
  for (int c = 0; c < 3; ++c) {
    const HubDynamicsConfig cfg = turningTree(rng, c);
    const SmoothPrescribedSource s0(turning(rng)), s1(turning(rng));
    std::vector<const PrescribedMotionSource*> sources{&s0, &s1};
    sources.resize(cfg.bodies.size());
    HubState x;
    x.r_BN_N = randomVec(rng, 100.0);
    x.sigma_BN = dcmToMrp(randomDcm(rng));
    x.omega_BN_B = randomVec(rng, 0.05);  // B at rest, the hub turning: the torque does work
    HubInputs in;
    in.force_N = randomVec(rng, 4.0);
    in.force_B = randomVec(rng, 4.0);
    in.torque_B = randomVec(rng, 3.0);
    in.thrusterForces.assign(cfg.thrusters.size(), 3.0);
    in.thrusterForces[0] = 2.0;
    HubPropagator prop(cfg, x);
    const HubOutputs o0 = prop.outputs(sources, in);
    const HubState x0 = prop.state();
    prop.propagate(kRunTime, h, sources, in);
    const HubOutputs o1 = prop.outputs(sources, in);
    const HubState& x1 = prop.state();
    const double residual = energyBalanceResidual(o0, x0, o1, x1);
    const double scale = energyScale(o0, o1, x1);
    std::printf(
        "free space, case %d: residual %.2e J (%.2e rel); thrust work %.4g J, external "
        "%.4g J, actuators %.4g J\n",
        c, residual, std::abs(residual) / scale, x1.thrustWork, x1.externalWork,
        accumulatedWork(x1) - x1.thrustWork - x1.externalWork);
    EXPECT_LT(std::abs(residual), kTolEnergyBalance * scale) << c;
    // Each load does work far above the tolerance (the balance is not 0 = 0 for any of them).
    EXPECT_GT(std::abs(x1.thrustWork), 1e-6 * scale) << c;
    EXPECT_GT(std::abs(x1.externalWork), 1e-6 * scale) << c;
  }
}

// A rotation about a fixed axis whose rate changes from w0 to w1 at tJump (attitude continuous,
// omega_PM_P jumps), and a translation whose velocity jumps from v0 to v1 there; no
// acceleration on either side.
class RateStepSource final : public PrescribedMotionSource {
 public:
  RateStepSource(const Vec3& axis, double w0, double w1, const Vec3& v0, const Vec3& v1,
                 double tJump)
      : axis_(axis.normalized()), w0_(w0), w1_(w1), v0_(v0), v1_(v1), tJump_(tJump) {}
  PrescribedState at(double t, Limit limit) const override {
    const bool after = t > tJump_ || (t == tJump_ && limit == Limit::kRight);
    const double before = std::min(t, tJump_);
    const double past = std::max(0.0, t - tJump_);
    PrescribedState s;
    s.dcm_PM = principalRotationToDcm(axis_, w0_ * before + w1_ * past);
    s.sigma_PM = dcmToMrp(s.dcm_PM);
    s.omega_PM_P = (after ? w1_ : w0_) * axis_;
    s.r_PM_M = v0_ * before + v1_ * past;
    s.rPrime_PM_M = after ? v1_ : v0_;
    return s;
  }
  void breakpoints(double t0, double t1, std::vector<double>& out) const override {
    if (tJump_ > t0 && tJump_ < t1) out.push_back(tJump_);
  }

 private:
  Vec3 axis_;
  double w0_, w1_;
  Vec3 v0_, v1_;
  double tJump_;
};

TEST(FreeSpaceBalance, DeltaVAccumulatorsAcrossJumps) {
  // The jump inside a step, at a step's end and at the first instant of the run: B's
  // accumulator jumps by the jump's Delta-v; the centre of mass's do not move (no external
  // load, and the jump is internal).
  struct Where {
    const char* what;
    double tJump, tBefore, tAfter;  // [s] the jump; the step [tBefore, tAfter] holds it
  };
  constexpr double kDelta = 1e-6;  // [s]
  const Where cases[] = {{"inside a step", 0.3137, 0.3137 - kDelta, 0.3137 + kDelta},
                         {"at a step's end", 0.3137, 0.3137 - kDelta, 0.3137},
                         {"at the first instant", 0.0, 0.0, kDelta}};
  std::mt19937 rng(2702);
  for (const Where& w : cases) {
    HubDynamicsConfig cfg = testing::randomConfig(rng);
    cfg.mu = 0.0;
    const RateStepSource src(randomVec(rng, 1.0), 0.2, -0.3, randomVec(rng, 0.02),
                             randomVec(rng, 0.02), w.tJump);
    HubState x = testing::randomState(rng);
    x.omega_BN_B = randomVec(rng, 0.01);
    HubPropagator prop(cfg, x);
    const HubInputs none{};
    if (w.tBefore > 0.0) prop.propagate(w.tBefore, 0.01, src, none);
    ASSERT_TRUE(prop.jumps().empty()) << w.what;
    const HubState before = prop.state();
    prop.propagate(w.tAfter, 1.0, src, none);  // one step
    ASSERT_EQ(prop.jumps().size(), 1u) << w.what;
    const Vec3 dv = prop.jumps()[0].dv_BN_B;
    const HubState& after = prop.state();
    ASSERT_GT(dv.norm(), 1e-4) << w.what;
    const Vec3 dAccum = after.TotalAccumDV_BN_B - before.TotalAccumDV_BN_B;
    EXPECT_LT((dAccum - dv).norm(), kTolAcrossJump * dv.norm())
        << w.what << ": accumulator " << dAccum.transpose() << ", jump " << dv.transpose();
    EXPECT_LT((after.TotalAccumDVBdy - before.TotalAccumDVBdy).norm(), kTolAcrossJump * dv.norm())
        << w.what;
    EXPECT_LT((after.TotalAccumDV_CN_N - before.TotalAccumDV_CN_N).norm(),
              kTolAcrossJump * dv.norm())
        << w.what;
    // B's inertial velocity jumped by the same Delta-v (N components).
    const Vec3 dvB_N = after.v_BN_N - before.v_BN_N;
    EXPECT_LT((dvB_N - mrpToDcm(after.sigma_BN).transpose() * dv).norm(),
              kTolAcrossJump * dv.norm())
        << w.what;
  }
}

TEST(FreeSpaceBalance, NonConservativeAccelerationLeavesGravityOut) {
  // No load, at rest relative to itself and not turning: the spacecraft falls as one rigid
  // body, so B's non-conservative acceleration is zero; only the gravity gradient's torque
  // (about 1e-6 rad/s^2 here) moves B relative to that (kTolFreeFall).
  constexpr double kTolFreeFall = 1e-5;  // [m/s^2], against gravity's 8 m/s^2
  std::mt19937 rng(2703);
  HubDynamicsConfig cfg = testing::randomConfig(rng);
  cfg.mu = 3.986004418e14;
  const HubDynamics model(cfg);
  HubState x = testing::randomState(rng);
  x.r_BN_N = 7.0e6 * x.r_BN_N.normalized();
  x.omega_BN_B.setZero();
  const PrescribedState p;  // at rest in its mount
  const HubOutputs o = model.outputs(x, p, HubInputs{});
  EXPECT_LT(o.nonConservativeAccelpntB_B.norm(), kTolFreeFall)
      << o.nonConservativeAccelpntB_B.transpose();
  EXPECT_GT(o.accel.rDDot_BN_B.norm(), 1.0);  // gravity is there
}

}  // namespace
}  // namespace gimbalkit
