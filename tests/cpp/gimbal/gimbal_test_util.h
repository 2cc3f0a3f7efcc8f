// Shared helpers of the gimbal tests.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "framework/sim_time.h"
#include "profiles/lookup_table.h"
#include "profiles/stepper_profile.h"

namespace gimbalkit::test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;  // the table's own degree -> radian factor

inline std::string tablePath(const std::string& name) {
  return std::string(GK_SOURCE_DIR) + "/tests/data/tables/" + name;
}

inline std::string defaultTablePath() {
  return std::string(GK_SOURCE_DIR) + "/python/gimbalkit/data/default_gimbal_table.csv";
}

inline const LookupTable& defaultTable() {
  static const LookupTable table = LookupTable::fromFile(defaultTablePath());
  return table;
}

inline double maxAbs(const Mat3& m) { return m.cwiseAbs().maxCoeff(); }

//! A smooth, clearly nonlinear random table on a random non-uniform grid (degrees).
inline LookupTable randomSmoothTable(unsigned seed, int i = 1, int j = 2, int n1 = 7, int n2 = 6) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto nodes = [&](int n) {
    std::vector<double> v{u(rng) * 5.0 - 10.0};
    for (int k = 1; k < n; ++k) v.push_back(v.back() + 2.0 + 6.0 * u(rng));
    return v;
  };
  const std::vector<double> a = nodes(n1), b = nodes(n2);
  const double c[6] = {20 * u(rng) - 10, 0.05 + 0.1 * u(rng), 6 * u(rng),
                       15 * u(rng) - 7,  0.04 + 0.1 * u(rng), 6 * u(rng)};
  Eigen::MatrixXd tip(n1, n2), tilt(n1, n2);
  for (int p = 0; p < n1; ++p) {
    for (int q = 0; q < n2; ++q) {
      tip(p, q) = c[0] + 25.0 * std::sin(c[1] * a[p] + c[2]) * std::cos(0.02 * b[q]) + 0.1 * b[q];
      tilt(p, q) = c[3] + 20.0 * std::sin(c[4] * b[q] + c[5]) + 0.15 * a[p] + 0.002 * a[p] * b[q];
    }
  }
  LookupTableOptions o;
  o.eulerI = i;
  o.eulerJ = j;
  return LookupTable::fromGrid(a, b, tip, tilt, o);
}

//! Independent slerp (Shoemake's quaternion formula on Euler parameters) for checking the
//! table's interpolation, which composes principal rotations instead.
inline Mat3 referenceSlerp(const Mat3& c0, const Mat3& c1, double u) {
  const Vec4 q0 = dcmToEp(c0);
  Vec4 q1 = dcmToEp(c1);
  if (q0.dot(q1) < 0.0) q1 = -q1;
  const double w = std::acos(std::min(1.0, q0.dot(q1)));
  Vec4 v;
  if (w < 1e-12) {
    v = (1.0 - u) * q0 + u * q1;
  } else {
    v = (std::sin((1.0 - u) * w) * q0 + std::sin(u * w) * q1) / std::sin(w);
  }
  return epToDcm(v.normalized());
}

//! [ns] a test time in seconds (correctly rounded; test inputs are whole microseconds).
inline uint64_t ns(double t_s) { return sec2nano(t_s); }

//! `steps` back-to-back steps of stepAngle from t0 [s], each d [s], from theta0, then `pending`.
inline StepperMotion motion(double t0, double d, double theta0, double stepAngle, int steps,
                            int pending = 0) {
  StepperMotion m;
  m.moving = steps > 0;
  m.stepStartTime = ns(t0);
  m.stepDuration = ns(d);
  m.thetaStepStart = theta0;
  m.stepAngle = stepAngle;
  m.stepsRemaining = steps;
  m.stepsPending = pending;
  return m;
}

//! A motor at rest at theta, no step described.
inline StepperMotion rest(double theta) {
  StepperMotion m;
  m.thetaStepStart = theta;
  return m;
}

}  // namespace gimbalkit::test
