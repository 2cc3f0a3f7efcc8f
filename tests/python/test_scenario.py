"""The main job: gimbal thruster pointing scenario, command line, output contract."""
import io
import math
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

import gimbalkit as gk
from gimbalkit.cli import main
from gimbalkit.config import parse_config
from gimbalkit.scenario import CSV_COLUMNS, run_scenario
from run_support import cli_run

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_CONFIG = ROOT / "scenarios" / "gimbalThrusterPointing.toml"
kTolClosedForm = 1e-12
kTolTime = 1e-9  # [s] a row time read back from text
kTolMomentum = 1e-11  # [kg m/s], [kg m^2/s] drift of momenta that start at 0
FIGURES = {"fig7_motor_angles", "fig8_prescribed_states", "fig9a_tip_tilt",
           "fig9b_thrust_direction", "fig10_orientations", "hub_attitude_rate", "momentum_drift",
           "motor_torques"}


@pytest.fixture(scope="module")
def default_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("default")
    header, columns = cli_run(DEFAULT_CONFIG, out)
    return out, header, columns


def test_default_end_state_is_the_tables_value_at_128_128(default_run):
    _, _, d = default_run
    assert d["motor1_theta_deg"][-1] == pytest.approx(128.0, abs=kTolClosedForm)
    assert d["motor2_theta_deg"][-1] == pytest.approx(128.0, abs=kTolClosedForm)
    assert d["motor1_stepCount"][-1] == 256 and d["motor2_stepCount"][-1] == 256
    table = gk.defaultTable()
    tip, tilt = np.degrees(table.tipTilt(math.radians(128.0), math.radians(128.0)))
    assert d["tip_deg"][-1] == pytest.approx(tip, abs=kTolClosedForm)
    assert d["tilt_deg"][-1] == pytest.approx(tilt, abs=kTolClosedForm)
    sigma = table.mrp(math.radians(128.0), math.radians(128.0))
    for i in range(3):
        assert d[f"sigma_PM_{i + 1}"][-1] == pytest.approx(sigma[i], abs=kTolClosedForm)
        assert d[f"omega_PM_P_{i + 1}"][-1] == 0.0
        assert d[f"omegaPrime_PM_P_{i + 1}"][-1] == 0.0
    assert d["motor1_thetaDot_deg_s"][-1] == 0.0 and d["motor2_thetaDot_deg_s"][-1] == 0.0
    # Initial state: (25, 0) deg at motors (0, 0).
    assert d["tip_deg"][0] == pytest.approx(25.0, abs=kTolClosedForm)
    assert d["tilt_deg"][0] == pytest.approx(0.0, abs=kTolClosedForm)


def test_default_motion_lasts_512_s_motor_1_first(default_run):
    _, _, d = default_run
    t = d["time_s"]
    moving1 = t[d["motor1_thetaDot_deg_s"] != 0.0]
    moving2 = t[d["motor2_thetaDot_deg_s"] != 0.0]
    assert moving1.min() > 0.0 and moving1.max() < 256.0
    assert moving2.min() > 256.0 and moving2.max() < 512.0
    # Motor 2 rests while motor 1 moves and vice versa; angles exact at whole seconds.
    assert np.all(d["motor2_theta_deg"][t <= 256.0] == 0.0)
    whole = np.isclose(t, np.round(t), atol=kTolTime) & (t <= 256.0)
    np.testing.assert_allclose(d["motor1_theta_deg"][whole], 0.5 * np.round(t[whole]),
                               atol=kTolClosedForm)
    assert t[-1] == pytest.approx(520.0)  # default stop: end of the motion + 8 s


def test_output_contract(default_run):
    out, header, d = default_run
    assert header[:len(CSV_COLUMNS)] == CSV_COLUMNS
    t = d["time_s"]
    np.testing.assert_allclose(t, np.arange(len(t)) * 0.1, atol=kTolClosedForm)
    assert len(t) == 5201
    # Full precision: every field is written with 17 significant digits (%.17g), which reads
    # back as the same double.
    for row in (out / "states.csv").read_text().splitlines()[1:2000:97]:
        for text in row.split(","):
            assert text == format(float(text), ".17g")
    assert all(np.all(np.isfinite(v)) for v in d.values())
    assert {p.stem for p in out.glob("*.png")} == FIGURES
    # Momentum conserved (no external force): drift at roundoff.
    for stem in ("P_N", "H_N"):
        v = np.column_stack([d[f"{stem}_{i}"] for i in (1, 2, 3)])
        assert np.max(np.abs(v - v[0])) < kTolMomentum


