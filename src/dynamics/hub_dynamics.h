// Rigid hub B carrying a tree of prescribed bodies (paper Eqs. 27-28 with ERRATA item 8, summed
// over the bodies), integrated with RK4 and exactly coupled to analytic prescribed motions. Pure:
// no scheduler, no messages.
//
// The tree: HubDynamicsConfig::bodies, a list in which every body is alike (as MuJoCo's rows with
// body_parentid), each attached to the hub or to an earlier body through its mount frame M fixed
// in the parent. Each body's motion relative to its mount (a PrescribedMotionSource per body) is
// composed into its motion relative to B (transport theorem, exact), and Eqs. 27-28 take the
// sums over all bodies. The paper's spacecraft is the list of one; the overloads below taking one
// prescribed state or source are that list's shorthand.
//
// Frames: N inertial, B hub, M mount (fixed in B), P platform. Every vector of Eqs. 27-28 is in
// B components and ' is a B-frame derivative; c = r_CB is the system centre of mass relative to
// B. The equations are solved by blocks: Eq. 27 gives rDDot_BN = R27/m_sc + [c~] omegaDot, and
// substituting it into Eq. 28 leaves [I_sc,C] omegaDot = R28 - [c~] R27 with
// [I_sc,C] = [I_sc,B] + m_sc [c~][c~] the (positive definite) system inertia about C.
#pragma once

#include <Eigen/Core>
#include <cstddef>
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

//! Parent index of a body attached to the hub (PrescribedBodyConfig::parent) and body index of a
//! thruster fixed in the hub (ThrusterConfig::body).
inline constexpr int kHub = -1;

//! Prescribed body (Basilisk's PrescribedMotionStateEffector body parameters) and where it hangs
//! in the tree. "B" in r_MB_B and sigma_MB is the parent's frame: the hub's B for a body attached
//! to the hub, else the parent body's P.
struct PrescribedBodyConfig {
  double mass{1.0};                 //!< [kg] body mass (> 0)
  Mat3 IPntPc_P{Mat3::Identity()};  //!< [kg m^2] body inertia about Pc, P components
  Vec3 r_PcP_P{Vec3::Zero()};       //!< [m] body centre of mass relative to P
  Vec3 r_MB_B{Vec3::Zero()};        //!< [m] mount origin relative to the parent's origin
  Vec3 sigma_MB{Vec3::Zero()};      //!< [-] MRP of the mount frame relative to the parent's frame
  int parent{kHub};                 //!< [-] kHub, or the index of an earlier body
};

//! A thruster fixed in the hub (body = kHub: location and direction in B components, relative to
//! B) or in body `body` (P components, relative to its P, so force and torque turn with the
//! body: a gimbaled thruster); the force thrusterForces[j] * thrDir_P (the direction of the force
//! on the spacecraft) acts at thrLoc_P.
struct ThrusterConfig {
  int body{kHub};                //!< [-] kHub or a body index
  Vec3 thrLoc_P{Vec3::Zero()};   //!< [m] application point relative to the body's origin
  Vec3 thrDir_P{Vec3::UnitX()};  //!< [-] force direction, the body's components (normalised)
};

struct HubDynamicsConfig {
  HubConfig hub{};
  //! The bodies, parents first (each parent kHub or a smaller index); may be empty.
  std::vector<PrescribedBodyConfig> bodies{};
  //! Thrusters on any body or the hub (magnitudes HubInputs::thrusterForces).
  std::vector<ThrusterConfig> thrusters{};
  //! [m^3/s^2] central-body gravitational parameter; 0 disables gravity. Gravity acts on each
  //! body as a point mass at its own centre of mass (the gravity-gradient torque over each
  //! body's own extent is neglected).
  double mu{0.0};
};

//! Throw std::invalid_argument naming the first bad field: masses finite and > 0; inertias
//! finite, symmetric, positive definite and physically possible (each principal moment at most
//! the sum of the other two); vectors finite; thrDir_P of nonzero norm; mu finite and >= 0;
//! every body's parent kHub or an earlier body (no cycle can then form); every thruster's body
//! kHub or an existing body.
void validateConfig(const HubDynamicsConfig& config);

//! Throw std::invalid_argument (naming `name`) unless the inertia I is finite, symmetric
//! (max|I - I^T| <= 1e-12 max|I|), positive definite, not near-singular (largest over smallest
//! principal moment at most 1e8) and physically possible (the largest principal moment at most
//! the sum of the other two, with 1e-12 of the trace as slack).
void requireInertia(const std::string& name, const Mat3& I);

