#include "modules/hub_dynamics_module.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "framework/sim_time.h"
#include "math/format.h"
#include "modules/prescribed_profile.h"
#include "modules/stepper_motor.h"

namespace gimbalkit {
namespace {

Vec3 vec(const double (&a)[3]) { return Vec3(a[0], a[1], a[2]); }

void store(const Vec3& v, double (&a)[3]) {
  a[0] = v(0);
  a[1] = v(1);
  a[2] = v(2);
}

// Every field of the configuration structs, once: the read-only check compares these whole. A
// field added changes the struct's size and fails its static_assert until it is listed here.
auto fieldsOf(const HubConfig& c) { return std::tie(c.mHub, c.IHubPntBc_B, c.r_BcB_B); }
static_assert(sizeof(HubConfig) == sizeof(double) + sizeof(Mat3) + sizeof(Vec3),
              "HubConfig changed: list the new field in fieldsOf");
auto fieldsOf(const PrescribedBodyConfig& c) {
  return std::tie(c.mass, c.IPntPc_P, c.r_PcP_P, c.r_MB_B, c.sigma_MB, c.parent);
}
static_assert(sizeof(PrescribedBodyConfig) ==
                  2 * sizeof(double) + sizeof(Mat3) + 3 * sizeof(Vec3),  // int + padding
              "PrescribedBodyConfig changed: list the new field in fieldsOf");
auto fieldsOf(const ThrusterConfig& c) { return std::tie(c.body, c.thrLoc_P, c.thrDir_P); }
static_assert(sizeof(ThrusterConfig) == sizeof(double) + 2 * sizeof(Vec3),  // int + padding
              "ThrusterConfig changed: list the new field in fieldsOf");
auto fieldsOf(const HubDynamicsConfig& c) { return std::tie(c.hub, c.bodies, c.thrusters, c.mu); }
static_assert(sizeof(HubDynamicsConfig) == sizeof(HubConfig) +
                                               sizeof(std::vector<PrescribedBodyConfig>) +
                                               sizeof(std::vector<ThrusterConfig>) + sizeof(double),
              "HubDynamicsConfig changed: list the new field in fieldsOf");
auto fieldsOf(const SpacecraftHubDynamics::Config& c) {
  return std::tie(c.dynamics, c.couplingMode, c.r_BN_NInit, c.v_BN_NInit, c.sigma_BNInit,
                  c.omega_BN_BInit, c.gimbalTables, c.thrusterForces);
}
static_assert(sizeof(SpacecraftHubDynamics::Config) ==
                  sizeof(HubDynamicsConfig) + sizeof(double) /* mode + padding */ +
                      4 * sizeof(Vec3) + sizeof(std::vector<std::shared_ptr<const LookupTable>>) +
                      sizeof(std::vector<double>),
              "SpacecraftHubDynamics::Config changed: list the new field in fieldsOf");

}  // namespace

bool operator==(const HubConfig& a, const HubConfig& b) { return fieldsOf(a) == fieldsOf(b); }
bool operator==(const PrescribedBodyConfig& a, const PrescribedBodyConfig& b) {
  return fieldsOf(a) == fieldsOf(b);
}
bool operator==(const ThrusterConfig& a, const ThrusterConfig& b) {
  return fieldsOf(a) == fieldsOf(b);
}
bool operator==(const HubDynamicsConfig& a, const HubDynamicsConfig& b) {
  return fieldsOf(a) == fieldsOf(b);
}

namespace {

// The cheap per-update test that config is still the one used at Reset: the bytes of each
// padding-free run of members compared at once (a bitwise difference such as -0.0 for 0.0 falls
// back to operator==, which compares every field).
bool sameBytes(const void* a, const void* b, std::size_t n) { return std::memcmp(a, b, n) == 0; }

template <typename T, typename U>
constexpr std::size_t spanOf(const T& first, const U& last) {
  return static_cast<std::size_t>(reinterpret_cast<const char*>(&last) + sizeof(U) -
                                  reinterpret_cast<const char*>(&first));
}

template <typename T, typename Run>
bool sameRuns(const std::vector<T>& a, const std::vector<T>& b, Run run) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!run(a[i], b[i])) return false;
  }
  return true;
}

bool sameBits(const SpacecraftHubDynamics::Config& a, const SpacecraftHubDynamics::Config& b) {
  constexpr std::size_t kBodyRun = sizeof(double) + sizeof(Mat3) + 3 * sizeof(Vec3) + sizeof(int);
  constexpr std::size_t kInitRun = 4 * sizeof(Vec3);
  const HubDynamicsConfig &x = a.dynamics, &y = b.dynamics;
  auto body = [](const PrescribedBodyConfig& u, const PrescribedBodyConfig& v) {
    return spanOf(u.mass, u.parent) == kBodyRun && sameBytes(&u.mass, &v.mass, kBodyRun);
  };
  auto thruster = [](const ThrusterConfig& u, const ThrusterConfig& v) {
    return u.body == v.body && sameBytes(&u.thrLoc_P, &v.thrLoc_P, 2 * sizeof(Vec3));
  };
  return sameBytes(&x.hub, &y.hub, sizeof(HubConfig)) && x.mu == y.mu &&
         a.couplingMode == b.couplingMode && spanOf(a.r_BN_NInit, a.omega_BN_BInit) == kInitRun &&
         sameBytes(&a.r_BN_NInit, &b.r_BN_NInit, kInitRun) && sameRuns(x.bodies, y.bodies, body) &&
         sameRuns(x.thrusters, y.thrusters, thruster) && a.gimbalTables == b.gimbalTables &&
         a.thrusterForces.size() == b.thrusterForces.size() &&
         (a.thrusterForces.empty() || sameBytes(a.thrusterForces.data(), b.thrusterForces.data(),
                                                sizeof(double) * a.thrusterForces.size()));
}

}  // namespace

