// Unchecked, inline attitude kernels for hot loops whose inputs are finite (and, for EPs, unit)
// by construction, e.g. validated once at setup. Same conventions as math/attitude.h, whose
// checked functions call these after their checks.
#pragma once

#include <Eigen/Geometry>

#include "math/attitude.h"

namespace gimbalkit {
namespace kernels {

//! [C(sigma)] = I + (8 [s~]^2 - 4 (1 - s^2) [s~]) / (1 + s^2)^2 (S&J Eq. 3.153), expanded.
inline Mat3 mrpToDcm(const Vec3& s) {
  const double s1 = s(0), s2 = s(1), s3 = s(2);
  const double q = s1 * s1 + s2 * s2 + s3 * s3;
  const double d = 1.0 / ((1.0 + q) * (1.0 + q));
  const double a = 8.0 * d, b = 4.0 * (1.0 - q) * d;
  // [s~]^2 = s s^T - q I.
  Mat3 m;
  m(0, 0) = 1.0 + a * (s1 * s1 - q);
  m(1, 1) = 1.0 + a * (s2 * s2 - q);
  m(2, 2) = 1.0 + a * (s3 * s3 - q);
  m(0, 1) = a * s1 * s2 + b * s3;
  m(1, 0) = a * s1 * s2 - b * s3;
  m(0, 2) = a * s1 * s3 - b * s2;
  m(2, 0) = a * s1 * s3 + b * s2;
  m(1, 2) = a * s2 * s3 + b * s1;
  m(2, 1) = a * s2 * s3 - b * s1;
  return m;
}

//! sigmaDot = 1/4 [B(sigma)] omega = 1/4 ((1 - s^2) omega + 2 s x omega + 2 s (s . omega)).
inline Vec3 mrpRate(const Vec3& s, const Vec3& w) {
  return 0.25 * ((1.0 - s.squaredNorm()) * w + 2.0 * s.cross(w) + (2.0 * s.dot(w)) * s);
}

//! DCM of a unit EP (S&J Eq. 3.90).
inline Mat3 unitEpToDcm(const Vec4& b) {
  const double b0 = b(0), b1 = b(1), b2 = b(2), b3 = b(3);
  Mat3 m;
  m << b0 * b0 + b1 * b1 - b2 * b2 - b3 * b3, 2.0 * (b1 * b2 + b0 * b3), 2.0 * (b1 * b3 - b0 * b2),
      2.0 * (b1 * b2 - b0 * b3), b0 * b0 - b1 * b1 + b2 * b2 - b3 * b3, 2.0 * (b2 * b3 + b0 * b1),
      2.0 * (b1 * b3 + b0 * b2), 2.0 * (b2 * b3 - b0 * b1), b0 * b0 - b1 * b1 - b2 * b2 + b3 * b3;
  return m;
}

//! beta_FN = beta_FB (x) beta_BN.
inline Vec4 epCompose(const Vec4& bFB, const Vec4& bBN) {
  const double a0 = bFB(0), c0 = bBN(0);
  const Vec3 a = bFB.tail<3>(), c = bBN.tail<3>();
  Vec4 out;
  out(0) = a0 * c0 - a.dot(c);
  out.tail<3>() = a0 * c + c0 * a + c.cross(a);
  return out;
}

//! EP of an MRP: (1 - s^2, 2 s) / (1 + s^2).
inline Vec4 mrpToEp(const Vec3& s) {
  const double q = s.squaredNorm(), d = 1.0 / (1.0 + q);
  Vec4 b;
  b << (1.0 - q) * d, (2.0 * d) * s;
  return b;
}

//! Short-set MRP of a unit EP: the vector part over 1 + |beta0| (sign taken from beta0).
inline Vec3 epToMrp(const Vec4& b) {
  return b(0) < 0.0 ? Vec3(-b.tail<3>() / (1.0 - b(0))) : Vec3(b.tail<3>() / (1.0 + b(0)));
}

}  // namespace kernels
}  // namespace gimbalkit
