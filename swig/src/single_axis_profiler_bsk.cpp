#include "single_axis_profiler_bsk.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "modules/single_axis_profiler.h"
#include "payload_bridge.h"
#include "value_checks.h"

namespace gkbsk {

namespace {

using GkMotorMsg = gimbalkit::Message<gimbalkit::StepperMotorMsgPayload>;
using GkProfileMsg = gimbalkit::Message<gimbalkit::StepperMotorProfileMsgPayload>;

// A field added on one side only changes the size: caught here rather than copied silently.
static_assert(sizeof(::HingedRigidBodyMsgPayload) == sizeof(gimbalkit::HingedRigidBodyMsgPayload));

void requireFiniteVector(const char* name, const Eigen::Vector3d& v) {
  if (!v.allFinite()) {
    throw std::invalid_argument(std::string(name) + " must be finite, got [" + formatDouble(v(0)) +
                                ", " + formatDouble(v(1)) + ", " + formatDouble(v(2)) + "]");
  }
}

}  // namespace

struct SingleAxisProfiler::Impl {
  gimbalkit::SingleAxisProfiler core{};
  std::unique_ptr<GkMotorMsg> motor{};
  std::unique_ptr<GkProfileMsg> profile{};
};

SingleAxisProfiler::SingleAxisProfiler() : impl_(std::make_unique<Impl>()) {}
SingleAxisProfiler::~SingleAxisProfiler() = default;

void SingleAxisProfiler::setHingeAxis_M(Eigen::Vector3d hingeAxis_M) {
  // A zero axis is refused by Reset, naming the value (the axis may be set before it is known).
  requireFiniteVector("SingleAxisProfiler.hingeAxis_M", hingeAxis_M);
  impl_->core.config.hingeAxis_M = hingeAxis_M;
}
Eigen::Vector3d SingleAxisProfiler::getHingeAxis_M() const {
  return impl_->core.config.hingeAxis_M;
}

void SingleAxisProfiler::setGearRatio(double gearRatio) {
  impl_->core.config.gearRatio = requirePositive("SingleAxisProfiler.gearRatio [-]", gearRatio);
}
double SingleAxisProfiler::getGearRatio() const { return impl_->core.config.gearRatio; }

void SingleAxisProfiler::setSigma_P0M(Eigen::Vector3d sigma_P0M) {
  requireFiniteVector("SingleAxisProfiler.sigma_P0M", sigma_P0M);
  impl_->core.config.sigma_P0M = sigma_P0M;
}
Eigen::Vector3d SingleAxisProfiler::getSigma_P0M() const { return impl_->core.config.sigma_P0M; }

void SingleAxisProfiler::setProfileHorizon(double profileHorizon) {
  impl_->core.config.profileHorizon =
      requirePositive("SingleAxisProfiler.profileHorizon [s]", profileHorizon);
}
double SingleAxisProfiler::getProfileHorizon() const { return impl_->core.config.profileHorizon; }

void SingleAxisProfiler::setJointLimits(double thetaMin, double thetaMax) {
  const gimbalkit::JointAngleLimits limits{thetaMin, thetaMax};
  try {
    limits.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("SingleAxisProfiler.setJointLimits: ") + e.what());
  }
  impl_->core.config.limits = limits;
}
double SingleAxisProfiler::getThetaMin() const { return impl_->core.config.limits.thetaMin; }
double SingleAxisProfiler::getThetaMax() const { return impl_->core.config.limits.thetaMax; }

void SingleAxisProfiler::setLimitAction(const std::string& action) {
  using A = gimbalkit::SingleAxisProfiler::LimitAction;
  if (action == "reject") {
    impl_->core.config.limitAction = A::kReject;
  } else if (action == "flag") {
    impl_->core.config.limitAction = A::kFlag;
  } else {
    throw std::invalid_argument(
        "SingleAxisProfiler.limitAction must be \"reject\" or \"flag\", got \"" + action + "\"");
  }
}
std::string SingleAxisProfiler::getLimitAction() const {
  return impl_->core.config.limitAction == gimbalkit::SingleAxisProfiler::LimitAction::kFlag
             ? "flag"
             : "reject";
}

void SingleAxisProfiler::setMotorInput(const std::string& input) {
  using I = gimbalkit::SingleAxisProfiler::MotorInput;
  if (input == "profile") {
    impl_->core.config.motorInput = I::kProfile;
  } else if (input == "state") {
    impl_->core.config.motorInput = I::kState;
  } else {
    throw std::invalid_argument(
        "SingleAxisProfiler.motorInput must be \"profile\" or \"state\", got \"" + input + "\"");
  }
}
std::string SingleAxisProfiler::getMotorInput() const {
  return impl_->core.config.motorInput == gimbalkit::SingleAxisProfiler::MotorInput::kState
             ? "state"
             : "profile";
}

int SingleAxisProfiler::getLimitViolationCount() const {
  return impl_->core.state().limitViolationCount;
}
std::string SingleAxisProfiler::getLastLimitViolation() const {
  return impl_->core.state().lastLimitViolation;
}

void SingleAxisProfiler::publish(uint64_t CurrentSimNanos) {
  gimbalkit::SingleAxisProfiler& core = impl_->core;
  publishOutput(core.prescribedRotationOutMsg, prescribedRotationOutMsg, moduleID, CurrentSimNanos);
  publishOutput(core.prescribedTranslationOutMsg, prescribedTranslationOutMsg, moduleID,
                CurrentSimNanos);
  publishOutput(core.prescribedRotationProfileOutMsg, prescribedRotationProfileOutMsg, moduleID,
                CurrentSimNanos);
  if (core.hingedRigidBodyOutMsg.isWritten()) {
    const gimbalkit::HingedRigidBodyMsgPayload& g = core.hingedRigidBodyOutMsg.read();
    HingedRigidBodyMsgPayload b{};
    b.theta = g.theta;
    b.thetaDot = g.thetaDot;
    hingedRigidBodyOutMsg.write(&b, moduleID, CurrentSimNanos);
  }
}

void SingleAxisProfiler::Reset(uint64_t CurrentSimNanos) {
  Impl& m = *impl_;
  m.core.ModelTag = ModelTag;
  m.motor = linkMirror(motorInMsg, m.core.motorInMsg);
  m.profile = linkMirror(motorProfileInMsg, m.core.motorProfileInMsg);
  // The motor resets first (higher priority) and wrote its description: the core's Reset reads
  // it and writes the outputs at the reset time.
  mirrorIfLinked(motorInMsg, m.motor);
  mirrorIfLinked(motorProfileInMsg, m.profile);
  m.core.Reset(CurrentSimNanos);
  if (!m.core.state().hasOutput) return;  // the motor's description is still missing
  publish(CurrentSimNanos);
}

void SingleAxisProfiler::UpdateState(uint64_t CurrentSimNanos) {
  Impl& m = *impl_;
  mirrorIfLinked(motorInMsg, m.motor);
  mirrorIfLinked(motorProfileInMsg, m.profile);
  m.core.UpdateState(CurrentSimNanos);
  publish(CurrentSimNanos);
}

}  // namespace gkbsk
