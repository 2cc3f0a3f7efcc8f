// Stepper motor profile (paper Stage 1, Eqs. 2-5 with the ERRATA corrections): each step of
// angle dtheta is a rest-to-rest bang-bang of duration dt, +a for the first half and -a for the
// second (signs flipped for backward steps), a = 4 dtheta / dt^2. Pure: no scheduler, no messages.
//
// Time is uint64_t nanoseconds. The step duration is a whole number of ns; step k of a command
// whose first step starts at T0 occupies [T0 + k dt, T0 + (k+1) dt], exactly, whatever the
// sampling. The angle at a step boundary is thetaInit + p * dtheta with p the cumulative signed
// step position (one product, one sum: no accumulated rounding over any number of steps).
//
// Command semantics (StepperProfile::command and schedule, also those of the StepperMotor module):
// - a command arriving while no step is in progress starts at its arrival time;
// - a command arriving strictly inside a step lets that step finish and starts exactly at the
//   step's end (the earlier command's later steps are dropped); it is "pending" until then, and
//   a newer command arriving before that end replaces it;
// - a command arriving exactly at a step boundary starts there: the step that would have begun
//   at that instant is not taken;
// - zero steps: the motor stays at rest (or stops at the end of the step in progress);
//   negative counts move backwards.
// - a command may be known before it arrives (schedule: known at `now`, arriving at `at`, a
//   time-tagged command when at > now); until `at` it *waits*, and at most one command waits: a
//   newer command known before `at` withdraws it (what it did to the run before it is undone
//   exactly) and then takes effect itself. A waiting command is described from `now` on
//   (describe) as the pending run, after a rest when it starts after the steps in progress.
//
// Values at jump instants: theta and thetaDot are continuous. thetaDDot jumps at a step's start,
// switch and end; Limit::kRight (the default) gives the value just after the instant: at a start
// +a sign, at the switch -a sign, at an end the next step's +a sign if another step starts there
// and 0 otherwise. Limit::kLeft gives the value just before. stepPosition, stepCount and moving
// are right-continuous (a step counts as completed at its end instant with kRight).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "math/bang_bang.h"

namespace gimbalkit {

//! Validated step parameters. The step time is held as whole nanoseconds (the given step time
//! rounded once, to nearest); the acceleration actually used is 4 stepAngle / stepTime^2 with
//! that rounded time, so that every step covers exactly stepAngle. The rounding changes the step
//! time by at most 0.5 ns (relative 1e-9 for a step time of 0.5 s or more) and the acceleration
//! by about twice that relative amount.
class StepperParams {
 public:
  //! From the step angle dtheta [rad] and step time dt [s], both finite and > 0.
  static StepperParams fromStepTime(double stepAngle, double stepTime);
  //! From dtheta [rad] and the maximum acceleration [rad/s^2] (Eq. 2: dt = 2 sqrt(dtheta/a)).
  static StepperParams fromMaxAcceleration(double stepAngle, double thetaDDotMax);

  //! [ns] Nearest whole number of nanoseconds to t_s seconds, rounded once from the exact
  //! product t_s * 1e9 (ties to even, as the framework's sec2nano). Throws unless t_s is
  //! finite, >= 0 and at most 9.2e9 s.
  static uint64_t roundNanos(const char* name, double t_s);

  double stepAngle() const { return stepAngle_; }        //!< [rad] dtheta > 0
  uint64_t stepNanos() const { return stepNanos_; }      //!< [ns] dt
  double stepTime() const { return stepTime_; }          //!< [s] stepNanos * 1e-9
  double thetaDDotMax() const { return thetaDDotMax_; }  //!< [rad/s^2] 4 dtheta / dt^2

