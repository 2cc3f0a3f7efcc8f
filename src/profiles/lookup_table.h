// Motor-to-gimbal lookup table (paper Stage 2): (motor 1 angle, motor 2 angle) -> (tip, tilt) on a
// tensor grid of motor angles, interpolated by slerp between the table attitudes (ERRATA items
// 1-2), and its inverse (tip/tilt reference -> whole motor step counts, ERRATA item 7).
//
// Units: files and the from* factories take degrees; every query and result is in radians.
// Tip and tilt are the angles (a, b) of the two-axis sequence [FM] = [C_j(b)][C_i(a)] (paper
// Eq. 9), (i-j) = (1-2) by default. Node DCMs are computed once, when the table is built.
//
// Interpolation at (theta1, theta2) in the cell [n1_a, n1_a+1] x [n2_b, n2_b+1],
// u1 = (theta1 - n1_a)/(n1_a+1 - n1_a), u2 likewise:
//   both on nodes          -> the node attitude (and the node's tip/tilt values, bit for bit)
//   theta2 on a node       -> slerp(C[a][b], C[a+1][b], u1)
//   theta1 on a node       -> slerp(C[a][b], C[a][b+1], u2)
//   neither on a node      -> slerp(slerp(C[a][b], C[a+1][b], u1), slerp(C[a][b+1], C[a+1][b+1],
//   u1), u2)
// (first along motor 1 on the two bracketing motor-2 rows, then along motor 2).
//
// Files: the CSV reader (table_csv.h) gives numbered rows; this file turns them (or arrays) into
// the table: rows list every node of a strictly increasing (possibly non-uniform) grid, sorted
// with either motor as the outer loop. Tip and tilt must lie in [-180, 180] deg (a dropped
// decimal point, 2467 for 24.67, is an error naming the line). An exactly repeated row is
// skipped; neighbouring nodes whose tip or tilt jump by more than kJumpWarnFactor times the
// table's median step (and at least kJumpWarnFloor_deg) are kept; each kind gives one warning
// (the first case, how many, the largest). Every other defect throws
// std::invalid_argument("<path>:<line>: ...").
//
// The interpolation is a property of the table value: withInterpolation(kCubic, sigma) returns a
// new immutable table that interpolates by a C2 bicubic spline of (tip, tilt) instead
// (table_spline.h), and every query below (dcm, tipTilt, mrp, cellDcm, cellTipTilt,
// reachableBoundary, maxRateGain) follows it; so do the step geodesics, the table kinematics,
// the inverse lookup and the limit checks that take the table.
//
// The inverse solve (motor angles and step counts of a tip/tilt reference) is table_inverse.h,
// included at the end.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "math/attitude.h"
#include "profiles/table_csv.h"
#include "profiles/table_spline.h"

namespace gimbalkit {

//! [rad] motor angles within this of the table's range count as on its edge (rounding of
//! theta0 + n * stepAngle); queries there are evaluated at the edge.
constexpr double kTableEdgeTol = 1e-9;

//! [deg] tip and tilt of a node must lie in [-kTableAngleLimit_deg, kTableAngleLimit_deg].
constexpr double kTableAngleLimit_deg = 180.0;
//! A tip or tilt difference between neighbouring nodes along one motor is warned about when it
//! exceeds kJumpWarnFactor times the median absolute difference along that motor and
//! kJumpWarnFloor_deg [deg] (differences taken on the circle).
constexpr double kJumpWarnFactor = 10.0;
constexpr double kJumpWarnFloor_deg = 10.0;

//! Node values [deg] of a table being built and the names of its nodes in messages (private to
//! lookup_table.cpp).
struct TableGridDeg;

struct LookupTableOptions {
  int eulerI{1};  //!< axis of the tip rotation (first), 1..3
  int eulerJ{2};  //!< axis of the tilt rotation (second), 1..3, != eulerI
  //! Queries outside the motor-angle range throw unless clamp is set; then they are clamped to
  //! the nearest table edge.
  bool clamp{false};
  TableColumn motor1{};
  TableColumn motor2{};
  TableColumn tip{};
  TableColumn tilt{};
};

class LookupTable {
 public:
  //! Load a CSV file (format above; not a regular file or above kMaxTableFileBytes: throws).
  //! Warnings (repeated rows, jumps) go to warnings(), one per kind.
  static LookupTable fromFile(const std::string& path, const LookupTableOptions& options = {});
  //! Parse CSV text; `sourceName` stands for the path in messages.
  static LookupTable fromCsvText(const std::string& text, const std::string& sourceName,
                                 const LookupTableOptions& options = {});
  //! Tensor form [deg]: tip_deg(a, b) and tilt_deg(a, b) at (motor1_deg[a], motor2_deg[b]).
  static LookupTable fromGrid(const std::vector<double>& motor1_deg,
                              const std::vector<double>& motor2_deg, const Eigen::MatrixXd& tip_deg,
                              const Eigen::MatrixXd& tilt_deg,
                              const LookupTableOptions& options = {});
  //! Long form [deg]: N x 4 rows (motor 1, motor 2, tip, tilt), the same rules as a file; rows
  //! are named "rows[k]" (0-based) in messages.
  static LookupTable fromRows(const Eigen::MatrixXd& rows_deg,
                              const LookupTableOptions& options = {});

