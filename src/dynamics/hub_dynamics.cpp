#include "dynamics/hub_dynamics.h"
#include "math/format.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "dynamics/rk4.h"
#include "math/attitude_kernels.h"

namespace gimbalkit {
namespace {

// An inertia must satisfy max|I - I^T| <= kInertiaSymmetryTol * max|I|.
constexpr double kInertiaSymmetryTol = 1e-12;
// Triangle inequality slack, relative to the trace (a thin plate meets it with equality).
constexpr double kInertiaTriangleTol = 1e-12;

// Hub state (21) and, in kSampled, the platform's MRP integrated over the step (3).
using StateVec = Eigen::Matrix<double, 24, 1>;
constexpr int kSigmaPMSlot = 21;

void requirePositiveFinite(const std::string& name, double v, const char* unit) {
  if (!std::isfinite(v) || !(v > 0.0)) {
    throw std::invalid_argument(name + " must be finite and > 0 " + unit + ", got " +
                                formatDouble(v));
  }
}

}  // namespace

void requireInertia(const std::string& name, const Mat3& I) {
  requireFinite(name.c_str(), I);
  const double scale = I.cwiseAbs().maxCoeff();
  const double asym = (I - I.transpose()).cwiseAbs().maxCoeff();
  if (asym > kInertiaSymmetryTol * scale) {
    throw std::invalid_argument(
        name + " must be symmetric, got max|I - I^T| = " + formatDouble(asym) + " kg m^2");
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (I + I.transpose()), Eigen::EigenvaluesOnly);
  const Vec3 l = eig.eigenvalues();  // ascending
  const std::string moments =
      "(" + formatDouble(l(0)) + ", " + formatDouble(l(1)) + ", " + formatDouble(l(2)) + ") kg m^2";
  if (!(l(0) > 0.0)) {
    throw std::invalid_argument(name + " must be positive definite, got principal moments " +
                                moments);
  }
  if (l(2) > l(0) + l(1) + kInertiaTriangleTol * l.sum()) {
    throw std::invalid_argument(name +
                                " is not physically possible: the largest principal "
                                "moment must be at most the sum of the other two, got " +
                                moments);
  }
}

namespace {

void requireFiniteVec(const std::string& name, const Vec3& v) { requireFinite(name.c_str(), v); }

StateVec pack(const HubState& x) {
  StateVec v;
  v.segment<3>(0) = x.r_BN_N;
  v.segment<3>(3) = x.v_BN_N;
  v.segment<3>(6) = x.sigma_BN;
  v.segment<3>(9) = x.omega_BN_B;
  v.segment<3>(12) = x.TotalAccumDV_CN_N;
  v.segment<3>(15) = x.TotalAccumDVBdy;
  v.segment<3>(18) = x.TotalAccumDV_BN_B;
  v.segment<3>(kSigmaPMSlot).setZero();
  return v;
}

HubState unpack(const StateVec& v) {
  HubState x;
  x.r_BN_N = v.segment<3>(0);
  x.v_BN_N = v.segment<3>(3);
  x.sigma_BN = v.segment<3>(6);
  x.omega_BN_B = v.segment<3>(9);
  x.TotalAccumDV_CN_N = v.segment<3>(12);
  x.TotalAccumDVBdy = v.segment<3>(15);
  x.TotalAccumDV_BN_B = v.segment<3>(18);
  return x;
}

void requireFiniteRun(const char* field, const Vec3& v, double t) {
  if (!v.allFinite()) {
    throw std::runtime_error("hub dynamics: non-finite " + std::string(field) +
                             " at t = " + formatDouble(t) + " s");
  }
}

void requireFiniteRun(const HubState& x, double t) {
  requireFiniteRun("r_BN_N", x.r_BN_N, t);
  requireFiniteRun("v_BN_N", x.v_BN_N, t);
  requireFiniteRun("sigma_BN", x.sigma_BN, t);
  requireFiniteRun("omega_BN_B", x.omega_BN_B, t);
  requireFiniteRun("TotalAccumDV_CN_N", x.TotalAccumDV_CN_N, t);
  requireFiniteRun("TotalAccumDVBdy", x.TotalAccumDVBdy, t);
  requireFiniteRun("TotalAccumDV_BN_B", x.TotalAccumDV_BN_B, t);
}

void requireFiniteInputs(const HubInputs& in, double t) {
  if (std::isfinite(in.force_N.sum() + in.force_B.sum() + in.torque_B.sum() + in.thrust) &&
      in.thrust >= 0.0) {
    return;  // the common case in one test; otherwise name the field below
  }
  requireFiniteRun("input force_N", in.force_N, t);
  requireFiniteRun("input force_B", in.force_B, t);
  requireFiniteRun("input torque_B", in.torque_B, t);
  if (!std::isfinite(in.thrust) || in.thrust < 0.0) {
    throw std::runtime_error("hub dynamics: input thrust must be finite and >= 0 N, got " +
                             formatDouble(in.thrust) + " at t = " + formatDouble(t) + " s");
  }
}

// -mu m r / |r|^3 (zero when mu == 0).
Vec3 pointMassGravity(double mu, double m, const Vec3& r) {
  if (mu == 0.0) return Vec3::Zero();
  const double rn = r.norm();
  return (-mu * m / (rn * rn * rn)) * r;
}

}  // namespace

void validateConfig(const HubDynamicsConfig& c) {
  requirePositiveFinite("hub.mHub", c.hub.mHub, "kg");
  requireInertia("hub.IHubPntBc_B", c.hub.IHubPntBc_B);
  requireFiniteVec("hub.r_BcB_B", c.hub.r_BcB_B);
  requirePositiveFinite("prescribed.mass", c.prescribed.mass, "kg");
  requireInertia("prescribed.IPntPc_P", c.prescribed.IPntPc_P);
  requireFiniteVec("prescribed.r_PcP_P", c.prescribed.r_PcP_P);
  requireFiniteVec("prescribed.r_MB_B", c.prescribed.r_MB_B);
  requireFiniteVec("prescribed.sigma_MB", c.prescribed.sigma_MB);
  requireFiniteVec("thruster.thrLoc_P", c.thruster.thrLoc_P);
  (void)normalizedAxis("thruster.thrDir_P", c.thruster.thrDir_P);
  if (!std::isfinite(c.mu) || c.mu < 0.0) {
    throw std::invalid_argument("mu must be finite and >= 0 m^3/s^2 (0 disables gravity), got " +
                                formatDouble(c.mu));
  }
}

void validateState(const HubState& x) {
  requireFiniteVec("r_BN_N", x.r_BN_N);
  requireFiniteVec("v_BN_N", x.v_BN_N);
  requireFiniteVec("sigma_BN", x.sigma_BN);
  requireFiniteVec("omega_BN_B", x.omega_BN_B);
  requireFiniteVec("TotalAccumDV_CN_N", x.TotalAccumDV_CN_N);
  requireFiniteVec("TotalAccumDVBdy", x.TotalAccumDVBdy);
  requireFiniteVec("TotalAccumDV_BN_B", x.TotalAccumDV_BN_B);
}

HubDynamics::HubDynamics(const HubDynamicsConfig& config) : config_(config) {
  validateConfig(config_);
  config_.thruster.thrDir_P = normalizedAxis("thruster.thrDir_P", config_.thruster.thrDir_P);
  dcm_BM_ = mrpToDcm(config_.prescribed.sigma_MB).transpose();
  beta_MB_ = mrpToEp(config_.prescribed.sigma_MB);
  const Mat3 rTilde = tilde(config_.hub.r_BcB_B);
  IHubPntB_B_ = config_.hub.IHubPntBc_B + config_.hub.mHub * rTilde * rTilde.transpose();
  mSc_ = config_.hub.mHub + config_.prescribed.mass;
  invMSc_ = 1.0 / mSc_;
}

PlatformKinematics HubDynamics::platformKinematics(const PrescribedState& p) const {
  PlatformKinematics k;
  platformKinematics(p, k);
  return k;
}

void HubDynamics::platformKinematics(const PrescribedState& p, PlatformKinematics& k) const {
  k.dcm_BP.noalias() = dcm_BM_ * p.dcm_PM.transpose();
  const Vec3 r_PcP_B = k.dcm_BP * config_.prescribed.r_PcP_P;
  k.r_PB_B = config_.prescribed.r_MB_B + dcm_BM_ * p.r_PM_M;
  k.r_PcB_B = k.r_PB_B + r_PcP_B;
  // omega_MB = 0, so omega_PB = omega_PM; its B-frame and P-frame derivatives coincide.
  k.omega_PB_B = k.dcm_BP * p.omega_PM_P;
  k.omegaPrime_PB_B = k.dcm_BP * p.omegaPrime_PM_P;
  const Vec3 wxr = k.omega_PB_B.cross(r_PcP_B);
  k.rPrime_PcB_B = dcm_BM_ * p.rPrime_PM_M + wxr;
  k.rPrimePrime_PcB_B =
      dcm_BM_ * p.rPrimePrime_PM_M + k.omegaPrime_PB_B.cross(r_PcP_B) + k.omega_PB_B.cross(wxr);
  // [BP] IPntPc_P [PB], symmetric by construction (upper triangle, mirrored).
  const Mat3 T = k.dcm_BP * config_.prescribed.IPntPc_P;
  Mat3& IP = k.IPntPc_B;
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) IP(i, j) = IP(j, i) = T.row(i).dot(k.dcm_BP.row(j));
  }

  const double mP = config_.prescribed.mass;
  const Vec3& r = k.r_PcB_B;
  const Vec3& rP = k.rPrime_PcB_B;
  const Vec3& wP = k.omega_PB_B;
  k.r_CB_B = (config_.hub.mHub * config_.hub.r_BcB_B + mP * r) * invMSc_;
  k.rPrime_CB_B = (mP * invMSc_) * rP;
  const Vec3& c = k.r_CB_B;
  // [I_sc,B] = [I_hub,B] + [I_P,Pc] - m_P [r~][r~] and [I_sc,C] = [I_sc,B] + m_sc [c~][c~], with
  // [v~][v~] = v v^T - v^2 I.
  // [I'_sc,B] = [wP~][I_P] - [I_P][wP~] - m_P ([r'~][r~] + [r~][r'~]); with [I_P] symmetric the
  // first two terms are A + A^T for A = [wP~][I_P], and [a~][b~] = b a^T - (a . b) I.
  Mat3 A;
  for (int j = 0; j < 3; ++j) A.col(j) = wP.cross(IP.col(j));
  Mat3 IScC;
  const double rr = mP * r.squaredNorm(), cc = mSc_ * c.squaredNorm(), rrP = 2.0 * mP * r.dot(rP);
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      const double diag = i == j ? 1.0 : 0.0;
      const double iscB = IHubPntB_B_(i, j) + IP(i, j) - mP * r(i) * r(j) + diag * rr;
      k.IScPntB_B(i, j) = k.IScPntB_B(j, i) = iscB;
      IScC(i, j) = IScC(j, i) = iscB + mSc_ * c(i) * c(j) - diag * cc;
      k.IScPntBPrime_B(i, j) = k.IScPntBPrime_B(j, i) =
          A(i, j) + A(j, i) - mP * (r(i) * rP(j) + rP(i) * r(j)) + diag * rrP;
    }
  }
  // Inverse of the symmetric positive definite [I_sc,C] by cofactors.
  const Mat3& S = IScC;
  const double c00 = S(1, 1) * S(2, 2) - S(1, 2) * S(1, 2);
  const double c01 = S(0, 2) * S(1, 2) - S(0, 1) * S(2, 2);
  const double c02 = S(0, 1) * S(1, 2) - S(0, 2) * S(1, 1);
  const double c11 = S(0, 0) * S(2, 2) - S(0, 2) * S(0, 2);
  const double c12 = S(0, 1) * S(0, 2) - S(0, 0) * S(1, 2);
  const double c22 = S(0, 0) * S(1, 1) - S(0, 1) * S(0, 1);
  const double invDet = 1.0 / (S(0, 0) * c00 + S(0, 1) * c01 + S(0, 2) * c02);
  k.IScPntCInv_B << c00, c01, c02, c01, c11, c12, c02, c12, c22;
  k.IScPntCInv_B *= invDet;
  const Vec3 IPwP = IP * wP;
  k.hRel_B = IPwP + mP * r.cross(rP);
  k.eq27Platform = -mP * k.rPrimePrime_PcB_B;
  k.eq28Platform = -mP * r.cross(k.rPrimePrime_PcB_B) - wP.cross(IPwP) - IP * k.omegaPrime_PB_B;
}

