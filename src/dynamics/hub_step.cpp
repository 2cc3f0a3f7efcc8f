// hubStep (RK4 exactly coupled to the tree's prescribed motions) and HubPropagator.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "dynamics/hub_detail.h"
#include "dynamics/hub_dynamics.h"
#include "dynamics/rk4.h"
#include "math/attitude_kernels.h"
#include "math/format.h"

namespace gimbalkit {

// The vector arithmetic explicitRkStepInPlace needs (in gimbalkit, where argument-dependent lookup
// finds it): x += s * y, piecewise.
struct ScaledStepVector {
  double s;
  const HubStepVector* v;
};
inline ScaledStepVector operator*(double s, const HubStepVector& v) { return {s, &v}; }
inline HubStepVector& operator+=(HubStepVector& x, const ScaledStepVector& y) {
  x.hub += y.s * y.v->hub;
  if (x.bodies.size() != 0) x.bodies += y.s * y.v->bodies;  // empty in kExact
  return x;
}
// rk4.h's hooks in one pass each (the same roundings: x + s k, then left to right).
inline void rkAssignScaledSum(HubStepVector& out, const HubStepVector& x, double s,
                              const HubStepVector& k) {
  out.hub = x.hub + s * k.hub;
  if (x.bodies.size() != 0) out.bodies = x.bodies + s * k.bodies;
}
inline void rkAccumulate(HubStepVector& x, const std::array<double, 4>& w,
                         const std::array<HubStepVector*, 4>& k) {
  x.hub = x.hub + w[0] * k[0]->hub + w[1] * k[1]->hub + w[2] * k[2]->hub + w[3] * k[3]->hub;
  if (x.bodies.size() != 0) {
    x.bodies = x.bodies + w[0] * k[0]->bodies + w[1] * k[1]->bodies + w[2] * k[2]->bodies +
               w[3] * k[3]->bodies;
  }
}

namespace {

// Integrated vector: the hub state (21), thrustWork, externalWork in HubStepVector::hub and, in
// kSampled, each body's MRP sigma_PM integrated over the step (3 per body) in
// HubStepVector::bodies. The actuator work is summed beside it in HubStepWorkspace::work.
constexpr int kThrustWorkSlot = 21;
constexpr int kExternalWorkSlot = 22;
using HubVector = Eigen::Matrix<double, 23, 1>;

// Body i's integrated sigma_PM (kSampled).
Eigen::Ref<Vec3> sigmaOf(HubStepVector& v, std::size_t i) {
  return v.bodies.segment<3>(static_cast<Eigen::Index>(3 * i));
}
Vec3 sigmaOf(const HubStepVector& v, std::size_t i) {
  return v.bodies.segment<3>(static_cast<Eigen::Index>(3 * i));
}

void pack(const HubState& x, std::size_t n, bool sampled, HubStepVector& v,
          std::vector<double>& work) {
  const auto size = static_cast<Eigen::Index>(sampled ? 3 * n : 0);
  if (v.bodies.size() != size) v.bodies.resize(size);
  v.hub.segment<3>(0) = x.r_BN_N;
  v.hub.segment<3>(3) = x.v_BN_N;
  v.hub.segment<3>(6) = x.sigma_BN;
  v.hub.segment<3>(9) = x.omega_BN_B;
  v.hub.segment<3>(12) = x.TotalAccumDV_CN_N;
  v.hub.segment<3>(15) = x.TotalAccumDVBdy;
  v.hub.segment<3>(18) = x.TotalAccumDV_BN_B;
  v.hub(kThrustWorkSlot) = x.thrustWork;
  v.hub(kExternalWorkSlot) = x.externalWork;
  if (work.size() != n) work.resize(n);
  for (std::size_t i = 0; i < n; ++i) work[i] = x.actuatorWork.empty() ? 0.0 : x.actuatorWork[i];
}

void unpack(const HubStepVector& v, const std::vector<double>& work, HubState& x) {
  x.r_BN_N = v.hub.segment<3>(0);
  x.v_BN_N = v.hub.segment<3>(3);
  x.sigma_BN = v.hub.segment<3>(6);
  x.omega_BN_B = v.hub.segment<3>(9);
  x.TotalAccumDV_CN_N = v.hub.segment<3>(12);
  x.TotalAccumDVBdy = v.hub.segment<3>(15);
  x.TotalAccumDV_BN_B = v.hub.segment<3>(18);
  x.thrustWork = v.hub(kThrustWorkSlot);
  x.externalWork = v.hub(kExternalWorkSlot);
  x.actuatorWork = work;  // same size: no allocation
}

bool allFinite(const HubStepVector& v) { return v.hub.allFinite() && v.bodies.allFinite(); }

void requireFiniteVector(const HubStepVector& v, const std::vector<double>& work, double t) {
  HubState x;
  unpack(v, work, x);
  detail::requireFiniteRun(x, t);
}

// Whether some body's velocity differs between a and b by more than kVelocityJumpApplyTol of its
// magnitude (the jump is applied), and by more than kVelocityJumpRelTol (it is reported).
struct VelocityDifference {
  bool any{false};
  bool significant{false};
};
VelocityDifference compareVelocities(const TreeKinematics& a, const TreeKinematics& b,
                                     std::size_t n) {
  VelocityDifference d;
  for (std::size_t i = 0; i < n; ++i) {
    const BodyKinematics &x = a.body(i), &y = b.body(i);
    if (x.omega_PB_B == y.omega_PB_B && x.rPrime_PcB_B == y.rPrime_PcB_B) continue;
    const double w = std::max(x.omega_PB_B.norm(), y.omega_PB_B.norm());
    const double v = std::max(x.rPrime_PcB_B.norm(), y.rPrime_PcB_B.norm());
    const double dw = (y.omega_PB_B - x.omega_PB_B).norm();
    const double dv = (y.rPrime_PcB_B - x.rPrime_PcB_B).norm();
    d.any = d.any || dw > kVelocityJumpApplyTol * w || dv > kVelocityJumpApplyTol * v;
    d.significant = d.significant || (dw > kVelocityJumpRelTol * w && dw > kVelocityJumpAbsTol) ||
                    (dv > kVelocityJumpRelTol * v && dv > kVelocityJumpAbsTol);
  }
  return d;
}

// The log entry of a jump: the hub's velocity change and every joint's impulse and work (ws's
// jump vectors, B components).
VelocityJumpEvent jumpEvent(const StageMotion& before, const StageMotion& after, double t,
                            const Vec3& dv, const Vec3& dw, const HubStepWorkspace& ws,
                            const double* work) {
  VelocityJumpEvent e;
  e.t = t;
  e.dv_BN_B = dv;
  e.dOmega_BN_B = dw;
  e.bodies.resize(after.p.size());
  for (std::size_t i = 0; i < e.bodies.size(); ++i) {
    const BodyKinematics& k = after.k.body(i);
    const PrescribedState &p0 = before.p[i], &p1 = after.p[i];
    BodyJumpImpulse& b = e.bodies[i];
    b.force_M = k.dcm_BM.transpose() * ws.jumpForce[i];
    b.torquePntP_P = k.dcm_BP.transpose() * ws.jumpTorque[i];
    b.joint1 = 0.5 * (p0.jointAxis1_P + p1.jointAxis1_P).dot(b.torquePntP_P);
    b.joint2 = 0.5 * (p0.jointAxis2_P + p1.jointAxis2_P).dot(b.torquePntP_P);
    b.dOmega_PM_P = p1.omega_PM_P - p0.omega_PM_P;
    b.work = work[i];
  }
  return e;
}

// The jump from `before` to `after` at t onto the hub's velocity entries (v_BN_N, omega_BN_B,
// the B point's non-conservative Delta-V) and the joints' work; true when anything changed. Out
// of line: rare, and kept out of hubStep's flattened stages.
[[gnu::noinline]] bool jumpOnto(const HubDynamics& model, const StageMotion& before,
                                const StageMotion& after, double t, const Vec3& sigma_BN,
                                Eigen::Ref<Vec3> v_BN_N, Eigen::Ref<Vec3> omega_BN_B,
                                Eigen::Ref<Vec3> dvAccum_BN_B, double* work,
                                IntegrationStats& stats, HubStepWorkspace& ws,
                                std::vector<VelocityJumpEvent>* log) {
  const std::size_t n = model.numBodies();
  const VelocityDifference d = compareVelocities(before.k, after.k, n);
  if (!d.any) return false;
  Vec3 dv_B, dw_B;
  model.velocityJump(before.k, after.k, dv_B, dw_B);
  ws.jumpForce.resize(n);
  ws.jumpTorque.resize(n);
  double inlineWork[8];
  std::vector<double> heapWork;
  double* dWork = inlineWork;
  if (n > 8) {
    heapWork.resize(n);
    dWork = heapWork.data();
  }
  std::fill(dWork, dWork + n, 0.0);
  model.velocityJumpImpulses(before.k, after.k, dv_B, dw_B, ws.jumpForce.data(),
                             ws.jumpTorque.data(), dWork);
  for (std::size_t i = 0; i < n; ++i) work[i] += dWork[i];
  v_BN_N += kernels::mrpToDcm(sigma_BN).transpose() * dv_B;
  omega_BN_B += dw_B;
  dvAccum_BN_B += dv_B;  // the B point's non-conservative Delta-V
  if (d.significant) {
    ++stats.velocityJumps;
    if (log != nullptr) log->push_back(jumpEvent(before, after, t, dv_B, dw_B, ws, dWork));
  }
  return true;
}

// Every source's state at (t, side) and the tree's kinematics, into m (out of line, as jumpOnto).
[[gnu::noinline]] void evaluateMotion(const HubDynamics& model, SourceSpan sources, double t,
                                      Limit side, StageMotion& m) {
  const std::size_t n = model.numBodies();
  if (m.p.size() != n) m.p.resize(n);
  for (std::size_t b = 0; b < n; ++b) {
    sources[b].atInto(t, side, m.p[b]);
    requireFiniteState(m.p[b], "prescribed state", t);
  }
  model.kinematics(m.p.data(), m.k);
  m.t = t;
  m.side = side;
}

void requireStepArguments(const HubDynamics& model, const HubState& x, double t0, double t1,
                          SourceSpan sources) {
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 > t0)) {
    throw std::invalid_argument("hubStep needs finite t0 < t1, got t0 = " + formatDouble(t0) +
                                " s, t1 = " + formatDouble(t1) + " s");
  }
  const std::size_t n = model.numBodies();
  if (sources.size != n) {
    throw std::invalid_argument("hubStep needs one prescribed motion source per body (" +
                                std::to_string(n) + "), got " + std::to_string(sources.size));
  }
  if (!x.actuatorWork.empty() && x.actuatorWork.size() != n) {
    throw std::invalid_argument("HubState.actuatorWork must be empty or have one entry per body (" +
                                std::to_string(n) + "), got " +
                                std::to_string(x.actuatorWork.size()));
  }
}

