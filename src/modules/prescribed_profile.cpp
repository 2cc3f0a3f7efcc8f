#include "modules/prescribed_profile.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "framework/sim_time.h"
#include "math/format.h"

namespace gimbalkit {
namespace {

// Scheduler ns <-> s with the framework's correctly rounded conversions, so that segment times
// and the consumers' step times (nano2sec of the same ns) are the same doubles.
double seconds(uint64_t ns) { return nano2sec(ns); }

uint64_t nanos(const char* name, double t_s) { return unitsToNanos(t_s, kNanosPerSec, name); }

Vec3 vec(const double (&a)[3]) { return Vec3(a[0], a[1], a[2]); }

void store(const Vec3& v, double (&a)[3]) {
  a[0] = v(0);
  a[1] = v(1);
  a[2] = v(2);
}

RotationSegment toSegment(const PrescribedRotationSegmentPayload& p) {
  RotationSegment s;
  s.t0 = seconds(p.t0);
  s.tf = seconds(p.tf);
  s.dcm_P0M = mrpToDcm(vec(p.sigma_P0M));
  s.axis_P = vec(p.axis_P);
  s.phiRef = p.phiRef;
  s.joint = p.joint;
  s.jointAngle = p.jointAngle;
  return s;
}

// Attitude at the end of a segment.
Mat3 endAttitude(const RotationSegment& s) {
  return s.phiRef == 0.0 ? s.dcm_P0M : Mat3(principalRotationToDcm(s.axis_P, s.phiRef) * s.dcm_P0M);
}

RotationState atRest(const Mat3& dcm) {
  RotationState r;
  r.dcm_PM = dcm;
  r.sigma_PM = dcmToMrp(dcm);
  return r;
}

}  // namespace

void validatePrescribedProfile(const PrescribedRotationProfileMsgPayload& profile,
                               const char* name) {
  if (profile.numSegments < 0 || profile.numSegments > kMaxProfileSegments) {
    throw std::invalid_argument(std::string(name) + ": numSegments must be in [0, " +
                                std::to_string(kMaxProfileSegments) + "], got " +
                                std::to_string(profile.numSegments));
  }
  if (profile.validFrom > profile.validUntil) {
    throw std::invalid_argument(
        std::string(name) + ": validFrom (" + std::to_string(profile.validFrom) +
        " ns) must not exceed validUntil (" + std::to_string(profile.validUntil) + " ns)");
  }
  if (!vec(profile.sigma_PM_start).allFinite()) {
    throw std::invalid_argument(std::string(name) + ": sigma_PM_start must be finite");
  }
  for (int k = 0; k < profile.numSegments; ++k) {
    const PrescribedRotationSegmentPayload& s = profile.segments[k];
    auto where = [&] { return std::string(name) + ": segment " + std::to_string(k); };
    if (s.tf <= s.t0) {
      throw std::invalid_argument(where() + " must have tf > t0, got t0 = " + std::to_string(s.t0) +
                                  " ns, tf = " + std::to_string(s.tf) + " ns");
    }
    if (k > 0 && s.t0 < profile.segments[k - 1].tf) {
      throw std::invalid_argument(where() + " starts at " + std::to_string(s.t0) +
                                  " ns, before the previous segment ends (" +
                                  std::to_string(profile.segments[k - 1].tf) +
                                  " ns): segments must be sorted and must not overlap");
    }
    if (!vec(s.sigma_P0M).allFinite() || !vec(s.axis_P).allFinite() || !std::isfinite(s.phiRef)) {
      throw std::invalid_argument(where() + " has a non-finite sigma_P0M, axis_P or phiRef");
    }
    if (s.joint < 0 || s.joint > 2) {
      throw std::invalid_argument(where() + ": joint must be 0 (none), 1 or 2, got " +
                                  std::to_string(s.joint));
    }
    if (s.joint != 0 && !(std::isfinite(s.jointAngle) && s.jointAngle != 0.0)) {
      throw std::invalid_argument(where() + ": jointAngle must be finite and nonzero for joint " +
                                  std::to_string(s.joint) + ", got " + formatDouble(s.jointAngle));
    }
    const double norm = vec(s.axis_P).norm();
    if (std::abs(norm - 1.0) > kProfileAxisNormTol) {
      std::ostringstream os;
      os.precision(17);
      os << where() << ": axis_P must be a unit vector (|axis| = 1 within " << kProfileAxisNormTol
         << "), got |axis| = " << norm;
      throw std::invalid_argument(os.str());
    }
  }
}

std::vector<RotationSegment> profileSegments(const PrescribedRotationProfileMsgPayload& profile) {
  validatePrescribedProfile(profile);
  std::vector<RotationSegment> out;
  out.reserve(static_cast<size_t>(profile.numSegments));
  for (int k = 0; k < profile.numSegments; ++k) out.push_back(toSegment(profile.segments[k]));
  return out;
}

PrescribedRotationProfileMsgPayload makePrescribedProfile(const std::vector<RotationSegment>& segs,
                                                          uint64_t validFrom_ns,
                                                          uint64_t validUntil_ns,
                                                          const Mat3& dcm_PM_start) {
  if (segs.size() > static_cast<size_t>(kMaxProfileSegments)) {
    throw std::invalid_argument("a prescribed rotation profile holds at most " +
                                std::to_string(kMaxProfileSegments) + " segments, got " +
                                std::to_string(segs.size()));
  }
  requireDcm("dcm_PM_start", dcm_PM_start);
  PrescribedRotationProfileMsgPayload p;
  p.validFrom = validFrom_ns;
  p.validUntil = validUntil_ns;
  store(dcmToMrp(dcm_PM_start), p.sigma_PM_start);
  p.numSegments = static_cast<int>(segs.size());
  for (size_t k = 0; k < segs.size(); ++k) {
    PrescribedRotationSegmentPayload& s = p.segments[k];
    requireDcm("segment dcm_P0M", segs[k].dcm_P0M);
    s.t0 = nanos("segment t0", segs[k].t0);
    s.tf = nanos("segment tf", segs[k].tf);
    store(dcmToMrp(segs[k].dcm_P0M), s.sigma_P0M);
    store(segs[k].axis_P, s.axis_P);
    s.phiRef = segs[k].phiRef;
    s.joint = segs[k].joint;
    s.jointAngle = segs[k].jointAngle;
  }
  validatePrescribedProfile(p, "makePrescribedProfile result");
  return p;
}

RotationState evaluatePrescribedProfile(const PrescribedRotationProfileMsgPayload& profile,
                                        double t_s, Limit limit) {
  validatePrescribedProfile(profile);
  const double from = seconds(profile.validFrom);
  const double until = seconds(profile.validUntil);
  if (!std::isfinite(t_s) || t_s < from - kProfileWindowTol_s ||
      t_s > until + kProfileWindowTol_s) {
    std::ostringstream os;
    os.precision(17);
    os << "evaluatePrescribedProfile: t_s = " << t_s << " s lies outside the profile's window ["
       << from << ", " << until << "] s";
    throw std::invalid_argument(os.str());
  }
  const bool left = limit == Limit::kLeft;
  const int n = profile.numSegments;
  // The segment governing t: the last one whose start lies before t (at or before it with the
  // right limit). Its end attitude also holds while resting after it.
  int k = -1;
  for (int m = 0; m < n; ++m) {
    const double t0 = seconds(profile.segments[m].t0);
    if (t0 < t_s || (t0 == t_s && !left)) {
      k = m;
    } else {
      break;
    }
  }
  if (k < 0) return atRest(mrpToDcm(vec(profile.sigma_PM_start)));
  const RotationSegment seg = toSegment(profile.segments[k]);
  if (t_s > seg.tf || (t_s == seg.tf && !left)) return atRest(endAttitude(seg));
  return evaluateSegment(seg, t_s, limit);
}

std::vector<double> profileBreakpoints(const PrescribedRotationProfileMsgPayload& profile,
                                       double t0_s, double t1_s) {
  validatePrescribedProfile(profile);
  std::vector<double> out;
  for (int k = 0; k < profile.numSegments; ++k) {
    const RotationSegment seg = toSegment(profile.segments[k]);
    for (double t : {seg.t0, seg.ts(), seg.tf}) {
      if (t > t0_s && t < t1_s && (out.empty() || t > out.back())) out.push_back(t);
    }
  }
  return out;
}

}  // namespace gimbalkit
