#include "stepper_motor_bsk.h"

#include <stdexcept>
#include <string>

#include "modules/stepper_motor.h"
#include "payload_bridge.h"
#include "value_checks.h"

namespace gkbsk {

struct StepperMotor::Impl {
  gimbalkit::StepperMotor core{};
  // Recreated by each Reset, so that nothing written before it counts as a new command.
  std::unique_ptr<gimbalkit::Message<gimbalkit::MotorStepCommandMsgPayload>> command{};
  bool isReset{false};
};

StepperMotor::StepperMotor() : impl_(std::make_unique<Impl>()) {}
StepperMotor::~StepperMotor() = default;

void StepperMotor::setThetaInit(double thetaInit) {
  impl_->core.config.thetaInit = requireFinite("StepperMotor.thetaInit [rad]", thetaInit);
}
double StepperMotor::getThetaInit() const { return impl_->core.config.thetaInit; }

void StepperMotor::setStepAngle(double stepAngle) {
  impl_->core.config.stepAngle = requirePositive("StepperMotor.stepAngle [rad]", stepAngle);
}
double StepperMotor::getStepAngle() const { return impl_->core.config.stepAngle; }

void StepperMotor::setStepTime(double stepTime) {
  impl_->core.config.stepTime = requirePositive("StepperMotor.stepTime [s]", stepTime);
  impl_->core.config.thetaDDotMax = 0.0;
}
double StepperMotor::getStepTime() const {
  return impl_->isReset ? impl_->core.params().stepTime() : impl_->core.config.stepTime;
}

void StepperMotor::setThetaDDotMax(double thetaDDotMax) {
  impl_->core.config.thetaDDotMax =
      requirePositive("StepperMotor.thetaDDotMax [rad/s^2]", thetaDDotMax);
  impl_->core.config.stepTime = 0.0;
}
double StepperMotor::getThetaDDotMax() const {
  return impl_->isReset ? impl_->core.params().thetaDDotMax() : impl_->core.config.thetaDDotMax;
}

void StepperMotor::Reset(uint64_t CurrentSimNanos) {
  Impl& m = *impl_;
  m.isReset = false;
  m.core.ModelTag = ModelTag;
  if (!motorStepCommandInMsg.isLinked()) {
    throw std::invalid_argument(
        (ModelTag.empty() ? std::string("StepperMotor") : ModelTag) +
        ".motorStepCommandInMsg is not connected: call motorStepCommandInMsg.subscribeTo("
        "<MotorStepCommandMsg>) before InitializeSimulation");
  }
  m.command = std::make_unique<gimbalkit::Message<gimbalkit::MotorStepCommandMsgPayload>>();
  m.core.motorStepCommandInMsg.subscribeTo(m.command.get());
  m.core.Reset(CurrentSimNanos);
  m.isReset = true;
  publishOutput(m.core.stepperMotorOutMsg, stepperMotorOutMsg, moduleID, CurrentSimNanos);
  publishOutput(m.core.stepperMotorProfileOutMsg, stepperMotorProfileOutMsg, moduleID,
                CurrentSimNanos);
}

void StepperMotor::UpdateState(uint64_t CurrentSimNanos) {
  Impl& m = *impl_;
  mirrorInput(motorStepCommandInMsg, *m.command);
  m.core.UpdateState(CurrentSimNanos);
  publishOutput(m.core.stepperMotorOutMsg, stepperMotorOutMsg, moduleID, CurrentSimNanos);
  publishOutput(m.core.stepperMotorProfileOutMsg, stepperMotorProfileOutMsg, moduleID,
                CurrentSimNanos);
}

}  // namespace gkbsk
