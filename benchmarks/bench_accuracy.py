"""Accuracy per cost: gimbalkit vs Basilisk on the paper's maneuver, dynamics step 1 ms to 0.1 s
(not a test).

The scenario is the default config (``gimbalkit.scenario.run_scenario(None, None, plots=False)``:
the shipped default table, 256 + 256 steps of 0.5 deg at 2 deg/s^2, motor 1 then motor 2, 520 s,
the hub starting at rest) with ``[simulation] dynamics_step_s`` set to each step of ``--steps``
(default 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1 s); controller, motors and gimbal profiler
every 0.1 s unless said otherwise, outputs every 0.1 s. Each step is run by

- ``gimbalkit``: gimbalkit's chain (SpacecraftHubDynamics, RK4, exact coupling: the analytic
  prescribed motion at every RK4 stage);
- ``gimbalkit_sampled``: the same with ``coupling = "sampled"`` (the first-order hold of
  Basilisk's effector, inside gimbalkit: it separates the cost of the stale sample from the
  framework);
- ``basilisk``: Basilisk's Spacecraft (RK4) + its own ``prescribedMotionStateEffector``, driven by
  gimbalkit's modules through gimbalkit_bsk (``scenarios/scenarioBasiliskGimbal.py``'s
  ``build``), at the paper's profiler period of 0.1 s;
- ``basilisk_aligned``: the same with the profiler at the dynamics step (a fresh sample at every
  step: the consistent way to run Basilisk's effector);
- ``basilisk_exact``: Basilisk's Spacecraft (RK4) with gimbalkit_bsk's
  ``ExactPrescribedMotionStateEffector`` (the analytic profile at every stage), profiler 0.1 s.
  (``svIntegratorSplitRK4`` takes the same steps here: every acceleration jump of the maneuver
  lies on the grid of every step used.)

Every error is against ONE reference: gimbalkit (exact coupling) at ``--reference-step``
(default 0.25 ms, 2.08 M RK4 steps), checked by running it again at twice that step; the
difference of the two is printed as the reference's uncertainty (it bounds the coarser run's
error, so it is a conservative bound for the reference's). Errors, all at the run's last row
(t = 520 s) except the drifts:

- hub attitude: the angle of the rotation between the run's sigma_BN and the reference's [rad]
  (``mrpRelative`` then the principal angle: no arccos, exact down to round-off);
- hub rate: |omega_BN_B - omega_BN_B,ref| [rad/s];
- momentum drift: max over the output rows of |H_N(t) - H_N(0)| [kg m^2/s] and |P_N(t) - P_N(0)|
  [kg m/s] (the hub starts at rest and no force acts: both are 0 exactly; Basilisk's are its own
  reported momenta, its logger's totOrbAngMomPntN_N + totRotAngMomPntC_N and m v_CN_N).

Wall times are those of the simulation loop only (``ScenarioResult.wall_time_s``; Basilisk: one
``ExecuteSimulation``, the build excluded in both), the best of ``--repeats`` runs, all cases
interleaved in every repeat so that a change of the machine's load hits them alike. The runs are
deterministic; the script checks that every repeat gives the same final state bit for bit.

Beyond the sweep, ``--beyond-steps`` (default 0.2, 0.25, 0.5, 1 s) runs steps longer than the
profiler period, with the profiler and the outputs at the step (so Basilisk's effector and the
sampled coupling are sample-aligned there), and adds ``svIntegratorSplitRK4`` to the exact
effector: at 0.25 and 0.5 s every acceleration jump of the maneuver (whole and half seconds)
still lies on the grid, at 0.2 and 1 s some fall inside steps. Those rows go into a second table,
not into the figure.

Output: the tables (markdown), the fastest run of each system within a few tolerances, and the
accuracy-runtime figure (log-log, error vs wall time, one curve per system, the points labelled
with their dynamics step; left the hub attitude error, right the H_N drift) written to
docs/accuracy_runtime.png or ``--figure``.

The maneuver is the paper's, not shortened: Basilisk at 1 ms (520,000 RK4 steps) takes 12-18 s
a run. The full run takes about 6 minutes on 2 cores shared with a build (load average 5);
``--quick``: 16 + 16 motor steps (40 s simulated), dynamics steps 1, 10 and 100 ms (beyond: 0.2
and 1 s), one repeat, and no figure unless ``--figure`` is given (the published one is left
alone); about 10 s.

Usage: python benchmarks/bench_accuracy.py [--quick] [--repeats N] [--steps S [S ...]]
       [--beyond-steps [S ...]] [--reference-step S] [--figure PATH]
(needs gimbalkit, Basilisk 2.12.1 and gimbalkit_bsk: pip install '.[basilisk]' ./swig)
"""
from __future__ import annotations