//! Inputs held over an integration step.
struct HubInputs {
  Vec3 force_N{Vec3::Zero()};   //!< [N] external force acting at B, N components
  Vec3 force_B{Vec3::Zero()};   //!< [N] external force acting at B, B components
  Vec3 torque_B{Vec3::Zero()};  //!< [N m] external torque about B, B components
  //! [N] force magnitudes of HubDynamicsConfig::thrusters (each >= 0); empty: all zero.
  std::vector<double> thrusterForces{};
};

//! Integrated state. The three Delta-V accumulators and the work accumulators do not feed back
//! into the motion.
struct HubState {
  Vec3 r_BN_N{Vec3::Zero()};             //!< [m]
  Vec3 v_BN_N{Vec3::Zero()};             //!< [m/s]
  Vec3 sigma_BN{Vec3::Zero()};           //!< [-] MRP, switched to the short set after each step
  Vec3 omega_BN_B{Vec3::Zero()};         //!< [rad/s]
  Vec3 TotalAccumDV_CN_N{Vec3::Zero()};  //!< [m/s] integral of F_nc / m_sc, N components
  Vec3 TotalAccumDVBdy{Vec3::Zero()};    //!< [m/s] integral of F_nc / m_sc, B components
  Vec3 TotalAccumDV_BN_B{Vec3::Zero()};  //!< [m/s] integral of nonConservativeAccelpntB_B
  double thrustWork{0.0};    //!< [J] integral of the thrusters' power (HubOutputs::thrustPower)
  double externalWork{0.0};  //!< [J] integral of HubOutputs::externalPower (input force, torque)
  //! [J] integral of HubOutputs::relativeLoadPower: the work the thrusters, input loads and
  //! gravity do on the motion relative to the system's centre of mass
  double relativeLoadWork{0.0};
  //! [J] per body, the integral of its joint's actuatorPower (impulsive work at velocity jumps
  //! included); empty means zero for every body (the first step sizes it to numBodies()).
  std::vector<double> actuatorWork{};
};

//! One body's kinematics relative to B, B components (' = B-frame derivative).
struct BodyKinematics {
  Mat3 dcm_BP{Mat3::Identity()};
  Mat3 dcm_BM{Mat3::Identity()};         //!< its mount frame
  Vec3 r_PB_B{Vec3::Zero()};             //!< [m] r_MB + [BM] r_PM_M
  Vec3 rPrime_PB_B{Vec3::Zero()};        //!< [m/s]
  Vec3 rPrimePrime_PB_B{Vec3::Zero()};   //!< [m/s^2]
  Vec3 r_PcB_B{Vec3::Zero()};            //!< [m] r_PB + [BP] r_PcP_P
  Vec3 rPrime_PcB_B{Vec3::Zero()};       //!< [m/s]
  Vec3 rPrimePrime_PcB_B{Vec3::Zero()};  //!< [m/s^2]
  Vec3 omega_PB_B{Vec3::Zero()};         //!< [rad/s] parent's omega_PB + [BP] omega_PM_P
  Vec3 omegaPrime_PB_B{Vec3::Zero()};    //!< [rad/s^2]
  Mat3 IPntPc_B{Mat3::Identity()};       //!< [kg m^2] [BP] IPntPc_P [PB]
  Vec3 omega_PM_B{Vec3::Zero()};         //!< [rad/s] [BP] omega_PM_P, the joint's rotation rate
  Vec3 rPrime_PM_B{Vec3::Zero()};        //!< [m/s] [BM] rPrime_PM_M, the joint's translation rate
  //! Time-only factors of the joint power of a leaf body on the hub (HubDynamics::jointPowers'
  //! fast path; set for such bodies only). With u = r'_PcB and w = omega_PB:
  //! P = A . mu + a0 + wDot . q + (omega . r)(omega . mu) - omega^2 rmu + wDot . Iw + c1 +
  //! omega . wxIw + (I omega + Iw) . (w x omega) - (external loads) . (their joint velocity).
  //! With one body only mu, a0 and c1 are set: there q + Iw is the system's hRel_B,
  //! Iw . (w x omega) = -omega . wxIw cancels, and the terms quadratic in omega, with
  //! (I omega) . (w x omega), are -1/2 omega . [I'_sc,B] omega, so P = A . mu + a0 + c1 +
  //! wDot . hRel_B - 1/2 omega . [I'_sc,B] omega - (external loads) . (their joint velocity).
  struct LeafPower {
    Vec3 mu{Vec3::Zero()};    //!< [kg m/s] m_P u
    Vec3 q{Vec3::Zero()};     //!< [kg m^2/s] r_PcB x mu
    Vec3 Iw{Vec3::Zero()};    //!< [kg m^2/s] IPntPc_B w
    Vec3 wxIw{Vec3::Zero()};  //!< [kg m^2/s^2] w x Iw
    double a0{0.0};           //!< [W] r''_PcB . mu
    double rmu{0.0};          //!< [kg m^2/s] r_PcB . mu
    double c1{0.0};           //!< [W] omega'_PB . Iw
  } leaf{};
  //! What HubDynamics::kinematics keeps of a body at rest on its joint (every rate bitwise +0) to
  //! reuse, bit for bit, while its pose and its parent's kinematics stay the same.
  struct Rest {
    bool valid{false};  //!< the fields below go with this body's latest kinematics
    bool hit{false};    //!< reused by the latest kinematics call
    //! valid here and on every joint between it and the hub: its joint power is zero, and its
    //! subtree's reaction is needed by no joint power
    bool still{false};
    Mat3 dcm_PM{Mat3::Identity()};
    Vec3 r_PM_M{Vec3::Zero()};
    Mat3 A{Mat3::Zero()};        //!< [kg m^2/s] [omega_PB~] IPntPc_B
    Vec3 IPwP{Vec3::Zero()};     //!< [kg m^2/s] IPntPc_B omega_PB_B
  } rest{};
};

