#include "profiles/table_kinematics.h"

#include "math/attitude_kernels.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <stdexcept>
#include <string>

namespace gimbalkit {

TableCell tableCell(const LookupTable& table, int a, int b) {
  const auto& n1 = table.motor1Nodes();
  const auto& n2 = table.motor2Nodes();
  const int last1 = static_cast<int>(n1.size()) - 2, last2 = static_cast<int>(n2.size()) - 2;
  if (a < 0 || a > last1 || b < 0 || b > last2) {
    throw std::invalid_argument("tableCell: cell (" + std::to_string(a) + ", " + std::to_string(b) +
                                ") outside [0, " + std::to_string(last1) + "] x [0, " +
                                std::to_string(last2) + "] of " + table.source());
  }
  TableCell c;
  c.a = a;
  c.b = b;
  c.n1lo = n1[static_cast<std::size_t>(a)];
  c.w1 = n1[static_cast<std::size_t>(a) + 1] - c.n1lo;
  c.n2lo = n2[static_cast<std::size_t>(b)];
  c.w2 = n2[static_cast<std::size_t>(b) + 1] - c.n2lo;
  const Mat3& c00 = table.nodeDcm(a, b);
  const Mat3& c10 = table.nodeDcm(a + 1, b);
  const Mat3& c01 = table.nodeDcm(a, b + 1);
  const Mat3& c11 = table.nodeDcm(a + 1, b + 1);
  c.q00 = dcmToEp(c00);
  c.q01 = dcmToEp(c01);
  c.rel0 = dcmToEp(Mat3(c10 * c00.transpose()));  // beta0 >= 0: the short geodesic
  c.rel1 = dcmToEp(Mat3(c11 * c01.transpose()));
  const Vec4 q00inv(c.q00(0), -c.q00(1), -c.q00(2), -c.q00(3));
  c.k01 = kernels::epCompose(c.q01, q00inv);
  for (int k = 0; k < 2; ++k) {
    const Vec4& r = k == 0 ? c.rel0 : c.rel1;
    const Vec3 v = r.tail<3>();
    const double s = v.norm();
    (k == 0 ? c.h0 : c.h1) = std::atan2(s, r(0));
    (k == 0 ? c.e0 : c.e1) = s > 0.0 ? Vec3(v / s) : Vec3(Vec3::Zero());
  }
  return c;
}

Mat3 cellDcmAt(const TableCell& cell, double theta1, double theta2) {
  const double u1 = (theta1 - cell.n1lo) / cell.w1, u2 = (theta2 - cell.n2lo) / cell.w2;
  const Quat<double> q = cellEp<double>(cell, u1, u2);
  const std::array<double, 9> e = quatToDcmEntries(q);
  Mat3 m;
  m << e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8];
  return m;
}

namespace {

// qD^u2 (quatPower) for qD a function of theta1 only (Jet1) and u2 = g2 (theta2 - n2lo): the
// angle u2 h(theta1) is the only Jet2 quantity before the products.
Quat<Jet2> powerSplit(const Quat<Jet1>& r, double u2, double g2) {
  const Jet1 s2 = r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
  if (s2.v < kJetSlerpSmallHalfAngle * kJetSlerpSmallHalfAngle) {  // quatPower's series
    Jet2 u = Jet2(u2);
    u.d[1] = g2;
    return quatPower(Quat<Jet2>{toJet2(r[0]), toJet2(r[1]), toJet2(r[2]), toJet2(r[3])}, u);
  }
  const Jet1 s = sqrt(s2);
  const Jet1 h = atan2(s, r[0]);
  Jet2 phi(u2 * h.v);  // u2 h: d/dtheta2 = g2 h, d2/dtheta2^2 = 0
  phi.d[0] = u2 * h.d;
  phi.d[1] = g2 * h.v;
  phi.h[0] = u2 * h.dd;
  phi.h[1] = g2 * h.d;
  Jet2 sn, c;
  sinCos(phi, sn, c);
  const Jet2 k = sn * reciprocal(s);
  return Quat<Jet2>{c, k * r[1], k * r[2], k * r[3]};
}

}  // namespace

Quat<Jet2> cellEpJet(const TableCell& cell, double theta1, double theta2) {
  // u = (theta - n_lo) / w as the Jet2 path forms it: (1/w) times the difference.
  const double g1 = 1.0 / cell.w1, g2 = 1.0 / cell.w2;
  const Jet1 u1(g1 * (theta1 - cell.n1lo), g1, 0.0);
  Quat<Jet1> qA, qD;
  cellFirstStage(cell, u1, qA, qD);
  return quatCompose(powerSplit(qD, g2 * (theta2 - cell.n2lo), g2), qA);
}

