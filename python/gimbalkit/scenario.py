"""The main job (``gimbalkit run``, ``scenarios/scenarioGimbalThrusterPointing.py``): the chain of
any config (gimbalkit.chain.build_chain: every body alike), run in chunks, its states.csv and
events.csv streamed to an all-or-nothing output folder, the resolved config, the manifest and the
figures.
"""
from __future__ import annotations

import contextlib
import csv
import hashlib
import io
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
from .chain import Chain, Host, build_chain, chain_view, dynamics_config, explain_body_error
from .checks import (ScenarioRunError, check_size, config_warnings, estimate_run,
                     explain_runtime_error, rk4_warnings, rotations_per_step)
from .columns import (CSV_COLUMNS, EVENT_COLUMNS, EXTRA_COLUMNS, add_vector_columns,
                      chain_columns, check_unique, column_names, column_units, event_rows,
                      gimbal_state_columns)
from .config import ConfigError, ScenarioConfig, explain_run_error, load_config, resolved_toml
from .config import resolved_values
from .motors import MarginTracker
from .output import MANIFEST_NAME, OutputFolder
from .stream import StatesStream
from .tables import load_gimbal_table, resolve_table_path


__all__ = ["CSV_COLUMNS", "EXTRA_COLUMNS", "ScenarioResult", "run_scenario", "resolve_table_path",
           "MAX_KEPT_ROWS", "recorder_columns", "add_vector_columns", "scenario_figures",
           "dynamics_config"]

_PROGRESS_AFTER_S = 2.0  # show the bar once a run has taken this long
#: With an output folder, at most this many rows (plus the last) stay in memory for the figures.
MAX_KEPT_ROWS = 20_000
_CHUNK_ROWS = 10_000
_CHUNK_STEPS = 200_000
_PROGRESS_CHUNKS = 50


@dataclass
class GimbalSummary:
    """What a run says of one gimbal body."""

    name: str
    prefix: str  #: its columns' prefix ("" for the shorthand's platform)
    steps: tuple[int, int]  #: step counts commanded to its motors 1 and 2
    residual_deg: float | None  #: pointing residual of a tip/tilt command
    motion_end_s: float


@dataclass
class ScenarioResult:
    """What a run produced."""

    data: dict[str, np.ndarray]  #: every column of states.csv, by name
    resolved: dict[str, dict[str, Any]]  #: every config value used
    figures: dict[str, Any] = field(default_factory=dict)  #: matplotlib figures by file stem
    files: list[Path] = field(default_factory=list)  #: files written
    table: Any = None  #: the first gimbal body's LookupTable
    motion_end_s: float = 0.0  #: end of the commanded motion (every body's)
    steps: tuple[int, int] = (0, 0)  #: the first gimbal body's step counts
    residual_deg: float | None = None  #: its pointing residual of a tip/tilt command
    wall_time_s: float = 0.0  #: time spent in the simulation loop (ExecuteSimulation), not in writing
    rows: int = 0  #: rows of states.csv (every row, also when data holds fewer)
    data_stride: int = 1  #: data holds every data_stride-th row and the last
    max_drift: dict[str, float] = field(default_factory=dict)  #: max |P_N - P_N(0)|, |H_N - ...|
    body_names: tuple[str, ...] = ()  #: every body, in body order
    gimbals: list[GimbalSummary] = field(default_factory=list)  #: every gimbal body
    #: events.csv rows (EVENT_COLUMNS): every velocity jump, per body whose joint took an impulse
    events: list = field(default_factory=list)
    config: Any = None  #: the ScenarioConfig run
    #: gimbalkit.motors.MarginLow of every motor with a model: its minimum torque margin
    margins: list = field(default_factory=list)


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
                 warn: Callable[[str], None] | None = None, table: Any = None,
                 tables: dict | None = None, host: Host | None = None) -> ScenarioResult:
    """Build the chain of ``config`` (a ScenarioConfig, a TOML path or None for the defaults),
    run it, and write ``states.csv``, ``events.csv``, ``config.resolved.toml``,
    ``manifest.json`` and (with ``plots``) the PNG figures to ``out_dir`` when given.

    Outputs are all-or-nothing (gimbalkit.output): the folder is checked and a temporary folder
    beside it created before anything is simulated, states.csv is streamed into it as the run
    goes, and it is renamed into place when every file is complete; a failure or an interrupt
    leaves the previous result (or nothing). A run above the size limits (gimbalkit.checks) is
    refused unless ``force``. Warnings (table, RK4 step) go to ``warn``, each once (default:
    warnings.warn). With ``out_dir``, ``result.data`` holds every ``result.data_stride``-th row
    and the last (at most MAX_KEPT_ROWS + 1 rows, for the figures); without it, every row.
    ``tables``: body index -> LookupTable to use instead of loading that gimbal body's [gimbal]
    table (the Monte Carlo passes its per-worker copies); ``table``: the same for the first
    gimbal body. ``host``: where the chain runs (gimbalkit.chain.Host; default gimbalkit's own);
    states.csv then has the columns that host fills."""
    folder = (out_dir if isinstance(out_dir, OutputFolder)
              else OutputFolder(out_dir) if out_dir is not None else None)
    try:
        return _run(config, folder, plots=plots, quiet=quiet, force=force,
                    warn=_Once(warn or _python_warning), tables=_tables(config, table, tables),
                    host=host)
    except BaseException:
        if folder is not None:
            folder.abort()
        raise


