#include "dynamics/prescribed_motion.h"
#include "math/format.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gimbalkit {
namespace {

template <typename Derived>
void checkFiniteField(const char* field, const Eigen::MatrixBase<Derived>& m, const char* what,
                      double t) {
  if (!m.allFinite()) {
    throw std::runtime_error(std::string(what) + ": non-finite " + field +
                             " at t = " + formatDouble(t) + " s");
  }
}

}  // namespace

PrescribedState makePrescribedState(const Vec3& sigma_PM, const Vec3& omega_PM_P,
                                    const Vec3& omegaPrime_PM_P, const Vec3& r_PM_M,
                                    const Vec3& rPrime_PM_M, const Vec3& rPrimePrime_PM_M) {
  requireFinite("sigma_PM", sigma_PM);
  requireFinite("omega_PM_P", omega_PM_P);
  requireFinite("omegaPrime_PM_P", omegaPrime_PM_P);
  requireFinite("r_PM_M", r_PM_M);
  requireFinite("rPrime_PM_M", rPrime_PM_M);
  requireFinite("rPrimePrime_PM_M", rPrimePrime_PM_M);
  PrescribedState s;
  s.dcm_PM = mrpToDcm(sigma_PM);
  s.sigma_PM = sigma_PM;
  s.omega_PM_P = omega_PM_P;
  s.omegaPrime_PM_P = omegaPrime_PM_P;
  s.r_PM_M = r_PM_M;
  s.rPrime_PM_M = rPrime_PM_M;
  s.rPrimePrime_PM_M = rPrimePrime_PM_M;
  return s;
}

bool isFinite(const PrescribedState& s) {
  // A non-finite entry makes the sum non-finite; a finite sum that overflows only sends the
  // caller to the field-by-field check.
  return std::isfinite(s.dcm_PM.sum() + s.sigma_PM.sum() + s.omega_PM_P.sum() +
                       s.omegaPrime_PM_P.sum() + s.r_PM_M.sum() + s.rPrime_PM_M.sum() +
                       s.rPrimePrime_PM_M.sum() + s.jointAxis1_P.sum() + s.jointAxis2_P.sum() +
                       s.jointRate1 + s.jointRate2);
}

void requireFiniteState(const PrescribedState& s, const char* what, double t) {
  if (isFinite(s)) return;
  checkFiniteField("dcm_PM", s.dcm_PM, what, t);
  checkFiniteField("sigma_PM", s.sigma_PM, what, t);
  checkFiniteField("omega_PM_P", s.omega_PM_P, what, t);
  checkFiniteField("omegaPrime_PM_P", s.omegaPrime_PM_P, what, t);
  checkFiniteField("r_PM_M", s.r_PM_M, what, t);
  checkFiniteField("rPrime_PM_M", s.rPrime_PM_M, what, t);
  checkFiniteField("rPrimePrime_PM_M", s.rPrimePrime_PM_M, what, t);
  checkFiniteField("jointAxis1_P", s.jointAxis1_P, what, t);
  checkFiniteField("jointAxis2_P", s.jointAxis2_P, what, t);
  checkFiniteField("jointRates", Vec2(s.jointRate1, s.jointRate2), what, t);
}

