// gimbalkit's SingleAxisProfiler (src/modules/single_axis_profiler.h) as a Basilisk module: a thin
// SysModel that owns the gimbalkit module, mirrors its inputs into it before each update and
// copies its outputs to Basilisk messages after. One stepper motor turns the body about a hinge
// axis fixed in the mount frame M through a gear ratio (a solar-array drive).
//
// setMotorInput("profile") (default): motorProfileInMsg (the extension's StepperMotorProfileMsg,
// written by gimbalkit_bsk's StepperMotor) is required and the joint's motion is computed exactly
// from the motor's analytic step description; motorInMsg (Basilisk's StepperMotorMsg) is an
// optional consistency check. setMotorInput("state"): motorInMsg alone drives the joint (theta,
// thetaDot, thetaDDot at each update), so Basilisk's own stepperMotor can drive it.
// Outputs: prescribedRotationOutMsg (Basilisk's prescribedMotionStateEffector reads it),
// prescribedTranslationOutMsg (zeros), hingedRigidBodyOutMsg (Basilisk's HingedRigidBodyMsg: the
// joint angle = motor angle / gearRatio and its rate) and ("profile" only)
// prescribedRotationProfileOutMsg: the analytic rotation over [t, t + profileHorizon] for
// gimbalkit_bsk's ExactPrescribedMotionStateEffector.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "architecture/_GeneralModuleFiles/sys_model.h"
#include "architecture/messaging/messaging.h"
#include "architecture/msgPayloadDefC/HingedRigidBodyMsgPayload.h"
#include "architecture/msgPayloadDefC/PrescribedRotationMsgPayload.h"
#include "architecture/msgPayloadDefC/PrescribedTranslationMsgPayload.h"
#include "architecture/msgPayloadDefC/StepperMotorMsgPayload.h"
#include "msgPayloadDefC/PrescribedRotationProfileMsgPayload.h"
#include "msgPayloadDefC/StepperMotorProfileMsgPayload.h"

namespace gkbsk {

class SingleAxisProfiler : public SysModel {
 public:
  SingleAxisProfiler();
  ~SingleAxisProfiler() override;

  void Reset(uint64_t CurrentSimNanos) override;
  void UpdateState(uint64_t CurrentSimNanos) override;

  //! [-] hinge axis in M components (nonzero; normalised at Reset). Required.
  void setHingeAxis_M(Eigen::Vector3d hingeAxis_M);
  Eigen::Vector3d getHingeAxis_M() const;
  //! [-] motor angle per joint angle (> 0): joint angle = motor angle / gearRatio.
  void setGearRatio(double gearRatio);
  double getGearRatio() const;
  //! [-] MRP of P relative to M at joint angle 0.
  void setSigma_P0M(Eigen::Vector3d sigma_P0M);
  Eigen::Vector3d getSigma_P0M() const;
  //! [s] window that the profile covers ahead of each update (>= the module's period).
  void setProfileHorizon(double profileHorizon);
  double getProfileHorizon() const;
  //! [rad] joint angle limits (min <= max; +-inf: none).
  void setJointLimits(double thetaMin, double thetaMax);
  double getThetaMin() const;
  double getThetaMax() const;
  //! What a commanded path leaving the limits does: "reject" (throw) or "flag" (count it).
  void setLimitAction(const std::string& action);
  std::string getLimitAction() const;
  //! Which input drives the joint: "profile" (motorProfileInMsg, exact) or "state" (motorInMsg).
  void setMotorInput(const std::string& input);
  std::string getMotorInput() const;
  //! Commands ("profile") or excursions ("state") that left the limits ("flag"), and the
  //! message of the last one.
  int getLimitViolationCount() const;
  std::string getLastLimitViolation() const;

  ReadFunctor<StepperMotorMsgPayload> motorInMsg;                        //!< "state": required
  ReadFunctor<StepperMotorProfileMsgPayload> motorProfileInMsg;          //!< "profile": required
  Message<PrescribedRotationMsgPayload> prescribedRotationOutMsg;        //!< sigma_PM, rates
  Message<PrescribedTranslationMsgPayload> prescribedTranslationOutMsg;  //!< zeros
  Message<HingedRigidBodyMsgPayload> hingedRigidBodyOutMsg;              //!< joint theta, rate
  //! "profile": the analytic rotation over [t, t + profileHorizon] (exact coupling)
  Message<PrescribedRotationProfileMsgPayload> prescribedRotationProfileOutMsg;

 private:
  void publish(uint64_t CurrentSimNanos);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gkbsk