// Sub-interval ends into ws.knots: t0, every source's breakpoints strictly inside (t0, t1), t1;
// ws.endAtBreakpoint says whether one falls at t1 itself.
void collectKnots(SourceSpan sources, double t0, double t1, bool split, HubStepWorkspace& ws) {
  std::vector<double>& knots = ws.knots;
  knots.clear();
  knots.push_back(t0);
  ws.endAtBreakpoint = false;
  if (split) {
    // Up to the next double after t1, so that a breakpoint at t1 itself is seen.
    const double past = std::nextafter(t1, std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < sources.size; ++i) sources[i].breakpoints(t0, past, knots);
    for (std::size_t i = 1; i < knots.size(); ++i) {
      if (!std::isfinite(knots[i])) {
        throw std::runtime_error("hub dynamics: non-finite breakpoint in the step from t = " +
                                 formatDouble(t0) + " s to " + formatDouble(t1) + " s");
      }
    }
    if (knots.size() > 1) {
      ws.endAtBreakpoint = std::find(knots.begin() + 1, knots.end(), t1) != knots.end();
      std::sort(knots.begin() + 1, knots.end());
      knots.erase(std::remove_if(knots.begin() + 1, knots.end(),
                                 [&](double b) { return !(b > t0 && b < t1); }),
                  knots.end());
      knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
    }
  }
  knots.push_back(t1);
}

