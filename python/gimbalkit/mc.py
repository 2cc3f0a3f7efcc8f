"""Monte Carlo campaigns of any scenario config (trees of bodies included) on Dask's distributed
scheduler.

A campaign file names a base scenario config, a number of runs, a seed and the dispersions (see
docs/montecarlo.md). Run ``i`` draws its values from ``SeedSequence(seed, spawn_key=(i, ...))``
alone, when it is submitted, so a campaign gives the same table bit for bit on any number of
workers and in any completion order, and a campaign of millions of runs starts at once.

At most a few tasks per worker are in flight, each a batch of consecutive runs sized to take
about ``kTaskTarget_s`` (so Dask's per-task cost stays a small share of short runs), and never
more than ``kSpan`` runs ahead of the first unrecorded one. Each finished task's runs are
appended to ``DIR/manifest.jsonl`` and fsynced (gimbalkit.mc_manifest), then written in index
order to a temporary Parquet file, a row group at a time (gimbalkit.mc_table), which becomes
``DIR/runs.parquet`` only once every run is in (gimbalkit.mc_folder). Memory does not grow with
the number of runs; ``resume`` runs only what the manifest lacks.

    table = run_campaign("scenarios/gimbalCampaign.toml", "out_mc")            # a LocalCluster
    table = run_campaign(campaign, "out_mc", client=distributed.Client(addr))  # any cluster
"""
from __future__ import annotations

import contextlib
import io
import math
import signal
import sys
import threading
import time
import uuid
import warnings
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator

import numpy as np

from .campaign import (TABLE_NOISE_KEY, Campaign, CampaignError, Dispersion, load_campaign,
                       run_values)
from .mc_folder import FIGURE, RESOLVED, RESULTS, STATES_DIR, SUMMARY, CampaignFolder
from .mc_manifest import (MANIFEST, ManifestScan, ManifestWriter, Row, check_manifest_path,
                          ordered_rows, scan_manifest)
from .mc_run import OUTPUT_COLUMNS, RunSpec, packed_outputs, run_chunk, run_one
from .mc_summary import SUMMARY_COLUMNS, summarize, summary_figures, summary_text, tally
from .mc_table import TableWriter, output_names

__all__ = ["CampaignError", "Campaign", "Dispersion", "RunSpec", "CampaignReport",
           "load_campaign", "run_campaign", "execute_campaign", "run_one", "run_values",
           "summarize", "summary_text", "summary_figures", "OUTPUT_COLUMNS", "SUMMARY_COLUMNS",
           "TABLE_NOISE_KEY", "MANIFEST", "RESULTS", "RESOLVED", "SUMMARY", "FIGURE"]

kTasksPerWorker = 3  # tasks in flight per worker: one running, the next ones queued
kTaskTarget_s = 1.0  # [s] a task's runs take about this long (once a run has been timed)
kMaxChunk = 1024  # runs per task at most
kMaxInFlight = 4096  # runs in flight at most (bounds the memory of out-of-order results)
kSpan = 4 * kMaxInFlight  # a run is submitted only this close to the first unrecorded one
kWorkersEvery_s = 5.0  # [s] how often the cluster's worker count is asked again
kPoll_s = 0.02  # [s] how often finished tasks are looked for
kNoWorkers_s = 300.0  # [s] a cluster without any worker for this long ends the campaign
kConnectTimeout_s = 30.0  # [s] default bound of each wait for a --scheduler (connect_timeout)
_KILLED = ("KilledWorker: the run's worker process died on every attempt (Dask retries a task "
           "whose worker dies; a crash in the run itself: a fatal signal, out of memory)")


@dataclass
class CampaignReport:
    """What a campaign wrote."""

    out: Path
    runs: int
    failed: int
    with_warnings: int
    summary: str  #: the text of summary.txt
    files: list[Path] = field(default_factory=list)
    #: CPU seconds the runs of this start (or resume) spent inside the runner, on the workers
    #: (bookkeeping for benchmarks: not in the table, it differs from one execution to the next)
    run_cpu_s: float = 0.0
    tasks: int = 0  #: Dask tasks this start (or resume) submitted (bookkeeping, likewise)


