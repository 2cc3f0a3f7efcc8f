// Velocity jumps wherever they fall (issue 22): a prescribed velocity that jumps inside a step, at
// a step's end, at the first instant of a run or one ns either side of each, at any step size.
// Momentum and the energy balance hold to round-off in every case, each jump is applied and
// reported exactly once, and rounding-level differences of the two limits are not reported.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "dynamics/hub_dynamics.h"
#include "dynamics_test_util.h"

namespace gimbalkit {
namespace {

using testing::randomConfig;
using testing::randomState;
using testing::randomVec;

// Relative to the momentum itself plus what the jump exchanges (the round-off of r x P with a
// hub 1 km from the origin), and to the kinetic energies taking part.
constexpr double kTolMomentum = 1e-13;
constexpr double kTolEnergy = 1e-13;
constexpr double kNs = 1e-9;            // [s]

// Rotation about axis0 at rate w, which turns at tJump into a rotation about axis1 at the same
// rate (attitude continuous, omega_PM_P jumps), and a translation whose velocity jumps from v0 to
// v1 there (position continuous). No acceleration on either side.
class KinkSource final : public PrescribedMotionSource {
 public:
  KinkSource(const Vec3& axis0, const Vec3& axis1, double w, const Vec3& v0, const Vec3& v1,
             double tJump)
      : a0_(axis0.normalized()), a1_(axis1.normalized()), w_(w), v0_(v0), v1_(v1), tj_(tJump) {}
  PrescribedState at(double t, Limit limit) const override {
    const bool after = t > tj_ || (t == tj_ && limit == Limit::kRight);
    PrescribedState s;
    if (t <= tj_) {
      s.dcm_PM = principalRotationToDcm(a0_, w_ * t);
      s.r_PM_M = v0_ * t;
    } else {
      s.dcm_PM = principalRotationToDcm(a1_, w_ * (t - tj_)) * principalRotationToDcm(a0_, w_ * tj_);
      s.r_PM_M = v0_ * tj_ + v1_ * (t - tj_);
    }
    s.sigma_PM = dcmToMrp(s.dcm_PM);
    s.omega_PM_P = w_ * (after ? a1_ : a0_);
    s.rPrime_PM_M = after ? v1_ : v0_;
    return s;
  }
  void breakpoints(double t0, double t1, std::vector<double>& out) const override {
    if (tj_ > t0 && tj_ < t1) out.push_back(tj_);
  }

