// svIntegratorSplitRK4: Basilisk's RK4 (svIntegratorRK4, same tableau) that splits each step at
// the acceleration jumps the spacecraft's effectors report, as gimbalkit's own hub does
// (hubStep, kExact): [t0, t0 + h] becomes one RK4 step per sub-interval between jumps, and before
// each sub-step the effectors are told its start, so the stage there takes the right limit and
// the stage at a sub-step's end the left one. Jumps within the stage snapping tolerance of a step
// end are not split at (modules/profile_stage_motion.h).
//
// Effectors report through a property of the spacecraft's DynParamManager (split_protocol.h):
// gimbalkit_bsk's ExactPrescribedMotionStateEffector does; other effectors are integrated as by
// svIntegratorRK4. With no jumps inside a step the step is svIntegratorRK4's, bit for bit.
//
// Velocity jumps: after a sub-step ending at an instant where an effector reports that its
// prescribed velocity jumps (split_protocol.h), the hub's velocity and rate jump by what it
// computed there (momentum conserved through the impulse, as gimbalkit's hubStep does).
#pragma once

#include <cstdint>
#include <vector>

#include "simulation/dynamics/_GeneralModuleFiles/dynamicObject.h"
#include "simulation/dynamics/_GeneralModuleFiles/svIntegratorRK4.h"

namespace gkbsk {

class svIntegratorSplitRK4 : public svIntegratorRK4 {
 public:
  explicit svIntegratorSplitRK4(DynamicObject* dyn);
  void integrate(double currentTime, double timeStep) override;

 private:
  // The armed velocity jumps at instant b: applied to the hub states they name, then disarmed.
  void applyVelocityJumps(double b);

 public:
  //! RK4 (sub-)steps taken, and the steps that were split, since construction.
  uint64_t getSubstepCount() const { return substeps_; }
  uint64_t getSplitStepCount() const { return splitSteps_; }
  //! Hub velocity jumps applied since construction.
  uint64_t getVelocityJumpCount() const { return velocityJumps_; }
  //! Whether the effectors' velocity jumps are applied to the hub (default true; false only
  //! shows what the impulse is for: the momentum then jumps at every such instant).
  void setApplyVelocityJumps(bool apply) { applyVelocityJumps_ = apply; }
  bool getApplyVelocityJumps() const { return applyVelocityJumps_; }

 private:
  std::vector<double> jumps_{};
  uint64_t substeps_{0};
  uint64_t splitSteps_{0};
  uint64_t velocityJumps_{0};
  bool applyVelocityJumps_{true};
};

}  // namespace gkbsk
