#include "math/bang_bang.h"

#include "math/attitude_kernels.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gimbalkit {

BangBangState bangBangAt(double distance, double t0, double tf, double t, Limit limit) {
  const double duration = tf - t0;
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument("bang-bang duration must be finite and > 0, got " +
                                std::to_string(duration));
  }
  const double ts = 0.5 * (t0 + tf);
  const double a = 4.0 * distance / (duration * duration);
  const bool left = limit == Limit::kLeft;
  BangBangState s;
  if (t < t0 || (t == t0 && left)) return s;
  if (t > tf || (t == tf && !left)) {
    s.x = distance;
    return s;
  }
  if (t < ts || (t == ts && left)) {
    const double tau = t - t0;  // time since the start
    s.xDDot = a;
    s.xDot = a * tau;
    s.x = 0.5 * a * tau * tau;
  } else {
    const double r = tf - t;  // time to the end
    s.xDDot = -a;
    s.xDot = a * r;
    s.x = distance - 0.5 * a * r * r;
  }
  return s;
}

BangBangState bangBang(double distance, double duration, double tau, Limit limit) {
  return bangBangAt(distance, 0.0, duration, tau, limit);
}

BangBangState bangBangNs(double distance, uint64_t duration, uint64_t tau, Limit limit) {
  if (duration == 0) throw std::invalid_argument("bang-bang duration must be > 0 ns, got 0");
  const bool left = limit == Limit::kLeft;
  BangBangState s;
  if (tau == 0 && left) return s;
  if (tau > duration || (tau == duration && !left)) {
    s.x = distance;
    return s;
  }
  const double d = static_cast<double>(duration) * 1e-9;  // [s]
  const double a = 4.0 * distance / (d * d);
  // tau < duration / 2, or at it from the left; 2 tau <= 2 duration < 2^65 does not overflow
  // for tau <= duration < 2^63, and the comparison tau < duration - tau avoids it always.
  const uint64_t rest = duration - tau;
  if (tau < rest || (tau == rest && left)) {
    const double t = static_cast<double>(tau) * 1e-9;
    s.xDDot = a;
    s.xDot = a * t;
    s.x = 0.5 * a * t * t;
  } else {
    const double r = static_cast<double>(rest) * 1e-9;  // time to the end, exact in ns
    s.xDDot = -a;
    s.xDot = a * r;
    s.x = distance - 0.5 * a * r * r;
  }
  return s;
}

RotationState evaluateSegment(const RotationSegment& seg, double t, Limit limit) {
  RotationSegment unit = seg;
  unit.axis_P = normalizedAxis("segment axis_P", seg.axis_P);
  return evaluateSegment(unit, dcmToEp(seg.dcm_P0M), t, limit);
}

RotationState evaluateSegment(const RotationSegment& seg, const Vec4& beta_P0M, double t,
                              Limit limit) {
  return rotateAlong(seg, beta_P0M, bangBangAt(seg.phiRef, seg.t0, seg.tf, t, limit));
}

RotationState rotateAlong(const RotationSegment& seg, const Vec4& beta_P0M,
                          const BangBangState& phi) {
  RotationState out;
  Vec4 beta = beta_P0M;
  if (phi.x == 0.0) {
    out.dcm_PM = seg.dcm_P0M;
  } else {
    const double half = 0.5 * phi.x;
    Vec4 rel;
    rel << std::cos(half), std::sin(half) * seg.axis_P;
    beta = kernels::epCompose(rel, beta_P0M);  // unit: both factors are
    out.dcm_PM = kernels::unitEpToDcm(beta);
  }
  if (beta(0) < 0.0) beta = -beta;  // short-set MRP
  out.sigma_PM = beta.tail<3>() / (1.0 + beta(0));
  out.omega_PM_P = phi.xDot * seg.axis_P;
  out.omegaPrime_PM_P = phi.xDDot * seg.axis_P;
  return out;
}

}  // namespace gimbalkit
