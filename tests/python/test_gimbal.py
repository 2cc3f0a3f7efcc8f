"""Bindings of the gimbal component: lookup table (numpy in/out, options, warnings, errors),
inverse lookup, the profile core and the GimbalProfiler module in a Basilisk-shaped run."""
import os
import warnings

import numpy as np
import pytest

import gimbalkit as gk
from gimbalkit import macros

D2R = macros.D2R
TABLES = os.path.join(os.path.dirname(__file__), "..", "data", "tables")
KTOL_PROFILE = 1e-14  # profile payload vs the core at the same time
KTOL_INVERSE = 1e-9  # [rad] motor angles solved by the inverse lookup
KTOL_SAME = 1e-15  # [rad] the same evaluation through two APIs


def corpus_grid():
    m1 = np.array([0.0, 2.0, 4.0])
    m2 = np.array([0.0, 3.0, 6.0])
    a, b = np.meshgrid(m1, m2, indexing="ij")
    return m1, m2, 20 - 1.5 * a + 0.25 * b, -5 + 0.5 * a + 2 * b


@pytest.fixture(scope="module")
def table():
    return gk.defaultTable()


# ---- table ------------------------------------------------------------------------------------

def test_default_table_is_packaged_and_numpy(table):
    assert os.path.isfile(gk.defaultTablePath())
    assert table.source == gk.defaultTablePath()
    assert isinstance(table.motor1Nodes, np.ndarray) and table.motor1Nodes.shape == (65,)
    assert table.tipGrid.shape == (65, 65) and table.tiltGrid.dtype == np.float64
    np.testing.assert_array_equal(table.motor2Nodes, np.arange(0, 129, 2.0) * (np.pi / 180))
    tt = table.tipTilt(0.0, 0.0)
    assert isinstance(tt, np.ndarray) and tt.shape == (2,)
    assert tt[0] == 25.0 * (np.pi / 180) and tt[1] == 0.0
    assert table.dcm(0.1, 0.2).shape == (3, 3)
    assert table.mrp(0.1, 0.2).shape == (3,)
    many = table.tipTiltMany(np.linspace(0, 2, 7), np.full(7, 0.5))
    assert many.shape == (7, 2)
    np.testing.assert_array_equal(many[3], table.tipTilt(1.0, 0.5))
    poly = table.reachableBoundary()
    assert poly.shape == (256, 2)
    assert table.inReachableSet(0.0, 0.0) and not table.inReachableSet(0.5, 0.0)


def test_from_grid_rows_and_file_agree():
    m1, m2, tip, tilt = corpus_grid()
    grid = gk.LookupTable.fromGrid(m1, m2, tip, tilt)
    rows = np.column_stack([np.repeat(m1, 3), np.tile(m2, 3), tip.ravel(), tilt.ravel()])
    long = gk.LookupTable.fromRows(rows)
    f = gk.LookupTable.fromFile(os.path.join(TABLES, "bom_crlf_m1m2g1g2.csv"))
    for t in (grid, long, f):
        np.testing.assert_array_equal(t.tipGrid, tip * (np.pi / 180))
    np.testing.assert_array_equal(grid.dcm(0.03, 0.05), f.dcm(0.03, 0.05))
    with pytest.raises(ValueError, match=r"tip_deg must have shape \(3, 3\)"):
        gk.LookupTable.fromGrid(m1, m2, tip[:2], tilt)
    with pytest.raises(ValueError, match=r"rows\[2\]: column 2 \(tip\) is nan"):
        bad = rows.copy()
        bad[2, 2] = np.nan
        gk.LookupTable.fromRows(bad)


def test_options_columns_sequence_and_clamp():
    path = os.path.join(TABLES, "extra_columns.csv")
    with pytest.raises(ValueError, match=r"extra_columns.csv:1: no header column is a known name"):
        gk.LookupTable.fromFile(path)
    by_name = gk.LookupTable.fromFile(path, columns={"motor1": "A", "motor2": "b", "tip": "C",
                                                     "tilt": "D"})
    by_index = gk.LookupTable.fromFile(path, columns={"motor1": 1, "motor2": 2, "tip": 3,
                                                      "tilt": 4})
    np.testing.assert_array_equal(by_name.tipGrid, by_index.tipGrid)
    with pytest.raises(ValueError, match="unknown role 'yaw'"):
        gk.LookupTable.fromFile(path, columns={"yaw": 1})
    with pytest.raises(ValueError, match="column name"):
        gk.LookupTable.fromFile(path, columns={"tip": 1.5})
    m1, m2, tip, tilt = corpus_grid()
    t13 = gk.LookupTable.fromGrid(m1, m2, tip, tilt, eulerI=1, eulerJ=3)
    assert (t13.eulerI, t13.eulerJ) == (1, 3)
    np.testing.assert_array_equal(t13.dcm(0.0, 0.0), gk.euler2ToDcm(1, 3, 20 * D2R, -5 * D2R))
    with pytest.raises(ValueError, match="eulerI != eulerJ"):
        gk.LookupTable.fromGrid(m1, m2, tip, tilt, eulerI=2, eulerJ=2)
    with pytest.raises(ValueError, match=r"theta1 = -1 rad .* outside the table's range"):
        t13.tipTilt(-1.0, 0.0)
    clamped = gk.LookupTable.fromGrid(m1, m2, tip, tilt, clamp=True)
    assert clamped.clamps
    np.testing.assert_array_equal(clamped.tipTilt(-1.0, 0.0), clamped.tipTilt(0.0, 0.0))
    assert gk.normalizeColumnName("Motor 1 Angle (deg)") == "motor1angle"
    assert "theta1" in gk.tableColumnAliases()["motor1"]


