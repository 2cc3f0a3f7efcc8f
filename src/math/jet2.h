// A second-order jet in two variables: a value f(x1, x2) with its first partials f_1, f_2 and its
// second partials f_11, f_12, f_22 at one point, carried exactly through arithmetic and the
// elementary functions (forward-mode automatic differentiation to second order). Used to
// differentiate the lookup table's two-stage slerp in the motor angles
// (profiles/table_kinematics.h): the interpolation is written once, templated on the scalar, and
// evaluated with double (the value) or Jet2 (value and partials).
//
// Rules (f, g jets; phi a scalar function): (f g)_i = f_i g + f g_i,
// (f g)_ij = f_ij g + f_i g_j + f_j g_i + f g_ij; phi(f)_i = phi'(f) f_i,
// phi(f)_ij = phi''(f) f_i f_j + phi'(f) f_ij. Index order of the second partials: 11, 12, 22.
#pragma once

#include <cmath>

namespace gimbalkit {

struct Jet2 {
  double v{0.0};               //!< value
  double d[2]{0.0, 0.0};       //!< first partials f_1, f_2
  double h[3]{0.0, 0.0, 0.0};  //!< second partials f_11, f_12, f_22

  Jet2() = default;
  //! A constant (all partials zero).
  Jet2(double value) : v(value) {}  // NOLINT: implicit, so constants mix with jets
  //! The independent variable x_k (k = 0 or 1) at value.
  static Jet2 variable(int k, double value) {
    Jet2 j(value);
    j.d[k] = 1.0;
    return j;
  }
};

//! phi(f) from phi(f.v), phi'(f.v), phi''(f.v).
inline Jet2 chain(const Jet2& f, double p0, double p1, double p2) {
  Jet2 r(p0);
  r.d[0] = p1 * f.d[0];
  r.d[1] = p1 * f.d[1];
  r.h[0] = p2 * f.d[0] * f.d[0] + p1 * f.h[0];
  r.h[1] = p2 * f.d[0] * f.d[1] + p1 * f.h[1];
  r.h[2] = p2 * f.d[1] * f.d[1] + p1 * f.h[2];
  return r;
}

inline Jet2 operator+(const Jet2& a, const Jet2& b) {
  Jet2 r(a.v + b.v);
  for (int i = 0; i < 2; ++i) r.d[i] = a.d[i] + b.d[i];
  for (int i = 0; i < 3; ++i) r.h[i] = a.h[i] + b.h[i];
  return r;
}
inline Jet2 operator-(const Jet2& a, const Jet2& b) {
  Jet2 r(a.v - b.v);
  for (int i = 0; i < 2; ++i) r.d[i] = a.d[i] - b.d[i];
  for (int i = 0; i < 3; ++i) r.h[i] = a.h[i] - b.h[i];
  return r;
}
inline Jet2 operator-(const Jet2& a) { return Jet2(0.0) - a; }
inline Jet2 operator*(const Jet2& a, const Jet2& b) {
  Jet2 r(a.v * b.v);
  r.d[0] = a.d[0] * b.v + a.v * b.d[0];
  r.d[1] = a.d[1] * b.v + a.v * b.d[1];
  r.h[0] = a.h[0] * b.v + 2.0 * a.d[0] * b.d[0] + a.v * b.h[0];
  r.h[1] = a.h[1] * b.v + a.d[0] * b.d[1] + a.d[1] * b.d[0] + a.v * b.h[1];
  r.h[2] = a.h[2] * b.v + 2.0 * a.d[1] * b.d[1] + a.v * b.h[2];
  return r;
}
inline Jet2 operator*(double s, const Jet2& a) {
  Jet2 r(s * a.v);
  for (int i = 0; i < 2; ++i) r.d[i] = s * a.d[i];
  for (int i = 0; i < 3; ++i) r.h[i] = s * a.h[i];
  return r;
}
inline Jet2 operator*(const Jet2& a, double s) { return s * a; }
//! 1 / f: phi' = -1/f^2, phi'' = 2/f^3.
inline Jet2 reciprocal(const Jet2& f) {
  const double i = 1.0 / f.v;
  return chain(f, i, -i * i, 2.0 * i * i * i);
}
inline Jet2 operator/(const Jet2& a, const Jet2& b) { return a * reciprocal(b); }
inline Jet2 operator/(const Jet2& a, double s) { return (1.0 / s) * a; }

inline Jet2 sqrt(const Jet2& f) {
  const double s = std::sqrt(f.v);
  return chain(f, s, 0.5 / s, -0.25 / (s * f.v));
}
inline Jet2 sin(const Jet2& f) {
  const double s = std::sin(f.v), c = std::cos(f.v);
  return chain(f, s, c, -s);
}
inline Jet2 cos(const Jet2& f) {
  const double s = std::sin(f.v), c = std::cos(f.v);
  return chain(f, c, -s, -c);
}
//! sin(f) and cos(f) together (one std::sin and one std::cos).
inline void sinCos(const Jet2& f, Jet2& sOut, Jet2& cOut) {
  const double s = std::sin(f.v), c = std::cos(f.v);
  sOut = chain(f, s, c, -s);
  cOut = chain(f, c, -s, -c);
}
inline void sinCos(double f, double& sOut, double& cOut) {
  sOut = std::sin(f);
  cOut = std::cos(f);
}
//! atan2(y, x): d = (x dy - y dx) / r2, r2 = x^2 + y^2, differentiated once more as a quotient.
inline Jet2 atan2(const Jet2& y, const Jet2& x) {
  const Jet2 r2 = x * x + y * y;
  Jet2 r(std::atan2(y.v, x.v));
  // numerator n_i = x y_i - y x_i and its partials n_ij = x_j y_i + x y_ij - y_j x_i - y x_ij
  double n[2];
  for (int i = 0; i < 2; ++i) n[i] = x.v * y.d[i] - y.v * x.d[i];
  r.d[0] = n[0] / r2.v;
  r.d[1] = n[1] / r2.v;
  const int idx[3][2] = {{0, 0}, {0, 1}, {1, 1}};
  for (int k = 0; k < 3; ++k) {
    const int i = idx[k][0], j = idx[k][1];
    const double nij = x.d[j] * y.d[i] + x.v * y.h[k] - y.d[j] * x.d[i] - y.v * x.h[k];
    r.h[k] = (nij * r2.v - n[i] * r2.d[j]) / (r2.v * r2.v);
  }
  return r;
}

//! A second-order jet in one variable (value, first and second derivative): the parts of a
//! two-variable computation that depend on x1 only, carried at a third of Jet2's cost. A Jet1
//! is the Jet2 with d[1] = h[1] = h[2] = 0 (toJet2); mixed products give Jet2.
struct Jet1 {
  double v{0.0};   //!< value
  double d{0.0};   //!< f_1
  double dd{0.0};  //!< f_11