// What every stage of one hubStep call shares.
struct Step {
  const HubDynamics& model;
  SourceSpan sources;
  const HubInputs& inputs;
  HubStepWorkspace& ws;
  const HubAccelerations* firstAccel;  // the first stage's accelerations, given
  const HubOutputs* firstOutputs;      // or its whole outputs (accelerations and powers)
  double t0;
  std::size_t n;
  double invMSc;
  bool exact;
  bool loads;          // thrust and input-load powers only when there are such loads
  bool relativeLoads;  // the loads' power relative to the centre of mass (also with gravity)
};

// Scratch sized for n bodies; kSampled: the samples at t0 into ws.held (and inner.p).
void prepareWorkspace(const Step& c) {
  HubStepWorkspace& ws = c.ws;
  const std::size_t n = c.n;
  if (ws.inner.p.size() != n) ws.inner.p.resize(n);
  if (ws.end.p.size() != n) ws.end.p.resize(n);
  if (ws.force.size() != n) {
    ws.force.resize(n);
    ws.torque.resize(n);
    ws.power.resize(n);
  }
  if (c.exact) return;
  if (ws.held.size() != n) ws.held.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    ws.held[i] = c.sources[i].at(c.t0, Limit::kRight);
    requireFiniteState(ws.held[i], "prescribed state", c.t0);
    ws.inner.p[i] = ws.held[i];
  }
}

