#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "gimbal_test_util.h"
#include "profiles/lookup_table.h"

namespace gimbalkit {
namespace {

using test::kDeg;
using test::maxAbs;

constexpr double kTolInterp = 1e-13;     // table slerp vs the independent reference
constexpr double kTolRoundTrip = 1e-14;  // rounding of recomputed cell coordinates
constexpr double kMaxTwist = 5e-3;       // off-node attitude vs its two-axis angles (random tables)
constexpr double kTolInverse = 1e-9;     // [rad] motor angles of the inverse round trip
constexpr double kTolInverseTipTilt = 1e-10;  // [rad] tip/tilt reached by the inverse solution

// The corpus grid: motor 1 {0, 2, 4}, motor 2 {0, 3, 6} deg.
double corpusTip(double a, double b) { return 20.0 - 1.5 * a + 0.25 * b; }
double corpusTilt(double a, double b) { return -5.0 + 0.5 * a + 2.0 * b; }

void expectCorpusGrid(const LookupTable& t, const std::vector<double>& n1 = {0, 2, 4},
                      const std::vector<double>& n2 = {0, 3, 6}) {
  ASSERT_EQ(t.motor1Nodes().size(), n1.size());
  ASSERT_EQ(t.motor2Nodes().size(), n2.size());
  for (size_t a = 0; a < n1.size(); ++a) EXPECT_EQ(t.motor1Nodes()[a], n1[a] * kDeg);
  for (size_t b = 0; b < n2.size(); ++b) EXPECT_EQ(t.motor2Nodes()[b], n2[b] * kDeg);
  for (size_t a = 0; a < n1.size(); ++a) {
    for (size_t b = 0; b < n2.size(); ++b) {
      const auto ia = static_cast<Eigen::Index>(a), ib = static_cast<Eigen::Index>(b);
      EXPECT_EQ(t.tipGrid()(ia, ib), corpusTip(n1[a], n2[b]) * kDeg) << a << "," << b;
      EXPECT_EQ(t.tiltGrid()(ia, ib), corpusTilt(n1[a], n2[b]) * kDeg) << a << "," << b;
    }
  }
}

// Expect fromFile(bad/<name>) to throw with a message containing every fragment.
void expectRejected(const std::string& name, const std::vector<std::string>& fragments,
                    const LookupTableOptions& o = {}) {
  const std::string path = test::tablePath("bad/" + name);
  try {
    LookupTable::fromFile(path, o);
    ADD_FAILURE() << name << " loaded";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    for (const auto& f : fragments) {
      EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
    }
  }
}

TEST(LookupTableFiles, MessyCorpusLoads) {
  for (const char* name :
       {"bom_crlf_m1m2g1g2.csv", "aliases_theta_psi_phi.csv", "semicolon_units.csv",
        "no_header_whitespace.txt", "unicode_header.csv"}) {
    SCOPED_TRACE(name);
    const LookupTable t = LookupTable::fromFile(test::tablePath(name));
    expectCorpusGrid(t);
    EXPECT_TRUE(t.warnings().empty());
    EXPECT_EQ(t.source(), test::tablePath(name));
  }
}

TEST(LookupTableFiles, DuplicateRowsWarnWithFileAndLine) {
  const std::string path = test::tablePath("duplicate_rows.csv");
  const LookupTable t = LookupTable::fromFile(path);
  expectCorpusGrid(t);
  // One warning for both repeats: the first, how many more, the last.
  ASSERT_EQ(t.warnings().size(), 1u);
  EXPECT_NE(t.warnings()[0].find(path + ":7: row (2, 3) deg repeats " + path + ":6"),
            std::string::npos)
      << t.warnings()[0];
  EXPECT_NE(
      t.warnings()[0].find("1 more exactly repeated row, skipped too, the last at " + path + ":12"),
      std::string::npos)
      << t.warnings()[0];
}

TEST(LookupTableFiles, ColumnsByNameOrIndex) {
  const std::string path = test::tablePath("extra_columns.csv");
  EXPECT_THROW(LookupTable::fromFile(path), std::invalid_argument);  // A..D are not aliases
  LookupTableOptions byName;
  byName.motor1.name = "a";  // case-insensitive
  byName.motor2.name = "B";
  byName.tip.name = "C";
  byName.tilt.name = "D";
  expectCorpusGrid(LookupTable::fromFile(path, byName));
  LookupTableOptions byIndex;
  byIndex.motor1.index = 1;
  byIndex.motor2.index = 2;
  byIndex.tip.index = 3;
  byIndex.tilt.index = 4;
  expectCorpusGrid(LookupTable::fromFile(path, byIndex));
  LookupTableOptions missing = byName;
  missing.tilt.name = "E";
  try {
    LookupTable::fromFile(path, missing);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":1: the tilt column 'E' is not in the header"),
              std::string::npos)
        << e.what();
  }
  LookupTableOptions same = byIndex;
  same.tilt.index = 3;
  EXPECT_THROW(LookupTable::fromFile(path, same), std::invalid_argument);
  LookupTableOptions both;
  both.tip.name = "C";
  both.tip.index = 3;
  EXPECT_THROW(LookupTable::fromFile(path, both), std::invalid_argument);
}