import argparse
import math
import os
import platform
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

import gimbalkit as gk
from gimbalkit.config import ScenarioConfig, parse_config
from gimbalkit.scenario import run_scenario
from gimbalkit.script import load_script

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_FIGURE = ROOT / "docs" / "accuracy_runtime.png"

PAPER_STEPS = (256, 256)  # motor steps of the paper's maneuver (Table 4)
QUICK_STEPS = (16, 16)
DYNAMICS_STEPS_S = (0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1)
QUICK_DYNAMICS_STEPS_S = (0.001, 0.01, 0.1)
#: Beyond the profiler period (profiler and outputs at the step): 0.25, 0.5 s put every
#: acceleration jump (whole and half seconds) on the grid, 0.2 and 1 s put some inside steps.
BEYOND_STEPS_S = (0.2, 0.25, 0.5, 1.0)
QUICK_BEYOND_STEPS_S = (0.2, 1.0)
PROFILER_STEP_S = 0.1  # the paper's controller, motors and profiler period
OUTPUT_STEP_S = 0.1  # spacing of the recorded rows (a multiple of every step above)
REFERENCE_STEP_S = 0.00025
#: (Errors field, tolerance, what) for the table of the fastest run within a tolerance
TOLERANCES = (("attitude_rad", 1e-9, "hub attitude error [rad]"),
              ("attitude_rad", 1e-13, "hub attitude error [rad]"),
              ("drift_H_N", 1e-6, "max drift H_N [kg m^2/s]"),
              ("drift_H_N", 1e-12, "max drift H_N [kg m^2/s]"),
              ("drift_H_N", 1e-14, "max drift H_N [kg m^2/s]"))
PLOT_FLOOR = 1e-17  # an error of exactly 0 is drawn here on the log axes


bsk_scenario = load_script(ROOT / "scenarios" / "scenarioBasiliskGimbal.py")


def _ns(seconds: float) -> int:
    return int(round(seconds * 1e9))


def scenario_config(steps: tuple[int, int], dynamics_step_s: float, profiler_step_s: float, *,
                    coupling: str = "exact") -> ScenarioConfig:
    """The default scenario with `steps` motor steps, the given RK4 step and profiler period, and
    outputs every 0.1 s (every step above 0.1 s)."""
    return parse_config({
        "command": {"steps": list(steps)},
        "simulation": {"dynamics_step_s": dynamics_step_s, "profiler_step_s": profiler_step_s,
                       "output_step_s": max(OUTPUT_STEP_S, dynamics_step_s),
                       "coupling": coupling},
    })


# ---- the systems: each runner returns (wall seconds of the loop, states.csv columns) -------------

def run_gimbalkit(coupling: str) -> Callable:
    def run(steps, h, profiler_step_s):
        cfg = scenario_config(steps, h, profiler_step_s, coupling=coupling)
        res = run_scenario(cfg, None, plots=False)
        return res.wall_time_s, res.data
    return run


def run_basilisk(**kw) -> Callable:
    def run(steps, h, profiler_step_s):
        built = bsk_scenario.build(scenario_config(steps, h, profiler_step_s), **kw)
        seconds = built.execute()
        return seconds, bsk_scenario.columns(built)
    return run


