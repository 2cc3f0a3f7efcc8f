// Table kinematics of the gimbal (issue 14): the attitude at time t is the lookup table's
// two-stage slerp (ERRATA item 2) at the motors' instantaneous angles (theta1(t), theta2(t)), and
// omega_PM_P, omegaPrime_PM_P are its exact time derivatives by the chain rule through the
// interpolation. Any overlap of the two motors' motions is allowed. Pure functions and immutable
// values: no scheduler, no messages.
//
// Cell interpolation (written once, templated on the scalar, cellEp): in cell (a, b) with
// u1 = (theta1 - n1_a)/(n1_a+1 - n1_a), u2 likewise, and q_xy the Euler parameters of the node
// attitudes,
//   qA(u1) = rel0^u1 (x) q00,   rel0 = EP([C_a+1,b][C_a,b]^T)       (first stage, row b)
//   qB(u1) = rel1^u1 (x) q01,   rel1 = EP([C_a+1,b+1][C_a,b+1]^T)   (first stage, row b + 1)
//   qD(u1) = qB (x) qA^-1 (sign chosen so that qD0 >= 0: the short geodesic)
//   q(u1, u2) = qD^u2 (x) qA                                        (second stage)
// with r^u = (cos(u h), sin(u h)/sin(h) r_vec), h = atan2(|r_vec|, r0): exactly LookupTable::dcm's
// slerp(slerp(c00, c10, u1), slerp(c01, c11, u1), u2) in quaternions (equal to round-off,
// tested). Evaluated with Jet2 in (theta1, theta2) it gives [PM] and its first partials, the
// second partials and the mixed partial; then
//   d[PM]/dt = C_1 thetaDot1 + C_2 thetaDot2 = -[omega~][PM],
//   d2[PM]/dt2 = sum_ij C_ij thetaDot_i thetaDot_j + C_1 thetaDDot1 + C_2 thetaDDot2
//              = -[omegaDot~][PM] - [omega~] d[PM]/dt,
// and J_i = vee(-C_i [PM]^T) [rad/rad] are the Jacobian columns, omega_PM_P = J1 thetaDot1 +
// J2 thetaDot2 (P components). omegaPrime_PM_P is the P-frame derivative (the time derivative of
// the P components).
//
// Cubic tables (table_spline.h) give the same partials from their bicubic tip and tilt through
// the two-axis sequence (splineEpPartials), continuous to the second order across node lines.
//
// Breakpoints: omegaPrime jumps where a motor's acceleration jumps (step start, switch, end) and
// where a motor angle crosses a table node (the cell changes, so do the second partials). Inside
// a step of distance d over [t0, t0 + D] the angle is the bang-bang quadratic, so a node n
// strictly between the step's end angles is crossed at (stepNodeCrossings)
//   tau = D sqrt(|n - theta0| / (2 |d|))           if |n - theta0| <= |d|/2,
//   tau = D (1 - sqrt(|theta_e - n| / (2 |d|)))    otherwise.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "math/bang_bang.h"
#include "math/jet2.h"
#include "profiles/lookup_table.h"
#include "profiles/stepper_profile.h"
#include "profiles/table_spline.h"

