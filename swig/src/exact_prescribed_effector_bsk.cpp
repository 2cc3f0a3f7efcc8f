#include "exact_prescribed_effector_bsk.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynamics/hub_dynamics.h"
#include "dynamics/joint_torques.h"
#include "dynamics/prescribed_effector_terms.h"
#include "dynamics/prescribed_tree_terms.h"
#include "dynamics/velocity_jump.h"
#include "framework/sim_time.h"
#include "modules/profile_stage_motion.h"
#include "payload_bridge.h"
#include "split_protocol.h"
#include "value_checks.h"

namespace gkbsk {

namespace {

using gimbalkit::Mat3;
using gimbalkit::Vec3;

constexpr const char* kClass = "ExactPrescribedMotionStateEffector";

Vec3 vec(const double (&a)[3]) { return Vec3(a[0], a[1], a[2]); }

void store(const Vec3& v, double (&a)[3]) {
  a[0] = v(0);
  a[1] = v(1);
  a[2] = v(2);
}

Vec3 requireFinite3(const std::string& name, Eigen::Vector3d v) {
  if (!v.allFinite()) {
    throw std::invalid_argument(name + " must be finite, got [" + formatDouble(v(0)) + ", " +
                                formatDouble(v(1)) + ", " + formatDouble(v(2)) + "]");
  }
  return v;
}

// Basilisk's own MRP -> DCM (Eigen::MRPd::toRotationMatrix gives [BM] for sigma_MB), so a platform
// at rest has exactly the frames of Basilisk's prescribedMotionStateEffector.
Mat3 dcmFromMrpBsk(const Vec3& sigma) {
  Eigen::MRPd s;
  s = sigma;
  return s.toRotationMatrix();
}

}  // namespace

namespace {

// One body of the tree: its config, rest state, table, ports and the motion cached for the step.
struct Body {
  gimbalkit::PrescribedBodyConfig config{};
  Vec3 sigma_PM{Vec3::Zero()};  // attitude before any profile
  Vec3 r_PM_M{Vec3::Zero()};    // position without a translation input
  GimbalTable gimbalTable{};    // the profiler's table (shared), for gimbalMotionProfileInMsg
  ExactPrescribedBodyPorts* ports{nullptr};              // body 0: the effector itself
  std::unique_ptr<ExactPrescribedBodyPorts> ownPorts{};  // bodies 1, 2, ...
  gimbalkit::StepMotion motion{};
  bool haveProfile{false};
  // The payload the cached motion was built from: a profile is re-validated only when the
  // message holds another one (a writer may rewrite it at the same time, e.g. Reset then the
  // first update at t = 0, so the write time does not tell).
  PrescribedRotationProfileMsgPayload profileBytes{};
  bool haveGimbalProfile{false};  // the cached motion is a gimbal motion profile's
  GimbalMotionProfileMsgPayload gimbalBytes{};
  std::string name{};  // as errors name it (bodyName), set when the spacecraft registers it
};

// A body's load at the last equations-of-motion evaluation (mountReactionOutMsg).
struct BodyReaction {
  gimbalkit::MountReaction reaction{};
  gimbalkit::JointTorques torques{};
  Vec3 jointForce_M{Vec3::Zero()};
  Vec3 jointTorque_M{Vec3::Zero()};
  double actuatorPower{0.0};
};

}  // namespace

struct ExactPrescribedMotionStateEffector::Impl {
  // Config (set by addBody, addThruster and the setters before the spacecraft links the effector).
  std::vector<Body> bodies{};
  std::vector<gimbalkit::TreeThruster> thrusters{};

  // State.
  std::vector<gimbalkit::PrescribedTreeBody> tree{};  // configs and [FM], built when registered
  Eigen::MatrixXd* jumpProperty{nullptr};             // split_protocol.h
  Eigen::MatrixXd* velocityJumpProperty{nullptr};     // split_protocol.h (null: hub names unknown)
  Eigen::MatrixXd* mSc{nullptr};                      // the spacecraft's m_SC, centerOfMassSC,
  Eigen::MatrixXd* cSc_B{nullptr};                    // inertiaSC properties (the velocity jump)
  Eigen::MatrixXd* ISc_B{nullptr};
  uint64_t velocityJumpsArmed{0};
  StateData* hubPosition{nullptr};
  StateData* hubVelocity{nullptr};
  StateData* hubSigma{nullptr};
  StateData* hubOmega{nullptr};
  // The stage being served: time, step start, every body's prescribed state and terms, the
  // thrusters' loads and the sums.
  bool haveStage{false};
  double stageTime{0.0};
  double stageStepStart{0.0};
  std::vector<gimbalkit::PrescribedState> states{};
  std::vector<gimbalkit::PrescribedEffectorTerms> terms{};
  std::vector<gimbalkit::TreeLoad> loads{};
  gimbalkit::PrescribedTreeSums sums{};
  Vec3 omega_BN_B{Vec3::Zero()};
  Vec3 g_N{Vec3::Zero()};
  std::vector<gimbalkit::MountReaction> mountReactions{};
  std::vector<BodyReaction> reactions{};
  // Scratch of the velocity jump and the outputs: the right limits at an instant.
  std::vector<gimbalkit::PrescribedState> otherStates{};
  std::vector<gimbalkit::PrescribedEffectorTerms> otherTerms{};
  uint64_t stageCount{0};
  bool linked{false};

