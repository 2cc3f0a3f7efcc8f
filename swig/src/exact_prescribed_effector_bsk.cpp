#include "exact_prescribed_effector_bsk.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include "dynamics/hub_dynamics.h"
#include "dynamics/prescribed_effector_terms.h"
#include "framework/sim_time.h"
#include "modules/joint_torques.h"
#include "modules/profile_stage_motion.h"
#include "modules/velocity_jump.h"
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

struct ExactPrescribedMotionStateEffector::Impl {
  // Config (set by the setters before the spacecraft links the effector).
  gimbalkit::PrescribedBodyConfig body{};
  Vec3 sigma_PM{Vec3::Zero()};  // platform attitude before any profile
  Vec3 r_PM_M{Vec3::Zero()};    // platform position without a translation input
  GimbalTable gimbalTable{};    // the profiler's table (shared), for gimbalMotionProfileInMsg

  // State.
  Mat3 dcm_BM{Mat3::Identity()};
  Eigen::MatrixXd* jumpProperty{nullptr};          // split_protocol.h
  Eigen::MatrixXd* velocityJumpProperty{nullptr};  // split_protocol.h (null: hub names unknown)
  Eigen::MatrixXd* mSc{nullptr};                   // the spacecraft's m_SC, centerOfMassSC,
  Eigen::MatrixXd* cSc_B{nullptr};                 // inertiaSC properties (the velocity jump)
  Eigen::MatrixXd* ISc_B{nullptr};
  uint64_t velocityJumpsArmed{0};
  StateData* hubPosition{nullptr};
  StateData* hubVelocity{nullptr};
  StateData* hubSigma{nullptr};
  StateData* hubOmega{nullptr};
  gimbalkit::StepMotion motion{};
  bool haveProfile{false};
  // The payload the cached motion was built from: a profile is re-validated only when the
  // message holds another one (a writer may rewrite it at the same time, e.g. Reset then the
  // first update at t = 0, so the write time does not tell).
  PrescribedRotationProfileMsgPayload profileBytes{};
  bool haveGimbalProfile{false};  // the cached motion is a gimbal motion profile's
  GimbalMotionProfileMsgPayload gimbalBytes{};
  // The stage being served: time, step start and the terms of its prescribed state.
  bool haveStage{false};
  double stageTime{0.0};
  double stageStepStart{0.0};
  gimbalkit::PrescribedState stageState{};
  gimbalkit::PrescribedEffectorTerms terms{};
  Vec3 omega_BN_B{Vec3::Zero()};
  Vec3 g_N{Vec3::Zero()};
  gimbalkit::MountReaction reaction{};
  gimbalkit::JointTorques torques{};
  uint64_t stageCount{0};
  bool linked{false};

  double stepStart() const { return (*jumpProperty)(0, 0); }
};

ExactPrescribedMotionStateEffector::ExactPrescribedMotionStateEffector()
    : impl_(std::make_unique<Impl>()) {
  impl_->body.mass = 1.0;
  effProps.mEff = impl_->body.mass;
}
ExactPrescribedMotionStateEffector::~ExactPrescribedMotionStateEffector() = default;

namespace {

// The body config with one field changed, checked by gimbalkit's validator (which names the
// field, the value and the allowed range).
void checkBody(const char* setter, const gimbalkit::PrescribedBodyConfig& body) {
  gimbalkit::HubDynamicsConfig cfg;
  gimbalkit::PrescribedBodyConfig onHub = body;
  onHub.parent = gimbalkit::kHub;
  cfg.bodies = {onHub};
  try {
    gimbalkit::validateConfig(cfg);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(kClass) + "." + setter + ": " + e.what());
  }
}

}  // namespace

