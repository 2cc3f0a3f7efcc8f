// Table kinematics (issue 14): the jet, the templated cell interpolation against LookupTable::dcm,
// its exact partials, the time derivatives along random simultaneous motions, node crossings,
// and the equivalence with the step geodesic where ERRATA item 5 says it holds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gimbal_test_util.h"
#include "math/jet2.h"
#include "profiles/gimbal_motion_plan.h"
#include "profiles/gimbal_profile.h"
#include "profiles/table_kinematics.h"

namespace gimbalkit {
namespace {

using test::kDeg;
using test::maxAbs;

constexpr double kTolClosedForm = 1e-12;
constexpr double kTolRoundOff = 1e-13;       // cellDcmAt vs LookupTable::dcm
constexpr double kTolPartialFd = 1e-8;       // partials vs 4th-order differences
constexpr double kTolRateFd = 1e-8;          // omega, omegaPrime vs differences, relative
constexpr double kTolCrossingAngle = 1e-14;  // [rad] angle at a crossing vs the node
constexpr double kTolOneSided = 1e-7;        // one-sided limit vs 1e-9 s beside it
constexpr double kMinJump = 1e-5;            // [rad/s^2] a crossing's jump is this at least
constexpr double kTolEquivalence = 1e-12;    // table vs step geodesic (ERRATA item 5)

std::shared_ptr<const LookupTable> share(const LookupTable& t) {
  return std::make_shared<const LookupTable>(t);
}

// stepsRemaining steps of stepAngle from theta0, starting at t0 [ns], each duration ns.
StepperMotion motion(double theta0, double stepAngle, int64_t steps, uint64_t t0,
                     uint64_t duration) {
  StepperMotion m;
  m.stepStartTime = t0;
  m.stepDuration = duration;
  m.thetaStepStart = theta0;
  m.stepAngle = steps == 0 ? 0.0 : stepAngle;
  m.stepsRemaining = steps;
  m.moving = steps > 0;
  return m;
}

Vec3 skewVee(const Mat3& m) {
  return 0.5 * Vec3(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

TEST(Jet2, ClosedFormPartials) {
  const double x = 0.7, y = -1.3;
  const Jet2 X = Jet2::variable(0, x), Y = Jet2::variable(1, y);
  const double r2 = x * x + y * y, r = std::sqrt(r2);
  struct Case {
    Jet2 f;
    double v, d1, d2, h11, h12, h22;
  };
  const Case cases[] = {
      {X * X * Y * Y * Y, x * x * y * y * y, 2 * x * y * y * y, 3 * x * x * y * y, 2 * y * y * y,
       6 * x * y * y, 6 * x * x * y},
      {sin(X) * cos(Y), std::sin(x) * std::cos(y), std::cos(x) * std::cos(y),
       -std::sin(x) * std::sin(y), -std::sin(x) * std::cos(y), -std::cos(x) * std::sin(y),
       -std::sin(x) * std::cos(y)},
      {atan2(Y, X), std::atan2(y, x), -y / r2, x / r2, 2 * x * y / (r2 * r2),
       (y * y - x * x) / (r2 * r2), -2 * x * y / (r2 * r2)},
      {sqrt(X * X + Y * Y), r, x / r, y / r, y * y / (r2 * r), -x * y / (r2 * r), x * x / (r2 * r)},
      {Jet2(1.0) / (X + 2.0 * Y + 5.0), 1 / (x + 2 * y + 5), -1 / std::pow(x + 2 * y + 5, 2),
       -2 / std::pow(x + 2 * y + 5, 2), 2 / std::pow(x + 2 * y + 5, 3),
       4 / std::pow(x + 2 * y + 5, 3), 8 / std::pow(x + 2 * y + 5, 3)},
  };
  for (const Case& c : cases) {
    EXPECT_NEAR(c.f.v, c.v, kTolClosedForm);
    EXPECT_NEAR(c.f.d[0], c.d1, kTolClosedForm);
    EXPECT_NEAR(c.f.d[1], c.d2, kTolClosedForm);
    EXPECT_NEAR(c.f.h[0], c.h11, kTolClosedForm);
    EXPECT_NEAR(c.f.h[1], c.h12, kTolClosedForm);
    EXPECT_NEAR(c.f.h[2], c.h22, kTolClosedForm);
  }
}

TEST(Jet1, ClosedFormDerivativesAndMixedProducts) {
  const double x = 0.7, y = -1.3;
  const Jet1 X(x, 1.0, 0.0);
  const Jet2 X2 = Jet2::variable(0, x), Y2 = Jet2::variable(1, y);
  Jet1 s, c;
  sinCos(X * X, s, c);
  const Jet1 cases[] = {X * X * X, s, atan2(X, Jet1(2.0) - X * X), sqrt(X * X + 1.0),
                        reciprocal(X + 5.0)};
  const double r = 2.0 - x * x;
  const double expect[][3] = {
      {x * x * x, 3 * x * x, 6 * x},
      {std::sin(x * x), 2 * x * std::cos(x * x), 2 * std::cos(x * x) - 4 * x * x * std::sin(x * x)},
      // atan(x / r) with r = 2 - x^2: d = (r + 2 x^2) / (r^2 + x^2) = (2 + x^2) / (x^4 - 3x^2 + 4)
      {std::atan2(x, r), (2 + x * x) / (x * x * x * x - 3 * x * x + 4),
       (2 * x * (x * x * x * x - 3 * x * x + 4) - (2 + x * x) * (4 * x * x * x - 6 * x)) /
           std::pow(x * x * x * x - 3 * x * x + 4, 2)},
      {std::sqrt(x * x + 1), x / std::sqrt(x * x + 1), std::pow(x * x + 1, -1.5)},
      {1 / (x + 5), -1 / std::pow(x + 5, 2), 2 / std::pow(x + 5, 3)},
  };
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(cases[k].v, expect[k][0], kTolClosedForm) << k;
    EXPECT_NEAR(cases[k].d, expect[k][1], kTolClosedForm) << k;
    EXPECT_NEAR(cases[k].dd, expect[k][2], kTolClosedForm) << k;
  }
  // A Jet2 times a Jet1 is the Jet2 product with the Jet1 as a Jet2.
  const Jet2 f = sin(X2) * Y2 * Y2, g = toJet2(X * X * X);
  const Jet2 mixed = f * (X * X * X), full = f * g;
  EXPECT_EQ(mixed.v, full.v);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(mixed.d[i], full.d[i], 1e-15);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(mixed.h[i], full.h[i], 1e-15);
}

// cellEpJet (the first stage in Jet1) against the generic Jet2 instantiation of cellEp, on
// random cells, their edges, and cells whose rows b and b + 1 turn alike (qD near identity:
// quatPower's series branch).
TEST(TableKinematics, SplitJetEqualsTheGenericJet2Instantiation) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  auto compare = [&](const TableCell& c, double th1, double th2) {
    const Jet2 u1 = (Jet2::variable(0, th1) - Jet2(c.n1lo)) / c.w1;
    const Jet2 u2 = (Jet2::variable(1, th2) - Jet2(c.n2lo)) / c.w2;
    const Quat<Jet2> ref = cellEp<Jet2>(c, u1, u2);
    const Quat<Jet2> fast = cellEpJet(c, th1, th2);
    for (int k = 0; k < 4; ++k) {
      const Jet2 &a = ref[static_cast<std::size_t>(k)], &b = fast[static_cast<std::size_t>(k)];
      worst = std::max({worst, std::abs(a.v - b.v), std::abs(a.d[0] - b.d[0]),
                        std::abs(a.d[1] - b.d[1]), std::abs(a.h[0] - b.h[0]),
                        std::abs(a.h[1] - b.h[1]), std::abs(a.h[2] - b.h[2])});
    }
  };
  for (int k = 0; k < 6; ++k) {
    const LookupTable t = test::randomSmoothTable(300 + k);
    for (int q = 0; q < 50; ++q) {
      const int a = q % static_cast<int>(t.motor1Nodes().size() - 1);
      const int b = (q / 2) % static_cast<int>(t.motor2Nodes().size() - 1);
      const TableCell c = tableCell(t, a, b);
      const double u1 = q % 5 == 0 ? 0.0 : (q % 7 == 0 ? 1.0 : u(rng));
      const double u2 = q % 3 == 0 ? 0.0 : (q % 11 == 0 ? 1.0 : u(rng));
      compare(c, c.n1lo + u1 * c.w1, c.n2lo + u2 * c.w2);
      // The same cell with the second row equal to the first turned slightly: qD ~ identity.
      TableCell near = c;
      near.q01 = c.q00;
      near.k01 = Vec4(std::sqrt(1.0 - 1e-14), 1e-7, 0.0, 0.0);
      near.h1 = c.h0;
      near.e1 = c.e0;
      compare(near, c.n1lo + u1 * c.w1, c.n2lo + u2 * c.w2);
    }
  }
  EXPECT_LE(worst, 1e-13);
}

TEST(TableKinematics, DoubleInstantiationEqualsLookupTableDcm) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int seqs[][2] = {{1, 2}, {2, 1}, {3, 1}, {1, 3}};
  double worst = 0.0;
  for (int k = 0; k < 8; ++k) {
    const LookupTable t = test::randomSmoothTable(100 + k, seqs[k % 4][0], seqs[k % 4][1]);
    const auto& n1 = t.motor1Nodes();
    const auto& n2 = t.motor2Nodes();
    for (int q = 0; q < 200; ++q) {
      const int a = static_cast<int>(u(rng) * (n1.size() - 1)) % static_cast<int>(n1.size() - 1);
      const int b = static_cast<int>(u(rng) * (n2.size() - 1)) % static_cast<int>(n2.size() - 1);
      // Interior points, points on the cell's edges and corners.
      const double u1 = q % 5 == 0 ? 0.0 : (q % 7 == 0 ? 1.0 : u(rng));
      const double u2 = q % 3 == 0 ? 0.0 : (q % 11 == 0 ? 1.0 : u(rng));
      const double th1 = n1[a] + u1 * (n1[a + 1] - n1[a]);
      const double th2 = n2[b] + u2 * (n2[b + 1] - n2[b]);
      const double e = maxAbs(cellDcmAt(tableCell(t, a, b), th1, th2) - t.dcm(th1, th2));
      worst = std::max(worst, e);
    }
  }
  EXPECT_LE(worst, kTolRoundOff);
}

TEST(TableKinematics, PartialsMatchFourthOrderDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.1, 0.9);
  const double h = 1e-3;  // [rad]
  for (int k = 0; k < 6; ++k) {
    const LookupTable t = test::randomSmoothTable(200 + k);
    const TableCell c = tableCell(t, k % 3, (k + 1) % 3);
    const double th1 = c.n1lo + u(rng) * c.w1, th2 = c.n2lo + u(rng) * c.w2;
    const TableAttitudePartials p = cellPartials(c, th1, th2);
    auto C = [&](double a, double b) { return cellDcmAt(c, th1 + a, th2 + b); };
    const Mat3 d1 = (8 * (C(h, 0) - C(-h, 0)) - (C(2 * h, 0) - C(-2 * h, 0))) / (12 * h);
    const Mat3 d2 = (8 * (C(0, h) - C(0, -h)) - (C(0, 2 * h) - C(0, -2 * h))) / (12 * h);
    const Mat3 d11 =
        (-C(2 * h, 0) + 16 * C(h, 0) - 30 * C(0, 0) + 16 * C(-h, 0) - C(-2 * h, 0)) / (12 * h * h);
    const Mat3 d22 =
        (-C(0, 2 * h) + 16 * C(0, h) - 30 * C(0, 0) + 16 * C(0, -h) - C(0, -2 * h)) / (12 * h * h);
    const Mat3 d12 = (C(h, h) - C(h, -h) - C(-h, h) + C(-h, -h)) / (4 * h * h);
    EXPECT_LE(maxAbs(p.dcm_PM - t.dcm(th1, th2)), kTolRoundOff);
    EXPECT_LE(maxAbs(p.d1 - d1), kTolPartialFd);
    EXPECT_LE(maxAbs(p.d2 - d2), kTolPartialFd);
    EXPECT_LE(maxAbs(p.d11 - d11), kTolPartialFd);
    EXPECT_LE(maxAbs(p.d22 - d22), kTolPartialFd);
    // The mixed difference is second order: h^2/6 C_1122 ~ 1e-7 here.
    EXPECT_LE(maxAbs(p.d12 - d12), 1e3 * kTolPartialFd);
    EXPECT_GT(maxAbs(p.d12), 1e3 * kTolPartialFd);  // the mixed partial is there to test
  }
}

