// The terms a prescribed body contributes to a spacecraft whose hub is solved by back
// substitution (Basilisk's StateEffector interface, used by gimbalkit_bsk's
// ExactPrescribedMotionStateEffector): its mass properties about B, the platform parts of the
// translational and rotational back-substitution vectors, its angular momentum about B and
// kinetic energy, and the mount's reaction on the hub. Pure: the platform's prescribed state and
// the hub's rates in, values out; no scheduler, messages or Basilisk.
//
// The equations are those of HubDynamics (docs/dynamics.md, Eqs. 27-28) split as Basilisk's
// Spacecraft expects: the spacecraft forms m_sc, c, c', [I_sc,B] and [I'_sc,B] from the mass
// properties and adds -2 m_sc w x c' - m_sc w x (w x c) and -w x [I_sc,B] w - [I'_sc,B] w itself;
// the effector adds the rest:
//   vecTrans = -m_P r''_PcB,
//   vecRot   = -m_P r_PcB x r''_PcB - [I'_P,Pc] w_PB - w_BN x ([I_P,Pc] w_PB) - [I_P,Pc] w'_PB
//              - m_P w_BN x (r_PcB x r'_PcB).
// Everything is in B components, ' is a B-frame derivative, w_BN = omega_BN_B.
#pragma once

#include <Eigen/Geometry>  // cross products of the terms

#include "dynamics/hub_dynamics.h"
#include "dynamics/prescribed_motion.h"
#include "math/attitude.h"

namespace gimbalkit {

//! The hub-state-independent terms of one prescribed state (B components).
struct PrescribedEffectorTerms {
  Mat3 dcm_BP{Mat3::Identity()};
  Mat3 dcm_BM{Mat3::Identity()};         //!< the body's mount frame
  Vec3 r_PB_B{Vec3::Zero()};             //!< [m] the body's origin P relative to B
  Vec3 rPrime_PB_B{Vec3::Zero()};        //!< [m/s]
  Vec3 rPrimePrime_PB_B{Vec3::Zero()};   //!< [m/s^2]
  Vec3 r_PcP_B{Vec3::Zero()};            //!< [m] [BP] r_PcP_P
  Vec3 r_PcB_B{Vec3::Zero()};            //!< [m] r_MB + [BM] r_PM_M + r_PcP_B
  Vec3 rPrime_PcB_B{Vec3::Zero()};       //!< [m/s]
  Vec3 rPrimePrime_PcB_B{Vec3::Zero()};  //!< [m/s^2]
  //! [rad/s] [BP] omega_PM_P on the hub (M fixed in B); on a parent Q, omega_QB + [BP] omega_PM_P
  Vec3 omega_PB_B{Vec3::Zero()};
  Vec3 omegaPrime_PB_B{Vec3::Zero()};   //!< [rad/s^2] its B-frame derivative
  Mat3 IPntPc_B{Mat3::Identity()};      //!< [kg m^2] [BP] IPntPc_P [PB]
  Vec3 IPntPcOmega_PB_B{Vec3::Zero()};  //!< [kg m^2/s] [I_P,Pc] omega_PB
  // Mass properties, as Basilisk's EffectorMassProps (about B).
  double mEff{0.0};                       //!< [kg]
  Mat3 IEffPntB_B{Mat3::Zero()};          //!< [kg m^2] [I_P,Pc] - m_P [r~_PcB][r~_PcB]
  Mat3 IEffPrimePntB_B{Mat3::Zero()};     //!< [kg m^2/s] its B-frame derivative
  Vec3 vecTrans{Vec3::Zero()};            //!< [N] -m_P r''_PcB
  Vec3 vecRotPlatform{Vec3::Zero()};      //!< [N m] -m_P r_PcB x r''_PcB - [I'_P,Pc] omega_PB
  Vec3 rCrossRPrime_PcB_B{Vec3::Zero()};  //!< [m^2/s] r_PcB x r'_PcB
};

//! Terms of the prescribed state p for the body (mass, inertia, r_PcP_P, r_MB_B; dcm_BM is the
//! body's [BM], computed once by the caller from sigma_MB). p is used unchecked (finite, with
//! dcm_PM a rotation): validate states from outside where they enter.
PrescribedEffectorTerms prescribedEffectorTerms(const PrescribedBodyConfig& body,
                                                const Mat3& dcm_BM, const PrescribedState& p);

//! Terms of a body hanging on another prescribed body Q (body.parent != kHub): its mount M is
//! fixed in Q, r_MB_B and sigma_MB are in Q's frame and dcm_QM = [QM] (computed once by the
//! caller from sigma_MB); q holds Q's terms at the same instant. The body's motion relative to B
//! is composed from Q's and its own relative to M by the transport theorem, the equations of
//! HubDynamics::kinematics (docs/dynamics.md, "Tree of bodies"):
//!   omega_PB = omega_QB + [BP] omega_PM_P,  omega'_PB = omega'_QB + [BP] omega'_PM_P + omega_QB x
//!   [BP] omega_PM_P,  r_PB = r_QB + d with d = [BQ] r_MQ_Q + [BM] r_PM_M,  r'_PB = r'_QB +
//!   omega_QB x d + [BM] r'_PM_M,  r''_PB = r''_QB + omega'_QB x d + omega_QB x (omega_QB x d +
//!   2 [BM] r'_PM_M) + [BM] r''_PM_M;
//! the rest as for a body on the hub.
PrescribedEffectorTerms prescribedEffectorTerms(const PrescribedBodyConfig& body,
                                                const Mat3& dcm_QM,
                                                const PrescribedEffectorTerms& q,
                                                const PrescribedState& p);

//! [N m] The effector's rotational back-substitution vector at hub rate omega_BN_B.
Vec3 prescribedEffectorVecRot(const PrescribedEffectorTerms& k, const Vec3& omega_BN_B);

//! The platform's angular momentum about B and kinetic energy at hub rate omega_BN_B.
struct PrescribedEffectorMomentum {
  Vec3 rotAngMomPntB_B{Vec3::Zero()};  //!< [kg m^2/s] [I_P,Pc] w_PN + m_P r_PcB x rDot_PcB
  double rotEnergy{0.0};               //!< [J] 1/2 w_PN . [I_P,Pc] w_PN + 1/2 m_P |rDot_PcB|^2
};
PrescribedEffectorMomentum prescribedEffectorMomentum(const PrescribedEffectorTerms& k,
                                                      const Vec3& omega_BN_B);

//! The mount's reaction on the hub (as HubOutputs: mountForce_B, and mountTorque_B about B) from
//! the platform's Newton-Euler equations, given the hub's rate and accelerations at that instant
//! (rDDot_BN_B the inertial acceleration of B) and the gravitational acceleration g_B acting on
//! the platform (a uniform field, as Basilisk's spacecraft applies it). No thruster.
struct MountReaction {
  Vec3 mountForce_B{Vec3::Zero()};   //!< [N] force of the mount on the hub
  Vec3 mountTorque_B{Vec3::Zero()};  //!< [N m] torque of the mount on the hub about B
};
MountReaction prescribedEffectorMountReaction(const PrescribedEffectorTerms& k,
                                              const Vec3& omega_BN_B, const Vec3& omegaDot_BN_B,
                                              const Vec3& rDDot_BN_B, const Vec3& g_B);

}  // namespace gimbalkit