HubAccelerations HubDynamics::accelerations(const HubState& x, const PrescribedState& p,
                                            const HubInputs& in) const {
  requireValidState(p, "prescribed state", 0.0);
  return accelerations(x, platformKinematics(p), in, mrpToDcm(x.sigma_BN).transpose());
}

HubAccelerations HubDynamics::accelerations(const HubState& x, const PlatformKinematics& k,
                                            const HubInputs& in, const Mat3& dcm_NB) const {
  return accelerations(x.r_BN_N, x.omega_BN_B, k, in, dcm_NB);
}

HubAccelerations HubDynamics::accelerations(const Vec3& r_BN_N, const Vec3& w,
                                            const PlatformKinematics& k, const HubInputs& in,
                                            const Mat3& dcm_NB) const {
  const double mP = config_.prescribed.mass;
  const double mHub = config_.hub.mHub;
  const Vec3& r = k.r_PcB_B;
  const Vec3& c = k.r_CB_B;

  // Forces and torques about B.
  HubAccelerations a;
  Vec3 F = dcm_NB.transpose() * in.force_N + in.force_B;
  Vec3 L = in.torque_B;
  if (in.thrust != 0.0) {
    const Vec3 Fthr = in.thrust * (k.dcm_BP * config_.thruster.thrDir_P);
    const Vec3 rThr = k.r_PB_B + k.dcm_BP * config_.thruster.thrLoc_P;
    F += Fthr;
    L += rThr.cross(Fthr);
  }
  a.forceNonConservative_B = F;
  if (config_.mu != 0.0) {
    const Mat3 dcm_BN = dcm_NB.transpose();
    const Vec3 gHub =
        dcm_BN * pointMassGravity(config_.mu, mHub, r_BN_N + dcm_NB * config_.hub.r_BcB_B);
    const Vec3 gP = dcm_BN * pointMassGravity(config_.mu, mP, r_BN_N + dcm_NB * r);
    a.forceGravity_B = gHub + gP;
    F += a.forceGravity_B;
    L += config_.hub.r_BcB_B.cross(gHub) + r.cross(gP);
  }

  // Eq. 27: m_sc rDDot - m_sc [c~] omegaDot = R27.
  const Vec3 R27 =
      F + k.eq27Platform - 2.0 * mSc_ * w.cross(k.rPrime_CB_B) - mSc_ * w.cross(w.cross(c));
  // Eq. 28: m_sc [c~] rDDot + [I_sc,B] omegaDot = R28, where the terms that are products with
  // omega are [I'_sc,B] omega, omega x ([I_sc,B] omega) and omega x hRel.
  const Vec3 R28 = L + k.eq28Platform - k.IScPntBPrime_B * w - w.cross(k.IScPntB_B * w + k.hRel_B);
  // Eliminate rDDot: ([I_sc,B] + m_sc [c~][c~]) omegaDot = R28 - [c~] R27.
  a.omegaDot_BN_B = k.IScPntCInv_B * (R28 - c.cross(R27));
  a.rDDot_BN_B = R27 * invMSc_ + c.cross(a.omegaDot_BN_B);
  return a;
}