// A random simultaneous motion on a random table: step angles that do not divide the cells and
// odd ns step times, so steps straddle nodes and the motors' jumps interleave.
struct RandomCase {
  std::shared_ptr<const LookupTable> table;
  StepperMotion m1, m2;
  uint64_t end{0};
};

RandomCase randomCase(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RandomCase r;
  const int seqs[][2] = {{1, 2}, {2, 1}, {3, 1}, {2, 3}};
  r.table = share(test::randomSmoothTable(300 + seed, seqs[seed % 4][0], seqs[seed % 4][1]));
  const auto& n1 = r.table->motor1Nodes();
  const auto& n2 = r.table->motor2Nodes();
  const auto pick = [&](const std::vector<double>& n, double& theta0, double& angle,
                        int64_t& steps) {
    angle = (0.4 + 2.6 * u(rng)) * kDeg * (u(rng) < 0.5 ? -1.0 : 1.0);
    steps = 3 + static_cast<int64_t>(u(rng) * 6);
    const double span = std::abs(angle) * static_cast<double>(steps);
    const double lo = n.front() + (angle < 0 ? span : 0.0) + 0.1 * kDeg;
    const double hi = n.back() - (angle > 0 ? span : 0.0) - 0.1 * kDeg;
    theta0 = lo + u(rng) * (hi - lo);
  };
  double th1, a1, th2, a2;
  int64_t s1, s2;
  pick(n1, th1, a1, s1);
  pick(n2, th2, a2, s2);
  const uint64_t d1 = 300000001ull + 2 * static_cast<uint64_t>(u(rng) * 4e8);  // odd ns
  const uint64_t d2 = 200000003ull + 2 * static_cast<uint64_t>(u(rng) * 5e8);
  r.m1 = motion(th1, a1, s1, 1000000007ull, d1);
  r.m2 = motion(th2, a2, s2, 1000000007ull + static_cast<uint64_t>(u(rng) * 5e8), d2);
  r.end = std::max(motionEndTime(r.m1), motionEndTime(r.m2));
  return r;
}

