#include "profiles/gimbal_profile.h"
#include "math/format.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gimbalkit {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::string degPair(double a, double b) {
  return "(" + formatDouble(a * kRadToDeg) + ", " + formatDouble(b * kRadToDeg) + ") deg";
}

const MotorMotion& pick(int motor, const MotorMotion& m1, const MotorMotion& m2) {
  return motor == 1 ? m1 : m2;
}

// Steps of m with interval meeting [t0, t1]: indices [first, last] (first > last: none).
void stepRange(const MotorMotion& m, double t0, double t1, long long& first, long long& last) {
  first = 0;
  last = -1;
  if (m.totalSteps() <= 0) return;
  const double d = m.stepDuration;
  const double lo = std::ceil((t0 - m.stepStartTime) / d - 1.0 - kStepBoundarySnap);
  const double hi = std::floor((t1 - m.stepStartTime) / d + kStepBoundarySnap);
  const double n = static_cast<double>(m.totalSteps());
  first = static_cast<long long>(std::clamp(lo, 0.0, n));
  last = static_cast<long long>(std::clamp(hi, -1.0, n - 1.0));
}

std::optional<std::string> tableRangeViolation(const LookupTable& table, double th1, double th2,
                                               const std::string& where) {
  if (table.contains(th1, th2)) return std::nullopt;
  const auto& n1 = table.motor1Nodes();
  const auto& n2 = table.motor2Nodes();
  return "motor angles " + degPair(th1, th2) + " " + where + " leave the table's range " +
         degPair(n1.front(), n1.back()) + " x " + degPair(n2.front(), n2.back()) + " (" +
         table.source() + ")";
}

std::optional<std::string> tipTiltViolation(const TipTiltLimits& limits, const Vec2& tt,
                                            const std::string& where) {
  if (limits.contains(tt(0), tt(1))) return std::nullopt;
  return "tip/tilt " + degPair(tt(0), tt(1)) + " " + where + " leaves the limits tip [" +
         formatDouble(limits.tipMin * kRadToDeg) + ", " + formatDouble(limits.tipMax * kRadToDeg) +
         "] deg, tilt [" + formatDouble(limits.tiltMin * kRadToDeg) + ", " +
         formatDouble(limits.tiltMax * kRadToDeg) + "] deg";
}

// Node index lo of the cell [nodes[lo], nodes[lo + 1]] that motion from theta towards
// direction enters (at a node within kMotorNodeSnap: the cell on that side); false when that
// motion leaves the range.
bool motionCell(const std::vector<double>& nodes, double theta, int direction, std::size_t& lo) {
  const std::size_t n = nodes.size();
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(nodes.begin(), nodes.end(), theta) - nodes.begin());
  // nodes[k - 1] <= theta < nodes[k]
  std::size_t on = n;
  if (k > 0 && theta - nodes[k - 1] <= kMotorNodeSnap) {
    on = k - 1;
  } else if (k < n && nodes[k] - theta <= kMotorNodeSnap) {
    on = k;
  }
  if (on < n) {
    if (direction > 0) {
      if (on + 1 >= n) return false;
      lo = on;
    } else {
      if (on == 0) return false;
      lo = on - 1;
    }
    return true;
  }
  if (k == 0 || k >= n) return false;  // beyond the range (clamped): the attitude is held
  lo = k - 1;
  return true;
}

}  // namespace

long long stepsInWindow(const MotorMotion& m, double t0, double t1) {
  long long first = 0, last = -1;
  stepRange(m, t0, t1, first, last);
  return last >= first ? last - first + 1 : 0;
}

