#include "dynamics/prescribed_effector_terms.h"

namespace gimbalkit {

namespace {

Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v(2), v(1), v(2), 0.0, -v(0), -v(1), v(0), 0.0;
  return m;
}

// Everything that follows from the body's frame and motion relative to B (k.dcm_BP,
// omega_PB_B, omegaPrime_PB_B, r_PB_B, rPrime_PB_B, rPrimePrime_PB_B), for a body on the hub or on
// another body alike. The order of the operations follows Basilisk's
// prescribedMotionStateEffector where both compute the same quantity, so a platform held at rest
// gives bit-identical contributions.
void completeTerms(const PrescribedBodyConfig& body, PrescribedEffectorTerms& k) {
  const double m = body.mass;
  k.mEff = m;
  k.r_PcP_B = k.dcm_BP * body.r_PcP_P;
  k.r_PcB_B = k.r_PcP_B + k.r_PB_B;
  const Mat3 rTilde = skew(k.r_PcB_B);
  k.IPntPc_B = k.dcm_BP * body.IPntPc_P * k.dcm_BP.transpose();
  k.IEffPntB_B = k.IPntPc_B - m * rTilde * rTilde;
  k.rPrime_PcB_B = k.omega_PB_B.cross(k.r_PcP_B) + k.rPrime_PB_B;
  const Mat3 rPrimeTilde = skew(k.rPrime_PcB_B);
  const Mat3 omegaTilde = skew(k.omega_PB_B);
  const Mat3 IPrimePntPc_B = omegaTilde * k.IPntPc_B - k.IPntPc_B * omegaTilde;
  k.IEffPrimePntB_B =
      IPrimePntPc_B + m * (rPrimeTilde * rTilde.transpose() + rTilde * rPrimeTilde.transpose());
  k.rPrimePrime_PcB_B = k.omegaPrime_PB_B.cross(k.r_PcP_B) +
                        k.omega_PB_B.cross(k.omega_PB_B.cross(k.r_PcP_B)) + k.rPrimePrime_PB_B;
  k.vecTrans = -m * k.rPrimePrime_PcB_B;
  k.IPntPcOmega_PB_B = k.IPntPc_B * k.omega_PB_B;
  k.vecRotPlatform = -(m * k.r_PcB_B.cross(k.rPrimePrime_PcB_B)) - IPrimePntPc_B * k.omega_PB_B;
  k.rCrossRPrime_PcB_B = k.r_PcB_B.cross(k.rPrime_PcB_B);
}

}  // namespace

PrescribedEffectorTerms prescribedEffectorTerms(const PrescribedBodyConfig& body,
                                                const Mat3& dcm_BM, const PrescribedState& p) {
  PrescribedEffectorTerms k;
  k.dcm_BM = dcm_BM;
  k.dcm_BP = dcm_BM * p.dcm_PM.transpose();
  k.omega_PB_B = k.dcm_BP * p.omega_PM_P;
  k.omegaPrime_PB_B = k.dcm_BP * p.omegaPrime_PM_P;
  const Vec3 r_PM_B = dcm_BM * p.r_PM_M;
  k.rPrime_PB_B = dcm_BM * p.rPrime_PM_M;
  k.rPrimePrime_PB_B = dcm_BM * p.rPrimePrime_PM_M;
  k.r_PB_B = r_PM_B + body.r_MB_B;
  completeTerms(body, k);
  return k;
}

PrescribedEffectorTerms prescribedEffectorTerms(const PrescribedBodyConfig& body,
                                                const Mat3& dcm_QM,
                                                const PrescribedEffectorTerms& q,
                                                const PrescribedState& p) {
  PrescribedEffectorTerms k;
  k.dcm_BM = q.dcm_BP * dcm_QM;
  k.dcm_BP = k.dcm_BM * p.dcm_PM.transpose();
  const Vec3& w = q.omega_PB_B;
  const Vec3 omega_PM_B = k.dcm_BP * p.omega_PM_P;
  k.omega_PB_B = w + omega_PM_B;
  k.omegaPrime_PB_B = q.omegaPrime_PB_B + k.dcm_BP * p.omegaPrime_PM_P + w.cross(omega_PM_B);
  const Vec3 d = q.dcm_BP * body.r_MB_B + k.dcm_BM * p.r_PM_M;
  const Vec3 rPrime_PM_B = k.dcm_BM * p.rPrime_PM_M;
  const Vec3 wxd = w.cross(d);
  k.r_PB_B = q.r_PB_B + d;
  k.rPrime_PB_B = q.rPrime_PB_B + wxd + rPrime_PM_B;
  k.rPrimePrime_PB_B = q.rPrimePrime_PB_B + q.omegaPrime_PB_B.cross(d) +
                       w.cross(wxd + 2.0 * rPrime_PM_B) + k.dcm_BM * p.rPrimePrime_PM_M;
  completeTerms(body, k);
  return k;
}

Vec3 prescribedEffectorVecRot(const PrescribedEffectorTerms& k, const Vec3& omega_BN_B) {
  return k.vecRotPlatform - omega_BN_B.cross(k.IPntPcOmega_PB_B) - k.IPntPc_B * k.omegaPrime_PB_B -
         k.mEff * omega_BN_B.cross(k.rCrossRPrime_PcB_B);
}

PrescribedEffectorMomentum prescribedEffectorMomentum(const PrescribedEffectorTerms& k,
                                                      const Vec3& omega_BN_B) {
  PrescribedEffectorMomentum out;
  const Vec3 omega_PN_B = k.omega_PB_B + omega_BN_B;
  const Vec3 rDot_PcB_B = k.rPrime_PcB_B + omega_BN_B.cross(k.r_PcB_B);
  out.rotAngMomPntB_B = k.IPntPc_B * omega_PN_B + k.mEff * k.r_PcB_B.cross(rDot_PcB_B);
  out.rotEnergy =
      0.5 * omega_PN_B.dot(k.IPntPc_B * omega_PN_B) + 0.5 * k.mEff * rDot_PcB_B.dot(rDot_PcB_B);
  return out;
}

MountReaction prescribedEffectorMountReaction(const PrescribedEffectorTerms& k,
                                              const Vec3& omega_BN_B, const Vec3& omegaDot_BN_B,
                                              const Vec3& rDDot_BN_B, const Vec3& g_B) {
  const Vec3& w = omega_BN_B;
  const Vec3& r = k.r_PcB_B;
  // Inertial acceleration of Pc in B components: transport theorem applied twice.
  const Vec3 a_Pc_B = rDDot_BN_B + omegaDot_BN_B.cross(r) + w.cross(w.cross(r)) +
                      2.0 * w.cross(k.rPrime_PcB_B) + k.rPrimePrime_PcB_B;
  const Vec3 forceOnPlatform_B = k.mEff * (a_Pc_B - g_B);
  // Inertial derivative of omega_PN = omega_BN + omega_PB, in B components.
  const Vec3 omega_PN_B = w + k.omega_PB_B;
  const Vec3 omegaDot_PN_B = omegaDot_BN_B + k.omegaPrime_PB_B + w.cross(k.omega_PB_B);
  const Vec3 torqueOnPlatformPntPc_B =
      k.IPntPc_B * omegaDot_PN_B + omega_PN_B.cross(k.IPntPc_B * omega_PN_B);
  MountReaction out;
  out.mountForce_B = -forceOnPlatform_B;
  out.mountTorque_B = -(torqueOnPlatformPntPc_B + r.cross(forceOnPlatform_B));
  return out;
}

}  // namespace gimbalkit
