// SpacecraftHubDynamics: a rigid hub carrying a tree of prescribed bodies (paper Module 2, every
// body alike), a thin adapter around the pure core of src/dynamics/hub_dynamics.h.
//
// Bodies. addPrescribedBody(config[, gimbalTable]) before Reset appends body i = 0, 1, ... to
// config.dynamics.bodies and gives it its own ports, body(i): prescribedRotationInMsg,
// prescribedTranslationInMsg, prescribedRotationProfileInMsg, gimbalMotionProfileInMsg and
// prescribedBodyOutMsg. The paper's spacecraft is the list of one.
//
// Timing (no lag). At UpdateState(t) the module
//   1. integrates its state from the previous update time t_prev to t with the prescribed motions
//      and inputs read at t_prev (a profile written at t_prev covers [t_prev, t_prev + horizon]);
//   2. reads its inputs at t (the profilers' task runs before the dynamics' task at the same
//      tick, so they describe the motion from t on);
//   3. writes the state at exactly t, with the prescribed states at t (right-hand limits) from the
//      inputs just read; where those velocities differ from the ones the step ended with, the
//      hub's velocity jumps there first (applyVelocityJump).
// Reset(t0) takes the initial state (it goes with the motion just before t0: a jump at t0 is
// applied), reads the inputs that are written and writes the outputs at t0. An update at
// t == t_prev integrates nothing; an update before t_prev throws.
//
// Each body's prescribed motion over [t_prev, t], from its ports:
// - kExact with gimbalMotionProfileInMsg connected and written (it takes precedence): both
//   motors' descriptions and the kinematic model (step geodesic or table, with the body's
//   config.gimbalTables entry the profiler's table) are evaluated at every RK4 stage
//   (GimbalMotionPlan), the step split at both motors' acceleration jumps and, in table
//   kinematics, every node crossing; the body's joint torques are the motors' torques.
// - kExact with prescribedRotationProfileInMsg connected and written: the analytic segments are
//   evaluated at every RK4 stage and the step is split at each segment start, switch and end.
//   The window [validFrom, validUntil] must cover [t_prev, t], else the update throws. The
//   translation (prescribedTranslationInMsg) is extrapolated with the constant acceleration read
//   at t_prev (exact for the fixed mount the profilers report).
// - kSampled: the messages read at t_prev seed the step and only their accelerations are held
//   (Basilisk's effector): omega_PM_P extrapolated with omegaPrime_PM_P, sigma_PM integrated,
//   r_PM_M and rPrime_PM_M from rPrimePrime_PM_M (see CouplingMode).
// - kExact with a written prescribedRotationInMsg and no profile (e.g. a profiler in motor-state
//   mode): no exact motion is known, so the step is integrated with the kSampled semantics (never
//   a frozen attitude with a nonzero rate); the first such step warns once (SysModel::warn) and
//   each is counted in state().sampledFallbackSteps.
// - Unconnected rotation and translation inputs hold the body at its mount (identity, zero
//   offset).
// A body's source is rebuilt only when its messages change (a profile rewritten with the same
// segments only moves its window). Every source shares one local time origin (state().origin,
// integer ns), so the integrator's stage times stay small and exact however long the run: when
// one is rebuilt at t, and with several bodies at every update, every source is re-timed to
// origin t (ModulePrescribedSource::rebase: its instants converted again from integer ns), so that
// an instant at t is local time 0 exactly in each and the outputs at t take its right limit. A
// profile rewritten strictly inside a step (a profiler's period not a multiple of this module's) is
// taken at the next update only; the first time warns.
//
// Loads: extForceTorqueInMsg (optional) is held over the step, its force acting at B; thrusters
// (config.dynamics.thrusters) on any body or the hub push with the forces of
// thrArrayCmdForceInMsg (thrForce[j] for thrusters[j]) when it is connected and written, else
// config.thrusterForces (empty: all off).
//
// Outputs: scStateOutMsg (Basilisk's SCStatesMsgPayload: state of B, the system centre of mass,
// omegaDot_BN_B, Delta-V accumulators, MRPSwitchCount), hubDynamicsOutMsg (momenta, energies, the
// work done and the energy balances since Reset) and each body's prescribedBodyOutMsg (its
// attitude and rates, the joint reaction on its subtree, the subtree's reaction on its parent,
// its joint torques and powers). velocityJumps() lists the jumps applied.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/hub_dynamics.h"
#include "dynamics/prescribed_motion.h"
#include "framework/message.h"
#include "framework/messages.h"
#include "framework/sys_model.h"
#include "profiles/gimbal_motion_plan.h"