TEST(TableKinematics, RatesAreTheExactTimeDerivativesAlongSimultaneousMotions) {
  // 4th-order differences: truncation ~h^4, round-off ~1e-16/h^2 in the second difference.
  const double h = 3e-3;  // [s]
  int crossingsSeen = 0;
  double worstW = 0.0, worstWDot = 0.0;
  for (unsigned seed = 0; seed < 12; ++seed) {
    const RandomCase r = randomCase(seed);
    const GimbalMotionPlan plan(r.table, GimbalKinematics::kTable, r.m1, r.m2, 0, 0, r.end, false);
    for (int motor = 1; motor <= 2; ++motor) {
      for (const PlannedStep& s : plan.steps(motor)) {
        crossingsSeen += static_cast<int>(s.crossings.size());
      }
    }
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(plan.local(1000000007ull), plan.local(r.end));
    int checked = 0;
    while (checked < 40) {
      const double t = u(rng);
      std::vector<double> near;
      plan.breakpoints(t - 3 * h, t + 3 * h, near);
      if (!near.empty()) continue;  // one smooth piece around t
      auto C = [&](double dt) { return plan.at(t + dt, Limit::kRight).rotation.dcm_PM; };
      const GimbalMotionState g = plan.at(t, Limit::kRight);
      const Mat3 c0 = C(0);
      const Mat3 cDot = (8 * (C(h) - C(-h)) - (C(2 * h) - C(-2 * h))) / (12 * h);
      const Mat3 cDDot = (-C(2 * h) + 16 * C(h) - 30 * c0 + 16 * C(-h) - C(-2 * h)) / (12 * h * h);
      const Vec3 w = skewVee(-cDot * c0.transpose());
      const Vec3 wDot = skewVee(-(cDDot + tilde(w) * cDot) * c0.transpose());
      const double scaleW = std::max(g.rotation.omega_PM_P.norm(), 1e-3);
      const double scaleWDot = std::max(g.rotation.omegaPrime_PM_P.norm(), 1e-2);
      worstW = std::max(worstW, (w - g.rotation.omega_PM_P).norm() / scaleW);
      worstWDot = std::max(worstWDot, (wDot - g.rotation.omegaPrime_PM_P).norm() / scaleWDot);
      // The Jacobian columns give omega.
      EXPECT_LE(
          (g.J1_P * g.motors.thetaDot[0] + g.J2_P * g.motors.thetaDot[1] - g.rotation.omega_PM_P)
              .norm(),
          kTolClosedForm * scaleW);
      ++checked;
    }
  }
  EXPECT_LE(worstW, kTolRateFd);
  EXPECT_LE(worstWDot, kTolRateFd);
  EXPECT_GT(crossingsSeen, 20);  // steps straddle nodes
}

