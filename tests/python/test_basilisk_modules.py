"""gimbalkit inside Basilisk (the gimbalkit_bsk extension, docs/basilisk.md): message types shared
with Basilisk, errors, the extension's own message types, and gimbalkit's stepper motor against
Basilisk's stepperMotor on the same commands (identical where their semantics agree, and each
documented difference shown).

Skipped when Basilisk or the extension is not installed (pip install '.[basilisk]' ./swig);
GIMBALKIT_REQUIRE_BASILISK=1 turns the skip into a failure (CI)."""
import math

import numpy as np
import pytest
from basilisk_required import basilisk_scenario, require_basilisk_and_extension


gimbalkit_bsk = require_basilisk_and_extension()

import gimbalkit  # noqa: E402
from Basilisk.architecture import messaging  # noqa: E402
from Basilisk.simulation import prescribedMotionStateEffector, spacecraft  # noqa: E402
from Basilisk.simulation import stepperMotor as bskStepperMotor  # noqa: E402
from Basilisk.utilities import SimulationBaseClass, macros  # noqa: E402
from gimbalkit_bsk import gimbalProfiler, stepController, stepperMotor  # noqa: E402

kTolAngle = 1e-12  # [rad], [rad/s], [rad/s^2]: "identical" where the two semantics agree
DEG = math.pi / 180.0
TABLE = gimbalkit.defaultTablePath()


# ---- helpers -------------------------------------------------------------------------------------

class MotorPair:
    """Basilisk's stepperMotor and gimbalkit_bsk's StepperMotor in one task, on one command."""

    def __init__(self, dt_s, step_angle, step_time, steps, theta0=0.0):
        self.sim = SimulationBaseClass.SimBaseClass()
        proc = self.sim.CreateNewProcess("proc")
        self.dt_ns = macros.sec2nano(dt_s)
        proc.addTask(self.sim.CreateNewTask("task", self.dt_ns))
        self.cmd = messaging.MotorStepCommandMsg().write(
            messaging.MotorStepCommandMsgPayload(stepsCommanded=steps))
        self.bsk = bskStepperMotor.StepperMotor()
        self.gk = stepperMotor.StepperMotor()
        for m, tag in ((self.bsk, "basiliskMotor"), (self.gk, "gimbalkitMotor")):
            m.ModelTag = tag
            m.setThetaInit(theta0)
            m.setStepAngle(step_angle)
            m.setStepTime(step_time)
            m.motorStepCommandInMsg.subscribeTo(self.cmd)
            self.sim.AddModelToTask("task", m)
        self.rb = self.bsk.stepperMotorOutMsg.recorder()
        self.rg = self.gk.stepperMotorOutMsg.recorder()
        self.sim.AddModelToTask("task", self.rb)
        self.sim.AddModelToTask("task", self.rg)
        self.sim.InitializeSimulation()
        self.accel = 4.0 * step_angle / step_time ** 2

    def run_to(self, t_s):
        self.sim.ConfigureStopTime(macros.sec2nano(t_s))
        self.sim.ExecuteSimulation()

    def command(self, steps):
        """A new command written from Python now (with the current time, see the docs)."""
        self.cmd.write(messaging.MotorStepCommandMsgPayload(stepsCommanded=steps),
                       self.sim.TotalSim.CurrentNanos)

    def series(self, rec):
        return {k: np.asarray(getattr(rec, k)) for k in
                ("theta", "thetaDot", "thetaDDot", "stepCount", "stepsCommanded")}

    def times_s(self):
        return self.rb.times() * 1e-9


def completion_samples(b):
    """Samples at which Basilisk's motor completed a step (its stepCount changed)."""
    return np.flatnonzero(np.diff(b["stepCount"]) != 0) + 1


# ---- extension surface ---------------------------------------------------------------------------