  double stepStart() const { return (*jumpProperty)(0, 0); }
};

ExactPrescribedMotionStateEffector::ExactPrescribedMotionStateEffector()
    : impl_(std::make_unique<Impl>()) {
  effProps.mEff = 0.0;
}
ExactPrescribedMotionStateEffector::~ExactPrescribedMotionStateEffector() = default;

namespace {

// Body `index`'s config checked by gimbalkit's validator (which names the field, the value and
// the allowed range), as a body on the hub (the parent is checked by the caller).
void checkBody(const char* setter, const gimbalkit::PrescribedBodyConfig& body,
               std::size_t index = 0) {
  gimbalkit::HubDynamicsConfig cfg;
  gimbalkit::PrescribedBodyConfig onHub = body;
  onHub.parent = gimbalkit::kHub;
  cfg.bodies = {onHub};
  try {
    gimbalkit::validateConfig(cfg);
  } catch (const std::invalid_argument& e) {
    std::string what = e.what();
    const std::string checked = "bodies[0]";  // the validator's name of the one body checked
    if (const auto at = what.find(checked); at != std::string::npos) {
      what.replace(at, checked.size(), "bodies[" + std::to_string(index) + "]");
    }
    throw std::invalid_argument(std::string(kClass) + "." + setter + ": " + what);
  }
}

std::string who(const std::string& modelTag) {
  return std::string(kClass) + " \"" + modelTag + "\"";
}

// Body i as errors name it: the effector's own ports for body 0, body(i) for the others.
std::string bodyName(const std::string& modelTag, std::size_t i) {
  return i == 0 ? who(modelTag) : who(modelTag) + ".body(" + std::to_string(i) + ")";
}

Body& body0(std::vector<Body>& bodies, ExactPrescribedBodyPorts* self) {
  if (bodies.empty()) {
    Body& b = bodies.emplace_back();
    b.ports = self;
  }
  return bodies.front();
}

// A body index from Python, checked.
std::size_t index(const char* method, int i, std::size_t n) {
  if (i < 0 || static_cast<std::size_t>(i) >= n) {
    throw std::invalid_argument(std::string(kClass) + "." + method +
                                ": body index must be in [0, " +
                                std::to_string(static_cast<long>(n) - 1) + "] (" +
                                std::to_string(n) + " bodies), got " + std::to_string(i));
  }
  return static_cast<std::size_t>(i);
}

const Body& defaultBody() {
  static const Body b{};
  return b;
}

}  // namespace

void ExactPrescribedMotionStateEffector::setMass(double mass) {
  gimbalkit::PrescribedBodyConfig b = body0(impl_->bodies, this).config;
  b.mass = mass;
  checkBody("setMass", b);
  impl_->bodies.front().config = b;
}
void ExactPrescribedMotionStateEffector::setIPntPc_P(Eigen::Matrix3d IPntPc_P) {
  gimbalkit::PrescribedBodyConfig b = body0(impl_->bodies, this).config;
  b.IPntPc_P = IPntPc_P;
  checkBody("setIPntPc_P", b);
  impl_->bodies.front().config = b;
}
void ExactPrescribedMotionStateEffector::setR_PcP_P(Eigen::Vector3d r_PcP_P) {
  const Vec3 v = requireFinite3(std::string(kClass) + ".setR_PcP_P: r_PcP_P [m]", r_PcP_P);
  body0(impl_->bodies, this).config.r_PcP_P = v;
}
void ExactPrescribedMotionStateEffector::setR_MB_B(Eigen::Vector3d r_MB_B) {
  const Vec3 v = requireFinite3(std::string(kClass) + ".setR_MB_B: r_MB_B [m]", r_MB_B);
  body0(impl_->bodies, this).config.r_MB_B = v;
}
void ExactPrescribedMotionStateEffector::setSigma_MB(Eigen::Vector3d sigma_MB) {
  const Vec3 v = requireFinite3(std::string(kClass) + ".setSigma_MB: sigma_MB", sigma_MB);
  body0(impl_->bodies, this).config.sigma_MB = v;
}
void ExactPrescribedMotionStateEffector::setSigma_PM(Eigen::Vector3d sigma_PM) {
  const Vec3 v = requireFinite3(std::string(kClass) + ".setSigma_PM: sigma_PM", sigma_PM);
  body0(impl_->bodies, this).sigma_PM = v;
}
void ExactPrescribedMotionStateEffector::setR_PM_M(Eigen::Vector3d r_PM_M) {
  const Vec3 v = requireFinite3(std::string(kClass) + ".setR_PM_M: r_PM_M [m]", r_PM_M);
  body0(impl_->bodies, this).r_PM_M = v;
}
void ExactPrescribedMotionStateEffector::setGimbalTable(const GimbalTable& table) {
  if (!table.isSet()) {
    throw std::invalid_argument(std::string(kClass) +
                                ".setGimbalTable: the handle holds no table (give it "
                                "gimbalProfiler.getTable() after the profiler's setTableFile)");
  }
  body0(impl_->bodies, this).gimbalTable = table;
}

namespace {
const Body& first(const std::vector<Body>& bodies) {
  return bodies.empty() ? defaultBody() : bodies.front();
}
}  // namespace

GimbalTable ExactPrescribedMotionStateEffector::getGimbalTable() const {
  return first(impl_->bodies).gimbalTable;
}
double ExactPrescribedMotionStateEffector::getMass() const {
  return first(impl_->bodies).config.mass;
}
Eigen::Matrix3d ExactPrescribedMotionStateEffector::getIPntPc_P() const {
  return first(impl_->bodies).config.IPntPc_P;
}
Eigen::Vector3d ExactPrescribedMotionStateEffector::getR_PcP_P() const {
  return first(impl_->bodies).config.r_PcP_P;
}
Eigen::Vector3d ExactPrescribedMotionStateEffector::getR_MB_B() const {
  return first(impl_->bodies).config.r_MB_B;
}
Eigen::Vector3d ExactPrescribedMotionStateEffector::getSigma_MB() const {
  return first(impl_->bodies).config.sigma_MB;
}
Eigen::Vector3d ExactPrescribedMotionStateEffector::getSigma_PM() const {
  return first(impl_->bodies).sigma_PM;
}
Eigen::Vector3d ExactPrescribedMotionStateEffector::getR_PM_M() const {
  return first(impl_->bodies).r_PM_M;
}
uint64_t ExactPrescribedMotionStateEffector::getStageCount() const { return impl_->stageCount; }
uint64_t ExactPrescribedMotionStateEffector::getVelocityJumpCount() const {
  return impl_->velocityJumpsArmed;
}

// ---- the tree ----------------------------------------------------------------------------------

int ExactPrescribedMotionStateEffector::addBody(double mass, Eigen::Matrix3d IPntPc_P,
                                                Eigen::Vector3d r_PcP_P, Eigen::Vector3d r_MB_B,
                                                Eigen::Vector3d sigma_MB, int parent) {
  Impl& m = *impl_;
  if (m.linked) {
    throw std::runtime_error(who(ModelTag) +
                             ".addBody: the spacecraft has linked the effector already: add "
                             "every body before InitializeSimulation");
  }
  const auto n = static_cast<int>(m.bodies.size());
  if (parent != gimbalkit::kHub && !(parent >= 0 && parent < n)) {
    throw std::invalid_argument(
        std::string(kClass) + ".addBody: parent must be -1 (the hub)" +
        (n > 0 ? " or an earlier body (0 to " + std::to_string(n - 1) + ")" : std::string()) +
        ", got " + std::to_string(parent));
  }
  gimbalkit::PrescribedBodyConfig c;
  c.mass = mass;
  c.IPntPc_P = IPntPc_P;
  c.r_PcP_P = requireFinite3(std::string(kClass) + ".addBody: r_PcP_P [m]", r_PcP_P);
  c.r_MB_B = requireFinite3(std::string(kClass) + ".addBody: r_MB_B [m]", r_MB_B);
  c.sigma_MB = requireFinite3(std::string(kClass) + ".addBody: sigma_MB", sigma_MB);
  checkBody("addBody", c, static_cast<std::size_t>(n));
  c.parent = parent;
  Body& b = m.bodies.emplace_back();
  b.config = c;
  if (n == 0) {
    b.ports = this;
  } else {
    b.ownPorts = std::make_unique<ExactPrescribedBodyPorts>();
    b.ports = b.ownPorts.get();
  }
  return n;
}

int ExactPrescribedMotionStateEffector::getNumBodies() const {
  return static_cast<int>(impl_->bodies.size());
}

ExactPrescribedBodyPorts& ExactPrescribedMotionStateEffector::body(int i) {
  if (i == 0) return *this;  // the effector's own ports, whether or not body 0 exists yet
  return *impl_->bodies[index("body", i, impl_->bodies.size())].ports;
}

int ExactPrescribedMotionStateEffector::getBodyParent(int i) const {
  return impl_->bodies[index("getBodyParent", i, impl_->bodies.size())].config.parent;
}

void ExactPrescribedMotionStateEffector::setBodySigma_PM(int i, Eigen::Vector3d sigma_PM) {
  const std::size_t k = index("setBodySigma_PM", i, impl_->bodies.size());
  impl_->bodies[k].sigma_PM =
      requireFinite3(std::string(kClass) + ".setBodySigma_PM: sigma_PM", sigma_PM);
}

void ExactPrescribedMotionStateEffector::setBodyR_PM_M(int i, Eigen::Vector3d r_PM_M) {
  const std::size_t k = index("setBodyR_PM_M", i, impl_->bodies.size());
  impl_->bodies[k].r_PM_M =
      requireFinite3(std::string(kClass) + ".setBodyR_PM_M: r_PM_M [m]", r_PM_M);
}

void ExactPrescribedMotionStateEffector::setBodyGimbalTable(int i, const GimbalTable& table) {
  const std::size_t k = index("setBodyGimbalTable", i, impl_->bodies.size());
  if (!table.isSet()) {
    throw std::invalid_argument(std::string(kClass) +
                                ".setBodyGimbalTable: the handle holds no "
                                "table (give it gimbalProfiler.getTable() after the profiler's "
                                "setTableFile)");
  }
  impl_->bodies[k].gimbalTable = table;
}

Eigen::Vector3d ExactPrescribedMotionStateEffector::getBodySigma_PM(int i) const {
  return impl_->bodies[index("getBodySigma_PM", i, impl_->bodies.size())].sigma_PM;
}

Eigen::Vector3d ExactPrescribedMotionStateEffector::getBodyR_PM_M(int i) const {
  return impl_->bodies[index("getBodyR_PM_M", i, impl_->bodies.size())].r_PM_M;
}

int ExactPrescribedMotionStateEffector::addThruster(int body, Eigen::Vector3d thrLoc_P,
                                                    Eigen::Vector3d thrDir_P, double thrust) {
  Impl& m = *impl_;
  if (m.linked) {
    throw std::runtime_error(who(ModelTag) +
                             ".addThruster: the spacecraft has linked the "
                             "effector already: add every thruster before InitializeSimulation");
  }
  gimbalkit::TreeThruster t;
  t.body = static_cast<int>(index("addThruster", body, m.bodies.size()));
  t.thrLoc_P = requireFinite3(std::string(kClass) + ".addThruster: thrLoc_P [m]", thrLoc_P);
  const Vec3 dir = requireFinite3(std::string(kClass) + ".addThruster: thrDir_P", thrDir_P);
  if (!(dir.norm() > 0.0)) {
    throw std::invalid_argument(std::string(kClass) +
                                ".addThruster: thrDir_P must have a nonzero norm, got [0, 0, 0]");
  }
  t.thrDir_P = dir.normalized();
  m.thrusters.push_back(t);
  const int j = static_cast<int>(m.thrusters.size()) - 1;
  setThrust(j, thrust);
  return j;
}

void ExactPrescribedMotionStateEffector::setThrust(int j, double thrust) {
  Impl& m = *impl_;
  if (j < 0 || static_cast<std::size_t>(j) >= m.thrusters.size()) {
    throw std::invalid_argument(std::string(kClass) + ".setThrust: thruster index must be in [0, " +
                                std::to_string(static_cast<long>(m.thrusters.size()) - 1) +
                                "], got " + std::to_string(j));
  }
  if (!std::isfinite(thrust) || thrust < 0.0) {
    throw std::invalid_argument(std::string(kClass) +
                                ".setThrust: thrust [N] must be finite and "
                                ">= 0, got " +
                                formatDouble(thrust));
  }
  m.thrusters[static_cast<std::size_t>(j)].thrust = thrust;
}

double ExactPrescribedMotionStateEffector::getThrust(int j) const {
  if (j < 0 || static_cast<std::size_t>(j) >= impl_->thrusters.size()) {
    throw std::invalid_argument(std::string(kClass) + ".getThrust: thruster index must be in [0, " +
                                std::to_string(static_cast<long>(impl_->thrusters.size()) - 1) +
                                "], got " + std::to_string(j));
  }
  return impl_->thrusters[static_cast<std::size_t>(j)].thrust;
}

int ExactPrescribedMotionStateEffector::getNumThrusters() const {
  return static_cast<int>(impl_->thrusters.size());
}

// ---- linking -----------------------------------------------------------------------------------

void ExactPrescribedMotionStateEffector::createProperties(DynParamManager& states) {
  Impl& m = *impl_;
  // No states of its own; the property through which the splitting integrator and the effector
  // agree on the sub-step start and the jump instants (split_protocol.h).
  const std::string id = std::to_string(reinterpret_cast<uintptr_t>(this));
  m.jumpProperty =
      states.createProperty(std::string(kJumpPropertyPrefix) + id, Eigen::MatrixXd::Zero(1, 1));
  m.velocityJumpProperty = nullptr;
  const std::string v = getStateNameOfVelocity(), w = getStateNameOfOmega(),
                    sg = getStateNameOfSigma();
  if (!v.empty() && !w.empty() && !sg.empty()) {
    const std::string sep(1, kVelocityJumpNameSeparator);
    m.velocityJumpProperty = states.createProperty(
        std::string(kVelocityJumpPropertyPrefix) + id + sep + v + sep + w + sep + sg,
        Eigen::MatrixXd::Zero(0, kVelocityJumpColumns));
  }
}

void ExactPrescribedMotionStateEffector::registerStates(DynParamManager& states) {
  Impl& m = *impl_;
  body0(m.bodies, this);  // an effector given nothing carries the one default body
  createProperties(states);
  m.velocityJumpsArmed = 0;
  m.haveStage = false;
  m.stageCount = 0;
  m.tree.clear();
  // The spacecraft computes mass properties at t = 0 before it links the effectors: from the
  // latest window start of the profiles written.
  double t0 = 0.0;
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    Body& b = m.bodies[i];
    m.tree.push_back({b.config, dcmFromMrpBsk(b.config.sigma_MB)});
    b.name = bodyName(ModelTag, i);
    b.haveProfile = b.haveGimbalProfile = false;
    ExactPrescribedBodyPorts& p = *b.ports;
    if (p.gimbalMotionProfileInMsg.isLinked() && !b.gimbalTable.isSet()) {
      throw std::invalid_argument(bodyName(ModelTag, i) +
                                  ".gimbalMotionProfileInMsg is connected but no gimbal table "
                                  "is set: call " +
                                  (i == 0 ? std::string("setGimbalTable(")
                                          : "setBodyGimbalTable(" + std::to_string(i) + ", ") +
                                  "gimbalProfiler.getTable())");
    }
    if (p.gimbalMotionProfileInMsg.isLinked() && p.gimbalMotionProfileInMsg.isWritten()) {
      t0 = std::max(t0, gimbalkit::nano2sec(p.gimbalMotionProfileInMsg().validFrom));
    } else if (p.prescribedRotationProfileInMsg.isLinked() &&
               p.prescribedRotationProfileInMsg.isWritten()) {
      t0 = std::max(t0, gimbalkit::nano2sec(p.prescribedRotationProfileInMsg().validFrom));
    }
  }
  effProps.mEff = 0.0;
  for (const Body& b : m.bodies) effProps.mEff += b.config.mass;
  cacheStep(t0);
}