void HubDynamics::velocityJump(const PlatformKinematics& before, const PlatformKinematics& after,
                               Vec3& dv_BN_B, Vec3& dOmega_BN_B) const {
  const double mP = config_.prescribed.mass;
  const Vec3 dRPrime = after.rPrime_PcB_B - before.rPrime_PcB_B;
  const Vec3 dOmegaPB = after.omega_PB_B - before.omega_PB_B;
  // The attitude and positions are continuous: the mass properties of either side serve.
  const Vec3 R27 = -mP * dRPrime;
  const Vec3 R28 = -mP * after.r_PcB_B.cross(dRPrime) - after.IPntPc_B * dOmegaPB;
  dOmega_BN_B = after.IScPntCInv_B * (R28 - after.r_CB_B.cross(R27));
  dv_BN_B = R27 * invMSc_ + after.r_CB_B.cross(dOmega_BN_B);
}

HubOutputs HubDynamics::outputs(const HubState& x, const PrescribedState& p,
                                const HubInputs& in) const {
  requireValidState(p, "prescribed state", 0.0);
  return outputs(x, p, platformKinematics(p), in);
}

HubOutputs HubDynamics::outputs(const HubState& x, const PrescribedState& p,
                                const PlatformKinematics& k, const HubInputs& in) const {
  const Mat3 dcm_BN = kernels::mrpToDcm(x.sigma_BN);
  const Mat3 dcm_NB = dcm_BN.transpose();
  HubOutputs o;
  o.accel = accelerations(x, k, in, dcm_NB);
  const double mP = config_.prescribed.mass;
  const double mHub = config_.hub.mHub;
  const Vec3& w = x.omega_BN_B;
  const Vec3& rBc = config_.hub.r_BcB_B;
  const Vec3& r = k.r_PcB_B;
  const Vec3& rP = k.rPrime_PcB_B;
  const Vec3& c = k.r_CB_B;
  const Vec3& cPrime = k.rPrime_CB_B;

  // Centre of mass and linear momentum.
  const Vec3 v_BN_B = dcm_BN * x.v_BN_N;
  const Vec3 v_CN_B = v_BN_B + cPrime + w.cross(c);
  o.r_CN_N = x.r_BN_N + dcm_NB * c;
  o.v_CN_N = dcm_NB * v_CN_B;
  o.P_N = mSc_ * o.v_CN_N;

  // Motion relative to C: positions rho and inertial velocities rhoDot of each centre of mass.
  const Vec3 omega_PN_B = w + k.omega_PB_B;
  const Vec3 rhoHub = rBc - c, rhoP = r - c;
  const Vec3 rhoDotHub = w.cross(rhoHub) - cPrime;
  const Vec3 rhoDotP = rP + w.cross(rhoP) - cPrime;
  const Vec3 IHubW = config_.hub.IHubPntBc_B * w, IPW = k.IPntPc_B * omega_PN_B;
  const Vec3 H_C_B = IHubW + IPW + mHub * rhoHub.cross(rhoDotHub) + mP * rhoP.cross(rhoDotP);
  o.H_C_N = dcm_NB * H_C_B;
  o.H_N = o.H_C_N + o.r_CN_N.cross(o.P_N);
  o.rotKineticEnergy = 0.5 * (w.dot(IHubW) + omega_PN_B.dot(IPW) + mHub * rhoDotHub.squaredNorm() +
                              mP * rhoDotP.squaredNorm());
  o.orbKineticEnergy = 0.5 * mSc_ * v_CN_B.squaredNorm();

  // Platform attitude and rate.
  // beta_PN = beta_PM (x) beta_MB (x) beta_BN (p.sigma_PM and p.dcm_PM are the same attitude).
  o.sigma_PN = kernels::epToMrp(kernels::epCompose(
      kernels::mrpToEp(p.sigma_PM), kernels::epCompose(beta_MB_, kernels::mrpToEp(x.sigma_BN))));
  o.omega_PN_P = k.dcm_BP.transpose() * omega_PN_B;

  // Thruster (o's thrust fields stay zero without thrust).
  Vec3 rThr = Vec3::Zero();
  if (in.thrust != 0.0) {
    rThr = k.r_PB_B + k.dcm_BP * config_.thruster.thrLoc_P;
    o.thrustForce_B = in.thrust * (k.dcm_BP * config_.thruster.thrDir_P);
    o.thrustTorque_B = rThr.cross(o.thrustForce_B);
  }

  // Mount reaction from the platform's Newton-Euler equations.
  const Vec3& wDot = o.accel.omegaDot_BN_B;
  const Vec3 aPc = o.accel.rDDot_BN_B + k.rPrimePrime_PcB_B + 2.0 * w.cross(rP) + wDot.cross(r) +
                   w.cross(w.cross(r));
  const Vec3 gP = config_.mu == 0.0
                      ? Vec3::Zero()
                      : Vec3(dcm_BN * pointMassGravity(config_.mu, mP, x.r_BN_N + dcm_NB * r));
  const Vec3 forceMountOnP = mP * aPc - o.thrustForce_B - gP;
  const Vec3 omegaDot_PN_B = wDot + k.omegaPrime_PB_B + w.cross(k.omega_PB_B);
  const Vec3 torqueMountOnPAboutPc =
      k.IPntPc_B * omegaDot_PN_B + omega_PN_B.cross(IPW) - (rThr - r).cross(o.thrustForce_B);
  o.mountForce_B = -forceMountOnP;
  o.mountTorque_B = -(torqueMountOnPAboutPc + r.cross(forceMountOnP));
  // About P (the pivot), on the platform, in P components: what the joint's actuators supply.
  o.mountTorquePntP_P =
      k.dcm_BP.transpose() * (torqueMountOnPAboutPc + (r - k.r_PB_B).cross(forceMountOnP));
  o.jointPower = o.mountTorquePntP_P.dot(p.omega_PM_P);
  o.jointTorque1 = p.jointAxis1_P.dot(o.mountTorquePntP_P);
  o.jointTorque2 = p.jointAxis2_P.dot(o.mountTorquePntP_P);
  o.jointTorquePower = o.jointTorque1 * p.jointRate1 + o.jointTorque2 * p.jointRate2;

  o.nonConservativeAccelpntB_B = o.accel.rDDot_BN_B - o.accel.forceGravity_B / mSc_;
  // No NaN leaves: e.g. gravity evaluated at a centre of mass sitting at the central body. One
  // sum tests them all; a non-finite (or overflowing) sum names the field.
  const std::pair<const char*, const Vec3*> vectors[] = {
      {"r_CN_N", &o.r_CN_N},
      {"v_CN_N", &o.v_CN_N},
      {"P_N", &o.P_N},
      {"H_N", &o.H_N},
      {"H_C_N", &o.H_C_N},
      {"sigma_PN", &o.sigma_PN},
      {"omega_PN_P", &o.omega_PN_P},
      {"mountForce_B", &o.mountForce_B},
      {"mountTorque_B", &o.mountTorque_B},
      {"mountTorquePntP_P", &o.mountTorquePntP_P},
      {"omegaDot_BN_B", &o.accel.omegaDot_BN_B}};
  Vec3 sum =
      Vec3::Constant(o.rotKineticEnergy + o.orbKineticEnergy + o.jointPower + o.jointTorquePower);
  for (const auto& entry : vectors) sum += *entry.second;
  if (!sum.allFinite()) {
    for (const auto& [name, v] : vectors) {
      if (!v->allFinite()) {
        throw std::runtime_error(std::string("hub dynamics output ") + name + " is not finite");
      }
    }
    if (!std::isfinite(o.rotKineticEnergy) || !std::isfinite(o.orbKineticEnergy)) {
      throw std::runtime_error("hub dynamics output kinetic energy is not finite");
    }
  }
  return o;
}

