#include "profiles/single_axis_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "math/format.h"

namespace gimbalkit {
namespace {

std::string formatVec(const Vec3& v) {
  return "[" + formatDouble(v(0)) + ", " + formatDouble(v(1)) + ", " + formatDouble(v(2)) + "]";
}

SingleAxisState fromMotor(const SingleAxisDrive& drive, const StepperKinematics& motor) {
  const double n = drive.gearRatio();
  SingleAxisState s;
  s.motor = motor;
  s.theta = motor.theta / n;
  s.thetaDot = motor.thetaDot / n;
  s.thetaDDot = motor.thetaDDot / n;
  s.rotation = drive.rotationAt(s.theta, s.thetaDot, s.thetaDDot);
  return s;
}

// Index of the first described step that ends after t (steps() when none does), by bisection:
// the steps are in time order, with a rest between the two runs when the pending one waits.
int64_t firstStepEndingAfter(const DescribedMotion& m, uint64_t t) {
  int64_t lo = 0, hi = m.steps();
  while (lo < hi) {
    const int64_t mid = lo + (hi - lo) / 2;
    if (m.step(mid).tf() > t) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return lo;
}

std::string limitsText(const JointAngleLimits& l) {
  return "[" + formatDouble(l.thetaMin) + ", " + formatDouble(l.thetaMax) + "] rad";
}

}  // namespace

void JointAngleLimits::validate() const {
  if (std::isnan(thetaMin) || std::isnan(thetaMax) || thetaMin > thetaMax) {
    throw std::invalid_argument(
        "joint angle limits must satisfy thetaMin <= thetaMax (no NaN), got " + limitsText(*this));
  }
}

SingleAxisDrive::SingleAxisDrive(const Vec3& hingeAxis_M, double gearRatio, const Vec3& sigma_P0M) {
  if (!hingeAxis_M.allFinite() || hingeAxis_M.norm() < kMinAxisNorm) {
    throw std::invalid_argument("hingeAxis_M must be a finite, nonzero axis (norm >= " +
                                formatDouble(kMinAxisNorm) + "), got " + formatVec(hingeAxis_M));
  }
  if (!std::isfinite(gearRatio) || !(gearRatio > 0.0)) {
    throw std::invalid_argument(
        "gearRatio (motor angle per joint angle) must be finite and > 0, got " +
        formatDouble(gearRatio));
  }
  if (!sigma_P0M.allFinite()) {
    throw std::invalid_argument("sigma_P0M must be finite, got " + formatVec(sigma_P0M));
  }
  hingeAxis_M_ = hingeAxis_M / hingeAxis_M.norm();
  gearRatio_ = gearRatio;
  dcm_P0M_ = mrpToDcm(sigma_P0M);
  beta_P0M_ = dcmToEp(dcm_P0M_);
  // The axis is fixed in M and in P: its P components are those in P0.
  hingeAxis_P_ = (dcm_P0M_ * hingeAxis_M_).normalized();
}

RotationState SingleAxisDrive::rotationAt(double theta, double thetaDot, double thetaDDot) const {
  RotationSegment seg;
  seg.dcm_P0M = dcm_P0M_;
  seg.axis_P = hingeAxis_P_;
  BangBangState phi;
  phi.x = theta;
  phi.xDot = thetaDot;
  phi.xDDot = thetaDDot;
  return rotateAlong(seg, beta_P0M_, phi);
}

SingleAxisState evaluateSingleAxis(const SingleAxisDrive& drive, const DescribedMotion& motion,
                                   uint64_t t, Limit limit) {
  return fromMotor(drive, motion.at(t, limit));
}

SingleAxisState evaluateSingleAxis(const SingleAxisDrive& drive, const StepperMotion& motion,
                                   uint64_t t, Limit limit) {
  return evaluateSingleAxis(drive, DescribedMotion(motion), t, limit);
}

SingleAxisState singleAxisFromMotorState(const SingleAxisDrive& drive, double theta,
                                         double thetaDot, double thetaDDot) {
  const std::pair<const char*, double> fields[] = {
      {"theta", theta}, {"thetaDot", thetaDot}, {"thetaDDot", thetaDDot}};
  for (const auto& [name, v] : fields) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument(std::string("motor ") + name + " must be finite, got " +
                                  formatDouble(v));
    }
  }
  StepperKinematics k;
  k.theta = theta;
  k.thetaDot = thetaDot;
  k.thetaDDot = thetaDDot;
  k.moving = thetaDot != 0.0 || thetaDDot != 0.0;
  return fromMotor(drive, k);
}