void ExactPrescribedMotionStateEffector::linkInStates(DynParamManager& states) {
  Impl& m = *impl_;
  if (!m.jumpProperty) {
    throw std::runtime_error(who(ModelTag) + ": linkInStates before registerStates");
  }
  auto state = [&](const std::string& name) -> StateData* {
    return name.empty() ? nullptr : states.getStateObject(name);
  };
  m.hubPosition = state(getStateNameOfPosition());
  m.hubVelocity = state(getStateNameOfVelocity());
  m.hubSigma = state(getStateNameOfSigma());
  m.hubOmega = state(getStateNameOfOmega());
  auto property = [&](const std::string& name) -> Eigen::MatrixXd* {
    return name.empty() ? nullptr : states.getPropertyReference(name);
  };
  m.mSc = property(getPropName_m_SC());
  m.cSc_B = property(getPropName_centerOfMassSC());
  m.ISc_B = property(getPropName_inertiaSC());
  m.linked = true;
  cacheStep(m.stepStart());
}

// Nothing of the effector's own to reset: the spacecraft's Reset registers and links it (before or
// after this Reset, depending on the task order), which rebuilds its state.
void ExactPrescribedMotionStateEffector::Reset(uint64_t /*CurrentSimNanos*/) {}

void ExactPrescribedMotionStateEffector::UpdateState(uint64_t CurrentSimNanos) {
  // Everything happens in the spacecraft's calls; in a task this only checks the wiring.
  if (!impl_->linked) {
    throw std::runtime_error(who(ModelTag) + " at t = " + std::to_string(CurrentSimNanos) +
                             " ns: not attached to a spacecraft (call "
                             "scObject.addStateEffector(effector) before InitializeSimulation)");
  }
}

