#include "dynamics/hub_dynamics.h"
#include "math/format.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "dynamics/hub_detail.h"
#include "math/attitude_kernels.h"

namespace gimbalkit {
namespace {

// An inertia must satisfy max|I - I^T| <= kInertiaSymmetryTol * max|I|.
constexpr double kInertiaSymmetryTol = 1e-12;
// Triangle inequality slack, relative to the trace (a thin plate meets it with equality).
constexpr double kInertiaTriangleTol = 1e-12;
// Largest over smallest principal moment: beyond it the system inertia solved at every stage
// loses more than 8 of its 16 digits (a long thin rod is about 1e4).
constexpr double kMaxInertiaCondition = 1e8;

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
  if (l(2) > kMaxInertiaCondition * l(0)) {
    throw std::invalid_argument(name + " is near-singular: its condition number (largest over "
                                "smallest principal moment) is " + formatDouble(l(2) / l(0)) +
                                ", above " + formatDouble(kMaxInertiaCondition) +
                                "; principal moments " + moments);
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

void requireBody(const std::string& name, const PrescribedBodyConfig& b) {
  requirePositiveFinite(name + ".mass", b.mass, "kg");
  requireInertia(name + ".IPntPc_P", b.IPntPc_P);
  requireFiniteVec(name + ".r_PcP_P", b.r_PcP_P);
  requireFiniteVec(name + ".r_MB_B", b.r_MB_B);
  requireFiniteVec(name + ".sigma_MB", b.sigma_MB);
}

}  // namespace

void validateConfig(const HubDynamicsConfig& c) {
  requirePositiveFinite("hub.mHub", c.hub.mHub, "kg");
  requireInertia("hub.IHubPntBc_B", c.hub.IHubPntBc_B);
  requireFiniteVec("hub.r_BcB_B", c.hub.r_BcB_B);
  const int n = static_cast<int>(c.bodies.size());
  for (int i = 0; i < n; ++i) {
    const std::string name = "bodies[" + std::to_string(i) + "]";
    const PrescribedBodyConfig& b = c.bodies[static_cast<std::size_t>(i)];
    requireBody(name, b);
    if (b.parent != kHub && !(b.parent >= 0 && b.parent < i)) {
      throw std::invalid_argument(name + ".parent must be kHub (-1)" +
                                  (i > 0
                                       ? " or an earlier body (0 to " + std::to_string(i - 1) + ")"
                                       : std::string(" (the first body hangs on the hub)")) +
                                  ", got " + std::to_string(b.parent));
    }
  }
  for (std::size_t j = 0; j < c.thrusters.size(); ++j) {
    const std::string name = "thrusters[" + std::to_string(j) + "]";
    const ThrusterConfig& t = c.thrusters[j];
    if (t.body != kHub && !(t.body >= 0 && t.body < n)) {
      throw std::invalid_argument(name + ".body must be kHub (-1) or a body index (0 to " +
                                  std::to_string(n - 1) + "), got " + std::to_string(t.body));
    }
    requireFiniteVec(name + ".thrLoc_P", t.thrLoc_P);
    (void)normalizedAxis((name + ".thrDir_P").c_str(), t.thrDir_P);
  }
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
  if (!std::isfinite(x.thrustWork) || !std::isfinite(x.externalWork) ||
      !std::isfinite(x.relativeLoadWork)) {
    throw std::invalid_argument(
        "thrustWork, externalWork and relativeLoadWork must be finite, "
        "got " +
        formatDouble(x.thrustWork) + ", " + formatDouble(x.externalWork) + ", " +
        formatDouble(x.relativeLoadWork));
  }
  for (std::size_t i = 0; i < x.actuatorWork.size(); ++i) {
    if (!std::isfinite(x.actuatorWork[i])) {
      throw std::invalid_argument("actuatorWork[" + std::to_string(i) + "] must be finite, got " +
                                  formatDouble(x.actuatorWork[i]));
    }
  }
}

HubDynamics::HubDynamics(const HubDynamicsConfig& config) : config_(config) {
  validateConfig(config_);
  for (ThrusterConfig& t : config_.thrusters) t.thrDir_P = t.thrDir_P.normalized();
  const std::size_t n = config_.bodies.size();
  bodies_.resize(n);
  mSc_ = config_.hub.mHub;
  for (std::size_t i = 0; i < n; ++i) {
    BodyModel& b = bodies_[i];
    b.config = config_.bodies[i];
    b.dcm_FM = mrpToDcm(b.config.sigma_MB).transpose();
    b.beta_MF = mrpToEp(b.config.sigma_MB);
    mSc_ += b.config.mass;
  }
  std::vector<bool> parents(n, false);
  for (const BodyModel& b : bodies_) {
    if (b.config.parent != kHub) parents[static_cast<std::size_t>(b.config.parent)] = true;
  }
  for (std::size_t i = 0; i < n; ++i) {
    BodyModel& b = bodies_[i];
    b.leafOnHub = b.config.parent == kHub && !parents[i];
    const Mat3& I = b.config.IPntPc_P;
    b.diagonalInertia = I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 2) == 0.0;
  }
  for (std::size_t j = 0; j < config_.thrusters.size(); ++j) {
    const ThrusterConfig& t = config_.thrusters[j];
    thrusters_.push_back({t.body, t.thrLoc_P, t.thrDir_P, static_cast<int>(j)});
  }
  anyThruster_ = !config_.thrusters.empty();
  static std::atomic<uint64_t> models{0};
  id_ = ++models;
  const Mat3 rTilde = tilde(config_.hub.r_BcB_B);
  IHubPntB_B_ = config_.hub.IHubPntBc_B + config_.hub.mHub * rTilde * rTilde.transpose();
  invMSc_ = 1.0 / mSc_;
}

TreeKinematics HubDynamics::kinematics(const PrescribedState& p) const {
  if (bodies_.size() != 1) {
    throw std::invalid_argument(
        "kinematics of one prescribed state needs a model of one body, "
        "but the model has " +
        std::to_string(bodies_.size()) + " bodies: give one state per body");
  }
  TreeKinematics k;
  kinematics(&p, k);
  return k;
}

TreeKinematics HubDynamics::kinematics(const std::vector<PrescribedState>& p) const {
  if (p.size() != bodies_.size()) {
    throw std::invalid_argument("kinematics needs one prescribed state per body (" +
                                std::to_string(bodies_.size()) + "), got " +
                                std::to_string(p.size()));
  }
  TreeKinematics k;
  kinematics(p.data(), k);
  return k;
}

// Flattened (GCC, Clang): the 3x3 products inside are otherwise called out of line.
namespace {

// The bits of v's entries or'ed: zero exactly when every entry is +0.
uint64_t bitsOf(const Vec3& v) {
  uint64_t b[3];
  std::memcpy(b, v.data(), sizeof b);
  return b[0] | b[1] | b[2];
}

// Every rate of p is bitwise +0 (omega first: a moving body fails at its first entries).
bool restsExactly(const PrescribedState& p) {
  return bitsOf(p.omega_PM_P) == 0 && bitsOf(p.omegaPrime_PM_P) == 0 &&
         bitsOf(p.rPrime_PM_M) == 0 && bitsOf(p.rPrimePrime_PM_M) == 0;
}

// Whether b's kinematics, written by the same model's latest call, still hold for p: at rest,
// the same pose bit for bit, and its parent (the hub, or a body reused in this call) unchanged.
bool reusable(const BodyKinematics& b, const PrescribedState& p, const BodyKinematics* parent) {
  return b.rest.valid && (parent == nullptr || parent->rest.hit) && restsExactly(p) &&
         std::memcmp(b.rest.dcm_PM.data(), p.dcm_PM.data(), sizeof(double) * 9) == 0 &&
         std::memcmp(b.rest.r_PM_M.data(), p.r_PM_M.data(), sizeof(double) * 3) == 0;
}

// Body b's kinematics relative to B from its state p and its parent q (nullptr: the hub);
// r_PcP_B = [BP] r_PcP_P.
void bodyPose(const BodyModel& model, const PrescribedState& p, const BodyKinematics* q,
              BodyKinematics& b, Vec3& r_PcP_B) {
  const PrescribedBodyConfig& cfg = model.config;
  if (q == nullptr) {
    b.dcm_BM = model.dcm_FM;
    b.dcm_BP.noalias() = model.dcm_FM * p.dcm_PM.transpose();
    r_PcP_B.noalias() = b.dcm_BP * cfg.r_PcP_P;
    b.r_PB_B = cfg.r_MB_B + model.dcm_FM * p.r_PM_M;
    // omega_MB = 0, so omega_PB = omega_PM; its B-frame and P-frame derivatives coincide.
    b.omega_PM_B.noalias() = b.dcm_BP * p.omega_PM_P;
    b.omega_PB_B = b.omega_PM_B;
    b.omegaPrime_PB_B.noalias() = b.dcm_BP * p.omegaPrime_PM_P;
    b.rPrime_PM_B.noalias() = model.dcm_FM * p.rPrime_PM_M;
    b.rPrime_PB_B = b.rPrime_PM_B;
    b.rPrimePrime_PB_B.noalias() = model.dcm_FM * p.rPrimePrime_PM_M;
  } else {
    // Composition with the parent Q (transport theorem; M is fixed in Q): with
    // d = r_PB - r_QB = [BQ] r_MQ_Q + [BM] r_PM_M and w = omega_QB,
    // omega_PB = w + omega_PM, omega'_PB = w' + [BP] omega'_PM_P + w x omega_PM,
    // r'_PB = r'_QB + w x d + [BM] r'_PM_M, r''_PB = r''_QB + w' x d + w x (w x d) +
    // 2 w x [BM] r'_PM_M + [BM] r''_PM_M.
    b.dcm_BM.noalias() = q->dcm_BP * model.dcm_FM;
    b.dcm_BP.noalias() = b.dcm_BM * p.dcm_PM.transpose();
    r_PcP_B.noalias() = b.dcm_BP * cfg.r_PcP_P;
    const Vec3 d = q->dcm_BP * cfg.r_MB_B + b.dcm_BM * p.r_PM_M;
    b.r_PB_B = q->r_PB_B + d;
    const Vec3& w = q->omega_PB_B;
    b.omega_PM_B.noalias() = b.dcm_BP * p.omega_PM_P;
    b.omega_PB_B = w + b.omega_PM_B;
    b.omegaPrime_PB_B = q->omegaPrime_PB_B + b.dcm_BP * p.omegaPrime_PM_P + w.cross(b.omega_PM_B);
    b.rPrime_PM_B.noalias() = b.dcm_BM * p.rPrime_PM_M;
    const Vec3 wxd = w.cross(d);
    b.rPrime_PB_B = q->rPrime_PB_B + wxd + b.rPrime_PM_B;
    b.rPrimePrime_PB_B = q->rPrimePrime_PB_B + q->omegaPrime_PB_B.cross(d) +
                         w.cross(wxd + 2.0 * b.rPrime_PM_B) + b.dcm_BM * p.rPrimePrime_PM_M;
  }
  b.r_PcB_B = b.r_PB_B + r_PcP_B;
  const Vec3 wxr = b.omega_PB_B.cross(r_PcP_B);
  b.rPrime_PcB_B = b.rPrime_PB_B + wxr;
  b.rPrimePrime_PcB_B =
      b.rPrimePrime_PB_B + b.omegaPrime_PB_B.cross(r_PcP_B) + b.omega_PB_B.cross(wxr);
}

// Body b's inertia terms: IPntPc_B = [BP] IPntPc_P [PB], A = [omega_PB~] IPntPc_B and
// IPwP = IPntPc_B omega_PB_B, and a leaf on the hub's joint-power factors (BodyKinematics::leaf;
// `many`: the tree has more than one body).
void bodyInertia(const BodyModel& model, bool many, BodyKinematics& b, Mat3& A, Vec3& IPwP) {
  // Symmetric by construction (upper triangle, mirrored). A diagonal IPntPc_P scales columns.
  const Mat3 T = model.diagonalInertia
                     ? Mat3(b.dcm_BP * model.config.IPntPc_P.diagonal().asDiagonal())
                     : Mat3(b.dcm_BP * model.config.IPntPc_P);
  Mat3& IP = b.IPntPc_B;
  for (int r0 = 0; r0 < 3; ++r0) {
    for (int c0 = r0; c0 < 3; ++c0) IP(r0, c0) = IP(c0, r0) = T.row(r0).dot(b.dcm_BP.row(c0));
  }
  const Vec3& wP = b.omega_PB_B;
  for (int j = 0; j < 3; ++j) A.col(j) = wP.cross(IP.col(j));
  IPwP = IP * wP;
  if (!model.leafOnHub) return;
  // wP is the joint's rate and rP the joint's velocity of Pc.
  const double mP = model.config.mass;
  const Vec3& r = b.r_PcB_B;
  BodyKinematics::LeafPower& lp = b.leaf;
  lp.mu = mP * b.rPrime_PcB_B;
  lp.a0 = b.rPrimePrime_PcB_B.dot(lp.mu);
  lp.c1 = b.omegaPrime_PB_B.dot(IPwP);
  if (many) {  // the tree of one takes the system's sums instead
    lp.q = r.cross(lp.mu);
    lp.Iw = IPwP;
    lp.wxIw = wP.cross(IPwP);
    lp.rmu = r.dot(lp.mu);
  }
}

// Body b's kinematics into b, or the ones it holds when they still hold (BodyKinematics::Rest);
// A and IPwP as bodyInertia gives them.
void bodyKinematics(const BodyModel& model, const PrescribedState& p, const BodyKinematics* q,
                    bool many, bool memo, BodyKinematics& b, Mat3& A, Vec3& IPwP) {
  BodyKinematics::Rest& rest = b.rest;
  rest.hit = memo && reusable(b, p, q);
  if (rest.hit) {
    A = rest.A;
    IPwP = rest.IPwP;
    return;  // still as before: it and its parent are unchanged
  }
  Vec3 r_PcP_B;
  bodyPose(model, p, q, b, r_PcP_B);
  bodyInertia(model, many, b, A, IPwP);
  rest.valid = restsExactly(p);
  rest.still = rest.valid && (q == nullptr || q->rest.still);
  if (!rest.valid) return;
  rest.dcm_PM = p.dcm_PM;
  rest.r_PM_M = p.r_PM_M;
  rest.A = A;
  rest.IPwP = IPwP;
}

}  // namespace

[[gnu::flatten]] void HubDynamics::kinematics(const PrescribedState* states,
                                              TreeKinematics& k) const {
  const std::size_t n = bodies_.size();
  if (k.bodies.size() != n) k.bodies.resize(n);
  const bool memo = k.model == id_;
  k.model = id_;
  const double mHub = config_.hub.mHub;
  // System sums, accumulated body by body in the order of the single-body expressions (the tree
  // of one reproduces them to the bit).
  Vec3 mr = mHub * config_.hub.r_BcB_B;
  Vec3 cPrime = Vec3::Zero();
  Mat3& IScB = k.IScPntB_B;
  Mat3& IScBPrime = k.IScPntBPrime_B;
  IScB = IHubPntB_B_;
  IScBPrime.setZero();
  k.hRel_B.setZero();
  k.eq27Platform.setZero();
  k.eq28Platform.setZero();
  for (std::size_t i = 0; i < n; ++i) {
    const BodyModel& model = bodies_[i];
    const int parent = model.config.parent;
    BodyKinematics& b = k.body(i);
    Vec3 IPwP;
    Mat3 A;
    bodyKinematics(model, states[i], parent == kHub ? nullptr : &k.body(std::size_t(parent)),
                   n > 1, memo, b, A, IPwP);
    const double mP = model.config.mass;
    const Mat3& IP = b.IPntPc_B;
    const Vec3& r = b.r_PcB_B;
    const Vec3& rP = b.rPrime_PcB_B;
    const Vec3& wP = b.omega_PB_B;
    mr += mP * r;
    cPrime += (mP * invMSc_) * rP;
    // [I_sc,B] += [I_P,Pc] - m_P [r~][r~], with [v~][v~] = v v^T - v^2 I.
    // [I'_sc,B] += [wP~][I_P] - [I_P][wP~] - m_P ([r'~][r~] + [r~][r'~]); with [I_P] symmetric
    // the first two terms are A + A^T for A = [wP~][I_P], and [a~][b~] = b a^T - (a . b) I.
    const double rr = mP * r.squaredNorm(), rrP = 2.0 * mP * r.dot(rP);
    for (int r0 = 0; r0 < 3; ++r0) {
      for (int c0 = r0; c0 < 3; ++c0) {  // unrolled: the diagonal test is resolved at compile time
        double I = IScB(r0, c0) + IP(r0, c0) - mP * r(r0) * r(c0);
        double IPrime = IScBPrime(r0, c0) + A(r0, c0) + A(c0, r0) -
                        mP * (r(r0) * rP(c0) + rP(r0) * r(c0));
        if (r0 == c0) {
          I += rr;
          IPrime += rrP;
        }
        IScB(r0, c0) = IScB(c0, r0) = I;
        IScBPrime(r0, c0) = IScBPrime(c0, r0) = IPrime;
      }
    }
    k.hRel_B += IPwP + mP * r.cross(rP);
    k.eq27Platform += -mP * b.rPrimePrime_PcB_B;
    k.eq28Platform += -mP * r.cross(b.rPrimePrime_PcB_B) - wP.cross(IPwP) - IP * b.omegaPrime_PB_B;
  }
  k.r_CB_B = mr * invMSc_;
  k.rPrime_CB_B = cPrime;
  const Vec3& c = k.r_CB_B;
  // [I_sc,C] = [I_sc,B] + m_sc [c~][c~], inverted by cofactors (symmetric positive definite).
  Mat3 S;
  const double cc = mSc_ * c.squaredNorm();
  for (int r0 = 0; r0 < 3; ++r0) {
    for (int c0 = r0; c0 < 3; ++c0) {
      const double diag = r0 == c0 ? 1.0 : 0.0;
      S(r0, c0) = S(c0, r0) = IScB(r0, c0) + mSc_ * c(r0) * c(c0) - diag * cc;
    }
  }
  const double c00 = S(1, 1) * S(2, 2) - S(1, 2) * S(1, 2);
  const double c01 = S(0, 2) * S(1, 2) - S(0, 1) * S(2, 2);
  const double c02 = S(0, 1) * S(1, 2) - S(0, 2) * S(1, 1);
  const double c11 = S(0, 0) * S(2, 2) - S(0, 2) * S(0, 2);
  const double c12 = S(0, 1) * S(0, 2) - S(0, 0) * S(1, 2);
  const double c22 = S(0, 0) * S(1, 1) - S(0, 1) * S(0, 1);
  const double invDet = 1.0 / (S(0, 0) * c00 + S(0, 1) * c01 + S(0, 2) * c02);
  k.IScPntCInv_B << c00, c01, c02, c01, c11, c12, c02, c12, c22;
  k.IScPntCInv_B *= invDet;
}

HubAccelerations HubDynamics::accelerations(const HubState& x, const PrescribedState& p,
                                            const HubInputs& in) const {
  requireValidState(p, "prescribed state", 0.0);
  return accelerations(x, kinematics(p), in, mrpToDcm(x.sigma_BN).transpose());
}

HubAccelerations HubDynamics::accelerations(const HubState& x,
                                            const std::vector<PrescribedState>& p,
                                            const HubInputs& in) const {
  for (const PrescribedState& s : p) requireValidState(s, "prescribed state", 0.0);
  return accelerations(x, kinematics(p), in, mrpToDcm(x.sigma_BN).transpose());
}

HubAccelerations HubDynamics::accelerations(const HubState& x, const TreeKinematics& k,
                                            const HubInputs& in, const Mat3& dcm_NB) const {
  return accelerations(x.r_BN_N, x.omega_BN_B, k, in, dcm_NB);
}

double HubDynamics::thrustOf(const ThrusterModel& j, const HubInputs& in) const {
  const auto i = static_cast<std::size_t>(j.input);
  return i < in.thrusterForces.size() ? in.thrusterForces[i] : 0.0;
}

void HubDynamics::thrusterForce(const ThrusterModel& j, double thrust, const TreeKinematics& k,
                                Vec3& r_B, Vec3& F_B) const {
  if (j.body == kHub) {
    F_B = thrust * j.thrDir_P;
    r_B = j.thrLoc_P;
  } else {
    const BodyKinematics& b = k.body(static_cast<std::size_t>(j.body));
    F_B = thrust * (b.dcm_BP * j.thrDir_P);
    r_B = b.r_PB_B + b.dcm_BP * j.thrLoc_P;
  }
}

HubAccelerations HubDynamics::accelerations(const Vec3& r_BN_N, const Vec3& w,
                                            const TreeKinematics& k, const HubInputs& in,
                                            const Mat3& dcm_NB) const {
  return accelerationsImpl(r_BN_N, w, k, in, dcm_NB, nullptr);
}

HubAccelerations HubDynamics::accelerations(const Vec3& r_BN_N, const Vec3& w,
                                            const TreeKinematics& k, const HubInputs& in,
                                            const Mat3& dcm_NB, double& power0) const {
  if (bodies_.size() != 1) {
    throw std::logic_error(
        "accelerations with the joint power in the same pass needs a model of one body, but "
        "the model has " +
        std::to_string(bodies_.size()) + " bodies");
  }
  return accelerationsImpl(r_BN_N, w, k, in, dcm_NB, &power0);
}

// Flattened (GCC, Clang): its 3x3 products inline.
[[gnu::flatten]] HubAccelerations HubDynamics::accelerationsImpl(const Vec3& r_BN_N, const Vec3& w,
                                                                 const TreeKinematics& k,
                                                                 const HubInputs& in,
                                                                 const Mat3& dcm_NB,
                                                                 double* power0) const {
  const Vec3& c = k.r_CB_B;
  // power0 (the tree of one): the external loads' part, with the joint velocity of their point.
  double loadPower0 = 0.0;

  // Forces and torques about B.
  HubAccelerations a;
  Vec3 F = dcm_NB.transpose() * in.force_N + in.force_B;
  Vec3 L = in.torque_B;
  if (anyThruster_) {
    for (const ThrusterModel& j : thrusters_) {
      const double thrust = thrustOf(j, in);
      if (thrust == 0.0) continue;
      Vec3 rThr, Fthr;
      thrusterForce(j, thrust, k, rThr, Fthr);
      F += Fthr;
      L += rThr.cross(Fthr);
      if (power0 != nullptr && j.body == 0) {
        const BodyKinematics& b0 = k.bodies[0];
        loadPower0 += Fthr.dot(b0.rPrime_PB_B + b0.omega_PB_B.cross(rThr - b0.r_PB_B));
      }
    }
  }
  a.forceNonConservative_B = F;
  if (config_.mu != 0.0) {
    const Mat3 dcm_BN = dcm_NB.transpose();
    const Vec3 gHub = dcm_BN * detail::pointMassGravity(config_.mu, config_.hub.mHub,
                                                        r_BN_N + dcm_NB * config_.hub.r_BcB_B);
    Vec3 G = gHub;
    Vec3 T = config_.hub.r_BcB_B.cross(gHub);
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const Vec3& r = k.body(i).r_PcB_B;
      const Vec3 gP = dcm_BN * detail::pointMassGravity(config_.mu, bodies_[i].config.mass,
                                                        r_BN_N + dcm_NB * r);
      G += gP;
      T += r.cross(gP);
      if (power0 != nullptr) loadPower0 += gP.dot(k.bodies[0].leaf.mu) / bodies_[i].config.mass;
    }
    a.forceGravity_B = G;
    F += a.forceGravity_B;
    L += T;
  }

