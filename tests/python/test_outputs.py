"""Outputs all-or-nothing, streamed states.csv, size limits, warnings once, interrupts, and the
errors a user sees (issue 17)."""
import io
import json
import math
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import gimbalkit as gk
from gimbalkit import checks, scenario
from gimbalkit.cli import main
from gimbalkit.config import parse_config
from gimbalkit.output import OutputError, OutputFolder
from gimbalkit.scenario import CSV_COLUMNS, EXTRA_COLUMNS, run_scenario
from gimbalkit.stream import NonFiniteError, StatesStream

from fuzz_harness import check_complete_output

ROOT = Path(__file__).resolve().parents[2]
kTolNorm = 1e-14  # relative: a norm computed scaled vs unscaled
SHORT = "[simulation]\nstop_time_s = 3.0\n[command]\nsteps = [2, 1]\n"


def write(tmp_path, text, name="c.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_streamed_csv_is_the_full_precision_table_across_chunks(tmp_path, monkeypatch):
    # Chunks of 7 rows: the file must be what one savetxt of every row writes.
    monkeypatch.setattr(scenario, "_CHUNK_ROWS", 7)
    cfg = write(tmp_path, SHORT)
    res = run_scenario(cfg, tmp_path / "out", plots=False)
    mem = run_scenario(cfg, None, plots=False)  # every row in memory
    names = CSV_COLUMNS + EXTRA_COLUMNS
    buf = io.StringIO()
    np.savetxt(buf, np.column_stack([mem.data[n] for n in names]), delimiter=",",
               header=",".join(names), comments="", fmt="%.17g")
    assert (tmp_path / "out" / "states.csv").read_text() == buf.getvalue()
    assert res.rows == mem.rows == 31 and res.data_stride == 1
    check_complete_output(tmp_path / "out")


def test_long_runs_keep_a_decimated_copy_for_the_figures(tmp_path, monkeypatch):
    monkeypatch.setattr(scenario, "MAX_KEPT_ROWS", 10)
    res = run_scenario(write(tmp_path, SHORT), tmp_path / "out", plots=False)
    assert res.rows == 31 and res.data_stride == 4
    t = res.data["time_s"]
    np.testing.assert_allclose(t, list(np.arange(0, 31, 4) * 0.1) + [3.0], atol=1e-12)
    full = np.loadtxt(tmp_path / "out" / "states.csv", delimiter=",", skiprows=1)
    np.testing.assert_array_equal(res.data["P_N_1"], full[list(range(0, 31, 4)) + [30],
                                                          CSV_COLUMNS.index("P_N_1")])
    drift = np.max(np.linalg.norm(full[:, 32:35] - full[0, 32:35], axis=1))
    # Over every row, not the kept ones (scaled norm: equal to the last bits).
    assert res.max_drift["P_N"] == pytest.approx(drift, rel=kTolNorm, abs=0.0)


def test_failed_run_leaves_the_previous_result_and_says_so(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["run", str(write(tmp_path, SHORT)), "--out", str(out), "--quiet"]) == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    assert "fig7_motor_angles.png" in before
    # Valid values whose plan leaves the tilt limits: refused at t = 0, inside the simulation.
    bad = write(tmp_path, SHORT + "[gimbal]\ntilt_limits_deg = [-30, 0.1]\n", "bad.toml")
    assert main(["run", str(bad), "--out", str(out), "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert "bad.toml:5: " in err and "rejected before it starts" in err, err
    assert "tilt_limits_deg = [-30, 0.1]" in err, err
    assert f"the previous result in {out} is unchanged" in err
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    # A successful --no-plots run replaces the whole folder: no figures of the old run remain.
    assert main(["run", str(write(tmp_path, SHORT)), "--out", str(out), "--no-plots",
                 "--quiet"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["config.resolved.toml", "events.csv",
                                                     "manifest.json", "states.csv"]
    assert not [p for p in tmp_path.iterdir() if ".gimbalkit-" in p.name]


def test_bad_output_folders_are_refused_before_simulating(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    called = []
    monkeypatch.setattr(scenario, "_run", lambda *a, **k: called.append(1))
    cfg = str(write(tmp_path, SHORT))
    for out, fragment in [("", "is empty"), (".", "is the current folder"),
                          (str(tmp_path.parent), "contains it")]:
        assert main(["run", cfg, "--out", out]) == 2
        assert fragment in capsys.readouterr().err
    (tmp_path / "f").write_text("x")
    assert main(["run", cfg, "--out", "f/sub"]) == 2
    assert "cannot create the parent folder of 'f/sub'" in capsys.readouterr().err
    with pytest.raises(OutputError, match="is empty"):
        run_scenario(cfg, "")
    assert called == []


def test_symlinks_are_never_followed(tmp_path):
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    out = tmp_path / "out"
    out.mkdir()
    (out / "states.csv").symlink_to(victim)
    with pytest.raises(OutputError, match="link or folder of that name"):
        OutputFolder(out)
    assert victim.read_text() == "precious"


def test_interrupt_cleans_up_and_exits_nonzero(tmp_path):
    cfg = write(tmp_path, "[simulation]\nstop_time_s = 4000.0\n")  # about 2 s of work
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "gimbalkit", "run", str(cfg), "--out",
                             str(out), "--no-plots", "--quiet"], stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 30
    while not list(tmp_path.glob(".out.gimbalkit-tmp-*/states.csv")):
        assert time.monotonic() < deadline and proc.poll() is None
        time.sleep(0.02)
    proc.send_signal(signal.SIGTERM)
    err = proc.communicate(timeout=30)[1]
    assert proc.returncode == 128 + signal.SIGTERM, err
    assert "interrupted by SIGTERM" in err and "nothing was written" in err
    assert not out.exists() and not [p for p in tmp_path.iterdir() if ".gimbalkit-" in p.name]


def test_size_limits_refuse_unless_forced(tmp_path, monkeypatch, capsys):
    cfg = str(write(tmp_path, SHORT))
    monkeypatch.setattr(checks, "MAX_DYNAMICS_STEPS", 100)
    assert main(["run", cfg, "--out", str(tmp_path / "o"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "c.toml: the run would take 300 RK4 steps" in err and "--force" in err
    assert main(["run", cfg, "--out", str(tmp_path / "o"), "--quiet", "--no-plots",
                 "--force"]) == 0
    est = checks.estimate_run(gk.sec2nano(520.0), gk.sec2nano(0.01), gk.sec2nano(0.1),
                              gk.sec2nano(0.1))
    assert (est.dynamics_steps, est.rows) == (52000, 5201)


def test_warnings_once_and_quiet(tmp_path, capsys):
    rows = ["m1,m2,tip,tilt"] + [f"{a},{b},{25 - a / 4},{b / 2}" for a in (0, 2, 4)
                                 for b in (0, 2, 4)]
    rows = rows[:3] + [rows[2]] * 1000 + rows[3:]
    (tmp_path / "t.csv").write_text("\n".join(rows) + "\n")
    cfg = write(tmp_path, "[simulation]\nstop_time_s = 2.0\n[command]\nsteps = [1, 1]\n"
                "[gimbal]\ntable = \"t.csv\"\n[hub]\nomega_BN_B_rad_s = [30.0, 0.0, 0.0]\n")
    assert main(["run", str(cfg), "--out", str(tmp_path / "o"), "--no-plots"]) == 0
    err = capsys.readouterr().err.splitlines()
    warnings = [line for line in err if line.startswith("gimbalkit: warning: ")]
    assert len(warnings) == 2, err
    assert "t.csv:4: row (0, 2) deg repeats" in warnings[0] and "999 more" in warnings[0]
    assert "c.toml:8: the hub turns 0.3 rad in one RK4 step" in warnings[1]
    assert main(["run", str(cfg), "--out", str(tmp_path / "o"), "--no-plots", "--quiet"]) == 0
    assert capsys.readouterr().err == ""


def test_a_hub_turning_too_far_a_step_is_refused_unless_forced(tmp_path, capsys):
    cfg = write(tmp_path, "[simulation]\nstop_time_s = 0.1\n[command]\nsteps = [0, 0]\n"
                "[hub]\nomega_BN_B_rad_s = [300.0, 200.0, 100.0]\n")
    assert main(["run", str(cfg), "--out", str(tmp_path / "o"), "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert "c.toml:6: the hub turns 3.74 rad in one RK4 step" in err
    assert "above 0.5 rad a step the run is refused: shorten dynamics_step_s, or pass --force" in err
    assert not (tmp_path / "o").exists()
    assert main(["run", str(cfg), "--out", str(tmp_path / "o"), "--no-plots", "--force"]) == 0
    assert "c.toml:6: the hub turns 3.74 rad in one RK4 step" in capsys.readouterr().err


def test_table_errors_through_the_command_line_name_file_and_line(tmp_path, capsys):
    rows = ["m1,m2,tip,tilt", "0,0,24.67,0", "0,2,24.77,1", "2,0,2467,0", "2,2,23.9,1"]
    (tmp_path / "t.csv").write_text("\n".join(rows) + "\n")
    cfg = write(tmp_path, "[gimbal]\ntable = \"t.csv\"\n")
    assert main(["run", str(cfg), "--out", str(tmp_path / "o")]) == 2
    assert f"{tmp_path / 't.csv'}:4: tip = 2467 deg is outside [-180, 180] deg" in \
        capsys.readouterr().err
    (tmp_path / "t.csv").write_bytes(b"m1,m2,tip,tilt\n0,0,1,1\n0,1,1,1\n1,0,caf\xe9,1\n1,1,1,1\n")
    assert main(["run", str(cfg), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert f"{tmp_path / 't.csv'}:4: byte 0xe9 at column 8 is not UTF-8" in err
    assert "codec" not in err


def test_api_errors_name_the_argument(tmp_path):
    from gimbalkit.scenario import dynamics_config

    p = gk.HubPropagator(dynamics_config(parse_config({})))
    src = gk.ConstantPrescribedSource(gk.PrescribedState())
    with pytest.raises(ValueError, match=r"tEnd = 1e\+19 s from t = 0 s in steps of h = 1 s "
                                         r"would take 1e\+19 steps, at least 2\^63"):
        p.propagate(1e19, 1.0, src)
    with pytest.raises(TypeError, match=r"segments\[1\]: expected a "
                                        r"PrescribedRotationSegmentPayload, got str"):
        gk.PrescribedRotationProfileMsgPayload().segments = [
            gk.PrescribedRotationSegmentPayload(), "x"]
    with pytest.raises(TypeError, match="stepsCommanded: expected an integer, got str"):
        gk.MotorStepCommandMsgPayload(stepsCommanded="3")
    with pytest.raises(TypeError, match="incompatible function arguments"):
        gk.MotorStepCommandMsg().recorder("x")  # was a segfault (pybind11 3.1.0 keep_alive)
    motor = gk.StepperMotor()
    with pytest.raises(TypeError, match="^StepperMotor.Config.stepAngle: expected a number, "
                                        "got str$"):
        motor.config.stepAngle = "0.5"
    with pytest.raises(TypeError, match="^GimbalProfiler.Config.limits: expected a "
                                        "gimbalkit._core.TipTiltLimits, got NoneType$"):
        gk.GimbalProfiler().config.limits = None
    motor.config.stepAngle = 0.25  # a right value still goes through
    assert motor.config.stepAngle == 0.25


def test_default_table_has_no_warnings_and_a_plausible_rate_gain():
    t = gk.defaultTable()
    assert t.warnings == []
    assert 0.0 < t.maxRateGain < 2.0
    assert math.isfinite(t.maxRateGain)


def test_manifest_describes_the_folder(tmp_path):
    res = run_scenario(write(tmp_path, SHORT), tmp_path / "out", plots=False)
    m = json.loads((tmp_path / "out" / "manifest.json").read_text())
    assert m["states.csv"]["rows"] == res.rows == 31
    assert m["config"].endswith("c.toml")
    assert [p.name for p in res.files] == ["states.csv", "events.csv", "config.resolved.toml",
                                           "manifest.json"]
    # Every column's unit and frame, and the (empty) events file.
    units = m["states.csv"]["units"]
    assert set(units) == set(res.data) and units["omega_BN_B_1"]["unit"] == "rad/s"
    assert units["H_N_2"] == {"unit": "kg m^2/s", "frame": "about N's origin, N components"}
    assert units["motor1_torque_Nm"]["unit"] == "N m"
    assert m["events.csv"]["rows"] == 0
    assert (tmp_path / "out" / "events.csv").read_text().startswith("time_s,body,joint1_impulse")


def test_flagged_limit_violations_are_warned(tmp_path, capsys):
    cfg = write(tmp_path, "[simulation]\nstop_time_s = 2.0\n[gimbal]\ntip_limits_deg = [-1.0, 1.0]"
                "\nlimit_action = \"flag\"\n")
    assert main(["run", str(cfg), "--out", str(tmp_path / "o"), "--no-plots"]) == 0
    err = capsys.readouterr().err
    assert "c.toml:5: the gimbal left the tip/tilt limits" in err and "limit_action" in err


def test_replacing_without_renameat2_falls_back_to_two_renames(tmp_path, monkeypatch):
    from gimbalkit import output

    cfg = write(tmp_path, SHORT)
    out = tmp_path / "out"
    run_scenario(cfg, out, plots=False)
    first = (out / "manifest.json").read_text()
    monkeypatch.setattr(output, "_exchange", lambda a, b: False)
    run_scenario(write(tmp_path, SHORT.replace("3.0", "2.0"), "d.toml"), out, plots=False)
    assert json.loads((out / "manifest.json").read_text())["states.csv"]["rows"] == 21
    assert (out / "manifest.json").read_text() != first
    check_complete_output(out)
    assert not [p for p in tmp_path.iterdir() if ".gimbalkit-" in p.name]


@pytest.mark.parametrize("stride", [1, 3, 4])
@pytest.mark.parametrize("to_file", [False, True])
def test_the_stream_keeps_every_stride_th_row_and_the_last_across_uneven_chunks(
        tmp_path, stride, to_file):
    names = ["time_s", "x"] + [f"{s}_{i}" for s in ("P_N", "H_N") for i in (1, 2, 3)]
    rng = np.random.default_rng(stride)
    rows = 29
    full = {n: rng.normal(size=rows) for n in names}
    full["time_s"] = np.arange(rows) * 0.5
    s = StatesStream(tmp_path / "s.csv" if to_file else None, names, stride=stride)
    for a, b in ((0, 5), (5, 6), (6, 6), (6, 17), (17, 29)):  # an empty chunk too
        s.add({n: v[a:b] for n, v in full.items()})
    s.close()
    kept = sorted(set(range(0, rows, stride)) | {rows - 1})
    got = s.data()
    for n in names:
        np.testing.assert_array_equal(got[n], full[n][kept], err_msg=n)
    assert s.rows == rows
    d = np.column_stack([full[f"P_N_{i}"] - full[f"P_N_{i}"][0] for i in (1, 2, 3)])
    assert s.max_drift["P_N"] == pytest.approx(np.max(np.linalg.norm(d, axis=1)), rel=1e-15)
    if to_file:
        table = np.loadtxt(tmp_path / "s.csv", delimiter=",", skiprows=1)
        np.testing.assert_array_equal(table, np.column_stack([full[n] for n in names]))


def test_the_stream_names_the_first_non_finite_value_and_writes_nothing_of_its_chunk(tmp_path):
    names = ["time_s", "a", "b"] + [f"{s}_{i}" for s in ("P_N", "H_N") for i in (1, 2, 3)]
    s = StatesStream(tmp_path / "s.csv", names)
    s.add({n: np.arange(2.0) for n in names})
    before = s.bytes
    chunk = {n: np.ones(3) for n in names}
    chunk["time_s"] = np.array([2.0, 3.0, 4.0])
    chunk["a"] = np.array([1.0, 1.0, np.inf])  # a later row of an earlier column
    chunk["b"] = np.array([1.0, np.nan, np.inf])
    with pytest.raises(NonFiniteError, match=r"^b is not finite at t = 3 s$"):
        s.add(chunk)
    assert s.bytes == before and s.rows == 2
