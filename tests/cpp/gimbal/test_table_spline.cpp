// The cubic interpolation of the lookup table (issue 22): the 1D spline and smoother operators,
// the bicubic cells (exact on bicubic tables, nodes bit for bit), the attitude's exact partials,
// convergence at the spline's order against an analytic mechanism, C2 continuity across node
// lines, the smoothing spline's residual, the boundary, the inverse lookup, the errors, and that
// the slerp default is unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "gimbal_test_util.h"
#include "math/attitude_kernels.h"
#include "math/cubic_spline.h"
#include "profiles/gimbal_motion_plan.h"
#include "profiles/gimbal_profile.h"
#include "profiles/table_kinematics.h"
#include "profiles/table_spline.h"

namespace gimbalkit {
namespace {

using test::kDeg;

constexpr double kTolClosedForm = 1e-12;  // exact reproduction, relative to the values' scale
constexpr double kTolFd = 1e-7;           // partials vs central differences, relative
constexpr double kTolC2 = 1e-12;          // left/right limits at a node line, relative
constexpr double kTolResidual = 1e-5;     // smoothing RSS vs its target, relative (conditioning)
constexpr double kTolInverse = 1e-11;     // [rad] inverse lookup (kInverseTol)
constexpr double kMinOrderValue = 12.0;   // error ratio on halving h: O(h^4) gives 16
constexpr double kMinOrderRate = 6.0;     // O(h^3) gives 8
constexpr double kMinOrderAccel = 3.0;    // O(h^2) gives 4
//! tableFingerprint of the default table as the slerp code always gave it (gimbalkit 0.1.0).
constexpr uint64_t kDefaultTableFingerprint = 6624798536579308920ull;

std::vector<double> nonUniformGrid(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0.5, 2.0);
  std::vector<double> x{-0.3};
  for (int k = 1; k < n; ++k) x.push_back(x.back() + 0.2 * u(rng));
  return x;
}

// ---- the 1D operators -------------------------------------------------------------------------

TEST(CubicSpline, SlopesReproduceCubicsLinesAndParabolasExactly) {
  std::mt19937 rng(5);
  auto cubic = [](double x) { return 0.3 - 1.2 * x + 0.7 * x * x - 0.4 * x * x * x; };
  auto dCubic = [](double x) { return -1.2 + 1.4 * x - 1.2 * x * x; };
  for (int n : {4, 5, 9, 17}) {
    const std::vector<double> x = nonUniformGrid(rng, n);
    std::vector<double> y(static_cast<std::size_t>(n)), m(y.size());
    for (std::size_t k = 0; k < y.size(); ++k) y[k] = cubic(x[k]);
    SplineSlopes(x).apply(y.data(), 1, m.data(), 1);
    for (std::size_t k = 0; k < y.size(); ++k) EXPECT_NEAR(m[k], dCubic(x[k]), kTolClosedForm);
  }
  const std::vector<double> x3 = {0.1, 0.4, 1.3};  // n = 3: the parabola
  const double y3[3] = {0.1 * 0.1, 0.4 * 0.4, 1.3 * 1.3};
  double m3[3];
  SplineSlopes(x3).apply(y3, 1, m3, 1);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(m3[k], 2.0 * x3[static_cast<std::size_t>(k)], 1e-14);
  const std::vector<double> x2 = {0.0, 2.0};  // n = 2: the line
  const double y2[2] = {1.0, 2.0};
  double m2[2];
  SplineSlopes(x2).apply(y2, 1, m2, 1);
  EXPECT_EQ(m2[0], 0.5);
  EXPECT_EQ(m2[1], 0.5);
}

TEST(CubicSpline, BadGridsThrow) {
  EXPECT_THROW(SplineSlopes({1.0}), std::invalid_argument);
  EXPECT_THROW(SplineSlopes({0.0, 1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(DifferenceSmoother({0.0, 1.0, 2.0, 3.0}, 4, -1.0), std::invalid_argument);
  EXPECT_THROW(DifferenceSmoother({0.0, 1.0, 2.0, 3.0}, 4, std::nan("")), std::invalid_argument);
  EXPECT_THROW(DifferenceSmoother({0.0, 1.0, 2.0, 3.0}, 0, 1.0), std::invalid_argument);
}

TEST(CubicSpline, SmootherKeepsLowPolynomialsAndShrinksNoise) {
  std::mt19937 rng(9);
  const std::vector<double> x = nonUniformGrid(rng, 40);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> e(x.size()), z(x.size());
  for (double& v : e) v = noise(rng);
  for (int order : {3, 4}) {
    // Degree order - 1 passes unchanged, degree order does not.
    std::vector<double> q(x.size()), r(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      q[k] = 2.0 - 3.0 * x[k] + 0.8 * x[k] * x[k] + (order == 4 ? 0.5 * std::pow(x[k], 3) : 0.0);
      r[k] = std::pow(x[k], order);
    }
    const DifferenceSmoother s(x, order, 1e3);
    s.apply(q.data(), 1, z.data(), 1);
    for (std::size_t k = 0; k < x.size(); ++k) {
      EXPECT_NEAR(z[k], q[k], kTolClosedForm * (1.0 + std::abs(q[k])));
    }
    s.apply(r.data(), 1, z.data(), 1);
    double moved = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) moved = std::max(moved, std::abs(z[k] - r[k]));
    EXPECT_GT(moved, 1e-6);
    s.apply(e.data(), 1, z.data(), 1);
    double before = 0.0, after = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      before += e[k] * e[k];
      after += z[k] * z[k];
    }
    EXPECT_LT(after, 0.5 * before);
  }
  // mu = 0, and no more nodes than the order: the identity.
  DifferenceSmoother(x, 4, 0.0).apply(e.data(), 1, z.data(), 1);
  for (std::size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(z[k], e[k], 1e-15);
  const std::vector<double> x4 = {0.0, 1.0, 2.0, 3.0};
  double y4[4] = {1.0, -2.0, 5.0, 0.5}, z4[4];
  DifferenceSmoother(x4, 4, 1e6).apply(y4, 1, z4, 1);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(z4[k], y4[k]);
}

// ---- an analytic mechanism and its tables -----------------------------------------------------

// tip, tilt [rad] of a smooth mechanism of the motor angles [rad] (any scalar: Jet2 for exact
// partials).
template <typename T>
void mechanism(const T& th1, const T& th2, T& tip, T& tilt) {
  using std::cos;
  using std::sin;
  tip = 0.4 * sin(1.3 * th1 + 0.2) + 0.25 * (th2 * th2) - 0.1 * (th1 * th2) + 0.05;
  tilt = 0.35 * (sin(0.9 * th2 - 0.3) * cos(0.7 * th1)) + 0.15 * th1;
}

constexpr double kMechanismRange_deg = 68.0;

// The mechanism sampled on an n x n uniform grid over [0, kMechanismRange_deg]^2 (degrees in,
// as a file), optionally with N(0, noise_deg) added.
LookupTable mechanismTable(int n, int i = 1, int j = 2, double noise_deg = 0.0, unsigned seed = 1,
                           double range_deg = kMechanismRange_deg) {
  std::vector<double> g(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) g[static_cast<std::size_t>(k)] = range_deg * k / (n - 1);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_deg > 0.0 ? noise_deg : 1.0);
  Eigen::MatrixXd tip(n, n), tilt(n, n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      double p = 0.0, q = 0.0;
      mechanism(g[static_cast<std::size_t>(a)] * kDeg, g[static_cast<std::size_t>(b)] * kDeg, p, q);
      tip(a, b) = p / kDeg + (noise_deg > 0.0 ? noise(rng) : 0.0);
      tilt(a, b) = q / kDeg + (noise_deg > 0.0 ? noise(rng) : 0.0);
    }
  }
  LookupTableOptions o;
  o.eulerI = i;
  o.eulerJ = j;
  return LookupTable::fromGrid(g, g, tip, tilt, o);
}

MotorPairKinematics motors(double th1, double th2, double w1, double w2, double a1, double a2) {
  MotorPairKinematics m;
  m.theta[0] = th1;
  m.theta[1] = th2;
  m.thetaDot[0] = w1;
  m.thetaDot[1] = w2;
  m.thetaDDot[0] = a1;
  m.thetaDDot[1] = a2;
  return m;
}

// The mechanism's exact attitude, omega and omegaPrime.
GimbalMotionState exactMotion(const MotorPairKinematics& m, int i = 1, int j = 2) {
  Jet2 tip, tilt;
  mechanism(Jet2::variable(0, m.theta[0]), Jet2::variable(1, m.theta[1]), tip, tilt);
  const Quat<Jet2> q = euler2Ep(i, j, tip, tilt);
  TableEpPartials p;
  for (int k = 0; k < 4; ++k) {
    const Jet2& e = q[static_cast<std::size_t>(k)];
    p.beta(k) = e.v;
    p.b1(k) = e.d[0];
    p.b2(k) = e.d[1];
    p.b11(k) = e.h[0];
    p.b12(k) = e.h[1];
    p.b22(k) = e.h[2];
  }
  return tableMotion(p, m);
}

int containing(const std::vector<double>& nodes, double theta) {
  const int k =
      static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), theta) - nodes.begin()) - 1;
  return std::clamp(k, 0, static_cast<int>(nodes.size()) - 2);
}