namespace gimbalkit {

//! Which kinematic model maps the motors' motion to the gimbal's.
enum class GimbalKinematics {
  kStepGeodesic = 0,  //!< the paper's per-step geodesic (ERRATA item 3), sequential only
  kTable = 1,         //!< the table's slerp at the instantaneous angles, exact rates, any overlap
};

//! The constant data of one table cell for the interpolation above.
struct TableCell {
  int a{0};                       //!< motor-1 cell index: nodes n1[a], n1[a + 1]
  int b{0};                       //!< motor-2 cell index
  double n1lo{0.0};               //!< [rad] n1[a]
  double w1{1.0};                 //!< [rad] n1[a + 1] - n1[a]
  double n2lo{0.0};               //!< [rad] n2[b]
  double w2{1.0};                 //!< [rad] n2[b + 1] - n2[b]
  Vec4 q00{1.0, 0.0, 0.0, 0.0};   //!< EP of C[a][b]
  Vec4 q01{1.0, 0.0, 0.0, 0.0};   //!< EP of C[a][b + 1]
  Vec4 rel0{1.0, 0.0, 0.0, 0.0};  //!< EP of C[a + 1][b] C[a][b]^T, beta0 >= 0
  Vec4 rel1{1.0, 0.0, 0.0, 0.0};  //!< EP of C[a + 1][b + 1] C[a][b + 1]^T, beta0 >= 0
  //! rel_k = (cos h_k, sin h_k e_k): half angles and unit axes (e_k = 0 when h_k = 0), so that
  //! rel_k^u = (cos(u h_k), sin(u h_k) e_k) needs no inverse trigonometry per evaluation.
  double h0{0.0};
  double h1{0.0};
  Vec3 e0{Vec3::Zero()};
  Vec3 e1{Vec3::Zero()};
  Vec4 k01{1.0, 0.0, 0.0, 0.0};  //!< q01 (x) q00^-1
};

//! Cell (a, b) of the table, 0 <= a < n1 - 1, 0 <= b < n2 - 1 (throws otherwise).
TableCell tableCell(const LookupTable& table, int a, int b);

//! [rad] below this relative half angle h, r^u uses its series in |r_vec|^2 (smooth at 0).
constexpr double kJetSlerpSmallHalfAngle = 1e-6;

template <typename T>
using Quat = std::array<T, 4>;

//! a (x) b for EPs (S&J Eq. 3.98; as kernels::epCompose), templated on the scalars (a Jet2 and
//! a Jet1 give a Jet2).
template <typename A, typename C>
auto quatCompose(const Quat<A>& a, const Quat<C>& c) -> Quat<decltype(a[0] * c[0])> {
  Quat<decltype(a[0] * c[0])> r;
  r[0] = a[0] * c[0] - (a[1] * c[1] + a[2] * c[2] + a[3] * c[3]);
  // a0 c + c0 a + c x a
  r[1] = a[0] * c[1] + c[0] * a[1] + (c[2] * a[3] - c[3] * a[2]);
  r[2] = a[0] * c[2] + c[0] * a[2] + (c[3] * a[1] - c[1] * a[3]);
  r[3] = a[0] * c[3] + c[0] * a[3] + (c[1] * a[2] - c[2] * a[1]);
  return r;
}

//! r^u for a unit EP r with r0 >= 0: the rotation by u times r's angle about r's axis.
template <typename T>
Quat<T> quatPower(const Quat<T>& r, const T& u) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T s2 = r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
  T c, k;  // cos(u h), sin(u h) / sin(h)
  if (valueOf(s2) < kJetSlerpSmallHalfAngle * kJetSlerpSmallHalfAngle) {  // s2 ~ h^2
    // h^2 = s2 / r0^2 (1 + O(s2)); sin(uh)/sin(h) = u (1 + (1 - u^2) h^2 / 6 + O(h^4)),
    // cos(uh) = 1 - u^2 h^2 / 2 + O(h^4): errors below 1e-24 at h < 1e-6.
    const T h2 = s2 / (r[0] * r[0]);
    c = T(1.0) - 0.5 * (u * u * h2);
    k = u * (T(1.0) + (T(1.0) - u * u) * h2 / 6.0);
  } else {
    const T s = sqrt(s2);
    const T h = atan2(s, r[0]);
    T sn;
    sinCos(u * h, sn, c);
    k = sn / s;
  }
  return Quat<T>{c, k * r[1], k * r[2], k * r[3]};
}

//! a (x) c with a constant c (the same products as quatCompose, fewer of them on jets).
template <typename T>
Quat<T> quatComposeConst(const Quat<T>& a, const Vec4& c) {
  Quat<T> r;
  r[0] = a[0] * c(0) - (a[1] * c(1) + a[2] * c(2) + a[3] * c(3));
  r[1] = a[0] * c(1) + a[1] * c(0) + (a[3] * c(2) - a[2] * c(3));
  r[2] = a[0] * c(2) + a[2] * c(0) + (a[1] * c(3) - a[3] * c(1));
  r[3] = a[0] * c(3) + a[3] * c(0) + (a[2] * c(1) - a[1] * c(2));
  return r;
}

//! (cos(u h), sin(u h) e): the power u of the constant rotation (cos h, sin h e).
template <typename T>
Quat<T> quatPowerConst(const T& u, double h, const Vec3& e) {
  T s, c;
  sinCos(u * h, s, c);
  return Quat<T>{c, s * e(0), s * e(1), s * e(2)};
}