@dataclass(frozen=True)
class System:
    key: str
    label: str  #: for the tables
    legend: str  #: for the figure
    style: str  #: matplotlib marker and line
    run: Callable
    aligned: bool = False  #: the profiler at the dynamics step (else every 0.1 s, or every step)

    def profiler_step_s(self, h: float) -> float:
        return h if self.aligned else max(PROFILER_STEP_S, h)


GIMBALKIT = System("gimbalkit", "gimbalkit, exact coupling", "gimbalkit (exact coupling)", "o-",
                   run_gimbalkit("exact"))
GIMBALKIT_SAMPLED = System("gimbalkit_sampled", "gimbalkit, sampled coupling",
                           "gimbalkit, sampled coupling (profiler 0.1 s)", "s:",
                           run_gimbalkit("sampled"))
BASILISK = System("basilisk", "Basilisk effector",
                  "Basilisk prescribedMotionStateEffector (profiler 0.1 s)", "v-", run_basilisk())
BASILISK_ALIGNED = System("basilisk_aligned", "Basilisk effector, sample-aligned",
                          "Basilisk prescribedMotionStateEffector (profiler = dynamics step)",
                          "^-", run_basilisk(), aligned=True)
BASILISK_EXACT = System("basilisk_exact", "Basilisk + gimbalkit_bsk exact effector",
                        "Basilisk + gimbalkit_bsk ExactPrescribedMotionStateEffector", "D--",
                        run_basilisk(exact_effector=True))
BASILISK_EXACT_SPLIT = System("basilisk_exact_split",
                              "Basilisk + gimbalkit_bsk exact effector + svIntegratorSplitRK4",
                              "Basilisk + exact effector + svIntegratorSplitRK4", "x--",
                              run_basilisk(exact_effector=True, split_integrator=True))
#: The sweep of the figure. (svIntegratorSplitRK4 takes Basilisk's RK4 steps there: every jump of
#: the maneuver lies on the grid of every step of 0.1 s or less.)
SYSTEMS = (GIMBALKIT, GIMBALKIT_SAMPLED, BASILISK, BASILISK_ALIGNED, BASILISK_EXACT)
#: Steps above the profiler period (profiler and outputs at the step; Basilisk's effector and
#: gimbalkit's sampled coupling are then sample-aligned by construction).
SYSTEMS_BEYOND = (GIMBALKIT, GIMBALKIT_SAMPLED, BASILISK_ALIGNED, BASILISK_EXACT,
                  BASILISK_EXACT_SPLIT)


# ---- errors against the reference ----------------------------------------------------------------

def vec(data: dict, stem: str) -> np.ndarray:
    return np.column_stack([data[f"{stem}_{i}"] for i in (1, 2, 3)])


def attitude_angle_rad(sigma_BN: np.ndarray, sigma_RN: np.ndarray) -> float:
    """Principal angle of [BN][RN]^T, the rotation from R to B (either MRP set)."""
    angle = float(np.linalg.norm(gk.mrpToPrv(gk.mrpRelative(sigma_BN, sigma_RN))))
    return min(angle, 2.0 * math.pi - angle)


def drift(data: dict, stem: str) -> float:
    x = vec(data, stem)
    return float(np.linalg.norm(x - x[0], axis=1).max())


@dataclass(frozen=True)
class Errors:
    attitude_rad: float
    rate_rad_s: float
    drift_H_N: float
    drift_P_N: float


def errors(data: dict, ref: dict) -> Errors:
    if data["time_s"][-1] != ref["time_s"][-1]:
        raise RuntimeError(f"the run ends at t = {data['time_s'][-1]} s, the reference at "
                           f"t = {ref['time_s'][-1]} s: they must end together")
    return Errors(
        attitude_rad=attitude_angle_rad(vec(data, "sigma_BN")[-1], vec(ref, "sigma_BN")[-1]),
        rate_rad_s=float(np.linalg.norm(vec(data, "omega_BN_B")[-1]
                                        - vec(ref, "omega_BN_B")[-1])),
        drift_H_N=drift(data, "H_N"), drift_P_N=drift(data, "P_N"))


