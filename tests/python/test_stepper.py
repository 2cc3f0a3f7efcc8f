"""Python surface of the stepper component: the profile core, StepperMotor and StepController
driven through the bound scheduler, numpy in and out, errors mapped, lifetimes."""
import gc
import math

import numpy as np
import pytest

import gimbalkit as gk
from gimbalkit import macros

DEG = math.pi / 180.0
SEC = 10**9
kTolClosedForm = 1e-12  # [rad], relative for derived parameters
kTolSameEvaluation = 1e-15  # [rad] the same core through two APIs
kTolPointing = 1e-9  # [rad] residual of a reference on a whole-step node


def make_motor(tag="motor", step_deg=0.5, accel_deg_s2=2.0, theta0=0.0):
    m = gk.StepperMotor()
    m.ModelTag = tag
    m.config.thetaInit = theta0
    m.config.stepAngle = step_deg * DEG
    m.config.thetaDDotMax = accel_deg_s2 * DEG
    return m


# ---- profile core -----------------------------------------------------------------------------

def test_params_and_errors_map_to_value_error():
    p = gk.StepperParams.fromMaxAcceleration(0.5 * DEG, 2.0 * DEG)
    assert p.stepNanos == SEC and p.stepTime == 1.0
    assert p.thetaDDotMax == pytest.approx(2.0 * DEG, rel=kTolClosedForm)
    with pytest.raises(ValueError, match="stepAngle must be finite and > 0"):
        gk.StepperParams.fromStepTime(-0.1, 1.0)
    with pytest.raises(ValueError, match="thetaDDotMax"):
        gk.StepperParams.fromMaxAcceleration(0.01, float("nan"))
    assert gk.StepperParams.roundNanos("t", 2.0**-10) == 976562  # exact tie to even


