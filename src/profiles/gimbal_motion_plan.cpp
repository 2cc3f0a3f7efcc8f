#include "profiles/gimbal_motion_plan.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "math/format.h"

namespace gimbalkit {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// Cell index a of theta with nodes[a] <= theta < nodes[a + 1], clamped to [0, n - 2].
int containingCell(const std::vector<double>& nodes, double theta) {
  const int n = static_cast<int>(nodes.size());
  const int k =
      static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), theta) - nodes.begin()) - 1;
  return std::clamp(k, 0, n - 2);
}

// The cell that motion from theta towards direction enters: at a node (within kCrossingNodeSnap)
// the cell on that side, else the containing cell.
int enteredCell(const std::vector<double>& nodes, double theta, int direction) {
  const int n = static_cast<int>(nodes.size());
  const int k = containingCell(nodes, theta);
  int on = -1;
  if (std::abs(theta - nodes[static_cast<std::size_t>(k)]) <= kCrossingNodeSnap) {
    on = k;
  } else if (std::abs(nodes[static_cast<std::size_t>(k) + 1] - theta) <= kCrossingNodeSnap) {
    on = k + 1;
  }
  if (on < 0) return k;
  return std::clamp(direction > 0 ? on : on - 1, 0, n - 2);
}

// A step in the plan of a cubic table: the bang-bang with theta and thetaDot the same double
// from both sides of every breakpoint (at the switch both take the first half's formula, at the
// end theta is thetaEnd itself, as at rest after it); only thetaDDot has one-sided limits.
void smoothStepAt(const PlannedStep& s, double t, Limit limit, double& theta, double& thetaDot,
                  double& thetaDDot) {
  const double d = s.thetaEnd - s.thetaStart;
  const BangBangState x = bangBangAt(d, s.t0, s.tf, t, limit);
  const BangBangState y = t == s.ts ? bangBangAt(d, s.t0, s.tf, t, Limit::kLeft) : x;
  theta = t == s.tf ? s.thetaEnd : s.thetaStart + y.x;
  thetaDot = y.xDot;
  thetaDDot = x.xDDot;
}

double angleAt(const StepperMotion& m, uint64_t t) {
  const MotionPhase p = motionPhaseAt(m, t, Limit::kRight);
  if (!p.moving) return p.theta;
  return p.step.thetaStart +
         bangBangNs(p.step.thetaEnd - p.step.thetaStart, p.step.duration, p.tau, Limit::kRight).x;
}

void fnv(uint64_t& h, const void* data, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= b[i];
    h *= 1099511628211ull;
  }
}

}  // namespace