//! The kinematics of the whole tree (one BodyKinematics per body, body order) and the terms of
//! Eqs. 27-28 that depend on them and the mass properties only (not on the hub's state), so that
//! stages sharing one prescribed state share them.
struct TreeKinematics {
  std::vector<BodyKinematics> bodies{};
  uint64_t model{0};  //!< the HubDynamics::id() that wrote it (0: none; BodyKinematics::Rest)
  Vec3 r_CB_B{Vec3::Zero()};            //!< [m] system centre of mass c
  Vec3 rPrime_CB_B{Vec3::Zero()};       //!< [m/s] c'
  Mat3 IScPntB_B{Mat3::Identity()};     //!< [kg m^2] system inertia about B
  Mat3 IScPntBPrime_B{Mat3::Zero()};    //!< [kg m^2/s] its B-frame derivative
  Mat3 IScPntCInv_B{Mat3::Identity()};  //!< [1/(kg m^2)] inverse of the system inertia about C
  //! [kg m^2/s] sum over the bodies of IPntPc_B omega_PB + m_P r_PcB x r'_PcB
  Vec3 hRel_B{Vec3::Zero()};
  Vec3 eq27Platform{Vec3::Zero()};  //!< [N] sum of -m_P r''_PcB
  //! [N m] sum of -m_P r_PcB x r''_PcB - omega_PB x (IPntPc_B omega_PB) - IPntPc_B omega'_PB
  Vec3 eq28Platform{Vec3::Zero()};

  const BodyKinematics& body(std::size_t i) const { return bodies[i]; }
  BodyKinematics& body(std::size_t i) { return bodies[i]; }
};

//! The tree's motion at one RK4 stage: time, side, every body's prescribed state (body order)
//! and their kinematics.
struct StageMotion {
  double t{0.0};  //!< [s]
  Limit side{Limit::kRight};
  std::vector<PrescribedState> p{};
  TreeKinematics k{};
};

struct HubAccelerations {
  Vec3 rDDot_BN_B{Vec3::Zero()};              //!< [m/s^2] inertial acceleration of B
  Vec3 omegaDot_BN_B{Vec3::Zero()};           //!< [rad/s^2]
  Vec3 forceNonConservative_B{Vec3::Zero()};  //!< [N] external + thrust force
  Vec3 forceGravity_B{Vec3::Zero()};          //!< [N] total gravity force on the system
};

//! One body's outputs at one instant. The joint reaction is what the parent exerts on the
//! body's subtree through the joint (Newton-Euler of the subtree).
struct BodyOutputs {
  Vec3 sigma_PN{Vec3::Zero()};         //!< [-] short-set MRP
  Vec3 omega_PN_P{Vec3::Zero()};       //!< [rad/s] P components
  Vec3 sigma_PM{Vec3::Zero()};         //!< [-] prescribed attitude relative to the mount
  Vec3 omega_PM_P{Vec3::Zero()};       //!< [rad/s]
  Vec3 omegaPrime_PM_P{Vec3::Zero()};  //!< [rad/s^2]
  Vec3 r_PM_M{Vec3::Zero()};           //!< [m]
  Vec3 jointForce_M{Vec3::Zero()};     //!< [N] joint force on the subtree, M components
  Vec3 jointTorque_M{Vec3::Zero()};    //!< [N m] joint torque on the subtree about M, M components
  Vec3 jointTorquePntP_P{Vec3::Zero()};  //!< [N m] the same torque about P, P components
  Vec3 mountForce_B{Vec3::Zero()};       //!< [N] the subtree's force on its parent, B components
  //! [N m] the subtree's torque on its parent about B, B components
  Vec3 mountTorque_B{Vec3::Zero()};
  //! [N m] jointAxis1_P . jointTorquePntP_P: the torque the drive supplies (0 without joints)
  double actuatorTorque{0.0};
  double actuatorTorque2{0.0};  //!< [N m] jointAxis2_P . jointTorquePntP_P (a second drive)
  //! [W] jointTorquePntP_P . omega_PM_P + jointForce . rPrime_PM: the power the joint delivers
  double actuatorPower{0.0};
  //! [W] actuatorTorque jointRate1 + actuatorTorque2 jointRate2 (= actuatorPower when the
  //! joints drive the whole rotation and there is no translation)
  double jointTorquePower{0.0};
  double jointPower{0.0};  //!< [W] jointTorquePntP_P . omega_PM_P, actuatorPower's rotational part
};

