#include "math/attitude.h"

#include "math/attitude_kernels.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gimbalkit {
namespace {

template <typename Derived>
std::string format(const Eigen::MatrixBase<Derived>& m) {
  std::ostringstream os;
  os.precision(17);
  os << "[";
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    if (m.cols() > 1) os << (r ? ", [" : "[");
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      os << (c ? ", " : "") << m(r, c);
    }
    if (m.cols() > 1)
      os << "]";
    else if (r + 1 < m.rows())
      os << ", ";
  }
  os << "]";
  return os.str();
}

template <typename Derived>
void requireFiniteImpl(const char* name, const Eigen::MatrixBase<Derived>& m) {
  if (!m.allFinite()) {
    throw std::invalid_argument(std::string(name) + " must be finite, got " + format(m));
  }
}

void requireAxisIndex(const char* name, int axis) {
  if (axis < 1 || axis > 3) {
    throw std::invalid_argument(std::string(name) + " must be 1, 2 or 3, got " +
                                std::to_string(axis));
  }
}

// Levi-Civita symbol for axes in {1, 2, 3}.
int leviCivita(int i, int j, int k) {
  return ((j - i + 3) % 3 == 1 && (k - j + 3) % 3 == 1) ? 1 : -1;
}

Vec4 normalizedEp(const char* name, const Vec4& beta) {
  requireFiniteImpl(name, beta);
  const double n = beta.norm();
  if (n < kMinAxisNorm) {
    throw std::invalid_argument(std::string(name) + " must have a nonzero norm, got " +
                                format(beta));
  }
  return beta / n;
}

// EP with beta0 >= 0 (the same attitude).
Vec4 shortEp(const Vec4& beta) { return beta(0) < 0.0 ? Vec4(-beta) : beta; }

}  // namespace

void requireFinite(const char* name, const Vec3& v) { requireFiniteImpl(name, v); }
void requireFinite(const char* name, const Vec4& v) { requireFiniteImpl(name, v); }
void requireFinite(const char* name, const Mat3& m) { requireFiniteImpl(name, m); }

void requireDcm(const char* name, const Mat3& m) {
  requireFiniteImpl(name, m);
  const double err = (m.transpose() * m - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (err > kDcmOrthoTol || m.determinant() <= 0.0) {
    std::ostringstream os;
    os.precision(3);
    os << name << " must be a proper orthonormal matrix (max|C^T C - I| <= " << kDcmOrthoTol
       << ", det > 0), got max|C^T C - I| = " << err << ", det = " << m.determinant() << " for "
       << format(m);
    throw std::invalid_argument(os.str());
  }
}

Vec3 normalizedAxis(const char* name, const Vec3& v) {
  requireFiniteImpl(name, v);
  const double n = v.norm();
  if (n < kMinAxisNorm) {
    throw std::invalid_argument(std::string(name) + " must have a norm of at least 1e-12, got " +
                                format(v));
  }
  return v / n;
}

Mat3 tilde(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v(2), v(1), v(2), 0.0, -v(0), -v(1), v(0), 0.0;
  return m;
}

Vec3 vee(const Mat3& m) {
  return Vec3(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)) * 0.5;
}

Mat3 c1(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 m;
  m << 1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c;
  return m;
}

Mat3 c2(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 m;
  m << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c;
  return m;
}

