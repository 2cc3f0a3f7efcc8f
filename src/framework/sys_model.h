// Base of every scheduled module (Basilisk's SysModel): Reset once, then UpdateState each tick.
#pragma once

#include <cstdint>
#include <functional>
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

  //! Where warn() sends a module's warnings: the default writes "gimbalkit warning: ..." to
  //! stderr; the Python package sends them to warnings.warn. An empty handler restores the
  //! default.
  using WarningHandler = std::function<void(const std::string& message)>;
  static void setWarningHandler(WarningHandler handler);
  //! One warning "<displayName()>: message" through the handler.
  void warn(const std::string& message) const;

  //! Expires when this model is destroyed (lets a detached input port name its owner safely).
  std::weak_ptr<const int> lifeToken() const { return lifeToken_; }

 private:
  std::shared_ptr<const int> lifeToken_{std::make_shared<const int>(0)};
};

}  // namespace gimbalkit