// The motion at stage time t into m. kExact: every source at (t, side), unless m holds it
// already (RK4's two midpoint stages share one evaluation). kSampled: the held rates, sigma_PM
// from the integrated entries xs.
void stageMotion(const Step& c, double t, Limit side, const HubStepVector& xs, StageMotion& m) {
  if (c.exact) {
    if (t == m.t && side == m.side) return;
    for (std::size_t b = 0; b < c.n; ++b) {
      c.sources[b].atInto(t, side, m.p[b]);
      requireFiniteState(m.p[b], "prescribed state", t);
    }
    m.t = t;
    m.side = side;
  } else {  // first-order hold of the rates, attitude integrated
    const double tau = t - c.t0;
    for (std::size_t b = 0; b < c.n; ++b) {
      const PrescribedState& held = c.ws.held[b];
      PrescribedState& p = m.p[b];
      p.sigma_PM = sigmaOf(xs, b);
      p.dcm_PM = kernels::mrpToDcm(p.sigma_PM);
      p.omega_PM_P = held.omega_PM_P + tau * held.omegaPrime_PM_P;
      p.r_PM_M = held.r_PM_M + tau * held.rPrime_PM_M + (0.5 * tau * tau) * held.rPrimePrime_PM_M;
      p.rPrime_PM_M = held.rPrime_PM_M + tau * held.rPrimePrime_PM_M;
    }
  }
  c.model.kinematics(m.p.data(), m.k);
}

// The hub state entries a stage reads.
struct StageState {
  Vec3 r_BN_N, v_BN_N, sigma_BN, omega_BN_B;
  Mat3 dcm_NB;
  explicit StageState(const HubVector& x)
      : r_BN_N(x.segment<3>(0)),
        v_BN_N(x.segment<3>(3)),
        sigma_BN(x.segment<3>(6)),
        omega_BN_B(x.segment<3>(9)),
        dcm_NB(kernels::mrpToDcm(sigma_BN).transpose()) {}
};

struct StagePowers {
  double thrust{0.0}, external{0.0}, relative{0.0};
};

// The accelerations and powers of a stage (the joints' into ws.power). The first stage may take
// them from the caller's outputs at (x0, t0), or its accelerations only; one body takes its joint
// power from the accelerations' pass.
HubAccelerations stageLoads(const Step& c, bool first, const TreeKinematics& k, const StageState& x,
                            StagePowers& pw) {
  const bool reuse = first && c.firstOutputs != nullptr;
  const HubAccelerations* given =
      !first ? nullptr : (reuse ? &c.firstOutputs->accel : c.firstAccel);
  if (reuse) {
    for (std::size_t b = 0; b < c.n; ++b) c.ws.power[b] = c.firstOutputs->bodies[b].actuatorPower;
    pw = {c.firstOutputs->thrustPower, c.firstOutputs->externalPower,
          c.firstOutputs->relativeLoadPower};
    return *given;
  }
  const bool fused = given == nullptr && c.n == 1;
  const HubAccelerations a =
      given != nullptr ? *given
      : fused ? c.model.accelerations(x.r_BN_N, x.omega_BN_B, k, c.inputs, x.dcm_NB, c.ws.power[0])
              : c.model.accelerations(x.r_BN_N, x.omega_BN_B, k, c.inputs, x.dcm_NB);
  if (c.relativeLoads) {
    pw.relative = c.model.relativeLoadPower(x.r_BN_N, x.omega_BN_B, k, c.inputs, x.dcm_NB);
  }
  if (!fused) {
    c.model.jointPowers(x.r_BN_N, x.omega_BN_B, k, c.inputs, x.dcm_NB, a, c.ws.force.data(),
                        c.ws.torque.data(), c.ws.power.data(), false);
  }
  if (c.loads) {
    c.model.loadPowers(x.dcm_NB.transpose() * x.v_BN_N, x.omega_BN_B, k, c.inputs, x.dcm_NB,
                       pw.thrust, pw.external);
  }
  return a;
}

