#include "profiles/stepper_profile.h"
#include "math/format.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gimbalkit {
namespace {

__extension__ typedef unsigned __int128 Uint128;

constexpr uint64_t kMaxNanos = std::numeric_limits<uint64_t>::max();
constexpr double kNanosPerSecond = 1e9;

double seconds(uint64_t ns) { return static_cast<double>(ns) * 1e-9; }

int64_t absSteps(int64_t n) { return n < 0 ? -n : n; }
int signOf(int64_t n) { return n > 0 ? 1 : (n < 0 ? -1 : 0); }

using detail::RunGeometry;

// Where t falls in a run: inside step k (tau ns after its start) or after the run. For kLeft the
// step containing t - 0 (requires t > start when n > 0).
struct RunLocation {
  bool inStep{false};
  int64_t k{0};          // step index (inStep) or completed steps (n, after the run)
  uint64_t tau{0};       // [ns] since the start of step k
  int64_t completed{0};  // steps completed on the chosen side of t
};

RunLocation locate(const RunGeometry& g, uint64_t dt, uint64_t t, Limit limit) {
  RunLocation loc;
  const uint64_t e = t - g.start;
  const bool left = limit == Limit::kLeft && e > 0;
  const uint64_t k = left ? (e - 1) / dt : e / dt;
  if (k < static_cast<uint64_t>(g.n)) {
    loc.inStep = true;
    loc.k = static_cast<int64_t>(k);
    loc.tau = e - k * dt;
    loc.completed = loc.k;
  } else {
    loc.k = g.n;
    loc.completed = g.n;
  }
  return loc;
}

StepperKinematics runKinematics(const RunGeometry& g, uint64_t dt, double dtheta, uint64_t t,
                                Limit limit, RunLocation* where = nullptr) {
  const RunLocation loc = locate(g, dt, t, limit);
  if (where != nullptr) *where = loc;
  StepperKinematics s;
  s.stepPosition = g.positionStart + g.sign * loc.completed;
  if (!loc.inStep) {
    s.theta = g.boundaryAngle(g.n, dtheta);
    return s;
  }
  const double dtS = seconds(dt);
  const double distance = g.sign * dtheta;
  const BangBangState bb = bangBangNs(distance, dt, loc.tau, limit);
  s.thetaDot = bb.xDot;
  s.thetaDDot = bb.xDDot;
  s.moving = bb.xDDot != 0.0;
  if (bb.xDDot * distance >= 0.0) {  // accelerating half, Eq. 4c (or the left limit at t0)
    s.theta = g.boundaryAngle(loc.k, dtheta) + bb.x;
  } else {  // decelerating half, corrected Eq. 5c, from the exact time to the step's end
    const double a = 4.0 * distance / (dtS * dtS);
    const double r = seconds(dt - loc.tau);
    s.theta = g.boundaryAngle(loc.k + 1, dtheta) - 0.5 * a * r * r;
  }
  return s;
}

// n steps of dt from start end by 2^64 ns (dt > 0 when n > 0).
bool endRepresentable(uint64_t start, int64_t n, uint64_t dt) {
  return n <= 0 || static_cast<uint64_t>(n) <= (kMaxNanos - start) / dt;
}

void requireEndRepresentable(uint64_t start, int64_t n, uint64_t dt, const std::string& what) {
  if (!endRepresentable(start, n, dt)) {
    throw std::invalid_argument(what + ": " + std::to_string(n) + " steps of " +
                                std::to_string(dt) + " ns from t = " + std::to_string(start) +
                                " ns would end after the largest representable time (2^64 ns)");
  }
}

}  // namespace

// ---- StepperParams --------------------------------------------------------------------------