// ---- the step's motions ------------------------------------------------------------------------

namespace {

// The rotation of body b for the step starting at t_s: its gimbal motion profile, its segment
// profile, or its rest attitude.
void cacheRotation(Body& b, const std::string& name) {
  ExactPrescribedBodyPorts& p = *b.ports;
  if (p.gimbalMotionProfileInMsg.isLinked() && p.gimbalMotionProfileInMsg.isWritten()) {
    const GimbalMotionProfileMsgPayload bytes = p.gimbalMotionProfileInMsg();
    if (!b.haveGimbalProfile || std::memcmp(&bytes, &b.gimbalBytes, sizeof bytes) != 0) {
      b.motion.setGimbalProfile(toGk(bytes), b.gimbalTable.table(), b.gimbalTable.getFingerprint(),
                                (name + ".gimbalMotionProfileInMsg").c_str());
      b.haveGimbalProfile = true;
      b.gimbalBytes = bytes;
    }
    b.haveProfile = false;
  } else if (p.prescribedRotationProfileInMsg.isLinked() &&
             p.prescribedRotationProfileInMsg.isWritten()) {
    const PrescribedRotationProfileMsgPayload bytes = p.prescribedRotationProfileInMsg();
    if (!b.haveProfile || std::memcmp(&bytes, &b.profileBytes, sizeof bytes) != 0) {
      b.motion.setProfile(toGk(bytes), (name + ".prescribedRotationProfileInMsg").c_str());
      b.haveProfile = true;
      b.profileBytes = bytes;
    }
    b.haveGimbalProfile = false;
  } else {
    b.motion.setRest(dcmFromMrpBsk(b.sigma_PM).transpose(), b.sigma_PM);
    b.haveProfile = false;
    b.haveGimbalProfile = false;
  }
}

void cacheTranslation(Body& b, const std::string& name, double t_s) {
  ExactPrescribedBodyPorts& p = *b.ports;
  if (p.prescribedTranslationInMsg.isLinked() && p.prescribedTranslationInMsg.isWritten()) {
    const PrescribedTranslationMsgPayload tr = p.prescribedTranslationInMsg();
    const Vec3 r = vec(tr.r_PM_M), rP = vec(tr.rPrime_PM_M), rPP = vec(tr.rPrimePrime_PM_M);
    if (!r.allFinite() || !rP.allFinite() || !rPP.allFinite()) {
      throw std::runtime_error(name + ".prescribedTranslationInMsg at t = " + formatDouble(t_s) +
                               " s is not finite (r_PM_M, rPrime_PM_M, rPrimePrime_PM_M)");
    }
    b.motion.setTranslation(r, rP, rPP, t_s);
  } else {
    b.motion.setTranslation(b.r_PM_M, Vec3::Zero(), Vec3::Zero(), t_s);
  }
}

// Ascending, instants within the snapping tolerance of an earlier one dropped (one split).
void sortUnique(std::vector<double>& t) {
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end(),
                      [](double a, double b) { return b - a <= gimbalkit::stageSnapTolerance(b); }),
          t.end());
}

}  // namespace

