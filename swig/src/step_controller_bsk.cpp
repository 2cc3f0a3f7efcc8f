#include "step_controller_bsk.h"

#include <stdexcept>

#include "modules/step_controller.h"
#include "payload_bridge.h"
#include "profiles/lookup_table.h"
#include "value_checks.h"

namespace gkbsk {

struct StepController::Impl {
  gimbalkit::StepController core{};
  std::string tablePath{};
  std::unique_ptr<gimbalkit::Message<gimbalkit::MotorStepCountsMsgPayload>> stepCounts{};
  std::unique_ptr<gimbalkit::Message<gimbalkit::GimbalTipTiltRefMsgPayload>> tipTiltRef{};
  std::unique_ptr<gimbalkit::Message<gimbalkit::StepperMotorProfileMsgPayload>> profile1{};
  std::unique_ptr<gimbalkit::Message<gimbalkit::StepperMotorProfileMsgPayload>> profile2{};
};

StepController::StepController() : impl_(std::make_unique<Impl>()) {}
StepController::~StepController() = default;

void StepController::setMotorSteps(int motor1Steps, int motor2Steps) {
  impl_->core.config.motor1Steps = motor1Steps;
  impl_->core.config.motor2Steps = motor2Steps;
}
int StepController::getMotor1Steps() const { return impl_->core.config.motor1Steps; }
int StepController::getMotor2Steps() const { return impl_->core.config.motor2Steps; }

void StepController::setFirstMotor(int firstMotor) {
  if (firstMotor != 1 && firstMotor != 2) {
    throw std::invalid_argument("StepController.firstMotor must be 1 or 2, got " +
                                std::to_string(firstMotor));
  }
  impl_->core.config.firstMotor = firstMotor;
}
int StepController::getFirstMotor() const { return impl_->core.config.firstMotor; }

void StepController::setMotorOrder(const std::string& order) {
  using O = gimbalkit::StepController::MotorOrder;
  auto& c = impl_->core.config;
  if (order == "simultaneous") {
    c.order = O::kSimultaneous;
  } else if (order == "1,2" || order == "2,1") {
    c.order = O::kSequential;
    c.firstMotor = order == "1,2" ? 1 : 2;
  } else {
    throw std::invalid_argument(
        "StepController.motorOrder must be \"simultaneous\", [1, 2] or [2, 1] (\"1,2\", \"2,1\"), "
        "got " +
        order);
  }
}
std::string StepController::getMotorOrder() const {
  const auto& c = impl_->core.config;
  if (c.order == gimbalkit::StepController::MotorOrder::kSimultaneous) return "simultaneous";
  return c.firstMotor == 2 ? "2,1" : "1,2";
}

void StepController::setTableFile(const std::string& path, int eulerI, int eulerJ, bool clamp,
                                  const std::string& interpolation, double sigma_rad) {
  impl_->core.config.table = loadTable(path, eulerI, eulerJ, clamp, interpolation, sigma_rad);
  impl_->tablePath = path;
}
std::string StepController::getTableFile() const { return impl_->tablePath; }

void StepController::setStepAngle(double stepAngle) {
  impl_->core.config.stepAngle = requirePositive("StepController.stepAngle [rad]", stepAngle);
}
double StepController::getStepAngle() const { return impl_->core.config.stepAngle; }

int StepController::getCommandsWritten() const { return impl_->core.state().commandsWritten; }
double StepController::getPointingResidual() const {
  const auto& s = impl_->core.state();
  return s.hasSolution ? s.solution.pointingResidual : 0.0;
}

namespace {

// The core writes a command only when it commands a motor: publish those written at t (the
// motors then see exactly the core's writes, with the same time).
void publishCommand(const gimbalkit::Message<gimbalkit::MotorStepCommandMsgPayload>& from,
                    Message<MotorStepCommandMsgPayload>& out, int64_t moduleID, uint64_t t) {
  if (!from.isWritten() || from.timeWritten() != t) return;
  MotorStepCommandMsgPayload payload = toBsk(from.read());
  out.write(&payload, moduleID, t);
}

}  // namespace

void StepController::Reset(uint64_t CurrentSimNanos) {
  Impl& m = *impl_;
  m.core.ModelTag = ModelTag;
  m.stepCounts = linkMirror(stepCountsInMsg, m.core.stepCountsInMsg);
  m.tipTiltRef = linkMirror(tipTiltRefInMsg, m.core.tipTiltRefInMsg);
  m.profile1 = linkMirror(motor1ProfileInMsg, m.core.motor1ProfileInMsg);
  m.profile2 = linkMirror(motor2ProfileInMsg, m.core.motor2ProfileInMsg);
  m.core.Reset(CurrentSimNanos);
}

void StepController::UpdateState(uint64_t CurrentSimNanos) {
  Impl& m = *impl_;
  mirrorIfLinked(stepCountsInMsg, m.stepCounts);
  mirrorIfLinked(tipTiltRefInMsg, m.tipTiltRef);
  mirrorIfLinked(motor1ProfileInMsg, m.profile1);
  mirrorIfLinked(motor2ProfileInMsg, m.profile2);
  const int before = m.core.state().commandsWritten;
  m.core.UpdateState(CurrentSimNanos);
  if (m.core.state().commandsWritten == before) return;
  publishCommand(m.core.motor1StepCommandOutMsg, motor1StepCommandOutMsg, moduleID,
                 CurrentSimNanos);
  publishCommand(m.core.motor2StepCommandOutMsg, motor2StepCommandOutMsg, moduleID,
                 CurrentSimNanos);
}

}  // namespace gkbsk