def test_gimbal_inputs_accept_basilisk_types_and_effector_takes_our_rotation():
    gimbal = gimbalProfiler.GimbalProfiler()
    bsk_motor = bskStepperMotor.StepperMotor()
    gimbal.motor1InMsg.subscribeTo(bsk_motor.stepperMotorOutMsg)  # Basilisk's output type
    assert gimbal.motor1InMsg.isLinked()
    assert isinstance(gimbal.motor1InMsg, messaging.StepperMotorMsgReader)
    eff = prescribedMotionStateEffector.PrescribedMotionStateEffector()
    eff.prescribedRotationInMsg.subscribeTo(gimbal.prescribedRotationOutMsg)
    assert isinstance(gimbal.prescribedRotationOutMsg, messaging.PrescribedRotationMsg)
    assert eff.prescribedRotationInMsg.isLinked()
    # Our own motor writes Basilisk's payload too: Basilisk modules can read it.
    ours = stepperMotor.StepperMotor()
    assert isinstance(ours.stepperMotorOutMsg, messaging.StepperMotorMsg)
    assert isinstance(ours.stepperMotorProfileOutMsg,
                      gimbalkit_bsk.messaging.StepperMotorProfileMsg)


def test_gimbal_profile_mode_with_basilisk_steppers_names_the_missing_profile_input():
    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", macros.sec2nano(0.1)))
    cmd = messaging.MotorStepCommandMsg().write(messaging.MotorStepCommandMsgPayload())
    motors = []
    for k in (1, 2):
        m = bskStepperMotor.StepperMotor()
        m.setStepAngle(0.5 * DEG)
        m.setStepTime(1.0)
        m.motorStepCommandInMsg.subscribeTo(cmd)
        sim.AddModelToTask("t", m)
        motors.append(m)
    gimbal = gimbalProfiler.GimbalProfiler()
    gimbal.ModelTag = "gimbal"
    gimbal.setTableFile(TABLE)
    assert gimbal.getMotorInput() == "profile"  # the default
    gimbal.motor1InMsg.subscribeTo(motors[0].stepperMotorOutMsg)
    gimbal.motor2InMsg.subscribeTo(motors[1].stepperMotorOutMsg)
    sim.AddModelToTask("t", gimbal)
    with pytest.raises(RuntimeError, match="gimbal.motor1ProfileInMsg is not connected.*kState"):
        sim.InitializeSimulation()


def test_gimbal_state_mode_names_the_missing_motor_input():
    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", macros.sec2nano(0.1)))
    motor = bskStepperMotor.StepperMotor()
    gimbal = gimbalProfiler.GimbalProfiler()
    gimbal.ModelTag = "gimbal"
    gimbal.setTableFile(TABLE)
    gimbal.setMotorInput("state")
    assert gimbal.getMotorInput() == "state"
    with pytest.raises(ValueError, match='"profile" or "state", got "sampled"'):
        gimbal.setMotorInput("sampled")
    gimbal.motor1InMsg.subscribeTo(motor.stepperMotorOutMsg)
    sim.AddModelToTask("t", gimbal)
    with pytest.raises(RuntimeError,
                       match=r"gimbal.motor2InMsg is not connected.*config.motorInput = kState"):
        sim.InitializeSimulation()


def motor_pair(module, tag, theta0, step_time):
    """Two module.StepperMotor of 0.5 deg steps, <tag>1 and <tag>2, at theta0[0] and theta0[1]."""
    motors = []
    for k in (0, 1):
        m = module.StepperMotor()
        m.ModelTag = f"{tag}{k + 1}"
        m.setThetaInit(theta0[k])
        m.setStepAngle(0.5 * DEG)
        m.setStepTime(step_time)
        motors.append(m)
    return motors