void ExactPrescribedMotionStateEffector::setMass(double mass) {
  gimbalkit::PrescribedBodyConfig b = impl_->body;
  b.mass = mass;
  checkBody("setMass", b);
  impl_->body = b;
  effProps.mEff = mass;
}
void ExactPrescribedMotionStateEffector::setIPntPc_P(Eigen::Matrix3d IPntPc_P) {
  gimbalkit::PrescribedBodyConfig b = impl_->body;
  b.IPntPc_P = IPntPc_P;
  checkBody("setIPntPc_P", b);
  impl_->body = b;
}
void ExactPrescribedMotionStateEffector::setR_PcP_P(Eigen::Vector3d r_PcP_P) {
  impl_->body.r_PcP_P = requireFinite3(std::string(kClass) + ".setR_PcP_P: r_PcP_P [m]", r_PcP_P);
}
void ExactPrescribedMotionStateEffector::setR_MB_B(Eigen::Vector3d r_MB_B) {
  impl_->body.r_MB_B = requireFinite3(std::string(kClass) + ".setR_MB_B: r_MB_B [m]", r_MB_B);
}
void ExactPrescribedMotionStateEffector::setSigma_MB(Eigen::Vector3d sigma_MB) {
  impl_->body.sigma_MB = requireFinite3(std::string(kClass) + ".setSigma_MB: sigma_MB", sigma_MB);
}
void ExactPrescribedMotionStateEffector::setSigma_PM(Eigen::Vector3d sigma_PM) {
  impl_->sigma_PM = requireFinite3(std::string(kClass) + ".setSigma_PM: sigma_PM", sigma_PM);
}
void ExactPrescribedMotionStateEffector::setR_PM_M(Eigen::Vector3d r_PM_M) {
  impl_->r_PM_M = requireFinite3(std::string(kClass) + ".setR_PM_M: r_PM_M [m]", r_PM_M);
}
void ExactPrescribedMotionStateEffector::setGimbalTable(const GimbalTable& table) {
  if (!table.isSet()) {
    throw std::invalid_argument(std::string(kClass) +
                                ".setGimbalTable: the handle holds no table (give it "
                                "gimbalProfiler.getTable() after the profiler's setTableFile)");
  }
  impl_->gimbalTable = table;
}
GimbalTable ExactPrescribedMotionStateEffector::getGimbalTable() const {
  return impl_->gimbalTable;
}
double ExactPrescribedMotionStateEffector::getMass() const { return impl_->body.mass; }
Eigen::Matrix3d ExactPrescribedMotionStateEffector::getIPntPc_P() const {
  return impl_->body.IPntPc_P;
}
Eigen::Vector3d ExactPrescribedMotionStateEffector::getR_PcP_P() const {
  return impl_->body.r_PcP_P;
}
Eigen::Vector3d ExactPrescribedMotionStateEffector::getR_MB_B() const { return impl_->body.r_MB_B; }
Eigen::Vector3d ExactPrescribedMotionStateEffector::getSigma_MB() const {
  return impl_->body.sigma_MB;
}
Eigen::Vector3d ExactPrescribedMotionStateEffector::getSigma_PM() const { return impl_->sigma_PM; }
Eigen::Vector3d ExactPrescribedMotionStateEffector::getR_PM_M() const { return impl_->r_PM_M; }
uint64_t ExactPrescribedMotionStateEffector::getStageCount() const { return impl_->stageCount; }
uint64_t ExactPrescribedMotionStateEffector::getVelocityJumpCount() const {
  return impl_->velocityJumpsArmed;
}

namespace {

std::string who(const std::string& modelTag) {
  return std::string(kClass) + " \"" + modelTag + "\"";
}

}  // namespace