KEPT_COLUMNS = ("time_s",) + tuple(f"{stem}_{i}"
                                   for stem in ("sigma_BN", "omega_BN_B", "H_N", "P_N")
                                   for i in (1, 2, 3))


def kept(data: dict) -> dict:
    """The columns the errors need (a run's states.csv columns are many more)."""
    return {c: np.asarray(data[c]) for c in KEPT_COLUMNS}


def final_state(data: dict) -> tuple:
    return tuple(float(data[c][-1]) for c in KEPT_COLUMNS)


# ---- measuring -----------------------------------------------------------------------------------

@dataclass
class Measured:
    seconds: float
    data: dict
    final: tuple


def measure(steps, systems, dynamics_steps, repeats) -> dict[tuple[str, float], Measured]:
    """Best wall time of `repeats` interleaved runs of every (system, step)."""
    runs: dict[tuple[str, float], Measured] = {}
    for rep in range(repeats):
        for h in dynamics_steps:
            for system in systems:
                seconds, data = system.run(steps, h, system.profiler_step_s(h))
                data = kept(data)
                key = (system.key, h)
                done = runs.get(key)
                if done is None:
                    runs[key] = Measured(seconds, data, final_state(data))
                    continue
                if final_state(data) != done.final:
                    raise RuntimeError(f"{system.key} at h = {h} s: repeat {rep + 1} ends in a "
                                       "different state than the first run (not deterministic)")
                done.seconds = min(done.seconds, seconds)
        print(f"# repeat {rep + 1} of {repeats} done, load average {os.getloadavg()[0]:.2f}",
              flush=True)
    return runs


def reference(steps, h_ref):
    """(reference columns, Errors of the check run at 2 h_ref against it, reference seconds)."""
    run = run_gimbalkit("exact")
    seconds, ref = run(steps, h_ref, PROFILER_STEP_S)
    _, check = run(steps, 2.0 * h_ref, PROFILER_STEP_S)
    ref, check = kept(ref), kept(check)
    return ref, errors(check, ref), seconds


# ---- output --------------------------------------------------------------------------------------

def fmt_err(x: float) -> str:
    return f"{x:.1e}" if x != 0.0 else "0"


