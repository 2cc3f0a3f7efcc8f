// Explicit Runge-Kutta methods as data: a Butcher tableau and one generic step.
#pragma once

#include <array>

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

//! The same step in place, with caller-owned storage (no allocation for dynamic vectors once
//! sized): stage i writes the derivative at x_i into *k[i] by f(i, x_i, *k[i]); xi is scratch.
//! The arithmetic is that of explicitRkStep, operation for operation.
template <int S, typename Vec, typename F>
void explicitRkStepInPlace(const ButcherTableau<S>& tableau, F&& f, Vec& x, double h, Vec& xi,
                           const std::array<Vec*, S>& k) {
  for (int i = 0; i < S; ++i) {
    xi = x;
    for (int j = 0; j < i; ++j) {
      if (tableau.a[i][j] != 0.0) xi += (h * tableau.a[i][j]) * *k[j];
    }
    f(i, static_cast<const Vec&>(xi), *k[i]);
  }
  for (int i = 0; i < S; ++i) x += (h * tableau.b[i]) * *k[i];
}

}  // namespace gimbalkit
