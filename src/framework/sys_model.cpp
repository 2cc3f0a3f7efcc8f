#include "framework/sys_model.h"

#include <atomic>

namespace gimbalkit {
namespace {
std::atomic<int64_t> gNextModuleId{1};
}

SysModel::SysModel() : moduleID(gNextModuleId.fetch_add(1)) {}

void SysModel::Reset(uint64_t /*CurrentSimNanos*/) {}

std::string SysModel::displayName() const {
  return ModelTag.empty() ? "<unnamed module " + std::to_string(moduleID) + ">" : ModelTag;
}

}  // namespace gimbalkit
