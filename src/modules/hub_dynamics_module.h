// SpacecraftHubDynamics: a rigid hub carrying the gimbal platform (paper Module 2), a thin
// adapter around the pure core of src/dynamics/hub_dynamics.h.
//
// Timing (no lag). At UpdateState(t) the module
//   1. integrates its state from the previous update time t_prev to t with the prescribed motion
//      and inputs read at t_prev (the profile written at t_prev covers [t_prev, t_prev + horizon]);
//   2. reads its inputs at t (the profiler's task runs before the dynamics' task at the same
//      tick, so they describe the motion from t on);
//   3. writes the state at exactly t, with the prescribed state at t (right-hand limit) from the
//      inputs just read.
// Reset(t0) takes the initial state, reads the inputs that are written and writes the outputs
// at t0. An update at t == t_prev integrates nothing; an update before t_prev throws.
//
// Prescribed motion over [t_prev, t]:
// - kExact with gimbalMotionProfileInMsg connected and written (it takes precedence): both
//   motors' descriptions and the kinematic model (step geodesic or table, with config.gimbalTable
//   the profiler's table) are evaluated at every RK4 stage (GimbalMotionPlan) and the step is
//   split at both motors' acceleration jumps and, in table kinematics, at every node crossing.
//   The motor torques tau_i = J_i . L (L: the mount's torque on the platform about P) are then
//   written with the outputs (hubDynamicsOutMsg.motor1Torque, motor2Torque, motorPower).
// - kExact with prescribedRotationProfileInMsg connected and written: the analytic segments are
//   evaluated at every RK4 stage time and the step is split at each segment start, switch and
//   end (exact coupling). The window [validFrom, validUntil] must cover [t_prev, t], else the
//   update throws. The translation (prescribedTranslationInMsg) is extrapolated with the
//   constant acceleration read at t_prev (exact for the fixed mount the profiler reports).
// - kSampled: the messages read at t_prev seed the step and only their accelerations are held
//   (Basilisk's effector): omega_PM_P extrapolated with omegaPrime_PM_P, sigma_PM integrated,
//   r_PM_M and rPrime_PM_M from rPrimePrime_PM_M (see CouplingMode).
// - kExact without a written profile (e.g. the gimbal profiler in motor-state mode): no exact
//   motion is known, so the step is integrated with the kSampled semantics below (never a
//   frozen attitude with a nonzero rate); the first such step warns once (SysModel::warn) and
//   each is counted in state().sampledFallbackSteps.
// - An unconnected rotation or translation input means a fixed platform at config.sigma_PM /
//   config.r_PM_M.
// A profile rewritten strictly inside a step (the profiler's period not a multiple of this
// module's) is taken at the next update only; the first time warns (SysModel::warn).
// extForceTorqueInMsg (optional) is held over the step; its force acts at B. The gimbaled
// thruster (config.dynamics.thruster) pushes with config.thrust along its P-fixed direction.
//
// Outputs: scStateOutMsg (Basilisk's SCStatesMsgPayload: state of B, the system centre of mass,
// omegaDot_BN_B, Delta-V accumulators, MRPSwitchCount), hubDynamicsOutMsg (momenta,
// energies, platform attitude and rate, mount reaction on the hub about B, the work done and the
// energy balance residual since Reset) and prescribedBodyOutMsg (body 0's PrescribedBodyState).
//
// The tree (issue 13): addPrescribedBody(config) before Reset appends body i = 1, 2, ... to
// config.dynamics.furtherBodies and gives it its own ports, body(i): prescribedRotationInMsg,
// prescribedTranslationInMsg, prescribedRotationProfileInMsg (read as body 0's, kExact evaluating
// the segment profile at every stage; no gimbal motion profile) and prescribedBodyOutMsg. An
// unconnected rotation or translation input of a further body holds it at its mount (identity,
// zero offset). With further bodies every source is rebuilt at each update, all in one local
// time. Thrusters: config.dynamics.thrusters on any body or the hub, their forces from
// thrArrayCmdForceInMsg (thrForce[i] for thrusters[i]) when it is connected and written, else
// config.thrusterForces (empty: all off); the gimbaled thruster stays config.thrust.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "dynamics/hub_dynamics.h"
#include "dynamics/prescribed_motion.h"
#include "framework/message.h"
#include "framework/messages.h"
#include "framework/sys_model.h"
#include "profiles/gimbal_motion_plan.h"

namespace gimbalkit {

//! The prescribed motion the module integrates over one update interval, built from the inputs
//! read at tRef: profile segments (exact) or a held rotation, plus a translation. Its time is
//! local: seconds since tRef, derived once from integer ns differences (local()), so that the
//! integrator's stage times stay small and exact however long the run.
class ModulePrescribedSource final : public PrescribedMotionSource {
 public:
  //! [s] a stage may leave the profile window by this much (local-time rounding).
  static constexpr double kWindowTol_s = 1e-9;

