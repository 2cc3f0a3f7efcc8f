#include "modules/hub_dynamics_module.h"
#include "math/format.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/sim_time.h"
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

bool sameBody(const PrescribedBodyConfig& a, const PrescribedBodyConfig& b) {
  return a.mass == b.mass && a.IPntPc_P == b.IPntPc_P && a.r_PcP_P == b.r_PcP_P &&
         a.r_MB_B == b.r_MB_B && a.sigma_MB == b.sigma_MB && a.parent == b.parent;
}

bool sameThruster(const ThrusterConfig& a, const ThrusterConfig& b) {
  return a.body == b.body && a.thrLoc_P == b.thrLoc_P && a.thrDir_P == b.thrDir_P;
}

template <typename T, typename Eq>
bool sameList(const std::vector<T>& a, const std::vector<T>& b, Eq eq) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!eq(a[i], b[i])) return false;
  }
  return true;
}

// The cheap per-update test that config is still the one used at Reset: the bytes of every field
// compared in a few contiguous runs of members without padding between them (each run's length is
// checked against the sum of its members' sizes; a layout with padding returns false, and the
// caller then compares values). Bitwise equal implies equal for NaN-free values (a config that
// passed Reset has none); a bitwise difference (e.g. -0.0 for 0.0) falls back to operator==.
bool sameBytes(const void* a, const void* b, std::size_t n) { return std::memcmp(a, b, n) == 0; }

template <typename T, typename U>
std::size_t span(const T& first, const U& last) {
  return static_cast<std::size_t>(reinterpret_cast<const char*>(&last) + sizeof(U) -
                                  reinterpret_cast<const char*>(&first));
}

bool sameBits(const PrescribedBodyConfig& a, const PrescribedBodyConfig& b) {
  constexpr std::size_t kRun = sizeof(double) + sizeof(Mat3) + 3 * sizeof(Vec3) + sizeof(int);
  return span(a.mass, a.parent) == kRun && sameBytes(&a.mass, &b.mass, kRun);
}

bool sameBits(const ThrusterConfig& a, const ThrusterConfig& b) {
  constexpr std::size_t kRun = 2 * sizeof(Vec3);
  return a.body == b.body && span(a.thrLoc_P, a.thrDir_P) == kRun &&
         sameBytes(&a.thrLoc_P, &b.thrLoc_P, kRun);
}

bool sameBits(const SpacecraftHubDynamics::Config& a, const SpacecraftHubDynamics::Config& b) {
  const HubDynamicsConfig &x = a.dynamics, &y = b.dynamics;
  constexpr std::size_t kHubRun =
      sizeof(HubConfig) + sizeof(double) + sizeof(Mat3) + 3 * sizeof(Vec3) + sizeof(int);
  constexpr std::size_t kThrusterRun = 2 * sizeof(Vec3);
  constexpr std::size_t kInitRun = sizeof(double) + 6 * sizeof(Vec3);
  static_assert(sizeof(HubConfig) == sizeof(double) + sizeof(Mat3) + sizeof(Vec3));
  auto bodies = [](const PrescribedBodyConfig& u, const PrescribedBodyConfig& v) {
    return sameBits(u, v);
  };
  auto thrusters = [](const ThrusterConfig& u, const ThrusterConfig& v) { return sameBits(u, v); };
  return span(x.hub, x.prescribed.parent) == kHubRun && sameBytes(&x.hub, &y.hub, kHubRun) &&
         span(x.thruster.thrLoc_P, x.thruster.thrDir_P) == kThrusterRun &&
         sameBytes(&x.thruster.thrLoc_P, &y.thruster.thrLoc_P, kThrusterRun) &&
         sameBytes(&x.mu, &y.mu, sizeof(double)) && a.couplingMode == b.couplingMode &&
         span(a.thrust, a.r_PM_M) == kInitRun && sameBytes(&a.thrust, &b.thrust, kInitRun) &&
         a.gimbalTable == b.gimbalTable && sameList(x.furtherBodies, y.furtherBodies, bodies) &&
         sameList(x.thrusters, y.thrusters, thrusters) &&
         a.thrusterForces.size() == b.thrusterForces.size() &&
         (a.thrusterForces.empty() || sameBytes(a.thrusterForces.data(), b.thrusterForces.data(),
                                                sizeof(double) * a.thrusterForces.size()));
}

}  // namespace