GimbalMotionState splineMotion(const LookupTable& t, const MotorPairKinematics& m) {
  const SplineCell c = t.spline()->cell(containing(t.motor1Nodes(), m.theta[0]),
                                        containing(t.motor2Nodes(), m.theta[1]));
  return tableMotion(splineEpPartials(c, t.eulerI(), t.eulerJ(), m.theta[0], m.theta[1]), m);
}

double angleBetween(const Mat3& a, const Mat3& b) {
  return dcmToPrv(Mat3(a * b.transpose())).norm();
}

// ---- cells --------------------------------------------------------------------------------------

TEST(TableSpline, Euler2EpIsTheEpOfTheTwoAxisDcm) {
  for (int i = 1; i <= 3; ++i) {
    for (int j = 1; j <= 3; ++j) {
      if (i == j) continue;
      for (double a : {0.0, 0.3, -2.9, 3.1}) {
        for (double b : {0.0, -0.7, 1.5, 3.0}) {
          const Quat<double> q = euler2Ep(i, j, a, b);
          const Mat3 got = kernels::unitEpToDcm(Vec4(q[0], q[1], q[2], q[3]));
          EXPECT_LE(test::maxAbs(got - euler2ToDcm(i, j, a, b)), kTolClosedForm)
              << i << "-" << j << " a " << a << " b " << b;
        }
      }
    }
  }
}