bool SpacecraftHubDynamics::Config::operator==(const Config& o) const {
  return fieldsOf(*this) == fieldsOf(o);
}

// ---- ModulePrescribedSource ------------------------------------------------------------------

ModulePrescribedSource ModulePrescribedSource::held(
    const PrescribedRotationMsgPayload& rotation,
    const PrescribedTranslationMsgPayload& translation, uint64_t tRef,
    bool extrapolateTranslation) {
  ModulePrescribedSource s;
  s.held_ = makePrescribedState(vec(rotation.sigma_PM), vec(rotation.omega_PM_P),
                                vec(rotation.omegaPrime_PM_P), vec(translation.r_PM_M),
                                vec(translation.rPrime_PM_M), vec(translation.rPrimePrime_PM_M));
  s.origin_ = tRef;
  s.tRef_ = tRef;
  s.extrapolate_ = extrapolateTranslation;
  return s;
}

double ModulePrescribedSource::local(uint64_t t) const {
  return t >= origin_ ? nano2sec(t - origin_) : -nano2sec(origin_ - t);
}

ModulePrescribedSource ModulePrescribedSource::fromProfile(
    const PrescribedRotationProfileMsgPayload& profile,
    const PrescribedTranslationMsgPayload& translation, uint64_t tRef) {
  PrescribedRotationMsgPayload rest;  // rotation fields unused: the segments give them
  ModulePrescribedSource s = held(rest, translation, tRef, true);
  validatePrescribedProfile(profile);
  s.setWindow(profile.validFrom, profile.validUntil);
  // The segments in local time: each instant converted once from its integer offset to tRef, so
  // the breakpoints reported and the phases chosen in at() compare the same doubles.
  std::vector<RotationSegment> segs = profileSegments(profile);
  for (int k = 0; k < profile.numSegments; ++k) {
    s.segmentNs_.push_back(profile.segments[k].t0);
    s.segmentNs_.push_back(profile.segments[k].tf);
    segs[static_cast<std::size_t>(k)].t0 = s.local(profile.segments[k].t0);
    segs[static_cast<std::size_t>(k)].tf = s.local(profile.segments[k].tf);
  }
  // sigma_PM_start is the attitude only while no segment has started at validFrom.
  const Mat3 initial = profile.numSegments > 0 && profile.segments[0].t0 <= profile.validFrom
                           ? segs.front().dcm_P0M
                           : mrpToDcm(vec(profile.sigma_PM_start));
  try {
    s.rotation_.emplace(initial, segs, Vec3::Zero());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("prescribed rotation profile: ") + e.what());
  }
  return s;
}

ModulePrescribedSource ModulePrescribedSource::fromGimbalProfile(
    const GimbalMotionProfileMsgPayload& profile,
    const PrescribedTranslationMsgPayload& translation, uint64_t tRef,
    std::shared_ptr<const LookupTable> table, uint64_t fingerprint) {
  PrescribedRotationMsgPayload rest;  // rotation fields unused: the plan gives them
  ModulePrescribedSource s = held(rest, translation, tRef, true);
  if (!table) {
    throw std::invalid_argument("gimbal motion profile: the body's gimbal table must be set");
  }
  if (profile.validFrom > profile.validUntil) {
    throw std::invalid_argument(
        "gimbal motion profile: validFrom (" + std::to_string(profile.validFrom) +
        " ns) must not exceed validUntil (" + std::to_string(profile.validUntil) + " ns)");
  }
  if (profile.kinematics != 0 && profile.kinematics != 1) {
    throw std::invalid_argument(
        "gimbal motion profile: kinematics must be 0 (step geodesic) or 1 (table), got " +
        std::to_string(profile.kinematics));
  }
  if (profile.tableFingerprint != fingerprint) {
    throw std::invalid_argument("gimbal motion profile: the profiler's table (fingerprint " +
                                std::to_string(profile.tableFingerprint) +
                                ") is not the body's gimbal table (" + table->source() +
                                ", fingerprint " + std::to_string(fingerprint) +
                                "): give the dynamics the profiler's table");
  }
  s.setWindow(profile.validFrom, profile.validUntil);
  s.plan_.emplace(std::move(table), static_cast<GimbalKinematics>(profile.kinematics),
                  motionFromPayload(profile.motor1), motionFromPayload(profile.motor2), tRef,
                  profile.validFrom, profile.validUntil, profile.clampToTable != 0);
  return s;
}

