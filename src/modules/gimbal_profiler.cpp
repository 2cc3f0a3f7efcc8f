#include "modules/gimbal_profiler.h"
#include "math/format.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "framework/sim_time.h"
#include "modules/prescribed_profile.h"
#include "modules/profiler_common.h"
#include "modules/stepper_motor.h"
#include "modules/update_checks.h"

namespace gimbalkit {
namespace {

bool sameValue(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

bool sameConfig(const GimbalProfiler::Config& a, const GimbalProfiler::Config& b) {
  return a.table == b.table && sameValue(a.profileHorizon, b.profileHorizon) &&
         sameValue(a.limits.tipMin, b.limits.tipMin) &&
         sameValue(a.limits.tipMax, b.limits.tipMax) &&
         sameValue(a.limits.tiltMin, b.limits.tiltMin) &&
         sameValue(a.limits.tiltMax, b.limits.tiltMax) && a.limitAction == b.limitAction &&
         a.motorInput == b.motorInput && a.kinematics == b.kinematics;
}

void store(const Vec3& v, double (&a)[3]) {
  a[0] = v(0);
  a[1] = v(1);
  a[2] = v(2);
}

DescribedMotion describedInput(const StepperMotorProfileMsgPayload& p, int motor,
                               const std::string& who) {
  try {
    return DescribedMotion(motionFromPayload(p));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + ": motor" + std::to_string(motor) +
                                "ProfileInMsg: " + e.what());
  }
}

}  // namespace

void GimbalProfiler::Reset(uint64_t CurrentSimNanos) {
  const std::string who = displayName() + " config: ";
  const Config& c = config;
  if (!c.table) throw std::invalid_argument(who + "table must be set (a LookupTable)");
  if (!std::isfinite(c.profileHorizon) || !(c.profileHorizon > 0.0)) {
    throw std::invalid_argument(who + "profileHorizon must be finite and > 0 [s], got " +
                                formatDouble(c.profileHorizon));
  }
  if (c.limitAction != LimitAction::kReject && c.limitAction != LimitAction::kFlag) {
    throw std::invalid_argument(who + "limitAction must be kReject or kFlag, got " +
                                std::to_string(static_cast<int>(c.limitAction)));
  }
  try {
    c.limits.validate();
    horizonNanos_ = sec2nano(c.profileHorizon);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + e.what());
  }
  if (horizonNanos_ == 0) {
    throw std::invalid_argument(who + "profileHorizon must be at least 1 ns, got " +
                                formatDouble(c.profileHorizon) + " s");
  }
  if (c.motorInput != MotorInput::kProfile && c.motorInput != MotorInput::kState) {
    throw std::invalid_argument(who + "motorInput must be kProfile or kState, got " +
                                std::to_string(static_cast<int>(c.motorInput)));
  }
  if (c.kinematics != GimbalKinematics::kStepGeodesic && c.kinematics != GimbalKinematics::kTable) {
    throw std::invalid_argument(who + "kinematics must be kStepGeodesic or kTable, got " +
                                std::to_string(static_cast<int>(c.kinematics)));
  }
  const bool fromState = c.motorInput == MotorInput::kState;
  if (fromState && c.kinematics == GimbalKinematics::kTable) {
    throw std::invalid_argument(who +
                                "kinematics = kTable needs the motors' analytic descriptions "
                                "(motorInput = kProfile); kState samples one motor at a time");
  }
  try {
    if (fromState) {
      motor1InMsg.requireLinked();
      motor2InMsg.requireLinked();
    } else {
      motor1ProfileInMsg.requireLinked();
      motor2ProfileInMsg.requireLinked();
    }
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(
        std::string(e.what()) +
        (fromState ? " (config.motorInput = kState reads motor1InMsg and motor2InMsg)"
                   : " (config.motorInput = kProfile reads motor1ProfileInMsg and "
                     "motor2ProfileInMsg; set kState to be driven by motor1InMsg and "
                     "motor2InMsg alone)"));
  }
  configUsed_ = c;
  tableFingerprint_ = tableFingerprint(*c.table);
  segmentCache_.clear();
  state_ = State{};
  state_.isReset = true;
  state_.lastUpdateTime = CurrentSimNanos;
  if (fromState) {
    if (motor1InMsg.isWritten() && motor2InMsg.isWritten()) stepState(CurrentSimNanos);
  } else if (motor1ProfileInMsg.isWritten() && motor2ProfileInMsg.isWritten()) {
    step(CurrentSimNanos);
  }
}

