#include "profiles/table_inverse.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "math/format.h"
#include "profiles/lookup_table.h"

namespace gimbalkit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
// Finite-difference step in cell coordinates, accepted slack outside a cell, iteration cap, and
// the largest Newton step in cell coordinates.
constexpr double kInverseFdStep = 1e-6;
constexpr double kInverseCellSlack = 1e-9;
constexpr int kInverseMaxIter = 50;
constexpr double kInverseMaxStep = 0.5;
// A cell is a candidate when the reference lies in the bounding box of its corners' images
// widened by this fraction of the box's larger side (cell edges are curved in tip/tilt).
constexpr double kCandidateMargin = 0.5;

std::string pairDeg(double a, double b) {
  return "(" + formatDouble(a) + ", " + formatDouble(b) + ") deg";
}

double wrapPi(double a) {
  double w = std::remainder(a, 2.0 * kPi);
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

Vec2 cellTipTilt(const LookupTable& t, int a, int b, double u1, double u2) {
  return t.cellTipTilt(a, b, u1, u2);
}

// (tip, tilt) the interpolation takes at node (a, b): the file's, or a smoothing spline's.
Vec2 nodeTipTilt(const LookupTable& t, int a, int b) {
  if (const TableSpline* s = t.spline()) return s->nodeAngles(a, b);
  return Vec2(t.tipGrid()(a, b), t.tiltGrid()(a, b));
}

// Newton in cell (a, b); true with u when it converges inside the cell.
bool solveInCell(const LookupTable& t, int a, int b, const Vec2& ref, Vec2& u) {
  u = Vec2(0.5, 0.5);
  for (int it = 0; it < kInverseMaxIter; ++it) {
    Vec2 f = cellTipTilt(t, a, b, u(0), u(1)) - ref;
    f(0) = wrapPi(f(0));
    f(1) = wrapPi(f(1));
    if (f.cwiseAbs().maxCoeff() <= 0.01 * kInverseTol) break;
    Eigen::Matrix2d jac;
    for (int c = 0; c < 2; ++c) {
      Vec2 up = u, um = u;
      up(c) += kInverseFdStep;
      um(c) -= kInverseFdStep;
      Vec2 d = cellTipTilt(t, a, b, up(0), up(1)) - cellTipTilt(t, a, b, um(0), um(1));
      d(0) = wrapPi(d(0));
      d(1) = wrapPi(d(1));
      jac.col(c) = d / (2.0 * kInverseFdStep);
    }
    const double det = jac.determinant();
    if (!(std::abs(det) > 1e-300) || !std::isfinite(det)) return false;
    Vec2 du = -jac.inverse() * f;
    const double big = du.cwiseAbs().maxCoeff();
    if (big > kInverseMaxStep) du *= kInverseMaxStep / big;
    u += du;
    // Far outside the cell: the solution (if any) belongs to another cell.
    if (u.minCoeff() < -1.0 || u.maxCoeff() > 2.0) return false;
    if (big < 1e-15) break;
  }
  Vec2 f = cellTipTilt(t, a, b, u(0), u(1)) - ref;
  f(0) = wrapPi(f(0));
  f(1) = wrapPi(f(1));
  const bool inside = u.minCoeff() >= -kInverseCellSlack && u.maxCoeff() <= 1.0 + kInverseCellSlack;
  if (!inside || f.cwiseAbs().maxCoeff() > kInverseTol) return false;
  u = u.cwiseMax(0.0).cwiseMin(1.0);
  return true;
}

}  // namespace

