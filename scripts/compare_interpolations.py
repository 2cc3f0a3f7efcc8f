#!/usr/bin/env python3
"""Slerp against cubic interpolation of the default table (issue 22; docs/gimbal.md, "Cubic
interpolation"): motor torques against the table's own mechanism, velocity jumps, and a noisy
(measured) table interpolated or smoothed.

The reference is the mechanism of scripts/make_default_table.py sampled every 0.25 deg and
splined: its torque error is (2 / 0.25)^3 = 512 times below the 2 deg cubic's (the torque follows
the Jacobian columns, whose spline error is O(h^3)). Every run is the paper's scenario (256 + 256
steps of 0.5 deg, 1 s each) with the table passed to run_scenario; the error of a run is
max_t,motor |tau - tau_ref| / max_t,motor |tau_ref|. Velocity jumps are the hub dynamics'
IntegrationStats.velocityJumps of a simultaneous run with 0.7 deg steps, which cross nodes while
turning (the paper's 0.5 deg steps cross them at rest only).

Usage: GIMBALKIT_BUILD_DIR=build/NAME PYTHONPATH=python python scripts/compare_interpolations.py
       [--figure docs/interpolation_torques.png] [--seeds 5]
"""
from __future__ import annotations

import argparse
import contextlib
import importlib.util
import math
import os
import sys

import numpy as np

import gimbalkit as gk
from gimbalkit import scenario
from gimbalkit.config import parse_config

HERE = os.path.dirname(os.path.abspath(__file__))
CUBIC = gk.TableInterpolation.kCubic
REFERENCE_STEP_DEG = 0.25
NOISE_DEG = 0.01
MOTION_END_S = 512.0  # the paper's 256 + 256 steps of 1 s


def mechanism_table(step_deg: float):
    """The default table's mechanism on a step_deg grid over 0..128 deg (a LookupTable)."""
    spec = importlib.util.spec_from_file_location("mdt", os.path.join(HERE, "make_default_table.py"))
    mdt = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mdt)
    nodes = np.arange(0.0, mdt.GRID_MAX_DEG + 0.5 * step_deg, step_deg)
    t1, t2 = np.meshgrid(nodes, nodes, indexing="ij")
    tip, tilt = mdt.tip_tilt_deg(t1, t2)
    return gk.LookupTable.fromGrid(nodes, nodes, tip, tilt)


@contextlib.contextmanager
def hub_capture(out: list):
    """Keeps every SpacecraftHubDynamics the scenario builds (to read its IntegrationStats)."""
    cls = gk.SpacecraftHubDynamics

    def make(*args):
        h = cls(*args)
        out.append(h)
        return h

    scenario.gk.SpacecraftHubDynamics = make
    try:
        yield
    finally:
        scenario.gk.SpacecraftHubDynamics = cls


def run(table, **gimbal_motors):
    """Torques (n, 2) [N m] and velocity jumps of the paper's scenario with these overrides."""
    data: dict = {"gimbal": {}, "motors": {}, "command": {}}
    for k, v in gimbal_motors.items():
        section, key = k.split("__")
        data[section][key] = v
    hubs: list = []
    with hub_capture(hubs):
        r = scenario.run_scenario(parse_config(data), None, plots=False, table=table)
    tau = np.column_stack([r.data["motor1_torque_Nm"], r.data["motor2_torque_Nm"]])
    return tau, hubs[-1].state.stats.velocityJumps, r.data["time_s"]


def error(tau, ref) -> float:
    return float(np.max(np.abs(tau - ref)) / np.max(np.abs(ref)))


