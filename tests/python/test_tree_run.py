"""Runs of a tree of bodies (issues 13, 23) through run_scenario and the CLI: the shipped example,
a tree of one against the shorthand, the per-body columns (every body alike: "<name>_..."),
several gimbals, table kinematics on any body, momentum and the energy balance, and the run's own
checks on a tree."""
from pathlib import Path

import numpy as np
import pytest

from gimbalkit.config import ConfigError, load_config
from gimbalkit.scenario import CSV_COLUMNS, EXTRA_COLUMNS, run_scenario

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "scenarios" / "twoArraysAndGimbaledBoom.toml"

kTolMomentum = 1e-11  # relative to the momentum the bodies exchange with the hub
kTolEnergy = 1e-10    # energy balance residual relative to the work done
kTolSame = 1e-12      # tree of one vs shorthand, relative to each column's peak
kTolShifted = 1e-9    # a run shifted in time (integrated on other instants), relative to its turn

PLATFORM = """
[[body]]
name = "platform"
parent = "hub"
mass_kg = 50.0
inertia_kg_m2 = [[10.0, 0.0, 0.0], [0.0, 10.0, 0.0], [0.0, 0.0, 5.0]]
r_PcP_P_m = [0.01, -0.02, 0.3]
mount_position_m = [0.2, -0.1, -1.0]
mount_sigma = [0.05, -0.1, 0.2]
drive = "gimbal"
[body.motors]
step_angle_deg = 0.5
max_accel_deg_s2 = 2.0
initial_angles_deg = [10.0, 10.0]
[body.command]
steps = [6, -4]
[body.gimbal]
table = "default"
"""

SHORTHAND = """
[platform]
mass_kg = 50.0
inertia_kg_m2 = [[10.0, 0.0, 0.0], [0.0, 10.0, 0.0], [0.0, 0.0, 5.0]]
r_PcP_P_m = [0.01, -0.02, 0.3]
r_MB_B_m = [0.2, -0.1, -1.0]
sigma_MB = [0.05, -0.1, 0.2]
[motors]
step_angle_deg = 0.5
max_accel_deg_s2 = 2.0
initial_angles_deg = [10.0, 10.0]
[command]
steps = [6, -4]
[thruster]
thrust_N = 0.5
location_P_m = [0.0, 0.1, 0.5]
direction_P = [0.0, 0.0, 1.0]
"""

HUB = """
[hub]
mass_kg = 800.0
inertia_kg_m2 = [[900.0, 10.0, -5.0], [10.0, 800.0, 3.0], [-5.0, 3.0, 600.0]]
r_BcB_B_m = [0.05, -0.02, 0.1]
sigma_BN = [0.1, -0.2, 0.3]
omega_BN_B_rad_s = [0.001, -0.002, 0.0015]
"""

ARRAY = """
[[body]]
name = "{name}"
parent = "{parent}"
mass_kg = 15.0
inertia_kg_m2 = [[5.0, 0.1, 0.0], [0.1, 1.25, 0.0], [0.0, 0.0, 6.2]]
r_PcP_P_m = [0.1, 1.5, -0.05]
mount_position_m = [0.1, 1.2, 0.3]
mount_sigma = [0.2, 0.1, -0.3]
drive = "single_axis"
axis_M = [0.1, 1.0, 0.2]
gear_ratio = 20.0
step_angle_deg = 1.8
step_time_s = 0.25
steps = {steps}
start_time_s = {start}
"""


def write(tmp_path: Path, text: str, name: str = "tree.toml") -> Path:
    p = tmp_path / name
    p.write_text("[simulation]\ndynamics_step_s = 0.01\nprofiler_step_s = 0.1\n"
                 "output_step_s = 0.1\n" + text)
    return p


