#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "math/bang_bang.h"

namespace gimbalkit {
namespace {

constexpr double kTolClosedForm = 1e-12;

// The paper's corrected Eqs. 4-5 written out: t0 = 0, tf = T, ts = T/2.
BangBangState paper(double d, double T, double t) {
  const double ts = T / 2, tf = T, a = 4 * d / (T * T);
  if (t < ts) return {d / 2 * t * t / (ts * ts), a * t, a};
  return {-d / 2 * (t - tf) * (t - tf) / ((ts - tf) * (ts - tf)) + d, a * (tf - t), -a};
}

TEST(BangBang, MatchesPaperEquationsAtArbitraryTimes) {
  for (double d : {0.5, -0.5, 2.0, 1e-4}) {
    for (double T : {0.3, 1.0, 2.7}) {
      for (double f = 0.0; f < 1.0; f += 0.0371) {
        const double t = f * T;
        const BangBangState s = bangBang(d, T, t), e = paper(d, T, t);
        EXPECT_NEAR(s.x, e.x, kTolClosedForm * std::abs(d));
        EXPECT_NEAR(s.xDot, e.xDot, kTolClosedForm * std::abs(d));
        EXPECT_DOUBLE_EQ(s.xDDot, e.xDDot);
      }
    }
  }
}

TEST(BangBang, OneSidedLimitsAtJumps) {
  const double d = 2.0, T = 1.0, a = 8.0;
  EXPECT_EQ(bangBang(d, T, 0.0, Limit::kLeft).xDDot, 0.0);
  EXPECT_EQ(bangBang(d, T, 0.0, Limit::kRight).xDDot, a);
  EXPECT_EQ(bangBang(d, T, 0.5, Limit::kLeft).xDDot, a);
  EXPECT_EQ(bangBang(d, T, 0.5, Limit::kRight).xDDot, -a);
  EXPECT_EQ(bangBang(d, T, 1.0, Limit::kLeft).xDDot, -a);
  EXPECT_EQ(bangBang(d, T, 1.0, Limit::kRight).xDDot, 0.0);
  // Position and rate are continuous at every jump.
  for (double t : {0.0, 0.5, 1.0}) {
    EXPECT_NEAR(bangBang(d, T, t, Limit::kLeft).x, bangBang(d, T, t, Limit::kRight).x, 1e-15);
    EXPECT_NEAR(bangBang(d, T, t, Limit::kLeft).xDot, bangBang(d, T, t, Limit::kRight).xDot, 1e-15);
  }
  EXPECT_EQ(bangBang(d, T, 1.0).x, d);
  EXPECT_EQ(bangBang(d, T, -1.0).x, 0.0);
  EXPECT_EQ(bangBang(d, T, 5.0).xDot, 0.0);
}

TEST(BangBang, RejectsBadDuration) {
  EXPECT_THROW(bangBang(1.0, 0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(bangBang(1.0, -1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(bangBang(1.0, std::nan(""), 0.1), std::invalid_argument);
}

TEST(RotationSegment, RatesAreDerivativesOfAttitude) {
  RotationSegment seg;
  seg.t0 = 3.0;
  seg.tf = 4.0;
  seg.dcm_P0M = c1(0.4) * c2(-0.3);
  seg.axis_P = Vec3(0.2, -0.5, 0.8).normalized();
  seg.phiRef = 0.05;
  const double h = 1e-5;
  for (double t : {3.1, 3.3, 3.7, 3.95}) {
    const RotationState s = evaluateSegment(seg, t);
    // d/dt [PM] = -[omega_PM_P~][PM]
    const Mat3 dotNum =
        (evaluateSegment(seg, t + h).dcm_PM - evaluateSegment(seg, t - h).dcm_PM) / (2 * h);
    EXPECT_LT((dotNum + tilde(s.omega_PM_P) * s.dcm_PM).cwiseAbs().maxCoeff(), 1e-9);
    const Vec3 wDotNum =
        (evaluateSegment(seg, t + h).omega_PM_P - evaluateSegment(seg, t - h).omega_PM_P) / (2 * h);
    EXPECT_LT((wDotNum - s.omegaPrime_PM_P).norm(), 1e-9);
    EXPECT_LT((mrpToDcm(s.sigma_PM) - s.dcm_PM).cwiseAbs().maxCoeff(), 1e-14);
  }
  EXPECT_EQ(evaluateSegment(seg, 3.0).dcm_PM, seg.dcm_P0M);
  const Mat3 end = principalRotationToDcm(seg.axis_P, seg.phiRef) * seg.dcm_P0M;
  EXPECT_LT((evaluateSegment(seg, 4.0).dcm_PM - end).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(evaluateSegment(seg, 4.0).omega_PM_P, Vec3::Zero());
}

TEST(BangBangAt, JumpsExactlyAtTheReportedSwitchTime) {
  // Times where ts - t0 and (tf - t0)/2 differ by an ulp: the phase must follow ts = (t0 + tf)/2,
  // the switch instant consumers split their steps at.
  int differing = 0;
  for (int k = 0; k < 1000; ++k) {
    const double t0 = 0.0371 + 0.77 * k, tf = t0 + 0.77, ts = 0.5 * (t0 + tf);
    if (ts - t0 != 0.5 * (tf - t0)) ++differing;  // where tau-based phase tests went wrong
    EXPECT_GT(bangBangAt(0.1, t0, tf, ts, Limit::kLeft).xDDot, 0.0) << k;
    EXPECT_LT(bangBangAt(0.1, t0, tf, ts, Limit::kRight).xDDot, 0.0) << k;
    EXPECT_LT(bangBangAt(0.1, t0, tf, tf, Limit::kLeft).xDDot, 0.0);
    EXPECT_EQ(bangBangAt(0.1, t0, tf, tf, Limit::kRight).xDDot, 0.0);
    EXPECT_EQ(bangBangAt(0.1, t0, tf, t0, Limit::kLeft).xDDot, 0.0);
    EXPECT_GT(bangBangAt(0.1, t0, tf, t0, Limit::kRight).xDDot, 0.0);
  }
  EXPECT_GT(differing, 0);  // the case this guards against does occur
}

}  // namespace
}  // namespace gimbalkit
