#include "math/cubic_spline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "math/format.h"

namespace gimbalkit {
namespace {

void requireGrid(const char* who, const std::vector<double>& x) {
  if (x.size() < 2) {
    throw std::invalid_argument(std::string(who) + ": the grid needs at least 2 nodes, got " +
                                std::to_string(x.size()));
  }
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!std::isfinite(x[k]) || (k > 0 && !(x[k] > x[k - 1]))) {
      throw std::invalid_argument(std::string(who) + ": x[" + std::to_string(k) +
                                  "] = " + formatDouble(x[k]) +
                                  " must be finite and greater than the previous node");
    }
  }
}

}  // namespace

SplineSlopes::SplineSlopes(std::vector<double> x) : x_(std::move(x)) {
  requireGrid("SplineSlopes", x_);
  const std::size_t n = x_.size();
  h_.resize(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) h_[k] = x_[k + 1] - x_[k];
  if (n < 4) return;
  // Rows of the file comment: sub-diagonal a_k, diagonal b_k, super-diagonal c_k.
  std::vector<double> a(n, 0.0), b(n, 0.0), c(n, 0.0);
  b[0] = h_[1];
  c[0] = h_[0] + h_[1];
  for (std::size_t k = 1; k + 1 < n; ++k) {
    a[k] = h_[k];
    b[k] = 2.0 * (h_[k - 1] + h_[k]);
    c[k] = h_[k - 1];
  }
  a[n - 1] = h_[n - 3] + h_[n - 2];
  b[n - 1] = h_[n - 3];
  sub_ = a;
  supRatio_.assign(n, 0.0);
  pivot_.assign(n, 0.0);
  pivot_[0] = b[0];
  supRatio_[0] = c[0] / b[0];
  for (std::size_t k = 1; k < n; ++k) {
    pivot_[k] = b[k] - a[k] * supRatio_[k - 1];
    supRatio_[k] = c[k] / pivot_[k];
  }
}

void SplineSlopes::apply(const double* y, std::ptrdiff_t yStride, double* m,
                         std::ptrdiff_t mStride) const {
  const std::size_t n = x_.size();
  auto Y = [&](std::size_t k) { return y[static_cast<std::ptrdiff_t>(k) * yStride]; };
  auto M = [&](std::size_t k) -> double& { return m[static_cast<std::ptrdiff_t>(k) * mStride]; };
  auto delta = [&](std::size_t k) { return (Y(k + 1) - Y(k)) / h_[k]; };
  if (n == 2) {
    M(0) = M(1) = delta(0);
    return;
  }
  if (n == 3) {  // the parabola y0 + delta0 (x - x0) + q (x - x0)(x - x1)
    const double d0 = delta(0), q = (delta(1) - d0) / (h_[0] + h_[1]);
    M(0) = d0 - q * h_[0];
    M(1) = d0 + q * h_[0];
    M(2) = d0 + q * (h_[0] + 2.0 * h_[1]);
    return;
  }
  // Forward elimination into M (the right-hand sides divided by the pivots), then back.
  M(0) = ((3.0 * h_[0] + 2.0 * h_[1]) * h_[1] * delta(0) + h_[0] * h_[0] * delta(1)) /
         (h_[0] + h_[1]) / pivot_[0];
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double r = 3.0 * (h_[k] * delta(k - 1) + h_[k - 1] * delta(k));
    M(k) = (r - sub_[k] * M(k - 1)) / pivot_[k];
  }
  const double hA = h_[n - 3], hB = h_[n - 2];
  const double r = (hB * hB * delta(n - 3) + (2.0 * hA + 3.0 * hB) * hA * delta(n - 2)) / (hA + hB);
  M(n - 1) = (r - sub_[n - 1] * M(n - 2)) / pivot_[n - 1];
  for (std::size_t k = n - 1; k-- > 0;) M(k) -= supRatio_[k] * M(k + 1);
}