TableAttitudePartials cellPartials(const TableCell& cell, double theta1, double theta2) {
  const Quat<Jet2> q = cellEpJet(cell, theta1, theta2);
  const std::array<Jet2, 9> e = quatToDcmEntries(q);
  TableAttitudePartials p;
  for (int k = 0; k < 9; ++k) {
    const int r = k / 3, c = k % 3;
    const Jet2& j = e[static_cast<std::size_t>(k)];
    p.dcm_PM(r, c) = j.v;
    p.d1(r, c) = j.d[0];
    p.d2(r, c) = j.d[1];
    p.d11(r, c) = j.h[0];
    p.d12(r, c) = j.h[1];
    p.d22(r, c) = j.h[2];
  }
  p.beta_PM << q[0].v, q[1].v, q[2].v, q[3].v;
  return p;
}

namespace {
// The Euler parameters and their partials from their jets, entry by entry.
TableEpPartials epPartials(const Quat<Jet2>& q) {
  TableEpPartials p;
  for (int k = 0; k < 4; ++k) {
    const Jet2& j = q[static_cast<std::size_t>(k)];
    p.beta(k) = j.v;
    p.b1(k) = j.d[0];
    p.b2(k) = j.d[1];
    p.b11(k) = j.h[0];
    p.b12(k) = j.h[1];
    p.b22(k) = j.h[2];
  }
  return p;
}
}  // namespace

TableEpPartials cellEpPartials(const TableCell& cell, double theta1, double theta2) {
  const Quat<Jet2> q = cellEpJet(cell, theta1, theta2);
  return epPartials(q);
}

TableEpPartials splineEpPartials(const SplineCell& cell, int eulerI, int eulerJ, double theta1,
                                 double theta2) {
  Jet2 tip, tilt;
  splineCellAngleJets(cell, theta1, theta2, tip, tilt);
  const Quat<Jet2> q = euler2Ep(eulerI, eulerJ, tip, tilt);
  return epPartials(q);
}

namespace {
// 2 [B(beta)]^T x (S&J Eq. 3.104's matrix, transposed).
Vec3 twoBt(const Vec4& b, const Vec4& x) {
  return 2.0 * Vec3(-b(1) * x(0) + b(0) * x(1) + b(3) * x(2) - b(2) * x(3),
                    -b(2) * x(0) - b(3) * x(1) + b(0) * x(2) + b(1) * x(3),
                    -b(3) * x(0) + b(2) * x(1) - b(1) * x(2) + b(0) * x(3));
}
}  // namespace

GimbalMotionState tableMotion(const TableEpPartials& p, const MotorPairKinematics& m) {
  GimbalMotionState s;
  s.motors = m;
  const double w1 = m.thetaDot[0], w2 = m.thetaDot[1];
  s.J1_P = twoBt(p.beta, p.b1);
  s.J2_P = twoBt(p.beta, p.b2);
  const Vec4 bDDot = p.b11 * (w1 * w1) + p.b12 * (2.0 * w1 * w2) + p.b22 * (w2 * w2) +
                     p.b1 * m.thetaDDot[0] + p.b2 * m.thetaDDot[1];
  s.rotation.dcm_PM = kernels::unitEpToDcm(p.beta);
  Vec4 b = p.beta;
  if (b(0) < 0.0) b = -b;  // short-set MRP
  s.rotation.sigma_PM = b.tail<3>() / (1.0 + b(0));
  s.rotation.omega_PM_P = s.J1_P * w1 + s.J2_P * w2;
  s.rotation.omegaPrime_PM_P = twoBt(p.beta, bDDot);
  return s;
}

std::vector<NodeCrossing> stepNodeCrossings(const std::vector<double>& nodes, double thetaStart,
                                            double thetaEnd, uint64_t duration) {
  std::vector<NodeCrossing> out;
  const double d = thetaEnd - thetaStart;
  if (d == 0.0 || duration == 0) return out;
  const double lo = std::min(thetaStart, thetaEnd), hi = std::max(thetaStart, thetaEnd);
  const double D = static_cast<double>(duration) * 1e-9;  // [s]
  const double dist = std::abs(d);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const double n = nodes[k];
    if (!(n > lo + kCrossingNodeSnap && n < hi - kCrossingNodeSnap)) continue;
    const double fromStart = std::abs(n - thetaStart);
    NodeCrossing c;
    c.node = static_cast<int>(k);
    // theta = theta0 + sign a tau^2 / 2 with a = 4 dist / D^2 in the first half, theta_e -
    // sign a (D - tau)^2 / 2 in the second.
    c.tau = fromStart <= 0.5 * dist ? D * std::sqrt(fromStart / (2.0 * dist))
                                    : D - D * std::sqrt(std::abs(thetaEnd - n) / (2.0 * dist));
    out.push_back(c);
  }
  if (d < 0.0) {  // moving down: nodes are met from the highest
    for (std::size_t i = 0, j = out.size(); i + 1 < j; ++i, --j) std::swap(out[i], out[j - 1]);
  }
  return out;
}

}  // namespace gimbalkit