void validateMotorMotion(const MotorMotion& m, const char* n) {
  if (!std::isfinite(m.stepStartTime) || !std::isfinite(m.stepDuration) ||
      !std::isfinite(m.thetaStepStart) || !std::isfinite(m.stepAngle)) {
    throw std::invalid_argument(std::string(n) +
                                ": stepStartTime, stepDuration, thetaStepStart and stepAngle "
                                "must be finite, got " +
                                formatDouble(m.stepStartTime) + ", " +
                                formatDouble(m.stepDuration) + ", " +
                                formatDouble(m.thetaStepStart) + ", " + formatDouble(m.stepAngle));
  }
  if (m.stepsRemaining < 0) {
    throw std::invalid_argument(std::string(n) + ": stepsRemaining must be >= 0, got " +
                                std::to_string(m.stepsRemaining));
  }
  if (m.totalSteps() > 0 && !(m.stepDuration > 0.0)) {
    throw std::invalid_argument(std::string(n) +
                                ": stepDuration must be > 0 while steps remain, got " +
                                formatDouble(m.stepDuration) + " s with " +
                                std::to_string(m.totalSteps()) + " steps described");
  }
  if (m.stepsPending != 0 && m.stepAngle == 0.0) {
    throw std::invalid_argument(std::string(n) + ": " + std::to_string(m.stepsPending) +
                                " steps are pending but stepAngle is 0, so their size is unknown");
  }
}

MotorPhase motorPhaseAt(const MotorMotion& m, double t, Limit limit) {
  MotorPhase p;
  p.thetaStart = p.thetaEnd = m.thetaStepStart;
  p.theta.x = m.thetaStepStart;
  if (m.totalSteps() <= 0) return p;
  const double d = m.stepDuration;
  const double x = (t - m.stepStartTime) / d;
  double k = std::floor(x);
  double r = x - k;
  if (r >= 1.0 - kStepBoundarySnap) {
    k += 1.0;
    r = 0.0;
  } else if (r <= kStepBoundarySnap) {
    r = 0.0;
  }
  if (r == 0.0 && limit == Limit::kLeft) {  // the step ending here
    k -= 1.0;
    r = 1.0;
  }
  const double n = static_cast<double>(m.totalSteps());
  if (k < 0.0 || k >= n) {
    const double rest = k < 0.0 ? m.thetaStepStart : m.finalAngle();
    p.thetaStart = p.thetaEnd = rest;
    p.theta.x = rest;
    return p;
  }
  const long long step = static_cast<long long>(k);
  p.moving = true;
  p.step = step;
  p.tau = r * d;
  p.thetaStart = m.stepStartAngle(step);
  p.thetaEnd = m.stepStartAngle(step + 1);
  p.theta = bangBang(m.angleOfStep(step), d, p.tau, limit);
  // At the step's end the angle is exactly the next step's start angle.
  p.theta.x = p.tau == d ? p.thetaEnd : p.thetaStart + p.theta.x;
  return p;
}

void requireSequential(const MotorMotion& m1, const MotorMotion& m2) {
  if (m1.totalSteps() <= 0 || m2.totalSteps() <= 0) return;
  const double overlap =
      std::min(m1.endTime(), m2.endTime()) - std::max(m1.stepStartTime, m2.stepStartTime);
  if (overlap > kStepBoundarySnap * std::min(m1.stepDuration, m2.stepDuration)) {
    throw std::invalid_argument(
        "motor 1 steps over [" + formatDouble(m1.stepStartTime) + ", " +
        formatDouble(m1.endTime()) + "] s and motor 2 over [" + formatDouble(m2.stepStartTime) +
        ", " + formatDouble(m2.endTime()) +
        "] s: the gimbal profiler supports sequential actuation only (one motor stepping at a "
        "time, as in the paper); finish one motor's command before commanding the other");
  }
}

void TipTiltLimits::validate() const {
  const std::pair<const char*, const double*> vals[] = {
      {"tipMin", &tipMin}, {"tipMax", &tipMax}, {"tiltMin", &tiltMin}, {"tiltMax", &tiltMax}};
  for (const auto& [name, v] : vals) {
    if (std::isnan(*v)) throw std::invalid_argument(std::string("limits.") + name + " is NaN");
  }
  if (!(tipMin <= tipMax)) {
    throw std::invalid_argument("limits: tipMin (" + formatDouble(tipMin) +
                                " rad) must not exceed tipMax (" + formatDouble(tipMax) + " rad)");
  }
  if (!(tiltMin <= tiltMax)) {
    throw std::invalid_argument("limits: tiltMin (" + formatDouble(tiltMin) +
                                " rad) must not exceed tiltMax (" + formatDouble(tiltMax) +
                                " rad)");
  }
}

