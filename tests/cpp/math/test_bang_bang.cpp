#include <gtest/gtest.h>

#include "math/bang_bang.h"

namespace gimbalkit {
namespace {

constexpr double kTolClosedForm = 1e-12;

TEST(BangBang, EndsAtDistanceAtRest) {
  const BangBangState s = bangBang(2.0, 1.0, 1.0, Limit::kLeft);
  EXPECT_NEAR(s.x, 2.0, kTolClosedForm);
  EXPECT_NEAR(s.xDot, 0.0, kTolClosedForm);
  EXPECT_DOUBLE_EQ(s.xDDot, -8.0);
}

}  // namespace
}  // namespace gimbalkit
