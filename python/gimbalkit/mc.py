"""Monte Carlo campaigns of the gimbal thruster pointing scenario on Dask's distributed scheduler.

A campaign file names a base scenario config, a number of runs, a seed and the dispersions (see
docs/montecarlo.md). Run ``i`` draws its values from ``SeedSequence(seed, spawn_key=(i, ...))``
alone, so a campaign gives the same table bit for bit on any number of workers and in any
completion order. Each finished run is appended to ``DIR/manifest.jsonl`` and fsynced before the
next result is taken; ``resume`` runs only what the manifest lacks. ``DIR/runs.parquet`` is
written (to a temporary file, then renamed) only once every run is in the manifest.

    table = run_campaign("scenarios/gimbalCampaign.toml", "out_mc")            # a LocalCluster
    table = run_campaign(campaign, "out_mc", client=distributed.Client(addr))  # any cluster
"""
from __future__ import annotations

import json
import os
import sys
import time
import uuid
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .campaign import (TABLE_NOISE_KEY, Campaign, CampaignError, Dispersion, load_campaign,
                       run_values)
from .mc_run import OUTPUT_COLUMNS, RunSpec, run_chunk, run_one
from .mc_summary import SUMMARY_COLUMNS, summarize, summary_figures, summary_text

__all__ = ["CampaignError", "Campaign", "Dispersion", "RunSpec", "load_campaign", "run_campaign",
           "run_one", "run_values", "results_table", "summarize", "summary_text",
           "summary_figures", "OUTPUT_COLUMNS", "SUMMARY_COLUMNS", "TABLE_NOISE_KEY", "MANIFEST",
           "RESULTS", "RESOLVED"]

kMaxChunk = 16  # runs per Dask task at most
kChunksPerWorker = 4  # tasks per worker at least (load balance, progress)
MANIFEST = "manifest.jsonl"
RESULTS = "runs.parquet"
RESOLVED = "campaign.resolved.toml"


# ---- the manifest ------------------------------------------------------------------------------

def _read_manifest(path: Path, fingerprint: str) -> dict[int, dict]:
    """Finished runs by index. A torn last line (no newline, or not JSON) is cut off so that run
    is redone; damage anywhere else is an error."""
    raw = path.read_bytes()
    if not raw:
        return {}
    keep_upto = len(raw) if raw.endswith(b"\n") else raw.rfind(b"\n") + 1
    lines = raw[:keep_upto].split(b"\n")[:-1]
    records: dict[int, dict] = {}
    for n, line in enumerate(lines, start=1):
        try:
            r = json.loads(line)
        except ValueError:
            if n == len(lines):  # torn final line that happens to end in a newline
                keep_upto -= len(line) + 1
                break
            raise CampaignError(f"{path}:{n}: not a manifest record: the manifest is damaged "
                                "before its last line; start a new campaign directory") from None
        if n == 1:
            if r.get("campaign") != fingerprint:
                raise CampaignError(
                    f"{path}:1: written by a different campaign (fingerprint "
                    f"{r.get('campaign')!r}, this one is {fingerprint!r}): resume only the "
                    "campaign that wrote it, or choose a new --out")
            continue
        records.setdefault(int(r["index"]), r)
    if keep_upto != len(raw):
        with open(path, "r+b") as f:
            f.truncate(keep_upto)
            f.flush()
            os.fsync(f.fileno())
    return records


class _Manifest:
    def __init__(self, path: Path, fingerprint: str, runs: int, fresh: bool) -> None:
        self.f = open(path, "ab")
        if fresh:
            self.append({"campaign": fingerprint, "runs": runs})

    def append(self, record: dict) -> None:
        self.append_many([record])

    def append_many(self, records: list[dict]) -> None:
        """Append whole lines, then fsync: a crash leaves at most a torn last line."""
        self.f.write("".join(json.dumps(r, allow_nan=False) + "\n" for r in records).encode())
        self.f.flush()
        os.fsync(self.f.fileno())

    def close(self) -> None:
        self.f.close()


