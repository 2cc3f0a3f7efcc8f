// StepController: sequential actuation of the two gimbal stepper motors (paper Stage 1, "motor 1
// completes its steps before motor 2 begins"). A request is two signed step counts, or a tip/tilt
// reference turned into counts by the table's inverse (stepCountsForTipTilt, ERRATA item 7). The
// first motor (config.firstMotor) is commanded at once; the second when the first one's last
// step has ended.
//
// Where requests come from (fixed in Reset by what is connected):
// - stepCountsInMsg connected: each new write (timeWritten changed; one written before the
//   first update counts) is a request;
// - tipTiltRefInMsg connected: likewise; the counts are computed when the first motor is
//   commanded, from both motors' angles then, and the residual is kept in state().solution;
// - neither: one request (config.motor1Steps, config.motor2Steps) at the first update.
// A request supersedes the one in progress: a moving motor finishes its step in progress and
// then follows the new request (steps of the old one not yet taken are dropped). If a motor
// other than the new first motor is moving, it is stopped first (zero-step command) and the new
// request starts at the first update at or after its stop.
//
// Timing: the end of a motor's motion is computed analytically from its
// StepperMotorProfileMsgPayload (motionEndTime / stopIfCommandedAt), never from a moving flag.
// The second motor is commanded at the first update at or after the first one's last step
// ends; it starts then. So when the motors' step time is a multiple of this module's period
// (updates on the same time grid) there is no gap between the two motions; otherwise the gap is
// less than one period. The controller must update before the motors in each tick (higher
// priority), so that a command written at t starts at t; the motors' Reset writes the profile
// message that the controller reads in the first tick.
//
// Limits (config.limits, with config.table and config.stepAngle): the plan of each request is
// known when its first motor is commanded (both counts), so it is checked then, whole.
//
// config.order = kSimultaneous: both motors are commanded at the request (each finishes the step
// in progress first, without stopping the other); the request is done when both have ended. The
// counts of a tip/tilt reference come from the motors' stop points then; the limits are checked
// along the simultaneous path. The gimbal profiler must use the table kinematics.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "framework/message.h"
#include "framework/messages.h"
#include "framework/sys_model.h"
#include "profiles/gimbal_profile.h"
#include "profiles/lookup_table.h"
#include "modules/stepper_motor.h"
#include "profiles/stepper_profile.h"

namespace gimbalkit {

class StepController : public SysModel {
 public:
  //! Whether the motors take turns (the paper's) or both start their commands at once.
  enum class MotorOrder { kSequential, kSimultaneous };

  struct Config {
    int motor1Steps{0};  //!< [steps] request without input message (0 when one is connected)
    int motor2Steps{0};  //!< [steps]
    int firstMotor{1};   //!< motor that moves first: 1 or 2 (kSequential)
    //! kSimultaneous: both motors are commanded when a request starts (a moving motor finishes
    //! its step in progress first); the plan check then follows the actual simultaneous path
    //! through the table (findTableLimitViolation). The gimbal needs table kinematics then.
    MotorOrder order{MotorOrder::kSequential};
    //! Table of the inverse lookup (tip/tilt mode) and of the plan check (limits set).
    std::shared_ptr<const LookupTable> table{};
    //! [rad] motor step angle (> 0), needed by the tip/tilt mode and the plan check.
    double stepAngle{0.0};
    //! [rad] tip/tilt limits (default: none). When any is finite, each request's whole plan
    //! (first motor's steps, then the second's, along the gimbal's step geodesics) is checked
    //! when it starts, before any motion, and a plan leaving the limits or the table throws
    //! std::invalid_argument naming the motor and the step.
    TipTiltLimits limits{};
  };

  enum class Phase {
    kIdle,      //!< no request in progress
    kStopping,  //!< waiting for a moving motor to stop before the request starts
    kFirst,     //!< the first motor is executing its count
    kSecond,    //!< the second motor is executing its count
    kBoth,      //!< both motors are executing their counts (kSimultaneous)
  };

  struct State {
    Phase phase{Phase::kIdle};
    bool requestSeen{false};             //!< a request message has been taken
    uint64_t lastRequestTimeWritten{0};  //!< [ns] its timeWritten
    bool configRequestDone{false};       //!< the config request has been issued
    bool tipTiltRequest{false};          //!< the request in progress is a tip/tilt reference
    double tipRef{0.0};                  //!< [rad] its reference
    double tiltRef{0.0};                 //!< [rad]
    std::array<int, 2> steps{};          //!< [steps] counts of the request, by motor (1, 2)
    uint64_t waitUntil{0};               //!< [ns] end of the motion being waited for
    uint64_t commandTime{0};             //!< [ns] when the awaited motor was commanded
    int awaitedMotor{0};                 //!< 1 or 2 (kFirst, kSecond), 0 otherwise
    bool hasSolution{false};             //!< solution holds the last tip/tilt solve
    StepCountSolution solution{};        //!< counts and residual of the last tip/tilt solve
    int commandsWritten{0};              //!< step commands written since Reset
  };

  StepController() = default;

  void Reset(uint64_t CurrentSimNanos) override;
  void UpdateState(uint64_t CurrentSimNanos) override;

  Config config{};  //!< set before Reset; read-only afterwards (UpdateState throws if changed)
  const State& state() const { return state_; }

  ReadFunctor<MotorStepCountsMsgPayload> stepCountsInMsg{this, "stepCountsInMsg"};
  ReadFunctor<GimbalTipTiltRefMsgPayload> tipTiltRefInMsg{this, "tipTiltRefInMsg"};
  ReadFunctor<StepperMotorProfileMsgPayload> motor1ProfileInMsg{this, "motor1ProfileInMsg"};
  ReadFunctor<StepperMotorProfileMsgPayload> motor2ProfileInMsg{this, "motor2ProfileInMsg"};
  Message<MotorStepCommandMsgPayload> motor1StepCommandOutMsg{};
  Message<MotorStepCommandMsgPayload> motor2StepCommandOutMsg{};

 private:
  enum class Source { kConfig, kStepCounts, kTipTilt };

  StepperMotion motion(int motor) const;  // description read from motor 1 or 2's profile
  void command(int motor, int steps, uint64_t t);
  void startRequest(uint64_t t);  // from state_ (counts or reference)
  void startFirst(uint64_t t);    // both motors at rest or the first moving
  void startSecond(uint64_t t);
  void startBoth(uint64_t t);  // kSimultaneous
  void checkPlan(const StepperMotion& mA, const StepperMotion& mB, uint64_t t) const;
  void advance(uint64_t t);  // phase transitions due at t
  int first() const { return configUsed_.firstMotor; }
  int second() const { return 3 - configUsed_.firstMotor; }

  Config configUsed_{};
  Source source_{Source::kConfig};
  State state_{};
  bool isReset_{false};
};

}  // namespace gimbalkit