bool SpacecraftHubDynamics::Config::operator==(const Config& o) const {
  const HubDynamicsConfig &x = dynamics, &y = o.dynamics;
  return x.hub.mHub == y.hub.mHub && x.hub.IHubPntBc_B == y.hub.IHubPntBc_B &&
         x.hub.r_BcB_B == y.hub.r_BcB_B && sameBody(x.prescribed, y.prescribed) &&
         x.thruster.thrLoc_P == y.thruster.thrLoc_P && x.thruster.thrDir_P == y.thruster.thrDir_P &&
         sameList(x.furtherBodies, y.furtherBodies, sameBody) &&
         sameList(x.thrusters, y.thrusters, sameThruster) && x.mu == y.mu &&
         couplingMode == o.couplingMode && thrust == o.thrust && r_BN_NInit == o.r_BN_NInit &&
         v_BN_NInit == o.v_BN_NInit && sigma_BNInit == o.sigma_BNInit &&
         omega_BN_BInit == o.omega_BN_BInit && sigma_PM == o.sigma_PM && r_PM_M == o.r_PM_M &&
         gimbalTable == o.gimbalTable && thrusterForces == o.thrusterForces;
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
    throw std::invalid_argument("gimbal motion profile: config.gimbalTable must be set");
  }
  if (profile.validFrom > profile.validUntil) {
    throw std::invalid_argument(
        "gimbal motion profile: validFrom (" + std::to_string(profile.validFrom) +
        " ns) must not exceed validUntil (" + std::to_string(profile.validUntil) + " ns)");
  }
  if (profile.kinematics != 0 && profile.kinematics != 1) {
    throw std::invalid_argument(
        "gimbal motion profile: kinematics must be 0 (step geodesic) or 1 "
        "(table), got " +
        std::to_string(profile.kinematics));
  }
  const uint64_t mine = fingerprint;
  if (profile.tableFingerprint != mine) {
    throw std::invalid_argument("gimbal motion profile: the profiler's table (fingerprint " +
                                std::to_string(profile.tableFingerprint) +
                                ") is not config.gimbalTable (" + table->source() +
                                ", fingerprint " + std::to_string(mine) +
                                "): give the dynamics the profiler's table");
  }
  s.setWindow(profile.validFrom, profile.validUntil);
  s.plan_.emplace(std::move(table), static_cast<GimbalKinematics>(profile.kinematics),
                  motionFromPayload(profile.motor1), motionFromPayload(profile.motor2), tRef,
                  profile.validFrom, profile.validUntil, profile.clampToTable != 0);
  return s;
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
    const double tau = t;  // local time: seconds since tRef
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

// ---- SpacecraftHubDynamics -------------------------------------------------------------------

int SpacecraftHubDynamics::addPrescribedBody(const PrescribedBodyConfig& b) {
  const int index = numBodies();
  if (state_.isReset) {
    throw std::runtime_error(displayName() +
                             ": addPrescribedBody after Reset (add the bodies "
                             "first, then Reset)");
  }
  if (b.parent != kHub && !(b.parent >= 0 && b.parent < index)) {
    throw std::invalid_argument(displayName() +
                                ": addPrescribedBody: parent must be kHub (-1) "
                                "or an existing body (0 to " +
                                std::to_string(index - 1) + "), got " + std::to_string(b.parent));
  }
  if (static_cast<int>(config.dynamics.furtherBodies.size()) != index - 1) {
    throw std::invalid_argument(displayName() + ": config.dynamics.furtherBodies has " +
                                std::to_string(config.dynamics.furtherBodies.size()) +
                                " entries but " + std::to_string(index - 1) +
                                " bodies were added: add further bodies with addPrescribedBody");
  }
  config.dynamics.furtherBodies.push_back(b);
  bodies_.push_back(std::make_unique<PrescribedBodyPorts>(this));
  return index;
}

PrescribedBodyPorts& SpacecraftHubDynamics::body(int i) {
  if (i < 1 || i >= numBodies()) {
    throw std::out_of_range(displayName() + ": body(" + std::to_string(i) +
                            ") has no ports of its own: further bodies are 1 to " +
                            std::to_string(numBodies() - 1) +
                            " (body 0's ports are the module's own)");
  }
  return *bodies_[static_cast<std::size_t>(i - 1)];
}

