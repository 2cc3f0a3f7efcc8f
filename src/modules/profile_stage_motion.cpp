#include "modules/profile_stage_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "framework/sim_time.h"
#include "math/format.h"
#include "modules/prescribed_profile.h"
#include "modules/stepper_motor.h"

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
  plan_.reset();
  planJumps_.clear();
  velocityJumps_.clear();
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
  plan_.reset();
  planJumps_.clear();
  velocityJumps_.clear();
  validFrom_ = profile.validFrom;
  validUntil_ = profile.validUntil;
  input_ = "prescribedRotationProfileInMsg";
}

void StepMotion::setGimbalProfile(const GimbalMotionProfileMsgPayload& profile,
                                  std::shared_ptr<const LookupTable> table, uint64_t fingerprint,
                                  const char* name) {
  const std::string who(name);
  if (!table) throw std::invalid_argument(who + ": no gimbal table is set (the profiler's table)");
  if (profile.validFrom > profile.validUntil) {
    throw std::invalid_argument(who + ": validFrom (" + std::to_string(profile.validFrom) +
                                " ns) must not exceed validUntil (" +
                                std::to_string(profile.validUntil) + " ns)");
  }
  if (profile.kinematics != static_cast<int>(GimbalKinematics::kStepGeodesic) &&
      profile.kinematics != static_cast<int>(GimbalKinematics::kTable)) {
    throw std::invalid_argument(who + ": kinematics must be 0 (step geodesic) or 1 (table), got " +
                                std::to_string(profile.kinematics));
  }
  if (profile.tableFingerprint != fingerprint) {
    throw std::invalid_argument(
        who + ": the profiler's table (fingerprint " + std::to_string(profile.tableFingerprint) +
        ") is not the gimbal table set here (" + table->source() + ", fingerprint " +
        std::to_string(fingerprint) + "): give it the profiler's table");
  }
  StepperMotion m[2];
  const StepperMotorProfileMsgPayload* pays[2] = {&profile.motor1, &profile.motor2};
  for (int k = 0; k < 2; ++k) {
    try {
      m[k] = motionFromPayload(*pays[k]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(who + ".motor" + std::to_string(k + 1) + ": " + e.what());
    }
  }
  try {
    plan_.emplace(std::move(table), static_cast<GimbalKinematics>(profile.kinematics), m[0], m[1],
                  uint64_t{0}, profile.validFrom, profile.validUntil, profile.clampToTable != 0);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(who + ": " + e.what());
  }
  rotation_.reset();
  jumps_.clear();
  planJumps_.clear();
  // Every breakpoint of the steps meeting the window (the window's ends included).
  plan_->breakpoints(plan_->local(profile.validFrom) - 1.0, plan_->local(profile.validUntil) + 1.0,
                     planJumps_);
  velocityJumps_.clear();
  for (int motor : {1, 2}) {
    if (!plan_->crossingsJumpVelocity()) break;  // a cubic table: C2 across its node lines
    for (const PlannedStep& step : plan_->steps(motor)) {
      velocityJumps_.insert(velocityJumps_.end(), step.crossings.begin(), step.crossings.end());
    }
  }
  std::sort(velocityJumps_.begin(), velocityJumps_.end());
  velocityJumps_.erase(std::unique(velocityJumps_.begin(), velocityJumps_.end()),
                       velocityJumps_.end());
  validFrom_ = profile.validFrom;
  validUntil_ = profile.validUntil;
  input_ = "gimbalMotionProfileInMsg";
}

void StepMotion::setTranslation(const Vec3& r_PM_M, const Vec3& rPrime_PM_M,
                                const Vec3& rPrimePrime_PM_M, double tRef_s) {
  r_PM_M_ = r_PM_M;
  rPrime_PM_M_ = rPrime_PM_M;
  rPrimePrime_PM_M_ = rPrimePrime_PM_M;
  tRef_s_ = tRef_s;
}

PrescribedState StepMotion::at(double tau_s, double stepStart_s, const char* who) const {
  PrescribedState s = rest_;
  if (hasProfile()) {
    const double tol = stageSnapTolerance(tau_s);
    const double from = nano2sec(validFrom_), until = nano2sec(validUntil_);
    if (!(tau_s >= from - tol && tau_s <= until + tol)) {
      throw std::runtime_error(
          std::string(who) + ": the integrator evaluates t = " + formatDouble(tau_s) +
          " s, outside the window [" + std::to_string(validFrom_) + ", " +
          std::to_string(validUntil_) + "] ns of " + input_ + " cached at the step start (" +
          formatDouble(stepStart_s) +
          " s): the profile must cover every dynamics step (the profiler's task before the "
          "spacecraft's, profileHorizon >= its period)");
    }
    s = plan_ ? planAt(tau_s, stepStart_s) : rotationAt(tau_s, stepStart_s);
  }
  const double dt = tau_s - tRef_s_;
  s.r_PM_M = r_PM_M_ + dt * rPrime_PM_M_ + (0.5 * dt * dt) * rPrimePrime_PM_M_;
  s.rPrime_PM_M = rPrime_PM_M_ + dt * rPrimePrime_PM_M_;
  s.rPrimePrime_PM_M = rPrimePrime_PM_M_;
  return s;
}

PrescribedState StepMotion::rotationAt(double tau_s, double stepStart_s) const {
  double t = tau_s;
  Limit side = Limit::kLeft;
  if (const std::optional<uint64_t> h = snapToHalfNanos(tau_s)) {
    if (h == snapToHalfNanos(stepStart_s)) side = Limit::kRight;
    const auto it =
        std::lower_bound(jumps_.begin(), jumps_.end(), *h,
                         [](const ProfileJump& j, uint64_t v) { return j.halfNanos < v; });
    if (it != jumps_.end() && it->halfNanos == *h) t = it->t_s;
  }
  return rotation_->at(t, side);
}

PrescribedState StepMotion::planAt(double tau_s, double stepStart_s) const {
  // The right limit on the (sub)step start, the left one elsewhere; a stage next to a breakpoint
  // is evaluated at the breakpoint's own double.
  const Limit side = std::abs(tau_s - stepStart_s) <= stageSnapTolerance(stepStart_s)
                         ? Limit::kRight
                         : Limit::kLeft;
  double t = tau_s;
  const auto it = std::lower_bound(planJumps_.begin(), planJumps_.end(), tau_s);
  double best = std::numeric_limits<double>::infinity();
  for (auto c = it == planJumps_.begin() ? it : it - 1; c != planJumps_.end() && c <= it; ++c) {
    const double d = std::abs(*c - tau_s);
    if (d <= stageSnapTolerance(*c) && d < best) {
      best = d;
      t = *c;
    }
  }
  const GimbalMotionState g = plan_->at(t, side);
  PrescribedState s;
  s.dcm_PM = g.rotation.dcm_PM;
  s.sigma_PM = g.rotation.sigma_PM;
  s.omega_PM_P = g.rotation.omega_PM_P;
  s.omegaPrime_PM_P = g.rotation.omegaPrime_PM_P;
  s.jointAxis1_P = g.J1_P;
  s.jointAxis2_P = g.J2_P;
  s.jointRate1 = g.motors.thetaDot[0];
  s.jointRate2 = g.motors.thetaDot[1];
  return s;
}

std::optional<double> StepMotion::velocityJumpAt(double tau_s) const {
  const auto it = std::lower_bound(velocityJumps_.begin(), velocityJumps_.end(), tau_s);
  std::optional<double> best;
  for (auto c = it == velocityJumps_.begin() ? it : it - 1; c != velocityJumps_.end() && c <= it;
       ++c) {
    if (std::abs(*c - tau_s) <= stageSnapTolerance(*c) &&
        (!best || std::abs(*c - tau_s) < std::abs(*best - tau_s))) {
      best = *c;
    }
  }
  return best;
}

void StepMotion::jumps(double t0_s, double t1_s, std::vector<double>& out) const {
  auto inside = [&](double t) {
    return t - t0_s > stageSnapTolerance(t) && t1_s - t > stageSnapTolerance(t);
  };
  for (const ProfileJump& j : jumps_) {
    if (inside(j.t_s)) out.push_back(j.t_s);
  }
  for (double t : planJumps_) {
    if (inside(t)) out.push_back(t);
  }
}

}  // namespace gimbalkit