void GimbalProfiler::UpdateState(uint64_t CurrentSimNanos) {
  requireUpdatable(*this, state_.isReset, sameConfig(config, configUsed_), CurrentSimNanos,
                   state_.lastUpdateTime);
  if (configUsed_.motorInput == MotorInput::kState) {
    for (const auto* in : {&motor1InMsg, &motor2InMsg}) {
      if (!in->isWritten()) {
        throw std::runtime_error(displayName() + "." + in->portName() +
                                 " has not been written: update the stepper motor before the "
                                 "gimbal profiler (config.motorInput = kState)");
      }
    }
    stepState(CurrentSimNanos);
    return;
  }
  if (state_.hasOutput && CurrentSimNanos - state_.lastUpdateTime > horizonNanos_) {
    throw std::invalid_argument(
        displayName() + ": this update comes " +
        formatDouble(nano2sec(CurrentSimNanos - state_.lastUpdateTime)) +
        " s after the previous one, beyond the profileHorizon of " +
        formatDouble(configUsed_.profileHorizon) +
        " s that prescribedRotationProfileOutMsg covered: set config.profileHorizon to at least "
        "the task period");
  }
  for (const auto* in : {&motor1ProfileInMsg, &motor2ProfileInMsg}) {
    if (!in->isWritten()) {
      throw std::runtime_error(displayName() + "." + in->portName() +
                               " has not been written: reset (or update) the stepper motor "
                               "before the gimbal profiler");
    }
  }
  step(CurrentSimNanos);
}

void GimbalProfiler::step(uint64_t t) {
  const std::string who = displayName();
  const DescribedMotion m1 = describedInput(motor1ProfileInMsg(), 1, who);
  const DescribedMotion m2 = describedInput(motor2ProfileInMsg(), 2, who);
  const LookupTable& table = *configUsed_.table;
  const bool flag = configUsed_.limitAction == LimitAction::kFlag;
  const uint64_t ends[2] = {m1.endTime(), m2.endTime()};
  const double finals[2] = {finalAngle(m1), finalAngle(m2)};
  if (configUsed_.kinematics == GimbalKinematics::kTable) {
    stepTable(t, m1, m2);
    return;
  }
  try {
    requireSequential(m1, m2);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + ": " + e.what() +
                                " (or set config.kinematics = kTable to move both at once)");
  }

  // A changed description (new command): check its whole path once.
  bool changed = false;
  for (int k = 0; k < 2; ++k) {
    if (!state_.planSeen[k] || ends[k] != state_.planEndTime[k] ||
        !(std::abs(finals[k] - state_.planFinalAngle[k]) <= kPlanAngleTol)) {
      changed = true;
    }
    state_.planSeen[k] = true;
    state_.planEndTime[k] = ends[k];
    state_.planFinalAngle[k] = finals[k];
  }
  if (changed) {
    if (const auto v = findLimitViolation(table, m1, m2, configUsed_.limits)) {
      if (!flag) {
        throw std::invalid_argument(who + ": the commanded motion is rejected: " + *v +
                                    " (config.limitAction = kReject)");
      }
      ++state_.limitViolationCount;
      state_.lastLimitViolation = *v;
    }
  }

  const GimbalState g = evaluateGimbal(table, m1, m2, t, Limit::kRight, flag, &segmentCache_);

  const ReadFunctor<StepperMotorMsgPayload>* basilisk[2] = {&motor1InMsg, &motor2InMsg};
  const double thetas[2] = {g.theta1, g.theta2};
  for (int k = 0; k < 2; ++k) {
    const auto& in = *basilisk[k];
    if (!in.isLinked() || !in.isWritten() || in.timeWritten() != t) continue;
    const double theta = in().theta;
    if (!(std::abs(theta - thetas[k]) <= kMotorAngleConsistencyTol)) {
      throw std::invalid_argument(who + ": " + in.portName() + ".theta = " + formatDouble(theta) +
                                  " rad disagrees with motor" + std::to_string(k + 1) +
                                  "ProfileInMsg, which gives " + formatDouble(thetas[k]) +
                                  " rad at t = " + formatNanos(t) +
                                  " s: are the two inputs connected to the same motor?");
    }
  }

  // Analytic profile over [t, t + horizon].
  const uint64_t until = laterNanos(t, horizonNanos_, who);
  const int64_t count = m1.meeting(t, until).count() + m2.meeting(t, until).count();
  if (count > kMaxProfileSegments) {
    const uint64_t d = std::max(m1.steps() ? m1.motion().stepDuration : 0,
                                m2.steps() ? m2.motion().stepDuration : 0);
    throw std::invalid_argument(
        who + ": profileHorizon = " + formatDouble(configUsed_.profileHorizon) + " s spans " +
        std::to_string(count) + " motor steps (step time " + formatNanos(d) + " s) but " +
        "PrescribedRotationProfileMsgPayload holds at most kMaxProfileSegments = " +
        std::to_string(kMaxProfileSegments) + " segments: use profileHorizon <= " +
        formatNanos((kMaxProfileSegments - 2) * d) + " s (and at least the task period)");
  }
  const std::vector<GimbalStep> steps =
      gimbalStepsInWindow(table, m1, m2, t, until, flag, &segmentCache_);
  PrescribedRotationProfileMsgPayload prof;
  prof.validFrom = t;
  prof.validUntil = until;
  store(g.rotation.sigma_PM, prof.sigma_PM_start);
  prof.numSegments = static_cast<int>(steps.size());
  for (size_t n = 0; n < steps.size(); ++n) {
    const GimbalStep& s = steps[n];
    PrescribedRotationSegmentPayload& out = prof.segments[n];
    out.t0 = s.step.t0;
    out.tf = s.step.tf();
    store(dcmToMrpUnchecked(s.segment.dcm_P0M), out.sigma_P0M);  // a table attitude
    store(s.segment.axis_P, out.axis_P);
    out.phiRef = s.segment.phiRef;
    out.joint = s.motor;
    out.jointAngle = s.step.thetaEnd - s.step.thetaStart;
  }
  validatePrescribedProfile(prof, "GimbalProfiler.prescribedRotationProfileOutMsg");

  prescribedRotationProfileOutMsg.write(prof, moduleID, t);
  writeMotionProfile(t, until);
  publish(g, t);
}