uint64_t StepperParams::roundNanos(const char* name, double t_s) {
  if (!std::isfinite(t_s) || t_s < 0.0 || t_s * kNanosPerSecond >= 9.2e18) {
    throw std::invalid_argument(std::string(name) + " must be a finite time in [0, 9.2e9] s, got " +
                                formatDouble(t_s));
  }
  if (t_s == 0.0) return 0;
  // t_s = M 2^shift exactly, M < 2^53; t_s * 1e9 = M * 1e9 * 2^shift, rounded in integers.
  int e = 0;
  const double m = std::frexp(t_s, &e);
  const auto mant = static_cast<uint64_t>(std::ldexp(m, 53));
  const int shift = e - 53;
  const Uint128 p = static_cast<Uint128>(mant) * 1000000000u;  // < 2^83
  if (shift >= 0) return static_cast<uint64_t>(p << shift);    // < 9.2e18 checked above
  const int s = -shift;
  if (s >= 100) return 0;  // p / 2^s < 2^-17
  const Uint128 q = p >> s;
  const Uint128 rem = p - (q << s);
  const Uint128 half = static_cast<Uint128>(1) << (s - 1);
  const bool up = rem > half || (rem == half && (q & 1u) != 0);  // ties to even, like sec2nano
  return static_cast<uint64_t>(up ? q + 1 : q);
}

StepperParams::StepperParams(double stepAngle, uint64_t stepNanos)
    : stepAngle_(stepAngle),
      stepNanos_(stepNanos),
      stepTime_(seconds(stepNanos)),
      thetaDDotMax_(4.0 * stepAngle / (stepTime_ * stepTime_)) {
  if (!std::isfinite(thetaDDotMax_)) {
    throw std::invalid_argument(
        "stepper: 4 stepAngle / stepTime^2 must be finite, got stepAngle = " +
        formatDouble(stepAngle) + " rad, stepTime = " + formatDouble(stepTime_) + " s");
  }
}

namespace {
void requirePositive(const char* name, double x, const char* unit) {
  if (!std::isfinite(x) || !(x > 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be finite and > 0 [" + unit + "], got " +
                                formatDouble(x));
  }
}
}  // namespace

StepperParams StepperParams::fromStepTime(double stepAngle, double stepTime) {
  requirePositive("stepAngle", stepAngle, "rad");
  requirePositive("stepTime", stepTime, "s");
  const uint64_t ns = roundNanos("stepTime", stepTime);
  if (ns == 0) {
    throw std::invalid_argument("stepTime must round to at least 1 ns, got " +
                                formatDouble(stepTime) + " s");
  }
  return StepperParams(stepAngle, ns);
}

StepperParams StepperParams::fromMaxAcceleration(double stepAngle, double thetaDDotMax) {
  requirePositive("stepAngle", stepAngle, "rad");
  requirePositive("thetaDDotMax", thetaDDotMax, "rad/s^2");
  const double dt = 2.0 * std::sqrt(stepAngle / thetaDDotMax);  // Eq. 2
  if (!std::isfinite(dt) || dt * kNanosPerSecond >= 9.2e18) {
    throw std::invalid_argument(
        "step time 2 sqrt(stepAngle/thetaDDotMax) must be at most 9.2e9 s, "
        "got stepAngle = " +
        formatDouble(stepAngle) + " rad, thetaDDotMax = " + formatDouble(thetaDDotMax) +
        " rad/s^2");
  }
  const uint64_t ns = roundNanos("step time 2 sqrt(stepAngle/thetaDDotMax)", dt);
  if (ns == 0) {
    throw std::invalid_argument(
        "step time 2 sqrt(stepAngle/thetaDDotMax) = " + formatDouble(dt) +
        " s must round to at least 1 ns (stepAngle = " + formatDouble(stepAngle) +
        " rad, thetaDDotMax = " + formatDouble(thetaDDotMax) + " rad/s^2)");
  }
  return StepperParams(stepAngle, ns);
}

// ---- StepperMotion --------------------------------------------------------------------------