void ModulePrescribedSource::rebase(uint64_t origin) {
  if (origin == origin_) return;
  origin_ = origin;
  tRefLocal_ = local(tRef_);
  validFromLocal_ = local(validFrom_);
  validUntilLocal_ = local(validUntil_);
  if (rotation_) {
    std::vector<double> times(segmentNs_.size());
    for (std::size_t k = 0; k < times.size(); ++k) times[k] = local(segmentNs_[k]);
    rotation_->retime(times);
  }
  if (plan_) plan_->rebase(origin);
}

PrescribedState ModulePrescribedSource::at(double t, Limit limit) const {
  PrescribedState s;
  atInto(t, limit, s);
  return s;
}

void ModulePrescribedSource::atInto(double t, Limit limit, PrescribedState& s) const {
  if (isProfile() &&
      !(t >= validFromLocal_ - kWindowTol_s && t <= validUntilLocal_ + kWindowTol_s)) {
    throw std::runtime_error("prescribed rotation profile valid on [" + formatNanos(validFrom_) +
                             ", " + formatNanos(validUntil_) + "] s evaluated " + formatDouble(t) +
                             " s after " + formatNanos(origin_) +
                             " s: the profile must cover every step (raise the profiler's "
                             "profileHorizon to at least the dynamics' period)");
  }
  // The rotation from the profile or plan (translation fields zero) or the held one.
  if (rotation_) {
    rotation_->atInto(t, limit, s);
  } else {
    s = held_;
  }
  if (plan_) {
    const GimbalMotionState g = plan_->at(t, limit);
    s.dcm_PM = g.rotation.dcm_PM;
    s.sigma_PM = g.rotation.sigma_PM;
    s.omega_PM_P = g.rotation.omega_PM_P;
    s.omegaPrime_PM_P = g.rotation.omegaPrime_PM_P;
    s.jointAxis1_P = g.J1_P;
    s.jointAxis2_P = g.J2_P;
    s.jointRate1 = g.motors.thetaDot[0];
    s.jointRate2 = g.motors.thetaDot[1];
  }
  if (extrapolate_) {
    const double tau = t - tRefLocal_;  // seconds since the translation was sampled
    s.r_PM_M = held_.r_PM_M + tau * held_.rPrime_PM_M + (0.5 * tau * tau) * held_.rPrimePrime_PM_M;
    s.rPrime_PM_M = held_.rPrime_PM_M + tau * held_.rPrimePrime_PM_M;
    s.rPrimePrime_PM_M = held_.rPrimePrime_PM_M;
  } else if (rotation_ || plan_) {
    s.r_PM_M = held_.r_PM_M;
    s.rPrime_PM_M = held_.rPrime_PM_M;
    s.rPrimePrime_PM_M = held_.rPrimePrime_PM_M;
  }
}

void ModulePrescribedSource::setWindow(uint64_t validFrom, uint64_t validUntil) {
  validFrom_ = validFrom;
  validUntil_ = validUntil;
  validFromLocal_ = local(validFrom);
  validUntilLocal_ = local(validUntil);
}

void ModulePrescribedSource::breakpoints(double t0, double t1, std::vector<double>& out) const {
  if (rotation_) rotation_->breakpoints(t0, t1, out);
  if (plan_) plan_->breakpoints(t0, t1, out);
}

// ---- SpacecraftHubDynamics: bodies and configuration ------------------------------------------

int SpacecraftHubDynamics::addPrescribedBody(const PrescribedBodyConfig& b,
                                             std::shared_ptr<const LookupTable> gimbalTable) {
  const int index = numBodies();
  if (state_.isReset) {
    throw std::runtime_error(displayName() +
                             ": addPrescribedBody after Reset (add the bodies first, then Reset)");
  }
  if (b.parent != kHub && !(b.parent >= 0 && b.parent < index)) {
    throw std::invalid_argument(
        displayName() + ": addPrescribedBody: parent must be kHub (-1)" +
        (index > 0 ? " or an existing body (0 to " + std::to_string(index - 1) + ")"
                   : std::string(" (the first body hangs on the hub)")) +
        ", got " + std::to_string(b.parent));
  }
  if (static_cast<int>(config.dynamics.bodies.size()) != index ||
      static_cast<int>(config.gimbalTables.size()) != index) {
    throw std::invalid_argument(
        displayName() + ": config.dynamics.bodies has " +
        std::to_string(config.dynamics.bodies.size()) + " entries and config.gimbalTables " +
        std::to_string(config.gimbalTables.size()) + " but " + std::to_string(index) +
        " bodies were added: add bodies with addPrescribedBody");
  }
  config.dynamics.bodies.push_back(b);
  config.gimbalTables.push_back(std::move(gimbalTable));
  ports_.push_back(std::make_unique<PrescribedBodyPorts>(this, index));
  return index;
}

