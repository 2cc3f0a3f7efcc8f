"""Harness of the fuzz suite (tests/python/test_fuzz.py): runs one input the way a user would and
asserts what every outcome must satisfy, whatever the input was.

    check_cli_run(tmp_path, config_text, table_bytes=None, out_kind="new")
        runs `gimbalkit run` in-process on a config (and a table file t.csv beside it) into an
        output folder prepared as out_kind (OUT_KINDS), within TIME_LIMIT_S, and asserts:
        exit 0 -> a complete, valid output (every file of the manifest, its row count and
        hashes, the columns, every value finite, no temporary folder left);
        exit != 0 -> one "gimbalkit: error: ..." line naming the input (file:line where it has
        one), no traceback, and the output folder exactly as before (or still absent).
    check_table_text(text_bytes, source) / check_api_call(fn, args)
        the same for the table parser and for calls into the Python API.

To fuzz configs (after the typed config lands), add a Hypothesis strategy of config texts and a
test `@given(config_texts()) def test_...(config): check_cli_run(tmp, config)`; the invariants
are the same for every input kind.
"""
from __future__ import annotations

import contextlib
import hashlib
import io
import json
import math
import re
import signal
from pathlib import Path

import numpy as np

import gimbalkit as gk
from gimbalkit.cli import main
from gimbalkit.motors import MARGIN_STEMS
from gimbalkit.scenario import CSV_COLUMNS, EXTRA_COLUMNS

TIME_LIMIT_S = 20.0  # one CLI run of a fuzz case (they simulate a few seconds)
#: How the output folder is prepared before a run.
OUT_KINDS = ("new", "previous", "nested_new", "foreign", "file", "symlink", "empty_arg",
             "unicode")
#: pybind11's own messages that name no argument: a failed cast, and a property setter's
#: "(): incompatible function arguments ... arg0".
BAD_PYBIND = (re.compile("Unable to cast"), re.compile(r"C\+\+ type"),
              re.compile(r"^\(\): incompatible function arguments"))


class Hang(Exception):
    pass


@contextlib.contextmanager
def time_limit(seconds: float):
    def on_alarm(_signum, _frame):
        raise Hang(f"still running after {seconds} s")

    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def snapshot(folder: Path) -> dict[str, bytes] | None:
    if not folder.exists() and not folder.is_symlink():
        return None
    if folder.is_symlink() or not folder.is_dir():
        return {"<not a folder>": folder.read_bytes() if folder.is_file() else b"link"}
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


def prepare_out(tmp: Path, kind: str, previous_config: Path | None) -> tuple[str, Path]:
    """The --out argument and the folder it names, prepared as `kind`."""
    if kind == "empty_arg":
        return "", tmp / "never"
    out = tmp / ("out" if kind != "unicode" else "résultat ü")
    if kind == "nested_new":
        out = tmp / "a" / "b" / "out"
    elif kind == "previous":
        assert previous_config is not None
        assert main(["run", str(previous_config), "--out", str(out), "--no-plots",
                     "--quiet"]) == 0
    elif kind == "foreign":
        out.mkdir()
        (out / "my_notes.txt").write_text("keep me")
    elif kind == "file":
        out.write_text("a file, not a folder")
    elif kind == "symlink":
        target = tmp / "elsewhere"
        target.mkdir()
        out.symlink_to(target)
    return str(out), out


def _leftovers(out: Path) -> list[str]:
    parent = out.parent
    if not parent.exists():
        return []
    return [p.name for p in parent.iterdir() if ".gimbalkit-" in p.name]


