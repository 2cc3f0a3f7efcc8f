#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "profiles/stepper_profile.h"
#include "stepper_reference.h"
#include "stepper_test_util.h"

namespace gimbalkit {
namespace {

using namespace test;  // RefSchedule, RefKin, kDeg, kSec, kTolClosedForm

void expectMatches(const StepperState& s, const RefKin& r, uint64_t t) {
  EXPECT_NEAR(s.theta, r.theta, kTolClosedForm) << "t = " << t << " ns";
  EXPECT_NEAR(s.thetaDot, r.thetaDot, kTolClosedForm) << "t = " << t << " ns";
  EXPECT_NEAR(s.thetaDDot, r.thetaDDot, kTolClosedForm) << "t = " << t << " ns";
  EXPECT_EQ(s.stepPosition, r.position) << "t = " << t << " ns";
  EXPECT_EQ(s.moving, r.moving) << "t = " << t << " ns";
}

// ---- parameters -------------------------------------------------------------------------------

TEST(StepperParams, StepTimeFromEq2AndBack) {
  // Table 4: dtheta = 0.5 deg, thetaDDotMax = 2 deg/s^2 -> dt = 1 s.
  const StepperParams p = StepperParams::fromMaxAcceleration(0.5 * kDeg, 2.0 * kDeg);
  EXPECT_EQ(p.stepNanos(), kSec);
  EXPECT_NEAR(p.thetaDDotMax(), 2.0 * kDeg, 1e-9 * 2.0 * kDeg);
  const StepperParams q = StepperParams::fromStepTime(0.5 * kDeg, 1.0);
  EXPECT_EQ(q.stepNanos(), kSec);
  EXPECT_EQ(q.thetaDDotMax(), 4.0 * 0.5 * kDeg);  // 4 dtheta / 1^2, exactly
}

TEST(StepperParams, RoundedStepTimeGivesConsistentAcceleration) {
  // dt = 2 sqrt(0.1 / 2) s = 0.4472135955 s is not a whole number of ns: the acceleration used
  // is 4 dtheta / dt_ns^2, within 2.3e-9 relative of the given one (0.5 ns / 0.447 s, twice).
  const double dtheta = 0.1 * kDeg, amax = 2.0 * kDeg;
  const StepperParams p = StepperParams::fromMaxAcceleration(dtheta, amax);
  const double dtExact = 2.0 * std::sqrt(dtheta / amax);
  EXPECT_LE(std::abs(static_cast<double>(p.stepNanos()) - dtExact * 1e9), 0.5);
  EXPECT_EQ(p.thetaDDotMax(), 4.0 * dtheta / (p.stepTime() * p.stepTime()));
  EXPECT_LE(std::abs(p.thetaDDotMax() / amax - 1.0), 2.0 * 0.5e-9 / dtExact + 1e-15);
  // Every step covers exactly dtheta: x(dt) = a dt^2 / 4.
  EXPECT_NEAR(p.thetaDDotMax() * p.stepTime() * p.stepTime() / 4.0, dtheta, 1e-18);
}

TEST(StepperParams, RoundNanosIsCorrectlyRounded) {
  EXPECT_EQ(StepperParams::roundNanos("t", 0.3), 300000000u);
  EXPECT_EQ(StepperParams::roundNanos("t", 1e-9), 1u);
  EXPECT_EQ(StepperParams::roundNanos("t", 0.0), 0u);
  // Exact ties: m 2^-10 s (m odd) is m * 976562.5 ns; ties go to even.
  EXPECT_EQ(StepperParams::roundNanos("t", std::ldexp(1.0, -10)), 976562u);
  EXPECT_EQ(StepperParams::roundNanos("t", std::ldexp(3.0, -10)), 2929688u);
  // Not ties: 2^-30 s = 0.93 ns -> 1; 3 * 2^-31 s = 1.397 ns -> 1.
  EXPECT_EQ(StepperParams::roundNanos("t", std::ldexp(1.0, -30)), 1u);
  EXPECT_EQ(StepperParams::roundNanos("t", 3.0 * std::ldexp(1.0, -31)), 1u);
  // Values whose double product t * 1e9 rounds across .5 are rounded from the exact product.
  for (double t : {0.1, 0.7, 1.3, 12345.678901234, 0.4472135954999579}) {
    const uint64_t n = StepperParams::roundNanos("t", t);
    const long double exact = static_cast<long double>(t) * 1e9L;
    EXPECT_LE(std::fabs(static_cast<long double>(n) - exact), 0.5L) << t;
  }
  EXPECT_THROW(StepperParams::roundNanos("t", -1.0), std::invalid_argument);
  EXPECT_THROW(StepperParams::roundNanos("t", NAN), std::invalid_argument);
  EXPECT_THROW(StepperParams::roundNanos("t", 1e10), std::invalid_argument);
}

TEST(StepperParams, ValidationNamesTheInput) {
  EXPECT_NE(thrownMessage([] { StepperParams::fromStepTime(-1.0, 1.0); }).find("stepAngle"),
            std::string::npos);
  EXPECT_NE(thrownMessage([] { StepperParams::fromStepTime(0.01, 0.0); }).find("stepTime"),
            std::string::npos);
  EXPECT_NE(thrownMessage([] { StepperParams::fromStepTime(0.01, INFINITY); }).find("stepTime"),
            std::string::npos);
  EXPECT_NE(thrownMessage([] { StepperParams::fromStepTime(NAN, 1.0); }).find("stepAngle"),
            std::string::npos);
  EXPECT_NE(
      thrownMessage([] { StepperParams::fromMaxAcceleration(0.01, -2.0); }).find("thetaDDotMax"),
      std::string::npos);
  EXPECT_NE(thrownMessage([] { StepperParams::fromStepTime(0.01, 1e-10); }).find("1 ns"),
            std::string::npos);
  EXPECT_NE(thrownMessage([] { StepperParams::fromMaxAcceleration(1.0, 1e-30); }).find("step time"),
            std::string::npos);
  EXPECT_THROW(StepperProfile(StepperParams::fromStepTime(0.01, 1.0), NAN), std::invalid_argument);
}

// ---- closed form -----------------------------------------------------------------------------

TEST(StepperProfile, ClosedFormAtArbitraryTimes) {
  for (double stepTime : {0.3, 1.0, 0.4472135955}) {
    for (int steps : {7, -5}) {
      const double dtheta = 0.5 * kDeg, theta0 = 10.0 * kDeg;
      const StepperParams p = StepperParams::fromStepTime(dtheta, stepTime);
      StepperProfile prof(p, theta0, 0);
      prof.command(steps, 123456789);
      RefSchedule ref(theta0, dtheta, p.stepNanos());
      ref.command(steps, 123456789);
      // 4999 pseudo-random instants over the motion and a bit beyond (odd ns included).
      const uint64_t end = ref.end() + kSec;
      uint64_t t = 0;
      for (int i = 0; i < 4999; ++i) {
        t = (t + 1000003ULL * 7919ULL + static_cast<uint64_t>(i) * 104729ULL) % end;
        expectMatches(prof.evaluate(t), ref.at(t), t);
      }
      const StepperState last = prof.evaluate(end);
      EXPECT_NEAR(last.theta, theta0 + steps * dtheta, kTolClosedForm);
      EXPECT_EQ(last.stepCount, steps);
      EXPECT_EQ(last.stepsCommanded, steps);
    }
  }
}

TEST(StepperProfile, OneSidedValuesAtJumpInstants) {
  const double dtheta = 0.5 * kDeg;
  const StepperParams p = StepperParams::fromStepTime(dtheta, 1.0);
  const double a = p.thetaDDotMax();
  StepperProfile prof(p, 0.0, 0);
  prof.command(-2, 0);
  // Start: left at rest, right -a (backwards).
  EXPECT_EQ(prof.evaluate(0, Limit::kLeft).thetaDDot, 0.0);
  EXPECT_EQ(prof.evaluate(0, Limit::kRight).thetaDDot, -a);
  EXPECT_FALSE(prof.evaluate(0, Limit::kLeft).moving);
  EXPECT_TRUE(prof.evaluate(0, Limit::kRight).moving);
  // Switch: left -a, right +a (a backward step decelerates with +a).
  EXPECT_EQ(prof.evaluate(kSec / 2, Limit::kLeft).thetaDDot, -a);
  EXPECT_EQ(prof.evaluate(kSec / 2, Limit::kRight).thetaDDot, a);
  EXPECT_EQ(prof.evaluate(kSec / 2, Limit::kLeft).theta, prof.evaluate(kSec / 2).theta);
  EXPECT_NEAR(prof.evaluate(kSec / 2).theta, -dtheta / 2, kTolClosedForm);
  // End of step 0 where step 1 starts: left +a (decelerating), right -a (next step), at rest.
  const StepperState l1 = prof.evaluate(kSec, Limit::kLeft), r1 = prof.evaluate(kSec);
  EXPECT_EQ(l1.thetaDDot, a);
  EXPECT_EQ(r1.thetaDDot, -a);
  EXPECT_EQ(l1.theta, -dtheta);
  EXPECT_EQ(r1.theta, -dtheta);
  EXPECT_EQ(l1.thetaDot, 0.0);
  EXPECT_EQ(r1.thetaDot, 0.0);
  EXPECT_EQ(l1.stepPosition, 0);  // step 0 completes at its end instant (right-continuous)
  EXPECT_EQ(r1.stepPosition, -1);
  // End of the last step: left +a, right 0.
  const StepperState l2 = prof.evaluate(2 * kSec, Limit::kLeft), r2 = prof.evaluate(2 * kSec);
  EXPECT_EQ(l2.thetaDDot, a);
  EXPECT_EQ(r2.thetaDDot, 0.0);
  EXPECT_TRUE(l2.moving);
  EXPECT_FALSE(r2.moving);
  EXPECT_EQ(r2.theta, -2 * dtheta);
  EXPECT_EQ(r2.stepCount, -2);
}

TEST(StepperProfile, OddStepDurationSwitchesBetweenNanoseconds) {
  const StepperParams p = StepperParams::fromStepTime(0.01, 3e-9);  // 3 ns, switch at 1.5 ns
  StepperProfile prof(p, 0.0, 0);
  prof.command(1, 0);
  EXPECT_GT(prof.evaluate(1).thetaDDot, 0.0);
  EXPECT_LT(prof.evaluate(2).thetaDDot, 0.0);
  EXPECT_EQ(prof.step(1).ts, 1.5);
  EXPECT_EQ(prof.evaluate(3).theta, 0.01);
}

// ---- command semantics -----------------------------------------------------------------------

TEST(StepperProfile, InterruptionAtFractionsOfAStep) {
  // Odd step duration, so that fractions fall between whole ns too.
  const double dtheta = 1.0 * kDeg;
  const StepperParams p = StepperParams::fromStepTime(dtheta, 0.7000000011);
  const uint64_t dt = p.stepNanos();
  for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    StepperProfile prof(p, -5.0 * kDeg, 1000);
    RefSchedule ref(-5.0 * kDeg, dtheta, dt);
    prof.command(6, 1000);
    ref.command(6, 1000);
    const uint64_t arrival =
        1000 + 2 * dt + static_cast<uint64_t>(std::llround(f * static_cast<double>(dt)));
    prof.command(-4, arrival);
    ref.command(-4, arrival);
    // The new command starts at the arrival when on a boundary, else at the end of step 2.
    const uint64_t expectedStart = (f == 0.0 || f == 1.0) ? arrival : 1000 + 3 * dt;
    ASSERT_EQ(prof.runs().back().start, expectedStart) << f;
    const int64_t taken = f == 0.0 ? 2 : 3;
    EXPECT_EQ(prof.runs().front().steps, taken) << f;
    for (uint64_t t = 1000; t < ref.end() + dt; t += dt / 13 + 1) {
      expectMatches(prof.evaluate(t), ref.at(t), t);
    }
    const StepperState last = prof.evaluate(ref.end());
    EXPECT_NEAR(last.theta, -5.0 * kDeg + static_cast<double>(taken - 4) * dtheta, kTolClosedForm);
    EXPECT_EQ(last.stepsCommanded, -4);
    EXPECT_EQ(last.stepCount, -4);
  }
}

TEST(StepperProfile, PendingCommandIsReplacedAndZeroStopsAtStepEnd) {
  const StepperParams p = StepperParams::fromStepTime(0.5 * kDeg, 1.0);
  StepperProfile prof(p, 0.0, 0);
  prof.command(5, 0);
  prof.command(-3, 1500000000);  // mid step 1: pending from 2 s
  EXPECT_EQ(prof.describe(1600000000).stepsPending, -3);
  EXPECT_EQ(prof.describe(1600000000).stepsRemaining, 1);
  prof.command(0, 1700000000);  // replaces the pending command: stop at 2 s
  EXPECT_EQ(prof.runs().size(), 2u);
  EXPECT_EQ(prof.runs().back().start, 2 * kSec);
  EXPECT_EQ(prof.motionEndTime(), 2 * kSec);
  const StepperState at = prof.evaluate(1800000000);
  EXPECT_TRUE(at.moving);  // the step in progress is never cut
  EXPECT_EQ(at.stepsCommanded, 5);
  EXPECT_EQ(at.stepCount, 1);
  const StepperState after = prof.evaluate(2 * kSec);
  EXPECT_FALSE(after.moving);
  EXPECT_EQ(after.theta, 2 * 0.5 * kDeg);
  EXPECT_EQ(after.stepsCommanded, 0);
  EXPECT_EQ(after.stepCount, 0);
  EXPECT_EQ(after.stepPosition, 2);
}

TEST(StepperProfile, CommandTimesMustNotDecrease) {
  const StepperParams p = StepperParams::fromStepTime(0.01, 1.0);
  StepperProfile prof(p, 0.0, 5 * kSec);
  EXPECT_THROW(prof.command(1, kSec), std::invalid_argument);
  prof.command(1, 6 * kSec);
  EXPECT_THROW(prof.command(1, 6 * kSec - 1), std::invalid_argument);
  EXPECT_NO_THROW(prof.command(2, 6 * kSec));  // same instant: replaces
  EXPECT_EQ(prof.runs().size(), 1u);
  EXPECT_EQ(prof.runs().back().commanded, 2);
  StepperProfile late(p, 0.0, UINT64_MAX - 10);
  EXPECT_THROW(late.command(1, UINT64_MAX - 10), std::invalid_argument);
}

TEST(StepperProfile, StepTimeNotAMultipleOfSampling) {
  // 0.3 s steps sampled every 0.07 s: boundaries at k * 0.3 s exactly, not at samples.
  const double dtheta = 0.1 * kDeg;
  const StepperParams p = StepperParams::fromStepTime(dtheta, 0.3);
  StepperProfile prof(p, 0.0, 0);
  RefSchedule ref(0.0, dtheta, p.stepNanos());
  prof.command(10, 0);
  ref.command(10, 0);
  prof.command(-7, 7 * 70000000);  // 0.49 s: inside step 1, so starts at 0.6 s
  ref.command(-7, 7 * 70000000);
  EXPECT_EQ(prof.runs().back().start, 600000000u);
  for (uint64_t t = 0; t <= ref.end() + 140000000; t += 70000000) {
    expectMatches(prof.evaluate(t), ref.at(t), t);
  }
  EXPECT_EQ(prof.evaluate(ref.end()).theta, -5 * dtheta);  // thetaInit + p dtheta, exactly
}

// ---- self-description -----------------------------------------------------------------------

TEST(StepperProfile, StepDescriptionAndRemaining) {
  const double dtheta = 0.5 * kDeg;
  const StepperParams p = StepperParams::fromStepTime(dtheta, 1.0);
  StepperProfile prof(p, 1.0, 0);
  EXPECT_EQ(prof.step(0).direction, 0);
  EXPECT_EQ(prof.step(0).theta0, 1.0);
  prof.command(-3, 2 * kSec);
  const StepDescription d = prof.step(3 * kSec + 250000000);
  EXPECT_TRUE(d.inProgress);
  EXPECT_EQ(d.t0, 3 * kSec);
  EXPECT_EQ(d.tf, 4 * kSec);
  EXPECT_EQ(d.ts, 3.5e9);
  EXPECT_EQ(d.theta0, 1.0 - dtheta);
  EXPECT_EQ(d.thetaRef, 1.0 - 2 * dtheta);
  EXPECT_EQ(d.direction, -1);
  EXPECT_EQ(prof.stepsRemaining(3 * kSec + 250000000), 2);
  EXPECT_EQ(prof.stepsRemaining(3 * kSec), 2);  // step 1 starts there (right limit)
  const StepDescription rest = prof.step(9 * kSec);
  EXPECT_FALSE(rest.inProgress);
  EXPECT_EQ(rest.t0, 4 * kSec);  // the last step taken
  EXPECT_EQ(prof.stepsRemaining(9 * kSec), 0);
  EXPECT_EQ(prof.motionEndTime(), 5 * kSec);
}

// The description m, made at tw, evaluates like prof at t from both sides (only from the right
// at tw): theta within 1e-15 rad, the rest exactly.
::testing::AssertionResult describesLikeProfile(const StepperMotion& m, const StepperProfile& prof,
                                                uint64_t tw, uint64_t t) {
  for (Limit lim : {Limit::kRight, Limit::kLeft}) {
    if (t == tw && lim == Limit::kLeft) continue;  // before the description
    const StepperKinematics k = evaluateMotion(m, t, lim);
    const StepperState s = prof.evaluate(t, lim);
    if (!(std::abs(k.theta - s.theta) <= 1e-15) || k.thetaDot != s.thetaDot ||
        k.thetaDDot != s.thetaDDot || k.stepPosition != s.stepPosition || k.moving != s.moving) {
      return ::testing::AssertionFailure()
             << "description at " << tw << " ns vs profile at " << t << " ns ("
             << (lim == Limit::kLeft ? "left" : "right") << " limit): theta " << k.theta << " / "
             << s.theta << ", thetaDot " << k.thetaDot << " / " << s.thetaDot << ", thetaDDot "
             << k.thetaDDot << " / " << s.thetaDDot << ", stepPosition " << k.stepPosition << " / "
             << s.stepPosition << ", moving " << k.moving << " / " << s.moving;
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(StepperProfile, DescriptionEvaluatesLikeTheProfile) {
  const double dtheta = 0.5 * kDeg;
  const StepperParams p = StepperParams::fromStepTime(dtheta, 0.3);
  const uint64_t dt = p.stepNanos();
  StepperProfile prof(p, 10.0 * kDeg, 0);
  prof.command(4, 100);
  prof.command(-3, 100 + dt + dt / 3);  // pending: described with stepsPending
  EXPECT_THROW(prof.describe(100 + dt), std::invalid_argument);  // before the latest command
  for (uint64_t tw :
       {100 + dt + dt / 3, 100 + dt + dt / 2, 100 + 2 * dt, 100 + 3 * dt + 7, 100 + 10 * dt}) {
    const StepperMotion m = prof.describe(tw);
    EXPECT_EQ(m.stepDuration, dt);
    EXPECT_EQ(motionEndTime(m), prof.motionEndTime()) << tw;
    for (uint64_t t = tw; t < 100 + 8 * dt; t += dt / 7 + 3) {
      EXPECT_TRUE(describesLikeProfile(m, prof, tw, t));
    }
  }
  // Fields while moving (step 1 of the first command, with the pending one).
  const StepperMotion m = prof.describe(100 + dt + dt / 2);
  EXPECT_TRUE(m.moving);
  EXPECT_EQ(m.stepStartTime, 100 + dt);
  EXPECT_EQ(m.thetaStepStart, 10.0 * kDeg + dtheta);
  EXPECT_EQ(m.stepAngle, dtheta);
  EXPECT_EQ(m.stepsRemaining, 1);
  EXPECT_EQ(m.stepsPending, -3);
  EXPECT_EQ(m.stepPosition, 1);
  // At rest after the last step: that step, stepsRemaining 1.
  const StepperMotion r = prof.describe(100 + 10 * dt);
  EXPECT_FALSE(r.moving);
  EXPECT_EQ(r.stepStartTime, 100 + 4 * dt);
  EXPECT_EQ(r.stepAngle, -dtheta);
  EXPECT_EQ(r.stepsRemaining, 1);
  EXPECT_EQ(r.stepPosition, -1);
  // Before any step: the start time, nothing remaining.
  const StepperMotion z = StepperProfile(p, 0.25, 42).describe(50);
  EXPECT_EQ(z.stepStartTime, 42u);
  EXPECT_EQ(z.stepsRemaining, 0);
  EXPECT_EQ(z.stepAngle, 0.0);
  EXPECT_EQ(z.thetaStepStart, 0.25);
}

TEST(StepperMotion, RejectsInconsistentDescriptionsAndEarlyTimes) {
  StepperMotion m;
  m.stepDuration = kSec;
  m.stepAngle = 0.01;
  m.stepsRemaining = 2;
  m.moving = true;
  m.stepStartTime = 10;
  EXPECT_THROW(evaluateMotion(m, 9), std::invalid_argument);
  EXPECT_THROW(evaluateMotion(m, 10, Limit::kLeft), std::invalid_argument);
  EXPECT_NO_THROW(evaluateMotion(m, 10, Limit::kRight));
  StepperMotion bad = m;
  bad.stepsRemaining = -1;
  EXPECT_THROW(evaluateMotion(bad, 20), std::invalid_argument);
  bad = m;
  bad.stepDuration = 0;
  EXPECT_THROW(evaluateMotion(bad, 20), std::invalid_argument);
  bad = m;
  bad.thetaStepStart = NAN;
  EXPECT_THROW(evaluateMotion(bad, 20), std::invalid_argument);
  bad = m;
  bad.moving = false;  // at rest with two steps described
  EXPECT_THROW(evaluateMotion(bad, 20), std::invalid_argument);
  bad = m;
  bad.stepsRemaining = 0;
  bad.stepsPending = 3;
  EXPECT_THROW(motionEndTime(bad), std::invalid_argument);
}

TEST(StepperMotion, StopPoints) {
  StepperMotion m;
  m.stepDuration = 100;
  m.stepAngle = -0.5;
  m.thetaStepStart = 2.0;
  m.stepsRemaining = 3;
  m.stepsPending = 2;
  m.moving = true;
  m.stepStartTime = 1000;
  m.stepPosition = 7;
  const StopPoint mid = stopIfCommandedAt(m, 1150);  // inside step 1 -> its end
  EXPECT_EQ(mid.time, 1200u);
  EXPECT_EQ(mid.theta, 1.0);
  EXPECT_EQ(mid.stepPosition, 5);
  const StopPoint edge = stopIfCommandedAt(m, 1200);  // at a boundary -> there
  EXPECT_EQ(edge.time, 1200u);
  const StopPoint pending = stopIfCommandedAt(m, 1350);  // inside the pending command's step 0
  EXPECT_EQ(pending.time, 1400u);
  EXPECT_EQ(pending.theta, 0.5 + 0.5);
  EXPECT_EQ(pending.stepPosition, 5);
  const StopPoint rest = stopIfCommandedAt(m, 5000);
  EXPECT_EQ(rest.time, 5000u);
  EXPECT_EQ(rest.theta, 1.5);
  EXPECT_EQ(rest.stepPosition, 6);
  EXPECT_EQ(motionEndTime(m), 1500u);
}

// ---- time-tagged commands (schedule) ---------------------------------------------------------

// Every description from `from` on evaluates like the profile (both limits, every sample).
void expectDescriptionsMatch(const StepperProfile& prof, uint64_t from, uint64_t until,
                             uint64_t stride) {
  for (uint64_t tw = from; tw < until; tw += 3 * stride + 11) {
    const StepperMotion m = prof.describe(tw);
    EXPECT_EQ(motionEndTime(m), prof.motionEndTime()) << tw;
    for (uint64_t t = tw; t < until; t += stride) {
      ASSERT_TRUE(describesLikeProfile(m, prof, tw, t));
    }
  }
}

// Two profiles agree at every sample of [from, until) (values, counts, descriptions).
void expectSameProfiles(const StepperProfile& a, const StepperProfile& b, uint64_t from,
                        uint64_t until, uint64_t stride) {
  EXPECT_EQ(a.motionEndTime(), b.motionEndTime());
  for (uint64_t t = from; t < until; t += stride) {
    for (Limit lim : {Limit::kRight, Limit::kLeft}) {
      const StepperState x = a.evaluate(t, lim), y = b.evaluate(t, lim);
      ASSERT_EQ(x.theta, y.theta) << t;
      ASSERT_EQ(x.thetaDot, y.thetaDot) << t;
      ASSERT_EQ(x.thetaDDot, y.thetaDDot) << t;
      ASSERT_EQ(x.stepsCommanded, y.stepsCommanded) << t;
      ASSERT_EQ(x.stepCount, y.stepCount) << t;
    }
  }
}

TEST(StepperProfile, TimeTaggedCommandStartsExactlyAtItsTag) {
  const double dtheta = 0.5 * kDeg, theta0 = 10.0 * kDeg;
  const StepperParams p = StepperParams::fromStepTime(dtheta, 0.3);
  const uint64_t dt = p.stepNanos();
  const uint64_t now = 100000000, at = 123456789;  // known on a tick, arriving between ticks
  StepperProfile prof(p, theta0, 0);
  prof.schedule(3, now, at);
  EXPECT_TRUE(prof.waitingAt(now));
  EXPECT_FALSE(prof.waitingAt(at));
  RefSchedule ref(theta0, dtheta, dt);
  ref.command(3, at);
  for (uint64_t t = 0; t < at + 4 * dt; t += dt / 13 + 1)
    expectMatches(prof.evaluate(t), ref.at(t), t);
  for (uint64_t t : {at - 1, at, at + 1, at + dt / 2, at + dt, at + 3 * dt}) {
    expectMatches(prof.evaluate(t), ref.at(t), t);
  }
  EXPECT_EQ(prof.evaluate(at, Limit::kLeft).thetaDDot, 0.0);  // at rest up to the tag
  EXPECT_GT(prof.evaluate(at).thetaDDot, 0.0);
  // The first step's switch: half a step, as the closed form says (Eq. 4a at ts).
  EXPECT_NEAR(prof.evaluate(at + dt / 2).theta, theta0 + dtheta / 2.0, kTolClosedForm);
  EXPECT_EQ(prof.motionEndTime(), at + 3 * dt);
  // Described from the time it became known: no step yet, the command pending from its tag.
  EXPECT_THROW(prof.describe(now - 1), std::invalid_argument);
  const StepperMotion m = prof.describe(now);
  EXPECT_FALSE(m.moving);
  EXPECT_EQ(m.stepsRemaining, 0);
  EXPECT_EQ(m.stepsPending, 3);
  EXPECT_EQ(m.stepsPendingStart, at);
  EXPECT_EQ(m.stepAngle, dtheta);
  EXPECT_EQ(describedSteps(m), 3);
  EXPECT_EQ(describedStep(m, 0).t0, at);
  EXPECT_EQ(stepsMeeting(m, now, at - 1).count(), 0);
  EXPECT_EQ(stepsMeeting(m, now, at).first, 0);
  expectDescriptionsMatch(prof, now, at + 4 * dt, dt / 7 + 3);
}

TEST(StepperProfile, TimeTaggedCommandAfterTheStepsInProgressRestsBetweenTheRuns) {
  const double dtheta = 0.5 * kDeg;
  const StepperParams p = StepperParams::fromStepTime(dtheta, 0.3);
  const uint64_t dt = p.stepNanos();
  StepperProfile prof(p, 0.0, 0);
  prof.command(2, 0);
  const uint64_t now = dt / 2, at = 2 * dt + 12345;  // known mid-step, arriving after a rest
  prof.schedule(-3, now, at);
  RefSchedule ref(0.0, dtheta, dt);
  ref.command(2, 0);
  ref.command(-3, at);
  for (uint64_t t = now; t < at + 4 * dt; t += dt / 11 + 1)
    expectMatches(prof.evaluate(t), ref.at(t), t);
  const StepperMotion m = prof.describe(now);
  EXPECT_EQ(m.stepsRemaining, 2);
  EXPECT_EQ(m.stepsPending, -3);
  EXPECT_EQ(m.stepsPendingStart, at);
  EXPECT_EQ(describedStep(m, 1).tf(), 2 * dt);
  EXPECT_EQ(describedStep(m, 2).t0, at);
  EXPECT_EQ(motionPhaseAt(m, 2 * dt + 1, Limit::kRight).moving, false);  // the rest
  EXPECT_EQ(motionPhaseAt(m, at, Limit::kLeft).theta, 2 * dtheta);
  EXPECT_EQ(stepsMeeting(m, 2 * dt + 1, at - 1).count(), 0);
  const StopPoint rest = stopIfCommandedAt(m, 2 * dt + 7);
  EXPECT_EQ(rest.time, 2 * dt + 7);
  EXPECT_EQ(rest.theta, 2 * dtheta);
  expectDescriptionsMatch(prof, now, at + 4 * dt, dt / 7 + 3);
  // A tag inside a step of the run in progress: that step finishes, the command starts at its end.
  StepperProfile inside(p, 0.0, 0);
  inside.command(4, 0);
  inside.schedule(1, dt / 3, dt + dt / 3);
  RefSchedule refInside(0.0, dtheta, dt);
  refInside.command(4, 0);
  refInside.command(1, dt + dt / 3);
  for (uint64_t t = dt / 3; t < 5 * dt; t += dt / 9 + 1) {
    expectMatches(inside.evaluate(t), refInside.at(t), t);
  }
  EXPECT_EQ(inside.motionEndTime(), 3 * dt);
  expectDescriptionsMatch(inside, dt / 3, 4 * dt, dt / 7 + 3);
}

TEST(StepperProfile, ANewerCommandWithdrawsTheWaitingOneExactly) {
  const StepperParams p = StepperParams::fromStepTime(0.5 * kDeg, 0.3);
  const uint64_t dt = p.stepNanos();
  // A run in progress truncated by the waiting command, then that command withdrawn by a later
  // tagged one: as if only the later one had come.
  StepperProfile prof(p, 0.1, 0), direct(p, 0.1, 0);
  prof.command(10, 0);
  direct.command(10, 0);
  prof.schedule(3, dt / 10, 2 * dt + dt / 2);  // would cut the run after step 2
  prof.schedule(-1, dt + 5, 5 * dt + 17);      // withdraws it: the run's 10 steps again
  direct.schedule(-1, dt + 5, 5 * dt + 17);
  EXPECT_EQ(prof.runs().size(), direct.runs().size());
  EXPECT_EQ(prof.runs().front().steps, direct.runs().front().steps);
  expectSameProfiles(prof, direct, dt + 5, 12 * dt, dt / 9 + 1);
  expectDescriptionsMatch(prof, dt + 5, 12 * dt, dt / 5 + 7);
  // A waiting command replaced by one arriving now (an untagged command withdraws it too).
  StepperProfile a(p, 0.0, 0), b(p, 0.0, 0);
  a.schedule(5, 0, 3 * dt + 1);
  a.command(2, dt);
  b.command(2, dt);
  EXPECT_FALSE(a.waitingAt(dt));
  expectSameProfiles(a, b, dt, 8 * dt, dt / 9 + 1);
  // Once it has arrived it is a command like any other: no withdrawal.
  StepperProfile c(p, 0.0, 0), d(p, 0.0, 0);
  c.schedule(2, 0, dt / 4);
  c.command(0, dt / 4 + dt / 2);  // stops at the end of the step in progress
  d.command(2, dt / 4);
  d.command(0, dt / 4 + dt / 2);
  expectSameProfiles(c, d, dt / 4, 4 * dt, dt / 9 + 1);
  EXPECT_EQ(c.motionEndTime(), dt / 4 + dt);
}

TEST(StepperProfile, ACommandKnownWhenItArrivesIsTheUntaggedOne) {
  const StepperParams p = StepperParams::fromStepTime(0.5 * kDeg, 0.3);
  const uint64_t dt = p.stepNanos();
  StepperProfile a(p, 0.0, 0), b(p, 0.0, 0);
  const std::pair<int, uint64_t> commands[] = {
      {3, 0}, {-2, dt + dt / 3}, {4, 5 * dt}, {0, 6 * dt + 1}};
  for (const auto& [steps, t] : commands) {
    a.schedule(steps, t, t);
    b.command(steps, t);
    EXPECT_FALSE(a.waitingAt(t));
  }
  expectSameProfiles(a, b, 6 * dt + 1, 12 * dt, dt / 9 + 1);
}

TEST(StepperProfile, ScheduleRejectsWhatNoDescriptionHolds) {
  const StepperParams p = StepperParams::fromStepTime(0.5 * kDeg, 0.3);
  const uint64_t dt = p.stepNanos();
  StepperProfile prof(p, 0.0, 0);
  prof.command(3, 0);
  prof.command(2, dt / 2);  // pending from dt, the end of step 0
  // Tagged after that start: three runs (the step in progress, the pending one, then this one).
  const std::string three = thrownMessage([&] { prof.schedule(1, dt / 2 + 1, dt + 1); });
  EXPECT_NE(three.find("three runs"), std::string::npos) << three;
  EXPECT_NE(three.find(std::to_string(dt) + " ns"), std::string::npos) << three;
  EXPECT_EQ(thrownMessage([&] { prof.schedule(1, dt / 2 + 1, dt); }), "no throw");  // at that start
  // The arrival before the time known, and a known time going back.
  const std::string early = thrownMessage([&] { prof.schedule(1, 2 * dt, 2 * dt - 1); });
  EXPECT_NE(early.find("must not precede"), std::string::npos) << early;
  const std::string back = thrownMessage([&] { prof.schedule(1, dt / 2, dt / 2); });
  EXPECT_NE(back.find("in time order"), std::string::npos) << back;
  // The motion would end after 2^64 ns.
  StepperProfile late(p, 0.0, 0);
  EXPECT_THROW(late.schedule(10, 0, UINT64_MAX - dt), std::invalid_argument);
}

// ---- long runs and history --------------------------------------------------------------------

TEST(StepperProfile, MillionStepRunEndsExactly) {
  constexpr int kSteps = 1000000;
  // Exactly representable: 0.25 + 10^6 * 2^-10 = 976.8125.
  {
    const StepperParams p = StepperParams::fromStepTime(std::ldexp(1.0, -10), 0.01);
    StepperProfile prof(p, 0.25, 0);
    prof.command(kSteps, 0);
    EXPECT_EQ(prof.evaluate(prof.motionEndTime()).theta, 976.8125);
    EXPECT_EQ(prof.evaluate(prof.motionEndTime()).stepPosition, kSteps);
  }
  // 0.1 deg steps from 10 deg: within 1e-12 relative of the long double sum, and every step
  // boundary continuous (left = right) with stepPosition counting each step once.
  const double dtheta = 0.1 * kDeg, theta0 = 10.0 * kDeg;
  const StepperParams p = StepperParams::fromStepTime(dtheta, 0.3);
  StepperProfile prof(p, theta0, 0);
  prof.command(-kSteps, 0);
  const uint64_t dt = p.stepNanos();
  for (int k = 1; k <= kSteps; k += 997) {
    const uint64_t t = static_cast<uint64_t>(k) * dt;
    const StepperState l = prof.evaluate(t, Limit::kLeft), r = prof.evaluate(t);
    ASSERT_EQ(l.theta, r.theta) << k;
    ASSERT_EQ(r.stepPosition, -k);
  }
  const double final = prof.evaluate(static_cast<uint64_t>(kSteps) * dt).theta;
  const long double exact = static_cast<long double>(theta0) -
                            static_cast<long double>(kSteps) * static_cast<long double>(dtheta);
  EXPECT_LE(std::fabs(static_cast<long double>(final) - exact), 1e-12L * std::fabs(exact));
  EXPECT_EQ(final, theta0 + static_cast<double>(-kSteps) * dtheta);
}

TEST(StepperProfile, DiscardKeepsWhatLaterEvaluationsNeed) {
  const StepperParams p = StepperParams::fromStepTime(0.01, 1.0);
  StepperProfile prof(p, 0.0, 0);
  StepperProfile full(p, 0.0, 0);
  for (int i = 0; i < 50; ++i) {
    const uint64_t t = static_cast<uint64_t>(i) * 2500000000ULL;
    const int n = (i % 3) - 1;
    prof.command(n, t);
    full.command(n, t);
    prof.discardBefore(t);
    EXPECT_LE(prof.runs().size(), 3u);
    for (uint64_t u = t; u < t + 3 * kSec; u += 250000000) {
      const StepperState a = prof.evaluate(u), b = full.evaluate(u);
      ASSERT_EQ(a.theta, b.theta);
      ASSERT_EQ(a.stepsCommanded, b.stepsCommanded);
      ASSERT_EQ(a.stepCount, b.stepCount);
      const StepperMotion ma = prof.describe(u), mb = full.describe(u);
      ASSERT_EQ(ma.stepStartTime, mb.stepStartTime);
      ASSERT_EQ(ma.thetaStepStart, mb.thetaStepStart);
      ASSERT_EQ(ma.stepsRemaining, mb.stepsRemaining);
    }
  }
  EXPECT_THROW(prof.evaluate(0), std::invalid_argument);
}

}  // namespace
}  // namespace gimbalkit