def test_basilisk_steppers_drive_the_gimbal_and_the_effector():
    """Basilisk stepperMotor x2 -> gimbalkit_bsk GimbalProfiler ("state") -> Basilisk's
    prescribedMotionStateEffector on a spacecraft, beside gimbalkit's exact chain (StepController,
    StepperMotor x2, GimbalProfiler "profile") on the same step counts. Motor 1 steps backwards
    with motor 2 on a table node, then motor 2 forwards with motor 1 off the grid: inside each
    table cell the table's attitude moves along the cell's geodesic, so the two gimbals agree to
    round-off wherever the motors report the same state. At the samples completing a Basilisk
    step its thetaDDot is the stale -a (difference 1), which only the state-driven gimbal's
    omegaPrime_PM_P inherits."""
    dt_s, step_time = 0.1, 1.0
    theta0 = (10 * DEG, 20 * DEG)
    steps = (-3, 4)
    sim = SimulationBaseClass.SimBaseClass()
    proc = sim.CreateNewProcess("proc")
    proc.addTask(sim.CreateNewTask("task", macros.sec2nano(dt_s)))
    # Basilisk's chain: each motor has its own command message, written from Python.
    cmds = [messaging.MotorStepCommandMsg() for _ in (1, 2)]
    cmds[0].write(messaging.MotorStepCommandMsgPayload(stepsCommanded=steps[0]))
    cmds[1].write(messaging.MotorStepCommandMsgPayload(stepsCommanded=0))
    bsk = motor_pair(bskStepperMotor, "basiliskMotor", theta0, step_time)
    for k in (0, 1):
        bsk[k].motorStepCommandInMsg.subscribeTo(cmds[k])
        sim.AddModelToTask("task", bsk[k], 30)
    gimbal = gimbalProfiler.GimbalProfiler()
    gimbal.ModelTag = "stateGimbal"
    gimbal.setTableFile(TABLE)
    gimbal.setMotorInput("state")
    gimbal.motor1InMsg.subscribeTo(bsk[0].stepperMotorOutMsg)
    gimbal.motor2InMsg.subscribeTo(bsk[1].stepperMotorOutMsg)
    sim.AddModelToTask("task", gimbal, 20)
    # gimbalkit's exact chain.
    controller = stepController.StepController()
    controller.setMotorSteps(*steps)
    ours = motor_pair(stepperMotor, "gimbalkitMotor", theta0, step_time)
    controller.motor1ProfileInMsg.subscribeTo(ours[0].stepperMotorProfileOutMsg)
    controller.motor2ProfileInMsg.subscribeTo(ours[1].stepperMotorProfileOutMsg)
    ours[0].motorStepCommandInMsg.subscribeTo(controller.motor1StepCommandOutMsg)
    ours[1].motorStepCommandInMsg.subscribeTo(controller.motor2StepCommandOutMsg)
    exact = gimbalProfiler.GimbalProfiler()
    exact.ModelTag = "exactGimbal"
    exact.setTableFile(TABLE)
    exact.setProfileHorizon(dt_s)
    exact.motor1ProfileInMsg.subscribeTo(ours[0].stepperMotorProfileOutMsg)
    exact.motor2ProfileInMsg.subscribeTo(ours[1].stepperMotorProfileOutMsg)
    sim.AddModelToTask("task", controller, 40)
    sim.AddModelToTask("task", ours[0], 30)
    sim.AddModelToTask("task", ours[1], 29)
    sim.AddModelToTask("task", exact, 20)
    # Basilisk's spacecraft with the state-driven platform.
    sc = spacecraft.Spacecraft()
    sc.ModelTag = "spacecraft"
    sc.hub.mHub = 800.0
    sc.hub.IHubPntBc_B = np.diag([900.0, 800.0, 600.0])
    eff = prescribedMotionStateEffector.PrescribedMotionStateEffector()
    eff.ModelTag = "platform"
    eff.setMass(100.0)
    eff.setIPntPc_P(np.diag([50.0, 60.0, 40.0]))
    eff.setR_PcP_P(np.array([0.0, 0.0, 0.5]))
    eff.setR_MB_B(np.array([1.0, 0.0, 0.0]))
    table = gimbalkit.LookupTable.fromFile(TABLE)
    eff.setSigma_PM(np.asarray(table.mrp(*theta0)))
    eff.prescribedRotationInMsg.subscribeTo(gimbal.prescribedRotationOutMsg)
    eff.prescribedTranslationInMsg.subscribeTo(gimbal.prescribedTranslationOutMsg)
    sc.addStateEffector(eff)
    sim.AddModelToTask("task", sc, 10)
    sim.AddModelToTask("task", eff, 9)
    recs = {name: msg.recorder() for name, msg in (
        ("state", gimbal.prescribedRotationOutMsg), ("exact", exact.prescribedRotationOutMsg),
        ("m1", bsk[0].stepperMotorOutMsg), ("m2", bsk[1].stepperMotorOutMsg),
        ("g1", ours[0].stepperMotorOutMsg), ("g2", ours[1].stepperMotorOutMsg),
        ("sc", sc.scStateOutMsg))}
    for r in recs.values():
        sim.AddModelToTask("task", r)
    sim.InitializeSimulation()
    first_end = abs(steps[0]) * step_time
    sim.ConfigureStopTime(macros.sec2nano(first_end))
    sim.ExecuteSimulation()
    # Written at the end of motor 1's last step: Basilisk anchors it there (difference 2), which
    # is where gimbalkit's controller starts motor 2.
    cmds[1].write(messaging.MotorStepCommandMsgPayload(stepsCommanded=steps[1]),
                  sim.TotalSim.CurrentNanos)
    sim.ConfigureStopTime(macros.sec2nano(first_end + abs(steps[1]) * step_time + 1.0))
    sim.ExecuteSimulation()

    get = {k: {f: np.asarray(getattr(r, f)) for f in ("sigma_PM", "omega_PM_P",
                                                       "omegaPrime_PM_P")}
           for k, r in recs.items() if k in ("state", "exact")}
    b1, b2 = ({f: np.asarray(getattr(recs[k], f)) for f in ("theta", "thetaDDot", "stepCount")}
              for k in ("m1", "m2"))
    g1, g2 = ({f: np.asarray(getattr(recs[k], f)) for f in ("theta", "thetaDDot")}
              for k in ("g1", "g2"))
    n = len(b1["theta"])
    assert n == 81  # 0 to 8 s
    np.testing.assert_allclose(b1["theta"], g1["theta"], rtol=0, atol=kTolAngle)
    np.testing.assert_allclose(b2["theta"], g2["theta"], rtol=0, atol=kTolAngle)
    stale = np.union1d(completion_samples(b1), completion_samples(b2))
    assert len(stale) == abs(steps[0]) + abs(steps[1])
    agree = np.setdiff1d(np.arange(n), stale)
    # Where the motors report the same state the gimbals agree to round-off...
    same = ((np.abs(b1["thetaDDot"] - g1["thetaDDot"]) <= kTolAngle)
            & (np.abs(b2["thetaDDot"] - g2["thetaDDot"]) <= kTolAngle))
    np.testing.assert_array_equal(np.flatnonzero(same), agree)
    for f in ("sigma_PM", "omega_PM_P", "omegaPrime_PM_P"):
        np.testing.assert_allclose(get["state"][f][agree], get["exact"][f][agree], rtol=0,
                                   atol=kTolAngle, err_msg=f)
    assert np.abs(get["exact"]["omega_PM_P"][agree]).max() > 1e-3  # the comparison saw motion
    # ...and at completion samples attitude and rate still agree, the acceleration does not:
    # the state-driven gimbal turns Basilisk's stale thetaDDot into omegaPrime_PM_P.
    for f in ("sigma_PM", "omega_PM_P"):
        np.testing.assert_allclose(get["state"][f][stale], get["exact"][f][stale], rtol=0,
                                   atol=kTolAngle, err_msg=f)
    accel = 4.0 * 0.5 * DEG / step_time ** 2
    for k in stale:
        th1, th2 = b1["theta"][k], b2["theta"][k]
        want = np.zeros(3)
        for motor, b in ((1, b1), (2, b2)):
            a = b["thetaDDot"][k]
            if a != 0.0:
                assert abs(a) == pytest.approx(accel, rel=1e-12)  # the stale value
                want += a * gimbalkit.tableRateAxis(table, motor, th1, th2, 1 if a > 0 else -1)
        np.testing.assert_allclose(get["state"]["omegaPrime_PM_P"][k], want, rtol=0,
                                   atol=kTolAngle)
        assert np.linalg.norm(get["state"]["omegaPrime_PM_P"][k]
                              - get["exact"]["omegaPrime_PM_P"][k]) > 1e-3
    # The effector drove Basilisk's spacecraft: the hub, starting at rest, reacts.
    omega_B = np.asarray(recs["sc"].omega_BN_B)
    assert np.all(np.isfinite(omega_B)) and np.abs(omega_B).max() > 1e-6


