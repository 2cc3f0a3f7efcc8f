// Python bindings of the dynamics component: the pure core (config, state, prescribed-motion
// sources, HubPropagator) usable without the scheduler, and the SpacecraftHubDynamics module.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bind_framework.h"
#include "bindings.h"
#include "dynamics/hub_dynamics.h"
#include "dynamics/prescribed_motion.h"
#include "modules/hub_dynamics_module.h"

namespace gimbalkit::python {
namespace {

//! Lets Python subclasses provide at(t, limit) and, optionally, breakpoints(t0, t1) -> list.
class PyPrescribedMotionSource : public PrescribedMotionSource {
 public:
  PrescribedState at(double t, Limit limit) const override {
    PrescribedState s = callAt(t, limit);
    requireValidState(s, "prescribed state", t);  // the integrator trusts sources
    return s;
  }

 private:
  PrescribedState callAt(double t, Limit limit) const {
    PYBIND11_OVERRIDE_PURE_NAME(PrescribedState, PrescribedMotionSource, "at", at, t, limit);
  }
  void breakpoints(double t0, double t1, std::vector<double>& out) const override {
    py::gil_scoped_acquire gil;
    py::function f = py::get_override(this, "breakpoints");
    if (!f) return;  // not overridden: no jumps
    const std::vector<double> b = f(t0, t1).cast<std::vector<double>>();
    out.insert(out.end(), b.begin(), b.end());
  }
};

std::vector<double> breakpointList(const PrescribedMotionSource& s, double t0, double t1) {
  std::vector<double> out;
  s.breakpoints(t0, t1, out);
  return out;
}

void bindCore(py::module_& m) {
  py::enum_<CouplingMode>(m, "CouplingMode",
                          "kExact: prescribed motion evaluated at every RK4 stage, steps split "
                          "at its jumps; kSampled: as Basilisk's effector, the sample at the step "
                          "start seeds the step, its accelerations held, omega extrapolated and "
                          "sigma_PM integrated.")
      .value("kExact", CouplingMode::kExact)
      .value("kSampled", CouplingMode::kSampled);

  py::class_<HubConfig>(m, "HubConfig", "Rigid hub (Basilisk's spacecraft.hub).")
      .def(py::init<>())
      .def_readwrite("mHub", &HubConfig::mHub, "[kg] hub mass")
      .def_readwrite("IHubPntBc_B", &HubConfig::IHubPntBc_B, "[kg m^2] inertia about Bc, B")
      .def_readwrite("r_BcB_B", &HubConfig::r_BcB_B, "[m] hub centre of mass relative to B");

  m.attr("kHub") = kHub;
  py::class_<PrescribedBodyConfig>(
      m, "PrescribedBodyConfig",
      "A prescribed body P of the tree; r_MB_B and sigma_MB are relative to the parent's frame "
      "(the hub's B, or the parent body's P).")
      .def(py::init<>())
      .def_readwrite("mass", &PrescribedBodyConfig::mass, "[kg] body mass")
      .def_readwrite("IPntPc_P", &PrescribedBodyConfig::IPntPc_P, "[kg m^2] inertia about Pc, P")
      .def_readwrite("r_PcP_P", &PrescribedBodyConfig::r_PcP_P, "[m] Pc relative to P, P")
      .def_readwrite("r_MB_B", &PrescribedBodyConfig::r_MB_B,
                     "[m] mount origin relative to the parent's origin, parent components")
      .def_readwrite("sigma_MB", &PrescribedBodyConfig::sigma_MB,
                     "[-] MRP of M relative to the parent's frame")
      .def_readwrite("parent", &PrescribedBodyConfig::parent,
                     "kHub (-1) or the index of an earlier body");

  py::class_<ThrusterConfig>(m, "ThrusterConfig",
                             "A thruster fixed in the hub (body = kHub) or in a body (a gimbaled "
                             "thruster); its force is HubInputs.thrusterForces[its index].")
      .def(py::init<>())
      .def_readwrite("body", &ThrusterConfig::body, "kHub (-1) or a body index")
      .def_readwrite("thrLoc_P", &ThrusterConfig::thrLoc_P,
                     "[m] application point relative to the body's origin, its components")
      .def_readwrite("thrDir_P", &ThrusterConfig::thrDir_P,
                     "[-] direction of the force on the spacecraft, the body's components");

  py::class_<HubDynamicsConfig>(m, "HubDynamicsConfig", "Hub, bodies, thrusters and gravity.")
      .def(py::init<>())
      .def_readwrite("hub", &HubDynamicsConfig::hub)
      .def_readwrite("bodies", &HubDynamicsConfig::bodies,
                     "the bodies (a list: assign the whole list; parents first)")
      .def_readwrite("thrusters", &HubDynamicsConfig::thrusters,
                     "the thrusters on any body or the hub (a list: assign the whole list)")
      .def_readwrite("mu", &HubDynamicsConfig::mu,
                     "[m^3/s^2] gravitational parameter (0: no gravity), on each body's CM");
  m.def("validateConfig", &validateConfig, py::arg("config"),
        "Raise ValueError naming the first bad field.");
  m.def("requireInertia", &requireInertia, py::arg("name"), py::arg("inertia"),
        "Raise ValueError naming `name` unless the 3x3 inertia is finite, symmetric, positive "
        "definite and physically possible (the check HubDynamicsConfig uses).");

  py::class_<HubInputs>(m, "HubInputs", "Forces held over a step.")
      .def(py::init<>())
      .def_readwrite("force_N", &HubInputs::force_N, "[N] external force at B, N")
      .def_readwrite("force_B", &HubInputs::force_B, "[N] external force at B, B")
      .def_readwrite("torque_B", &HubInputs::torque_B, "[N m] external torque about B, B")
      .def_readwrite("thrusterForces", &HubInputs::thrusterForces,
                     "[N] forces of HubDynamicsConfig.thrusters (empty: all zero)");

  py::class_<HubState>(m, "HubState", "Integrated hub state.")
      .def(py::init([](const Vec3& r, const Vec3& v, const Vec3& sigma, const Vec3& omega) {
             HubState x;
             x.r_BN_N = r;
             x.v_BN_N = v;
             x.sigma_BN = sigma;
             x.omega_BN_B = omega;
             return x;
           }),
           py::arg("r_BN_N") = Vec3::Zero(), py::arg("v_BN_N") = Vec3::Zero(),
           py::arg("sigma_BN") = Vec3::Zero(), py::arg("omega_BN_B") = Vec3::Zero())
      .def_readwrite("r_BN_N", &HubState::r_BN_N, "[m]")
      .def_readwrite("v_BN_N", &HubState::v_BN_N, "[m/s]")
      .def_readwrite("sigma_BN", &HubState::sigma_BN, "[-]")
      .def_readwrite("omega_BN_B", &HubState::omega_BN_B, "[rad/s]")
      .def_readwrite("TotalAccumDV_CN_N", &HubState::TotalAccumDV_CN_N, "[m/s]")
      .def_readwrite("TotalAccumDVBdy", &HubState::TotalAccumDVBdy, "[m/s]")
      .def_readwrite("TotalAccumDV_BN_B", &HubState::TotalAccumDV_BN_B, "[m/s]")
      .def_readwrite("thrustWork", &HubState::thrustWork, "[J] integral of the thrust power")
      .def_readwrite("externalWork", &HubState::externalWork,
                     "[J] integral of the input force and torque power")
      .def_readwrite("actuatorWork", &HubState::actuatorWork,
                     "[J] per body, the integral of its joint's actuator power")
      .def_readwrite("relativeLoadWork", &HubState::relativeLoadWork,
                     "[J] integral of the loads' power on the motion relative to the CM");

  py::class_<PrescribedState>(m, "PrescribedState", "Prescribed state of P relative to M.")
      .def(py::init(&makePrescribedState), py::arg("sigma_PM") = Vec3::Zero(),
           py::arg("omega_PM_P") = Vec3::Zero(), py::arg("omegaPrime_PM_P") = Vec3::Zero(),
           py::arg("r_PM_M") = Vec3::Zero(), py::arg("rPrime_PM_M") = Vec3::Zero(),
           py::arg("rPrimePrime_PM_M") = Vec3::Zero(),
           "From an MRP and rates (dcm_PM is computed); non-finite values raise ValueError.")
      .def_readwrite("dcm_PM", &PrescribedState::dcm_PM)
      .def_readwrite("sigma_PM", &PrescribedState::sigma_PM)
      .def_readwrite("omega_PM_P", &PrescribedState::omega_PM_P, "[rad/s]")
      .def_readwrite("omegaPrime_PM_P", &PrescribedState::omegaPrime_PM_P, "[rad/s^2]")
      .def_readwrite("r_PM_M", &PrescribedState::r_PM_M, "[m]")
      .def_readwrite("rPrime_PM_M", &PrescribedState::rPrime_PM_M, "[m/s]")
      .def_readwrite("rPrimePrime_PM_M", &PrescribedState::rPrimePrime_PM_M, "[m/s^2]")
      .def_readwrite("jointAxis1_P", &PrescribedState::jointAxis1_P,
                     "[rad/rad] Jacobian column of joint 1 (omega_PM_P = sum axis_i rate_i)")
      .def_readwrite("jointAxis2_P", &PrescribedState::jointAxis2_P, "[rad/rad]")
      .def_readwrite("jointRate1", &PrescribedState::jointRate1, "[rad/s]")
      .def_readwrite("jointRate2", &PrescribedState::jointRate2, "[rad/s]");

  py::class_<PrescribedMotionSource, PyPrescribedMotionSource>(
      m, "PrescribedMotionSource",
      "Analytic prescribed motion. Subclass it in Python (call super().__init__()): define "
      "at(t, limit) -> PrescribedState and optionally breakpoints(t0, t1) -> list of the jump "
      "instants strictly inside (t0, t1).")
      .def(py::init<>())
      .def("at", &PrescribedMotionSource::at, py::arg("t"), py::arg("limit") = Limit::kRight)
      .def("breakpoints", &breakpointList, py::arg("t0"), py::arg("t1"));

  py::class_<ConstantPrescribedSource, PrescribedMotionSource>(m, "ConstantPrescribedSource",
                                                               "A state held constant.")
      .def(py::init<const PrescribedState&>(), py::arg("state"));

  py::class_<SegmentRotationSource, PrescribedMotionSource>(
      m, "SegmentRotationSource", "Bang-bang rotation segments with a fixed translation.")
      .def(py::init<const Mat3&, std::vector<RotationSegment>, const Vec3&>(),
           py::arg("dcm_PM_initial"), py::arg("segments"), py::arg("r_PM_M") = Vec3::Zero())
      .def_property_readonly("segments", &SegmentRotationSource::segments);

  py::class_<SmoothMotionParams>(m, "SmoothMotionParams",
                                 "[PM] = R(phi2, axis2) R(phi1, axis1) [P0M], sinusoidal angles.")
      .def(py::init<>())
      .def_readwrite("dcm_P0M", &SmoothMotionParams::dcm_P0M)
      .def_readwrite("axis1", &SmoothMotionParams::axis1)
      .def_readwrite("amplitude1", &SmoothMotionParams::amplitude1, "[rad]")
      .def_readwrite("frequency1", &SmoothMotionParams::frequency1, "[rad/s]")
      .def_readwrite("phase1", &SmoothMotionParams::phase1, "[rad]")
      .def_readwrite("axis2", &SmoothMotionParams::axis2)
      .def_readwrite("amplitude2", &SmoothMotionParams::amplitude2, "[rad]")
      .def_readwrite("frequency2", &SmoothMotionParams::frequency2, "[rad/s]")
      .def_readwrite("phase2", &SmoothMotionParams::phase2, "[rad]")
      .def_readwrite("r0_PM_M", &SmoothMotionParams::r0_PM_M, "[m]")
      .def_readwrite("rAmplitude_PM_M", &SmoothMotionParams::rAmplitude_PM_M, "[m]")
      .def_readwrite("rFrequency", &SmoothMotionParams::rFrequency, "[rad/s]");

  py::class_<SmoothPrescribedSource, PrescribedMotionSource>(m, "SmoothPrescribedSource",
                                                             "Smooth analytic test motion.")
      .def(py::init<const SmoothMotionParams&>(), py::arg("params"));

  py::class_<FunctionPrescribedSource, PrescribedMotionSource>(
      m, "FunctionPrescribedSource",
      "A source from callables at(t, limit) and breakpoints(t0, t1).")
      .def(py::init<FunctionPrescribedSource::AtFn, FunctionPrescribedSource::BreakpointsFn>(),
           py::arg("at"), py::arg("breakpoints") = nullptr);

  py::class_<BodyKinematics>(m, "BodyKinematics", "One body relative to B, B components.")
      .def_readonly("dcm_BP", &BodyKinematics::dcm_BP)
      .def_readonly("dcm_BM", &BodyKinematics::dcm_BM)
      .def_readonly("r_PB_B", &BodyKinematics::r_PB_B, "[m]")
      .def_readonly("rPrime_PB_B", &BodyKinematics::rPrime_PB_B, "[m/s]")
      .def_readonly("rPrimePrime_PB_B", &BodyKinematics::rPrimePrime_PB_B, "[m/s^2]")
      .def_readonly("r_PcB_B", &BodyKinematics::r_PcB_B, "[m]")
      .def_readonly("rPrime_PcB_B", &BodyKinematics::rPrime_PcB_B, "[m/s]")
      .def_readonly("rPrimePrime_PcB_B", &BodyKinematics::rPrimePrime_PcB_B, "[m/s^2]")
      .def_readonly("omega_PB_B", &BodyKinematics::omega_PB_B, "[rad/s]")
      .def_readonly("omegaPrime_PB_B", &BodyKinematics::omegaPrime_PB_B, "[rad/s^2]")
      .def_readonly("IPntPc_B", &BodyKinematics::IPntPc_B, "[kg m^2]")
      .def_readonly("omega_PM_B", &BodyKinematics::omega_PM_B, "[rad/s] joint rotation rate")
      .def_readonly("rPrime_PM_B", &BodyKinematics::rPrime_PM_B, "[m/s] joint translation rate");

  py::class_<TreeKinematics>(m, "TreeKinematics",
                             "The tree relative to B: every body's kinematics and the system "
                             "terms (B components).")
      .def_readonly("bodies", &TreeKinematics::bodies, "per body, in body order")
      .def_readonly("r_CB_B", &TreeKinematics::r_CB_B, "[m] system centre of mass")
      .def_readonly("rPrime_CB_B", &TreeKinematics::rPrime_CB_B, "[m/s]")
      .def_readonly("IScPntB_B", &TreeKinematics::IScPntB_B, "[kg m^2] system inertia about B")
      .def_readonly("IScPntBPrime_B", &TreeKinematics::IScPntBPrime_B,
                    "[kg m^2/s] B-frame derivative of IScPntB_B")
      .def_readonly("IScPntCInv_B", &TreeKinematics::IScPntCInv_B,
                    "[1/(kg m^2)] inverse of the system inertia about C")
      .def_readonly("hRel_B", &TreeKinematics::hRel_B,
                    "[kg m^2/s] sum of IPntPc_B omega_PB_B + m_P r_PcB_B x rPrime_PcB_B");

  py::class_<BodyOutputs>(m, "BodyOutputs",
                          "One body's outputs; the joint reaction is what the parent exerts on "
                          "the body's subtree through the joint.")
      .def_readonly("sigma_PN", &BodyOutputs::sigma_PN, "[-]")
      .def_readonly("omega_PN_P", &BodyOutputs::omega_PN_P, "[rad/s]")
      .def_readonly("sigma_PM", &BodyOutputs::sigma_PM, "[-]")
      .def_readonly("omega_PM_P", &BodyOutputs::omega_PM_P, "[rad/s]")
      .def_readonly("omegaPrime_PM_P", &BodyOutputs::omegaPrime_PM_P, "[rad/s^2]")
      .def_readonly("r_PM_M", &BodyOutputs::r_PM_M, "[m]")
      .def_readonly("jointForce_M", &BodyOutputs::jointForce_M, "[N] M components")
      .def_readonly("jointTorque_M", &BodyOutputs::jointTorque_M, "[N m] about M, M components")
      .def_readonly("jointTorquePntP_P", &BodyOutputs::jointTorquePntP_P,
                    "[N m] about P, P components")
      .def_readonly("actuatorTorque", &BodyOutputs::actuatorTorque,
                    "[N m] jointAxis1_P . jointTorquePntP_P")
      .def_readonly("actuatorTorque2", &BodyOutputs::actuatorTorque2,
                    "[N m] jointAxis2_P . jointTorquePntP_P")
      .def_readonly("actuatorPower", &BodyOutputs::actuatorPower,
                    "[W] joint torque . omega_PM + joint force . rPrime_PM")
      .def_readonly("jointTorquePower", &BodyOutputs::jointTorquePower,
                    "[W] actuatorTorque jointRate1 + actuatorTorque2 jointRate2")
      .def_readonly("jointPower", &BodyOutputs::jointPower,
                    "[W] jointTorquePntP_P . omega_PM_P, actuatorPower's rotational part")
      .def_readonly("mountForce_B", &BodyOutputs::mountForce_B,
                    "[N] the subtree's force on its parent, B components")
      .def_readonly("mountTorque_B", &BodyOutputs::mountTorque_B,
                    "[N m] the subtree's torque on its parent about B, B components");

  py::class_<HubAccelerations>(m, "HubAccelerations", "Solution of Eqs. 27-28.")
      .def_readonly("rDDot_BN_B", &HubAccelerations::rDDot_BN_B, "[m/s^2]")
      .def_readonly("omegaDot_BN_B", &HubAccelerations::omegaDot_BN_B, "[rad/s^2]")
      .def_readonly("forceNonConservative_B", &HubAccelerations::forceNonConservative_B, "[N]")
      .def_readonly("forceGravity_B", &HubAccelerations::forceGravity_B, "[N]");

  py::class_<HubOutputs>(m, "HubOutputs", "Outputs at one instant.")
      .def_readonly("r_CN_N", &HubOutputs::r_CN_N, "[m]")
      .def_readonly("v_CN_N", &HubOutputs::v_CN_N, "[m/s]")
      .def_readonly("accel", &HubOutputs::accel)
      .def_readonly("nonConservativeAccelpntB_B", &HubOutputs::nonConservativeAccelpntB_B,
                    "[m/s^2]")
      .def_readonly("P_N", &HubOutputs::P_N, "[kg m/s]")
      .def_readonly("H_N", &HubOutputs::H_N, "[kg m^2/s] about N's origin")
      .def_readonly("H_C_N", &HubOutputs::H_C_N, "[kg m^2/s] about the system CM")
      .def_readonly("rotKineticEnergy", &HubOutputs::rotKineticEnergy, "[J]")
      .def_readonly("orbKineticEnergy", &HubOutputs::orbKineticEnergy, "[J]")
      .def_readonly("potentialEnergy", &HubOutputs::potentialEnergy,
                    "[J] gravitational potential energy of the point masses (0 without mu)")
      .def_readonly("thrustPower", &HubOutputs::thrustPower, "[W] all thrusters")
      .def_readonly("externalPower", &HubOutputs::externalPower, "[W] input force and torque")
      .def_readonly("actuatorPower", &HubOutputs::actuatorPower, "[W] sum over the joints")
      .def_readonly("relativeLoadPower", &HubOutputs::relativeLoadPower,
                    "[W] thrust, input loads and gravity on the motion relative to the CM")
      .def_readonly("bodies", &HubOutputs::bodies, "per body, in body order");

  m.def("mechanicalEnergy", &mechanicalEnergy, py::arg("outputs"),
        "[J] rotKineticEnergy + orbKineticEnergy + potentialEnergy.");
  m.def("accumulatedWork", &accumulatedWork, py::arg("state"),
        "[J] sum of actuatorWork + thrustWork + externalWork.");
  m.def("energyBalanceResidual", &energyBalanceResidual, py::arg("outputs0"), py::arg("state0"),
        py::arg("outputs1"), py::arg("state1"),
        "[J] (E1 - E0) - (W1 - W0) between two instants of one run.");
  m.def("relativeWork", &relativeWork, py::arg("state"),
        "[J] sum of actuatorWork + relativeLoadWork.");
  m.def("relativeEnergyBalanceResidual", &relativeEnergyBalanceResidual, py::arg("outputs0"),
        py::arg("state0"), py::arg("outputs1"), py::arg("state1"),
        "[J] the balance of the motion relative to the CM between two instants of one run.");

  py::class_<HubDynamics>(m, "HubDynamics", "Validated model: Eqs. 27-28 at one instant.")
      .def(py::init<const HubDynamicsConfig&>(), py::arg("config"))
      .def_property_readonly("config", &HubDynamics::config)
      .def("systemMass", &HubDynamics::systemMass, "[kg]")
      .def("numBodies", &HubDynamics::numBodies)
      .def("kinematics",
           py::overload_cast<const std::vector<PrescribedState>&>(&HubDynamics::kinematics,
                                                                  py::const_),
           py::arg("prescribed"), "The tree's kinematics from one prescribed state per body.")
      .def("kinematics",
           py::overload_cast<const PrescribedState&>(&HubDynamics::kinematics, py::const_),
           py::arg("prescribed"), "A model of one body: its kinematics from its state.")
      .def("accelerations",
           py::overload_cast<const HubState&, const PrescribedState&, const HubInputs&>(
               &HubDynamics::accelerations, py::const_),
           py::arg("state"), py::arg("prescribed"), py::arg("inputs") = HubInputs{})
      .def(
          "accelerations",
          py::overload_cast<const HubState&, const std::vector<PrescribedState>&, const HubInputs&>(
              &HubDynamics::accelerations, py::const_),
          py::arg("state"), py::arg("prescribed"), py::arg("inputs") = HubInputs{},
          "With one prescribed state per body.")
      .def("outputs",
           py::overload_cast<const HubState&, const PrescribedState&, const HubInputs&>(
               &HubDynamics::outputs, py::const_),
           py::arg("state"), py::arg("prescribed"), py::arg("inputs") = HubInputs{})
      .def(
          "outputs",
          py::overload_cast<const HubState&, const std::vector<PrescribedState>&, const HubInputs&>(
              &HubDynamics::outputs, py::const_),
          py::arg("state"), py::arg("prescribed"), py::arg("inputs") = HubInputs{},
          "With one prescribed state per body.");

  py::class_<IntegrationOptions>(m, "IntegrationOptions")
      .def(py::init([](CouplingMode mode, bool split) { return IntegrationOptions{mode, split}; }),
           py::arg("mode") = CouplingMode::kExact, py::arg("splitAtBreakpoints") = true)
      .def_readwrite("mode", &IntegrationOptions::mode)
      .def_readwrite("splitAtBreakpoints", &IntegrationOptions::splitAtBreakpoints);

  py::class_<IntegrationStats>(m, "IntegrationStats")
      .def(py::init<>())
      .def_readonly("mrpSwitchCount", &IntegrationStats::mrpSwitchCount)
      .def_readonly("rkSteps", &IntegrationStats::rkSteps, "RK4 steps, sub-steps included")
      .def_readonly("velocityJumps", &IntegrationStats::velocityJumps,
                    "instants where a prescribed velocity jumped by more than "
                    "kVelocityJumpRelTol (impulse applied)");
  m.attr("kVelocityJumpRelTol") = kVelocityJumpRelTol;

  py::class_<BodyJumpImpulse>(m, "BodyJumpImpulse",
                              "One body's share of a velocity jump (its joint's impulse).")
      .def_readonly("force_M", &BodyJumpImpulse::force_M, "[N s] on the subtree, M components")
      .def_readonly("torquePntP_P", &BodyJumpImpulse::torquePntP_P,
                    "[N m s] on the subtree about P, P components")
      .def_readonly("joint1", &BodyJumpImpulse::joint1, "[N m s] along joint column 1")
      .def_readonly("joint2", &BodyJumpImpulse::joint2, "[N m s] along joint column 2")
      .def_readonly("dOmega_PM_P", &BodyJumpImpulse::dOmega_PM_P, "[rad/s]")
      .def_readonly("work", &BodyJumpImpulse::work, "[J] the joint's impulsive work");
  py::class_<VelocityJumpEvent>(m, "VelocityJumpEvent", "A velocity jump at one instant.")
      .def_readonly("t", &VelocityJumpEvent::t, "[s] the instant")
      .def_readonly("time_ns", &VelocityJumpEvent::time_ns,
                    "[ns] the instant to the nearest ns (scheduler modules; else 0)")
      .def_readonly("dv_BN_B", &VelocityJumpEvent::dv_BN_B, "[m/s]")
      .def_readonly("dOmega_BN_B", &VelocityJumpEvent::dOmega_BN_B, "[rad/s]")
      .def_readonly("bodies", &VelocityJumpEvent::bodies, "per body, in body order");

  m.def(
      "hubStep",
      [](const HubDynamics& model, const HubState& x, double t0, double t1,
         const PrescribedMotionSource& source, const HubInputs& inputs,
         const IntegrationOptions& options) {
        IntegrationStats stats;
        HubState out = hubStep(model, x, t0, t1, source, inputs, options, stats);
        return py::make_tuple(out, stats);
      },
      py::arg("model"), py::arg("state"), py::arg("t0"), py::arg("t1"), py::arg("source"),
      py::arg("inputs") = HubInputs{}, py::arg("options") = IntegrationOptions{},
      "One RK4 step (split at the source's breakpoints): returns (state, stats).");
  m.def(
      "hubStep",
      [](const HubDynamics& model, const HubState& x, double t0, double t1,
         const std::vector<const PrescribedMotionSource*>& sources, const HubInputs& inputs,
         const IntegrationOptions& options) {
        IntegrationStats stats;
        HubStepWorkspace ws;
        HubState out = x;
        hubStep(model, out, t0, t1, SourceSpan(sources), inputs, options, stats, ws);
        return py::make_tuple(out, stats);
      },
      py::arg("model"), py::arg("state"), py::arg("t0"), py::arg("t1"), py::arg("sources"),
      py::arg("inputs") = HubInputs{}, py::arg("options") = IntegrationOptions{},
      "One RK4 step of the tree, one source per body: returns (state, stats).");

  py::class_<HubPropagator>(m, "HubPropagator",
                            "Model, state and time advanced by fixed RK4 steps (no scheduler).")
      .def(py::init<const HubDynamicsConfig&, const HubState&, double>(), py::arg("config"),
           py::arg("initial") = HubState{}, py::arg("t0") = 0.0)
      .def("step",
           py::overload_cast<double, const PrescribedMotionSource&, const HubInputs&,
                             const IntegrationOptions&>(&HubPropagator::step),
           py::arg("h"), py::arg("source"), py::arg("inputs") = HubInputs{},
           py::arg("options") = IntegrationOptions{}, "One step of h [s].")
      .def(
          "step",
          [](HubPropagator& p, double h, const std::vector<const PrescribedMotionSource*>& s,
             const HubInputs& in, const IntegrationOptions& o) { p.step(h, SourceSpan(s), in, o); },
          py::arg("h"), py::arg("sources"), py::arg("inputs") = HubInputs{},
          py::arg("options") = IntegrationOptions{}, "One step of the tree, one source per body.")
      .def("propagate",
           py::overload_cast<double, double, const PrescribedMotionSource&, const HubInputs&,
                             const IntegrationOptions&>(&HubPropagator::propagate),
           py::arg("tEnd"), py::arg("h"), py::arg("source"), py::arg("inputs") = HubInputs{},
           py::arg("options") = IntegrationOptions{},
           "Steps of h [s] up to tEnd (the last one lands on tEnd).")
      .def(
          "propagate",
          [](HubPropagator& p, double tEnd, double h,
             const std::vector<const PrescribedMotionSource*>& s, const HubInputs& in,
             const IntegrationOptions& o) { p.propagate(tEnd, h, SourceSpan(s), in, o); },
          py::arg("tEnd"), py::arg("h"), py::arg("sources"), py::arg("inputs") = HubInputs{},
          py::arg("options") = IntegrationOptions{}, "The tree, one source per body.")
      .def("outputs",
           py::overload_cast<const PrescribedMotionSource&, const HubInputs&>(
               &HubPropagator::outputs, py::const_),
           py::arg("source"), py::arg("inputs") = HubInputs{}, "Outputs at the current time.")
      .def(
          "outputs",
          [](const HubPropagator& p, const std::vector<const PrescribedMotionSource*>& s,
             const HubInputs& in) { return p.outputs(SourceSpan(s), in); },
          py::arg("sources"), py::arg("inputs") = HubInputs{},
          "Outputs of the tree at the current time, one source per body.")
      .def_property_readonly("model", &HubPropagator::model, py::return_value_policy::copy)
      .def_property_readonly("state", &HubPropagator::state, py::return_value_policy::copy)
      .def_property_readonly("time", &HubPropagator::time, "[s]")
      .def_property_readonly("stats", &HubPropagator::stats, py::return_value_policy::copy)
      .def("jumps", &HubPropagator::jumps, py::return_value_policy::copy,
           "The significant velocity jumps applied so far (list of VelocityJumpEvent).")
      .def("clearJumps", &HubPropagator::clearJumps);
}

void bindHubModule(py::module_& m) {
  using Mod = SpacecraftHubDynamics;
  auto cls = bindModule<Mod>(m, "SpacecraftHubDynamics",
                             "Rigid hub carrying a tree of prescribed bodies (every body alike: "
                             "addPrescribedBody, body(i)), RK4, exactly coupled to their "
                             "analytic motions (see docs/dynamics.md).");
  py::class_<Mod::Config>(cls, "Config", "Set before Reset; read-only afterwards.")
      .def(py::init<>())
      .def_readwrite("dynamics", &Mod::Config::dynamics)
      .def_readwrite("couplingMode", &Mod::Config::couplingMode)
      .def_readwrite("r_BN_NInit", &Mod::Config::r_BN_NInit, "[m]")
      .def_readwrite("v_BN_NInit", &Mod::Config::v_BN_NInit, "[m/s]")
      .def_readwrite("sigma_BNInit", &Mod::Config::sigma_BNInit, "[-]")
      .def_readwrite("omega_BN_BInit", &Mod::Config::omega_BN_BInit, "[rad/s]")
      .def_property(
          "gimbalTables",
          [](const Mod::Config& c) {
            std::vector<std::shared_ptr<LookupTable>> out;
            for (const auto& t : c.gimbalTables)
              out.push_back(std::const_pointer_cast<LookupTable>(t));
            return out;
          },
          [](Mod::Config& c, const std::vector<std::shared_ptr<LookupTable>>& tables) {
            c.gimbalTables.assign(tables.begin(), tables.end());
          },
          "per body: the LookupTable of its gimbalMotionProfileInMsg (shared with the profiler, "
          "not copied; None without)")
      .def_readwrite("thrusterForces", &Mod::Config::thrusterForces,
                     "[N] forces of dynamics.thrusters without thrArrayCmdForceInMsg (empty: 0)");
  py::class_<Mod::State>(cls, "State", "Read-only copy of the module's state.")
      .def_readonly("isReset", &Mod::State::isReset)
      .def_readonly("lastUpdateTime", &Mod::State::lastUpdateTime, "[ns]")
      .def_readonly("hub", &Mod::State::hub)
      .def_readonly("stats", &Mod::State::stats)
      .def_readonly("sampledFallbackSteps", &Mod::State::sampledFallbackSteps)
      .def_readonly("outputs", &Mod::State::outputs)
      .def_readonly("energyReference", &Mod::State::energyReference,
                    "[J] mechanical energy minus the work at Reset")
      .def_readonly("origin", &Mod::State::origin, "[ns] local time 0 of every body's source");
  cls.def_readwrite("config", &Mod::config)
      .def_property_readonly("state", &Mod::state, py::return_value_policy::copy)
      .def_property_readonly("model", &Mod::model, py::return_value_policy::copy);
  bindInMsg(cls, "extForceTorqueInMsg", &Mod::extForceTorqueInMsg);
  bindInMsg(cls, "thrArrayCmdForceInMsg", &Mod::thrArrayCmdForceInMsg,
            "thrForce[i]: force of config.dynamics.thrusters[i]");
  bindOutMsg(cls, "scStateOutMsg", &Mod::scStateOutMsg);
  bindOutMsg(cls, "hubDynamicsOutMsg", &Mod::hubDynamicsOutMsg);

  py::class_<PrescribedBodyPorts> ports(m, "PrescribedBodyPorts",
                                        "Ports of one body of SpacecraftHubDynamics.");
  bindInMsg(ports, "prescribedRotationInMsg", &PrescribedBodyPorts::prescribedRotationInMsg);
  bindInMsg(ports, "prescribedTranslationInMsg", &PrescribedBodyPorts::prescribedTranslationInMsg);
  bindInMsg(ports, "prescribedRotationProfileInMsg",
            &PrescribedBodyPorts::prescribedRotationProfileInMsg);
  bindInMsg(ports, "gimbalMotionProfileInMsg", &PrescribedBodyPorts::gimbalMotionProfileInMsg,
            "both motors and the kinematic model (needs the body's gimbal table)");
  bindOutMsg(ports, "prescribedBodyOutMsg", &PrescribedBodyPorts::prescribedBodyOutMsg);
  cls.def(
         "addPrescribedBody",
         [](Mod& mod, const PrescribedBodyConfig& body, const std::shared_ptr<LookupTable>& t) {
           return mod.addPrescribedBody(body, t);
         },
         py::arg("body"), py::arg("gimbalTable") = nullptr,
         "Append a body (before Reset) with its own ports and, for a gimbal driven through "
         "gimbalMotionProfileInMsg, its profiler's table; returns its index (0, 1, ...).")
      .def("body", &Mod::body, py::arg("i"), py::return_value_policy::reference_internal,
           "Ports of body i (0 <= i < numBodies()).")
      .def("numBodies", &Mod::numBodies)
      .def("velocityJumps", &Mod::velocityJumps, py::return_value_policy::copy,
           "The significant velocity jumps since Reset or clearVelocityJumps (list of "
           "VelocityJumpEvent, time_ns the instant).")
      .def("clearVelocityJumps", &Mod::clearVelocityJumps);
}

}  // namespace

void bindDynamics(py::module_& m) {
  bindCore(m);
  bindHubModule(m);
}

}  // namespace gimbalkit::python