void GimbalProfiler::writeMotionProfile(uint64_t t, uint64_t until) {
  GimbalMotionProfileMsgPayload p;
  p.validFrom = t;
  p.validUntil = until;
  p.kinematics = static_cast<int>(configUsed_.kinematics);
  p.clampToTable = configUsed_.limitAction == LimitAction::kFlag ? 1 : 0;
  p.tableFingerprint = tableFingerprint_;
  p.motor1 = motor1ProfileInMsg();
  p.motor2 = motor2ProfileInMsg();
  gimbalMotionProfileOutMsg.write(p, moduleID, t);
}

void GimbalProfiler::stepTable(uint64_t t, const DescribedMotion& m1, const DescribedMotion& m2) {
  const std::string who = displayName();
  const LookupTable& table = *configUsed_.table;
  const bool flag = configUsed_.limitAction == LimitAction::kFlag;
  // A changed description (new command): check the whole simultaneous path once.
  bool changed = false;
  const DescribedMotion* motions[2] = {&m1, &m2};
  for (int k = 0; k < 2; ++k) {
    const uint64_t end = motions[k]->endTime();
    const double fin = finalAngle(*motions[k]);
    if (!state_.planSeen[k] || end != state_.planEndTime[k] ||
        !(std::abs(fin - state_.planFinalAngle[k]) <= kPlanAngleTol)) {
      changed = true;
    }
    state_.planSeen[k] = true;
    state_.planEndTime[k] = end;
    state_.planFinalAngle[k] = fin;
  }
  if (changed) {
    if (const auto v =
            findTableLimitViolation(table, m1.motion(), m2.motion(), configUsed_.limits)) {
      if (!flag) {
        throw std::invalid_argument(who + ": the commanded motion is rejected: " + *v +
                                    " (config.limitAction = kReject)");
      }
      ++state_.limitViolationCount;
      state_.lastLimitViolation = *v;
    }
  }
  const GimbalMotionState s =
      evaluateGimbalMotion(configUsed_.table, GimbalKinematics::kTable, m1.motion(), m2.motion(), t,
                           Limit::kRight, flag);
  GimbalState g;
  g.rotation = s.rotation;
  g.theta1 = s.motors.theta[0];
  g.theta2 = s.motors.theta[1];
  const bool mv1 = s.motors.thetaDot[0] != 0.0 || s.motors.thetaDDot[0] != 0.0;
  const bool mv2 = s.motors.thetaDot[1] != 0.0 || s.motors.thetaDDot[1] != 0.0;
  g.movingMotor = mv1 && mv2 ? 3 : (mv1 ? 1 : (mv2 ? 2 : 0));
  const int i = table.eulerI(), j = table.eulerJ();
  const Vec2 tt = dcmToEuler2(i, j, g.rotation.dcm_PM);
  g.tip = tt(0);
  g.tilt = tt(1);
  const Vec2 rates = euler2Rates(i, j, g.rotation.dcm_PM, g.rotation.omega_PM_P);
  g.tipDot = rates(0);
  g.tiltDot = rates(1);
  const uint64_t until = laterNanos(t, horizonNanos_, who);
  writeMotionProfile(t, until);
  publish(g, t);
}