TEST(TableKinematics, NodeCrossingsAreExactAndOmegaPrimeJumpsThere) {
  int jumps = 0;
  for (unsigned seed = 0; seed < 12; ++seed) {
    const RandomCase r = randomCase(seed);
    const GimbalMotionPlan plan(r.table, GimbalKinematics::kTable, r.m1, r.m2, 0, 0, r.end, false);
    for (int motor = 1; motor <= 2; ++motor) {
      const std::vector<double>& nodes =
          motor == 1 ? r.table->motor1Nodes() : r.table->motor2Nodes();
      for (const PlannedStep& s : plan.steps(motor)) {
        for (double tc : s.crossings) {
          const GimbalMotionState left = plan.at(tc, Limit::kLeft);
          const GimbalMotionState right = plan.at(tc, Limit::kRight);
          const double theta = left.motors.theta[motor - 1];
          const double node = *std::min_element(
              nodes.begin(), nodes.end(),
              [&](double a, double b) { return std::abs(a - theta) < std::abs(b - theta); });
          EXPECT_NEAR(theta, node, kTolCrossingAngle);
          EXPECT_EQ(theta, right.motors.theta[motor - 1]);
          // The sides are the limits of the pieces that meet there.
          const double d = 1e-9;
          EXPECT_LE((plan.at(tc - d, Limit::kRight).rotation.omegaPrime_PM_P -
                     left.rotation.omegaPrime_PM_P)
                        .norm(),
                    kTolOneSided);
          EXPECT_LE((plan.at(tc + d, Limit::kRight).rotation.omegaPrime_PM_P -
                     right.rotation.omegaPrime_PM_P)
                        .norm(),
                    kTolOneSided);
          if ((left.rotation.omegaPrime_PM_P - right.rotation.omegaPrime_PM_P).norm() > kMinJump) {
            ++jumps;
          }
          // The crossing is a reported breakpoint.
          std::vector<double> b;
          plan.breakpoints(tc - 1e-6, tc + 1e-6, b);
          EXPECT_NE(std::find(b.begin(), b.end(), tc), b.end());
        }
      }
    }
  }
  EXPECT_GT(jumps, 20);
}