namespace {

using detail::MotionRuns;

// Throws unless the description's fields agree with each other (see StepperMotion).
// No string is built unless it throws (a hot path: every DescribedMotion).
void requireConsistent(const StepperMotion& m, const char* who) {
  if (m.stepsRemaining < 0) {
    throw std::invalid_argument(std::string(who) + ": stepsRemaining must be >= 0, got " +
                                std::to_string(m.stepsRemaining));
  }
  if (!std::isfinite(m.thetaStepStart) || !std::isfinite(m.stepAngle)) {
    throw std::invalid_argument(std::string(who) +
                                ": thetaStepStart and stepAngle must be finite, got " +
                                formatDouble(m.thetaStepStart) + ", " + formatDouble(m.stepAngle));
  }
  const bool steps = m.stepsRemaining > 0 || m.stepsPending != 0;
  if (steps && (m.stepDuration == 0 || m.stepAngle == 0.0)) {
    throw std::invalid_argument(
        std::string(who) + ": steps need stepDuration > 0 and stepAngle != 0, got " +
        std::to_string(m.stepDuration) + " ns, " + formatDouble(m.stepAngle) + " rad");
  }
  if (!m.moving && m.stepsRemaining > 1) {
    throw std::invalid_argument(std::string(who) +
                                ": at rest, stepsRemaining must be 0 or 1, got " +
                                std::to_string(m.stepsRemaining));
  }
  if (!endRepresentable(m.stepStartTime, m.stepsRemaining, m.stepDuration)) {
    requireEndRepresentable(m.stepStartTime, m.stepsRemaining, m.stepDuration, who);
  }
}

MotionRuns motionRuns(const StepperMotion& m) {
  const char* who = "stepper motion description";
  requireConsistent(m, who);
  const uint64_t endA = m.stepStartTime + static_cast<uint64_t>(m.stepsRemaining) * m.stepDuration;
  const bool waits = m.stepsPendingStart > endA;
  if (m.stepsPending != 0 && !waits && (m.stepsRemaining == 0 || !m.moving)) {
    throw std::invalid_argument(
        std::string(who) + ": stepsPending (" + std::to_string(m.stepsPending) +
        ") needs a step in progress, or a stepsPendingStart after the "
        "end of the steps described (" +
        std::to_string(endA) +
        " ns), got stepsPendingStart = " + std::to_string(m.stepsPendingStart) + " ns");
  }
  const int64_t nB = absSteps(m.stepsPending);
  const uint64_t startB = nB > 0 && waits ? m.stepsPendingStart : endA;
  if (!endRepresentable(startB, nB, m.stepDuration)) {
    requireEndRepresentable(startB, nB, m.stepDuration, std::string(who) + " (the pending steps)");
  }
  MotionRuns r;
  const int signA = m.stepAngle > 0.0 ? 1 : (m.stepAngle < 0.0 ? -1 : 0);
  r.a.start = m.stepStartTime;
  r.a.n = m.stepsRemaining;
  r.a.sign = signA;
  r.a.base = m.thetaStepStart;
  r.a.positionStart = m.moving ? m.stepPosition : m.stepPosition - signA * m.stepsRemaining;
  r.endA = endA;
  r.b.start = startB;
  r.b.n = nB;
  r.b.sign = signOf(m.stepsPending);
  r.b.base = m.thetaStepStart;
  r.b.offset = signA * m.stepsRemaining;
  r.b.positionStart = r.a.positionStart + signA * m.stepsRemaining;
  return r;
}

// The step duration, or 1 ns when no step is described (locate() divides by it).
uint64_t durationOf(const StepperMotion& m) { return m.stepDuration == 0 ? 1 : m.stepDuration; }

}  // namespace

DescribedMotion::DescribedMotion(const StepperMotion& m) : m_(m), runs_(motionRuns(m)) {}

uint64_t DescribedMotion::endTime() const {
  return runs_.b.start + static_cast<uint64_t>(runs_.b.n) * m_.stepDuration;
}

bool DescribedMotion::inPending(uint64_t t, Limit limit) const {
  const RunGeometry& b = runs_.b;
  return b.n > 0 && (t > b.start || (t == b.start && limit == Limit::kRight));
}

StepperKinematics DescribedMotion::at(uint64_t t, Limit limit) const {
  const StepperMotion& m = m_;
  if (t < m.stepStartTime) {
    throw std::invalid_argument("stepper motion description: t = " + std::to_string(t) +
                                " ns precedes stepStartTime = " + std::to_string(m.stepStartTime) +
                                " ns");
  }
  if (t == m.stepStartTime && limit == Limit::kLeft && m.stepsRemaining > 0) {
    throw std::invalid_argument("stepper motion description: the left limit at stepStartTime (" +
                                std::to_string(t) + " ns) is not described");
  }
  const double dtheta = std::abs(m.stepAngle);
  const uint64_t dt = durationOf(m);
  return runKinematics(inPending(t, limit) ? runs_.b : runs_.a, dt, dtheta, t, limit);
}

