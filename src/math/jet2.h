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

//! The value of a scalar (identity for double).
inline double valueOf(double x) { return x; }
inline double valueOf(const Jet2& x) { return x.v; }

}  // namespace gimbalkit
