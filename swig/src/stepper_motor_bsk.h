// gimbalkit's StepperMotor (src/modules/stepper_motor.h) as a Basilisk module: a thin SysModel
// that owns the gimbalkit module, mirrors motorStepCommandInMsg into it before each update and
// copies its two outputs to Basilisk messages after. The configuration setters and getters have
// the names of Basilisk's stepperMotor, so a script switches by changing the import.
// Semantics are gimbalkit's (see docs/basilisk.md for where they differ from Basilisk's module).
#pragma once

#include <cstdint>
#include <memory>

#include "architecture/_GeneralModuleFiles/sys_model.h"
#include "architecture/messaging/messaging.h"
#include "architecture/msgPayloadDefC/MotorStepCommandMsgPayload.h"
#include "architecture/msgPayloadDefC/StepperMotorMsgPayload.h"
#include "msgPayloadDefC/StepperMotorProfileMsgPayload.h"

namespace gkbsk {

class StepperMotor : public SysModel {
 public:
  StepperMotor();
  ~StepperMotor() override;

  void Reset(uint64_t CurrentSimNanos) override;
  void UpdateState(uint64_t CurrentSimNanos) override;

  void setThetaInit(double thetaInit);  //!< [rad] initial angle
  double getThetaInit() const;          //!< [rad]
  void setStepAngle(double stepAngle);  //!< [rad] step angle (> 0)
  double getStepAngle() const;          //!< [rad]
  //! [s] step time (> 0); clears thetaDDotMax (give one of the two).
  void setStepTime(double stepTime);
  //! [s] the step time set, or after Reset the one used (rounded to whole ns).
  double getStepTime() const;
  //! [rad/s^2] maximum acceleration (> 0; step time 2 sqrt(stepAngle / thetaDDotMax)); clears
  //! the step time.
  void setThetaDDotMax(double thetaDDotMax);
  //! [rad/s^2] the value set, or after Reset the one used (4 stepAngle / stepTime^2).
  double getThetaDDotMax() const;

  ReadFunctor<MotorStepCommandMsgPayload> motorStepCommandInMsg;     //!< step commands
  Message<StepperMotorMsgPayload> stepperMotorOutMsg;                //!< motor state
  Message<StepperMotorProfileMsgPayload> stepperMotorProfileOutMsg;  //!< analytic motion

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gkbsk