PrescribedBodyPorts& SpacecraftHubDynamics::body(int i) {
  if (i < 0 || i >= numBodies()) {
    throw std::out_of_range(displayName() + ": body(" + std::to_string(i) + "): the bodies are " +
                            (numBodies() == 0 ? std::string("none yet (addPrescribedBody)")
                                              : "0 to " + std::to_string(numBodies() - 1)));
  }
  return *ports_[static_cast<std::size_t>(i)];
}

const HubDynamics& SpacecraftHubDynamics::model() const {
  if (!model_) throw std::runtime_error(displayName() + ": model() needs Reset first");
  return *model_;
}

void SpacecraftHubDynamics::requireConfig(const Config& c) const {
  requireFinite("sigma_BNInit", c.sigma_BNInit);
  if (c.couplingMode != CouplingMode::kExact && c.couplingMode != CouplingMode::kSampled) {
    throw std::invalid_argument("couplingMode must be kExact or kSampled, got " +
                                std::to_string(static_cast<int>(c.couplingMode)));
  }
  const std::size_t n = c.dynamics.bodies.size();
  if (n != ports_.size() || c.gimbalTables.size() != n) {
    throw std::invalid_argument(
        "dynamics.bodies has " + std::to_string(n) + " entries and gimbalTables " +
        std::to_string(c.gimbalTables.size()) + " but " + std::to_string(ports_.size()) +
        " bodies were added: add bodies with addPrescribedBody (it creates their ports)");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (ports_[i]->gimbalMotionProfileInMsg.isLinked() && !c.gimbalTables[i]) {
      throw std::invalid_argument("gimbalTables[" + std::to_string(i) +
                                  "] must be set (the profiler's LookupTable) when body(" +
                                  std::to_string(i) + ").gimbalMotionProfileInMsg is connected");
    }
  }
  if (thrArrayCmdForceInMsg.isLinked() &&
      c.dynamics.thrusters.size() > static_cast<std::size_t>(kMaxThrusters)) {
    throw std::invalid_argument(
        "dynamics.thrusters has " + std::to_string(c.dynamics.thrusters.size()) +
        " entries, more than thrArrayCmdForceInMsg holds (" + std::to_string(kMaxThrusters) + ")");
  }
  if (!c.thrusterForces.empty() && c.thrusterForces.size() != c.dynamics.thrusters.size()) {
    throw std::invalid_argument("thrusterForces must be empty or have one entry per thruster (" +
                                std::to_string(c.dynamics.thrusters.size()) + "), got " +
                                std::to_string(c.thrusterForces.size()));
  }
  for (std::size_t j = 0; j < c.thrusterForces.size(); ++j) {
    if (!std::isfinite(c.thrusterForces[j]) || c.thrusterForces[j] < 0.0) {
      throw std::invalid_argument("thrusterForces[" + std::to_string(j) +
                                  "] must be finite and >= 0 N, got " +
                                  formatDouble(c.thrusterForces[j]));
    }
  }
}

// ---- Reset and UpdateState ---------------------------------------------------------------------

void SpacecraftHubDynamics::Reset(uint64_t CurrentSimNanos) {
  const Config& c = config;
  HubState x;
  try {
    model_.emplace(c.dynamics);
    x.r_BN_N = c.r_BN_NInit;
    x.v_BN_N = c.v_BN_NInit;
    x.sigma_BN = c.sigma_BNInit;
    x.omega_BN_B = c.omega_BN_BInit;
    validateState(x);
    requireConfig(c);
  } catch (const std::invalid_argument& e) {
    model_.reset();
    state_ = State{};
    throw std::invalid_argument(displayName() + " config: " + e.what());
  }
  tableFingerprints_.assign(c.gimbalTables.size(), 0);
  for (std::size_t i = 0; i < c.gimbalTables.size(); ++i) {
    if (c.gimbalTables[i]) tableFingerprints_[i] = tableFingerprint(*c.gimbalTables[i]);
  }
  state_ = State{};
  x.actuatorWork.assign(model_->numBodies(), 0.0);
  state_.hub = x;
  configUsed_ = c;
  state_.lastUpdateTime = CurrentSimNanos;
  state_.origin = CurrentSimNanos;
  state_.bodies.resize(ports_.size());
  listSources();  // state_.bodies stay where they are until the next Reset
  jumpLog_.clear();
  workspace_.end.t = std::nan("");
  lastMotion_ = nullptr;
  readInputs(CurrentSimNanos);
  state_.energyReference = std::nan("");  // set by the outputs at Reset: the residual is then 0
  // The initial state goes with the motion just before t0: a jump at t0 is applied (kExact).
  const StageMotion* prior = nullptr;
  if (c.couplingMode == CouplingMode::kExact) {
    evaluateSources(CurrentSimNanos, Limit::kLeft, priorMotion_);
    prior = &priorMotion_;
  }
  writeOutputs(CurrentSimNanos, prior, false);
  state_.isReset = true;
}

void SpacecraftHubDynamics::listSources() {
  sourceList_.clear();
  for (const BodySource& b : state_.bodies) sourceList_.push_back(&b.source);
}