def test_resolved_config_reproduces_the_run(default_run, tmp_path):
    out, _, d = default_run
    resolved = tomllib.loads((out / "config.resolved.toml").read_text())
    assert resolved["simulation"]["stop_time_s"] == 520.0
    assert resolved["motors"]["max_accel_deg_s2"] == 2.0
    assert resolved["command"]["steps"] == [256, 256]
    assert resolved["hub"]["mass_kg"] == 800.0
    assert set(resolved) == {"simulation", "motors", "command", "gimbal", "hub", "platform",
                             "thruster", "gravity", "margins"}
    res = run_scenario(out / "config.resolved.toml", None, plots=False)
    np.testing.assert_array_equal(res.data["tip_deg"], d["tip_deg"])
    np.testing.assert_array_equal(res.data["sigma_BN_2"], d["sigma_BN_2"])


def _small_table(path: Path) -> None:
    lines = ["# a user table: tip and tilt linear in the motor angles", "M1,M2,G1,G2"]
    for a in range(0, 12, 2):
        for b in range(0, 12, 2):
            lines.append(f"{a},{b},{10.0 - 0.8 * a + 0.3 * b},{0.9 * b - 0.1 * a}")
    path.write_text("\r\n".join(lines) + "\r\n")


def test_user_table_by_relative_path_and_no_plots(tmp_path):
    (tmp_path / "tables").mkdir()
    _small_table(tmp_path / "tables" / "mine.csv")
    cfg = tmp_path / "mine.toml"
    cfg.write_text('[command]\nsteps = [8, -4]\n[motors]\ninitial_angles_deg = [0.0, 4.0]\n'
                   '[gimbal]\ntable = "tables/mine.csv"\ntip_limits_deg = [-40.0, 40.0]\n'
                   'tilt_limits_deg = [-40.0, 40.0]\n[thruster]\nthrust_N = 2.0\n')
    out = tmp_path / "out"
    assert main(["run", str(cfg), "--out", str(out), "--no-plots", "--quiet"]) == 0
    assert not list(out.glob("*.png"))
    d = np.genfromtxt(out / "states.csv", delimiter=",", names=True)
    assert d["motor1_theta_deg"][-1] == pytest.approx(4.0, abs=kTolClosedForm)
    assert d["motor2_theta_deg"][-1] == pytest.approx(2.0, abs=kTolClosedForm)
    table = gk.LookupTable.fromFile(str(tmp_path / "tables" / "mine.csv"))
    tip, tilt = np.degrees(table.tipTilt(math.radians(4.0), math.radians(2.0)))
    assert d["tip_deg"][-1] == pytest.approx(tip, abs=kTolClosedForm)
    assert d["tilt_deg"][-1] == pytest.approx(tilt, abs=kTolClosedForm)
    # 12 s of motion + 8 s, with a 2 N thruster pushing: the hub moves.
    assert d["time_s"][-1] == pytest.approx(20.0)
    assert np.linalg.norm([d["v_BN_N_1"][-1], d["v_BN_N_2"][-1], d["v_BN_N_3"][-1]]) > 0.0
    resolved = tomllib.loads((out / "config.resolved.toml").read_text())
    assert Path(resolved["gimbal"]["table"]).is_absolute()


def test_tip_tilt_command(tmp_path):
    cfg = tmp_path / "tt.toml"
    cfg.write_text("[command]\ntip_tilt_deg = [0.0, 29.0]\n[simulation]\nstop_time_s = 3.0\n")
    res = run_scenario(cfg, None, plots=False)
    table = gk.defaultTable()
    sol = gk.stepCountsForTipTilt(table, 0.0, math.radians(29.0), 0.0, 0.0, math.radians(0.5))
    assert res.steps == (sol.steps1, sol.steps2)
    assert res.residual_deg == pytest.approx(math.degrees(sol.pointingResidual))
    assert res.data["time_s"][-1] == pytest.approx(3.0)


