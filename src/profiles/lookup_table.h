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
// CSV format (see docs/gimbal.md): UTF-8 (a byte-order mark is skipped), LF or CRLF line ends,
// '#' starts a comment (whole line or the rest of a line), blank lines are ignored, the
// delimiter is ',' if the first data or header line has one, else ';' if it has one, else runs
// of spaces and tabs. An optional header row names the columns; names match the aliases of
// tableColumnAliases() after normalisation (case-insensitive; spaces, '_', '-', '.' and a unit
// suffix such as "deg", "(deg)" or "[deg]" dropped), or the roles are given by
// LookupTableOptions. Without a header the columns are motor 1, motor 2, tip, tilt. Rows list
// every node of a strictly increasing (possibly non-uniform) grid, sorted with either motor as
// the outer loop. An exactly repeated row is skipped with a warning; every other defect throws
// std::invalid_argument("<path>:<line>: ...").
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "math/attitude.h"

namespace gimbalkit {

//! [rad] motor angles within this of the table's range count as on its edge (rounding of
//! theta0 + n * stepAngle); queries there are evaluated at the edge.
constexpr double kTableEdgeTol = 1e-9;

//! Which column of a file holds a role: by header name (case-insensitive, normalised like the
//! aliases) or by 0-based index. Neither set: found through the aliases (or column order).
struct TableColumn {
  std::string name{};
  int index{-1};
  bool isSet() const { return !name.empty() || index >= 0; }
};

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

//! Normalised aliases accepted in a header for the roles "motor1", "motor2", "tip", "tilt".
const std::vector<std::pair<std::string, std::vector<std::string>>>& tableColumnAliases();
//! The normalisation applied to header names and aliases (lower case; spaces, '_', '-', '.',
//! quotes and a trailing unit "deg", "degree(s)", "(deg)", "[deg]", "(°)" removed).
std::string normalizeColumnName(const std::string& name);

class LookupTable {
 public:
  //! Load a CSV file (format above). Warnings (exactly repeated rows) go to warnings().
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
  //! same slerp formula (used by the inverse solve).
  Mat3 cellDcm(int a, int b, double u1, double u2) const;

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
  //! Warnings collected while loading ("<path>:<line>: ...").
  const std::vector<std::string>& warnings() const { return warnings_; }

  // ---- reachable set ---------------------------------------------------------------------------
  //! Boundary polygon of the table's image: (tip, tilt) [rad] of the outer nodes in order
  //! (motor-2 row 0, last motor-1 column, last motor-2 row reversed, motor-1 column 0 reversed).
  Eigen::MatrixX2d reachableBoundary() const;
  //! Whether (tip, tilt) lies inside (or on) the boundary polygon (winding number).
  bool inReachableSet(double tip, double tilt) const;

 private:
  LookupTable() = default;
  void build(std::vector<double> nodes1_deg, std::vector<double> nodes2_deg,
             const Eigen::MatrixXd& tip_deg, const Eigen::MatrixXd& tilt_deg);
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
  std::vector<Mat3> dcm_{};       // node DCMs, index a * n2 + b
};

// ---- inverse lookup ---------------------------------------------------------------------------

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
