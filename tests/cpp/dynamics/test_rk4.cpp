#include <gtest/gtest.h>

#include <Eigen/Core>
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

}  // namespace
}  // namespace gimbalkit
