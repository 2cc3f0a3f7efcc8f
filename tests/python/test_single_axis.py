"""Bindings of the single-axis stepper drive: the pure core (numpy in/out, closed forms, errors)
and the SingleAxisProfiler module in a Basilisk-shaped run (StepperMotor -> SingleAxisProfiler,
recorders, the profile payload against the core), config errors and the read-only config."""
import math

import numpy as np
import pytest

import gimbalkit as gk
from gimbalkit import macros

DEG = math.pi / 180.0
KTOL_CLOSED_FORM = 1e-12  # relative, the paper's Eqs. 2-5 / gearRatio written out here
KTOL_PROFILE = 1e-14  # profile payload vs the core at the same time
KTOL_ATTITUDE = 1e-14  # DCM entries, the same rotation two ways


def description(start_ns, duration_ns, theta0, step_angle, steps, pending=0):
    m = gk.StepperMotion()
    m.moving = steps > 0
    m.stepStartTime = start_ns
    m.stepDuration = duration_ns
    m.thetaStepStart = theta0
    m.stepAngle = step_angle
    m.stepsRemaining = steps
    m.stepsPending = pending
    return m


def closed_form(theta0, dtheta, duration_ns, tau_ns):
    """Eqs. 2-5 (ERRATA-corrected), right-hand limits, one step of dtheta from theta0."""
    d = duration_ns * 1e-9
    a = 4.0 * dtheta / d ** 2
    if tau_ns >= duration_ns:
        return theta0 + dtheta, 0.0, 0.0
    if 2 * tau_ns < duration_ns:
        t = tau_ns * 1e-9
        return theta0 + 0.5 * a * t * t, a * t, a
    r = (duration_ns - tau_ns) * 1e-9
    return theta0 + dtheta - 0.5 * a * r * r, a * r, -a


# ---- the core -----------------------------------------------------------------------------------

def test_drive_geometry_is_numpy_and_validated():
    drive = gk.SingleAxisDrive([0.0, 3.0, 4.0], 50.0, [0.1, 0.0, -0.2])
    assert isinstance(drive.hingeAxis_M, np.ndarray) and drive.hingeAxis_M.shape == (3,)
    np.testing.assert_array_equal(drive.hingeAxis_M, [0.0, 0.6, 0.8])
    np.testing.assert_allclose(drive.hingeAxis_P, drive.dcm_P0M @ drive.hingeAxis_M, atol=1e-15)
    np.testing.assert_array_equal(drive.motorAxis_P, drive.hingeAxis_P / 50.0)
    assert drive.gearRatio == 50.0
    with pytest.raises(ValueError, match=r"hingeAxis_M .*nonzero.*\[0, 0, 0\]"):
        gk.SingleAxisDrive([0.0, 0.0, 0.0], 1.0)
    for bad in (0.0, -1.0, math.inf, math.nan):
        with pytest.raises(ValueError, match="gearRatio"):
            gk.SingleAxisDrive([1.0, 0.0, 0.0], bad)
    with pytest.raises(ValueError, match="sigma_P0M"):
        gk.SingleAxisDrive([1.0, 0.0, 0.0], 1.0, [0.0, math.nan, 0.0])
    with pytest.raises(ValueError, match="thetaMin <= thetaMax"):
        gk.JointAngleLimits(thetaMin=1.0, thetaMax=0.0)
    lim = gk.JointAngleLimits(thetaMax=0.5)
    assert lim.thetaMin == -math.inf and lim.contains(0.4) and not lim.contains(0.6)


