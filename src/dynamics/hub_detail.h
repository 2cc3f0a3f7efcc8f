// Helpers shared by the hub dynamics' translation units (not part of the public API).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "dynamics/hub_dynamics.h"
#include "math/format.h"

namespace gimbalkit::detail {

//! -mu m r / |r|^3 (zero when mu == 0).
inline Vec3 pointMassGravity(double mu, double m, const Vec3& r) {
  if (mu == 0.0) return Vec3::Zero();
  const double rn = r.norm();
  return (-mu * m / (rn * rn * rn)) * r;
}

//! -mu m / |r| (zero when mu == 0).
inline double pointMassPotential(double mu, double m, const Vec3& r) {
  return mu == 0.0 ? 0.0 : -mu * m / r.norm();
}

//! Whether any input load (force, torque or thrust) is nonzero: without one, the thrust and
//! input-load powers are zero and need not be formed.
inline bool anyLoad(const HubInputs& in) {
  bool loads = !in.force_N.isZero(0.0) || !in.force_B.isZero(0.0) || !in.torque_B.isZero(0.0);
  for (double f : in.thrusterForces) loads = loads || f != 0.0;
  return loads;
}

inline void requireFiniteRun(const char* field, const Vec3& v, double t) {
  if (!v.allFinite()) {
    throw std::runtime_error("hub dynamics: non-finite " + std::string(field) +
                             " at t = " + formatDouble(t) + " s");
  }
}

inline void requireFiniteRun(const char* field, double v, double t) {
  if (!std::isfinite(v)) {
    throw std::runtime_error("hub dynamics: non-finite " + std::string(field) +
                             " at t = " + formatDouble(t) + " s");
  }
}

inline void requireFiniteRun(const HubState& x, double t) {
  requireFiniteRun("r_BN_N", x.r_BN_N, t);
  requireFiniteRun("v_BN_N", x.v_BN_N, t);
  requireFiniteRun("sigma_BN", x.sigma_BN, t);
  requireFiniteRun("omega_BN_B", x.omega_BN_B, t);
  requireFiniteRun("TotalAccumDV_CN_N", x.TotalAccumDV_CN_N, t);
  requireFiniteRun("TotalAccumDVBdy", x.TotalAccumDVBdy, t);
  requireFiniteRun("TotalAccumDV_BN_B", x.TotalAccumDV_BN_B, t);
  requireFiniteRun("thrustWork", x.thrustWork, t);
  requireFiniteRun("externalWork", x.externalWork, t);
  for (double w : x.actuatorWork) requireFiniteRun("actuatorWork", w, t);
}

}  // namespace gimbalkit::detail
