"""Both motors at once (issue 14): the scenario in table kinematics with order = "simultaneous",
its config keys, the motor torques and power, and the table-kinematics core from Python."""
import math
from pathlib import Path

import numpy as np
import pytest

import gimbalkit as gk
from gimbalkit.config import ConfigError, load_config, parse_config
from gimbalkit.scenario import EXTRA_COLUMNS, run_scenario
from run_support import cli_run

ROOT = Path(__file__).resolve().parents[2]
SIMULTANEOUS_CONFIG = ROOT / "scenarios" / "gimbalThrusterPointingSimultaneous.toml"
kTolClosedForm = 1e-12
kTolMomentumRel = 1e-11  # momentum drift relative to the momentum the hub exchanges
kTolPowerRel = 1e-12  # motor power vs joint power, relative to the peak


@pytest.fixture(scope="module")
def simultaneous_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("simultaneous")
    return out, cli_run(SIMULTANEOUS_CONFIG, out)[1]


def test_the_paper_maneuver_together_ends_at_256_s_at_the_tables_128_128(simultaneous_run):
    _, d = simultaneous_run
    t = d["time_s"]
    moving1 = t[d["motor1_thetaDot_deg_s"] != 0.0]
    moving2 = t[d["motor2_thetaDot_deg_s"] != 0.0]
    assert moving1[0] == moving2[0] == pytest.approx(0.1)  # both from the start
    assert moving1[-1] == moving2[-1] == pytest.approx(255.9)
    at256 = int(np.argmin(np.abs(t - 256.0)))
    assert d["motor1_theta_deg"][at256] == pytest.approx(128.0, abs=kTolClosedForm)
    assert d["motor2_theta_deg"][at256] == pytest.approx(128.0, abs=kTolClosedForm)
    table = gk.defaultTable()
    sigma = table.mrp(math.radians(128.0), math.radians(128.0))
    for i in range(3):
        assert d[f"sigma_PM_{i + 1}"][at256] == pytest.approx(sigma[i], abs=kTolClosedForm)
        assert d[f"omega_PM_P_{i + 1}"][-1] == 0.0
    tip, tilt = np.degrees(table.tipTilt(math.radians(128.0), math.radians(128.0)))
    assert d["tip_deg"][-1] == pytest.approx(tip, abs=1e-9)
    assert d["tilt_deg"][-1] == pytest.approx(tilt, abs=1e-9)


def test_the_simultaneous_path_is_not_the_sequential_one(simultaneous_run):
    # Fig. 9a: together the motors keep the tilt near 0 on the default table; motor 1 alone
    # (the paper's order) takes it to 29.9 deg.
    _, d = simultaneous_run
    assert np.max(np.abs(d["tilt_deg"])) < 1.0
    assert d["tip_deg"][0] == pytest.approx(25.0, abs=kTolClosedForm)


def test_momentum_is_conserved_free_hub(simultaneous_run):
    _, d = simultaneous_run
    H = np.column_stack([d[f"H_N_{i}"] for i in (1, 2, 3)])
    P = np.column_stack([d[f"P_N_{i}"] for i in (1, 2, 3)])
    w = np.column_stack([d[f"omega_BN_B_{i}"] for i in (1, 2, 3)])
    exchanged = np.max(np.linalg.norm(w @ np.diag([900.0, 800.0, 600.0]), axis=1))
    assert exchanged > 1e-3  # the hub turns: the test can fail
    assert np.max(np.linalg.norm(H - H[0], axis=1)) <= kTolMomentumRel * exchanged
    assert np.max(np.linalg.norm(P - P[0], axis=1)) <= 1e-13


def test_motor_torques_and_power(simultaneous_run):
    out, d = simultaneous_run
    for name in ("motor1_torque_Nm", "motor2_torque_Nm", "motor_power_W", "joint_power_W"):
        assert name in EXTRA_COLUMNS
    power, joint = d["motor_power_W"], d["joint_power_W"]
    peak = np.max(np.abs(joint))
    assert peak > 0.0
    assert np.max(np.abs(power - joint)) <= kTolPowerRel * peak
    # tau1 thetaDot1 + tau2 thetaDot2 from the columns themselves.
    rates = [np.radians(d[f"motor{k}_thetaDot_deg_s"]) for k in (1, 2)]
    tau = [d[f"motor{k}_torque_Nm"] for k in (1, 2)]
    assert np.max(np.abs(tau[0] * rates[0] + tau[1] * rates[1] - joint)) <= kTolPowerRel * peak
    assert np.max(np.abs(tau[0])) > 0.0 and np.max(np.abs(tau[1])) > 0.0
    assert (out / "motor_torques.png").is_file()
    assert (out / "fig9a_tip_tilt.png").is_file()