TEST(LookupTableFiles, NonUniformGrid) {
  const LookupTable t = LookupTable::fromFile(test::tablePath("nonuniform_grid.csv"));
  expectCorpusGrid(t, {0, 0.5, 2, 7}, {-1, 3, 3.25});
  // Interpolation uses the local cell width: halfway in the cell [2, 7] along motor 1.
  const Mat3 want = slerp(t.nodeDcm(2, 1), t.nodeDcm(3, 1), 0.5);
  EXPECT_LE(maxAbs(t.dcm(4.5 * kDeg, 3 * kDeg) - want), kTolRoundTrip);
}

TEST(LookupTableFiles, Rejections) {
  expectRejected("missing_node.csv", {"missing_node.csv:6: missing grid node (2, 3) deg"});
  expectRejected("conflict.csv", {"conflict.csv:9: motor angles (2, 3) deg repeat",
                                  "conflict.csv:6", "different tip/tilt"});
  expectRejected("non_numeric.csv", {"non_numeric.csv:5: column 4 (tilt) is not a number: 'abc'"});
  expectRejected("nan.csv", {"nan.csv:4: column 3 (tip) is 'nan'", "finite"});
  expectRejected("inf.csv", {"inf.csv:10: column 3 (tip) is 'inf'", "finite"});
  expectRejected("unsorted.csv",
                 {"unsorted.csv:6: row (2, 0) deg is out of order after (2, 3)", "unsorted.csv:5"});
  expectRejected("too_small.csv", {"too_small.csv:4: the table needs at least 2 x 2 grid nodes"});
  expectRejected("wrong_columns.csv", {"wrong_columns.csv:4: expected 4 columns", "got 3"});
  expectRejected("unknown_header.csv",
                 {"unknown_header.csv:1: no header column is a known name for motor1", "'m1'"});
  expectRejected("irregular.csv", {"irregular.csv:4: missing grid node (0, 3.5) deg"});
  expectRejected("empty_field.csv", {"empty_field.csv:3: column 3 (tip) is empty"});
  EXPECT_THROW(LookupTable::fromFile(test::tablePath("bad/does_not_exist.csv")),
               std::invalid_argument);
}