MotionStep DescribedMotion::step(int64_t k) const {
  const double dtheta = std::abs(m_.stepAngle);
  const bool inB = k >= runs_.a.n;
  const RunGeometry& g = inB ? runs_.b : runs_.a;
  const int64_t j = inB ? k - runs_.a.n : k;
  MotionStep s;
  s.index = k;
  s.duration = m_.stepDuration;
  s.t0 = g.start + static_cast<uint64_t>(j) * m_.stepDuration;
  s.thetaStart = g.boundaryAngle(j, dtheta);
  s.thetaEnd = g.boundaryAngle(j + 1, dtheta);
  return s;
}

MotionPhase DescribedMotion::phaseAt(uint64_t t, Limit limit) const {
  MotionPhase p;
  p.theta = m_.thetaStepStart;
  if (steps() == 0 || t < m_.stepStartTime || (t == m_.stepStartTime && limit == Limit::kLeft)) {
    return p;
  }
  // Within one run the steps are back to back from its start: step j covers [j dt, (j + 1) dt]
  // of e (from the left, e > 0 here: t is after the run's start).
  const bool inB = inPending(t, limit);
  const RunGeometry& g = inB ? runs_.b : runs_.a;
  const int64_t first = inB ? runs_.a.n : 0;
  const uint64_t dt = m_.stepDuration;
  const uint64_t e = t - g.start;
  const uint64_t j = limit == Limit::kLeft ? (e - 1) / dt : e / dt;
  if (j >= static_cast<uint64_t>(g.n)) {  // after the run: at rest at its end
    if (g.n > 0) p.theta = step(first + g.n - 1).thetaEnd;
    return p;
  }
  p.moving = true;
  p.step = step(first + static_cast<int64_t>(j));
  p.tau = t - p.step.t0;
  p.theta = p.step.thetaStart;
  return p;
}

StepRange DescribedMotion::meeting(uint64_t t0, uint64_t t1) const {
  StepRange out;
  const uint64_t dt = m_.stepDuration;
  const RunGeometry* runs[2] = {&runs_.a, &runs_.b};
  int64_t first = 0;  // index of the run's first step
  bool met = false;
  for (const RunGeometry* g : runs) {
    const int64_t n = g->n;
    const int64_t base = first;
    first += n;
    if (n == 0) continue;
    const uint64_t end = g->start + static_cast<uint64_t>(n) * dt;  // representable (validated)
    if (t1 < g->start || t0 > end) continue;
    // Step j of the run meets [t0, t1] iff j dt <= t1 - start and (j + 1) dt >= t0 - start.
    const uint64_t e0 = t0 > g->start ? t0 - g->start : 0;
    const uint64_t lo = e0 / dt + (e0 % dt != 0 ? 1 : 0);  // ceil((t0 - start) / dt)
    if (!met) out.first = base + (lo == 0 ? 0 : static_cast<int64_t>(lo) - 1);
    out.last = base + std::min<int64_t>(n - 1, static_cast<int64_t>((t1 - g->start) / dt));
    met = true;
  }
  return out;
}

uint64_t motionEndTime(const StepperMotion& m) { return DescribedMotion(m).endTime(); }

StepperKinematics evaluateMotion(const StepperMotion& m, uint64_t t, Limit limit) {
  return DescribedMotion(m).at(t, limit);
}

int64_t describedSteps(const StepperMotion& m) { return DescribedMotion(m).steps(); }

MotionStep describedStep(const StepperMotion& m, int64_t k) {
  const DescribedMotion d(m);
  if (k < 0 || k >= d.steps()) {
    throw std::invalid_argument("stepper motion description: step " + std::to_string(k) +
                                " is not described (it holds " + std::to_string(d.steps()) +
                                " steps)");
  }
  return d.step(k);
}

MotionPhase motionPhaseAt(const StepperMotion& m, uint64_t t, Limit limit) {
  return DescribedMotion(m).phaseAt(t, limit);
}

StepRange stepsMeeting(const StepperMotion& m, uint64_t t0, uint64_t t1) {
  if (t1 < t0) {
    throw std::invalid_argument("stepsMeeting: need t0 <= t1, got [" + std::to_string(t0) + ", " +
                                std::to_string(t1) + "] ns");
  }
  return DescribedMotion(m).meeting(t0, t1);
}