def test_setters_validate_and_classes_reject_unknown_attributes():
    motor = stepperMotor.StepperMotor()
    with pytest.raises(ValueError, match=r"stepAngle \[rad\] must be finite and > 0, got -1"):
        motor.setStepAngle(-1.0)
    with pytest.raises(ValueError, match="stepTime"):
        motor.setStepTime(float("nan"))
    with pytest.raises(ValueError, match="thetaInit"):
        motor.setThetaInit(float("inf"))
    with pytest.raises(ValueError):
        motor.stepAngel = 0.1  # typo: protectAllClasses refuses new attributes
    gimbal = gimbalProfiler.GimbalProfiler()
    with pytest.raises(ValueError, match="no_such_table.csv"):
        gimbal.setTableFile("no_such_table.csv")
    with pytest.raises(ValueError, match='"reject" or "flag", got "ignore"'):
        gimbal.setLimitAction("ignore")
    with pytest.raises(ValueError, match=r"min <= max"):
        gimbal.setTipLimits(0.2, -0.2)
    controller = stepController.StepController()
    with pytest.raises(ValueError, match="firstMotor must be 1 or 2, got 3"):
        controller.setFirstMotor(3)


def test_reset_errors_reach_python_with_the_module_message():
    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", macros.sec2nano(0.1)))
    motor = stepperMotor.StepperMotor()
    motor.ModelTag = "lonelyMotor"
    motor.setStepAngle(DEG)
    motor.setStepTime(1.0)
    sim.AddModelToTask("t", motor)
    with pytest.raises(RuntimeError, match="lonelyMotor.motorStepCommandInMsg is not connected"):
        sim.InitializeSimulation()


