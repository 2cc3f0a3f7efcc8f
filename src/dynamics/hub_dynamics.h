// Rigid hub B carrying a prescribed body P (paper Eqs. 27-28 with ERRATA item 8), integrated
// with RK4 and exactly coupled to an analytic prescribed motion. Pure: no scheduler, no messages.
//
// Frames: N inertial, B hub, M mount (fixed in B), P platform. Every vector of Eqs. 27-28 is in
// B components and ' is a B-frame derivative; c = r_CB is the system centre of mass relative to
// B. The equations are solved by blocks: Eq. 27 gives rDDot_BN = R27/m_sc + [c~] omegaDot, and
// substituting it into Eq. 28 leaves [I_sc,C] omegaDot = R28 - [c~] R27 with
// [I_sc,C] = [I_sc,B] + m_sc [c~][c~] the (positive definite) system inertia about C.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dynamics/prescribed_motion.h"
#include "math/attitude.h"

namespace gimbalkit {

//! Rigid hub (Basilisk's spacecraft.hub).
struct HubConfig {
  double mHub{1.0};                    //!< [kg] hub mass (> 0)
  Mat3 IHubPntBc_B{Mat3::Identity()};  //!< [kg m^2] hub inertia about Bc, B components
  Vec3 r_BcB_B{Vec3::Zero()};          //!< [m] hub centre of mass relative to B
};

//! Prescribed body (Basilisk's PrescribedMotionStateEffector body parameters).
struct PrescribedBodyConfig {
  double mass{1.0};                 //!< [kg] platform mass (> 0)
  Mat3 IPntPc_P{Mat3::Identity()};  //!< [kg m^2] platform inertia about Pc, P components
  Vec3 r_PcP_P{Vec3::Zero()};       //!< [m] platform centre of mass relative to P
  Vec3 r_MB_B{Vec3::Zero()};        //!< [m] mount origin relative to B
  Vec3 sigma_MB{Vec3::Zero()};      //!< [-] MRP of the mount frame relative to B
};

//! Thruster fixed in P: the force thrust * thrDir_P (the direction of the force on the
//! spacecraft) acts at the point thrLoc_P, so force and torque turn with the platform.
struct GimbaledThrusterConfig {
  Vec3 thrLoc_P{Vec3::Zero()};   //!< [m] application point relative to P, P components
  Vec3 thrDir_P{Vec3::UnitX()};  //!< [-] force direction, P components (normalised)
};

struct HubDynamicsConfig {
  HubConfig hub{};
  PrescribedBodyConfig prescribed{};
  GimbaledThrusterConfig thruster{};
  //! [m^3/s^2] central-body gravitational parameter; 0 disables gravity. Gravity acts on each
  //! body as a point mass at its own centre of mass (the gravity-gradient torque over each
  //! body's own extent is neglected).
  double mu{0.0};
};

//! Throw std::invalid_argument naming the first bad field: masses finite and > 0; inertias
//! finite, symmetric, positive definite and physically possible (each principal moment at most
//! the sum of the other two); vectors finite; thrDir_P of nonzero norm; mu finite and >= 0.
void validateConfig(const HubDynamicsConfig& config);

//! Throw std::invalid_argument (naming `name`) unless the inertia I is finite, symmetric
//! (max|I - I^T| <= 1e-12 max|I|), positive definite and physically possible (the largest
//! principal moment at most the sum of the other two, with 1e-12 of the trace as slack).
void requireInertia(const std::string& name, const Mat3& I);

//! Inputs held over an integration step.
struct HubInputs {
  Vec3 force_N{Vec3::Zero()};   //!< [N] external force acting at B, N components
  Vec3 force_B{Vec3::Zero()};   //!< [N] external force acting at B, B components
  Vec3 torque_B{Vec3::Zero()};  //!< [N m] external torque about B, B components
  double thrust{0.0};           //!< [N] gimbaled thruster force magnitude (>= 0)
};

//! Integrated state. The three Delta-V accumulators do not feed back into the motion.
struct HubState {
  Vec3 r_BN_N{Vec3::Zero()};             //!< [m]
  Vec3 v_BN_N{Vec3::Zero()};             //!< [m/s]
  Vec3 sigma_BN{Vec3::Zero()};           //!< [-] MRP, switched to the short set after each step
  Vec3 omega_BN_B{Vec3::Zero()};         //!< [rad/s]
  Vec3 TotalAccumDV_CN_N{Vec3::Zero()};  //!< [m/s] integral of F_nc / m_sc, N components
  Vec3 TotalAccumDVBdy{Vec3::Zero()};    //!< [m/s] integral of F_nc / m_sc, B components
  Vec3 TotalAccumDV_BN_B{Vec3::Zero()};  //!< [m/s] integral of nonConservativeAccelpntB_B
};

//! Platform kinematics relative to B, B components (' = B-frame derivative), and the terms of
//! Eqs. 27-28 that depend on them and the mass properties only (not on the hub's state), so
//! that stages sharing one platform state share them.
struct PlatformKinematics {
  Mat3 dcm_BP{Mat3::Identity()};
  Vec3 r_PB_B{Vec3::Zero()};             //!< [m] r_MB + [BM] r_PM_M
  Vec3 r_PcB_B{Vec3::Zero()};            //!< [m] r_PB + [BP] r_PcP_P
  Vec3 rPrime_PcB_B{Vec3::Zero()};       //!< [m/s]
  Vec3 rPrimePrime_PcB_B{Vec3::Zero()};  //!< [m/s^2]
  Vec3 omega_PB_B{Vec3::Zero()};         //!< [rad/s] [BP] omega_PM_P (M fixed in B)
  Vec3 omegaPrime_PB_B{Vec3::Zero()};    //!< [rad/s^2] [BP] omegaPrime_PM_P
  Mat3 IPntPc_B{Mat3::Identity()};       //!< [kg m^2] [BP] IPntPc_P [PB]
  Vec3 r_CB_B{Vec3::Zero()};             //!< [m] system centre of mass c
  Vec3 rPrime_CB_B{Vec3::Zero()};        //!< [m/s] c'
  Mat3 IScPntB_B{Mat3::Identity()};      //!< [kg m^2] system inertia about B
  Mat3 IScPntBPrime_B{Mat3::Zero()};     //!< [kg m^2/s] its B-frame derivative
  Mat3 IScPntCInv_B{Mat3::Identity()};   //!< [1/(kg m^2)] inverse of the system inertia about C
  Vec3 hRel_B{Vec3::Zero()};             //!< [kg m^2/s] IPntPc_B omega_PB + m_P r_PcB x r'_PcB
  Vec3 eq27Platform{Vec3::Zero()};       //!< [N] -m_P r''_PcB
  //! [N m] -m_P r_PcB x r''_PcB - omega_PB x (IPntPc_B omega_PB) - IPntPc_B omega'_PB
  Vec3 eq28Platform{Vec3::Zero()};
};

//! The platform's motion at one RK4 stage: time, side, prescribed state and its kinematics.
struct StageMotion {
  double t{0.0};  //!< [s]
  Limit side{Limit::kRight};
  PrescribedState p{};
  PlatformKinematics k{};
};

struct HubAccelerations {
  Vec3 rDDot_BN_B{Vec3::Zero()};              //!< [m/s^2] inertial acceleration of B
  Vec3 omegaDot_BN_B{Vec3::Zero()};           //!< [rad/s^2]
  Vec3 forceNonConservative_B{Vec3::Zero()};  //!< [N] external + thrust force
  Vec3 forceGravity_B{Vec3::Zero()};          //!< [N] total gravity force on the system
};

//! Everything the outputs report at one instant.
struct HubOutputs {
  Vec3 r_CN_N{Vec3::Zero()};  //!< [m] system centre of mass
  Vec3 v_CN_N{Vec3::Zero()};  //!< [m/s]
  HubAccelerations accel{};
  Vec3 nonConservativeAccelpntB_B{Vec3::Zero()};  //!< [m/s^2] rDDot_BN - F_gravity / m_sc
  Vec3 P_N{Vec3::Zero()};                         //!< [kg m/s] total linear momentum
  Vec3 H_N{Vec3::Zero()};            //!< [kg m^2/s] total angular momentum about N's origin
  Vec3 H_C_N{Vec3::Zero()};          //!< [kg m^2/s] about the system centre of mass
  double rotKineticEnergy{0.0};      //!< [J] kinetic energy of the motion relative to C
  double orbKineticEnergy{0.0};      //!< [J] 1/2 m_sc |v_CN|^2
  Vec3 sigma_PN{Vec3::Zero()};       //!< [-] platform attitude, short-set MRP
  Vec3 omega_PN_P{Vec3::Zero()};     //!< [rad/s] platform angular velocity, P components
  Vec3 mountForce_B{Vec3::Zero()};   //!< [N] force of the mount on the hub
  Vec3 mountTorque_B{Vec3::Zero()};  //!< [N m] torque of the mount on the hub about B
  //! [N m] torque of the mount on the platform about P (the pivot), P components
  Vec3 mountTorquePntP_P{Vec3::Zero()};
  double jointPower{0.0};    //!< [W] mountTorquePntP_P . omega_PM_P, the power the joint delivers
  double jointTorque1{0.0};  //!< [N m] jointAxis1_P . mountTorquePntP_P (0 without joints)
  double jointTorque2{0.0};  //!< [N m] jointAxis2_P . mountTorquePntP_P
  //! [W] jointTorque1 jointRate1 + jointTorque2 jointRate2 (= jointPower when the joints drive
  //! the whole rotation)
  double jointTorquePower{0.0};
  Vec3 thrustForce_B{Vec3::Zero()};   //!< [N] thruster force
  Vec3 thrustTorque_B{Vec3::Zero()};  //!< [N m] thruster torque about B
};

//! The validated configuration with its constant derived quantities.
class HubDynamics {
 public:
  explicit HubDynamics(const HubDynamicsConfig& config);