# ---- the progress bar ---------------------------------------------------------------------------

class _Bar:
    def __init__(self, total: int, done: int, enabled: bool) -> None:
        self.total, self.done, self.failed = total, done, 0
        self.enabled = enabled and sys.stderr.isatty()
        self.start = time.perf_counter()
        self.first = done
        self.shown = 0.0

    def update(self, ok: bool) -> None:
        self.done += 1
        self.failed += 0 if ok else 1
        now = time.perf_counter()
        if not self.enabled or (now - self.shown < 0.2 and self.done < self.total):
            return
        self.shown = now
        frac = self.done / self.total
        rate = (self.done - self.first) / max(1e-9, now - self.start)
        eta = (self.total - self.done) / rate if rate > 0 else float("nan")
        bar = "#" * int(frac * 40) + "-" * (40 - int(frac * 40))
        sys.stderr.write(f"\r[{bar}] {self.done}/{self.total} runs, {self.failed} failed, "
                         f"{rate:.2f} runs/s, eta {eta:5.0f} s")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")
            sys.stderr.flush()


# ---- one session: the plan, the records, the table --------------------------------------------

def _plan(runs: int, recorded: Iterator[Row]) -> Iterator[Row | int]:
    """Every index in order: the manifest's Row where it has one, else the index to run."""
    nxt = next(recorded, None)
    for i in range(runs):
        if nxt is not None and nxt.index == i:
            yield nxt
            nxt = next(recorded, None)
        else:
            yield i


def _finite(x: Any) -> bool:
    return isinstance(x, (int, float)) and math.isfinite(x)


def _as_floats(values: list) -> tuple[float, ...] | None:
    """The values as floats, None unless every one is a finite number."""
    try:
        a = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError):
        return None
    return tuple(a.tolist()) if a.ndim == 1 and np.isfinite(a).all() else None


class _Session:
    """What one start (or resume) of a campaign records: rows into the manifest as they finish,
    and into the table in index order."""

    def __init__(self, camp: Campaign, folder: CampaignFolder, scan: ManifestScan,
                 table_path: Path, progress: bool) -> None:
        self.camp, self.folder = camp, folder
        self.manifest = ManifestWriter(folder.manifest, camp, scan.sessions, kSpan)
        self.table = TableWriter(table_path, camp.columns)
        self.plan = _plan(camp.runs, ordered_rows(scan, camp))
        self.peeked: Row | int | None = next(self.plan, None)
        self.buffer: dict[int, Row] = {}
        self.bar = _Bar(camp.runs, scan.done, progress)
        self.names: tuple[str, ...] = ()
        self.run_cpu_s = 0.0  #: CPU seconds inside the runs of this session (their cpu_s)

    def _pop(self) -> Row | int | None:
        item, self.peeked = self.peeked, next(self.plan, None)
        return item

    @staticmethod
    def _index(item: Row | int) -> int:
        return item if isinstance(item, int) else item.index

    def take(self, n: int) -> list[int]:
        """Up to ``n`` indices to run, within kSpan of the first unrecorded one; recorded rows
        met on the way go to the table."""
        out: list[int] = []
        while (self.peeked is not None and len(out) < n
               and self._index(self.peeked) < self.table.next + kSpan):
            item = self._pop()
            if isinstance(item, int):
                out.append(item)
            else:
                self.buffer[item.index] = item
                self._flush()
        return out

    def remaining(self) -> int:
        return 0 if self.peeked is None else self.camp.runs - self._index(self.peeked)

    def write_recorded(self) -> None:
        """Every run is in the manifest: the table from it."""
        if self.take(self.camp.runs + 1) or self.peeked is not None:
            raise RuntimeError("internal error: a recorded campaign has runs to do")

    def _row(self, spec: RunSpec, result: dict) -> Row:
        names, raw = packed_outputs(result)
        status, error = result["status"], result["error"]
        values = _as_floats(raw) if status == "ok" else ()
        if values is None:
            status, error = "error", (f"FloatingPointError: the run's outputs are not all finite "
                                      f"numbers: {dict(zip(names, raw))}")
        if status != "ok":
            names, values = (), ()
        if names == self.names:
            names = self.names  # one tuple shared by the rows, in memory and in the manifest
        elif names:
            self.names = names
        self.run_cpu_s += result.get("cpu_s") or 0.0
        return Row(spec.index, status, error, tuple(result.get("warnings") or ()),
                   tuple(spec.values[c] for c in self.camp.columns), names, values)

    def record(self, specs: list[RunSpec], results: list[dict]) -> None:
        """Finished runs: their states files, the manifest (fsynced), then the table."""
        rows = [self._row(s, r) for s, r in zip(specs, results)]
        for s, r in zip(specs, results):
            if r.get("states") is not None and r["status"] == "ok":
                self._write_states(s.index, r["states"])
        self.manifest.append(rows)
        for r in rows:
            self.buffer[r.index] = r
            self.bar.update(r.status == "ok")
        self._flush()

    def _flush(self) -> None:
        while self.table.next in self.buffer:
            self.table.add(self.buffer.pop(self.table.next))

    def _write_states(self, index: int, states: dict) -> None:
        import pyarrow as pa
        import pyarrow.parquet as pq

        buf = io.BytesIO()
        pq.write_table(pa.table({k: np.asarray(v) for k, v in states.items()}), buf)
        self.folder.write_atomic(self.folder.path / STATES_DIR / f"{index}.parquet",
                                 buf.getvalue())

    def close(self) -> None:
        self.bar.close()
        self.manifest.close()