def test_cli_errors_exit_2_with_the_message(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[hub]\nmass_kg = -1.0\n")
    assert main(["run", str(bad), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert f"{bad}:2:" in err and "mass_kg = -1.0 is invalid" in err and "1e-06" in err
    assert not (tmp_path / "o" / "states.csv").exists()
    missing = tmp_path / "nt.toml"
    missing.write_text('[gimbal]\ntable = "nope.csv"\n')
    assert main(["run", str(missing), "--out", str(tmp_path / "o2"), "--quiet"]) == 2
    assert "nope.csv" in capsys.readouterr().err


def test_console_script_and_module_entry_points(tmp_path):
    r = subprocess.run([sys.executable, "-m", "gimbalkit", "run", "--help"], capture_output=True,
                       text=True, check=True)
    assert "--no-plots" in r.stdout and "--quiet" in r.stdout
    script = Path(sys.executable).parent / "gimbalkit"
    if not script.exists():  # a development run without pip install
        pytest.skip("the gimbalkit console script is not installed next to this Python")
    r = subprocess.run([str(script), "demo"], capture_output=True, text=True, check=True)
    assert "slerp" in r.stdout


def test_limits_can_be_switched_off_and_the_resolved_config_keeps_that(tmp_path):
    cfg = tmp_path / "nolim.toml"
    cfg.write_text("[gimbal]\ntip_limits_deg = []\n[command]\nsteps = [1, 0]\n")
    out = tmp_path / "o"
    assert main(["run", str(cfg), "--out", str(out), "--no-plots", "--quiet"]) == 0
    resolved = tomllib.loads((out / "config.resolved.toml").read_text())
    assert resolved["gimbal"]["tip_limits_deg"] == []
    assert resolved["gimbal"]["tilt_limits_deg"] == []  # the default: no limit


def test_missing_table_error_names_the_line(tmp_path, capsys):
    cfg = tmp_path / "t.toml"
    cfg.write_text('# x\n[gimbal]\neuler_sequence = [1, 2]\ntable = "none.csv"\n')
    assert main(["run", str(cfg), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    assert f"{cfg}:4:" in capsys.readouterr().err


def test_profiler_step_a_multiple_of_the_dynamics_step_runs_exactly(tmp_path):
    cfg = parse_config({"simulation": {"dynamics_step_s": 0.03, "profiler_step_s": 0.06,
                                       "output_step_s": 0.06, "stop_time_s": 3.6},
                        "command": {"steps": [2, 1]}})
    res = run_scenario(cfg, None, plots=False)
    assert res.data["motor2_theta_deg"][-1] == pytest.approx(0.5, abs=kTolClosedForm)


def test_limits_off_by_default_so_a_wide_table_runs(tmp_path):
    """A table reaching tip 35 deg: the old +-25 deg default limit rejected this motion."""
    lines = ["M1,M2,G1,G2"] + [f"{a},{b},{35.0 - 0.8 * a},{0.9 * b}"
                               for a in range(0, 12, 2) for b in range(0, 12, 2)]
    (tmp_path / "wide.csv").write_text("\n".join(lines) + "\n")
    cfg = tmp_path / "wide.toml"
    cfg.write_text('[gimbal]\ntable = "wide.csv"\n[command]\nsteps = [2, 2]\n')
    res = run_scenario(cfg, None, plots=False)
    assert res.data["tip_deg"][0] == pytest.approx(35.0, abs=kTolClosedForm)


def test_scenario_script_run_returns_data_and_figures(tmp_path):
    sys.path.insert(0, str(ROOT / "scenarios"))
    try:
        import scenarioGimbalThrusterPointing as script
    finally:
        sys.path.pop(0)
    cfg = tmp_path / "short.toml"
    cfg.write_text("[command]\nsteps = [3, 2]\n")
    data, figures = script.run(show_plots=False, out_dir=str(tmp_path / "o"), config=str(cfg))
    assert data["motor1_theta_deg"][-1] == pytest.approx(1.5, abs=kTolClosedForm)
    assert data["motor2_theta_deg"][-1] == pytest.approx(1.0, abs=kTolClosedForm)
    assert set(figures) == FIGURES
    assert (tmp_path / "o" / "fig9a_tip_tilt.png").is_file()


class _Tty(io.StringIO):
    def __init__(self, tty):
        super().__init__()
        self.tty = tty

    def isatty(self):
        return self.tty


@pytest.mark.parametrize("tty, quiet, shown", [(True, False, True), (True, True, False),
                                               (False, False, False)])
def test_progress_bar_only_on_a_terminal_and_not_quiet(monkeypatch, tty, quiet, shown):
    import gimbalkit.scenario as scenario

    err = _Tty(tty)
    monkeypatch.setattr(sys, "stderr", err)
    monkeypatch.setattr(scenario, "_PROGRESS_AFTER_S", 0.0)  # as if the run were long
    run_scenario(parse_config({"command": {"steps": [2, 1]}}), None, plots=False, quiet=quiet)
    assert ("100.0%" in err.getvalue()) is shown


def test_a_rejected_motion_names_the_limits_as_written(tmp_path):
    cfg = tmp_path / "lim.toml"
    cfg.write_text("[gimbal]\ntilt_limits_deg = [-30, 20]\n[command]\nsteps = [256, 0]\n")
    with pytest.raises(ValueError) as info:
        run_scenario(cfg, None, plots=False)
    msg = str(info.value)
    assert msg.startswith(f"{cfg}:1:")
    assert "tilt_limits_deg = [-30, 20]" in msg and 'limit_action = "reject"' in msg
    assert "29.99" not in msg and "limitAction" not in msg and "kReject" not in msg


def test_a_diverging_run_names_config_keys_not_cpp_fields(tmp_path):
    cfg = tmp_path / "wild.toml"
    tiny = "[[1e-9, 0, 0], [0, 1e-9, 0], [0, 0, 1e-9]]"
    cfg.write_text(f"[thruster]\nthrust_N = 1e9\n[hub]\nmass_kg = 1e-6\ninertia_kg_m2 = {tiny}\n"
                   f"[platform]\nmass_kg = 1e-6\ninertia_kg_m2 = {tiny}\n[command]\n"
                   "steps = [3, 2]\n")
    with pytest.raises(ValueError) as info:
        run_scenario(cfg, None, plots=False)
    msg = str(info.value)
    assert "diverged" in msg and "dynamics_step_s = 0.01" in msg
    assert "rDDot_BN_B" not in msg and "mountForce_B" not in msg


def test_a_motor_handing_over_at_512_3_s_is_sequential_and_conserves_momentum(tmp_path):
    # Issue 12: 0.01 deg steps of 0.1 s, every rate 10 ms, steps (5123, 300). Motor 2 starts at
    # exactly 512.3 s, where motor 1 ends; a seconds copy of the motion called that
    # simultaneous. Now it runs to the end, exactly coupled.
    cfg = tmp_path / "fast.toml"
    cfg.write_text("[simulation]\ndynamics_step_s = 0.01\nprofiler_step_s = 0.01\n"
                   "output_step_s = 0.01\n[motors]\nstep_angle_deg = 0.01\nstep_time_s = 0.1\n"
                   "[command]\nsteps = [5123, 300]\n[gimbal]\ntip_limits_deg = []\n"
                   "tilt_limits_deg = []\n")
    res = run_scenario(cfg, None, plots=False)
    d = res.data
    assert res.motion_end_s == 542.3
    assert d["motor1_stepCount"][-1] == 5123 and d["motor2_stepCount"][-1] == 300
    t = d["time_s"]
    started = t[np.argmax(d["motor2_thetaDot_deg_s"] > 0.0)]
    assert 512.3 < started < 512.3 + 0.1  # the first row after motor 2's start at 512.3 s
    for stem in ("P_N", "H_N"):
        v = np.column_stack([d[f"{stem}_{i}"] for i in (1, 2, 3)])
        assert np.max(np.linalg.norm(v - v[0], axis=1)) < kTolMomentum


def test_module_warnings_reach_the_run_warning_sink_once_formatted():
    import warnings

    from gimbalkit import scenario

    got = []
    with warnings.catch_warnings(record=True) as other:
        warnings.simplefilter("always")
        with scenario._module_warnings(got.append):
            warnings.warn("gimbalkit: hubDynamics: couplingMode kExact, ...", RuntimeWarning)
            warnings.warn("something else", UserWarning)
    assert got == ["hubDynamics: couplingMode kExact, ..."]
    assert [str(w.message) for w in other] == ["something else"]  # passed on unchanged
