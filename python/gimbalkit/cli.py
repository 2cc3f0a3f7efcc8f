"""Command line of gimbalkit: ``python -m gimbalkit`` or the ``gimbalkit`` console script.

    gimbalkit run CONFIG.toml --out DIR [--no-plots] [--quiet] [--force]
    gimbalkit mc CAMPAIGN.toml --out DIR [--workers N | --scheduler ADDRESS]
                 [--connect-timeout SECONDS] [--resume] [--quiet]
    gimbalkit demo
"""
from __future__ import annotations

import argparse
import contextlib
import os
import signal
import sys
import threading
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


class Interrupted(BaseException):
    """SIGINT or SIGTERM arrived during a run."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


@contextlib.contextmanager
def _signals_interrupt():
    """SIGINT and SIGTERM raise Interrupted in the main thread while the run lasts (the C++ loop
    runs in chunks of a fraction of a second, so the run stops within one chunk); the previous
    handlers are restored afterwards."""
    def handler(signum, _frame):
        raise Interrupted(signum)

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)


def _run(args: argparse.Namespace) -> int:
    from .output import OutputError, OutputFolder
    from .scenario import run_scenario

    if args.out.strip() == "":
        raise OutputError(f"--out {args.out!r} is empty: give the folder to write into, "
                          "e.g. --out out")
    if not args.no_plots:
        import matplotlib

        matplotlib.use("Agg")  # files only, never a window

    def warn(message: str) -> None:
        if not args.quiet:
            print(f"gimbalkit: warning: {message}", file=sys.stderr)

    folder = OutputFolder(args.out)  # checked and its temporary folder made before anything
    try:
        with _signals_interrupt():
            res = run_scenario(args.config, folder, plots=not args.no_plots, quiet=args.quiet,
                               force=args.force, warn=warn)
    except Interrupted as exc:
        folder.abort()
        if folder.committed:
            print(f"gimbalkit: interrupted by {exc} after the output was complete: {args.out} "
                  "holds this run's result", file=sys.stderr)
        else:
            print(f"gimbalkit: interrupted by {exc}: the run was stopped and its temporary "
                  f"files removed; {folder.unchanged()}", file=sys.stderr)
        return 128 + exc.signum
    except (ValueError, RuntimeError, FloatingPointError, OSError, MemoryError) as exc:
        folder.abort()
        print(f"gimbalkit: error: {exc}; {folder.unchanged()}", file=sys.stderr)
        return 2
    except BaseException:
        folder.abort()
        raise
    if res.figures:  # written; the command line has no further use for them
        import matplotlib.pyplot as plt

        plt.close("all")
    if not args.quiet:
        print(summary_text(res, args.out))
    return 0


def _peak(values: np.ndarray) -> tuple[float, float]:
    """(peak |value|, its value with sign)."""
    k = int(np.argmax(np.abs(values)))
    return float(abs(values[k])), float(values[k])


def _gimbal_lines(res, g) -> list[str]:
    d, p = res.data, g.prefix
    who = "gimbal" if not p else f"gimbal {g.name!r}"
    lines = [f"  {who}: steps {g.steps[0]} / {g.steps[1]}, motion ends at {g.motion_end_s:.15g} s; "
             f"motors end at {d[p + 'motor1_theta_deg'][-1]:.6f} / "
             f"{d[p + 'motor2_theta_deg'][-1]:.6f} deg; tip {d[p + 'tip_deg'][-1]:.6f}, tilt "
             f"{d[p + 'tilt_deg'][-1]:.6f} deg"]
    if g.residual_deg is not None:
        lines.append(f"    pointing residual of the whole-step command: {g.residual_deg:.6g} deg")
    peaks = [_peak(d[f"{p}motor{k}_torque_Nm"])[0] for k in (1, 2)]
    lines.append(f"    peak motor torque (smooth part): motor 1 {peaks[0]:.4g} N m, motor 2 "
                 f"{peaks[1]:.4g} N m")
    return lines


def _drive_lines(res, cfg) -> list[str]:
    d, lines = res.data, []
    for b in cfg.bodies:
        if b.drive != "single_axis":
            continue
        hinge, motor = _peak(d[f"{b.name}_actuator_torque_Nm"])[0], _peak(
            d[f"{b.name}_motor_torque_Nm"])[0]
        lines.append(f"  body {b.name} (single axis): peak hinge torque {hinge:.4g} N m (the "
                     f"gear's output), motor torque {motor:.4g} N m (hinge / gear_ratio "
                     f"{b.single_axis.gear_ratio:.15g})")
    return lines


def momentum_line(res, cfg, *, balances: bool = True) -> str:
    """The momentum line of the summary (also scenarios/scenarioBasiliskGimbal.py's, whose run
    has no energy balances: ``balances=False``)."""
    loads = [name for name, on in (
        ("thrust", any(t.thrust_N != 0.0 for t in cfg.thrusters)),
        ("gravity", cfg.gravity.mu_m3_s2 != 0.0)) if on]
    check = "; the balances below check it" if balances else ""
    why = (f"driven by {' and '.join(loads)}{check}" if loads
           else "no thrust, gravity or external load: a drift, round-off and RK4 truncation")
    return (f"  momentum change: max|P_N - P_N(0)| = {res.max_drift['P_N']:.3g} kg m/s, "
            f"max|H_N - H_N(0)| = {res.max_drift['H_N']:.3g} kg m^2/s ({why})")


def _energy_lines(res, cfg) -> list[str]:
    d = res.data
    lines = [f"  energy balance: actuator work {d['actuator_work_J'][-1]:.6g} J at the end "
             f"(smooth part and impulses), max|residual| = "
             f"{float(np.max(np.abs(d['energy_balance_residual_J']))):.3g} J"]
    if "energy_balance_residual_C_J" in d:
        lines.append("  balance relative to the centre of mass (free of the orbital energy's "
                     "round-off): max|residual| = "
                     f"{float(np.max(np.abs(d['energy_balance_residual_C_J']))):.3g} J")
    return lines


def _jump_line(res) -> str:
    if not res.events:
        return "  velocity jumps: none (no impulse through any joint)"
    times = {row[0] for row in res.events}
    row = max(res.events, key=lambda r: max(abs(r[4]), abs(r[5])))
    impulse = max(abs(row[4]), abs(row[5]))
    return (f"  velocity jumps: {len(times)} (impulses through the joints, listed in events.csv); "
            f"largest motor impulse {impulse:.3g} N m s ({row[1]!s} at t = {row[0]:.15g} s)")


def _margin_lines(res, cfg) -> list[str]:
    """Each motor's minimum torque margin (docs/motors.md), and how many fell below."""
    if not res.margins:
        return []
    m = cfg.margins
    below = [low.model.label for low in res.margins if low.below]
    lines = [f"  torque margins (available / required, [margins] min_margin = "
             f"{m.min_margin:g}): " + (f"below it: {', '.join(below)}" if below else
                                       "every motor above it")]
    return lines + ["    " + low.text() for low in res.margins]