TEST(LookupTableText, MoreRejections) {
  const auto reject = [](const std::string& text, const std::string& fragment) {
    try {
      LookupTable::fromCsvText(text, "t.csv");
      ADD_FAILURE() << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  reject("# only comments\n\n", "t.csv:2: the table has no data rows");
  reject("0,0,1,1\n0,1,1,1\n1,0,1,1\n1,1,1,1,5\n", "t.csv:4: expected 4 columns");
  reject("0,0,1,1\n1,1,1,1\n0,1,1,1\n1,0,1,1\n", "t.csv:2: rows must be sorted");
  reject("0,0,1,1\n0,1,1,1\n1,0,1,1\n1,1,1e999,1\n",
         "t.csv:4: column 3 (tip) is out of the double range");
  reject("M1,M2,tip,tip\n0,0,1,1\n", "t.csv:1: header columns 'tip' and 'tip' both name tip");
  reject(std::string("\xFF\xFE", 2) + "M1", "t.csv:1: the file is UTF-16 encoded");
  reject("0,0,1,1\n0,1,1,1\n1,0,1,1\n1,1,160,1\n",
         "t.csv:2 and t.csv:4: nodes (0, 1) deg and (1, 1) deg differ by a rotation of");
  // Lone CR line ends and a '+' sign load.
  const LookupTable t = LookupTable::fromCsvText("0,0,+1,1\r0,1,1,1\r1,0,1,1\r1,1,1,2\r", "cr");
  EXPECT_EQ(t.tipGrid()(0, 0), 1.0 * kDeg);
  EXPECT_EQ(t.tiltGrid()(1, 1), 2.0 * kDeg);
}

TEST(LookupTableText, HeaderNormalisation) {
  EXPECT_EQ(normalizeColumnName(" Motor 1 Angle (deg) "), "motor1angle");
  EXPECT_EQ(normalizeColumnName("motor1_deg"), "motor1");
  EXPECT_EQ(normalizeColumnName("\"Tilt [deg]\""), "tilt");
  EXPECT_EQ(normalizeColumnName("gimbal-tip.degrees"), "gimbaltip");
  EXPECT_EQ(normalizeColumnName("deg"), "deg");
  for (const auto& [role, names] : tableColumnAliases()) {
    for (const auto& n : names) EXPECT_EQ(normalizeColumnName(n), n) << role;
  }
}

TEST(LookupTableArrays, GridAndRowsAgreeWithFile) {
  const LookupTable file = LookupTable::fromFile(test::tablePath("bom_crlf_m1m2g1g2.csv"));
  Eigen::MatrixXd tip(3, 3), tilt(3, 3), rows(9, 4);
  const double n1[3] = {0, 2, 4}, n2[3] = {0, 3, 6};
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      tip(a, b) = corpusTip(n1[a], n2[b]);
      tilt(a, b) = corpusTilt(n1[a], n2[b]);
      rows.row(b * 3 + a) << n1[a], n2[b], tip(a, b), tilt(a, b);  // motor 2 as the outer loop
    }
  }
  const LookupTable grid = LookupTable::fromGrid({0, 2, 4}, {0, 3, 6}, tip, tilt);
  const LookupTable long_ = LookupTable::fromRows(rows);
  expectCorpusGrid(grid);
  expectCorpusGrid(long_);
  EXPECT_EQ(maxAbs(grid.dcm(1.1 * kDeg, 4.2 * kDeg) - file.dcm(1.1 * kDeg, 4.2 * kDeg)), 0.0);
  EXPECT_EQ(maxAbs(long_.dcm(3.9 * kDeg, 0.2 * kDeg) - file.dcm(3.9 * kDeg, 0.2 * kDeg)), 0.0);

  EXPECT_THROW(LookupTable::fromGrid({0, 2, 2}, {0, 3, 6}, tip, tilt), std::invalid_argument);
  EXPECT_THROW(LookupTable::fromGrid({0}, {0, 3, 6}, tip.topRows(1), tilt.topRows(1)),
               std::invalid_argument);
  EXPECT_THROW(LookupTable::fromGrid({0, 2, 4}, {0, 3}, tip, tilt), std::invalid_argument);
  Eigen::MatrixXd badTip = tip;
  badTip(1, 1) = std::nan("");
  EXPECT_THROW(LookupTable::fromGrid({0, 2, 4}, {0, 3, 6}, badTip, tilt), std::invalid_argument);
  Eigen::MatrixXd badRows = rows;
  badRows(4, 3) = std::numeric_limits<double>::infinity();
  try {
    LookupTable::fromRows(badRows);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rows[4]: column 3 (tilt)"), std::string::npos)
        << e.what();
  }
  Eigen::MatrixXd dupRows(10, 4);
  dupRows << rows, rows.row(3);
  EXPECT_EQ(LookupTable::fromRows(dupRows).warnings().size(), 1u);
  EXPECT_THROW(LookupTable::fromRows(rows.leftCols(3)), std::invalid_argument);
  LookupTableOptions sameAxes;
  sameAxes.eulerJ = 1;
  EXPECT_THROW(LookupTable::fromGrid({0, 2, 4}, {0, 3, 6}, tip, tilt, sameAxes),
               std::invalid_argument);
}