void ExactPrescribedMotionStateEffector::cacheStep(double t_s) {
  Impl& m = *impl_;
  (*m.jumpProperty)(0, 0) = t_s;
  std::vector<double> jumps, velocityJumps;
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    Body& b = m.bodies[i];
    cacheRotation(b, b.name);
    cacheTranslation(b, b.name, t_s);
    // The jump instants from the step start to the end of the cached window.
    if (b.motion.hasProfile()) {
      b.motion.jumps(t_s, gimbalkit::nano2sec(b.motion.validUntil()) + 1.0, jumps);
    }
    const std::vector<double>& vj = b.motion.velocityJumps();
    velocityJumps.insert(velocityJumps.end(), std::lower_bound(vj.begin(), vj.end(), t_s),
                         vj.end());
  }
  sortUnique(jumps);
  sortUnique(velocityJumps);
  m.jumpProperty->resize(static_cast<Eigen::Index>(1 + jumps.size()), 1);
  (*m.jumpProperty)(0, 0) = t_s;
  for (size_t k = 0; k < jumps.size(); ++k) {
    (*m.jumpProperty)(static_cast<Eigen::Index>(k + 1), 0) = jumps[k];
  }
  if (m.velocityJumpProperty) {
    // The velocity jumps of the cached motions, none armed yet.
    m.velocityJumpProperty->setZero(static_cast<Eigen::Index>(velocityJumps.size()),
                                    kVelocityJumpColumns);
    for (size_t k = 0; k < velocityJumps.size(); ++k) {
      (*m.velocityJumpProperty)(static_cast<Eigen::Index>(k), 0) = velocityJumps[k];
    }
  }
  m.haveStage = false;
}

