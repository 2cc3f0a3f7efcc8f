#include "framework/sim_time.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#if !defined(__SIZEOF_INT128__)
#error "sim_time.cpp needs a compiler with unsigned __int128 (gcc or clang)"
#endif

namespace gimbalkit {
namespace {

__extension__ typedef unsigned __int128 U128;

constexpr uint64_t kU64Max = std::numeric_limits<uint64_t>::max();

std::string show(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

int bitLength(U128 v) {
  int n = 0;
  while (v != 0) {
    v >>= 1;
    ++n;
  }
  return n;
}

}  // namespace

uint64_t unitsToNanos(double value, uint64_t nanosPerUnit, const char* name) {
  if (std::isnan(value) || std::isinf(value) || value < 0.0) {
    throw std::invalid_argument(std::string(name) + " = " + show(value) +
                                ": expected a finite value >= 0");
  }
  if (nanosPerUnit == 0) {
    throw std::invalid_argument("unitsToNanos: nanosPerUnit must be > 0");
  }
  if (value == 0.0) return 0;
  // value = mant * 2^exp exactly, mant < 2^53.
  int exp = 0;
  const double frac = std::frexp(value, &exp);  // value = frac * 2^exp, frac in [0.5, 1)
  const auto mant = static_cast<uint64_t>(std::ldexp(frac, 53));
  exp -= 53;
  const U128 product = static_cast<U128>(mant) * nanosPerUnit;  // < 2^117: exact
  const std::string tooLarge =
      std::string(name) + " = " + show(value) + ": too large, the result exceeds 2^64 - 1 ns";
  U128 result = 0;
  if (exp >= 0) {
    if (bitLength(product) + exp > 64) throw std::invalid_argument(tooLarge);
    result = product << exp;
  } else {
    const int shift = -exp;
    if (shift >= 120) return 0;  // value * nanosPerUnit < 2^-3: rounds to 0
    const U128 q = product >> shift;
    const U128 rem = product - (q << shift);
    const U128 half = static_cast<U128>(1) << (shift - 1);
    result = q;
    if (rem > half || (rem == half && (q & 1) != 0)) ++result;
  }
  if (result > kU64Max) throw std::invalid_argument(tooLarge);
  return static_cast<uint64_t>(result);
}

double nanosToUnits(uint64_t nanos, uint64_t nanosPerUnit) {
  if (nanosPerUnit == 0) {
    throw std::invalid_argument("nanosToUnits: nanosPerUnit must be > 0");
  }
  if (nanos == 0) return 0.0;
  // Both operands exact in a double: IEEE division is then correctly rounded already.
  constexpr uint64_t kExactInDouble = uint64_t{1} << 53;
  if (nanos < kExactInDouble && nanosPerUnit < kExactInDouble) {
    return static_cast<double>(nanos) / static_cast<double>(nanosPerUnit);
  }
  // num = nanos * 2^s with 127 bits; q = floor(num / d) keeps >= 64 significant bits.
  const int s = 127 - bitLength(nanos);
  const U128 num = static_cast<U128>(nanos) << s;
  const U128 q = num / nanosPerUnit;
  const bool sticky = (num % nanosPerUnit) != 0;
  // Round q (with the sticky remainder) to 53 significant bits, ties to even.
  const int drop = bitLength(q) - 53;
  U128 mant = q;
  if (drop > 0) {
    mant = q >> drop;
    const U128 rem = q - (mant << drop);
    const U128 half = static_cast<U128>(1) << (drop - 1);
    if (rem > half || (rem == half && (sticky || (mant & 1) != 0))) ++mant;
  }
  return std::ldexp(static_cast<double>(static_cast<uint64_t>(mant)), (drop > 0 ? drop : 0) - s);
}

}  // namespace gimbalkit