namespace {

// Why dcm_PM is not a proper rotation or not the attitude sigma_PM gives ("" when it is).
std::string attitudeProblem(const PrescribedState& s) {
  try {
    requireDcm("dcm_PM", s.dcm_PM);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  const double gap = (mrpToDcm(s.sigma_PM) - s.dcm_PM).cwiseAbs().maxCoeff();
  if (gap > kStateConsistencyTol) {
    return "sigma_PM and dcm_PM must be the same attitude (max |[C(sigma_PM)] - dcm_PM| <= " +
           formatDouble(kStateConsistencyTol) + "), got a difference of " + formatDouble(gap);
  }
  return {};
}

}  // namespace

void requireValidState(const PrescribedState& s, const char* what, double t) {
  requireFiniteState(s, what, t);
  const std::string problem = attitudeProblem(s);
  if (!problem.empty()) {
    throw std::runtime_error(std::string(what) + ": " + problem + " at t = " + formatDouble(t) +
                             " s");
  }
}

// ---- ConstantPrescribedSource ----------------------------------------------------------------

ConstantPrescribedSource::ConstantPrescribedSource(const PrescribedState& state) : state_(state) {
  requireDcm("ConstantPrescribedSource dcm_PM", state.dcm_PM);
  requireFinite("ConstantPrescribedSource sigma_PM", state.sigma_PM);
  requireFinite("ConstantPrescribedSource omega_PM_P", state.omega_PM_P);
  requireFinite("ConstantPrescribedSource omegaPrime_PM_P", state.omegaPrime_PM_P);
  requireFinite("ConstantPrescribedSource r_PM_M", state.r_PM_M);
  requireFinite("ConstantPrescribedSource rPrime_PM_M", state.rPrime_PM_M);
  requireFinite("ConstantPrescribedSource rPrimePrime_PM_M", state.rPrimePrime_PM_M);
  const std::string problem = attitudeProblem(state);
  if (!problem.empty()) throw std::invalid_argument("ConstantPrescribedSource: " + problem);
}

PrescribedState ConstantPrescribedSource::at(double /*t*/, Limit /*limit*/) const { return state_; }

void ConstantPrescribedSource::atInto(double /*t*/, Limit /*limit*/, PrescribedState& out) const {
  out = state_;
}

void ConstantPrescribedSource::breakpoints(double, double, std::vector<double>&) const {}

// ---- SegmentRotationSource -------------------------------------------------------------------

SegmentRotationSource::SegmentRotationSource(const Mat3& dcm_PM_initial,
                                             std::vector<RotationSegment> segments,
                                             const Vec3& r_PM_M)
    : dcm_PM_initial_(dcm_PM_initial), segments_(std::move(segments)), r_PM_M_(r_PM_M) {
  requireDcm("dcm_PM_initial", dcm_PM_initial_);
  requireFinite("r_PM_M", r_PM_M_);
  sigma_PM_initial_ = dcmToMrp(dcm_PM_initial_);
  Mat3 previousEnd = dcm_PM_initial_;
  double previousTf = -INFINITY;
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    RotationSegment& s = segments_[k];
    const std::string where = "segments[" + std::to_string(k) + "]";
    if (!std::isfinite(s.t0) || !std::isfinite(s.tf) || !(s.tf > s.t0)) {
      throw std::invalid_argument(where + " must have finite t0 < tf, got t0 = " +
                                  formatDouble(s.t0) + " s, tf = " + formatDouble(s.tf) + " s");
    }
    if (s.t0 < previousTf) {
      throw std::invalid_argument(
          where + " starts at t0 = " + formatDouble(s.t0) +
          " s, before the previous segment ends (tf = " + formatDouble(previousTf) +
          " s): segments must be sorted and must not "
          "overlap");
    }
    if (!std::isfinite(s.phiRef)) {
      throw std::invalid_argument(where + ".phiRef must be finite, got " + formatDouble(s.phiRef));
    }
    if (s.joint < 0 || s.joint > 2 ||
        (s.joint != 0 && !(std::isfinite(s.jointAngle) && s.jointAngle != 0.0))) {
      throw std::invalid_argument(where + ": joint must be 0, 1 or 2 (got " +
                                  std::to_string(s.joint) +
                                  ") with a finite nonzero jointAngle when nonzero (got " +
                                  formatDouble(s.jointAngle) + ")");
    }
    requireDcm((where + ".dcm_P0M").c_str(), s.dcm_P0M);
    s.axis_P = normalizedAxis((where + ".axis_P").c_str(), s.axis_P);
    const double jump = (s.dcm_P0M - previousEnd).cwiseAbs().maxCoeff();
    if (jump > kSegmentContinuityTol) {
      throw std::invalid_argument(where + ".dcm_P0M must equal the attitude where the " +
                                  (k == 0 ? std::string("initial attitude dcm_PM_initial")
                                          : std::string("previous segment ends")) +
                                  " (max |difference| <= " + formatDouble(kSegmentContinuityTol) +
                                  "), got a difference of " + formatDouble(jump));
    }
    beta_P0M_.push_back(dcmToEp(s.dcm_P0M));
    previousEnd = principalRotationToDcm(s.axis_P, s.phiRef) * s.dcm_P0M;
    previousTf = s.tf;
  }
}

