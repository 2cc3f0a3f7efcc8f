// The pure single-axis drive core (profiles/single_axis_profile.h) against closed forms: the
// paper's Eqs. 2-5 (ERRATA-corrected) written out here and scaled by 1 / gearRatio, at random
// integer-ns instants, at both sides of every acceleration jump, with step times that are not
// multiples of anything and at 1e7 s; the rotation against R(theta, h_P) [P0M]; the segments
// against the evaluation; bad geometry and limits.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

#include "../gimbal/gimbal_test_util.h"
#include "profiles/single_axis_profile.h"

namespace gimbalkit {
namespace {

#ifdef NDEBUG
constexpr bool kFullSize = true;
#else
constexpr bool kFullSize = false;  // Debug + sanitizers: the same checks on fewer samples
#endif

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr uint64_t kSec = 1000000000ULL;
constexpr double kTolClosedForm = 1e-12;  // relative to the magnitude compared
constexpr double kTolAttitude = 1e-14;    // DCM entries, the same rotation two ways

// Independent closed form of one step (Eqs. 2-5 as corrected in ERRATA.md), in seconds from
// the integer times: theta0 + 1/2 a tau^2 before the switch, thetaRef - 1/2 a (tf - t)^2 after.
struct Closed {
  double theta, thetaDot, thetaDDot;
};
Closed closedForm(double theta0, double dtheta, uint64_t duration, uint64_t tau, bool left) {
  const double d = static_cast<double>(duration) * 1e-9;
  const double a = 4.0 * dtheta / (d * d);
  if (tau == 0 && left) return {theta0, 0.0, 0.0};
  if (tau >= duration && !(tau == duration && left)) return {theta0 + dtheta, 0.0, 0.0};
  const bool firstHalf = 2 * tau < duration || (2 * tau == duration && left);
  if (firstHalf) {
    const double t = static_cast<double>(tau) * 1e-9;
    return {theta0 + 0.5 * a * t * t, a * t, a};
  }
  const double r = static_cast<double>(duration - tau) * 1e-9;
  return {theta0 + dtheta - 0.5 * a * r * r, a * r, -a};
}

Vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

SingleAxisDrive randomDrive(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 axis = (0.2 + 3.0 * u(rng)) * randomUnit(rng);  // not unit: normalised by the drive
  const double gear = std::exp(std::log(0.3) + u(rng) * std::log(300.0 / 0.3));
  const Vec3 sigma = 0.8 * u(rng) * randomUnit(rng);
  return SingleAxisDrive(axis, gear, sigma);
}

// n steps of signed angle stepAngle from start [ns], each `duration` ns, from theta0; then
// `pending` steps.
StepperMotion motion(uint64_t start, uint64_t duration, double theta0, double stepAngle, int64_t n,
                     int64_t pending = 0) {
  return test::motionNs(start, duration, theta0, stepAngle, n, pending);
}

void expectClose(double got, double want, const std::string& what) {
  EXPECT_LE(std::abs(got - want), kTolClosedForm * (std::abs(want) + 1.0))
      << what << ": got " << got << ", want " << want;
}

void expectJoint(const SingleAxisState& s, const Closed& motor, double gear,
                 const std::string& what) {
  expectClose(s.theta, motor.theta / gear, what + " theta");
  expectClose(s.thetaDot, motor.thetaDot / gear, what + " thetaDot");
  expectClose(s.thetaDDot, motor.thetaDDot / gear, what + " thetaDDot");
}

TEST(SingleAxisProfile, MatchesTheScaledClosedFormAtRandomInstants) {
  std::mt19937 rng(1301);
  std::uniform_int_distribution<uint64_t> startDist(0, 20 * kSec);
  std::uniform_int_distribution<uint64_t> durationDist(1000, 3 * kSec);  // any ns count
  std::uniform_int_distribution<int> countDist(1, 30);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < (kFullSize ? 40 : 8); ++trial) {
    const SingleAxisDrive drive = randomDrive(rng);
    const uint64_t start = startDist(rng);
    const uint64_t d = durationDist(rng);
    const int n = countDist(rng);
    const int pending = countDist(rng) * (u(rng) < 0.5 ? -1 : 1);
    const double step = (0.1 + 2.0 * u(rng)) * kDeg;
    const double theta0 = (u(rng) - 0.5) * 50.0;
    const double sign = u(rng) < 0.5 ? -1.0 : 1.0;
    const StepperMotion m = motion(start, d, theta0, sign * step, n, pending);
    const DescribedMotion dm(m);
    const uint64_t end = start + d * static_cast<uint64_t>(n + std::abs(pending));
    std::uniform_int_distribution<uint64_t> when(start, end + d);
    for (int sample = 0; sample < (kFullSize ? 400 : 60); ++sample) {
      const uint64_t t = when(rng);
      // The reference step: run A (n steps of sign*step), then run B (|pending| of sign(pending)).
      const uint64_t k = (t - start) / d;
      Closed ref{};
      const double thetaB = theta0 + n * sign * step;
      if (k < static_cast<uint64_t>(n)) {
        ref = closedForm(theta0 + static_cast<double>(k) * sign * step, sign * step, d,
                         t - start - k * d, false);
      } else if (k < static_cast<uint64_t>(n + std::abs(pending))) {
        const double s = pending > 0 ? step : -step;
        const uint64_t j = k - n;
        ref = closedForm(thetaB + static_cast<double>(j) * s, s, d, t - start - k * d, false);
      } else {
        ref = {thetaB + pending * step, 0.0, 0.0};
      }
      const SingleAxisState s = evaluateSingleAxis(drive, dm, t);
      expectJoint(s, ref, drive.gearRatio(), "t = " + std::to_string(t));
      // The rotation: R(theta, h_P) [P0M], rates along h_P.
      const Mat3 want = principalRotationToDcm(drive.hingeAxis_P(), s.theta) * drive.dcm_P0M();
      EXPECT_LE((s.rotation.dcm_PM - want).cwiseAbs().maxCoeff(), kTolAttitude);
      EXPECT_LE((mrpToDcm(s.rotation.sigma_PM) - want).cwiseAbs().maxCoeff(), kTolAttitude);
      EXPECT_LE(s.rotation.sigma_PM.norm(), 1.0);  // short set
      EXPECT_EQ(s.rotation.omega_PM_P, s.thetaDot * drive.hingeAxis_P());
      EXPECT_EQ(s.rotation.omegaPrime_PM_P, s.thetaDDot * drive.hingeAxis_P());
      // The hinge axis is fixed in M and in P.
      EXPECT_LE((s.rotation.dcm_PM * drive.hingeAxis_M() - drive.hingeAxis_P()).norm(),
                kTolAttitude);
      ++checked;
    }
  }
  EXPECT_GT(checked, 400);
}

TEST(SingleAxisProfile, BothLimitsAtEveryStepBoundaryAndSwitch) {
  const SingleAxisDrive drive(Vec3(0.0, 0.0, 2.0), 50.0, Vec3(0.1, -0.2, 0.05));
  const double step = 1.8 * kDeg;
  for (const uint64_t d : {uint64_t{700000002}, uint64_t{700000003}}) {  // even, odd (half-ns)
    const uint64_t start = 1234567891;
    const int n = 5, pending = -3;
    const DescribedMotion m(motion(start, d, 0.3, step, n, pending));
    const double a = 4.0 * step / std::pow(static_cast<double>(d) * 1e-9, 2) / 50.0;
    for (int k = 0; k < n - pending; ++k) {
      const uint64_t t0 = start + static_cast<uint64_t>(k) * d;
      const double dir = k < n ? 1.0 : -1.0;
      // Start: right limit accelerates; the left one decelerates the previous step (before the
      // first step nothing is described: the left limit there throws).
      const SingleAxisState r0 = evaluateSingleAxis(drive, m, t0, Limit::kRight);
      expectClose(r0.thetaDDot, dir * a, "start right");
      EXPECT_EQ(r0.thetaDot, 0.0);
      EXPECT_EQ(r0.rotation.omegaPrime_PM_P, r0.thetaDDot * drive.hingeAxis_P());
      if (k == 0) {
        EXPECT_THROW(evaluateSingleAxis(drive, m, t0, Limit::kLeft), std::invalid_argument);
      } else {
        const SingleAxisState l0 = evaluateSingleAxis(drive, m, t0, Limit::kLeft);
        const double prevDir = k - 1 < n ? 1.0 : -1.0;
        expectClose(l0.thetaDDot, -prevDir * a, "start left");
        EXPECT_EQ(l0.theta, r0.theta);
        EXPECT_EQ(l0.thetaDot, 0.0);
        EXPECT_EQ(l0.rotation.omega_PM_P, r0.rotation.omega_PM_P);
      }
      // Switch: at it (even d) the limits differ; an odd d's half-ns switch lies between ns.
      const uint64_t half = d / 2;
      const SingleAxisState ls = evaluateSingleAxis(drive, m, t0 + half, Limit::kLeft);
      const SingleAxisState rs = evaluateSingleAxis(drive, m, t0 + half, Limit::kRight);
      expectClose(ls.thetaDDot, dir * a, "switch left");
      expectClose(rs.thetaDDot, d % 2 == 0 ? -dir * a : dir * a, "switch right");
      const SingleAxisState after = evaluateSingleAxis(drive, m, t0 + half + 1, Limit::kLeft);
      expectClose(after.thetaDDot, -dir * a, "after the switch");
      // Continuous across the switch (two formulas meet there: equal to round-off).
      expectClose(ls.theta, rs.theta, "theta at the switch");
      expectClose(ls.thetaDot, rs.thetaDot, "thetaDot at the switch");
      expectClose(ls.thetaDot, dir * a * 1e-9 * static_cast<double>(half), "rate at the switch");
    }
    // End of the last step: decelerating from the left, at rest from the right.
    const uint64_t tEnd = start + static_cast<uint64_t>(n - pending) * d;
    const SingleAxisState le = evaluateSingleAxis(drive, m, tEnd, Limit::kLeft);
    const SingleAxisState re = evaluateSingleAxis(drive, m, tEnd, Limit::kRight);
    expectClose(le.thetaDDot, a, "end left (backward step decelerates with +a)");
    EXPECT_EQ(re.thetaDDot, 0.0);
    EXPECT_EQ(le.theta, re.theta);
    expectClose(re.theta, (0.3 + (n + pending) * step) / 50.0, "end angle");
  }
}

TEST(SingleAxisProfile, ExactAtTenMillionSeconds) {
  // The same step at 1e7 s (plus an odd number of ns) and at 0: every value of the joint is the
  // same double, since each depends only on the integer time since the step's start.
  const SingleAxisDrive drive(Vec3(1.0, 1.0, 0.0), 120.0);
  const uint64_t d = 1000000007;
  const uint64_t late = 10000000ULL * kSec + 123456789;
  const DescribedMotion early(motion(0, d, 2.0, 0.9 * kDeg, 3));
  const DescribedMotion far(motion(late, d, 2.0, 0.9 * kDeg, 3));
  std::mt19937 rng(7);
  std::uniform_int_distribution<uint64_t> tau(0, 3 * d);
  for (int k = 0; k < (kFullSize ? 2000 : 200); ++k) {
    const uint64_t e = tau(rng);
    for (const Limit side : {Limit::kLeft, Limit::kRight}) {
      if (e == 0 && side == Limit::kLeft) continue;  // before the described start
      const SingleAxisState a = evaluateSingleAxis(drive, early, e, side);
      const SingleAxisState b = evaluateSingleAxis(drive, far, late + e, side);
      EXPECT_EQ(a.theta, b.theta) << e;
      EXPECT_EQ(a.thetaDot, b.thetaDot) << e;
      EXPECT_EQ(a.thetaDDot, b.thetaDDot) << e;
      EXPECT_EQ(a.rotation.sigma_PM, b.rotation.sigma_PM) << e;
    }
  }
  // And the closed form there.
  const uint64_t e = d / 3;
  expectJoint(evaluateSingleAxis(drive, far, late + e), closedForm(2.0, 0.9 * kDeg, d, e, false),
              120.0, "1e7 s");
}

TEST(SingleAxisProfile, SegmentsReproduceTheEvaluationAndChain) {
  std::mt19937 rng(99);
  const SingleAxisDrive drive = randomDrive(rng);
  const uint64_t start = 317000013, d = 432100017;
  const DescribedMotion m(motion(start, d, -1.0, -1.1 * kDeg, 4, 3));
  const std::vector<SingleAxisStep> steps =
      singleAxisStepsInWindow(drive, m, start + d / 2, start + 6 * d + 5);
  ASSERT_EQ(steps.size(), 7u);  // steps 0..6 meet the window (step 6 starts inside it)
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const SingleAxisStep& s = steps[k];
    EXPECT_EQ(s.step.index, static_cast<int64_t>(k));
    EXPECT_EQ(s.step.t0, start + k * d);
    EXPECT_EQ(s.segment.t0, 0.0);
    EXPECT_EQ(s.segment.tf, static_cast<double>(d) * 1e-9);
    EXPECT_EQ(s.segment.axis_P, drive.hingeAxis_P());
    const double sign = k < 4 ? -1.0 : 1.0;
    EXPECT_EQ(s.segment.phiRef, sign * 1.1 * kDeg / drive.gearRatio());
    for (const double frac : {0.0, 0.1, 0.5, 0.77, 1.0}) {
      const uint64_t tau = static_cast<uint64_t>(frac * static_cast<double>(d));
      // Inside the step, and at its end, from the left; at its start from the right (the left
      // limit there is the previous step's deceleration, which this segment does not hold).
      const Limit side = tau == 0 ? Limit::kRight : Limit::kLeft;
      const RotationState r = evaluateSegment(s.segment, static_cast<double>(tau) * 1e-9, side);
      const SingleAxisState e = evaluateSingleAxis(drive, m, s.step.t0 + tau, side);
      EXPECT_LE((r.dcm_PM - e.rotation.dcm_PM).cwiseAbs().maxCoeff(), kTolAttitude) << k;
      EXPECT_LE((r.omega_PM_P - e.rotation.omega_PM_P).norm(), kTolClosedForm) << k;
      EXPECT_LE((r.omegaPrime_PM_P - e.rotation.omegaPrime_PM_P).norm(),
                kTolClosedForm * (e.rotation.omegaPrime_PM_P.norm() + 1.0))
          << k;
    }
    if (k + 1 < steps.size()) {  // each segment ends where the next one starts
      const Mat3 end =
          principalRotationToDcm(s.segment.axis_P, s.segment.phiRef) * s.segment.dcm_P0M;
      EXPECT_LE((end - steps[k + 1].segment.dcm_P0M).cwiseAbs().maxCoeff(), kTolAttitude);
    }
  }
  EXPECT_TRUE(singleAxisStepsInWindow(drive, m, start + 8 * d, start + 9 * d).empty());
  EXPECT_THROW(singleAxisStepsInWindow(drive, m, 5, 4), std::invalid_argument);
}

