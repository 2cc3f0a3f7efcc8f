#include "dynamics/velocity_jump.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

#include "math/format.h"

namespace gimbalkit {

namespace {

// dw, dv from the summed right-hand sides (the header's equations).
HubVelocityJump solveJump(const Vec3& R27, const Vec3& R28, double mSc, const Vec3& c_B,
                          const Mat3& ISc_B) {
  if (!std::isfinite(mSc) || !(mSc > 0.0)) {
    throw std::invalid_argument(
        "hubVelocityJump: the spacecraft mass must be finite and > 0 kg, got " + formatDouble(mSc));
  }
  const Mat3 cTilde = tilde(c_B);
  const Mat3 IScPntC_B = ISc_B + mSc * cTilde * cTilde;
  const Eigen::FullPivLU<Mat3> lu(IScPntC_B);
  if (!lu.isInvertible()) {
    throw std::invalid_argument(
        "hubVelocityJump: the spacecraft inertia about its centre of mass is singular");
  }
  HubVelocityJump j;
  j.dOmega_BN_B = lu.solve(R28 - c_B.cross(R27));
  j.dv_BN_B = R27 / mSc + c_B.cross(j.dOmega_BN_B);
  return j;
}

}  // namespace

HubVelocityJump hubVelocityJump(const PrescribedEffectorTerms& before,
                                const PrescribedEffectorTerms& after, double mBody, double mSc,
                                const Vec3& c_B, const Mat3& ISc_B) {
  const Vec3 dRPrime = after.rPrime_PcB_B - before.rPrime_PcB_B;
  const Vec3 dOmegaPB = after.omega_PB_B - before.omega_PB_B;
  const Vec3 R27 = -mBody * dRPrime;
  const Vec3 R28 = -mBody * after.r_PcB_B.cross(dRPrime) - after.IPntPc_B * dOmegaPB;
  return solveJump(R27, R28, mSc, c_B, ISc_B);
}

HubVelocityJump hubVelocityJump(const std::vector<PrescribedEffectorTerms>& before,
                                const std::vector<PrescribedEffectorTerms>& after, double mSc,
                                const Vec3& c_B, const Mat3& ISc_B) {
  if (before.size() != after.size()) {
    throw std::invalid_argument("hubVelocityJump: " + std::to_string(before.size()) +
                                " bodies before the jump but " + std::to_string(after.size()) +
                                " after: give both sides of every body");
  }
  Vec3 R27 = Vec3::Zero(), R28 = Vec3::Zero();
  for (std::size_t i = 0; i < before.size(); ++i) {
    const double m = after[i].mEff;
    const Vec3 dRPrime = after[i].rPrime_PcB_B - before[i].rPrime_PcB_B;
    const Vec3 dOmegaPB = after[i].omega_PB_B - before[i].omega_PB_B;
    R27 += -m * dRPrime;
    R28 += -m * after[i].r_PcB_B.cross(dRPrime) - after[i].IPntPc_B * dOmegaPB;
  }
  return solveJump(R27, R28, mSc, c_B, ISc_B);
}

}  // namespace gimbalkit