def test_evaluate_many_matches_the_scaled_closed_form():
    rng = np.random.default_rng(13)
    axis = rng.normal(size=3)
    gear = 37.5
    drive = gk.SingleAxisDrive(axis, gear, [0.2, -0.1, 0.3])
    start, d, step = 123456789, 733333337, 1.8 * DEG  # odd ns: the switch is between two ns
    motion = description(start, d, 0.25, -step, 12)
    t = np.sort(rng.integers(start, start + 13 * d, size=500, dtype=np.uint64))
    out = gk.evaluateSingleAxisMany(drive, motion, t)
    assert set(out) == {"theta", "sigma_PM", "omega_PM_P", "omegaPrime_PM_P"}
    assert out["theta"].shape == (500, 3) and out["sigma_PM"].shape == (500, 3)
    for i, ti in enumerate(t.tolist()):
        k = min((ti - start) // d, 12)
        ref = closed_form(0.25 - k * step, -step, d, ti - start - k * d) if k < 12 else (
            0.25 - 12 * step, 0.0, 0.0)
        want = np.asarray(ref) / gear
        np.testing.assert_allclose(out["theta"][i], want, rtol=KTOL_CLOSED_FORM,
                                   atol=KTOL_CLOSED_FORM)
        one = gk.evaluateSingleAxis(drive, motion, int(ti))
        assert one.theta == out["theta"][i, 0]
        np.testing.assert_array_equal(one.rotation.sigma_PM, out["sigma_PM"][i])
    # Rotation about the hinge: R(theta, h_P) [P0M], rates along h_P.
    s = gk.evaluateSingleAxis(drive, motion, start + d // 3)
    want = np.asarray(gk.principalRotationToDcm(drive.hingeAxis_P, s.theta)) @ drive.dcm_P0M
    assert np.abs(s.rotation.dcm_PM - want).max() <= KTOL_ATTITUDE
    np.testing.assert_array_equal(s.rotation.omega_PM_P, s.thetaDot * drive.hingeAxis_P)
    # Both limits at a step boundary: the acceleration jumps, theta and thetaDot do not.
    left = gk.evaluateSingleAxis(drive, motion, start + 3 * d, gk.Limit.kLeft)
    right = gk.evaluateSingleAxis(drive, motion, start + 3 * d, gk.Limit.kRight)
    assert left.theta == right.theta and left.thetaDot == right.thetaDot == 0.0
    assert left.thetaDDot == pytest.approx(-right.thetaDDot, rel=1e-15) and right.thetaDDot < 0
    with pytest.raises(TypeError):
        gk.evaluateSingleAxis(drive, motion, 1.5)  # time is integer ns


def test_steps_in_window_and_limit_finder():
    drive = gk.SingleAxisDrive([0.0, 0.0, 1.0], 10.0)
    d = 500000001
    motion = description(0, d, 0.0, 1.0 * DEG, 20, -30)
    steps = gk.singleAxisStepsInWindow(drive, motion, d // 2, 3 * d)
    assert [s.step.index for s in steps] == [0, 1, 2, 3]
    assert all(s.segment.phiRef == 1.0 * DEG / 10.0 for s in steps)
    np.testing.assert_array_equal(steps[2].segment.axis_P, drive.hingeAxis_P)
    assert steps[1].step.t0 == d and steps[1].segment.tf == d * 1e-9
    assert gk.findJointLimitViolation(drive, motion, 0, gk.JointAngleLimits()) is None
    msg = gk.findJointLimitViolation(drive, motion, 0, gk.JointAngleLimits(thetaMax=1.05 * DEG))
    assert msg is not None and "step 10 " in msg


def test_motor_state_gives_the_same_drive():
    drive = gk.SingleAxisDrive([1.0, 1.0, 0.0], 4.0)
    motion = description(0, 300000007, 0.1, 2.0 * DEG, 3)
    a = gk.evaluateSingleAxis(drive, motion, 100000000)
    b = gk.singleAxisFromMotorState(drive, a.motor.theta, a.motor.thetaDot, a.motor.thetaDDot)
    assert (a.theta, a.thetaDot, a.thetaDDot) == (b.theta, b.thetaDot, b.thetaDDot)
    with pytest.raises(ValueError, match="thetaDot must be finite"):
        gk.singleAxisFromMotorState(drive, 0.0, math.nan, 0.0)


# ---- the module ---------------------------------------------------------------------------------

def build(period_s=0.1, steps=24, horizon_s=None, input_mode=None):
    sim = gk.SimBaseClass()
    proc = sim.CreateNewProcess("proc", 1)
    proc.addTask(sim.CreateNewTask("task", macros.sec2nano(period_s)), 1)
    motor = gk.StepperMotor()
    motor.ModelTag = "arrayMotor"
    motor.config.stepAngle = 1.8 * DEG
    motor.config.stepTime = 0.4300000011
    motor.config.thetaInit = 5.0 * DEG
    cmd = gk.MotorStepCommandMsg().write(gk.MotorStepCommandMsgPayload(stepsCommanded=steps))
    motor.motorStepCommandInMsg.subscribeTo(cmd)
    drive = gk.SingleAxisProfiler()
    drive.ModelTag = "arrayDrive"
    drive.config.hingeAxis_M = np.array([1.0, -2.0, 0.5])
    drive.config.gearRatio = 80.0
    drive.config.sigma_P0M = np.array([0.05, 0.1, -0.2])
    drive.config.profileHorizon = period_s if horizon_s is None else horizon_s
    if input_mode is not None:
        drive.config.motorInput = input_mode
    drive.motorProfileInMsg.subscribeTo(motor.stepperMotorProfileOutMsg)
    drive.motorInMsg.subscribeTo(motor.stepperMotorOutMsg)
    sim.AddModelToTask("task", motor, 3)
    sim.AddModelToTask("task", drive, 2)
    return sim, motor, cmd, drive


def test_profiler_in_a_simulation():
    sim, motor, cmd, drive = build()
    joint = drive.hingedRigidBodyOutMsg.recorder()
    rot = drive.prescribedRotationOutMsg.recorder()
    mot = motor.stepperMotorOutMsg.recorder()
    desc = motor.stepperMotorProfileOutMsg.recorder()
    prof = drive.prescribedRotationProfileOutMsg.recorder()
    for r in (joint, rot, mot, desc, prof):
        sim.AddModelToTask("task", r, 1)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(12.0))
    sim.ExecuteSimulation()
    n = len(joint.times())
    assert n == 121 and joint.theta.shape == (n,) and rot.sigma_PM.shape == (n, 3)
    np.testing.assert_allclose(joint.theta, mot.theta / 80.0, rtol=0, atol=1e-15)
    np.testing.assert_allclose(joint.thetaDot, mot.thetaDot / 80.0, rtol=0, atol=1e-15)
    assert joint.theta[-1] == pytest.approx((5.0 + 24 * 1.8) * DEG / 80.0, abs=1e-15)
    d = drive.drive
    np.testing.assert_allclose(d.hingeAxis_M, np.array([1.0, -2.0, 0.5]) / math.sqrt(5.25),
                               atol=1e-16)
    # Each recorded sample against the core on the motor's description at that tick, and the
    # profile payload against the core inside its window.
    for i in (0, 7, 33, 60, 120):
        t = int(joint.times()[i])
        motion = gk.motionFromPayload(desc.sample(i))
        here = gk.evaluateSingleAxis(d, motion, t)
        assert joint.theta[i] == here.theta
        np.testing.assert_array_equal(rot.sigma_PM[i], here.rotation.sigma_PM)
        np.testing.assert_array_equal(rot.omegaPrime_PM_P[i], here.rotation.omegaPrime_PM_P)
        p = prof.sample(i)
        assert p.validFrom == t and p.validUntil == t + macros.sec2nano(0.1)
        for frac in (0.0, 0.37, 0.5, 1.0):
            tq = t + int(frac * 1e8)
            a = gk.evaluatePrescribedProfile(p, tq * 1e-9)
            c = gk.evaluateSingleAxis(d, motion, tq).rotation
            assert np.abs(np.asarray(a.dcm_PM) - c.dcm_PM).max() <= KTOL_PROFILE
            assert np.abs(np.asarray(a.omega_PM_P) - c.omega_PM_P).max() <= KTOL_PROFILE
            assert np.abs(np.asarray(a.omegaPrime_PM_P) - c.omegaPrime_PM_P).max() <= KTOL_PROFILE
    st = drive.state
    assert st.isReset and st.hasOutput and st.limitViolationCount == 0
    assert st.output.theta == joint.theta[-1]


def test_profile_segments_are_the_motors_steps():
    sim, motor, cmd, drive = build(steps=5)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(0.5))
    sim.ExecuteSimulation()
    p = drive.prescribedRotationProfileOutMsg.read()
    assert p.numSegments == 1
    seg = p.segments[0]
    assert seg.t0 == 430000001 and seg.tf == 2 * 430000001  # the motor's exact ns
    assert seg.phiRef == 1.8 * DEG / 80.0
    np.testing.assert_array_equal(seg.axis_P, drive.drive.hingeAxis_P)


def test_config_errors_name_the_value_and_config_is_read_only():
    sim, motor, cmd, drive = build()
    drive.config.hingeAxis_M = np.zeros(3)
    with pytest.raises(ValueError, match=r"arrayDrive config: hingeAxis_M.*\[0, 0, 0\]"):
        sim.InitializeSimulation()
    drive.config.hingeAxis_M = np.array([0.0, 0.0, 1.0])
    drive.config.gearRatio = -2.0
    with pytest.raises(ValueError, match="gearRatio.*-2"):
        sim.InitializeSimulation()
    drive.config.gearRatio = 2.0
    drive.config.profileHorizon = 0.05
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(0.3))
    with pytest.raises(ValueError, match="beyond the profileHorizon"):
        sim.ExecuteSimulation()
    sim, motor, cmd, drive = build()
    sim.InitializeSimulation()
    drive.config.gearRatio = 3.0
    sim.ConfigureStopTime(macros.sec2nano(0.3))
    with pytest.raises(RuntimeError, match="read-only"):
        sim.ExecuteSimulation()
    lone = gk.SingleAxisProfiler()
    lone.config.hingeAxis_M = np.array([1.0, 0.0, 0.0])
    with pytest.raises(RuntimeError, match="motorProfileInMsg"):
        lone.Reset(0)
    with pytest.raises(TypeError):
        lone.config.gearRatio = "fast"