//! Everything the outputs report at one instant.
struct HubOutputs {
  Vec3 r_CN_N{Vec3::Zero()};  //!< [m] system centre of mass
  Vec3 v_CN_N{Vec3::Zero()};  //!< [m/s]
  HubAccelerations accel{};
  Vec3 nonConservativeAccelpntB_B{Vec3::Zero()};  //!< [m/s^2] rDDot_BN - F_gravity / m_sc
  Vec3 P_N{Vec3::Zero()};                         //!< [kg m/s] total linear momentum
  Vec3 H_N{Vec3::Zero()};        //!< [kg m^2/s] total angular momentum about N's origin
  Vec3 H_C_N{Vec3::Zero()};      //!< [kg m^2/s] about the system centre of mass
  double rotKineticEnergy{0.0};  //!< [J] kinetic energy of the motion relative to C
  double orbKineticEnergy{0.0};  //!< [J] 1/2 m_sc |v_CN|^2
  //! [J] gravitational potential energy, -mu sum_i m_i / |r_i| over the hub's and each body's
  //! centre of mass (0 without gravity): gravity enters the energy balance as this potential.
  double potentialEnergy{0.0};
  double thrustPower{0.0};    //!< [W] sum over all thrusters of force . velocity of the point
  double externalPower{0.0};  //!< [W] input force . v_BN + input torque . omega_BN
  double actuatorPower{0.0};  //!< [W] sum over the joints of BodyOutputs::actuatorPower
  //! [W] the loads' power on the motion relative to the centre of mass C: sum of F . (v - v_C)
  //! over the thrusters (v their point's velocity), the input force (at B) and gravity on each
  //! centre of mass (the gravity gradient), plus input torque . omega_BN
  double relativeLoadPower{0.0};
  std::vector<BodyOutputs> bodies{};  //!< per body
};

//! The energy balance residual [J] between two instants of one run: the change of the
//! mechanical energy (kinetic + potential) minus the work done meanwhile (actuators, thrusters,
//! input forces), (E1 - E0) - (W1 - W0) with W = sum actuatorWork + thrustWork + externalWork.
double mechanicalEnergy(const HubOutputs& o);
double accumulatedWork(const HubState& x);
double energyBalanceResidual(const HubOutputs& o0, const HubState& x0, const HubOutputs& o1,
                             const HubState& x1);
//! The balance of the motion relative to the system's centre of mass (König: T = T_orb + T_rel,
//! dT_rel/dt = actuator power + relativeLoadPower): (T_rel1 - T_rel0) - (actuator work +
//! relativeLoadWork, each from x0 to x1) [J]. Neither the orbital kinetic energy nor the
//! potential enters, so in orbit its round-off is that of the energies taking part, not of the
//! orbital energy.
double relativeEnergyBalanceResidual(const HubOutputs& o0, const HubState& x0, const HubOutputs& o1,
                                     const HubState& x1);
double relativeWork(const HubState& x);  //!< [J] actuator work + relativeLoadWork

//! A body's constants derived from its config (HubDynamics::bodyModel).
struct BodyModel {
  PrescribedBodyConfig config{};
  bool leafOnHub{false};             //!< attached to the hub, no children
  bool diagonalInertia{false};       //!< IPntPc_P has exact zeros off its diagonal
  Mat3 dcm_FM{Mat3::Identity()};     //!< [-] [MF]^T, F the parent's frame (B or its P)
  Vec4 beta_MF{1.0, 0.0, 0.0, 0.0};  //!< [-] Euler parameters of [MF]
};

//! A thruster as the model applies it: HubDynamicsConfig::thrusters[input] (its force
//! HubInputs::thrusterForces[input]).
struct ThrusterModel {
  int body{kHub};
  Vec3 thrLoc_P{Vec3::Zero()};
  Vec3 thrDir_P{Vec3::UnitX()};  //!< normalised
  int input{0};
};

//! The validated configuration with its constant derived quantities.
class HubDynamics {
 public:
  explicit HubDynamics(const HubDynamicsConfig& config);