# ---- the tasks on the cluster ------------------------------------------------------------------

class _Chunker:
    """Runs per task: ``fixed``, or sized from the runs timed so far to take about
    kTaskTarget_s, within kMaxChunk and kMaxInFlight, and small enough near the end that every
    worker has some."""

    def __init__(self, fixed: int | None) -> None:
        self.fixed = fixed
        self.run_s: float | None = None

    def observe(self, results: list[dict]) -> None:
        times = [r["run_s"] for r in results if _finite(r.get("run_s"))]
        if times:
            mean = sum(times) / len(times)
            self.run_s = mean if self.run_s is None else 0.7 * self.run_s + 0.3 * mean

    def size(self, workers: int, remaining: int) -> int:
        if self.fixed:
            return self.fixed
        if self.run_s is None:
            return 1  # the first tasks time a run
        slots = kTasksPerWorker * workers
        want = int(kTaskTarget_s / max(self.run_s, 1e-6))
        return max(1, min(want, kMaxChunk, kMaxInFlight // slots, remaining // slots or 1))


class _DeferredSignals:
    """SIGINT and SIGTERM while the dispatch loop runs Dask's code in the main thread: recorded
    and raised again at the loop's own points. A handler's exception raised at any bytecode can
    land in a finalizer (printed and lost: the campaign went on) or in a half-built Future."""

    kSignals = (signal.SIGINT, signal.SIGTERM)

    def __init__(self) -> None:
        self.old: dict[int, Any] = {}
        self.got: int | None = None

    def __enter__(self) -> _DeferredSignals:
        if threading.current_thread() is threading.main_thread():
            for s in self.kSignals:
                if signal.getsignal(s) is not None:  # None: a handler Python cannot restore
                    self.old[s] = signal.signal(s, self._record)
        return self

    def _record(self, signum: int, _frame: Any) -> None:
        self.got = self.got or signum

    def _restore(self) -> None:
        for s, h in self.old.items():
            signal.signal(s, h)
        self.old = {}

    def deliver(self) -> None:
        """The recorded signal, if any, to the caller's handler now (raises what it raises)."""
        if self.got is not None:
            self._restore()
            signal.raise_signal(self.got)

    def __exit__(self, *exc: Any) -> None:
        if exc[0] is None:
            self.deliver()
        self._restore()


class _Dispatch:
    """Submits the session's runs in tasks, at most kTasksPerWorker per worker in flight, and
    records each finished task. A task that killed its worker (on every attempt Dask allows)
    has its runs run again one task at a time, so only the run that kills is recorded failed."""

    def __init__(self, session: _Session, client: Any, runner: Callable, chunk: int | None
                 ) -> None:
        from distributed import as_completed

        self.session, self.client, self.runner = session, client, runner
        self.base = session.camp.base  # a few kB, sent with each task: survives any worker
        # with_results: each task's results are fetched by Dask's event loop as it finishes,
        # while this thread records the previous ones
        self.pending = as_completed(loop=client.loop, with_results=True, raise_errors=False)
        self.groups: dict[str, list[RunSpec]] = {}
        self.alone: deque[RunSpec] = deque()
        self.alone_running = False
        self.chunker = _Chunker(chunk)
        self.token = f"{session.camp.fingerprint()}-{uuid.uuid4().hex[:8]}"
        self.count = 0
        self.cancelled = 0
        self._workers_at = -math.inf
        self._workers = 1
        self._none_since: float | None = None  # monotonic time the cluster was seen empty

    def workers(self) -> int:
        """Workers of the cluster (at least 1, for sizing), looked up every kWorkersEvery_s."""
        now = time.monotonic()
        if now - self._workers_at > kWorkersEvery_s:
            n = len(self.client.scheduler_info().get("workers", {}))
            self._none_since = None if n else (self._none_since or now)
            self._workers = max(1, n)
            self._workers_at = now
        return self._workers

    def _require_workers(self) -> None:
        """A cluster whose workers all died and none came back ends the campaign (resumable)
        instead of waiting forever."""
        self.workers()
        if self._none_since is not None and time.monotonic() - self._none_since > kNoWorkers_s:
            raise CampaignError(
                f"the cluster has had no worker for {kNoWorkers_s:g} s with "
                f"{len(self.groups)} task(s) pending (its workers died and none restarted): "
                "the finished runs are in the manifest; start workers and run again with "
                "--resume")

    def _spec(self, i: int) -> RunSpec:
        c = self.session.camp
        return RunSpec(i, c.values(i), c.keep, c.seed, c.table_noise_deg, c.inputs)

    def _submit(self, specs: list[RunSpec], alone: bool = False) -> None:
        key = f"gimbalkit-runs-{self.token}-{'alone-' if alone else ''}{self.count}"
        self.count += 1
        self.groups[key] = specs
        self.pending.add(self.client.submit(run_chunk, specs, self.base, self.runner, key=key,
                                            pure=False))

    def fill(self) -> None:
        if self.alone and not self.alone_running:
            self.alone_running = True
            self._submit([self.alone.popleft()], alone=True)
        while len(self.groups) < kTasksPerWorker * self.workers():
            n = self.chunker.size(self.workers(), self.session.remaining())
            idx = self.session.take(n)
            if not idx:
                return
            self._submit([self._spec(i) for i in idx])

    def _results(self, got: Any, specs: list[RunSpec]) -> list[dict] | None:
        """The task's results; None when its runs go again (alone) or were cancelled."""
        from distributed.client import CancelledError

        if isinstance(got, tuple) and len(got) == 3:  # a task that raised: (type, value, tb)
            got = got[1]
        if not isinstance(got, BaseException):
            return got
        if isinstance(got, CancelledError):  # not run: stays missing from the manifest
            self.cancelled += len(specs)
            return None
        if len(specs) > 1:  # e.g. KilledWorker: find the culprit among the task's runs
            self.alone.extend(specs)
            return None
        error = _KILLED if type(got).__name__ == "KilledWorker" else \
            f"{type(got).__name__}: {got}"
        return [{"status": "error", "error": error, "outputs": ((), []), "warnings": []}]

    def _completed(self, signals: _DeferredSignals) -> Iterator[tuple[Any, Any]]:
        """(future, its results or exception) as tasks finish. Polled, not waited for, so that
        a signal recorded meanwhile is delivered within kPoll_s (between tasks, never inside
        Dask's code)."""
        while not self.pending.is_empty():
            signals.deliver()
            batch = self.pending.next_batch(block=False)
            if not batch:
                self._require_workers()
                time.sleep(kPoll_s)
            for item in batch:
                signals.deliver()
                yield item

    def run(self) -> None:
        with _DeferredSignals() as signals:
            self._run(signals)

    def _run(self, signals: _DeferredSignals) -> None:
        self.fill()
        for fut, got in self._completed(signals):
            specs = self.groups.pop(fut.key)
            if "-alone-" in fut.key:
                self.alone_running = False
            results = self._results(got, specs)
            fut.release()
            if results is not None:
                self.chunker.observe(results)
                self.session.record(specs, results)
            self.fill()

    def cancel(self) -> None:
        futures = list(self.pending.futures)
        if futures:
            with contextlib.suppress(Exception):
                self.client.cancel(futures)


# ---- the campaign ------------------------------------------------------------------------------

def _python_warning(message: str) -> None:
    warnings.warn(message, UserWarning, stacklevel=3)


@contextlib.contextmanager
def _cluster(client: Any, workers: int | None, address: str | None, timeout: float,
             warn: Callable[[str], None]):
    """The client to submit to: the caller's, one of the scheduler at ``address``, or one of a
    local cluster started for the campaign (closed afterwards)."""
    from . import mc_dask

    if client is not None:
        yield client
        return
    owned: list[Any] = []
    try:
        if address is not None:
            owned.append(mc_dask.connect(address, timeout))
        else:
            cluster, c = mc_dask.start_local(mc_dask.local_workers(workers, warn))
            owned += [c, cluster]
        yield owned[0]
    finally:
        mc_dask.close_quietly(owned, local=address is None)


def _check_arguments(client: Any, workers: Any, scheduler: Any, chunk: Any,
                     connect_timeout: Any) -> tuple[str | None, float]:
    from . import mc_dask

    address = mc_dask.parse_scheduler(scheduler) if scheduler is not None else None
    timeout = mc_dask.check_connect_timeout(connect_timeout)
    if workers is not None and (address is not None or client is not None):
        raise CampaignError(f"--workers {workers} sizes the local cluster, and the campaign "
                            "runs on " + ("--scheduler " + address if address else "the given "
                                          "client") + "'s workers: expected one of the two")
    if chunk is not None and (isinstance(chunk, bool) or not isinstance(chunk, int)
                              or chunk < 1):
        raise CampaignError(f"chunk = {chunk!r}: expected a whole number of runs per task >= 1")
    return address, timeout


def _existing(folder: CampaignFolder, camp: Campaign, resume: bool) -> ManifestScan:
    """The manifest's runs (checked line by line) when resuming; none otherwise."""
    path = folder.manifest
    check_manifest_path(path)
    if path.exists() and path.stat().st_size > 0 and not resume:
        raise CampaignError(f"{path}: a campaign was already run in {folder.shown}: pass "
                            "--resume (resume=True) to finish it, or choose a new --out")
    return scan_manifest(path, camp)


def _rebuild(camp: Campaign, folder: CampaignFolder) -> Path:
    """The table again from the manifest, its output columns those of every run (a run had
    outputs the first row group lacked)."""
    scan = scan_manifest(folder.manifest, camp)
    names = output_names(ordered_rows(scan, camp))
    path = folder.tmp(RESULTS)
    w = TableWriter(path, camp.columns, names=names)
    for r in ordered_rows(scan, camp):
        w.add(r)
    w.close()
    return path


def _finish(camp: Campaign, folder: CampaignFolder, table: Path, figures: bool,
            run_cpu_s: float, tasks: int) -> CampaignReport:
    """Summary, figure and resolved campaign beside the table, then all renamed into place,
    runs.parquet last."""
    t = tally(table)
    text = summary_text(table, t, camp.base.margins.min_margin)
    files = {RESULTS: table, SUMMARY: folder.tmp(SUMMARY), RESOLVED: folder.tmp(RESOLVED)}
    files[SUMMARY].write_text(text + "\n", encoding="utf-8")
    files[RESOLVED].write_text(camp.resolved_toml(), encoding="utf-8")
    if figures:
        files[FIGURE] = folder.tmp(FIGURE)
        summary_figures(table)["mc_summary"].savefig(files[FIGURE], dpi=110, format="png")
    written = folder.commit(files)
    return CampaignReport(folder.path, t.runs, t.failed, t.with_warnings, text,
                          [folder.manifest] + written, run_cpu_s, tasks)


def _record_all(camp: Campaign, folder: CampaignFolder, scan: ManifestScan, progress: bool,
                connect: Callable[[], Any], runner: Callable, chunk: int | None
                ) -> tuple[Path, float, int]:
    """Run what the manifest lacks (connecting only then) and write the table; its path, the
    CPU seconds spent inside the runs and the tasks submitted."""
    table = folder.tmp(RESULTS)
    session = _Session(camp, folder, scan, table, progress)
    dispatch = None
    try:
        if scan.done < camp.runs:
            with connect() as client:
                dispatch = _Dispatch(session, client, runner, chunk)
                try:
                    dispatch.run()
                finally:
                    dispatch.cancel()
        else:
            session.write_recorded()
    except BaseException:
        session.table.abort()
        raise
    finally:
        session.close()
    if dispatch is not None and (dispatch.cancelled or session.table.next < camp.runs):
        session.table.abort()
        raise CampaignError(f"{camp.runs - session.table.next} runs were cancelled by the "
                            f"scheduler; every finished run is in {folder.manifest}: --resume "
                            "runs the rest")
    tasks = dispatch.count if dispatch is not None else 0
    return (table if session.table.close() else _rebuild(camp, folder)), session.run_cpu_s, tasks


def execute_campaign(campaign: Campaign | str | Path, out_dir: str | Path, client: Any = None,
                     *, workers: int | None = None, scheduler: str | None = None,
                     resume: bool = False, progress: bool = False,
                     runner: Callable | None = None, chunk: int | None = None,
                     connect_timeout: float = kConnectTimeout_s,
                     warn: Callable[[str], None] | None = None,
                     figures: bool = True) -> CampaignReport:
    """Run a campaign into ``out_dir``; what it wrote (the table stays on disk).

    client: a distributed.Client to submit to; else ``scheduler`` (tcp://HOST:PORT) is
    connected to, each wait bounded by ``connect_timeout`` seconds; else a LocalCluster of
    ``workers`` processes (default and at most: the cores), one thread each, is started and
    closed afterwards. resume: run only what ``DIR/manifest.jsonl`` lacks. runner: the function
    run on a worker (default :func:`run_one`; tests wrap it). chunk: runs per Dask task (default:
    sized to about kTaskTarget_s a task). warn: where warnings go (default: warnings.warn).
    An interrupt (KeyboardInterrupt) cancels what is running and propagates; every finished run
    stays in the manifest and runs.parquet is not written.
    """
    camp = campaign if isinstance(campaign, Campaign) else load_campaign(campaign)
    address, timeout = _check_arguments(client, workers, scheduler, chunk, connect_timeout)
    folder = CampaignFolder(out_dir)
    try:
        scan = _existing(folder, camp, resume)
        folder.clear_results()
        table, run_cpu_s, tasks = _record_all(camp, folder, scan, progress,
                                              lambda: _cluster(client, workers, address,
                                                               timeout, warn or _python_warning),
                                              runner or run_one, chunk)
        return _finish(camp, folder, table, figures, run_cpu_s, tasks)
    except BaseException:
        folder.abort()
        raise
    finally:
        folder.close()


def run_campaign(campaign: Campaign | str | Path, out_dir: str | Path, client: Any = None,
                 **options: Any):
    """Run a campaign (options as :func:`execute_campaign`) and return its results table, the
    content of runs.parquet (a pyarrow.Table, one row per run in index order). For campaigns
    too large to hold in memory, use execute_campaign and read runs.parquet by row groups."""
    import pyarrow.parquet as pq

    report = execute_campaign(campaign, out_dir, client, **options)
    return pq.read_table(report.out / RESULTS)
