// Explicit Runge-Kutta methods as data: a Butcher tableau and one generic step.
#pragma once

#include <array>
#include <cstddef>

namespace gimbalkit {

//! Explicit S-stage Runge-Kutta method: stage i is evaluated at t + c[i] h on
//! x + h sum_{j<i} a[i][j] k_j; the step is x + h sum_i b[i] k_i. a must be strictly lower
//! triangular.
template <int S>
struct ButcherTableau {
  std::array<std::array<double, S>, S> a{};
  std::array<double, S> b{};
  std::array<double, S> c{};
};

//! The classical fourth-order method.
inline constexpr ButcherTableau<4> kRk4Tableau{{{{{0.0, 0.0, 0.0, 0.0}},
                                                 {{0.5, 0.0, 0.0, 0.0}},
                                                 {{0.0, 0.5, 0.0, 0.0}},
                                                 {{0.0, 0.0, 1.0, 0.0}}}},
                                               {{1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0}},
                                               {{0.0, 0.5, 0.5, 1.0}}};

//! One explicit step of size h from x. f(i, x_i) returns the derivative at stage i (the caller
//! knows the stage time t + c[i] h and, at c = 0 or 1, which one-sided limit to use). Vec is any
//! vector type with + and scalar *.
template <int S, typename Vec, typename F>
Vec explicitRkStep(const ButcherTableau<S>& tableau, F&& f, const Vec& x, double h) {
  std::array<Vec, S> k;  // each written before it is read
  Vec sum = x;
  for (int i = 0; i < S; ++i) {
    Vec xi = x;
    for (int j = 0; j < i; ++j) {
      if (tableau.a[i][j] != 0.0) xi = xi + (h * tableau.a[i][j]) * k[j];
    }
    k[i] = f(i, xi);
    sum = sum + (h * tableau.b[i]) * k[i];
  }
  return sum;
}

//! out = x + s k, as out = x; out += s k (a vector type may overload it with one pass).
template <typename Vec>
void rkAssignScaledSum(Vec& out, const Vec& x, double s, const Vec& k) {
  out = x;
  out += s * k;
}

//! x += w[0] k[0]; ...; x += w[S-1] k[S-1], in that order (a vector type may overload it with
//! one pass that rounds the same way).
template <std::size_t S, typename Vec>
void rkAccumulate(Vec& x, const std::array<double, S>& w, const std::array<Vec*, S>& k) {
  for (std::size_t i = 0; i < S; ++i) x += w[i] * *k[i];
}

//! The same step in place, with caller-owned storage (no allocation for dynamic vectors once
//! sized): stage i writes the derivative at x_i into *k[i] by f(i, x_i, *k[i]); xi is scratch
//! (the first stage reads x itself). The arithmetic is that of explicitRkStep, operation for
//! operation.
template <int S, typename Vec, typename F>
void explicitRkStepInPlace(const ButcherTableau<S>& tableau, F&& f, Vec& x, double h, Vec& xi,
                           const std::array<Vec*, S>& k) {
  f(0, static_cast<const Vec&>(x), *k[0]);  // a[0][*] = 0: the first stage is at x
  for (int i = 1; i < S; ++i) {
    bool first = true;
    for (int j = 0; j < i; ++j) {
      const double a = tableau.a[i][j];
      if (a == 0.0) continue;
      if (first) {
        rkAssignScaledSum(xi, static_cast<const Vec&>(x), h * a, static_cast<const Vec&>(*k[j]));
      } else {
        xi += (h * a) * *k[j];
      }
      first = false;
    }
    if (first) xi = x;  // a row of zeros
    f(i, static_cast<const Vec&>(xi), *k[i]);
  }
  std::array<double, S> w;
  for (int i = 0; i < S; ++i) w[static_cast<std::size_t>(i)] = h * tableau.b[i];
  rkAccumulate(x, w, k);
}

}  // namespace gimbalkit