SingleAxisStep singleAxisStep(const SingleAxisDrive& drive, const DescribedMotion& motion,
                              int64_t k) {
  SingleAxisStep s;
  s.step = motion.step(k);
  const double n = drive.gearRatio();
  const double sign = s.step.thetaEnd >= s.step.thetaStart ? 1.0 : -1.0;
  s.segment.t0 = 0.0;
  s.segment.tf = static_cast<double>(s.step.duration) * 1e-9;
  s.segment.dcm_P0M = drive.rotationAt(s.step.thetaStart / n).dcm_PM;
  s.segment.axis_P = drive.hingeAxis_P();
  s.segment.phiRef = sign * std::abs(motion.motion().stepAngle) / n;
  return s;
}

std::vector<SingleAxisStep> singleAxisStepsInWindow(const SingleAxisDrive& drive,
                                                    const DescribedMotion& motion, uint64_t t0,
                                                    uint64_t t1) {
  if (t1 < t0) {
    throw std::invalid_argument("singleAxisStepsInWindow: need t0 <= t1, got [" +
                                std::to_string(t0) + ", " + std::to_string(t1) + "] ns");
  }
  const StepRange r = motion.meeting(t0, t1);
  std::vector<SingleAxisStep> out;
  out.reserve(static_cast<std::size_t>(r.count()));
  for (int64_t k = r.first; k <= r.last; ++k) out.push_back(singleAxisStep(drive, motion, k));
  return out;
}

std::vector<SingleAxisStep> singleAxisStepsInWindow(const SingleAxisDrive& drive,
                                                    const StepperMotion& motion, uint64_t t0,
                                                    uint64_t t1) {
  return singleAxisStepsInWindow(drive, DescribedMotion(motion), t0, t1);
}

std::optional<std::string> findJointLimitViolation(const SingleAxisDrive& drive,
                                                   const DescribedMotion& motion, uint64_t t,
                                                   const JointAngleLimits& limits) {
  const double n = drive.gearRatio();
  const SingleAxisState now = evaluateSingleAxis(drive, motion, t, Limit::kRight);
  if (!limits.contains(now.theta)) {
    return "joint angle " + formatDouble(now.theta) + " rad (motor angle " +
           formatDouble(now.motor.theta) + " rad / gearRatio " + formatDouble(n) +
           ") at t = " + formatNanos(t) + " s is outside the joint angle limits " +
           limitsText(limits);
  }
  // The two runs of the description, each monotone: [0, nA) and [nA, n).
  const int64_t total = motion.steps();
  const int64_t nA = std::min<int64_t>(motion.motion().stepsRemaining, total);
  const int64_t first = firstStepEndingAfter(motion, t);
  const int64_t runs[2][2] = {{0, nA}, {nA, total}};
  for (const auto& run : runs) {
    int64_t lo = std::max(run[0], first);
    int64_t hi = run[1];  // exclusive
    if (lo >= hi) continue;
    auto outside = [&](int64_t k) { return !limits.contains(motion.step(k).thetaEnd / n); };
    if (!outside(hi - 1)) continue;
    // Monotone run: the first step ending outside, by bisection.
    while (lo < hi - 1) {
      const int64_t mid = lo + (hi - 1 - lo) / 2;
      if (outside(mid)) {
        hi = mid + 1;
      } else {
        lo = mid + 1;
      }
    }
    const MotionStep s = motion.step(lo);
    return "step " + std::to_string(s.index) +
           " of the motor description (t = " + formatNanos(s.t0) + " to " + formatNanos(s.tf()) +
           " s) ends at joint angle " + formatDouble(s.thetaEnd / n) + " rad (motor angle " +
           formatDouble(s.thetaEnd) + " rad / gearRatio " + formatDouble(n) +
           "), outside the joint angle limits " + limitsText(limits);
  }
  return std::nullopt;
}

}  // namespace gimbalkit
