#include "profiles/thrust_alignment.h"

#include "math/format.h"
#include "profiles/lookup_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace gimbalkit {
namespace {

// The angle in (-pi, pi] equal to a modulo 2 pi.
double wrap(double a) {
  const double w = std::remainder(a, 2.0 * M_PI);
  return w <= -M_PI ? w + 2.0 * M_PI : w;
}

int next(int axis) { return axis % 3 + 1; }  // 1 -> 2 -> 3 -> 1

void requireSequence(int i, int j) {
  if (i < 1 || i > 3 || j < 1 || j > 3 || i == j) {
    throw std::invalid_argument("thrustThroughPoint: Euler sequence (" + std::to_string(i) + ", " +
                                std::to_string(j) + "): expected two different axes from {1, 2, 3}");
  }
}

// The tilts b with (C_j(-b) v)_i = c_i: v_i cos b + sigma v_k sin b = c_i, k the third axis.
void tilts(int i, int j, const Vec3& v, double ci, std::vector<double>& out) {
  const int k = 6 - i - j;
  const double sigma = (i == next(j)) ? -1.0 : 1.0;
  const double vi = v(i - 1), vk = sigma * v(k - 1);
  const double r = std::hypot(vi, vk);
  if (r == 0.0) {  // v on the tilt axis: every tilt, if any, and then 0
    if (std::abs(ci) <= 1e-15 * v.norm()) out.push_back(0.0);
    return;
  }
  const double x = ci / r;
  if (std::abs(x) > 1.0 + 1e-12) return;
  const double phi = std::atan2(vk, vi);
  const double delta = std::acos(std::fmax(-1.0, std::fmin(1.0, x)));
  out.push_back(phi + delta);
  if (delta > 0.0 && delta < M_PI) out.push_back(phi - delta);
}

// The tip a with C_i(a) c = w (c and w agree along axis i and in norm).
double tipFor(int i, const Vec3& c, const Vec3& w, double tipFree) {
  const int p = next(i), q = next(p);
  const double rc = std::hypot(c(p - 1), c(q - 1));
  if (rc <= 1e-15 * c.norm()) return tipFree;
  return std::atan2(c(q - 1), c(p - 1)) - std::atan2(w(q - 1), w(p - 1));
}

}  // namespace

std::vector<ThrustAlignment> thrustThroughPoint(int i, int j, const Vec3& r_CM_M,
                                                const ThrustLine& line, double tipFree) {
  requireSequence(i, j);
  requireFinite("thrustThroughPoint r_CM_M", r_CM_M);
  requireFinite("thrustThroughPoint location_P", line.location_P);
  const Vec3 d = normalizedAxis("thrustThroughPoint direction_P", line.direction_P);
  const Vec3& l = line.location_P;
  // |l + lambda d| = |c|: lambda^2 + 2 (l.d) lambda + |l|^2 - |c|^2 = 0
  const double ld = l.dot(d);
  const Vec3 lPerp = l - ld * d;
  const double disc = r_CM_M.squaredNorm() - lPerp.squaredNorm();
  std::vector<ThrustAlignment> out;
  if (disc < 0.0) return out;
  const double root = std::sqrt(disc);
  const int roots = root > 0.0 ? 2 : 1;
  for (int r = 0; r < roots; ++r) {
    const double lambda = r == 0 ? -ld + root : -ld - root;
    const Vec3 v = l + lambda * d;  // the point in P
    std::vector<double> bs;
    tilts(i, j, v, r_CM_M(i - 1), bs);
    for (double b : bs) {
      const Vec3 w = singleAxisDcm(j, -b) * v;
      out.push_back({wrap(tipFor(i, r_CM_M, w, tipFree)), wrap(b), lambda});
    }
  }
  return out;
}

double thrustLineOffset(int i, int j, double tip, double tilt, const Vec3& r_CM_M,
                        const ThrustLine& line) {
  requireSequence(i, j);
  const Vec3 d = normalizedAxis("thrustLineOffset direction_P", line.direction_P);
  const Vec3 rel = euler2ToDcm(i, j, tip, tilt) * r_CM_M - line.location_P;
  return rel.cross(d).norm();
}

AlignmentSteps thrustAlignmentSteps(const LookupTable& table, const Vec3& r_CM_M,
                                    const ThrustLine& line, double theta1_rad, double theta2_rad,
                                    double stepAngle_rad) {
  const int i = table.eulerI(), j = table.eulerJ();
  const Vec2 now = table.tipTilt(theta1_rad, theta2_rad);
  std::vector<ThrustAlignment> sols = thrustThroughPoint(i, j, r_CM_M, line, now(0));
  const auto distance = [&now](const ThrustAlignment& s) {
    return std::abs(std::remainder(s.tip - now(0), 2.0 * M_PI)) +
           std::abs(std::remainder(s.tilt - now(1), 2.0 * M_PI));
  };
  std::stable_sort(sols.begin(), sols.end(), [&distance](const auto& a, const auto& b) {
    return distance(a) < distance(b);
  });
  for (const ThrustAlignment& s : sols) {
    try {
      const StepCountSolution steps = stepCountsForTipTilt(table, s.tip, s.tilt, theta1_rad,
                                                           theta2_rad, stepAngle_rad);
      return {s, steps,
              thrustLineOffset(i, j, steps.tipReached, steps.tiltReached, r_CM_M, line)};
    } catch (const std::invalid_argument&) {
      // outside the table's reachable set: the next nearest
    }
  }
  throw std::invalid_argument(
      "thrustAlignmentSteps: no tip/tilt of the table puts the thrust line through r_CM_M = [" +
      formatDouble(r_CM_M(0)) + ", " + formatDouble(r_CM_M(1)) + ", " + formatDouble(r_CM_M(2)) +
      "] m (" + std::to_string(sols.size()) + " closed-form solution(s), none reachable)");
}

}  // namespace gimbalkit
