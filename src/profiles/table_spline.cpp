#include "profiles/table_spline.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "math/cubic_spline.h"
#include "math/format.h"

namespace gimbalkit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kRadToDeg = 180.0 / kPi;
// Root finding of the smoothing parameter: the bracket's search range and growth factor, the
// relative residual tolerance and the iteration cap. The residual itself is computed to about
// 1e-6 relative at the mu of a measured table (a 4th-order penalty's band matrix has a condition
// number near 1e9 there), so the root is RSS = s within a few 1e-6.
constexpr double kMuMin = 1e-30;
constexpr double kMuMax = 1e16;
constexpr double kMuBracketFactor = 100.0;
constexpr double kResidualRelTol = 1e-7;
constexpr int kMuMaxIter = 200;

const char* angleName(int k) { return k == 0 ? "tip" : "tilt"; }

std::string nodeDeg(const std::vector<double>& n1, const std::vector<double>& n2, Eigen::Index a,
                    Eigen::Index b) {
  return "(" + formatConverted(n1[static_cast<std::size_t>(a)] * kRadToDeg) + ", " +
         formatConverted(n2[static_cast<std::size_t>(b)] * kRadToDeg) + ") deg";
}

// value + a whole number of turns, nearest to `near`; value itself when within pi of it.
double nearestTurn(double value, double near) {
  return value + kTwoPi * std::round((near - value) / kTwoPi);
}

// The smoothing residual e = f - S1(mu) f S2(mu)^T = R1 f + S1 (f R2^T), R_k = I - S_k, each
// factor formed without cancellation (DifferenceSmoother::residual): motor-1 columns and motor-2
// rows (Eigen is column-major).
void smoothingResidual(const std::vector<double>& n1, const std::vector<double>& n2, double mu,
                       const Eigen::MatrixXd& f, Eigen::MatrixXd& e) {
  const DifferenceSmoother s1(n1, kSplineSmoothingOrder, mu), s2(n2, kSplineSmoothingOrder, mu);
  const Eigen::Index r = f.rows();
  Eigen::MatrixXd rows(f.rows(), f.cols());
  for (Eigen::Index a = 0; a < r; ++a) s2.residual(&f(a, 0), r, &rows(a, 0), r);
  e.resize(f.rows(), f.cols());
  for (Eigen::Index b = 0; b < f.cols(); ++b) {
    s1.residual(&f(0, b), 1, &e(0, b), 1);
    s1.apply(&rows(0, b), 1, &rows(0, b), 1);
  }
  e += rows;
}

// The least-squares projector onto the polynomials of degree < kSplineSmoothingOrder along a
// grid (the smoother's limit mu -> inf); the identity where the smoother is (too few nodes).
Eigen::MatrixXd polynomialProjector(const std::vector<double>& x) {
  const auto n = static_cast<Eigen::Index>(x.size());
  const Eigen::Index p = kSplineSmoothingOrder;
  if (n <= p) return Eigen::MatrixXd::Identity(n, n);
  const double mid = 0.5 * (x.front() + x.back()), half = 0.5 * (x.back() - x.front());
  Eigen::MatrixXd v(n, p);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = (x[static_cast<std::size_t>(k)] - mid) / half;
    v(k, 0) = 1.0;
    for (Eigen::Index j = 1; j < p; ++j) v(k, j) = v(k, j - 1) * t;
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(v);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, p);
  return q * q.transpose();
}

// Safeguarded regula falsi (Illinois) on t = log(mu) for rssOf(mu) = target, rssOf increasing.
double solveMu(const std::function<double(double)>& rssOf, double target) {
  auto g = [&](double t) { return rssOf(std::exp(t)) / target - 1.0; };
  // Bracket [tLo, tHi] with g(tLo) <= 0 <= g(tHi), from mu = 1 outwards.
  const double step = std::log(kMuBracketFactor);
  double tLo = 0.0, tHi = 0.0;
  double gLo = g(0.0), gHi = gLo;
  while (gHi < 0.0 && tHi < std::log(kMuMax)) {
    tHi += step;
    gHi = g(tHi);
  }
  while (gLo > 0.0 && tLo > std::log(kMuMin)) {
    tLo -= step;
    gLo = g(tLo);
  }
  if (gHi < 0.0) return -1.0;            // not reached (the caller has checked the limit)
  if (gLo >= 0.0) return std::exp(tLo);  // 0, or below kMuMin: as good as no smoothing
  if (gHi == 0.0) return std::exp(tHi);
  int side = 0;
  for (int it = 0; it < kMuMaxIter; ++it) {
    const double t = (tLo * gHi - tHi * gLo) / (gHi - gLo);
    const double gt = g(t);
    if (std::abs(gt) <= kResidualRelTol || tHi - tLo <= 1e-14 * (1.0 + std::abs(t))) {
      return std::exp(t);
    }
    if (gt < 0.0) {
      tLo = t;
      gLo = gt;
      if (side == -1) gHi *= 0.5;  // Illinois: halve the stale end's value
      side = -1;
    } else {
      tHi = t;
      gHi = gt;
      if (side == 1) gLo *= 0.5;
      side = 1;
    }
  }
  return std::exp(0.5 * (tLo + tHi));
}

