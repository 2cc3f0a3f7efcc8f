"""Every shell command README.md and docs/*.md show is run by a test, as written (issue 28).

A command is a line of a ```bash block (a trailing backslash continues it, `&&` separates
commands, `  # ...` ends it), or a `gimbalkit ...` / `python ...` line of a plain ``` block that
is not a synopsis (a synopsis has an upper-case placeholder such as CONFIG or DIR). `# ` lines
after a command are pieces of its documented output. Each command is either run here (RUN, in a
temporary folder holding `scenarios/`, its documented output checked) or listed in COVERED with
the test that runs it as written, or a note when no pytest can (installs, the full test command).
A newly documented command fails the first test until it is in one of the two."""
import contextlib
import io
import re
import shlex
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))
_SYNOPSIS = re.compile(r"\b[A-Z][A-Z_]{2,}\b(?!=)")  # CONFIG, DIR, SCHEDULER_HOST
# How a command line of a plain block starts: a program, a script, a subshell, a variable.
_COMMAND = re.compile(r"(gimbalkit|python|pip|bash|cmake) |scripts/\S+\.sh |\(cd |[A-Z_]+=\S+ ")

_BSK = "tests/python/test_basilisk_readme.py::test_documented_command_prints_the_documented_lines"
_INSTALL = ("an install: scripts/test.sh runs `pip install \".[test,basilisk]\" ./swig` from the "
            "checkout, and CI (.ci/run) runs scripts/test.sh")
#: Documented commands run by another test as written (file::test), or why no pytest runs them.
COVERED = {
    "pip install .": _INSTALL,
    "bash scripts/test.sh": "the full test command itself: CI (.ci/run) runs exactly it",
    "pip install '.[basilisk]'": _INSTALL,
    "pip install ./swig": _INSTALL,
    'cmake -S swig -B build/bsk-swig -G Ninja -Dbsk-sdk_DIR="$(python -c \'import bsk_sdk; '
    'print(bsk_sdk.cmake_config_dir())\')" -DPython3_EXECUTABLE="$(which python)"':
        "a developer's build of the extension (docs/basilisk.md); `pip install ./swig` in "
        "scripts/test.sh builds the same CMake project",
    "cmake --build build/bsk-swig": "the second step of that developer build",
    "PYTHONPATH=build/bsk-swig/pkg python -m pytest tests/python/test_basilisk_modules.py":
        "runs a test file of the suite, which scripts/test.sh runs",
    "scripts/dev_build.sh mybuild": "a development build (docs/DEVELOPING.md); no test runs it: "
                                    "scripts/test.sh configures and builds the same CMake tree",
    "(cd build/mybuild && ctest --output-on-failure)": "the C++ suites, which scripts/test.sh "
                                                       "runs through ctest",
    "GIMBALKIT_BUILD_DIR=build/mybuild PYTHONPATH=python python -m pytest tests/python":
        "the whole pytest suite against a development build: scripts/test.sh runs it",
    "python scenarios/scenarioStepperMotor.py --out out_stepper":
        "tests/python/test_scripts.py::test_the_readme_script_command_runs_as_written",
    "python scenarios/scenarioBasiliskGimbal.py": _BSK,
    "python scenarios/scenarioBasiliskGimbal.py --no-plots": _BSK,
    "python scenarios/scenarioBasiliskGimbal.py --exact-effector": _BSK,
    "python scenarios/scenarioBasiliskGimbal.py --exact-effector --split-integrator --no-plots":
        _BSK,
    "python scenarios/scenarioBasiliskGimbal.py --config "
    "scenarios/gimbalThrusterPointingSimultaneous.toml --exact-effector --split-integrator": _BSK,
    "python scenarios/scenarioBasiliskGimbal.py --config scenarios/twoGimbaledThrusters.toml "
    "--exact-effector --split-integrator --no-plots": _BSK,
    "python scenarios/scenarioBasiliskGimbal.py --config scenarios/twoArraysAndGimbaledBoom.toml "
    "--exact-effector --split-integrator --no-plots": _BSK,
}
#: Documented `gimbalkit run` commands run here, with the files each must write.
RUN = {
    "gimbalkit run scenarios/gimbalThrusterPointing.toml --out out":
        {"states.csv", "config.resolved.toml", "fig7_motor_angles.png", "motor_torques.png"},
    "gimbalkit run scenarios/gimbalThrusterPointingSimultaneous.toml --out out_simultaneous":
        {"states.csv", "motor_torques.png"},
    "gimbalkit run scenarios/twoArraysAndGimbaledBoom.toml --out out_tree":
        {"states.csv", "bodies.png"},
    "gimbalkit run scenarios/twoGimbaledThrusters.toml --out out_two_gimbals":
        {"states.csv", "bodies.png", "motor_torques_boom_gimbal.png"},
    "gimbalkit run scenarios/motorMargins.toml --out out_margins":
        {"states.csv", "margins.png", "motor_torques.png"},
}