  // Eq. 27: m_sc rDDot - m_sc [c~] omegaDot = R27.
  const Vec3 R27 =
      F + k.eq27Platform - 2.0 * mSc_ * w.cross(k.rPrime_CB_B) - mSc_ * w.cross(w.cross(c));
  // Eq. 28: m_sc [c~] rDDot + [I_sc,B] omegaDot = R28, where the terms that are products with
  // omega are [I'_sc,B] omega, omega x ([I_sc,B] omega) and omega x hRel.
  const Vec3 IPrimeW = k.IScPntBPrime_B * w;
  const Vec3 R28 = L + k.eq28Platform - IPrimeW - w.cross(k.IScPntB_B * w + k.hRel_B);
  // Eliminate rDDot: ([I_sc,B] + m_sc [c~][c~]) omegaDot = R28 - [c~] R27.
  a.omegaDot_BN_B = k.IScPntCInv_B * (R28 - c.cross(R27));
  a.rDDot_BN_B = R27 * invMSc_ + c.cross(a.omegaDot_BN_B);
  if (power0 != nullptr) {
    *power0 = treeOfOnePower(k, w, IPrimeW, a) - loadPower0;
  }
  return a;
}

double HubDynamics::treeOfOnePower(const TreeKinematics& k, const Vec3& w, const Vec3& IPrimeW,
                                   const HubAccelerations& a) {
  // BodyKinematics::LeafPower: the leaf's power with the system sums of the tree of one.
  const BodyKinematics::LeafPower& lp = k.bodies[0].leaf;
  return a.rDDot_BN_B.dot(lp.mu) + (lp.a0 + lp.c1) + a.omegaDot_BN_B.dot(k.hRel_B) -
         0.5 * w.dot(IPrimeW);
}