def summary_text(res, out: str) -> str:
    """What `gimbalkit run` prints at the end of a run."""
    cfg = res.config
    d = res.data
    lines = [f"gimbalkit run: {res.rows} rows, t = 0 .. {d['time_s'][-1]:.15g} s, "
             f"{len(cfg.bodies)} bod{'y' if len(cfg.bodies) == 1 else 'ies'}, motion ends at "
             f"{res.motion_end_s:.15g} s ({res.wall_time_s:.2f} s of simulation loop)"]
    for g in res.gimbals:
        lines += _gimbal_lines(res, g)
    lines += _drive_lines(res, cfg)
    lines.append(momentum_line(res, cfg))
    lines += _energy_lines(res, cfg)
    lines.append(_jump_line(res))
    lines += _margin_lines(res, cfg)
    lines.append("  (torque and power columns are the smooth part of the motion; the impulses at "
                 "velocity jumps are in events.csv)")
    lines.append(f"output written to {out}/: " + ", ".join(p.name for p in res.files))
    return "\n".join(lines)


def _positive_int(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: expected a whole number of workers >= 1")
    return n


def _missing_mc_modules() -> list[str]:
    """The modules of the 'mc' extra that cannot be imported."""
    import importlib

    missing = []
    for name in ("dask", "distributed", "pyarrow"):
        try:
            importlib.import_module(name)
        except ImportError:
            missing.append(name)
    return missing


def _mc(args: argparse.Namespace) -> int:
    """A Monte Carlo campaign; exit status 0 when every run succeeded, 1 when some failed."""
    missing = _missing_mc_modules()
    if missing:
        print(f"gimbalkit: error: gimbalkit mc needs the 'mc' extra (dask, distributed, "
              f"pyarrow), and {', '.join(missing)} cannot be imported: install it with "
              "pip install 'gimbalkit[mc]' (from a source checkout: pip install '.[mc]')",
              file=sys.stderr)
        return 2
    from . import mc

    def warn(message: str) -> None:
        if not args.quiet:
            print(f"gimbalkit: warning: {message}", file=sys.stderr)

    try:
        with _signals_interrupt():
            report = mc.execute_campaign(args.campaign, args.out, workers=args.workers,
                                         scheduler=args.scheduler, resume=args.resume,
                                         progress=not args.quiet,
                                         connect_timeout=args.connect_timeout, warn=warn)
    except (Interrupted, KeyboardInterrupt) as exc:
        signum = exc.signum if isinstance(exc, Interrupted) else signal.SIGINT
        print(f"gimbalkit: interrupted by {signal.Signals(signum).name}: the running runs were "
              f"cancelled; every finished run is in {Path(args.out) / mc.MANIFEST} and "
              f"{mc.RESULTS} is written only once all are: continue with the same command and "
              "--resume", file=sys.stderr)
        return 128 + signum
    if not args.quiet:
        print(report.summary)
        print(f"output written to {args.out}/: " + ", ".join(p.name for p in report.files))
    return 1 if report.failed else 0


def _seconds(text: str) -> float:
    import math

    try:
        x = float(text)
    except ValueError:
        x = math.nan
    if not (math.isfinite(x) and 0.0 < x <= 86400.0):
        raise argparse.ArgumentTypeError(f"{text!r}: expected a number of seconds in (0, 86400]")
    return x


def main(argv: list[str] | None = None) -> int:
    from .mc import kConnectTimeout_s as mc_timeout

    from . import __version__

    parser = argparse.ArgumentParser(prog="gimbalkit", description=__doc__.replace("``", ""),
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"gimbalkit {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run the gimbal thruster pointing scenario from a TOML config")
    run.add_argument("config", help="scenario config (TOML); see scenarios/gimbalThrusterPointing.toml")
    run.add_argument("--out", required=True, help="output directory (created if missing)")
    run.add_argument("--no-plots", action="store_true", help="write no figures")
    run.add_argument("--quiet", action="store_true",
                     help="no progress bar, no summary, no warnings")
    run.add_argument("--force", action="store_true",
                     help="run even above the size limits (1e9 RK4 steps, 2 GB of states.csv)")
    run.set_defaults(func=_run)
    mcp = sub.add_parser("mc", help="run a Monte Carlo campaign on Dask (docs/montecarlo.md)")
    mcp.add_argument("campaign", help="campaign file (TOML); see scenarios/gimbalCampaign.toml")
    mcp.add_argument("--out", required=True, help="output directory (created if missing)")
    mcp.add_argument("--workers", type=_positive_int, default=None,
                     help="worker processes of the local cluster (default and at most: the "
                          "cores)")
    mcp.add_argument("--scheduler", default=None,
                     help="address of an existing Dask scheduler instead: tcp://HOST:PORT or "
                          "HOST:PORT")
    mcp.add_argument("--connect-timeout", type=_seconds, default=mc_timeout, metavar="SECONDS",
                     help="with --scheduler: how long to wait for the scheduler to answer and "
                          f"to have a worker (default: {mc_timeout:g} s)")
    mcp.add_argument("--resume", action="store_true",
                     help="run only what DIR/manifest.jsonl lacks")
    mcp.add_argument("--quiet", action="store_true", help="no progress bar, no summary")
    mcp.set_defaults(func=_mc)
    demo = sub.add_parser("demo", help="print a slerp between two tip/tilt attitudes")
    demo.set_defaults(func=_demo)
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, RuntimeError, FloatingPointError, OSError, MemoryError) as exc:
        print(f"gimbalkit: error: {exc}", file=sys.stderr)
        return 2
    except Exception as exc:  # never a traceback for a user; GIMBALKIT_DEBUG=1 shows it
        if os.environ.get("GIMBALKIT_DEBUG"):
            raise
        print(f"gimbalkit: internal error: {type(exc).__name__}: {exc} (please report it; "
              "GIMBALKIT_DEBUG=1 shows the traceback)", file=sys.stderr)
        return 3


if __name__ == "__main__":
    sys.exit(main())
