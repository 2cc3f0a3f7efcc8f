// The checks every module's UpdateState makes first (header-only; modules/*.cpp).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "framework/sys_model.h"

namespace gimbalkit {

//! Throws, naming the module, when Reset has not run, when the config differs from the one Reset
//! validated (std::runtime_error), or when t precedes the previous update (std::invalid_argument).
inline void requireUpdatable(const SysModel& module, bool isReset, bool sameConfig, uint64_t t,
                             uint64_t lastUpdateTime) {
  if (!isReset)
    throw std::runtime_error(module.displayName() + ": UpdateState called before Reset");
  if (!sameConfig) {
    throw std::runtime_error(module.displayName() +
                             ": config changed after Reset (it is read-only then); call Reset "
                             "again to apply it");
  }
  if (t < lastUpdateTime) {
    throw std::invalid_argument(module.displayName() + ": update time " + std::to_string(t) +
                                " ns precedes the previous one, " + std::to_string(lastUpdateTime) +
                                " ns");
  }
}

}  // namespace gimbalkit