def test_limits_reject_or_flag():
    sim, motor, cmd, drive = build(steps=40)
    drive.config.limits = gk.JointAngleLimits(thetaMax=30 * DEG / 80.0)  # 30 deg of motor
    with pytest.raises(ValueError, match=r"rejected: step 13 .*limits"):
        sim.InitializeSimulation()
        sim.ConfigureStopTime(macros.sec2nano(1.0))
        sim.ExecuteSimulation()
    sim, motor, cmd, drive = build(steps=40)
    drive.config.limits = gk.JointAngleLimits(thetaMax=30 * DEG / 80.0)
    drive.config.limitAction = gk.SingleAxisProfiler.LimitAction.kFlag
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(2.0))
    sim.ExecuteSimulation()
    assert drive.state.limitViolationCount == 1
    assert "step 13 " in drive.state.lastLimitViolation


def test_motor_state_input():
    sim, motor, cmd, drive = build(input_mode=gk.SingleAxisProfiler.MotorInput.kState)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(3.0))
    sim.ExecuteSimulation()
    assert not drive.prescribedRotationProfileOutMsg.isWritten()
    m = motor.stepperMotorOutMsg.read()
    j = drive.hingedRigidBodyOutMsg.read()
    assert j.theta == m.theta / 80.0 and j.thetaDot == m.thetaDot / 80.0