void HubDynamics::velocityJump(const TreeKinematics& before, const TreeKinematics& after,
                               Vec3& dv_BN_B, Vec3& dOmega_BN_B) const {
  // The attitudes and positions are continuous: the mass properties of either side serve.
  Vec3 R27 = Vec3::Zero(), R28 = Vec3::Zero();
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const double mP = bodies_[i].config.mass;
    const BodyKinematics& b0 = before.body(i);
    const BodyKinematics& b1 = after.body(i);
    const Vec3 dRPrime = b1.rPrime_PcB_B - b0.rPrime_PcB_B;
    const Vec3 dOmegaPB = b1.omega_PB_B - b0.omega_PB_B;
    R27 += -mP * dRPrime;
    R28 += -mP * b1.r_PcB_B.cross(dRPrime) - b1.IPntPc_B * dOmegaPB;
  }
  dOmega_BN_B = after.IScPntCInv_B * (R28 - after.r_CB_B.cross(R27));
  dv_BN_B = R27 * invMSc_ + after.r_CB_B.cross(dOmega_BN_B);
}

namespace {

// Accumulate each body's load onto its parent, from the leaves up: force[i] and torque[i] (about
// P_i) become the subtree's.
void accumulateSubtrees(const std::vector<BodyModel>& bodies, const TreeKinematics& k, Vec3* force,
                        Vec3* torque) {
  for (std::size_t i = bodies.size(); i-- > 1;) {
    const int q = bodies[i].config.parent;
    if (q == kHub) continue;
    const auto qi = static_cast<std::size_t>(q);
    force[qi] += force[i];
    torque[qi] += torque[i] + (k.body(i).r_PB_B - k.body(qi).r_PB_B).cross(force[i]);
  }
}

}  // namespace