// A non-finite derivative, named: overflow inside the step, or the accelerations.
[[noreturn]] void throwNonFiniteDerivative(const Step& c, const HubStepVector& xs,
                                           const StageMotion& m, const HubAccelerations& a,
                                           const StageState& x, double t) {
  if (!c.exact) {
    for (std::size_t b = 0; b < c.n; ++b) {
      detail::requireFiniteRun("integrated sigma_PM", m.p[b].sigma_PM, t);
    }
  }
  requireFiniteVector(xs, {}, t);  // the state entries first
  if (!a.forceGravity_B.allFinite()) {
    throw std::runtime_error("hub dynamics: non-finite gravity force at t = " + formatDouble(t) +
                             " s (r_BN_N = " + formatDouble(x.r_BN_N(0)) + ", " +
                             formatDouble(x.r_BN_N(1)) + ", " + formatDouble(x.r_BN_N(2)) + " m)");
  }
  detail::requireFiniteRun("rDDot_BN_B", a.rDDot_BN_B, t);
  detail::requireFiniteRun("omegaDot_BN_B", a.omegaDot_BN_B, t);
  throw std::runtime_error("hub dynamics: non-finite state derivative at t = " + formatDouble(t) +
                           " s");
}

// The state derivative of a stage into ds.
void writeDerivative(const Step& c, const StageState& x, const HubAccelerations& a,
                     const StagePowers& pw, const StageMotion& m, HubStepVector& ds) {
  HubVector& d = ds.hub;
  const Vec3 aNc_B = a.forceNonConservative_B * c.invMSc;
  d.segment<3>(0) = x.v_BN_N;
  d.segment<3>(3) = x.dcm_NB * a.rDDot_BN_B;
  d.segment<3>(6) = kernels::mrpRate(x.sigma_BN, x.omega_BN_B);
  d.segment<3>(9) = a.omegaDot_BN_B;
  d.segment<3>(12) = x.dcm_NB * aNc_B;
  d.segment<3>(15) = aNc_B;
  d.segment<3>(18) = a.rDDot_BN_B - a.forceGravity_B * c.invMSc;
  d(kThrustWorkSlot) = pw.thrust;
  d(kExternalWorkSlot) = pw.external;
  if (!c.exact) {
    for (std::size_t b = 0; b < c.n; ++b) {
      sigmaOf(ds, b) = kernels::mrpRate(m.p[b].sigma_PM, m.p[b].omega_PM_P);
    }
  }
}

// Stage i of the RK4 step over [ta, tb] (sub-interval s): its derivative into ds, its powers
// into the work sums (RK4's weighted sum, as the integrated entries get it).
void stage(const Step& c, std::size_t s, int i, double ta, double tb, const HubStepVector& xs,
           HubStepVector& ds) {
  const double h = tb - ta;
  const double cc = kRk4Tableau.c[static_cast<std::size_t>(i)];
  const double t = cc == 0.0 ? ta : (cc == 1.0 ? tb : ta + cc * h);
  const Limit side = cc == 1.0 ? Limit::kLeft : Limit::kRight;
  const bool first = s == 0 && i == 0;
  // The stages at c = 1 are evaluated into `end`. With the caller's whole outputs the first
  // stage needs no motion; inner.p then holds the sample at t0 (kSampled's sigma_PM rate).
  StageMotion& m = c.exact && cc == 1.0 ? c.ws.end : c.ws.inner;
  if (!(first && c.firstOutputs != nullptr)) stageMotion(c, t, side, xs, m);
  const StageState x(xs.hub);
  StagePowers pw;
  const HubAccelerations a = stageLoads(c, first, m.k, x, pw);
  writeDerivative(c, x, a, pw, m, ds);
  // One sum tests every entry (a finite derivative whose sum overflows passes).
  if (!std::isfinite(ds.hub.sum() + (c.exact ? 0.0 : ds.bodies.sum())) && !allFinite(ds)) {
    throwNonFiniteDerivative(c, xs, m, a, x, t);
  }
  const double hb = h * kRk4Tableau.b[static_cast<std::size_t>(i)];
  for (std::size_t b = 0; b < c.n; ++b) c.ws.work[b] += hb * c.ws.power[b];
  if (c.relativeLoads) c.ws.relativeWork += hb * pw.relative;
}