  const HubDynamicsConfig& config() const { return config_; }
  double systemMass() const { return mSc_; }
  std::size_t numBodies() const { return bodies_.size(); }
  const BodyModel& bodyModel(std::size_t i) const { return bodies_[i]; }
  const std::vector<ThrusterModel>& thrusterModels() const { return thrusters_; }
  //! [-] A number no other model constructed in this process has (copies share it).
  uint64_t id() const { return id_; }

  //! The tree's kinematics from every body's prescribed state (p[0 .. numBodies()-1]), written
  //! into k (no allocation once k is sized: for the integrator's stages).
  void kinematics(const PrescribedState* p, TreeKinematics& k) const;
  TreeKinematics kinematics(const std::vector<PrescribedState>& p) const;
  //! A model of one body: the list of one (throws std::invalid_argument otherwise).
  TreeKinematics kinematics(const PrescribedState& p) const;
  //! Eqs. 27-28 at one instant (a model of one body).
  HubAccelerations accelerations(const HubState& x, const PrescribedState& p,
                                 const HubInputs& in) const;
  //! Eqs. 27-28 at one instant, every body's state given (p.size() == numBodies()).
  HubAccelerations accelerations(const HubState& x, const std::vector<PrescribedState>& p,
                                 const HubInputs& in) const;
  //! The same with the kinematics and dcm_NB = [BN]^T of x already computed.
  HubAccelerations accelerations(const HubState& x, const TreeKinematics& k, const HubInputs& in,
                                 const Mat3& dcm_NB) const;
  //! The same from the only state entries it needs, r_BN_N and omega_BN_B.
  HubAccelerations accelerations(const Vec3& r_BN_N, const Vec3& omega_BN_B,
                                 const TreeKinematics& k, const HubInputs& in,
                                 const Mat3& dcm_NB) const;
  //! The same and, for a model of one body (numBodies() == 1; throws std::logic_error
  //! otherwise), that body's joint power at that stage in the same pass, written into power0: what
  //! jointPowers(..., allLoads = false) gives, from the products the accelerations form anyway
  //! (hubStep's stages).
  HubAccelerations accelerations(const Vec3& r_BN_N, const Vec3& omega_BN_B,
                                 const TreeKinematics& k, const HubInputs& in, const Mat3& dcm_NB,
                                 double& power0) const;
  //! The hub's velocity jump (Delta v_BN in B components, Delta omega_BN_B) when the prescribed
  //! motion's velocity jumps at an instant, from `before` to `after` (table kinematics: a motor
  //! crossing a table node while turning, where the cell's rate axis changes): Eqs. 27-28
  //! integrated across the impulse, summed over the bodies: m_sc Dv - m_sc [c~] Dw =
  //! -sum m_P Dr'_PcB and m_sc [c~] Dv + [I_sc,B] Dw = -sum (m_P r_PcB x Dr'_PcB + [I_P,Pc]
  //! Domega_PB), so that the total linear and angular momentum are the same on both sides.
  //! Zero when the velocities agree.
  void velocityJump(const TreeKinematics& before, const TreeKinematics& after, Vec3& dv_BN_B,
                    Vec3& dOmega_BN_B) const;
  //! The work each joint does in that jump [J], added to work[0 .. numBodies()-1]: the joint's
  //! impulse (subtree momentum change) times the mean of its relative velocity before and
  //! after. Their sum is the kinetic energy change of the jump exactly (T is quadratic in the
  //! velocities, the impulses linear), so the energy balance holds through it.
  void velocityJumpWork(const TreeKinematics& before, const TreeKinematics& after,
                        const Vec3& dv_BN_B, const Vec3& dOmega_BN_B, double* work) const;
  //! The impulses behind it: force[i] and torque[i] (B components, about body i's P) the joint
  //! delivers to body i's subtree (numBodies() entries each), and work[i] += as above.
  void velocityJumpImpulses(const TreeKinematics& before, const TreeKinematics& after,
                            const Vec3& dv_BN_B, const Vec3& dOmega_BN_B, Vec3* force, Vec3* torque,
                            double* work) const;
  //! The power [W] each joint delivers at one stage (hub rate w, accelerations a), written into
  //! power[0 .. numBodies()-1], and the joint loads of every subtree into force and torque
  //! (numBodies() entries each; B components, the parent on the subtree, torque about its P).
  //! With allLoads false, leaf bodies on the hub take a shorter path (the same power from
  //! time-only factors of the kinematics) and their force and torque entries are left unset, and
  //! bodies still on every joint up to the hub (BodyKinematics::Rest::still) get power 0 and
  //! zero loads: no joint power needs them.
  void jointPowers(const Vec3& r_BN_N, const Vec3& omega_BN_B, const TreeKinematics& k,
                   const HubInputs& in, const Mat3& dcm_NB, const HubAccelerations& a, Vec3* force,
                   Vec3* torque, double* power, bool allLoads = true) const;
  //! [W] thrust and input-load power at one stage (v_BN_B: B's inertial velocity, B components).
  void loadPowers(const Vec3& v_BN_B, const Vec3& omega_BN_B, const TreeKinematics& k,
                  const HubInputs& in, const Mat3& dcm_NB, double& thrustPower,
                  double& externalPower) const;
  //! [W] HubOutputs::relativeLoadPower at one stage (0 without loads and gravity).
  double relativeLoadPower(const Vec3& r_BN_N, const Vec3& omega_BN_B, const TreeKinematics& k,
                           const HubInputs& in, const Mat3& dcm_NB) const;
  //! Whether relativeLoadPower can be nonzero: some load (detail::anyLoad) or gravity.
  bool hasRelativeLoads(bool anyLoad) const { return anyLoad || config_.mu != 0.0; }

