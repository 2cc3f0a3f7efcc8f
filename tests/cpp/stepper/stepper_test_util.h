// Shared constants and helpers of the stepper tests.
#pragma once

#include <cmath>
#include <cstdint>

#include "../common_test_util.h"

namespace gimbalkit::test {

inline constexpr double kTolClosedForm = 1e-12;
inline constexpr double kDeg = M_PI / 180.0;
inline constexpr uint64_t kSec = 1000000000ULL;
inline constexpr uint64_t kMs = 1000000ULL;

}  // namespace gimbalkit::test
