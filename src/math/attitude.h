// Attitude math in Schaub & Junkins conventions (Analytical Mechanics of Space Systems, 4th ed.).
//
// A DCM [BN] maps N-frame components into B-frame components: v_B = [BN] v_N, and composition
// reads with cancelling subscripts, [FN] = [FB][BN]. Euler parameters (quaternions) are
// beta = (beta0, beta1, beta2, beta3), scalar first, with [BN] built from beta as in S&J Eq. 3.90.
// A principal rotation (Phi, e) gives [C] = cos(Phi) I - sin(Phi) [e~] + (1 - cos(Phi)) e e^T.
// MRPs are sigma = e tan(Phi/4); the short set has |sigma| <= 1.
//
// Bad input (non-finite values, a zero axis, a matrix that is not a proper rotation) throws
// std::invalid_argument naming the input and its value.
#pragma once

#include <Eigen/Core>

namespace gimbalkit {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;  // Euler parameters, scalar first
using Mat3 = Eigen::Matrix3d;

// Below this |PRV| (rad) or |sin(Phi/2)| the PRV <-> EP maps use their series branch.
constexpr double kPrvSmallAngle = 1e-8;
// A DCM must satisfy max|C^T C - I| <= kDcmOrthoTol and det(C) > 0.
constexpr double kDcmOrthoTol = 1e-9;
// A rotation axis must have a norm of at least kMinAxisNorm before it is normalised.
constexpr double kMinAxisNorm = 1e-12;
// Below this relative angle (rad) slerp interpolates the quaternion linearly (then normalises).
constexpr double kSlerpSmallAngle = 1e-10;
// dcmToEuler2 refuses a DCM whose first-rotation plane entries have a norm below this: there the
// gimbal's j axis lies along the mount's i axis and neither angle is defined.
constexpr double kEuler2Singular = 1e-12;

// ---- checks ------------------------------------------------------------------------------
// Throw std::invalid_argument("<name> ...") unless every entry is finite.
void requireFinite(const char* name, const Vec3& v);
void requireFinite(const char* name, const Vec4& v);
void requireFinite(const char* name, const Mat3& m);
// Throw unless m is a proper rotation within kDcmOrthoTol.
void requireDcm(const char* name, const Mat3& m);
// Return v / |v|; throw when |v| < kMinAxisNorm or v is not finite.
Vec3 normalizedAxis(const char* name, const Vec3& v);

// ---- cross-product matrix ----------------------------------------------------------------
// [v~] with [v~] w = v x w (paper Eq. 13 with the errata's zero lower-right entry).
Mat3 tilde(const Vec3& v);
// Inverse of tilde for the skew part: vee([v~]) = v.
Vec3 vee(const Mat3& m);

// ---- single-axis and Euler-angle DCMs ----------------------------------------------------
// C1(a), C2(a), C3(a): rotation of the frame by angle a about its axis 1, 2, 3 (S&J Eq. 3.32).
Mat3 c1(double angle);
Mat3 c2(double angle);
Mat3 c3(double angle);
// C_axis(angle) for axis in {1, 2, 3}.
Mat3 singleAxisDcm(int axis, double angle);
// Two-axis (i-j) sequence: [FM] = [C_j(b)][C_i(a)] (paper Eq. 9), i != j.
Mat3 euler2ToDcm(int i, int j, double a, double b);
// Angles (a, b) back from [FM] = [C_j(b)][C_i(a)], each in (-pi, pi] (corrected Eq. 24: for the
// (1-2) sequence a = atan2(C23, C22), b = atan2(C31, C11)). Exact for any two-axis DCM; for a
// general DCM it reads a from row j and b from column i. Throws at the singularity (see
// kEuler2Singular).
Vec2 dcmToEuler2(int i, int j, const Mat3& dcm);
// Three-axis (i-j-k) sequence, any of the twelve with i != j and j != k:
// [BN] = [C_k(angles[2])][C_j(angles[1])][C_i(angles[0])].
Mat3 euler3ToDcm(int i, int j, int k, const Vec3& angles);

// ---- principal rotation ------------------------------------------------------------------
// [C] for a rotation by phi (rad) about the unit axis e (normalised here; zero axis throws).
Mat3 principalRotationToDcm(const Vec3& axis, double phi);
// PRV gamma = Phi e <-> DCM. dcmToPrv returns Phi in [0, pi].
Mat3 prvToDcm(const Vec3& gamma);
Vec3 dcmToPrv(const Mat3& dcm);

// ---- Euler parameters --------------------------------------------------------------------
// DCM from EP (S&J Eq. 3.90); beta is normalised first (zero norm throws).
Mat3 epToDcm(const Vec4& beta);
// Sheppard's method (S&J Eq. 3.94-3.95); returns beta0 >= 0.
Vec4 dcmToEp(const Mat3& dcm);
Vec4 prvToEp(const Vec3& gamma);
// PRV of beta with Phi in [0, pi] (beta and -beta are the same attitude).
Vec3 epToPrv(const Vec4& beta);
// beta'' (x) beta': the EP of [FN] = [FB][BN] given beta' = EP[BN] and beta'' = EP[FB].
Vec4 epCompose(const Vec4& beta_FB, const Vec4& beta_BN);
// EP of [FB] = [FN][BN]^T.
Vec4 epRelative(const Vec4& beta_FN, const Vec4& beta_BN);

// ---- MRPs ---------------------------------------------------------------------------------
Mat3 mrpToDcm(const Vec3& sigma);
// Short set (|sigma| <= 1).
Vec3 dcmToMrp(const Mat3& dcm);
// dcmToMrp without the orthonormality check, for hot paths whose DCM is a product of rotations
// built here (finite by construction); anything else must use dcmToMrp.
Vec3 dcmToMrpUnchecked(const Mat3& dcm);
Vec3 epToMrp(const Vec4& beta);    // short set
Vec4 mrpToEp(const Vec3& sigma);   // beta0 >= 0 when |sigma| <= 1
Vec3 prvToMrp(const Vec3& gamma);  // short set
Vec3 mrpToPrv(const Vec3& sigma);  // Phi in [0, pi]
// Shadow set sigma_s = -sigma / |sigma|^2 (throws at sigma = 0, which has no shadow).
Vec3 mrpShadow(const Vec3& sigma);
// The shadow set when |sigma| > threshold (default 1), else sigma unchanged.
Vec3 mrpSwitch(const Vec3& sigma, double threshold = 1.0);
// MRP of [FN] = [FB][BN] (short set).
Vec3 mrpCompose(const Vec3& sigma_FB, const Vec3& sigma_BN);
// MRP of [FB] = [FN][BN]^T (short set).
Vec3 mrpRelative(const Vec3& sigma_FN, const Vec3& sigma_BN);
// [B(sigma)] = (1 - sigma^2) I + 2 [sigma~] + 2 sigma sigma^T (S&J Eq. 3.155).
Mat3 bmatMrp(const Vec3& sigma);
// sigmaDot = 1/4 [B(sigma)] omega, omega in body components.
Vec3 mrpRate(const Vec3& sigma, const Vec3& omega);

// ---- principal-rotation addition and subtraction (paper Eqs. 15-19, corrected) -----------
struct PrincipalRotation {
  Vec3 axis{Vec3::UnitX()};  // unit axis e
  double angle{0.0};         // Phi [rad]
};
// (Phi, e) of the rotation "first, then second": [C] = R(second) R(first) (corrected Eq. 19).
PrincipalRotation prvAdd(const PrincipalRotation& first, const PrincipalRotation& second);
// (Phi, e)_rel with R(final) = R(rel) R(initial) (corrected Eq. 16), Phi_rel in [0, pi].
PrincipalRotation prvSubtract(const PrincipalRotation& final_, const PrincipalRotation& initial);

// ---- interpolation -------------------------------------------------------------------------
// Spherical linear interpolation along the short geodesic: R(u Phi_rel, e_rel) [C0] with
// R(Phi_rel, e_rel) = [C1][C0]^T. u = 0 returns C0 and u = 1 returns C1 exactly; u outside
// [0, 1] extrapolates along the same geodesic.
Mat3 slerp(const Mat3& dcm0, const Mat3& dcm1, double u);

}  // namespace gimbalkit
