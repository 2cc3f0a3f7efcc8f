// Inverse lookup of a motor-to-gimbal table (paper Stage 1 input, ERRATA item 7): the motor angles
// of a tip/tilt reference on the interpolated table, and the whole step counts reaching it.
#pragma once

#include "math/attitude.h"

namespace gimbalkit {

class LookupTable;

//! |tip/tilt error| [rad] below which the inverse solve has converged.
constexpr double kInverseTol = 1e-11;

//! Motor angles [rad] solving tipTilt(theta1, theta2) = (tipRef, tiltRef) on the interpolated
//! table, by Newton's method inside each cell whose image may contain the reference. Of several
//! solutions the one nearest (theta1_0, theta2_0) (least |dtheta1| + |dtheta2|) is returned.
//! Throws std::invalid_argument when the reference lies outside the table's reachable set.
Vec2 motorAnglesForTipTilt(const LookupTable& table, double tipRef_rad, double tiltRef_rad,
                           double theta1_0_rad, double theta2_0_rad);

struct StepCountSolution {
  double theta1Ref{0.0};         //!< [rad] exact motor 1 angle of the reference
  double theta2Ref{0.0};         //!< [rad] exact motor 2 angle
  int steps1{0};                 //!< [steps] motor 1 whole steps (Eq. 1 rounded to nearest)
  int steps2{0};                 //!< [steps] motor 2 whole steps
  double theta1Final{0.0};       //!< [rad] theta1_0 + steps1 * stepAngle
  double theta2Final{0.0};       //!< [rad] theta2_0 + steps2 * stepAngle
  double tipReached{0.0};        //!< [rad] tip of the table at the final angles
  double tiltReached{0.0};       //!< [rad] tilt of the table at the final angles
  double tipResidual{0.0};       //!< [rad] tipReached - tipRef
  double tiltResidual{0.0};      //!< [rad] tiltReached - tiltRef
  double pointingResidual{0.0};  //!< [rad] principal angle between reached and reference [FM]
};

//! Whole step counts driving the gimbal from (theta1_0, theta2_0) to the reference (Eq. 1,
//! rounded to the nearest whole step; a count that would leave the table is moved one step
//! back inside) and the pointing residual the rounding leaves (ERRATA item 7).
StepCountSolution stepCountsForTipTilt(const LookupTable& table, double tipRef_rad,
                                       double tiltRef_rad, double theta1_0_rad, double theta2_0_rad,
                                       double stepAngle_rad);

}  // namespace gimbalkit
