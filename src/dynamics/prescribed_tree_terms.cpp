#include "dynamics/prescribed_tree_terms.h"

#include <Eigen/Geometry>

namespace gimbalkit {

void prescribedTreeTerms(const std::vector<PrescribedTreeBody>& bodies, const PrescribedState* p,
                         std::vector<PrescribedEffectorTerms>& terms) {
  terms.resize(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const PrescribedTreeBody& b = bodies[i];
    if (b.config.parent == kHub) {
      terms[i] = prescribedEffectorTerms(b.config, b.dcm_FM, p[i]);
    } else {
      const auto q = static_cast<std::size_t>(b.config.parent);
      terms[i] = prescribedEffectorTerms(b.config, b.dcm_FM, terms[q], p[i]);
    }
  }
}

TreeLoad treeThrusterLoad(const TreeThruster& thr, const PrescribedEffectorTerms& body) {
  TreeLoad load;
  load.force_B = thr.thrust * (body.dcm_BP * thr.thrDir_P);
  load.r_B = body.r_PB_B + body.dcm_BP * thr.thrLoc_P;
  return load;
}

PrescribedTreeSums prescribedTreeSums(const std::vector<PrescribedEffectorTerms>& terms,
                                      const std::vector<TreeLoad>& loads) {
  PrescribedTreeSums s;
  const PrescribedEffectorTerms& first = terms.front();
  s.mEff = first.mEff;
  s.IEffPntB_B = first.IEffPntB_B;
  s.IEffPrimePntB_B = first.IEffPrimePntB_B;
  s.vecTrans = first.vecTrans;
  for (std::size_t i = 1; i < terms.size(); ++i) {
    s.mEff += terms[i].mEff;
    s.IEffPntB_B += terms[i].IEffPntB_B;
    s.IEffPrimePntB_B += terms[i].IEffPrimePntB_B;
    s.vecTrans += terms[i].vecTrans;
  }
  if (terms.size() == 1) {
    s.rEff_CB_B = first.r_PcB_B;
    s.rEffPrime_CB_B = first.rPrime_PcB_B;
  } else {
    for (const PrescribedEffectorTerms& k : terms) {
      const double w = k.mEff / s.mEff;
      s.rEff_CB_B += w * k.r_PcB_B;
      s.rEffPrime_CB_B += w * k.rPrime_PcB_B;
    }
  }
  for (const TreeLoad& l : loads) {
    s.vecTrans += l.force_B;
    s.vecRotLoads += l.r_B.cross(l.force_B);
  }
  return s;
}

Vec3 prescribedTreeVecRot(const std::vector<PrescribedEffectorTerms>& terms,
                          const PrescribedTreeSums& sums, const Vec3& omega_BN_B) {
  Vec3 v = prescribedEffectorVecRot(terms.front(), omega_BN_B);
  for (std::size_t i = 1; i < terms.size(); ++i) {
    v += prescribedEffectorVecRot(terms[i], omega_BN_B);
  }
  if (!sums.vecRotLoads.isZero(0.0)) v += sums.vecRotLoads;
  return v;
}

PrescribedEffectorMomentum prescribedTreeMomentum(const std::vector<PrescribedEffectorTerms>& terms,
                                                  const Vec3& omega_BN_B) {
  PrescribedEffectorMomentum h = prescribedEffectorMomentum(terms.front(), omega_BN_B);
  for (std::size_t i = 1; i < terms.size(); ++i) {
    const PrescribedEffectorMomentum hi = prescribedEffectorMomentum(terms[i], omega_BN_B);
    h.rotAngMomPntB_B += hi.rotAngMomPntB_B;
    h.rotEnergy += hi.rotEnergy;
  }
  return h;
}

void prescribedTreeMountReactions(const std::vector<PrescribedTreeBody>& bodies,
                                  const std::vector<PrescribedEffectorTerms>& terms,
                                  const std::vector<TreeThruster>& thrusters,
                                  const std::vector<TreeLoad>& loads, const Vec3& omega_BN_B,
                                  const Vec3& omegaDot_BN_B, const Vec3& rDDot_BN_B,
                                  const Vec3& g_B, std::vector<MountReaction>& out) {
  const std::size_t n = bodies.size();
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = prescribedEffectorMountReaction(terms[i], omega_BN_B, omegaDot_BN_B, rDDot_BN_B, g_B);
  }
  // A thrust on a body is a load the mount need not supply: it adds to the body's push on its
  // parent (the reaction is minus the load the parent exerts).
  for (std::size_t j = 0; j < thrusters.size(); ++j) {
    MountReaction& r = out[static_cast<std::size_t>(thrusters[j].body)];
    r.mountForce_B += loads[j].force_B;
    r.mountTorque_B += loads[j].r_B.cross(loads[j].force_B);
  }
  // Each subtree's reaction on its parent: children after their parents, so from the last body
  // back every child is complete before it is added to its parent.
  for (std::size_t i = n; i-- > 0;) {
    const int q = bodies[i].config.parent;
    if (q == kHub) continue;
    out[static_cast<std::size_t>(q)].mountForce_B += out[i].mountForce_B;
    out[static_cast<std::size_t>(q)].mountTorque_B += out[i].mountTorque_B;
  }
}

}  // namespace gimbalkit
