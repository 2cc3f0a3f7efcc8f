// Independent reference for the stepper tests: a list of steps (start time, direction, start
// angle accumulated in long double) evaluated with the paper's corrected Eqs. 4-5 written out.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <vector>

namespace gimbalkit::test {

struct RefStep {
  uint64_t t0{0};         // [ns]
  int sign{0};            // +1 / -1
  long double theta0{0};  // [rad]
};

struct RefKin {
  double theta{0.0};
  double thetaDot{0.0};
  double thetaDDot{0.0};
  int64_t position{0};
  bool moving{false};
};

//! A schedule: commands (steps, arrival time) applied with the documented semantics, built step
//! by step (not from the profile's code).
class RefSchedule {
 public:
  RefSchedule(double thetaInit, double stepAngle, uint64_t stepNanos)
      : thetaInit_(thetaInit), dtheta_(stepAngle), dt_(stepNanos) {}

  void command(int steps, uint64_t arrival) {
    // Drop steps starting at or after the arrival, except the one in progress; a pending
    // command (its first step after the arrival) disappears with them.
    uint64_t start = arrival;
    while (!steps_.empty() && steps_.back().t0 >= arrival) steps_.pop_back();
    if (!steps_.empty()) {
      const RefStep& last = steps_.back();
      if (last.t0 + dt_ > arrival) start = last.t0 + dt_;  // in progress: finishes first
    }
    long double theta = steps_.empty() ? static_cast<long double>(thetaInit_)
                                       : steps_.back().theta0 + steps_.back().sign * dtheta_;
    const int sign = steps < 0 ? -1 : 1;
    for (int k = 0; k < std::abs(steps); ++k) {
      steps_.push_back(RefStep{start + static_cast<uint64_t>(k) * dt_, sign, theta});
      theta += sign * static_cast<long double>(dtheta_);
    }
  }

  //! Right-hand limit at t: Eqs. 4-5 (corrected) inside a step, rest elsewhere.
  RefKin at(uint64_t t) const {
    RefKin r;
    r.theta = thetaInit_;
    const double dtS = static_cast<double>(dt_) * 1e-9;
    const double accel = 4.0 * dtheta_ / (dtS * dtS);
    for (const RefStep& s : steps_) {
      if (t < s.t0) break;
      const double t0 = static_cast<double>(s.t0) * 1e-9;
      const double ts = t0 + dtS / 2.0;
      const double tf = t0 + dtS;
      const double tt = static_cast<double>(t) * 1e-9;
      const double th0 = static_cast<double>(s.theta0);
      const double thRef =
          static_cast<double>(s.theta0 + s.sign * static_cast<long double>(dtheta_));
      if (t >= s.t0 + dt_) {  // step ended
        r.theta = thRef;
        r.thetaDot = 0.0;
        r.thetaDDot = 0.0;
        r.position += s.sign;
        r.moving = false;
        continue;
      }
      r.moving = true;
      if (2 * (t - s.t0) < dt_) {  // Eqs. 4a-c
        r.thetaDDot = s.sign * accel;
        r.thetaDot = s.sign * accel * (tt - t0);
        r.theta = s.sign * dtheta_ / 2.0 * (tt - t0) * (tt - t0) / ((ts - t0) * (ts - t0)) + th0;
      } else {  // Eqs. 5a-c (5c corrected; 5b with the sign of 5a)
        r.thetaDDot = -s.sign * accel;
        r.thetaDot = -s.sign * accel * (tt - tf);
        r.theta = -s.sign * dtheta_ / 2.0 * (tt - tf) * (tt - tf) / ((ts - tf) * (ts - tf)) + thRef;
      }
      break;
    }
    return r;
  }

  const std::vector<RefStep>& steps() const { return steps_; }
  uint64_t end() const { return steps_.empty() ? 0 : steps_.back().t0 + dt_; }

 private:
  double thetaInit_{0.0};
  double dtheta_{0.0};
  uint64_t dt_{0};
  std::vector<RefStep> steps_{};
};

}  // namespace gimbalkit::test