// ---- the stages --------------------------------------------------------------------------------

void ExactPrescribedMotionStateEffector::serveStage(double t) {
  Impl& m = *impl_;
  if (!m.jumpProperty) {
    throw std::runtime_error(who(ModelTag) + ": evaluated before the spacecraft registered it");
  }
  const double start = m.stepStart();
  if (m.haveStage && t == m.stageTime && start == m.stageStepStart) return;
  const std::size_t n = m.bodies.size();
  m.states.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = m.bodies[i];
    gimbalkit::PrescribedState& p = m.states[i];
    p = b.motion.at(t, start, b.name.c_str());
    if (!gimbalkit::isFinite(p)) {
      gimbalkit::requireFiniteState(p, (b.name + " prescribed state").c_str(), t);
    }
  }
  gimbalkit::prescribedTreeTerms(m.tree, m.states.data(), m.terms);
  m.loads.resize(m.thrusters.size());
  for (std::size_t j = 0; j < m.thrusters.size(); ++j) {
    m.loads[j] = gimbalkit::treeThrusterLoad(
        m.thrusters[j], m.terms[static_cast<std::size_t>(m.thrusters[j].body)]);
  }
  m.sums = gimbalkit::prescribedTreeSums(m.terms, m.loads);
  m.stageTime = t;
  m.stageStepStart = start;
  m.haveStage = true;
  ++m.stageCount;
}

void ExactPrescribedMotionStateEffector::updateEffectorMassProps(double integTime) {
  Impl& m = *impl_;
  serveStage(integTime);
  effProps.mEff = m.sums.mEff;
  effProps.mEffDot = 0.0;
  effProps.IEffPntB_B = m.sums.IEffPntB_B;
  effProps.rEff_CB_B = m.sums.rEff_CB_B;
  effProps.rEffPrime_CB_B = m.sums.rEffPrime_CB_B;
  effProps.IEffPrimePntB_B = m.sums.IEffPrimePntB_B;
}

