"""The gimbal thruster pointing scenario (the paper's numerical simulation), shared by the command
line (``gimbalkit run``) and ``scenarios/scenarioGimbalThrusterPointing.py``.

The chain runs on the scheduler, all in C++ between progress updates:

    StepController -> StepperMotor 1, 2 -> GimbalProfiler     (profiler task, profiler_step_s)
    SpacecraftHubDynamics (RK4, thruster optional)             (dynamics task, dynamics_step_s)
    recorders                                                  (output task, output_step_s)

At every time the profiler task runs before the dynamics task, and within it the controller,
then motor 1, motor 2 and the profiler, so commands written at t start at t and the dynamics at
time t uses the prescribed states of time t.
"""
from __future__ import annotations

import contextlib
import hashlib
import math
import os
import sys
import time
import warnings
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Callable

import numpy as np

from . import _core as gk
from .config import (STOP_MARGIN_S, ConfigError, ScenarioConfig, explain_run_error,
                     kMaxOutputRows, kMaxStopTime_s, load_config, resolved_toml, resolved_values)
from .checks import ScenarioRunError, check_size, estimate_run, explain_runtime_error, rk4_warnings
from .output import MANIFEST_NAME, OutputFolder
from .stream import StatesStream
from .tables import defaultTablePath
from .tree import (SingleAxisChain, body_ports, build_single_axis, chain_view, check_tree,
                   column_names, configure_tree, explain_body_error, gimbal_index,
                   gimbal_torque_columns, is_tree, tree_columns)

__all__ = ["CSV_COLUMNS", "EXTRA_COLUMNS", "ScenarioResult", "run_scenario", "resolve_table_path",
           "MAX_KEPT_ROWS",
           "recorder_columns", "add_vector_columns", "scenario_figures"]

#: Contract of states.csv: these columns, in this order; further columns follow them.
CSV_COLUMNS = (
    "time_s,motor1_theta_deg,motor1_thetaDot_deg_s,motor1_thetaDDot_deg_s2,motor1_stepCount,"
    "motor2_theta_deg,motor2_thetaDot_deg_s,motor2_thetaDDot_deg_s2,motor2_stepCount,tip_deg,"
    "tilt_deg,sigma_PM_1,sigma_PM_2,sigma_PM_3,omega_PM_P_1,omega_PM_P_2,omega_PM_P_3,"
    "omegaPrime_PM_P_1,omegaPrime_PM_P_2,omegaPrime_PM_P_3,r_BN_N_1,r_BN_N_2,r_BN_N_3,v_BN_N_1,"
    "v_BN_N_2,v_BN_N_3,sigma_BN_1,sigma_BN_2,sigma_BN_3,omega_BN_B_1,omega_BN_B_2,omega_BN_B_3,"
    "P_N_1,P_N_2,P_N_3,H_N_1,H_N_2,H_N_3"
).split(",")
#: Columns after the contract ones.
EXTRA_COLUMNS = (
    "H_C_N_1,H_C_N_2,H_C_N_3,rotKineticEnergy_J,orbKineticEnergy_J,mountForce_B_1,"
    "mountForce_B_2,mountForce_B_3,mountTorque_B_1,mountTorque_B_2,mountTorque_B_3,"
    "motor1_torque_Nm,motor2_torque_Nm,motor_power_W,joint_power_W,actuator_work_J,"
    "energy_balance_residual_J"
).split(",")

_PROGRESS_AFTER_S = 2.0  # show the bar once a run has taken this long


@dataclass
class ScenarioResult:
    """What a run produced."""

    data: dict[str, np.ndarray]  #: every column of states.csv, by name
    resolved: dict[str, dict[str, Any]]  #: every config value used
    figures: dict[str, Any] = field(default_factory=dict)  #: matplotlib figures by file stem
    files: list[Path] = field(default_factory=list)  #: files written
    table: Any = None  #: the LookupTable used
    motion_end_s: float = 0.0  #: end of the commanded motion
    steps: tuple[int, int] = (0, 0)  #: step counts commanded to motors 1 and 2
    residual_deg: float | None = None  #: pointing residual of a tip/tilt command
    wall_time_s: float = 0.0  #: time spent in the simulation loop (ExecuteSimulation), not in writing
    rows: int = 0  #: rows of states.csv (every row, also when data holds fewer)
    data_stride: int = 1  #: data holds every data_stride-th row and the last
    max_drift: dict[str, float] = field(default_factory=dict)  #: max |P_N - P_N(0)|, |H_N - ...|
    body_names: tuple[str, ...] = ()  #: bodies with <name>_* columns (a tree run; else none)