Vec2 euler2Rates(int i, int j, const Mat3& dcm_FM, const Vec3& omega_FM_F) {
  if (i < 1 || i > 3 || j < 1 || j > 3 || i == j) {
    throw std::invalid_argument("euler2Rates: need axes i != j in {1, 2, 3}, got (" +
                                std::to_string(i) + "-" + std::to_string(j) + ")");
  }
  const int k = 6 - i - j;
  const double eps = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;  // Levi-Civita symbol of (i, j, k)
  const int I = i - 1, J = j - 1, K = k - 1;
  const Mat3& c = dcm_FM;
  const Mat3 cDot = -tilde(omega_FM_F) * c;
  const double tipDot =
      eps * (c(J, J) * cDot(J, K) - c(J, K) * cDot(J, J)) / (c(J, J) * c(J, J) + c(J, K) * c(J, K));
  const double tiltDot =
      eps * (c(I, I) * cDot(K, I) - c(K, I) * cDot(I, I)) / (c(I, I) * c(I, I) + c(K, I) * c(K, I));
  return Vec2(tipDot, tiltDot);
}

RotationSegment stepSegment(const LookupTable& table, int motor, double thetaStart, double thetaEnd,
                            double otherTheta, double t0, double duration, bool clampToTable) {
  if (motor != 1 && motor != 2) {
    throw std::invalid_argument("stepSegment: motor must be 1 or 2, got " + std::to_string(motor));
  }
  const Mat3 a = motor == 1 ? table.dcm(thetaStart, otherTheta, clampToTable)
                            : table.dcm(otherTheta, thetaStart, clampToTable);
  const Mat3 b = motor == 1 ? table.dcm(thetaEnd, otherTheta, clampToTable)
                            : table.dcm(otherTheta, thetaEnd, clampToTable);
  const Vec4 rel = dcmToEp(Mat3(b * a.transpose()));  // beta0 >= 0: the short geodesic
  const Vec3 v = rel.tail<3>();
  const double s = v.norm();
  RotationSegment seg;
  seg.t0 = t0;
  seg.tf = t0 + duration;
  seg.dcm_P0M = a;
  seg.phiRef = 2.0 * std::atan2(s, rel(0));
  seg.axis_P = s > 0.0 ? Vec3(v / s) : Vec3(Vec3::UnitX());
  return seg;
}

RotationSegment StepSegmentCache::get(const LookupTable& table, int motor, double thetaStart,
                                      double thetaEnd, double otherTheta, double t0,
                                      double duration, bool clampToTable, Vec4* beta_P0M) {
  for (const Entry& e : entries_) {
    if (e.table == &table && e.motor == motor && e.thetaStart == thetaStart &&
        e.thetaEnd == thetaEnd && e.otherTheta == otherTheta && e.clampToTable == clampToTable) {
      RotationSegment seg = e.segment;
      seg.t0 = t0;
      seg.tf = t0 + duration;
      if (beta_P0M != nullptr) *beta_P0M = e.beta_P0M;
      return seg;
    }
  }
  Entry& e = entries_[next_];
  const RotationSegment seg =
      stepSegment(table, motor, thetaStart, thetaEnd, otherTheta, t0, duration, clampToTable);
  e = Entry{&table,     motor,        thetaStart, thetaEnd,
            otherTheta, clampToTable, seg,        dcmToEp(seg.dcm_P0M)};
  next_ = (next_ + 1) % kEntries;
  if (beta_P0M != nullptr) *beta_P0M = e.beta_P0M;
  return seg;
}

void StepSegmentCache::clear() {
  entries_ = {};
  next_ = 0;
}