// The bicubic row/column basis (1, x, x^2, x^3) and its first and second derivatives.
void powers(double x, Eigen::Vector4d& p, Eigen::Vector4d& d, Eigen::Vector4d& dd) {
  p << 1.0, x, x * x, x * x * x;
  d << 0.0, 1.0, 2.0 * x, 3.0 * x * x;
  dd << 0.0, 0.0, 2.0, 6.0 * x;
}

Jet2 bicubicJet(const Eigen::Matrix4d& c, const Eigen::Vector4d X[3], const Eigen::Vector4d Y[3]) {
  const Eigen::Vector4d cy = c * Y[0], cyD = c * Y[1], cyDD = c * Y[2];
  Jet2 j(X[0].dot(cy));
  j.d[0] = X[1].dot(cy);
  j.d[1] = X[0].dot(cyD);
  j.h[0] = X[2].dot(cy);
  j.h[1] = X[1].dot(cyD);
  j.h[2] = X[0].dot(cyDD);
  return j;
}

double bicubic(const Eigen::Matrix4d& c, double x, double y) {
  double r[4];
  for (int i = 0; i < 4; ++i) r[i] = ((c(i, 3) * y + c(i, 2)) * y + c(i, 1)) * y + c(i, 0);
  return ((r[3] * x + r[2]) * x + r[1]) * x + r[0];
}

}  // namespace

double wrapAnglePi(double a) {
  if (a > -kPi && a <= kPi) return a;
  double w = std::remainder(a, kTwoPi);
  if (w <= -kPi) w += kTwoPi;
  return w;
}

Vec2 splineCellAngles(const SplineCell& cell, double theta1, double theta2) {
  const double x = theta1 - cell.n1lo, y = theta2 - cell.n2lo;
  return Vec2(bicubic(cell.c[0], x, y), bicubic(cell.c[1], x, y));
}

void splineCellAngleJets(const SplineCell& cell, double theta1, double theta2, Jet2& tip,
                         Jet2& tilt) {
  Eigen::Vector4d X[3], Y[3];
  powers(theta1 - cell.n1lo, X[0], X[1], X[2]);
  powers(theta2 - cell.n2lo, Y[0], Y[1], Y[2]);
  tip = bicubicJet(cell.c[0], X, Y);
  tilt = bicubicJet(cell.c[1], X, Y);
}

TableSpline::TableSpline(const std::vector<double>& nodes1, const std::vector<double>& nodes2,
                         const Eigen::MatrixXd& tip, const Eigen::MatrixXd& tilt, double sigma,
                         const std::string& source)
    : n1_(nodes1), n2_(nodes2), sigma_(sigma) {
  if (!std::isfinite(sigma) || sigma < 0.0) {
    throw std::invalid_argument(
        "sigma_rad = " + formatDouble(sigma) +
        " must be finite and >= 0 (0: interpolating spline, > 0: smoothing spline for a "
        "measured table, the tip/tilt noise standard deviation in rad)");
  }
  unwrap(tip, 0, source);
  unwrap(tilt, 1, source);
  node_[0] = tip;
  node_[1] = tilt;
  if (sigma > 0.0) smooth(source);
  buildSlopes();
  buildBoundary();
}

void TableSpline::unwrap(const Eigen::MatrixXd& values, int k, const std::string& source) {
  Eigen::MatrixXd& f = f_[k];
  f = values;
  for (Eigen::Index a = 1; a < f.rows(); ++a) f(a, 0) = nearestTurn(values(a, 0), f(a - 1, 0));
  for (Eigen::Index a = 0; a < f.rows(); ++a) {
    for (Eigen::Index b = 1; b < f.cols(); ++b) f(a, b) = nearestTurn(values(a, b), f(a, b - 1));
  }
  for (Eigen::Index a = 1; a < f.rows(); ++a) {
    for (Eigen::Index b = 1; b < f.cols(); ++b) {
      if (std::abs(f(a, b) - f(a - 1, b)) < kPi) continue;
      throw std::invalid_argument(
          std::string("cubic interpolation of ") + source + ": " + angleName(k) +
          " cannot be unwrapped on the grid: unwrapped along motor 2, it differs by " +
          formatConverted((f(a, b) - f(a - 1, b)) * kRadToDeg) + " deg between the nodes " +
          nodeDeg(n1_, n2_, a - 1, b) + " and " + nodeDeg(n1_, n2_, a, b) +
          " along motor 1 (the angle winds around the grid); use the slerp interpolation");
    }
  }
}