void HubDynamics::velocityJumpWork(const TreeKinematics& before, const TreeKinematics& after,
                                   const Vec3& dv, const Vec3& dw, double* work) const {
  std::vector<Vec3> force(bodies_.size()), torque(bodies_.size());
  velocityJumpImpulses(before, after, dv, dw, force.data(), torque.data(), work);
}

void HubDynamics::velocityJumpImpulses(const TreeKinematics& before, const TreeKinematics& after,
                                       const Vec3& dv, const Vec3& dw, Vec3* force, Vec3* torque,
                                       double* work) const {
  const std::size_t n = bodies_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const BodyKinematics& b0 = before.body(i);
    const BodyKinematics& b1 = after.body(i);
    // Each body's momentum change: the impulses on it (B components; positions continuous).
    const Vec3 dvPc = dv + dw.cross(b1.r_PcB_B) + (b1.rPrime_PcB_B - b0.rPrime_PcB_B);
    const Vec3 dwPN = dw + (b1.omega_PB_B - b0.omega_PB_B);
    force[i] = bodies_[i].config.mass * dvPc;
    torque[i] = b1.IPntPc_B * dwPN + (b1.r_PcB_B - b1.r_PB_B).cross(force[i]);
  }
  accumulateSubtrees(bodies_, after, force, torque);
  for (std::size_t i = 0; i < n; ++i) {
    const BodyKinematics& b0 = before.body(i);
    const BodyKinematics& b1 = after.body(i);
    work[i] += 0.5 * (force[i].dot(b0.rPrime_PM_B + b1.rPrime_PM_B) +
                      torque[i].dot(b0.omega_PM_B + b1.omega_PM_B));
  }
}

