// Cubic splines on a strictly increasing, possibly non-uniform grid x_0 < ... < x_{n-1}, as
// operators fixed by the grid and applied to many lines of node values (the rows or columns of a
// tensor grid, addressed with a stride):
//
// - SplineSlopes: the slopes m_k = s'(x_k) of the C2 cubic spline s interpolating y_k with
//   not-a-knot end conditions (s''' continuous at x_1 and x_{n-2}; de Boor, A Practical Guide to
//   Splines, ch. IV). With h_k = x_{k+1} - x_k and delta_k = (y_{k+1} - y_k)/h_k the slopes solve
//     row 0:      h_1 m_0 + (h_0 + h_1) m_1 = ((3 h_0 + 2 h_1) h_1 delta_0 + h_0^2 delta_1)/(h_0 +
//     h_1) row k:      h_k m_{k-1} + 2 (h_{k-1} + h_k) m_k + h_{k-1} m_{k+1}
//                   = 3 (h_k delta_{k-1} + h_{k-1} delta_k)                 (C2 at x_k, 0 < k <
//                   n-1)
//     row n-1:    (h_{n-3} + h_{n-2}) m_{n-2} + h_{n-3} m_{n-1}
//                   = (h_{n-2}^2 delta_{n-3} + (2 h_{n-3} + 3 h_{n-2}) h_{n-3} delta_{n-2})
//                     / (h_{n-3} + h_{n-2})
//   solved by the Thomas algorithm, whose pivots are positive on every grid (h_1, h_0 + h_1, then
//   more than 2 h_{k-1} + h_k, the last more than 0). n = 3 gives the parabola through the three
//   points, n = 2 the line. The spline reproduces cubics exactly; its error for a smooth function
//   is O(h^4) in value, O(h^(4-r)) in the r-th derivative.
// - DifferenceSmoother: the Whittaker-Henderson smoother of order p (4 for the table), z = S y
//   minimising
//     sum_k (z_k - y_k)^2 + lambda sum_k w_k (z[x_k, ..., x_{k+p}])^2,
//   z[...] the p-th divided differences, w_k = (x_{k+p} - x_k)/(p hMean) (so that the sum
//   approximates the integral of (z^(p))^2 on a non-uniform grid), lambda = mu hMean^(2p) with
//   hMean = (x_{n-1} - x_0)/(n - 1): mu is dimensionless, the same smoothing in grid steps on
//   any grid. (I + lambda D^T W D) is banded (half-bandwidth p), factorised once by Cholesky.
//   Polynomials of degree < p pass unchanged (no p-th difference): with p = 4 the cubics the
//   spline reproduces exactly, so the smoother does not bend a table's curvature at its edges as
//   a natural smoothing spline (z'' = 0 there) would. n <= p: no p-th difference exists and S is
//   the identity.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace gimbalkit {

class SplineSlopes {
 public:
  //! The grid x (at least 2 nodes, finite, strictly increasing; throws std::invalid_argument).
  explicit SplineSlopes(std::vector<double> x);

  //! m[k * mStride] = s'(x_k) of the spline through y[k * yStride], k = 0 .. n-1.
  void apply(const double* y, std::ptrdiff_t yStride, double* m, std::ptrdiff_t mStride) const;
  std::size_t size() const { return x_.size(); }

 private:
  std::vector<double> x_{}, h_{};
  // Thomas elimination of the rows above (n >= 4): sub-diagonal a, super-diagonal ratio c' and
  // pivot of each row.
  std::vector<double> sub_{}, supRatio_{}, pivot_{};
};

class DifferenceSmoother {
 public:
  //! The grid x (as SplineSlopes), the order p (1..8) and the dimensionless smoothing parameter
  //! mu >= 0 (finite); throws std::invalid_argument otherwise.
  DifferenceSmoother(const std::vector<double>& x, int order, double mu);

  //! z[k * zStride] = (S y)_k for y[k * yStride]; z may be y (same stride).
  void apply(const double* y, std::ptrdiff_t yStride, double* z, std::ptrdiff_t zStride) const;
  //! r = y - S y, computed as (I + lambda D^T W D)^-1 (lambda D^T W D y): without the
  //! cancellation of y - S y when the residual is small (strong smoothing of smooth values).
  void residual(const double* y, std::ptrdiff_t yStride, double* r, std::ptrdiff_t rStride) const;
  std::size_t size() const { return n_; }

 private:
  // z = (L L^T)^-1 z in place (stride zStride).
  void solve(double* z, std::ptrdiff_t zStride) const;

  std::size_t n_{0};
  std::size_t band_{0};  // half-bandwidth of D^T W D: the order
  // lambda D^T W D: pen_[k * (band_ + 1) + d] = its entry (k, k - d).
  std::vector<double> pen_{};
  // Cholesky factor L of I + lambda D^T W D: l_[k * (band_ + 1) + d] = L(k, k - d).
  std::vector<double> l_{};
};

//! H(w): maps the Hermite data (f(0), f(w), f'(0), f'(w)) of a cubic on [0, w] to its power-form
//! coefficients (c0, c1, c2, c3), p(x) = c0 + c1 x + c2 x^2 + c3 x^3 (w > 0, unchecked):
//! c2 = (3 delta - 2 f'(0) - f'(w))/w, c3 = (f'(0) + f'(w) - 2 delta)/w^2, delta = (f(w) - f(0))/w.
Eigen::Matrix4d hermiteToPower(double w);

}  // namespace gimbalkit
