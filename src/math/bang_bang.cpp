#include "math/bang_bang.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gimbalkit {

BangBangState bangBang(double distance, double duration, double tau, Limit limit) {
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument("bang-bang duration must be finite and > 0, got " +
                                std::to_string(duration));
  }
  const double half = 0.5 * duration;
  const double a = 4.0 * distance / (duration * duration);
  const bool left = limit == Limit::kLeft;
  BangBangState s;
  if (tau < 0.0 || (tau == 0.0 && left)) return s;
  if (tau > duration || (tau == duration && !left)) {
    s.x = distance;
    return s;
  }
  if (tau < half || (tau == half && left)) {
    s.xDDot = a;
    s.xDot = a * tau;
    s.x = 0.5 * a * tau * tau;
  } else {
    const double r = duration - tau;  // time to the end
    s.xDDot = -a;
    s.xDot = a * r;
    s.x = distance - 0.5 * a * r * r;
  }
  return s;
}

RotationState evaluateSegment(const RotationSegment& seg, double t, Limit limit) {
  const BangBangState phi = bangBang(seg.phiRef, seg.tf - seg.t0, t - seg.t0, limit);
  RotationState out;
  out.dcm_PM = phi.x == 0.0 ? seg.dcm_P0M
                            : Mat3(principalRotationToDcm(seg.axis_P, phi.x) * seg.dcm_P0M);
  out.sigma_PM = dcmToMrp(out.dcm_PM);
  out.omega_PM_P = phi.xDot * seg.axis_P;
  out.omegaPrime_PM_P = phi.xDDot * seg.axis_P;
  return out;
}

}  // namespace gimbalkit
