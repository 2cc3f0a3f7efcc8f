"""One Monte Carlo run on a worker: the dispersed config, the per-process table cache, the table
noise, the scenario, and what is recorded of it: the last row of every column of its states
data, the peak of every ``*_torque_Nm`` column, the momentum drifts, the pointing error and the
run's warnings."""
from __future__ import annotations

import hashlib
import math
import os
import time
import warnings
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from .campaign import gimbal_tables, run_values
from .config import ScenarioConfig

__all__ = ["RunSpec", "run_one", "run_chunk", "packed_outputs", "OUTPUT_COLUMNS", "PEAK_PREFIX",
           "MIN_PREFIX"]

#: Outputs of every run besides the final row of its states columns and the peak torques.
OUTPUT_COLUMNS = ("max_P_drift_kg_m_s", "max_H_drift_kg_m2_s", "pointing_error_deg")
#: ``max_abs.<column>``: the largest |value| of a ``*_torque_Nm`` column over the run. The dot
#: keeps these apart from every states column (body names are letters, digits and _).
PEAK_PREFIX = "max_abs."
#: ``min.<motor>_torque_margin``: a motor's minimum torque margin over the run, its velocity
#: jumps' impulses included (docs/motors.md).
MIN_PREFIX = "min."
_MARGIN = "torque_margin"  # a motor's margin column: inf where nothing is required, so a
#                            campaign records its minimum (MIN_PREFIX), not its last row
#: Warning categories that are not about the run (library deprecations, unclosed files).
_NOT_RUN_WARNINGS = (DeprecationWarning, PendingDeprecationWarning, ImportWarning,
                     ResourceWarning)


@dataclass(frozen=True)
class RunSpec:
    """Everything a worker needs for run ``index`` besides the base config."""

    index: int
    values: dict
    keep: str
    seed: int
    table_noise_deg: float
    #: (path, sha256) of the campaign's input files: a table is checked against it when a
    #: worker loads it, so a file changed during a campaign fails the runs, not silently
    inputs: tuple = ()


# per worker process: (path, (i, j), columns, stamp, interpolation) -> (table, warnings)
_TABLES: dict[tuple, Any] = {}
TABLE_LOADS = 0  # tables this process has loaded (the tests check it is one per worker)


class InputChangedError(RuntimeError):
    """A file the campaign read when it started has different content now."""