  // ---- queries (radians) ---------------------------------------------------------------------
  //! [FM] at the motor angles. Throws outside the table unless the table clamps.
  Mat3 dcm(double theta1, double theta2) const;
  //! Short-set MRP sigma_FM of dcm().
  Vec3 mrp(double theta1, double theta2) const;
  //! (tip, tilt) of dcm() through dcmToEuler2; on a node, the node's values exactly.
  Vec2 tipTilt(double theta1, double theta2) const;
  //! dcm() and tipTilt() with clamping forced on (clamp = true) or set by the table (false).
  Mat3 dcm(double theta1, double theta2, bool clamp) const;
  Vec2 tipTilt(double theta1, double theta2, bool clamp) const;
  //! [FM] of cell (a, b) at cell coordinates (u1, u2); u outside [0, 1] extrapolates along the
  //! same slerp formula, or the same bicubics (used by the inverse solve).
  Mat3 cellDcm(int a, int b, double u1, double u2) const;
  //! (tip, tilt) of cell (a, b) at (u1, u2): dcmToEuler2 of cellDcm (slerp), the splined angles
  //! wrapped to (-pi, pi] (cubic).
  Vec2 cellTipTilt(int a, int b, double u1, double u2) const;

  // ---- interpolation -------------------------------------------------------------------------
  //! This table interpolated by `interpolation` (a new value; nodes, values, options, source and
  //! warnings are this table's). kSlerp: sigma_rad must be 0. kCubic: sigma_rad = 0 interpolates
  //! the nodes' tip and tilt, sigma_rad > 0 (finite; the tip/tilt noise of a measured table [rad])
  //! makes it a smoothing spline with residual N sigma_rad^2 per angle (table_spline.h; a sigma
  //! beyond the data's scatter about their smoothest fit gives that fit and a warning). Throws
  //! std::invalid_argument naming the input, the value and the allowed range.
  LookupTable withInterpolation(TableInterpolation interpolation, double sigma_rad = 0.0) const;
  TableInterpolation interpolation() const {
    return spline_ ? TableInterpolation::kCubic : TableInterpolation::kSlerp;
  }
  //! [rad] the smoothing spline's sigma (0: slerp or an interpolating spline).
  double smoothingSigma() const { return spline_ ? spline_->sigma() : 0.0; }
  //! The cubic interpolation's spline (nullptr for slerp): cells for the table kinematics.
  const TableSpline* spline() const { return spline_.get(); }

  //! True when both angles lie in the motor-angle range (edges included, within kTableEdgeTol).
  bool contains(double theta1, double theta2) const;

  // ---- grid ----------------------------------------------------------------------------------
  const std::vector<double>& motor1Nodes() const { return nodes1_; }  //!< [rad]
  const std::vector<double>& motor2Nodes() const { return nodes2_; }  //!< [rad]
  const Eigen::MatrixXd& tipGrid() const { return tip_; }    //!< [rad] (motor 1 node, motor 2 node)
  const Eigen::MatrixXd& tiltGrid() const { return tilt_; }  //!< [rad]
  const Mat3& nodeDcm(int a, int b) const;
  int eulerI() const { return options_.eulerI; }
  int eulerJ() const { return options_.eulerJ; }
  bool clamps() const { return options_.clamp; }
  const LookupTableOptions& options() const { return options_; }
  //! Path (or "rows", "grid", the text's name) the table came from.
  const std::string& source() const { return source_; }
  //! Warnings collected while loading ("<path>:<line>: ..."), at most one per kind.
  const std::vector<std::string>& warnings() const { return warnings_; }
  //! Largest rotation between neighbouring nodes divided by their motor-angle distance
  //! [rad/rad]: a bound on |omega_PM_P| / |thetaDot| of the interpolated table, from its nodes.
  //! Cubic: at least the largest |J_k| = sqrt(tip_k^2 + tilt_k^2) (the partials in theta_k)
  //! sampled at every cell's corners, edge midpoints and centre.
  double maxRateGain() const { return maxRateGain_; }

  // ---- reachable set ---------------------------------------------------------------------------
  //! Boundary polygon of the table's image: (tip, tilt) [rad] of the outer nodes in order
  //! (motor-2 row 0, last motor-1 column, last motor-2 row reversed, motor-1 column 0 reversed).
  //! Cubic: the splined edges, kSplineBoundarySamplesPerCell points per edge cell, same order.
  Eigen::MatrixX2d reachableBoundary() const;
  //! Whether (tip, tilt) lies inside (or on) the boundary polygon (winding number).
  bool inReachableSet(double tip, double tilt) const;

 private:
  LookupTable() = default;
  void build(const TableGridDeg& g);
  double nodeRateGain() const;    // max rotation between neighbouring nodes / their distance
  double splineRateGain() const;  // max sampled |J_k| of the cubic interpolation
  // Cell index a and coordinate u of theta on nodes (u exactly 0 on a node, except u = 1 at the
  // last node). Throws (naming `what`) outside the range unless clamp.
  void locate(const std::vector<double>& nodes, double theta, bool clamp, const char* what,
              int& cell, double& u) const;

  LookupTableOptions options_{};
  std::string source_{};
  std::vector<std::string> warnings_{};
  std::vector<double> nodes1_{};  // [rad]
  std::vector<double> nodes2_{};  // [rad]
  Eigen::MatrixXd tip_{};         // [rad]
  Eigen::MatrixXd tilt_{};        // [rad]
  std::vector<Mat3> dcm_{};       // node DCMs, index a * n2 + b (cubic: of the spline's nodes)
  double maxRateGain_{0.0};       // [rad/rad]
  std::shared_ptr<const TableSpline> spline_{};  // the cubic interpolation; null: slerp
};

}  // namespace gimbalkit

#include "profiles/table_inverse.h"
