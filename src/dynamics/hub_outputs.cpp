// HubDynamics::outputs: momenta, energies, every body's attitude, rate and joint reaction, and
// the powers of the energy balance at one instant.
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dynamics/hub_detail.h"
#include "dynamics/hub_dynamics.h"
#include "math/attitude_kernels.h"

namespace gimbalkit {
namespace {

// Per-body scratch of outputs: on the stack for small trees, else on the heap.
template <typename T>
class Scratch {
 public:
  explicit Scratch(std::size_t n) {
    if (n > kInline) {
      heap_.resize(n);
      data_ = heap_.data();
    }
  }
  T* data() { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }

 private:
  static constexpr std::size_t kInline = 8;
  T inline_[kInline];  // written before read: no initialisation
  std::vector<T> heap_{};
  T* data_{inline_};
};

}  // namespace

double mechanicalEnergy(const HubOutputs& o) {
  return o.rotKineticEnergy + o.orbKineticEnergy + o.potentialEnergy;
}

double accumulatedWork(const HubState& x) {
  double w = x.thrustWork + x.externalWork;
  for (double a : x.actuatorWork) w += a;
  return w;
}

double energyBalanceResidual(const HubOutputs& o0, const HubState& x0, const HubOutputs& o1,
                             const HubState& x1) {
  return (mechanicalEnergy(o1) - mechanicalEnergy(o0)) -
         (accumulatedWork(x1) - accumulatedWork(x0));
}

double relativeWork(const HubState& x) {
  double w = x.relativeLoadWork;
  for (double a : x.actuatorWork) w += a;
  return w;
}

double relativeEnergyBalanceResidual(const HubOutputs& o0, const HubState& x0, const HubOutputs& o1,
                                     const HubState& x1) {
  return (o1.rotKineticEnergy - o0.rotKineticEnergy) - (relativeWork(x1) - relativeWork(x0));
}

HubOutputs HubDynamics::outputs(const HubState& x, const PrescribedState& p,
                                const HubInputs& in) const {
  requireValidState(p, "prescribed state", 0.0);
  const TreeKinematics k = kinematics(p);
  HubOutputs o;
  outputs(x, &p, k, in, o);
  return o;
}

HubOutputs HubDynamics::outputs(const HubState& x, const std::vector<PrescribedState>& p,
                                const HubInputs& in) const {
  for (const PrescribedState& s : p) requireValidState(s, "prescribed state", 0.0);
  const TreeKinematics k = kinematics(p);
  HubOutputs o;
  outputs(x, p.data(), k, in, o);
  return o;
}

// Flattened (GCC, Clang): accelerations, jointPowers and the small products inline.
[[gnu::flatten]] void HubDynamics::outputs(const HubState& x, const PrescribedState* p,
                                           const TreeKinematics& k, const HubInputs& in,
                                           HubOutputs& o) const {
  const std::size_t n = bodies_.size();
  const Mat3 dcm_BN = kernels::mrpToDcm(x.sigma_BN);
  const Mat3 dcm_NB = dcm_BN.transpose();
  o.accel = accelerations(x.r_BN_N, x.omega_BN_B, k, in, dcm_NB);
  const double mHub = config_.hub.mHub;
  const Vec3& w = x.omega_BN_B;
  const Vec3& rBc = config_.hub.r_BcB_B;
  const Vec3& c = k.r_CB_B;
  const Vec3& cPrime = k.rPrime_CB_B;

  // Centre of mass and linear momentum.
  const Vec3 v_BN_B = dcm_BN * x.v_BN_N;
  const Vec3 v_CN_B = v_BN_B + cPrime + w.cross(c);
  o.r_CN_N = x.r_BN_N + dcm_NB * c;
  o.v_CN_N = dcm_NB * v_CN_B;
  o.P_N = mSc_ * o.v_CN_N;

  // Motion relative to C: positions rho and inertial velocities rhoDot of each centre of mass.
  const Vec3 rhoHub = rBc - c;
  const Vec3 rhoDotHub = w.cross(rhoHub) - cPrime;
  const Vec3 IHubW = config_.hub.IHubPntBc_B * w;
  Vec3 H_C_B = IHubW + mHub * rhoHub.cross(rhoDotHub);
  double twiceRot = w.dot(IHubW) + mHub * rhoDotHub.squaredNorm();
  double potential = detail::pointMassPotential(config_.mu, mHub, x.r_BN_N + dcm_NB * rBc);
  for (std::size_t i = 0; i < n; ++i) {
    const BodyKinematics& b = k.body(i);
    const double mP = bodies_[i].config.mass;
    const Vec3 omega_PN_B = w + b.omega_PB_B;
    const Vec3 rhoP = b.r_PcB_B - c;
    const Vec3 rhoDotP = b.rPrime_PcB_B + w.cross(rhoP) - cPrime;
    const Vec3 IPW = b.IPntPc_B * omega_PN_B;
    H_C_B += IPW + mP * rhoP.cross(rhoDotP);
    twiceRot += omega_PN_B.dot(IPW) + mP * rhoDotP.squaredNorm();
    potential += detail::pointMassPotential(config_.mu, mP, x.r_BN_N + dcm_NB * b.r_PcB_B);
  }
  o.H_C_N = dcm_NB * H_C_B;
  o.H_N = o.H_C_N + o.r_CN_N.cross(o.P_N);
  o.rotKineticEnergy = 0.5 * twiceRot;
  o.orbKineticEnergy = 0.5 * mSc_ * v_CN_B.squaredNorm();
  o.potentialEnergy = potential;

  // Joint reactions of every subtree and their powers.
  Scratch<Vec3> force(n), torque(n);
  Scratch<double> power(n);
  jointPowers(x.r_BN_N, w, k, in, dcm_NB, o.accel, force.data(), torque.data(), power.data());
  o.thrustPower = o.externalPower = 0.0;
  const bool loads = detail::anyLoad(in);
  if (loads) loadPowers(v_BN_B, w, k, in, dcm_NB, o.thrustPower, o.externalPower);
  o.relativeLoadPower =
      hasRelativeLoads(loads) ? relativeLoadPower(x.r_BN_N, w, k, in, dcm_NB) : 0.0;
  if (o.bodies.size() != n) o.bodies.resize(n);
  Scratch<Vec4> beta_PN(n);
  const Vec4 beta_BN = kernels::mrpToEp(x.sigma_BN);
  o.actuatorPower = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const BodyKinematics& b = k.body(i);
    const BodyModel& model = bodies_[i];
    const PrescribedState& s = p[i];
    BodyOutputs& out = o.bodies[i];
    // beta_PN = beta_PM (x) beta_MF (x) beta_FN, F the parent (sigma_PM and dcm_PM are the same
    // attitude).
    const int q = model.config.parent;
    const Vec4& beta_FN = q == kHub ? beta_BN : beta_PN[static_cast<std::size_t>(q)];
    beta_PN[i] = kernels::epCompose(kernels::mrpToEp(s.sigma_PM),
                                    kernels::epCompose(model.beta_MF, beta_FN));
    out.sigma_PN = kernels::epToMrp(beta_PN[i]);
    out.omega_PN_P = b.dcm_BP.transpose() * (w + b.omega_PB_B);
    out.sigma_PM = s.sigma_PM;
    out.omega_PM_P = s.omega_PM_P;
    out.omegaPrime_PM_P = s.omegaPrime_PM_P;
    out.r_PM_M = s.r_PM_M;
    const Mat3 dcm_MB = b.dcm_BM.transpose();
    out.jointForce_M = dcm_MB * force[i];
    // About M: the torque about P plus (r_PB - r_MB) x F, with r_PB - r_MB = [BM] r_PM_M.
    out.jointTorque_M = dcm_MB * (torque[i] + (b.dcm_BM * s.r_PM_M).cross(force[i]));
    out.jointTorquePntP_P = b.dcm_BP.transpose() * torque[i];
    out.actuatorTorque = s.jointAxis1_P.dot(out.jointTorquePntP_P);
    out.actuatorTorque2 = s.jointAxis2_P.dot(out.jointTorquePntP_P);
    out.actuatorPower = power[i];
    out.jointTorquePower = out.actuatorTorque * s.jointRate1 + out.actuatorTorque2 * s.jointRate2;
    out.jointPower = out.jointTorquePntP_P.dot(s.omega_PM_P);
    // The subtree's reaction on its parent, about B.
    out.mountForce_B = -force[i];
    out.mountTorque_B = -(torque[i] + b.r_PB_B.cross(force[i]));
    o.actuatorPower += power[i];
  }

