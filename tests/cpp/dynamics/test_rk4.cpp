#include <gtest/gtest.h>

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "dynamics/rk4.h"

namespace gimbalkit {
namespace {

constexpr double kTolClosedForm = 1e-15;

using V1 = Eigen::Matrix<double, 1, 1>;

TEST(ButcherTableau, Rk4IsConsistent) {
  double bSum = 0.0;
  for (int i = 0; i < 4; ++i) {
    bSum += kRk4Tableau.b[i];
    double aSum = 0.0;
    for (int j = 0; j < 4; ++j) {
      aSum += kRk4Tableau.a[i][j];
      if (j >= i) {
        EXPECT_EQ(kRk4Tableau.a[i][j], 0.0) << "explicit: a must be strictly lower";
      }
    }
    EXPECT_NEAR(aSum, kRk4Tableau.c[i], kTolClosedForm) << "row " << i;
  }
  EXPECT_NEAR(bSum, 1.0, kTolClosedForm);
}

TEST(ButcherTableau, Rk4StepOfExponentialIsItsTaylorPolynomial) {
  // y' = y: one RK4 step multiplies by 1 + h + h^2/2 + h^3/6 + h^4/24 exactly.
  for (double h : {0.1, 0.5, 1.3}) {
    const V1 y = explicitRkStep(kRk4Tableau, [](int, const V1& x) { return x; }, V1(2.0), h);
    const double expected = 2.0 * (1.0 + h + h * h / 2 + h * h * h / 6 + h * h * h * h / 24);
    EXPECT_NEAR(y(0), expected, kTolClosedForm * 8);
  }
}

TEST(ButcherTableau, Rk4IntegratesCubicsInTimeExactly) {
  // y' = t^3 on [t0, t0 + h]: Simpson's rule is exact for cubics.
  const double t0 = 0.7, h = 0.9;
  auto f = [&](int i, const V1&) {
    const double t = t0 + kRk4Tableau.c[i] * h;
    return V1(t * t * t);
  };
  const V1 y = explicitRkStep(kRk4Tableau, f, V1(0.0), h);
  const double t1 = t0 + h;
  EXPECT_NEAR(y(0), (t1 * t1 * t1 * t1 - t0 * t0 * t0 * t0) / 4, kTolClosedForm * 8);
}

TEST(ButcherTableau, Rk4ConvergesAtOrderFour) {
  // y' = -y^2 + cos(y), y(0) = 0.3 on [0, 2]; reference with a 16x finer step.
  auto f = [](int, const V1& x) { return V1(-x(0) * x(0) + std::cos(x(0))); };
  auto run = [&](int n) {
    V1 y(0.3);
    for (int i = 0; i < n; ++i) y = explicitRkStep(kRk4Tableau, f, y, 2.0 / n);
    return y(0);
  };
  const double ref = run(1280);
  const double e1 = std::abs(run(20) - ref), e2 = std::abs(run(40) - ref);
  EXPECT_GT(e1 / e2, 14.0);
  EXPECT_LT(e1 / e2, 18.0);
}

// A vector type with rk4.h's one-pass hooks, as hub_step.cpp gives HubStepVector.
struct Hooked {
  Eigen::Vector3d v{Eigen::Vector3d::Zero()};
  int assigns{0};  // how many times the hooks ran
};
struct ScaledHooked {
  double s;
  const Hooked* x;
};
ScaledHooked operator*(double s, const Hooked& x) { return {s, &x}; }
Hooked& operator+=(Hooked& a, const ScaledHooked& b) {
  a.v += b.s * b.x->v;
  return a;
}
void rkAssignScaledSum(Hooked& out, const Hooked& x, double s, const Hooked& k) {
  out.v = x.v + s * k.v;
  ++out.assigns;
}
void rkAccumulate(Hooked& x, const std::array<double, 4>& w, const std::array<Hooked*, 4>& k) {
  x.v = x.v + w[0] * k[0]->v + w[1] * k[1]->v + w[2] * k[2]->v + w[3] * k[3]->v;
  ++x.assigns;
}

TEST(ButcherTableau, InPlaceStepEqualsTheExplicitStepBitForBit) {
  // A nonlinear system; the in-place step, generic and with the one-pass hooks, rounds as
  // explicitRkStep does.
  using V3 = Eigen::Vector3d;
  auto g = [](int i, const V3& x) {
    return V3(std::sin(x(1)) - 0.3 * x(0) * x(2), x(0) * x(0) - std::cos(x(2)) + i,
              std::exp(-x(1)) * x(0));
  };
  V3 ref(0.3, -1.1, 2.7), generic = ref;
  Hooked hooked;
  hooked.v = ref;
  V3 xi, k1, k2, k3, k4;
  Hooked hxi, h1, h2, h3, h4;
  for (int step = 0; step < 50; ++step) {
    const double h = 0.01 + 0.003 * step;
    ref = explicitRkStep(kRk4Tableau, g, ref, h);
    explicitRkStepInPlace(
        kRk4Tableau, [&](int i, const V3& x, V3& d) { d = g(i, x); }, generic, h, xi,
        {&k1, &k2, &k3, &k4});
    explicitRkStepInPlace(
        kRk4Tableau, [&](int i, const Hooked& x, Hooked& d) { d.v = g(i, x.v); }, hooked, h, hxi,
        {&h1, &h2, &h3, &h4});
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(generic(j), ref(j)) << "step " << step;
      EXPECT_EQ(hooked.v(j), ref(j)) << "step " << step;
    }
  }
  EXPECT_EQ(hooked.assigns, 50);  // rkAccumulate's overload, once a step
  EXPECT_EQ(hxi.assigns, 150);    // rkAssignScaledSum's, for stages 2, 3, 4
}

}  // namespace
}  // namespace gimbalkit
