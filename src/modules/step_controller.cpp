#include "modules/step_controller.h"
#include "math/format.h"
#include "profiles/gimbal_motion_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gimbalkit {
namespace {

bool sameValue(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

bool sameConfig(const StepController::Config& a, const StepController::Config& b) {
  return a.motor1Steps == b.motor1Steps && a.motor2Steps == b.motor2Steps &&
         a.firstMotor == b.firstMotor && a.order == b.order && a.table == b.table &&
         sameValue(a.stepAngle, b.stepAngle) && sameValue(a.limits.tipMin, b.limits.tipMin) &&
         sameValue(a.limits.tipMax, b.limits.tipMax) &&
         sameValue(a.limits.tiltMin, b.limits.tiltMin) &&
         sameValue(a.limits.tiltMax, b.limits.tiltMax);
}

bool anyLimit(const TipTiltLimits& l) {
  return std::isfinite(l.tipMin) || std::isfinite(l.tipMax) || std::isfinite(l.tiltMin) ||
         std::isfinite(l.tiltMax);
}

int64_t absSteps(int steps) { return steps < 0 ? -static_cast<int64_t>(steps) : steps; }

}  // namespace

void StepController::Reset(uint64_t /*CurrentSimNanos*/) {
  const std::string who = displayName() + " config: ";
  const Config& c = config;
  if (c.firstMotor != 1 && c.firstMotor != 2) {
    throw std::invalid_argument(who + "firstMotor must be 1 or 2, got " +
                                std::to_string(c.firstMotor));
  }
  if (c.order != MotorOrder::kSequential && c.order != MotorOrder::kSimultaneous) {
    throw std::invalid_argument(who + "order must be kSequential or kSimultaneous, got " +
                                std::to_string(static_cast<int>(c.order)));
  }
  motor1ProfileInMsg.requireLinked();
  motor2ProfileInMsg.requireLinked();
  const bool counts = stepCountsInMsg.isLinked();
  const bool tipTilt = tipTiltRefInMsg.isLinked();
  if (counts && tipTilt) {
    throw std::invalid_argument(displayName() +
                                ": connect at most one of stepCountsInMsg and tipTiltRefInMsg");
  }
  if ((counts || tipTilt) && (c.motor1Steps != 0 || c.motor2Steps != 0)) {
    throw std::invalid_argument(who + "motor1Steps, motor2Steps (" + std::to_string(c.motor1Steps) +
                                ", " + std::to_string(c.motor2Steps) +
                                ") are used only when no request message is connected; set 0");
  }
  try {
    c.limits.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + e.what());
  }
  const bool limits = anyLimit(c.limits);
  if (tipTilt || limits) {
    const char* why = tipTilt ? "tipTiltRefInMsg is connected" : "limits are set";
    if (!c.table) throw std::invalid_argument(who + "table must be set when " + why);
    if (!std::isfinite(c.stepAngle) || !(c.stepAngle > 0.0)) {
      throw std::invalid_argument(who + "stepAngle must be finite and > 0 [rad] when " + why +
                                  ", got " + formatDouble(c.stepAngle));
    }
  } else if (c.table || c.stepAngle != 0.0) {
    throw std::invalid_argument(who +
                                "table and stepAngle are used only when tipTiltRefInMsg "
                                "is connected or limits are set (or leave them unset)");
  }
  configUsed_ = c;
  source_ = tipTilt ? Source::kTipTilt : (counts ? Source::kStepCounts : Source::kConfig);
  state_ = State{};
  isReset_ = true;
}

