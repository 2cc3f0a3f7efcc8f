#include "modules/single_axis_profiler.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

#include "framework/sim_time.h"
#include "math/format.h"
#include "modules/prescribed_profile.h"
#include "modules/profiler_common.h"
#include "modules/stepper_motor.h"
#include "modules/update_checks.h"

namespace gimbalkit {
namespace {

// Every Config field, once: the read-only check compares these whole. A field added to Config
// changes its size and fails the static_assert below until it is listed here.
auto fieldsOf(const SingleAxisProfiler::Config& c) {
  return std::tie(c.hingeAxis_M, c.gearRatio, c.sigma_P0M, c.profileHorizon, c.limits.thetaMin,
                  c.limits.thetaMax, c.limitAction, c.motorInput);
}
static_assert(sizeof(SingleAxisProfiler::Config) == 2 * sizeof(Vec3) + 2 * sizeof(double) +
                                                        sizeof(JointAngleLimits) +
                                                        sizeof(SingleAxisProfiler::LimitAction) +
                                                        sizeof(SingleAxisProfiler::MotorInput),
              "SingleAxisProfiler::Config changed: list the new field in fieldsOf");

void store(const Vec3& v, double (&a)[3]) {
  a[0] = v(0);
  a[1] = v(1);
  a[2] = v(2);
}

}  // namespace

const SingleAxisDrive& SingleAxisProfiler::drive() const {
  if (!drive_) throw std::runtime_error(displayName() + ": drive() before the first Reset");
  return *drive_;
}

void SingleAxisProfiler::Reset(uint64_t CurrentSimNanos) {
  const std::string who = displayName() + " config: ";
  const Config& c = config;
  std::optional<SingleAxisDrive> drive;
  try {
    drive.emplace(c.hingeAxis_M, c.gearRatio, c.sigma_P0M);
    c.limits.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + e.what());
  }
  if (!std::isfinite(c.profileHorizon) || !(c.profileHorizon > 0.0)) {
    throw std::invalid_argument(who + "profileHorizon must be finite and > 0 [s], got " +
                                formatDouble(c.profileHorizon));
  }
  try {
    horizonNanos_ = sec2nano(c.profileHorizon);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + e.what());
  }
  if (horizonNanos_ == 0) {
    throw std::invalid_argument(who + "profileHorizon must be at least 1 ns, got " +
                                formatDouble(c.profileHorizon) + " s");
  }
  if (c.limitAction != LimitAction::kReject && c.limitAction != LimitAction::kFlag) {
    throw std::invalid_argument(who + "limitAction must be kReject or kFlag, got " +
                                std::to_string(static_cast<int>(c.limitAction)));
  }
  if (c.motorInput != MotorInput::kProfile && c.motorInput != MotorInput::kState) {
    throw std::invalid_argument(who + "motorInput must be kProfile or kState, got " +
                                std::to_string(static_cast<int>(c.motorInput)));
  }
  const bool fromState = c.motorInput == MotorInput::kState;
  try {
    if (fromState) {
      motorInMsg.requireLinked();
    } else {
      motorProfileInMsg.requireLinked();
    }
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) +
                             (fromState ? " (config.motorInput = kState reads motorInMsg)"
                                        : " (config.motorInput = kProfile reads "
                                          "motorProfileInMsg; set kState to be driven by "
                                          "motorInMsg alone)"));
  }
  configUsed_ = c;
  drive_ = drive;
  state_ = State{};
  state_.isReset = true;
  state_.lastUpdateTime = CurrentSimNanos;
  if (fromState) {
    if (motorInMsg.isWritten()) stepState(CurrentSimNanos);
  } else if (motorProfileInMsg.isWritten()) {
    step(CurrentSimNanos);
  }
}