 private:
  Vec3 a0_, a1_;
  double w_;
  Vec3 v0_, v1_;
  double tj_;
};

struct JumpRun {
  double pDrift{0.0}, hDrift{0.0};  // |P_N(T) - P_N(0)|, |H_N(T) - H_N(0)|
  double exchanged{0.0};            // |m_hub dv| + |I_hub dw| over the run: what the jump moved
  double residual{0.0};             // energy balance residual [J]
  double energy{0.0};               // kinetic energies and works, for scale
  double pScale{0.0}, hScale{0.0};  // |P_N(0)| + exchanged, |H_N(0)| + exchanged
  uint64_t jumps{0};
  std::vector<VelocityJumpEvent> events{};
};

JumpRun runWithJump(const HubDynamicsConfig& cfg, const HubState& x0,
                    const PrescribedMotionSource& src, double h, double tEnd) {
  HubPropagator prop(cfg, x0);
  const HubOutputs o0 = prop.outputs(src, {});
  prop.propagate(tEnd, h, src, {});
  const HubOutputs o1 = prop.outputs(src, {});
  JumpRun r;
  r.pDrift = (o1.P_N - o0.P_N).norm();
  r.hDrift = (o1.H_N - o0.H_N).norm();
  const HubState& x1 = prop.state();
  r.exchanged = cfg.hub.mHub * (x1.v_BN_N - x0.v_BN_N).norm() +
                (cfg.hub.IHubPntBc_B * (x1.omega_BN_B - x0.omega_BN_B)).norm();
  HubState start = x0;
  start.actuatorWork.assign(prop.model().numBodies(), 0.0);
  r.residual = energyBalanceResidual(o0, start, o1, x1);
  r.energy = o0.rotKineticEnergy + o1.rotKineticEnergy + o0.orbKineticEnergy +
             o1.orbKineticEnergy + std::abs(accumulatedWork(x1));
  r.pScale = o0.P_N.norm() + r.exchanged;
  r.hScale = o0.H_N.norm() + r.exchanged;
  r.jumps = prop.stats().velocityJumps;
  r.events = prop.jumps();
  return r;
}

void expectConserved(const JumpRun& r, const char* what) {
  EXPECT_GT(r.exchanged, 1e-3) << what;  // the jump moved the hub
  EXPECT_LE(r.pDrift, kTolMomentum * r.pScale) << what;
  EXPECT_LE(r.hDrift, kTolMomentum * r.hScale) << what;
  EXPECT_LE(std::abs(r.residual), kTolEnergy * r.energy) << what << ": " << r.residual << " J";
}

// Free hub, offsets everywhere, non-identity mount, a slow motion (RK4's truncation far below
// round-off) whose velocity jumps once.
struct Case {
  HubDynamicsConfig cfg;
  HubState x0;
  Vec3 axis0, axis1, v0, v1;
};

Case randomCase(std::mt19937& rng) {
  Case c{randomConfig(rng), randomState(rng), randomVec(rng, 1.0), randomVec(rng, 1.0),
         randomVec(rng, 0.02), randomVec(rng, 0.02)};
  c.cfg.mu = 0.0;
  c.x0.omega_BN_B = randomVec(rng, 0.01);
  return c;
}

TEST(VelocityJumps, AppliedOnceWhereverTheyFall) {
  std::mt19937 rng(22);
  constexpr double kRate = 0.05;  // [rad/s]
  const double steps[] = {0.01, 0.0125, 0.003, 0.1};
  int cases = 0;
  for (double h : steps) {
    for (int k : {1, 7}) {
      // On a step end, one ns either side of it, half way, and the first instant of the run.
      const double onEnd = k * h;
      for (double tj : {onEnd, onEnd - kNs, onEnd + kNs, onEnd + 0.5 * h, 0.0, kNs}) {
        const Case c = randomCase(rng);
        const KinkSource src(c.axis0, c.axis1, kRate, c.v0, c.v1, tj);
        const JumpRun r = runWithJump(c.cfg, c.x0, src, h, 10 * h);
        const std::string what = "h = " + std::to_string(h) + ", tJump = " + std::to_string(tj);
        expectConserved(r, what.c_str());
        EXPECT_EQ(r.jumps, 1u) << what;
        ASSERT_EQ(r.events.size(), 1u) << what;
        EXPECT_EQ(r.events[0].t, tj) << what;
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 48);
}

TEST(VelocityJumps, AnyStepSizeAndAnyJumpInstant) {
  std::mt19937 rng(2222);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 40; ++i) {
    const Case c = randomCase(rng);
    const double h = 0.001 + 0.05 * u(rng);
    // Whole ns instants, often on a step end (i % 3 == 0).
    const double tj = i % 3 == 0 ? std::floor(1 + 8 * u(rng)) * h
                                 : std::round((10 * h * u(rng)) / kNs) * kNs;
    const KinkSource src(c.axis0, c.axis1, 0.05, c.v0, c.v1, tj);
    const JumpRun r = runWithJump(c.cfg, c.x0, src, h, 10 * h);
    expectConserved(r, ("case " + std::to_string(i)).c_str());
    EXPECT_EQ(r.jumps, tj <= 10 * h ? 1u : 0u) << i;
  }
}

TEST(VelocityJumps, EventsCarryEveryJointsImpulseAndWork) {
  std::mt19937 rng(5);
  const Case c = randomCase(rng);
  // A rotation about joint 1 and 2 axes: the kink source's axes are the joint columns.
  class Jointed final : public PrescribedMotionSource {
   public:
    explicit Jointed(const KinkSource& s, const Vec3& a0, const Vec3& a1, double tj)
        : s_(s), a0_(a0.normalized()), a1_(a1.normalized()), tj_(tj) {}
    PrescribedState at(double t, Limit limit) const override {
      PrescribedState p = s_.at(t, limit);
      const bool after = t > tj_ || (t == tj_ && limit == Limit::kRight);
      p.jointAxis1_P = after ? Vec3::Zero() : a0_;  // joint 1 drives until tj, then joint 2
      p.jointAxis2_P = after ? a1_ : Vec3::Zero();
      p.jointRate1 = after ? 0.0 : 0.05;
      p.jointRate2 = after ? 0.05 : 0.0;
      return p;
    }
    void breakpoints(double t0, double t1, std::vector<double>& out) const override {
      s_.breakpoints(t0, t1, out);
    }

   private:
    const KinkSource& s_;
    Vec3 a0_, a1_;
    double tj_;
  };
  const KinkSource kink(c.axis0, c.axis1, 0.05, Vec3::Zero(), Vec3::Zero(), 0.05);
  const Jointed src(kink, c.axis0, c.axis1, 0.05);
  const JumpRun r = runWithJump(c.cfg, c.x0, src, 0.01, 0.1);
  ASSERT_EQ(r.events.size(), 1u);
  const VelocityJumpEvent& e = r.events[0];
  ASSERT_EQ(e.bodies.size(), 1u);
  const BodyJumpImpulse& b = e.bodies[0];
  // With the joint columns switching, each joint's impulse is the angular impulse along the mean
  // column; the work is the impulse times the mean relative rate.
  const Vec3 w0 = 0.05 * c.axis0.normalized(), w1 = 0.05 * c.axis1.normalized();
  EXPECT_NEAR(b.work, 0.5 * b.torquePntP_P.dot(w0 + w1), 1e-15 + 1e-12 * std::abs(b.work));
  EXPECT_NEAR(b.joint1, 0.5 * b.torquePntP_P.dot(c.axis0.normalized()), 1e-15);
  EXPECT_NEAR(b.joint2, 0.5 * b.torquePntP_P.dot(c.axis1.normalized()), 1e-15);
  EXPECT_NEAR(b.joint1 * 0.05 + b.joint2 * 0.05, b.work, 1e-15 + 1e-12 * std::abs(b.work));
  EXPECT_LT((b.dOmega_PM_P - (w1 - w0)).norm(), 1e-15);
  EXPECT_GT(b.torquePntP_P.norm(), 1e-4);
  EXPECT_GT(e.dOmega_BN_B.norm(), 1e-7);
}

TEST(VelocityJumps, RoundingLevelDifferencesAreAppliedButNotReported) {
  // The two limits differ by a few ulps only (as a rate evaluated two ways at a bang-bang
  // switch): no event, and momentum still exact.
  std::mt19937 rng(8);
  const Case c = randomCase(rng);
  const double w = 0.05;
  const Vec3 axis0 = c.axis0.normalized();
  const Vec3 axis1 = (axis0 + Vec3(1e-15, -2e-15, 1e-15)).normalized();
  const KinkSource src(axis0, axis1, w, Vec3::Zero(), Vec3::Zero(), 0.03);
  const JumpRun r = runWithJump(c.cfg, c.x0, src, 0.01, 0.1);
  EXPECT_EQ(r.jumps, 0u);
  EXPECT_TRUE(r.events.empty());
  EXPECT_LE(r.pDrift, 1e-16 * c.cfg.hub.mHub + 1e-12 * c.x0.v_BN_N.norm() * c.cfg.hub.mHub);
}

TEST(VelocityJumps, ConsecutiveHubStepsApplyAJumpAtTheirCommonInstantOnce) {
  // hubStep's state goes with the right limit at its t1: the next step starting there must not
  // apply the jump again, and the jump at t1 must not be lost.
  std::mt19937 rng(13);
  const Case c = randomCase(rng);
  const KinkSource src(c.axis0, c.axis1, 0.05, c.v0, c.v1, 0.02);
  const HubDynamics model(c.cfg);
  IntegrationStats stats;
  HubState x = c.x0;
  x.actuatorWork.assign(1, 0.0);
  const HubOutputs o0 = model.outputs(x, src.at(0.0, Limit::kRight), {});
  for (int i = 0; i < 5; ++i) x = hubStep(model, x, 0.01 * i, 0.01 * (i + 1), src, {}, {}, stats);
  const HubOutputs o1 = model.outputs(x, src.at(0.05, Limit::kRight), {});
  EXPECT_EQ(stats.velocityJumps, 1u);
  const double exchanged = c.cfg.hub.mHub * (x.v_BN_N - c.x0.v_BN_N).norm();
  EXPECT_GT(exchanged, 1e-4);
  EXPECT_LE((o1.P_N - o0.P_N).norm(), kTolMomentum * (o0.P_N.norm() + exchanged));
  EXPECT_LE((o1.H_N - o0.H_N).norm(), kTolMomentum * (o0.H_N.norm() + exchanged));
}

}  // namespace
}  // namespace gimbalkit