// After the sub-step ending at tb: the finite test, a breakpoint's jump (interior, or at t1 when
// a source reported one there: the right limit, which the next sub-interval's first stage
// reuses), and the MRP switch to the short set.
void afterSubStep(const Step& c, bool breakpoint, double tb, IntegrationStats& stats) {
  HubStepWorkspace& ws = c.ws;
  HubStepVector& v = ws.x;
  ++stats.rkSteps;
  if (!std::isfinite(v.hub.sum() + v.bodies.sum()) && !allFinite(v)) {
    requireFiniteVector(v, ws.work, tb);
  }
  if (c.exact && breakpoint) {
    evaluateMotion(c.model, c.sources, tb, Limit::kRight, ws.inner);
    if (ws.end.t == tb && ws.end.side == Limit::kLeft) {
      jumpOnto(c.model, ws.end, ws.inner, tb, Vec3(v.hub.segment<3>(6)), v.hub.segment<3>(3),
               v.hub.segment<3>(9), v.hub.segment<3>(18), ws.work.data(), stats, ws, &ws.jumps);
    }
  }
  const Vec3 sigma = v.hub.segment<3>(6);
  if (sigma.norm() > 1.0) {  // mrpSwitch's test
    ++stats.mrpSwitchCount;
    v.hub.segment<3>(6) = mrpShadow(sigma);
  }
}

// The motion at (t0, kRight) left in ws.inner for the first stage when the previous step on ws,
// with the same sources, ended at t0 (HubStepWorkspace::continues): its stateMotion(); else
// none. ws.end is marked empty.
void startMotion(HubStepWorkspace& ws, bool continues, bool endedAtBreakpoint, double t0) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  const bool inner = continues && ws.inner.t == t0 && ws.inner.side == Limit::kRight;
  const bool end =
      continues && !inner && !endedAtBreakpoint && ws.end.t == t0 && ws.end.side == Limit::kLeft;
  if (end) {  // no breakpoint at t0: the left limit is the right one (the source contract)
    std::swap(ws.inner, ws.end);
    ws.inner.side = Limit::kRight;
  } else if (!inner) {
    ws.inner.t = kNone;
  }
  ws.end.t = kNone;
}

// hubStep with the first stage's accelerations (firstAccel) or its whole outputs (firstOutputs:
// accelerations and powers) given, or neither.
// Flattened (GCC, Clang): the stages' vector arithmetic and calls into the model inline.
[[gnu::flatten]] void hubStepImpl(const HubDynamics& model, HubState& x, double t0, double t1,
                                  SourceSpan sources, const HubInputs& inputs,
                                  const IntegrationOptions& options, IntegrationStats& stats,
                                  HubStepWorkspace& ws, const HubAccelerations* firstAccel,
                                  const HubOutputs* firstOutputs) {
  const bool exact = options.mode == CouplingMode::kExact;
  const bool continues =
      std::exchange(ws.continues, false) && exact && options.splitAtBreakpoints;
  const bool endedAtBreakpoint = ws.endAtBreakpoint;  // the previous step's, before collectKnots
  requireStepArguments(model, x, t0, t1, sources);
  model.requireInputs(inputs, t0);
  const bool loads = detail::anyLoad(inputs);
  const Step c{model,
               sources,
               inputs,
               ws,
               firstAccel,
               firstOutputs,
               t0,
               model.numBodies(),
               1.0 / model.systemMass(),
               exact,
               loads,
               model.hasRelativeLoads(loads)};
  collectKnots(sources, t0, t1, exact && options.splitAtBreakpoints, ws);
  prepareWorkspace(c);
  HubStepVector& v = ws.x;
  pack(x, c.n, !exact, v, ws.work);
  ws.relativeWork = x.relativeLoadWork;
  if (!exact) {
    for (std::size_t i = 0; i < c.n; ++i) sigmaOf(v, i) = ws.held[i].sigma_PM;
  }
  for (HubStepVector* k : {&ws.xi, &ws.k1, &ws.k2, &ws.k3, &ws.k4}) {
    if (k->bodies.size() != v.bodies.size()) k->bodies.resize(v.bodies.size());
  }
  startMotion(ws, continues, endedAtBreakpoint, t0);
  const std::vector<double>& knots = ws.knots;
  for (std::size_t s = 0; s + 1 < knots.size(); ++s) {
    const double ta = knots[s], tb = knots[s + 1];
    auto f = [&](int i, const HubStepVector& xs, HubStepVector& ds) {
      stage(c, s, i, ta, tb, xs, ds);
    };
    explicitRkStepInPlace(kRk4Tableau, f, v, tb - ta, ws.xi, {&ws.k1, &ws.k2, &ws.k3, &ws.k4});
    afterSubStep(c, s + 2 < knots.size() || ws.endAtBreakpoint, tb, stats);
  }
  for (double w : ws.work) {
    if (!std::isfinite(w)) requireFiniteVector(v, ws.work, t1);
  }
  if (c.relativeLoads && !std::isfinite(ws.relativeWork)) {
    throw std::runtime_error(
        "hub dynamics: relativeLoadWork is not finite at t = " + formatDouble(t1) + " s");
  }
  unpack(v, ws.work, x);
  x.relativeLoadWork = ws.relativeWork;
}

}  // namespace

