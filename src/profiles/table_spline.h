// The cubic interpolation of the lookup table (issue 22, "a smooth table"): a C2 tensor-product
// cubic spline of the table's two angles (tip, tilt) over the motor-angle grid, from which the
// attitude is built by the table's own two-axis sequence, [PM] = C_j(tilt) C_i(tip)
// (LookupTable::withInterpolation; docs/gimbal.md "Cubic interpolation").
//
// Values: tip and tilt are unwrapped along the grid first (motor 1 along the first column, then
// motor 2 along every row, each node moved by a whole turn to within pi of its neighbour; a node
// that then differs from its motor-1 neighbour by pi or more throws: the angle winds around the
// grid). With sigma = 0 the spline interpolates the file's values; with sigma > 0 it smooths a
// measured table: each angle's node values F are first replaced by G = S1(mu) F S2(mu)^T, S_k
// the difference smoothers of math/cubic_spline.h of order kSplineSmoothingOrder along motor k
// (a separable tensor-product smoother), each angle's mu found by root finding so that its
// residual sum of squares over the N = n1 n2 nodes, RSS(mu) = |G - F|^2, equals s = N sigma^2,
// the RSS that noise of standard deviation sigma leaves about the true values (RSS grows
// monotonically with mu). Where s reaches RSS(infinity), the residual of the smoothest fit (a
// cubic along each motor with more than 4 nodes, the smoother's limit), that fit is the result
// (mu = inf, as FITPACK's smoothing splines do) and warning() says so.
//
// The spline through G: tensor-product not-a-knot cubic splines (SplineSlopes along each motor,
// the cross slopes along motor 2 of the motor-1 slopes), held as Hermite data per node (value,
// both slopes, cross slope: 8 doubles per node); a cell's bicubic C = H(w1) G_cell H(w2)^T
// (hermiteToPower) is formed on demand (SplineCell). Across node lines the value and its first
// and second partials are continuous; the third partial across the line jumps (node lines stay
// the integrator's breakpoints). Pure and immutable: no cache behind the queries.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "math/attitude.h"
#include "math/jet2.h"

namespace gimbalkit {

//! How a LookupTable interpolates between its nodes.
enum class TableInterpolation {
  kSlerp = 0,  //!< the paper's two-stage slerp of the node attitudes (the default)
  kCubic = 1,  //!< C2 bicubic spline of (tip, tilt), attitude by the table's Euler sequence
};

//! [-] order of the smoothing spline's difference penalty: cubics (which the spline reproduces)
//! pass the smoother unchanged, so the table's curvature at its edges is not bent.
constexpr int kSplineSmoothingOrder = 4;

//! [-] edge samples per cell of a cubic table's reachableBoundary: chords of 1/8 cell, whose
//! distance from the curve is 1/64 of one chord per cell's.
constexpr int kSplineBoundarySamplesPerCell = 8;

//! One cell's bicubics: angle k (0 tip, 1 tilt) = sum_ij c[k](i, j) x^i y^j with
//! x = theta1 - n1lo, y = theta2 - n2lo [rad]; u outside the cell extrapolates the same cubic.
struct SplineCell {
  int a{0};          //!< motor-1 cell index
  int b{0};          //!< motor-2 cell index
  double n1lo{0.0};  //!< [rad]
  double n2lo{0.0};  //!< [rad]
  double w1{1.0};    //!< [rad] cell width along motor 1
  double w2{1.0};    //!< [rad]
  Eigen::Matrix4d c[2]{Eigen::Matrix4d::Zero(), Eigen::Matrix4d::Zero()};
};

//! (tip, tilt) [rad] of the cell at the motor angles, unwrapped (outside [-pi, pi] only where
//! the table's angles pass +-180 deg).
Vec2 splineCellAngles(const SplineCell& cell, double theta1, double theta2);
//! The same with exact first and second partials in (theta1, theta2) (closed form).
void splineCellAngleJets(const SplineCell& cell, double theta1, double theta2, Jet2& tip,
                         Jet2& tilt);

//! a wrapped to (-pi, pi] (a itself when it lies there).
double wrapAnglePi(double a);

class TableSpline {
 public:
  //! Nodes [rad] (as the table's), tip and tilt [rad] (n1 x n2), sigma [rad] (0: interpolate,
  //! > 0 finite: smooth). `source` names the table in messages. Throws std::invalid_argument
  //! for a bad sigma (naming sigma_rad, its value and the allowed range) or an angle that
  //! cannot be unwrapped (naming the nodes).
  TableSpline(const std::vector<double>& nodes1, const std::vector<double>& nodes2,
              const Eigen::MatrixXd& tip, const Eigen::MatrixXd& tilt, double sigma,
              const std::string& source);

  //! Cell (a, b), 0 <= a < n1 - 1, 0 <= b < n2 - 1 (unchecked; LookupTable checks).
  SplineCell cell(int a, int b) const;
  //! (tip, tilt) [rad] the spline takes at node (a, b), in (-pi, pi]: the table's own values when
  //! sigma = 0 (bit for bit), the smoothed ones otherwise.
  Vec2 nodeAngles(int a, int b) const { return Vec2(node_[0](a, b), node_[1](a, b)); }
  //! Boundary polygon of the image of the table's edges, kSplineBoundarySamplesPerCell samples
  //! per edge cell, in LookupTable::reachableBoundary's order.
  const Eigen::MatrixX2d& boundary() const { return boundary_; }

  double sigma() const { return sigma_; }  //!< [rad] 0: interpolating
  //! [-] smoothing parameter of angle k (0 tip, 1 tilt; 0: no smoothing)
  double mu(int k) const { return mu_[k]; }
  //! [rad^2] RSS of angle k at the nodes (its target when smoothing)
  double residual(int k) const { return rss_[k]; }
  double residualTarget() const { return target_; }  //!< [rad^2] N sigma^2, each angle
  //! "<source>: ..." when an angle's target reached its smoothest fit (else empty).
  const std::string& warning() const { return warning_; }

 private:
  void unwrap(const Eigen::MatrixXd& values, int k, const std::string& source);
  void smooth(const std::string& source);
  void buildSlopes();
  void buildBoundary();

  std::vector<double> n1_{}, n2_{};
  Eigen::MatrixXd f_[2]{}, fx_[2]{}, fy_[2]{}, fxy_[2]{};  // unwrapped values and slopes
  Eigen::MatrixXd node_[2]{};                              // wrapped node values
  Eigen::MatrixX2d boundary_{};
  double sigma_{0.0}, target_{0.0};
  double mu_[2]{0.0, 0.0}, rss_[2]{0.0, 0.0};
  std::string warning_{};
};

}  // namespace gimbalkit