def resolve_table_path(cfg: ScenarioConfig) -> str:
    name = cfg.gimbal.table
    if name == "default":
        return defaultTablePath()
    p = Path(name)
    if not p.is_absolute():
        p = cfg.base_dir / p
    return str(p)


def _load_table(cfg: ScenarioConfig):
    path = resolve_table_path(cfg)
    i, j = cfg.gimbal.euler_sequence
    if not Path(path).is_file():
        what = ("no such file" if not Path(path).exists()
                else "a folder, not a file" if Path(path).is_dir()
                else "not a regular file (a FIFO, socket or device)")
        raise ConfigError(f"{cfg.where('gimbal', 'table')}: [gimbal] table = "
                          f"{cfg.gimbal.table!r}: {what}: {path!r}: expected "
                          "\"default\" or a CSV path relative to the config file")
    return _interpolated_table(cfg, gk.LookupTable.fromFile(path, eulerI=i, eulerJ=j))


def _interpolated_table(cfg: ScenarioConfig, table: Any) -> Any:
    """``table`` with [gimbal] interpolation and table_sigma_deg applied (a new table for
    "cubic"; a C++ refusal, e.g. a sigma too large for the table, names the key's line)."""
    g = cfg.gimbal
    if g.interpolation == "slerp":
        return table
    sigma = math.radians(g.table_sigma_deg) if g.table_sigma_deg is not None else 0.0
    try:
        return table.withInterpolation(gk.TableInterpolation.kCubic, sigma)
    except ValueError as exc:
        k = "table_sigma_deg" if g.table_sigma_deg is not None else "interpolation"
        raise ConfigError(f"{cfg.where('gimbal', k)}: [gimbal] {k} = "
                          f"{getattr(g, k)!r} with [gimbal] table = {g.table!r}: {exc}") from None


class _Progress:
    """A one-line progress bar on stderr for runs longer than a couple of seconds."""

    def __init__(self, enabled: bool, total_s: float) -> None:
        self.enabled = enabled and sys.stderr.isatty()
        self.total = total_s
        self.start = time.perf_counter()
        self.shown = False

    def update(self, t_s: float) -> None:
        if not self.enabled:
            return
        elapsed = time.perf_counter() - self.start
        if elapsed < _PROGRESS_AFTER_S and not self.shown:
            return
        self.shown = True
        frac = min(1.0, t_s / self.total) if self.total > 0 else 1.0
        width = 40
        bar = "#" * int(frac * width) + "-" * (width - int(frac * width))
        eta = elapsed / frac - elapsed if frac > 0 else float("nan")
        sys.stderr.write(f"\r[{bar}] {frac * 100:5.1f}%  t = {t_s:8.1f} s  eta {eta:5.1f} s")
        sys.stderr.flush()

    def close(self) -> None:
        if self.shown:
            sys.stderr.write("\n")
            sys.stderr.flush()


def run_scenario(config: ScenarioConfig | str | Path | None = None,
                 out_dir: str | Path | OutputFolder | None = None,
                 *, plots: bool = True, quiet: bool = True, force: bool = False,
                 warn: Callable[[str], None] | None = None, table: Any = None) -> ScenarioResult:
    """Build the chain from ``config`` (a ScenarioConfig, a TOML path or None for the defaults),
    run it, and write ``states.csv``, ``config.resolved.toml``, ``manifest.json`` and (with
    ``plots``) the PNG figures to ``out_dir`` when given.

    Outputs are all-or-nothing (gimbalkit.output): the folder is checked and a temporary folder
    beside it created before anything is simulated, states.csv is streamed into it as the run
    goes, and it is renamed into place when every file is complete; a failure or an interrupt
    leaves the previous result (or nothing). A run above the size limits (gimbalkit.checks) is
    refused unless ``force``. Warnings (table, RK4 step) go to ``warn``, each once (default:
    warnings.warn). With ``out_dir``, ``result.data`` holds every ``result.data_stride``-th row
    and the last (at most MAX_KEPT_ROWS + 1 rows, for the figures); without it, every row.
    ``table``: a LookupTable to use instead of loading ``[gimbal] table`` (the Monte Carlo passes
    its per-worker copy)."""
    folder = (out_dir if isinstance(out_dir, OutputFolder)
              else OutputFolder(out_dir) if out_dir is not None else None)
    try:
        return _run(config, folder, plots=plots, quiet=quiet, force=force,
                    warn=_Once(warn or _python_warning), table=table)
    except BaseException:
        if folder is not None:
            folder.abort()
        raise


