// ExactPrescribedMotionStateEffector: a Basilisk StateEffector (and SysModel) carrying a tree of
// prescribed bodies whose rotations are analytic profiles (prescribedRotationProfileInMsg, written
// by gimbalkit_bsk's GimbalProfiler or SingleAxisProfiler, or gimbalMotionProfileInMsg with the
// gimbal's table), evaluated with gimbalkit's core at every integrator stage time: mass
// properties, back-substitution contributions, energy and momentum contributions all come from the
// exact prescribed states at that time. It has no state of its own.
//
// The tree: body 0 (the one-body effector's, configured by the single-body setters setMass, ...,
// whose ports are the effector's own) and the bodies added by addBody, each attached to the hub or
// to an earlier body of the same effector through its mount frame M fixed in that parent (r_MB_B
// and sigma_MB in the parent's frame: the hub's B, or the parent's P). Each body has its own
// ports (body(i): body 0's are the effector's members) and rest state. Its motion relative to B is
// composed from its parent's and its own (dynamics/prescribed_tree_terms.h, the transport
// theorem), and the effector reports the sums over its bodies. Thrusters fixed in a body
// (addThruster) push with their force at every stage.
//
// Timing: the profiles (and the optional prescribedTranslationInMsg samples) are read at the step
// boundaries the spacecraft reports, modifyStates(t) after each step and when the spacecraft
// links the effector, and cached for the step that starts there; a stage is never served by the
// live message (the profiler rewrites it at its tick before the spacecraft integrates the step
// ending there). A cached profile that does not cover a stage time is refused (RuntimeError).
// So the result does not depend on where the effector sits in a task, or whether it is in one.
//
// gimbalMotionProfileInMsg (GimbalProfiler.gimbalMotionProfileOutMsg: both motors and the
// kinematic model, step geodesic or table) takes precedence over prescribedRotationProfileInMsg
// when it is connected and written; it needs the body's gimbal table (setGimbalTable /
// setBodyGimbalTable with profiler.getTable(): shared, and the message's tableFingerprint must be
// its fingerprint). The effector then evaluates gimbalkit's GimbalMotionPlan at every stage.
// Every body's breakpoints (acceleration jumps and, in table kinematics, the node crossings) are
// published, as one sorted list, to svIntegratorSplitRK4 (split_protocol.h), and the hub's velocity
// jump at a node crossing (the whole tree's, dynamics/velocity_jump.h) with them.
// Without a written profile (or with the inputs unconnected) a body rests at its sigma_PM.
// Basilisk's integTime is snapped to the profile's ns breakpoints (modules/profile_stage_motion.h).
// Outputs are written when the spacecraft writes its own (after each step, and at Reset), per
// body: prescribedRotationOutMsg / prescribedTranslationOutMsg (the state at that time, right
// limit), prescribedMotionConfigLogOutMsg (Pc and P relative to N) and mountReactionOutMsg (the
// body's subtree's force and torque on its parent at the step's last equations-of-motion
// evaluation, and from it the joint's load and the motors' torques J_i . L, L the joint's torque
// on the subtree about P).
#pragma once

#include <Eigen/Dense>
#include <cstddef>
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

//! One body's ports (ExactPrescribedMotionStateEffector::body(i)). Body 0's are the effector's own
//! members (the effector derives from this), so a one-body script reads as Basilisk's effector.
struct ExactPrescribedBodyPorts {
  ReadFunctor<PrescribedRotationProfileMsgPayload> prescribedRotationProfileInMsg;  //!< optional
  //! optional; takes precedence over prescribedRotationProfileInMsg (needs the body's table)
  ReadFunctor<GimbalMotionProfileMsgPayload> gimbalMotionProfileInMsg;
  ReadFunctor<PrescribedTranslationMsgPayload> prescribedTranslationInMsg;  //!< optional
  Message<PrescribedRotationMsgPayload> prescribedRotationOutMsg;           //!< state at each step
  Message<PrescribedTranslationMsgPayload> prescribedTranslationOutMsg;     //!< state at each step
  Message<SCStatesMsgPayload>
      prescribedMotionConfigLogOutMsg;  //!< r_PcN_N, v_PcN_N, sigma_PN, omega_PN_P
  //! the subtree's force and torque on its parent, the joint's load, the motor torques
  Message<MountReactionMsgPayload> mountReactionOutMsg;
};