void SpacecraftHubDynamics::moveJumps(uint64_t origin) {
  for (VelocityJumpEvent& e : workspace_.jumps) {
    const double ns = std::nearbyint(e.t * 1e9);
    e.time_ns =
        ns <= 0.0 ? origin - static_cast<uint64_t>(-ns) : origin + static_cast<uint64_t>(ns);
    e.t = nano2sec(e.time_ns);
    jumpLog_.push_back(std::move(e));
  }
  workspace_.jumps.clear();
}

IntegrationOptions SpacecraftHubDynamics::stepOptions(uint64_t last, uint64_t t) {
  IntegrationOptions options;
  options.mode = configUsed_.couplingMode;
  bool sampled = false;  // a body with a sampled rotation and no profile
  for (std::size_t i = 0; i < state_.bodies.size(); ++i) {
    const BodySource& b = state_.bodies[i];
    const PrescribedBodyPorts& p = *ports_[i];
    if (b.source.isProfile() && t > b.source.validUntil()) {
      throw std::runtime_error(displayName() + ": the prescribed rotation profile of body " +
                               std::to_string(i) + " read at " + formatNanos(last) +
                               " s is valid until " + formatNanos(b.source.validUntil()) +
                               " s, short of this update at " + formatNanos(t) +
                               " s (raise the profiler's profileHorizon)");
    }
    sampled = sampled || b.sampled;
    if (!b.fromProfile || state_.midStepProfileWarned) continue;
    const bool written = b.fromGimbal ? p.gimbalMotionProfileInMsg.isWritten()
                                      : p.prescribedRotationProfileInMsg.isWritten();
    const uint64_t writtenAt = !written       ? 0
                               : b.fromGimbal ? p.gimbalMotionProfileInMsg.timeWritten()
                                              : p.prescribedRotationProfileInMsg.timeWritten();
    if (written && writtenAt > last && writtenAt < t) {
      state_.midStepProfileWarned = true;
      warn((b.fromGimbal ? p.gimbalMotionProfileInMsg.portName()
                         : p.prescribedRotationProfileInMsg.portName()) +
           " was rewritten at t = " + formatNanos(writtenAt) + " s, inside the dynamics step [" +
           formatNanos(last) + ", " + formatNanos(t) +
           "] s, which integrates the profile read at its start: a command arriving then is "
           "seen one step late. Make the profiler's period a multiple of the dynamics step.");
    }
  }
  if (options.mode == CouplingMode::kExact && sampled) {
    // A sampled rotation has no exact motion: hold its accelerations and integrate sigma_PM
    // (kSampled) rather than freeze an attitude that has a rate.
    options.mode = CouplingMode::kSampled;
    if (state_.sampledFallbackSteps == 0) {
      warn(
          "couplingMode kExact, but a body's prescribedRotationInMsg is written without a "
          "rotation profile at t = " +
          formatNanos(last) +
          " s: integrating the sampled rotations as kSampled (accelerations held, sigma_PM "
          "integrated); momentum is then conserved only to the sampling error. Connect the "
          "profiler's prescribedRotationProfileOutMsg for exact coupling.");
    }
    ++state_.sampledFallbackSteps;
  }
  return options;
}

void SpacecraftHubDynamics::UpdateState(uint64_t CurrentSimNanos) {
  if (!state_.isReset) {
    throw std::runtime_error(displayName() + ": UpdateState before Reset");
  }
  if (!sameBits(config, configUsed_) && config != configUsed_) {
    throw std::runtime_error(displayName() +
                             ": config changed after Reset (it is read-only; "
                             "call Reset again to apply a new one)");
  }
  const uint64_t last = state_.lastUpdateTime;
  if (CurrentSimNanos < last) {
    throw std::runtime_error(displayName() + ": UpdateState at " + std::to_string(CurrentSimNanos) +
                             " ns, before the previous update at " + std::to_string(last) + " ns");
  }
  if (CurrentSimNanos > last) {
    const IntegrationOptions options = stepOptions(last, CurrentSimNanos);
    // The outputs written at t_prev evaluated the accelerations and powers the first stage needs.
    hubStep(*model_, state_.hub, local(last), local(CurrentSimNanos), sourceList_, state_.inputs,
            options, state_.stats, workspace_, &state_.outputs);
    takeJumps(state_.origin);
    if (options.mode != CouplingMode::kExact) workspace_.end.t = std::nan("");
  }
  // The motion the state goes with at t (kExact): what the step ended with, or at an update
  // that integrates nothing the motion of the last outputs.
  const bool exactEnd = CurrentSimNanos > last && !std::isnan(workspace_.end.t);
  const StageMotion* prior = exactEnd ? &workspace_.stateMotion() : nullptr;
  if (CurrentSimNanos == last && lastMotion_ != nullptr &&
      configUsed_.couplingMode == CouplingMode::kExact) {
    priorMotion_ = *lastMotion_;
    prior = &priorMotion_;
  }
  state_.lastUpdateTime = CurrentSimNanos;
  const uint64_t origin = state_.origin;
  const bool rebuilt = readInputs(CurrentSimNanos);
  writeOutputs(CurrentSimNanos, prior, exactEnd && !rebuilt, state_.origin != origin);
}

