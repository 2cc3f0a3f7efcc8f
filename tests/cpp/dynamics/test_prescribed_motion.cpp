#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynamics/prescribed_motion.h"
#include "dynamics_test_util.h"

namespace gimbalkit {
namespace {

constexpr double kTolClosedForm = 1e-12;
// Central differences with step kFdStep have a truncation error ~ kFdStep^2 * (third derivative).
constexpr double kFdStep = 1e-5;
constexpr double kTolFiniteDifference = 1e-8;

SmoothMotionParams smoothParams() { return testing::smoothMotion(); }

TEST(SmoothPrescribedSource, RatesAreTheDerivativesOfTheAttitudeAndPosition) {
  const SmoothPrescribedSource src(smoothParams());
  for (double t : {0.0, 0.37, 1.9, 4.2}) {
    const PrescribedState s = src.at(t, Limit::kRight);
    const PrescribedState sp = src.at(t + kFdStep, Limit::kRight);
    const PrescribedState sm = src.at(t - kFdStep, Limit::kRight);
    // d/dt [PM] = -[omega_PM_P~] [PM].
    const Mat3 dcmDot = (sp.dcm_PM - sm.dcm_PM) / (2 * kFdStep);
    const Mat3 expectedDot = -tilde(s.omega_PM_P) * s.dcm_PM;
    EXPECT_LT((dcmDot - expectedDot).cwiseAbs().maxCoeff(), kTolFiniteDifference) << t;
    // omegaPrime is the derivative of the P components.
    const Vec3 omegaDot = (sp.omega_PM_P - sm.omega_PM_P) / (2 * kFdStep);
    EXPECT_LT((omegaDot - s.omegaPrime_PM_P).norm(), kTolFiniteDifference) << t;
    EXPECT_LT(((sp.r_PM_M - sm.r_PM_M) / (2 * kFdStep) - s.rPrime_PM_M).norm(),
              kTolFiniteDifference);
    EXPECT_LT(((sp.rPrime_PM_M - sm.rPrime_PM_M) / (2 * kFdStep) - s.rPrimePrime_PM_M).norm(),
              kTolFiniteDifference);
    EXPECT_LT((mrpToDcm(s.sigma_PM) - s.dcm_PM).cwiseAbs().maxCoeff(), kTolClosedForm);
  }
  std::vector<double> b;
  src.breakpoints(0.0, 10.0, b);
  EXPECT_TRUE(b.empty());
}

TEST(SmoothPrescribedSource, RejectsBadParameters) {
  SmoothMotionParams p = smoothParams();
  p.axis1 = Vec3::Zero();
  EXPECT_THROW(SmoothPrescribedSource{p}, std::invalid_argument);
  p = smoothParams();
  p.frequency2 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SmoothPrescribedSource{p}, std::invalid_argument);
}

struct TwoSegments {
  Mat3 dcm0{euler3ToDcm(3, 1, 3, Vec3(0.4, 0.2, -0.3))};
  Vec3 axis{Vec3(1.0, 2.0, -0.5).normalized()};
  std::vector<RotationSegment> segs;
  TwoSegments() {
    RotationSegment a{1.0, 2.0, dcm0, axis, 0.02};
    const Mat3 dcm1 = principalRotationToDcm(axis, 0.02) * dcm0;
    RotationSegment b{2.5, 3.5, dcm1, Vec3::UnitZ(), -0.03};
    segs = {a, b};
  }
};

TEST(SegmentRotationSource, EvaluatesSegmentsRestAndOneSidedLimits) {
  const TwoSegments d;
  const SegmentRotationSource src(d.dcm0, d.segs, Vec3(0.1, 0.2, 0.3));
  const double a = 4 * 0.02;  // angular acceleration of the first segment [rad/s^2]
  // Before the first segment and at its start from the left: at rest at dcm0.
  EXPECT_EQ(src.at(0.5, Limit::kRight).omega_PM_P, Vec3::Zero());
  EXPECT_EQ(src.at(1.0, Limit::kLeft).omegaPrime_PM_P, Vec3::Zero());
  EXPECT_LT((src.at(0.5, Limit::kRight).dcm_PM - d.dcm0).cwiseAbs().maxCoeff(), kTolClosedForm);
  // At the start from the right, at the switch and at the end.
  EXPECT_LT((src.at(1.0, Limit::kRight).omegaPrime_PM_P - a * d.axis).norm(), kTolClosedForm);
  EXPECT_LT((src.at(1.5, Limit::kLeft).omegaPrime_PM_P - a * d.axis).norm(), kTolClosedForm);
  EXPECT_LT((src.at(1.5, Limit::kRight).omegaPrime_PM_P + a * d.axis).norm(), kTolClosedForm);
  EXPECT_LT((src.at(2.0, Limit::kLeft).omegaPrime_PM_P + a * d.axis).norm(), kTolClosedForm);
  EXPECT_EQ(src.at(2.0, Limit::kRight).omegaPrime_PM_P, Vec3::Zero());
  // Between segments: at rest at the first segment's end attitude.
  const Mat3 end1 = principalRotationToDcm(d.axis, 0.02) * d.dcm0;
  EXPECT_LT((src.at(2.2, Limit::kRight).dcm_PM - end1).cwiseAbs().maxCoeff(), kTolClosedForm);
  EXPECT_LT((src.at(2.5, Limit::kLeft).dcm_PM - end1).cwiseAbs().maxCoeff(), kTolClosedForm);
  EXPECT_EQ(src.at(2.5, Limit::kLeft).omegaPrime_PM_P, Vec3::Zero());
  EXPECT_LT((src.at(2.5, Limit::kRight).omegaPrime_PM_P + 0.12 * Vec3::UnitZ()).norm(),
            kTolClosedForm);
  EXPECT_EQ(src.at(3.0, Limit::kRight).r_PM_M, Vec3(0.1, 0.2, 0.3));
}

TEST(SegmentRotationSource, JumpsExactlyAtTheReportedSwitchTime) {
  // 0.5 * (t0 + tf) - t0 differs from 0.5 * (tf - t0) by an ulp here; the limits must still
  // change sides exactly at the reported breakpoint.
  const double t0 = 0.0371, tf = 0.8071;
  RotationSegment seg{t0, tf, Mat3::Identity(), Vec3::UnitZ(), 0.4};
  const SegmentRotationSource src(Mat3::Identity(), {seg});
  std::vector<double> b;
  src.breakpoints(0.0, 1.0, b);
  ASSERT_EQ(b.size(), 3u);
  const double a = 4 * 0.4 / ((tf - t0) * (tf - t0));
  EXPECT_NEAR(src.at(b[1], Limit::kLeft).omegaPrime_PM_P(2), a, kTolClosedForm * a);
  EXPECT_NEAR(src.at(b[1], Limit::kRight).omegaPrime_PM_P(2), -a, kTolClosedForm * a);
  EXPECT_NEAR(src.at(b[2], Limit::kLeft).omegaPrime_PM_P(2), -a, kTolClosedForm * a);
  EXPECT_EQ(src.at(b[2], Limit::kRight).omegaPrime_PM_P(2), 0.0);
  EXPECT_EQ(src.at(b[0], Limit::kLeft).omegaPrime_PM_P(2), 0.0);
  EXPECT_NEAR(src.at(b[0], Limit::kRight).omegaPrime_PM_P(2), a, kTolClosedForm * a);
  // Rates are continuous across the switch.
  EXPECT_NEAR(src.at(b[1], Limit::kLeft).omega_PM_P(2), src.at(b[1], Limit::kRight).omega_PM_P(2),
              kTolClosedForm);
}

TEST(SegmentRotationSource, ListsBreakpointsStrictlyInside) {
  const TwoSegments d;
  const SegmentRotationSource src(d.dcm0, d.segs);
  std::vector<double> b;
  src.breakpoints(0.0, 10.0, b);
  EXPECT_EQ(b, (std::vector<double>{1.0, 1.5, 2.0, 2.5, 3.0, 3.5}));
  b.clear();
  src.breakpoints(1.5, 2.5, b);  // open interval: 1.5 and 2.5 excluded
  EXPECT_EQ(b, (std::vector<double>{2.0}));
  b.clear();
  src.breakpoints(3.6, 5.0, b);
  EXPECT_TRUE(b.empty());
}

TEST(SegmentRotationSource, RejectsOverlapDiscontinuityAndBadValues) {
  TwoSegments d;
  {
    auto segs = d.segs;
    segs[1].t0 = 1.9;
    try {
      SegmentRotationSource{d.dcm0, segs};
      FAIL() << "overlap accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("segments[1]"), std::string::npos) << e.what();
    }
  }
  {
    auto segs = d.segs;
    segs[1].dcm_P0M = d.dcm0;  // does not continue from the end of segment 0
    EXPECT_THROW(SegmentRotationSource(d.dcm0, segs), std::invalid_argument);
  }
  {
    EXPECT_THROW(SegmentRotationSource(Mat3::Identity(), d.segs), std::invalid_argument);
  }
  {
    auto segs = d.segs;
    segs[0].tf = segs[0].t0;
    EXPECT_THROW(SegmentRotationSource(d.dcm0, segs), std::invalid_argument);
  }
  {
    auto segs = d.segs;
    segs[0].axis_P = Vec3::Zero();
    EXPECT_THROW(SegmentRotationSource(d.dcm0, segs), std::invalid_argument);
  }
}

TEST(PrescribedState, MakeFillsDcmAndRejectsNonFinite) {
  const Vec3 sigma(0.1, -0.2, 0.3);
  const PrescribedState s = makePrescribedState(sigma, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                                                Vec3::Zero(), Vec3::Zero());
  EXPECT_LT((s.dcm_PM - mrpToDcm(sigma)).cwiseAbs().maxCoeff(), kTolClosedForm);
  const Vec3 bad(0.0, std::numeric_limits<double>::infinity(), 0.0);
  EXPECT_THROW(
      makePrescribedState(sigma, bad, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()),
      std::invalid_argument);
  PrescribedState n = s;
  n.rPrime_PM_M(2) = std::numeric_limits<double>::quiet_NaN();
  try {
    requireFiniteState(n, "prescribed state", 2.5);
    FAIL() << "NaN accepted";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("rPrime_PM_M"), std::string::npos) << msg;
    EXPECT_NE(msg.find("t = 2.5"), std::string::npos) << msg;
  }
}

TEST(FunctionPrescribedSource, ForwardsToTheCallables) {
  const FunctionPrescribedSource src(
      [](double t, Limit limit) {
        PrescribedState s;
        s.omega_PM_P = Vec3(t, limit == Limit::kLeft ? 1.0 : 2.0, 0.0);
        return s;
      },
      [](double t0, double t1) { return std::vector<double>{0.5 * (t0 + t1)}; });
  EXPECT_EQ(src.at(3.0, Limit::kLeft).omega_PM_P, Vec3(3.0, 1.0, 0.0));
  EXPECT_EQ(src.at(3.0, Limit::kRight).omega_PM_P, Vec3(3.0, 2.0, 0.0));
  std::vector<double> b;
  src.breakpoints(1.0, 2.0, b);
  EXPECT_EQ(b, std::vector<double>{1.5});
  EXPECT_THROW(FunctionPrescribedSource(FunctionPrescribedSource::AtFn{}), std::invalid_argument);
}

}  // namespace
}  // namespace gimbalkit
