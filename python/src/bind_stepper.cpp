// Python bindings of the stepper component: the pure profile core (StepperParams,
// StepperProfile, StepperMotion), the StepperMotor module and the StepController module.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "bind_framework.h"
#include "bindings.h"
#include "modules/step_controller.h"
#include "modules/stepper_motor.h"
#include "profiles/stepper_profile.h"

namespace py = pybind11;

namespace gimbalkit::python {
namespace {

void bindProfileCore(py::module_& m) {
  py::class_<StepperParams>(m, "StepperParams",
                            "Validated step parameters; the step time is whole nanoseconds.")
      .def_static("fromStepTime", &StepperParams::fromStepTime, py::arg("stepAngle"),
                  py::arg("stepTime"), "From the step angle [rad] and step time [s].")
      .def_static("fromMaxAcceleration", &StepperParams::fromMaxAcceleration, py::arg("stepAngle"),
                  py::arg("thetaDDotMax"),
                  "From the step angle [rad] and maximum acceleration [rad/s^2] (Eq. 2).")
      .def_static("roundNanos", &StepperParams::roundNanos, py::arg("name"), py::arg("t_s"),
                  "[s] -> [ns], rounded once from the exact product (ties to even).")
      .def_property_readonly("stepAngle", &StepperParams::stepAngle, "[rad]")
      .def_property_readonly("stepNanos", &StepperParams::stepNanos, "[ns]")
      .def_property_readonly("stepTime", &StepperParams::stepTime, "[s]")
      .def_property_readonly("thetaDDotMax", &StepperParams::thetaDDotMax,
                             "[rad/s^2] 4 stepAngle / stepTime^2 with the rounded step time")
      .def("__repr__", [](const StepperParams& p) {
        return "StepperParams(stepAngle=" + std::to_string(p.stepAngle()) +
               ", stepNanos=" + std::to_string(p.stepNanos()) + ")";
      });

  py::class_<StepperKinematics>(m, "StepperKinematics", "Motor kinematics at one instant.")
      .def(py::init<>())
      .def_readonly("theta", &StepperKinematics::theta, "[rad]")
      .def_readonly("thetaDot", &StepperKinematics::thetaDot, "[rad/s]")
      .def_readonly("thetaDDot", &StepperKinematics::thetaDDot, "[rad/s^2]")
      .def_readonly("stepPosition", &StepperKinematics::stepPosition, "[steps]")
      .def_readonly("moving", &StepperKinematics::moving);
  py::class_<StepperState, StepperKinematics>(m, "StepperState",
                                              "Kinematics plus the command being executed.")
      .def(py::init<>())
      .def_readonly("stepsCommanded", &StepperState::stepsCommanded, "[steps]")
      .def_readonly("stepCount", &StepperState::stepCount, "[steps]");

  py::class_<StepDescription>(m, "StepDescription", "One step: [t0, tf], switch at ts.")
      .def(py::init<>())
      .def_readonly("t0", &StepDescription::t0, "[ns] start")
      .def_readonly("tf", &StepDescription::tf, "[ns] end")
      .def_readonly("ts", &StepDescription::ts, "[ns] switch time (may be a half-integer)")
      .def_readonly("theta0", &StepDescription::theta0, "[rad] angle at t0")
      .def_readonly("thetaRef", &StepDescription::thetaRef, "[rad] angle at tf")
      .def_readonly("direction", &StepDescription::direction, "+1, -1, or 0 before any step")
      .def_readonly("inProgress", &StepDescription::inProgress);

  py::class_<StepperMotion>(m, "StepperMotion",
                            "The motion from stepStartTime on (StepperMotorProfileMsgPayload).")
      .def(py::init<>())
      .def(py::init([](int64_t stepPosition, bool moving, uint64_t stepStartTime,
                       uint64_t stepDuration, double thetaStepStart, double stepAngle,
                       int64_t stepsRemaining, int64_t stepsPending, uint64_t stepsPendingStart) {
             return StepperMotion{stepPosition,   moving,         stepStartTime,
                                  stepDuration,   thetaStepStart, stepAngle,
                                  stepsRemaining, stepsPending,   stepsPendingStart};
           }),
           py::kw_only(), py::arg("stepPosition") = 0, py::arg("moving") = false,
           py::arg("stepStartTime") = 0, py::arg("stepDuration") = 0,
           py::arg("thetaStepStart") = 0.0, py::arg("stepAngle") = 0.0,
           py::arg("stepsRemaining") = 0, py::arg("stepsPending") = 0,
           py::arg("stepsPendingStart") = 0)
      .def_readwrite("stepPosition", &StepperMotion::stepPosition, "[steps]")
      .def_readwrite("moving", &StepperMotion::moving)
      .def_readwrite("stepStartTime", &StepperMotion::stepStartTime, "[ns]")
      .def_readwrite("stepDuration", &StepperMotion::stepDuration, "[ns]")
      .def_readwrite("thetaStepStart", &StepperMotion::thetaStepStart, "[rad]")
      .def_readwrite("stepAngle", &StepperMotion::stepAngle, "[rad] signed")
      .def_readwrite("stepsRemaining", &StepperMotion::stepsRemaining, "[steps]")
      .def_readwrite("stepsPending", &StepperMotion::stepsPending, "[steps] signed")
      .def_readwrite("stepsPendingStart", &StepperMotion::stepsPendingStart,
                     "[ns] earliest start of the pending steps (0: right after the others)");

  py::class_<StopPoint>(m, "StopPoint", "Where a motor comes to rest after a zero-step command.")
      .def_readonly("time", &StopPoint::time, "[ns]")
      .def_readonly("theta", &StopPoint::theta, "[rad]")
      .def_readonly("stepPosition", &StopPoint::stepPosition, "[steps]");

  m.def("motionEndTime", &motionEndTime, py::arg("motion"), "[ns] end of the described motion.");
  py::class_<MotionStep>(m, "MotionStep", "Step k of a described motion, in integer ns.")
      .def_readonly("index", &MotionStep::index)
      .def_readonly("t0", &MotionStep::t0, "[ns] start")
      .def_readonly("duration", &MotionStep::duration, "[ns]")
      .def_readonly("thetaStart", &MotionStep::thetaStart, "[rad]")
      .def_readonly("thetaEnd", &MotionStep::thetaEnd, "[rad]")
      .def("tf", &MotionStep::tf, "[ns] end");
  py::class_<MotionPhase>(m, "MotionPhase", "Where a described motor is at an instant.")
      .def_readonly("moving", &MotionPhase::moving)
      .def_readonly("step", &MotionPhase::step)
      .def_readonly("tau", &MotionPhase::tau, "[ns] since the step's start")
      .def_readonly("theta", &MotionPhase::theta, "[rad] rest angle or the step's start angle");
  py::class_<StepRange>(m, "StepRange", "Described steps first..last (none when first > last).")
      .def_readonly("first", &StepRange::first)
      .def_readonly("last", &StepRange::last)
      .def("count", &StepRange::count);
  m.def("describedSteps", &describedSteps, py::arg("motion"));
  m.def("describedStep", &describedStep, py::arg("motion"), py::arg("k"));
  m.def("motionPhaseAt", py::overload_cast<const StepperMotion&, uint64_t, Limit>(&motionPhaseAt),
        py::arg("motion"), py::arg("t"), py::arg("limit") = Limit::kRight,
        "Phase of the described motor at t [ns].");
  m.def("stepsMeeting", &stepsMeeting, py::arg("motion"), py::arg("t0"), py::arg("t1"),
        "Described steps whose interval meets [t0, t1] [ns].");
  m.def("evaluateMotion", &evaluateMotion, py::arg("motion"), py::arg("t"),
        py::arg("limit") = Limit::kRight, "Kinematics of the described motion at t [ns].");
  m.def("stopIfCommandedAt", &stopIfCommandedAt, py::arg("motion"), py::arg("t"),
        "Rest point if a zero-step command arrives at t [ns].");
  m.def("toProfilePayload", &toProfilePayload, py::arg("motion"));
  m.def("motionFromPayload", &motionFromPayload, py::arg("payload"));

  py::class_<StepperProfile::Run>(m, "StepperRun", "One command as executed.")
      .def_readonly("start", &StepperProfile::Run::start, "[ns] start of its first step")
      .def_readonly("commanded", &StepperProfile::Run::commanded, "[steps] as commanded")
      .def_readonly("steps", &StepperProfile::Run::steps, "[steps] executed")
      .def_readonly("positionStart", &StepperProfile::Run::positionStart, "[steps]");

  py::class_<StepperProfile>(m, "StepperProfile", "Analytic history of one stepper motor.")
      .def(py::init<const StepperParams&, double, uint64_t>(), py::arg("params"),
           py::arg("thetaInit"), py::arg("startTime") = 0)
      .def("command", &StepperProfile::command, py::arg("steps"), py::arg("t"),
           "A command of `steps` signed steps arriving at t [ns].")
      .def("schedule", &StepperProfile::schedule, py::arg("steps"), py::arg("now"), py::arg("at"),
           "A command of `steps` signed steps known at `now` [ns] that arrives at `at` >= now "
           "(time-tagged when later); a command still waiting then is withdrawn.")
      .def("waitingAt", &StepperProfile::waitingAt, py::arg("t"),
           "Whether the latest command is still waiting at t [ns] (it arrives later).")
      .def("evaluate", &StepperProfile::evaluate, py::arg("t"), py::arg("limit") = Limit::kRight)
      .def(
          "evaluateMany",
          [](const StepperProfile& p,
             py::array_t<uint64_t, py::array::c_style | py::array::forcecast> t, Limit limit) {
            const auto n = t.size();
            py::array_t<double> theta(n), thetaDot(n), thetaDDot(n);
            py::array_t<int64_t> position(n);
            const uint64_t* tp = t.data();
            double* a = theta.mutable_data();
            double* b = thetaDot.mutable_data();
            double* c = thetaDDot.mutable_data();
            int64_t* d = position.mutable_data();
            for (py::ssize_t i = 0; i < n; ++i) {
              const StepperState s = p.evaluate(tp[i], limit);
              a[i] = s.theta;
              b[i] = s.thetaDot;
              c[i] = s.thetaDDot;
              d[i] = s.stepPosition;
            }
            py::dict out;
            out["theta"] = theta;
            out["thetaDot"] = thetaDot;
            out["thetaDDot"] = thetaDDot;
            out["stepPosition"] = position;
            return out;
          },
          py::arg("t"), py::arg("limit") = Limit::kRight,
          "Evaluate at an array of times [ns]: dict of numpy arrays theta, thetaDot, thetaDDot, "
          "stepPosition.")
      .def("step", &StepperProfile::step, py::arg("t"))
      .def("stepsRemaining", &StepperProfile::stepsRemaining, py::arg("t"))
      .def("describe", &StepperProfile::describe, py::arg("t"))
      .def("motionEndTime", &StepperProfile::motionEndTime)
      .def("discardBefore", &StepperProfile::discardBefore, py::arg("t"))
      .def_property_readonly("params", &StepperProfile::params)
      .def_property_readonly("thetaInit", &StepperProfile::thetaInit)
      .def_property_readonly("startTime", &StepperProfile::startTime)
      .def_property_readonly("runs", &StepperProfile::runs);
}

void bindStepperMotor(py::module_& m) {
  using Mod = StepperMotor;
  auto cls = bindModule<Mod>(m, "StepperMotor",
                             "Stepper motor driven by step commands (see docs/stepper.md).");
  py::class_<Mod::Config>(cls, "Config", "Set before Reset; read-only afterwards.")
      .def(py::init<>())
      .def_readwrite("thetaInit", &Mod::Config::thetaInit, "[rad] initial angle")
      .def_readwrite("stepAngle", &Mod::Config::stepAngle, "[rad] step angle > 0")
      .def_readwrite("stepTime", &Mod::Config::stepTime,
                     "[s] step time (set this or thetaDDotMax, the other 0)")
      .def_readwrite("thetaDDotMax", &Mod::Config::thetaDDotMax,
                     "[rad/s^2] maximum acceleration (Eq. 2 gives the step time)");
  py::class_<Mod::State>(cls, "State", "Read-only copy of the module's state.")
      .def_readonly("commandSeen", &Mod::State::commandSeen)
      .def_readonly("lastCommandTimeWritten", &Mod::State::lastCommandTimeWritten, "[ns]")
      .def_readonly("lastUpdateTime", &Mod::State::lastUpdateTime, "[ns]")
      .def_readonly("output", &Mod::State::output);
  cls.def_readwrite("config", &Mod::config)
      .def_property_readonly("state", &Mod::state, py::return_value_policy::copy)
      .def_property_readonly("params", &Mod::params, py::return_value_policy::copy,
                             "Parameters validated by the last Reset.")
      .def_property_readonly("profile", &Mod::profile, py::return_value_policy::reference_internal,
                             "The motion history (valid while the module lives).");
  bindInMsg(cls, "motorStepCommandInMsg", &Mod::motorStepCommandInMsg);
  bindOutMsg(cls, "stepperMotorOutMsg", &Mod::stepperMotorOutMsg);
  bindOutMsg(cls, "stepperMotorProfileOutMsg", &Mod::stepperMotorProfileOutMsg);
}

void bindStepController(py::module_& m) {
  using MSCs = MotorStepCountsMsgPayload;
  if (!detail::structInfo<MSCs>()) {  // unless the framework bindings already have it
    bindPayload<MSCs>(m, "MotorStepCounts", "Step-count request for the step controller.")
        .field("motor1Steps", &MSCs::motor1Steps, "[steps] signed steps for motor 1")
        .field("motor2Steps", &MSCs::motor2Steps, "[steps] signed steps for motor 2");
  }

  using Mod = StepController;
  auto cls = bindModule<Mod>(m, "StepController",
                             "Sequential or simultaneous actuation of two stepper motors (see "
                             "docs/stepper.md).");
  py::enum_<Mod::MotorOrder>(cls, "MotorOrder")
      .value("kSequential", Mod::MotorOrder::kSequential)
      .value("kSimultaneous", Mod::MotorOrder::kSimultaneous);
  py::class_<Mod::Config>(cls, "Config", "Set before Reset; read-only afterwards.")
      .def(py::init<>())
      .def_readwrite("motor1Steps", &Mod::Config::motor1Steps,
                     "[steps] request when no request message is connected")
      .def_readwrite("motor2Steps", &Mod::Config::motor2Steps, "[steps]")
      .def_readwrite("firstMotor", &Mod::Config::firstMotor,
                     "motor that moves first: 1 or 2 (kSequential)")
      .def_readwrite("order", &Mod::Config::order,
                     "kSequential (firstMotor, then the other) or kSimultaneous (both at once)")
      .def_property(
          "table",
          [](const Mod::Config& c) { return std::const_pointer_cast<LookupTable>(c.table); },
          [](Mod::Config& c, const std::shared_ptr<LookupTable>& t) { c.table = t; },
          "LookupTable of the tip/tilt mode and the plan check (shared, not copied; None to "
          "clear)")
      .def_readwrite("stepAngle", &Mod::Config::stepAngle,
                     "[rad] step angle of the tip/tilt mode and the plan check")
      .def_readwrite("limits", &Mod::Config::limits,
                     "TipTiltLimits [rad] each request's whole plan is checked against before it "
                     "starts (default: none; needs table and stepAngle)");
  py::enum_<Mod::Phase>(cls, "Phase")
      .value("kIdle", Mod::Phase::kIdle)
      .value("kStopping", Mod::Phase::kStopping)
      .value("kFirst", Mod::Phase::kFirst)
      .value("kSecond", Mod::Phase::kSecond)
      .value("kBoth", Mod::Phase::kBoth);
  py::class_<Mod::State>(cls, "State", "Read-only copy of the module's state.")
      .def_readonly("phase", &Mod::State::phase)
      .def_readonly("steps", &Mod::State::steps, "[steps] counts of the request, motors 1 and 2")
      .def_readonly("waitUntil", &Mod::State::waitUntil, "[ns]")
      .def_readonly("awaitedMotor", &Mod::State::awaitedMotor)
      .def_readonly("hasSolution", &Mod::State::hasSolution)
      .def_readonly("solution", &Mod::State::solution,
                    "StepCountSolution of the last tip/tilt solve (counts, residual)")
      .def_readonly("commandsWritten", &Mod::State::commandsWritten);
  cls.def_readwrite("config", &Mod::config)
      .def_property_readonly("state", &Mod::state, py::return_value_policy::copy);
  bindInMsg(cls, "stepCountsInMsg", &Mod::stepCountsInMsg);
  bindInMsg(cls, "tipTiltRefInMsg", &Mod::tipTiltRefInMsg);
  bindInMsg(cls, "motor1ProfileInMsg", &Mod::motor1ProfileInMsg);
  bindInMsg(cls, "motor2ProfileInMsg", &Mod::motor2ProfileInMsg);
  bindOutMsg(cls, "motor1StepCommandOutMsg", &Mod::motor1StepCommandOutMsg);
  bindOutMsg(cls, "motor2StepCommandOutMsg", &Mod::motor2StepCommandOutMsg);
}

}  // namespace

void bindStepper(py::module_& m) {
  bindProfileCore(m);
  bindStepperMotor(m);
  bindStepController(m);
}

}  // namespace gimbalkit::python
