// The prescribed motion an integrator evaluates over one step when it knows only the stage time:
// a PrescribedRotationProfileMsgPayload, or a GimbalMotionProfileMsgPayload with its shared table
// (both motors and the kinematic model, GimbalMotionPlan), or a platform at rest, cached for the
// step, plus a translation sample extrapolated with its constant acceleration. Used by
// gimbalkit_bsk's ExactPrescribedMotionStateEffector, whose stage times come from Basilisk's
// integrators.
//
// Stage times. Basilisk passes each stage's time as a double sum, t0 + c h with t0 = n * 1e-9,
// so a stage meant to sit on a jump instant of the profile is off by a few ulps (0.1 + 0.05 !=
// 0.15). `at` snaps the stage time to the half-nanosecond grid (segment starts and ends are whole
// ns, a switch (t0 + tf) / 2 may be a half ns) when it lies within stageSnapTolerance of a grid
// point, and compares that integer with the jumps' integers: a stage on a jump is evaluated at
// exactly the double the profile jumps at, with the one-sided limit chosen by the rule below.
//
// Gimbal motion profile: the plan's local time is absolute (origin 0, t = n * 1e-9 as Basilisk's
// NANO2SEC), so its breakpoints (both motors' step starts, switches and ends, and in table
// kinematics the node crossings, irrational instants off any grid) are doubles of Basilisk's
// clock. A stage within stageSnapTolerance of one is evaluated at exactly that double (the
// split integrator starts a sub-step at the double itself; its end, a + (b - a), may miss it by
// an ulp), so the one-sided limits sit at the plan's own instants.
//
// One-sided limit. Only the stage time is known, so the side is chosen from the (sub)step start
// the caller passes: the right limit at the (sub)step start, the left limit anywhere else (a
// stage at a step's end closes that step; at an interior jump hit by a midpoint stage it is the
// left limit too, which RK4 without splitting cannot make exact anyway).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/prescribed_motion.h"
#include "framework/messages.h"
#include "profiles/gimbal_motion_plan.h"
#include "profiles/lookup_table.h"

namespace gimbalkit {

//! [s] Absolute part of the stage snapping tolerance: below a quarter of the half-ns grid, so
//! distinct grid instants are never merged.
constexpr double kStageSnapTol_s = 1e-10;
//! Relative part: Basilisk's t0 + c h carries about 1.5 ulps of rounding; beyond t = 2^17 s = 1.3e5
//! s (where 4 ulps exceed kStageSnapTol_s) the tolerance grows as 4 ulps of t, the resolution of
//! Basilisk's double time itself.
constexpr double kStageSnapUlps = 4.0;

//! max(kStageSnapTol_s, kStageSnapUlps ulp(t)).
double stageSnapTolerance(double t_s);

//! The half-ns count nearest to t_s when t_s lies within stageSnapTolerance of it; empty
//! otherwise (or when t_s is negative, not finite, or beyond the uint64_t range).
std::optional<uint64_t> snapToHalfNanos(double t_s);

//! An instant where the profile's acceleration may jump: its integer time in half ns and the
//! double the rotation source jumps at (SegmentRotationSource: t0, 0.5 (t0 + tf), tf).
struct ProfileJump {
  uint64_t halfNanos{0};
  double t_s{0.0};
};

//! Every jump instant of a validated profile (segment starts, switches, ends), ascending, once
//! each (adjacent segments share an end point).
std::vector<ProfileJump> profileJumps(const PrescribedRotationProfileMsgPayload& profile);

class StepMotion {
 public:
  //! No profile: the platform rests at dcm_PM (sigma_PM its MRP).
  void setRest(const Mat3& dcm_PM, const Vec3& sigma_PM);
  //! The profile governs the rotation (validated here: std::invalid_argument naming `name`).
  void setProfile(const PrescribedRotationProfileMsgPayload& profile, const char* name);
  //! The gimbal motion profile governs the rotation: both motors' descriptions in the payload's
  //! kinematic model through `table` (shared, not copied), whose tableFingerprint the caller
  //! computed once as `fingerprint`. Validated here (window, kinematics, fingerprint, the
  //! motors' descriptions): std::invalid_argument naming `name`.
  void setGimbalProfile(const GimbalMotionProfileMsgPayload& profile,
                        std::shared_ptr<const LookupTable> table, uint64_t fingerprint,
                        const char* name);
  //! The translation sample taken at tRef_s: r(t) = r + r' (t - tRef) + r'' (t - tRef)^2 / 2.
  void setTranslation(const Vec3& r_PM_M, const Vec3& rPrime_PM_M, const Vec3& rPrimePrime_PM_M,
                      double tRef_s);

  bool hasProfile() const { return rotation_.has_value() || plan_.has_value(); }
  //! The gimbal plan, when the rotation comes from a gimbal motion profile.
  const GimbalMotionPlan* plan() const { return plan_ ? &*plan_ : nullptr; }
  uint64_t validFrom() const { return validFrom_; }    //!< [ns] profile window start
  uint64_t validUntil() const { return validUntil_; }  //!< [ns] profile window end

  //! The prescribed state at stage time tau_s of the (sub)step that starts at stepStart_s
  //! (both Basilisk doubles). Throws std::runtime_error naming `who`, the time and the window
  //! when a profile is set and tau_s lies outside its window by more than the snapping
  //! tolerance.
  PrescribedState at(double tau_s, double stepStart_s, const char* who) const;

  //! Appends the doubles of the jump instants strictly inside (t0_s, t1_s), farther than the
  //! snapping tolerance from both ends, ascending.
  void jumps(double t0_s, double t1_s, std::vector<double>& out) const;

  //! The instants where the prescribed velocity itself jumps (a motor crossing a table node
  //! while turning, gimbal motion profile in table kinematics): the plan's crossings, ascending;
  //! none on a cubic table (GimbalMotionPlan::crossingsJumpVelocity).
  const std::vector<double>& velocityJumps() const { return velocityJumps_; }
  //! The velocity-jump instant within the snapping tolerance of tau_s, if any.
  std::optional<double> velocityJumpAt(double tau_s) const;

 private:
  PrescribedState rotationAt(double tau_s, double stepStart_s) const;
  PrescribedState planAt(double tau_s, double stepStart_s) const;

  std::optional<SegmentRotationSource> rotation_{};
  std::vector<ProfileJump> jumps_{};
  std::optional<GimbalMotionPlan> plan_{};
  std::vector<double> planJumps_{};      // [s] the plan's breakpoints in the window, ascending
  std::vector<double> velocityJumps_{};  // [s] the plan's velocity-jumping crossings, ascending
  std::string input_{};                  // the profile's input, for the window error
  uint64_t validFrom_{0};
  uint64_t validUntil_{0};
  PrescribedState rest_{};
  Vec3 r_PM_M_{Vec3::Zero()};
  Vec3 rPrime_PM_M_{Vec3::Zero()};
  Vec3 rPrimePrime_PM_M_{Vec3::Zero()};
  double tRef_s_{0.0};
};

}  // namespace gimbalkit
