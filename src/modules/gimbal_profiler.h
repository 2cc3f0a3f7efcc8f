// GimbalProfiler: the two-axis lookup-table gimbal driven by two stepper motors (paper Stages 2-3),
// a thin adapter around the pure core of src/profiles/gimbal_profile.h.
//
// Inputs: config.motorInput chooses where the motion comes from.
// - MotorInput::kProfile (default): motor1ProfileInMsg and motor2ProfileInMsg
//   (StepperMotorProfileMsgPayload, written by StepperMotor.stepperMotorProfileOutMsg) are
//   required: they describe each motor's steps analytically, and the gimbal's motion is computed
//   exactly from them (each step follows the geodesic between the table attitudes at the step's
//   start and end angles, ERRATA item 3). motor1InMsg and motor2InMsg (Basilisk's
//   StepperMotorMsgPayload) are optional: when connected and written at the update time, their
//   theta must agree with the profile's angle within kMotorAngleConsistencyTol (catches crossed
//   wires).
// - MotorInput::kState: motor1InMsg and motor2InMsg are required and the profile inputs are not
//   read, so any motor writing StepperMotorMsgPayload (Basilisk's stepperMotor) drives the
//   gimbal. Each update takes the latest theta, thetaDot, thetaDDot of both motors
//   (gimbalFromMotorStates): the table's attitude at the angles and rates along the table cell
//   of the moving motor. No analytic motion is known, so prescribedRotationProfileOutMsg is not
//   written and profileHorizon is unused.
// config.kinematics = kStepGeodesic (default, the paper's): the motors must move one at a time
// (sequential actuation): overlapping steps (kProfile) or both thetaDot nonzero (kState) throw.
// kTable: the attitude is the table's at the instantaneous angles, any overlap of the motors'
// motions is allowed (profiles/table_kinematics.h), and the limits are checked along the actual
// path (findTableLimitViolation). GimbalState::movingMotor is 3 while both step.
//
// Outputs at update time t (right-hand limits at acceleration jumps):
// - prescribedRotationOutMsg: sigma_PM (short-set MRP of the whole [PM]), omega_PM_P = PhiDot e,
//   omegaPrime_PM_P = PhiDDot e (P = the gimbal frame F of the paper);
// - prescribedTranslationOutMsg: zeros (fixed mount);
// - gimbalAnglesOutMsg: tip, tilt (dcmToEuler2 of [PM]) and their rates (euler2Rates);
// - gimbalMotionProfileOutMsg (kProfile only, both kinematics): both motors' descriptions, the
//   kinematic model and the table's fingerprint, valid on [t, t + profileHorizon]: what the
//   exactly coupled dynamics evaluates (with the same table in its config) in either model.
// - prescribedRotationProfileOutMsg (kProfile, kStepGeodesic only): every step segment meeting
//   [t, t + profileHorizon], valid on that window, for consumers that evaluate the rotation at
//   any time (evaluatePrescribedProfile). Segment times are the motors' exact step times in ns.
//   The profile window must reach the next update: an update more than profileHorizon after the
//   previous one throws; a window holding more than kMaxProfileSegments steps throws.
//
// Limits (config.limits and the table's motor range). kProfile: whenever a motor's description
// changes (a new command), its whole remaining path is checked (each step's end attitude and
// geodesic midpoint). kState: every update's attitude is checked. limitAction kReject throws
// std::invalid_argument naming the offending step or angles; kFlag counts it in
// state().limitViolationCount (once per command in kProfile, once per excursion outside the
// limits in kState), keeps the message in lastLimitViolation and goes on (motor angles beyond the
// table are then clamped to its edge: a hard stop).
//
// Reset validates config, requires the inputs of config.motorInput to be connected and, when
// they are already written (motors reset first), writes every output at the reset time. config
// is read-only after Reset: UpdateState throws if it changed.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "framework/message.h"
#include "framework/messages.h"
#include "framework/sys_model.h"
#include "modules/profiler_common.h"  // kMotorAngleConsistencyTol
#include "profiles/gimbal_motion_plan.h"
#include "profiles/gimbal_profile.h"
#include "profiles/lookup_table.h"