def test_the_shipped_example_runs_every_body_and_conserves_momentum_and_energy(tmp_path):
    r = run_scenario(EXAMPLE, tmp_path / "out", plots=True, quiet=True)
    d = r.data
    cfg = load_config(EXAMPLE)
    for b in cfg.bodies:
        for col in (f"{b.name}_sigma_PM_1", f"{b.name}_joint_force_M_3",
                    f"{b.name}_joint_torque_M_2", f"{b.name}_mountForce_B_1",
                    f"{b.name}_actuator_power_W"):
            assert col in d
    for b in ("array_plus_y", "array_minus_y"):  # the hinge torque and the motor's
        np.testing.assert_allclose(d[f"{b}_motor_torque_Nm"],
                                   d[f"{b}_actuator_torque_Nm"] / 50.0, rtol=1e-15)
    # The arrays end at 500 steps of 1.8 deg through 50:1, the mirror one at -18 deg.
    assert d["array_plus_y_theta_deg"][-1] == pytest.approx(18.0, abs=1e-9)
    assert d["array_minus_y_theta_deg"][-1] == pytest.approx(-18.0, abs=1e-9)
    assert np.max(np.abs(d["array_plus_y_actuator_torque_Nm"])) > 0.0
    # The gimbal on the boom: its columns under its name; it ends at the table's (128, 128).
    assert d["platform_motor1_theta_deg"][-1] == pytest.approx(128.0, abs=1e-9)
    assert d["platform_motor2_theta_deg"][-1] == pytest.approx(128.0, abs=1e-9)
    assert np.max(np.abs(d["platform_motor1_torque_Nm"])) > 0.0
    assert "motor1_theta_deg" not in d  # no body is the shorthand's platform
    # The fixed boom does not move, but carries the platform's load through its joint.
    assert np.max(np.abs(d["boom_omega_PM_P_1"])) == 0.0
    assert np.max(np.abs(d["boom_joint_force_M_3"])) > 0.0
    # Free space, thrust on: momentum changes only by the thrust; the energy balances.
    work = np.max(np.abs(d["actuator_work_J"]))
    assert work > 0.0
    assert np.max(np.abs(d["energy_balance_residual_J"])) <= kTolEnergy * work
    files = {p.name for p in r.files}
    assert {"states.csv", "events.csv", "bodies.png", "motor_torques_platform.png",
            "fig9a_tip_tilt_platform.png", "momentum_drift.png", "manifest.json"} <= files


def test_a_tree_of_one_equals_the_shorthand(tmp_path):
    thruster = ("[[thruster]]\nbody = \"platform\"\nthrust_N = 0.5\n"
                "location_P_m = [0.0, 0.1, 0.5]\ndirection_P = [0.0, 0.0, 1.0]\n")
    a = run_scenario(write(tmp_path, HUB + SHORTHAND, "short.toml"), None, plots=False)
    b = run_scenario(write(tmp_path, HUB + PLATFORM + thruster, "tree.toml"), None, plots=False)
    for name in CSV_COLUMNS + EXTRA_COLUMNS:  # the tree's platform has them under its name
        x, y = a.data[name], b.data[name if name in b.data else f"platform_{name}"]
        scale = max(float(np.max(np.abs(x))), 1e-300)
        assert np.max(np.abs(x - y)) <= kTolSame * scale, name


def test_arrays_on_a_gimbaled_boom_in_orbit_start_late_and_balance_energy(tmp_path):
    orbit = ("[hub]\nmass_kg = 800.0\ninertia_kg_m2 = [[900.0, 0.0, 0.0], [0.0, 800.0, 0.0], "
             "[0.0, 0.0, 600.0]]\nr_BN_N_m = [7000000.0, 0.0, 0.0]\n"
             "v_BN_N_m_s = [0.0, 7546.05, 0.0]\nomega_BN_B_rad_s = [0.0, 0.0, 0.001]\n"
             "[gravity]\nmu_m3_s2 = 3.986004418e14\n")
    text = (orbit + PLATFORM + ARRAY.format(name="wing", parent="platform", steps=12, start=0.5)
            + ARRAY.format(name="tip", parent="wing", steps=-8, start=0.0))
    r = run_scenario(write(tmp_path, text), None, plots=False)
    d = r.data
    t = d["time_s"]
    before = t < 0.5
    assert np.all(d["wing_theta_deg"][before] == 0.0)  # its command is written at 0.5 s
    assert d["wing_theta_deg"][-1] == pytest.approx(12 * 1.8 / 20.0, abs=1e-9)
    assert d["tip_theta_deg"][-1] == pytest.approx(-8 * 1.8 / 20.0, abs=1e-9)
    work = np.max(np.abs(d["actuator_work_J"]))
    assert work > 0.0
    # In orbit the residual is the round-off of the orbital energy (~2e10 J here), so it is
    # measured against the energies taking part.
    energy = float(np.max(d["orbKineticEnergy_J"] + d["rotKineticEnergy_J"]))
    assert np.max(np.abs(d["energy_balance_residual_J"])) <= kTolEnergy * energy


def test_a_free_tree_conserves_momentum(tmp_path):
    text = (HUB + PLATFORM + ARRAY.format(name="wing", parent="hub", steps=10, start=0.0)
            + ARRAY.format(name="flap", parent="wing", steps=-6, start=0.2))
    r = run_scenario(write(tmp_path, text), None, plots=False)
    d = r.data
    # The momentum the bodies exchange with the hub: its inertia times its rate change.
    inertia = np.array([[900.0, 10.0, -5.0], [10.0, 800.0, 3.0], [-5.0, 3.0, 600.0]])
    w = np.column_stack([d[f"omega_BN_B_{i}"] for i in (1, 2, 3)])
    exchanged = float(np.max(np.linalg.norm((w - w[0]) @ inertia.T, axis=1)))
    assert exchanged > 1e-4
    assert r.max_drift["H_N"] <= kTolMomentum * exchanged
    v = np.column_stack([d[f"v_BN_N_{i}"] for i in (1, 2, 3)])
    p_exchanged = 800.0 * float(np.max(np.linalg.norm(v - v[0], axis=1)))
    assert r.max_drift["P_N"] <= kTolMomentum * p_exchanged