GimbalState evaluateGimbal(const LookupTable& table, const MotorMotion& m1, const MotorMotion& m2,
                           double t, Limit limit, bool clampToTable, StepSegmentCache* cache) {
  if (!std::isfinite(t))
    throw std::invalid_argument("evaluateGimbal: t must be finite, got " + formatDouble(t));
  validateMotorMotion(m1, "motor 1 motion");
  validateMotorMotion(m2, "motor 2 motion");
  requireSequential(m1, m2);
  const MotorPhase p1 = motorPhaseAt(m1, t, limit);
  const MotorPhase p2 = motorPhaseAt(m2, t, limit);
  GimbalState g;
  g.theta1 = p1.theta.x;
  g.theta2 = p2.theta.x;
  const int i = table.eulerI(), j = table.eulerJ();
  if (p1.moving || p2.moving) {
    const int motor = p1.moving ? 1 : 2;
    const MotorPhase& p = p1.moving ? p1 : p2;
    const MotorPhase& other = p1.moving ? p2 : p1;
    const double d = pick(motor, m1, m2).stepDuration;
    // Local time: the segment starts at 0 so that tau = 0 and tau = D are hit exactly.
    StepSegmentCache local;  // without a caller's cache: computed here
    Vec4 beta_P0M;
    const RotationSegment seg = (cache != nullptr ? *cache : local)
                                    .get(table, motor, p.thetaStart, p.thetaEnd, other.thetaStart,
                                         0.0, d, clampToTable, &beta_P0M);
    g.rotation = evaluateSegment(seg, beta_P0M, p.tau, limit);  // seg.axis_P is a unit vector
    g.movingMotor = motor;
    const Vec2 tt = dcmToEuler2(i, j, g.rotation.dcm_PM);
    g.tip = tt(0);
    g.tilt = tt(1);
    const Vec2 rates = euler2Rates(i, j, g.rotation.dcm_PM, g.rotation.omega_PM_P);
    g.tipDot = rates(0);
    g.tiltDot = rates(1);
  } else {
    g.rotation.dcm_PM = table.dcm(p1.thetaStart, p2.thetaStart, clampToTable);
    g.rotation.sigma_PM = dcmToMrp(g.rotation.dcm_PM);
    const Vec2 tt = table.tipTilt(p1.thetaStart, p2.thetaStart, clampToTable);
    g.tip = tt(0);
    g.tilt = tt(1);
  }
  return g;
}

std::vector<GimbalStep> gimbalStepsInWindow(const LookupTable& table, const MotorMotion& m1,
                                            const MotorMotion& m2, double t0, double t1,
                                            bool clampToTable, StepSegmentCache* cache) {
  if (!std::isfinite(t0) || !std::isfinite(t1) || t1 < t0) {
    throw std::invalid_argument("gimbalStepsInWindow: need finite t0 <= t1, got [" +
                                formatDouble(t0) + ", " + formatDouble(t1) + "] s");
  }
  validateMotorMotion(m1, "motor 1 motion");
  validateMotorMotion(m2, "motor 2 motion");
  requireSequential(m1, m2);
  StepSegmentCache local;  // without a caller's cache: computed here
  StepSegmentCache& steps = cache != nullptr ? *cache : local;
  std::vector<GimbalStep> out;
  out.reserve(4);  // a window usually holds one or two steps
  for (int motor = 1; motor <= 2; ++motor) {
    const MotorMotion& m = pick(motor, m1, m2);
    const MotorMotion& other = pick(3 - motor, m1, m2);
    long long first = 0, last = -1;
    stepRange(m, t0, t1, first, last);
    for (long long k = first; k <= last; ++k) {
      const double start = m.stepStartTime + static_cast<double>(k) * m.stepDuration;
      const double otherTheta = motorPhaseAt(other, start + 0.5 * m.stepDuration).thetaStart;
      GimbalStep s;
      s.motor = motor;
      s.step = k;
      s.segment = steps.get(table, motor, m.stepStartAngle(k), m.stepStartAngle(k + 1), otherTheta,
                            start, m.stepDuration, clampToTable);
      out.push_back(s);
    }
  }
  // Stable insertion sort by start time: a window holds a few steps, and std::stable_sort would
  // allocate a buffer at every profiler update.
  for (std::size_t i = 1; i < out.size(); ++i) {
    for (std::size_t j = i; j > 0 && out[j].segment.t0 < out[j - 1].segment.t0; --j) {
      std::swap(out[j], out[j - 1]);
    }
  }
  return out;
}

