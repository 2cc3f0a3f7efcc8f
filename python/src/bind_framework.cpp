// Python bindings of the framework component: SysModel (with a trampoline for Python modules),
// message headers, every payload of messages.h with its Msg / MsgReader / MsgRecorder classes.
#include "bind_framework.h"

#include <pybind11/stl.h>

#include <chrono>

#include "bindings.h"
#include "framework/messages.h"
#include "framework/scheduler.h"
#include "framework/sim_time.h"

namespace gimbalkit::python {
namespace {

//! Lets Python subclasses of SysModel override Reset and UpdateState.
class PySysModel : public SysModel {
 public:
  using SysModel::SysModel;
  void Reset(uint64_t CurrentSimNanos) override {
    PYBIND11_OVERRIDE(void, SysModel, Reset, CurrentSimNanos);
  }
  void UpdateState(uint64_t CurrentSimNanos) override {
    PYBIND11_OVERRIDE_PURE(void, SysModel, UpdateState, CurrentSimNanos);
  }
};

void bindSysModel(py::module_& m) {
  py::class_<SysModel, PySysModel>(m, "SysModel",
                                   "Base of every module; subclass it in Python to prototype a "
                                   "module (override Reset and UpdateState, call "
                                   "super().__init__()).",
                                   py::custom_type_setup(detail::collectKeptAlive))
      .def(py::init<>())
      .def("Reset", &SysModel::Reset, py::arg("CurrentSimNanos"))
      .def("UpdateState", &SysModel::UpdateState, py::arg("CurrentSimNanos"))
      .def_readwrite("ModelTag", &SysModel::ModelTag)
      .def_readonly("moduleID", &SysModel::moduleID)
      .def("displayName", &SysModel::displayName);

  py::class_<MsgHeader>(m, "MsgHeader", "Header of a message (read-only copy).")
      .def_readonly("isLinked", &MsgHeader::isLinked)
      .def_readonly("isWritten", &MsgHeader::isWritten)
      .def_readonly("timeWritten", &MsgHeader::timeWritten)
      .def_readonly("moduleID", &MsgHeader::moduleID)
      .def_readonly("writeCount", &MsgHeader::writeCount)
      .def("__repr__", [](const MsgHeader& h) {
        return "MsgHeader(isLinked=" + std::string(h.isLinked ? "True" : "False") +
               ", isWritten=" + (h.isWritten ? "True" : "False") +
               ", timeWritten=" + std::to_string(h.timeWritten) +
               ", moduleID=" + std::to_string(h.moduleID) + ")";
      });
}

void bindPayloads(py::module_& m) {
  // ---- Basilisk payloads
  using MSC = MotorStepCommandMsgPayload;
  bindPayload<MSC>(m, "MotorStepCommand", "Stepper motor step command (Basilisk).")
      .field("stepsCommanded", &MSC::stepsCommanded, "[steps] signed number of steps to take");

  using SM = StepperMotorMsgPayload;
  bindPayload<SM>(m, "StepperMotor", "Stepper motor state (Basilisk).")
      .field("theta", &SM::theta, "[rad] motor angle")
      .field("thetaDot", &SM::thetaDot, "[rad/s] motor angle rate")
      .field("thetaDDot", &SM::thetaDDot, "[rad/s^2] motor angular acceleration")
      .field("stepsCommanded", &SM::stepsCommanded, "[steps] steps of the command in progress")
      .field("stepCount", &SM::stepCount, "[steps] steps of that command completed so far");

  using PR = PrescribedRotationMsgPayload;
  bindPayload<PR>(m, "PrescribedRotation", "Prescribed rotational states (Basilisk).")
      .field("omega_PM_P", &PR::omega_PM_P, "[rad/s] angular velocity of P relative to M, P")
      .field("omegaPrime_PM_P", &PR::omegaPrime_PM_P, "[rad/s^2] P-frame derivative of omega_PM_P")
      .field("sigma_PM", &PR::sigma_PM, "[-] MRP of P relative to M");

  using PT = PrescribedTranslationMsgPayload;
  bindPayload<PT>(m, "PrescribedTranslation", "Prescribed translational states (Basilisk).")
      .field("r_PM_M", &PT::r_PM_M, "[m] position of P's origin relative to M's, M components")
      .field("rPrime_PM_M", &PT::rPrime_PM_M, "[m/s] M-frame derivative of r_PM_M")
      .field("rPrimePrime_PM_M", &PT::rPrimePrime_PM_M,
             "[m/s^2] M-frame derivative of rPrime_PM_M");

  using HRB = HingedRigidBodyMsgPayload;
  bindPayload<HRB>(m, "HingedRigidBody", "Hinge angle and rate (Basilisk).")
      .field("theta", &HRB::theta, "[rad] hinge angle")
      .field("thetaDot", &HRB::thetaDot, "[rad/s] hinge angle rate");

  using SC = SCStatesMsgPayload;
  bindPayload<SC>(m, "SCStates", "Spacecraft hub states (Basilisk).")
      .field("r_BN_N", &SC::r_BN_N, "[m] position of B, inertial components")
      .field("v_BN_N", &SC::v_BN_N, "[m/s] velocity of B, inertial components")
      .field("r_CN_N", &SC::r_CN_N, "[m] position of the system centre of mass")
      .field("v_CN_N", &SC::v_CN_N, "[m/s] velocity of the system centre of mass")
      .field("sigma_BN", &SC::sigma_BN, "[-] MRP of B relative to N")
      .field("omega_BN_B", &SC::omega_BN_B, "[rad/s] angular velocity of B, B components")
      .field("omegaDot_BN_B", &SC::omegaDot_BN_B, "[rad/s^2] angular acceleration of B")
      .field("TotalAccumDVBdy", &SC::TotalAccumDVBdy, "[m/s] accumulated DV of the CM, B")
      .field("TotalAccumDV_BN_B", &SC::TotalAccumDV_BN_B, "[m/s] accumulated DV of B, B")
      .field("TotalAccumDV_CN_N", &SC::TotalAccumDV_CN_N, "[m/s] accumulated DV of the CM, N")
      .field("nonConservativeAccelpntB_B", &SC::nonConservativeAccelpntB_B,
             "[m/s^2] non-conservative acceleration of B")
      .field("MRPSwitchCount", &SC::MRPSwitchCount, "[-] number of MRP shadow-set switches");

  // ---- gimbalkit payloads
  using SMP = StepperMotorProfileMsgPayload;
  bindPayload<SMP>(m, "StepperMotorProfile", "Analytic description of a stepper motor's motion.")
      .field("stepPosition", &SMP::stepPosition, "[steps] cumulative signed steps since Reset")
      .field("moving", &SMP::moving, "[-] 1 while a step is in progress at the write time")
      .field("stepStartTime", &SMP::stepStartTime, "[ns] start of the step in progress")
      .field("stepDuration", &SMP::stepDuration, "[ns] duration of every step")
      .field("thetaStepStart", &SMP::thetaStepStart, "[rad] angle at stepStartTime")
      .field("stepAngle", &SMP::stepAngle, "[rad] signed angle of each step")
      .field("stepsRemaining", &SMP::stepsRemaining, "[steps] steps from stepStartTime on")
      .field("stepsPending", &SMP::stepsPending,
             "[steps] signed steps of a command starting when those end")
      .field("stepsPendingStart", &SMP::stepsPendingStart,
             "[ns] earliest start of the pending steps (0: right after those)");

  using GA = GimbalAnglesMsgPayload;
  bindPayload<GA>(m, "GimbalAngles", "Two-axis gimbal angles and rates.")
      .field("tip", &GA::tip, "[rad] first (tip) angle")
      .field("tilt", &GA::tilt, "[rad] second (tilt) angle")
      .field("tipDot", &GA::tipDot, "[rad/s] tip rate")
      .field("tiltDot", &GA::tiltDot, "[rad/s] tilt rate");

  using GTR = GimbalTipTiltRefMsgPayload;
  bindPayload<GTR>(m, "GimbalTipTiltRef", "Tip/tilt reference command.")
      .field("tipRef", &GTR::tipRef, "[rad] reference tip angle")
      .field("tiltRef", &GTR::tiltRef, "[rad] reference tilt angle");

  m.attr("kMaxProfileSegments") = kMaxProfileSegments;
  m.attr("kMaxThrusters") = kMaxThrusters;
  using PRS = PrescribedRotationSegmentPayload;
  bindStruct<PRS>(m, "PrescribedRotationSegmentPayload", "One rest-to-rest bang-bang rotation.")
      .field("t0", &PRS::t0, "[ns] segment start")
      .field("tf", &PRS::tf, "[ns] segment end")
      .field("sigma_P0M", &PRS::sigma_P0M, "[-] MRP of the attitude at t0 relative to M")
      .field("axis_P", &PRS::axis_P, "[-] unit rotation axis")
      .field("phiRef", &PRS::phiRef, "[rad] principal angle covered over the segment")
      .field("joint", &PRS::joint, "[-] joint (motor) driving the segment: 1 or 2; 0 none")
      .field("jointAngle", &PRS::jointAngle, "[rad] joint angle covered (nonzero for a joint)");

  using PRP = PrescribedRotationProfileMsgPayload;
  bindPayload<PRP>(m, "PrescribedRotationProfile",
                   "Analytic prescribed rotation over [validFrom, validUntil].")
      .field("validFrom", &PRP::validFrom, "[ns] start of the window")
      .field("validUntil", &PRP::validUntil, "[ns] end of the window")
      .field("sigma_PM_start", &PRP::sigma_PM_start, "[-] attitude at validFrom at rest")
      .field("numSegments", &PRP::numSegments, "[-] number of valid entries in segments")
      .field("segments", &PRP::segments, "the segments");

  using GMP = GimbalMotionProfileMsgPayload;
  bindPayload<GMP>(m, "GimbalMotionProfile",
                   "Both motors' descriptions and the gimbal's kinematic model over [validFrom, "
                   "validUntil] (the table is shared with the consumer).")
      .field("validFrom", &GMP::validFrom, "[ns] start of the window")
      .field("validUntil", &GMP::validUntil, "[ns] end of the window")
      .field("kinematics", &GMP::kinematics, "[-] 0 step geodesic, 1 table")
      .field("clampToTable", &GMP::clampToTable, "[-] 1: angles beyond the table hold its edge")
      .field("tableFingerprint", &GMP::tableFingerprint, "[-] fingerprint of the table used")
      .field("motor1", &GMP::motor1, "motor 1's StepperMotorProfileMsgPayload")
      .field("motor2", &GMP::motor2, "motor 2's StepperMotorProfileMsgPayload");

  using HD = HubDynamicsMsgPayload;
  bindPayload<HD>(m, "HubDynamics", "Hub + prescribed-body dynamics outputs.")
      .field("P_N", &HD::P_N, "[kg m/s] total linear momentum, N components")
      .field("H_N", &HD::H_N, "[kg m^2/s] total angular momentum about N's origin, N")
      .field("H_C_N", &HD::H_C_N, "[kg m^2/s] total angular momentum about the system CM, N")
      .field("rotKineticEnergy", &HD::rotKineticEnergy, "[J] rotational kinetic energy")
      .field("orbKineticEnergy", &HD::orbKineticEnergy, "[J] orbital kinetic energy")
      .field("potentialEnergy", &HD::potentialEnergy, "[J] gravitational potential energy")
      .field("actuatorWork", &HD::actuatorWork, "[J] work of every joint's actuators since Reset")
      .field("thrustWork", &HD::thrustWork, "[J] work of every thruster since Reset")
      .field("externalWork", &HD::externalWork, "[J] work of extForceTorqueInMsg since Reset")
      .field("energyBalanceResidual", &HD::energyBalanceResidual,
             "[J] energy change minus the work done since Reset")
      .field("relativeLoadWork", &HD::relativeLoadWork,
             "[J] work of the loads on the motion relative to the CM since Reset")
      .field("relativeEnergyBalanceResidual", &HD::relativeEnergyBalanceResidual,
             "[J] kinetic energy change relative to the CM minus its work since Reset");

  using PBS = PrescribedBodyStateMsgPayload;
  bindPayload<PBS>(m, "PrescribedBodyState",
                   "One prescribed body: attitude, rates and the joint reaction on its subtree.")
      .field("sigma_PN", &PBS::sigma_PN, "[-] MRP of P relative to N")
      .field("omega_PN_P", &PBS::omega_PN_P, "[rad/s] angular velocity of P, P components")
      .field("sigma_PM", &PBS::sigma_PM, "[-] MRP of P relative to M")
      .field("omega_PM_P", &PBS::omega_PM_P, "[rad/s] omega of P relative to M, P components")
      .field("omegaPrime_PM_P", &PBS::omegaPrime_PM_P, "[rad/s^2] P-frame derivative")
      .field("jointForce_M", &PBS::jointForce_M, "[N] joint force on the subtree, M components")
      .field("jointTorque_M", &PBS::jointTorque_M, "[N m] joint torque about M, M components")
      .field("jointTorquePntP_P", &PBS::jointTorquePntP_P, "[N m] the same about P, P components")
      .field("mountForce_B", &PBS::mountForce_B, "[N] the subtree's force on its parent, B")
      .field("mountTorque_B", &PBS::mountTorque_B,
             "[N m] the subtree's torque on its parent about B, B components")
      .field("actuatorTorque", &PBS::actuatorTorque, "[N m] jointAxis1_P . torque about P")
      .field("actuatorTorque2", &PBS::actuatorTorque2, "[N m] jointAxis2_P . torque about P")
      .field("actuatorPower", &PBS::actuatorPower, "[W] torque . omega_PM + force . rPrime_PM")
      .field("jointTorquePower", &PBS::jointTorquePower,
             "[W] actuatorTorque jointRate1 + actuatorTorque2 jointRate2")
      .field("jointPower", &PBS::jointPower, "[W] jointTorquePntP_P . omega_PM_P")
      .field("actuatorWork", &PBS::actuatorWork, "[J] integral of actuatorPower since Reset");

  using THR = THRArrayCmdForceMsgPayload;
  bindPayload<THR>(m, "THRArrayCmdForce", "Thruster force commands (Basilisk).")
      .field("thrForce", &THR::thrForce, "[N] force of each thruster");

  using EFT = ExtForceTorqueMsgPayload;
  bindPayload<EFT>(m, "ExtForceTorque", "External force and torque on the hub.")
      .field("forceRequestInertial", &EFT::forceRequestInertial, "[N] force, N components")
      .field("forceRequestBody", &EFT::forceRequestBody, "[N] force, B components")
      .field("torqueRequestBody", &EFT::torqueRequestBody, "[N m] torque about B, B components");
}

//! A Python integer number of nanoseconds in [0, 2^64 - 1]; floats raise TypeError.
uint64_t toNanos(py::handle value, const char* name) {
  if (PyFloat_Check(value.ptr())) {
    throw py::type_error(std::string(name) + " = " + std::string(py::repr(value)) +
                         ": expected integer nanoseconds (convert seconds with macros.sec2nano)");
  }
  PyObject* index = PyNumber_Index(value.ptr());
  if (index == nullptr) {
    PyErr_Clear();
    throw py::type_error(std::string(name) + " = " + std::string(py::repr(value)) +
                         ": expected integer nanoseconds");
  }
  py::int_ i = py::reinterpret_steal<py::int_>(index);
  if (i < py::int_(0)) {
    throw std::invalid_argument(std::string(name) + " = " + std::string(py::str(i)) +
                                " ns: must be >= 0");
  }
  const unsigned long long out = PyLong_AsUnsignedLongLong(i.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    throw std::invalid_argument(std::string(name) + " = " + std::string(py::str(i)) +
                                " ns: must be <= 2^64 - 1");
  }
  return static_cast<uint64_t>(out);
}

void bindTime(py::module_& m) {
  m.def("sec2nano", &sec2nano, py::arg("seconds"),
        "[s] -> [ns], exactly rounded (ties to even); negative, NaN, inf or too large raise.");
  m.def("nano2sec", &nano2sec, py::arg("nanos"), "[ns] -> [s], correctly rounded.");
  m.def(
      "min2nano", [](double v) { return unitsToNanos(v, kNanosPerMin, "minutes"); },
      py::arg("minutes"), "[min] -> [ns], exactly rounded.");
  m.def(
      "hour2nano", [](double v) { return unitsToNanos(v, kNanosPerHour, "hours"); },
      py::arg("hours"), "[h] -> [ns], exactly rounded.");
  m.def(
      "day2nano", [](double v) { return unitsToNanos(v, kNanosPerDay, "days"); }, py::arg("days"),
      "[day] -> [ns], exactly rounded.");
  m.def("nano2min", [](uint64_t n) { return nanosToUnits(n, kNanosPerMin); }, py::arg("nanos"));
  m.def("nano2hour", [](uint64_t n) { return nanosToUnits(n, kNanosPerHour); }, py::arg("nanos"));
  m.def("nano2day", [](uint64_t n) { return nanosToUnits(n, kNanosPerDay); }, py::arg("nanos"));
}

// ---- ExecuteSimulation from Python: the size check and the interrupt ---------------------------

//! Refuses a run above the limits of gimbalkit.checks (the CLI's) unless forced: the ticks each
//! task has left until the stop time and the memory each recorder would hold then.
void checkRunSize(const Simulation& sim) {
  const uint64_t stop = sim.stopNanos();
  py::list tasks{}, recorders{};
  for (const auto& p : sim.processes()) {
    for (const SysModelTask* t : p->tasks()) {
      const uint64_t ticks = t->ticksUntil(stop);
      tasks.append(py::make_tuple(t->name(), ticks));
      for (const SysModel* model : t->models()) {
        const auto* rec = dynamic_cast<const RecorderBase*>(model);
        if (rec == nullptr) continue;
        const uint64_t samples = rec->size() + rec->samplesAtMost(ticks, stop);
        recorders.append(py::make_tuple(rec->displayName(), samples,
                                        py::int_(samples) * py::int_(rec->sampleBytes())));
      }
    }
  }
  py::module_::import("gimbalkit.checks").attr("check_simulation_size")(stop, tasks, recorders);
}

//! The poll of a run started from Python: about every kSignalPollPeriod, with the GIL, Python's
//! signal handlers run; one that raises (SIGINT: KeyboardInterrupt) stops the run and leaves its
//! exception set for the caller.
class SignalPoll {
 public:
  static constexpr std::chrono::milliseconds kSignalPollPeriod{50};
  bool operator()() {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < kSignalPollPeriod) return false;
    last_ = now;
    py::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;
  }

