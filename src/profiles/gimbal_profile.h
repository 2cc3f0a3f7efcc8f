// Gimbal motion driven by two stepper motors through a lookup table (paper Stages 2-3, ERRATA
// items 3-4): for each motor step the gimbal follows the geodesic between the table attitudes at
// the step's start and end angles, [F(t)M] = R(Phi(t), e) [F0M], with Phi(t) the bang-bang of
// Eqs. 20-22 over the motor's step time. Pure functions of (table, motor motions, t).
//
// A motor's motion is the stepper's own description (StepperMotion, integer ns): every instant
// is compared as an integer, and seconds are derived once, inside a step, from the integer time
// since its start. The motors move one at a time (sequential actuation, as the paper assumes): a
// pair of motions whose steps overlap in time is rejected (std::invalid_argument).
#pragma once

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "math/bang_bang.h"
#include "profiles/lookup_table.h"
#include "profiles/stepper_profile.h"

namespace gimbalkit {

//! Throw std::invalid_argument when the two motors' described steps overlap in time: the
//! intervals [first step's start, last step's end] of m1 and m2 (integer ns) share more than an
//! instant. A motor whose steps end exactly where the other's begin is sequential.
void requireSequential(const StepperMotion& m1, const StepperMotion& m2);
void requireSequential(const DescribedMotion& m1, const DescribedMotion& m2);

//! Tip and tilt limits [rad]; +-infinity means no limit. A NaN or min > max is rejected.
struct TipTiltLimits {
  double tipMin{-std::numeric_limits<double>::infinity()};
  double tipMax{std::numeric_limits<double>::infinity()};
  double tiltMin{-std::numeric_limits<double>::infinity()};
  double tiltMax{std::numeric_limits<double>::infinity()};
  void validate() const;
  bool contains(double tip, double tilt) const {
    return tip >= tipMin && tip <= tipMax && tilt >= tiltMin && tilt <= tiltMax;
  }
};

//! Rates of the two-axis (i-j) angles that dcmToEuler2 reads from [FM]: tip = atan2(eps C_jk,
//! C_jj), tilt = atan2(eps C_ki, C_ii), differentiated analytically with d[FM]/dt = -[omega~][FM]
//! (omega_FM in F components). Interpolated attitudes are not exactly two-axis DCMs (slerp adds a
//! small twist), so these are the exact rates of the reported angles. For an exact two-axis DCM
//! [FM] = C_j(tilt) C_i(tip) they reduce to tiltDot = e_j . omega, tipDot = (C_j(tilt) e_i) .
//! omega; for (1-2): tipDot = omega1 cos(tilt) + omega3 sin(tilt), tiltDot = omega2. Returns
//! (tipDot, tiltDot).
Vec2 euler2Rates(int i, int j, const Mat3& dcm_FM, const Vec3& omega_FM_F);

//! Full gimbal state at a time.
struct GimbalState {
  RotationState
      rotation{};       //!< [FM] = [PM], sigma_PM, omega_PM_P = PhiDot e, omegaPrime = PhiDDot e
  double tip{0.0};      //!< [rad]
  double tilt{0.0};     //!< [rad]
  double tipDot{0.0};   //!< [rad/s]
  double tiltDot{0.0};  //!< [rad/s]
  double theta1{0.0};   //!< [rad] motor 1 angle at t
  double theta2{0.0};   //!< [rad] motor 2 angle at t
  int movingMotor{0};   //!< 1 or 2 while that motor steps, else 0
};

//! One gimbal step: step `step` of motor `motor`, with its geodesic in the step's local time
//! (segment.t0 = 0, segment.tf = step.duration in s).
struct GimbalStep {
  int motor{0};       //!< 1 or 2
  MotionStep step{};  //!< the motor's step (exact times in ns)
  RotationSegment segment{};
};

//! The geodesic segment of step k of the moving motor, the other motor resting at otherTheta:
//! [F0M], [FfM] from the table, (phiRef, e) = PRV([FfM][F0M]^T), over [t0, t0 + D].
//! clampToTable forces clamping of the motor angles into the table.
RotationSegment stepSegment(const LookupTable& table, int motor, double thetaStart, double thetaEnd,
                            double otherTheta, double t0, double duration,
                            bool clampToTable = false);

//! The few most recently computed step geodesics, for callers that evaluate the same step many
//! times (the profiler at every tick of a step). An entry is keyed on the table's address and the
//! exact (motor, thetaStart, thetaEnd, otherTheta, clampToTable): clear() the cache before a
//! table it has seen is destroyed or changed.
class StepSegmentCache {
 public:
  static constexpr std::size_t kEntries = 4;

  //! stepSegment(table, motor, thetaStart, thetaEnd, otherTheta, t0, duration, clampToTable),
  //! and in beta_P0M the Euler parameters of its dcm_P0M.
  RotationSegment get(const LookupTable& table, int motor, double thetaStart, double thetaEnd,
                      double otherTheta, double t0, double duration, bool clampToTable,
                      Vec4* beta_P0M = nullptr);
  void clear();

