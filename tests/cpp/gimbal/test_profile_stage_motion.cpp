// StepMotion: a profile evaluated at Basilisk-style stage times (double sums), snapped to the
// half-ns grid of its jumps, with the one-sided limit chosen from the (sub)step start.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "math/bang_bang.h"
#include "modules/prescribed_profile.h"
#include "modules/profile_stage_motion.h"

namespace gimbalkit {
namespace {

constexpr double kTolClosedForm = 1e-12;
constexpr double kPhi = 0.2;                                     // [rad]
constexpr double kT0 = 0.1;                                      // [s] segment start
constexpr double kTf = 0.2;                                      // [s] segment end
const double kAccel = 4.0 * kPhi / ((kTf - kT0) * (kTf - kT0));  // [rad/s^2]

PrescribedRotationProfileMsgPayload oneSegment(uint64_t validUntil_ns = 300'000'000ULL) {
  RotationSegment s;
  s.t0 = kT0;
  s.tf = kTf;
  s.axis_P = Vec3::UnitZ();
  s.phiRef = kPhi;
  return makePrescribedProfile({s}, 0, validUntil_ns, Mat3::Identity());
}

double accelZ(const PrescribedState& s) { return s.omegaPrime_PM_P.z(); }

TEST(StepMotion, SnapsAFloatingPointSumOntoTheSwitch) {
  StepMotion m;
  m.setProfile(oneSegment(), "profile");
  const double tau = 0.1 + 0.05;  // 0.15000000000000002, an ulp after the switch at 0.15
  ASSERT_NE(tau, 0.15);
  // The stage ending a (sub)step at the switch: the left limit, the accelerating half.
  EXPECT_NEAR(accelZ(m.at(tau, 0.1, "t")), kAccel, kTolClosedForm * kAccel);
  // The same instant as a (sub)step start: the right limit, the decelerating half.
  EXPECT_NEAR(accelZ(m.at(tau, tau, "t")), -kAccel, kTolClosedForm * kAccel);
  EXPECT_NEAR(accelZ(m.at(0.15, 0.15, "t")), -kAccel, kTolClosedForm * kAccel);
}

TEST(StepMotion, RightLimitAtTheStepStartLeftElsewhere) {
  StepMotion m;
  m.setProfile(oneSegment(), "profile");
  EXPECT_NEAR(accelZ(m.at(kT0, kT0, "t")), kAccel, kTolClosedForm * kAccel);  // starts moving
  EXPECT_EQ(accelZ(m.at(kT0, 0.0, "t")), 0.0);                                // still at rest
  const double end = 0.15 + 0.05;  // the end as a sum of doubles
  EXPECT_NEAR(accelZ(m.at(end, 0.15, "t")), -kAccel, kTolClosedForm * kAccel);
  EXPECT_EQ(accelZ(m.at(end, end, "t")), 0.0);
  // Between jumps the side does not matter.
  EXPECT_EQ(accelZ(m.at(0.12, 0.1, "t")), accelZ(m.at(0.12, 0.12, "t")));
}

TEST(StepMotion, RefusesAStageOutsideTheWindow) {
  StepMotion m;
  m.setProfile(oneSegment(250'000'000ULL), "profile");
  EXPECT_NO_THROW(m.at(0.25, 0.2, "eff"));
  try {
    m.at(0.26, 0.25, "eff");
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("eff: the integrator evaluates t = 0.26 s, outside the "
                                         "window [0, 250000000] ns"),
              std::string::npos)
        << e.what();
  }
}

TEST(StepMotion, AtRestWithoutAProfileAndTranslationExtrapolated) {
  StepMotion m;
  const Mat3 dcm = principalRotationToDcm(Vec3::UnitX(), 0.3);
  m.setRest(dcm, dcmToMrp(dcm));
  m.setTranslation(Vec3(1.0, 0.0, 0.0), Vec3(0.0, 2.0, 0.0), Vec3(0.0, 0.0, 4.0), 1.0);
  const PrescribedState s = m.at(1.5, 1.0, "t");
  EXPECT_EQ(s.dcm_PM, dcm);
  EXPECT_EQ(s.omega_PM_P, Vec3::Zero());
  EXPECT_LE((s.r_PM_M - Vec3(1.0, 1.0, 0.5)).norm(), kTolClosedForm);
  EXPECT_LE((s.rPrime_PM_M - Vec3(0.0, 2.0, 2.0)).norm(), kTolClosedForm);
}

TEST(SnapToHalfNanos, AtJustBelowAndJustAboveTheTolerance) {
  EXPECT_EQ(snapToHalfNanos(0.15), 300'000'000ULL);
  EXPECT_EQ(snapToHalfNanos(0.1 + 0.05), 300'000'000ULL);
  EXPECT_EQ(snapToHalfNanos(0.15 + 0.9 * kStageSnapTol_s), 300'000'000ULL);
  EXPECT_EQ(snapToHalfNanos(0.15 + 1.1 * kStageSnapTol_s), std::nullopt);
  EXPECT_EQ(snapToHalfNanos(0.15 + 0.5e-9), 300'000'001ULL);  // a half ns later
  EXPECT_EQ(snapToHalfNanos(-1.0), std::nullopt);
  EXPECT_EQ(snapToHalfNanos(1e10), std::nullopt);  // 2e19 half ns: beyond uint64_t
  EXPECT_EQ(snapToHalfNanos(std::nan("")), std::nullopt);
  // Far from 0 the tolerance is kStageSnapUlps ulps of t.
  EXPECT_EQ(stageSnapTolerance(0.15), kStageSnapTol_s);
  const double t = 1e6;
  EXPECT_GT(stageSnapTolerance(t), kStageSnapTol_s);
  EXPECT_EQ(snapToHalfNanos(t + 2.0 * (std::nextafter(t, 2e6) - t)), 2'000'000'000'000'000ULL);
}

TEST(ProfileJumps, WholeNanosAndAHalfNanoSwitch) {
  RotationSegment a;
  a.t0 = 1e-9;
  a.tf = 4e-9;
  a.phiRef = 0.1;
  RotationSegment b = a;
  b.t0 = 4e-9;
  b.tf = 10e-9;
  b.dcm_P0M = principalRotationToDcm(a.axis_P, a.phiRef);
  const std::vector<ProfileJump> j =
      profileJumps(makePrescribedProfile({a, b}, 0, 20, Mat3::Identity()));
  ASSERT_EQ(j.size(), 5u);  // 1, 2.5, 4 (shared), 7, 10 ns
  const uint64_t expected[5] = {2, 5, 8, 14, 20};
  for (int k = 0; k < 5; ++k) EXPECT_EQ(j[k].halfNanos, expected[k]);
  EXPECT_EQ(j[1].t_s, 0.5 * (1e-9 + 4e-9));  // the double the segment switches at
}

}  // namespace
}  // namespace gimbalkit