  //! A fixed platform.
  ModulePrescribedSource() = default;
  //! Rotation held at rotation (sigma, omega, omegaPrime); translation held or extrapolated.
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

  //! [s] the instant t [ns] in this source's local time (t - tRef, signed).
  double local(uint64_t t) const;

  //! t, and the breakpoints, in local seconds.
  PrescribedState at(double t, Limit limit) const override;
  void atInto(double t, Limit limit, PrescribedState& out) const override;
  void breakpoints(double t0, double t1, std::vector<double>& out) const override;

  //! A later profile with the same segments (and translation) moves only the window [ns].
  void setWindow(uint64_t validFrom, uint64_t validUntil);

  bool isProfile() const { return rotation_.has_value() || plan_.has_value(); }
  //! The gimbal plan, when built from a gimbal motion profile (motor torques need its Jacobian).
  const GimbalMotionPlan* plan() const { return plan_ ? &*plan_ : nullptr; }
  uint64_t origin() const { return origin_; }          //!< [ns] local time 0
  uint64_t validFrom() const { return validFrom_; }    //!< [ns]
  uint64_t validUntil() const { return validUntil_; }  //!< [ns]

 private:
  std::optional<SegmentRotationSource> rotation_{};
  std::optional<GimbalMotionPlan> plan_{};
  PrescribedState held_{};  // rotation when there is no profile; translation at tRef
  uint64_t origin_{0};      // [ns] tRef, local time 0
  bool extrapolate_{false};
  uint64_t validFrom_{0};
  uint64_t validUntil_{0};
  double validFromLocal_{0.0};
  double validUntilLocal_{0.0};
};

//! The ports of a further body of the tree (SpacecraftHubDynamics::body).
struct PrescribedBodyPorts {
  explicit PrescribedBodyPorts(const SysModel* owner)
      : prescribedRotationInMsg{owner, "body.prescribedRotationInMsg"},
        prescribedTranslationInMsg{owner, "body.prescribedTranslationInMsg"},
        prescribedRotationProfileInMsg{owner, "body.prescribedRotationProfileInMsg"} {}
  ReadFunctor<PrescribedRotationMsgPayload> prescribedRotationInMsg;
  ReadFunctor<PrescribedTranslationMsgPayload> prescribedTranslationInMsg;
  ReadFunctor<PrescribedRotationProfileMsgPayload> prescribedRotationProfileInMsg;
  Message<PrescribedBodyStateMsgPayload> prescribedBodyOutMsg{};
};

class SpacecraftHubDynamics : public SysModel {
 public:
  struct Config {
    HubDynamicsConfig dynamics{};  //!< hub, platform, thruster geometry, mu
    CouplingMode couplingMode{CouplingMode::kExact};
    double thrust{0.0};                 //!< [N] gimbaled thruster force (>= 0)
    Vec3 r_BN_NInit{Vec3::Zero()};      //!< [m] initial position of B
    Vec3 v_BN_NInit{Vec3::Zero()};      //!< [m/s] initial velocity of B
    Vec3 sigma_BNInit{Vec3::Zero()};    //!< [-] initial hub attitude
    Vec3 omega_BN_BInit{Vec3::Zero()};  //!< [rad/s] initial hub rate
    Vec3 sigma_PM{Vec3::Zero()};        //!< [-] platform attitude when no rotation input
    Vec3 r_PM_M{Vec3::Zero()};          //!< [m] platform position when no translation input
    //! The gimbal's lookup table, shared with the profiler (never copied): needed when
    //! gimbalMotionProfileInMsg is connected.
    std::shared_ptr<const LookupTable> gimbalTable{};
    //! [N] forces of dynamics.thrusters when thrArrayCmdForceInMsg is not connected or not
    //! written (empty: all zero; else one entry per thruster, each >= 0).
    std::vector<double> thrusterForces{};

    bool operator==(const Config& o) const;
    bool operator!=(const Config& o) const { return !(*this == o); }
  };

  struct State {
    bool isReset{false};
    uint64_t lastUpdateTime{0};        //!< [ns] time of the state below
    HubState hub{};                    //!< integrated state at lastUpdateTime
    IntegrationStats stats{};          //!< MRP switches and RK4 (sub-)steps so far
    uint64_t sampledFallbackSteps{0};  //!< kExact updates integrated as kSampled (no profile)
    bool midStepProfileWarned{false};  //!< a profile written inside a step was warned about
    ModulePrescribedSource source{};   //!< motion read at lastUpdateTime, for the next step
    bool sourceFromProfile{false};     //!< source was built from the two messages below
    uint64_t sourceProfileWrites{0};   //!< their header writeCount when source was built
    uint64_t sourceTranslationWrites{0};
    uint64_t sourceGimbalWrites{0};  //!< gimbalMotionProfileInMsg writeCount of the source
    HubInputs inputs{};              //!< forces read at lastUpdateTime, for the next step
    HubOutputs outputs{};            //!< outputs written at lastUpdateTime
    //! Motions of bodies 1, 2, ... read at lastUpdateTime (same local time as source).
    std::vector<ModulePrescribedSource> furtherSources{};
    double energyReference{0.0};  //!< [J] mechanical energy minus the work at Reset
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