def _load_table(t, view, inputs: tuple) -> tuple[Any, tuple[str, ...]]:
    """Table ``t`` read (its content checked against the campaign's digest) and interpolated
    as body's [gimbal] section (``view``) says; its load warnings."""
    from .tables import interpolated_table, read_table

    if not os.path.isfile(t.path):
        raise FileNotFoundError(f"{t.where}: the table of body {t.body!r}: no such file: "
                                f"{t.path!r}")
    with open(t.path, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    expected = dict(inputs).get(t.path)
    if expected is not None and digest != expected:
        raise InputChangedError(f"{t.where}: the table {t.path!r} changed since the campaign "
                                f"started (sha256 {expected[:12]}... then, {digest[:12]}... "
                                "now): restore it, or start a new campaign")
    with warnings.catch_warnings(record=True) as caught:  # recorded with every run using it
        warnings.simplefilter("always")
        table = read_table(t.path, t.euler_sequence[0], t.euler_sequence[1], t.columns,
                           lambda k: view.where("gimbal", k))
    return interpolated_table(view, table), tuple(str(w.message) for w in caught)


def _check_curves(cfg: ScenarioConfig, inputs: tuple) -> None:
    """The run's pull-out curves (read with its config) are those the campaign started with."""
    from .motors import curve_files

    expected = dict(inputs)
    for path, digest in curve_files(cfg):
        if expected.get(path, digest) != digest:
            raise InputChangedError(f"the pull-out curve {path!r} changed since the campaign "
                                    f"started (sha256 {expected[path][:12]}... then, "
                                    f"{digest[:12]}... now): restore it, or start a new campaign")


def _worker_table(cfg: ScenarioConfig, inputs: tuple = ()) -> tuple[Any, tuple[str, ...]]:
    """The (table, its load warnings) of the config's gimbal body, loaded once per process;
    (None, ()) unless there is exactly one gimbal body (run_scenario then loads them)."""
    from .chain import chain_view

    global TABLE_LOADS
    tables = gimbal_tables(cfg)
    if len(tables) != 1:
        return None, ()
    t = tables[0]
    view = chain_view(cfg, t.index)
    try:  # a file changed since it was cached (a long-lived cluster) is loaded again
        st = os.stat(t.path)
        stamp = (st.st_mtime_ns, st.st_size)
    except OSError:
        stamp = None  # _load_table names the missing file
    k = (t.path, t.euler_sequence, t.columns, stamp, view.gimbal.interpolation,
         view.gimbal.table_sigma_deg)
    if k not in _TABLES:
        _TABLES[k] = _load_table(t, view, inputs)
        TABLE_LOADS += 1
    return _TABLES[k]


def _noisy_table(table, std_deg: float, seed: int, index: int):
    """The table with N(0, std_deg) added to every tip and tilt entry, from (seed, index),
    interpolated as ``table`` is (a cubic table's smoothing spline smooths the noisy values)."""
    from . import _core as gk

    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(index, 1)))
    tip = np.degrees(table.tipGrid)
    tilt = np.degrees(table.tiltGrid)
    tip = tip + rng.normal(0.0, std_deg, size=tip.shape)
    tilt = tilt + rng.normal(0.0, std_deg, size=tilt.shape)
    noisy = gk.LookupTable.fromGrid(np.degrees(table.motor1Nodes), np.degrees(table.motor2Nodes),
                                    tip, tilt, eulerI=table.eulerI, eulerJ=table.eulerJ,
                                    clamp=table.clamps)
    if table.interpolation == gk.TableInterpolation.kSlerp:
        return noisy
    return noisy.withInterpolation(table.interpolation, table.smoothingSigma)


def _outputs(cfg: ScenarioConfig, nominal, res) -> dict[str, float]:
    """The last row of every column, the peak |torque| of every *_torque_Nm column, the
    momentum drifts and the pointing error."""
    d = res.data
    out = {c: float(v[-1]) for c, v in d.items() if not c.endswith(_MARGIN)}
    derived = {"max_P_drift_kg_m_s": float(res.max_drift["P_N"]),
               "max_H_drift_kg_m2_s": float(res.max_drift["H_N"])}
    error = _pointing_error_deg(cfg, nominal, d)
    if error is not None:
        derived["pointing_error_deg"] = error
    for c, v in d.items():
        if c.endswith("_torque_Nm"):
            derived[PEAK_PREFIX + c] = float(np.max(np.abs(v)))
    for low in res.margins:  # with the jumps' impulses; none when nothing was required
        if math.isfinite(low.margin):
            derived[MIN_PREFIX + low.model.prefix + _MARGIN] = low.margin
    clash = [c for c in derived if c in out]
    if clash:
        raise RuntimeError(f"the run's states columns {clash} have the names of derived "
                           "outputs: rename the body whose columns they are")
    out.update(derived)
    return out


def _dedup(messages: list[str]) -> list[str]:
    return list(dict.fromkeys(messages))