  Jet1() = default;
  Jet1(double value) : v(value) {}  // NOLINT: implicit, so constants mix with jets
  Jet1(double value, double first, double second) : v(value), d(first), dd(second) {}
};

inline Jet1 chain(const Jet1& f, double p0, double p1, double p2) {
  return {p0, p1 * f.d, p2 * f.d * f.d + p1 * f.dd};
}
inline Jet1 operator+(const Jet1& a, const Jet1& b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
inline Jet1 operator-(const Jet1& a, const Jet1& b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
inline Jet1 operator-(const Jet1& a) { return {-a.v, -a.d, -a.dd}; }
inline Jet1 operator*(const Jet1& a, const Jet1& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}
inline Jet1 operator*(double s, const Jet1& a) { return {s * a.v, s * a.d, s * a.dd}; }
inline Jet1 operator*(const Jet1& a, double s) { return s * a; }
inline Jet1 reciprocal(const Jet1& f) {
  const double i = 1.0 / f.v;
  return chain(f, i, -i * i, 2.0 * i * i * i);
}
inline Jet1 operator/(const Jet1& a, const Jet1& b) { return a * reciprocal(b); }
inline Jet1 sqrt(const Jet1& f) {
  const double s = std::sqrt(f.v);
  return chain(f, s, 0.5 / s, -0.25 / (s * f.v));
}
inline void sinCos(const Jet1& f, Jet1& sOut, Jet1& cOut) {
  const double s = std::sin(f.v), c = std::cos(f.v);
  sOut = chain(f, s, c, -s);
  cOut = chain(f, c, -s, -c);
}
//! atan2(y, x): d = n / r2 with n = x y' - y x', r2 = x^2 + y^2; dd = (n' r2 - n r2') / r2^2
//! with n' = x y'' - y x''.
inline Jet1 atan2(const Jet1& y, const Jet1& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  const double n = x.v * y.d - y.v * x.d;
  const double nP = x.v * y.dd - y.v * x.dd;
  const double r2P = 2.0 * (x.v * x.d + y.v * y.d);
  return {std::atan2(y.v, x.v), n / r2, (nP * r2 - n * r2P) / (r2 * r2)};
}
//! The Jet2 of a Jet1 (x1 its variable).
inline Jet2 toJet2(const Jet1& f) {
  Jet2 r(f.v);
  r.d[0] = f.d;
  r.h[0] = f.dd;
  return r;
}
//! a b for a Jet2 a and a Jet1 b: Jet2's product with b's x2 partials zero.
inline Jet2 operator*(const Jet2& a, const Jet1& b) {
  Jet2 r(a.v * b.v);
  r.d[0] = a.d[0] * b.v + a.v * b.d;
  r.d[1] = a.d[1] * b.v;
  r.h[0] = a.h[0] * b.v + 2.0 * a.d[0] * b.d + a.v * b.dd;
  r.h[1] = a.h[1] * b.v + a.d[1] * b.d;
  r.h[2] = a.h[2] * b.v;
  return r;
}
inline Jet2 operator*(const Jet1& b, const Jet2& a) { return a * b; }

inline double valueOf(const Jet1& x) { return x.v; }

//! The value of a scalar (identity for double).
inline double valueOf(double x) { return x; }
inline double valueOf(const Jet2& x) { return x.v; }

}  // namespace gimbalkit