TEST(TableSpline, ReproducesBicubicTablesAndTheirPartialsExactly) {
  std::mt19937 rng(17);
  const std::vector<double> n1 = nonUniformGrid(rng, 7), n2 = nonUniformGrid(rng, 5);
  auto f = [](double x, double y, int k) {
    return k == 0 ? 0.2 + 0.3 * x - 0.5 * y * y + 0.4 * x * x * x * y - 0.1 * y * y * y
                  : -0.1 + 0.2 * x * y * y * y + 0.3 * x * x - 0.2 * y;
  };
  Eigen::MatrixXd tip(7, 5), tilt(7, 5);
  for (int a = 0; a < 7; ++a) {
    for (int b = 0; b < 5; ++b) {
      tip(a, b) = f(n1[static_cast<std::size_t>(a)], n2[static_cast<std::size_t>(b)], 0);
      tilt(a, b) = f(n1[static_cast<std::size_t>(a)], n2[static_cast<std::size_t>(b)], 1);
    }
  }
  const TableSpline s(n1, n2, tip, tilt, 0.0, "test");
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const double x = n1.front() + u(rng) * (n1.back() - n1.front());
    const double y = n2.front() + u(rng) * (n2.back() - n2.front());
    const SplineCell c = s.cell(containing(n1, x), containing(n2, y));
    const Vec2 v = splineCellAngles(c, x, y);
    Jet2 jt, jl;
    splineCellAngleJets(c, x, y, jt, jl);
    EXPECT_NEAR(v(0), f(x, y, 0), kTolClosedForm);
    EXPECT_NEAR(v(1), f(x, y, 1), kTolClosedForm);
    EXPECT_NEAR(jt.v, v(0), kTolClosedForm);
    // tip_1 = 0.3 + 1.2 x^2 y, tip_22 = -1 - 0.6 y; tilt_12 = 0.6 y^2
    EXPECT_NEAR(jt.d[0], 0.3 + 1.2 * x * x * y, kTolClosedForm);
    EXPECT_NEAR(jt.h[2], -1.0 - 0.6 * y, kTolClosedForm);
    EXPECT_NEAR(jl.h[1], 0.6 * y * y, kTolClosedForm);
  }
}

TEST(TableSpline, NodesKeepTheFilesValuesBitForBit) {
  const LookupTable slerp = test::randomSmoothTable(3);
  const LookupTable cubic = slerp.withInterpolation(TableInterpolation::kCubic);
  EXPECT_EQ(cubic.interpolation(), TableInterpolation::kCubic);
  EXPECT_EQ(slerp.interpolation(), TableInterpolation::kSlerp);
  const auto& n1 = cubic.motor1Nodes();
  const auto& n2 = cubic.motor2Nodes();
  for (std::size_t a = 0; a < n1.size(); ++a) {
    for (std::size_t b = 0; b < n2.size(); ++b) {
      const Vec2 tt = cubic.tipTilt(n1[a], n2[b]);
      EXPECT_EQ(tt(0), slerp.tipGrid()(a, b));
      EXPECT_EQ(tt(1), slerp.tiltGrid()(a, b));
      EXPECT_LE(test::maxAbs(cubic.dcm(n1[a], n2[b]) - slerp.nodeDcm(int(a), int(b))),
                kTolClosedForm);
    }
  }
  // Between nodes: the attitude is the two-axis DCM of the splined angles.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const double th1 = n1.front() + u(rng) * (n1.back() - n1.front());
    const double th2 = n2.front() + u(rng) * (n2.back() - n2.front());
    const Vec2 tt = cubic.tipTilt(th1, th2);
    EXPECT_LE(test::maxAbs(cubic.dcm(th1, th2) - euler2ToDcm(1, 2, tt(0), tt(1))), kTolClosedForm);
    EXPECT_LE((dcmToEuler2(1, 2, cubic.dcm(th1, th2)) - tt).cwiseAbs().maxCoeff(), kTolClosedForm);
  }
}