def run_one(spec: RunSpec, base: ScenarioConfig) -> dict:
    """Run one dispersed scenario; never raises for a bad run (the error is recorded).
    ``run_s`` and ``cpu_s`` (wall and CPU seconds of the run) and ``loop_s`` (of its simulation
    loop, a finished run's) are for the campaign's bookkeeping and the benchmarks, not recorded:
    they differ from one execution to the next."""
    from .scenario import run_scenario

    t0, c0 = time.perf_counter(), time.thread_time()
    out: dict[str, Any] = {"index": spec.index, "status": "ok", "error": "", "outputs": {}}
    messages: list[str] = []
    try:
        cfg = run_values(base, spec.values)
        _check_curves(cfg, spec.inputs)
        nominal, table_warnings = _worker_table(cfg, spec.inputs)
        messages += table_warnings
        table = (_noisy_table(nominal, spec.table_noise_deg, spec.seed, spec.index)
                 if spec.table_noise_deg and nominal is not None else nominal)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            res = run_scenario(cfg, None, plots=False, quiet=True, table=table,
                               warn=messages.append)
        messages += [str(w.message) for w in caught
                     if not issubclass(w.category, _NOT_RUN_WARNINGS)]
        out["outputs"] = _outputs(cfg, nominal, res)
        out["loop_s"] = res.wall_time_s
        if spec.keep == "states":
            out["states"] = res.data
    except Exception as exc:  # noqa: BLE001 - a run that raises is recorded; the campaign goes on
        out.update(status="error", error=f"{type(exc).__name__}: {exc}", outputs={})
    out["warnings"] = _dedup(messages)
    out["run_s"] = time.perf_counter() - t0
    out["cpu_s"] = time.thread_time() - c0
    return out


def run_chunk(specs: list[RunSpec], base: ScenarioConfig, runner: Callable) -> list[dict]:
    """One Dask task: consecutive runs on one worker; a run that raises is recorded alone.
    Each result's outputs are packed as (names, values), the names one tuple shared by the
    task's runs (sent once)."""
    out = []
    names: tuple[str, ...] = ()
    for spec in specs:
        try:
            r = runner(spec, base)
        except Exception as exc:  # noqa: BLE001 - recorded; the other runs go on
            r = {"index": spec.index, "status": "error", "error": f"{type(exc).__name__}: {exc}",
                 "outputs": {}, "warnings": []}
        r_names, values = packed_outputs(r)
        if r_names == names:
            r_names = names
        elif r_names:
            names = r_names
        r["outputs"] = (r_names, values)
        out.append(r)
    return out


def packed_outputs(result: dict) -> tuple[tuple[str, ...], list]:
    """A result's outputs as (names, values), from a dict or already packed."""
    out = result.get("outputs") or {}
    if isinstance(out, tuple):
        return out
    return tuple(out), list(out.values())


def _gimbal_body(cfg: ScenarioConfig):
    """The first gimbal body and the direction of its first thruster (+z of P without one)."""
    b = next((b for b in cfg.bodies if b.drive == "gimbal"), None)
    if b is None:
        return None, None
    direction = next((t.direction_P for t in cfg.thrusters if t.body == b.name),
                     (0.0, 0.0, 1.0))
    return b, np.asarray(direction)


def _pointing_error_deg(cfg: ScenarioConfig, nominal, d: dict) -> float | None:
    """[deg] angle between the thrust axis (in M) of the gimbal body at the end of the run and
    the commanded one: the tip/tilt reference, or the nominal (undispersed) table at the
    commanded motor angles. None without a gimbal body (or its table)."""
    from . import _core as gk

    b, axis = _gimbal_body(cfg)
    if b is None or nominal is None:
        return None
    stem = f"{b.name}_sigma_PM" if f"{b.name}_sigma_PM_1" in d else "sigma_PM"
    dcm_PM = gk.mrpToDcm(np.array([d[f"{stem}_{i}"][-1] for i in (1, 2, 3)]))
    if b.command.tip_tilt_deg is not None:
        i, j = b.gimbal.euler_sequence
        ref_PM = gk.euler2ToDcm(i, j, *np.radians(b.command.tip_tilt_deg))
    else:
        step = math.radians(b.motors.step_angle_deg)
        th = [math.radians(a) + s * step for a, s in zip(b.motors.initial_angles_deg,
                                                          b.command.steps)]
        ref_PM = nominal.dcm(th[0], th[1])
    a, r = dcm_PM.T @ axis, ref_PM.T @ axis
    return math.degrees(math.atan2(np.linalg.norm(np.cross(a, r)), float(a @ r)))
