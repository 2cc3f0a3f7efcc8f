// The tip/tilt that put a gimbaled thrust line through a point (issue 25's closed form): the
// platform P turns about the pivot (the origin of P and of its mount frame M) by
// [PM] = [C_j(tilt)][C_i(tip)]; the thrust line is fixed in P (a location and a direction);
// the point (the spacecraft's centre of mass) is given in M. Pure: no modules, no table.
#pragma once

#include <vector>

#include "math/attitude.h"
#include "profiles/table_inverse.h"

namespace gimbalkit {

class LookupTable;

//! A thrust line fixed in P: through location_P (relative to the pivot) along direction_P.
struct ThrustLine {
  Vec3 location_P{Vec3::Zero()};   //!< [m] a point of the line, P components
  Vec3 direction_P{Vec3::UnitZ()};  //!< [-] its direction (normalised by thrustThroughPoint)
};

//! One tip/tilt putting the line through the point: [PM] r_CM_M = location_P + lambda d_P.
struct ThrustAlignment {
  double tip{0.0};     //!< [rad] in (-pi, pi]
  double tilt{0.0};    //!< [rad] in (-pi, pi]
  double lambda{0.0};  //!< [m] where the point is on the line, from location_P along d_P
};

//! Every (tip, tilt) of the (i-j) sequence putting the thrust line through r_CM_M (M
//! components, relative to the pivot): up to four, two points of the line at the point's
//! distance from the pivot (lambda) times two tilts each; none when the line passes farther
//! from the pivot than the point, or the sequence cannot reach. A point on the tip axis leaves
//! tip free (tipFree is used), one on the tilt axis tilt (0 is used). Throws std::invalid_argument for i == j, axes outside
//! {1, 2, 3}, a zero direction or non-finite input.
std::vector<ThrustAlignment> thrustThroughPoint(int i, int j, const Vec3& r_CM_M,
                                                const ThrustLine& line, double tipFree = 0.0);

//! [m] Distance from the point r_CM_M to the thrust line at (tip, tilt): what a guidance drives
//! to zero (the offset of the thrust line from the centre of mass).
double thrustLineOffset(int i, int j, double tip, double tilt, const Vec3& r_CM_M,
                        const ThrustLine& line);

//! The whole step counts that put the thrust line nearest through r_CM_M from motor angles
//! (theta1, theta2) [rad]: the closed-form solutions, nearest the table's attitude there first
//! (least |dtip| + |dtilt|, each wrapped to (-pi, pi]), the first the table reaches.
struct AlignmentSteps {
  ThrustAlignment target{};   //!< the closed-form tip/tilt chosen
  StepCountSolution steps{};  //!< its whole step counts (stepCountsForTipTilt)
  double offset{0.0};         //!< [m] the point's distance from the line at the angles reached
};
//! Throws std::invalid_argument naming the point when no solution is in the table's reachable
//! set.
AlignmentSteps thrustAlignmentSteps(const LookupTable& table, const Vec3& r_CM_M,
                                    const ThrustLine& line, double theta1_rad, double theta2_rad,
                                    double stepAngle_rad);

}  // namespace gimbalkit