 private:
  StepperParams(double stepAngle, uint64_t stepNanos);
  double stepAngle_{0.0};
  uint64_t stepNanos_{0};
  double stepTime_{0.0};
  double thetaDDotMax_{0.0};
};

//! Motor kinematics at one instant.
struct StepperKinematics {
  double theta{0.0};        //!< [rad] angle
  double thetaDot{0.0};     //!< [rad/s] rate
  double thetaDDot{0.0};    //!< [rad/s^2] acceleration (one-sided at jumps, see the file comment)
  int64_t stepPosition{0};  //!< [steps] cumulative signed steps completed
  bool moving{false};       //!< a step is in progress (on the chosen side of a boundary)
};

//! Kinematics plus the command being executed.
struct StepperState : StepperKinematics {
  int stepsCommanded{0};  //!< [steps] signed count of the latest command started (0 if none)
  int stepCount{0};       //!< [steps] signed steps of that command completed
};

//! One step: [t0, tf], switching at ts, from theta0 to thetaRef.
struct StepDescription {
  uint64_t t0{0};          //!< [ns] start
  uint64_t tf{0};          //!< [ns] end, t0 + step duration
  double ts{0.0};          //!< [ns] switch time t0 + duration/2 (half-integer for an odd duration)
  double theta0{0.0};      //!< [rad] angle at t0
  double thetaRef{0.0};    //!< [rad] angle at tf, theta0 +- stepAngle
  int direction{0};        //!< +1 forward, -1 backward, 0 before any step
  bool inProgress{false};  //!< the step is in progress (false: the last step taken, at rest)
};

//! The motion from stepStartTime on, as carried by StepperMotorProfileMsgPayload: stepsRemaining
//! back-to-back steps of stepAngle starting at stepStartTime (run A, ending at endA), then
//! |stepsPending| back-to-back steps of sign(stepsPending) |stepAngle| (run B: a command waiting
//! for the step in progress to end, or for its tagged time) starting at
//! max(endA, stepsPendingStart), then rest; between the two runs the motor rests at the end of
//! A. When no step is in progress, stepStartTime is the start of the last step taken and
//! stepsRemaining is 1 (that step); before any step it is the profile's start time with
//! stepsRemaining 0 and stepAngle 0 (the pending run's direction when one waits). Enough to
//! evaluate the motor at any later time while no new command becomes known.
struct StepperMotion {
  int64_t stepPosition{0};    //!< [steps] cumulative signed steps completed at the description time
  bool moving{false};         //!< a step is in progress at the description time
  uint64_t stepStartTime{0};  //!< [ns] start of the step in progress (or of the last one taken)
  uint64_t stepDuration{0};   //!< [ns] duration of every step
  double thetaStepStart{0.0};  //!< [rad] angle at stepStartTime
  double stepAngle{0.0};       //!< [rad] signed angle of each of those steps
  int64_t stepsRemaining{0};  //!< [steps] steps from stepStartTime on, the one in progress included
  int64_t stepsPending{0};    //!< [steps] signed steps of the command that starts after them
  //! [ns] earliest start of the pending steps: they start at max(endA, stepsPendingStart), so 0
  //! (or any time up to endA) means right after run A; later, a rest until then
  uint64_t stepsPendingStart{0};
};

namespace detail {
// A run of n back-to-back steps from `start`; the angle at boundary j is
// base + (offset + sign j) * dtheta and the step position there positionStart + sign j.
struct RunGeometry {
  uint64_t start{0};
  int64_t n{0};
  int sign{0};
  double base{0.0};
  int64_t offset{0};
  int64_t positionStart{0};

  double boundaryAngle(int64_t j, double dtheta) const {
    return base + static_cast<double>(offset + sign * j) * dtheta;
  }
};
// A description as its two runs: the command in progress, then the pending one (b.start is
// endA without pending steps, else max(endA, stepsPendingStart)).
struct MotionRuns {
  RunGeometry a{};
  RunGeometry b{};
  uint64_t endA{0};
};
}  // namespace detail

struct MotionStep;
struct MotionPhase;
struct StepRange;

//! A StepperMotion validated once, for repeated queries in a hot path (the free functions below
//! validate their StepperMotion at every call; these methods do not, and take their arguments
//! in range: 0 <= k < steps(), t0 <= t1).
class DescribedMotion {
 public:
  //! Throws std::invalid_argument for an inconsistent description.
  explicit DescribedMotion(const StepperMotion& m);
  const StepperMotion& motion() const { return m_; }
  int64_t steps() const { return runs_.a.n + runs_.b.n; }   //!< describedSteps
  uint64_t endTime() const;                                 //!< motionEndTime
  MotionStep step(int64_t k) const;                         //!< describedStep
  MotionPhase phaseAt(uint64_t t, Limit limit) const;       //!< motionPhaseAt
  StepRange meeting(uint64_t t0, uint64_t t1) const;        //!< stepsMeeting
  StepperKinematics at(uint64_t t, Limit limit) const;      //!< evaluateMotion (checks t)
  const detail::MotionRuns& runs() const { return runs_; }  //!< the two runs, in integer ns