namespace gimbalkit {

//! The prescribed motion of one body the module integrates over one update interval, built from
//! the inputs read at some instant: profile segments or a gimbal plan (exact), or a held rotation,
//! plus a translation. Its time is local: seconds since origin(), each instant derived once from
//! its integer ns offset to the origin (local()), so that the integrator's stage times stay small
//! and exact however long the run. rebase() moves the origin with the same conversions.
class ModulePrescribedSource final : public PrescribedMotionSource {
 public:
  //! [s] a stage may leave the profile window by this much (local-time rounding).
  static constexpr double kWindowTol_s = 1e-9;

  //! A body held at its mount.
  ModulePrescribedSource() = default;
  //! Rotation held at rotation (sigma, omega, omegaPrime); translation held or extrapolated from
  //! tRef [ns], which is also the origin.
  static ModulePrescribedSource held(const PrescribedRotationMsgPayload& rotation,
                                     const PrescribedTranslationMsgPayload& translation,
                                     uint64_t tRef, bool extrapolateTranslation);
  //! Rotation from the profile (validated; throws std::invalid_argument on a malformed one).
  static ModulePrescribedSource fromProfile(const PrescribedRotationProfileMsgPayload& profile,
                                            const PrescribedTranslationMsgPayload& translation,
                                            uint64_t tRef);

  //! Rotation from a gimbal motion profile (both motors and the kinematic model) and the shared
  //! table it was made with: the payload's fingerprint must be `fingerprint`, the table's
  //! tableFingerprint computed once by the caller (throws std::invalid_argument).
  static ModulePrescribedSource fromGimbalProfile(
      const GimbalMotionProfileMsgPayload& profile,
      const PrescribedTranslationMsgPayload& translation, uint64_t tRef,
      std::shared_ptr<const LookupTable> table, uint64_t fingerprint);

  // Instants are integer ns: a time in seconds must not convert silently.
  static ModulePrescribedSource held(const PrescribedRotationMsgPayload&,
                                     const PrescribedTranslationMsgPayload&, double, bool) = delete;
  static ModulePrescribedSource fromProfile(const PrescribedRotationProfileMsgPayload&,
                                            const PrescribedTranslationMsgPayload&,
                                            double) = delete;

  //! [s] the instant t [ns] in this source's local time (t - origin, signed).
  double local(uint64_t t) const;
  //! The same motion with local time 0 at origin [ns]: every instant converted again from its
  //! integer ns (as a source built with that origin would be).
  void rebase(uint64_t origin);

  //! t, and the breakpoints, in local seconds.
  PrescribedState at(double t, Limit limit) const override;
  void atInto(double t, Limit limit, PrescribedState& out) const override;
  void breakpoints(double t0, double t1, std::vector<double>& out) const override;

  //! A later profile with the same segments (and translation) moves only the window [ns].
  void setWindow(uint64_t validFrom, uint64_t validUntil);

  bool isProfile() const { return rotation_.has_value() || plan_.has_value(); }
  //! The gimbal plan, when built from a gimbal motion profile.
  const GimbalMotionPlan* plan() const { return plan_ ? &*plan_ : nullptr; }
  uint64_t origin() const { return origin_; }          //!< [ns] local time 0
  uint64_t validFrom() const { return validFrom_; }    //!< [ns]
  uint64_t validUntil() const { return validUntil_; }  //!< [ns]

