// HubPropagator::propagate hands each step's end motion to the next step's first stage
// (HubStepWorkspace::continues) instead of evaluating every source again: the states, works and
// jumps are bit for bit those of the same steps taken one step() call at a time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "dynamics/hub_dynamics.h"
#include "dynamics_test_util.h"

namespace gimbalkit {
namespace {

constexpr double kH = 0.125;  // a binary step: the step ends are the breakpoints' doubles
constexpr double kEnd = 1.5;
constexpr int kSteps = 12;

template <typename M>
bool sameBits(const M& a, const M& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// A rotation about a fixed axis whose rate jumps from w1 to w2 at tJump (a reported breakpoint),
// counting its evaluations.
std::unique_ptr<FunctionPrescribedSource> jumpingRotation(const Mat3& dcm0, double tJump,
                                                          int& calls) {
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  auto at = [=, &calls](double t, Limit side) {
    ++calls;
    const bool after = t > tJump || (t == tJump && side == Limit::kRight);
    const double w1 = 0.2, w2 = -0.35;
    PrescribedState p;
    const double angle = t <= tJump ? w1 * t : w1 * tJump + w2 * (t - tJump);
    p.dcm_PM = principalRotationToDcm(axis, angle) * dcm0;
    p.sigma_PM = dcmToMrp(p.dcm_PM);
    p.omega_PM_P = (after ? w2 : w1) * axis;
    return p;
  };
  auto breakpoints = [tJump](double t0, double t1) {
    return t0 < tJump && tJump < t1 ? std::vector<double>{tJump} : std::vector<double>{};
  };
  return std::make_unique<FunctionPrescribedSource>(at, breakpoints);
}

// Rest-to-rest segments ending on step ends (0.5, 0.875) and inside a step (1.3).
SegmentRotationSource segments(const Mat3& dcm0) {
  std::vector<RotationSegment> segs;
  Mat3 dcm = dcm0;
  const double times[][2] = {{0.25, 0.5}, {0.5, 0.875}, {1.0, 1.3}};
  for (const auto& t : times) {
    RotationSegment s;
    s.t0 = t[0];
    s.tf = t[1];
    s.dcm_P0M = dcm;
    s.axis_P = Vec3(1.0, 0.2, -0.4).normalized();
    s.phiRef = 0.05;
    dcm = principalRotationToDcm(s.axis_P, s.phiRef) * dcm;
    segs.push_back(s);
  }
  return SegmentRotationSource(dcm0, segs);
}

struct Motions {
  int calls{0};
  std::unique_ptr<FunctionPrescribedSource> jumping;
  std::unique_ptr<SegmentRotationSource> segmented;
  std::unique_ptr<SmoothPrescribedSource> smooth;
  std::unique_ptr<ConstantPrescribedSource> turning, resting;
  std::vector<const PrescribedMotionSource*> list;

  explicit Motions(std::mt19937& rng, double tJump = 0.5) {
    jumping = jumpingRotation(testing::randomDcm(rng), tJump, calls);
    segmented = std::make_unique<SegmentRotationSource>(segments(testing::randomDcm(rng)));
    SmoothMotionParams sm;
    sm.amplitude1 = 0.3;
    sm.frequency1 = 2.0;
    sm.amplitude2 = 0.1;
    sm.frequency2 = 3.1;
    smooth = std::make_unique<SmoothPrescribedSource>(sm);
    const PrescribedState p = testing::randomPrescribed(rng);
    turning = std::make_unique<ConstantPrescribedSource>(p);
    resting = std::make_unique<ConstantPrescribedSource>(testing::resting(p));
    // Bodies 0 and 3 on the hub, 1 on 0, 2 on 1, 4 on 2 (testing::randomTree).
    list = {segmented.get(), smooth.get(), turning.get(), jumping.get(), resting.get()};
  }
  SourceSpan span() const { return SourceSpan(list.data(), list.size()); }
};

// testing::randomTree in a 7000 km orbit (gravity on every body).
HubDynamicsConfig tree(std::mt19937& rng, HubState& x0) {
  HubDynamicsConfig cfg = testing::randomTree(rng);
  x0 = testing::randomState(rng);
  x0.r_BN_N = Vec3(7.0e6, -1.2e6, 0.4e6);
  x0.v_BN_N = Vec3(1.0e3, 7.4e3, 0.2e3);
  return cfg;
}

void expectSameRun(const HubPropagator& a, const HubPropagator& b) {
  const HubState &x = a.state(), &y = b.state();
  EXPECT_TRUE(sameBits(x.r_BN_N, y.r_BN_N) && sameBits(x.v_BN_N, y.v_BN_N) &&
              sameBits(x.sigma_BN, y.sigma_BN) && sameBits(x.omega_BN_B, y.omega_BN_B));
  EXPECT_TRUE(sameBits(x.TotalAccumDV_BN_B, y.TotalAccumDV_BN_B) &&
              sameBits(x.TotalAccumDV_CN_N, y.TotalAccumDV_CN_N));
  EXPECT_EQ(x.thrustWork, y.thrustWork);
  EXPECT_EQ(x.relativeLoadWork, y.relativeLoadWork);
  ASSERT_EQ(x.actuatorWork.size(), y.actuatorWork.size());
  for (std::size_t i = 0; i < x.actuatorWork.size(); ++i) {
    EXPECT_EQ(x.actuatorWork[i], y.actuatorWork[i]) << "body " << i;
  }
  EXPECT_EQ(a.stats().rkSteps, b.stats().rkSteps);
  EXPECT_EQ(a.stats().velocityJumps, b.stats().velocityJumps);
  EXPECT_EQ(a.jumps().size(), b.jumps().size());
}

HubInputs thrusting(std::size_t thrusters) {
  HubInputs in;
  in.thrusterForces.assign(thrusters, 0.7);
  in.torque_B = Vec3(0.01, -0.02, 0.005);
  return in;
}

TEST(CarriedMotion, PropagateEqualsStepByStepBitForBitWithOneEvaluationFewerPerStep) {
  for (unsigned seed : {3u, 17u, 40u}) {
    std::mt19937 rng(seed);
    HubState x0;
    const HubDynamicsConfig cfg = tree(rng, x0);
    std::mt19937 rngA(seed), rngB(seed);
    Motions ma(rngA), mb(rngB);
    const HubInputs in = thrusting(cfg.thrusters.size());
    HubPropagator a(cfg, x0), b(cfg, x0);
    a.propagate(kEnd, kH, ma.span(), in);
    for (int i = 0; i < kSteps; ++i) b.step(kH, mb.span(), in);
    expectSameRun(a, b);
    EXPECT_GE(a.stats().velocityJumps, 1u) << "the jump at 0.5 s, on a step end";
    // Each step after the first takes its start from the step before (the first takes the right
    // limit its jump at t0 evaluated, in both runs).
    EXPECT_EQ(mb.calls - ma.calls, kSteps - 1) << "seed " << seed;
  }
}

TEST(CarriedMotion, AJumpJustBeforeOrAfterAStepEndIsCarriedExactly) {
  // The rate jump one ulp and 1 ns either side of the step end at 0.5 s: an interior breakpoint
  // of one step or the other, never confused with the end.
  const double end = 0.5;
  for (double tJump : {std::nextafter(end, 0.0), std::nextafter(end, 1.0), end - 1e-9,
                       end + 1e-9}) {
    std::mt19937 rng(11);
    HubState x0;
    const HubDynamicsConfig cfg = tree(rng, x0);
    std::mt19937 rngA(11), rngB(11);
    Motions ma(rngA, tJump), mb(rngB, tJump);
    HubPropagator a(cfg, x0), b(cfg, x0);
    a.propagate(kEnd, kH, ma.span(), {});
    for (int i = 0; i < kSteps; ++i) b.step(kH, mb.span(), {});
    SCOPED_TRACE(tJump);
    expectSameRun(a, b);
    EXPECT_EQ(a.stats().rkSteps, static_cast<uint64_t>(kSteps) + 4) << "segment ends, the jump";
    EXPECT_EQ(mb.calls - ma.calls, kSteps - 1);
  }
}

TEST(CarriedMotion, NoCarryWithoutBreakpointSplitsOrInSampledCoupling) {
  std::mt19937 rng(5);
  HubState x0;
  const HubDynamicsConfig cfg = tree(rng, x0);
  for (const IntegrationOptions opt : {IntegrationOptions{CouplingMode::kExact, false},
                                       IntegrationOptions{CouplingMode::kSampled, true}}) {
    std::mt19937 rngA(5), rngB(5);
    Motions ma(rngA), mb(rngB);
    HubPropagator a(cfg, x0), b(cfg, x0);
    a.propagate(kEnd, kH, ma.span(), {}, opt);
    for (int i = 0; i < kSteps; ++i) b.step(kH, mb.span(), {}, opt);
    expectSameRun(a, b);
    EXPECT_EQ(ma.calls, mb.calls);
  }
}

TEST(CarriedMotion, AStepAfterAnotherCallEvaluatesItsSourcesAfresh) {
  // propagate's first step does not take the motion of an earlier call: its sources may differ.
  std::mt19937 rng(8);
  HubState x0;
  const HubDynamicsConfig cfg = tree(rng, x0);
  std::mt19937 rngA(8), rngB(8);
  Motions ma(rngA), mb(rngB);
  HubPropagator a(cfg, x0), b(cfg, x0);
  a.propagate(0.25, kH, ma.span(), {});
  b.propagate(0.25, kH, mb.span(), {});
  const int before = ma.calls;
  std::mt19937 rngC(99);
  Motions other(rngC);  // other motions from 0.25 s on
  a.propagate(0.5, kH, other.span(), {});
  b.step(kH, other.span(), {});
  b.step(kH, other.span(), {});
  expectSameRun(a, b);
  EXPECT_EQ(ma.calls, before) << "the earlier sources are not evaluated again";
}

}  // namespace
}  // namespace gimbalkit