AT_REST = """
[hub]
mass_kg = 800.0
inertia_kg_m2 = [[900.0, 10.0, -5.0], [10.0, 800.0, 3.0], [-5.0, 3.0, 600.0]]
r_BcB_B_m = [0.05, -0.02, 0.1]
sigma_BN = [0.1, -0.2, 0.3]
"""


@pytest.mark.parametrize("start_ns", [212345700, 200000001, 299999999])
def test_a_single_axis_start_off_the_profiler_ticks_is_exact(tmp_path, start_ns):
    """Any whole ns (issue 23): the motor takes its time-tagged command at start_time_s exactly.
    A hub at rest: the run is the on-tick one (0.2 s) shifted in time, so once both are still
    again they agree to the integration's error, and momentum holds to round-off."""
    def run(start_s: str, name: str):
        text = AT_REST + ARRAY.format(name="wing", parent="hub", steps=2, start=start_s)
        return run_scenario(write(tmp_path, text, name), None, plots=False, quiet=True)

    start_s = repr(start_ns * 1e-9)
    assert round(float(start_s) * 1e9) == start_ns  # the config reads back the same ns
    off, on = run(start_s, "off.toml"), run("0.2", "on.toml")
    d, e = off.data, on.data
    t = d["time_s"]
    assert np.all(d["wing_theta_deg"][t * 1e9 <= start_ns] == 0.0)
    assert np.all(d["wing_theta_deg"][(t * 1e9 > start_ns) & (t < 0.6)] > 0.0)
    w = np.column_stack([d[f"omega_BN_B_{i}"] for i in (1, 2, 3)])
    inertia = np.array([[900.0, 10.0, -5.0], [10.0, 800.0, 3.0], [-5.0, 3.0, 600.0]])
    exchanged = float(np.max(np.linalg.norm(w @ inertia.T, axis=1)))
    assert exchanged > 1e-6
    assert off.max_drift["H_N"] <= kTolMomentum * exchanged
    # Both still from 0.8 s on: the same attitude (here to ~1e-11 of the turn, round-off).
    assert d["wing_theta_deg"][-1] == e["wing_theta_deg"][-1] == pytest.approx(2 * 1.8 / 20.0)
    turn = max(float(np.max(np.abs(e[f"sigma_BN_{i}"] - e[f"sigma_BN_{i}"][0]))) for i in (1, 2, 3))
    assert turn > 1e-6
    for i in (1, 2, 3):
        assert abs(d[f"sigma_BN_{i}"][-1] - e[f"sigma_BN_{i}"][-1]) <= kTolShifted * turn
        assert abs(d[f"omega_BN_B_{i}"][-1]) <= kTolMomentum * exchanged / 600.0


def test_two_gimbals_each_with_its_own_chain_and_columns(tmp_path):
    """Any number of gimbal bodies (issue 23): one on the hub with the step geodesic, one on an
    array with table kinematics and both motors at once; each its own columns and figures."""
    second = (PLATFORM.replace('"platform"', '"boom_gimbal"').replace('parent = "hub"',
                                                                       'parent = "wing"')
              .replace('initial_angles_deg = [10.0, 10.0]',
                       'initial_angles_deg = [20.0, 30.0]\norder = "simultaneous"')
              .replace('table = "default"', 'table = "default"\nkinematics = "table"'))
    text = HUB + PLATFORM + ARRAY.format(name="wing", parent="hub", steps=4, start=0.0) + second
    r = run_scenario(write(tmp_path, text), tmp_path / "o", plots=True)
    d = r.data
    assert [g.name for g in r.gimbals] == ["platform", "boom_gimbal"]
    assert d["platform_motor1_theta_deg"][-1] == pytest.approx(10.0 + 6 * 0.5, abs=1e-9)
    assert d["boom_gimbal_motor1_theta_deg"][-1] == pytest.approx(20.0 + 6 * 0.5, abs=1e-9)
    assert d["boom_gimbal_motor2_theta_deg"][-1] == pytest.approx(30.0 - 4 * 0.5, abs=1e-9)
    for g in ("platform", "boom_gimbal"):
        assert np.max(np.abs(d[f"{g}_motor2_torque_Nm"])) > 0.0
        assert (tmp_path / "o" / f"motor_torques_{g}.png").is_file()
    inertia = np.array([[900.0, 10.0, -5.0], [10.0, 800.0, 3.0], [-5.0, 3.0, 600.0]])
    w = np.column_stack([d[f"omega_BN_B_{i}"] for i in (1, 2, 3)])
    exchanged = float(np.max(np.linalg.norm((w - w[0]) @ inertia.T, axis=1)))
    assert r.max_drift["H_N"] <= kTolMomentum * exchanged