 private:
  std::optional<SegmentRotationSource> rotation_{};
  std::vector<uint64_t> segmentNs_{};  // the segments' t0, tf [ns], for rebase
  std::optional<GimbalMotionPlan> plan_{};
  PrescribedState held_{};  // rotation when there is no profile; translation at tRef_
  uint64_t origin_{0};      // [ns] local time 0
  uint64_t tRef_{0};        // [ns] when the translation was sampled
  double tRefLocal_{0.0};   // [s] local(tRef_)
  bool extrapolate_{false};
  uint64_t validFrom_{0};
  uint64_t validUntil_{0};
  double validFromLocal_{0.0};
  double validUntilLocal_{0.0};
};

//! The ports of one body (SpacecraftHubDynamics::body(i)).
struct PrescribedBodyPorts {
  PrescribedBodyPorts(const SysModel* owner, int index)
      : prescribedRotationInMsg{owner, portName(index, "prescribedRotationInMsg")},
        prescribedTranslationInMsg{owner, portName(index, "prescribedTranslationInMsg")},
        prescribedRotationProfileInMsg{owner, portName(index, "prescribedRotationProfileInMsg")},
        gimbalMotionProfileInMsg{owner, portName(index, "gimbalMotionProfileInMsg")} {}
  static std::string portName(int index, const char* port) {
    return "body(" + std::to_string(index) + ")." + port;
  }
  ReadFunctor<PrescribedRotationMsgPayload> prescribedRotationInMsg;
  ReadFunctor<PrescribedTranslationMsgPayload> prescribedTranslationInMsg;
  ReadFunctor<PrescribedRotationProfileMsgPayload> prescribedRotationProfileInMsg;
  ReadFunctor<GimbalMotionProfileMsgPayload> gimbalMotionProfileInMsg;
  Message<PrescribedBodyStateMsgPayload> prescribedBodyOutMsg{};
};

class SpacecraftHubDynamics : public SysModel {
 public:
  struct Config {
    HubDynamicsConfig dynamics{};  //!< hub, bodies, thrusters, mu
    CouplingMode couplingMode{CouplingMode::kExact};
    Vec3 r_BN_NInit{Vec3::Zero()};      //!< [m] initial position of B
    Vec3 v_BN_NInit{Vec3::Zero()};      //!< [m/s] initial velocity of B
    Vec3 sigma_BNInit{Vec3::Zero()};    //!< [-] initial hub attitude
    Vec3 omega_BN_BInit{Vec3::Zero()};  //!< [rad/s] initial hub rate
    //! Per body (one entry per body; addPrescribedBody appends it): the gimbal's lookup table,
    //! shared with its profiler (never copied), needed when the body's gimbalMotionProfileInMsg
    //! is connected; null otherwise.
    std::vector<std::shared_ptr<const LookupTable>> gimbalTables{};
    //! [N] forces of dynamics.thrusters when thrArrayCmdForceInMsg is not connected or not
    //! written (empty: all zero; else one entry per thruster, each >= 0).
    std::vector<double> thrusterForces{};

    bool operator==(const Config& o) const;
    bool operator!=(const Config& o) const { return !(*this == o); }
  };

  //! One body's motion as read from its ports, and what it was built from.
  struct BodySource {
    ModulePrescribedSource source{};  //!< local time origin State::origin
    bool fromProfile{false};          //!< built from a profile or a gimbal motion profile
    bool fromGimbal{false};           //!< from gimbalMotionProfileInMsg
    bool sampled{false};              //!< a held prescribedRotationInMsg (no profile)
    uint64_t profileWrites{0};        //!< header writeCount of the message it was built from
    uint64_t translationWrites{0};
    uint64_t rotationWrites{0};
    //! The profile and translation it was built from (for same-segment rewrites).
    PrescribedRotationProfileMsgPayload profile{};
    PrescribedTranslationMsgPayload translation{};
  };

  struct State {
    bool isReset{false};
    uint64_t lastUpdateTime{0};        //!< [ns] time of the state below
    HubState hub{};                    //!< integrated state at lastUpdateTime
    IntegrationStats stats{};          //!< MRP switches, RK4 (sub-)steps and velocity jumps
    uint64_t sampledFallbackSteps{0};  //!< kExact updates integrated as kSampled (no profile)
    bool midStepProfileWarned{false};  //!< a profile written inside a step was warned about
    uint64_t origin{0};                //!< [ns] local time 0 of every body's source
    std::vector<BodySource> bodies{};  //!< every body's motion read at lastUpdateTime
    HubInputs inputs{};                //!< forces read at lastUpdateTime, for the next step
    HubOutputs outputs{};              //!< outputs written at lastUpdateTime
    double energyReference{0.0};       //!< [J] mechanical energy minus the work at Reset
    //! [J] kinetic energy relative to the CM minus relativeWork at Reset
    double relativeEnergyReference{0.0};
  };

  SpacecraftHubDynamics() = default;

  void Reset(uint64_t CurrentSimNanos) override;
  void UpdateState(uint64_t CurrentSimNanos) override;

  Config config{};  //!< set before Reset; read-only afterwards (UpdateState throws if changed)
  const State& state() const { return state_; }
  //! The validated model (throws before the first Reset).
  const HubDynamics& model() const;

  ReadFunctor<ExtForceTorqueMsgPayload> extForceTorqueInMsg{this, "extForceTorqueInMsg"};
  ReadFunctor<THRArrayCmdForceMsgPayload> thrArrayCmdForceInMsg{this, "thrArrayCmdForceInMsg"};
  Message<SCStatesMsgPayload> scStateOutMsg;
  Message<HubDynamicsMsgPayload> hubDynamicsOutMsg;

