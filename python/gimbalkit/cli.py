"""Command line of gimbalkit: ``python -m gimbalkit`` or the ``gimbalkit`` console script.

    gimbalkit run CONFIG.toml --out DIR [--no-plots] [--quiet]
    gimbalkit mc CAMPAIGN.toml --out DIR [--workers N] [--scheduler ADDRESS] [--resume] [--quiet]
    gimbalkit demo
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np


def _demo(_args: argparse.Namespace) -> int:
    """Slerp between two tip/tilt attitudes, printing the interpolated tip/tilt."""
    from . import _core

    tip0, tilt0, tip1, tilt1 = np.radians([25.0, 0.0, -25.0, 10.0])
    dcm0 = _core.euler2ToDcm(1, 2, tip0, tilt0)
    dcm1 = _core.euler2ToDcm(1, 2, tip1, tilt1)
    print("slerp between (tip, tilt) = (25, 0) deg and (-25, 10) deg, (1-2) sequence")
    print(f"{'u':>5} {'tip_deg':>12} {'tilt_deg':>12} {'sigma_PM':>40}")
    for u in np.linspace(0.0, 1.0, 11):
        dcm = _core.slerp(dcm0, dcm1, u)
        tip, tilt = np.degrees(_core.dcmToEuler2(1, 2, dcm))
        sigma = _core.dcmToMrp(dcm)
        print(f"{u:5.2f} {tip:12.6f} {tilt:12.6f}   [{sigma[0]: .6f} {sigma[1]: .6f} {sigma[2]: .6f}]")
    return 0


def _drift(v: np.ndarray) -> float:
    return float(np.max(np.linalg.norm(v - v[0], axis=1)))


def _run(args: argparse.Namespace) -> int:
    from .scenario import run_scenario

    if not args.no_plots:
        import matplotlib

        matplotlib.use("Agg")  # files only, never a window
    out = Path(args.out)
    res = run_scenario(args.config, out, plots=not args.no_plots, quiet=args.quiet)
    d = res.data
    if not args.quiet:
        n = len(d["time_s"])
        print(f"gimbal thruster pointing: {n} rows, t = 0 .. {d['time_s'][-1]:g} s, "
              f"steps {res.steps[0]} / {res.steps[1]}, motion ends at {res.motion_end_s:g} s "
              f"({res.wall_time_s:.2f} s of simulation loop)")
        print(f"  motors end at {d['motor1_theta_deg'][-1]:.6f} / "
              f"{d['motor2_theta_deg'][-1]:.6f} deg; gimbal at tip {d['tip_deg'][-1]:.6f}, "
              f"tilt {d['tilt_deg'][-1]:.6f} deg")
        if res.residual_deg is not None:
            print(f"  pointing residual of the whole-step command: {res.residual_deg:.6g} deg")
        P = np.column_stack([d[f"P_N_{i}"] for i in (1, 2, 3)])
        H = np.column_stack([d[f"H_N_{i}"] for i in (1, 2, 3)])
        print(f"  momentum drift: max|P_N - P_N(0)| = {_drift(P):.3g} kg m/s, "
              f"max|H_N - H_N(0)| = {_drift(H):.3g} kg m^2/s")
        print(f"output written to {out}/: " + ", ".join(p.name for p in res.files))
    return 0


def _positive_int(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: expected a whole number of workers >= 1")
    return n


def _mc(args: argparse.Namespace) -> int:
    """A Monte Carlo campaign; exit status 0 when every run succeeded, 1 when some failed."""
    try:
        from . import mc
    except ImportError as exc:  # dask, distributed or pyarrow missing
        print(f"gimbalkit: error: the Monte Carlo needs the 'mc' extra "
              f"(pip install 'gimbalkit[mc]'): {exc}", file=sys.stderr)
        return 2
    import logging

    import matplotlib

    matplotlib.use("Agg")
    # Dask logs a warning per cancelled task when Ctrl-C stops a campaign; the errors stay.
    logging.getLogger("distributed").setLevel(logging.ERROR)
    out = Path(args.out)
    try:
        table = mc.run_campaign(args.campaign, out, workers=args.workers,
                                scheduler=args.scheduler, resume=args.resume,
                                progress=not args.quiet)
    except KeyboardInterrupt:
        print(f"gimbalkit: interrupted; every finished run is in {out / mc.MANIFEST}; "
              "continue with --resume", file=sys.stderr)
        return 130
    failed = sum(1 for s in table.column("status").to_pylist() if s != "ok")
    from .plots import save_all

    files = save_all(mc.summary_figures(table), out)
    text = mc.summary_text(table)
    (out / "summary.txt").write_text(text + "\n", encoding="utf-8")
    if not args.quiet:
        print(text)
        print(f"output written to {out}/: {mc.RESULTS}, {mc.MANIFEST}, {mc.RESOLVED}, "
              "summary.txt, " + ", ".join(p.name for p in files))
    return 1 if failed else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="gimbalkit", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run the gimbal thruster pointing scenario from a TOML config")
    run.add_argument("config", help="scenario config (TOML); see scenarios/gimbalThrusterPointing.toml")
    run.add_argument("--out", required=True, help="output directory (created if missing)")
    run.add_argument("--no-plots", action="store_true", help="write no figures")
    run.add_argument("--quiet", action="store_true", help="no progress bar, no summary")
    run.set_defaults(func=_run)
    mcp = sub.add_parser("mc", help="run a Monte Carlo campaign on Dask (docs/montecarlo.md)")
    mcp.add_argument("campaign", help="campaign file (TOML); see scenarios/gimbalCampaign.toml")
    mcp.add_argument("--out", required=True, help="output directory (created if missing)")
    mcp.add_argument("--workers", type=_positive_int, default=None,
                     help="worker processes of the local cluster (default: the cores)")
    mcp.add_argument("--scheduler", default=None,
                     help="address of an existing Dask scheduler (tcp://host:port) instead")
    mcp.add_argument("--resume", action="store_true",
                     help="run only what DIR/manifest.jsonl lacks")
    mcp.add_argument("--quiet", action="store_true", help="no progress bar, no summary")
    mcp.set_defaults(func=_mc)
    demo = sub.add_parser("demo", help="print a slerp between two tip/tilt attitudes")
    demo.set_defaults(func=_demo)
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, RuntimeError, FloatingPointError, OSError) as exc:
        print(f"gimbalkit: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
