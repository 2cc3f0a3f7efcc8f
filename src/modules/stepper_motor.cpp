#include "modules/stepper_motor.h"
#include "math/format.h"
#include "modules/update_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gimbalkit {
namespace {

int toInt(int64_t v, const char* name) {
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    throw std::invalid_argument(std::string(name) + " = " + std::to_string(v) +
                                " does not fit the payload's int");
  }
  return static_cast<int>(v);
}

// Same value, NaN included (a NaN written after Reset counts as a change).
bool sameValue(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

bool sameConfig(const StepperMotor::Config& a, const StepperMotor::Config& b) {
  return sameValue(a.thetaInit, b.thetaInit) && sameValue(a.stepAngle, b.stepAngle) &&
         sameValue(a.stepTime, b.stepTime) && sameValue(a.thetaDDotMax, b.thetaDDotMax);
}

}  // namespace

StepperMotorProfileMsgPayload toProfilePayload(const StepperMotion& m) {
  StepperMotorProfileMsgPayload p;
  p.stepPosition = m.stepPosition;
  p.moving = m.moving ? 1 : 0;
  p.stepStartTime = m.stepStartTime;
  p.stepDuration = m.stepDuration;
  p.thetaStepStart = m.thetaStepStart;
  p.stepAngle = m.stepAngle;
  p.stepsRemaining = toInt(m.stepsRemaining, "stepsRemaining");
  p.stepsPending = toInt(m.stepsPending, "stepsPending");
  p.stepsPendingStart = m.stepsPendingStart;
  return p;
}

StepperMotion motionFromPayload(const StepperMotorProfileMsgPayload& p) {
  StepperMotion m;
  m.stepPosition = p.stepPosition;
  m.moving = p.moving != 0;
  m.stepStartTime = p.stepStartTime;
  m.stepDuration = p.stepDuration;
  m.thetaStepStart = p.thetaStepStart;
  m.stepAngle = p.stepAngle;
  m.stepsRemaining = p.stepsRemaining;
  m.stepsPending = p.stepsPending;
  m.stepsPendingStart = p.stepsPendingStart;
  return m;
}

void StepperMotor::Reset(uint64_t CurrentSimNanos) {
  const std::string who = displayName() + " config: ";
  const Config& c = config;
  if (!std::isfinite(c.thetaInit)) {
    throw std::invalid_argument(who + "thetaInit must be finite [rad], got " +
                                formatDouble(c.thetaInit));
  }
  const bool byTime = c.stepTime != 0.0;
  const bool byAccel = c.thetaDDotMax != 0.0;
  if (byTime == byAccel) {
    throw std::invalid_argument(who +
                                "set exactly one of stepTime [s] and thetaDDotMax "
                                "[rad/s^2] (the other 0), got stepTime = " +
                                formatDouble(c.stepTime) +
                                ", thetaDDotMax = " + formatDouble(c.thetaDDotMax));
  }
  std::optional<StepperParams> params;
  try {
    params = byTime ? StepperParams::fromStepTime(c.stepAngle, c.stepTime)
                    : StepperParams::fromMaxAcceleration(c.stepAngle, c.thetaDDotMax);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + e.what());
  }
  motorStepCommandInMsg.requireLinked();

  configUsed_ = c;
  state_ = State{};
  state_.profile.emplace(*params, c.thetaInit, CurrentSimNanos);
  state_.lastUpdateTime = CurrentSimNanos;
  writeOutputs(CurrentSimNanos);
}

void StepperMotor::UpdateState(uint64_t CurrentSimNanos) {
  requireUpdatable(*this, state_.profile.has_value(), sameConfig(config, configUsed_),
                   CurrentSimNanos, state_.lastUpdateTime);
  if (motorStepCommandInMsg.isWritten()) {
    const uint64_t written = motorStepCommandInMsg.timeWritten();
    if (!state_.commandSeen || written != state_.lastCommandTimeWritten) {
      // Written later than now: time-tagged, it arrives at timeWritten exactly.
      const uint64_t arrival = std::max(written, CurrentSimNanos);
      try {
        state_.profile->schedule(motorStepCommandInMsg().stepsCommanded, CurrentSimNanos, arrival);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(displayName() + ": motorStepCommandInMsg: " + e.what());
      }
      state_.commandSeen = true;
      state_.lastCommandTimeWritten = written;
    }
  }
  state_.lastUpdateTime = CurrentSimNanos;
  writeOutputs(CurrentSimNanos);
  state_.profile->discardBefore(CurrentSimNanos);
}

void StepperMotor::writeOutputs(uint64_t t) {
  const StepperProfile& prof = *state_.profile;
  state_.output = prof.evaluate(t, Limit::kRight);
  StepperMotorMsgPayload out;
  out.theta = state_.output.theta;
  out.thetaDot = state_.output.thetaDot;
  out.thetaDDot = state_.output.thetaDDot;
  out.stepsCommanded = state_.output.stepsCommanded;
  out.stepCount = state_.output.stepCount;
  stepperMotorOutMsg.write(out, moduleID, t);
  stepperMotorProfileOutMsg.write(toProfilePayload(prof.describe(t)), moduleID, t);
}

const StepperParams& StepperMotor::params() const { return profile().params(); }

const StepperProfile& StepperMotor::profile() const {
  if (!state_.profile) {
    throw std::runtime_error(displayName() + ": no profile before Reset");
  }
  return *state_.profile;
}

}  // namespace gimbalkit