def noisy(table, seed: int):
    rng = np.random.default_rng(seed)
    tip = np.degrees(table.tipGrid) + rng.normal(0.0, NOISE_DEG, table.tipGrid.shape)
    tilt = np.degrees(table.tiltGrid) + rng.normal(0.0, NOISE_DEG, table.tiltGrid.shape)
    return gk.LookupTable.fromGrid(np.degrees(table.motor1Nodes), np.degrees(table.motor2Nodes),
                                   tip, tilt)


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--figure", default=None, help="write the comparison figure (PNG) here")
    ap.add_argument("--seeds", type=int, default=5, help="noisy tables (seeds 1..N)")
    args = ap.parse_args(argv)
    slerp = gk.defaultTable()
    cubic = slerp.withInterpolation(CUBIC)
    ref = mechanism_table(REFERENCE_STEP_DEG).withInterpolation(CUBIC)
    print(f"reference: the mechanism every {REFERENCE_STEP_DEG} deg, cubic")
    cases = {"step_geodesic, sequential": {"gimbal__kinematics": "step_geodesic"},
             "table, sequential": {"gimbal__kinematics": "table"},
             "table, simultaneous": {"gimbal__kinematics": "table",
                                     "motors__order": "simultaneous"}}
    curves = {}
    for name, over in cases.items():
        tau_ref, _, t = run(ref, **over)
        for label, tab in (("slerp", slerp), ("cubic", cubic)):
            tau, jumps, _ = run(tab, **over)
            print(f"  {name:27s} {label}: torque error {100 * error(tau, tau_ref):6.3f} % of the "
                  f"peak {np.max(np.abs(tau_ref)):.4g} N m")
            if name == "table, sequential":
                curves[label] = (t, tau - tau_ref, np.max(np.abs(tau_ref)))
    jumpy = {"gimbal__kinematics": "table", "motors__order": "simultaneous",
             "motors__step_angle_deg": 0.7, "command__steps": [150, 150]}
    for label, tab in (("slerp", slerp), ("cubic", cubic)):
        _, jumps, _ = run(tab, **jumpy)
        print(f"  0.7 deg steps, simultaneous, {label}: {jumps} velocity jumps")
    tau_ref, _, t = run(ref, gimbal__kinematics="table")
    errs: dict[str, list[float]] = {"slerp": [], "cubic": [], "cubic smoothing": []}
    for seed in range(1, args.seeds + 1):
        n = noisy(slerp, seed)
        tables = {"slerp": n, "cubic": n.withInterpolation(CUBIC),
                  "cubic smoothing": n.withInterpolation(CUBIC, math.radians(NOISE_DEG))}
        for label, tab in tables.items():
            tau, _, _ = run(tab, gimbal__kinematics="table")
            errs[label].append(error(tau, tau_ref))
            if seed == 1:
                curves[f"noisy, {label}"] = (t, tau - tau_ref, np.max(np.abs(tau_ref)))
    print(f"noise N(0, {NOISE_DEG} deg) on tip and tilt, table kinematics, sequential, "
          f"{args.seeds} seeds (mean, max):")
    for label, e in errs.items():
        print(f"  {label:16s} {100 * np.mean(e):6.2f} %  {100 * np.max(e):6.2f} %")
    if args.figure:
        figure(curves, args.figure)
        print("wrote", args.figure)
    return 0


def figure(curves: dict, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for ax, keys, title in ((axes[0], ("slerp", "cubic"), "the default table"),
                            (axes[1], ("noisy, slerp", "noisy, cubic", "noisy, cubic smoothing"),
                             f"the default table + N(0, {NOISE_DEG} deg) (seed 1)")):
        for k in keys:
            t, d, peak = curves[k]
            moving = t < MOTION_END_S
            ax.plot(t[moving], 100 * np.max(np.abs(d[moving]), axis=1) / peak, lw=0.7, label=k)
        ax.set_ylabel("max_motor |tau - tau_ref| [% of peak]", fontsize=8)
        ax.set_title(f"motor torque error, table kinematics, paper maneuver, {title}",
                     fontsize=9)
        ax.set_yscale("log")
        ax.set_ylim(1e-6, 1e2)
        ax.legend(loc="lower right", fontsize=8)
    axes[1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