DifferenceSmoother::DifferenceSmoother(const std::vector<double>& x, int order, double mu)
    : n_(x.size()) {
  requireGrid("DifferenceSmoother", x);
  if (order < 1 || order > 8) {
    throw std::invalid_argument("DifferenceSmoother: order must be 1..8, got " +
                                std::to_string(order));
  }
  if (!(mu >= 0.0) || !std::isfinite(mu)) {
    throw std::invalid_argument("DifferenceSmoother: mu must be finite and >= 0, got " +
                                formatDouble(mu));
  }
  band_ = static_cast<std::size_t>(order);
  if (n_ <= band_) return;
  const std::size_t p = band_, w = p + 1;
  const double hMean = (x.back() - x.front()) / static_cast<double>(n_ - 1);
  const double lambda = mu * std::pow(hMean, 2.0 * static_cast<double>(p));
  // A = I + lambda sum_k w_k d_k d_k^T, a[i * w + d] = A(i, i - d).
  std::vector<double> a(n_ * w, 0.0), d(w);
  for (std::size_t i = 0; i < n_; ++i) a[i * w] = 1.0;
  for (std::size_t k = 0; k + p < n_; ++k) {
    for (std::size_t j = 0; j <= p; ++j) {  // the divided difference's weights
      double prod = 1.0;
      for (std::size_t l = 0; l <= p; ++l) {
        if (l != j) prod *= x[k + j] - x[k + l];
      }
      d[j] = 1.0 / prod;
    }
    const double wk = lambda * (x[k + p] - x[k]) / (static_cast<double>(p) * hMean);
    for (std::size_t i = 0; i <= p; ++i) {
      for (std::size_t j = 0; j <= i; ++j) a[(k + i) * w + (i - j)] += wk * d[i] * d[j];
    }
  }
  pen_ = a;
  for (std::size_t i = 0; i < n_; ++i) pen_[i * w] -= 1.0;
  // Banded Cholesky: L(i, j) = l_[i * w + (i - j)].
  l_.assign(n_ * w, 0.0);
  for (std::size_t i = 0; i < n_; ++i) {
    const std::size_t j0 = i >= p ? i - p : 0;
    for (std::size_t j = j0; j <= i; ++j) {
      double s = a[i * w + (i - j)];
      for (std::size_t k = std::max(j0, j >= p ? j - p : 0); k < j; ++k) {
        s -= l_[i * w + (i - k)] * l_[j * w + (j - k)];
      }
      l_[i * w + (i - j)] = i == j ? std::sqrt(s) : s / l_[j * w];
    }
  }
}

void DifferenceSmoother::apply(const double* y, std::ptrdiff_t yStride, double* z,
                               std::ptrdiff_t zStride) const {
  for (std::size_t k = 0; k < n_; ++k) {
    z[static_cast<std::ptrdiff_t>(k) * zStride] = y[static_cast<std::ptrdiff_t>(k) * yStride];
  }
  if (n_ > band_) solve(z, zStride);
}

void DifferenceSmoother::residual(const double* y, std::ptrdiff_t yStride, double* r,
                                  std::ptrdiff_t rStride) const {
  auto Y = [&](std::size_t k) { return y[static_cast<std::ptrdiff_t>(k) * yStride]; };
  auto R = [&](std::size_t k) -> double& { return r[static_cast<std::ptrdiff_t>(k) * rStride]; };
  if (n_ <= band_) {
    for (std::size_t k = 0; k < n_; ++k) R(k) = 0.0;
    return;
  }
  const std::size_t p = band_, w = p + 1;
  std::vector<double> py(n_, 0.0);  // lambda D^T W D y, from the symmetric band
  for (std::size_t i = 0; i < n_; ++i) {
    py[i] += pen_[i * w] * Y(i);
    for (std::size_t d = 1; d <= p && d <= i; ++d) {
      py[i] += pen_[i * w + d] * Y(i - d);
      py[i - d] += pen_[i * w + d] * Y(i);
    }
  }
  for (std::size_t k = 0; k < n_; ++k) R(k) = py[k];
  solve(r, rStride);
}

void DifferenceSmoother::solve(double* z, std::ptrdiff_t zStride) const {
  auto Z = [&](std::size_t k) -> double& { return z[static_cast<std::ptrdiff_t>(k) * zStride]; };
  const std::size_t p = band_, w = p + 1;
  for (std::size_t i = 0; i < n_; ++i) {  // L u = z
    double s = Z(i);
    for (std::size_t k = i >= p ? i - p : 0; k < i; ++k) s -= l_[i * w + (i - k)] * Z(k);
    Z(i) = s / l_[i * w];
  }
  for (std::size_t i = n_; i-- > 0;) {  // L^T z = u
    double s = Z(i);
    for (std::size_t k = i + 1; k < std::min(n_, i + w); ++k) s -= l_[k * w + (k - i)] * Z(k);
    Z(i) = s / l_[i * w];
  }
}

Eigen::Matrix4d hermiteToPower(double w) {
  const double i1 = 1.0 / w, i2 = i1 * i1, i3 = i2 * i1;
  Eigen::Matrix4d h;
  h << 1.0, 0.0, 0.0, 0.0,                  //
      0.0, 0.0, 1.0, 0.0,                   //
      -3.0 * i2, 3.0 * i2, -2.0 * i1, -i1,  //
      2.0 * i3, -2.0 * i3, i2, i2;
  return h;
}

}  // namespace gimbalkit