  //! The outputs at one instant, every body's state given (or the one body's).
  HubOutputs outputs(const HubState& x, const std::vector<PrescribedState>& p,
                     const HubInputs& in) const;
  HubOutputs outputs(const HubState& x, const PrescribedState& p, const HubInputs& in) const;
  //! Into o (its vectors reused), p[0 .. numBodies()-1] every body's state.
  void outputs(const HubState& x, const PrescribedState* p, const TreeKinematics& k,
               const HubInputs& in, HubOutputs& o) const;

  //! Throw std::runtime_error naming the input when a thruster force is negative or not finite,
  //! or HubInputs::thrusterForces does not have 0 or thrusters.size() entries.
  void requireInputs(const HubInputs& in, double t) const;

 private:
  // accelerations, and with power0 the one body's joint power.
  HubAccelerations accelerationsImpl(const Vec3& r_BN_N, const Vec3& omega_BN_B,
                                     const TreeKinematics& k, const HubInputs& in,
                                     const Mat3& dcm_NB, double* power0) const;
  // The joint power of a model of one body without the external loads' part (IPrimeW:
  // [I'_sc,B] omega_BN_B).
  static double treeOfOnePower(const TreeKinematics& k, const Vec3& omega_BN_B, const Vec3& IPrimeW,
                               const HubAccelerations& a);
  // Force magnitude of thruster j.
  double thrustOf(const ThrusterModel& j, const HubInputs& in) const;
  // Point and force of thruster j in B components (relative to B).
  void thrusterForce(const ThrusterModel& j, double thrust, const TreeKinematics& k, Vec3& r_B,
                     Vec3& F_B) const;

  HubDynamicsConfig config_{};
  std::vector<BodyModel> bodies_{};
  std::vector<ThrusterModel> thrusters_{};
  bool anyThruster_{false};            // thrusters configured
  Mat3 IHubPntB_B_{Mat3::Identity()};  //!< hub inertia about B
  double mSc_{0.0};
  double invMSc_{0.0};
  uint64_t id_{0};  //!< unique per constructed model (TreeKinematics::model)
};

//! kExact: every body's source is evaluated at every stage time and each step is split at the
//! union of their breakpoints. kSampled: as Basilisk's prescribedMotionStateEffector, the state
//! read at the step start t0 seeds the step and only the accelerations are held: omega_PM_P(t) =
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
  //! [-] instants where a prescribed velocity jumped by more than kVelocityJumpRelTol
  uint64_t velocityJumps{0};
};

//! [-] A body's prescribed velocity jump counts (IntegrationStats::velocityJumps, the jump log)
//! when |d omega_PB_B| or |d rPrime_PcB_B| exceeds this times the larger magnitude of its two
//! sides. Smaller differences down to kVelocityJumpApplyTol are applied all the same but not
//! reported; below that they are the two one-sided limits rounding differently (a rate evaluated
//! on either side of a bang-bang switch) and are left alone: what they would move is round-off.
//! A difference below kVelocityJumpAbsTol (rad/s for omega, m/s for r') is never reported either:
//! at rest both sides are rounding noise (1e-18 rad/s), however large it is relative to itself.
constexpr double kVelocityJumpRelTol = 1e-9;
constexpr double kVelocityJumpAbsTol = 1e-14;
constexpr double kVelocityJumpApplyTol = 64.0 * 2.220446049250313e-16;

//! One body's share of a velocity jump: the impulse its joint delivers to its subtree.
struct BodyJumpImpulse {
  Vec3 force_M{Vec3::Zero()};       //!< [N s] linear impulse on the subtree, M components
  Vec3 torquePntP_P{Vec3::Zero()};  //!< [N m s] angular impulse on the subtree about P, P comps.
  //! [N m s] torquePntP_P along the joint columns (the mean of both sides' jointAxis_P): the
  //! impulse each motor or drive delivers, so that joint1 jointRate1 + joint2 jointRate2 = work.
  double joint1{0.0};
  double joint2{0.0};
  Vec3 dOmega_PM_P{Vec3::Zero()};  //!< [rad/s] jump of the body's own omega_PM_P
  double work{0.0};                //!< [J] the joint's impulsive work
};