def test_profile_evaluate_many_numpy_in_and_out():
    p = gk.StepperParams.fromStepTime(0.5 * DEG, 1.0)
    prof = gk.StepperProfile(p, 1.0)
    prof.command(-3, 0)
    t = np.arange(0, 4 * SEC, SEC // 4, dtype=np.uint64)
    out = prof.evaluateMany(t)
    assert set(out) == {"theta", "thetaDot", "thetaDDot", "stepPosition"}
    assert out["theta"].dtype == np.float64 and out["theta"].shape == t.shape
    assert out["stepPosition"].dtype == np.int64
    a = p.thetaDDotMax
    # Right-hand limits: -a at each start, +a at each switch (backward steps), 0 after the end.
    np.testing.assert_array_equal(out["thetaDDot"][:12:2], [-a, a] * 3)
    assert out["thetaDDot"][12] == 0.0
    np.testing.assert_array_equal(out["stepPosition"][[0, 4, 8, 12]], [0, -1, -2, -3])
    assert out["theta"][-1] == 1.0 - 3 * (0.5 * DEG)
    # Lists are accepted, and the left limit is available.
    left = prof.evaluateMany([SEC], gk.Limit.kLeft)
    assert left["thetaDDot"][0] == a and left["stepPosition"][0] == 0


def test_profile_description_round_trip():
    p = gk.StepperParams.fromStepTime(0.5 * DEG, 1.0)
    prof = gk.StepperProfile(p, 0.0)
    prof.command(4, 0)
    prof.command(-2, SEC + SEC // 2)  # pending until 2 s
    m = prof.describe(SEC + SEC // 2)
    assert (m.stepsRemaining, m.stepsPending, m.moving) == (1, -2, True)
    assert gk.motionEndTime(m) == 4 * SEC
    k = gk.evaluateMotion(m, 3 * SEC + SEC // 4)
    assert k.theta == pytest.approx(prof.evaluate(3 * SEC + SEC // 4).theta, abs=kTolSameEvaluation)
    stop = gk.stopIfCommandedAt(m, SEC + SEC // 2)
    assert stop.time == 2 * SEC and stop.stepPosition == 2
    payload = gk.toProfilePayload(m)
    assert isinstance(payload, gk.StepperMotorProfileMsgPayload)
    assert (payload.stepsRemaining, payload.stepsPending) == (1, -2)
    assert gk.motionFromPayload(payload).stepsRemaining == 1
    with pytest.raises(ValueError, match="precedes stepStartTime"):
        gk.evaluateMotion(m, 0)


# ---- StepperMotor through the scheduler ---------------------------------------------------------

def test_motor_through_the_scheduler_matches_the_profile():
    sim = gk.SimBaseClass()
    proc = sim.CreateNewProcess("proc", 1)
    proc.addTask(sim.CreateNewTask("task", macros.sec2nano(0.07)), 1)
    motor = make_motor(step_deg=0.1, theta0=10 * DEG)
    motor.config.thetaDDotMax = 0.0
    motor.config.stepTime = 0.3
    cmd = gk.MotorStepCommandMsg().write(gk.MotorStepCommandMsgPayload(stepsCommanded=10))
    motor.motorStepCommandInMsg.subscribeTo(cmd)
    rec = motor.stepperMotorOutMsg.recorder()
    prof_rec = motor.stepperMotorProfileOutMsg.recorder()
    sim.AddModelToTask("task", motor, 2)
    sim.AddModelToTask("task", rec, 1)
    sim.AddModelToTask("task", prof_rec, 1)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(0.49))
    sim.ExecuteSimulation()
    # Seen at the 0.56 s tick, inside step 1: the new command starts at 0.6 s exactly.
    cmd.write(gk.MotorStepCommandMsgPayload(stepsCommanded=-7), macros.sec2nano(0.49))
    sim.ConfigureStopTime(macros.sec2nano(4.0))
    sim.ExecuteSimulation()
    assert motor.profile.runs[-1].start == macros.sec2nano(0.6)
    times = rec.times()
    np.testing.assert_array_equal(times, macros.sec2nano(0.07) * np.arange(len(times)))
    assert rec.theta.dtype == np.float64 and rec.theta.shape == (len(times),)
    # Recorded outputs are the profile's analytic values at the ticks (history before the last
    # update is discarded by the module).
    expected = motor.profile.evaluateMany(times[-1:])
    np.testing.assert_array_equal(rec.theta[-1:], expected["theta"])
    with pytest.raises(ValueError, match="precedes the history kept"):
        motor.profile.evaluate(0)
    assert rec.theta[-1] == pytest.approx(10 * DEG - 5 * 0.1 * DEG, abs=kTolClosedForm)
    assert rec.stepsCommanded[-1] == -7 and rec.stepCount[-1] == -7
    assert prof_rec.stepPosition[-1] == -5 and prof_rec.moving[-1] == 0
    assert prof_rec.stepDuration[0] == macros.sec2nano(0.3)


def test_a_time_tagged_command_starts_at_its_tag_between_ticks():
    """A command written for a later time (issue 23) arrives then exactly: described from the
    first tick as the pending steps (stepsPendingStart), started between two ticks."""
    sim = gk.SimBaseClass()
    proc = sim.CreateNewProcess("proc", 1)
    proc.addTask(sim.CreateNewTask("task", macros.sec2nano(0.1)), 1)
    motor = make_motor(step_deg=0.5, theta0=1 * DEG)
    tag = 12345678  # [ns] between the 0 and 0.1 s ticks
    cmd = gk.MotorStepCommandMsg().write(gk.MotorStepCommandMsgPayload(stepsCommanded=2), tag)
    motor.motorStepCommandInMsg.subscribeTo(cmd)
    prof_rec = motor.stepperMotorProfileOutMsg.recorder()
    sim.AddModelToTask("task", motor, 2)
    sim.AddModelToTask("task", prof_rec, 1)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(0)
    sim.ExecuteSimulation()
    m = motor.profile.describe(0)
    assert (m.stepsRemaining, m.stepsPending, m.stepsPendingStart) == (0, 2, tag)
    assert prof_rec.stepsPendingStart[-1] == tag
    assert motor.profile.waitingAt(0) and not motor.profile.waitingAt(tag)
    # The first step's switch, half a step on (Eq. 4a): the closed form.
    half = gk.evaluateMotion(m, tag + SEC // 2)
    assert half.theta == pytest.approx(1 * DEG + 0.25 * DEG, abs=kTolClosedForm)
    assert gk.evaluateMotion(m, tag, gk.Limit.kLeft).thetaDDot == 0.0
    sim.ConfigureStopTime(macros.sec2nano(3.0))
    sim.ExecuteSimulation()
    assert motor.profile.runs[-1].start == tag
    assert motor.stepperMotorOutMsg.read().theta == pytest.approx(2 * DEG, abs=kTolClosedForm)


def test_schedule_withdraws_a_waiting_command_and_names_bad_input():
    p = gk.StepperParams.fromStepTime(0.5 * DEG, 1.0)
    a, b = gk.StepperProfile(p, 0.0), gk.StepperProfile(p, 0.0)
    a.schedule(5, 0, 3 * SEC)
    a.schedule(-2, SEC, SEC + 7)  # withdraws the 5 waiting steps
    b.schedule(-2, SEC, SEC + 7)
    t = np.arange(SEC, 6 * SEC, SEC // 8, dtype=np.uint64)
    np.testing.assert_array_equal(a.evaluateMany(t)["theta"], b.evaluateMany(t)["theta"])
    with pytest.raises(ValueError, match="must not precede the time the command is known"):
        a.schedule(1, 2 * SEC, SEC)
    with pytest.raises(ValueError, match="in time order"):
        a.schedule(1, 0, 0)


def test_motor_errors_and_config_surface():
    motor = make_motor("m1")
    with pytest.raises(RuntimeError, match=r"m1\.motorStepCommandInMsg is not connected"):
        motor.Reset(0)
    motor.motorStepCommandInMsg.subscribeTo(gk.MotorStepCommandMsg())
    motor.config.stepTime = 1.0  # both set
    with pytest.raises(ValueError, match="m1 config: set exactly one of stepTime"):
        motor.Reset(0)
    motor.config.stepTime = 0.0
    motor.Reset(0)
    assert motor.params.stepNanos == SEC
    motor.config.stepAngle = 1.0  # read-only after Reset
    with pytest.raises(RuntimeError, match="config changed after Reset"):
        motor.UpdateState(0)
    with pytest.raises(AttributeError):
        motor.config.stepangle = 0.1  # a typo is not a new attribute
    with pytest.raises(AttributeError):
        motor.stepAngle = 0.1
    cfg = gk.StepperMotor.Config()
    cfg.stepAngle = 0.25
    motor.config = cfg
    assert motor.config.stepAngle == 0.25


def test_ports_and_profile_keep_the_motor_alive():
    motor = make_motor()
    motor.motorStepCommandInMsg.subscribeTo(
        gk.MotorStepCommandMsg().write(gk.MotorStepCommandMsgPayload(stepsCommanded=2)))
    motor.Reset(0)
    motor.UpdateState(0)
    out = motor.stepperMotorOutMsg
    prof = motor.profile
    del motor
    gc.collect()
    assert out.read().stepsCommanded == 2
    assert prof.evaluate(2 * SEC).theta == 2 * (0.5 * DEG)


# ---- StepController ---------------------------------------------------------------------------------

def make_chain(task_s=0.1, step_deg=0.5, accel_deg_s2=2.0):
    sim = gk.SimBaseClass()
    proc = sim.CreateNewProcess("proc", 1)
    proc.addTask(sim.CreateNewTask("task", macros.sec2nano(task_s)), 1)
    ctrl = gk.StepController()
    ctrl.ModelTag = "ctrl"
    m1, m2 = make_motor("m1", step_deg, accel_deg_s2), make_motor("m2", step_deg, accel_deg_s2)
    m1.motorStepCommandInMsg.subscribeTo(ctrl.motor1StepCommandOutMsg)
    m2.motorStepCommandInMsg.subscribeTo(ctrl.motor2StepCommandOutMsg)
    ctrl.motor1ProfileInMsg.subscribeTo(m1.stepperMotorProfileOutMsg)
    ctrl.motor2ProfileInMsg.subscribeTo(m2.stepperMotorProfileOutMsg)
    sim.AddModelToTask("task", ctrl, 30)
    sim.AddModelToTask("task", m1, 20)
    sim.AddModelToTask("task", m2, 19)
    return sim, ctrl, m1, m2


def test_controller_request_message_from_python():
    sim, ctrl, m1, m2 = make_chain()
    req = gk.MotorStepCountsMsg().write(gk.MotorStepCountsMsgPayload(motor1Steps=3, motor2Steps=-2))
    ctrl.stepCountsInMsg.subscribeTo(req)
    ctrl.config.firstMotor = 2
    rec2 = m2.stepperMotorProfileOutMsg.recorder()
    sim.AddModelToTask("task", rec2, 1)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(8.0))
    sim.ExecuteSimulation()
    # Motor 2 first (0..2 s), then motor 1 (2..5 s), no gap.
    assert m2.profile.motionEndTime() == 2 * SEC
    assert m1.profile.runs[-1].start == 2 * SEC
    assert m1.stepperMotorOutMsg.read().theta == pytest.approx(1.5 * DEG, abs=kTolClosedForm)
    assert m2.stepperMotorOutMsg.read().theta == pytest.approx(-1.0 * DEG, abs=kTolClosedForm)
    state = ctrl.state
    assert state.phase == gk.StepController.Phase.kIdle
    assert list(state.steps) == [3, -2] and state.commandsWritten == 2
    assert rec2.moving.max() == 1 and rec2.moving[-1] == 0


def test_controller_config_errors():
    sim, ctrl, m1, m2 = make_chain()
    ctrl.config.firstMotor = 0
    with pytest.raises(ValueError, match="firstMotor must be 1 or 2"):
        sim.InitializeSimulation()
    lone = gk.StepController()
    lone.ModelTag = "lone"
    with pytest.raises(RuntimeError, match=r"lone\.motor1ProfileInMsg"):
        lone.Reset(0)


def test_controller_tip_tilt_mode_with_a_python_table():
    nodes = np.arange(0.0, 20.1, 2.0)  # [deg]
    tip = 10.0 - 0.8 * np.repeat(nodes[:, None], len(nodes), axis=1)
    tilt = 0.5 * np.repeat(nodes[None, :], len(nodes), axis=0)
    table = gk.LookupTable.fromGrid(nodes, nodes, tip, tilt)
    sim, ctrl, m1, m2 = make_chain()
    ref_msg = gk.GimbalTipTiltRefMsg()
    ctrl.tipTiltRefInMsg.subscribeTo(ref_msg)
    with pytest.raises(ValueError, match="table must be set"):
        sim.InitializeSimulation()
    ctrl.config.table = table  # copied into the config
    ctrl.config.stepAngle = 0.5 * DEG
    assert ctrl.config.table.tipTilt(0.0, 0.0)[0] == pytest.approx(10.0 * DEG)
    tip_ref, tilt_ref = table.tipTilt(6.0 * DEG, 3.5 * DEG)
    ref_msg.write(gk.GimbalTipTiltRefMsgPayload(tipRef=tip_ref, tiltRef=tilt_ref))
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(25.0))
    sim.ExecuteSimulation()
    sol = ctrl.state.solution
    assert ctrl.state.hasSolution and (sol.steps1, sol.steps2) == (12, 7)
    assert sol.pointingResidual < kTolPointing
    assert m1.stepperMotorOutMsg.read().theta == pytest.approx(6.0 * DEG, abs=kTolClosedForm)
    assert m2.stepperMotorOutMsg.read().theta == pytest.approx(3.5 * DEG, abs=kTolClosedForm)
    assert m2.profile.runs[-1].start == m1.profile.motionEndTime() == 12 * SEC