// ---- inputs ----------------------------------------------------------------------------------

bool SpacecraftHubDynamics::readInputs(uint64_t t) {
  // A body whose messages changed is rebuilt with local time origin t; then every other body's
  // source is re-timed to that origin (one clock for the integrator). True when a body's
  // source was rebuilt.
  bool rebuilt = false;
  const bool first = !state_.isReset;
  try {
    for (std::size_t i = 0; i < state_.bodies.size(); ++i)
      rebuilt = readBody(i, t, first) || rebuilt;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(displayName() + " input at " + formatNanos(t) + " s: " + e.what());
  }
  // With several bodies every source is re-timed to origin t at every update, so that an
  // instant at t (a step's start, switch or end) is exactly local time 0 in each, and the outputs
  // at t take its right limit; one body keeps its origin until it is rebuilt.
  const bool retime = rebuilt || (state_.bodies.size() > 1 && t != state_.origin);
  if (retime) {
    state_.origin = t;
    for (BodySource& b : state_.bodies) b.source.rebase(t);
  }
  readLoads(t);
  return rebuilt;
}

namespace {
// The port's name in front of a message's complaint.
[[noreturn]] void rethrowFor(const std::string& port, const std::invalid_argument& e) {
  throw std::invalid_argument(port + ": " + e.what());
}
}  // namespace

bool SpacecraftHubDynamics::readBody(std::size_t i, uint64_t t, bool force) {
  BodySource& b = state_.bodies[i];
  const PrescribedBodyPorts& p = *ports_[i];
  const bool exact = configUsed_.couplingMode == CouplingMode::kExact;
  const bool translated = p.prescribedTranslationInMsg.isWritten();
  const uint64_t translationWrites =
      translated ? p.prescribedTranslationInMsg.header().writeCount : 0;
  const bool sameTranslation = !force && translationWrites == b.translationWrites;
  b.translationWrites = translationWrites;
  static const PrescribedTranslationMsgPayload kAtMount{};
  const PrescribedTranslationMsgPayload& translation =
      translated ? p.prescribedTranslationInMsg() : kAtMount;
  if (exact && p.gimbalMotionProfileInMsg.isWritten()) {
    return readGimbalBody(i, t, translation, sameTranslation);
  }
  if (exact && p.prescribedRotationProfileInMsg.isWritten()) {
    return readProfileBody(i, t, translation, sameTranslation);
  }
  return readHeldBody(i, t, translation, sameTranslation && !force, exact);
}

bool SpacecraftHubDynamics::readGimbalBody(std::size_t i, uint64_t t,
                                           const PrescribedTranslationMsgPayload& translation,
                                           bool sameTranslation) {
  // Both motors' descriptions: rebuilt at every write (the plan covers its window only).
  BodySource& b = state_.bodies[i];
  const PrescribedBodyPorts& p = *ports_[i];
  const uint64_t writes = p.gimbalMotionProfileInMsg.header().writeCount;
  if (b.fromGimbal && writes == b.profileWrites && sameTranslation) return false;
  try {
    b.source = ModulePrescribedSource::fromGimbalProfile(p.gimbalMotionProfileInMsg(), translation,
                                                         t, configUsed_.gimbalTables[i],
                                                         tableFingerprints_[i]);
  } catch (const std::invalid_argument& e) {
    rethrowFor(p.gimbalMotionProfileInMsg.portName(), e);
  }
  b.fromProfile = b.fromGimbal = true;
  b.sampled = false;
  b.profileWrites = writes;
  return true;
}

namespace {
// A rewrite with the same segments (a step spans many profiler updates) and the same fixed
// translation describes the same motion: only the window moves. (The held profile was
// validated: an equal numSegments is in range.)
bool sameProfileMotion(const PrescribedRotationProfileMsgPayload& profile,
                       const PrescribedTranslationMsgPayload& translation,
                       const PrescribedRotationProfileMsgPayload& heldProfile,
                       const PrescribedTranslationMsgPayload& heldTranslation) {
  return profile.numSegments == heldProfile.numSegments &&
         std::memcmp(profile.segments, heldProfile.segments,
                     static_cast<std::size_t>(profile.numSegments) *
                         sizeof(PrescribedRotationSegmentPayload)) == 0 &&
         std::memcmp(&translation, &heldTranslation, sizeof(translation)) == 0 &&
         vec(translation.rPrime_PM_M).isZero(0.0) && vec(translation.rPrimePrime_PM_M).isZero(0.0);
}
}  // namespace

