// Plausibility and input-safety checks of the lookup table: tip/tilt range, neighbour jumps,
// warnings once per kind, UTF-8, escaped messages, non-regular and oversized files, the rate
// gain bound.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "profiles/lookup_table.h"

namespace gimbalkit {
namespace {

constexpr double kTolRoundTrip = 1e-12;

// A 5 x 5 table (motor angles 0, 2, ..., 8 deg) with tip = 24.67 - 0.4 m1, tilt = 0.5 m2;
// line numbers: row (a, b) is on line 2 + 5a + b (line 1 is the header).
std::string smoothTable(double tipAt22 = std::nan("")) {
  std::string s = "m1,m2,tip,tilt\n";
  for (int a = 0; a < 5; ++a) {
    for (int b = 0; b < 5; ++b) {
      double tip = 24.67 - 0.4 * 2 * a;
      if (a == 2 && b == 2 && !std::isnan(tipAt22)) tip = tipAt22;
      s += std::to_string(2 * a) + "," + std::to_string(2 * b) + "," + std::to_string(tip) + "," +
           std::to_string(0.5 * 2 * b) + "\n";
    }
  }
  return s;
}

std::string errorOf(const std::string& text, const std::string& source = "t.csv") {
  try {
    LookupTable::fromCsvText(text, source);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(TableChecks, TipOrTiltBeyond180DegIsAnErrorNamingTheLine) {
  // The dropped decimal point of 24.67 at node (2, 2) = line 14.
  const std::string msg = errorOf(smoothTable(2467.0));
  EXPECT_EQ(msg.rfind("t.csv:14: tip = 2467 deg is outside [-180, 180] deg", 0), 0u) << msg;
  EXPECT_NO_THROW(
      LookupTable::fromCsvText("0,0,180,-180\n0,1,180,-180\n1,0,180,-180\n"
                               "1,1,180,-180\n",
                               "edge"));
  EXPECT_NE(errorOf("0,0,0,0\n0,1,0,0\n1,0,0,-180.000001\n1,1,0,0\n").find("t.csv:3: tilt"),
            std::string::npos);
  Eigen::MatrixXd tip = Eigen::MatrixXd::Zero(2, 2), tilt = tip;
  tip(1, 0) = -181.0;
  try {
    LookupTable::fromGrid({0, 1}, {0, 1}, tip, tilt);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tip_deg[1, 0] = -181 deg is outside"), std::string::npos)
        << e.what();
  }
}

TEST(TableChecks, NeighbourJumpIsWarnedOnceWithBothLines) {
  EXPECT_TRUE(LookupTable::fromCsvText(smoothTable(), "t.csv").warnings().empty());
  // 24.67 -> 2.467 at node (2, 2): a 21 deg jump where the median step is 0.8 deg (motor 1)
  // and 0 deg (motor 2); four neighbours jump, one warning.
  const LookupTable t = LookupTable::fromCsvText(smoothTable(23.07 - 20.6), "t.csv");
  ASSERT_EQ(t.warnings().size(), 1u);
  const std::string& w = t.warnings()[0];
  EXPECT_NE(w.find("t.csv:14"), std::string::npos) << w;
  EXPECT_TRUE(w.find("t.csv:13 and t.csv:14") != std::string::npos ||
              w.find("t.csv:14 and t.csv:15") != std::string::npos ||
              w.find("t.csv:9 and t.csv:14") != std::string::npos ||
              w.find("t.csv:14 and t.csv:19") != std::string::npos)
      << w;
  EXPECT_NE(w.find("4 such jumps"), std::string::npos) << w;
  // Below the floor of kJumpWarnFloor_deg: no warning even though 10 x the median is exceeded.
  EXPECT_TRUE(LookupTable::fromCsvText(smoothTable(23.07 + 9.0), "t.csv").warnings().empty());
}

TEST(TableChecks, ManyRepeatedRowsGiveOneWarning) {
  std::string s = "0,0,1,1\n0,1,1,1\n";
  for (int k = 0; k < 100000; ++k) s += "0,1,1,1\n";
  s += "1,0,1,1\n1,1,1,1\n";
  const LookupTable t = LookupTable::fromCsvText(s, "d.csv");
  ASSERT_EQ(t.warnings().size(), 1u);
  EXPECT_NE(
      t.warnings()[0].find("d.csv:3: row (0, 1) deg repeats d.csv:2 exactly; skipped (99999 "
                           "more exactly repeated rows, skipped too, the last at d.csv:100002)"),
      std::string::npos)
      << t.warnings()[0];
}

TEST(TableChecks, NonUtf8BytesNameLineAndColumn) {
  const std::string msg = errorOf("m1,m2,tip,tilt\n0,0,1,1\r\n0,1,2\xE9,1\n1,0,1,1\n1,1,1,1\n");
  EXPECT_EQ(msg.rfind("t.csv:3: byte 0xe9 at column 6 is not UTF-8", 0), 0u) << msg;
  // Overlong form, UTF-16 surrogate, beyond U+10FFFF, truncated sequence: all rejected.
  for (const char* bad : {"\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82"}) {
    EXPECT_EQ(firstInvalidUtf8(std::string("ab") + bad), 2u) << bad;
  }
  EXPECT_EQ(firstInvalidUtf8("θ1 ψ φ € 😀"), std::string::npos);
  EXPECT_NO_THROW(LookupTable::fromCsvText("θ1,θ2,ψ,φ\n0,0,1,1\n0,1,1,1\n1,0,1,1\n1,1,1,1\n", "u"));
}

TEST(TableChecks, QuotedTextIsEscaped) {
  const std::string msg = errorOf("0,0,1,1\n0,1,1\x01x,1\n1,0,1,1\n1,1,1,1\n");
  EXPECT_NE(msg.find("t.csv:2: column 3 (tip) is not a number: '1\\x01x'"), std::string::npos)
      << msg;
  EXPECT_EQ(escapeForMessage("a\tb\xFF\xE2\x82\xAC"), "a\\tb\\xff€");
  EXPECT_EQ(escapeForMessage(std::string(200, 'x'), 10), std::string(10, 'x') + "...");
  // A source name that is not UTF-8 is escaped too.
  const std::string named = errorOf("x\n", "caf\xE9.csv");
  EXPECT_EQ(firstInvalidUtf8(named), std::string::npos) << named;
  EXPECT_EQ(named.rfind("caf\\xe9.csv:1:", 0), 0u) << named;
}

TEST(TableChecks, TooManyColumnsIsRefusedAtTheLine) {
  std::string wide = "0,0,1,1\n0,1,1,1";
  for (std::size_t k = 0; k < kMaxTableColumns; ++k) wide += ",0";
  const std::string msg = errorOf(wide + "\n");
  EXPECT_EQ(msg.rfind("t.csv:2: more than 1000 columns", 0), 0u) << msg;
}

TEST(TableChecks, FilesThatAreNotRegularOrTooLargeAreRefused) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("gk_table_checks_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto expectRefused = [](const std::string& path, const std::string& fragment) {
    try {
      LookupTable::fromFile(path);
      ADD_FAILURE() << path;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectRefused(dir.string(), "is not a regular file (a directory)");
  const std::string fifo = (dir / "table.fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectRefused(fifo, "is not a regular file (a FIFO, socket or device)");  // never blocks
  const auto big = dir / "big.csv";
  {
    std::ofstream(big.string()) << "0,0,1,1\n";
  }
  std::filesystem::resize_file(big, kMaxTableFileBytes + 1);  // sparse: no disk used
  expectRefused(big.string(), "bytes; at most 268435456 are read");
  expectRefused((dir / "missing.csv").string(), "no such file");
  std::filesystem::remove_all(dir);
}

TEST(TableChecks, MaxRateGainBoundsTheAttitudeRatePerMotorAngle) {
  // tip = m1, tilt = 0.25 m2: one degree of attitude per degree of motor 1, a quarter per
  // degree of motor 2.
  Eigen::MatrixXd tip(3, 2), tilt(3, 2);
  tip << 0, 0, 2, 2, 4, 4;
  tilt << 0, 1, 0, 1, 0, 1;
  const LookupTable t = LookupTable::fromGrid({0, 2, 4}, {0, 4}, tip, tilt);
  EXPECT_NEAR(t.maxRateGain(), 1.0, kTolRoundTrip);
  EXPECT_NEAR(LookupTable::fromGrid({0, 2, 4}, {0, 4}, tip * 0.5, tilt).maxRateGain(), 0.5,
              kTolRoundTrip);
}

}  // namespace
}  // namespace gimbalkit