//! A velocity jump at one instant: the hub's velocity change and every body's impulse.
struct VelocityJumpEvent {
  double t{0.0};               //!< [s] the instant, in the clock of the call that applied it
  uint64_t time_ns{0};         //!< [ns] the instant to the nearest ns (scheduler modules; else 0)
  Vec3 dv_BN_B{Vec3::Zero()};  //!< [m/s] jump of v_BN, B components
  Vec3 dOmega_BN_B{Vec3::Zero()};         //!< [rad/s]
  std::vector<BodyJumpImpulse> bodies{};  //!< per body, in body order
};

//! The sources of the tree's bodies, one per body in body order (a view: the caller keeps them).
struct SourceSpan {
  const PrescribedMotionSource* const* data{nullptr};
  std::size_t size{0};
  SourceSpan() = default;
  SourceSpan(const PrescribedMotionSource* const* d, std::size_t n) : data(d), size(n) {}
  SourceSpan(const std::vector<const PrescribedMotionSource*>& v)  // NOLINT: implicit on purpose
      : data(v.data()), size(v.size()) {}
  const PrescribedMotionSource& operator[](std::size_t i) const { return *data[i]; }
};

//! The vector hubStep integrates: the hub's state, thrustWork and externalWork (23 entries, fixed
//! size), and in kSampled every body's sigma_PM (3 entries per body). The bodies' actuator work,
//! which nothing depends on, is summed with the RK4 weights beside it (the same arithmetic).
struct HubStepVector {
  Eigen::Matrix<double, 23, 1> hub{Eigen::Matrix<double, 23, 1>::Zero()};
  Eigen::VectorXd bodies{};
};

//! Scratch of hubStep, owned by the caller and reused between steps (no allocation once sized).
//! After a kExact step, stateMotion() is the motion at t1 that the new state goes with: the right
//! limit (t1, kRight) in `inner` when a source reported a breakpoint exactly at t1
//! (endAtBreakpoint; a jump there has been applied), else the last stage's (t1, kLeft) in `end`,
//! which then equals it.
struct HubStepWorkspace {
  std::vector<double> knots{};
  bool endAtBreakpoint{false};
  //! The caller's promise for the next hubStep only (hubStep clears it): its sources are those
  //! of the previous step on this workspace, unchanged, and its t0 is that step's t1. A kExact
  //! step split at breakpoints then takes its first stage's motion from stateMotion() instead of
  //! evaluating the sources again (HubPropagator::propagate).
  bool continues{false};
  //! Significant velocity jumps applied (hubStep and applyVelocityJump append; the caller
  //! clears it when it has read them).
  std::vector<VelocityJumpEvent> jumps{};
  std::vector<Vec3> jumpForce{}, jumpTorque{};  // per-body impulses of a jump
  const StageMotion& stateMotion() const { return endAtBreakpoint ? inner : end; }
  HubStepVector x{}, xi{}, k1{}, k2{}, k3{}, k4{};
  StageMotion inner{}, end{};
  std::vector<PrescribedState> held{};  // kSampled: the samples at t0
  std::vector<Vec3> force{}, torque{};  // per-body joint loads at a stage
  std::vector<double> power{};          // per-body joint power at a stage
  std::vector<double> work{};           // per-body actuator work being integrated
  double relativeWork{0.0};             // HubState::relativeLoadWork being integrated
};

//! Advance x from t0 to t1 > t0 [s] with RK4 (kRk4Tableau), in place. x is the state at t0 that
//! goes with the sources' right limit there (a jump at t0 itself is the caller's:
//! applyVelocityJump). kExact: [t0, t1] is split at every source's breakpoints, each
//! sub-interval one RK4 step whose first stage uses the right limit at its start and last stage
//! the left limit at its end, every source evaluated at every stage; wherever a body's prescribed
//! velocity (omega_PB_B, rPrime_PcB_B) differs between the left and right limits at a breakpoint
//! in (t0, t1], the end t1 included, the hub's velocity jumps there (applyVelocityJump: momentum
//! conserved through the impulse, the joints' impulsive work added to x.actuatorWork), so the
//! state returned goes with the right limit at t1. kSampled: each source.at(t0) seeds the step
//! and only its accelerations are held (see CouplingMode); nothing jumps. sigma_BN is switched to
//! the short set after each RK4 step, never inside one. The work accumulators (thrustWork,
//! externalWork, actuatorWork) are integrated with the state. Throws std::runtime_error naming
//! the quantity and the time when a prescribed state, an input or the new state is not finite (x
//! is then left unchanged). firstStage, when given, must be HubDynamics::outputs at (x, sources
//! at (t0, kRight), inputs): the first RK4 stage reuses its accelerations and powers.
//! sources.size must be model.numBodies().
void hubStep(const HubDynamics& model, HubState& x, double t0, double t1, SourceSpan sources,
             const HubInputs& inputs, const IntegrationOptions& options, IntegrationStats& stats,
             HubStepWorkspace& ws, const HubOutputs* firstStage = nullptr);