def _tables(config: Any, table: Any, tables: dict | None) -> dict | None:
    if table is None:
        return tables
    cfg = config if isinstance(config, ScenarioConfig) else load_config(config)
    first = next((i for i, b in enumerate(cfg.bodies) if b.drive == "gimbal"), None)
    return {**(tables or {}), **({first: table} if first is not None else {})}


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


def _gimbal_tables(cfg: ScenarioConfig, given: dict | None, warn: Callable[[str], None]) -> dict:
    """Every gimbal body's table: given, or loaded (its loading warnings passed on once each)."""
    out = dict(given or {})
    for i, b in enumerate(cfg.bodies):
        if b.drive != "gimbal" or i in out:
            continue
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            out[i] = load_gimbal_table(chain_view(cfg, i))
        for w in caught:
            warn(str(w.message))
    return out


class _Events:
    """events.csv streamed as jumps come (a header alone when there is none)."""

    def __init__(self, path: Path | None) -> None:
        self.rows: list = []
        self.sha256 = hashlib.sha256()
        self.bytes = 0
        self._file = open(path, "w", encoding="ascii", newline="") if path is not None else None
        self._write([EVENT_COLUMNS])

    def _write(self, rows: list) -> None:
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerows([[f"{x:.17g}" if isinstance(x, float) else x for x in r] for r in rows])
        text = buf.getvalue()
        self.sha256.update(text.encode("ascii"))
        self.bytes += len(text)
        if self._file is not None:
            self._file.write(text)

    def add(self, chain: Chain) -> list:
        """The rows of the jumps since the last call, written."""
        jumps = chain.host.take_velocity_jumps(chain)
        if not jumps:
            return []
        rows = event_rows(chain, jumps)
        self.rows += rows
        self._write(rows)
        return rows

    def close(self) -> None:
        if self._file is not None and not self._file.closed:
            self._file.flush()
            os.fsync(self._file.fileno())
            self._file.close()


