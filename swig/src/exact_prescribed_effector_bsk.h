// ExactPrescribedMotionStateEffector: a Basilisk StateEffector (and SysModel) for a prescribed
// body whose rotation is the analytic profile of prescribedRotationProfileInMsg (written by
// gimbalkit_bsk's GimbalProfiler), evaluated with gimbalkit's core at every integrator stage time:
// mass properties, back-substitution contributions, energy and momentum contributions all come
// from the exact prescribed state at that time. It has no sigma_PM state of its own.
//
// Timing: the profile (and the optional prescribedTranslationInMsg sample) is read at the step
// boundaries the spacecraft reports, modifyStates(t) after each step and when the spacecraft
// links the effector, and cached for the step that starts there; a stage is never served by the
// live message (the profiler rewrites it at its tick before the spacecraft integrates the step
// ending there). A cached profile that does not cover a stage time is refused (RuntimeError).
// So the result does not depend on where the effector sits in a task, or whether it is in one.
//
// gimbalMotionProfileInMsg (GimbalProfiler.gimbalMotionProfileOutMsg: both motors and the
// kinematic model, step geodesic or table) takes precedence over prescribedRotationProfileInMsg
// when it is connected and written; it needs setGimbalTable(profiler.getTable()) (the table is
// shared, and the message's tableFingerprint must be its fingerprint). The effector then evaluates
// gimbalkit's GimbalMotionPlan at every stage and publishes its breakpoints (both motors'
// acceleration jumps and, in table kinematics, the node crossings) to svIntegratorSplitRK4.
// Without a written profile (or with the inputs unconnected) the platform rests at setSigma_PM.
// Basilisk's integTime is snapped to the profile's ns breakpoints (modules/profile_stage_motion.h).
// Outputs are written when the spacecraft writes its own (after each step, and at Reset):
// prescribedRotationOutMsg / prescribedTranslationOutMsg (the state at that time, right limit),
// prescribedMotionConfigLogOutMsg (Pc and P relative to N) and mountReactionOutMsg (the mount's
// force and torque on the hub at the step's last equations-of-motion evaluation, and from it the
// gimbal motors' torques J_i . L, L the mount's torque on the platform about P; zero without a
// gimbal motion profile).
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <memory>

#include "architecture/_GeneralModuleFiles/sys_model.h"
#include "architecture/messaging/messaging.h"
#include "architecture/msgPayloadDefC/PrescribedRotationMsgPayload.h"
#include "architecture/msgPayloadDefC/PrescribedTranslationMsgPayload.h"
#include "architecture/msgPayloadDefC/SCStatesMsgPayload.h"
#include "architecture/utilities/avsEigenMRP.h"
#include "gimbal_table.h"
#include "msgPayloadDefC/GimbalMotionProfileMsgPayload.h"
#include "msgPayloadDefC/MountReactionMsgPayload.h"
#include "msgPayloadDefC/PrescribedRotationProfileMsgPayload.h"
#include "simulation/dynamics/_GeneralModuleFiles/stateEffector.h"

namespace gkbsk {

class ExactPrescribedMotionStateEffector : public StateEffector, public SysModel {
 public:
  ExactPrescribedMotionStateEffector();
  ~ExactPrescribedMotionStateEffector() override;

  //! Body parameters, as Basilisk's prescribedMotionStateEffector (ValueError on bad values).
  void setMass(double mass);                   //!< [kg] > 0
  void setIPntPc_P(Eigen::Matrix3d IPntPc_P);  //!< [kg m^2] about Pc, P components
  void setR_PcP_P(Eigen::Vector3d r_PcP_P);    //!< [m]
  void setR_MB_B(Eigen::Vector3d r_MB_B);      //!< [m]
  void setSigma_MB(Eigen::Vector3d sigma_MB);  //!< [-] MRP of M relative to B
  //! [-] attitude of P relative to M before any profile is written (or without the input)
  void setSigma_PM(Eigen::Vector3d sigma_PM);
  //! [m] position of P relative to M without prescribedTranslationInMsg
  void setR_PM_M(Eigen::Vector3d r_PM_M);
  //! The gimbal's lookup table for gimbalMotionProfileInMsg: the profiler's, shared
  //! (gimbal.getTable()); ValueError for an empty handle.
  void setGimbalTable(const GimbalTable& table);
  GimbalTable getGimbalTable() const;
  double getMass() const;
  Eigen::Matrix3d getIPntPc_P() const;
  Eigen::Vector3d getR_PcP_P() const;
  Eigen::Vector3d getR_MB_B() const;
  Eigen::Vector3d getSigma_MB() const;
  Eigen::Vector3d getSigma_PM() const;
  Eigen::Vector3d getR_PM_M() const;
  //! Equations-of-motion evaluations served since Reset (a diagnostic: 4 per RK4 (sub)step).
  uint64_t getStageCount() const;
  //! Velocity jumps of the prescribed motion computed for the hub since Reset (table
  //! kinematics: node crossings while turning); svIntegratorSplitRK4 applies them.
  uint64_t getVelocityJumpCount() const;

  // SysModel
  void Reset(uint64_t CurrentSimNanos) override;
  void UpdateState(uint64_t CurrentSimNanos) override;

  // StateEffector
  void registerStates(DynParamManager& states) override;
  void linkInStates(DynParamManager& states) override;
  void updateEffectorMassProps(double integTime) override;
  void updateContributions(double integTime, BackSubMatrices& backSubContr, Eigen::MRPd sigma_BN,
                           Eigen::Vector3d omega_BN_B, Eigen::Vector3d g_N) override;
  void updateEnergyMomContributions(double integTime, Eigen::Vector3d& rotAngMomPntCContr_B,
                                    double& rotEnergyContr, Eigen::Vector3d omega_BN_B) override;
  void modifyStates(double integTime) override;
  void computeDerivatives(double integTime, Eigen::Vector3d rDDot_BN_N,
                          Eigen::Vector3d omegaDot_BN_B, Eigen::MRPd sigma_BN) override;
  void writeOutputStateMessages(uint64_t integTimeNanos) override;

  ReadFunctor<PrescribedRotationProfileMsgPayload> prescribedRotationProfileInMsg;  //!< optional
  //! optional; takes precedence over prescribedRotationProfileInMsg (needs setGimbalTable)
  ReadFunctor<GimbalMotionProfileMsgPayload> gimbalMotionProfileInMsg;
  ReadFunctor<PrescribedTranslationMsgPayload> prescribedTranslationInMsg;  //!< optional
  Message<PrescribedRotationMsgPayload> prescribedRotationOutMsg;           //!< state at each step
  Message<PrescribedTranslationMsgPayload> prescribedTranslationOutMsg;     //!< state at each step
  Message<SCStatesMsgPayload>
      prescribedMotionConfigLogOutMsg;  //!< r_PcN_N, v_PcN_N, sigma_PN, omega_PN_P
  //! mount force and torque on the hub, motor torques
  Message<MountReactionMsgPayload> mountReactionOutMsg;

 private:
  //! Cache the motion for the step starting at t_s (the profile re-validated only when a new
  //! one was written, and the translation sample) and publish the step start and jump instants.
  void cacheStep(double t_s);
  //! The prescribed state and its terms at stage time t (computed once per stage: the
  //! spacecraft calls the mass properties, contributions and derivatives at the same t).
  void serveStage(double t);
  //! At the stage closing a (sub)step on a velocity-jump instant: the hub's velocity jump there,
  //! for the splitting integrator (split_protocol.h).
  void armVelocityJump(double t);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gkbsk