void SegmentRotationSource::retime(const std::vector<double>& times) {
  if (times.size() != 2 * segments_.size()) {
    throw std::invalid_argument("SegmentRotationSource::retime needs t0 and tf of each of the " +
                                std::to_string(segments_.size()) + " segments, got " +
                                std::to_string(times.size()) + " times");
  }
  double previousTf = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    const double t0 = times[2 * k], tf = times[2 * k + 1];
    if (!(std::isfinite(t0) && std::isfinite(tf) && tf > t0 && t0 >= previousTf)) {
      throw std::invalid_argument("SegmentRotationSource::retime: segment " + std::to_string(k) +
                                  " on [" + formatDouble(t0) + ", " + formatDouble(tf) +
                                  "] s is not after the previous one or not finite");
    }
    segments_[k].t0 = t0;
    segments_[k].tf = tf;
    previousTf = tf;
  }
}

PrescribedState SegmentRotationSource::at(double t, Limit limit) const {
  PrescribedState out;
  atInto(t, limit, out);
  return out;
}

void SegmentRotationSource::atInto(double t, Limit limit, PrescribedState& out) const {
  // The last segment that has started at t (at t == t0 only from the right).
  auto startsAfter = [](double v, const RotationSegment& s) { return v < s.t0; };
  auto startsBefore = [](const RotationSegment& s, double v) { return s.t0 < v; };
  const auto it = limit == Limit::kRight
                      ? std::upper_bound(segments_.begin(), segments_.end(), t, startsAfter)
                      : std::lower_bound(segments_.begin(), segments_.end(), t, startsBefore);
  out.r_PM_M = r_PM_M_;
  out.rPrime_PM_M.setZero();
  out.rPrimePrime_PM_M.setZero();
  out.jointAxis1_P.setZero();
  out.jointAxis2_P.setZero();
  out.jointRate1 = out.jointRate2 = 0.0;
  if (it == segments_.begin()) {
    out.dcm_PM = dcm_PM_initial_;
    out.sigma_PM = sigma_PM_initial_;
    out.omega_PM_P.setZero();
    out.omegaPrime_PM_P.setZero();
    return;
  }
  // evaluateSegment picks the phase by comparing t with the t0, ts(), tf that breakpoints()
  // reports, so the one-sided limits jump exactly there.
  const auto k = static_cast<std::size_t>(it - 1 - segments_.begin());
  const RotationSegment& seg = segments_[k];
  const bool past = t > seg.tf || (t == seg.tf && limit == Limit::kRight);
  if (past && restSegment_ != k) {
    restState_ = evaluateSegment(seg, beta_P0M_[k], t, limit);
    restSegment_ = k;
  }
  const RotationState rot = past ? restState_ : evaluateSegment(seg, beta_P0M_[k], t, limit);
  out.dcm_PM = rot.dcm_PM;
  out.sigma_PM = rot.sigma_PM;
  out.omega_PM_P = rot.omega_PM_P;
  out.omegaPrime_PM_P = rot.omegaPrime_PM_P;
  if (seg.joint != 0) {  // the driving joint's Jacobian column and rate
    // thetaDot = PhiDot jointAngle / phiRef (both bang-bang on the same times); a step that
    // does not turn the platform (phiRef = 0) takes the joint's own profile.
    const Vec3 J = (seg.phiRef / seg.jointAngle) * seg.axis_P;
    const double rate = seg.phiRef != 0.0
                            ? rot.omega_PM_P.dot(seg.axis_P) * (seg.jointAngle / seg.phiRef)
                            : bangBangAt(seg.jointAngle, seg.t0, seg.tf, t, limit).xDot;
    if (seg.joint == 1) {
      out.jointAxis1_P = J;
      out.jointRate1 = rate;
    } else {
      out.jointAxis2_P = J;
      out.jointRate2 = rate;
    }
  }
}

void SegmentRotationSource::breakpoints(double t0, double t1, std::vector<double>& out) const {
  // First segment that ends after t0.
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t0,
                             [](double v, const RotationSegment& s) { return v < s.tf; });
  const std::size_t first = out.size();
  for (; it != segments_.end() && it->t0 < t1; ++it) {
    for (double b : {it->t0, it->ts(), it->tf}) {
      // A segment may start where the previous one ends: report that instant once.
      if (b > t0 && b < t1 && (out.size() == first || b > out.back())) out.push_back(b);
    }
  }
}