void HubDynamics::jointPowers(const Vec3& r_BN_N, const Vec3& w, const TreeKinematics& k,
                              const HubInputs& in, const Mat3& dcm_NB, const HubAccelerations& a,
                              Vec3* force, Vec3* torque, double* power, bool allLoads) const {
  const std::size_t n = bodies_.size();
  const Vec3& wDot = a.omegaDot_BN_B;
  const Vec3& A = a.rDDot_BN_B;
  const bool gravity = config_.mu != 0.0;
  const bool thrust = anyThruster_;
  const double w2 = w.squaredNorm();
  bool anyTree = false;
  for (std::size_t i = 0; i < n; ++i) {
    const BodyKinematics& b = k.body(i);
    const double m = bodies_[i].config.mass;
    const Vec3& r = b.r_PcB_B;
    if (!allLoads && b.rest.still) {  // no joint power needs its reaction (thrust included)
      power[i] = 0.0;
      force[i].setZero();
      torque[i].setZero();
      continue;
    }
    if (!allLoads && bodies_[i].leafOnHub) {
      // P = f . u + n . w_PB with f = m a_Pc - loads, n = I alpha + omega_PN x I omega_PN about
      // Pc, expanded so that only dot products with time-only factors remain.
      const BodyKinematics::LeafPower& lp = b.leaf;
      double p;
      if (n == 1) {
        p = treeOfOnePower(k, w, k.IScPntBPrime_B * w, a);
      } else {
        const Vec3 Iomega = b.IPntPc_B * w;
        p = A.dot(lp.mu) + lp.a0 + wDot.dot(lp.q) + w.dot(r) * w.dot(lp.mu) - w2 * lp.rmu +
            wDot.dot(lp.Iw) + lp.c1 + w.dot(lp.wxIw) + (Iomega + lp.Iw).dot(b.omega_PB_B.cross(w));
      }
      if (gravity) {
        const Vec3 g_N = detail::pointMassGravity(config_.mu, m, r_BN_N + dcm_NB * b.r_PcB_B);
        p -= g_N.dot(dcm_NB * lp.mu) / m;
      }
      power[i] = p;
      continue;
    }
    anyTree = true;
    // Each body's Newton-Euler: the force and torque (about P) the rest of the world must exert.
    const Vec3 aPc =
        A + b.rPrimePrime_PcB_B + wDot.cross(r) + w.cross(w.cross(r) + 2.0 * b.rPrime_PcB_B);
    const Vec3 wPN = w + b.omega_PB_B;
    const Vec3 alpha = wDot + b.omegaPrime_PB_B + w.cross(b.omega_PB_B);
    force[i] = m * aPc;
    const Vec3 nPc = b.IPntPc_B * alpha + wPN.cross(b.IPntPc_B * wPN);
    torque[i] = nPc + (r - b.r_PB_B).cross(force[i]);
    // Loads applied to the body: gravity at its centre of mass.
    if (gravity) {
      const Vec3 g =
          dcm_NB.transpose() * detail::pointMassGravity(config_.mu, m, r_BN_N + dcm_NB * r);
      force[i] -= g;
      torque[i] -= (r - b.r_PB_B).cross(g);
    }
  }
  // Thrusters at their points.
  if (thrust) {
    for (const ThrusterModel& j : thrusters_) {
      const double f = thrustOf(j, in);
      if (f == 0.0 || j.body == kHub) continue;
      const auto bi = static_cast<std::size_t>(j.body);
      Vec3 rThr, Fthr;
      thrusterForce(j, f, k, rThr, Fthr);
      const BodyKinematics& b = k.body(bi);
      if (!allLoads && b.rest.still) continue;
      if (!allLoads && bodies_[bi].leafOnHub) {  // its velocity from the joint's motion
        power[bi] -= Fthr.dot(b.rPrime_PB_B + b.omega_PB_B.cross(rThr - b.r_PB_B));
      } else {
        force[bi] -= Fthr;
        torque[bi] -= (rThr - b.r_PB_B).cross(Fthr);
      }
    }
  }
  if (!anyTree) return;
  accumulateSubtrees(bodies_, k, force, torque);
  for (std::size_t i = 0; i < n; ++i) {
    const BodyKinematics& b = k.body(i);
    if (!allLoads && (bodies_[i].leafOnHub || b.rest.still)) continue;
    power[i] = force[i].dot(b.rPrime_PM_B) + torque[i].dot(b.omega_PM_B);
  }
}

