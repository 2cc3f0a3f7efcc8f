// SingleAxisProfiler: one stepper motor driving a body about a hinge axis fixed in the mount
// frame M through a gear ratio (a solar-array drive), a thin adapter around the pure core of
// src/profiles/single_axis_profile.h. A sibling of GimbalProfiler, with the same message style.
//
// Inputs: config.motorInput chooses where the motion comes from.
// - MotorInput::kProfile (default): motorProfileInMsg (StepperMotorProfileMsgPayload, written by
//   StepperMotor.stepperMotorProfileOutMsg) is required: it describes the motor's steps
//   analytically and the joint's motion is computed exactly from it. motorInMsg (Basilisk's
//   StepperMotorMsgPayload) is optional: when connected and written at the update time, its
//   theta must agree with the profile's angle within kMotorAngleConsistencyTol (crossed wires).
// - MotorInput::kState: motorInMsg is required and drives the joint from the motor's sampled
//   theta, thetaDot, thetaDDot (e.g. Basilisk's stepperMotor); no analytic motion is known, so
//   prescribedRotationProfileOutMsg is not written and profileHorizon is unused.
//
// Outputs at update time t (right-hand limits at acceleration jumps), theta being the joint
// angle = motor angle / config.gearRatio:
// - prescribedRotationOutMsg: sigma_PM of [PM] = R(theta, h_P) [P0M], omega_PM_P = thetaDot h_P,
//   omegaPrime_PM_P = thetaDDot h_P (h_P = [P0M] hingeAxis_M, the hinge axis in P components);
// - prescribedTranslationOutMsg: zeros (the hinge is at the mount origin);
// - hingedRigidBodyOutMsg: Basilisk's HingedRigidBodyMsgPayload, theta [rad] and thetaDot [rad/s]
//   of the joint;
// - prescribedRotationProfileOutMsg (kProfile only): every motor step meeting [t, t +
//   profileHorizon] as a rest-to-rest bang-bang segment of phiRef = +-stepAngle / gearRatio
//   about h_P, segment times the motor's exact step times in ns, valid on that window: what
//   SpacecraftHubDynamics evaluates at every RK4 stage in kExact. An update more than
//   profileHorizon after the previous one throws; a window holding more than kMaxProfileSegments
//   steps throws.
//
// Joint angle limits (config.limits): whenever the motor description changes (a new command),
// the whole remaining path is checked (kProfile); in kState every update's angle is checked.
// limitAction kReject throws std::invalid_argument naming the offending step or angle; kFlag
// counts it in state().limitViolationCount, keeps the message in lastLimitViolation and goes on.
//
// Reset validates config (errors name the field, its value and what is expected), requires the
// input of config.motorInput to be connected and, when it is already written (the motor reset
// first), writes every output at the reset time. config is read-only after Reset: UpdateState
// throws if it changed.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "framework/message.h"
#include "framework/messages.h"
#include "framework/sys_model.h"
#include "profiles/single_axis_profile.h"

namespace gimbalkit {

class SingleAxisProfiler : public SysModel {
 public:
  enum class LimitAction { kReject, kFlag };
  //! Which input drives the joint: the motor's analytic profile or its sampled state.
  enum class MotorInput { kProfile, kState };

  struct Config {
    Vec3 hingeAxis_M{Vec3::Zero()};  //!< [-] hinge axis, M components (required; normalised)
    double gearRatio{1.0};           //!< [-] motor angle per joint angle (> 0)
    Vec3 sigma_P0M{Vec3::Zero()};    //!< [-] MRP of P relative to M at joint angle 0
    double profileHorizon{1.0};      //!< [s] window of prescribedRotationProfileOutMsg
    JointAngleLimits limits{};       //!< [rad] joint angle limits (default: none)
    LimitAction limitAction{LimitAction::kReject};  //!< what a path leaving the limits does
    MotorInput motorInput{MotorInput::kProfile};    //!< profile input or motor-state input
  };

  struct State {
    bool isReset{false};
    uint64_t lastUpdateTime{0};        //!< [ns] time of the last Reset output or update
    bool hasOutput{false};             //!< outputs written at lastUpdateTime
    int limitViolationCount{0};        //!< commands (kProfile) or excursions (kState) that
                                       //!< left the limits (kFlag)
    bool outsideLimits{false};         //!< kState: the last update was outside them
    std::string lastLimitViolation{};  //!< message of the last one
    bool planSeen{false};              //!< a motor description was checked
    uint64_t planEndTime{0};           //!< [ns] end of the description checked last
    double planFinalAngle{0.0};        //!< [rad] its final motor angle
    SingleAxisState output{};          //!< state written at lastUpdateTime
  };

  SingleAxisProfiler() = default;

  void Reset(uint64_t CurrentSimNanos) override;
  void UpdateState(uint64_t CurrentSimNanos) override;

  Config config{};  //!< set before Reset
  const State& state() const { return state_; }
  //! The drive validated by the last Reset (throws before the first Reset).
  const SingleAxisDrive& drive() const;

  ReadFunctor<StepperMotorMsgPayload> motorInMsg{this, "motorInMsg"};
  ReadFunctor<StepperMotorProfileMsgPayload> motorProfileInMsg{this, "motorProfileInMsg"};
  Message<PrescribedRotationMsgPayload> prescribedRotationOutMsg;
  Message<PrescribedTranslationMsgPayload> prescribedTranslationOutMsg;
  Message<HingedRigidBodyMsgPayload> hingedRigidBodyOutMsg;
  Message<PrescribedRotationProfileMsgPayload> prescribedRotationProfileOutMsg;

 private:
  void step(uint64_t t);       // kProfile: read the input, compute, write the outputs at t
  void stepState(uint64_t t);  // the same for MotorInput::kState
  void checkPlan(const DescribedMotion& m, uint64_t t);
  void publish(const SingleAxisState& s, uint64_t t);

  Config configUsed_{};
  std::optional<SingleAxisDrive> drive_{};
  uint64_t horizonNanos_{0};
  State state_{};
};

}  // namespace gimbalkit