TEST(SingleAxisProfile, MotorStateGivesTheSameDrive) {
  const SingleAxisDrive drive(Vec3(0.3, -0.4, 1.2), 7.5, Vec3(-0.3, 0.1, 0.2));
  const DescribedMotion m(motion(1000, 333333337, 0.4, 2.0 * kDeg, 6));
  for (uint64_t t = 1000; t < 1000 + 7ULL * 333333337; t += 12345679) {
    const SingleAxisState a = evaluateSingleAxis(drive, m, t);
    const SingleAxisState b =
        singleAxisFromMotorState(drive, a.motor.theta, a.motor.thetaDot, a.motor.thetaDDot);
    EXPECT_EQ(a.theta, b.theta);
    EXPECT_EQ(a.thetaDot, b.thetaDot);
    EXPECT_EQ(a.thetaDDot, b.thetaDDot);
    EXPECT_EQ(a.rotation.sigma_PM, b.rotation.sigma_PM);
  }
  EXPECT_THROW(singleAxisFromMotorState(drive, std::nan(""), 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(singleAxisFromMotorState(drive, 0.0, INFINITY, 0.0), std::invalid_argument);
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

TEST(SingleAxisProfile, BadGeometryIsRejectedNamingTheValue) {
  const std::string zero = messageOf([] { SingleAxisDrive(Vec3::Zero(), 1.0); });
  EXPECT_NE(zero.find("hingeAxis_M"), std::string::npos) << zero;
  EXPECT_NE(zero.find("[0, 0, 0]"), std::string::npos) << zero;
  EXPECT_NE(zero.find("nonzero"), std::string::npos) << zero;
  EXPECT_THROW(SingleAxisDrive(Vec3(1e-13, 0.0, 0.0), 1.0), std::invalid_argument);
  EXPECT_THROW(SingleAxisDrive(Vec3(std::nan(""), 1.0, 0.0), 1.0), std::invalid_argument);
  for (const double g : {0.0, -2.0, static_cast<double>(INFINITY), std::nan("")}) {
    const std::string msg = messageOf([g] { SingleAxisDrive(Vec3::UnitZ(), g); });
    EXPECT_NE(msg.find("gearRatio"), std::string::npos) << msg;
    EXPECT_NE(msg.find("> 0"), std::string::npos) << msg;
  }
  const std::string sigma =
      messageOf([] { SingleAxisDrive(Vec3::UnitZ(), 2.0, Vec3(0.0, INFINITY, 0.0)); });
  EXPECT_NE(sigma.find("sigma_P0M"), std::string::npos) << sigma;
  // A valid drive normalises its axis.
  const SingleAxisDrive ok(Vec3(0.0, 3.0, 4.0), 2.0);
  EXPECT_EQ(ok.hingeAxis_M(), Vec3(0.0, 0.6, 0.8));
  EXPECT_EQ(ok.motorAxis_P(), Vec3(0.0, 0.3, 0.4));
  const std::string lim = messageOf([] { JointAngleLimits{1.0, -1.0}.validate(); });
  EXPECT_NE(lim.find("thetaMin <= thetaMax"), std::string::npos) << lim;
  EXPECT_NE(lim.find("[1, -1]"), std::string::npos) << lim;
  EXPECT_THROW((JointAngleLimits{std::nan(""), 1.0}.validate()), std::invalid_argument);
}

TEST(SingleAxisProfile, LimitFinderNamesTheFirstStepOutside) {
  const SingleAxisDrive drive(Vec3::UnitX(), 10.0);
  const uint64_t d = 500000001;
  // Motor from 0 by +1 deg per step, 20 steps, then 30 back: joint 0 .. 2 deg .. -1 deg.
  const DescribedMotion m(motion(0, d, 0.0, 1.0 * kDeg, 20, -30));
  EXPECT_FALSE(findJointLimitViolation(drive, m, 0, {-1.5 * kDeg, 2.5 * kDeg}));
  // Max 1.05 deg of joint = 10.5 deg of motor: step 10 (0-based) ends at 11 deg.
  const auto up = findJointLimitViolation(drive, m, 0, {-5.0 * kDeg, 1.05 * kDeg});
  ASSERT_TRUE(up);
  EXPECT_NE(up->find("step 10 "), std::string::npos) << *up;
  // Min -0.55 deg of joint = -5.5 deg of motor: the backward run (from 20 deg) ends below it at
  // step 20 + 25 = 45 (ends at -6 deg).
  const auto down = findJointLimitViolation(drive, m, 0, {-0.55 * kDeg, 5.0 * kDeg});
  ASSERT_TRUE(down);
  EXPECT_NE(down->find("step 45 "), std::string::npos) << *down;
  EXPECT_NE(down->find("outside the joint angle limits"), std::string::npos) << *down;
  // Only the path from t on counts: after the forward run the max is behind.
  EXPECT_FALSE(findJointLimitViolation(drive, m, 25 * d, {-5.0 * kDeg, 1.55 * kDeg}));
  // The angle now outside.
  const auto now = findJointLimitViolation(drive, m, 0, {0.1, 0.2});
  ASSERT_TRUE(now);
  EXPECT_NE(now->find("at t = 0 s"), std::string::npos) << *now;
}

TEST(SingleAxisProfile, ATimeTaggedRunAfterARestIsExactAtItsStart) {
  // 3 steps from 0, then a command tagged 12345 ns after their end (stepsPendingStart): the
  // drive rests in between; the window's segments, the evaluation and the limit finder see the
  // pending run from its tag exactly (issue 23).
  const SingleAxisDrive drive(Vec3(0.2, 1.0, -0.1), 20.0, Vec3(0.1, -0.2, 0.05));
  const uint64_t d = 250000001, tag = 3 * d + 12345;
  StepperMotion sm = motion(0, d, 0.5, 1.8 * kDeg, 3, -5);
  sm.stepsPendingStart = tag;
  const DescribedMotion m(sm);
  EXPECT_EQ(m.endTime(), tag + 5 * d);
  const std::vector<SingleAxisStep> steps = singleAxisStepsInWindow(drive, m, d / 2, tag + d);
  ASSERT_EQ(steps.size(), 5u);  // steps 0..2, then the pending run's first two (the 2nd at its end)
  EXPECT_EQ(steps[2].step.tf(), 3 * d);
  EXPECT_EQ(steps[3].step.t0, tag);
  EXPECT_EQ(steps[4].step.t0, tag + d);
  EXPECT_TRUE(singleAxisStepsInWindow(drive, m, 3 * d + 1, tag - 1).empty());  // the rest
  const double rest = (0.5 + 3 * 1.8 * kDeg) / 20.0;
  for (uint64_t t : {3 * d, 3 * d + 1, tag - 1}) {
    const SingleAxisState a = evaluateSingleAxis(drive, m, t);
    EXPECT_EQ(a.theta, rest) << t;
    EXPECT_EQ(a.thetaDot, 0.0) << t;
    EXPECT_EQ(a.thetaDDot, 0.0) << t;
  }
  EXPECT_EQ(evaluateSingleAxis(drive, m, tag, Limit::kLeft).thetaDDot, 0.0);
  EXPECT_LT(evaluateSingleAxis(drive, m, tag).thetaDDot, 0.0);  // backward from the tag on
  const Closed c = closedForm(0.5 + 3 * 1.8 * kDeg, -1.8 * kDeg, d, d / 2, false);
  expectJoint(evaluateSingleAxis(drive, m, tag + d / 2), c, 20.0, "pending switch");
  // The backward run ends at 0.5 - 2 steps of motor: its last step (index 7) is the first below a
  // minimum of (0.5 - 1.5 steps) / 20; found from the rest too.
  const JointAngleLimits lim{(0.5 - 1.5 * 1.8 * kDeg) / 20.0, 1.0};
  for (uint64_t t : {uint64_t{0}, 3 * d + 7}) {
    const auto v = findJointLimitViolation(drive, m, t, lim);
    ASSERT_TRUE(v) << t;
    EXPECT_NE(v->find("step 7 "), std::string::npos) << *v;
  }
}

TEST(SingleAxisProfile, TimeInSecondsDoesNotConvert) {
  // evaluateSingleAxis(drive, motion, 1.5) does not compile (deleted overloads); the integer
  // overload exists for every unsigned ns value.
  const SingleAxisDrive drive(Vec3::UnitY(), 1.0);
  const DescribedMotion m(motion(0, kSec, 0.0, kDeg, 1));
  EXPECT_EQ(evaluateSingleAxis(drive, m, uint64_t{kSec / 2}).thetaDDot,
            -4.0 * kDeg);  // at the switch, right limit
}

}  // namespace
}  // namespace gimbalkit
