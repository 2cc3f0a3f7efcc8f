// Base of every scheduled module (Basilisk's SysModel): Reset once, then UpdateState each tick.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace gimbalkit {

class SysModel {
 public:
  SysModel();
  virtual ~SysModel() = default;
  SysModel(const SysModel&) = delete;
  SysModel& operator=(const SysModel&) = delete;

  //! Validate configuration and inputs, rebuild the state. Throws on a bad setup.
  virtual void Reset(uint64_t CurrentSimNanos);
  //! Read inputs, advance to CurrentSimNanos, write outputs.
  virtual void UpdateState(uint64_t CurrentSimNanos) = 0;

  std::string ModelTag;  //!< user-visible name, used in error messages
  int64_t moduleID{0};   //!< unique per process, assigned at construction (1, 2, ...)

  //! "ModelTag" or "<unnamed module N>" for messages.
  std::string displayName() const;

  //! Expires when this model is destroyed (lets a detached input port name its owner safely).
  std::weak_ptr<const int> lifeToken() const { return lifeToken_; }

 private:
  std::shared_ptr<const int> lifeToken_{std::make_shared<const int>(0)};
};

}  // namespace gimbalkit
