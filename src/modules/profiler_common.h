// What the profilers (GimbalProfiler, SingleAxisProfiler) share: the plan-change tolerances, the
// end of a window in integer ns, a description's final angle, and the rotation payload.
#pragma once

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "framework/messages.h"
#include "math/bang_bang.h"
#include "profiles/stepper_profile.h"

namespace gimbalkit {

//! [rad] a description's final angle may move by this (rounding) and still be the same plan.
constexpr double kPlanAngleTol = 1e-12;
//! [rad] a motor state message and the motor's description must agree to this (crossed wires).
constexpr double kMotorAngleConsistencyTol = 1e-9;

//! [ns] start + duration; throws std::invalid_argument (naming `who`) on 64-bit overflow.
inline uint64_t laterNanos(uint64_t start, uint64_t duration, const std::string& who) {
  if (duration > std::numeric_limits<uint64_t>::max() - start) {
    throw std::invalid_argument(who + ": " + std::to_string(duration) + " ns after " +
                                std::to_string(start) + " ns overflows the 64-bit time");
  }
  return start + duration;
}

//! [rad] the motor angle after the described motion.
inline double finalAngle(const DescribedMotion& m) {
  const int64_t n = m.steps();
  return n == 0 ? m.motion().thetaStepStart : m.step(n - 1).thetaEnd;
}

//! The PrescribedRotationMsgPayload of a rotation state (sigma_PM, omega_PM_P, omegaPrime_PM_P).
inline PrescribedRotationMsgPayload rotationPayload(const RotationState& r) {
  PrescribedRotationMsgPayload p;
  for (int i = 0; i < 3; ++i) {
    p.sigma_PM[i] = r.sigma_PM(i);
    p.omega_PM_P[i] = r.omega_PM_P(i);
    p.omegaPrime_PM_P[i] = r.omegaPrime_PM_P(i);
  }
  return p;
}

}  // namespace gimbalkit