void hubStep(const HubDynamics& model, HubState& x, double t0, double t1, SourceSpan sources,
             const HubInputs& inputs, const IntegrationOptions& options, IntegrationStats& stats,
             HubStepWorkspace& ws, const HubOutputs* firstStage) {
  if (firstStage != nullptr && firstStage->bodies.size() != model.numBodies()) {
    throw std::invalid_argument("hubStep: firstStage must be outputs of this model (" +
                                std::to_string(model.numBodies()) + " bodies), got " +
                                std::to_string(firstStage->bodies.size()) + " bodies");
  }
  hubStepImpl(model, x, t0, t1, sources, inputs, options, stats, ws, nullptr, firstStage);
}

HubState hubStep(const HubDynamics& model, const HubState& x0, double t0, double t1,
                 const PrescribedMotionSource& source, const HubInputs& inputs,
                 const IntegrationOptions& options, IntegrationStats& stats,
                 const HubAccelerations* firstStage) {
  HubStepWorkspace ws;
  HubState x = x0;
  const PrescribedMotionSource* one = &source;
  hubStepImpl(model, x, t0, t1, SourceSpan(&one, 1), inputs, options, stats, ws, firstStage,
              nullptr);
  return x;
}

bool applyVelocityJump(const HubDynamics& model, const StageMotion& before,
                       const StageMotion& after, double t, HubState& x, IntegrationStats& stats,
                       HubStepWorkspace& ws, std::vector<VelocityJumpEvent>* log) {
  const std::size_t n = model.numBodies();
  if (before.p.size() != n || after.p.size() != n) {
    throw std::invalid_argument("applyVelocityJump needs both motions of every body (" +
                                std::to_string(n) + ")");
  }
  if (x.actuatorWork.size() != n) x.actuatorWork.resize(n, 0.0);
  return jumpOnto(model, before, after, t, x.sigma_BN, x.v_BN_N, x.omega_BN_B, x.TotalAccumDV_BN_B,
                  x.actuatorWork.data(), stats, ws, log);
}

bool applyVelocityJumpAt(const HubDynamics& model, double t, SourceSpan sources, HubState& x,
                         IntegrationStats& stats, HubStepWorkspace& ws,
                         std::vector<VelocityJumpEvent>* log) {
  if (sources.size != model.numBodies()) {
    throw std::invalid_argument(
        "applyVelocityJumpAt needs one prescribed motion source per body (" +
        std::to_string(model.numBodies()) + "), got " + std::to_string(sources.size));
  }
  evaluateMotion(model, sources, t, Limit::kLeft, ws.end);
  evaluateMotion(model, sources, t, Limit::kRight, ws.inner);
  return applyVelocityJump(model, ws.end, ws.inner, t, x, stats, ws, log);
}

HubPropagator::HubPropagator(const HubDynamicsConfig& config, const HubState& initial, double t0)
    : model_(config), state_(initial), time_(t0) {
  validateState(initial);
  if (!initial.actuatorWork.empty() && initial.actuatorWork.size() != model_.numBodies()) {
    throw std::invalid_argument("initial actuatorWork must be empty or have one entry per body (" +
                                std::to_string(model_.numBodies()) + "), got " +
                                std::to_string(initial.actuatorWork.size()));
  }
  if (!std::isfinite(t0)) {
    throw std::invalid_argument("HubPropagator t0 must be finite, got " + formatDouble(t0));
  }
  state_.actuatorWork.resize(model_.numBodies(), 0.0);
}

void HubPropagator::step(double h, const PrescribedMotionSource& source, const HubInputs& inputs,
                         const IntegrationOptions& options) {
  const PrescribedMotionSource* one = &source;
  step(h, SourceSpan(&one, 1), inputs, options);
}