StopPoint stopIfCommandedAt(const StepperMotion& m, uint64_t t) {
  const MotionRuns r = motionRuns(m);
  if (t < m.stepStartTime) {
    throw std::invalid_argument("stepper motion description: t = " + std::to_string(t) +
                                " ns precedes stepStartTime = " + std::to_string(m.stepStartTime) +
                                " ns");
  }
  const double dtheta = std::abs(m.stepAngle);
  const uint64_t dt = durationOf(m);
  // Between the runs (t before the pending run's start) the motor is at rest at the end of A.
  const RunGeometry& g = (r.b.n > 0 && t >= r.b.start) ? r.b : r.a;
  const RunLocation loc = locate(g, dt, t, Limit::kRight);
  StopPoint p;
  p.time = t;
  int64_t j = loc.k;
  if (loc.inStep && loc.tau != 0) {  // strictly inside step k: it finishes
    j = loc.k + 1;
    p.time = g.start + static_cast<uint64_t>(j) * dt;
  }
  p.theta = g.boundaryAngle(j, dtheta);
  p.stepPosition = g.positionStart + g.sign * j;
  return p;
}

// ---- StepperProfile -------------------------------------------------------------------------

StepperProfile::StepperProfile(const StepperParams& params, double thetaInit, uint64_t startTime)
    : params_(params), thetaInit_(thetaInit), startTime_(startTime), lastKnownTime_(startTime) {
  if (!std::isfinite(thetaInit)) {
    throw std::invalid_argument("thetaInit must be finite [rad], got " + formatDouble(thetaInit));
  }
}

int64_t StepperProfile::runAt(uint64_t t, Limit limit) const {
  const auto byStart = [](uint64_t time, const Run& r) { return time < r.start; };
  const auto before = [](const Run& r, uint64_t time) { return r.start < time; };
  const auto it = limit == Limit::kRight ? std::upper_bound(runs_.begin(), runs_.end(), t, byStart)
                                         : std::lower_bound(runs_.begin(), runs_.end(), t, before);
  return static_cast<int64_t>(it - runs_.begin()) - 1;
}

namespace {
RunGeometry geometryOf(const StepperProfile::Run& r, double thetaInit) {
  RunGeometry g;
  g.start = r.start;
  g.n = absSteps(r.steps);
  g.sign = signOf(r.steps);
  g.base = thetaInit;
  g.offset = r.positionStart;
  g.positionStart = r.positionStart;
  return g;
}
}  // namespace

namespace {

// Where a command arriving at t goes, given the last run before it (null: none): its start and
// step position, and the last run's new signed step count, or that run's removal.
struct Placement {
  uint64_t start{0};
  int64_t positionStart{0};
  int64_t lastSteps{0};
  bool removeLast{false};
};

Placement place(const StepperProfile::Run* last, uint64_t t, uint64_t dt) {
  Placement p;
  p.start = t;
  if (last == nullptr) return p;
  if (last->start > t) {  // a pending command that has not started yet: replaced, same start
    p.start = last->start;
    p.positionStart = last->positionStart;
    p.removeLast = true;
    return p;
  }
  const int64_t n = absSteps(last->steps);
  const int sign = signOf(last->steps);
  const uint64_t e = t - last->start;
  const uint64_t k = e / dt;
  p.lastSteps = last->steps;
  if (k < static_cast<uint64_t>(n)) {
    if (e % dt == 0) {  // at a boundary: the step starting now is not taken
      p.lastSteps = sign * static_cast<int64_t>(k);
    } else {  // inside step k: it finishes, the new command starts at its end
      p.lastSteps = sign * static_cast<int64_t>(k + 1);
      p.start = last->start + (k + 1) * dt;
    }
  }
  p.positionStart = last->positionStart + p.lastSteps;
  p.removeLast = last->start == p.start && p.lastSteps == 0;  // replaced at its own start
  return p;
}

std::string nanos(uint64_t t) { return std::to_string(t) + " ns"; }

}  // namespace

void StepperProfile::command(int steps, uint64_t t) { schedule(steps, t, t); }

