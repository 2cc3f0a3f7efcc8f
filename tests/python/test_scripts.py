"""The scenario scripts as a user runs them on a machine without a display: each takes --out and
--no-plots, prints its summary, and writes only with --out (issue 28)."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPTS = {
    "scenarioGimbalThrusterPointing.py": ("gimbalkit run: 5201 rows, t = 0 .. 520 s, 1 body",
                                          {"states.csv", "events.csv", "fig9a_tip_tilt.png"}),
    "scenarioTwoArraysAndGimbaledBoom.py": ("gimbalkit run: 5201 rows, t = 0 .. 520 s, 4 bodies",
                                            {"states.csv", "bodies.png"}),
    "scenarioStepperMotor.py": ("motor 2: 10 steps, ends at 5 deg; moves over [10, 20] s",
                                {"states.csv", "scenarioStepperMotor.png"}),
}


def script(name, *args, cwd):
    # No display; the paths a developer's environment gives made absolute (cwd is tmp_path).
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    for key in ("PYTHONPATH", "GIMBALKIT_BUILD_DIR"):
        if env.get(key):
            env[key] = os.pathsep.join(str(Path(p).resolve()) for p in env[key].split(os.pathsep))
    return subprocess.run([sys.executable, str(ROOT / "scenarios" / name), *args], cwd=cwd,
                          env=env, capture_output=True, text=True, timeout=600)


@pytest.mark.parametrize("name", sorted(SCRIPTS))
def test_a_script_with_out_prints_its_summary_and_writes_there(name, tmp_path):
    line, files = SCRIPTS[name]
    r = script(name, "--out", str(tmp_path / "out"), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert line in r.stdout
    assert f"output written to {tmp_path / 'out'}/: " in r.stdout
    assert files <= {p.name for p in (tmp_path / "out").iterdir()}


@pytest.mark.parametrize("name", sorted(SCRIPTS))
def test_a_script_without_a_display_says_so_and_writes_nothing(name, tmp_path):
    r = script(name, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert SCRIPTS[name][0] in r.stdout
    assert "nothing written (pass --out DIR" in r.stdout
    assert "no display: the figures were not shown; pass --out DIR to write them" in r.stdout
    assert list(tmp_path.iterdir()) == []


def test_no_plots_writes_the_states_only(tmp_path):
    r = script("scenarioStepperMotor.py", "--out", str(tmp_path / "out"), "--no-plots",
               cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert {p.name for p in (tmp_path / "out").iterdir()} == {"states.csv"}
    header = (tmp_path / "out" / "states.csv").read_text().splitlines()[0]
    assert header.split(",")[:2] == ["time_s", "theta1_deg"]  # stepTime_s is a scalar: not a column


def test_a_bad_config_is_an_error_naming_it(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[hub]\nmass_kg = -1.0\n")
    r = script("scenarioGimbalThrusterPointing.py", "--config", str(bad), "--out",
               str(tmp_path / "out"), cwd=tmp_path)
    assert r.returncode == 2
    assert "scenarioGimbalThrusterPointing: error:" in r.stderr and "mass_kg" in r.stderr
    assert not (tmp_path / "out").exists()