void ExactPrescribedMotionStateEffector::registerStates(DynParamManager& states) {
  Impl& m = *impl_;
  // No states of its own; the property through which the splitting integrator and the effector
  // agree on the sub-step start and the jump instants (split_protocol.h).
  const std::string name =
      std::string(kJumpPropertyPrefix) + std::to_string(reinterpret_cast<uintptr_t>(this));
  m.jumpProperty = states.createProperty(name, Eigen::MatrixXd::Zero(1, 1));
  m.velocityJumpProperty = nullptr;
  const std::string v = getStateNameOfVelocity(), w = getStateNameOfOmega(),
                    sg = getStateNameOfSigma();
  if (!v.empty() && !w.empty() && !sg.empty()) {
    const std::string sep(1, kVelocityJumpNameSeparator);
    m.velocityJumpProperty = states.createProperty(
        std::string(kVelocityJumpPropertyPrefix) +
            std::to_string(reinterpret_cast<uintptr_t>(this)) + sep + v + sep + w + sep + sg,
        Eigen::MatrixXd::Zero(0, kVelocityJumpColumns));
  }
  m.velocityJumpsArmed = 0;
  m.dcm_BM = dcmFromMrpBsk(m.body.sigma_MB);
  m.haveStage = false;
  m.stageCount = 0;
  m.haveProfile = false;
  m.haveGimbalProfile = false;
  if (gimbalMotionProfileInMsg.isLinked() && !m.gimbalTable.isSet()) {
    throw std::invalid_argument(who(ModelTag) +
                                ".gimbalMotionProfileInMsg is connected but no gimbal table is "
                                "set: call setGimbalTable(gimbalProfiler.getTable())");
  }
  // The spacecraft computes mass properties at t = 0 before it links the effectors.
  double t0 = 0.0;
  if (gimbalMotionProfileInMsg.isLinked() && gimbalMotionProfileInMsg.isWritten()) {
    t0 = gimbalkit::nano2sec(gimbalMotionProfileInMsg().validFrom);
  } else if (prescribedRotationProfileInMsg.isLinked() &&
             prescribedRotationProfileInMsg.isWritten()) {
    t0 = gimbalkit::nano2sec(prescribedRotationProfileInMsg().validFrom);
  }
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

void ExactPrescribedMotionStateEffector::cacheStep(double t_s) {
  Impl& m = *impl_;
  ExactPrescribedMotionStateEffector& e = *this;
  const std::string tag = who(ModelTag);
  (*m.jumpProperty)(0, 0) = t_s;
  if (e.gimbalMotionProfileInMsg.isLinked() && e.gimbalMotionProfileInMsg.isWritten()) {
    const GimbalMotionProfileMsgPayload bytes = e.gimbalMotionProfileInMsg();
    if (!m.haveGimbalProfile || std::memcmp(&bytes, &m.gimbalBytes, sizeof bytes) != 0) {
      m.motion.setGimbalProfile(toGk(bytes), m.gimbalTable.table(), m.gimbalTable.getFingerprint(),
                                (tag + ".gimbalMotionProfileInMsg").c_str());
      m.haveGimbalProfile = true;
      m.gimbalBytes = bytes;
    }
    m.haveProfile = false;
  } else if (e.prescribedRotationProfileInMsg.isLinked() &&
             e.prescribedRotationProfileInMsg.isWritten()) {
    const PrescribedRotationProfileMsgPayload bytes = e.prescribedRotationProfileInMsg();
    if (!m.haveProfile || std::memcmp(&bytes, &m.profileBytes, sizeof bytes) != 0) {
      m.motion.setProfile(toGk(bytes), (tag + ".prescribedRotationProfileInMsg").c_str());
      m.haveProfile = true;
      m.profileBytes = bytes;
    }
    m.haveGimbalProfile = false;
  } else {
    m.motion.setRest(dcmFromMrpBsk(m.sigma_PM).transpose(), m.sigma_PM);
    m.haveProfile = false;
    m.haveGimbalProfile = false;
  }
  if (e.prescribedTranslationInMsg.isLinked() && e.prescribedTranslationInMsg.isWritten()) {
    const PrescribedTranslationMsgPayload tr = e.prescribedTranslationInMsg();
    const Vec3 r = vec(tr.r_PM_M), rP = vec(tr.rPrime_PM_M), rPP = vec(tr.rPrimePrime_PM_M);
    if (!r.allFinite() || !rP.allFinite() || !rPP.allFinite()) {
      throw std::runtime_error(tag + ".prescribedTranslationInMsg at t = " + formatDouble(t_s) +
                               " s is not finite (r_PM_M, rPrime_PM_M, rPrimePrime_PM_M)");
    }
    m.motion.setTranslation(r, rP, rPP, t_s);
  } else {
    m.motion.setTranslation(m.r_PM_M, Vec3::Zero(), Vec3::Zero(), t_s);
  }
  // Publish the jump instants from the step start to the end of the cached window.
  std::vector<double> jumps;
  if (m.motion.hasProfile()) {
    m.motion.jumps(t_s, gimbalkit::nano2sec(m.motion.validUntil()) + 1.0, jumps);
  }
  m.jumpProperty->resize(static_cast<Eigen::Index>(1 + jumps.size()), 1);
  (*m.jumpProperty)(0, 0) = t_s;
  for (size_t k = 0; k < jumps.size(); ++k) {
    (*m.jumpProperty)(static_cast<Eigen::Index>(k + 1), 0) = jumps[k];
  }
  if (m.velocityJumpProperty) {
    // The velocity jumps of the cached motion, none armed yet.
    const std::vector<double>& vj = m.motion.velocityJumps();
    const auto first = std::lower_bound(vj.begin(), vj.end(), t_s);
    m.velocityJumpProperty->setZero(static_cast<Eigen::Index>(vj.end() - first),
                                    kVelocityJumpColumns);
    for (auto it = first; it != vj.end(); ++it) {
      (*m.velocityJumpProperty)(static_cast<Eigen::Index>(it - first), 0) = *it;
    }
  }
  m.haveStage = false;
}

void ExactPrescribedMotionStateEffector::serveStage(double t) {
  Impl& m = *impl_;
  if (!m.jumpProperty) {
    throw std::runtime_error(who(ModelTag) + ": evaluated before the spacecraft registered it");
  }
  const double start = m.stepStart();
  if (m.haveStage && t == m.stageTime && start == m.stageStepStart) return;
  m.stageState = m.motion.at(t, start, who(ModelTag).c_str());
  if (!gimbalkit::isFinite(m.stageState)) {
    gimbalkit::requireFiniteState(m.stageState, (who(ModelTag) + " prescribed state").c_str(), t);
  }
  m.terms = gimbalkit::prescribedEffectorTerms(m.body, m.dcm_BM, m.stageState);
  m.stageTime = t;
  m.stageStepStart = start;
  m.haveStage = true;
  ++m.stageCount;
}

void ExactPrescribedMotionStateEffector::updateEffectorMassProps(double integTime) {
  Impl& m = *impl_;
  serveStage(integTime);
  effProps.mEff = m.terms.mEff;
  effProps.mEffDot = 0.0;
  effProps.IEffPntB_B = m.terms.IEffPntB_B;
  effProps.rEff_CB_B = m.terms.r_PcB_B;
  effProps.rEffPrime_CB_B = m.terms.rPrime_PcB_B;
  effProps.IEffPrimePntB_B = m.terms.IEffPrimePntB_B;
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
  backSubContr.vecTrans += m.terms.vecTrans;
  backSubContr.vecRot += gimbalkit::prescribedEffectorVecRot(m.terms, omega_BN_B);
  armVelocityJump(integTime);
}

void ExactPrescribedMotionStateEffector::armVelocityJump(double t) {
  Impl& m = *impl_;
  if (!m.velocityJumpProperty || m.velocityJumpProperty->rows() == 0) return;
  const std::optional<double> c = m.motion.velocityJumpAt(t);
  // Only the stage closing a (sub)step at the instant: the left limit there.
  if (!c || std::abs(t - m.stepStart()) <= gimbalkit::stageSnapTolerance(m.stepStart())) return;
  if (!m.mSc || !m.cSc_B || !m.ISc_B) {
    throw std::runtime_error(who(ModelTag) +
                             ": the spacecraft's m_SC, centerOfMassSC or inertiaSC property is "
                             "missing (needed for the velocity jump at t = " +
                             formatDouble(*c) + " s)");
  }
  Eigen::MatrixXd& p = *m.velocityJumpProperty;
  for (Eigen::Index r = 0; r < p.rows(); ++r) {
    if (p(r, 0) != *c) continue;
    const gimbalkit::PrescribedState after = m.motion.at(*c, *c, who(ModelTag).c_str());
    const gimbalkit::PrescribedEffectorTerms kAfter =
        gimbalkit::prescribedEffectorTerms(m.body, m.dcm_BM, after);
    const gimbalkit::HubVelocityJump j = gimbalkit::hubVelocityJump(
        m.terms, kAfter, m.body.mass, (*m.mSc)(0, 0), Vec3(m.cSc_B->col(0).head<3>()),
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
      gimbalkit::prescribedEffectorMomentum(m.terms, omega_BN_B);
  rotAngMomPntCContr_B += h.rotAngMomPntB_B;
  rotEnergyContr += h.rotEnergy;
}

void ExactPrescribedMotionStateEffector::computeDerivatives(double integTime,
                                                            Eigen::Vector3d rDDot_BN_N,
                                                            Eigen::Vector3d omegaDot_BN_B,
                                                            Eigen::MRPd sigma_BN) {
  Impl& m = *impl_;
  serveStage(integTime);
  const Mat3 dcm_BN = sigma_BN.toRotationMatrix().transpose();
  m.reaction = gimbalkit::prescribedEffectorMountReaction(m.terms, m.omega_BN_B, omegaDot_BN_B,
                                                          dcm_BN * rDDot_BN_N, dcm_BN * m.g_N);
  m.torques =
      gimbalkit::jointTorques(m.stageState, m.terms.dcm_BP, m.terms.r_PcB_B - m.terms.r_PcP_B,
                              m.reaction.mountForce_B, m.reaction.mountTorque_B);
}

void ExactPrescribedMotionStateEffector::modifyStates(double integTime) { cacheStep(integTime); }

void ExactPrescribedMotionStateEffector::writeOutputStateMessages(uint64_t integTimeNanos) {
  Impl& m = *impl_;
  // The state at this time as the next step starts from it (right limit at a jump).
  const double t = m.stepStart();
  const gimbalkit::PrescribedState p = m.motion.at(t, t, who(ModelTag).c_str());
  if (prescribedRotationOutMsg.isLinked()) {
    PrescribedRotationMsgPayload out = prescribedRotationOutMsg.zeroMsgPayload;
    store(p.sigma_PM, out.sigma_PM);
    store(p.omega_PM_P, out.omega_PM_P);
    store(p.omegaPrime_PM_P, out.omegaPrime_PM_P);
    prescribedRotationOutMsg.write(&out, moduleID, integTimeNanos);
  }
  if (prescribedTranslationOutMsg.isLinked()) {
    PrescribedTranslationMsgPayload out = prescribedTranslationOutMsg.zeroMsgPayload;
    store(p.r_PM_M, out.r_PM_M);
    store(p.rPrime_PM_M, out.rPrime_PM_M);
    store(p.rPrimePrime_PM_M, out.rPrimePrime_PM_M);
    prescribedTranslationOutMsg.write(&out, moduleID, integTimeNanos);
  }
  if (prescribedMotionConfigLogOutMsg.isLinked() && m.hubPosition && m.hubVelocity && m.hubSigma &&
      m.hubOmega) {
    const gimbalkit::PrescribedEffectorTerms k =
        gimbalkit::prescribedEffectorTerms(m.body, m.dcm_BM, p);
    const Vec3 r_BN_N = m.hubPosition->getStateReference();
    const Vec3 v_BN_N = m.hubVelocity->getStateReference();
    const Vec3 sigma_BN = m.hubSigma->getStateReference();
    const Vec3 omega_BN_B = m.hubOmega->getStateReference();
    const Mat3 dcm_NB = dcmFromMrpBsk(sigma_BN);
    const Mat3 dcm_PN = k.dcm_BP.transpose() * dcm_NB.transpose();
    SCStatesMsgPayload out = prescribedMotionConfigLogOutMsg.zeroMsgPayload;
    store(r_BN_N + dcm_NB * k.r_PcB_B, out.r_BN_N);
    store(v_BN_N + dcm_NB * (k.rPrime_PcB_B + omega_BN_B.cross(k.r_PcB_B)), out.v_BN_N);
    store(gimbalkit::dcmToMrp(dcm_PN), out.sigma_BN);
    store(k.dcm_BP.transpose() * (k.omega_PB_B + omega_BN_B), out.omega_BN_B);
    prescribedMotionConfigLogOutMsg.write(&out, moduleID, integTimeNanos);
  }
  if (mountReactionOutMsg.isLinked()) {
    MountReactionMsgPayload out = mountReactionOutMsg.zeroMsgPayload;
    store(m.reaction.mountForce_B, out.mountForce_B);
    store(m.reaction.mountTorque_B, out.mountTorque_B);
    store(m.torques.mountTorquePntP_P, out.mountTorquePntP_P);
    out.motor1Torque = m.torques.motor1Torque;
    out.motor2Torque = m.torques.motor2Torque;
    out.motorPower = m.torques.motorPower;
    out.jointPower = m.torques.jointPower;
    mountReactionOutMsg.write(&out, moduleID, integTimeNanos);
  }
}

}  // namespace gkbsk
