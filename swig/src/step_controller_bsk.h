// gimbalkit's StepController (src/modules/step_controller.h) as a Basilisk module: sequential
// actuation of the two gimbal motors (setMotorOrder([1, 2]) or [2, 1]), or both at once
// (setMotorOrder("simultaneous"), which needs the gimbal profiler's table kinematics). A thin
// SysModel that owns the gimbalkit module, mirrors its inputs into it before each update and copies
// the two step commands to Basilisk's MotorStepCommandMsg after. Add it to the motors' task with a
// higher priority than the motors, so that a command written at t starts at t.
//
// The request comes from stepCountsInMsg, from tipTiltRefInMsg (then setTableFile and
// setStepAngle are required), or, with neither connected, from setMotorSteps once at the first
// update. motor1ProfileInMsg / motor2ProfileInMsg (gimbalkit_bsk StepperMotor's
// stepperMotorProfileOutMsg) are required: the end of a motion is computed from them.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "architecture/_GeneralModuleFiles/sys_model.h"
#include "architecture/messaging/messaging.h"
#include "architecture/msgPayloadDefC/MotorStepCommandMsgPayload.h"
#include "msgPayloadDefC/GimbalTipTiltRefMsgPayload.h"
#include "msgPayloadDefC/MotorStepCountsMsgPayload.h"
#include "msgPayloadDefC/StepperMotorProfileMsgPayload.h"

namespace gkbsk {

class StepController : public SysModel {
 public:
  StepController();
  ~StepController() override;

  void Reset(uint64_t CurrentSimNanos) override;
  void UpdateState(uint64_t CurrentSimNanos) override;

  //! [steps] request used when no request message is connected.
  void setMotorSteps(int motor1Steps, int motor2Steps);
  int getMotor1Steps() const;
  int getMotor2Steps() const;
  //! Motor that moves first: 1 or 2.
  void setFirstMotor(int firstMotor);
  int getFirstMotor() const;
  //! The motors' order: "simultaneous" (both commanded at each request; the gimbal profiler must
  //! use setKinematics("table")), or sequential with the first motor, "1,2" or "2,1" (Python also
  //! takes [1, 2] / [2, 1], as the TOML key [motors] order). Sequential "a,b" sets firstMotor a.
  void setMotorOrder(const std::string& order);
  //! "simultaneous", "1,2" or "2,1" (Python: "simultaneous", [1, 2] or [2, 1]).
  std::string getMotorOrder() const;
  //! Tip/tilt mode: the lookup table whose inverse turns a reference into step counts.
  //! interpolation: "slerp" (the paper's, default) or "cubic" (C2 spline of tip and tilt;
  //! sigma_rad > 0 [rad]: a smoothing spline for a measured table's noise; docs/gimbal.md).
  void setTableFile(const std::string& path, int eulerI = 1, int eulerJ = 2, bool clamp = false,
                    const std::string& interpolation = "slerp", double sigma_rad = 0.0);
  std::string getTableFile() const;
  //! [rad] motor step angle of the tip/tilt mode (> 0).
  void setStepAngle(double stepAngle);
  double getStepAngle() const;
  //! Step commands written since Reset.
  int getCommandsWritten() const;
  //! [rad] pointing residual of the last tip/tilt solve (0 before one).
  double getPointingResidual() const;

  ReadFunctor<MotorStepCountsMsgPayload> stepCountsInMsg;         //!< optional request
  ReadFunctor<GimbalTipTiltRefMsgPayload> tipTiltRefInMsg;        //!< optional request
  ReadFunctor<StepperMotorProfileMsgPayload> motor1ProfileInMsg;  //!< required
  ReadFunctor<StepperMotorProfileMsgPayload> motor2ProfileInMsg;  //!< required
  Message<MotorStepCommandMsgPayload> motor1StepCommandOutMsg;    //!< to motor 1
  Message<MotorStepCommandMsgPayload> motor2StepCommandOutMsg;    //!< to motor 2

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gkbsk
