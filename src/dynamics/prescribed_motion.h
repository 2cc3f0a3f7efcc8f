// Prescribed motion of the platform P relative to the mount frame M, as a source the
// integrator can evaluate at any stage time, with the instants where its acceleration jumps.
#pragma once

#include <functional>
#include <vector>

#include "math/attitude.h"
#include "math/bang_bang.h"

namespace gimbalkit {

//! Prescribed rotational and translational state of P relative to M at one instant (the fields
//! of PrescribedRotationMsgPayload and PrescribedTranslationMsgPayload, plus [PM]).
struct PrescribedState {
  Mat3 dcm_PM{Mat3::Identity()};        //!< [-] maps M components into P components
  Vec3 sigma_PM{Vec3::Zero()};          //!< [-] MRP of P relative to M (same attitude)
  Vec3 omega_PM_P{Vec3::Zero()};        //!< [rad/s] P components
  Vec3 omegaPrime_PM_P{Vec3::Zero()};   //!< [rad/s^2] P-frame derivative, P components
  Vec3 r_PM_M{Vec3::Zero()};            //!< [m] P's origin relative to M's, M components
  Vec3 rPrime_PM_M{Vec3::Zero()};       //!< [m/s] M-frame derivative
  Vec3 rPrimePrime_PM_M{Vec3::Zero()};  //!< [m/s^2] M-frame derivative of rPrime_PM_M
  //! A two-joint mechanism (the gimbal's motors) drives the rotation: omega_PM_P = jointAxis1_P
  //! jointRate1 + jointAxis2_P jointRate2, so the joint torques are jointAxis_i . L (L the mount's
  //! torque on P about P). Zero when the source describes no joints.
  Vec3 jointAxis1_P{Vec3::Zero()};  //!< [rad/rad] Jacobian column of joint 1, P components
  Vec3 jointAxis2_P{Vec3::Zero()};  //!< [rad/rad] Jacobian column of joint 2
  double jointRate1{0.0};           //!< [rad/s] joint 1 rate
  double jointRate2{0.0};           //!< [rad/s] joint 2 rate
};

//! The state from an MRP and the rates (fills dcm_PM). Throws std::invalid_argument when a
//! value is not finite.
PrescribedState makePrescribedState(const Vec3& sigma_PM, const Vec3& omega_PM_P,
                                    const Vec3& omegaPrime_PM_P, const Vec3& r_PM_M,
                                    const Vec3& rPrime_PM_M, const Vec3& rPrimePrime_PM_M);

//! True when every field is finite (one pass; for hot loops, before requireFiniteState).
bool isFinite(const PrescribedState& state);
//! Throw std::runtime_error naming the first non-finite field, `what` and the time t [s].
void requireFiniteState(const PrescribedState& state, const char* what, double t);
//! requireFiniteState, and dcm_PM a proper rotation (kDcmOrthoTol) with sigma_PM its MRP
//! (max |[C(sigma_PM)] - dcm_PM| <= kStateConsistencyTol): for states from outside the library
//! (Python sources, the public single-instant functions).
constexpr double kStateConsistencyTol = 1e-9;
void requireValidState(const PrescribedState& state, const char* what, double t);

//! Analytic prescribed motion. at(t, limit) is the state at time t [s] (finite, with dcm_PM and
//! sigma_PM the same rotation: the integrator uses them unchecked); where the acceleration
//! jumps, limit picks the one-sided value. breakpoints(t0, t1, out) appends, ascending and
//! once each, every jump instant strictly inside (t0, t1). Contract: the jumps of at() lie
//! exactly at the reported doubles (at(b, kLeft) is the limit from below of the piece that
//! ends at b), else a stage at a sub-interval end may see the wrong piece and the step loses
//! two orders.
class PrescribedMotionSource {
 public:
  virtual ~PrescribedMotionSource() = default;
  virtual PrescribedState at(double t, Limit limit) const = 0;
  virtual void breakpoints(double t0, double t1, std::vector<double>& out) const = 0;
  //! at(t, limit) written into out (every field); the integrator's stages call this, and a
  //! source may override it to fill out in place.
  virtual void atInto(double t, Limit limit, PrescribedState& out) const { out = at(t, limit); }
};

//! A state held constant in time (a fixed platform, or a sampled message).
class ConstantPrescribedSource final : public PrescribedMotionSource {
 public:
  explicit ConstantPrescribedSource(const PrescribedState& state);
  PrescribedState at(double t, Limit limit) const override;
  void atInto(double t, Limit limit, PrescribedState& out) const override;
  void breakpoints(double t0, double t1, std::vector<double>& out) const override;