TEST(TableKinematics, CrossingInstantsFromTheQuadratic) {
  // 1.5 deg steps over 1 s from 0.7 deg on a 1 deg grid: nodes at 1, 2 deg.
  const std::vector<double> nodes = {0.0, 1 * kDeg, 2 * kDeg, 3 * kDeg};
  const std::vector<NodeCrossing> c =
      stepNodeCrossings(nodes, 0.7 * kDeg, 2.2 * kDeg, 1000000000ull);
  ASSERT_EQ(c.size(), 2u);
  // theta(tau) = 0.7 + 3 tau^2 deg (a = 6 deg/s^2) up to 0.5 s, then 2.2 - 3 (1 - tau)^2.
  EXPECT_EQ(c[0].node, 1);
  EXPECT_NEAR(c[0].tau, std::sqrt(0.3 / 3.0), kTolClosedForm);
  EXPECT_EQ(c[1].node, 2);
  EXPECT_NEAR(c[1].tau, 1.0 - std::sqrt(0.2 / 3.0), kTolClosedForm);
  // Backward: met from the top.
  const std::vector<NodeCrossing> b =
      stepNodeCrossings(nodes, 2.2 * kDeg, 0.7 * kDeg, 1000000000ull);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].node, 2);
  EXPECT_NEAR(b[0].tau, std::sqrt(0.2 / 3.0), kTolClosedForm);
  // A step ending on a node does not cross it.
  EXPECT_TRUE(stepNodeCrossings(nodes, 0.5 * kDeg, 1 * kDeg, 1000000000ull).empty());
}