  ReadFunctor<PrescribedRotationMsgPayload> prescribedRotationInMsg{this,
                                                                    "prescribedRotationInMsg"};
  ReadFunctor<PrescribedTranslationMsgPayload> prescribedTranslationInMsg{
      this, "prescribedTranslationInMsg"};
  ReadFunctor<PrescribedRotationProfileMsgPayload> prescribedRotationProfileInMsg{
      this, "prescribedRotationProfileInMsg"};
  ReadFunctor<GimbalMotionProfileMsgPayload> gimbalMotionProfileInMsg{this,
                                                                      "gimbalMotionProfileInMsg"};
  ReadFunctor<ExtForceTorqueMsgPayload> extForceTorqueInMsg{this, "extForceTorqueInMsg"};
  ReadFunctor<THRArrayCmdForceMsgPayload> thrArrayCmdForceInMsg{this, "thrArrayCmdForceInMsg"};
  Message<SCStatesMsgPayload> scStateOutMsg;
  Message<HubDynamicsMsgPayload> hubDynamicsOutMsg;
  Message<PrescribedBodyStateMsgPayload> prescribedBodyOutMsg;  //!< body 0

  //! Append a body to config.dynamics.furtherBodies with its own ports; returns its index (1,
  //! 2, ...). Before Reset (its parent must be kHub or an existing body).
  int addPrescribedBody(const PrescribedBodyConfig& body);
  //! Ports of further body i (1 <= i < numBodies()).
  PrescribedBodyPorts& body(int i);
  int numBodies() const { return 1 + static_cast<int>(bodies_.size()); }

  //! The significant velocity jumps applied since Reset or the last clearVelocityJumps (each
  //! with its instant in time_ns, the nearest ns, and t in seconds of simulation time): where a
  //! prescribed velocity jumps inside a step, at its end, at an update where the inputs change
  //! the motion, or at Reset (the initial state goes with the motion just before it).
  const std::vector<VelocityJumpEvent>& velocityJumps() const { return jumpLog_; }
  void clearVelocityJumps() { jumpLog_.clear(); }

 private:
  // state_.source and state_.inputs from t on; true when state_.source was rebuilt.
  bool readInputs(uint64_t t);
  // Outputs of state_.hub at t with the sources' right limit there. With sameSources, the motion
  // the step ended with (workspace_.end, the same sources' right limit at t) is used. Else the
  // sources are evaluated, and with prior (the motion the state goes with, kExact) the velocity
  // jump from prior to that right limit is applied first.
  void writeOutputs(uint64_t t, const StageMotion* prior, bool sameSources);
  // The sources in body order (sourceList_).
  void listSources();
  // Significant jumps hubStep logged in workspace_ (local time of origin [ns]) into jumpLog_.
  void takeJumps(uint64_t origin) {
    if (!workspace_.jumps.empty()) moveJumps(origin);
  }
  void moveJumps(uint64_t origin);

  // Further body i's source from its ports, with local time origin tRef.
  ModulePrescribedSource readBodySource(std::size_t i, uint64_t t, uint64_t tRef) const;
  void writeBodyState(Message<PrescribedBodyStateMsgPayload>& msg, const BodyOutputs& o,
                      double work, uint64_t t);

  Config configUsed_{};
  std::optional<HubDynamics> model_{};
  State state_{};
  std::vector<std::unique_ptr<PrescribedBodyPorts>> bodies_{};  // ports of bodies 1, 2, ...
  HubStepWorkspace workspace_{};  // hubStep's scratch; its `end` is the last RK4 stage (kExact)
  std::vector<const PrescribedMotionSource*> sourceList_{};  // state_'s sources, body order
  StageMotion outputMotion_{};                               // scratch of writeOutputs
  StageMotion priorMotion_{};  // the motion the state goes with, when not workspace_.end
  const StageMotion* lastMotion_{nullptr};  // the motion of the last outputs
  std::vector<VelocityJumpEvent> jumpLog_{};  // significant jumps since the last clear
  // The profile and translation state_.source was built from (for same-segment rewrites).
  PrescribedRotationProfileMsgPayload sourceProfile_{};
  PrescribedTranslationMsgPayload sourceTranslation_{};
  uint64_t gimbalTableFingerprint_{0};
};

}  // namespace gimbalkit