def test_config_is_read_only_after_reset():
    pair = MotorPair(0.1, DEG, 1.0, 2)
    pair.gk.setStepAngle(2 * DEG)
    with pytest.raises(RuntimeError, match="gimbalkitMotor: config changed after Reset"):
        pair.run_to(1.0)


def test_getters_report_the_values_used_after_reset():
    pair = MotorPair(0.1, 0.5 * DEG, 1.0, 0)
    assert pair.gk.getStepTime() == pytest.approx(1.0, abs=1e-15)
    assert pair.gk.getThetaDDotMax() == pytest.approx(pair.bsk.getThetaDDotMax(), rel=1e-12)
    motor = stepperMotor.StepperMotor()
    motor.setThetaDDotMax(2.0 * DEG)
    assert motor.getStepTime() == 0.0  # the other one of the pair is cleared
    assert motor.getThetaDDotMax() == 2.0 * DEG


def test_controller_takes_a_step_count_message_and_sequences_the_motors():
    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", macros.sec2nano(0.1)))
    request = gimbalkit_bsk.messaging.MotorStepCountsMsgPayload()
    request.motor1Steps, request.motor2Steps = 2, -3
    request_msg = gimbalkit_bsk.messaging.MotorStepCountsMsg().write(request)
    controller = stepController.StepController()
    controller.stepCountsInMsg.subscribeTo(request_msg)
    motors = []
    for k in (1, 2):
        m = stepperMotor.StepperMotor()
        m.ModelTag = f"motor{k}"
        m.setStepAngle(0.5 * DEG)
        m.setStepTime(1.0)
        motors.append(m)
    controller.motor1ProfileInMsg.subscribeTo(motors[0].stepperMotorProfileOutMsg)
    controller.motor2ProfileInMsg.subscribeTo(motors[1].stepperMotorProfileOutMsg)
    motors[0].motorStepCommandInMsg.subscribeTo(controller.motor1StepCommandOutMsg)
    motors[1].motorStepCommandInMsg.subscribeTo(controller.motor2StepCommandOutMsg)
    sim.AddModelToTask("t", controller, 40)
    sim.AddModelToTask("t", motors[0], 30)
    sim.AddModelToTask("t", motors[1], 29)
    recs = [m.stepperMotorOutMsg.recorder() for m in motors]
    profile_rec = motors[1].stepperMotorProfileOutMsg.recorder()
    for r in recs + [profile_rec]:
        sim.AddModelToTask("t", r)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(6.0))
    sim.ExecuteSimulation()
    t = recs[0].times() * 1e-9
    th1, th2 = np.asarray(recs[0].theta), np.asarray(recs[1].theta)
    assert th1[-1] == pytest.approx(1.0 * DEG, abs=kTolAngle)
    assert th2[-1] == pytest.approx(-1.5 * DEG, abs=kTolAngle)
    assert np.all(th2[t <= 2.0 + 1e-9] == 0.0)  # motor 2 waits for motor 1's last step
    assert th2[np.searchsorted(t, 2.1 - 1e-9)] < 0.0  # and starts right after it
    assert controller.getCommandsWritten() == 2
    # The extension's message type records like any Basilisk message.
    assert np.asarray(profile_rec.stepPosition)[-1] == -3
    assert np.asarray(profile_rec.stepDuration)[-1] == 1_000_000_000