//! The first stage of the cell interpolation at u1 (file comment): qA and qD, which depend on
//! u1 only. With P_k = rel_k^u1, qD = qB (x) qA^-1 = P1 (x) K (x) P0^-1, K = q01 (x) q00^-1
//! (cell.k01) constant, and X (x) (c, -s e) = c X - s X (x) (0, e): fewer jet products than the
//! general composition.
template <typename T>
void cellFirstStage(const TableCell& cell, const T& u1, Quat<T>& qA, Quat<T>& qD) {
  T s0, c0;
  sinCos(u1 * cell.h0, s0, c0);
  const Quat<T> p0{c0, s0 * cell.e0(0), s0 * cell.e0(1), s0 * cell.e0(2)};
  qA = quatComposeConst(p0, cell.q00);
  const Quat<T> x = quatComposeConst(quatPowerConst(u1, cell.h1, cell.e1), cell.k01);
  const Vec4 e0(0.0, cell.e0(0), cell.e0(1), cell.e0(2));
  const Quat<T> xe = quatComposeConst(x, e0);
  qD = Quat<T>{c0 * x[0] - s0 * xe[0], c0 * x[1] - s0 * xe[1], c0 * x[2] - s0 * xe[2],
               c0 * x[3] - s0 * xe[3]};
  if (valueOf(qD[0]) < 0.0) qD = Quat<T>{-qD[0], -qD[1], -qD[2], -qD[3]};
}

//! Euler parameters of the cell interpolation at (u1, u2) (file comment): qD^u2 (x) qA.
template <typename T>
Quat<T> cellEp(const TableCell& cell, const T& u1, const T& u2) {
  Quat<T> qA, qD;
  cellFirstStage(cell, u1, qA, qD);
  return quatCompose(quatPower(qD, u2), qA);
}

//! cellEp with Jet2 in the motor angles (theta1, theta2) [rad], the same values and partials
//! (to round-off) for a third of the work: u1 depends on theta1 only and u2 on theta2 only, so
//! the first stage is carried in Jet1 and only qD^u2 and the last product in Jet2.
Quat<Jet2> cellEpJet(const TableCell& cell, double theta1, double theta2);

//! Row-major DCM entries of a unit EP (S&J Eq. 3.90; as kernels::unitEpToDcm).
template <typename T>
std::array<T, 9> quatToDcmEntries(const Quat<T>& q) {
  const T &b0 = q[0], &b1 = q[1], &b2 = q[2], &b3 = q[3];
  const T p00 = b0 * b0, p11 = b1 * b1, p22 = b2 * b2, p33 = b3 * b3;
  const T p01 = b0 * b1, p02 = b0 * b2, p03 = b0 * b3, p12 = b1 * b2, p13 = b1 * b3, p23 = b2 * b3;
  return {p00 + p11 - p22 - p33, 2.0 * (p12 + p03),     2.0 * (p13 - p02),
          2.0 * (p12 - p03),     p00 - p11 + p22 - p33, 2.0 * (p23 + p01),
          2.0 * (p13 + p02),     2.0 * (p23 - p01),     p00 - p11 - p22 + p33};
}

//! [PM] of the cell at the motor angles (theta1, theta2) [rad] (the double instantiation).
Mat3 cellDcmAt(const TableCell& cell, double theta1, double theta2);

//! [PM] and its partials in the motor angles [1/rad, 1/rad^2] at one point.
struct TableAttitudePartials {
  Mat3 dcm_PM{Mat3::Identity()};
  Vec4 beta_PM{1.0, 0.0, 0.0, 0.0};  //!< EP of dcm_PM (the interpolation's own)
  Mat3 d1{Mat3::Zero()};             //!< d[PM]/dtheta1
  Mat3 d2{Mat3::Zero()};             //!< d[PM]/dtheta2
  Mat3 d11{Mat3::Zero()};
  Mat3 d12{Mat3::Zero()};
  Mat3 d22{Mat3::Zero()};
};

//! The Jet2 instantiation of the cell at (theta1, theta2).
TableAttitudePartials cellPartials(const TableCell& cell, double theta1, double theta2);

//! Both motors' angle, rate and acceleration at one instant.
struct MotorPairKinematics {
  double theta[2]{0.0, 0.0};      //!< [rad]
  double thetaDot[2]{0.0, 0.0};   //!< [rad/s]
  double thetaDDot[2]{0.0, 0.0};  //!< [rad/s^2]
};