 private:
  PrescribedState state_{};
};

//! Rest-to-rest bang-bang rotation segments (math/bang_bang.h) with a fixed translation. The
//! platform is at dcm_PM_initial until the first segment and at rest between segments.
//! Segments must be sorted, must not overlap and must start where the previous one ended
//! (max |entry difference| <= kSegmentContinuityTol); the first must start at dcm_PM_initial.
class SegmentRotationSource final : public PrescribedMotionSource {
 public:
  static constexpr double kSegmentContinuityTol = 1e-9;

  SegmentRotationSource(const Mat3& dcm_PM_initial, std::vector<RotationSegment> segments,
                        const Vec3& r_PM_M = Vec3::Zero());
  PrescribedState at(double t, Limit limit) const override;
  void atInto(double t, Limit limit, PrescribedState& out) const override;
  void breakpoints(double t0, double t1, std::vector<double>& out) const override;
  const std::vector<RotationSegment>& segments() const { return segments_; }
  //! The same segments on new times: times = (t0, tf) of each segment in order (a clock moved,
  //! the order kept; throws std::invalid_argument otherwise).
  void retime(const std::vector<double>& times);

 private:
  Mat3 dcm_PM_initial_{Mat3::Identity()};
  Vec3 sigma_PM_initial_{Vec3::Zero()};
  std::vector<RotationSegment> segments_{};
  std::vector<Vec4> beta_P0M_{};  // Euler parameters of each segment's dcm_P0M
  Vec3 r_PM_M_{Vec3::Zero()};
  // The rest state past the end of segment restSegment_, kept from the latest call past an end
  // (the same bits evaluateSegment gives there; one source serves one simulation at a time).
  mutable std::size_t restSegment_{static_cast<std::size_t>(-1)};
  mutable RotationState restState_{};
};

//! Smooth test motion: [P(t)M] = R(phi2(t), axis2) R(phi1(t), axis1) [P0M] with
//! phi_k(t) = amplitude_k sin(frequency_k t + phase_k), and
//! r_PM_M(t) = r0_PM_M + rAmplitude_PM_M sin(rFrequency t). Rates and accelerations are exact.
struct SmoothMotionParams {
  Mat3 dcm_P0M{Mat3::Identity()};
  Vec3 axis1{Vec3::UnitX()};           //!< [-] first rotation axis (normalised)
  double amplitude1{0.0};              //!< [rad]
  double frequency1{0.0};              //!< [rad/s]
  double phase1{0.0};                  //!< [rad]
  Vec3 axis2{Vec3::UnitY()};           //!< [-] second rotation axis (normalised)
  double amplitude2{0.0};              //!< [rad]
  double frequency2{0.0};              //!< [rad/s]
  double phase2{0.0};                  //!< [rad]
  Vec3 r0_PM_M{Vec3::Zero()};          //!< [m]
  Vec3 rAmplitude_PM_M{Vec3::Zero()};  //!< [m]
  double rFrequency{0.0};              //!< [rad/s]
};

class SmoothPrescribedSource final : public PrescribedMotionSource {
 public:
  explicit SmoothPrescribedSource(const SmoothMotionParams& params);
  PrescribedState at(double t, Limit limit) const override;
  void breakpoints(double t0, double t1, std::vector<double>& out) const override;

 private:
  SmoothMotionParams p_{};
};

//! A source given by callables (used by the Python bindings). An empty breakpoint callable
//! means the motion has no jumps.
class FunctionPrescribedSource final : public PrescribedMotionSource {
 public:
  using AtFn = std::function<PrescribedState(double, Limit)>;
  using BreakpointsFn = std::function<std::vector<double>(double, double)>;

  explicit FunctionPrescribedSource(AtFn at, BreakpointsFn breakpoints = {});
  PrescribedState at(double t, Limit limit) const override;
  void breakpoints(double t0, double t1, std::vector<double>& out) const override;

 private:
  AtFn at_{};
  BreakpointsFn breakpoints_{};
};

}  // namespace gimbalkit