# ---- stepper: identical where the semantics agree ------------------------------------------------

@pytest.mark.parametrize("steps, theta0", [(3, 0.0), (-2, 0.3)])
def test_stepper_identical_to_basilisk_on_a_command_given_before_the_start(steps, theta0):
    pair = MotorPair(0.1, 1.0 * DEG, 1.0, steps, theta0)
    pair.run_to(abs(steps) + 1.5)
    b, g = pair.series(pair.rb), pair.series(pair.rg)
    np.testing.assert_allclose(g["theta"], b["theta"], rtol=0, atol=kTolAngle)
    np.testing.assert_allclose(g["thetaDot"], b["thetaDot"], rtol=0, atol=kTolAngle)
    np.testing.assert_array_equal(g["stepCount"], b["stepCount"])
    np.testing.assert_array_equal(g["stepsCommanded"], b["stepsCommanded"])
    done = completion_samples(b)
    assert len(done) == abs(steps)
    others = np.setdiff1d(np.arange(len(b["theta"])), done)
    np.testing.assert_allclose(g["thetaDDot"][others], b["thetaDDot"][others], rtol=0,
                               atol=kTolAngle)
    assert g["theta"][-1] == pytest.approx(theta0 + steps * DEG, abs=kTolAngle)


def test_stepper_interrupt_same_angles_different_bookkeeping():
    pair = MotorPair(0.1, 1.0 * DEG, 1.0, 3)
    pair.run_to(1.2)
    pair.command(-1)  # seen at 1.3, inside step 2 (1..2 s): that step finishes first
    pair.run_to(3.5)
    b, g = pair.series(pair.rb), pair.series(pair.rg)
    t = pair.times_s()
    np.testing.assert_allclose(g["theta"], b["theta"], rtol=0, atol=kTolAngle)
    np.testing.assert_allclose(g["thetaDot"], b["thetaDot"], rtol=0, atol=kTolAngle)
    assert g["theta"][-1] == pytest.approx(1.0 * DEG, abs=kTolAngle)
    k13, k20 = np.searchsorted(t, 1.3 - 1e-9), np.searchsorted(t, 2.0 - 1e-9)
    # Basilisk reports the new command as soon as it sees it; gimbalkit once it has started.
    assert b["stepsCommanded"][k13] == -1 and g["stepsCommanded"][k13] == 3
    assert g["stepsCommanded"][k20] == -1 and g["stepCount"][k20] == 0
    assert b["stepCount"][k20] == 2 and b["stepCount"][k20 + 1] == 0


# ---- stepper: the documented differences ---------------------------------------------------------

def test_difference_stale_acceleration_at_step_completion():
    pair = MotorPair(0.1, 1.0 * DEG, 1.0, 2)
    pair.run_to(3.0)
    b, g = pair.series(pair.rb), pair.series(pair.rg)
    first, last = completion_samples(b)
    # Basilisk keeps the decelerating half's value at a completion sample; gimbalkit writes the
    # right-hand limit: the next step's +a, or 0 after the last step.
    assert b["thetaDDot"][first] == pytest.approx(-pair.accel, rel=1e-12)
    assert g["thetaDDot"][first] == pytest.approx(+pair.accel, rel=1e-12)
    assert b["thetaDDot"][last] == pytest.approx(-pair.accel, rel=1e-12)
    assert g["thetaDDot"][last] == 0.0