GimbalMotionPlan::GimbalMotionPlan(std::shared_ptr<const LookupTable> table,
                                   GimbalKinematics kinematics, const StepperMotion& m1,
                                   const StepperMotion& m2, uint64_t origin, uint64_t from,
                                   uint64_t until, bool clampToTable)
    : table_(std::move(table)), kinematics_(kinematics), origin_(origin), clamp_(clampToTable) {
  if (!table_) throw std::invalid_argument("GimbalMotionPlan: table must be set (a LookupTable)");
  smooth_ = kinematics == GimbalKinematics::kTable && table_->spline() != nullptr;
  if (kinematics != GimbalKinematics::kStepGeodesic && kinematics != GimbalKinematics::kTable) {
    throw std::invalid_argument(
        "GimbalMotionPlan: kinematics must be kStepGeodesic (0) or kTable "
        "(1), got " +
        std::to_string(static_cast<int>(kinematics)));
  }
  if (from > until) {
    throw std::invalid_argument("GimbalMotionPlan: need from <= until, got [" + formatNanos(from) +
                                ", " + formatNanos(until) + "] s");
  }
  const bool geodesic = kinematics == GimbalKinematics::kStepGeodesic;
  if (geodesic) {
    try {
      requireSequential(m1, m2);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string(e.what()) +
                                  " (or use the table kinematics, GimbalKinematics::kTable, "
                                  "which moves both motors at once)");
    }
  }
  const StepperMotion* ms[2] = {&m1, &m2};
  const LookupTable& tab = *table_;
  int lo[2] = {0, 0}, hi[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const StepperMotion& m = *ms[k];
    const std::vector<double>& nodes = k == 0 ? tab.motor1Nodes() : tab.motor2Nodes();
    MotorPlan& mp = motors_[k];
    const StepRange range = stepsMeeting(m, from, until);
    mp.restTheta = range.count() > 0 ? describedStep(m, range.first).thetaStart
                                     : motionPhaseAt(m, from, Limit::kRight).theta;
    lo[k] = hi[k] = containingCell(nodes, mp.restTheta);
    for (int64_t i = range.first; i <= range.last; ++i) {
      const MotionStep s = describedStep(m, i);
      PlannedStep p;
      p.t0_ns = s.t0;
      p.tf_ns = s.tf();
      p.t0 = local(s.t0);
      p.tf = local(s.tf());
      p.ts = 0.5 * (p.t0 + p.tf);
      p.thetaStart = s.thetaStart;
      p.thetaEnd = s.thetaEnd;
      p.direction = s.thetaEnd >= s.thetaStart ? 1 : -1;
      if (geodesic) {
        const StepperMotion& other = *ms[1 - k];
        const double otherTheta = motionPhaseAt(other, s.t0 + s.duration / 2, Limit::kRight).theta;
        p.segment = stepSegment(tab, k + 1, s.thetaStart, s.thetaEnd, otherTheta, p.t0, p.tf - p.t0,
                                clamp_);
        p.segment.tf = p.tf;  // the local end exactly
        p.beta_P0M = dcmToEp(p.segment.dcm_P0M);
      } else {
        p.cellStart = enteredCell(nodes, s.thetaStart, p.direction);
        for (const NodeCrossing& c :
             stepNodeCrossings(nodes, s.thetaStart, s.thetaEnd, s.duration)) {
          p.crossings.push_back(p.t0 + c.tau);
          p.crossingTaus.push_back(c.tau);
        }
        const int last =
            std::clamp(p.cellStart + p.direction * static_cast<int>(p.crossings.size()), 0,
                       static_cast<int>(nodes.size()) - 2);
        // At rest after the step, the cell containing its end angle (motorAt's choice); a cubic
        // table's plan takes the containing cell all along (smooth_), its start's included.
        const int rest = containingCell(nodes, s.thetaEnd);
        const int start = smooth_ ? containingCell(nodes, s.thetaStart) : p.cellStart;
        lo[k] = std::min({lo[k], p.cellStart, last, rest, start});
        hi[k] = std::max({hi[k], p.cellStart, last, rest, start});
      }
      mp.steps.push_back(std::move(p));
    }
  }
  if (!geodesic) {
    cellA0_ = lo[0];
    cellB0_ = lo[1];
    cellsA_ = hi[0] - lo[0] + 1;
    cellsB_ = hi[1] - lo[1] + 1;
    const TableSpline* spline = tab.spline();
    const auto count = static_cast<std::size_t>(cellsA_ * cellsB_);
    if (spline) {
      splineCells_.reserve(count);
    } else {
      cells_.reserve(count);
    }
    for (int a = lo[0]; a <= hi[0]; ++a) {
      for (int b = lo[1]; b <= hi[1]; ++b) {
        if (spline) {
          splineCells_.push_back(spline->cell(a, b));
        } else {
          cells_.push_back(tableCell(tab, a, b));
        }
      }
    }
  }
}

void GimbalMotionPlan::rebase(uint64_t origin) {
  origin_ = origin;
  for (MotorPlan& mp : motors_) {
    for (PlannedStep& p : mp.steps) {
      p.t0 = local(p.t0_ns);
      p.tf = local(p.tf_ns);
      p.ts = 0.5 * (p.t0 + p.tf);
      p.segment.t0 = p.t0;
      p.segment.tf = p.tf;
      for (std::size_t j = 0; j < p.crossings.size(); ++j)
        p.crossings[j] = p.t0 + p.crossingTaus[j];
    }
  }
}