TEST(LookupTableInterp, NodesAreReproducedExactly) {
  const LookupTable& t = test::defaultTable();
  const auto& n1 = t.motor1Nodes();
  const auto& n2 = t.motor2Nodes();
  ASSERT_EQ(n1.size(), 65u);
  ASSERT_EQ(n2.size(), 65u);
  for (size_t a = 0; a < n1.size(); a += 7) {
    for (size_t b = 0; b < n2.size(); b += 5) {
      const int ia = static_cast<int>(a), ib = static_cast<int>(b);
      EXPECT_EQ(maxAbs(t.dcm(n1[a], n2[b]) - t.nodeDcm(ia, ib)), 0.0);
      const Vec2 tt = t.tipTilt(n1[a], n2[b]);
      EXPECT_EQ(tt(0), t.tipGrid()(ia, ib));
      EXPECT_EQ(tt(1), t.tiltGrid()(ia, ib));
    }
  }
  // The last node (u = 1 in the last cell) and the paper's corners.
  EXPECT_EQ(t.tipTilt(n1.back(), n2.back())(0), t.tipGrid()(64, 64));
  EXPECT_EQ(t.tipTilt(0.0, 0.0)(0), 25.0 * kDeg);
  EXPECT_EQ(t.tipTilt(0.0, 0.0)(1), 0.0);
  EXPECT_NEAR(t.tipTilt(128 * kDeg, 128 * kDeg)(0), -25.0 * kDeg, 0.5 * kDeg);
  EXPECT_NEAR(t.tipTilt(128 * kDeg, 0.0)(1), 30.0 * kDeg, 0.5 * kDeg);
}

TEST(LookupTableInterp, OneDimensionalCasesAreSlerpOfNodes) {
  const LookupTable& t = test::defaultTable();
  const double u = 0.3;
  // theta2 on node 5: along motor 1 between nodes (10, 5) and (11, 5).
  EXPECT_LE(
      maxAbs(t.dcm((20 + 2 * u) * kDeg, 10 * kDeg) - slerp(t.nodeDcm(10, 5), t.nodeDcm(11, 5), u)),
      kTolRoundTrip);
  // theta1 on node 3: along motor 2.
  EXPECT_LE(
      maxAbs(t.dcm(6 * kDeg, (40 + 2 * u) * kDeg) - slerp(t.nodeDcm(3, 20), t.nodeDcm(3, 21), u)),
      kTolRoundTrip);
}

TEST(LookupTableInterp, TwoStageMatchesIndependentImplementation) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const LookupTable t = test::randomSmoothTable(seed);
    const auto& n1 = t.motor1Nodes();
    const auto& n2 = t.motor2Nodes();
    std::mt19937 rng(100 + seed);
    std::uniform_real_distribution<double> r(0.0, 1.0);
    for (int k = 0; k < 40; ++k) {
      const double th1 = n1.front() + r(rng) * (n1.back() - n1.front());
      const double th2 = n2.front() + r(rng) * (n2.back() - n2.front());
      size_t a = 0, b = 0;
      while (n1[a + 1] < th1) ++a;
      while (n2[b + 1] < th2) ++b;
      const double u1 = (th1 - n1[a]) / (n1[a + 1] - n1[a]);
      const double u2 = (th2 - n2[b]) / (n2[b + 1] - n2[b]);
      const int ia = static_cast<int>(a), ib = static_cast<int>(b);
      const Mat3 lo = test::referenceSlerp(t.nodeDcm(ia, ib), t.nodeDcm(ia + 1, ib), u1);
      const Mat3 hi = test::referenceSlerp(t.nodeDcm(ia, ib + 1), t.nodeDcm(ia + 1, ib + 1), u1);
      const Mat3 want = test::referenceSlerp(lo, hi, u2);
      EXPECT_LE(maxAbs(t.dcm(th1, th2) - want), kTolInterp) << seed << " " << k;
      EXPECT_LE((t.mrp(th1, th2) - dcmToMrp(want)).norm(), kTolInterp);
      const Vec2 tt = dcmToEuler2(1, 2, want);
      EXPECT_LE((t.tipTilt(th1, th2) - tt).cwiseAbs().maxCoeff(), kTolInterp);
    }
  }
}