 private:
  // t (on the side of limit) is in or after the pending run, not before it.
  bool inPending(uint64_t t, Limit limit) const;

  StepperMotion m_{};
  detail::MotionRuns runs_{};
};

//! End of the described motion: the end of run B (see StepperMotion) when it has steps, else
//! endA = stepStartTime + stepsRemaining stepDuration.
uint64_t motionEndTime(const StepperMotion& m);

//! Number of steps described: stepsRemaining + |stepsPending| (throws for an inconsistent
//! description, as every function below).
int64_t describedSteps(const StepperMotion& m);

//! Step k of a description (0: the step at stepStartTime), in exact integer time.
struct MotionStep {
  int64_t index{0};      //!< [-] k
  uint64_t t0{0};        //!< [ns] start: its run's start + (k - the run's first index) stepDuration
  uint64_t duration{0};  //!< [ns] stepDuration
  double thetaStart{0.0};  //!< [rad] angle at t0 (the same double evaluateMotion gives there)
  double thetaEnd{0.0};    //!< [rad] angle at t0 + duration
  uint64_t tf() const { return t0 + duration; }  //!< [ns] end
};
//! Described step k, 0 <= k < describedSteps(m).
MotionStep describedStep(const StepperMotion& m, int64_t k);

//! Where the described motor is at t, decided in integer ns: inside a step (at a boundary,
//! Limit::kLeft takes the step ending there and Limit::kRight the one starting there) or at
//! rest. Before stepStartTime, and at it from the left, the motor rests at thetaStepStart (what
//! came before is not described); between the two runs it rests at the end of run A; after the
//! last step it rests at that step's end angle.
struct MotionPhase {
  bool moving{false};  //!< inside a step on the chosen side
  MotionStep step{};   //!< that step (moving only)
  uint64_t tau{0};     //!< [ns] t - step.t0, in [0, step.duration] (moving only)
  double theta{0.0};   //!< [rad] the rest angle (not moving) or step.thetaStart (moving)
};
MotionPhase motionPhaseAt(const StepperMotion& m, uint64_t t, Limit limit = Limit::kRight);
MotionPhase motionPhaseAt(const StepperMotion&, double, Limit = Limit::kRight) = delete;  // ns

//! Described steps whose closed interval [t0_k, tf_k] meets [t0, t1] (t0 <= t1): indices
//! first..last, first > last when there are none.
struct StepRange {
  int64_t first{0};
  int64_t last{-1};
  int64_t count() const { return last >= first ? last - first + 1 : 0; }
};
StepRange stepsMeeting(const StepperMotion& m, uint64_t t0, uint64_t t1);

//! Kinematics of the described motion at t. Throws std::invalid_argument for an inconsistent
//! description, for t < stepStartTime, and for the left limit at stepStartTime when a step starts
//! there (what came before is not described).
StepperKinematics evaluateMotion(const StepperMotion& m, uint64_t t, Limit limit = Limit::kRight);

//! Where the described motor comes to rest if a zero-step command arrives at t (>= stepStartTime):
//! the end of the step in progress at t, or t itself if none is (between the two runs: at the
//! end of run A, the waiting run withdrawn).
struct StopPoint {
  uint64_t time{0};         //!< [ns] when the motor is at rest
  double theta{0.0};        //!< [rad] its angle there
  int64_t stepPosition{0};  //!< [steps] its step position there
};
StopPoint stopIfCommandedAt(const StepperMotion& m, uint64_t t);

//! Analytic history of one stepper motor driven by step commands.
class StepperProfile {
 public:
  //! Motor at rest at thetaInit [rad] (finite) from startTime [ns] on.
  StepperProfile(const StepperParams& params, double thetaInit, uint64_t startTime = 0);