double GimbalMotionPlan::local(uint64_t t) const {
  return t >= origin_ ? static_cast<double>(t - origin_) * 1e-9
                      : -(static_cast<double>(origin_ - t) * 1e-9);
}

std::size_t GimbalMotionPlan::cellIndex(int a, int b) const {
  const int i = a - cellA0_, j = b - cellB0_;
  if (i < 0 || i >= cellsA_ || j < 0 || j >= cellsB_) {
    throw std::logic_error("GimbalMotionPlan: cell (" + std::to_string(a) + ", " +
                           std::to_string(b) + ") outside the planned window's cells");
  }
  return static_cast<std::size_t>(i * cellsB_ + j);
}

void GimbalMotionPlan::motorAt(int k, double t, Limit limit, double& theta, double& thetaDot,
                               double& thetaDDot, int& cellIndex, const PlannedStep*& step) const {
  const MotorPlan& mp = motors_[k];
  const bool right = limit == Limit::kRight;
  const std::vector<double>& nodes = k == 0 ? table_->motor1Nodes() : table_->motor2Nodes();
  step = nullptr;
  // The last step that has started at t (at its start only from the right).
  for (const PlannedStep& s : mp.steps) {
    if (s.t0 < t || (s.t0 == t && right)) {
      step = &s;
    } else {
      break;
    }
  }
  thetaDot = thetaDDot = 0.0;
  if (step == nullptr) {
    theta = mp.restTheta;
    cellIndex = containingCell(nodes, theta);
  } else if (t > step->tf || (t == step->tf && right)) {
    theta = step->thetaEnd;
    cellIndex = containingCell(nodes, theta);
    step = nullptr;
  } else {
    if (smooth_) {
      smoothStepAt(*step, t, limit, theta, thetaDot, thetaDDot);
      cellIndex = containingCell(nodes, theta);
    } else {
      const BangBangState x =
          bangBangAt(step->thetaEnd - step->thetaStart, step->t0, step->tf, t, limit);
      theta = step->thetaStart + x.x;
      thetaDot = x.xDot;
      thetaDDot = x.xDDot;
      int crossed = 0;
      for (double c : step->crossings) {
        if (c < t || (c == t && right)) ++crossed;
      }
      cellIndex = std::clamp(step->cellStart + step->direction * crossed, 0,
                             static_cast<int>(nodes.size()) - 2);
    }
  }
  const double front = nodes.front(), back = nodes.back();
  if (theta < front - kTableEdgeTol || theta > back + kTableEdgeTol) {
    if (!clamp_) {
      throw std::invalid_argument(
          "motor " + std::to_string(k + 1) + " angle " + formatConverted(theta * kRadToDeg) +
          " deg at local t = " + formatDouble(t) + " s leaves the table's range [" +
          formatConverted(front * kRadToDeg) + ", " + formatConverted(back * kRadToDeg) +
          "] deg (" + table_->source() + ")");
    }
    theta = std::clamp(theta, front, back);  // a hard stop: held at the edge
    thetaDot = thetaDDot = 0.0;
  }
}

GimbalMotionState GimbalMotionPlan::at(double t, Limit limit) const {
  MotorPairKinematics m;
  int cells[2] = {0, 0};
  const PlannedStep* steps[2] = {nullptr, nullptr};
  for (int k = 0; k < 2; ++k) {
    motorAt(k, t, limit, m.theta[k], m.thetaDot[k], m.thetaDDot[k], cells[k], steps[k]);
  }
  if (kinematics_ == GimbalKinematics::kTable) {
    const std::size_t c = cellIndex(cells[0], cells[1]);
    if (!splineCells_.empty()) {
      return tableMotion(splineEpPartials(splineCells_[c], table_->eulerI(), table_->eulerJ(),
                                          m.theta[0], m.theta[1]),
                         m);
    }
    return tableMotion(cellEpPartials(cells_[c], m.theta[0], m.theta[1]), m);
  }
  GimbalMotionState s;
  s.motors = m;
  const int k = steps[0] != nullptr ? 0 : (steps[1] != nullptr ? 1 : -1);
  if (k < 0) {
    s.rotation.dcm_PM = table_->dcm(m.theta[0], m.theta[1], clamp_);
    s.rotation.sigma_PM = dcmToMrpUnchecked(s.rotation.dcm_PM);
    return s;
  }
  const PlannedStep& st = *steps[k];
  s.rotation =
      rotateAlong(st.segment, st.beta_P0M, bangBangAt(st.segment.phiRef, st.t0, st.tf, t, limit));
  const Vec3 J = (st.segment.phiRef / (st.thetaEnd - st.thetaStart)) * st.segment.axis_P;
  (k == 0 ? s.J1_P : s.J2_P) = J;
  return s;
}