void StepController::UpdateState(uint64_t CurrentSimNanos) {
  const uint64_t t = CurrentSimNanos;
  if (!isReset_) throw std::runtime_error(displayName() + ": UpdateState called before Reset");
  if (!sameConfig(config, configUsed_)) {
    throw std::runtime_error(displayName() +
                             ": config changed after Reset (it is read-only then); call Reset "
                             "again to apply it");
  }
  bool fresh = false;
  switch (source_) {
    case Source::kConfig:
      if (!state_.configRequestDone) {
        state_.configRequestDone = true;
        state_.steps = {configUsed_.motor1Steps, configUsed_.motor2Steps};
        state_.tipTiltRequest = false;
        fresh = true;
      }
      break;
    case Source::kStepCounts:
      if (stepCountsInMsg.isWritten() &&
          (!state_.requestSeen || stepCountsInMsg.timeWritten() != state_.lastRequestTimeWritten)) {
        const MotorStepCountsMsgPayload& r = stepCountsInMsg();
        state_.steps = {r.motor1Steps, r.motor2Steps};
        state_.tipTiltRequest = false;
        fresh = true;
      }
      break;
    case Source::kTipTilt:
      if (tipTiltRefInMsg.isWritten() &&
          (!state_.requestSeen || tipTiltRefInMsg.timeWritten() != state_.lastRequestTimeWritten)) {
        const GimbalTipTiltRefMsgPayload& r = tipTiltRefInMsg();
        if (!std::isfinite(r.tipRef) || !std::isfinite(r.tiltRef)) {
          throw std::invalid_argument(displayName() + ": tipTiltRefInMsg must be finite, got (" +
                                      formatDouble(r.tipRef) + ", " + formatDouble(r.tiltRef) +
                                      ") rad");
        }
        state_.tipRef = r.tipRef;
        state_.tiltRef = r.tiltRef;
        state_.tipTiltRequest = true;
        fresh = true;
      }
      break;
  }
  if (fresh && source_ != Source::kConfig) {
    state_.requestSeen = true;
    state_.lastRequestTimeWritten = source_ == Source::kStepCounts ? stepCountsInMsg.timeWritten()
                                                                   : tipTiltRefInMsg.timeWritten();
  }
  if (fresh) {
    startRequest(t);
  } else {
    advance(t);
  }
}

StepperMotion StepController::motion(int motor) const {
  const ReadFunctor<StepperMotorProfileMsgPayload>& in =
      motor == 1 ? motor1ProfileInMsg : motor2ProfileInMsg;
  if (!in.isWritten()) {
    throw std::runtime_error(displayName() + "." + in.portName() +
                             " has never been written: reset the StepperMotor before the first "
                             "update");
  }
  return motionFromPayload(in());
}

void StepController::command(int motor, int steps, uint64_t t) {
  MotorStepCommandMsgPayload p;
  p.stepsCommanded = steps;
  (motor == 1 ? motor1StepCommandOutMsg : motor2StepCommandOutMsg).write(p, moduleID, t);
  ++state_.commandsWritten;
}

namespace {
// [ns] End of `steps` steps commanded at t to the described motor.
uint64_t commandEnd(const StepperMotion& m, int steps, uint64_t t, const std::string& who) {
  const StopPoint stop = stopIfCommandedAt(m, t);
  const int64_t n = absSteps(steps);
  if (n == 0) return stop.time;
  if (m.stepDuration == 0 ||
      static_cast<uint64_t>(n) >
          (std::numeric_limits<uint64_t>::max() - stop.time) / m.stepDuration) {
    throw std::invalid_argument(
        who + ": " + std::to_string(steps) + " steps of " + std::to_string(m.stepDuration) +
        " ns from t = " + std::to_string(stop.time) + " ns cannot be timed");
  }
  return stop.time + static_cast<uint64_t>(n) * m.stepDuration;
}
}  // namespace

void StepController::startRequest(uint64_t t) {
  if (configUsed_.order == MotorOrder::kSimultaneous) {
    startBoth(t);
    return;
  }
  const StepperMotion mA = motion(first());
  const StepperMotion mB = motion(second());
  if (motionEndTime(mB) <= t) {  // the second motor is at rest: the first one can go now
    startFirst(t);
    return;
  }
  // Stop every moving motor first; the request starts once they are at rest.
  uint64_t until = t;
  for (int motor : {first(), second()}) {
    const StepperMotion& m = motor == first() ? mA : mB;
    if (motionEndTime(m) > t) {
      command(motor, 0, t);
      until = std::max(until, stopIfCommandedAt(m, t).time);
    }
  }
  state_.phase = Phase::kStopping;
  state_.awaitedMotor = 0;
  state_.commandTime = t;
  state_.waitUntil = until;
  if (until <= t) startFirst(t);
}