#: With an output folder, at most this many rows (plus the last) stay in memory for the figures.
MAX_KEPT_ROWS = 20_000


def _python_warning(message: str) -> None:
    warnings.warn(message, UserWarning, stacklevel=3)


class _Once:
    """Passes each distinct warning on once."""

    def __init__(self, sink: Callable[[str], None]) -> None:
        self.sink = sink
        self.seen: set[str] = set()

    def __call__(self, message: str) -> None:
        if message not in self.seen:
            self.seen.add(message)
            self.sink(message)


def _run(config, folder: OutputFolder | None, *, plots: bool, quiet: bool, force: bool,
         warn: Callable[[str], None], table: Any) -> ScenarioResult:
    full = config if isinstance(config, ScenarioConfig) else load_config(config)
    tree = is_tree(full)
    if tree:
        check_tree(full)
    g = gimbal_index(full)
    cfg = chain_view(full, g)  # the gimbal chain's sections as the top-level ones
    sim_c, mot_c, cmd_c, gim_c = cfg.simulation, cfg.motors, cfg.command, cfg.gimbal
    deg = math.radians

    if table is None:
        with warnings.catch_warnings(record=True) as caught:  # the table's, passed on once each
            warnings.simplefilter("always")
            table = _load_table(cfg)
        for w in caught:
            warn(str(w.message))
    step_angle = deg(mot_c.step_angle_deg)
    theta0 = [deg(a) for a in mot_c.initial_angles_deg]
    residual_deg = None
    if cmd_c.tip_tilt_deg is not None:
        tip_ref, tilt_ref = (deg(a) for a in cmd_c.tip_tilt_deg)
        try:
            sol = gk.stepCountsForTipTilt(table, tip_ref, tilt_ref, theta0[0], theta0[1],
                                          step_angle)
        except ValueError as exc:
            raise ConfigError(f"{cfg.where('command', 'tip_tilt_deg')}: [command] tip_tilt_deg "
                              f"= {list(cmd_c.tip_tilt_deg)!r} cannot be reached from [motors] "
                              f"initial_angles_deg = {list(mot_c.initial_angles_deg)!r} with "
                              f"[gimbal] table = {gim_c.table!r}: {exc}") from None
        steps = (sol.steps1, sol.steps2)
        residual_deg = math.degrees(sol.pointingResidual)
    else:
        steps = tuple(cmd_c.steps)

    # Timing: every period and instant in integer nanoseconds.
    dyn_ns, prof_ns, out_ns = sim_c.dynamics_step_ns, sim_c.profiler_step_ns, sim_c.output_step_ns
    step_ns = mot_c.step_nanos
    if mot_c.simultaneous:  # both start at t = 0
        first, second = abs(steps[0]), abs(steps[1])
        motion_end_ns = max(first, second) * step_ns
    else:
        first, second = (abs(steps[k - 1]) for k in mot_c.order)
        # The second motor starts at the first profiler tick at or after the first one's end.
        first_end_ns = first * step_ns
        second_start_ns = -(-first_end_ns // prof_ns) * prof_ns if second else first_end_ns
        motion_end_ns = second_start_ns + second * step_ns if first + second else 0
    drives: dict[int, SingleAxisChain] = {}
    if tree:
        for i, b in enumerate(full.bodies):
            if b.drive == "single_axis":
                drives[i] = build_single_axis(b, prof_ns, sim_c.dynamics_step_ns)
                motion_end_ns = max(motion_end_ns, drives[i].end_ns)
    motion_end = gk.nano2sec(motion_end_ns)
    if sim_c.stop_time_s is not None:
        stop_ns = gk.sec2nano(sim_c.stop_time_s)
    else:
        stop_ns = motion_end_ns + gk.sec2nano(STOP_MARGIN_S)
        if stop_ns > gk.sec2nano(kMaxStopTime_s) or stop_ns // out_ns + 1 > kMaxOutputRows:
            raise ConfigError(
                f"{cfg.where('command', 'steps')}: the commanded motion ends at "
                f"{motion_end:g} s ({first + second} steps of {gk.nano2sec(step_ns):g} s), so "
                f"the default stop time would be {gk.nano2sec(stop_ns):g} s: expected at most "
                f"{kMaxStopTime_s:g} s and {kMaxOutputRows} rows of output_step_s; set "
                "[simulation] stop_time_s or command fewer steps")
    stop_s = gk.nano2sec(stop_ns)

    sim = gk.SimBaseClass()
    proc = sim.CreateNewProcess("gimbalThrusterProcess", 10)
    proc.addTask(sim.CreateNewTask("profilerTask", prof_ns), 30)
    proc.addTask(sim.CreateNewTask("dynamicsTask", dyn_ns), 20)
    proc.addTask(sim.CreateNewTask("outputTask", out_ns), 10)

    controller = gk.StepController()
    controller.ModelTag = "stepController"
    if mot_c.simultaneous:
        controller.config.order = gk.StepController.MotorOrder.kSimultaneous
    else:
        controller.config.firstMotor = mot_c.order[0]
    ref_msg = None
    if cmd_c.tip_tilt_deg is not None:  # the controller solves the inverse lookup itself
        controller.config.table = table
        controller.config.stepAngle = step_angle
        ref_msg = gk.GimbalTipTiltRefMsg().write(
            gk.GimbalTipTiltRefMsgPayload(tipRef=tip_ref, tiltRef=tilt_ref), 0)
        controller.tipTiltRefInMsg.subscribeTo(ref_msg)
    else:
        controller.config.motor1Steps = int(steps[0])
        controller.config.motor2Steps = int(steps[1])

    motors = []
    for k in (0, 1):
        motor = gk.StepperMotor()
        motor.ModelTag = f"stepperMotor{k + 1}"
        motor.config.thetaInit = theta0[k]
        motor.config.stepAngle = step_angle
        if mot_c.step_time_s is not None:  # the one the user gave; the other stays 0
            motor.config.stepTime = mot_c.step_time_s
        else:
            motor.config.thetaDDotMax = deg(mot_c.max_accel_deg_s2)
        motors.append(motor)
    controller.motor1ProfileInMsg.subscribeTo(motors[0].stepperMotorProfileOutMsg)
    controller.motor2ProfileInMsg.subscribeTo(motors[1].stepperMotorProfileOutMsg)
    motors[0].motorStepCommandInMsg.subscribeTo(controller.motor1StepCommandOutMsg)
    motors[1].motorStepCommandInMsg.subscribeTo(controller.motor2StepCommandOutMsg)

    profiler = gk.GimbalProfiler()
    profiler.ModelTag = "gimbalProfiler"
    profiler.config.table = table
    profiler.config.kinematics = (gk.GimbalKinematics.kTable if gim_c.kinematics == "table"
                                  else gk.GimbalKinematics.kStepGeodesic)
    # The profile written at a profiler tick must cover the dynamics steps that start before
    # the next one: one profiler period plus one dynamics step.
    profiler.config.profileHorizon = gk.nano2sec(prof_ns + dyn_ns)
    limits = gk.TipTiltLimits()
    if gim_c.tip_limits_deg is not None:  # None: no limit
        limits.tipMin, limits.tipMax = (deg(a) for a in gim_c.tip_limits_deg)
    if gim_c.tilt_limits_deg is not None:
        limits.tiltMin, limits.tiltMax = (deg(a) for a in gim_c.tilt_limits_deg)
    profiler.config.limits = limits
    profiler.config.limitAction = (gk.GimbalProfiler.LimitAction.kReject
                                   if gim_c.limit_action == "reject"
                                   else gk.GimbalProfiler.LimitAction.kFlag)
    if gim_c.limit_action == "reject" and (gim_c.tip_limits_deg is not None
                                           or gim_c.tilt_limits_deg is not None):
        # The whole plan is known at t = 0: checked before any motion, naming step and motor.
        controller.config.table = table
        controller.config.stepAngle = step_angle
        controller.config.limits = limits
    profiler.motor1InMsg.subscribeTo(motors[0].stepperMotorOutMsg)
    profiler.motor2InMsg.subscribeTo(motors[1].stepperMotorOutMsg)
    profiler.motor1ProfileInMsg.subscribeTo(motors[0].stepperMotorProfileOutMsg)
    profiler.motor2ProfileInMsg.subscribeTo(motors[1].stepperMotorProfileOutMsg)

    dyn = gk.SpacecraftHubDynamics()
    dyn.ModelTag = "hubDynamics"
    if tree:
        configure_tree(dyn, full)
    else:
        _configure_dynamics(dyn, cfg)
    ports = body_ports(dyn, g)
    ports.prescribedRotationInMsg.subscribeTo(profiler.prescribedRotationOutMsg)
    ports.prescribedTranslationInMsg.subscribeTo(profiler.prescribedTranslationOutMsg)
    ports.prescribedRotationProfileInMsg.subscribeTo(profiler.prescribedRotationProfileOutMsg)
    for i, ch in drives.items():
        bp = body_ports(dyn, i)
        bp.prescribedRotationInMsg.subscribeTo(ch.drive.prescribedRotationOutMsg)
        bp.prescribedTranslationInMsg.subscribeTo(ch.drive.prescribedTranslationOutMsg)
        bp.prescribedRotationProfileInMsg.subscribeTo(ch.drive.prescribedRotationProfileOutMsg)
    # Table kinematics: both motors and the table (it takes precedence over the segment profile,
    # which that model does not write). The table is shared, not copied. The step geodesic keeps
    # the segment profile, whose segments carry the moving motor and its angle, so the motor
    # torques come out the same on either path at the segment path's speed.
    if gim_c.kinematics == "table":
        dyn.gimbalMotionProfileInMsg.subscribeTo(profiler.gimbalMotionProfileOutMsg)
        c = dyn.config
        c.gimbalTable = table
        dyn.config = c

    sim.AddModelToTask("profilerTask", controller, 40)
    sim.AddModelToTask("profilerTask", motors[0], 30)
    sim.AddModelToTask("profilerTask", motors[1], 29)
    sim.AddModelToTask("profilerTask", profiler, 20)
    for ch in drives.values():  # after the gimbal chain; each motor before every drive
        sim.AddModelToTask("profilerTask", ch.motor, 15)
        sim.AddModelToTask("profilerTask", ch.drive, 14)
    sim.AddModelToTask("dynamicsTask", dyn, 10)

    recs = {
        "m1": motors[0].stepperMotorOutMsg.recorder(),
        "m2": motors[1].stepperMotorOutMsg.recorder(),
        "rot": profiler.prescribedRotationOutMsg.recorder(),
        "ang": profiler.gimbalAnglesOutMsg.recorder(),
        "sc": dyn.scStateOutMsg.recorder(),
        "hub": dyn.hubDynamicsOutMsg.recorder(),
    }
    if tree:
        for i in range(len(full.bodies)):
            recs[f"body{i}"] = body_ports(dyn, i).prescribedBodyOutMsg.recorder()
        for i, ch in drives.items():
            recs[f"hinge{i}"] = ch.drive.hingedRigidBodyOutMsg.recorder()
    for rec in recs.values():
        sim.AddModelToTask("outputTask", rec)

    est = estimate_run(stop_ns, dyn_ns, prof_ns, out_ns)
    check_size(est, cfg.source, streaming=folder is not None, force=force)
    for message in rk4_warnings(cfg, table, cfg.where):
        warn(message)

    names = CSV_COLUMNS + EXTRA_COLUMNS + (column_names(full) if tree else [])

    def columns(r: dict) -> dict[str, np.ndarray]:
        d = _columns(r, tree_of=full if tree else None, gimbal=g)
        return {name: d[name] for name in names}

    # Single-axis commands: written before the first tick at or after their start.
    events = sorted(((ch.start_ns, ch.write_command) for ch in drives.values()),
                    key=lambda e: e[0])
    stride = -(-est.rows // MAX_KEPT_ROWS) if folder is not None else 1
    stream = StatesStream(folder.path("states.csv") if folder is not None else None, names,
                          stride=stride)
    progress = _Progress(not quiet, stop_s)
    # Chunks end on output rows; at most _CHUNK_ROWS rows and about _CHUNK_STEPS RK4 steps each,
    # so memory stays flat and an interrupt is seen within a fraction of a second; with the
    # progress bar, at least _PROGRESS_CHUNKS of them (each chunk costs Python time: a quiet
    # run of the paper's scenario is one chunk).
    chunk_ns = min(_CHUNK_ROWS * out_ns,
                   max(out_ns, (_CHUNK_STEPS * min(dyn_ns, prof_ns)) // out_ns * out_ns))
    if not quiet:
        chunk_ns = min(chunk_ns, max(out_ns, (stop_ns // _PROGRESS_CHUNKS) // out_ns * out_ns))
    t_ns = 0
    sim_seconds = 0.0  # time inside the simulation loop proper (not the CSV streaming)
    try:
        try:
            with _module_warnings(warn):
                sim.InitializeSimulation()
        except (ValueError, RuntimeError, OverflowError, FloatingPointError) as exc:
            raise _explain(cfg, exc, 0.0, full if tree else None) from None
        while events and events[0][0] == 0:
            events.pop(0)[1]()
        while True:
            t_next = min(stop_ns, t_ns + chunk_ns)
            if events and events[0][0] - 1 < t_next:  # stop just before the event's tick
                t_next = events[0][0] - 1
            sim.ConfigureStopTime(t_next)
            try:
                with _module_warnings(warn):
                    t_sim = time.perf_counter()
                    sim.ExecuteSimulation()
                    sim_seconds += time.perf_counter() - t_sim
            except (ValueError, RuntimeError, OverflowError, FloatingPointError) as exc:
                raise _explain(cfg, exc, t_ns * 1e-9, full if tree else None) from None
            stream.add(columns(recs), on_bad=lambda name, t: _not_finite(cfg, name, t))
            for rec in recs.values():
                rec.clear()
            t_ns = t_next
            while events and events[0][0] == t_ns + 1:
                events.pop(0)[1]()
            progress.update(t_ns * 1e-9)
            if t_ns >= stop_ns:
                break
        stream.close()
    finally:
        stream.abort()
        progress.close()
    wall = sim_seconds
    flagged = profiler.state.limitViolationCount
    if flagged:
        warn(f"{cfg.where('gimbal', 'limit_action')}: the gimbal left the tip/tilt limits "
             f"{flagged} time{'s' if flagged > 1 else ''} ([gimbal] limit_action = \"flag\" let "
             f"the run go on; last: {profiler.state.lastLimitViolation})")
    if stream.rows != est.rows:
        raise ScenarioRunError(f"{cfg.source}: the run recorded {stream.rows} rows, expected "
                               f"{est.rows} (one per output_step_s from 0 to the stop time)")

    data = stream.data()
    resolved = resolved_values(full, stop_s, resolve_table_path(cfg))[0]
    result = ScenarioResult(data=data, resolved=resolved, table=table, motion_end_s=motion_end,
                            steps=(int(steps[0]), int(steps[1])), residual_deg=residual_deg,
                            wall_time_s=wall, rows=stream.rows, data_stride=stride,
                            max_drift=dict(stream.max_drift),
                            body_names=tuple(b.name for b in full.bodies) if tree else ())
    if folder is not None:
        header = (f"Every value used by this run (gimbalkit {_version()}); run it again with\n"
                  f"  gimbalkit run {folder.target / 'config.resolved.toml'} --out DIR")
        resolved_text = resolved_toml(full, stop_s, resolve_table_path(cfg), header=header)
        with open(folder.path("config.resolved.toml"), "w", encoding="utf-8") as f:
            f.write(resolved_text)
            f.flush()
            os.fsync(f.fileno())
    if plots:
        from . import plots as plotting

        result.figures = scenario_figures(data, cfg, table, tree_of=full if tree else None,
                                          gimbal=g)
        if folder is not None:
            plotting.save_all(result.figures, folder.tmp)
            for stem in result.figures:
                folder.path(f"{stem}.png")
    if folder is not None:
        manifest = {
            "gimbalkit": _version(),
            "config": cfg.source,
            "written_utc": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "complete": True,
            "states.csv": {"rows": stream.rows, "bytes": stream.bytes,
                           "sha256": stream.sha256.hexdigest(), "columns": len(names)},
            "config.resolved.toml": {
                "sha256": hashlib.sha256(resolved_text.encode("utf-8")).hexdigest()},
            "files": sorted(folder.written + [MANIFEST_NAME]),
        }
        result.files = folder.commit(manifest)
    return result


_CHUNK_ROWS = 10_000
_CHUNK_STEPS = 200_000
_PROGRESS_CHUNKS = 50


@contextlib.contextmanager
def _module_warnings(warn: Callable[[str], None]):
    """The modules' warnings (C++ SysModel::warn, RuntimeWarning "gimbalkit: ...") go to the
    run's warning sink like the others: once each, silenced by --quiet."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RuntimeWarning)
        yield
    for w in caught:
        if issubclass(w.category, RuntimeWarning) and str(w.message).startswith("gimbalkit: "):
            warn(str(w.message)[len("gimbalkit: "):])
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)


def _explain(cfg: ScenarioConfig, exc: BaseException, t_s: float,
             tree_of: ScenarioConfig | None = None) -> BaseException:
    """A runtime error in the config's terms: limits and divergence as the user wrote them
    (config.explain_run_error), a single-axis body's modules by its [[body]] entry, else the
    failing part and the keys driving it."""
    if tree_of is not None:
        explained = explain_body_error(tree_of, exc, t_s)
        if explained is not None:
            return explained
    explained = explain_run_error(cfg, exc) if isinstance(exc, Exception) else exc
    return explained if explained is not exc else explain_runtime_error(exc, cfg, t_s)


def _not_finite(cfg: ScenarioConfig, name: str, t_s: float) -> Exception:
    return explain_runtime_error(FloatingPointError(f"recorded {name} is not finite"), cfg, t_s)


def _version() -> str:
    from . import __version__

    return __version__


def dynamics_config(cfg: ScenarioConfig) -> gk.HubDynamicsConfig:
    """The hub, platform, thruster geometry and gravity of a configuration, as the core's
    HubDynamicsConfig (gimbalkit.HubDynamics(dynamics_config(cfg)) for single-instant use)."""
    hub, plat, thr = cfg.hub, cfg.platform, cfg.thruster
    d = gk.HubDynamicsConfig()
    d.hub.mHub = hub.mass_kg
    d.hub.IHubPntBc_B = np.array(hub.inertia_kg_m2)
    d.hub.r_BcB_B = np.array(hub.r_BcB_B_m)
    d.prescribed.mass = plat.mass_kg
    d.prescribed.IPntPc_P = np.array(plat.inertia_kg_m2)
    d.prescribed.r_PcP_P = np.array(plat.r_PcP_P_m)
    d.prescribed.r_MB_B = np.array(plat.r_MB_B_m)
    d.prescribed.sigma_MB = np.array(plat.sigma_MB)
    d.thruster.thrLoc_P = np.array(thr.location_P_m)
    d.thruster.thrDir_P = np.array(thr.direction_P)
    d.mu = cfg.gravity.mu_m3_s2
    return d


def _configure_dynamics(dyn, cfg: ScenarioConfig) -> None:
    hub = cfg.hub
    c = dyn.config
    c.dynamics = dynamics_config(cfg)
    c.thrust = cfg.thruster.thrust_N
    c.couplingMode = (gk.CouplingMode.kExact if cfg.simulation.coupling == "exact"
                      else gk.CouplingMode.kSampled)
    c.r_BN_NInit = np.array(hub.r_BN_N_m)
    c.v_BN_NInit = np.array(hub.v_BN_N_m_s)
    c.sigma_BNInit = np.array(hub.sigma_BN)
    c.omega_BN_BInit = np.array(hub.omega_BN_B_rad_s)
    dyn.config = c


def recorder_columns(recs: dict) -> dict[str, np.ndarray]:
    """time_s and the motor, gimbal and hub-state columns of states.csv from recorders keyed
    "m1", "m2" (stepper motor), "rot" (prescribed rotation), "ang" (gimbal angles) and "sc"
    (spacecraft states), all sampled at the same times. Basilisk's recorders of the same messages
    have the same field names, so scenarios/scenarioBasiliskGimbal.py uses this too."""
    times = recs["sc"].times()
    for name in ("m1", "m2", "rot", "ang"):
        if not np.array_equal(recs[name].times(), times):
            raise RuntimeError(f"recorder {name} sampled at different times than the spacecraft")
    d: dict[str, np.ndarray] = {"time_s": times * 1e-9}
    for k, key in ((1, "m1"), (2, "m2")):
        r = recs[key]
        d[f"motor{k}_theta_deg"] = np.degrees(r.theta)
        d[f"motor{k}_thetaDot_deg_s"] = np.degrees(r.thetaDot)
        d[f"motor{k}_thetaDDot_deg_s2"] = np.degrees(r.thetaDDot)
        d[f"motor{k}_stepCount"] = np.asarray(r.stepCount, dtype=float)
    d["tip_deg"] = np.degrees(recs["ang"].tip)
    d["tilt_deg"] = np.degrees(recs["ang"].tilt)
    for stem, arr in (("sigma_PM", recs["rot"].sigma_PM), ("omega_PM_P", recs["rot"].omega_PM_P),
                      ("omegaPrime_PM_P", recs["rot"].omegaPrime_PM_P),
                      ("r_BN_N", recs["sc"].r_BN_N), ("v_BN_N", recs["sc"].v_BN_N),
                      ("sigma_BN", recs["sc"].sigma_BN), ("omega_BN_B", recs["sc"].omega_BN_B)):
        add_vector_columns(d, stem, arr)
    return d


def add_vector_columns(d: dict[str, np.ndarray], stem: str, arr: Any) -> None:
    """d["<stem>_1"], d["<stem>_2"], d["<stem>_3"] from an (N, 3) array."""
    a = np.asarray(arr)
    for i in range(3):
        d[f"{stem}_{i + 1}"] = a[:, i]


def _columns(recs: dict, tree_of: ScenarioConfig | None = None,
             gimbal: int = 0) -> dict[str, np.ndarray]:
    d = recorder_columns(recs)
    if not np.array_equal(recs["hub"].times(), recs["sc"].times()):
        raise RuntimeError("recorder hub sampled at different times than the spacecraft")
    hub = recs["hub"]
    for stem in ("P_N", "H_N", "H_C_N", "mountForce_B", "mountTorque_B"):
        add_vector_columns(d, stem, getattr(hub, stem))
    d["rotKineticEnergy_J"] = np.asarray(hub.rotKineticEnergy)
    d["orbKineticEnergy_J"] = np.asarray(hub.orbKineticEnergy)
    d["motor1_torque_Nm"] = np.asarray(hub.motor1Torque)
    d["motor2_torque_Nm"] = np.asarray(hub.motor2Torque)
    d["motor_power_W"] = np.asarray(hub.motorPower)
    d["joint_power_W"] = np.asarray(hub.jointPower)
    d["actuator_work_J"] = np.asarray(hub.actuatorWork)
    d["energy_balance_residual_J"] = np.asarray(hub.energyBalanceResidual)
    if tree_of is None:
        return {name: d[name] for name in CSV_COLUMNS + EXTRA_COLUMNS}
    if gimbal != 0:  # body 0's joint torques are not the gimbal's
        d.update(gimbal_torque_columns(recs, gimbal))
    d.update(tree_columns(tree_of, recs, recs["sc"].times()))
    return d


def scenario_figures(data: dict[str, np.ndarray], cfg: ScenarioConfig, table,
                     tree_of: ScenarioConfig | None = None, gimbal: int = 0) -> dict:
    """The scenario's figures (gimbalkit.plots) with the table's boundary and the config's
    limits, thruster direction and mount attitude; for a tree (tree_of), also every body's
    motion and actuator torque. cfg is the gimbal chain's view (tree.chain_view)."""
    from . import plots as plotting

    if tree_of is None:
        direction, sigma_MB = cfg.thruster.direction_P, cfg.platform.sigma_MB
    else:  # the gimbal body's first thruster and its mount in its parent's frame
        name = tree_of.bodies[gimbal].name
        direction = next((t.direction_P for t in tree_of.thrusters if t.body == name),
                         (0.0, 0.0, 1.0))
        sigma_MB = tree_of.bodies[gimbal].mount_sigma
    figs = plotting.make_figures(
        data, boundary_deg=np.degrees(table.reachableBoundary()),
        tip_limits_deg=cfg.gimbal.tip_limits_deg, tilt_limits_deg=cfg.gimbal.tilt_limits_deg,
        direction_P=direction, sigma_MB=sigma_MB)
    if tree_of is not None:
        figs["bodies"] = plotting.fig_bodies(
            plotting._plt(), data, [(b.name, b.drive) for b in tree_of.bodies])
    return figs


