#include "gimbal_profiler_bsk.h"

#include <stdexcept>

#include "modules/gimbal_profiler.h"
#include "payload_bridge.h"
#include "profiles/lookup_table.h"
#include "value_checks.h"

namespace gkbsk {

namespace {

using GkMotorMsg = gimbalkit::Message<gimbalkit::StepperMotorMsgPayload>;
using GkProfileMsg = gimbalkit::Message<gimbalkit::StepperMotorProfileMsgPayload>;

void checkLimits(const char* name, double lo, double hi) {
  if (std::isnan(lo) || std::isnan(hi) || lo > hi) {
    throw std::invalid_argument(std::string("GimbalProfiler.") + name +
                                " [rad] must satisfy min <= max (not NaN), got [" +
                                formatDouble(lo) + ", " + formatDouble(hi) + "]");
  }
}

}  // namespace

struct GimbalProfiler::Impl {
  gimbalkit::GimbalProfiler core{};
  std::string tablePath{};
  std::unique_ptr<GkMotorMsg> motor1{};
  std::unique_ptr<GkMotorMsg> motor2{};
  std::unique_ptr<GkProfileMsg> profile1{};
  std::unique_ptr<GkProfileMsg> profile2{};
};

GimbalProfiler::GimbalProfiler() : impl_(std::make_unique<Impl>()) {}
GimbalProfiler::~GimbalProfiler() = default;

void GimbalProfiler::setTableFile(const std::string& path, int eulerI, int eulerJ, bool clamp,
                                  const std::string& interpolation, double sigma_rad) {
  impl_->core.config.table = loadTable(path, eulerI, eulerJ, clamp, interpolation, sigma_rad);
  impl_->tablePath = path;
}
std::string GimbalProfiler::getTableFile() const { return impl_->tablePath; }

void GimbalProfiler::setProfileHorizon(double profileHorizon) {
  impl_->core.config.profileHorizon =
      requirePositive("GimbalProfiler.profileHorizon [s]", profileHorizon);
}
double GimbalProfiler::getProfileHorizon() const { return impl_->core.config.profileHorizon; }

void GimbalProfiler::setTipLimits(double tipMin, double tipMax) {
  checkLimits("tip limits", tipMin, tipMax);
  impl_->core.config.limits.tipMin = tipMin;
  impl_->core.config.limits.tipMax = tipMax;
}
void GimbalProfiler::setTiltLimits(double tiltMin, double tiltMax) {
  checkLimits("tilt limits", tiltMin, tiltMax);
  impl_->core.config.limits.tiltMin = tiltMin;
  impl_->core.config.limits.tiltMax = tiltMax;
}

void GimbalProfiler::setLimitAction(const std::string& action) {
  using A = gimbalkit::GimbalProfiler::LimitAction;
  if (action == "reject") {
    impl_->core.config.limitAction = A::kReject;
  } else if (action == "flag") {
    impl_->core.config.limitAction = A::kFlag;
  } else {
    throw std::invalid_argument(
        "GimbalProfiler.limitAction must be \"reject\" or \"flag\", got \"" + action + "\"");
  }
}
std::string GimbalProfiler::getLimitAction() const {
  return impl_->core.config.limitAction == gimbalkit::GimbalProfiler::LimitAction::kFlag ? "flag"
                                                                                         : "reject";
}

void GimbalProfiler::setMotorInput(const std::string& input) {
  using I = gimbalkit::GimbalProfiler::MotorInput;
  if (input == "profile") {
    impl_->core.config.motorInput = I::kProfile;
  } else if (input == "state") {
    impl_->core.config.motorInput = I::kState;
  } else {
    throw std::invalid_argument(
        "GimbalProfiler.motorInput must be \"profile\" or \"state\", got \"" + input + "\"");
  }
}
std::string GimbalProfiler::getMotorInput() const {
  return impl_->core.config.motorInput == gimbalkit::GimbalProfiler::MotorInput::kState ? "state"
                                                                                        : "profile";
}

void GimbalProfiler::setKinematics(const std::string& kinematics) {
  using K = gimbalkit::GimbalKinematics;
  if (kinematics == "step_geodesic") {
    impl_->core.config.kinematics = K::kStepGeodesic;
  } else if (kinematics == "table") {
    impl_->core.config.kinematics = K::kTable;
  } else {
    throw std::invalid_argument(
        "GimbalProfiler.kinematics must be \"step_geodesic\" or \"table\", got \"" + kinematics +
        "\"");
  }
}
std::string GimbalProfiler::getKinematics() const {
  return impl_->core.config.kinematics == gimbalkit::GimbalKinematics::kTable ? "table"
                                                                              : "step_geodesic";
}

GimbalTable GimbalProfiler::getTable() const { return GimbalTable(impl_->core.config.table); }

int GimbalProfiler::getLimitViolationCount() const {
  return impl_->core.state().limitViolationCount;
}
std::string GimbalProfiler::getLastLimitViolation() const {
  return impl_->core.state().lastLimitViolation;
}

void GimbalProfiler::Reset(uint64_t CurrentSimNanos) {
  Impl& m = *impl_;
  m.core.ModelTag = ModelTag;
  m.motor1 = linkMirror(motor1InMsg, m.core.motor1InMsg);
  m.motor2 = linkMirror(motor2InMsg, m.core.motor2InMsg);
  m.profile1 = linkMirror(motor1ProfileInMsg, m.core.motor1ProfileInMsg);
  m.profile2 = linkMirror(motor2ProfileInMsg, m.core.motor2ProfileInMsg);
  // The motors reset first (higher priority) and wrote their descriptions: the core's Reset
  // reads them and writes the outputs at the reset time.
  mirrorIfLinked(motor1InMsg, m.motor1);
  mirrorIfLinked(motor2InMsg, m.motor2);
  mirrorIfLinked(motor1ProfileInMsg, m.profile1);
  mirrorIfLinked(motor2ProfileInMsg, m.profile2);
  m.core.Reset(CurrentSimNanos);
  if (!m.core.state().hasOutput) return;  // a motor description is still missing
  publishOutput(m.core.prescribedRotationOutMsg, prescribedRotationOutMsg, moduleID,
                CurrentSimNanos);
  publishOutput(m.core.prescribedTranslationOutMsg, prescribedTranslationOutMsg, moduleID,
                CurrentSimNanos);
  publishOutput(m.core.gimbalAnglesOutMsg, gimbalAnglesOutMsg, moduleID, CurrentSimNanos);
  publishOutput(m.core.prescribedRotationProfileOutMsg, prescribedRotationProfileOutMsg, moduleID,
                CurrentSimNanos);
  publishOutput(m.core.gimbalMotionProfileOutMsg, gimbalMotionProfileOutMsg, moduleID,
                CurrentSimNanos);
}

void GimbalProfiler::UpdateState(uint64_t CurrentSimNanos) {
  Impl& m = *impl_;
  mirrorIfLinked(motor1InMsg, m.motor1);
  mirrorIfLinked(motor2InMsg, m.motor2);
  mirrorIfLinked(motor1ProfileInMsg, m.profile1);
  mirrorIfLinked(motor2ProfileInMsg, m.profile2);
  m.core.UpdateState(CurrentSimNanos);
  publishOutput(m.core.prescribedRotationOutMsg, prescribedRotationOutMsg, moduleID,
                CurrentSimNanos);
  publishOutput(m.core.prescribedTranslationOutMsg, prescribedTranslationOutMsg, moduleID,
                CurrentSimNanos);
  publishOutput(m.core.gimbalAnglesOutMsg, gimbalAnglesOutMsg, moduleID, CurrentSimNanos);
  publishOutput(m.core.prescribedRotationProfileOutMsg, prescribedRotationProfileOutMsg, moduleID,
                CurrentSimNanos);
  publishOutput(m.core.gimbalMotionProfileOutMsg, gimbalMotionProfileOutMsg, moduleID,
                CurrentSimNanos);
}

}  // namespace gkbsk