def test_a_tree_without_a_gimbal_body_runs(tmp_path):
    text = HUB + ARRAY.format(name="wing", parent="hub", steps=2, start=0.0)
    r = run_scenario(write(tmp_path, text), None, plots=False)
    assert r.gimbals == [] and r.data["wing_theta_deg"][-1] == pytest.approx(2 * 1.8 / 20.0)


def test_a_body_name_that_makes_a_column_ambiguous_is_a_config_error(tmp_path):
    """A single-axis body named "motor1" next to the shorthand's platform would write a second
    motor1_theta_deg (issue 27)."""
    p = write(tmp_path, SHORTHAND + ARRAY.format(name="motor1", parent="hub", steps=2, start=0.0))
    lines = p.read_text().splitlines()
    line = next(n for n, l in enumerate(lines, start=1) if l == 'name = "motor1"')
    with pytest.raises(ConfigError, match=rf"tree.toml:{line}: body name 'motor1' makes "
                                          r"states.csv column 'motor1_theta_deg' ambiguous"):
        run_scenario(p, None, plots=False)


def test_the_scenario_script_runs_headless(tmp_path):
    import importlib.util

    path = ROOT / "scenarios" / "scenarioTwoArraysAndGimbaledBoom.py"
    spec = importlib.util.spec_from_file_location("scenarioTwoArraysAndGimbaledBoom", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    data, figures = module.run(show_plots=False, out_dir=str(tmp_path / "out"))
    assert "bodies" in figures and (tmp_path / "out" / "bodies.png").is_file()
    assert data["array_plus_y_theta_deg"][-1] == pytest.approx(18.0, abs=1e-9)


def test_a_single_axis_failure_names_its_body_entry(tmp_path):
    from gimbalkit.checks import ScenarioRunError

    # 1 ms steps: one profiler window (0.11 s) would need more segments than a profile holds.
    text = PLATFORM + ARRAY.format(name="wing", parent="hub", steps=200, start=0.0).replace(
        "step_time_s = 0.25", "step_time_s = 0.001")
    p = write(tmp_path, text)
    lines = p.read_text().splitlines()
    line = max(n for n, l in enumerate(lines, start=1) if l == "[[body]]")
    with pytest.raises(ScenarioRunError, match=rf"tree.toml:{line}: body 'wing'"):
        run_scenario(p, None, plots=False)


def test_steps_too_short_for_a_profile_name_the_config_keys(tmp_path):
    text = EXAMPLE.read_text().replace("max_accel_deg_s2 = 100.0       # or step_time_s (not both)",
                                       "step_time_s = 1e-6", 1)
    cfg = tmp_path / "short.toml"
    cfg.write_text(text)
    from gimbalkit.checks import ScenarioRunError

    with pytest.raises(ScenarioRunError) as err:
        run_scenario(cfg, None, plots=False, quiet=True, force=True)
    msg = str(err.value)
    line = text.splitlines().index("step_time_s = 1e-6") + 1
    assert f"body 'array_plus_y' (drive = \"single_axis\") failed at t = 0 s: its steps are too " \
           f"short for one profiler update to describe: its step time ({cfg}:{line}) against " \
           "[simulation] profiler_step_s" in msg
    assert "shorten profiler_step_s" in msg


def test_a_drive_geared_to_diverge_is_named_with_its_key(tmp_path):
    """gear_ratio = 1e-6 (in range): refused naming the body and the key; forced, the divergence
    names the same rotation as its likely cause instead of the hub's values."""
    text = EXAMPLE.read_text().replace("gear_ratio = 50.0              # motor angle / array angle",
                                       "gear_ratio = 1e-6", 1)
    assert "gear_ratio = 1e-6" in text
    cfg = tmp_path / "geared.toml"
    cfg.write_text(text)
    line = text.splitlines().index("gear_ratio = 1e-6") + 1
    named = f"{cfg}:{line}: body 'array_plus_y' may turn"
    with pytest.raises(ValueError, match="the run is refused") as refused:
        run_scenario(cfg, None, plots=False, quiet=True)
    assert named in str(refused.value) and "gear_ratio = 1e-06" in str(refused.value)
    with pytest.warns(UserWarning), pytest.raises(ConfigError) as diverged:
        run_scenario(cfg, None, plots=False, quiet=True, force=True)
    msg = str(diverged.value)
    assert "the hub dynamics diverged" in msg and f"the likely cause: {named}" in msg
    assert "[hub], [platform] and [thruster]" not in msg