//! The gimbal's prescribed rotation and Jacobian columns at one instant.
struct GimbalMotionState {
  RotationState rotation{};  //!< [PM], sigma_PM, omega_PM_P, omegaPrime_PM_P
  Vec3 J1_P{Vec3::Zero()};   //!< [rad/rad] d omega_PM_P / d thetaDot1, P components
  Vec3 J2_P{Vec3::Zero()};   //!< [rad/rad] d omega_PM_P / d thetaDot2
  MotorPairKinematics motors{};
};

//! The Euler parameters beta_PM of the interpolation and their partials in the motor angles.
struct TableEpPartials {
  Vec4 beta{1.0, 0.0, 0.0, 0.0};
  Vec4 b1{Vec4::Zero()};  //!< d beta / d theta1 [1/rad]
  Vec4 b2{Vec4::Zero()};
  Vec4 b11{Vec4::Zero()};
  Vec4 b12{Vec4::Zero()};
  Vec4 b22{Vec4::Zero()};
};
TableEpPartials cellEpPartials(const TableCell& cell, double theta1, double theta2);

//! Euler parameters of the two-axis attitude [PM] = C_j(b) C_i(a) (i != j in 1..3): with
//! (ca, sa) = (cos, sin)(a/2), (cb, sb) likewise and eps the Levi-Civita symbol of (i, j, k),
//! beta_0 = ca cb, beta_i = sa cb, beta_j = ca sb, beta_k = eps sa sb (the EP of C_i(a) is
//! (ca, sa e_i); composed as quatCompose). Templated on the scalar (Jet2: exact partials).
template <typename T>
Quat<T> euler2Ep(int i, int j, const T& a, const T& b) {
  T sa, ca, sb, cb;
  sinCos(0.5 * a, sa, ca);
  sinCos(0.5 * b, sb, cb);
  const int k = 6 - i - j;
  const double eps = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  Quat<T> q;
  q[0] = ca * cb;
  q[static_cast<std::size_t>(i)] = sa * cb;
  q[static_cast<std::size_t>(j)] = ca * sb;
  q[static_cast<std::size_t>(k)] = eps * (sa * sb);
  return q;
}

//! The cubic interpolation's EP and their partials in the motor angles at (theta1, theta2) [rad]
//! in `cell`: the bicubics' tip and tilt jets (splineCellAngleJets) through euler2Ep with the
//! table's sequence (eulerI, eulerJ).
TableEpPartials splineEpPartials(const SplineCell& cell, int eulerI, int eulerJ, double theta1,
                                 double theta2);

//! Rotation from the EP partials and the motor rates. With betaDot = 1/2 [B(beta)] omega (S&J
//! Eq. 3.104, omega in P components) and [B(beta)]^T beta = 0 for a unit beta:
//! omega = 2 [B(beta)]^T betaDot, omegaDot = 2 [B(beta)]^T betaDDot ([B(betaDot)]^T betaDot = 0),
//! J_i = 2 [B(beta)]^T d beta / d theta_i; betaDot = b1 thetaDot1 + b2 thetaDot2, betaDDot =
//! b11 thetaDot1^2 + 2 b12 thetaDot1 thetaDot2 + b22 thetaDot2^2 + b1 thetaDDot1 + b2 thetaDDot2.
//! Equal to the DCM form above (vee(-C' C^T), ...) to round-off. A motor at a hard stop
//! (clamped) is passed with zero rates.
GimbalMotionState tableMotion(const TableEpPartials& p, const MotorPairKinematics& m);

//! A node crossed strictly inside a step.
struct NodeCrossing {
  int node{0};      //!< index in the motor's node list
  double tau{0.0};  //!< [s] time since the step's start (closed form above)
};
//! [rad] a node within this of a step's start or end angle counts as that end (no crossing).
constexpr double kCrossingNodeSnap = 1e-9;

//! Nodes crossed strictly inside the step from thetaStart to thetaEnd over duration [ns], in
//! time order, with their instants.
std::vector<NodeCrossing> stepNodeCrossings(const std::vector<double>& nodes, double thetaStart,
                                            double thetaEnd, uint64_t duration);

}  // namespace gimbalkit