def test_repeated_rows_warn_and_bad_files_raise_with_file_and_line():
    path = os.path.join(TABLES, "duplicate_rows.csv")
    with pytest.warns(UserWarning) as caught:
        t = gk.LookupTable.fromFile(path)
    messages = [str(w.message) for w in caught]
    assert len(messages) == 1 and messages == list(t.warnings)  # one warning for both repeats
    assert "duplicate_rows.csv:7: row (2, 3) deg repeats" in messages[0]
    assert "the last at " in messages[0] and messages[0].endswith("duplicate_rows.csv:12)")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(UserWarning):
            gk.LookupTable.fromFile(path)
    with pytest.raises(ValueError, match=r"missing_node.csv:6: missing grid node \(2, 3\) deg"):
        gk.LookupTable.fromFile(os.path.join(TABLES, "bad", "missing_node.csv"))
    with pytest.raises(ValueError, match=r"<mem>:2: rows must be sorted"):
        gk.LookupTable.fromCsvText("0,0,1,1\n1,1,1,1\n0,1,1,1\n1,0,1,1\n", "<mem>")


def test_inverse_lookup(table):
    ref = table.tipTilt(40.3 * D2R, 77.1 * D2R)
    theta = gk.motorAnglesForTipTilt(table, ref[0], ref[1])
    np.testing.assert_allclose(theta, [40.3 * D2R, 77.1 * D2R], atol=KTOL_INVERSE)
    s = gk.stepCountsForTipTilt(table, ref[0], ref[1], 0.0, 0.0, 0.5 * D2R)
    assert (s.steps1, s.steps2) == (81, 154)
    assert s.tipResidual == s.tipReached - ref[0]
    assert 0.0 < s.pointingResidual < 0.5 * D2R
    with pytest.raises(ValueError, match="outside the reachable set"):
        gk.motorAnglesForTipTilt(table, 40 * D2R, 0.0)


# ---- profile core -----------------------------------------------------------------------------