def _record(index: int, values: dict, result: dict) -> dict:
    return {"index": index, "status": result["status"], "error": result["error"],
            "values": values, "outputs": result["outputs"]}


# ---- the campaign ------------------------------------------------------------------------------

class _Bar:
    def __init__(self, total: int, done: int, enabled: bool) -> None:
        self.total, self.done, self.failed = total, done, 0
        self.enabled = enabled and sys.stderr.isatty()
        self.start = time.perf_counter()
        self.first = done

    def update(self, ok: bool) -> None:
        self.done += 1
        self.failed += 0 if ok else 1
        if not self.enabled:
            return
        frac = self.done / self.total
        rate = (self.done - self.first) / max(1e-9, time.perf_counter() - self.start)
        eta = (self.total - self.done) / rate if rate > 0 else float("nan")
        bar = "#" * int(frac * 40) + "-" * (40 - int(frac * 40))
        sys.stderr.write(f"\r[{bar}] {self.done}/{self.total} runs, {self.failed} failed, "
                         f"{rate:.2f} runs/s, eta {eta:5.0f} s")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")
            sys.stderr.flush()


def _atomic_write(path: Path, write: Callable[[Path], None]) -> None:
    tmp = path.with_name(path.name + f".tmp{os.getpid()}")
    try:
        write(tmp)
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def _write_states(path: Path, states: dict) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    _atomic_write(path, lambda t: pq.write_table(pa.table({k: np.asarray(v) for k, v in
                                                           states.items()}), t))