 private:
  struct Entry {
    const LookupTable* table{nullptr};
    int motor{0};
    double thetaStart{0.0}, thetaEnd{0.0}, otherTheta{0.0};
    bool clampToTable{false};
    RotationSegment segment{};
    Vec4 beta_P0M{1.0, 0.0, 0.0, 0.0};
  };
  std::array<Entry, kEntries> entries_{};
  std::size_t next_{0};
};

//! Gimbal state at t [ns] (analytic): inside a step, its geodesic at the integer time since the
//! step's start; at rest, the table attitude at the motor angles. Throws if the motors step
//! simultaneously. cache, when given, supplies the step's geodesic.
GimbalState evaluateGimbal(const LookupTable& table, const StepperMotion& m1,
                           const StepperMotion& m2, uint64_t t, Limit limit = Limit::kRight,
                           bool clampToTable = false, StepSegmentCache* cache = nullptr);
//! The same on descriptions validated once (hot paths).
GimbalState evaluateGimbal(const LookupTable& table, const DescribedMotion& m1,
                           const DescribedMotion& m2, uint64_t t, Limit limit = Limit::kRight,
                           bool clampToTable = false, StepSegmentCache* cache = nullptr);
//! Time is integer ns: a time in seconds must not convert silently.
GimbalState evaluateGimbal(const LookupTable&, const StepperMotion&, const StepperMotion&, double,
                           Limit = Limit::kRight, bool = false,
                           StepSegmentCache* = nullptr) = delete;

//! Every step of either motor whose interval meets [t0, t1] [ns] (closed), in time order.
std::vector<GimbalStep> gimbalStepsInWindow(const LookupTable& table, const StepperMotion& m1,
                                            const StepperMotion& m2, uint64_t t0, uint64_t t1,
                                            bool clampToTable = false,
                                            StepSegmentCache* cache = nullptr);
std::vector<GimbalStep> gimbalStepsInWindow(const LookupTable& table, const DescribedMotion& m1,
                                            const DescribedMotion& m2, uint64_t t0, uint64_t t1,
                                            bool clampToTable = false,
                                            StepSegmentCache* cache = nullptr);

// ---- motor-state input (sampled motors, e.g. Basilisk's stepperMotor) -----------------------

//! [rad] a motor angle within this of a table node counts as on it when the cell of its motion
//! is chosen (the attitude itself uses the angle as given).
constexpr double kMotorNodeSnap = 1e-9;

//! Rate axis w [rad/rad] of the table attitude along motor `motor` (1 or 2) at (theta1, theta2),
//! the other motor held, in the cell that motion towards `direction` (+1 or -1) enters (at a
//! node, the cell on that side): w = (Phi / (n_hi - n_lo)) e, (Phi, e) = PRV([C_hi][C_lo]^T) of
//! the table attitudes at the cell's two nodes of the moving motor and the other motor's angle,
//! so omega_PM_P = w thetaDot. Exact when the table's attitude moves along that geodesic: for
//! motor 2 always (the second slerp stage), for motor 1 when theta2 is on a node; with theta2
//! off the grid the two-stage interpolation is not a geodesic in theta1 and w is the cell's
//! chord at theta2 (docs/gimbal.md). Zero when the motion leaves the table at its edge. On a
//! cubic table: the exact Jacobian column J_motor = vee(-d[PM]/dtheta_motor [PM]^T) of the
//! spline in that cell (the spline is C2, so either side of a node gives it to round-off).
Vec3 tableRateAxis(const LookupTable& table, int motor, double theta1, double theta2, int direction,
                   bool clampToTable = false);

//! Gimbal state from the motors' sampled states (StepperMotorMsgPayload theta [rad], thetaDot
//! [rad/s], thetaDDot [rad/s^2]): [PM] = table.dcm(theta1, theta2); omega_PM_P = sum_k w_k
//! thetaDot_k, omegaPrime_PM_P = sum_k w_k thetaDDot_k, w_k = tableRateAxis in the direction of
//! motor k's motion (sign of thetaDot, or of thetaDDot when thetaDot = 0). A value that is not
//! finite, or both thetaDot nonzero (simultaneous motion), throws std::invalid_argument.
//! Inside one table cell with one motor moving this equals evaluateGimbal at the same instant
//! (ERRATA item 5) whenever w is exact (above). clampToTable forces clamping into the table.
//! On a cubic table omega_PM_P and omegaPrime_PM_P are the exact derivatives of the spline's
//! attitude at the sample (tableMotion: omegaPrime includes the thetaDot^2 terms).
GimbalState gimbalFromMotorStates(const LookupTable& table, double theta1, double thetaDot1,
                                  double thetaDDot1, double theta2, double thetaDot2,
                                  double thetaDDot2, bool clampToTable = false);

//! The gimbal at motor angles (theta1, theta2) outside the table's motor range or the tip/tilt
//! limits, as a message naming the values and `where`; nullopt when inside.
std::optional<std::string> findAngleLimitViolation(const LookupTable& table, double theta1,
                                                   double theta2, const TipTiltLimits& limits,
                                                   const std::string& where);

//! First place where the described motion (every described step's end attitude and geodesic
//! midpoint, and the initial rest attitude) leaves the tip/tilt limits or the table's motor
//! range, as a message naming the motor, the step and its time; nullopt when it stays inside.
std::optional<std::string> findLimitViolation(const LookupTable& table, const StepperMotion& m1,
                                              const StepperMotion& m2, const TipTiltLimits& limits);
std::optional<std::string> findLimitViolation(const LookupTable& table, const DescribedMotion& m1,
                                              const DescribedMotion& m2,
                                              const TipTiltLimits& limits);

}  // namespace gimbalkit