HubState hubStep(const HubDynamics& model, const HubState& x0, double t0, double t1,
                 const PrescribedMotionSource& source, const HubInputs& inputs,
                 const IntegrationOptions& options, IntegrationStats& stats,
                 const HubAccelerations* firstStage, StageMotion* lastStage) {
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 > t0)) {
    throw std::invalid_argument("hubStep needs finite t0 < t1, got t0 = " + formatDouble(t0) +
                                " s, t1 = " + formatDouble(t1) + " s");
  }
  requireFiniteInputs(inputs, t0);
  const double invMSc = 1.0 / model.systemMass();

  // Sub-interval ends: t0, the breakpoints strictly inside (t0, t1), t1.
  thread_local std::vector<double> knots;  // reused: no allocation per step
  knots.clear();
  knots.push_back(t0);
  const bool exact = options.mode == CouplingMode::kExact;
  if (exact && options.splitAtBreakpoints) {
    source.breakpoints(t0, t1, knots);
    for (std::size_t i = 1; i < knots.size(); ++i) {
      if (!std::isfinite(knots[i])) {
        throw std::runtime_error("hub dynamics: non-finite breakpoint in the step from t = " +
                                 formatDouble(t0) + " s to " + formatDouble(t1) + " s");
      }
    }
    if (knots.size() > 1) {
      std::sort(knots.begin() + 1, knots.end());
      knots.erase(std::remove_if(knots.begin() + 1, knots.end(),
                                 [&](double b) { return !(b > t0 && b < t1); }),
                  knots.end());
      knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
    }
  }
  knots.push_back(t1);

  PrescribedState held{};
  if (!exact) {
    held = source.at(t0, Limit::kRight);
    requireFiniteState(held, "prescribed state", t0);
  }

  StateVec v = pack(x0);
  if (!exact) v.segment<3>(kSigmaPMSlot) = held.sigma_PM;
  // The platform's motion and kinematics depend on the stage time only (kExact): stages at the
  // same time and side (RK4's two midpoint stages) share one evaluation. The stages at c = 1 are
  // evaluated into `end`, which is the caller's lastStage when given (no copy afterwards).
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  StageMotion inner;
  std::optional<StageMotion> ownEnd;  // only without the caller's lastStage
  StageMotion& end = exact && lastStage != nullptr ? *lastStage : ownEnd.emplace();
  inner.t = end.t = kNone;
  inner.p = held;  // kSampled: the sample at t0
  for (std::size_t s = 0; s + 1 < knots.size(); ++s) {
    const double ta = knots[s], tb = knots[s + 1], h = tb - ta;
    auto f = [&](int i, const StateVec& xi) -> StateVec {
      const double c = kRk4Tableau.c[static_cast<std::size_t>(i)];
      const double t = c == 0.0 ? ta : (c == 1.0 ? tb : ta + c * h);
      const Limit side = c == 1.0 ? Limit::kLeft : Limit::kRight;
      // The first stage of the step may be the caller's accelerations at (x0, t0); inner.p then
      // holds the sample at t0 (needed in kSampled only, for sigma_PM's rate).
      const bool reuse = firstStage != nullptr && s == 0 && i == 0;
      StageMotion& m = exact && c == 1.0 ? end : inner;
      if (!reuse && exact && !(t == m.t && side == m.side)) {
        m.p = source.at(t, side);
        requireFiniteState(m.p, "prescribed state", t);
        model.platformKinematics(m.p, m.k);
        m.t = t;
        m.side = side;
      } else if (!reuse && !exact) {  // first-order hold of the rates, attitude integrated
        const double tau = t - t0;
        PrescribedState& p = m.p;
        p.sigma_PM = xi.segment<3>(kSigmaPMSlot);
        p.dcm_PM = kernels::mrpToDcm(p.sigma_PM);
        p.omega_PM_P = held.omega_PM_P + tau * held.omegaPrime_PM_P;
        p.r_PM_M = held.r_PM_M + tau * held.rPrime_PM_M + (0.5 * tau * tau) * held.rPrimePrime_PM_M;
        p.rPrime_PM_M = held.rPrime_PM_M + tau * held.rPrimePrime_PM_M;
        model.platformKinematics(p, m.k);
      }
      const PrescribedState& p = m.p;
      const PlatformKinematics& k = m.k;
      const Vec3 r_BN_N = xi.segment<3>(0), sigma_BN = xi.segment<3>(6),
                 omega_BN_B = xi.segment<3>(9);
      const Mat3 dcm_NB = kernels::mrpToDcm(sigma_BN).transpose();
      const HubAccelerations a =
          reuse ? *firstStage : model.accelerations(r_BN_N, omega_BN_B, k, inputs, dcm_NB);
      const Vec3 aNc_B = a.forceNonConservative_B * invMSc;
      StateVec d;  // by segments: Eigen's comma initializer is slow here
      d.segment<3>(0) = xi.segment<3>(3);
      d.segment<3>(3) = dcm_NB * a.rDDot_BN_B;
      d.segment<3>(6) = kernels::mrpRate(sigma_BN, omega_BN_B);
      d.segment<3>(9) = a.omegaDot_BN_B;
      d.segment<3>(12) = dcm_NB * aNc_B;
      d.segment<3>(15) = aNc_B;
      d.segment<3>(18) = a.rDDot_BN_B - a.forceGravity_B * invMSc;
      d.segment<3>(kSigmaPMSlot) =
          exact ? Vec3::Zero() : kernels::mrpRate(p.sigma_PM, p.omega_PM_P);
      // One sum tests every entry; when it is not finite, name the cause: overflow inside the
      // step, or the accelerations (a finite derivative whose sum overflows passes).
      if (!std::isfinite(d.sum()) && !d.allFinite()) {
        if (!exact) requireFiniteRun("integrated sigma_PM", p.sigma_PM, t);
        requireFiniteRun(unpack(xi), t);
        if (!a.forceGravity_B.allFinite()) {
          throw std::runtime_error(
              "hub dynamics: non-finite gravity force at t = " + formatDouble(t) +
              " s (r_BN_N = " + formatDouble(r_BN_N(0)) + ", " + formatDouble(r_BN_N(1)) + ", " +
              formatDouble(r_BN_N(2)) + " m)");
        }
        requireFiniteRun("rDDot_BN_B", a.rDDot_BN_B, t);
        requireFiniteRun("omegaDot_BN_B", a.omegaDot_BN_B, t);
        throw std::runtime_error(
            "hub dynamics: non-finite state derivative at t = " + formatDouble(t) + " s");
      }
      return d;
    };
    v = explicitRkStep(kRk4Tableau, f, v, h);
    ++stats.rkSteps;
    if (!v.allFinite()) requireFiniteRun(unpack(v), tb);
    if (exact && s + 2 < knots.size()) {
      // An interior breakpoint: the next sub-interval's first stage is (tb, kRight). Evaluate it
      // now (the stage reuses it) and apply the impulse if the velocity jumps there.
      inner.p = source.at(tb, Limit::kRight);
      requireFiniteState(inner.p, "prescribed state", tb);
      model.platformKinematics(inner.p, inner.k);
      inner.t = tb;
      inner.side = Limit::kRight;
      if (end.t == tb &&
          (inner.k.omega_PB_B != end.k.omega_PB_B || inner.k.rPrime_PcB_B != end.k.rPrime_PcB_B)) {
        Vec3 dv_B, dw_B;
        model.velocityJump(end.k, inner.k, dv_B, dw_B);
        const Mat3 dcm_NB = kernels::mrpToDcm(Vec3(v.segment<3>(6))).transpose();
        v.segment<3>(3) += dcm_NB * dv_B;
        v.segment<3>(9) += dw_B;
        v.segment<3>(18) += dv_B;  // the B point's non-conservative Delta-V
        ++stats.velocityJumps;
      }
    }
    const Vec3 sigma = v.segment<3>(6);
    if (sigma.norm() > 1.0) {  // mrpSwitch's test
      ++stats.mrpSwitchCount;
      v.segment<3>(6) = mrpShadow(sigma);
    }
  }
  return unpack(v);
}