void TableSpline::smooth(const std::string& source) {
  const double n = static_cast<double>(f_[0].size());
  target_ = n * sigma_ * sigma_;
  const Eigen::MatrixXd p1 = polynomialProjector(n1_), p2 = polynomialProjector(n2_);
  std::string atLimit;  // the angles whose target the smoothest fit does not reach
  for (int k = 0; k < 2; ++k) {
    const Eigen::MatrixXd& f = f_[k];
    auto rssOf = [&](double mu) {
      Eigen::MatrixXd e;
      smoothingResidual(n1_, n2_, mu, f, e);
      return e.squaredNorm();
    };
    const double limit = (f - p1 * f * p2.transpose()).squaredNorm();
    const double mu = target_ < limit ? solveMu(rssOf, target_) : -1.0;
    Eigen::MatrixXd g;
    if (mu < 0.0) {  // at or beyond the smoothest fit: that fit (as FITPACK does), and a warning
      g = p1 * f * p2.transpose();
      mu_[k] = std::numeric_limits<double>::infinity();
      atLimit += std::string(atLimit.empty() ? "" : ", ") + angleName(k) + " " +
                 formatConverted(std::sqrt(limit / n) * kRadToDeg) + " deg";
    } else {
      Eigen::MatrixXd e;
      smoothingResidual(n1_, n2_, mu, f, e);
      g = f - e;
      mu_[k] = mu;
    }
    rss_[k] = (g - f).squaredNorm();
    f_[k] = g;
    node_[k] = g.unaryExpr([](double v) { return wrapAnglePi(v); });
  }
  if (!atLimit.empty()) {
    warning_ = source + ": the smoothing spline's sigma_rad = " + formatDouble(sigma_) + " (" +
               formatConverted(sigma_ * kRadToDeg) +
               " deg) is at least the scatter sqrt(RSS / N) of the table's values about their "
               "smoothest fit (a cubic along each motor with more than 4 nodes): " +
               atLimit +
               "; the spline is that fit (a sigma in the wrong unit, or a table this "
               "noisy?)";
  }
}

void TableSpline::buildSlopes() {
  const SplineSlopes s1(n1_), s2(n2_);
  for (int k = 0; k < 2; ++k) {
    const Eigen::MatrixXd& f = f_[k];
    const Eigen::Index r = f.rows(), c = f.cols();
    fx_[k].resize(r, c);
    fy_[k].resize(r, c);
    fxy_[k].resize(r, c);
    for (Eigen::Index b = 0; b < c; ++b) s1.apply(&f(0, b), 1, &fx_[k](0, b), 1);
    for (Eigen::Index a = 0; a < r; ++a) {
      s2.apply(&f(a, 0), r, &fy_[k](a, 0), r);
      s2.apply(&fx_[k](a, 0), r, &fxy_[k](a, 0), r);
    }
  }
}

SplineCell TableSpline::cell(int a, int b) const {
  SplineCell s;
  s.a = a;
  s.b = b;
  s.n1lo = n1_[static_cast<std::size_t>(a)];
  s.n2lo = n2_[static_cast<std::size_t>(b)];
  s.w1 = n1_[static_cast<std::size_t>(a) + 1] - s.n1lo;
  s.w2 = n2_[static_cast<std::size_t>(b) + 1] - s.n2lo;
  const Eigen::Matrix4d h1 = hermiteToPower(s.w1), h2 = hermiteToPower(s.w2);
  for (int k = 0; k < 2; ++k) {
    Eigen::Matrix4d g;
    g << f_[k](a, b), f_[k](a, b + 1), fy_[k](a, b), fy_[k](a, b + 1),  //
        f_[k](a + 1, b), f_[k](a + 1, b + 1), fy_[k](a + 1, b), fy_[k](a + 1, b + 1), fx_[k](a, b),
        fx_[k](a, b + 1), fxy_[k](a, b), fxy_[k](a, b + 1),  //
        fx_[k](a + 1, b), fx_[k](a + 1, b + 1), fxy_[k](a + 1, b), fxy_[k](a + 1, b + 1);
    s.c[k] = h1 * g * h2.transpose();
    s.c[k](0, 0) = f_[k](a, b);  // the node value exactly
  }
  return s;
}

void TableSpline::buildBoundary() {
  const int c1 = static_cast<int>(n1_.size()) - 1, c2 = static_cast<int>(n2_.size()) - 1;
  const int m = kSplineBoundarySamplesPerCell;
  boundary_.resize(2 * m * (c1 + c2), 2);
  Eigen::Index row = 0;
  auto add = [&](int a, int b, double u1, double u2) {
    const SplineCell s = cell(a, b);
    const Vec2 v = splineCellAngles(s, s.n1lo + u1 * s.w1, s.n2lo + u2 * s.w2);
    boundary_(row, 0) = wrapAnglePi(v(0));
    boundary_(row, 1) = wrapAnglePi(v(1));
    ++row;
  };
  for (int a = 0; a < c1; ++a) {
    for (int k = 0; k < m; ++k) add(a, 0, double(k) / m, 0.0);  // motor-2 row 0
  }
  for (int b = 0; b < c2; ++b) {
    for (int k = 0; k < m; ++k) add(c1 - 1, b, 1.0, double(k) / m);  // last motor-1 column
  }
  for (int a = c1 - 1; a >= 0; --a) {
    for (int k = 0; k < m; ++k) add(a, c2 - 1, 1.0 - double(k) / m, 1.0);  // last row reversed
  }
  for (int b = c2 - 1; b >= 0; --b) {
    for (int k = 0; k < m; ++k) add(0, b, 0.0, 1.0 - double(k) / m);  // column 0 reversed
  }
}

}  // namespace gimbalkit