TEST(LookupTableInterp, EverySequence) {
  const int seqs[6][2] = {{1, 2}, {1, 3}, {2, 1}, {2, 3}, {3, 1}, {3, 2}};
  for (const auto& s : seqs) {
    SCOPED_TRACE(std::to_string(s[0]) + "-" + std::to_string(s[1]));
    const LookupTable t = test::randomSmoothTable(7, s[0], s[1]);
    EXPECT_EQ(t.eulerI(), s[0]);
    EXPECT_EQ(t.eulerJ(), s[1]);
    const auto& n1 = t.motor1Nodes();
    const auto& n2 = t.motor2Nodes();
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        EXPECT_EQ(maxAbs(t.dcm(n1[a], n2[b]) -
                         euler2ToDcm(s[0], s[1], t.tipGrid()(a, b), t.tiltGrid()(a, b))),
                  0.0);
      }
    }
    // Off the grid: tipTilt is dcmToEuler2 of the interpolated attitude in this sequence; the
    // interpolated attitude is close to, not exactly, a two-axis attitude (slerp adds a twist).
    const double th1 = 0.37 * n1[1] + 0.63 * n1[2], th2 = 0.81 * n2[2] + 0.19 * n2[3];
    const Vec2 tt = t.tipTilt(th1, th2);
    EXPECT_EQ((tt - dcmToEuler2(s[0], s[1], t.dcm(th1, th2))).norm(), 0.0);
    EXPECT_LE(maxAbs(euler2ToDcm(s[0], s[1], tt(0), tt(1)) - t.dcm(th1, th2)), kMaxTwist);
  }
}