bool SpacecraftHubDynamics::readProfileBody(std::size_t i, uint64_t t,
                                            const PrescribedTranslationMsgPayload& translation,
                                            bool sameTranslation) {
  BodySource& b = state_.bodies[i];
  const PrescribedBodyPorts& p = *ports_[i];
  const uint64_t writes = p.prescribedRotationProfileInMsg.header().writeCount;
  const bool fromSegments = b.fromProfile && !b.fromGimbal;
  if (fromSegments && writes == b.profileWrites && sameTranslation) return false;
  const PrescribedRotationProfileMsgPayload& profile = p.prescribedRotationProfileInMsg();
  b.profileWrites = writes;
  if (fromSegments && sameProfileMotion(profile, translation, b.profile, b.translation)) {
    validatePrescribedProfile(profile, p.prescribedRotationProfileInMsg.portName().c_str());
    b.source.setWindow(profile.validFrom, profile.validUntil);
    return false;
  }
  try {
    b.source = ModulePrescribedSource::fromProfile(profile, translation, t);
  } catch (const std::invalid_argument& e) {
    rethrowFor(p.prescribedRotationProfileInMsg.portName(), e);
  }
  b.fromProfile = true;
  b.fromGimbal = b.sampled = false;
  b.profile = profile;
  b.translation = translation;
  return true;
}

bool SpacecraftHubDynamics::readHeldBody(std::size_t i, uint64_t t,
                                         const PrescribedTranslationMsgPayload& translation,
                                         bool unchangedTranslation, bool exact) {
  // A held rotation: the sampled message, or the mount's attitude when none is written.
  BodySource& b = state_.bodies[i];
  const PrescribedBodyPorts& p = *ports_[i];
  const bool rotated = p.prescribedRotationInMsg.isWritten();
  const uint64_t rotationWrites = rotated ? p.prescribedRotationInMsg.header().writeCount : 0;
  if (!b.fromProfile && rotationWrites == b.rotationWrites && unchangedTranslation) return false;
  static const PrescribedRotationMsgPayload kAtRest{};
  try {
    b.source = ModulePrescribedSource::held(rotated ? p.prescribedRotationInMsg() : kAtRest,
                                            translation, t, exact);
  } catch (const std::invalid_argument& e) {
    rethrowFor(p.prescribedRotationInMsg.portName(), e);
  }
  b.fromProfile = b.fromGimbal = false;
  b.sampled = rotated;
  b.rotationWrites = rotationWrites;
  return true;
}

void SpacecraftHubDynamics::readLoads(uint64_t t) {
  const Config& c = configUsed_;
  HubInputs& in = state_.inputs;
  in.force_N.setZero();
  in.force_B.setZero();
  in.torque_B.setZero();
  if (extForceTorqueInMsg.isWritten()) {
    const ExtForceTorqueMsgPayload& f = extForceTorqueInMsg();
    in.force_N = vec(f.forceRequestInertial);
    in.force_B = vec(f.forceRequestBody);
    in.torque_B = vec(f.torqueRequestBody);
    if (!in.force_N.allFinite() || !in.force_B.allFinite() || !in.torque_B.allFinite()) {
      throw std::invalid_argument(displayName() + ".extForceTorqueInMsg at " + formatNanos(t) +
                                  " s holds a non-finite force or torque");
    }
  }
  if (thrArrayCmdForceInMsg.isWritten() && !c.dynamics.thrusters.empty()) {
    const THRArrayCmdForceMsgPayload& cmd = thrArrayCmdForceInMsg();
    in.thrusterForces.assign(cmd.thrForce, cmd.thrForce + c.dynamics.thrusters.size());
    for (std::size_t j = 0; j < in.thrusterForces.size(); ++j) {
      if (!std::isfinite(in.thrusterForces[j]) || in.thrusterForces[j] < 0.0) {
        throw std::invalid_argument(displayName() + ".thrArrayCmdForceInMsg at " + formatNanos(t) +
                                    " s: thrForce[" + std::to_string(j) +
                                    "] must be finite and >= 0 N, got " +
                                    formatDouble(in.thrusterForces[j]));
      }
    }
  } else if (in.thrusterForces.size() != c.thrusterForces.size()) {
    in.thrusterForces = c.thrusterForces;
  }
}

// ---- outputs ---------------------------------------------------------------------------------

double SpacecraftHubDynamics::local(uint64_t t) const {
  const uint64_t o = state_.origin;
  return t >= o ? nano2sec(t - o) : -nano2sec(o - t);
}

void SpacecraftHubDynamics::evaluateSources(uint64_t t, Limit side, StageMotion& m) const {
  const std::size_t n = state_.bodies.size();
  const double t_s = local(t);
  m.p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    state_.bodies[i].source.atInto(t_s, side, m.p[i]);
    if (!isFinite(m.p[i])) {
      requireFiniteState(m.p[i], (displayName() + " prescribed state").c_str(), nano2sec(t));
    }
    requireValidState(m.p[i], (displayName() + " prescribed state").c_str(), nano2sec(t));
  }
  model_->kinematics(m.p.data(), m.k);
  m.t = t_s;
  m.side = side;
}

bool SpacecraftHubDynamics::breakpointNear(uint64_t t) {
  const double t_s = local(t);
  nearScratch_.clear();
  for (const BodySource& b : state_.bodies) {
    b.source.breakpoints(t_s - 1e-9, t_s + 1e-9, nearScratch_);
  }
  return !nearScratch_.empty();
}