HubPropagator::HubPropagator(const HubDynamicsConfig& config, const HubState& initial, double t0)
    : model_(config), state_(initial), time_(t0) {
  validateState(initial);
  if (!std::isfinite(t0)) {
    throw std::invalid_argument("HubPropagator t0 must be finite, got " + formatDouble(t0));
  }
}

void HubPropagator::step(double h, const PrescribedMotionSource& source, const HubInputs& inputs,
                         const IntegrationOptions& options) {
  if (!std::isfinite(h) || !(h > 0.0)) {
    throw std::invalid_argument("step h must be finite and > 0 s, got " + formatDouble(h));
  }
  state_ = hubStep(model_, state_, time_, time_ + h, source, inputs, options, stats_);
  time_ += h;
}

void HubPropagator::propagate(double tEnd, double h, const PrescribedMotionSource& source,
                              const HubInputs& inputs, const IntegrationOptions& options) {
  if (!std::isfinite(h) || !(h > 0.0)) {
    throw std::invalid_argument("step h must be finite and > 0 s, got " + formatDouble(h));
  }
  if (!std::isfinite(tEnd) || !(tEnd > time_)) {
    throw std::invalid_argument("tEnd must be finite and after the current time " +
                                formatDouble(time_) + " s, got " + formatDouble(tEnd) + " s");
  }
  const double start = time_;
  // Steps of h; a remainder below 1e-9 h is absorbed into the last step. A count that a
  // long long cannot hold (the cast would be undefined), or a step that does not advance the
  // time at t, is refused.
  const double steps = std::ceil((tEnd - start) / h - 1e-9);
  constexpr double kMaxSteps = 9223372036854775807.0;  // 2^63 as a double
  if (!(steps < kMaxSteps) || !(start + h > start)) {
    throw std::invalid_argument(
        "propagate: tEnd = " + formatDouble(tEnd) + " s from t = " + formatDouble(start) +
        " s in steps of h = " + formatDouble(h) + " s " +
        (start + h > start ? "would take " + formatDouble(steps) + " steps, at least 2^63"
                           : "cannot advance: h is below the time resolution at t") +
        "; choose a closer tEnd or a longer h");
  }
  const auto n = static_cast<long long>(steps);
  for (long long i = 1; i <= n; ++i) {
    const double t = i == n ? tEnd : start + static_cast<double>(i) * h;
    state_ = hubStep(model_, state_, time_, t, source, inputs, options, stats_);
    time_ = t;
  }
}

HubOutputs HubPropagator::outputs(const PrescribedMotionSource& source,
                                  const HubInputs& inputs) const {
  const PrescribedState p = source.at(time_, Limit::kRight);
  requireFiniteState(p, "prescribed state", time_);
  return model_.outputs(state_, p, model_.platformKinematics(p), inputs);
}

}  // namespace gimbalkit