void SingleAxisProfiler::UpdateState(uint64_t CurrentSimNanos) {
  requireUpdatable(*this, state_.isReset, fieldsOf(config) == fieldsOf(configUsed_),
                   CurrentSimNanos, state_.lastUpdateTime);
  if (configUsed_.motorInput == MotorInput::kState) {
    if (!motorInMsg.isWritten()) {
      throw std::runtime_error(displayName() +
                               ".motorInMsg has not been written: update the stepper motor "
                               "before the single-axis profiler (config.motorInput = kState)");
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
  if (!motorProfileInMsg.isWritten()) {
    throw std::runtime_error(displayName() +
                             ".motorProfileInMsg has not been written: reset (or update) the "
                             "stepper motor before the single-axis profiler");
  }
  step(CurrentSimNanos);
}

void SingleAxisProfiler::checkPlan(const DescribedMotion& m, uint64_t t) {
  const uint64_t end = m.endTime();
  const double fin = finalAngle(m);
  const bool changed = !state_.planSeen || end != state_.planEndTime ||
                       !(std::abs(fin - state_.planFinalAngle) <= kPlanAngleTol);
  state_.planSeen = true;
  state_.planEndTime = end;
  state_.planFinalAngle = fin;
  if (!changed) return;
  if (const auto v = findJointLimitViolation(*drive_, m, t, configUsed_.limits)) {
    if (configUsed_.limitAction == LimitAction::kReject) {
      throw std::invalid_argument(displayName() + ": the commanded motion is rejected: " + *v +
                                  " (config.limitAction = kReject)");
    }
    ++state_.limitViolationCount;
    state_.lastLimitViolation = *v;
  }
}

void SingleAxisProfiler::step(uint64_t t) {
  const std::string who = displayName();
  std::optional<DescribedMotion> described;
  try {
    described.emplace(motionFromPayload(motorProfileInMsg()));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + ": motorProfileInMsg: " + e.what());
  }
  const DescribedMotion& m = *described;
  const SingleAxisDrive& drive = *drive_;
  checkPlan(m, t);
  const SingleAxisState s = evaluateSingleAxis(drive, m, t, Limit::kRight);

  if (motorInMsg.isLinked() && motorInMsg.isWritten() && motorInMsg.timeWritten() == t) {
    const double theta = motorInMsg().theta;
    if (!(std::abs(theta - s.motor.theta) <= kMotorAngleConsistencyTol)) {
      throw std::invalid_argument(who + ": motorInMsg.theta = " + formatDouble(theta) +
                                  " rad disagrees with motorProfileInMsg, which gives " +
                                  formatDouble(s.motor.theta) + " rad at t = " + formatNanos(t) +
                                  " s: are the two inputs connected to the same motor?");
    }
  }

  // Analytic profile over [t, t + horizon].
  const uint64_t until = laterNanos(t, horizonNanos_, who);
  const int64_t count = m.meeting(t, until).count();
  if (count > kMaxProfileSegments) {
    const uint64_t d = m.motion().stepDuration;
    throw std::invalid_argument(
        who + ": profileHorizon = " + formatDouble(configUsed_.profileHorizon) + " s spans " +
        std::to_string(count) + " motor steps (step time " + formatNanos(d) + " s) but " +
        "PrescribedRotationProfileMsgPayload holds at most kMaxProfileSegments = " +
        std::to_string(kMaxProfileSegments) + " segments: use profileHorizon <= " +
        formatNanos((kMaxProfileSegments - 2) * d) + " s (and at least the task period)");
  }
  const std::vector<SingleAxisStep> steps = singleAxisStepsInWindow(drive, m, t, until);
  PrescribedRotationProfileMsgPayload prof;
  prof.validFrom = t;
  prof.validUntil = until;
  store(s.rotation.sigma_PM, prof.sigma_PM_start);
  prof.numSegments = static_cast<int>(steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const SingleAxisStep& st = steps[k];
    PrescribedRotationSegmentPayload& out = prof.segments[k];
    out.t0 = st.step.t0;
    out.tf = st.step.tf();
    store(dcmToMrpUnchecked(st.segment.dcm_P0M), out.sigma_P0M);
    store(st.segment.axis_P, out.axis_P);
    out.phiRef = st.segment.phiRef;
    // The joint is the hinge: its Jacobian column is the axis and its torque h_P . L.
    out.joint = 1;
    out.jointAngle = st.segment.phiRef;
  }
  validatePrescribedProfile(prof, "SingleAxisProfiler.prescribedRotationProfileOutMsg");
  prescribedRotationProfileOutMsg.write(prof, moduleID, t);
  publish(s, t);
}

void SingleAxisProfiler::stepState(uint64_t t) {
  const StepperMotorMsgPayload& p = motorInMsg();
  SingleAxisState s;
  try {
    s = singleAxisFromMotorState(*drive_, p.theta, p.thetaDot, p.thetaDDot);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(displayName() + ": motorInMsg at t = " + formatNanos(t) +
                                " s: " + e.what());
  }
  const bool outside = !configUsed_.limits.contains(s.theta);
  if (outside) {
    const std::string v =
        "joint angle " + formatDouble(s.theta) + " rad (motorInMsg.theta " + formatDouble(p.theta) +
        " rad / gearRatio " + formatDouble(configUsed_.gearRatio) + ") at t = " + formatNanos(t) +
        " s is outside the joint angle limits [" + formatDouble(configUsed_.limits.thetaMin) +
        ", " + formatDouble(configUsed_.limits.thetaMax) + "] rad";
    if (configUsed_.limitAction == LimitAction::kReject) {
      throw std::invalid_argument(displayName() + ": the motor state is rejected: " + v +
                                  " (config.limitAction = kReject)");
    }
    if (!state_.outsideLimits) ++state_.limitViolationCount;
    state_.lastLimitViolation = v;
  }
  state_.outsideLimits = outside;
  publish(s, t);
}

void SingleAxisProfiler::publish(const SingleAxisState& s, uint64_t t) {
  const PrescribedRotationMsgPayload rot = rotationPayload(s.rotation);
  HingedRigidBodyMsgPayload joint;
  joint.theta = s.theta;
  joint.thetaDot = s.thetaDot;

  prescribedRotationOutMsg.write(rot, moduleID, t);
  prescribedTranslationOutMsg.write(PrescribedTranslationMsgPayload{}, moduleID, t);
  hingedRigidBodyOutMsg.write(joint, moduleID, t);
  state_.output = s;
  state_.lastUpdateTime = t;
  state_.hasOutput = true;
}

}  // namespace gimbalkit