Mat3 c3(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 m;
  m << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

Mat3 singleAxisDcm(int axis, double angle) {
  requireAxisIndex("axis", axis);
  if (!std::isfinite(angle)) {
    throw std::invalid_argument("angle must be finite, got " + std::to_string(angle));
  }
  switch (axis) {
    case 1:
      return c1(angle);
    case 2:
      return c2(angle);
    default:
      return c3(angle);
  }
}

Mat3 euler2ToDcm(int i, int j, double a, double b) {
  requireAxisIndex("i", i);
  requireAxisIndex("j", j);
  if (i == j) {
    throw std::invalid_argument("a two-axis sequence needs i != j, got (" + std::to_string(i) +
                                "-" + std::to_string(j) + ")");
  }
  return singleAxisDcm(j, b) * singleAxisDcm(i, a);
}

Vec2 dcmToEuler2(int i, int j, const Mat3& dcm) {
  requireAxisIndex("i", i);
  requireAxisIndex("j", j);
  if (i == j) {
    throw std::invalid_argument("a two-axis sequence needs i != j, got (" + std::to_string(i) +
                                "-" + std::to_string(j) + ")");
  }
  requireFiniteImpl("dcm", dcm);
  const int k = 6 - i - j;
  const double eps = leviCivita(i, j, k);
  // Row j of C_j(b) C_i(a) is row j of C_i(a): (C_jj, C_jk) = (cos a, eps sin a).
  // Column i is column i of C_j(b): (C_ii, C_ki) = (cos b, eps sin b).
  const int I = i - 1, J = j - 1, K = k - 1;
  const double rowNorm = std::hypot(dcm(J, J), dcm(J, K));
  const double colNorm = std::hypot(dcm(I, I), dcm(K, I));
  if (rowNorm < kEuler2Singular || colNorm < kEuler2Singular) {
    std::ostringstream os;
    os.precision(17);
    os << "dcm is at the (" << i << "-" << j << ") singularity: entry (" << j << "," << i
       << ") = " << dcm(J, I) << " makes both angles undefined";
    throw std::invalid_argument(os.str());
  }
  return Vec2(std::atan2(eps * dcm(J, K), dcm(J, J)), std::atan2(eps * dcm(K, I), dcm(I, I)));
}

Mat3 euler3ToDcm(int i, int j, int k, const Vec3& angles) {
  requireAxisIndex("i", i);
  requireAxisIndex("j", j);
  requireAxisIndex("k", k);
  if (i == j || j == k) {
    throw std::invalid_argument("a three-axis sequence needs i != j and j != k, got (" +
                                std::to_string(i) + "-" + std::to_string(j) + "-" +
                                std::to_string(k) + ")");
  }
  requireFiniteImpl("angles", angles);
  return singleAxisDcm(k, angles(2)) * singleAxisDcm(j, angles(1)) * singleAxisDcm(i, angles(0));
}

Mat3 principalRotationToDcm(const Vec3& axis, double phi) {
  if (!std::isfinite(phi)) {
    throw std::invalid_argument("phi must be finite, got " + std::to_string(phi));
  }
  const Vec3 e = normalizedAxis("axis", axis);
  const double c = std::cos(phi), s = std::sin(phi);
  return c * Mat3::Identity() - s * tilde(e) + (1.0 - c) * e * e.transpose();
}

Mat3 prvToDcm(const Vec3& gamma) { return epToDcm(prvToEp(gamma)); }

Vec3 dcmToPrv(const Mat3& dcm) { return epToPrv(dcmToEp(dcm)); }

Mat3 epToDcm(const Vec4& beta) { return kernels::unitEpToDcm(normalizedEp("beta", beta)); }

namespace {

// Sheppard's method on a matrix already known to be a rotation.
Vec4 sheppard(const Mat3& c) {
  const double tr = c.trace();
  // Squares of the four EPs; the largest is the best-conditioned pivot.
  const Vec4 sq(0.25 * (1.0 + tr), 0.25 * (1.0 + 2.0 * c(0, 0) - tr),
                0.25 * (1.0 + 2.0 * c(1, 1) - tr), 0.25 * (1.0 + 2.0 * c(2, 2) - tr));
  Eigen::Index pivot = 0;
  sq.maxCoeff(&pivot);
  Vec4 b;
  const double bp = std::sqrt(std::max(sq(pivot), 0.0));
  const double q = 0.25 / bp;
  switch (pivot) {
    case 0:
      b << bp, (c(1, 2) - c(2, 1)) * q, (c(2, 0) - c(0, 2)) * q, (c(0, 1) - c(1, 0)) * q;
      break;
    case 1:
      b << (c(1, 2) - c(2, 1)) * q, bp, (c(0, 1) + c(1, 0)) * q, (c(2, 0) + c(0, 2)) * q;
      break;
    case 2:
      b << (c(2, 0) - c(0, 2)) * q, (c(0, 1) + c(1, 0)) * q, bp, (c(1, 2) + c(2, 1)) * q;
      break;
    default:
      b << (c(0, 1) - c(1, 0)) * q, (c(2, 0) + c(0, 2)) * q, (c(1, 2) + c(2, 1)) * q, bp;
      break;
  }
  return shortEp(b / b.norm());
}

}  // namespace

Vec4 dcmToEp(const Mat3& c) {
  requireDcm("dcm", c);
  return sheppard(c);
}

Vec4 prvToEp(const Vec3& gamma) {
  requireFiniteImpl("gamma", gamma);
  const double phi = gamma.norm();
  Vec4 b;
  if (phi < kPrvSmallAngle) {
    // sin(phi/2)/phi = 1/2 - phi^2/48 + O(phi^4)
    b << std::cos(0.5 * phi), gamma * (0.5 - phi * phi / 48.0);
  } else {
    b << std::cos(0.5 * phi), gamma * (std::sin(0.5 * phi) / phi);
  }
  return b;
}

Vec3 epToPrv(const Vec4& betaIn) {
  const Vec4 b = shortEp(normalizedEp("beta", betaIn));
  const Vec3 v = b.tail<3>();
  const double s = v.norm();  // sin(Phi/2)
  if (s < kPrvSmallAngle) {
    // Phi / sin(Phi/2) = 2 (1 + s^2/6) + O(s^4) with Phi = 2 asin(s)
    return v * (2.0 * (1.0 + s * s / 6.0));
  }
  const double phi = 2.0 * std::atan2(s, b(0));
  return v * (phi / s);
}

Vec4 epCompose(const Vec4& bFB, const Vec4& bBN) {
  requireFiniteImpl("beta_FB", bFB);
  requireFiniteImpl("beta_BN", bBN);
  return kernels::epCompose(bFB, bBN);
}

Vec4 epRelative(const Vec4& bFN, const Vec4& bBN) {
  Vec4 inv = bBN;
  inv.tail<3>() *= -1.0;
  return epCompose(bFN, inv);
}

Mat3 mrpToDcm(const Vec3& sigma) {
  requireFiniteImpl("sigma", sigma);
  return kernels::mrpToDcm(sigma);
}

Vec3 dcmToMrp(const Mat3& dcm) { return epToMrp(dcmToEp(dcm)); }

Vec3 dcmToMrpUnchecked(const Mat3& dcm) { return epToMrp(sheppard(dcm)); }

Vec3 epToMrp(const Vec4& beta) { return kernels::epToMrp(normalizedEp("beta", beta)); }

Vec4 mrpToEp(const Vec3& sigma) {
  requireFiniteImpl("sigma", sigma);
  return kernels::mrpToEp(sigma);
}

Vec3 prvToMrp(const Vec3& gamma) { return epToMrp(prvToEp(gamma)); }

Vec3 mrpToPrv(const Vec3& sigma) { return epToPrv(mrpToEp(sigma)); }

Vec3 mrpShadow(const Vec3& sigma) {
  requireFiniteImpl("sigma", sigma);
  const double s2 = sigma.squaredNorm();
  if (s2 == 0.0) {
    throw std::invalid_argument("sigma = [0, 0, 0] has no shadow set");
  }
  return -sigma / s2;
}

Vec3 mrpSwitch(const Vec3& sigma, double threshold) {
  requireFiniteImpl("sigma", sigma);
  if (!(threshold >= 1.0) || !std::isfinite(threshold)) {
    throw std::invalid_argument("threshold must be finite and >= 1, got " +
                                std::to_string(threshold));
  }
  return sigma.norm() > threshold ? mrpShadow(sigma) : sigma;
}

Vec3 mrpCompose(const Vec3& sFB, const Vec3& sBN) {
  return epToMrp(epCompose(mrpToEp(sFB), mrpToEp(sBN)));
}

Vec3 mrpRelative(const Vec3& sFN, const Vec3& sBN) {
  return epToMrp(epRelative(mrpToEp(sFN), mrpToEp(sBN)));
}

Mat3 bmatMrp(const Vec3& s) {
  return (1.0 - s.squaredNorm()) * Mat3::Identity() + 2.0 * tilde(s) + 2.0 * s * s.transpose();
}

Vec3 mrpRate(const Vec3& sigma, const Vec3& omega) { return kernels::mrpRate(sigma, omega); }

namespace {

PrincipalRotation checkedPrp(const char* name, const PrincipalRotation& p) {
  if (!std::isfinite(p.angle)) {
    throw std::invalid_argument(std::string(name) + ".angle must be finite, got " +
                                std::to_string(p.angle));
  }
  return PrincipalRotation{normalizedAxis(name, p.axis), p.angle};
}

// (Phi, e) from cos(Phi/2) and sin(Phi/2) e, with Phi in [0, pi] for cosHalf >= 0.
PrincipalRotation prpFromHalf(double cosHalf, const Vec3& sinHalfAxis, const Vec3& fallbackAxis) {
  const double s = sinHalfAxis.norm();
  const double phi = 2.0 * std::atan2(s, cosHalf);
  if (s < kMinAxisNorm) return PrincipalRotation{fallbackAxis, phi};
  return PrincipalRotation{sinHalfAxis / s, phi};
}

}  // namespace

PrincipalRotation prvAdd(const PrincipalRotation& firstIn, const PrincipalRotation& secondIn) {
  const PrincipalRotation p1 = checkedPrp("first", firstIn);
  const PrincipalRotation p2 = checkedPrp("second", secondIn);
  const double c1h = std::cos(0.5 * p1.angle), s1h = std::sin(0.5 * p1.angle);
  const double c2h = std::cos(0.5 * p2.angle), s2h = std::sin(0.5 * p2.angle);
  // Corrected Eq. 19a: cos(Phi/2) = c1 c2 - s1 s2 e1.e2 (the dot product inside).
  const double cosHalf = c1h * c2h - s1h * s2h * p1.axis.dot(p2.axis);
  // Eq. 19b numerator = sin(Phi/2) e.
  const Vec3 sinHalfAxis =
      c2h * s1h * p1.axis + c1h * s2h * p2.axis + s1h * s2h * p1.axis.cross(p2.axis);
  return prpFromHalf(cosHalf, sinHalfAxis, p1.axis);
}

PrincipalRotation prvSubtract(const PrincipalRotation& finalIn,
                              const PrincipalRotation& initialIn) {
  const PrincipalRotation p2 = checkedPrp("final", finalIn);
  const PrincipalRotation p1 = checkedPrp("initial", initialIn);
  const double c1h = std::cos(0.5 * p1.angle), s1h = std::sin(0.5 * p1.angle);
  const double c2h = std::cos(0.5 * p2.angle), s2h = std::sin(0.5 * p2.angle);
  // Corrected Eq. 16a: cos(Phi_rel/2) = c2 c1 + s2 s1 e2.e1.
  double cosHalf = c2h * c1h + s2h * s1h * p2.axis.dot(p1.axis);
  // Eq. 16b numerator = sin(Phi_rel/2) e_rel.
  Vec3 sinHalfAxis = c1h * s2h * p2.axis - c2h * s1h * p1.axis + s2h * s1h * p2.axis.cross(p1.axis);
  if (cosHalf < 0.0) {  // the same rotation with Phi_rel in [0, pi]
    cosHalf = -cosHalf;
    sinHalfAxis = -sinHalfAxis;
  }
  return prpFromHalf(cosHalf, sinHalfAxis, p2.axis);
}

Mat3 slerp(const Mat3& dcm0, const Mat3& dcm1, double u) {
  if (!std::isfinite(u)) {
    throw std::invalid_argument("u must be finite, got " + std::to_string(u));
  }
  requireDcm("dcm0", dcm0);
  requireDcm("dcm1", dcm1);
  if (u == 0.0) return dcm0;
  if (u == 1.0) return dcm1;
  const Vec4 rel = dcmToEp(dcm1 * dcm0.transpose());  // beta0 >= 0: the short geodesic
  const Vec3 v = rel.tail<3>();
  const double s = v.norm();
  const double phi = 2.0 * std::atan2(s, rel(0));
  if (phi < kSlerpSmallAngle) {
    Vec4 q;
    q << 1.0, u * v;
    return epToDcm(q) * dcm0;
  }
  return principalRotationToDcm(v / s, u * phi) * dcm0;
}

}  // namespace gimbalkit