 private:
  std::chrono::steady_clock::time_point last_{std::chrono::steady_clock::now()};
};

void executeFromPython(Simulation& sim, bool force) {
  if (!force && sim.isInitialized()) checkRunSize(sim);
  SignalPoll poll{};
  {
    py::gil_scoped_release release;
    sim.ExecuteSimulation([&poll] { return poll(); });
  }
  if (!sim.interrupted()) return;
  py::error_already_set error{};  // the handler's exception (KeyboardInterrupt)
  error.value().attr("add_note")(
      "ExecuteSimulation stopped at t = " + std::to_string(sim.currentNanos()) + " ns of " +
      std::to_string(sim.stopNanos()) + " ns (sim.interrupted is True; ExecuteSimulation goes on)");
  throw error;
}

void bindScheduler(py::module_& m) {
  py::class_<SysModelTask>(m, "SysModelTask", "A task: models run at firstStart + k * period.")
      .def_property_readonly("TaskName", &SysModelTask::name)
      .def_property_readonly("TaskPeriod", &SysModelTask::periodNanos, "[ns] period")
      .def_property_readonly("FirstTaskTime", &SysModelTask::firstStartNanos,
                             "[ns] time of the first tick")
      .def_property_readonly("NextStartTime", &SysModelTask::nextTickNanos,
                             "[ns] time of the next tick to run")
      .def_property_readonly("ticksRun", &SysModelTask::ticksRun,
                             "ticks run since InitializeSimulation")
      .def("__repr__", [](const SysModelTask& t) {
        return "<SysModelTask '" + t.name() + "' period " + std::to_string(t.periodNanos()) +
               " ns, first " + std::to_string(t.firstStartNanos()) + " ns>";
      });

  py::class_<SysProcess>(m, "SysProcess", "A process: a prioritised group of tasks.")
      .def_property_readonly("processName", &SysProcess::name)
      .def_property_readonly("processPriority", &SysProcess::priority)
      .def("addTask", &SysProcess::addTask, py::arg("newTask"), py::arg("taskPriority") = -1,
           "Add a task of this simulation (higher taskPriority runs first at equal times).")
      .def("__repr__", [](const SysProcess& p) {
        return "<SysProcess '" + p.name() + "' priority " + std::to_string(p.priority()) + ">";
      });

  py::class_<ExecutionEntry>(m, "ExecutionEntry", "One model in the execution order.")
      .def_readonly("processName", &ExecutionEntry::processName)
      .def_readonly("processPriority", &ExecutionEntry::processPriority)
      .def_readonly("taskName", &ExecutionEntry::taskName)
      .def_readonly("taskPriority", &ExecutionEntry::taskPriority)
      .def_readonly("modelName", &ExecutionEntry::modelName)
      .def_readonly("modelPriority", &ExecutionEntry::modelPriority)
      .def("__repr__", [](const ExecutionEntry& e) {
        return "ExecutionEntry(" + e.processName + "[" + std::to_string(e.processPriority) +
               "] / " + e.taskName + "[" + std::to_string(e.taskPriority) + "] / " + e.modelName +
               "[" + std::to_string(e.modelPriority) + "])";
      });

  py::class_<Simulation>(m, "SimBaseClass",
                         "The simulation (Basilisk's SimBaseClass); the run loop is C++.")
      .def(py::init<>())
      .def("CreateNewProcess", &Simulation::CreateNewProcess, py::arg("procName"),
           py::arg("priority") = -1, py::return_value_policy::reference_internal,
           "New process; at equal times higher-priority processes run first.")
      .def(
          "CreateNewTask",
          [](Simulation& sim, const std::string& name, py::handle rate, py::handle inputDelay,
             py::handle firstStart) -> SysModelTask& {
            if (toNanos(inputDelay, "InputDelay") != 0) {
              throw std::invalid_argument("CreateNewTask('" + name +
                                          "'): InputDelay = " + std::string(py::str(inputDelay)) +
                                          " is not supported; use FirstStart for an offset");
            }
            return sim.CreateNewTask(name, toNanos(rate, "TaskRate"),
                                     toNanos(firstStart, "FirstStart"));
          },
          py::arg("TaskName"), py::arg("TaskRate"), py::arg("InputDelay") = 0,
          py::arg("FirstStart") = 0, py::return_value_policy::reference_internal,
          "New task ticking at FirstStart + k * TaskRate [ns]; add it to a process.")
      .def("AddModelToTask", &Simulation::AddModelToTask, py::arg("TaskName"), py::arg("NewModel"),
           py::arg("ModelPriority") = -1, py::keep_alive<1, 3>(),
           "Add a model (kept alive by the simulation); higher priority runs first.")
      .def("InitializeSimulation", &Simulation::InitializeSimulation,
           py::call_guard<py::gil_scoped_release>(),
           "Reset(0) every model in execution order; time back to 0.")
      .def(
          "ConfigureStopTime",
          [](Simulation& sim, py::handle t) { sim.ConfigureStopTime(toNanos(t, "TimeStop")); },
          py::arg("TimeStop"), "[ns] stop time of the next ExecuteSimulation.")
      .def("ExecuteSimulation", &executeFromPython, py::arg("force") = false,
           "Run every tick with time <= the stop time not run yet. A run above the limits of "
           "gimbalkit.checks (ticks per task, recorder memory) is refused unless force. "
           "Ctrl-C (KeyboardInterrupt) stops it between ticks: interrupted is then True, "
           "CurrentNanos the time of the last tick run, and ExecuteSimulation goes on from there.")
      .def_property_readonly("interrupted", &Simulation::interrupted,
                             "True when the last ExecuteSimulation was interrupted.")
      .def_property_readonly("CurrentNanos", &Simulation::currentNanos,
                             "[ns] 0 after InitializeSimulation, the stop time after a run (the "
                             "last tick's time after an interrupted one).")
      .def_property_readonly("StopTime", &Simulation::stopNanos, "[ns] configured stop time")
      .def_property_readonly(
          "TotalSim", [](Simulation& sim) -> Simulation& { return sim; },
          py::return_value_policy::reference_internal,
          "This object (Basilisk scripts read sim.TotalSim.CurrentNanos).")
      .def("executionOrder", &Simulation::executionOrder,
           "Every model in execution order (the order at equal times).")
      .def("ShowExecutionOrder", [](const Simulation& sim) {
        py::print("Execution order (process [priority] / task [priority] / model [priority]):");
        for (const ExecutionEntry& e : sim.executionOrder()) {
          py::print("  " + e.processName + " [" + std::to_string(e.processPriority) + "] / " +
                    e.taskName + " [" + std::to_string(e.taskPriority) + "] / " + e.modelName +
                    " [" + std::to_string(e.modelPriority) + "]");
        }
      });
}

// Trivial C++ modules for the tests and benchmarks (gimbalkit._core._testing, not public API).
class Counter : public SysModel {
 public:
  void Reset(uint64_t) override {
    count = 0;
    lastTime = 0;
  }
  void UpdateState(uint64_t CurrentSimNanos) override {
    ++count;
    lastTime = CurrentSimNanos;
  }
  uint64_t count{0};
  uint64_t lastTime{0};
};

class StepperMotorPassThrough : public SysModel {
 public:
  void Reset(uint64_t) override { stepperMotorInMsg.requireLinked(); }
  void UpdateState(uint64_t CurrentSimNanos) override {
    stepperMotorOutMsg.write(stepperMotorInMsg(), moduleID, CurrentSimNanos);
  }
  ReadFunctor<StepperMotorMsgPayload> stepperMotorInMsg{this, "stepperMotorInMsg"};
  Message<StepperMotorMsgPayload> stepperMotorOutMsg{};
};

void bindTesting(py::module_& m) {
  py::module_ t = m.def_submodule("_testing", "Trivial C++ modules for tests and benchmarks.");
  auto counter = bindModule<Counter>(t, "Counter", "Counts its UpdateState calls.");
  counter.def_readonly("count", &Counter::count)
      .def_readonly("lastTime", &Counter::lastTime, "[ns] time of the last UpdateState");
  auto pass = bindModule<StepperMotorPassThrough>(t, "StepperMotorPassThrough",
                                                  "Copies its input message to its output.");
  bindInMsg(pass, "stepperMotorInMsg", &StepperMotorPassThrough::stepperMotorInMsg);
  bindOutMsg(pass, "stepperMotorOutMsg", &StepperMotorPassThrough::stepperMotorOutMsg);
}

}  // namespace

void bindFramework(py::module_& m) {
  bindSysModel(m);
  bindTime(m);
  bindScheduler(m);
  bindPayloads(m);
  bindTesting(m);
}

}  // namespace gimbalkit::python
