"""One Monte Carlo run on a worker: the dispersed config, the per-process table cache, the table
noise, the scenario and the outputs recorded per run."""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from .campaign import run_values
from .config import ScenarioConfig

__all__ = ["RunSpec", "run_one", "run_chunk", "OUTPUT_COLUMNS"]

#: Outputs of every run besides the final states.csv row.
OUTPUT_COLUMNS = ("max_P_drift_kg_m_s", "max_H_drift_kg_m2_s", "pointing_error_deg")


@dataclass(frozen=True)
class RunSpec:
    """Everything a worker needs for run ``index`` besides the base config."""

    index: int
    values: dict
    keep: str
    seed: int
    table_noise_deg: float


_TABLES: dict[tuple, Any] = {}  # per worker process: (path, (i, j), stamp, interp.) -> table
TABLE_LOADS = 0  # tables this process has loaded (the tests check it is one per worker)


def _worker_table(cfg: ScenarioConfig):
    global TABLE_LOADS
    from .scenario import _load_table, resolve_table_path

    path = resolve_table_path(cfg)
    try:  # a file changed since it was cached (a long-lived cluster) is loaded again
        st = os.stat(path)
        stamp = (st.st_mtime_ns, st.st_size)
    except OSError:
        stamp = None  # _load_table names the missing file
    k = (path, tuple(cfg.gimbal.euler_sequence), stamp, cfg.gimbal.interpolation,
         cfg.gimbal.table_sigma_deg)
    t = _TABLES.get(k)
    if t is None:
        t = _TABLES[k] = _load_table(cfg)
        TABLE_LOADS += 1
    return t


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


def run_one(spec: RunSpec, base: ScenarioConfig) -> dict:
    """Run one dispersed scenario; never raises for a bad run (the error is recorded)."""
    from .scenario import CSV_COLUMNS, EXTRA_COLUMNS, run_scenario

    out: dict[str, Any] = {"index": spec.index, "status": "ok", "error": "", "outputs": {}}
    try:
        cfg = run_values(base, spec.values)
        nominal = _worker_table(cfg)
        table = (_noisy_table(nominal, spec.table_noise_deg, spec.seed, spec.index)
                 if spec.table_noise_deg else nominal)
        res = run_scenario(cfg, None, plots=False, quiet=True, table=table)
        d = res.data
        outputs = {c: float(d[c][-1]) for c in CSV_COLUMNS + EXTRA_COLUMNS}
        for stem, name in (("P_N", "max_P_drift_kg_m_s"), ("H_N", "max_H_drift_kg_m2_s")):
            v = np.column_stack([d[f"{stem}_{i}"] for i in (1, 2, 3)])
            outputs[name] = float(np.max(np.linalg.norm(v - v[0], axis=1)))
        outputs["pointing_error_deg"] = _pointing_error_deg(cfg, nominal, res)
        out["outputs"] = outputs
        out["loop_s"] = res.wall_time_s
        if spec.keep == "states":
            out["states"] = d
    except Exception as exc:  # noqa: BLE001 - a run that raises is recorded; the campaign goes on
        out["status"] = "error"
        out["error"] = f"{type(exc).__name__}: {exc}"
        out["outputs"] = {}
    return out


def run_chunk(specs: list[RunSpec], base: ScenarioConfig, runner: Callable) -> list[dict]:
    """One Dask task: consecutive runs on one worker; a run that raises is recorded alone."""
    out = []
    for spec in specs:
        try:
            out.append(runner(spec, base))
        except Exception as exc:  # noqa: BLE001 - recorded; the other runs go on
            out.append({"index": spec.index, "status": "error",
                        "error": f"{type(exc).__name__}: {exc}", "outputs": {}})
    return out


def _pointing_error_deg(cfg: ScenarioConfig, nominal, res) -> float:
    """[deg] angle between the thrust axis (in M) at the end of the run and the commanded one:
    the tip/tilt reference, or the nominal (undispersed) table at the commanded motor angles."""
    from . import _core as gk

    d = res.data
    sigma = np.array([d[f"sigma_PM_{i}"][-1] for i in (1, 2, 3)])
    dcm_PM = gk.mrpToDcm(sigma)
    if cfg.command.tip_tilt_deg is not None:
        i, j = cfg.gimbal.euler_sequence
        ref_PM = gk.euler2ToDcm(i, j, *np.radians(cfg.command.tip_tilt_deg))
    else:
        step = math.radians(cfg.motors.step_angle_deg)
        th = [math.radians(a) + s * step for a, s in zip(cfg.motors.initial_angles_deg,
                                                          res.steps)]
        ref_PM = nominal.dcm(th[0], th[1])
    axis = np.asarray(cfg.thruster.direction_P)
    a, b = dcm_PM.T @ axis, ref_PM.T @ axis
    return math.degrees(math.atan2(np.linalg.norm(np.cross(a, b)), float(a @ b)))
