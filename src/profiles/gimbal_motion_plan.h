// The gimbal's motion over a window, from both motors' descriptions (StepperMotion, integer ns)
// and the shared immutable table, in either kinematic model, evaluated at any time of a local
// clock: seconds since an origin instant, each step instant converted once from its integer
// offset to the origin (as the dynamics module's local time). This is what the exactly coupled
// dynamics evaluates at every RK4 stage (issue 14), and what evaluateGimbalMotion evaluates at an
// integer instant.
//
// Breakpoints (every jump of omegaPrime_PM_P): each planned step's start, switch and end, and,
// in table kinematics, every instant a motor angle crosses a table node (stepNodeCrossings,
// closed form from the bang-bang quadratic). The one-sided limits are decided by comparing the
// stage time with exactly those doubles: the phase of a step with its local t0, ts = (t0 + tf)/2,
// tf (bangBangAt), the cell of a moving motor by counting its crossings before t (at t from the
// left) or at or before t (from the right). So at(b, kLeft) is the limit from below of the
// piece ending at b, as PrescribedMotionSource's contract requires. On a cubic table a crossing
// is a breakpoint of the third derivative only, and the plan makes the velocity continuous bit
// for bit at every breakpoint, so the dynamics sees no velocity jump: a motor's cell is the one
// containing its angle (either cell gives the C2 spline's value at a node), and a step's angle
// and rate are the same double from both sides of its switch and end (smoothStepAt).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "math/bang_bang.h"
#include "profiles/gimbal_profile.h"
#include "profiles/lookup_table.h"
#include "profiles/stepper_profile.h"
#include "profiles/table_kinematics.h"

namespace gimbalkit {

//! One motor step of the plan in local time.
struct PlannedStep {
  uint64_t t0_ns{0};       //!< [ns] start
  uint64_t tf_ns{0};       //!< [ns] end
  double t0{0.0};          //!< [s] local start
  double tf{0.0};          //!< [s] local end
  double ts{0.0};          //!< [s] 0.5 (t0 + tf), the switch bangBangAt compares with
  double thetaStart{0.0};  //!< [rad]
  double thetaEnd{0.0};    //!< [rad]
  int direction{0};        //!< +1 / -1
  int cellStart{0};        //!< the motor's cell index entered at the start (table kinematics)
  std::vector<double> crossings{};  //!< [s] local instants of the node crossings, ascending
  std::vector<double> crossingTaus{};  //!< [s] the same, since the step's start
  RotationSegment segment{};        //!< step-geodesic kinematics: the step's geodesic (local)
  Vec4 beta_P0M{1.0, 0.0, 0.0, 0.0};
};

class GimbalMotionPlan {
 public:
  //! The motion of (m1, m2) over [from, until] [ns] with local time 0 at origin [ns]. kStepGeodesic
  //! requires sequential motions (requireSequential). clampToTable: angles beyond the table hold
  //! its edge (a hard stop) instead of throwing. Throws std::invalid_argument for a null table,
  //! from > until, or an invalid description.
  GimbalMotionPlan(std::shared_ptr<const LookupTable> table, GimbalKinematics kinematics,
                   const StepperMotion& m1, const StepperMotion& m2, uint64_t origin, uint64_t from,
                   uint64_t until, bool clampToTable);

  //! [s] the instant t [ns] in local time (signed).
  double local(uint64_t t) const;
  //! The same plan with local time 0 at origin [ns]: every instant converted again from its
  //! integer ns, as a plan built with that origin has them.
  void rebase(uint64_t origin);
  //! State at local time t [s]; limit picks the side at a breakpoint.
  GimbalMotionState at(double t, Limit limit) const;
  //! Appends every breakpoint strictly inside (t0, t1), ascending, once each.
  void breakpoints(double t0, double t1, std::vector<double>& out) const;

  GimbalKinematics kinematics() const { return kinematics_; }
  //! Whether a node crossing while turning jumps omega_PM_P (table kinematics on a slerp table;
  //! a cubic table is C2 across node lines, so its crossings jump only the third derivative).
  bool crossingsJumpVelocity() const {
    return kinematics_ == GimbalKinematics::kTable && table_->spline() == nullptr;
  }
  const LookupTable& table() const { return *table_; }
  const std::vector<PlannedStep>& steps(int motor) const {
    return motors_[motor == 1 ? 0 : 1].steps;
  }

 private:
  struct MotorPlan {
    std::vector<PlannedStep> steps{};
    double restTheta{0.0};  //!< [rad] angle before the first planned step (or all along)
  };
  // Angle, rate, acceleration of motor k (0, 1) at t, and its cell index; a motor at rest takes
  // the cell containing its angle.
  void motorAt(int k, double t, Limit limit, double& theta, double& thetaDot, double& thetaDDot,
               int& cell, const PlannedStep*& step) const;
  // Index of cell (a, b) in cells_ / splineCells_ (throws std::logic_error outside the window).
  std::size_t cellIndex(int a, int b) const;

  std::shared_ptr<const LookupTable> table_{};
  GimbalKinematics kinematics_{GimbalKinematics::kTable};
  uint64_t origin_{0};
  bool clamp_{false};
  bool smooth_{false};  // table kinematics on a cubic table: C2, no velocity jump anywhere
  MotorPlan motors_[2]{};
  int cellA0_{0}, cellB0_{0}, cellsA_{0}, cellsB_{0};  // the cells the window visits
  std::vector<TableCell> cells_{};                     // slerp tables
  std::vector<SplineCell> splineCells_{};              // cubic tables
};

//! The gimbal at t [ns] in either model (a one-instant plan): rotation, Jacobian columns and
//! both motors' kinematics. For kStepGeodesic this equals evaluateGimbal's rotation.
GimbalMotionState evaluateGimbalMotion(std::shared_ptr<const LookupTable> table,
                                       GimbalKinematics kinematics, const StepperMotion& m1,
                                       const StepperMotion& m2, uint64_t t,
                                       Limit limit = Limit::kRight, bool clampToTable = false);

//! First place where the simultaneous (or any) motion of (m1, m2) in table kinematics leaves the
//! table's motor range or the tip/tilt limits, checked at every start, switch and end of a step
//! of either motor (the actual path, not the sequential one), as a message naming the instant
//! and the angles; nullopt when it stays inside.
std::optional<std::string> findTableLimitViolation(const LookupTable& table,
                                                   const StepperMotion& m1, const StepperMotion& m2,
                                                   const TipTiltLimits& limits);

//! 64-bit FNV-1a fingerprint of a table's nodes, tip/tilt values, sequence and clamping, and
//! (cubic tables only, so a slerp table's is unchanged) its interpolation and smoothing sigma:
//! the dynamics checks that the table it was given is the one the profiler used.
uint64_t tableFingerprint(const LookupTable& table);

}  // namespace gimbalkit