TEST(LookupTableInterp, RangeAndClamp) {
  const LookupTable& t = test::defaultTable();
  try {
    t.dcm(-0.1, 0.0);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("theta1 = -0.1 rad"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[0, 128] deg"), std::string::npos) << e.what();
  }
  EXPECT_THROW(t.tipTilt(0.0, 129 * kDeg), std::invalid_argument);
  EXPECT_THROW(t.dcm(std::nan(""), 0.0), std::invalid_argument);
  // Within kTableEdgeTol of the edge counts as on it.
  EXPECT_EQ(maxAbs(t.dcm(128 * kDeg + 0.5 * kTableEdgeTol, 0.0) - t.nodeDcm(64, 0)), 0.0);
  EXPECT_TRUE(t.contains(128 * kDeg + 0.5 * kTableEdgeTol, 0.0));
  EXPECT_FALSE(t.contains(128 * kDeg + 2 * kTableEdgeTol, 0.0));
  // Forced and optional clamping.
  EXPECT_EQ(maxAbs(t.dcm(-1.0, 3.0, true) - t.nodeDcm(0, 64)), 0.0);
  LookupTableOptions o;
  o.clamp = true;
  const LookupTable c = LookupTable::fromFile(test::defaultTablePath(), o);
  EXPECT_TRUE(c.clamps());
  EXPECT_EQ(c.tipTilt(-1.0, -1.0)(0), 25.0 * kDeg);
}

TEST(LookupTableReach, BoundaryPolygon) {
  const LookupTable& t = test::defaultTable();
  const Eigen::MatrixX2d poly = t.reachableBoundary();
  EXPECT_EQ(poly.rows(), 4 * 64);
  EXPECT_EQ(poly(0, 0), 25.0 * kDeg);
  EXPECT_TRUE(t.inReachableSet(0.0, 0.0));
  EXPECT_TRUE(t.inReachableSet(20 * kDeg, 3 * kDeg));
  EXPECT_TRUE(t.inReachableSet(poly(10, 0), poly(10, 1)));  // on the boundary
  EXPECT_FALSE(t.inReachableSet(26 * kDeg, 0.0));
  EXPECT_FALSE(t.inReachableSet(15 * kDeg, 20 * kDeg));  // beyond the diamond's edge
  EXPECT_FALSE(t.inReachableSet(0.0, 31 * kDeg));
}

TEST(LookupTableInverse, RoundTripsAndStepCounts) {
  const LookupTable& t = test::defaultTable();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> r(0.0, 128.0);
  for (int k = 0; k < 25; ++k) {
    const double th1 = r(rng) * kDeg, th2 = r(rng) * kDeg;
    const Vec2 tt = t.tipTilt(th1, th2);
    const Vec2 got = motorAnglesForTipTilt(t, tt(0), tt(1), 0.0, 0.0);
    EXPECT_NEAR(got(0), th1, kTolInverse);
    EXPECT_NEAR(got(1), th2, kTolInverse);
    EXPECT_LE((t.tipTilt(got(0), got(1)) - tt).cwiseAbs().maxCoeff(), kTolInverseTipTilt);
  }
  // The paper's manoeuvre: from (0, 0) to the table's (128, 128) deg corner.
  const double step = 0.5 * kDeg;
  const Vec2 corner = t.tipTilt(128 * kDeg, 128 * kDeg);
  StepCountSolution s = stepCountsForTipTilt(t, corner(0), corner(1), 0.0, 0.0, step);
  EXPECT_EQ(s.steps1, 256);
  EXPECT_EQ(s.steps2, 256);
  EXPECT_EQ(s.theta1Final, 128 * kDeg);
  EXPECT_EQ(s.tipResidual, 0.0);
  EXPECT_EQ(s.tiltResidual, 0.0);
  EXPECT_EQ(s.pointingResidual, 0.0);
  // A reference between whole steps leaves a residual, that of the rounded counts.
  const Vec2 mid = t.tipTilt(40.3 * kDeg, 77.1 * kDeg);
  s = stepCountsForTipTilt(t, mid(0), mid(1), 1.0 * kDeg, 2.0 * kDeg, step);
  EXPECT_EQ(s.steps1, 79);   // (40.3 - 1) / 0.5 = 78.6
  EXPECT_EQ(s.steps2, 150);  // (77.1 - 2) / 0.5 = 150.2
  EXPECT_DOUBLE_EQ(s.theta1Final, 1.0 * kDeg + 79 * step);
  const Vec2 reached = t.tipTilt(s.theta1Final, s.theta2Final);
  EXPECT_EQ(s.tipReached, reached(0));
  EXPECT_EQ(s.tipResidual, reached(0) - mid(0));
  EXPECT_EQ(s.tiltResidual, reached(1) - mid(1));
  EXPECT_GT(s.pointingResidual, 0.0);
  EXPECT_LT(s.pointingResidual, 0.5 * kDeg);
  // Rounding would leave the table: moved one step back inside.
  const Vec2 edge = t.tipTilt(127.9 * kDeg, 0.0);
  s = stepCountsForTipTilt(t, edge(0), edge(1), 0.0, 0.0, 0.7 * kDeg);
  EXPECT_EQ(s.steps1, 182);  // 127.9 / 0.7 = 182.7; 183 steps would reach 128.1 deg
  EXPECT_THROW(stepCountsForTipTilt(t, edge(0), edge(1), 0.0, 0.0, 0.0), std::invalid_argument);
}

TEST(LookupTableInverse, OutsideTheReachableSet) {
  const LookupTable& t = test::defaultTable();
  for (const auto& ref :
       {Vec2(40 * kDeg, 0.0), Vec2(15 * kDeg, 20 * kDeg), Vec2(0.0, -31 * kDeg)}) {
    try {
      motorAnglesForTipTilt(t, ref(0), ref(1), 0.0, 0.0);
      ADD_FAILURE();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("lies outside the reachable set"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW(motorAnglesForTipTilt(t, std::nan(""), 0.0, 0.0, 0.0), std::invalid_argument);
}

TEST(LookupTableInverse, PicksTheSolutionNearestTheStart) {
  // A table folded along motor 1 (tip rises then falls): two solutions for most references.
  Eigen::MatrixXd tip(5, 3), tilt(5, 3);
  const std::vector<double> n1{0, 10, 20, 30, 40}, n2{0, 10, 20};
  for (int a = 0; a < 5; ++a) {
    for (int b = 0; b < 3; ++b) {
      tip(a, b) = 10.0 - std::abs(n1[a] - 20.0) * 0.5;
      tilt(a, b) = n2[b] * 0.5;
    }
  }
  const LookupTable t = LookupTable::fromGrid(n1, n2, tip, tilt);
  const Vec2 low = motorAnglesForTipTilt(t, 5 * kDeg, 5 * kDeg, 0.0, 10 * kDeg);
  const Vec2 high = motorAnglesForTipTilt(t, 5 * kDeg, 5 * kDeg, 40 * kDeg, 10 * kDeg);
  EXPECT_NEAR(low(0), 10 * kDeg, 1e-6);
  EXPECT_NEAR(high(0), 30 * kDeg, 1e-6);
}

}  // namespace
}  // namespace gimbalkit