void GimbalProfiler::stepState(uint64_t t) {
  const StepperMotorMsgPayload& s1 = motor1InMsg();
  const StepperMotorMsgPayload& s2 = motor2InMsg();
  const bool flag = configUsed_.limitAction == LimitAction::kFlag;
  const LookupTable& table = *configUsed_.table;
  const double ts = nano2sec(t);
  const StepperMotorMsgPayload* pays[2] = {&s1, &s2};
  for (int k = 0; k < 2; ++k) {
    const StepperMotorMsgPayload& p = *pays[k];
    const std::pair<const char*, double> fields[] = {
        {"theta", p.theta}, {"thetaDot", p.thetaDot}, {"thetaDDot", p.thetaDDot}};
    for (const auto& [name, v] : fields) {
      if (!std::isfinite(v)) {
        throw std::invalid_argument(displayName() + ": motor" + std::to_string(k + 1) + "InMsg." +
                                    name + " must be finite, got " + formatDouble(v) +
                                    " at t = " + formatDouble(ts) + " s");
      }
    }
  }
  // The message (with the time) is built only when there is a violation.
  auto v = findAngleLimitViolation(table, s1.theta, s2.theta, configUsed_.limits, "");
  if (v) {
    v = findAngleLimitViolation(table, s1.theta, s2.theta, configUsed_.limits,
                                "at t = " + formatDouble(ts) + " s");
    if (!flag) {
      throw std::invalid_argument(displayName() + ": the motor state is rejected: " + *v +
                                  " (config.limitAction = kReject)");
    }
    if (!state_.outsideLimits) ++state_.limitViolationCount;
    state_.lastLimitViolation = *v;
  }
  state_.outsideLimits = v.has_value();
  GimbalState g;
  try {
    g = gimbalFromMotorStates(table, s1.theta, s1.thetaDot, s1.thetaDDot, s2.theta, s2.thetaDot,
                              s2.thetaDDot, flag);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(displayName() + " (motor1InMsg, motor2InMsg at t = " +
                                formatDouble(ts) + " s): " + e.what());
  }
  publish(g, t);
}

void GimbalProfiler::publish(const GimbalState& g, uint64_t t) {
  const PrescribedRotationMsgPayload rot = rotationPayload(g.rotation);
  GimbalAnglesMsgPayload angles;
  angles.tip = g.tip;
  angles.tilt = g.tilt;
  angles.tipDot = g.tipDot;
  angles.tiltDot = g.tiltDot;

  prescribedRotationOutMsg.write(rot, moduleID, t);
  prescribedTranslationOutMsg.write(PrescribedTranslationMsgPayload{}, moduleID, t);
  gimbalAnglesOutMsg.write(angles, moduleID, t);
  state_.output = g;
  state_.lastUpdateTime = t;
  state_.hasOutput = true;
}

}  // namespace gimbalkit
