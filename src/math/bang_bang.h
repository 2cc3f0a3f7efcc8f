// Rest-to-rest bang-bang profiles: the scalar one of the stepper step (paper Eqs. 2-5) and of the
// gimbal's principal angle (Eqs. 20-22), and a rotation along a fixed axis driven by it.
#pragma once

#include <cstdint>

#include "math/attitude.h"

namespace gimbalkit {

//! Which one-sided limit to take where the acceleration jumps (start, switch, end).
enum class Limit { kLeft, kRight };

struct BangBangState {
  double x{0.0};      //!< position covered since the start
  double xDot{0.0};   //!< rate
  double xDDot{0.0};  //!< acceleration
};

//! Move `distance` from rest to rest over [0, duration]: acceleration a = 4 distance / duration^2
//! up to the midpoint, -a after it (corrected Eqs. 4-5, 21-22). tau is time since the start.
//! Before the start the state is zero; after the end it is (distance, 0, 0). At a jump instant
//! (tau = 0, duration/2, duration) `limit` picks the side; x and xDot are continuous.
BangBangState bangBang(double distance, double duration, double tau, Limit limit = Limit::kRight);

//! The same move on [t0, tf] at absolute time t. The phase is chosen by comparing t with t0, the
//! switch time 0.5 (t0 + tf) and tf themselves (not t - t0 with (tf - t0) / 2, which can differ
//! by an ulp), so the jumps sit exactly at the instants an integrator splits its steps at.
BangBangState bangBangAt(double distance, double t0, double tf, double t,
                         Limit limit = Limit::kRight);

//! bangBang over [0, duration] at tau, both in integer ns, the phase chosen in integers (2 tau
//! against duration, so an odd duration's half-ns switch is never hit); the values are the
//! formulas of bangBangAt in seconds (ns * 1e-9, derived once here). Needs duration > 0.
BangBangState bangBangNs(double distance, uint64_t duration, uint64_t tau,
                         Limit limit = Limit::kRight);

//! Prescribed rotation of P relative to M.
struct RotationState {
  Mat3 dcm_PM{Mat3::Identity()};
  Vec3 sigma_PM{Vec3::Zero()};         //!< short-set MRP of the whole [PM]
  Vec3 omega_PM_P{Vec3::Zero()};       //!< [rad/s]
  Vec3 omegaPrime_PM_P{Vec3::Zero()};  //!< [rad/s^2]
};

//! [P(t)M] = R(Phi(t), axis) [P0M], Phi(t) = bangBangAt(phiRef, t0, tf, t) (ERRATA items 3-4):
//! omega_PM_P = PhiDot axis, omegaPrime_PM_P = PhiDDot axis.
struct RotationSegment {
  double t0{0.0};                  //!< [s] start
  double tf{0.0};                  //!< [s] end (> t0)
  Mat3 dcm_P0M{Mat3::Identity()};  //!< attitude at t0
  Vec3 axis_P{Vec3::UnitX()};      //!< unit axis
  double phiRef{0.0};              //!< [rad] angle covered
  //! The joint whose motion drives the segment (a gimbal motor: 1 or 2; 0: none), and the
  //! joint angle it covers [rad] (nonzero when joint != 0): the joint's Jacobian column is
  //! (phiRef / jointAngle) axis_P and its rate thetaDot = PhiDot jointAngle / phiRef.
  int joint{0};
  double jointAngle{0.0};

  //! Switch time (midpoint).
  double ts() const { return 0.5 * (t0 + tf); }
};

//! The rotation of seg driven by the principal angle phi (phi.x, phi.xDot, phi.xDDot): [PM] =
//! R(phi.x, axis) [P0M], omega_PM_P = phi.xDot axis, omegaPrime_PM_P = phi.xDDot axis, with
//! beta_P0M = dcmToEp(seg.dcm_P0M) and seg.axis_P a unit vector (unchecked).
RotationState rotateAlong(const RotationSegment& seg, const Vec4& beta_P0M,
                          const BangBangState& phi);

//! Validates seg.dcm_P0M and normalises seg.axis_P, then evaluates as below.
RotationState evaluateSegment(const RotationSegment& seg, double t, Limit limit = Limit::kRight);
//! The per-stage form for a segment validated once: seg.axis_P a unit vector and beta_P0M =
//! dcmToEp(seg.dcm_P0M); composes Euler parameters, beta_PM = beta(Phi(t), axis) (x) beta_P0M.
RotationState evaluateSegment(const RotationSegment& seg, const Vec4& beta_P0M, double t,
                              Limit limit);

}  // namespace gimbalkit
