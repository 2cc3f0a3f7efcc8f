// thrustThroughPoint (issue 25's closed form): every solution puts the line through the point
// to round-off, and a brute-force search over tip and tilt finds no zero it misses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gimbal_test_util.h"
#include "profiles/lookup_table.h"
#include "profiles/thrust_alignment.h"

namespace gimbalkit {
namespace {

const std::vector<std::pair<int, int>> kSequences{{1, 2}, {2, 1}, {1, 3}, {3, 1}, {2, 3}, {3, 2}};

Vec3 randomVec(std::mt19937& g, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vec3(u(g), u(g), u(g));
}

double angleGap(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

TEST(ThrustAlignment, EverySolutionPutsTheLineThroughThePoint) {
  std::mt19937 g(20261224);
  int solved = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const auto [i, j] = kSequences[trial % kSequences.size()];
    const ThrustLine line{randomVec(g, 0.5), randomVec(g, 1.0)};
    const Vec3 c = randomVec(g, 2.0);
    const auto sols = thrustThroughPoint(i, j, c, line);
    for (const auto& s : sols) {
      EXPECT_LE(thrustLineOffset(i, j, s.tip, s.tilt, c, line), 1e-13 * (1.0 + c.norm()));
      const Vec3 onLine = line.location_P + s.lambda * line.direction_P.normalized();
      EXPECT_NEAR((euler2ToDcm(i, j, s.tip, s.tilt) * c - onLine).norm(), 0.0, 1e-13);
      EXPECT_GT(s.tip, -M_PI);
      EXPECT_LE(s.tip, M_PI);
      EXPECT_GT(s.tilt, -M_PI);
      EXPECT_LE(s.tilt, M_PI);
    }
    EXPECT_LE(sols.size(), 4u);
    solved += !sols.empty();
  }
  EXPECT_GT(solved, 300);  // most random geometries have solutions
}

// The brute force: the offset on a 1 deg grid, each grid point near a zero refined on a local
// 0.05 deg grid; every zero found is one of the closed form's solutions, and every solution is
// found.
struct Zero {
  double tip, tilt, offset;
};

Zero refine(int i, int j, const Vec3& c, const ThrustLine& line, double tip0, double tilt0,
            double h) {
  Zero best{tip0, tilt0, thrustLineOffset(i, j, tip0, tilt0, c, line)};
  for (int level = 0; level < 3; ++level, h /= 20.0) {
    const Zero start = best;
    for (int a = -40; a <= 40; ++a) {
      for (int b = -40; b <= 40; ++b) {
        const double tip = start.tip + a * h / 20.0, tilt = start.tilt + b * h / 20.0;
        const double f = thrustLineOffset(i, j, tip, tilt, c, line);
        if (f < best.offset) best = {tip, tilt, f};
      }
    }
  }
  return best;
}

TEST(ThrustAlignment, ABruteForceSearchFindsExactlyTheClosedFormSolutions) {
  std::mt19937 g(7);
  int zeros = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const auto [i, j] = kSequences[trial % kSequences.size()];
    const ThrustLine line{randomVec(g, 0.3), Vec3(0.1, -0.2, 1.0) + randomVec(g, 0.3)};
    const Vec3 c = randomVec(g, 1.0) + Vec3(0.0, 0.0, 1.5);
    const auto sols = thrustThroughPoint(i, j, c, line);
    std::vector<bool> found(sols.size(), false);
    std::vector<Zero> refined;
    const int n = 360;
    const double h = 2.0 * M_PI / n;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const double tip = -M_PI + a * h, tilt = -M_PI + b * h;
        if (thrustLineOffset(i, j, tip, tilt, c, line) > 0.05 * c.norm()) continue;
        bool seen = false;  // a grid point beside a zero already found
        for (const Zero& z : refined) seen |= angleGap(z.tip, tip) < 6 * h && angleGap(z.tilt, tilt) < 6 * h;
        if (seen) continue;
        const Zero z = refine(i, j, c, line, tip, tilt, h);
        if (z.offset > 1e-5 * c.norm()) continue;  // a local minimum that is not a zero
        refined.push_back(z);
        ++zeros;
        bool near = false;
        for (std::size_t k = 0; k < sols.size(); ++k) {
          const bool here = angleGap(sols[k].tip, z.tip) < 1e-3 && angleGap(sols[k].tilt, z.tilt) < 1e-3;
          near |= here;
          if (here) found[k] = true;
        }
        EXPECT_TRUE(near) << "sequence " << i << j << ": a zero at tip " << z.tip << ", tilt "
                          << z.tilt << " the closed form misses";
      }
    }
    for (std::size_t k = 0; k < sols.size(); ++k) {
      EXPECT_TRUE(found[k]) << "sequence " << i << j << ": solution " << k << " not found";
    }
  }
  EXPECT_GT(zeros, 12);
}

