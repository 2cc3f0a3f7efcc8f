#include "modules/profile_stage_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "framework/sim_time.h"
#include "math/format.h"
#include "modules/prescribed_profile.h"

namespace gimbalkit {

namespace {

constexpr double kHalfNanosPerSec = 2e9;
constexpr double kMaxHalfNanos = 18446744073709549568.0;  // the largest double below 2^64

Vec3 vec(const double (&a)[3]) { return Vec3(a[0], a[1], a[2]); }

}  // namespace

double stageSnapTolerance(double t_s) {
  const double a = std::abs(t_s);
  const double ulp = std::nextafter(a, std::numeric_limits<double>::infinity()) - a;
  return std::max(kStageSnapTol_s, kStageSnapUlps * ulp);
}

std::optional<uint64_t> snapToHalfNanos(double t_s) {
  if (!std::isfinite(t_s) || t_s < 0.0) return std::nullopt;
  const double h = t_s * kHalfNanosPerSec;
  if (!(h < kMaxHalfNanos)) return std::nullopt;  // beyond uint64_t half-ns (2.9e9 years)
  const double nearest = std::nearbyint(h);
  if (std::abs(h - nearest) > stageSnapTolerance(t_s) * kHalfNanosPerSec) return std::nullopt;
  return static_cast<uint64_t>(nearest);
}

std::vector<ProfileJump> profileJumps(const PrescribedRotationProfileMsgPayload& profile) {
  // The doubles are those of the segments the rotation source is built from (profileSegments),
  // paired with the payload's integer times of the same segment.
  const std::vector<RotationSegment> segs = profileSegments(profile);
  std::vector<ProfileJump> out;
  out.reserve(3 * segs.size());
  for (size_t k = 0; k < segs.size(); ++k) {
    const PrescribedRotationSegmentPayload& p = profile.segments[k];
    const ProfileJump candidates[3] = {
        {2 * p.t0, segs[k].t0}, {p.t0 + p.tf, segs[k].ts()}, {2 * p.tf, segs[k].tf}};
    for (const ProfileJump& j : candidates) {
      if (out.empty() || j.halfNanos > out.back().halfNanos) out.push_back(j);
    }
  }
  return out;
}

void StepMotion::setRest(const Mat3& dcm_PM, const Vec3& sigma_PM) {
  rotation_.reset();
  jumps_.clear();
  rest_ = PrescribedState{};
  rest_.dcm_PM = dcm_PM;
  rest_.sigma_PM = sigma_PM;
}

void StepMotion::setProfile(const PrescribedRotationProfileMsgPayload& profile, const char* name) {
  validatePrescribedProfile(profile, name);
  const std::vector<RotationSegment> segs = profileSegments(profile);
  const double from = nano2sec(profile.validFrom);
  // sigma_PM_start is the attitude only while no segment has started at validFrom.
  const Mat3 initial = !segs.empty() && segs.front().t0 <= from
                           ? segs.front().dcm_P0M
                           : mrpToDcm(vec(profile.sigma_PM_start));
  try {
    rotation_.emplace(initial, segs, Vec3::Zero());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(name) + ": " + e.what());
  }
  jumps_ = profileJumps(profile);
  validFrom_ = profile.validFrom;
  validUntil_ = profile.validUntil;
}

void StepMotion::setTranslation(const Vec3& r_PM_M, const Vec3& rPrime_PM_M,
                                const Vec3& rPrimePrime_PM_M, double tRef_s) {
  r_PM_M_ = r_PM_M;
  rPrime_PM_M_ = rPrime_PM_M;
  rPrimePrime_PM_M_ = rPrimePrime_PM_M;
  tRef_s_ = tRef_s;
}

PrescribedState StepMotion::at(double tau_s, double stepStart_s, const char* who) const {
  PrescribedState s;
  if (rotation_) {
    const double tol = stageSnapTolerance(tau_s);
    const double from = nano2sec(validFrom_), until = nano2sec(validUntil_);
    if (!(tau_s >= from - tol && tau_s <= until + tol)) {
      throw std::runtime_error(
          std::string(who) + ": the integrator evaluates t = " + formatDouble(tau_s) +
          " s, outside the window [" + std::to_string(validFrom_) + ", " +
          std::to_string(validUntil_) +
          "] ns of prescribedRotationProfileInMsg cached at the step start (" +
          formatDouble(stepStart_s) +
          " s): the profile must cover every dynamics step (the profiler's task before the "
          "spacecraft's, profileHorizon >= its period)");
    }
    double t = tau_s;
    Limit side = Limit::kLeft;
    if (const std::optional<uint64_t> h = snapToHalfNanos(tau_s)) {
      if (h == snapToHalfNanos(stepStart_s)) side = Limit::kRight;
      const auto it =
          std::lower_bound(jumps_.begin(), jumps_.end(), *h,
                           [](const ProfileJump& j, uint64_t v) { return j.halfNanos < v; });
      if (it != jumps_.end() && it->halfNanos == *h) t = it->t_s;
    }
    s = rotation_->at(t, side);
  } else {
    s = rest_;
  }
  const double dt = tau_s - tRef_s_;
  s.r_PM_M = r_PM_M_ + dt * rPrime_PM_M_ + (0.5 * dt * dt) * rPrimePrime_PM_M_;
  s.rPrime_PM_M = rPrime_PM_M_ + dt * rPrimePrime_PM_M_;
  s.rPrimePrime_PM_M = rPrimePrime_PM_M_;
  return s;
}

void StepMotion::jumps(double t0_s, double t1_s, std::vector<double>& out) const {
  for (const ProfileJump& j : jumps_) {
    if (j.t_s - t0_s > stageSnapTolerance(j.t_s) && t1_s - j.t_s > stageSnapTolerance(j.t_s)) {
      out.push_back(j.t_s);
    }
  }
}

}  // namespace gimbalkit