def test_sequential_default_reports_the_moving_motors_torque():
    cfg = parse_config({"command": {"steps": [6, 4]}, "simulation": {"stop_time_s": 12.0}})
    d = run_scenario(cfg, None, plots=False).data
    rates = [np.radians(d[f"motor{k}_thetaDot_deg_s"]) for k in (1, 2)]
    power = d["motor1_torque_Nm"] * rates[0] + d["motor2_torque_Nm"] * rates[1]
    peak = np.max(np.abs(d["joint_power_W"]))
    assert peak > 0.0
    assert np.max(np.abs(power - d["joint_power_W"])) <= kTolPowerRel * peak
    # One motor at a time: while motor 1 steps, motor 2 has no column in the step geodesic.
    first = d["time_s"] < 6.0
    assert np.all(d["motor2_torque_Nm"][first] == 0.0)


def test_simultaneous_needs_the_table_kinematics_and_says_so(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text('[motors]\norder = "simultaneous"\n')
    with pytest.raises(ConfigError, match=r'kinematics = "table"'):
        load_config(cfg)
    with pytest.raises(ConfigError, match=r"\[motors\] order"):
        parse_config({"motors": {"order": "together"}, "gimbal": {"kinematics": "table"}})
    with pytest.raises(ConfigError, match=r"\[gimbal\] kinematics"):
        parse_config({"gimbal": {"kinematics": "slerp"}})
    ok = parse_config({"motors": {"order": "simultaneous"}, "gimbal": {"kinematics": "table"}})
    assert ok.motors.order == "simultaneous" and ok.motors.simultaneous
    assert ok.gimbal.kinematics == "table"


def test_tip_tilt_command_simultaneously():
    cfg = parse_config({"motors": {"order": "simultaneous"}, "gimbal": {"kinematics": "table"},
                        "command": {"tip_tilt_deg": [-10.0, 5.0]}})
    res = run_scenario(cfg, None, plots=False)
    d = res.data
    assert res.steps[0] > 0 and res.steps[1] > 0
    assert d["tip_deg"][-1] == pytest.approx(-10.0, abs=0.5)
    assert d["tilt_deg"][-1] == pytest.approx(5.0, abs=0.5)
    t = d["time_s"]
    assert t[d["motor1_thetaDot_deg_s"] != 0.0][0] == t[d["motor2_thetaDot_deg_s"] != 0.0][0]


def test_core_from_python():
    table = gk.defaultTable()
    m1, m2 = gk.StepperMotion(), gk.StepperMotion()
    for m, n in ((m1, 10), (m2, 7)):
        m.stepDuration, m.stepAngle, m.stepsRemaining, m.moving = 10**9, math.radians(0.5), n, True
    g = gk.evaluateGimbalMotion(table, gk.GimbalKinematics.kTable, m1, m2, 2_300_000_000)
    omega = g.J1_P * g.motors.thetaDot[0] + g.J2_P * g.motors.thetaDot[1]
    assert np.allclose(omega, g.rotation.omega_PM_P, atol=kTolClosedForm)
    assert np.allclose(g.rotation.dcm_PM, table.dcm(*g.motors.theta), atol=1e-13)
    with pytest.raises(ValueError, match="kTable"):
        gk.evaluateGimbalMotion(table, gk.GimbalKinematics.kStepGeodesic, m1, m2, 0)
    c = gk.stepNodeCrossings([0.0, math.radians(1.0)], math.radians(0.7), math.radians(1.3),
                             10**9)
    assert len(c) == 1 and c[0].tau == pytest.approx(math.sqrt(0.3 / 1.2), abs=kTolClosedForm)