void HubDynamics::loadPowers(const Vec3& v_BN_B, const Vec3& w, const TreeKinematics& k,
                             const HubInputs& in, const Mat3& dcm_NB, double& thrustPower,
                             double& externalPower) const {
  thrustPower = 0.0;
  if (anyThruster_) {
    for (const ThrusterModel& j : thrusters_) {
      const double thrust = thrustOf(j, in);
      if (thrust == 0.0) continue;
      Vec3 rThr, Fthr;
      thrusterForce(j, thrust, k, rThr, Fthr);
      // Inertial velocity of the thruster's point: v_B + w x r + r' (r' from its body's motion).
      Vec3 v = v_BN_B + w.cross(rThr);
      if (j.body != kHub) {
        const BodyKinematics& b = k.body(static_cast<std::size_t>(j.body));
        v += b.rPrime_PB_B + b.omega_PB_B.cross(rThr - b.r_PB_B);
      }
      thrustPower += Fthr.dot(v);
    }
  }
  externalPower = (dcm_NB.transpose() * in.force_N + in.force_B).dot(v_BN_B) + in.torque_B.dot(w);
}

double HubDynamics::relativeLoadPower(const Vec3& r_BN_N, const Vec3& w, const TreeKinematics& k,
                                      const HubInputs& in, const Mat3& dcm_NB) const {
  const Vec3& c = k.r_CB_B;
  const Vec3& cPrime = k.rPrime_CB_B;
  // Inertial velocity relative to C of a point at r (relative to B) moving at r' in B.
  auto relative = [&](const Vec3& r, const Vec3& rPrime) -> Vec3 {
    return w.cross(r - c) + rPrime - cPrime;
  };
  const Mat3 dcm_BN = dcm_NB.transpose();
  double p = (dcm_BN * in.force_N + in.force_B).dot(relative(Vec3::Zero(), Vec3::Zero())) +
             in.torque_B.dot(w);
  if (anyThruster_) {
    for (const ThrusterModel& j : thrusters_) {
      const double thrust = thrustOf(j, in);
      if (thrust == 0.0) continue;
      Vec3 rThr, Fthr;
      thrusterForce(j, thrust, k, rThr, Fthr);
      Vec3 rPrime = Vec3::Zero();
      if (j.body != kHub) {
        const BodyKinematics& b = k.body(static_cast<std::size_t>(j.body));
        rPrime = b.rPrime_PB_B + b.omega_PB_B.cross(rThr - b.r_PB_B);
      }
      p += Fthr.dot(relative(rThr, rPrime));
    }
  }
  if (config_.mu != 0.0) {  // the gravity gradient: each centre of mass's weight relative to C
    const Vec3& rBc = config_.hub.r_BcB_B;
    p += (dcm_BN * detail::pointMassGravity(config_.mu, config_.hub.mHub, r_BN_N + dcm_NB * rBc))
             .dot(relative(rBc, Vec3::Zero()));
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const BodyKinematics& b = k.body(i);
      const Vec3 g = dcm_BN * detail::pointMassGravity(config_.mu, bodies_[i].config.mass,
                                                       r_BN_N + dcm_NB * b.r_PcB_B);
      p += g.dot(relative(b.r_PcB_B, b.rPrime_PcB_B));
    }
  }
  return p;
}