def test_difference_basilisk_anchors_a_late_command_one_sample_early():
    pair = MotorPair(0.1, 1.0 * DEG, 1.0, 0)
    pair.run_to(1.0)
    pair.command(2)  # written at 1.0 s, first seen by both at 1.1 s
    pair.run_to(4.0)
    b, g = pair.series(pair.rb), pair.series(pair.rg)
    t = pair.times_s()
    k = np.searchsorted(t, 1.1 - 1e-9)
    # Basilisk starts the step at the previous sample (1.0 s): already moving at 1.1 s.
    assert b["theta"][k] > 0.0 and g["theta"][k] == 0.0
    # Otherwise the same motion, one sample later in gimbalkit.
    np.testing.assert_allclose(g["theta"][k:], b["theta"][k - 1:-1], rtol=0, atol=kTolAngle)
    np.testing.assert_allclose(g["thetaDot"][k:], b["thetaDot"][k - 1:-1], rtol=0,
                               atol=kTolAngle)


def test_difference_basilisk_phase_tolerance_snaps_steps_to_the_grid():
    step_time = 1.000004  # within Basilisk's 1e-5 s of the 0.1 s grid
    pair = MotorPair(0.1, 1.0 * DEG, step_time, 3)
    pair.run_to(3.5)
    b, g = pair.series(pair.rb), pair.series(pair.rg)
    t = pair.times_s()
    k1 = np.searchsorted(t, 1.0 - 1e-9)
    assert b["stepCount"][k1] == 1 and b["theta"][k1] == pytest.approx(DEG, abs=kTolAngle)
    assert g["stepCount"][k1] == 0 and g["theta"][k1] < DEG  # 4 us of the step are left
    # Basilisk's steps last 1.0 s each (re-anchored at each completion sample); gimbalkit's
    # last the given 1.000004 s, so its motion lags by 4 us more at every step.
    k25 = np.searchsorted(t, 2.5 - 1e-9)
    lag = g["theta"][k25] - b["theta"][k25]
    expected = -pair.accel * 0.5 * 2 * 4e-6  # -thetaDot(switch) * (2 steps * 4 us)
    assert lag == pytest.approx(expected, rel=1e-3)
    assert g["theta"][-1] == pytest.approx(3 * DEG, abs=kTolAngle)


def test_difference_basilisk_runs_away_when_the_step_time_is_off_the_grid():
    pair = MotorPair(0.07, 1.0 * DEG, 0.3, 3)  # 0.3 s is not a multiple of 0.07 s
    pair.run_to(1.47)
    b, g = pair.series(pair.rb), pair.series(pair.rg)
    assert b["theta"][-1] < -10.0 * DEG  # no sample within 1e-5 s of a step end: never ends
    assert b["stepCount"][-1] == 0
    assert g["theta"][-1] == pytest.approx(3 * DEG, abs=kTolAngle)
    assert g["stepCount"][-1] == 3


def test_shared_requirement_a_new_command_needs_a_new_write_time():
    pair = MotorPair(0.1, 1.0 * DEG, 1.0, 1)
    pair.run_to(0.5)
    # Written from Python without a time: time 0 again, the same as the first command.
    pair.cmd.write(messaging.MotorStepCommandMsgPayload(stepsCommanded=-3))
    pair.run_to(5.0)
    b, g = pair.series(pair.rb), pair.series(pair.rg)
    assert b["theta"][-1] == pytest.approx(DEG, abs=kTolAngle)  # ignored by both
    assert g["theta"][-1] == pytest.approx(DEG, abs=kTolAngle)
    pair.command(-3)  # with the current time: taken by both
    pair.run_to(10.0)
    assert pair.series(pair.rb)["theta"][-1] == pytest.approx(-2 * DEG, abs=kTolAngle)
    assert pair.series(pair.rg)["theta"][-1] == pytest.approx(-2 * DEG, abs=kTolAngle)


# ---- the Basilisk scenario -----------------------------------------------------------------------

_scenario_module = basilisk_scenario