  //! A command of `steps` signed steps arriving at t: schedule(steps, t, t).
  void command(int steps, uint64_t t);

  //! A command of `steps` signed steps known at `now` that arrives at `at` >= now (see the file
  //! comment): a command still waiting for its arrival (later than now) is withdrawn first.
  //! Throws std::invalid_argument when now precedes the previous command's known time, the
  //! start time or the history kept (discardBefore), when at precedes now, when the motion would
  //! end after 2^64 ns, and when the command would start after a pending command that has not
  //! started yet (at later than that command's start: three runs, which no StepperMotion holds;
  //! tag it at or before that start, or make it known once that command has started).
  void schedule(int steps, uint64_t now, uint64_t at);

  //! State at t (t before the start time: at rest at thetaInit).
  StepperState evaluate(uint64_t t, Limit limit = Limit::kRight) const;

  //! The step in progress at t (right limit), or the last step taken before t (inProgress false);
  //! before any step: t0 = tf = ts = start time, theta0 = thetaRef = thetaInit.
  StepDescription step(uint64_t t) const;

  //! Steps of the latest command started at or before t that have not ended by t, the one in
  //! progress included (right limit).
  int64_t stepsRemaining(uint64_t t) const;

  //! The motion from t on (see StepperMotion), right limit at t, as known at t: t must not
  //! precede the time the latest command became known (throws std::invalid_argument); a command
  //! waiting for its arrival is the pending run.
  StepperMotion describe(uint64_t t) const;

  //! End of the last step commanded so far (a command without steps ends where it starts; the
  //! start time before any command).
  uint64_t motionEndTime() const;

  //! Forget history not needed for evaluations at times > t (and kRight at t); evaluating
  //! earlier afterwards throws std::invalid_argument. A waiting command's undo record is kept.
  void discardBefore(uint64_t t);

  const StepperParams& params() const { return params_; }
  double thetaInit() const { return thetaInit_; }
  uint64_t startTime() const { return startTime_; }

  //! One command as executed: |steps| back-to-back steps from `start` (steps is the commanded
  //! count, truncated if a later command interrupted it).
  struct Run {
    uint64_t start{0};         //!< [ns] start of its first step
    int commanded{0};          //!< [steps] signed count as commanded
    int64_t steps{0};          //!< [steps] signed count executed
    int64_t positionStart{0};  //!< [steps] step position at start
  };
  const std::vector<Run>& runs() const { return runs_; }

  //! Whether the latest command is still waiting at t (it arrives later than t).
  bool waitingAt(uint64_t t) const { return waiting_.active && waiting_.arrival > t; }

 private:
  // The latest command while it may still be withdrawn, and what applying it did to the run
  // before it (the last run then), so that a withdrawal restores that run exactly.
  struct Waiting {
    bool active{false};
    uint64_t arrival{0};     // [ns] its arrival time
    bool hadRun{false};      // a run preceded it
    bool removedRun{false};  // that run was removed (replaced), not truncated in place
    Run runBefore{};         // that run before the command
  };

  // Index of the latest run started at or before t (kRight) / before t (kLeft); -1 if none.
  int64_t runAt(uint64_t t, Limit limit) const;
  // Throws unless a command known at now, arriving at at, comes in time order (who: the command).
  void requireInOrder(const std::string& who, uint64_t now, uint64_t at) const;
  // Undoes the waiting command.
  void withdraw();
  // Index of the first run after i with steps, or -1.
  int64_t nextRunWithSteps(int64_t i) const;

  StepperParams params_;
  double thetaInit_{0.0};
  uint64_t startTime_{0};
  uint64_t lastKnownTime_{0};
  uint64_t discardedBefore_{0};
  bool discarded_{false};
  std::vector<Run> runs_{};
  Waiting waiting_{};
};

}  // namespace gimbalkit
