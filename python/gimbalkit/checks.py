"""Checks of a scenario run before it starts and explanations of errors while it runs: the size
estimate and its limits, the RK4 step warning, and runtime errors in terms of config keys.

These read the validated config (gimbalkit.config); they never re-validate its values.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable

__all__ = ["RunEstimate", "estimate_run", "check_size", "check_simulation_size", "rk4_warnings", "rotations_per_step",
           "config_warnings",
           "explain_runtime_error",
           "ScenarioRunError", "MAX_DYNAMICS_STEPS", "MAX_OUTPUT_BYTES", "CSV_BYTES_PER_ROW",
           "MAX_ROTATION_PER_STEP_RAD", "MAX_ROTATION_REFUSED_RAD"]

#: A run above a limit is refused unless forced (``gimbalkit run --force``,
#: ``run_scenario(force=True)``, ``sim.ExecuteSimulation(force=True)``): 10^9 RK4 steps take about 25 minutes on the 2-core machine
#: (1.3 us a step measured with the default config), 2 GB of states.csv is 2.5 M rows.
MAX_DYNAMICS_STEPS = 10**9  # also the limit of profiler steps
MAX_OUTPUT_BYTES = 2 * 10**9
#: [bytes] average length of a states.csv row (49 values at %.17g; measured 780 on the default
#: scenario's 200 001-row run, rounded up).
CSV_BYTES_PER_ROW = 800
#: [bytes] one kept row in memory (49 float64 columns) when run_scenario returns every row.
MEMORY_BYTES_PER_ROW = 49 * 8
#: [rad] rotation per RK4 step |omega| * dynamics_step_s above which a warning says the result
#: is not to be trusted: RK4's local error grows as (|omega| dt)^5 and its oscillatory stability
#: ends near 2.8 rad; at 0.2 rad a step the error per step is already about 3e-6 relative.
MAX_ROTATION_PER_STEP_RAD = 0.2
#: [rad] ... above which the run is refused unless forced: at 0.5 rad a step RK4's error per step
#: is about 1e-4 relative, and at 1 rad a step the momenta come out wrong by 100 %.
MAX_ROTATION_REFUSED_RAD = 0.5


class ScenarioRunError(RuntimeError):
    """The simulation stopped; the message names the config keys that drive the failing part."""


@dataclass(frozen=True)
class RunEstimate:
    """What a run will produce, from its config alone."""

    stop_ns: int
    dynamics_steps: int
    profiler_steps: int
    rows: int
    csv_bytes: int
    memory_bytes: int  #: in-memory columns when every row is kept (run_scenario without out_dir)

    def text(self) -> str:
        return (f"{self.dynamics_steps:.3g} RK4 steps, {self.profiler_steps:.3g} profiler "
                f"steps, {self.rows:,} rows of states.csv (about {_size(self.csv_bytes)})")


def _size(n: float) -> str:
    for unit, scale in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= scale:
            return f"{n / scale:.3g} {unit}"
    return f"{int(n)} B"


def estimate_run(stop_ns: int, dyn_ns: int, prof_ns: int, out_ns: int) -> RunEstimate:
    """Steps, rows and bytes of a run to stop_ns with the three periods (integer ns)."""
    rows = stop_ns // out_ns + 1
    return RunEstimate(stop_ns=stop_ns, dynamics_steps=-(-stop_ns // dyn_ns),
                       profiler_steps=stop_ns // prof_ns + 1, rows=rows,
                       csv_bytes=rows * CSV_BYTES_PER_ROW,
                       memory_bytes=rows * MEMORY_BYTES_PER_ROW)


def _over_limits(steps: list[tuple[str, int, str]],
                 memory: list[tuple[str, int, str]]) -> list[str]:
    """What exceeds the limits: steps are (what, count, hint) against MAX_DYNAMICS_STEPS, memory
    (what, bytes, hint) against MAX_OUTPUT_BYTES. The one comparison of the CLI and the API."""
    problems = [f"{n:.3g} {what} (the limit is {MAX_DYNAMICS_STEPS:.0e}{hint})"
                for what, n, hint in steps if n > MAX_DYNAMICS_STEPS]
    problems += [f"about {_size(n)} of {what} (the limit is {_size(MAX_OUTPUT_BYTES)}{hint})"
                 for what, n, hint in memory if n > MAX_OUTPUT_BYTES]
    return problems


def check_size(est: RunEstimate, where: str, *, streaming: bool, force: bool) -> None:
    """Refuse a run above the limits unless forced; `where` names the config keys."""
    memory = [("states.csv", est.csv_bytes, "")]
    if not streaming:
        memory.append(("columns in memory", est.memory_bytes,
                       "; give an output folder to stream them"))
    problems = _over_limits([("RK4 steps", est.dynamics_steps, ", about 25 minutes"),
                             ("profiler steps", est.profiler_steps,
                              "; lengthen profiler_step_s")], memory)
    if problems and not force:
        raise ValueError(f"{where}: the run would take " + " and ".join(problems)
                         + f" ({est.text()}); shorten [simulation] stop_time_s or lengthen "
                         "dynamics_step_s / output_step_s, or pass --force "
                         "(run_scenario(force=True)) to run it anyway")


def check_simulation_size(stop_ns: int, tasks: list[tuple[str, int]],
                          recorders: list[tuple[str, int, int]]) -> None:
    """Refuse an ExecuteSimulation to stop_ns above the same limits as check_size: tasks are
    (name, ticks left until stop_ns), recorders (name, samples, bytes) held at stop_ns. Called
    by SimBaseClass.ExecuteSimulation unless forced."""
    problems = _over_limits([(f"ticks of task {name!r}", n, "") for name, n in tasks],
                            [(f"samples in recorder {name!r}", n, f"; {samples:.3g} samples")
                             for name, samples, n in recorders])
    if problems:
        raise ValueError(f"ExecuteSimulation to stop time {stop_ns} ns "
                         f"({stop_ns * 1e-9:.6g} s) would take " + " and ".join(problems)
                         + ": configure an earlier stop time (ConfigureStopTime) and run in "
                         "chunks, clearing the recorders between them, or pass "
                         "ExecuteSimulation(force=True) to run it anyway")


def rk4_warnings(cfg: Any, chain: Any, *, force: bool = False) -> list[str]:
    """Warnings when |omega| * dynamics_step_s exceeds MAX_ROTATION_PER_STEP_RAD: the hub's
    initial rate; each gimbal's rate bound (peak motor rate of a bang-bang step, 2 step angle /
    step time, times its table's largest rotation per motor angle); each single-axis drive's
    (its motor's peak rate divided by the gear ratio). Above MAX_ROTATION_REFUSED_RAD the first
    such finding is a ValueError unless forced."""
    findings = rotations_per_step(cfg, chain)
    refused = [m for rad, m in findings if rad > MAX_ROTATION_REFUSED_RAD]
    if refused and not force:
        raise ValueError(f"{refused[0]}; above {MAX_ROTATION_REFUSED_RAD} rad a step the run is "
                         "refused: shorten dynamics_step_s, or pass --force "
                         "(run_scenario(force=True)) to run it anyway")
    return [m for _, m in findings]


def rotations_per_step(cfg: Any, chain: Any) -> list[tuple[float, str]]:
    """(rad per RK4 step, warning) of each rotation above MAX_ROTATION_PER_STEP_RAD."""
    dt = cfg.simulation.dynamics_step_s
    out = []
    w_hub = math.sqrt(sum(x * x for x in cfg.hub.omega_BN_B_rad_s))
    if w_hub * dt > MAX_ROTATION_PER_STEP_RAD:
        out.append((w_hub * dt, (
            f"{cfg.where('hub', 'omega_BN_B_rad_s')}: the hub turns {w_hub * dt:.3g} rad "
            f"in one RK4 step ([hub] omega_BN_B_rad_s = {list(cfg.hub.omega_BN_B_rad_s)}, "
            f"|omega| = {w_hub:.6g} rad/s, [simulation] dynamics_step_s = {dt:.15g} s); "
            f"above {MAX_ROTATION_PER_STEP_RAD} rad a step RK4 is not accurate: shorten "
            "dynamics_step_s")))
    for ch in chain.bodies:
        if ch.drive == "gimbal":
            out += _gimbal_rate_warning(ch, dt)
        elif ch.drive == "single_axis":
            out += _drive_rate_warning(cfg, ch, dt)
    return out


def config_warnings(cfg: Any, chain: Any) -> list[str]:
    """Values that are valid but likely a mistake: an MRP of norm above 1 (an attitude beyond
    180 deg, or degrees typed into an MRP), and a stop time before the commanded motion ends."""
    out = []
    mrps = [("hub", "sigma_BN", cfg.hub.sigma_BN)]
    for i, b in enumerate(cfg.bodies):
        section = cfg.body_address(i)
        mrps.append((section, "sigma_MB" if section == "platform" else "mount_sigma",
                     b.mount_sigma))
    for section, name, sigma in mrps:
        norm = math.sqrt(sum(x * x for x in sigma))
        if norm > 1.0:
            out.append(f"{cfg.where(section, name)}: [{section}] {name} = {list(sigma)} is an MRP "
                       f"of norm {norm:.6g}, above 1 (a rotation beyond 180 deg, the shadow set "
                       "of a shorter one): degrees typed into an MRP? An MRP is tan(angle / 4) "
                       "times the unit axis: 90 deg about z is [0, 0, 0.414214]")
    stop, end = chain.stop_ns, chain.motion_end_ns
    if stop < end:
        out.append(f"{cfg.where('simulation', 'stop_time_s')}: [simulation] stop_time_s = "
                   f"{cfg.simulation.stop_time_s!r} ends the run before the commanded motion, "
                   f"which needs {end * 1e-9:.15g} s: the motors stop where they are then")
    return out


def _gimbal_rate_warning(ch: Any, dt: float) -> list[tuple[float, str]]:
    m, table = ch.view.motors, ch.table
    # The peak rate of a bang-bang step, from the step time actually used (integer ns).
    peak = 2.0 * math.radians(m.step_angle_deg) / (m.step_nanos * 1e-9)
    w = peak * table.maxRateGain
    if w * dt <= MAX_ROTATION_PER_STEP_RAD:
        return []
    return [(w * dt,
             f"{ch.view.where('motors', 'max_accel_deg_s2')}: the gimbal {ch.name!r} may turn "
            f"{w * dt:.3g} rad in one RK4 step (peak motor rate {peak:.6g} rad/s from [motors] "
            f"step_angle_deg and max_accel_deg_s2, times the table's {table.maxRateGain:.3g} rad "
            f"of attitude per rad of motor angle; [simulation] dynamics_step_s = {dt:.15g} s); "
            f"above {MAX_ROTATION_PER_STEP_RAD} rad a step RK4 is not accurate: shorten "
            "dynamics_step_s")]


def _drive_rate_warning(cfg: Any, ch: Any, dt: float) -> list[tuple[float, str]]:
    s = cfg.bodies[ch.index].single_axis
    peak = 2.0 * math.radians(s.step_angle_deg) / (s.step_nanos * 1e-9)
    w = peak / s.gear_ratio
    if w * dt <= MAX_ROTATION_PER_STEP_RAD:
        return []
    return [(w * dt,
             f"{cfg.where(cfg.body_address(ch.index), 'gear_ratio')}: body {ch.name!r} may turn "
            f"{w * dt:.3g} rad in one RK4 step (its motor's peak rate {peak:.6g} rad/s from "
            f"step_angle_deg and max_accel_deg_s2 or step_time_s, divided by gear_ratio = "
            f"{s.gear_ratio:.15g}; [simulation] dynamics_step_s = {dt:.15g} s); above "
            f"{MAX_ROTATION_PER_STEP_RAD} rad a step RK4 is not accurate: shorten dynamics_step_s "
            "or raise gear_ratio")]


# Which config keys drive each module of the chain (by ModelTag), for runtime errors.
_MODULE_KEYS = {
    "hubDynamics": ("the hub dynamics", [
        ("hub", "mass_kg"), ("hub", "inertia_kg_m2"), ("hub", "r_BcB_B_m"), ("hub", "r_BN_N_m"),
        ("hub", "v_BN_N_m_s"), ("hub", "sigma_BN"), ("hub", "omega_BN_B_rad_s"),
        ("platform", "mass_kg"), ("platform", "inertia_kg_m2"), ("platform", "r_PcP_P_m"),
        ("platform", "r_MB_B_m"), ("platform", "sigma_MB"), ("thruster", "thrust_N"),
        ("thruster", "location_P_m"), ("thruster", "direction_P"), ("gravity", "mu_m3_s2"),
        ("simulation", "dynamics_step_s")]),
    "gimbalProfiler": ("the gimbal profiler", [
        ("gimbal", "table"), ("gimbal", "euler_sequence"), ("gimbal", "tip_limits_deg"),
        ("gimbal", "tilt_limits_deg"), ("gimbal", "limit_action"),
        ("motors", "initial_angles_deg"), ("command", "steps"), ("command", "tip_tilt_deg")]),
    "stepperMotor": ("a stepper motor", [
        ("motors", "step_angle_deg"), ("motors", "max_accel_deg_s2"),
        ("motors", "initial_angles_deg"), ("command", "steps")]),
    "stepController": ("the step controller", [
        ("command", "steps"), ("command", "tip_tilt_deg"), ("motors", "order"),
        ("motors", "step_angle_deg"), ("gimbal", "table")]),
}


def explain_runtime_error(exc: BaseException, cfg: Any, t_s: float) -> ScenarioRunError:
    """A runtime error of the chain in terms of the config: which part failed, when, the keys
    (and values) that drive it, and the original message last."""
    msg = str(exc)
    part, keys = "the simulation", []
    for tag, (name, k) in _MODULE_KEYS.items():
        if f"'{tag}" in msg or msg.startswith(tag) or f" {tag}" in msg:
            part, keys = name, k
            break
    if not keys and ("hub dynamics" in msg or "mountForce" in msg or "RK4" in msg):
        part, keys = _MODULE_KEYS["hubDynamics"]
    given, defaults = [], []
    source = getattr(cfg, "source", "the config")
    for section, key in keys:
        value = getattr(getattr(cfg, section), key, None)
        if value is None:
            continue
        where = cfg.where(section, key)
        if where != source:  # given in the file: 'file:line'
            line = where.rsplit(":", 1)[-1]
            given.append(f"[{section}] {key} = {value!r} (line {line})")
        else:
            defaults.append(f"[{section}] {key}")
    text = f"{source}: {part} failed at t = {t_s:.15g} s"
    if given:
        text += ": check " + ", ".join(given)
        if defaults:
            text += "; also driven by " + ", ".join(defaults) + " (defaults)"
    elif defaults:
        text += ": driven by " + ", ".join(defaults) + " (all at their defaults)"
    return ScenarioRunError(text + f" (detail: {msg})")