TEST(TableKinematics, SequentialOnTheGridEqualsTheStepGeodesic) {
  // ERRATA item 5: 0.5 deg steps from nodes of the 2 deg default table; motor 2 also with motor 1
  // off the grid (the second stage is a geodesic in u2).
  const auto table = share(test::defaultTable());
  const uint64_t D = 1000000000ull;
  struct Pair {
    StepperMotion m1, m2;
  };
  const Pair pairs[] = {
      {motion(4 * kDeg, 0.5 * kDeg, 8, 0, D), motion(10 * kDeg, 0.5 * kDeg, 0, 0, D)},
      {motion(6 * kDeg, -0.5 * kDeg, 8, 0, D), motion(10 * kDeg, 0.5 * kDeg, 0, 0, D)},
      {motion(21.3 * kDeg, 0.5 * kDeg, 0, 0, D), motion(10 * kDeg, 0.5 * kDeg, 8, 0, D)},
      {motion(21.3 * kDeg, 0.5 * kDeg, 0, 0, D), motion(14 * kDeg, -0.5 * kDeg, 8, 0, D)},
  };
  double worst = 0.0;
  for (const Pair& p : pairs) {
    for (uint64_t t = 0; t <= 8 * D; t += 37000001ull) {
      const GimbalMotionState a =
          evaluateGimbalMotion(table, GimbalKinematics::kTable, p.m1, p.m2, t);
      const GimbalMotionState b =
          evaluateGimbalMotion(table, GimbalKinematics::kStepGeodesic, p.m1, p.m2, t);
      const GimbalState g = evaluateGimbal(*table, p.m1, p.m2, t);
      worst = std::max({worst, maxAbs(a.rotation.dcm_PM - b.rotation.dcm_PM),
                        (a.rotation.omega_PM_P - b.rotation.omega_PM_P).norm(),
                        (a.rotation.omegaPrime_PM_P - b.rotation.omegaPrime_PM_P).norm(),
                        (b.rotation.omega_PM_P - g.rotation.omega_PM_P).norm(),
                        maxAbs(b.rotation.dcm_PM - g.rotation.dcm_PM)});
      // The moving motor's Jacobian columns agree too.
      const int k = p.m1.stepsRemaining > 0 ? 0 : 1;
      const Vec3 Ja = k == 0 ? a.J1_P : a.J2_P, Jb = k == 0 ? b.J1_P : b.J2_P;
      if (a.motors.thetaDot[k] != 0.0) worst = std::max(worst, (Ja - Jb).norm());
    }
  }
  EXPECT_LE(worst, kTolEquivalence);
}

TEST(TableKinematics, OffTheGridTheModelsDifferByTheDocumentedAmount) {
  // 0.7 deg steps straddle the 2 deg nodes; motor 1 with motor 2 off the grid.
  const auto table = share(test::defaultTable());
  const uint64_t D = 1000000000ull;
  const StepperMotion m1 = motion(3.1 * kDeg, 0.7 * kDeg, 10, 0, D);
  const StepperMotion m2 = motion(21.3 * kDeg, 0.5 * kDeg, 0, 0, D);
  double dAtt = 0.0, dW = 0.0;
  for (uint64_t t = 0; t <= 10 * D; t += 10000001ull) {
    const GimbalMotionState a = evaluateGimbalMotion(table, GimbalKinematics::kTable, m1, m2, t);
    const GimbalMotionState b =
        evaluateGimbalMotion(table, GimbalKinematics::kStepGeodesic, m1, m2, t);
    dAtt = std::max(dAtt, maxAbs(a.rotation.dcm_PM - b.rotation.dcm_PM));
    dW = std::max(dW, (a.rotation.omega_PM_P - b.rotation.omega_PM_P).norm());
  }
  // docs/gimbal.md, "Table kinematics": measured 2.5e-5 (attitude) and 1.75e-4 rad/s.
  EXPECT_GT(dAtt, 1e-6);
  EXPECT_LT(dAtt, 1e-4);
  EXPECT_GT(dW, 1e-5);
  EXPECT_LT(dW, 1e-3);
  std::printf("table vs step geodesic, 0.7 deg steps: max |dC| = %.2e, max |dw| = %.2e rad/s\n",
              dAtt, dW);
}

