"""The scenario scripts as a user runs them on a machine without a display: each takes --out and
--no-plots, prints its summary, and writes only with --out (issue 28)."""
import contextlib
import io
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


def test_the_readme_script_command_runs_as_written(tmp_path):
    """README's scenario-script command, run as written from a folder holding `scenarios/`."""
    readme = (ROOT / "README.md").read_text()
    command = "python scenarios/scenarioStepperMotor.py --out out_stepper"
    assert f"```bash\n{command}\n```" in readme
    (tmp_path / "scenarios").symlink_to(ROOT / "scenarios")
    r = script("scenarioStepperMotor.py", "--out", "out_stepper", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "motor 1: 10 steps, ends at 5 deg; moves over [0, 10] s" in r.stdout
    assert "motor 1: 10 steps, ends at 5 deg; moves over [0, 10] s" in readme
    assert {p.name for p in (tmp_path / "out_stepper").iterdir()} == \
        {"states.csv", "scenarioStepperMotor.png"}


def test_gimbalkit_demo_prints_its_slerp():
    from gimbalkit.cli import main

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["demo"]) == 0
    rows = out.getvalue().splitlines()
    assert rows[1].split() == ["u", "tip_deg", "tilt_deg", "sigma_PM"] and len(rows) == 13
    assert [float(x) for x in rows[2].split()[:3]] == [0.0, 25.0, 0.0]
    assert [float(x) for x in rows[-1].split()[:3]] == pytest.approx([1.0, -25.0, 10.0], abs=1e-9)


def test_gimbalkit_version_and_plain_help(capsys):
    import gimbalkit
    from gimbalkit.cli import main

    with pytest.raises(SystemExit) as done:
        main(["--version"])
    assert done.value.code == 0 and capsys.readouterr().out == f"gimbalkit {gimbalkit.__version__}\n"
    with pytest.raises(SystemExit):
        main(["--help"])
    text = capsys.readouterr().out
    assert "Command line of gimbalkit: python -m gimbalkit or the gimbalkit console script." in text
    assert "``" not in text