void StepperProfile::requireInOrder(const std::string& who, uint64_t now, uint64_t at) const {
  if (now < lastKnownTime_) {
    const std::string previous = nanos(lastKnownTime_) +
                                 " (the previous command's, or the start time " +
                                 nanos(startTime_) + ")";
    throw std::invalid_argument(who + ": commands must become known in time order, got " +
                                "one before " + previous);
  }
  if (discarded_ && now < discardedBefore_) {
    throw std::invalid_argument(who + ": precedes the history kept (discarded before " +
                                nanos(discardedBefore_) + ")");
  }
  if (at < now) {
    throw std::invalid_argument(who +
                                ": the arrival must not precede the time the command is "
                                "known (nor, therefore, the previous command's arrival)");
  }
}

void StepperProfile::schedule(int steps, uint64_t now, uint64_t at) {
  const std::string who = "stepper command of " + std::to_string(steps) +
                          " steps known at t = " + nanos(now) + ", arriving at " + nanos(at);
  requireInOrder(who, now, at);
  // A command still waiting for its arrival is withdrawn: the run before it as it was.
  const bool withdrawing = waitingAt(now);
  const Run* last = nullptr;
  if (withdrawing) {
    if (waiting_.hadRun) last = &waiting_.runBefore;
  } else if (!runs_.empty()) {
    last = &runs_.back();
  }
  if (last != nullptr && last->start > now && last->steps != 0 && at > last->start) {
    throw std::invalid_argument(
        who + ": an earlier command is pending until it starts at " + nanos(last->start) +
        " (the end of the step in progress); arriving after that start would leave three runs "
        "to describe, more than a StepperMotion holds: tag it at or before " +
        nanos(last->start) + ", or make it known once that command has started");
  }
  const uint64_t dt = params_.stepNanos();
  const Placement p = place(last, at, dt);
  requireEndRepresentable(p.start, absSteps(static_cast<int64_t>(steps)), dt, who);

  Waiting next;
  next.active = at > now;
  next.arrival = at;
  next.hadRun = last != nullptr;
  next.removedRun = p.removeLast;
  if (next.hadRun) next.runBefore = *last;
  if (withdrawing) withdraw();
  if (next.hadRun) {  // runs_.back() is that run now
    if (p.removeLast) {
      runs_.pop_back();
    } else {
      runs_.back().steps = p.lastSteps;
    }
  }
  runs_.push_back(Run{p.start, steps, static_cast<int64_t>(steps), p.positionStart});
  lastKnownTime_ = now;
  waiting_ = next;
}

void StepperProfile::withdraw() {
  const Waiting w = waiting_;
  waiting_ = Waiting{};
  runs_.pop_back();  // the waiting command's run
  if (!w.hadRun) return;
  if (w.removedRun) {
    runs_.push_back(w.runBefore);
  } else {
    runs_.back() = w.runBefore;
  }
}

int64_t StepperProfile::nextRunWithSteps(int64_t i) const {
  for (auto j = static_cast<std::size_t>(i + 1); j < runs_.size(); ++j) {
    if (runs_[j].steps != 0) return static_cast<int64_t>(j);
  }
  return -1;
}

namespace {
void requireKept(bool discarded, uint64_t discardedBefore, uint64_t t, Limit limit) {
  if (discarded && (t < discardedBefore || (t == discardedBefore && limit == Limit::kLeft))) {
    throw std::invalid_argument("stepper profile: t = " + std::to_string(t) +
                                " ns precedes the history kept (discarded before " +
                                std::to_string(discardedBefore) + " ns)");
  }
}
}  // namespace

StepperState StepperProfile::evaluate(uint64_t t, Limit limit) const {
  requireKept(discarded_, discardedBefore_, t, limit);
  StepperState s;
  s.theta = thetaInit_;
  const int64_t i = runAt(t, limit);
  if (i < 0) return s;
  const Run& run = runs_[static_cast<size_t>(i)];
  RunLocation loc;
  static_cast<StepperKinematics&>(s) = runKinematics(
      geometryOf(run, thetaInit_), params_.stepNanos(), params_.stepAngle(), t, limit, &loc);
  s.stepsCommanded = run.commanded;
  s.stepCount = static_cast<int>(signOf(run.steps) * loc.completed);
  return s;
}