Vec3 tableRateAxis(const LookupTable& table, int motor, double theta1, double theta2, int direction,
                   bool clampToTable) {
  if (motor != 1 && motor != 2) {
    throw std::invalid_argument("tableRateAxis: motor must be 1 or 2, got " +
                                std::to_string(motor));
  }
  if (direction != 1 && direction != -1) {
    throw std::invalid_argument("tableRateAxis: direction must be +1 or -1, got " +
                                std::to_string(direction));
  }
  const std::vector<double>& nodes = motor == 1 ? table.motor1Nodes() : table.motor2Nodes();
  std::size_t lo = 0;
  if (!motionCell(nodes, motor == 1 ? theta1 : theta2, direction, lo)) return Vec3::Zero();
  const double nLo = nodes[lo], nHi = nodes[lo + 1];
  const Mat3 a =
      motor == 1 ? table.dcm(nLo, theta2, clampToTable) : table.dcm(theta1, nLo, clampToTable);
  const Mat3 b =
      motor == 1 ? table.dcm(nHi, theta2, clampToTable) : table.dcm(theta1, nHi, clampToTable);
  const Vec4 rel = dcmToEp(Mat3(b * a.transpose()));  // beta0 >= 0: the short geodesic
  const Vec3 v = rel.tail<3>();
  const double s = v.norm();
  if (s == 0.0) return Vec3::Zero();
  return (2.0 * std::atan2(s, rel(0)) / (nHi - nLo)) * Vec3(v / s);
}

GimbalState gimbalFromMotorStates(const LookupTable& table, double theta1, double thetaDot1,
                                  double thetaDDot1, double theta2, double thetaDot2,
                                  double thetaDDot2, bool clampToTable) {
  const std::pair<const char*, double> inputs[] = {{"theta1 [rad]", theta1},
                                                   {"thetaDot1 [rad/s]", thetaDot1},
                                                   {"thetaDDot1 [rad/s^2]", thetaDDot1},
                                                   {"theta2 [rad]", theta2},
                                                   {"thetaDot2 [rad/s]", thetaDot2},
                                                   {"thetaDDot2 [rad/s^2]", thetaDDot2}};
  for (const auto& [name, v] : inputs) {
    if (!std::isfinite(v)) {
      throw std::invalid_argument(std::string("gimbalFromMotorStates: ") + name +
                                  " must be finite, got " + formatDouble(v));
    }
  }
  if (thetaDot1 != 0.0 && thetaDot2 != 0.0) {
    throw std::invalid_argument(
        "gimbalFromMotorStates: both motors move (thetaDot1 = " + formatDouble(thetaDot1) +
        ", thetaDot2 = " + formatDouble(thetaDot2) +
        " rad/s): the gimbal profiler supports sequential actuation only (one motor stepping at "
        "a time, as in the paper); finish one motor's command before commanding the other");
  }
  GimbalState g;
  g.theta1 = theta1;
  g.theta2 = theta2;
  g.rotation.dcm_PM = table.dcm(theta1, theta2, clampToTable);
  g.rotation.sigma_PM = dcmToMrp(g.rotation.dcm_PM);
  const double rate[2] = {thetaDot1, thetaDot2};
  const double accel[2] = {thetaDDot1, thetaDDot2};
  for (int k = 0; k < 2; ++k) {
    const double lead = rate[k] != 0.0 ? rate[k] : accel[k];
    if (lead == 0.0) continue;
    const Vec3 w = tableRateAxis(table, k + 1, theta1, theta2, lead > 0.0 ? 1 : -1, clampToTable);
    g.rotation.omega_PM_P += w * rate[k];
    g.rotation.omegaPrime_PM_P += w * accel[k];
  }
  if (thetaDot1 != 0.0) {
    g.movingMotor = 1;
  } else if (thetaDot2 != 0.0) {
    g.movingMotor = 2;
  } else if (thetaDDot1 != 0.0) {
    g.movingMotor = 1;
  } else if (thetaDDot2 != 0.0) {
    g.movingMotor = 2;
  }
  const Vec2 tt = table.tipTilt(theta1, theta2, clampToTable);
  g.tip = tt(0);
  g.tilt = tt(1);
  const Vec2 rates =
      euler2Rates(table.eulerI(), table.eulerJ(), g.rotation.dcm_PM, g.rotation.omega_PM_P);
  g.tipDot = rates(0);
  g.tiltDot = rates(1);
  return g;
}