TEST(TableSpline, SlerpDefaultIsUnchanged) {
  const LookupTable& t = test::defaultTable();
  EXPECT_EQ(t.interpolation(), TableInterpolation::kSlerp);
  EXPECT_EQ(t.spline(), nullptr);
  EXPECT_EQ(t.smoothingSigma(), 0.0);
  EXPECT_EQ(tableFingerprint(t), kDefaultTableFingerprint);
  const LookupTable back =
      t.withInterpolation(TableInterpolation::kCubic).withInterpolation(TableInterpolation::kSlerp);
  EXPECT_EQ(tableFingerprint(back), kDefaultTableFingerprint);
  EXPECT_EQ(back.maxRateGain(), t.maxRateGain());
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 128.0 * kDeg);
  for (int k = 0; k < 200; ++k) {
    const double th1 = u(rng), th2 = u(rng);
    EXPECT_EQ(back.dcm(th1, th2), t.dcm(th1, th2));
    EXPECT_EQ(back.tipTilt(th1, th2), t.tipTilt(th1, th2));
  }
  EXPECT_EQ(back.reachableBoundary(), t.reachableBoundary());
}

TEST(TableSpline, FingerprintNamesTheInterpolationAndSigma) {
  const LookupTable& t = test::defaultTable();
  const uint64_t slerp = tableFingerprint(t);
  const uint64_t cubic = tableFingerprint(t.withInterpolation(TableInterpolation::kCubic));
  const uint64_t smooth =
      tableFingerprint(t.withInterpolation(TableInterpolation::kCubic, 0.01 * kDeg));
  const uint64_t smooth2 =
      tableFingerprint(t.withInterpolation(TableInterpolation::kCubic, 0.02 * kDeg));
  EXPECT_NE(slerp, cubic);
  EXPECT_NE(cubic, smooth);
  EXPECT_NE(smooth, smooth2);
}

// ---- exact partials, continuity, convergence ----------------------------------------------------

TEST(TableSpline, PartialsAreExactAgainstCentralDifferences) {
  for (const auto& [i, j] : {std::pair<int, int>{1, 2}, {2, 1}, {3, 1}, {2, 3}}) {
    const LookupTable t =
        test::randomSmoothTable(11, i, j).withInterpolation(TableInterpolation::kCubic);
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(0.05, 0.95);
    const double eps = 1e-5;
    for (int k = 0; k < 40; ++k) {
      const int a = int(rng() % (t.motor1Nodes().size() - 1));
      const int b = int(rng() % (t.motor2Nodes().size() - 1));
      const SplineCell c = t.spline()->cell(a, b);
      const double x = c.n1lo + u(rng) * c.w1, y = c.n2lo + u(rng) * c.w2;
      const TableEpPartials p = splineEpPartials(c, i, j, x, y);
      auto at = [&](double dx, double dy) { return splineEpPartials(c, i, j, x + dx, y + dy); };
      const TableEpPartials px = at(eps, 0), mx = at(-eps, 0), py = at(0, eps), my = at(0, -eps);
      const double scale = 1.0 + p.b11.norm() + p.b22.norm() + p.b1.norm() + p.b2.norm();
      EXPECT_LE((p.b1 - (px.beta - mx.beta) / (2 * eps)).norm(), kTolFd * scale);
      EXPECT_LE((p.b2 - (py.beta - my.beta) / (2 * eps)).norm(), kTolFd * scale);
      EXPECT_LE((p.b11 - (px.b1 - mx.b1) / (2 * eps)).norm(), kTolFd * scale);
      EXPECT_LE((p.b12 - (py.b1 - my.b1) / (2 * eps)).norm(), kTolFd * scale);
      EXPECT_LE((p.b22 - (py.b2 - my.b2) / (2 * eps)).norm(), kTolFd * scale);
    }
  }
}

