// Shared helpers of the tests of SpacecraftHubDynamics (suites that link gk_modules; the pure
// core's helpers are in dynamics_test_util.h): configuring the module from a HubDynamicsConfig
// that lists its bodies.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "dynamics/hub_dynamics.h"
#include "modules/hub_dynamics_module.h"

namespace gimbalkit::testing {

//! hub.config.dynamics = dynamics, its bodies added one by one with addPrescribedBody (body i
//! with gimbalTables[i], when given), so that each has its ports hub.body(i). hub has no bodies
//! yet.
inline void addBodies(SpacecraftHubDynamics& hub, const HubDynamicsConfig& dynamics,
                      const std::vector<std::shared_ptr<const LookupTable>>& gimbalTables = {}) {
  hub.config.dynamics = dynamics;
  hub.config.dynamics.bodies.clear();
  hub.config.gimbalTables.clear();
  for (std::size_t i = 0; i < dynamics.bodies.size(); ++i) {
    hub.addPrescribedBody(dynamics.bodies[i], i < gimbalTables.size() ? gimbalTables[i] : nullptr);
  }
}

//! hub.config = config, with config.dynamics.bodies (and config.gimbalTables) added through
//! addBodies.
inline void configure(SpacecraftHubDynamics& hub, const SpacecraftHubDynamics::Config& config) {
  hub.config = config;
  addBodies(hub, config.dynamics, config.gimbalTables);
}

}  // namespace gimbalkit::testing