  const HubDynamicsConfig& config() const { return config_; }
  double systemMass() const { return mSc_; }
  const Mat3& dcm_BM() const { return dcm_BM_; }

  PlatformKinematics platformKinematics(const PrescribedState& p) const;
  //! The same, written into k (no allocation or initialisation: for the integrator's stages).
  void platformKinematics(const PrescribedState& p, PlatformKinematics& k) const;
  //! Eqs. 27-28 at one instant.
  HubAccelerations accelerations(const HubState& x, const PrescribedState& p,
                                 const HubInputs& in) const;
  //! The same with the platform kinematics of p and dcm_NB = [BN]^T of x already computed.
  HubAccelerations accelerations(const HubState& x, const PlatformKinematics& k,
                                 const HubInputs& in, const Mat3& dcm_NB) const;
  //! The same from the only state entries it needs, r_BN_N and omega_BN_B.
  HubAccelerations accelerations(const Vec3& r_BN_N, const Vec3& omega_BN_B,
                                 const PlatformKinematics& k, const HubInputs& in,
                                 const Mat3& dcm_NB) const;
  //! The hub's velocity jump (Delta v_BN in B components, Delta omega_BN_B) when the prescribed
  //! motion's velocity jumps at an instant, from `before` to `after` (table kinematics: a motor
  //! crossing a table node while turning, where the cell's rate axis changes): Eqs. 27-28
  //! integrated across the impulse, m_sc Dv - m_sc [c~] Dw = -m_P Dr'_PcB and m_sc [c~] Dv +
  //! [I_sc,B] Dw = -m_P r_PcB x Dr'_PcB - [I_P,Pc] Domega_PB, so that the total linear and
  //! angular momentum are the same on both sides. Zero when the velocities agree.
  void velocityJump(const PlatformKinematics& before, const PlatformKinematics& after,
                    Vec3& dv_BN_B, Vec3& dOmega_BN_B) const;
  HubOutputs outputs(const HubState& x, const PrescribedState& p, const HubInputs& in) const;
  //! The same with k = platformKinematics(p) already computed.
  HubOutputs outputs(const HubState& x, const PrescribedState& p, const PlatformKinematics& k,
                     const HubInputs& in) const;