TEST(TableSpline, RatesAreTheTimeDerivativesOfTheAttitude) {
  // omega and omegaPrime of tableMotion on the spline's partials vs 4th-order central
  // differences of the table's own attitude along theta(t) = theta0 + w t + a t^2 / 2.
  const LookupTable t =
      test::randomSmoothTable(12, 3, 1).withInterpolation(TableInterpolation::kCubic);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.1, 0.9), r(-1.0, 1.0);
  const double h = 1e-3;
  for (int k = 0; k < 30; ++k) {
    const int a = int(rng() % (t.motor1Nodes().size() - 1));
    const int b = int(rng() % (t.motor2Nodes().size() - 1));
    const SplineCell c = t.spline()->cell(a, b);
    const MotorPairKinematics m =
        motors(c.n1lo + u(rng) * c.w1, c.n2lo + u(rng) * c.w2, r(rng), r(rng), r(rng), r(rng));
    auto C = [&](double s) {
      const double x = m.theta[0] + m.thetaDot[0] * s + 0.5 * m.thetaDDot[0] * s * s;
      const double y = m.theta[1] + m.thetaDot[1] * s + 0.5 * m.thetaDDot[1] * s * s;
      const Vec2 v = splineCellAngles(c, x, y);
      return euler2ToDcm(3, 1, v(0), v(1));
    };
    const Mat3 c0 = C(0.0);
    const Mat3 d1 = (8.0 * (C(h) - C(-h)) - (C(2 * h) - C(-2 * h))) / (12.0 * h);
    const Mat3 d2 = (16.0 * (C(h) + C(-h)) - (C(2 * h) + C(-2 * h)) - 30.0 * c0) / (12.0 * h * h);
    const Vec3 omega = vee(Mat3(-d1 * c0.transpose()));
    const Vec3 omegaPrime = vee(Mat3(-(d2 + tilde(omega) * d1) * c0.transpose()));
    const GimbalMotionState s = splineMotion(t, m);
    EXPECT_LE(test::maxAbs(s.rotation.dcm_PM - c0), kTolClosedForm);
    EXPECT_LE((s.rotation.omega_PM_P - omega).norm(), kTolFd * (1.0 + omega.norm()));
    EXPECT_LE((s.rotation.omegaPrime_PM_P - omegaPrime).norm(),
              1e2 * kTolFd * (1.0 + omegaPrime.norm()));  // the second difference's round-off
    EXPECT_LE((s.J1_P * m.thetaDot[0] + s.J2_P * m.thetaDot[1] - s.rotation.omega_PM_P).norm(),
              kTolClosedForm);
  }
}

TEST(TableSpline, SecondDerivativesAreContinuousAcrossNodeLinesAndTheThirdJumps) {
  const LookupTable t =
      test::randomSmoothTable(13, 2, 1).withInterpolation(TableInterpolation::kCubic);
  const auto& n1 = t.motor1Nodes();
  const auto& n2 = t.motor2Nodes();
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(0.1, 0.9), r(-1.0, 1.0);
  double maxThirdJump = 0.0;
  for (int motor = 0; motor < 2; ++motor) {
    const auto& nodes = motor == 0 ? n1 : n2;
    const auto& other = motor == 0 ? n2 : n1;
    for (std::size_t node = 1; node + 1 < nodes.size(); ++node) {
      const int o = int(rng() % (other.size() - 1));
      const double along =
          other[std::size_t(o)] + u(rng) * (other[std::size_t(o) + 1] - other[std::size_t(o)]);
      const MotorPairKinematics m =
          motor == 0 ? motors(nodes[node], along, r(rng), r(rng), r(rng), r(rng))
                     : motors(along, nodes[node], r(rng), r(rng), r(rng), r(rng));
      const SplineCell left =
          motor == 0 ? t.spline()->cell(int(node) - 1, o) : t.spline()->cell(o, int(node) - 1);
      const SplineCell right =
          motor == 0 ? t.spline()->cell(int(node), o) : t.spline()->cell(o, int(node));
      const GimbalMotionState l =
          tableMotion(splineEpPartials(left, 2, 1, m.theta[0], m.theta[1]), m);
      const GimbalMotionState rr =
          tableMotion(splineEpPartials(right, 2, 1, m.theta[0], m.theta[1]), m);
      const double scale = 1.0 + rr.rotation.omegaPrime_PM_P.norm();
      EXPECT_LE(test::maxAbs(l.rotation.dcm_PM - rr.rotation.dcm_PM), kTolC2);
      EXPECT_LE((l.rotation.omega_PM_P - rr.rotation.omega_PM_P).norm(), kTolC2 * scale);
      EXPECT_LE((l.rotation.omegaPrime_PM_P - rr.rotation.omegaPrime_PM_P).norm(), kTolC2 * scale);
      EXPECT_LE((l.J1_P - rr.J1_P).norm() + (l.J2_P - rr.J2_P).norm(), kTolC2 * scale);
      // The third partial along the crossing motor: each side's x^3 (or y^3) coefficients.
      const double d = along - (motor == 0 ? left.n2lo : left.n1lo);
      const Eigen::Vector4d pw(1.0, d, d * d, d * d * d);
      for (int k = 0; k < 2; ++k) {
        const Eigen::Vector4d cl = motor == 0 ? Eigen::Vector4d(left.c[k].row(3).transpose())
                                              : Eigen::Vector4d(left.c[k].col(3));
        const Eigen::Vector4d cr = motor == 0 ? Eigen::Vector4d(right.c[k].row(3).transpose())
                                              : Eigen::Vector4d(right.c[k].col(3));
        maxThirdJump = std::max(maxThirdJump, std::abs(6.0 * (cr - cl).dot(pw)));
      }
    }
  }
  EXPECT_GT(maxThirdJump, 1e-3);  // node lines remain the integrator's breakpoints
}

