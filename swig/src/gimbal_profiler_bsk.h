// gimbalkit's GimbalProfiler (src/modules/gimbal_profiler.h) as a Basilisk module: a thin
// SysModel that owns the gimbalkit module, mirrors its inputs into it before each update and
// copies its outputs to Basilisk messages after. prescribedRotationOutMsg feeds Basilisk's
// prescribedMotionStateEffector.prescribedRotationInMsg.
//
// setMotorInput("profile") (default): motor1ProfileInMsg / motor2ProfileInMsg (the extension's
// StepperMotorProfileMsg, written by gimbalkit_bsk's StepperMotor) are required and the gimbal's
// motion is computed exactly from the motors' analytic step descriptions; motor1InMsg /
// motor2InMsg (Basilisk's StepperMotorMsg) are optional consistency checks, as in gimbalkit.
// setMotorInput("state"): motor1InMsg / motor2InMsg alone drive the gimbal (theta, thetaDot,
// thetaDDot at each update), so Basilisk's own stepperMotor can drive it (docs/basilisk.md).
// setKinematics("step_geodesic") (default, the paper's per-step geodesic, motors one at a time)
// or setKinematics("table") (the table's slerp at both motors' instantaneous angles, exact rates,
// any overlap: both motors at once; needs "profile").
// prescribedRotationProfileOutMsg ("profile", "step_geodesic" only) carries the analytic rotation
// over [t, t + profileHorizon] to gimbalkit_bsk's ExactPrescribedMotionStateEffector;
// gimbalMotionProfileOutMsg ("profile", either kinematics) carries both motors' descriptions and
// the kinematic model over that window, with the fingerprint of the table, which the effector
// shares through getTable() / setGimbalTable.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "architecture/_GeneralModuleFiles/sys_model.h"
#include "architecture/messaging/messaging.h"
#include "architecture/msgPayloadDefC/PrescribedRotationMsgPayload.h"
#include "architecture/msgPayloadDefC/PrescribedTranslationMsgPayload.h"
#include "architecture/msgPayloadDefC/StepperMotorMsgPayload.h"
#include "gimbal_table.h"
#include "msgPayloadDefC/GimbalAnglesMsgPayload.h"
#include "msgPayloadDefC/GimbalMotionProfileMsgPayload.h"
#include "msgPayloadDefC/PrescribedRotationProfileMsgPayload.h"
#include "msgPayloadDefC/StepperMotorProfileMsgPayload.h"

namespace gkbsk {

class GimbalProfiler : public SysModel {
 public:
  GimbalProfiler();
  ~GimbalProfiler() override;

  void Reset(uint64_t CurrentSimNanos) override;
  void UpdateState(uint64_t CurrentSimNanos) override;

  //! Load the motor-to-gimbal lookup table (CSV in degrees, docs/gimbal.md) with the (i-j)
  //! tip/tilt sequence; clamp: queries beyond the motor range are clamped to its edge.
  //! interpolation: "slerp" (the paper's, default) or "cubic" (C2 spline of tip and tilt;
  //! sigma_rad > 0 [rad]: a smoothing spline for a measured table's noise; docs/gimbal.md).
  void setTableFile(const std::string& path, int eulerI = 1, int eulerJ = 2, bool clamp = false,
                    const std::string& interpolation = "slerp", double sigma_rad = 0.0);
  //! Path of the table loaded ("" before setTableFile).
  std::string getTableFile() const;
  //! [s] window that the profile covers ahead of each update (>= the module's period).
  void setProfileHorizon(double profileHorizon);
  double getProfileHorizon() const;
  //! [rad] tip and tilt limits (min <= max; +-inf: none).
  void setTipLimits(double tipMin, double tipMax);
  void setTiltLimits(double tiltMin, double tiltMax);
  //! What a commanded path leaving the limits does: "reject" (throw) or "flag" (count it).
  void setLimitAction(const std::string& action);
  std::string getLimitAction() const;
  //! Which inputs drive the gimbal: "profile" (motor1/2ProfileInMsg, exact) or "state"
  //! (motor1/2InMsg alone, e.g. Basilisk's stepperMotor).
  void setMotorInput(const std::string& input);
  std::string getMotorInput() const;
  //! The kinematic model: "step_geodesic" (default; the paper's per-step geodesic, the motors one
  //! at a time) or "table" (the table's attitude at both motors' instantaneous angles with its
  //! exact rates: any overlap, e.g. StepController.setMotorOrder("simultaneous")).
  void setKinematics(const std::string& kinematics);
  std::string getKinematics() const;
  //! A handle on the table loaded by setTableFile (shared, not copied; empty before), for
  //! ExactPrescribedMotionStateEffector.setGimbalTable.
  GimbalTable getTable() const;
  //! Commands ("profile") or excursions ("state") that left the limits ("flag"), and the
  //! message of the last one.
  int getLimitViolationCount() const;
  std::string getLastLimitViolation() const;

  ReadFunctor<StepperMotorMsgPayload> motor1InMsg;                       //!< "state": required
  ReadFunctor<StepperMotorMsgPayload> motor2InMsg;                       //!< "state": required
  ReadFunctor<StepperMotorProfileMsgPayload> motor1ProfileInMsg;         //!< "profile": required
  ReadFunctor<StepperMotorProfileMsgPayload> motor2ProfileInMsg;         //!< "profile": required
  Message<PrescribedRotationMsgPayload> prescribedRotationOutMsg;        //!< sigma_PM, rates
  Message<PrescribedTranslationMsgPayload> prescribedTranslationOutMsg;  //!< zeros (fixed mount)
  Message<GimbalAnglesMsgPayload> gimbalAnglesOutMsg;                    //!< tip, tilt and rates
  //! "profile": the analytic rotation over [t, t + profileHorizon] (exact coupling)
  Message<PrescribedRotationProfileMsgPayload> prescribedRotationProfileOutMsg;
  //! "profile": both motors' descriptions and the kinematic model over [t, t + profileHorizon]
  Message<GimbalMotionProfileMsgPayload> gimbalMotionProfileOutMsg;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gkbsk