StepDescription StepperProfile::step(uint64_t t) const {
  requireKept(discarded_, discardedBefore_, t, Limit::kRight);
  const uint64_t dt = params_.stepNanos();
  const double dtheta = params_.stepAngle();
  StepDescription d;
  auto fill = [&](const Run& run, int64_t k) {
    const RunGeometry g = geometryOf(run, thetaInit_);
    d.t0 = run.start + static_cast<uint64_t>(k) * dt;
    d.tf = d.t0 + dt;
    d.ts = static_cast<double>(d.t0) + 0.5 * static_cast<double>(dt);
    d.theta0 = g.boundaryAngle(k, dtheta);
    d.thetaRef = g.boundaryAngle(k + 1, dtheta);
    d.direction = g.sign;
  };
  int64_t i = runAt(t, Limit::kRight);
  if (i >= 0) {
    const Run& run = runs_[static_cast<size_t>(i)];
    const RunLocation loc = locate(geometryOf(run, thetaInit_), dt, t, Limit::kRight);
    if (loc.inStep) {
      fill(run, loc.k);
      d.inProgress = true;
      return d;
    }
  }
  for (; i >= 0; --i) {  // the last step taken: last step of the latest run with steps
    const Run& run = runs_[static_cast<size_t>(i)];
    if (run.steps != 0) {
      fill(run, absSteps(run.steps) - 1);
      return d;
    }
  }
  d.t0 = d.tf = startTime_;
  d.ts = static_cast<double>(startTime_);
  d.theta0 = d.thetaRef = thetaInit_;
  return d;
}

int64_t StepperProfile::stepsRemaining(uint64_t t) const {
  requireKept(discarded_, discardedBefore_, t, Limit::kRight);
  const int64_t i = runAt(t, Limit::kRight);
  if (i < 0) return 0;
  const Run& run = runs_[static_cast<size_t>(i)];
  const RunLocation loc =
      locate(geometryOf(run, thetaInit_), params_.stepNanos(), t, Limit::kRight);
  return loc.inStep ? absSteps(run.steps) - loc.k : 0;
}

StepperMotion StepperProfile::describe(uint64_t t) const {
  if (t < lastKnownTime_) {
    throw std::invalid_argument("stepper profile: describe(t = " + nanos(t) +
                                ") precedes the time the latest command became known (" +
                                nanos(lastKnownTime_) + ")");
  }
  const StepperState s = evaluate(t, Limit::kRight);
  const StepDescription d = step(t);
  StepperMotion m;
  m.stepPosition = s.stepPosition;
  m.moving = s.moving;
  m.stepDuration = params_.stepNanos();
  m.stepStartTime = d.t0;
  m.thetaStepStart = d.theta0;
  if (d.direction != 0) {
    m.stepAngle = d.direction * params_.stepAngle();
    m.stepsRemaining = d.inProgress ? stepsRemaining(t) : 1;
  }
  // The next command with steps: pending after the step in progress, or waiting for its time.
  if (runs_.empty() || runs_.back().start <= t) return m;  // every run has started
  const int64_t next = nextRunWithSteps(runAt(t, Limit::kRight));
  if (next < 0) return m;
  const Run& b = runs_[static_cast<std::size_t>(next)];
  m.stepsPending = b.steps;
  if (d.direction == 0) m.stepAngle = signOf(b.steps) * params_.stepAngle();  // no step taken
  const uint64_t endA = m.stepStartTime + static_cast<uint64_t>(m.stepsRemaining) * m.stepDuration;
  if (b.start != endA) m.stepsPendingStart = b.start;
  return m;
}

uint64_t StepperProfile::motionEndTime() const {
  if (runs_.empty()) return startTime_;
  const Run& last = runs_.back();
  return last.start + static_cast<uint64_t>(absSteps(last.steps)) * params_.stepNanos();
}

void StepperProfile::discardBefore(uint64_t t) {
  const int64_t i = runAt(t, Limit::kRight);
  if (i < 0) return;
  int64_t j = i;
  while (j >= 0 && runs_[static_cast<size_t>(j)].steps == 0) --j;
  const int64_t keep = j >= 0 ? std::min(i, j) : i;
  runs_.erase(runs_.begin(), runs_.begin() + keep);
  if (!discarded_ || t > discardedBefore_) discardedBefore_ = t;
  discarded_ = true;
}

}  // namespace gimbalkit
