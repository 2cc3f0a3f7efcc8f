#include "profiles/gimbal_profile.h"
#include "math/format.h"
#include "profiles/table_kinematics.h"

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
  return "(" + formatConverted(a * kRadToDeg) + ", " + formatConverted(b * kRadToDeg) + ") deg";
}

const DescribedMotion& pick(int motor, const DescribedMotion& m1, const DescribedMotion& m2) {
  return motor == 1 ? m1 : m2;
}

// The other motor's angle during a step of the moving one (it rests then: sequential motion).
double otherAngle(const DescribedMotion& other, const MotionStep& step) {
  return other.phaseAt(step.t0 + step.duration / 2, Limit::kRight).theta;
}

std::string seconds(uint64_t ns) { return formatNanos(ns) + " s"; }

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
         formatConverted(limits.tipMin * kRadToDeg) + ", " +
         formatConverted(limits.tipMax * kRadToDeg) + "] deg, tilt [" +
         formatConverted(limits.tiltMin * kRadToDeg) + ", " +
         formatConverted(limits.tiltMax * kRadToDeg) + "] deg";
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

// Throws the table's own range error (naming the angle and the range) unless (theta1, theta2)
// lies in the table or is clamped.
void requireInTable(const LookupTable& table, double theta1, double theta2, bool clamp) {
  if (!clamp && !table.contains(theta1, theta2)) static_cast<void>(table.dcm(theta1, theta2));
}

// Cubic tables: omega_PM_P, omegaPrime_PM_P and the Jacobian columns of [PM](theta(t)) exactly
// (tableMotion on the spline's partials), each moving motor in the cell its motion enters (the
// sign of its rate, or of its acceleration at zero rate), a resting one in the cell containing
// its angle; a motor whose motion leaves the table at its edge contributes nothing.
GimbalMotionState splineMotorMotion(const LookupTable& table, const double theta[2],
                                    const double rate[2], const double accel[2],
                                    bool clampToTable) {
  requireInTable(table, theta[0], theta[1], clampToTable);
  MotorPairKinematics m;
  int cell[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const std::vector<double>& nodes = k == 0 ? table.motor1Nodes() : table.motor2Nodes();
    m.theta[k] = std::clamp(theta[k], nodes.front(), nodes.back());
    const double lead = rate[k] != 0.0 ? rate[k] : accel[k];
    std::size_t lo = 0;
    if (lead != 0.0 && motionCell(nodes, theta[k], lead > 0.0 ? 1 : -1, lo)) {
      m.thetaDot[k] = rate[k];
      m.thetaDDot[k] = accel[k];
    } else {
      const auto up = std::upper_bound(nodes.begin(), nodes.end(), m.theta[k]) - nodes.begin();
      lo = static_cast<std::size_t>(
          std::clamp(static_cast<int>(up) - 1, 0, static_cast<int>(nodes.size()) - 2));
    }
    cell[k] = static_cast<int>(lo);
  }
  const SplineCell c = table.spline()->cell(cell[0], cell[1]);
  return tableMotion(splineEpPartials(c, table.eulerI(), table.eulerJ(), m.theta[0], m.theta[1]),
                     m);
}

}  // namespace

namespace {
// [ns] The time spans of a description's runs of back-to-back steps (two when the pending run
// waits after a rest, else one; none without steps).
struct StepSpans {
  uint64_t t0[2]{};
  uint64_t tf[2]{};
  int count{0};
};

StepSpans stepSpans(const DescribedMotion& m) {
  StepSpans out;
  const detail::MotionRuns& r = m.runs();
  if (r.a.n > 0) {
    out.t0[0] = r.a.start;
    out.tf[0] = r.endA;
    out.count = 1;
  }
  if (r.b.n > 0) {
    if (out.count == 1 && r.b.start == r.endA) {  // back to back: one span
      out.tf[0] = m.endTime();
    } else {
      out.t0[out.count] = r.b.start;
      out.tf[out.count] = m.endTime();
      ++out.count;
    }
  }
  return out;
}
}  // namespace

void requireSequential(const DescribedMotion& m1, const DescribedMotion& m2) {
  const StepSpans a = stepSpans(m1), b = stepSpans(m2);
  for (int i = 0; i < a.count; ++i) {
    for (int j = 0; j < b.count; ++j) {
      if (std::max(a.t0[i], b.t0[j]) < std::min(a.tf[i], b.tf[j])) {
        throw std::invalid_argument(
            "motor 1 steps over [" + formatNanos(a.t0[i]) + ", " + formatNanos(a.tf[i]) +
            "] s and motor 2 over [" + formatNanos(b.t0[j]) + ", " + formatNanos(b.tf[j]) +
            "] s: the gimbal profiler supports sequential actuation only (one motor stepping at "
            "a time, as in the paper); finish one motor's command before commanding the other");
      }
    }
  }
}

