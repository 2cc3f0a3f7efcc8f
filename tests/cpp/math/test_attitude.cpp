#include <gtest/gtest.h>

#include "math/attitude.h"

namespace gimbalkit {
namespace {

constexpr double kTolClosedForm = 1e-12;

TEST(Attitude, Euler12RoundTrip) {
  const Vec2 ab = dcmToEuler2(1, 2, euler2ToDcm(1, 2, 0.3, -0.2));
  EXPECT_NEAR(ab(0), 0.3, kTolClosedForm);
  EXPECT_NEAR(ab(1), -0.2, kTolClosedForm);
}

}  // namespace
}  // namespace gimbalkit
