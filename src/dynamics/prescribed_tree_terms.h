// A tree of prescribed bodies as one Basilisk StateEffector (gimbalkit_bsk's
// ExactPrescribedMotionStateEffector carrying several bodies): every body's terms relative to the
// hub's frame B, each composed through its parents (prescribed_effector_terms.h, the transport
// theorem), and the sums the spacecraft takes from one effector: mass properties about B, the
// back-substitution vectors, the angular momentum about B and the kinetic energy. Thrusters fixed
// in a body add their force to the back substitution, and each body's subtree gives its mount
// reaction on its parent. Pure: the bodies' prescribed states and the hub's rates in, values out.
//
// Why the sums are exact: Basilisk's spacecraft forms m_sc, c, c', [I_sc,B], [I'_sc,B] from the
// effectors' mass properties (sums of m, m r_Pc, m r'_Pc, [I_B], [I'_B]) and adds the hub-rate
// terms itself; every body's share of Eqs. 27-28 is the same function of its own motion relative
// to B whether it hangs on the hub or on another body (docs/dynamics.md), so one effector reporting
// the sums over its bodies is the spacecraft with one effector per body, and a body on a body
// (which Basilisk's effectors cannot express) is the same sum with composed kinematics.
#pragma once

#include <cstddef>
#include <vector>

#include "dynamics/hub_dynamics.h"
#include "dynamics/prescribed_effector_terms.h"
#include "dynamics/prescribed_motion.h"
#include "math/attitude.h"

namespace gimbalkit {

//! A body of the tree: its config (parent kHub or an earlier body of the same tree; r_MB_B,
//! sigma_MB in the parent's frame) and dcm_FM = [FM], F the parent's frame (B or the parent's P),
//! computed once from sigma_MB.
struct PrescribedTreeBody {
  PrescribedBodyConfig config{};
  Mat3 dcm_FM{Mat3::Identity()};
};

//! Every body's terms at one instant, into terms (resized to bodies.size()); p[i] is body i's
//! prescribed state relative to its mount. Bodies in order, parents first (as validateConfig
//! requires).
void prescribedTreeTerms(const std::vector<PrescribedTreeBody>& bodies, const PrescribedState* p,
                         std::vector<PrescribedEffectorTerms>& terms);

//! A thruster fixed in body `body` of the tree: force thrust * thrDir_P (unit, P components) at
//! thrLoc_P (relative to the body's P); the force on the spacecraft, as ThrusterConfig.
struct TreeThruster {
  int body{0};
  Vec3 thrLoc_P{Vec3::Zero()};
  Vec3 thrDir_P{Vec3::UnitX()};  //!< normalised
  double thrust{0.0};            //!< [N] >= 0
};

//! The force [N] (B components) and its point (relative to B) of a thruster at one instant.
struct TreeLoad {
  Vec3 force_B{Vec3::Zero()};
  Vec3 r_B{Vec3::Zero()};
};
TreeLoad treeThrusterLoad(const TreeThruster& thr, const PrescribedEffectorTerms& body);

//! What the tree reports to the spacecraft as one effector (Basilisk's EffectorMassProps and
//! the translational back-substitution vector), from every body's terms and the thrusters' loads.
struct PrescribedTreeSums {
  double mEff{0.0};                    //!< [kg] sum of the masses
  Mat3 IEffPntB_B{Mat3::Zero()};       //!< [kg m^2] sum of the bodies' inertias about B
  Vec3 rEff_CB_B{Vec3::Zero()};        //!< [m] the tree's centre of mass relative to B
  Vec3 rEffPrime_CB_B{Vec3::Zero()};   //!< [m/s] its B-frame derivative
  Mat3 IEffPrimePntB_B{Mat3::Zero()};  //!< [kg m^2/s] sum of the inertias' B-frame derivatives
  Vec3 vecTrans{Vec3::Zero()};         //!< [N] sum of -m_P r''_PcB plus the thrust forces
  Vec3 vecRotLoads{Vec3::Zero()};      //!< [N m] the thrust torques about B
};
//! With one body and no thruster the sums are that body's terms themselves (no arithmetic), so a
//! tree of one is bit for bit the one-body effector. terms must not be empty.
PrescribedTreeSums prescribedTreeSums(const std::vector<PrescribedEffectorTerms>& terms,
                                      const std::vector<TreeLoad>& loads);

//! [N m] The tree's rotational back-substitution vector at hub rate omega_BN_B: the sum of
//! prescribedEffectorVecRot over the bodies plus the loads' torques (sums.vecRotLoads).
Vec3 prescribedTreeVecRot(const std::vector<PrescribedEffectorTerms>& terms,
                          const PrescribedTreeSums& sums, const Vec3& omega_BN_B);

//! The bodies' angular momentum about B and kinetic energy (sum of prescribedEffectorMomentum).
PrescribedEffectorMomentum prescribedTreeMomentum(const std::vector<PrescribedEffectorTerms>& terms,
                                                  const Vec3& omega_BN_B);

//! Every body's subtree's reaction on its parent (mountForce_B; mountTorque_B about B, B
//! components), into out (resized): each body's Newton-Euler load (prescribedEffectorMountReaction
//! with the hub's rate and accelerations and the uniform gravity g_B), less the thrust acting on
//! it (loads[j] of thrusters[j], on body thrusters[j].body), summed over its subtree. For a body
//! on the hub it is the reaction on the hub; on a body Q, the reaction on Q.
void prescribedTreeMountReactions(const std::vector<PrescribedTreeBody>& bodies,
                                  const std::vector<PrescribedEffectorTerms>& terms,
                                  const std::vector<TreeThruster>& thrusters,
                                  const std::vector<TreeLoad>& loads, const Vec3& omega_BN_B,
                                  const Vec3& omegaDot_BN_B, const Vec3& rDDot_BN_B,
                                  const Vec3& g_B, std::vector<MountReaction>& out);

}  // namespace gimbalkit