ModulePrescribedSource SpacecraftHubDynamics::readBodySource(std::size_t i, uint64_t t,
                                                             uint64_t tRef) const {
  const PrescribedBodyPorts& b = *bodies_[i - 1];
  const std::string who = "body " + std::to_string(i) + " ";
  PrescribedTranslationMsgPayload translation;
  if (b.prescribedTranslationInMsg.isWritten()) translation = b.prescribedTranslationInMsg();
  const bool exact = configUsed_.couplingMode == CouplingMode::kExact;
  try {
    if (exact && b.prescribedRotationProfileInMsg.isWritten()) {
      return ModulePrescribedSource::fromProfile(b.prescribedRotationProfileInMsg(), translation,
                                                 tRef);
    }
    PrescribedRotationMsgPayload rotation;
    if (b.prescribedRotationInMsg.isWritten()) rotation = b.prescribedRotationInMsg();
    return ModulePrescribedSource::held(rotation, translation, tRef, exact);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(displayName() + " " + who + "input at " + formatNanos(t) +
                                " s: " + e.what());
  }
}

const HubDynamics& SpacecraftHubDynamics::model() const {
  if (!model_) throw std::runtime_error(displayName() + ": model() needs Reset first");
  return *model_;
}

void SpacecraftHubDynamics::Reset(uint64_t CurrentSimNanos) {
  const std::string who = displayName() + " config: ";
  const Config& c = config;
  try {
    model_.emplace(c.dynamics);
    HubState x;
    x.r_BN_N = c.r_BN_NInit;
    x.v_BN_N = c.v_BN_NInit;
    x.sigma_BN = c.sigma_BNInit;
    x.omega_BN_B = c.omega_BN_BInit;
    validateState(x);
    requireFinite("sigma_PM", c.sigma_PM);
    requireFinite("r_PM_M", c.r_PM_M);
    if (!std::isfinite(c.thrust) || c.thrust < 0.0) {
      throw std::invalid_argument("thrust must be finite and >= 0 N, got " +
                                  formatDouble(c.thrust));
    }
    if (c.couplingMode != CouplingMode::kExact && c.couplingMode != CouplingMode::kSampled) {
      throw std::invalid_argument("couplingMode must be kExact or kSampled, got " +
                                  std::to_string(static_cast<int>(c.couplingMode)));
    }
    if (gimbalMotionProfileInMsg.isLinked() && !c.gimbalTable) {
      throw std::invalid_argument(
          "gimbalTable must be set (the profiler's LookupTable) when gimbalMotionProfileInMsg is "
          "connected");
    }
    gimbalTableFingerprint_ = c.gimbalTable ? tableFingerprint(*c.gimbalTable) : 0;
    if (c.dynamics.furtherBodies.size() != bodies_.size()) {
      throw std::invalid_argument(
          "dynamics.furtherBodies has " + std::to_string(c.dynamics.furtherBodies.size()) +
          " entries but " + std::to_string(bodies_.size()) +
          " bodies were added: add further bodies with addPrescribedBody (it creates their ports)");
    }
    if (thrArrayCmdForceInMsg.isLinked() &&
        c.dynamics.thrusters.size() > static_cast<std::size_t>(kMaxThrusters)) {
      throw std::invalid_argument("dynamics.thrusters has " +
                                  std::to_string(c.dynamics.thrusters.size()) +
                                  " entries, more than thrArrayCmdForceInMsg holds (" +
                                  std::to_string(kMaxThrusters) + ")");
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
    state_ = State{};
    x.actuatorWork.assign(model_->numBodies(), 0.0);
    state_.hub = x;
  } catch (const std::invalid_argument& e) {
    model_.reset();
    state_ = State{};
    throw std::invalid_argument(who + e.what());
  }
  configUsed_ = c;
  state_.lastUpdateTime = CurrentSimNanos;
  state_.furtherSources.resize(bodies_.size());
  jumpLog_.clear();
  workspace_.end.t = std::nan("");
  readInputs(CurrentSimNanos);
  state_.energyReference = std::nan("");  // set by the outputs at Reset: the residual is then 0
  // The initial state goes with the motion just before t0: a jump at t0 is applied (kExact).
  listSources();  // state_.source and furtherSources stay where they are until the next Reset
  const StageMotion* prior = nullptr;
  if (c.couplingMode == CouplingMode::kExact) {
    const double t0 = state_.source.local(CurrentSimNanos);
    priorMotion_.p.resize(sourceList_.size());
    for (std::size_t i = 0; i < sourceList_.size(); ++i) {
      sourceList_[i]->atInto(t0, Limit::kLeft, priorMotion_.p[i]);
      requireValidState(priorMotion_.p[i], (displayName() + " prescribed state").c_str(),
                        nano2sec(CurrentSimNanos));
    }
    model_->kinematics(priorMotion_.p.data(), priorMotion_.k);
    prior = &priorMotion_;
  }
  writeOutputs(CurrentSimNanos, prior, false);
  state_.isReset = true;
}

void SpacecraftHubDynamics::listSources() {
  sourceList_.clear();
  sourceList_.push_back(&state_.source);
  for (const ModulePrescribedSource& s : state_.furtherSources) sourceList_.push_back(&s);
}

void SpacecraftHubDynamics::moveJumps(uint64_t origin) {
  for (VelocityJumpEvent& e : workspace_.jumps) {
    const double ns = std::nearbyint(e.t * 1e9);
    e.time_ns = ns <= 0.0 ? origin - static_cast<uint64_t>(-ns) : origin + static_cast<uint64_t>(ns);
    e.t = nano2sec(e.time_ns);
    jumpLog_.push_back(std::move(e));
  }
  workspace_.jumps.clear();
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
    const ModulePrescribedSource& src = state_.source;
    for (std::size_t i = 0; i <= state_.furtherSources.size(); ++i) {
      const ModulePrescribedSource& s = i == 0 ? src : state_.furtherSources[i - 1];
      if (s.isProfile() && CurrentSimNanos > s.validUntil()) {
        throw std::runtime_error(displayName() + ": the prescribed rotation profile" +
                                 (i == 0 ? std::string() : " of body " + std::to_string(i)) +
                                 " read at " + formatNanos(last) + " s is valid until " +
                                 formatNanos(s.validUntil()) + " s, short of this update at " +
                                 formatNanos(CurrentSimNanos) +
                                 " s (raise the profiler's profileHorizon)");
      }
    }
    // The profile in use: the gimbal motion profile (it takes precedence) or the segments.
    const bool gimbalProfile = src.plan() != nullptr;
    const bool profileWritten = gimbalProfile ? gimbalMotionProfileInMsg.isWritten()
                                              : prescribedRotationProfileInMsg.isWritten();
    const uint64_t profileTime = !profileWritten ? 0
                                 : gimbalProfile ? gimbalMotionProfileInMsg.timeWritten()
                                                 : prescribedRotationProfileInMsg.timeWritten();
    if (src.isProfile() && !state_.midStepProfileWarned && profileWritten && profileTime > last &&
        profileTime < CurrentSimNanos) {
      state_.midStepProfileWarned = true;
      warn(std::string(gimbalProfile ? "gimbalMotionProfileInMsg"
                                     : "prescribedRotationProfileInMsg") +
           " was rewritten at t = " + formatNanos(profileTime) + " s, inside the dynamics step [" +
           formatNanos(last) + ", " + formatNanos(CurrentSimNanos) +
           "] s, which integrates the profile read at its start: a command arriving then is "
           "seen one step late. Make the profiler's period a multiple of the dynamics step.");
    }
    IntegrationOptions options;
    options.mode = configUsed_.couplingMode;
    bool furtherSampled = false;  // a further body with a sampled rotation and no profile
    for (std::size_t i = 0; i < state_.furtherSources.size(); ++i) {
      furtherSampled = furtherSampled || (!state_.furtherSources[i].isProfile() &&
                                          bodies_[i]->prescribedRotationInMsg.isWritten());
    }
    if (options.mode == CouplingMode::kExact &&
        ((!src.isProfile() && prescribedRotationInMsg.isWritten()) || furtherSampled)) {
      // A sampled rotation has no exact motion: hold its accelerations and integrate sigma_PM
      // (kSampled) rather than freeze an attitude that has a rate.
      options.mode = CouplingMode::kSampled;
      if (state_.sampledFallbackSteps == 0) {
        warn("couplingMode kExact, but prescribedRotationProfileInMsg " +
             std::string(prescribedRotationProfileInMsg.isLinked() ? "has not been written"
                                                                   : "is not connected") +
             " at t = " + formatNanos(last) +
             " s: integrating the sampled prescribedRotationInMsg as kSampled (accelerations "
             "held, sigma_PM integrated); momentum is then conserved only to the sampling "
             "error. Connect the profiler's prescribedRotationProfileOutMsg for exact "
             "coupling.");
      }
      ++state_.sampledFallbackSteps;
    }
    // The outputs written at t_prev evaluated the accelerations and powers the first stage needs.
    hubStep(*model_, state_.hub, src.local(last), src.local(CurrentSimNanos), sourceList_,
            state_.inputs, options, state_.stats, workspace_, &state_.outputs);
    takeJumps(src.origin());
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
  const bool rebuilt = readInputs(CurrentSimNanos);
  writeOutputs(CurrentSimNanos, prior, exactEnd && !rebuilt);
}

bool SpacecraftHubDynamics::readInputs(uint64_t t) {
  bool rebuilt = true;
  const Config& c = configUsed_;
  // With further bodies every source is rebuilt here, all with local time origin t.
  if (!bodies_.empty()) state_.sourceFromProfile = false;
  PrescribedTranslationMsgPayload translation;
  if (prescribedTranslationInMsg.isWritten()) {
    translation = prescribedTranslationInMsg();
  } else {
    store(c.r_PM_M, translation.r_PM_M);
  }
  const bool exact = c.couplingMode == CouplingMode::kExact;
  try {
    if (exact && gimbalMotionProfileInMsg.isWritten()) {
      // Both motors' descriptions: rebuilt at every write (the plan covers its window only).
      const uint64_t gimbalWrites = gimbalMotionProfileInMsg.header().writeCount;
      const uint64_t translationWrites = prescribedTranslationInMsg.isWritten()
                                             ? prescribedTranslationInMsg.header().writeCount
                                             : 0;
      if (!state_.sourceFromProfile || gimbalWrites != state_.sourceGimbalWrites ||
          translationWrites != state_.sourceTranslationWrites) {
        state_.source = ModulePrescribedSource::fromGimbalProfile(
            gimbalMotionProfileInMsg(), translation, t, c.gimbalTable, gimbalTableFingerprint_);
      } else {
        rebuilt = false;
      }
      state_.sourceFromProfile = true;
      state_.sourceGimbalWrites = gimbalWrites;
      state_.sourceProfileWrites = 0;
      state_.sourceTranslationWrites = translationWrites;
    } else if (exact && prescribedRotationProfileInMsg.isWritten()) {
      // The profile changes only when the profiler writes it: rebuild the source then.
      const uint64_t profileWrites = prescribedRotationProfileInMsg.header().writeCount;
      const uint64_t translationWrites = prescribedTranslationInMsg.isWritten()
                                             ? prescribedTranslationInMsg.header().writeCount
                                             : 0;
      if (!state_.sourceFromProfile || state_.source.plan() != nullptr ||
          profileWrites != state_.sourceProfileWrites ||
          translationWrites != state_.sourceTranslationWrites) {
        const PrescribedRotationProfileMsgPayload& profile = prescribedRotationProfileInMsg();
        // A rewrite with the same segments (a step spans many profiler updates) and the same
        // fixed translation describes the same motion: only the window moves.
        // (sourceProfile_ was validated: an equal numSegments is in range.)
        const bool sameMotion =
            state_.sourceFromProfile && profile.numSegments == sourceProfile_.numSegments &&
            std::memcmp(profile.segments, sourceProfile_.segments,
                        static_cast<std::size_t>(profile.numSegments) *
                            sizeof(PrescribedRotationSegmentPayload)) == 0 &&
            std::memcmp(&translation, &sourceTranslation_, sizeof(translation)) == 0 &&
            vec(translation.rPrime_PM_M).isZero(0.0) &&
            vec(translation.rPrimePrime_PM_M).isZero(0.0);
        if (sameMotion) {
          validatePrescribedProfile(profile, "prescribedRotationProfileInMsg");
          state_.source.setWindow(profile.validFrom, profile.validUntil);
          rebuilt = false;
        } else {
          state_.source = ModulePrescribedSource::fromProfile(profile, translation, t);
          sourceProfile_ = profile;
          sourceTranslation_ = translation;
        }
        state_.sourceFromProfile = true;
        state_.sourceProfileWrites = profileWrites;
        state_.sourceTranslationWrites = translationWrites;
      } else {
        rebuilt = false;
      }
    } else {
      state_.sourceFromProfile = false;
      PrescribedRotationMsgPayload rotation;
      if (prescribedRotationInMsg.isWritten()) {
        rotation = prescribedRotationInMsg();
      } else {
        store(c.sigma_PM, rotation.sigma_PM);
      }
      state_.source = ModulePrescribedSource::held(rotation, translation, t, exact);
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(displayName() + " input at " + formatNanos(t) + " s: " + e.what());
  }
  for (std::size_t i = 1; i <= bodies_.size(); ++i) {
    state_.furtherSources[i - 1] = readBodySource(i, t, t);
  }
  if (!bodies_.empty()) rebuilt = true;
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
  in.thrust = c.thrust;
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
  } else {
    in.thrusterForces = c.thrusterForces;
  }
  return rebuilt;
}

void SpacecraftHubDynamics::writeOutputs(uint64_t t, const StageMotion* prior, bool sameSources) {
  const double t_s = state_.source.local(t);
  const std::size_t n = 1 + state_.furtherSources.size();
  auto sourceOf = [&](std::size_t i) -> const ModulePrescribedSource& {
    return i == 0 ? state_.source : state_.furtherSources[i - 1];
  };
  // The step's end motion is the right limit at t_s (hubStep's contract) of the same sources.
  const StageMotion& lastStage = workspace_.stateMotion();
  const bool reuse = sameSources && lastStage.t == t_s && lastStage.p.size() == n;
  HubOutputs& o = state_.outputs;
  const StageMotion* motion = &lastStage;
  if (!reuse) {
    StageMotion& m = outputMotion_;
    m.p.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      m.p[i] = sourceOf(i).at(t_s, Limit::kRight);
      if (!isFinite(m.p[i])) {
        requireFiniteState(m.p[i], (displayName() + " prescribed state").c_str(), nano2sec(t));
      }
      requireValidState(m.p[i], (displayName() + " prescribed state").c_str(), nano2sec(t));
    }
    model_->kinematics(m.p.data(), m.k);
    m.t = t_s;
    m.side = Limit::kRight;
    motion = &m;
    if (prior != nullptr && prior->p.size() == n) {
      applyVelocityJump(*model_, *prior, m, 0.0, state_.hub, state_.stats, workspace_,
                        &workspace_.jumps);
      takeJumps(t);
    }
  }
  lastMotion_ = motion;
  model_->outputs(state_.hub, motion->p.data(), motion->k, state_.inputs, o);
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
  store(o.sigma_PN, hd.sigma_PN);
  store(o.omega_PN_P, hd.omega_PN_P);
  store(o.mountForce_B, hd.mountForce_B);
  store(o.mountTorque_B, hd.mountTorque_B);
  store(o.mountTorquePntP_P, hd.mountTorquePntP_P);
  hd.jointPower = o.jointPower;
  // The gimbal plan's prescribed states carry the motors' Jacobian columns and rates.
  hd.motor1Torque = o.jointTorque1;
  hd.motor2Torque = o.jointTorque2;
  hd.motorPower = o.jointTorquePower;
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
  writeBodyState(prescribedBodyOutMsg, o.bodies[0], x.actuatorWork[0], t);
  for (std::size_t i = 1; i < n; ++i) {
    writeBodyState(bodies_[i - 1]->prescribedBodyOutMsg, o.bodies[i], x.actuatorWork[i], t);
  }
}

void SpacecraftHubDynamics::writeBodyState(Message<PrescribedBodyStateMsgPayload>& msg,
                                           const BodyOutputs& b, double work, uint64_t t) {
  PrescribedBodyStateMsgPayload out;
  store(b.sigma_PN, out.sigma_PN);
  store(b.omega_PN_P, out.omega_PN_P);
  store(b.sigma_PM, out.sigma_PM);
  store(b.omega_PM_P, out.omega_PM_P);
  store(b.omegaPrime_PM_P, out.omegaPrime_PM_P);
  store(b.jointForce_M, out.jointForce_M);
  store(b.jointTorque_M, out.jointTorque_M);
  out.actuatorTorque = b.actuatorTorque;
  out.actuatorTorque2 = b.actuatorTorque2;
  out.actuatorPower = b.actuatorPower;
  out.actuatorWork = work;
  msg.write(out, moduleID, t);
}

}  // namespace gimbalkit