// ---- SmoothPrescribedSource ------------------------------------------------------------------

SmoothPrescribedSource::SmoothPrescribedSource(const SmoothMotionParams& params) : p_(params) {
  requireDcm("SmoothMotionParams.dcm_P0M", p_.dcm_P0M);
  p_.axis1 = normalizedAxis("SmoothMotionParams.axis1", p_.axis1);
  p_.axis2 = normalizedAxis("SmoothMotionParams.axis2", p_.axis2);
  const double scalars[] = {p_.amplitude1, p_.frequency1, p_.phase1,    p_.amplitude2,
                            p_.frequency2, p_.phase2,     p_.rFrequency};
  for (double v : scalars) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument(
          "SmoothMotionParams amplitudes, frequencies and phases must be "
          "finite, got " +
          formatDouble(v));
    }
  }
  requireFinite("SmoothMotionParams.r0_PM_M", p_.r0_PM_M);
  requireFinite("SmoothMotionParams.rAmplitude_PM_M", p_.rAmplitude_PM_M);
}

PrescribedState SmoothPrescribedSource::at(double t, Limit /*limit*/) const {
  const double a1 = p_.frequency1 * t + p_.phase1, a2 = p_.frequency2 * t + p_.phase2;
  const double phi1 = p_.amplitude1 * std::sin(a1), phi2 = p_.amplitude2 * std::sin(a2);
  const double phi1Dot = p_.amplitude1 * p_.frequency1 * std::cos(a1);
  const double phi2Dot = p_.amplitude2 * p_.frequency2 * std::cos(a2);
  const double phi1DDot = -p_.frequency1 * p_.frequency1 * phi1;
  const double phi2DDot = -p_.frequency2 * p_.frequency2 * phi2;
  // Intermediate frame I: [IM] = R(phi1, axis1) [P0M]; [PI] = R(phi2, axis2).
  const Mat3 dcm_PI = principalRotationToDcm(p_.axis2, phi2);
  const Mat3 dcm_IM = principalRotationToDcm(p_.axis1, phi1) * p_.dcm_P0M;
  const Vec3 omega_IM_P = dcm_PI * (phi1Dot * p_.axis1);
  const Vec3 omega_PI_P = phi2Dot * p_.axis2;
  PrescribedState s;
  s.dcm_PM = dcm_PI * dcm_IM;
  s.sigma_PM = dcmToMrp(s.dcm_PM);
  s.omega_PM_P = omega_PI_P + omega_IM_P;
  // d/dt [PI] = -[omega_PI_P~] [PI].
  s.omegaPrime_PM_P =
      phi2DDot * p_.axis2 + dcm_PI * (phi1DDot * p_.axis1) - omega_PI_P.cross(omega_IM_P);
  const double ar = p_.rFrequency * t;
  s.r_PM_M = p_.r0_PM_M + p_.rAmplitude_PM_M * std::sin(ar);
  s.rPrime_PM_M = p_.rAmplitude_PM_M * (p_.rFrequency * std::cos(ar));
  s.rPrimePrime_PM_M = p_.rAmplitude_PM_M * (-p_.rFrequency * p_.rFrequency * std::sin(ar));
  return s;
}

void SmoothPrescribedSource::breakpoints(double, double, std::vector<double>&) const {}

// ---- FunctionPrescribedSource ----------------------------------------------------------------

FunctionPrescribedSource::FunctionPrescribedSource(AtFn at, BreakpointsFn breakpoints)
    : at_(std::move(at)), breakpoints_(std::move(breakpoints)) {
  if (!at_) throw std::invalid_argument("FunctionPrescribedSource: the 'at' callable is empty");
}

PrescribedState FunctionPrescribedSource::at(double t, Limit limit) const {
  const PrescribedState s = at_(t, limit);
  requireValidState(s, "prescribed state", t);
  return s;
}

void FunctionPrescribedSource::breakpoints(double t0, double t1, std::vector<double>& out) const {
  if (!breakpoints_) return;
  const std::vector<double> b = breakpoints_(t0, t1);
  out.insert(out.end(), b.begin(), b.end());
}

}  // namespace gimbalkit