void SpacecraftHubDynamics::writeOutputs(uint64_t t, const StageMotion* prior, bool sameSources,
                                         bool retimed) {
  const std::size_t n = state_.bodies.size();
  // The step's end motion is the right limit at t (hubStep's contract) of the same sources,
  // at t's local time before a re-timing (which moves the clock, not the motion).
  const StageMotion& end = workspace_.stateMotion();
  // After a re-timing a breakpoint within a nanosecond of t may fall on the other side of it in
  // the new local time (the step split or not there in the old one): evaluate afresh then.
  const bool reuse = sameSources && end.p.size() == n &&
                     (end.t == local(t) || (retimed && !breakpointNear(t)));
  const StageMotion* motion = &end;
  if (!reuse) {
    evaluateSources(t, Limit::kRight, outputMotion_);
    motion = &outputMotion_;
    if (prior != nullptr && prior->p.size() == n) {
      applyVelocityJump(*model_, *prior, outputMotion_, 0.0, state_.hub, state_.stats, workspace_,
                        &workspace_.jumps);
      takeJumps(t);
    }
  }
  lastMotion_ = motion;
  model_->outputs(state_.hub, motion->p.data(), motion->k, state_.inputs, state_.outputs);
  writeMessages(t);
}

void SpacecraftHubDynamics::writeMessages(uint64_t t) {
  const HubOutputs& o = state_.outputs;
  const HubState& x = state_.hub;
  SCStatesMsgPayload sc;
  store(x.r_BN_N, sc.r_BN_N);
  store(x.v_BN_N, sc.v_BN_N);
  store(o.r_CN_N, sc.r_CN_N);
  store(o.v_CN_N, sc.v_CN_N);
  store(x.sigma_BN, sc.sigma_BN);
  store(x.omega_BN_B, sc.omega_BN_B);
  store(o.accel.omegaDot_BN_B, sc.omegaDot_BN_B);
  store(x.TotalAccumDVBdy, sc.TotalAccumDVBdy);
  store(x.TotalAccumDV_BN_B, sc.TotalAccumDV_BN_B);
  store(x.TotalAccumDV_CN_N, sc.TotalAccumDV_CN_N);
  store(o.nonConservativeAccelpntB_B, sc.nonConservativeAccelpntB_B);
  sc.MRPSwitchCount = state_.stats.mrpSwitchCount;

  HubDynamicsMsgPayload hd;
  store(o.P_N, hd.P_N);
  store(o.H_N, hd.H_N);
  store(o.H_C_N, hd.H_C_N);
  hd.rotKineticEnergy = o.rotKineticEnergy;
  hd.orbKineticEnergy = o.orbKineticEnergy;
  hd.potentialEnergy = o.potentialEnergy;
  hd.actuatorWork = 0.0;
  for (double w : x.actuatorWork) hd.actuatorWork += w;
  hd.thrustWork = x.thrustWork;
  hd.externalWork = x.externalWork;
  const double relative = hd.actuatorWork + x.relativeLoadWork;  // relativeWork(x)
  if (std::isnan(state_.energyReference)) {
    state_.energyReference = mechanicalEnergy(o) - accumulatedWork(x);
    state_.relativeEnergyReference = o.rotKineticEnergy - relative;
  }
  hd.energyBalanceResidual = mechanicalEnergy(o) - accumulatedWork(x) - state_.energyReference;
  hd.relativeLoadWork = x.relativeLoadWork;
  hd.relativeEnergyBalanceResidual = o.rotKineticEnergy - relative - state_.relativeEnergyReference;

  // HubDynamics::outputs has checked every output and hubStep the state: no NaN leaves.
  scStateOutMsg.write(sc, moduleID, t);
  hubDynamicsOutMsg.write(hd, moduleID, t);
  for (std::size_t i = 0; i < state_.bodies.size(); ++i) {
    writeBodyState(i, o.bodies[i], x.actuatorWork[i], t);
  }
}

void SpacecraftHubDynamics::writeBodyState(std::size_t i, const BodyOutputs& b, double work,
                                           uint64_t t) {
  PrescribedBodyStateMsgPayload out;
  store(b.sigma_PN, out.sigma_PN);
  store(b.omega_PN_P, out.omega_PN_P);
  store(b.sigma_PM, out.sigma_PM);
  store(b.omega_PM_P, out.omega_PM_P);
  store(b.omegaPrime_PM_P, out.omegaPrime_PM_P);
  store(b.jointForce_M, out.jointForce_M);
  store(b.jointTorque_M, out.jointTorque_M);
  store(b.jointTorquePntP_P, out.jointTorquePntP_P);
  store(b.mountForce_B, out.mountForce_B);
  store(b.mountTorque_B, out.mountTorque_B);
  out.actuatorTorque = b.actuatorTorque;
  out.actuatorTorque2 = b.actuatorTorque2;
  out.actuatorPower = b.actuatorPower;
  out.jointTorquePower = b.jointTorquePower;
  out.jointPower = b.jointPower;
  out.actuatorWork = work;
  ports_[i]->prescribedBodyOutMsg.write(out, moduleID, t);
}

}  // namespace gimbalkit