namespace gimbalkit {

class GimbalProfiler : public SysModel {
 public:
  enum class LimitAction { kReject, kFlag };
  //! Which inputs drive the gimbal: the motors' analytic profiles or their sampled states.
  enum class MotorInput { kProfile, kState };

  struct Config {
    std::shared_ptr<const LookupTable> table{};  //!< motor-to-gimbal lookup table (required)
    double profileHorizon{1.0};  //!< [s] window of prescribedRotationProfileOutMsg, >= the period
    TipTiltLimits limits{};      //!< [rad] tip/tilt limits (default: none)
    LimitAction limitAction{LimitAction::kReject};  //!< what a path leaving the limits does
    MotorInput motorInput{MotorInput::kProfile};    //!< profile inputs or motor-state inputs
    //! The kinematic model: the paper's per-step geodesic (sequential motors only) or the
    //! table's slerp at the instantaneous angles with exact rates (any overlap). kProfile only.
    GimbalKinematics kinematics{GimbalKinematics::kStepGeodesic};
  };

  struct State {
    bool isReset{false};
    uint64_t lastUpdateTime{0};              //!< [ns] time of the last Reset output or update
    bool hasOutput{false};                   //!< outputs written at lastUpdateTime
    int limitViolationCount{0};              //!< commands (kProfile) or excursions (kState)
                                             //!< that left the limits (kFlag)
    bool outsideLimits{false};               //!< kState: the last update was outside them
    std::string lastLimitViolation{};        //!< message of the last one
    std::array<bool, 2> planSeen{};          //!< a motor description was checked
    std::array<uint64_t, 2> planEndTime{};   //!< [ns] end of each checked description
    std::array<double, 2> planFinalAngle{};  //!< [rad] final angle of each checked description
    GimbalState output{};                    //!< state written at lastUpdateTime
  };

  GimbalProfiler() = default;

  void Reset(uint64_t CurrentSimNanos) override;
  void UpdateState(uint64_t CurrentSimNanos) override;

  Config config{};  //!< set before Reset
  const State& state() const { return state_; }

  ReadFunctor<StepperMotorMsgPayload> motor1InMsg{this, "motor1InMsg"};
  ReadFunctor<StepperMotorMsgPayload> motor2InMsg{this, "motor2InMsg"};
  ReadFunctor<StepperMotorProfileMsgPayload> motor1ProfileInMsg{this, "motor1ProfileInMsg"};
  ReadFunctor<StepperMotorProfileMsgPayload> motor2ProfileInMsg{this, "motor2ProfileInMsg"};
  Message<PrescribedRotationMsgPayload> prescribedRotationOutMsg;
  Message<PrescribedTranslationMsgPayload> prescribedTranslationOutMsg;
  Message<GimbalAnglesMsgPayload> gimbalAnglesOutMsg;
  Message<PrescribedRotationProfileMsgPayload> prescribedRotationProfileOutMsg;
  Message<GimbalMotionProfileMsgPayload> gimbalMotionProfileOutMsg;

 private:
  void step(uint64_t t);       // read inputs, compute, write outputs at t
  void stepState(uint64_t t);  // the same for MotorInput::kState
  void publish(const GimbalState& g, uint64_t t);

  Config configUsed_{};
  uint64_t horizonNanos_{0};
  State state_{};
  void stepTable(uint64_t t, const DescribedMotion& m1, const DescribedMotion& m2);
  void writeMotionProfile(uint64_t t, uint64_t until);
  StepSegmentCache segmentCache_{};  // geodesics of the steps in progress (cleared by Reset)
  uint64_t tableFingerprint_{0};     // of configUsed_.table
};

}  // namespace gimbalkit