  //! Append a body to config.dynamics.bodies (and gimbalTable to config.gimbalTables) with its
  //! own ports; returns its index (0, 1, ...). Before Reset; its parent must be kHub or an
  //! existing body.
  int addPrescribedBody(const PrescribedBodyConfig& body,
                        std::shared_ptr<const LookupTable> gimbalTable = nullptr);
  //! Ports of body i (0 <= i < numBodies()).
  PrescribedBodyPorts& body(int i);
  int numBodies() const { return static_cast<int>(ports_.size()); }

  //! The significant velocity jumps applied since Reset or the last clearVelocityJumps (each
  //! with its instant in time_ns, the nearest ns, and t in seconds of simulation time): where a
  //! prescribed velocity jumps inside a step, at its end, at an update where the inputs change
  //! the motion, or at Reset (the initial state goes with the motion just before it).
  const std::vector<VelocityJumpEvent>& velocityJumps() const { return jumpLog_; }
  void clearVelocityJumps() { jumpLog_.clear(); }

 private:
  // Reset's checks of config (std::invalid_argument naming the field).
  void requireConfig(const Config& c) const;
  // The bodies' sources and the loads from t on; true when a source was rebuilt or re-timed.
  bool readInputs(uint64_t t);
  // Body i's source, if its messages changed since it was built: rebuilt with origin t (true),
  // its window moved (false), or left alone (false).
  bool readBody(std::size_t i, uint64_t t, bool force);
  bool readGimbalBody(std::size_t i, uint64_t t, const PrescribedTranslationMsgPayload& translation,
                      bool sameTranslation);
  bool readProfileBody(std::size_t i, uint64_t t,
                       const PrescribedTranslationMsgPayload& translation, bool sameTranslation);
  bool readHeldBody(std::size_t i, uint64_t t, const PrescribedTranslationMsgPayload& translation,
                    bool unchangedTranslation, bool exact);
  void readLoads(uint64_t t);
  // The update's checks before integrating: profile windows cover t, a profile rewritten inside
  // the step warns; the coupling to integrate with (kExact falls back to kSampled for sampled
  // rotations).
  IntegrationOptions stepOptions(uint64_t last, uint64_t t);
  // Outputs of state_.hub at t with the sources' right limit there. With sameSources, the motion
  // the step ended with (workspace_.stateMotion(), the same sources' right limit at t) is used.
  // Else the sources are evaluated, and with prior (the motion the state goes with, kExact) the
  // velocity jump from prior to that right limit is applied first. retimed: the sources' clock
  // moved to origin t since the step (the step's end motion is at the old local time of t).
  void writeOutputs(uint64_t t, const StageMotion* prior, bool sameSources, bool retimed = false);
  // A source reports a breakpoint within 1 ns of t.
  bool breakpointNear(uint64_t t);
  void evaluateSources(uint64_t t, Limit side, StageMotion& m) const;
  // [s] the instant t [ns] in the sources' local time (seconds since state_.origin).
  double local(uint64_t t) const;
  void writeMessages(uint64_t t);
  // The sources in body order (sourceList_), after Reset sizes state_.bodies.
  void listSources();
  // Significant jumps hubStep logged in workspace_ (local time of origin [ns]) into jumpLog_.
  void takeJumps(uint64_t origin) {
    if (!workspace_.jumps.empty()) moveJumps(origin);
  }
  void moveJumps(uint64_t origin);
  void writeBodyState(std::size_t i, const BodyOutputs& o, double work, uint64_t t);

  Config configUsed_{};
  std::optional<HubDynamics> model_{};
  State state_{};
  std::vector<std::unique_ptr<PrescribedBodyPorts>> ports_{};  // every body's ports
  std::vector<uint64_t> tableFingerprints_{};                  // per body (0: no table)
  HubStepWorkspace workspace_{};  // hubStep's scratch; stateMotion() the motion the step ended with
  std::vector<const PrescribedMotionSource*> sourceList_{};  // state_'s sources, body order
  StageMotion outputMotion_{};                               // scratch of writeOutputs
  std::vector<double> nearScratch_{};                        // scratch of breakpointNear
  StageMotion priorMotion_{};  // the motion the state goes with, when not the step's end
  const StageMotion* lastMotion_{nullptr};    // the motion of the last outputs
  std::vector<VelocityJumpEvent> jumpLog_{};  // significant jumps since the last clear
};

}  // namespace gimbalkit