TEST(TableKinematics, RestAfterTheLastStepOnAnInteriorNode) {
  // 16 steps of 0.5 deg end at 8 deg, a node of the default table: at rest there the motor sits
  // in the cell to the right of the one its last step crossed.
  const auto table = share(test::defaultTable());
  const uint64_t D = 1000000000ull;
  const StepperMotion m1 = motion(0.0, 0.5 * kDeg, 16, 0, D);
  const StepperMotion m2 = motion(0.0, 0.5 * kDeg, 16, 0, D);
  const GimbalMotionPlan plan(table, GimbalKinematics::kTable, m1, m2, 15 * D, 15 * D, 17 * D,
                              false);
  for (double t : {0.5, 1.0, 1.5}) {
    const GimbalMotionState g = plan.at(t, Limit::kRight);
    EXPECT_LE(maxAbs(g.rotation.dcm_PM - table->dcm(g.motors.theta[0], g.motors.theta[1])),
              kTolRoundOff);
  }
  EXPECT_EQ(plan.at(1.5, Limit::kRight).motors.theta[0], 16 * 0.5 * kDeg);
}

TEST(TableKinematics, TheStepGeodesicRejectsOverlapAndNamesTheTableModel) {
  const auto table = share(test::defaultTable());
  const StepperMotion m1 = motion(0.0, 0.5 * kDeg, 4, 0, 1000000000ull);
  const StepperMotion m2 = motion(0.0, 0.5 * kDeg, 4, 500000000ull, 1000000000ull);
  try {
    GimbalMotionPlan(table, GimbalKinematics::kStepGeodesic, m1, m2, 0, 0, 10, false);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kTable"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(GimbalMotionPlan(table, GimbalKinematics::kTable, m1, m2, 0, 0, 10, false));
  EXPECT_THROW(GimbalMotionPlan(nullptr, GimbalKinematics::kTable, m1, m2, 0, 0, 10, false),
               std::invalid_argument);
}

TEST(TableKinematics, LimitsAlongTheSimultaneousPath) {
  const LookupTable& table = test::defaultTable();
  const uint64_t D = 1000000000ull;
  const StepperMotion m1 = motion(0.0, 0.5 * kDeg, 256, 0, D);
  const StepperMotion m2 = motion(0.0, 0.5 * kDeg, 256, 0, D);
  TipTiltLimits paper;
  paper.tipMin = -25 * kDeg;
  paper.tipMax = 25 * kDeg;
  paper.tiltMin = -30 * kDeg;
  paper.tiltMax = 30 * kDeg;
  EXPECT_FALSE(findTableLimitViolation(table, m1, m2, paper));
  // The sequential path reaches tilt 29.9 deg; the simultaneous one stays near tilt 0.
  TipTiltLimits tight = paper;
  tight.tiltMax = 5 * kDeg;
  tight.tiltMin = -5 * kDeg;
  EXPECT_FALSE(findTableLimitViolation(table, m1, m2, tight));
  StepperMotion m2Late = m2;
  m2Late.stepStartTime = 256 * D;
  const auto v = findTableLimitViolation(table, m1, m2Late, tight);
  ASSERT_TRUE(v);
  EXPECT_NE(v->find("leaves the limits"), std::string::npos) << *v;
}

TEST(TableKinematics, FingerprintSeesTheValues) {
  const LookupTable a = test::randomSmoothTable(1), b = test::randomSmoothTable(2);
  EXPECT_EQ(tableFingerprint(a), tableFingerprint(test::randomSmoothTable(1)));
  EXPECT_NE(tableFingerprint(a), tableFingerprint(b));
}

}  // namespace
}  // namespace gimbalkit