def _run(config, folder: OutputFolder | None, *, plots: bool, quiet: bool, force: bool,
         warn: Callable[[str], None], tables: dict | None, host: Host | None) -> ScenarioResult:
    cfg = config if isinstance(config, ScenarioConfig) else load_config(config)
    check_unique(cfg)
    tables = _gimbal_tables(cfg, tables, warn)
    chain = build_chain(cfg, tables=tables, host=host)
    sim_c = cfg.simulation
    est = estimate_run(chain.stop_ns, sim_c.dynamics_step_ns, sim_c.profiler_step_ns,
                       sim_c.output_step_ns)
    check_size(est, cfg.source, streaming=folder is not None, force=force)
    for message in rk4_warnings(cfg, chain, force=force) + config_warnings(cfg, chain):
        warn(message)
    names = chain.host.column_names(cfg)
    stride = -(-est.rows // MAX_KEPT_ROWS) if folder is not None else 1
    stream = StatesStream(folder.path("states.csv") if folder is not None else None, names,
                          stride=stride)
    events = _Events(folder.path("events.csv") if folder is not None else None)
    margins = MarginTracker(chain.motor_models, cfg.margins, warn, cfg.where)
    try:
        wall = _execute(chain, cfg, names, (stream, events, margins), quiet, warn)
        stream.close()
        events.close()
    finally:
        stream.abort()
        events.close()
    _limit_warnings(chain, warn)
    if stream.rows != est.rows:
        raise ScenarioRunError(f"{cfg.source}: the run recorded {stream.rows} rows, expected "
                               f"{est.rows} (one per output_step_s from 0 to the stop time)")
    result = _result(chain, cfg, stream, events, wall)
    result.margins = margins.lows
    _write_outputs(result, chain, cfg, folder, stream, events, names, plots)
    return result


def _chunk_ns(cfg: ScenarioConfig, stop_ns: int, quiet: bool) -> int:
    # Chunks end on output rows; at most _CHUNK_ROWS rows and about _CHUNK_STEPS RK4 steps each,
    # so memory stays flat and an interrupt is seen within a fraction of a second; with the
    # progress bar, at least _PROGRESS_CHUNKS of them (each chunk costs Python time: a quiet
    # run of the paper's scenario is one chunk).
    s = cfg.simulation
    dyn, prof, out = s.dynamics_step_ns, s.profiler_step_ns, s.output_step_ns
    chunk = min(_CHUNK_ROWS * out, max(out, (_CHUNK_STEPS * min(dyn, prof)) // out * out))
    if not quiet:
        chunk = min(chunk, max(out, (stop_ns // _PROGRESS_CHUNKS) // out * out))
    return chunk


def _execute(chain: Chain, cfg: ScenarioConfig, names: list[str], sinks: tuple,
             quiet: bool, warn: Callable[[str], None]) -> float:
    """Run the chain to its stop time in chunks, streaming the rows; returns the seconds spent
    in the simulation loop proper. A host's commands (Basilisk's own steppers) are written just
    before their tick; single-axis commands were written by build_chain, time-tagged."""
    sim, stop_ns = chain.sim, chain.stop_ns
    # The config's estimate was checked (check_size): a chunk is not checked again.
    execute = ((lambda: sim.ExecuteSimulation(force=True)) if isinstance(sim, gk.SimBaseClass)
               else sim.ExecuteSimulation)
    commands = list(chain.commands)
    chunk = _chunk_ns(cfg, stop_ns, quiet)
    progress = _Progress(not quiet, gk.nano2sec(stop_ns))
    t_ns, seconds = 0, 0.0
    try:
        _simulate(chain, cfg, lambda: sim.InitializeSimulation(), 0, warn)
        while commands and commands[0][0] == 0:
            commands.pop(0)[1]()
        while True:
            t_next = min(stop_ns, t_ns + chunk)
            if commands and commands[0][0] - 1 < t_next:  # stop just before the command's tick
                t_next = commands[0][0] - 1
            sim.ConfigureStopTime(t_next)
            seconds += _simulate(chain, cfg, execute, t_ns, warn)
            _record(chain, cfg, names, sinks)
            for rec in chain.recorders.values():
                rec.clear()
            t_ns = t_next
            while commands and commands[0][0] == t_ns + 1:
                commands.pop(0)[1]()
            progress.update(t_ns * 1e-9)
            if t_ns >= stop_ns:
                return seconds
    finally:
        progress.close()


def _record(chain: Chain, cfg: ScenarioConfig, names: list[str], sinks: tuple) -> None:
    """A chunk's rows into states.csv, its jumps into events.csv, both into the margins."""
    stream, events, margins = sinks
    cols = chain_columns(chain, names)
    stream.add(cols, on_bad=lambda n, t: _not_finite(cfg, n, t))
    rows = events.add(chain)
    if margins.lows:
        margins.add(cols, chain.recorders, rows, chain.body_index)


def _simulate(chain: Chain, cfg: ScenarioConfig, step: Callable[[], None], t_ns: int,
              warn: Callable[[str], None]) -> float:
    """One call into the scheduler, its errors in the config's terms; returns its wall time."""
    try:
        with _module_warnings(warn):
            t0 = time.perf_counter()
            step()
            return time.perf_counter() - t0
    except (ValueError, RuntimeError, OverflowError, FloatingPointError) as exc:
        raise _explain(cfg, exc, t_ns * 1e-9, chain) from None


def _limit_warnings(chain: Chain, warn: Callable[[str], None]) -> None:
    for g in chain.gimbals:
        flagged, last = chain.host.limit_violations(g)
        if flagged:
            who = f"the gimbal {g.name!r}" if g.prefix else "the gimbal"
            warn(f"{g.view.where('gimbal', 'limit_action')}: {who} left the "
                 f"tip/tilt limits {flagged} time{'s' if flagged > 1 else ''} ([gimbal] "
                 f"limit_action = \"flag\" let the run go on; last: {last})")


def _result(chain: Chain, cfg: ScenarioConfig, stream: StatesStream, events: _Events,
            wall: float) -> ScenarioResult:
    gimbals = [GimbalSummary(g.name, g.prefix, (int(g.steps[0]), int(g.steps[1])),
                             g.residual_deg, gk.nano2sec(g.end_ns)) for g in chain.gimbals]
    first = chain.gimbals[0] if chain.gimbals else None
    resolved = resolved_values(cfg, gk.nano2sec(chain.stop_ns), _table_path(cfg))[0]
    return ScenarioResult(
        data=stream.data(), resolved=resolved, table=first.table if first else None,
        motion_end_s=gk.nano2sec(chain.motion_end_ns),
        steps=gimbals[0].steps if gimbals else (0, 0),
        residual_deg=gimbals[0].residual_deg if gimbals else None, wall_time_s=wall,
        rows=stream.rows, data_stride=stream.stride, max_drift=dict(stream.max_drift),
        body_names=tuple(b.name for b in cfg.bodies), gimbals=gimbals, events=events.rows,
        config=cfg)


def _table_path(cfg: ScenarioConfig) -> str | None:
    """The shorthand gimbal's table file, for the resolved config (None without one)."""
    return resolve_table_path(cfg) if cfg.gimbal is not None else None


def _write_outputs(result: ScenarioResult, chain: Chain, cfg: ScenarioConfig,
                   folder: OutputFolder | None, stream: StatesStream, events: _Events,
                   names: list[str], plots: bool) -> None:
    stop_s = gk.nano2sec(chain.stop_ns)
    resolved_text = None
    if folder is not None:
        header = (f"Every value used by this run (gimbalkit {_version()}); run it again with\n"
                  f"  gimbalkit run {folder.target / 'config.resolved.toml'} --out DIR")
        resolved_text = resolved_toml(cfg, stop_s, _table_path(cfg), header=header)
        with open(folder.path("config.resolved.toml"), "w", encoding="utf-8") as f:
            f.write(resolved_text)
            f.flush()
            os.fsync(f.fileno())
    if plots:
        from . import plots as plotting

        result.figures = scenario_figures(result.data, cfg, chain)
        if folder is not None:
            plotting.save_all(result.figures, folder.tmp)
            for stem in result.figures:
                folder.path(f"{stem}.png")
    if folder is not None:
        manifest = _manifest(cfg, folder, stream, events, names, resolved_text)
        if chain.host.description != "gimbalkit":
            manifest["host"] = chain.host.description
        result.files = folder.commit(manifest)


def _manifest(cfg: ScenarioConfig, folder: OutputFolder, stream: StatesStream, events: _Events,
              names: list[str], resolved_text: str) -> dict:
    return {
        "gimbalkit": _version(),
        "config": cfg.source,
        "written_utc": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "complete": True,
        "states.csv": {"rows": stream.rows, "bytes": stream.bytes,
                       "sha256": stream.sha256.hexdigest(), "columns": len(names),
                       "units": {n: dict(zip(("unit", "frame"), column_units(n)))
                                 for n in names}},
        "events.csv": {"rows": len(events.rows), "bytes": events.bytes,
                       "sha256": events.sha256.hexdigest()},
        "config.resolved.toml": {
            "sha256": hashlib.sha256(resolved_text.encode("utf-8")).hexdigest()},
        "files": sorted(folder.written + [MANIFEST_NAME]),
    }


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
             chain: Chain | None = None) -> BaseException:
    """A runtime error in the config's terms: a body's modules by its [[body]] entry, limits and
    divergence as the user wrote them (config.explain_run_error; a divergence names the fastest
    rotation per RK4 step when one is above the accuracy bound), else the failing part and the
    keys driving it."""
    explained = explain_body_error(cfg, exc, t_s)
    if explained is not None:
        return explained
    view = chain_view(cfg, 0) if cfg.bodies and cfg.bodies[0].drive == "gimbal" else cfg
    fastest = max(rotations_per_step(cfg, chain), default=None) if chain is not None else None
    cause = fastest[1] if fastest is not None else None
    explained = explain_run_error(view, exc, cause) if isinstance(exc, Exception) else exc
    return explained if explained is not exc else explain_runtime_error(exc, view, t_s)


def _not_finite(cfg: ScenarioConfig, name: str, t_s: float) -> Exception:
    return explain_runtime_error(FloatingPointError(f"recorded {name} is not finite"), cfg, t_s)


def _version() -> str:
    from . import __version__

    return __version__


def recorder_columns(recs: dict) -> dict[str, np.ndarray]:
    """time_s and the gimbal and hub-state columns of states.csv from recorders keyed "m1", "m2"
    (stepper motor), "rot" (prescribed rotation), "ang" (gimbal angles) and "sc" (spacecraft
    states), all sampled at the same times. Basilisk's recorders of the same messages have the
    same field names, so scenarios/scenarioBasiliskGimbal.py uses this too."""
    times = recs["sc"].times()
    for name in ("m1", "m2", "rot", "ang"):
        if not np.array_equal(recs[name].times(), times):
            raise RuntimeError(f"recorder {name} sampled at different times than the spacecraft")
    d: dict[str, np.ndarray] = {"time_s": times * 1e-9}
    gimbal_state_columns(d, "", recs["m1"], recs["m2"], recs["rot"], recs["ang"])
    for stem in ("r_BN_N", "v_BN_N", "sigma_BN", "omega_BN_B"):
        add_vector_columns(d, stem, getattr(recs["sc"], stem))
    return d


def gimbal_view(data: dict[str, np.ndarray], prefix: str) -> dict[str, np.ndarray]:
    """The run's columns with a gimbal body's own under today's names (its prefix dropped), so
    the figures of the paper's platform draw any gimbal body."""
    if not prefix:
        return data
    view = dict(data)
    for name, v in data.items():
        if name.startswith(prefix):
            view[name[len(prefix):]] = v
    return view


def scenario_figures(data: dict[str, np.ndarray], cfg: ScenarioConfig, chain: Chain) -> dict:
    """The figures (gimbalkit.plots) of every gimbal body, with its table's boundary, its limits,
    thruster direction and mount attitude (stems suffixed "_<name>" for a body other than the
    shorthand's platform), and, with more than the shorthand's platform, every body's motion and
    actuator torque."""
    from . import plots as plotting

    figs: dict = {}
    for g in chain.gimbals:
        direction = next((t.direction_P for t in cfg.thrusters if t.body == g.name),
                         (0.0, 0.0, 1.0))
        gim = g.view.gimbal
        made = plotting.gimbal_figures(
            gimbal_view(data, g.prefix), boundary_deg=np.degrees(g.table.reachableBoundary()),
            tip_limits_deg=gim.tip_limits_deg, tilt_limits_deg=gim.tilt_limits_deg,
            direction_P=direction, sigma_MB=cfg.bodies[g.index].mount_sigma)
        suffix = f"_{g.name}" if g.prefix else ""
        figs.update({stem + suffix: fig for stem, fig in made.items()})
    figs.update(plotting.hub_figures(data))
    models = [m for m in chain.motor_models if m.prefix + "torque_margin" in data]
    if models:
        figs["margins"] = plotting.fig_margins(plotting._plt(), data,
                                               [(m.label, m.prefix) for m in models],
                                               cfg.margins.min_margin)
    if not (cfg.shorthand and len(cfg.bodies) == 1):
        figs["bodies"] = plotting.fig_bodies(
            plotting._plt(), data, [(b.name, b.drive, _prefix(cfg, i))
                                    for i, b in enumerate(cfg.bodies)])
    return figs


def _prefix(cfg: ScenarioConfig, i: int) -> str:
    from .chain import body_prefix

    return body_prefix(cfg, i)
