// Shared helpers of the gimbal tests.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "../common_test_util.h"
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

//! `steps` back-to-back steps of stepAngle from start [ns], each `duration` [ns], from theta0,
//! then `pending`.
inline StepperMotion motionNs(uint64_t start, uint64_t duration, double theta0, double stepAngle,
                              int64_t steps, int64_t pending = 0) {
  StepperMotion m;
  m.moving = steps > 0;
  m.stepStartTime = start;
  m.stepDuration = duration;
  m.thetaStepStart = theta0;
  m.stepAngle = stepAngle;
  m.stepsRemaining = steps;
  m.stepsPending = pending;
  return m;
}

//! motionNs with the times in seconds: from t0 [s], each step d [s].
inline StepperMotion motion(double t0, double d, double theta0, double stepAngle, int steps,
                            int pending = 0) {
  return motionNs(ns(t0), ns(d), theta0, stepAngle, steps, pending);
}

//! A motor at rest at theta, no step described.
inline StepperMotion rest(double theta) {
  StepperMotion m;
  m.thetaStepStart = theta;
  return m;
}

//! Two motors' motions, named for SCOPED_TRACE.
struct NamedMotions {
  const char* name;
  StepperMotion m1, m2;
};

//! `steps` steps of 0.5 deg starting on nodes of the default table's 2 deg grid, so each step
//! lies in one cell (ERRATA item 5): motor 1 forward and backward (its steps backwardStepTime
//! [s] long) with motor 2 resting on a node, motor 2 with motor 1 resting on a node and off the
//! grid.
inline std::vector<NamedMotions> stepsInsideCells(int steps, double backwardStepTime) {
  const double step = 0.5 * kDeg;
  return {
      {"motor 1 forward, motor 2 on a node", motion(3.0, 1.0, 20 * kDeg, step, steps),
       rest(10 * kDeg)},
      {"motor 1 backward, motor 2 on a node",
       motion(0.0, backwardStepTime, 64 * kDeg, -step, steps), rest(126 * kDeg)},
      {"motor 2 forward, motor 1 on a node", rest(6 * kDeg),
       motion(1.0, 1.0, 40 * kDeg, step, steps)},
      {"motor 2 forward, motor 1 off the grid", rest(1.5 * kDeg),
       motion(0.0, 1.0, 0.0, step, steps)},
  };
}

}  // namespace gimbalkit::test