TEST(ThrustAlignment, KnownGeometries) {
  // Thrust along +z of P from the pivot, point straight "below" along -z in M: tip 0, tilt 0
  // with the point at lambda = -1 (behind the thruster), or flipped by pi about either axis.
  const ThrustLine line{Vec3::Zero(), Vec3::UnitZ()};
  const auto sols = thrustThroughPoint(1, 2, Vec3(0, 0, -1.0), line);
  ASSERT_FALSE(sols.empty());
  bool straight = false;
  for (const auto& s : sols) {
    straight |= std::abs(s.tip) < 1e-15 && std::abs(s.tilt) < 1e-15 && s.lambda == -1.0;
  }
  EXPECT_TRUE(straight);
  // A line passing 0.5 m from the pivot cannot pass through a point 0.4 m from it.
  EXPECT_TRUE(thrustThroughPoint(1, 2, Vec3(0, 0, 0.4), {Vec3(0.5, 0, 0), Vec3::UnitZ()}).empty());
  // A tilted point: the (1-2) tip about x that brings (0, -sin t, -cos t) onto -z is tip = -t... checked by offset
  const double t = 0.3;
  const Vec3 c(0.0, -std::sin(t), -std::cos(t));
  for (const auto& s : thrustThroughPoint(1, 2, c, line)) {
    EXPECT_LE(thrustLineOffset(1, 2, s.tip, s.tilt, c, line), 1e-15);
  }
}

// A point the table reaches exactly on the step grid: the counts from another grid point are
// the difference, the line through the point to round-off; a point no tip/tilt of the table
// reaches is refused naming it.
TEST(ThrustAlignment, StepsOnTheDefaultTable) {
  const LookupTable& table = test::defaultTable();
  const int i = table.eulerI(), j = table.eulerJ();
  const double deg = M_PI / 180.0, step = 0.5 * deg;
  const ThrustLine line{Vec3(0.0, 0.0, 0.5), Vec3::UnitZ()};
  const Vec2 aim = table.tipTilt(100.0 * deg, 60.0 * deg);
  const Vec3 c = euler2ToDcm(i, j, aim(0), aim(1)).transpose() * (line.location_P - 1.3 * line.direction_P);
  const AlignmentSteps a = thrustAlignmentSteps(table, c, line, 90.0 * deg, 50.0 * deg, step);
  EXPECT_EQ(a.steps.steps1, 20);
  EXPECT_EQ(a.steps.steps2, 20);
  EXPECT_LE(a.offset, 1e-12);
  EXPECT_NEAR(a.target.lambda, -1.3, 1e-12);
  // no whole-step pair within 30 steps does better than the one chosen (a brute force)
  double best = INFINITY;
  for (int n1 = -30; n1 <= 30; ++n1) {
    for (int n2 = -30; n2 <= 30; ++n2) {
      const Vec2 tt = table.tipTilt(90.0 * deg + n1 * step, 50.0 * deg + n2 * step);
      best = std::min(best, thrustLineOffset(i, j, tt(0), tt(1), c, line));
    }
  }
  EXPECT_GE(best, a.offset - 1e-15);
  // a line 0.5 m from the pivot never passes through a point 0.4 m from it
  EXPECT_THROW(thrustAlignmentSteps(table, Vec3(0, 0, 0.4), {Vec3(0.5, 0, 0), Vec3::UnitZ()},
                                    0.0, 0.0, step),
               std::invalid_argument);
}

TEST(ThrustAlignment, BadInputIsRefused) {
  const ThrustLine line{};
  EXPECT_THROW(thrustThroughPoint(1, 1, Vec3(0, 0, 1), line), std::invalid_argument);
  EXPECT_THROW(thrustThroughPoint(0, 2, Vec3(0, 0, 1), line), std::invalid_argument);
  EXPECT_THROW(thrustThroughPoint(1, 2, Vec3(0, 0, NAN), line), std::invalid_argument);
  EXPECT_THROW(thrustThroughPoint(1, 2, Vec3(0, 0, 1), {Vec3::Zero(), Vec3::Zero()}),
               std::invalid_argument);
}

}  // namespace
}  // namespace gimbalkit