namespace {
// s.solution and s.steps for s's tip/tilt reference from these motor angles (stepCountsForTipTilt,
// its error prefixed with who, the reference and the angles).
void solveTipTilt(const std::string& who, const StepController::Config& c, double theta1,
                  double theta2, StepController::State& s) {
  try {
    s.solution = stepCountsForTipTilt(*c.table, s.tipRef, s.tiltRef, theta1, theta2, c.stepAngle);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + ": tip/tilt reference (" + formatDouble(s.tipRef) + ", " +
                                formatDouble(s.tiltRef) + ") rad from motor angles (" +
                                formatDouble(theta1) + ", " + formatDouble(theta2) +
                                ") rad: " + e.what());
  }
  s.hasSolution = true;
  s.steps = {s.solution.steps1, s.solution.steps2};
}
}  // namespace

void StepController::startFirst(uint64_t t) {
  const int a = first();
  const StepperMotion mA = motion(a);
  if (state_.tipTiltRequest) {
    const double theta1 = stopIfCommandedAt(motion(1), t).theta;
    const double theta2 = stopIfCommandedAt(motion(2), t).theta;
    solveTipTilt(displayName(), configUsed_, theta1, theta2, state_);
  }
  if (anyLimit(configUsed_.limits)) checkPlan(mA, motion(second()), t);
  const int steps = state_.steps[static_cast<size_t>(a - 1)];
  const uint64_t end = commandEnd(mA, steps, t, displayName());
  command(a, steps, t);
  state_.phase = Phase::kFirst;
  state_.awaitedMotor = a;
  state_.commandTime = t;
  state_.waitUntil = end;
  if (end <= t) startSecond(t);
}

namespace {
// The motion of `steps` steps of stepAngle from the rest point `from`, starting at `start`.
StepperMotion plannedMotion(const StepperMotion& m, const StopPoint& from, int steps,
                            uint64_t start, double stepAngle) {
  StepperMotion p;
  p.stepPosition = from.stepPosition;
  p.stepStartTime = start;
  p.stepDuration = m.stepDuration;
  p.thetaStepStart = from.theta;
  if (steps != 0) {
    p.moving = true;
    p.stepAngle = steps > 0 ? stepAngle : -stepAngle;
    p.stepsRemaining = absSteps(steps);
  }
  return p;
}
}  // namespace

void StepController::checkPlan(const StepperMotion& mA, const StepperMotion& mB, uint64_t t) const {
  const int a = first(), b = second();
  const int stepsA = state_.steps[static_cast<size_t>(a - 1)];
  const int stepsB = state_.steps[static_cast<size_t>(b - 1)];
  const StopPoint fromA = stopIfCommandedAt(mA, t);
  const uint64_t endA = commandEnd(mA, stepsA, t, displayName());
  const StopPoint fromB = stopIfCommandedAt(mB, std::max(t, mB.stepStartTime));
  const double dtheta = configUsed_.stepAngle;
  const StepperMotion pa = plannedMotion(mA, fromA, stepsA, fromA.time, dtheta);
  const StepperMotion pb = plannedMotion(mB, fromB, stepsB, std::max(endA, fromB.time), dtheta);
  const StepperMotion& p1 = a == 1 ? pa : pb;
  const StepperMotion& p2 = a == 1 ? pb : pa;
  if (const auto v = findLimitViolation(*configUsed_.table, p1, p2, configUsed_.limits)) {
    throw std::invalid_argument(displayName() + ": the planned motion of steps (" +
                                std::to_string(state_.steps[0]) + ", " +
                                std::to_string(state_.steps[1]) + "), motor " + std::to_string(a) +
                                " first, is rejected before it starts: " + *v);
  }
}