void HubDynamics::requireInputs(const HubInputs& in, double t) const {
  double sum = in.force_N.sum() + in.force_B.sum() + in.torque_B.sum();
  bool nonNegative = true;
  for (double f : in.thrusterForces) {
    sum += f;
    nonNegative = nonNegative && f >= 0.0;
  }
  const bool sized = in.thrusterForces.empty() || in.thrusterForces.size() == thrusters_.size();
  if (std::isfinite(sum) && nonNegative && sized) return;  // the common case in one test
  detail::requireFiniteRun("input force_N", in.force_N, t);
  detail::requireFiniteRun("input force_B", in.force_B, t);
  detail::requireFiniteRun("input torque_B", in.torque_B, t);
  if (!sized) {
    throw std::runtime_error("hub dynamics: input thrusterForces must have 0 or " +
                             std::to_string(thrusters_.size()) + " entries (one per " +
                             "config thruster), got " + std::to_string(in.thrusterForces.size()));
  }
  for (std::size_t j = 0; j < in.thrusterForces.size(); ++j) {
    const double f = in.thrusterForces[j];
    if (!std::isfinite(f) || f < 0.0) {
      throw std::runtime_error("hub dynamics: input thrusterForces[" + std::to_string(j) +
                               "] must be finite and >= 0 N, got " + formatDouble(f) +
                               " at t = " + formatDouble(t) + " s");
    }
  }
}

}  // namespace gimbalkit