class ExactPrescribedMotionStateEffector : public StateEffector,
                                           public SysModel,
                                           public ExactPrescribedBodyPorts {
 public:
  ExactPrescribedMotionStateEffector();
  ~ExactPrescribedMotionStateEffector() override;

  //! A body of the tree (Basilisk's prescribedMotionStateEffector body parameters); parent -1: on
  //! the hub (r_MB_B, sigma_MB in B), else an earlier body's index (r_MB_B, sigma_MB in its P).
  //! Returns its index: 0 for the first body (the one the single-body setters describe, so a
  //! first addBody after them appends body 1), then 1, 2, ... ValueError for a bad value or
  //! parent; RuntimeError once the spacecraft has linked the effector.
  int addBody(double mass, Eigen::Matrix3d IPntPc_P, Eigen::Vector3d r_PcP_P,
              Eigen::Vector3d r_MB_B, Eigen::Vector3d sigma_MB, int parent = -1);
  //! Bodies so far (0 until addBody or a single-body setter; the effector then carries one
  //! body with the defaults, 1 kg on the hub at B, when the spacecraft links it).
  int getNumBodies() const;
  //! Body i's ports (body(0): the effector's own); IndexError-like ValueError for a bad i.
  ExactPrescribedBodyPorts& body(int i);
  int getBodyParent(int i) const;
  //! [-] body i's attitude relative to its mount before any profile (or without the input)
  void setBodySigma_PM(int i, Eigen::Vector3d sigma_PM);
  //! [m] body i's position relative to its mount without prescribedTranslationInMsg
  void setBodyR_PM_M(int i, Eigen::Vector3d r_PM_M);
  //! Body i's gimbal table for its gimbalMotionProfileInMsg (the profiler's, shared).
  void setBodyGimbalTable(int i, const GimbalTable& table);
  Eigen::Vector3d getBodySigma_PM(int i) const;
  Eigen::Vector3d getBodyR_PM_M(int i) const;

  //! A thruster fixed in body `body`: force thrust * thrDir_P (the force on the spacecraft, P
  //! components, normalised) at thrLoc_P (relative to the body's P), at every stage from the
  //! body's exact state; the mount reactions count it. Returns its index.
  int addThruster(int body, Eigen::Vector3d thrLoc_P, Eigen::Vector3d thrDir_P, double thrust);
  void setThrust(int j, double thrust);  //!< [N] >= 0
  double getThrust(int j) const;
  int getNumThrusters() const;

  //! Body 0's parameters, as Basilisk's prescribedMotionStateEffector (ValueError on bad values).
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
  //! Velocity jumps of the prescribed motions computed for the hub since Reset (table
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

 private:
  //! Cache the motions for the step starting at t_s (a profile re-validated only when a new
  //! one was written, and the translation samples) and publish the step start and jump instants.
  void cacheStep(double t_s);
  //! The prescribed states and their terms at stage time t (computed once per stage: the
  //! spacecraft calls the mass properties, contributions and derivatives at the same t).
  void serveStage(double t);
  //! At the stage closing a (sub)step on a velocity-jump instant: the hub's velocity jump there,
  //! for the splitting integrator (split_protocol.h).
  void armVelocityJump(double t);
  //! The property names and the hub's states and mass properties (registerStates, linkInStates).
  void createProperties(DynParamManager& states);
  //! Body i's outputs at the step start (writeOutputStateMessages).
  void writeBody(std::size_t i, uint64_t integTimeNanos);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gkbsk