struct SplineErrors {
  double attitude{0.0}, omega{0.0}, omegaPrime{0.0};
};

SplineErrors mechanismErrors(const LookupTable& t, int samples, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, t.motor1Nodes().back()), r(-1.0, 1.0);
  SplineErrors e;
  for (int k = 0; k < samples; ++k) {
    const MotorPairKinematics m = motors(u(rng), u(rng), r(rng), r(rng), r(rng), r(rng));
    const GimbalMotionState x = exactMotion(m, t.eulerI(), t.eulerJ());
    const GimbalMotionState s = splineMotion(t, m);
    e.attitude = std::max(e.attitude, angleBetween(s.rotation.dcm_PM, x.rotation.dcm_PM));
    e.omega = std::max(e.omega, (s.rotation.omega_PM_P - x.rotation.omega_PM_P).norm());
    e.omegaPrime =
        std::max(e.omegaPrime, (s.rotation.omegaPrime_PM_P - x.rotation.omegaPrime_PM_P).norm());
  }
  return e;
}

TEST(TableSpline, ConvergesAtTheSplinesOrderAgainstAnAnalyticMechanism) {
  SplineErrors prev;
  for (int n : {9, 17, 33, 65}) {
    const LookupTable t = mechanismTable(n).withInterpolation(TableInterpolation::kCubic);
    const SplineErrors e = mechanismErrors(t, 2000, 31);
    std::printf(
        "cubic, %2d x %2d nodes (h = %.3g deg): attitude %.2e rad, omega %.2e rad/s, "
        "omegaPrime %.2e rad/s^2\n",
        n, n, kMechanismRange_deg / (n - 1), e.attitude, e.omega, e.omegaPrime);
    if (n > 9) {
      std::printf("   ratios on halving h: %.1f %.1f %.1f\n", prev.attitude / e.attitude,
                  prev.omega / e.omega, prev.omegaPrime / e.omegaPrime);
      EXPECT_GE(prev.attitude / e.attitude, kMinOrderValue);
      EXPECT_GE(prev.omega / e.omega, kMinOrderRate);
      EXPECT_GE(prev.omegaPrime / e.omegaPrime, kMinOrderAccel);
    }
    prev = e;
  }
}

// ---- smoothing ------------------------------------------------------------------------------

TEST(TableSpline, SmoothingHitsItsResidualTargetAndFiltersTheNoise) {
  // Over 160 deg the mechanism is far from a cubic along each motor: the target is reached.
  const double sigma_deg = 0.05;
  const LookupTable noisy = mechanismTable(33, 1, 2, sigma_deg, 77, 160.0);
  const LookupTable smooth = noisy.withInterpolation(TableInterpolation::kCubic, sigma_deg * kDeg);
  const TableSpline& s = *smooth.spline();
  const double n = 33.0 * 33.0;
  EXPECT_EQ(smooth.smoothingSigma(), sigma_deg * kDeg);
  EXPECT_NEAR(s.residualTarget(), n * std::pow(sigma_deg * kDeg, 2), 1e-20);
  for (int k = 0; k < 2; ++k) {  // each angle's residual is N sigma^2
    EXPECT_NEAR(s.residual(k), s.residualTarget(), kTolResidual * s.residualTarget());
    EXPECT_GT(s.mu(k), 0.0);
  }
  const SplineErrors interp =
      mechanismErrors(noisy.withInterpolation(TableInterpolation::kCubic), 2000, 5);
  const SplineErrors smoothed = mechanismErrors(smooth, 2000, 5);
  std::printf(
      "noise %.2g deg, 33 x 33 over 160 deg: interpolating omega error %.2e, smoothing %.2e (mu "
      "%.3g)\n",
      sigma_deg, interp.omega, smoothed.omega, s.mu(0));
  EXPECT_LT(smoothed.omega, 0.5 * interp.omega);
  EXPECT_LT(smoothed.attitude, interp.attitude);
}

TEST(TableSpline, BadSigmaAndSlerpWithSigmaThrow) {
  const LookupTable& t = test::defaultTable();
  for (double bad : {-1e-3, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      (void)t.withInterpolation(TableInterpolation::kCubic, bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("sigma_rad = "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(">= 0"), std::string::npos) << e.what();
    }
  }
  try {
    (void)t.withInterpolation(TableInterpolation::kSlerp, 0.01);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("only to the cubic"), std::string::npos) << e.what();
  }
  // Beyond the data's scatter about their smoothest fit (a sigma in the wrong unit): that fit,
  // and one warning, which a new interpolation of the result replaces.
  const LookupTable flat = t.withInterpolation(TableInterpolation::kCubic, 30.0 * kDeg);
  ASSERT_EQ(flat.warnings().size(), t.warnings().size() + 1);
  EXPECT_NE(flat.warnings().back().find("smoothest fit"), std::string::npos);
  EXPECT_EQ(flat.spline()->mu(0), std::numeric_limits<double>::infinity());
  EXPECT_LT(flat.spline()->residual(0), flat.spline()->residualTarget());
  EXPECT_EQ(flat.withInterpolation(TableInterpolation::kCubic).warnings(), t.warnings());
  EXPECT_THROW((void)t.withInterpolation(static_cast<TableInterpolation>(7)),
               std::invalid_argument);
}