std::optional<std::string> findAngleLimitViolation(const LookupTable& table, double theta1,
                                                   double theta2, const TipTiltLimits& limits,
                                                   const std::string& where) {
  limits.validate();
  if (auto v = tableRangeViolation(table, theta1, theta2, where)) return v;
  return tipTiltViolation(limits, table.tipTilt(theta1, theta2, true), where);
}

std::optional<std::string> findLimitViolation(const LookupTable& table, const MotorMotion& m1,
                                              const MotorMotion& m2, const TipTiltLimits& limits) {
  validateMotorMotion(m1, "motor 1 motion");
  validateMotorMotion(m2, "motor 2 motion");
  requireSequential(m1, m2);
  limits.validate();
  const int i = table.eulerI(), j = table.eulerJ();
  const auto checkAngles = [&](double th1, double th2, const std::string& where) {
    return tableRangeViolation(table, th1, th2, where);
  };
  const auto checkTipTilt = [&](const Vec2& tt, const std::string& where) {
    return tipTiltViolation(limits, tt, where);
  };
  // The configuration before the first step of either motor.
  const double tFirst = std::min(m1.totalSteps() > 0 ? m1.stepStartTime : m2.stepStartTime,
                                 m2.totalSteps() > 0 ? m2.stepStartTime : m1.stepStartTime);
  {
    const double th1 = motorPhaseAt(m1, tFirst, Limit::kLeft).thetaStart;
    const double th2 = motorPhaseAt(m2, tFirst, Limit::kLeft).thetaStart;
    const std::string where = "at the start (t = " + formatDouble(tFirst) + " s)";
    if (auto v = checkAngles(th1, th2, where)) return v;
    if (auto v = checkTipTilt(table.tipTilt(th1, th2, true), where)) return v;
  }
  for (int motor = 1; motor <= 2; ++motor) {
    const MotorMotion& m = pick(motor, m1, m2);
    const MotorMotion& other = pick(3 - motor, m1, m2);
    for (long long k = 0; k < m.totalSteps(); ++k) {
      const double start = m.stepStartTime + static_cast<double>(k) * m.stepDuration;
      const double otherTheta = motorPhaseAt(other, start + 0.5 * m.stepDuration).thetaStart;
      const double th0 = m.stepStartAngle(k);
      const double thf = m.stepStartAngle(k + 1);
      const std::string where = "at the end of step " + std::to_string(k) + " of motor " +
                                std::to_string(motor) +
                                " (t = " + formatDouble(start + m.stepDuration) + " s)";
      if (auto v = motor == 1 ? checkAngles(thf, otherTheta, where)
                              : checkAngles(otherTheta, thf, where)) {
        return v;
      }
      const RotationSegment seg = stepSegment(table, motor, th0, thf, otherTheta, 0.0, 1.0, true);
      const Vec2 end =
          motor == 1 ? table.tipTilt(thf, otherTheta, true) : table.tipTilt(otherTheta, thf, true);
      if (auto v = checkTipTilt(end, where)) return v;
      const Mat3 mid = principalRotationToDcm(seg.axis_P, 0.5 * seg.phiRef) * seg.dcm_P0M;
      if (auto v = checkTipTilt(
              dcmToEuler2(i, j, mid),
              "halfway through step " + std::to_string(k) + " of motor " + std::to_string(motor) +
                  " (t = " + formatDouble(start + 0.5 * m.stepDuration) + " s)")) {
        return v;
      }
    }
  }
  return std::nullopt;
}

}  // namespace gimbalkit