 private:
  HubDynamicsConfig config_{};
  Mat3 dcm_BM_{Mat3::Identity()};
  Vec4 beta_MB_{1.0, 0.0, 0.0, 0.0};   // Euler parameters of [MB]
  Mat3 IHubPntB_B_{Mat3::Identity()};  //!< hub inertia about B
  double mSc_{0.0};
  double invMSc_{0.0};
};

//! kExact: the source is evaluated at every stage time and each step is split at its
//! breakpoints. kSampled: as Basilisk's prescribedMotionStateEffector, the state read at the
//! step start t0 seeds the step and only the accelerations are held: omega_PM_P(t) =
//! omega0 + omegaPrime0 (t - t0), sigma_PM integrated with the hub state (sigmaDot =
//! B(sigma) omega / 4) from sigma0, r_PM_M and rPrime_PM_M from the held rPrimePrime_PM_M.
enum class CouplingMode { kExact, kSampled };

struct IntegrationOptions {
  CouplingMode mode{CouplingMode::kExact};
  bool splitAtBreakpoints{true};  //!< kExact only; false is for demonstrating why it is needed
};

struct IntegrationStats {
  uint64_t mrpSwitchCount{0};  //!< [-] shadow-set switches of sigma_BN
  uint64_t rkSteps{0};         //!< [-] RK4 steps taken (sub-steps included)
  uint64_t velocityJumps{0};   //!< [-] breakpoints where the prescribed velocity jumped
};

//! Advance x from t0 to t1 > t0 [s] with RK4 (kRk4Tableau). kExact: [t0, t1] is split at the
//! source's breakpoints, each sub-interval one RK4 step whose first stage uses the right limit
//! at its start and last stage the left limit at its end; where the prescribed velocity
//! (omega_PM_P, rPrime_PM_M) jumps at a breakpoint strictly inside (t0, t1), the hub's velocity
//! jumps by HubDynamics::velocityJump there (momentum conserved through the impulse). kSampled:
//! source.at(t0) seeds the step and only its accelerations are held (see CouplingMode). sigma_BN is
//! switched to the short set after each RK4 step, never inside one. Throws std::runtime_error
//! naming the quantity and the time when the prescribed state, an input or the new state is not
//! finite. firstStage, when given, must be model.accelerations at (x, source.at(t0, kRight),
//! inputs) (what HubDynamics::outputs computed at t0): the first RK4 stage reuses it instead of
//! evaluating it again (first same as last). lastStage, when given, receives the motion of the
//! last stage (t1, kLeft) in kExact, for outputs at t1 where the motion is continuous; in
//! kSampled it is left unchanged.
HubState hubStep(const HubDynamics& model, const HubState& x, double t0, double t1,
                 const PrescribedMotionSource& source, const HubInputs& inputs,
                 const IntegrationOptions& options, IntegrationStats& stats,
                 const HubAccelerations* firstStage = nullptr, StageMotion* lastStage = nullptr);

//! Validate an initial state (finite values); throws std::invalid_argument.
void validateState(const HubState& x);

//! A model, its state and time, advanced by fixed steps (the API used without the scheduler).
class HubPropagator {
 public:
  HubPropagator(const HubDynamicsConfig& config, const HubState& initial, double t0 = 0.0);

  //! One step to time() + h (h > 0).
  void step(double h, const PrescribedMotionSource& source, const HubInputs& inputs,
            const IntegrationOptions& options = {});
  //! Steps of h up to tEnd (the last one shortened to land on tEnd exactly).
  void propagate(double tEnd, double h, const PrescribedMotionSource& source,
                 const HubInputs& inputs, const IntegrationOptions& options = {});
  //! Outputs at the current time (the source's right limit there).
  HubOutputs outputs(const PrescribedMotionSource& source, const HubInputs& inputs) const;

  const HubDynamics& model() const { return model_; }
  const HubState& state() const { return state_; }
  double time() const { return time_; }
  const IntegrationStats& stats() const { return stats_; }

 private:
  HubDynamics model_;
  HubState state_{};
  double time_{0.0};
  IntegrationStats stats_{};
};

}  // namespace gimbalkit