def _block_lines(lang: str, block: str) -> list[str]:
    """The command lines of one fenced block (continuations joined) and, in a bash block, its
    `# ` output lines."""
    lines, pending = [], ""
    for raw in block.splitlines():
        if raw.endswith("\\"):
            pending += raw[:-1].strip() + " "
            continue
        text, pending = (pending + raw.strip()).strip(), ""
        if lang == "bash" and text:
            lines.append(text)
        elif _COMMAND.match(text) and not _SYNOPSIS.search(text.split("  #")[0]):
            lines.append(text)
    return lines


def documented() -> list[tuple[str, str, list[str]]]:
    """(file, command, documented output pieces) of every command of README.md and docs/*.md."""
    out: list[tuple[str, str, list[str]]] = []
    for path in DOCS:
        for lang, block in re.findall(r"```(\w*)\n(.*?)```", path.read_text(), flags=re.S):
            if lang not in ("bash", ""):
                continue
            first = len(out)
            for line in _block_lines(lang, block):
                if line.startswith("#"):
                    if len(out) > first:
                        out[-1][2].append(line.lstrip("#").strip())
                    continue
                line = line.split("  #")[0]
                for command in [line] if line.startswith("(") else line.split(" && "):
                    out.append((path.name, re.sub(r"\s+", " ", command).strip(), []))
    return out


def test_every_documented_command_is_run_by_a_test():
    found = documented()
    assert len(found) >= len(RUN) + 10  # the parser still finds the docs' commands
    missing = [(f, c) for f, c, _ in found if c not in RUN and c not in COVERED]
    assert not missing, ("documented commands no test runs (run them in this file's RUN or "
                         f"name the test in COVERED): {missing}")
    stale = sorted((set(COVERED) | set(RUN)) - {c for _, c, _ in found})
    assert not stale, f"listed but no longer documented: {stale}"


@pytest.mark.parametrize("test", sorted({v for v in COVERED.values() if "::" in v}))
def test_a_covering_test_exists(test):
    path, name = test.split("::")
    assert f"def {name}(" in (ROOT / path).read_text()


@pytest.mark.parametrize("command", sorted(RUN))
def test_a_documented_run_runs_as_written(command, tmp_path, monkeypatch):
    from gimbalkit.cli import main

    (tmp_path / "scenarios").symlink_to(ROOT / "scenarios")
    monkeypatch.chdir(tmp_path)
    argv = shlex.split(command)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(argv[1:]) == 0
    text = out.getvalue()
    folder = argv[argv.index("--out") + 1]
    assert f"output written to {folder}/: " in text  # the README: "prints where the output went"
    assert RUN[command] <= {p.name for p in (tmp_path / folder).iterdir()}
    for _, c, pieces in documented():
        if c == command:
            assert all(p in text for p in pieces), (pieces, text)
