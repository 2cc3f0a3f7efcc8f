// Single-axis stepper drive (a solar-array drive): one stepper motor turns the body P about a
// hinge axis h fixed in the mount frame M through a gear ratio N. Pure functions of (drive,
// motor motion, t); no scheduler, no messages.
//
// Joint angle, rate and acceleration are the motor's divided by N (paper Eqs. 2-5 with the
// ERRATA corrections, scaled by 1/N):
//   theta = thetaMotor / N,  thetaDot = thetaDotMotor / N,  thetaDDot = thetaDDotMotor / N,
// thetaMotor being the motor's absolute angle (its thetaInit included): joint angle 0 is the
// attitude sigma_P0M. The attitude is the rotation by +theta about h,
//   [PM](theta) = R(theta, h_P) [P0M],   h_P = [P0M] h_M  (the same components in every P),
// so omega_PM_P = thetaDot h_P and omegaPrime_PM_P = thetaDDot h_P (ERRATA item 4).
// Each motor step is then a rest-to-rest bang-bang rotation of phiRef = +-stepAngle / N about
// h_P, over the motor's exact step times [ns]: the RotationSegment the exactly coupled dynamics
// evaluates (singleAxisStepsInWindow).
//
// The motor's motion is its own description (StepperMotion, integer ns; see stepper_profile.h):
// every instant is compared as an integer, and seconds are derived once, inside a step, from
// the integer time since its start. At an acceleration jump (a step's start, switch and end)
// Limit picks the one-sided value, as evaluateMotion does; theta and thetaDot are continuous.
//
// Torque: omega_PM_P = h_P thetaDot = (h_P / N) thetaDotMotor, so with L the torque the mount
// exerts on P about P's origin (P components) the hinge torque is h_P . L and the motor torque
// (ideal, lossless gearbox) is (h_P / N) . L = motorAxis_P() . L.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "math/attitude.h"
#include "math/bang_bang.h"
#include "profiles/stepper_profile.h"

namespace gimbalkit {

//! Joint angle limits [rad]; +-infinity means no limit. A NaN or thetaMin > thetaMax is rejected.
struct JointAngleLimits {
  double thetaMin{-std::numeric_limits<double>::infinity()};  //!< [rad]
  double thetaMax{std::numeric_limits<double>::infinity()};   //!< [rad]
  //! Throws std::invalid_argument naming the values.
  void validate() const;
  bool contains(double theta) const { return theta >= thetaMin && theta <= thetaMax; }
};

//! The validated geometry of a single-axis drive.
class SingleAxisDrive {
 public:
  //! hingeAxis_M: the hinge axis in M components, finite with a norm of at least kMinAxisNorm
  //! (normalised here); gearRatio: motor angle per joint angle, finite and > 0; sigma_P0M: MRP
  //! of P relative to M at joint angle 0, finite. Throws std::invalid_argument naming the input,
  //! its value and what is expected.
  SingleAxisDrive(const Vec3& hingeAxis_M, double gearRatio, const Vec3& sigma_P0M = Vec3::Zero());

  const Vec3& hingeAxis_M() const { return hingeAxis_M_; }  //!< [-] unit, M components
  const Vec3& hingeAxis_P() const { return hingeAxis_P_; }  //!< [-] unit, P components
  double gearRatio() const { return gearRatio_; }           //!< [-] N
  const Mat3& dcm_P0M() const { return dcm_P0M_; }          //!< [P0M], joint angle 0
  const Vec4& beta_P0M() const { return beta_P0M_; }        //!< Euler parameters of [P0M]
  //! [rad/rad] omega_PM_P per motor rate, hingeAxis_P / N: the motor torque is this . L.
  Vec3 motorAxis_P() const { return hingeAxis_P_ / gearRatio_; }