def run_campaign(campaign: Campaign | str | Path, out_dir: str | Path, client: Any = None, *,
                 workers: int | None = None, scheduler: str | None = None, resume: bool = False,
                 progress: bool = False, runner: Callable | None = None,
                 chunk: int | None = None):
    """Run a campaign and return its results table (pyarrow.Table, one row per run by index).

    client: a distributed.Client to submit to; else ``scheduler`` (an address) is connected to,
    else a LocalCluster of ``workers`` processes (default: the cores), one thread each, is
    started and closed afterwards. resume: run only what ``DIR/manifest.jsonl`` lacks.
    runner: the function run on a worker (default :func:`run_one`; tests wrap it).
    chunk: runs per Dask task (default: up to 16, at least 4 tasks per worker), so the
    scheduler's per-task cost is shared by short runs; results are recorded per task.
    A KeyboardInterrupt cancels what is running and propagates; every finished run stays in
    the manifest and runs.parquet is not written.
    """
    from distributed import Client, LocalCluster, as_completed
    from distributed.client import CancelledError

    camp = campaign if isinstance(campaign, Campaign) else load_campaign(campaign)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    manifest_path = out / MANIFEST
    fp = camp.fingerprint()
    if manifest_path.exists() and not resume:
        raise CampaignError(f"{manifest_path}: a campaign was already run in {out}: pass "
                            "--resume (resume=True) to finish it, or choose a new --out")
    done = _read_manifest(manifest_path, fp) if manifest_path.exists() else {}
    results = out / RESULTS
    if results.exists():  # about to change: never leave one that looks complete
        results.unlink()
    _atomic_write(out / RESOLVED, lambda t: t.write_text(camp.resolved_toml(), encoding="utf-8"))
    if camp.keep == "states":
        (out / "runs").mkdir(exist_ok=True)
    todo = [i for i in range(camp.runs) if i not in done]
    manifest = _Manifest(manifest_path, fp, camp.runs, fresh=not manifest_path.exists()
                         or manifest_path.stat().st_size == 0)
    bar = _Bar(camp.runs, camp.runs - len(todo), progress)
    own: list = []
    futures: list = []
    try:
        if todo:
            if client is None:
                if scheduler:
                    client = Client(scheduler)
                else:
                    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1,
                                           threads_per_worker=1, processes=True,
                                           dashboard_address=":0")
                    own.append(cluster)
                    client = Client(cluster)
                own.insert(0, client)
            base = camp.base  # a few kB, sent with each task: survives any worker's death
            fn = runner or run_one
            specs = {i: RunSpec(i, camp.values(i), camp.keep, camp.seed, camp.table_noise_deg)
                     for i in todo}
            token = uuid.uuid4().hex[:8]  # keys unique to this submission (not reused on resume)
            if chunk is None:
                n_workers = max(1, len(client.scheduler_info().get("workers", {})))
                chunk = max(1, min(kMaxChunk, len(todo) // (kChunksPerWorker * n_workers)))
            groups = {f"gimbalkit-runs-{fp}-{token}-{k}": todo[k:k + chunk]
                      for k in range(0, len(todo), chunk)}
            futures = [client.submit(run_chunk, [specs[i] for i in idx], base, fn, key=key,
                                     pure=False) for key, idx in groups.items()]
            cancelled = 0
            pending = as_completed(futures)
            alone: list[int] = []  # runs of a task that killed its worker: again, one at a time

            def submit_alone() -> None:
                i = alone.pop(0)
                key = f"gimbalkit-runs-{fp}-{token}-alone-{i}"
                groups[key] = [i]
                f = client.submit(run_chunk, [specs[i]], base, fn, key=key, pure=False)
                futures.append(f)
                pending.add(f)

            for fut in pending:
                idx = groups.pop(fut.key)
                if "-alone-" in fut.key and alone:
                    submit_alone()
                try:
                    got = fut.result()
                except CancelledError:  # not run: stays missing from the manifest
                    cancelled += len(idx)
                    continue
                except Exception as exc:  # noqa: BLE001 - e.g. KilledWorker: recorded
                    fut.release()
                    if len(idx) > 1:  # find the culprit among the task's runs
                        start = not alone
                        alone.extend(idx)
                        if start:
                            submit_alone()
                        continue
                    got = [{"status": "error", "error": f"{type(exc).__name__}: {exc}",
                            "outputs": {}}]
                fut.release()
                for i, result in zip(idx, got):
                    if result.get("states") is not None:
                        _write_states(out / "runs" / f"{i}.parquet", result["states"])
                manifest.append_many([_record(i, specs[i].values, r)
                                      for i, r in zip(idx, got)])
                for result in got:
                    bar.update(result["status"] == "ok")
            if cancelled:
                raise CampaignError(f"{cancelled} runs were cancelled by the scheduler; every "
                                    f"finished run is in {manifest_path}: --resume runs the rest")
    except KeyboardInterrupt:
        for fut in futures:
            fut.cancel()
        raise
    finally:
        bar.close()
        manifest.close()
        for c in own:
            c.close()
    records = _read_manifest(manifest_path, fp)
    table = results_table(camp, records)
    import pyarrow.parquet as pq

    _atomic_write(results, lambda t: pq.write_table(table, t))
    return table


def results_table(camp: Campaign, records: dict[int, dict]):
    """The runs table from manifest records: one row per index, in index order."""
    import pyarrow as pa
    from .scenario import CSV_COLUMNS, EXTRA_COLUMNS

    missing = [i for i in range(camp.runs) if i not in records]
    if missing:
        raise CampaignError(f"runs {missing[:10]} are not in the manifest")
    rows = [records[i] for i in range(camp.runs)]
    cols: dict[str, Any] = {
        "index": pa.array([r["index"] for r in rows], pa.int64()),
        "status": pa.array([r["status"] for r in rows], pa.string()),
        "error": pa.array([r["error"] for r in rows], pa.string()),
    }
    for name in camp.columns:
        cols[name] = pa.array([r["values"][name] for r in rows], pa.float64())
    for name in tuple(CSV_COLUMNS) + tuple(EXTRA_COLUMNS) + OUTPUT_COLUMNS:
        cols[name] = pa.array([r["outputs"].get(name) for r in rows], pa.float64())
    return pa.table(cols)