  o.nonConservativeAccelpntB_B = o.accel.rDDot_BN_B - o.accel.forceGravity_B / mSc_;
  // No NaN leaves: e.g. gravity evaluated at a centre of mass sitting at the central body. One
  // sum tests them all; a non-finite (or overflowing) sum names the field.
  const std::pair<const char*, const Vec3*> vectors[] = {
      {"r_CN_N", &o.r_CN_N}, {"v_CN_N", &o.v_CN_N}, {"P_N", &o.P_N},
      {"H_N", &o.H_N},       {"H_C_N", &o.H_C_N},   {"omegaDot_BN_B", &o.accel.omegaDot_BN_B}};
  Vec3 sum =
      Vec3::Constant(o.rotKineticEnergy + o.orbKineticEnergy + o.potentialEnergy + o.thrustPower +
                     o.externalPower + o.actuatorPower + o.relativeLoadPower);
  for (const auto& entry : vectors) sum += *entry.second;
  for (const BodyOutputs& b : o.bodies) {
    sum += b.sigma_PN + b.omega_PN_P + b.jointForce_M + b.jointTorque_M + b.mountTorque_B +
           Vec3::Constant(b.jointTorquePower + b.jointPower);
  }
  if (!sum.allFinite()) {
    for (const auto& [name, v] : vectors) {
      if (!v->allFinite()) {
        throw std::runtime_error(std::string("hub dynamics output ") + name + " is not finite");
      }
    }
    if (!std::isfinite(o.rotKineticEnergy) || !std::isfinite(o.orbKineticEnergy) ||
        !std::isfinite(o.potentialEnergy)) {
      throw std::runtime_error("hub dynamics output energy is not finite");
    }
    for (std::size_t i = 0; i < n; ++i) {
      const BodyOutputs& b = o.bodies[i];
      if (!(b.sigma_PN + b.omega_PN_P + b.jointForce_M + b.jointTorque_M).allFinite()) {
        throw std::runtime_error("hub dynamics output of body " + std::to_string(i) +
                                 " (sigma_PN, omega_PN_P or joint reaction) is not finite");
      }
    }
    throw std::runtime_error("hub dynamics output power is not finite");
  }
}

}  // namespace gimbalkit
