// Python bindings of the single-axis stepper drive: the pure core (SingleAxisDrive,
// evaluateSingleAxis, the step segments, the joint limits) and the SingleAxisProfiler module.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "bind_framework.h"
#include "bindings.h"
#include "modules/single_axis_profiler.h"
#include "profiles/single_axis_profile.h"

namespace py = pybind11;

namespace gimbalkit::python {
namespace {

using NsArray = py::array_t<uint64_t, py::array::c_style | py::array::forcecast>;

void bindCore(py::module_& m) {
  py::class_<JointAngleLimits>(m, "JointAngleLimits", "Joint angle limits [rad]; +-inf: no limit.")
      .def(py::init([](double thetaMin, double thetaMax) {
             JointAngleLimits l{thetaMin, thetaMax};
             l.validate();
             return l;
           }),
           py::kw_only(), py::arg("thetaMin") = -INFINITY, py::arg("thetaMax") = INFINITY)
      .def_readwrite("thetaMin", &JointAngleLimits::thetaMin, "[rad]")
      .def_readwrite("thetaMax", &JointAngleLimits::thetaMax, "[rad]")
      .def("validate", &JointAngleLimits::validate)
      .def("contains", &JointAngleLimits::contains, py::arg("theta"));

  py::class_<SingleAxisDrive>(m, "SingleAxisDrive",
                              "Validated single-axis drive geometry: hinge axis fixed in M, gear "
                              "ratio (motor angle per joint angle), attitude at joint angle 0.")
      .def(py::init<const Vec3&, double, const Vec3&>(), py::arg("hingeAxis_M"),
           py::arg("gearRatio"), py::arg("sigma_P0M") = Vec3::Zero())
      .def_property_readonly("hingeAxis_M", &SingleAxisDrive::hingeAxis_M, "[-] unit, M")
      .def_property_readonly("hingeAxis_P", &SingleAxisDrive::hingeAxis_P, "[-] unit, P")
      .def_property_readonly("gearRatio", &SingleAxisDrive::gearRatio)
      .def_property_readonly("dcm_P0M", &SingleAxisDrive::dcm_P0M, "[P0M] at joint angle 0")
      .def_property_readonly("motorAxis_P", &SingleAxisDrive::motorAxis_P,
                             "[rad/rad] omega_PM_P per motor rate: the motor torque is this . L")
      .def("rotationAt", &SingleAxisDrive::rotationAt, py::arg("theta"), py::arg("thetaDot") = 0.0,
           py::arg("thetaDDot") = 0.0,
           "RotationState at joint angle theta [rad], rate [rad/s], acceleration [rad/s^2].");

  py::class_<SingleAxisState>(m, "SingleAxisState", "The drive at one instant.")
      .def_readonly("theta", &SingleAxisState::theta, "[rad] joint angle, motor angle / N")
      .def_readonly("thetaDot", &SingleAxisState::thetaDot, "[rad/s]")
      .def_readonly("thetaDDot", &SingleAxisState::thetaDDot, "[rad/s^2]")
      .def_readonly("rotation", &SingleAxisState::rotation)
      .def_readonly("motor", &SingleAxisState::motor, "StepperKinematics of the motor");
  py::class_<SingleAxisStep>(m, "SingleAxisStep",
                             "One motor step and its rotation segment in the step's local time "
                             "[s].")
      .def_readonly("step", &SingleAxisStep::step)
      .def_readonly("segment", &SingleAxisStep::segment);

  m.def(
      "evaluateSingleAxis",
      [](const SingleAxisDrive& d, const StepperMotion& motion, uint64_t t, Limit limit) {
        return evaluateSingleAxis(d, motion, t, limit);
      },
      py::arg("drive"), py::arg("motion"), py::arg("t"), py::arg("limit") = Limit::kRight,
      "The drive at t [ns] (integer) driven by the described motor motion.");
  m.def(
      "evaluateSingleAxisMany",
      [](const SingleAxisDrive& d, const StepperMotion& motion, const NsArray& t, Limit limit) {
        const DescribedMotion dm(motion);
        const py::ssize_t n = t.size();
        py::array_t<double> theta({n, static_cast<py::ssize_t>(3)});
        py::array_t<double> sigma({n, static_cast<py::ssize_t>(3)});
        py::array_t<double> omega({n, static_cast<py::ssize_t>(3)});
        py::array_t<double> omegaPrime({n, static_cast<py::ssize_t>(3)});
        auto th = theta.mutable_unchecked<2>();
        auto s = sigma.mutable_unchecked<2>();
        auto w = omega.mutable_unchecked<2>();
        auto wp = omegaPrime.mutable_unchecked<2>();
        const uint64_t* tp = t.data();
        for (py::ssize_t k = 0; k < n; ++k) {
          const SingleAxisState x = evaluateSingleAxis(d, dm, tp[k], limit);
          th(k, 0) = x.theta;
          th(k, 1) = x.thetaDot;
          th(k, 2) = x.thetaDDot;
          for (int c = 0; c < 3; ++c) {
            s(k, c) = x.rotation.sigma_PM(c);
            w(k, c) = x.rotation.omega_PM_P(c);
            wp(k, c) = x.rotation.omegaPrime_PM_P(c);
          }
        }
        py::dict out;
        out["theta"] = theta;
        out["sigma_PM"] = sigma;
        out["omega_PM_P"] = omega;
        out["omegaPrime_PM_P"] = omegaPrime;
        return out;
      },
      py::arg("drive"), py::arg("motion"), py::arg("t"), py::arg("limit") = Limit::kRight,
      "evaluateSingleAxis at an array of times [ns]: dict of numpy arrays theta (N, 3: theta, "
      "thetaDot, thetaDDot of the joint), sigma_PM, omega_PM_P, omegaPrime_PM_P (N, 3).");
  m.def("singleAxisFromMotorState", &singleAxisFromMotorState, py::arg("drive"), py::arg("theta"),
        py::arg("thetaDot"), py::arg("thetaDDot"),
        "The drive from the motor's sampled theta [rad], thetaDot [rad/s], thetaDDot [rad/s^2].");
  m.def(
      "singleAxisStepsInWindow",
      [](const SingleAxisDrive& d, const StepperMotion& motion, uint64_t t0, uint64_t t1) {
        return singleAxisStepsInWindow(d, motion, t0, t1);
      },
      py::arg("drive"), py::arg("motion"), py::arg("t0"), py::arg("t1"),
      "Every described step meeting [t0, t1] [ns], as SingleAxisSteps in time order.");
  m.def(
      "findJointLimitViolation",
      [](const SingleAxisDrive& d, const StepperMotion& motion, uint64_t t,
         const JointAngleLimits& limits) {
        return findJointLimitViolation(d, DescribedMotion(motion), t, limits);
      },
      py::arg("drive"), py::arg("motion"), py::arg("t"), py::arg("limits"),
      "Message of the first step from t [ns] on that leaves the joint limits, else None.");
}

void bindProfiler(py::module_& m) {
  using Mod = SingleAxisProfiler;
  auto cls = bindModule<Mod>(m, "SingleAxisProfiler",
                             "One stepper motor turning a body about a hinge axis fixed in the "
                             "mount frame through a gear ratio (solar-array drive); see "
                             "docs/single_axis.md.");
  py::enum_<Mod::LimitAction>(cls, "LimitAction")
      .value("kReject", Mod::LimitAction::kReject)
      .value("kFlag", Mod::LimitAction::kFlag);
  py::enum_<Mod::MotorInput>(cls, "MotorInput")
      .value("kProfile", Mod::MotorInput::kProfile)
      .value("kState", Mod::MotorInput::kState);
  py::class_<Mod::Config>(cls, "Config", "Set before Reset; read-only afterwards.")
      .def(py::init<>())
      .def_readwrite("hingeAxis_M", &Mod::Config::hingeAxis_M,
                     "[-] hinge axis, M components (required, nonzero; normalised by Reset)")
      .def_readwrite("gearRatio", &Mod::Config::gearRatio,
                     "[-] motor angle per joint angle (> 0): joint angle = motor angle / "
                     "gearRatio")
      .def_readwrite("sigma_P0M", &Mod::Config::sigma_P0M,
                     "[-] MRP of P relative to M at joint angle 0")
      .def_readwrite("profileHorizon", &Mod::Config::profileHorizon,
                     "[s] window of prescribedRotationProfileOutMsg (>= the task period)")
      .def_readwrite("limits", &Mod::Config::limits, "JointAngleLimits [rad]")
      .def_readwrite("limitAction", &Mod::Config::limitAction, "kReject (raise) or kFlag (count)")
      .def_readwrite("motorInput", &Mod::Config::motorInput,
                     "kProfile (motorProfileInMsg, exact) or kState (motorInMsg alone)");
  py::class_<Mod::State>(cls, "State", "Read-only copy of the module's state.")
      .def_readonly("isReset", &Mod::State::isReset)
      .def_readonly("lastUpdateTime", &Mod::State::lastUpdateTime, "[ns]")
      .def_readonly("hasOutput", &Mod::State::hasOutput)
      .def_readonly("limitViolationCount", &Mod::State::limitViolationCount,
                    "commands (kProfile) or excursions (kState) that left the limits (kFlag)")
      .def_readonly("outsideLimits", &Mod::State::outsideLimits,
                    "kState: the last update was outside the limits")
      .def_readonly("lastLimitViolation", &Mod::State::lastLimitViolation)
      .def_readonly("output", &Mod::State::output, "SingleAxisState written at lastUpdateTime");
  cls.def_readwrite("config", &Mod::config)
      .def_property_readonly("state", &Mod::state, py::return_value_policy::copy)
      .def_property_readonly("drive", &Mod::drive, py::return_value_policy::copy,
                             "SingleAxisDrive validated by the last Reset.");
  bindInMsg(cls, "motorInMsg", &Mod::motorInMsg);
  bindInMsg(cls, "motorProfileInMsg", &Mod::motorProfileInMsg);
  bindOutMsg(cls, "prescribedRotationOutMsg", &Mod::prescribedRotationOutMsg);
  bindOutMsg(cls, "prescribedTranslationOutMsg", &Mod::prescribedTranslationOutMsg);
  bindOutMsg(cls, "hingedRigidBodyOutMsg", &Mod::hingedRigidBodyOutMsg);
  bindOutMsg(cls, "prescribedRotationProfileOutMsg", &Mod::prescribedRotationProfileOutMsg);
}

}  // namespace

void bindSingleAxis(py::module_& m) {
  bindCore(m);
  bindProfiler(m);
}

}  // namespace gimbalkit::python
