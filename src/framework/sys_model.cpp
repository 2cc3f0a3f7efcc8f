#include "framework/sys_model.h"

#include <atomic>
#include <iostream>
#include <mutex>
#include <utility>

namespace gimbalkit {
namespace {
std::atomic<int64_t> gNextModuleId{1};
std::mutex gWarningMutex;
SysModel::WarningHandler gWarningHandler;  // guarded by gWarningMutex; empty: stderr
}  // namespace

void SysModel::setWarningHandler(WarningHandler handler) {
  const std::lock_guard<std::mutex> lock(gWarningMutex);
  gWarningHandler = std::move(handler);
}

void SysModel::warn(const std::string& message) const {
  const std::string text = displayName() + ": " + message;
  WarningHandler handler;
  {
    const std::lock_guard<std::mutex> lock(gWarningMutex);
    handler = gWarningHandler;
  }
  if (handler) {
    handler(text);
  } else {
    std::cerr << "gimbalkit warning: " << text << std::endl;
  }
}

SysModel::SysModel() : moduleID(gNextModuleId.fetch_add(1)) {}

void SysModel::Reset(uint64_t /*CurrentSimNanos*/) {}

std::string SysModel::displayName() const {
  return ModelTag.empty() ? "<unnamed module " + std::to_string(moduleID) + ">" : ModelTag;
}

}  // namespace gimbalkit