def check_complete_output(out: Path) -> None:
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["complete"] is True
    assert sorted(p.name for p in out.iterdir()) == manifest["files"]
    raw = (out / "states.csv").read_bytes()
    assert hashlib.sha256(raw).hexdigest() == manifest["states.csv"]["sha256"]
    resolved = (out / "config.resolved.toml").read_bytes()
    assert hashlib.sha256(resolved).hexdigest() == manifest["config.resolved.toml"]["sha256"]
    lines = raw.decode("ascii").splitlines()
    header, paper = lines[0].split(","), CSV_COLUMNS + EXTRA_COLUMNS
    # the paper's columns, then a modelled motor's margins (docs/motors.md) if any
    assert header[:len(paper)] == paper
    assert all(c.endswith(MARGIN_STEMS) for c in header[len(paper):]), header[len(paper):]
    assert len(lines) - 1 == manifest["states.csv"]["rows"] >= 1
    data = np.loadtxt(io.StringIO("\n".join(lines[1:])), delimiter=",", ndmin=2)
    assert data.shape[1] == len(header)
    finite = np.isfinite(data)
    margins = [k for k, c in enumerate(header) if c.endswith("_torque_margin")]
    finite[:, margins] |= data[:, margins] == np.inf  # inf: nothing required
    assert np.all(finite)
    t = data[:, 0]
    assert t[0] == 0.0 and np.all(np.diff(t) > 0)


def check_cli_run(tmp: Path, config_text: str | bytes, table_bytes: bytes | None = None,
                  out_kind: str = "new", must_name: tuple[str, ...] = ()) -> tuple[int, str]:
    """Run one case (see the module docstring); returns (exit code, stderr)."""
    tmp.mkdir(parents=True, exist_ok=True)
    cfg = tmp / "case.toml"
    cfg.write_bytes(config_text.encode("utf-8") if isinstance(config_text, str) else config_text)
    if table_bytes is not None:
        (tmp / "t.csv").write_bytes(table_bytes)
    good = tmp / "good.toml"
    good.write_text("[simulation]\nstop_time_s = 1.0\n[command]\nsteps = [1, 1]\n")
    arg, out = prepare_out(tmp, out_kind, good)
    before = snapshot(out)
    err, std = io.StringIO(), io.StringIO()
    with time_limit(TIME_LIMIT_S), contextlib.redirect_stderr(err), contextlib.redirect_stdout(std):
        rc = main(["run", str(cfg), "--out", arg, "--no-plots"])
    stderr = err.getvalue()
    assert "Traceback" not in stderr and "internal error" not in stderr, stderr
    assert _leftovers(out) == [], _leftovers(out)
    if rc == 0:
        check_complete_output(out)
        assert all(line.startswith("gimbalkit: warning: ") for line in stderr.splitlines()), stderr
    else:
        assert rc == 2, (rc, stderr)
        errors = [line for line in stderr.splitlines() if line.startswith("gimbalkit: error: ")]
        assert len(errors) == 1, stderr
        assert snapshot(out) == before, "a failed run changed the output folder"
        if out_kind == "nested_new":
            assert not (tmp / "a").exists(), "a failed run left the folders it made"
        for name in must_name:
            assert name in errors[0], (name, errors[0])
    return rc, stderr


def check_table_file(path: Path) -> tuple[gk.LookupTable | None, str]:
    """The table loads sane (then (table, "")), or raises ValueError starting
    '<path>:<line>:' (then (None, message))."""
    import warnings

    source = str(path)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            table = gk.LookupTable.fromFile(source)
    except ValueError as exc:
        msg = str(exc)
        assert re.match(re.escape(source) + r":\d+(:| and )", msg), msg
        return None, msg
    assert [str(w.message) for w in caught] == list(table.warnings)
    assert len(table.warnings) <= 2  # one per kind: repeats, jumps
    for grid in (table.tipGrid, table.tiltGrid):
        assert np.all(np.isfinite(grid)) and np.max(np.abs(grid)) <= math.pi
    n1, n2 = table.motor1Nodes, table.motor2Nodes
    tt = table.tipTiltMany(np.linspace(n1[0], n1[-1], 5), np.linspace(n2[-1], n2[0], 5))
    assert np.all(np.isfinite(tt))
    return table, ""


def check_api_call(fn, args) -> None:
    """A call succeeds or raises TypeError/ValueError/IndexError/OverflowError whose message
    is not pybind11's internal one."""
    try:
        with time_limit(5.0):
            fn(*args)
    except (TypeError, ValueError, IndexError, OverflowError) as exc:
        msg = str(exc)
        assert not any(b.search(msg) for b in BAD_PYBIND), msg