TEST(TableSpline, AnAngleWindingAroundACellCannotBeUnwrapped) {
  Eigen::MatrixXd tip(2, 2), tilt = Eigen::MatrixXd::Zero(2, 2);
  tip << 0.0, -90.0, 90.0, 180.0;
  const LookupTable t = LookupTable::fromGrid({0.0, 1.0}, {0.0, 1.0}, tip, tilt);
  try {
    (void)t.withInterpolation(TableInterpolation::kCubic);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tip cannot be unwrapped"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(0, 1) deg and (1, 1) deg"), std::string::npos)
        << e.what();
  }
}

TEST(TableSpline, UnwrapsAnAngleThroughPlusMinus180) {
  // tip passes 180 deg along motor 1: the spline follows it smoothly, reported wrapped.
  const int n = 6;
  std::vector<double> g(n);
  Eigen::MatrixXd tip(n, n), tilt(n, n);
  for (int a = 0; a < n; ++a) {
    g[std::size_t(a)] = 2.0 * a;
    for (int b = 0; b < n; ++b) {
      const double v = 170.0 + 4.0 * a + 0.5 * b;
      tip(a, b) = v > 180.0 ? v - 360.0 : v;
      tilt(a, b) = 3.0 * b - a;
    }
  }
  const LookupTable t =
      LookupTable::fromGrid(g, g, tip, tilt).withInterpolation(TableInterpolation::kCubic);
  // (5, 3) deg is (a, b) = (2.5, 1.5) nodes: tip 170 + 10 + 0.75 = 180.75 deg, tilt 2 deg
  // (the spline of a function linear in the nodes is that function).
  const Vec2 tt = t.tipTilt(5.0 * kDeg, 3.0 * kDeg);
  EXPECT_NEAR(tt(0), (180.75 - 360.0) * kDeg, kTolClosedForm);
  EXPECT_NEAR(tt(1), 2.0 * kDeg, kTolClosedForm);
}

// ---- boundary, inverse, motor-state input, the plan
// ----------------------------------------------

TEST(TableSpline, ReachableBoundaryIsTheImageOfTheSplinedEdges) {
  const LookupTable t = test::defaultTable().withInterpolation(TableInterpolation::kCubic);
  const Eigen::MatrixX2d poly = t.reachableBoundary();
  const auto& n1 = t.motor1Nodes();
  const auto& n2 = t.motor2Nodes();
  const int c1 = int(n1.size()) - 1, c2 = int(n2.size()) - 1;
  ASSERT_EQ(poly.rows(), 2 * kSplineBoundarySamplesPerCell * (c1 + c2));
  EXPECT_EQ(poly(0, 0), t.tipGrid()(0, 0));
  EXPECT_EQ(poly(0, 1), t.tiltGrid()(0, 0));
  // Sample 3 of the first cell of motor-2 row 0 and the corner (last motor 1, motor 2 row 0).
  const double th = n1[0] + 3.0 / kSplineBoundarySamplesPerCell * (n1[1] - n1[0]);
  EXPECT_LE((Vec2(poly.row(3).transpose()) - t.tipTilt(th, n2[0])).norm(), kTolClosedForm);
  const Eigen::Index corner = Eigen::Index(kSplineBoundarySamplesPerCell) * c1;
  EXPECT_LE((Vec2(poly.row(corner).transpose()) - t.tipTilt(n1.back(), n2[0])).norm(),
            kTolClosedForm);
  EXPECT_TRUE(t.inReachableSet(0.0, 0.0));
  EXPECT_FALSE(t.inReachableSet(0.0, 40.0 * kDeg));
}

TEST(TableSpline, InverseLookupSolvesTheSplinedTable) {
  for (double sigma : {0.0, 0.002 * kDeg}) {
    const LookupTable t = test::defaultTable().withInterpolation(TableInterpolation::kCubic, sigma);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(1.0 * kDeg, 127.0 * kDeg);
    for (int k = 0; k < 10; ++k) {
      const double th1 = u(rng), th2 = u(rng);
      const Vec2 ref = t.tipTilt(th1, th2);
      const Vec2 sol = motorAnglesForTipTilt(t, ref(0), ref(1), th1, th2);
      EXPECT_LE((t.tipTilt(sol(0), sol(1)) - ref).cwiseAbs().maxCoeff(), kTolInverse);
      EXPECT_LE((sol - Vec2(th1, th2)).norm(), 1e-8);
    }
  }
}