void requireSequential(const StepperMotion& m1, const StepperMotion& m2) {
  requireSequential(DescribedMotion(m1), DescribedMotion(m2));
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

GimbalState evaluateGimbal(const LookupTable& table, const StepperMotion& m1,
                           const StepperMotion& m2, uint64_t t, Limit limit, bool clampToTable,
                           StepSegmentCache* cache) {
  return evaluateGimbal(table, DescribedMotion(m1), DescribedMotion(m2), t, limit, clampToTable,
                        cache);
}

GimbalState evaluateGimbal(const LookupTable& table, const DescribedMotion& m1,
                           const DescribedMotion& m2, uint64_t t, Limit limit, bool clampToTable,
                           StepSegmentCache* cache) {
  requireSequential(m1, m2);
  const MotionPhase p1 = m1.phaseAt(t, limit);
  const MotionPhase p2 = m2.phaseAt(t, limit);
  GimbalState g;
  const int i = table.eulerI(), j = table.eulerJ();
  if (p1.moving || p2.moving) {
    const int motor = p1.moving ? 1 : 2;
    const MotionPhase& p = p1.moving ? p1 : p2;
    const double otherTheta = p1.moving ? p2.theta : p1.theta;
    // In the step's local time: tau is the integer ns since its start.
    StepSegmentCache local;  // without a caller's cache: computed here
    Vec4 beta_P0M;
    const RotationSegment seg =
        (cache != nullptr ? *cache : local)
            .get(table, motor, p.step.thetaStart, p.step.thetaEnd, otherTheta, 0.0,
                 static_cast<double>(p.step.duration) * 1e-9, clampToTable, &beta_P0M);
    g.rotation = rotateAlong(seg, beta_P0M, bangBangNs(seg.phiRef, p.step.duration, p.tau, limit));
    // The motor angle from the stepper's own evaluation of the same instant.
    const double theta = pick(motor, m1, m2).at(t, limit).theta;
    g.theta1 = motor == 1 ? theta : otherTheta;
    g.theta2 = motor == 2 ? theta : otherTheta;
    g.movingMotor = motor;
    const Vec2 tt = dcmToEuler2(i, j, g.rotation.dcm_PM);
    g.tip = tt(0);
    g.tilt = tt(1);
    const Vec2 rates = euler2Rates(i, j, g.rotation.dcm_PM, g.rotation.omega_PM_P);
    g.tipDot = rates(0);
    g.tiltDot = rates(1);
  } else {
    g.theta1 = p1.theta;
    g.theta2 = p2.theta;
    g.rotation.dcm_PM = table.dcm(p1.theta, p2.theta, clampToTable);
    g.rotation.sigma_PM = dcmToMrp(g.rotation.dcm_PM);
    const Vec2 tt = table.tipTilt(p1.theta, p2.theta, clampToTable);
    g.tip = tt(0);
    g.tilt = tt(1);
  }
  return g;
}

std::vector<GimbalStep> gimbalStepsInWindow(const LookupTable& table, const StepperMotion& m1,
                                            const StepperMotion& m2, uint64_t t0, uint64_t t1,
                                            bool clampToTable, StepSegmentCache* cache) {
  return gimbalStepsInWindow(table, DescribedMotion(m1), DescribedMotion(m2), t0, t1, clampToTable,
                             cache);
}

std::vector<GimbalStep> gimbalStepsInWindow(const LookupTable& table, const DescribedMotion& m1,
                                            const DescribedMotion& m2, uint64_t t0, uint64_t t1,
                                            bool clampToTable, StepSegmentCache* cache) {
  if (t1 < t0) {
    throw std::invalid_argument("gimbalStepsInWindow: need t0 <= t1, got [" + formatNanos(t0) +
                                ", " + formatNanos(t1) + "] s");
  }
  requireSequential(m1, m2);
  StepSegmentCache local;  // without a caller's cache: computed here
  StepSegmentCache& steps = cache != nullptr ? *cache : local;
  std::vector<GimbalStep> out;
  out.reserve(4);  // a window usually holds one or two steps
  for (int motor = 1; motor <= 2; ++motor) {
    const DescribedMotion& m = pick(motor, m1, m2);
    const DescribedMotion& other = pick(3 - motor, m1, m2);
    const StepRange range = m.meeting(t0, t1);
    for (int64_t k = range.first; k <= range.last; ++k) {
      GimbalStep s;
      s.motor = motor;
      s.step = m.step(k);
      s.segment =
          steps.get(table, motor, s.step.thetaStart, s.step.thetaEnd, otherAngle(other, s.step),
                    0.0, static_cast<double>(s.step.duration) * 1e-9, clampToTable);
      out.push_back(s);
    }
  }
  // Stable insertion sort by start time: a window holds a few steps, and std::stable_sort would
  // allocate a buffer at every profiler update.
  for (std::size_t i = 1; i < out.size(); ++i) {
    for (std::size_t j = i; j > 0 && out[j].step.t0 < out[j - 1].step.t0; --j) {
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
  if (table.spline() != nullptr) {
    const double theta[2] = {theta1, theta2};
    const double rate[2] = {motor == 1 ? double(direction) : 0.0,
                            motor == 2 ? double(direction) : 0.0};
    const double accel[2] = {0.0, 0.0};
    const GimbalMotionState s = splineMotorMotion(table, theta, rate, accel, clampToTable);
    if (s.motors.thetaDot[motor - 1] == 0.0) return Vec3::Zero();  // leaves the table here
    return motor == 1 ? s.J1_P : s.J2_P;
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
  if (table.spline() != nullptr) {
    const double theta[2] = {theta1, theta2};
    const GimbalMotionState s = splineMotorMotion(table, theta, rate, accel, clampToTable);
    g.rotation.omega_PM_P = s.rotation.omega_PM_P;
    g.rotation.omegaPrime_PM_P = s.rotation.omegaPrime_PM_P;
  }
  for (int k = 0; k < 2 && table.spline() == nullptr; ++k) {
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

std::optional<std::string> findLimitViolation(const LookupTable& table, const StepperMotion& m1,
                                              const StepperMotion& m2,
                                              const TipTiltLimits& limits) {
  return findLimitViolation(table, DescribedMotion(m1), DescribedMotion(m2), limits);
}

std::optional<std::string> findLimitViolation(const LookupTable& table, const DescribedMotion& m1,
                                              const DescribedMotion& m2,
                                              const TipTiltLimits& limits) {
  requireSequential(m1, m2);
  limits.validate();
  const int i = table.eulerI(), j = table.eulerJ();
  // The configuration before the first step of either motor.
  const int64_t n1 = m1.steps(), n2 = m2.steps();
  // The first step's start (after a rest when the motor's only steps wait for their time).
  const uint64_t s1 = n1 > 0 ? m1.step(0).t0 : m1.motion().stepStartTime;
  const uint64_t s2 = n2 > 0 ? m2.step(0).t0 : m2.motion().stepStartTime;
  const uint64_t tFirst = std::min(n1 > 0 ? s1 : s2, n2 > 0 ? s2 : s1);
  {
    const double th1 = m1.phaseAt(tFirst, Limit::kLeft).theta;
    const double th2 = m2.phaseAt(tFirst, Limit::kLeft).theta;
    const std::string where = "at the start (t = " + seconds(tFirst) + ")";
    if (auto v = tableRangeViolation(table, th1, th2, where)) return v;
    if (auto v = tipTiltViolation(limits, table.tipTilt(th1, th2, true), where)) return v;
  }
  for (int motor = 1; motor <= 2; ++motor) {
    const DescribedMotion& m = pick(motor, m1, m2);
    const DescribedMotion& other = pick(3 - motor, m1, m2);
    const int64_t n = motor == 1 ? n1 : n2;
    for (int64_t k = 0; k < n; ++k) {
      const MotionStep step = m.step(k);
      const double otherTheta = otherAngle(other, step);
      const double th1 = motor == 1 ? step.thetaEnd : otherTheta;
      const double th2 = motor == 1 ? otherTheta : step.thetaEnd;
      const std::string name = "step " + std::to_string(k + 1) + " of " + std::to_string(n) +
                               " of motor " + std::to_string(motor);
      const std::string where = "at the end of " + name + " (t = " + seconds(step.tf()) + ")";
      if (auto v = tableRangeViolation(table, th1, th2, where)) return v;
      if (auto v = tipTiltViolation(limits, table.tipTilt(th1, th2, true), where)) return v;
      const RotationSegment seg =
          stepSegment(table, motor, step.thetaStart, step.thetaEnd, otherTheta, 0.0, 1.0, true);
      const Mat3 mid = principalRotationToDcm(seg.axis_P, 0.5 * seg.phiRef) * seg.dcm_P0M;
      if (auto v = tipTiltViolation(
              limits, dcmToEuler2(i, j, mid),
              "halfway through " + name + " (t = " + seconds(step.t0 + step.duration / 2) + ")")) {
        return v;
      }
    }
  }
  return std::nullopt;
}

}  // namespace gimbalkit
