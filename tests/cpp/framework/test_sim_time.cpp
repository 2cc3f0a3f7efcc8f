// sec2nano / nano2sec against exact references computed with Python's fractions.Fraction:
// round(Fraction(x) * 10**9) (ties to even) and n / 10**9 (Python's correctly rounded int
// division). "naive wrong" marks inputs where llround(x * 1e9) or double(n) / 1e9 is off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>

#include "framework/sim_time.h"

namespace gimbalkit {
namespace {

struct SecCase {
  double seconds;
  uint64_t nanos;
};

// clang-format off
const SecCase kSecCases[] = {
    {0x1.999999999999ap-4, 100000000ULL},  // 0.1
    {0x1.3333333333333p-2, 300000000ULL},  // 0.3
    {0x1.12e0be826d695p-30, 1ULL},  // 1e-09
    {0x1.c203333333333p+11, 3600100000000ULL},  // 3600.1
    {0x1.e187e00000000p+24, 31557600000000000ULL},  // 86400 * 365.25
    {0x1.12e0be826d695p-31, 1ULL},  // 5e-10 naive wrong
    {0x1.9c511dc3a41dfp-30, 1ULL},  // 1.5e-09 naive wrong
    {0x1.5798ee2308c3ap-29, 3ULL},  // 2.5e-09 naive wrong
    {0x1.0000000000000p-10, 976562ULL},  // 1/1024: exact tie 976562.5 -> even
    {0x1.8000000000000p-9, 2929688ULL},  // 3/1024: exact tie 2929687.5 -> even
    {0x1.b7cdfd9d7bdbbp-34, 0ULL},  // 1e-10
    {0x1.0d615e8a0f102p-31, 0ULL},  // 4.9e-10
    {0x1.e240c9fbe76c9p+16, 123456789000000ULL},  // 123456.789
    {0x1.e848033333333p+19, 1000000100000000ULL},  // 1000000.1
    {0x1.2a05f1ff80000p+33, 9999999999000000000ULL},  // 9999999999.0 naive wrong
    {0x1.12e0be826d694p+34, 18446744073709548950ULL},  // largest double that fits, naive wrong
    {0x1.6666666666666p-1, 700000000ULL},  // 0.7
    {0x1.199999999999ap+0, 1100000000ULL},  // 1.1
    {0x1.5666666666666p+1, 2675000000ULL},  // 2.675
    {0x1.4b0c1fbd9eaeep+23, 10847759870351281ULL},  // naive wrong
    {0x1.80610eb5f787bp+31, 3224405850983457088ULL},  // naive wrong
    {0x1.171c0db847da1p+32, 4682681784280671120ULL},  // naive wrong
    {0x1.e5f5d509e7e0ep+28, 509566288619110942ULL},  // naive wrong
    {0x1.ba626abb2099dp+31, 3710989661563673496ULL},  // naive wrong
    {0x1.10b78fd7a3a25p+33, 9150865327278390884ULL},  // naive wrong
    {0x1.69f62e42d82abp+29, 759088584355550170ULL},  // naive wrong
    {0x1.6460b8a4a6f90p+32, 5979027620652236938ULL},  // naive wrong
    {0x1.c9e36c87100ebp+23, 15004086263794383ULL},  // naive wrong
    {0x1.6c25b13c826a6p+28, 381836051781839728ULL},  // naive wrong
    {0x1.c78c68e524928p+33, 15285670346285720825ULL},  // naive wrong
    {0x1.7a01339362dd4p+29, 792733298423273563ULL},  // naive wrong
};

struct NanoCase {
  uint64_t nanos;
  double seconds;
};

const NanoCase kNanoCases[] = {
    {0ULL, 0x0.0p+0},
    {1ULL, 0x1.12e0be826d695p-30},
    {999999999ULL, 0x1.fffffff768fa1p-1},
    {1000000000ULL, 0x1.0000000000000p+0},
    {100000000ULL, 0x1.999999999999ap-4},
    {9007199254740993ULL, 0x1.12e0be826d695p+23},
    {9223372036854788153ULL, 0x1.12e0be826d69bp+33},
    {18446744073709551615ULL, 0x1.12e0be826d695p+34},
    {123456789012345678ULL, 0x1.d6f34540ca458p+26},  // naive wrong
    {31557600000000000ULL, 0x1.e187e00000000p+24},
    {16905206735679349156ULL, 0x1.f7d07de7d6f4fp+33},  // naive wrong
    {16773747655051246117ULL, 0x1.f3e589e3868f4p+33},  // naive wrong
    {3546061507529612595ULL, 0x1.a6b935870f296p+31},  // naive wrong
    {13238053508015625334ULL, 0x1.8a86554202000p+33},  // naive wrong
    {17087657219135649668ULL, 0x1.fd407a81915cfp+33},  // naive wrong
    {10980199304320652694ULL, 0x1.473c45c4290b2p+33},  // naive wrong
    {7884565841986789214ULL, 0x1.d5f4ed51fc9e3p+32},  // naive wrong
    {13440560650801402451ULL, 0x1.908f570566946p+33},  // naive wrong
    {4767920840640328924ULL, 0x1.1c30b2c8a3ecap+32},  // naive wrong
    {12405979787005899976ULL, 0x1.71ba1d4580c15p+33},  // naive wrong
    {15383946293736549648ULL, 0x1.ca7a321ade474p+33},  // naive wrong
    {7527454909202393780ULL, 0x1.c0abd8bd33d01p+32},  // naive wrong
    {11184399446415867732ULL, 0x1.4d52322b353b2p+33},  // naive wrong
};
// clang-format on

TEST(SimTime, Sec2NanoMatchesExactRounding) {
  for (const SecCase& c : kSecCases) {
    EXPECT_EQ(sec2nano(c.seconds), c.nanos) << std::hexfloat << c.seconds;
  }
}

TEST(SimTime, Sec2NanoHoursAndDays) {
  EXPECT_EQ(unitsToNanos(0x1.999999999999ap-4, kNanosPerMin), 6000000000ULL);
  EXPECT_EQ(unitsToNanos(0x1.03bbbbbbbbbbcp-2, kNanosPerMin), 15218750000ULL);
  EXPECT_EQ(unitsToNanos(0x1.999999999999ap-4, kNanosPerHour), 360000000000ULL);
  EXPECT_EQ(unitsToNanos(0x1.19799812dea11p-40, kNanosPerHour), 4ULL);                // 1e-12 h
  EXPECT_EQ(unitsToNanos(0x1.6d40000000000p+8, kNanosPerDay), 31557600000000000ULL);  // 365.25
  EXPECT_EQ(unitsToNanos(0x1.19799812dea11p-40, kNanosPerDay), 86ULL);
  EXPECT_EQ(sec2nano(86400.0 * 365.25), 31557600000000000ULL);
}

TEST(SimTime, Sec2NanoEdgeValues) {
  EXPECT_EQ(sec2nano(0.0), 0ULL);
  EXPECT_EQ(sec2nano(-0.0), 0ULL);
  EXPECT_EQ(sec2nano(std::numeric_limits<double>::denorm_min()), 0ULL);
  EXPECT_EQ(sec2nano(1.0), kNanosPerSec);
  EXPECT_EQ(sec2nano(1e10), 10000000000000000000ULL);
}

TEST(SimTime, Sec2NanoRejectsBadInput) {
  const double bad[] = {-1.0,
                        -1e-300,
                        std::nan(""),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity(),
                        0x1.12e0be826d695p+34,  // first double whose nanoseconds exceed 2^64 - 1
                        1e30};
  for (double v : bad) {
    EXPECT_THROW(sec2nano(v), std::invalid_argument) << v;
  }
  try {
    sec2nano(-2.5);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("seconds = -2.5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(unitsToNanos(1.0, 0), std::invalid_argument);
  EXPECT_THROW(unitsToNanos(213503.99, kNanosPerDay), std::invalid_argument);  // > 2^64 ns
}

TEST(SimTime, Nano2SecCorrectlyRounded) {
  for (const NanoCase& c : kNanoCases) {
    EXPECT_EQ(nano2sec(c.nanos), c.seconds) << c.nanos;
  }
  EXPECT_EQ(nanosToUnits(1, kNanosPerMin), 0x1.2533fe68fd3d2p-36);
  EXPECT_EQ(nanosToUnits(18446744073709551615ULL, kNanosPerDay), 0x1.a0fffdbd23e52p+17);
  EXPECT_EQ(nanosToUnits(123456789012345678ULL, kNanosPerMin), 0x1.f658d2673e280p+20);
  EXPECT_THROW(nanosToUnits(1, 0), std::invalid_argument);
}

TEST(SimTime, RoundTripBelowNanosecondResolutionLimit) {
  // Below ~2.2e15 ns (26 days) doubles resolve 1 ns, so sec2nano(nano2sec(n)) == n.
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<uint64_t> dist(0, 2000000000000000ULL);
  for (int i = 0; i < 20000; ++i) {
    const uint64_t n = dist(rng);
    ASSERT_EQ(sec2nano(nano2sec(n)), n) << n;
  }
}

}  // namespace
}  // namespace gimbalkit