TEST(TableSpline, MotorStateInputUsesTheExactPartials) {
  const LookupTable t = test::randomSmoothTable(15).withInterpolation(TableInterpolation::kCubic);
  const auto& n1 = t.motor1Nodes();
  const double th1 = 0.4 * n1[1] + 0.6 * n1[2], th2 = t.motor2Nodes()[2];  // motor 2 on a node
  const MotorPairKinematics m = motors(th1, th2, 0.3, 0.0, -0.2, 0.0);
  const GimbalMotionState x = splineMotion(t, m);
  const GimbalState g = gimbalFromMotorStates(t, th1, 0.3, -0.2, th2, 0.0, 0.0);
  EXPECT_LE((g.rotation.omega_PM_P - x.rotation.omega_PM_P).norm(), kTolClosedForm);
  EXPECT_LE((g.rotation.omegaPrime_PM_P - x.rotation.omegaPrime_PM_P).norm(), kTolClosedForm);
  EXPECT_LE((tableRateAxis(t, 1, th1, th2, 1) - x.J1_P).norm(), kTolClosedForm);
  // Motor 2 on a node: either side gives the same column (C1).
  EXPECT_LE((tableRateAxis(t, 2, th1, th2, 1) - tableRateAxis(t, 2, th1, th2, -1)).norm(), kTolC2);
  // Leaving the table at its edge: nothing.
  EXPECT_EQ(tableRateAxis(t, 1, n1.back(), th2, 1), Vec3::Zero());
}

TEST(TableSpline, PlanVelocityIsContinuousBitForBitAtEveryBreakpoint) {
  // Both motors at once, steps that do not divide the 2-8 deg cells: crossings while turning,
  // switches and step ends of one motor while the other turns. No velocity jump anywhere (the
  // dynamics compares the limits exactly); omegaPrime too is continuous at the crossings.
  const auto t = std::make_shared<const LookupTable>(
      test::randomSmoothTable(41).withInterpolation(TableInterpolation::kCubic));
  const auto& n1 = t->motor1Nodes();
  const StepperMotion m1 = test::motion(0.0, 0.37, n1[0] + 0.3 * kDeg, 1.3 * kDeg, 12);
  const StepperMotion m2 = test::motion(0.1, 0.29, t->motor2Nodes()[1] + 0.1 * kDeg, 0.9 * kDeg, 9);
  const GimbalMotionPlan plan(t, GimbalKinematics::kTable, m1, m2, 0, 0, 5'000'000'000ull, false);
  EXPECT_FALSE(plan.crossingsJumpVelocity());
  std::vector<double> breakpoints;
  plan.breakpoints(-1.0, 10.0, breakpoints);
  EXPECT_GT(breakpoints.size(), 40u);
  for (double b : breakpoints) {
    const GimbalMotionState l = plan.at(b, Limit::kLeft), r = plan.at(b, Limit::kRight);
    EXPECT_EQ(l.rotation.omega_PM_P, r.rotation.omega_PM_P) << "t = " << b;
    EXPECT_EQ(l.rotation.dcm_PM, r.rotation.dcm_PM) << "t = " << b;
  }
  int crossings = 0;
  for (int motor : {1, 2}) {
    for (const PlannedStep& s : plan.steps(motor)) {
      for (double c : s.crossings) {
        ++crossings;
        const GimbalMotionState l = plan.at(c, Limit::kLeft), r = plan.at(c, Limit::kRight);
        EXPECT_EQ(l.rotation.omegaPrime_PM_P, r.rotation.omegaPrime_PM_P);
        // 1 us either side: the neighbouring cells' values meet (continuity, not one cell).
        const GimbalMotionState before = plan.at(c - 1e-6, Limit::kLeft);
        const GimbalMotionState after = plan.at(c + 1e-6, Limit::kLeft);
        EXPECT_LE((before.rotation.omegaPrime_PM_P - after.rotation.omegaPrime_PM_P).norm(),
                  1e-4 * (1.0 + r.rotation.omegaPrime_PM_P.norm()));
      }
    }
  }
  EXPECT_GE(crossings, 4);
  const auto slerp = std::make_shared<const LookupTable>(test::randomSmoothTable(41));
  const GimbalMotionPlan slerpPlan(slerp, GimbalKinematics::kTable, m1, m2, 0, 0, 5'000'000'000ull,
                                   false);
  EXPECT_TRUE(slerpPlan.crossingsJumpVelocity());
  double c = -1.0;
  for (const PlannedStep& s : slerpPlan.steps(1)) {
    if (c < 0.0 && !s.crossings.empty()) c = s.crossings.front();
  }
  ASSERT_GT(c, 0.0);
  EXPECT_GT((slerpPlan.at(c, Limit::kLeft).rotation.omega_PM_P -
             slerpPlan.at(c, Limit::kRight).rotation.omega_PM_P)
                .norm(),
            1e-6);  // the slerp's kink: a real velocity jump
}

}  // namespace
}  // namespace gimbalkit
