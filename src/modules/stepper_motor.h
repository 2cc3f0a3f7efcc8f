// StepperMotor: a stepper motor driven by step commands (paper Stage 1), Basilisk's stepperMotor
// interface around the pure StepperProfile (src/profiles/stepper_profile.h, whose file comment
// gives the full semantics).
//
// - A new command is one whose timeWritten differs from the last one taken (a command written
//   before the first update counts). While no step is in progress it starts at the update time;
//   while a step is in progress that step finishes and the command starts exactly at the step's
//   end (not at the next update). A command arriving exactly at a step boundary starts there.
//   A zero-step command stops the motor at the end of the step in progress, never mid-step;
//   negative counts move backwards. stepCount counts the (signed) steps of the latest command
//   that has started; stepsCommanded is that command's count.
// - A command whose timeWritten is later than the update time is time-tagged: it arrives at
//   timeWritten exactly (StepperProfile::schedule), between updates or on one, and waits until
//   then as the description's pending run (stepsPendingStart). At most one command waits: a
//   newer one taken before that time withdraws it. timeWritten at or before the update time:
//   the command arrives at the update time, as above.
// - Outputs at an update time t are the exact analytic values at t. At an acceleration jump the
//   right-hand limit is written: at a switch instant thetaDDot = -thetaDDotMax sign; at a step's
//   end the next step's +thetaDDotMax sign if another step starts there, else 0. theta and
//   thetaDot are continuous (thetaDot = 0 at every step boundary).
// - stepperMotorProfileOutMsg describes the motion from the update time on (StepperMotion): a
//   consumer can evaluate the motor exactly at any later time until the next command.
// - Reset validates config, requires motorStepCommandInMsg to be connected and writes both
//   outputs (at rest at thetaInit), so that modules updated before the motor in the first tick
//   read a valid description. config is read-only after Reset: UpdateState throws if it changed.
#pragma once

#include <cstdint>
#include <optional>

#include "framework/message.h"
#include "framework/messages.h"
#include "framework/sys_model.h"
#include "profiles/stepper_profile.h"

namespace gimbalkit {

//! Payload <-> description (field by field; see StepperMotion).
StepperMotorProfileMsgPayload toProfilePayload(const StepperMotion& m);
StepperMotion motionFromPayload(const StepperMotorProfileMsgPayload& p);

class StepperMotor : public SysModel {
 public:
  struct Config {
    double thetaInit{0.0};     //!< [rad] initial angle
    double stepAngle{0.0};     //!< [rad] step angle dtheta > 0
    double stepTime{0.0};      //!< [s] step time dt > 0; set this or thetaDDotMax, the other 0
    double thetaDDotMax{0.0};  //!< [rad/s^2] maximum acceleration; dt = 2 sqrt(dtheta/thetaDDotMax)
  };

  struct State {
    std::optional<StepperProfile> profile{};  //!< motion history (built by Reset)
    bool commandSeen{false};                  //!< a command has been taken
    uint64_t lastCommandTimeWritten{0};       //!< [ns] timeWritten of the last command taken
    uint64_t lastUpdateTime{0};               //!< [ns] time of the last Reset or update
    StepperState output{};                    //!< state written at lastUpdateTime
  };

  StepperMotor() = default;

  void Reset(uint64_t CurrentSimNanos) override;
  void UpdateState(uint64_t CurrentSimNanos) override;

  Config config{};  //!< set before Reset

  const State& state() const { return state_; }
  //! Parameters validated by the last Reset (throws before the first Reset).
  const StepperParams& params() const;
  //! The motion history (throws before the first Reset).
  const StepperProfile& profile() const;

  ReadFunctor<MotorStepCommandMsgPayload> motorStepCommandInMsg{this, "motorStepCommandInMsg"};
  Message<StepperMotorMsgPayload> stepperMotorOutMsg{};
  Message<StepperMotorProfileMsgPayload> stepperMotorProfileOutMsg{};

 private:
  void writeOutputs(uint64_t t);

  Config configUsed_{};  // the config validated by Reset
  State state_{};
};

}  // namespace gimbalkit