void HubPropagator::step(double h, SourceSpan sources, const HubInputs& inputs,
                         const IntegrationOptions& options) {
  if (!std::isfinite(h) || !(h > 0.0)) {
    throw std::invalid_argument("step h must be finite and > 0 s, got " + formatDouble(h));
  }
  stepTo(time_ + h, sources, inputs, options);
}

void HubPropagator::stepTo(double t, SourceSpan sources, const HubInputs& inputs,
                           const IntegrationOptions& options) {
  // hubStep writes the state only once the step has succeeded: a throw keeps the last good one
  // (and the jump log as it was).
  const std::size_t logged = workspace_.jumps.size();
  try {
    if (started_ || options.mode != CouplingMode::kExact) {
      hubStep(model_, state_, time_, t, sources, inputs, options, stats_, workspace_);
    } else {
      HubState x = state_;
      applyVelocityJumpAt(model_, time_, sources, x, stats_, workspace_, &workspace_.jumps);
      workspace_.continues = true;  // the right limit at t0 just evaluated
      hubStep(model_, x, time_, t, sources, inputs, options, stats_, workspace_);
      state_ = std::move(x);
    }
  } catch (...) {
    workspace_.jumps.resize(logged);
    throw;
  }
  time_ = t;
  started_ = true;
}

void HubPropagator::propagate(double tEnd, double h, const PrescribedMotionSource& source,
                              const HubInputs& inputs, const IntegrationOptions& options) {
  const PrescribedMotionSource* one = &source;
  propagate(tEnd, h, SourceSpan(&one, 1), inputs, options);
}

void HubPropagator::propagate(double tEnd, double h, SourceSpan sources, const HubInputs& inputs,
                              const IntegrationOptions& options) {
  if (!std::isfinite(h) || !(h > 0.0)) {
    throw std::invalid_argument("step h must be finite and > 0 s, got " + formatDouble(h));
  }
  if (!std::isfinite(tEnd) || !(tEnd > time_)) {
    throw std::invalid_argument("tEnd must be finite and after the current time " +
                                formatDouble(time_) + " s, got " + formatDouble(tEnd) + " s");
  }
  const double start = time_;
  // Steps of h; a remainder below 1e-9 h is absorbed into the last step. A count that a
  // long long cannot hold (the cast would be undefined), or a step that does not advance the
  // time at t, is refused.
  const double steps = std::ceil((tEnd - start) / h - 1e-9);
  constexpr double kMaxSteps = 9223372036854775807.0;  // 2^63 as a double
  if (!(steps < kMaxSteps) || !(start + h > start)) {
    throw std::invalid_argument(
        "propagate: tEnd = " + formatDouble(tEnd) + " s from t = " + formatDouble(start) +
        " s in steps of h = " + formatDouble(h) + " s " +
        (start + h > start ? "would take " + formatDouble(steps) + " steps, at least 2^63"
                           : "cannot advance: h is below the time resolution at t") +
        "; choose a closer tEnd or a longer h");
  }
  const auto count = static_cast<long long>(steps);
  for (long long i = 1; i <= count; ++i) {
    workspace_.continues = i > 1;  // the same sources as the step before
    stepTo(i == count ? tEnd : start + static_cast<double>(i) * h, sources, inputs, options);
  }
}

HubOutputs HubPropagator::outputs(const PrescribedMotionSource& source,
                                  const HubInputs& inputs) const {
  const PrescribedMotionSource* one = &source;
  return outputs(SourceSpan(&one, 1), inputs);
}

HubOutputs HubPropagator::outputs(SourceSpan sources, const HubInputs& inputs) const {
  const std::size_t n = model_.numBodies();
  if (sources.size != n) {
    throw std::invalid_argument("outputs needs one prescribed motion source per body (" +
                                std::to_string(n) + "), got " + std::to_string(sources.size));
  }
  // Before the first step the state goes with the motion just before t0.
  const Limit side = started_ ? Limit::kRight : Limit::kLeft;
  std::vector<PrescribedState> p(n);
  for (std::size_t i = 0; i < n; ++i) {
    p[i] = sources[i].at(time_, side);
    requireFiniteState(p[i], "prescribed state", time_);
  }
  model_.requireInputs(inputs, time_);
  HubOutputs o;
  model_.outputs(state_, p.data(), model_.kinematics(p), inputs, o);
  return o;
}

}  // namespace gimbalkit
