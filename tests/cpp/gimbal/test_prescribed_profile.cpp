#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "modules/prescribed_profile.h"

namespace gimbalkit {
namespace {

constexpr double kTolRoundTrip = 1e-14;  // MRP <-> DCM round trip of the stored attitudes
constexpr double kTolClosedForm = 1e-12;

RotationSegment segment(double t0, double tf, const Mat3& start, const Vec3& axis, double phi) {
  RotationSegment s;
  s.t0 = t0;
  s.tf = tf;
  s.dcm_P0M = start;
  s.axis_P = axis.normalized();
  s.phiRef = phi;
  return s;
}

// Two adjacent steps, a rest, and a third step.
std::vector<RotationSegment> sampleSegments() {
  const Mat3 a0 = euler2ToDcm(1, 2, 0.3, -0.1);
  RotationSegment s1 = segment(2.0, 3.0, a0, Vec3(1.0, 2.0, -0.5), 0.01);
  const Mat3 a1 = principalRotationToDcm(s1.axis_P, s1.phiRef) * a0;
  RotationSegment s2 = segment(3.0, 4.0, a1, Vec3(-0.3, 1.0, 0.2), 0.02);
  const Mat3 a2 = principalRotationToDcm(s2.axis_P, s2.phiRef) * a1;
  RotationSegment s3 = segment(5.5, 6.5, a2, Vec3(0.0, 0.0, 1.0), -0.03);
  return {s1, s2, s3};
}

TEST(PrescribedProfile, RoundTripsSegments) {
  const auto segs = sampleSegments();
  const auto p = makePrescribedProfile(segs, 1'500'000'000ULL, 7'000'000'000ULL, segs[0].dcm_P0M);
  EXPECT_EQ(p.numSegments, 3);
  const auto back = profileSegments(p);
  ASSERT_EQ(back.size(), segs.size());
  for (size_t k = 0; k < segs.size(); ++k) {
    EXPECT_DOUBLE_EQ(back[k].t0, segs[k].t0);
    EXPECT_DOUBLE_EQ(back[k].tf, segs[k].tf);
    EXPECT_NEAR((back[k].dcm_P0M - segs[k].dcm_P0M).cwiseAbs().maxCoeff(), 0.0, kTolRoundTrip);
    EXPECT_EQ(back[k].phiRef, segs[k].phiRef);
  }
}

TEST(PrescribedProfile, EvaluatesSegmentsRestsAndLimits) {
  const auto segs = sampleSegments();
  const Mat3 start = segs[0].dcm_P0M;
  const auto p = makePrescribedProfile(segs, 1'500'000'000ULL, 7'000'000'000ULL, start);
  // Before the first segment: at rest at the start attitude.
  RotationState r = evaluatePrescribedProfile(p, 1.7);
  EXPECT_NEAR((r.dcm_PM - start).cwiseAbs().maxCoeff(), 0.0, kTolRoundTrip);
  EXPECT_EQ(r.omega_PM_P.norm(), 0.0);
  // Inside a segment: evaluateSegment.
  for (double t : {2.25, 2.5, 2.75, 3.4, 6.0}) {
    const size_t k = t < 3.0 ? 0 : (t < 4.0 ? 1 : 2);
    const RotationState want = evaluateSegment(segs[k], t);
    r = evaluatePrescribedProfile(p, t);
    EXPECT_NEAR((r.dcm_PM - want.dcm_PM).cwiseAbs().maxCoeff(), 0.0, kTolRoundTrip) << t;
    EXPECT_NEAR((r.omega_PM_P - want.omega_PM_P).norm(), 0.0, kTolClosedForm) << t;
    EXPECT_NEAR((r.omegaPrime_PM_P - want.omegaPrime_PM_P).norm(), 0.0, kTolClosedForm) << t;
  }
  // Shared end point t = 3: left limit decelerates along segment 0, right accelerates along 1.
  const RotationState left = evaluatePrescribedProfile(p, 3.0, Limit::kLeft);
  const RotationState right = evaluatePrescribedProfile(p, 3.0, Limit::kRight);
  EXPECT_NEAR((left.omegaPrime_PM_P + 4.0 * 0.01 * segs[0].axis_P).norm(), 0.0, kTolClosedForm);
  EXPECT_NEAR((right.omegaPrime_PM_P - 4.0 * 0.02 * segs[1].axis_P).norm(), 0.0, kTolClosedForm);
  EXPECT_NEAR((left.dcm_PM - right.dcm_PM).cwiseAbs().maxCoeff(), 0.0, kTolRoundTrip);
  // Rest between segments 1 and 2 at the end attitude of segment 1; after the last at its end.
  r = evaluatePrescribedProfile(p, 4.8);
  EXPECT_NEAR((r.dcm_PM - segs[2].dcm_P0M).cwiseAbs().maxCoeff(), 0.0, kTolRoundTrip);
  EXPECT_EQ(r.omegaPrime_PM_P.norm(), 0.0);
  r = evaluatePrescribedProfile(p, 6.9);
  const Mat3 end = principalRotationToDcm(segs[2].axis_P, segs[2].phiRef) * segs[2].dcm_P0M;
  EXPECT_NEAR((r.dcm_PM - end).cwiseAbs().maxCoeff(), 0.0, kTolRoundTrip);
}

TEST(PrescribedProfile, RejectsTimesOutsideTheWindow) {
  const auto segs = sampleSegments();
  const auto p = makePrescribedProfile(segs, 1'500'000'000ULL, 7'000'000'000ULL, segs[0].dcm_P0M);
  EXPECT_THROW(evaluatePrescribedProfile(p, 1.49), std::invalid_argument);
  EXPECT_THROW(evaluatePrescribedProfile(p, 7.01), std::invalid_argument);
  EXPECT_NO_THROW(evaluatePrescribedProfile(p, 7.0));
}

TEST(PrescribedProfile, BreakpointsAreStrictlyInsideAndUnique) {
  const auto segs = sampleSegments();
  const auto p = makePrescribedProfile(segs, 0ULL, 7'000'000'000ULL, segs[0].dcm_P0M);
  const std::vector<double> want{2.0, 2.5, 3.0, 3.5, 4.0, 5.5, 6.0, 6.5};
  EXPECT_EQ(profileBreakpoints(p, 0.0, 7.0), want);
  const std::vector<double> inner{2.5, 3.0, 3.5};
  EXPECT_EQ(profileBreakpoints(p, 2.0, 4.0), inner);
  EXPECT_TRUE(profileBreakpoints(p, 4.0, 5.5).empty());
}

TEST(PrescribedProfile, RejectsMalformedPayloads) {
  const auto segs = sampleSegments();
  const auto good = makePrescribedProfile(segs, 0ULL, 7'000'000'000ULL, segs[0].dcm_P0M);
  auto bad = good;
  bad.numSegments = kMaxProfileSegments + 1;
  EXPECT_THROW(validatePrescribedProfile(bad), std::invalid_argument);
  bad = good;
  bad.segments[1].t0 = bad.segments[0].tf - 1;  // overlap
  EXPECT_THROW(evaluatePrescribedProfile(bad, 2.0), std::invalid_argument);
  bad = good;
  bad.segments[2].tf = bad.segments[2].t0;
  EXPECT_THROW(profileBreakpoints(bad, 0.0, 1.0), std::invalid_argument);
  bad = good;
  bad.segments[0].axis_P[0] *= 1.1;
  EXPECT_THROW(validatePrescribedProfile(bad), std::invalid_argument);
  bad = good;
  bad.segments[0].phiRef = std::nan("");
  EXPECT_THROW(validatePrescribedProfile(bad), std::invalid_argument);
  bad = good;
  bad.validFrom = bad.validUntil + 1;
  EXPECT_THROW(validatePrescribedProfile(bad), std::invalid_argument);
  std::vector<RotationSegment> tooMany(kMaxProfileSegments + 1, segs[0]);
  EXPECT_THROW(makePrescribedProfile(tooMany, 0, 1, Mat3::Identity()), std::invalid_argument);
}

}  // namespace
}  // namespace gimbalkit