def test_core_evaluates_numpy_times(table):
    sec = 1_000_000_000
    m1 = gk.StepperMotion(moving=True, stepStartTime=0, stepDuration=sec, thetaStepStart=0.0,
                          stepAngle=0.5 * D2R, stepsRemaining=4)
    m2 = gk.StepperMotion(thetaStepStart=10 * D2R)
    g = gk.evaluateGimbal(table, m1, m2, 1_250_000_000)
    assert g.movingMotor == 1 and g.rotation.omega_PM_P.shape == (3,)
    out = gk.evaluateGimbalMany(table, m1, m2, np.arange(9, dtype=np.uint64) * (sec // 2))
    assert out["sigma_PM"].shape == (9, 3) and out["tipTilt"].shape == (9, 4)
    np.testing.assert_array_equal(out["sigma_PM"][4], gk.evaluateGimbal(table, m1, m2, 2 * sec).rotation.sigma_PM)
    np.testing.assert_allclose(out["theta"][-1], [2 * D2R, 10 * D2R], rtol=0, atol=KTOL_SAME)
    steps = gk.gimbalStepsInWindow(table, m1, m2, sec // 2, 5 * sec // 2)
    assert [s.step.index for s in steps] == [0, 1, 2]
    assert [s.step.t0 for s in steps] == [0, sec, 2 * sec]
    limits = gk.TipTiltLimits(tiltMin=-1 * D2R)  # motor 2 at 10 deg tilts by about -1.8 deg
    assert "at the start" in gk.findLimitViolation(table, m1, m2, limits)
    assert gk.findLimitViolation(table, m1, m2, gk.TipTiltLimits()) is None
    with pytest.raises(ValueError, match="must not exceed"):
        gk.TipTiltLimits(tipMin=1.0, tipMax=0.0)
    with pytest.raises(ValueError, match="sequential actuation"):
        gk.evaluateGimbal(table, m1, gk.StepperMotion(moving=True, stepDuration=sec, stepAngle=0.01,
                                                      stepsRemaining=2), sec // 2)
    with pytest.raises(TypeError):  # time is integer ns, never seconds
        gk.evaluateGimbal(table, m1, m2, 1.25)


# ---- module -----------------------------------------------------------------------------------

def build_sim(table, limits=None, action=None, horizon=1.0):
    sim = gk.SimBaseClass()
    proc = sim.CreateNewProcess("proc", 1)
    proc.addTask(sim.CreateNewTask("task", macros.sec2nano(0.5)), 1)
    motors, cmds = [], []
    for k in (1, 2):
        motor = gk.StepperMotor()
        motor.ModelTag = "motor%d" % k
        motor.config.stepAngle = 0.5 * D2R
        motor.config.stepTime = 1.0
        cmd = gk.MotorStepCommandMsg()
        motor.motorStepCommandInMsg.subscribeTo(cmd)
        sim.AddModelToTask("task", motor, 10)
        motors.append(motor)
        cmds.append(cmd)
    prof = gk.GimbalProfiler()
    prof.ModelTag = "gimbal"
    prof.config.table = table
    prof.config.profileHorizon = horizon
    if limits is not None:
        prof.config.limits = limits
    if action is not None:
        prof.config.limitAction = action
    prof.motor1ProfileInMsg.subscribeTo(motors[0].stepperMotorProfileOutMsg)
    prof.motor2ProfileInMsg.subscribeTo(motors[1].stepperMotorProfileOutMsg)
    prof.motor1InMsg.subscribeTo(motors[0].stepperMotorOutMsg)
    prof.motor2InMsg.subscribeTo(motors[1].stepperMotorOutMsg)
    sim.AddModelToTask("task", prof, 5)
    return sim, motors, cmds, prof


def test_profiler_in_a_simulation(table):
    sim, motors, cmds, prof = build_sim(table)
    rec = prof.gimbalAnglesOutMsg.recorder()
    rot = prof.prescribedRotationOutMsg.recorder()
    sim.AddModelToTask("task", rec, 1)
    sim.AddModelToTask("task", rot, 1)
    cmds[0].write(gk.MotorStepCommandMsgPayload(stepsCommanded=8))
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(6.0))
    sim.ExecuteSimulation()
    assert rec.tip.shape == (13,) and rot.sigma_PM.shape == (13, 3)
    assert rec.tip[0] == 25 * (np.pi / 180)
    # Outputs equal the core evaluated on the motor's description.
    m1 = gk.motionFromPayload(motors[0].stepperMotorProfileOutMsg.read())
    m2 = gk.motionFromPayload(motors[1].stepperMotorProfileOutMsg.read())
    g = gk.evaluateGimbal(table, m1, m2, macros.sec2nano(6.0))
    np.testing.assert_array_equal(rot.sigma_PM[-1], g.rotation.sigma_PM)
    assert rec.tipDot[-1] == g.tipDot
    # The analytic profile message evaluates anywhere in its window.
    payload = prof.prescribedRotationProfileOutMsg.read()
    assert payload.numSegments == 2
    for t in (6.0, 6.3, 6.5, 7.0):
        p = gk.evaluatePrescribedProfile(payload, t)
        c = gk.evaluateGimbal(table, m1, m2, macros.sec2nano(t))
        np.testing.assert_allclose(p.dcm_PM, c.rotation.dcm_PM, rtol=0, atol=KTOL_PROFILE)
    assert gk.profileBreakpoints(payload, 6.0, 7.0) == [6.5]
    with pytest.raises(ValueError, match="outside the profile's window"):
        gk.evaluatePrescribedProfile(payload, 7.5)
    st = prof.state
    assert st.limitViolationCount == 0 and st.output.movingMotor == 1
    np.testing.assert_array_equal(prof.prescribedTranslationOutMsg.read().r_PM_M, np.zeros(3))


def test_profiler_limits_reject_or_flag(table):
    limits = gk.TipTiltLimits(tiltMax=5 * D2R)  # 40 deg of motor 1 tilts by about 10 deg
    sim, motors, cmds, prof = build_sim(table, limits)
    cmds[0].write(gk.MotorStepCommandMsgPayload(stepsCommanded=80))
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(1.0))
    with pytest.raises(ValueError, match="rejected: tip/tilt .* leaves the limits"):
        sim.ExecuteSimulation()
    sim, motors, cmds, prof = build_sim(table, limits, gk.GimbalProfiler.LimitAction.kFlag)
    cmds[0].write(gk.MotorStepCommandMsgPayload(stepsCommanded=80))
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(3.0))
    sim.ExecuteSimulation()
    assert prof.state.limitViolationCount == 1
    assert "tilt" in prof.state.lastLimitViolation


def test_profiler_config_errors(table):
    prof = gk.GimbalProfiler()
    with pytest.raises(ValueError, match="table must be set"):
        prof.Reset(0)
    prof.config.table = table
    assert prof.config.table is table
    prof.config.profileHorizon = -1.0
    with pytest.raises(ValueError, match="profileHorizon must be finite and > 0"):
        prof.Reset(0)
    prof.config.profileHorizon = 1.0
    with pytest.raises(RuntimeError, match="motor1ProfileInMsg is not connected"):
        prof.Reset(0)
    with pytest.raises(AttributeError):
        prof.config.horizon = 2.0  # noqa: B018  (typo: no dynamic attributes)


# ---- motor-state input (kState) -----------------------------------------------------------------

KTOL_STATE_VS_PROFILE = 1e-12  # kState vs kProfile on steps inside one table cell (ERRATA 5)


def test_core_gimbal_from_motor_states(table):
    g = gk.gimbalFromMotorStates(table, 3.3 * D2R, 0.0, 0.0, 10 * D2R, -0.01, 0.02)
    assert g.movingMotor == 2 and g.rotation.omega_PM_P.shape == (3,)
    np.testing.assert_array_equal(g.rotation.dcm_PM, table.dcm(3.3 * D2R, 10 * D2R))
    w = gk.tableRateAxis(table, 2, 3.3 * D2R, 10 * D2R, -1)
    assert isinstance(w, np.ndarray) and w.shape == (3,)
    np.testing.assert_allclose(g.rotation.omega_PM_P, -0.01 * w, rtol=0, atol=KTOL_SAME)
    np.testing.assert_allclose(g.rotation.omegaPrime_PM_P, 0.02 * w, rtol=0, atol=KTOL_SAME)
    with pytest.raises(ValueError, match="thetaDDot1 .* must be finite, got nan"):
        gk.gimbalFromMotorStates(table, 0.1, 0.0, float("nan"), 0.2, 0.0, 0.0)
    with pytest.raises(ValueError, match="sequential actuation"):
        gk.gimbalFromMotorStates(table, 0.1, 0.01, 0.0, 0.2, 0.01, 0.0)
    with pytest.raises(ValueError, match="theta1 .* outside the table's range"):
        gk.gimbalFromMotorStates(table, 3.0, 0.0, 0.0, 0.2, 0.0, 0.0)
    clamped = gk.gimbalFromMotorStates(table, 3.0, 0.01, 0.0, 0.2, 0.0, 0.0, clampToTable=True)
    np.testing.assert_array_equal(clamped.rotation.omega_PM_P, np.zeros(3))
    assert "leaves the limits" in gk.findAngleLimitViolation(
        table, 0.0, 0.0, gk.TipTiltLimits(tipMax=10 * D2R), "here")
    assert gk.findAngleLimitViolation(table, 0.0, 0.0, gk.TipTiltLimits()) is None


def test_profiler_state_mode_matches_profile_mode(table):
    sim, motors, cmds, prof = build_sim(table)
    state = gk.GimbalProfiler()
    state.ModelTag = "gimbalFromStates"
    state.config.table = table
    state.config.motorInput = gk.GimbalProfiler.MotorInput.kState
    assert state.config.motorInput == gk.GimbalProfiler.MotorInput.kState
    state.motor1InMsg.subscribeTo(motors[0].stepperMotorOutMsg)
    state.motor2InMsg.subscribeTo(motors[1].stepperMotorOutMsg)
    sim.AddModelToTask("task", state, 5)
    recs = [p.prescribedRotationOutMsg.recorder() for p in (prof, state)]
    for r in recs:
        sim.AddModelToTask("task", r, 1)
    cmds[0].write(gk.MotorStepCommandMsgPayload(stepsCommanded=6))  # 0 -> 3 deg, motor 2 at 0
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(7.0))
    sim.ExecuteSimulation()
    a, b = recs
    assert b.sigma_PM.shape == (15, 3)
    for field in ("sigma_PM", "omega_PM_P", "omegaPrime_PM_P"):
        np.testing.assert_allclose(getattr(b, field), getattr(a, field), rtol=0,
                                   atol=KTOL_STATE_VS_PROFILE, err_msg=field)
    assert np.abs(b.omega_PM_P).max() > 0.0
    assert not state.prescribedRotationProfileOutMsg.isWritten()  # no analytic motion known
    assert state.state.output.theta1 == pytest.approx(3 * D2R, abs=KTOL_SAME)


def test_profiler_state_mode_errors(table):
    prof = gk.GimbalProfiler()
    prof.ModelTag = "gimbal"
    prof.config.table = table
    prof.config.motorInput = gk.GimbalProfiler.MotorInput.kState
    with pytest.raises(RuntimeError,
                       match=r"gimbal.motor1InMsg is not connected.*config.motorInput = kState"):
        prof.Reset(0)
    with pytest.raises(TypeError):
        prof.config.motorInput = "state"  # an enum, not a string