void StepController::startBoth(uint64_t t) {
  const StepperMotion m[2] = {motion(1), motion(2)};
  if (state_.tipTiltRequest) {
    const double theta1 = stopIfCommandedAt(m[0], t).theta;
    const double theta2 = stopIfCommandedAt(m[1], t).theta;
    solveTipTilt(displayName(), configUsed_, theta1, theta2, state_);
  }
  uint64_t ends[2] = {0, 0};
  StepperMotion planned[2];
  for (int k = 0; k < 2; ++k) {
    const StopPoint from = stopIfCommandedAt(m[k], t);
    ends[k] = commandEnd(m[k], state_.steps[static_cast<size_t>(k)], t, displayName());
    planned[k] = plannedMotion(m[k], from, state_.steps[static_cast<size_t>(k)], from.time,
                               configUsed_.stepAngle);
  }
  if (anyLimit(configUsed_.limits)) {
    if (const auto v = findTableLimitViolation(*configUsed_.table, planned[0], planned[1],
                                               configUsed_.limits)) {
      throw std::invalid_argument(displayName() + ": the planned motion of steps (" +
                                  std::to_string(state_.steps[0]) + ", " +
                                  std::to_string(state_.steps[1]) +
                                  "), both motors at once, is rejected before it starts: " + *v);
    }
  }
  command(1, state_.steps[0], t);
  command(2, state_.steps[1], t);
  state_.phase = Phase::kBoth;
  state_.awaitedMotor = 0;
  state_.commandTime = t;
  state_.waitUntil = std::max(ends[0], ends[1]);
  if (state_.waitUntil <= t) state_.phase = Phase::kIdle;
}

void StepController::startSecond(uint64_t t) {
  const int b = second();
  const StepperMotion mB = motion(b);
  const int steps = state_.steps[static_cast<size_t>(b - 1)];
  const uint64_t end = commandEnd(mB, steps, t, displayName());
  command(b, steps, t);
  state_.phase = Phase::kSecond;
  state_.awaitedMotor = b;
  state_.commandTime = t;
  state_.waitUntil = end;
  if (end <= t) {
    state_.phase = Phase::kIdle;
    state_.awaitedMotor = 0;
  }
}

void StepController::advance(uint64_t t) {
  switch (state_.phase) {
    case Phase::kIdle:
      return;
    case Phase::kStopping:
      if (t >= state_.waitUntil) startFirst(t);
      return;
    case Phase::kBoth: {
      // Later descriptions (pending steps included) refine the predicted ends.
      for (int motor : {1, 2}) {
        const ReadFunctor<StepperMotorProfileMsgPayload>& in =
            motor == 1 ? motor1ProfileInMsg : motor2ProfileInMsg;
        if (in.isWritten() && in.timeWritten() >= state_.commandTime) {
          state_.waitUntil = std::max(state_.waitUntil, motionEndTime(motion(motor)));
        }
      }
      if (t >= state_.waitUntil) state_.phase = Phase::kIdle;
      return;
    }
    case Phase::kFirst:
    case Phase::kSecond: {
      // A description written after the command includes it (pending steps too): take the
      // later of it and the prediction.
      const ReadFunctor<StepperMotorProfileMsgPayload>& in =
          state_.awaitedMotor == 1 ? motor1ProfileInMsg : motor2ProfileInMsg;
      if (in.isWritten() && in.timeWritten() >= state_.commandTime) {
        state_.waitUntil = std::max(state_.waitUntil, motionEndTime(motion(state_.awaitedMotor)));
      }
      if (t < state_.waitUntil) return;
      if (state_.phase == Phase::kFirst) {
        startSecond(t);
      } else {
        state_.phase = Phase::kIdle;
        state_.awaitedMotor = 0;
      }
      return;
    }
  }
}

}  // namespace gimbalkit