Vec2 motorAnglesForTipTilt(const LookupTable& table, double tipRef_rad, double tiltRef_rad,
                           double theta1_0_rad, double theta2_0_rad) {
  if (!std::isfinite(tipRef_rad) || !std::isfinite(tiltRef_rad)) {
    throw std::invalid_argument("tip/tilt reference must be finite, got (" +
                                formatDouble(tipRef_rad) + ", " + formatDouble(tiltRef_rad) +
                                ") rad");
  }
  if (!std::isfinite(theta1_0_rad) || !std::isfinite(theta2_0_rad)) {
    throw std::invalid_argument("initial motor angles must be finite, got (" +
                                formatDouble(theta1_0_rad) + ", " + formatDouble(theta2_0_rad) +
                                ") rad");
  }
  const Vec2 ref(tipRef_rad, tiltRef_rad);
  const auto& n1 = table.motor1Nodes();
  const auto& n2 = table.motor2Nodes();
  bool found = false;
  Vec2 best = Vec2::Zero();
  double bestCost = std::numeric_limits<double>::infinity();
  for (int a = 0; a + 1 < static_cast<int>(n1.size()); ++a) {
    for (int b = 0; b + 1 < static_cast<int>(n2.size()); ++b) {
      double lo[2] = {std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity()};
      double hi[2] = {-lo[0], -lo[1]};
      for (int da = 0; da < 2; ++da) {  // the corners' image: its bounding box
        for (int db = 0; db < 2; ++db) {
          const Vec2 v = nodeTipTilt(table, a + da, b + db);
          for (int c = 0; c < 2; ++c) {
            lo[c] = std::min(lo[c], v[c]);
            hi[c] = std::max(hi[c], v[c]);
          }
        }
      }
      const double margin = kCandidateMargin * std::max(hi[0] - lo[0], hi[1] - lo[1]) + 1e-12;
      if (ref(0) < lo[0] - margin || ref(0) > hi[0] + margin || ref(1) < lo[1] - margin ||
          ref(1) > hi[1] + margin) {
        continue;
      }
      Vec2 u;
      if (!solveInCell(table, a, b, ref, u)) continue;
      const double t1 = n1[static_cast<size_t>(a)] +
                        u(0) * (n1[static_cast<size_t>(a + 1)] - n1[static_cast<size_t>(a)]);
      const double t2 = n2[static_cast<size_t>(b)] +
                        u(1) * (n2[static_cast<size_t>(b + 1)] - n2[static_cast<size_t>(b)]);
      const double cost = std::abs(t1 - theta1_0_rad) + std::abs(t2 - theta2_0_rad);
      if (cost < bestCost) {
        bestCost = cost;
        best = Vec2(t1, t2);
        found = true;
      }
    }
  }
  if (!found) {
    const bool inPoly = table.inReachableSet(tipRef_rad, tiltRef_rad);
    throw std::invalid_argument(
        "tip/tilt reference " + pairDeg(tipRef_rad / kDegToRad, tiltRef_rad / kDegToRad) +
        " lies outside the reachable set of the lookup table " +
        escapeForMessage(table.source(), 4096) +
        (inPoly ? " (inside its boundary polygon but not reached by the interpolated table)"
                : " (outside its boundary polygon of outer nodes)"));
  }
  return best;
}

StepCountSolution stepCountsForTipTilt(const LookupTable& table, double tipRef_rad,
                                       double tiltRef_rad, double theta1_0_rad, double theta2_0_rad,
                                       double stepAngle_rad) {
  if (!(stepAngle_rad > 0.0) || !std::isfinite(stepAngle_rad)) {
    throw std::invalid_argument("stepAngle_rad must be finite and > 0, got " +
                                formatDouble(stepAngle_rad));
  }
  const Vec2 thetaRef =
      motorAnglesForTipTilt(table, tipRef_rad, tiltRef_rad, theta1_0_rad, theta2_0_rad);
  StepCountSolution s;
  s.theta1Ref = thetaRef(0);
  s.theta2Ref = thetaRef(1);
  const std::vector<double>* nodes[2] = {&table.motor1Nodes(), &table.motor2Nodes()};
  const double start[2] = {theta1_0_rad, theta2_0_rad};
  int steps[2] = {0, 0};
  double fin[2] = {0.0, 0.0};
  for (int m = 0; m < 2; ++m) {
    const double n = std::round((thetaRef(m) - start[m]) / stepAngle_rad);
    if (std::abs(n) > static_cast<double>(std::numeric_limits<int>::max() - 2)) {
      throw std::invalid_argument("motor " + std::to_string(m + 1) + " would need " +
                                  formatDouble(n) + " steps of " + formatDouble(stepAngle_rad) +
                                  " rad: more than an int holds");
    }
    int k = static_cast<int>(n);
    const double lo = nodes[m]->front() - kTableEdgeTol, hi = nodes[m]->back() + kTableEdgeTol;
    double f = start[m] + k * stepAngle_rad;
    if (f > hi) --k;
    if (f < lo) ++k;
    f = start[m] + k * stepAngle_rad;
    if (f > hi || f < lo) {
      throw std::invalid_argument(
          "motor " + std::to_string(m + 1) + " cannot reach " + formatDouble(thetaRef(m)) +
          " rad in whole steps of " + formatDouble(stepAngle_rad) + " rad from " +
          formatDouble(start[m]) + " rad without leaving the table's range");
    }
    steps[m] = k;
    fin[m] = f;
  }
  s.steps1 = steps[0];
  s.steps2 = steps[1];
  s.theta1Final = fin[0];
  s.theta2Final = fin[1];
  const Vec2 reached = table.tipTilt(std::clamp(fin[0], nodes[0]->front(), nodes[0]->back()),
                                     std::clamp(fin[1], nodes[1]->front(), nodes[1]->back()));
  s.tipReached = reached(0);
  s.tiltReached = reached(1);
  s.tipResidual = wrapPi(reached(0) - tipRef_rad);
  s.tiltResidual = wrapPi(reached(1) - tiltRef_rad);
  const Mat3 ref = euler2ToDcm(table.eulerI(), table.eulerJ(), tipRef_rad, tiltRef_rad);
  const Mat3 got = euler2ToDcm(table.eulerI(), table.eulerJ(), reached(0), reached(1));
  s.pointingResidual = dcmToPrv(Mat3(got * ref.transpose())).norm();
  return s;
}

}  // namespace gimbalkit