def _max_norm(data, stem):
    return np.linalg.norm(np.column_stack([data[f"{stem}_{i}"] for i in (1, 2, 3)]), axis=1).max()


def test_basilisk_scenario_matches_gimbalkit_scenario():
    from gimbalkit.config import parse_config
    from gimbalkit.scenario import CSV_COLUMNS, run_scenario

    scenario = _scenario_module()
    # A spinning, moving hub, so that every momentum is far from zero.
    cfg = parse_config({"command": {"steps": [3, 2]}, "simulation": {"stop_time_s": 7.0},
                        "hub": {"omega_BN_B_rad_s": [0.01, -0.02, 0.015],
                                "v_BN_N_m_s": [1.0, 2.0, -0.5]}})
    built = scenario.build(cfg, profiler_step_s=0.01)  # sample-aligned Basilisk coupling
    built.execute()
    ours = scenario.columns(built)
    ref = run_scenario(cfg, None, plots=False).data
    n_steps = int(round(7.0 / 0.01))
    mass = cfg.hub.mass_kg + cfg.platform.mass_kg
    for name in CSV_COLUMNS:
        stem = name.rsplit("_", 1)[0]
        if name.startswith(("motor", "tip", "tilt", "sigma_PM", "omega_PM", "omegaPrime")):
            np.testing.assert_array_equal(ours[name], ref[name], err_msg=name)  # same cores
        elif stem in ("r_BN_N", "v_BN_N", "sigma_BN", "omega_BN_B", "P_N", "H_N"):
            # Two RK4 codes on the same inputs differ by round-off (docs/basilisk.md), relative
            # to the size of the terms a quantity is made of: H_N includes m r_CN x v_CN.
            scale = max(np.abs(ref[f"{stem}_{i}"]).max() for i in (1, 2, 3))
            if stem == "H_N":
                scale += mass * _max_norm(ref, "r_BN_N") * _max_norm(ref, "v_BN_N")
            tol = n_steps * np.finfo(float).eps * scale
            assert np.abs(ours[name] - ref[name]).max() <= tol, name
        else:
            np.testing.assert_array_equal(ours[name], ref[name], err_msg=name)  # time_s


def test_basilisk_scenario_with_basilisk_motors():
    """--basilisk-motors: Basilisk's stepperMotor modules drive the gimbal (motor-state input).
    The motor angles and the platform's attitude and rate are those of the default chain; the
    acceleration differs only at Basilisk's step-completion samples (difference 1)."""
    from gimbalkit.config import parse_config

    scenario = _scenario_module()
    cfg = parse_config({"command": {"steps": [3, 2]}, "simulation": {"stop_time_s": 7.0}})
    runs = {}
    for name, bsk_motors in (("ours", False), ("basilisk", True)):
        built = scenario.build(cfg, profiler_step_s=0.1, basilisk_motors=bsk_motors)
        assert ("controller" in built.modules) == (not bsk_motors)
        built.execute()
        runs[name] = scenario.columns(built)
    ours, bsk = runs["ours"], runs["basilisk"]
    for name in ("motor1_theta_deg", "motor2_theta_deg"):
        np.testing.assert_allclose(bsk[name], ours[name], rtol=0, atol=kTolAngle / DEG,
                                   err_msg=name)
    for name in (f"{stem}_{i}" for stem in ("sigma_PM", "omega_PM_P") for i in (1, 2, 3)):
        np.testing.assert_allclose(bsk[name], ours[name], rtol=0, atol=kTolAngle, err_msg=name)
    assert np.abs(ours["omega_PM_P_1"]).max() > 1e-3
    prime = np.column_stack([bsk[f"omegaPrime_PM_P_{i}"] - ours[f"omegaPrime_PM_P_{i}"]
                             for i in (1, 2, 3)])
    differs = np.flatnonzero(np.linalg.norm(prime, axis=1) > kTolAngle)
    np.testing.assert_allclose(ours["time_s"][differs], [1.0, 2.0, 3.0, 4.0, 5.0], rtol=0,
                               atol=1e-9)  # one output sample per completed step
    assert np.all(np.isfinite(bsk["H_N_1"]))