def print_table(systems, runs, errs, dynamics_steps, t_stop):
    print()
    print("| system | dynamics step [s] | profiler step [s] | dynamics steps | wall [s] | "
          "wall / gimbalkit's at this step | hub attitude error [rad] | hub rate error [rad/s] | "
          "max drift H_N [kg m^2/s] | max drift P_N [kg m/s] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for system in systems:
        for h in dynamics_steps:
            m, e = runs[(system.key, h)], errs[(system.key, h)]
            ratio = m.seconds / runs[(GIMBALKIT.key, h)].seconds
            print(f"| {system.label} | {h:g} | {system.profiler_step_s(h):g} | "
                  f"{round(t_stop / h)} | {m.seconds:.3g} | {ratio:.1f} | "
                  f"{fmt_err(e.attitude_rad)} | {fmt_err(e.rate_rad_s)} | "
                  f"{fmt_err(e.drift_H_N)} | {fmt_err(e.drift_P_N)} |")


def print_cost_to_tolerance(systems, runs, errs, dynamics_steps):
    """The fastest run of each system within each tolerance (the accuracy it costs)."""
    print()
    print("| fastest run with | " + " | ".join(s.label for s in systems) + " |")
    print("|---|" + "---|" * len(systems))
    for field, tol, what in TOLERANCES:
        cells = []
        for system in systems:
            ok = [(runs[(system.key, h)].seconds, h) for h in dynamics_steps
                  if getattr(errs[(system.key, h)], field) <= tol]
            if ok:
                seconds, h = min(ok)
                cells.append(f"{seconds:.3g} s (h = {h:g} s)")
            else:
                cells.append("none")
        print(f"| {what} <= {tol:.0e} | " + " | ".join(cells) + " |")


def draw_figure(path, runs, errs, dynamics_steps, ref_uncertainty, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(13, 5.8))
    panels = ((axes[0], "attitude_rad", "hub attitude error at the end [rad]"),
              (axes[1], "drift_H_N", "max |H_N(t) - H_N(0)| [kg m$^2$/s]"))
    for ax, field, ylabel in panels:
        for system in SYSTEMS:
            x = [runs[(system.key, h)].seconds for h in dynamics_steps]
            y = [max(getattr(errs[(system.key, h)], field), PLOT_FLOOR) for h in dynamics_steps]
            ax.loglog(x, y, system.style, label=system.legend, markersize=5)
            for xi, yi, h in zip(x, y, dynamics_steps):
                ax.annotate(f"{h * 1e3:g}", (xi, yi), textcoords="offset points", xytext=(4, 3),
                            fontsize=6.5)
        if field == "attitude_rad":
            ax.axhline(max(ref_uncertainty, PLOT_FLOOR), color="grey", linestyle=":",
                       linewidth=1.0, label="reference's uncertainty")
        ax.set_xlabel("wall time of the simulation loop [s] (best of the repeats)")
        ax.set_ylabel(ylabel)
        ax.grid(True, which="major", alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.suptitle(title + "\n(point labels: dynamics step [ms])", fontsize=9)
    fig.tight_layout(rect=(0.0, 0.09, 1.0, 1.0))
    fig.savefig(path, dpi=120)
    plt.close(fig)


def check_steps(dynamics_steps, beyond_steps, t_stop, second_start):
    for h in dynamics_steps:
        ns, prof_ns = _ns(h), _ns(PROFILER_STEP_S)
        if ns <= 0 or prof_ns % ns:
            raise SystemExit(f"--steps: {h} s: the profiler period {PROFILER_STEP_S} s must be a "
                             "whole multiple of every dynamics step (allowed: 0.1 s divided by a "
                             "whole number, e.g. 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1)")
    for h in beyond_steps:
        ns = _ns(h)
        if ns <= _ns(PROFILER_STEP_S) or _ns(t_stop) % ns or _ns(second_start) % ns:
            raise SystemExit(f"--beyond-steps: {h} s: must be above {PROFILER_STEP_S} s and "
                             f"divide the stop time {t_stop:g} s and the second motor's start "
                             f"{second_start:g} s (e.g. 0.2, 0.25, 0.5, 1)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true",
                        help="16 + 16 motor steps, dynamics steps 1, 10, 100 ms (beyond: 0.2, "
                             "1 s), one repeat, no figure unless --figure")
    parser.add_argument("--repeats", type=int, default=None,
                        help="best of N runs (default 3; 1 with --quick)")
    parser.add_argument("--steps", type=float, nargs="+", default=None, metavar="S",
                        help="dynamics steps of the sweep [s], each dividing 0.1 s (default: "
                             + ", ".join(f"{h:g}" for h in DYNAMICS_STEPS_S) + ")")
    parser.add_argument("--beyond-steps", type=float, nargs="*", default=None, metavar="S",
                        help="steps above 0.1 s, profiler and outputs at the step (default: "
                             + ", ".join(f"{h:g}" for h in BEYOND_STEPS_S) + "; none: no "
                             "values)")
    parser.add_argument("--reference-step", type=float, default=REFERENCE_STEP_S, metavar="S",
                        help="gimbalkit's step for the reference [s] (default: %(default)s; "
                             "checked against twice that step)")
    parser.add_argument("--figure", default=None, metavar="PATH",
                        help="where to write the figure (default: "
                             f"{DEFAULT_FIGURE.relative_to(ROOT)}; none with --quick)")
    args = parser.parse_args()
    steps = QUICK_STEPS if args.quick else PAPER_STEPS
    sweep = tuple(args.steps) if args.steps else (
        QUICK_DYNAMICS_STEPS_S if args.quick else DYNAMICS_STEPS_S)
    beyond = tuple(args.beyond_steps) if args.beyond_steps is not None else (
        QUICK_BEYOND_STEPS_S if args.quick else BEYOND_STEPS_S)
    repeats = args.repeats if args.repeats is not None else (1 if args.quick else 3)
    if repeats < 1:
        raise SystemExit(f"--repeats: {repeats}: must be >= 1")
    figure = args.figure if args.figure is not None else (None if args.quick else DEFAULT_FIGURE)

    step_time_s = scenario_config(steps, PROFILER_STEP_S, PROFILER_STEP_S).motors.step_time_used_s
    second_start = abs(steps[0]) * step_time_s
    t_stop = second_start + abs(steps[1]) * step_time_s + 8.0
    check_steps(sweep + (args.reference_step, 2.0 * args.reference_step), beyond, t_stop,
                second_start)
    print(f"# {platform.machine()}, Python {platform.python_version()}, load average "
          f"{os.getloadavg()[0]:.2f}; {steps[0]} + {steps[1]} motor steps, {t_stop:g} s "
          f"simulated; best of {repeats}; dynamics steps {', '.join(f'{h:g}' for h in sweep)} s; "
          f"beyond: {', '.join(f'{h:g}' for h in beyond) or 'none'}", flush=True)

    ref, check, ref_seconds = reference(steps, args.reference_step)
    print(f"# reference: gimbalkit (exact coupling) at h = {args.reference_step:g} s "
          f"({round(t_stop / args.reference_step)} RK4 steps, {ref_seconds:.2f} s); "
          f"at h = {2 * args.reference_step:g} s it differs by {fmt_err(check.attitude_rad)} rad "
          f"(hub attitude), {fmt_err(check.rate_rad_s)} rad/s (hub rate); its own max drift "
          f"H_N {fmt_err(drift(ref, 'H_N'))} kg m^2/s, P_N {fmt_err(drift(ref, 'P_N'))} kg m/s; "
          f"largest hub rotation during the run "
          f"{max(attitude_angle_rad(s, np.zeros(3)) for s in vec(ref, 'sigma_BN')):.3e} rad, "
          f"largest |omega_BN_B| {np.linalg.norm(vec(ref, 'omega_BN_B'), axis=1).max():.3e} rad/s",
          flush=True)

    runs = measure(steps, SYSTEMS, sweep, repeats)
    errs = {key: errors(m.data, ref) for key, m in runs.items()}
    print(f"\n## Dynamics steps {', '.join(f'{h:g}' for h in sweep)} s: profiler 0.1 s "
          "(sample-aligned: at the step), outputs 0.1 s")
    print_table(SYSTEMS, runs, errs, sweep, t_stop)
    print_cost_to_tolerance(SYSTEMS, runs, errs, sweep)

    if beyond:
        runs_b = measure(steps, SYSTEMS_BEYOND, beyond, repeats)
        errs_b = {key: errors(m.data, ref) for key, m in runs_b.items()}
        print(f"\n## Beyond the profiler period: steps {', '.join(f'{h:g}' for h in beyond)} s, "
              "profiler and outputs at the step (drifts over those rows)")
        print_table(SYSTEMS_BEYOND, runs_b, errs_b, beyond, t_stop)

    if figure is not None:
        title = (f"Paper's maneuver ({steps[0]} + {steps[1]} motor steps, {t_stop:g} s): errors "
                 f"against gimbalkit at h = {args.reference_step:g} s; best of {repeats}")
        draw_figure(figure, runs, errs, sweep, check.attitude_rad, title)
        print(f"\n# figure: {figure}")


if __name__ == "__main__":
    main()
