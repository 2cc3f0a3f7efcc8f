// Conversions between seconds (double) and scheduler time (uint64_t nanoseconds), exact:
// sec2nano returns the exact real value x * 1e9 rounded to the nearest integer (ties to even),
// not llround(x * 1e9), whose product is itself rounded; nano2sec returns the double nearest to
// n / 1e9. Negative, NaN, infinite or too large inputs throw std::invalid_argument.
#pragma once

#include <cstdint>

namespace gimbalkit {

constexpr uint64_t kNanosPerSec = 1000000000ULL;
constexpr uint64_t kNanosPerMin = 60ULL * kNanosPerSec;
constexpr uint64_t kNanosPerHour = 3600ULL * kNanosPerSec;
constexpr uint64_t kNanosPerDay = 86400ULL * kNanosPerSec;

//! round_half_even(value * nanosPerUnit) for a value in units of nanosPerUnit ns; throws unless
//! value is finite, >= 0 and the result fits in uint64_t. `name` names the input in errors.
uint64_t unitsToNanos(double value, uint64_t nanosPerUnit, const char* name = "value");
//! The double nearest to nanos / nanosPerUnit (ties to even). nanosPerUnit must be > 0.
double nanosToUnits(uint64_t nanos, uint64_t nanosPerUnit);

//! [s] -> [ns], correctly rounded (ties to even).
inline uint64_t sec2nano(double seconds) { return unitsToNanos(seconds, kNanosPerSec, "seconds"); }
//! [ns] -> [s], correctly rounded (below 2^53 ns, about 104 days, one IEEE division, inline).
inline double nano2sec(uint64_t nanos) {
  return nanos < (uint64_t{1} << 53)
             ? static_cast<double>(nanos) / static_cast<double>(kNanosPerSec)
             : nanosToUnits(nanos, kNanosPerSec);
}

}  // namespace gimbalkit
