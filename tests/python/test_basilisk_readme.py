"""The Basilisk commands of README.md ("Inside Basilisk") and docs/basilisk.md run as written and
print what the docs say: each `python scenarios/scenarioBasiliskGimbal.py ...` line of a bash block,
followed by `# ` lines, each a piece of one output line. Run from the repository's root with
matplotlib's non-interactive backend (the figures are made, not shown).

Skipped when Basilisk or the extension is not installed (pip install '.[basilisk]' ./swig);
GIMBALKIT_REQUIRE_BASILISK=1 turns the skip into a failure (CI)."""
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
from basilisk_required import require_basilisk_and_extension

require_basilisk_and_extension()

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = "python scenarios/scenarioBasiliskGimbal.py"
kTimeout_s = 600


def _section(text: str, title: str) -> str:
    start = text.index(f"## {title}\n")
    end = text.find("\n## ", start + 1)
    return text[start:] if end < 0 else text[start:end]


def _documented(path: Path, section: str | None) -> list[tuple[str, list[str]]]:
    """(command, expected output pieces) of every scenarioBasiliskGimbal command in the bash
    blocks of the file (of its section `section`)."""
    text = path.read_text()
    if section is not None:
        text = _section(text, section)
    out: list[tuple[str, list[str]]] = []
    for block in re.findall(r"```bash\n(.*?)```", text, flags=re.S):
        for line in block.splitlines():
            if line.startswith(SCRIPT):
                out.append((line.split("  #")[0].strip(), []))
            elif line.startswith("# ") and out:
                out[-1][1].append(line[2:].strip())
    return out


CASES = (_documented(ROOT / "README.md", "Inside Basilisk")
         + _documented(ROOT / "docs" / "basilisk.md", None))


def test_the_docs_document_the_commands_the_issue_names():
    commands = [c for c, _ in CASES]
    for flags in ("", " --no-plots", " --exact-effector"):
        assert SCRIPT + flags in commands
    assert any("gimbalThrusterPointingSimultaneous.toml --exact-effector --split-integrator" in c
               for c in commands)
    assert any("twoGimbaledThrusters.toml" in c for c in commands)
    assert all(expected for _, expected in CASES)  # every command says what it prints


@pytest.mark.parametrize("command, expected", CASES, ids=[c[len(SCRIPT):] or "(no flags)"
                                                          for c, _ in CASES])
def test_documented_command_prints_the_documented_lines(command, expected):
    argv = [sys.executable] + shlex.split(command)[1:]
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=kTimeout_s)
    assert done.returncode == 0, done.stderr
    lines = [line.strip() for line in done.stdout.splitlines()]
    for piece in expected:
        assert any(piece in line for line in lines), f"{piece!r} not in:\n{done.stdout}"