void ExactPrescribedMotionStateEffector::updateContributions(double integTime,
                                                             BackSubMatrices& backSubContr,
                                                             Eigen::MRPd /*sigma_BN*/,
                                                             Eigen::Vector3d omega_BN_B,
                                                             Eigen::Vector3d g_N) {
  Impl& m = *impl_;
  serveStage(integTime);
  m.omega_BN_B = omega_BN_B;
  m.g_N = g_N;
  backSubContr.vecTrans += m.sums.vecTrans;
  backSubContr.vecRot += gimbalkit::prescribedTreeVecRot(m.terms, m.sums, omega_BN_B);
  armVelocityJump(integTime);
}

void ExactPrescribedMotionStateEffector::armVelocityJump(double t) {
  Impl& m = *impl_;
  if (!m.velocityJumpProperty || m.velocityJumpProperty->rows() == 0) return;
  std::optional<double> c;
  for (std::size_t i = 0; i < m.bodies.size() && !c; ++i) c = m.bodies[i].motion.velocityJumpAt(t);
  // Only the stage closing a (sub)step at the instant: the left limit there.
  if (!c || std::abs(t - m.stepStart()) <= gimbalkit::stageSnapTolerance(m.stepStart())) return;
  if (!m.mSc || !m.cSc_B || !m.ISc_B) {
    throw std::runtime_error(who(ModelTag) +
                             ": the spacecraft's m_SC, centerOfMassSC or inertiaSC property is "
                             "missing (needed for the velocity jump at t = " +
                             formatDouble(*c) + " s)");
  }
  Eigen::MatrixXd& p = *m.velocityJumpProperty;
  const double tol = gimbalkit::stageSnapTolerance(*c);
  for (Eigen::Index r = 0; r < p.rows(); ++r) {
    if (!(std::abs(p(r, 0) - *c) <= tol)) continue;
    // Every body's right limit at the instant: a body on a jumping parent jumps with it.
    m.otherStates.resize(m.bodies.size());
    for (std::size_t i = 0; i < m.bodies.size(); ++i) {
      m.otherStates[i] = m.bodies[i].motion.at(*c, *c, m.bodies[i].name.c_str());
    }
    gimbalkit::prescribedTreeTerms(m.tree, m.otherStates.data(), m.otherTerms);
    const gimbalkit::HubVelocityJump j = gimbalkit::hubVelocityJump(
        m.terms, m.otherTerms, (*m.mSc)(0, 0), Vec3(m.cSc_B->col(0).head<3>()),
        Mat3(m.ISc_B->topLeftCorner<3, 3>()));
    p(r, 1) = 1.0;
    p.block<1, 3>(r, 2) = j.dv_BN_B.transpose();
    p.block<1, 3>(r, 5) = j.dOmega_BN_B.transpose();
    ++m.velocityJumpsArmed;
    return;
  }
}

void ExactPrescribedMotionStateEffector::updateEnergyMomContributions(
    double integTime, Eigen::Vector3d& rotAngMomPntCContr_B, double& rotEnergyContr,
    Eigen::Vector3d omega_BN_B) {
  Impl& m = *impl_;
  serveStage(integTime);
  const gimbalkit::PrescribedEffectorMomentum h =
      gimbalkit::prescribedTreeMomentum(m.terms, omega_BN_B);
  rotAngMomPntCContr_B += h.rotAngMomPntB_B;
  rotEnergyContr += h.rotEnergy;
}

namespace {

// A body's joint load from its subtree's reaction on its parent, at its prescribed state p.
BodyReaction bodyReaction(const gimbalkit::MountReaction& r,
                          const gimbalkit::PrescribedEffectorTerms& k,
                          const gimbalkit::PrescribedState& p) {
  BodyReaction out;
  out.reaction = r;
  out.torques = gimbalkit::jointTorques(p, k.dcm_BP, k.r_PB_B, r.mountForce_B, r.mountTorque_B);
  const Vec3 force_B = -r.mountForce_B;  // the parent's on the subtree
  const Mat3 dcm_MB = k.dcm_BM.transpose();
  out.jointForce_M = dcm_MB * force_B;
  // About M: the torque about P plus (r_PB - r_MB) x F, with r_PB - r_MB = [BM] r_PM_M.
  const Vec3 L_P_B = k.dcm_BP * out.torques.mountTorquePntP_P;
  out.jointTorque_M = dcm_MB * (L_P_B + (k.dcm_BM * p.r_PM_M).cross(force_B));
  out.actuatorPower = out.torques.jointPower + out.jointForce_M.dot(p.rPrime_PM_M);
  return out;
}

}  // namespace