//! A model of one body, returning the new state: as above with one source; firstStage, when given,
//! holds the accelerations of the first stage only (the motion there is still evaluated for the
//! joint power).
HubState hubStep(const HubDynamics& model, const HubState& x, double t0, double t1,
                 const PrescribedMotionSource& source, const HubInputs& inputs,
                 const IntegrationOptions& options, IntegrationStats& stats,
                 const HubAccelerations* firstStage = nullptr);

//! The velocity jump between two one-sided motions of the tree at one instant: `before` is the
//! motion x goes with (the left limit, or what the previous step ended with), `after` the right
//! limit. Where any body's omega_PB_B or rPrime_PcB_B differs between them, x's v_BN_N,
//! omega_BN_B and TotalAccumDV_BN_B jump by HubDynamics::velocityJump (momentum conserved) and
//! each joint's impulsive work is added to x.actuatorWork (sized to the bodies if empty); a
//! significant jump (kVelocityJumpRelTol) is counted in stats and appended to log (when given)
//! with time t. Returns whether x changed. ws: scratch (its jump vectors).
bool applyVelocityJump(const HubDynamics& model, const StageMotion& before,
                       const StageMotion& after, double t, HubState& x, IntegrationStats& stats,
                       HubStepWorkspace& ws, std::vector<VelocityJumpEvent>* log);
//! The same between the sources' left and right limits at t: the first instant of a run, whose
//! initial state goes with the motion before t. Fills ws.end (left) and ws.inner (right: the
//! motion x goes with afterwards).
bool applyVelocityJumpAt(const HubDynamics& model, double t, SourceSpan sources, HubState& x,
                         IntegrationStats& stats, HubStepWorkspace& ws,
                         std::vector<VelocityJumpEvent>* log);

//! Validate an initial state (finite values); throws std::invalid_argument.
void validateState(const HubState& x);

//! A model, its state and time, advanced by fixed steps (the API used without the scheduler).
//! The overloads with one source are for a model of one body; the others take one source per
//! body. The
//! initial state goes with the motion just before t0: the first kExact step applies a velocity
//! jump at t0 where the sources' left and right limits there differ (applyVelocityJumpAt), and
//! every step the jumps in (t, t + h]. jumps() lists the significant ones.
class HubPropagator {
 public:
  HubPropagator(const HubDynamicsConfig& config, const HubState& initial, double t0 = 0.0);

  //! One step to time() + h (h > 0).
  void step(double h, const PrescribedMotionSource& source, const HubInputs& inputs,
            const IntegrationOptions& options = {});
  void step(double h, SourceSpan sources, const HubInputs& inputs,
            const IntegrationOptions& options = {});
  //! Steps of h up to tEnd (the last one shortened to land on tEnd exactly).
  void propagate(double tEnd, double h, const PrescribedMotionSource& source,
                 const HubInputs& inputs, const IntegrationOptions& options = {});
  void propagate(double tEnd, double h, SourceSpan sources, const HubInputs& inputs,
                 const IntegrationOptions& options = {});
  //! Outputs at the current time: with the sources' right limits there, or their left limits
  //! before the first step (the motion the initial state goes with).
  HubOutputs outputs(const PrescribedMotionSource& source, const HubInputs& inputs) const;
  HubOutputs outputs(SourceSpan sources, const HubInputs& inputs) const;

  const HubDynamics& model() const { return model_; }
  const HubState& state() const { return state_; }
  double time() const { return time_; }
  const IntegrationStats& stats() const { return stats_; }
  //! The significant velocity jumps applied so far (times in this propagator's clock).
  const std::vector<VelocityJumpEvent>& jumps() const { return workspace_.jumps; }
  void clearJumps() { workspace_.jumps.clear(); }

 private:
  // hubStep to t, applying the jump at the initial instant first (kExact, first step only).
  void stepTo(double t, SourceSpan sources, const HubInputs& inputs,
              const IntegrationOptions& options);

  HubDynamics model_;
  HubState state_{};
  double time_{0.0};
  bool started_{false};  // a step has been taken (the jump at t0 is behind)
  IntegrationStats stats_{};
  HubStepWorkspace workspace_{};
};

}  // namespace gimbalkit