void GimbalMotionPlan::breakpoints(double t0, double t1, std::vector<double>& out) const {
  const std::size_t first = out.size();
  for (const MotorPlan& mp : motors_) {
    for (const PlannedStep& s : mp.steps) {
      if (s.tf <= t0 || s.t0 >= t1) continue;
      for (double b : {s.t0, s.ts, s.tf}) {
        if (b > t0 && b < t1) out.push_back(b);
      }
      for (double b : s.crossings) {
        if (b > t0 && b < t1) out.push_back(b);
      }
    }
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(first), out.end()), out.end());
}

GimbalMotionState evaluateGimbalMotion(std::shared_ptr<const LookupTable> table,
                                       GimbalKinematics kinematics, const StepperMotion& m1,
                                       const StepperMotion& m2, uint64_t t, Limit limit,
                                       bool clampToTable) {
  const GimbalMotionPlan plan(std::move(table), kinematics, m1, m2, t, t, t, clampToTable);
  return plan.at(0.0, limit);
}

std::optional<std::string> findTableLimitViolation(const LookupTable& table,
                                                   const StepperMotion& m1, const StepperMotion& m2,
                                                   const TipTiltLimits& limits) {
  limits.validate();
  std::vector<uint64_t> events;
  const StepperMotion* ms[2] = {&m1, &m2};
  for (const StepperMotion* m : ms) {
    const int64_t n = describedSteps(*m);
    for (int64_t k = 0; k < n; ++k) {  // each step's start (a rest may come before it)
      const MotionStep s = describedStep(*m, k);
      events.push_back(s.t0);
      events.push_back(s.t0 + s.duration / 2);
      events.push_back(s.tf());
    }
  }
  if (events.empty()) events.push_back(m1.stepStartTime);
  std::sort(events.begin(), events.end());
  events.erase(std::unique(events.begin(), events.end()), events.end());
  for (uint64_t t : events) {
    const double th1 = angleAt(m1, t), th2 = angleAt(m2, t);
    const std::string where = "at t = " + formatNanos(t) + " s (motors moving together)";
    if (auto v = findAngleLimitViolation(table, th1, th2, limits, where)) return v;
  }
  return std::nullopt;
}

uint64_t tableFingerprint(const LookupTable& table) {
  uint64_t h = 14695981039346656037ull;
  for (const std::vector<double>* nodes : {&table.motor1Nodes(), &table.motor2Nodes()}) {
    fnv(h, nodes->data(), nodes->size() * sizeof(double));
  }
  fnv(h, table.tipGrid().data(), static_cast<std::size_t>(table.tipGrid().size()) * sizeof(double));
  fnv(h, table.tiltGrid().data(),
      static_cast<std::size_t>(table.tiltGrid().size()) * sizeof(double));
  const int ints[3] = {table.eulerI(), table.eulerJ(), table.clamps() ? 1 : 0};
  fnv(h, ints, sizeof(ints));
  if (table.interpolation() != TableInterpolation::kSlerp) {  // slerp: the value it always had
    const int interpolation = static_cast<int>(table.interpolation());
    const double sigma = table.smoothingSigma();
    fnv(h, &interpolation, sizeof(interpolation));
    fnv(h, &sigma, sizeof(sigma));
  }
  return h;
}

}  // namespace gimbalkit