void ExactPrescribedMotionStateEffector::computeDerivatives(double integTime,
                                                            Eigen::Vector3d rDDot_BN_N,
                                                            Eigen::Vector3d omegaDot_BN_B,
                                                            Eigen::MRPd sigma_BN) {
  Impl& m = *impl_;
  serveStage(integTime);
  const Mat3 dcm_BN = sigma_BN.toRotationMatrix().transpose();
  gimbalkit::prescribedTreeMountReactions(m.tree, m.terms, m.thrusters, m.loads, m.omega_BN_B,
                                          omegaDot_BN_B, dcm_BN * rDDot_BN_N, dcm_BN * m.g_N,
                                          m.mountReactions);
  m.reactions.resize(m.bodies.size());
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    m.reactions[i] = bodyReaction(m.mountReactions[i], m.terms[i], m.states[i]);
  }
}

void ExactPrescribedMotionStateEffector::modifyStates(double integTime) { cacheStep(integTime); }

// ---- outputs -----------------------------------------------------------------------------------

void ExactPrescribedMotionStateEffector::writeOutputStateMessages(uint64_t integTimeNanos) {
  Impl& m = *impl_;
  // The states at this time as the next step starts from them (right limits at a jump).
  const double t = m.stepStart();
  m.otherStates.resize(m.bodies.size());
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    m.otherStates[i] = m.bodies[i].motion.at(t, t, m.bodies[i].name.c_str());
  }
  gimbalkit::prescribedTreeTerms(m.tree, m.otherStates.data(), m.otherTerms);
  for (std::size_t i = 0; i < m.bodies.size(); ++i) writeBody(i, integTimeNanos);
}

void ExactPrescribedMotionStateEffector::writeBody(std::size_t i, uint64_t integTimeNanos) {
  Impl& m = *impl_;
  ExactPrescribedBodyPorts& ports = *m.bodies[i].ports;
  const gimbalkit::PrescribedState& p = m.otherStates[i];
  const gimbalkit::PrescribedEffectorTerms& k = m.otherTerms[i];
  if (ports.prescribedRotationOutMsg.isLinked()) {
    PrescribedRotationMsgPayload out = ports.prescribedRotationOutMsg.zeroMsgPayload;
    store(p.sigma_PM, out.sigma_PM);
    store(p.omega_PM_P, out.omega_PM_P);
    store(p.omegaPrime_PM_P, out.omegaPrime_PM_P);
    ports.prescribedRotationOutMsg.write(&out, moduleID, integTimeNanos);
  }
  if (ports.prescribedTranslationOutMsg.isLinked()) {
    PrescribedTranslationMsgPayload out = ports.prescribedTranslationOutMsg.zeroMsgPayload;
    store(p.r_PM_M, out.r_PM_M);
    store(p.rPrime_PM_M, out.rPrime_PM_M);
    store(p.rPrimePrime_PM_M, out.rPrimePrime_PM_M);
    ports.prescribedTranslationOutMsg.write(&out, moduleID, integTimeNanos);
  }
  if (ports.prescribedMotionConfigLogOutMsg.isLinked() && m.hubPosition && m.hubVelocity &&
      m.hubSigma && m.hubOmega) {
    const Vec3 r_BN_N = m.hubPosition->getStateReference();
    const Vec3 v_BN_N = m.hubVelocity->getStateReference();
    const Vec3 sigma_BN = m.hubSigma->getStateReference();
    const Vec3 omega_BN_B = m.hubOmega->getStateReference();
    const Mat3 dcm_NB = dcmFromMrpBsk(sigma_BN);
    const Mat3 dcm_PN = k.dcm_BP.transpose() * dcm_NB.transpose();
    SCStatesMsgPayload out = ports.prescribedMotionConfigLogOutMsg.zeroMsgPayload;
    store(r_BN_N + dcm_NB * k.r_PcB_B, out.r_BN_N);
    store(v_BN_N + dcm_NB * (k.rPrime_PcB_B + omega_BN_B.cross(k.r_PcB_B)), out.v_BN_N);
    store(gimbalkit::dcmToMrp(dcm_PN), out.sigma_BN);
    store(k.dcm_BP.transpose() * (k.omega_PB_B + omega_BN_B), out.omega_BN_B);
    ports.prescribedMotionConfigLogOutMsg.write(&out, moduleID, integTimeNanos);
  }
  if (ports.mountReactionOutMsg.isLinked()) {
    const BodyReaction r = i < m.reactions.size() ? m.reactions[i] : BodyReaction{};
    MountReactionMsgPayload out = ports.mountReactionOutMsg.zeroMsgPayload;
    store(r.reaction.mountForce_B, out.mountForce_B);
    store(r.reaction.mountTorque_B, out.mountTorque_B);
    store(r.torques.mountTorquePntP_P, out.mountTorquePntP_P);
    out.motor1Torque = r.torques.motor1Torque;
    out.motor2Torque = r.torques.motor2Torque;
    out.motorPower = r.torques.motorPower;
    out.jointPower = r.torques.jointPower;
    store(r.jointForce_M, out.jointForce_M);
    store(r.jointTorque_M, out.jointTorque_M);
    out.actuatorPower = r.actuatorPower;
    ports.mountReactionOutMsg.write(&out, moduleID, integTimeNanos);
  }
}

}  // namespace gkbsk