  //! The rotation at joint angle theta [rad] with rate thetaDot [rad/s] and acceleration
  //! thetaDDot [rad/s^2]: [PM] = R(theta, h_P) [P0M] (composed as Euler parameters),
  //! omega_PM_P = thetaDot h_P, omegaPrime_PM_P = thetaDDot h_P.
  RotationState rotationAt(double theta, double thetaDot = 0.0, double thetaDDot = 0.0) const;

 private:
  Vec3 hingeAxis_M_{Vec3::UnitX()};
  Vec3 hingeAxis_P_{Vec3::UnitX()};
  double gearRatio_{1.0};
  Mat3 dcm_P0M_{Mat3::Identity()};
  Vec4 beta_P0M_{1.0, 0.0, 0.0, 0.0};
};

//! The drive at one instant.
struct SingleAxisState {
  double theta{0.0};          //!< [rad] joint angle, motor angle / N
  double thetaDot{0.0};       //!< [rad/s] joint rate
  double thetaDDot{0.0};      //!< [rad/s^2] joint acceleration (one-sided at jumps)
  RotationState rotation{};   //!< [PM], sigma_PM, omega_PM_P, omegaPrime_PM_P
  StepperKinematics motor{};  //!< the motor at the same instant
};

//! The drive at t [ns] driven by the described motor motion (see the file comment).
SingleAxisState evaluateSingleAxis(const SingleAxisDrive& drive, const DescribedMotion& motion,
                                   uint64_t t, Limit limit = Limit::kRight);
SingleAxisState evaluateSingleAxis(const SingleAxisDrive& drive, const StepperMotion& motion,
                                   uint64_t t, Limit limit = Limit::kRight);
// Time is integer ns: a time in seconds must not convert silently.
SingleAxisState evaluateSingleAxis(const SingleAxisDrive&, const DescribedMotion&, double,
                                   Limit = Limit::kRight) = delete;
SingleAxisState evaluateSingleAxis(const SingleAxisDrive&, const StepperMotion&, double,
                                   Limit = Limit::kRight) = delete;

//! The drive from the motor's sampled state (StepperMotorMsgPayload theta [rad], thetaDot
//! [rad/s], thetaDDot [rad/s^2]). Throws std::invalid_argument when a value is not finite.
SingleAxisState singleAxisFromMotorState(const SingleAxisDrive& drive, double theta,
                                         double thetaDot, double thetaDDot);

//! One motor step as a rotation segment in the step's local time (segment.t0 = 0, segment.tf =
//! step.duration in s): from the attitude at joint angle step.thetaStart / N, by phiRef =
//! +-|stepAngle| / N (the sign of the step's direction) about h_P.
struct SingleAxisStep {
  MotionStep step{};  //!< the motor's step (exact times in ns)
  RotationSegment segment{};
};

//! Step k of the described motion as a SingleAxisStep (0 <= k < motion.steps(), unchecked).
SingleAxisStep singleAxisStep(const SingleAxisDrive& drive, const DescribedMotion& motion,
                              int64_t k);

//! Every described step whose interval meets [t0, t1] [ns] (closed), in time order.
std::vector<SingleAxisStep> singleAxisStepsInWindow(const SingleAxisDrive& drive,
                                                    const DescribedMotion& motion, uint64_t t0,
                                                    uint64_t t1);
std::vector<SingleAxisStep> singleAxisStepsInWindow(const SingleAxisDrive& drive,
                                                    const StepperMotion& motion, uint64_t t0,
                                                    uint64_t t1);

//! First place at or after t [ns] where the described motion takes the joint angle outside the
//! limits, as a message naming the angle, the step and its time; nullopt when it stays inside.
//! Each of the description's two runs is monotone, so the joint angle at t and the end angles
//! of the runs still ahead bound the whole remaining path.
std::optional<std::string> findJointLimitViolation(const SingleAxisDrive& drive,
                                                   const DescribedMotion& motion, uint64_t t,
                                                   const JointAngleLimits& limits);

}  // namespace gimbalkit
