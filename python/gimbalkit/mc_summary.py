"""The summary of a Monte Carlo results table: the runs that failed (distinct errors, their
counts, the first run of each), the runs' warnings, statistics of the key outputs, histograms and
running means with their confidence bands.

Every function takes the table (a pyarrow.Table) or the path of a runs.parquet. From a file, the
errors and warnings are counted a row group at a time and each output is read as one column
(8 bytes a run), so a campaign of millions of runs is summarised in bounded memory.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

import numpy as np

__all__ = ["SUMMARY_COLUMNS", "Tally", "tally", "summarize", "summary_text", "summary_figures"]

#: The outputs the summary reports (those the table has), then every peak torque (max_abs.*)
#: and every motor's minimum torque margin (min.*).
SUMMARY_COLUMNS = ("pointing_error_deg", "max_H_drift_kg_m2_s", "max_P_drift_kg_m_s", "tip_deg",
                   "tilt_deg", "sigma_BN_1", "sigma_BN_2", "sigma_BN_3")
kMaxDistinct = 1000  # distinct errors (or warnings) counted apart; the rest as "other"
kFigurePoints = 2000  # points of a running-mean curve at most
# A number in a message (a dispersed value, a time): messages that differ only in numbers are
# one kind of error. Integers standing alone (file:line) are kept.
_NUMBER_RE = re.compile(r"(?<![\w.])[-+]?(?:\d+\.\d*|\.\d+|\d+(?=[eE][-+]?\d))(?:[eE][-+]?\d+)?")


@dataclass
class _Kind:
    count: int
    first: int  #: the first run (index) with it
    message: str  #: that run's message


@dataclass
class Tally:
    """Runs, failures and warnings of a table."""

    runs: int = 0
    failed: int = 0
    with_warnings: int = 0
    errors: dict[str, _Kind] = field(default_factory=dict)
    warnings: dict[str, _Kind] = field(default_factory=dict)

    def add(self, kinds: dict[str, _Kind], index: int, message: str) -> None:
        key = _NUMBER_RE.sub("#", message)
        if key not in kinds and len(kinds) >= kMaxDistinct:
            key = "(other messages)"
        k = kinds.get(key)
        if k is None:
            kinds[key] = _Kind(1, index, message)
        else:
            k.count += 1


def _parquet(source: Any):
    import pyarrow.parquet as pq

    return pq.ParquetFile(source) if isinstance(source, (str, Path)) else None


def _batches(source: Any, columns: list[str]) -> Iterator[dict[str, list]]:
    pf = _parquet(source)
    if pf is None:
        yield {c: source.column(c).to_pylist() for c in columns}
        return
    for batch in pf.iter_batches(columns=columns, batch_size=65536):
        yield {c: batch.column(c).to_pylist() for c in columns}


def _column_names(source: Any) -> list[str]:
    pf = _parquet(source)
    return list(pf.schema_arrow.names if pf is not None else source.column_names)


def _column(source: Any, name: str) -> np.ndarray:
    """One column as float64, null as NaN."""
    pf = _parquet(source)
    import pyarrow.compute as pc

    col = pf.read(columns=[name]).column(0) if pf is not None else source.column(name)
    return np.asarray(pc.fill_null(col.cast("float64"), float("nan")).to_numpy(), dtype=float)


def tally(source: Any) -> Tally:
    """Counts of the runs, the failed runs, the distinct errors and warnings."""
    t = Tally()
    has_warnings = "warnings" in _column_names(source)
    cols = ["index", "status", "error"] + (["warnings"] if has_warnings else [])
    for b in _batches(source, cols):
        ws = b["warnings"] if has_warnings else [None] * len(b["index"])
        for i, status, error, w in zip(b["index"], b["status"], b["error"], ws):
            t.runs += 1
            if status != "ok":
                t.failed += 1
                t.add(t.errors, i, error or "(no message)")
            if w:
                t.with_warnings += 1
                for message in w:
                    t.add(t.warnings, i, message)
    return t


def _ok_mask(source: Any) -> np.ndarray:
    pf = _parquet(source)
    import pyarrow.compute as pc

    col = pf.read(columns=["status"]).column(0) if pf is not None else source.column("status")
    return np.asarray(pc.fill_null(pc.equal(col, "ok"), False).to_numpy(), dtype=bool)


def _summary_names(source: Any) -> list[str]:
    names = _column_names(source)
    return [c for c in SUMMARY_COLUMNS if c in names] + [c for c in names
                                                         if c.startswith(("max_abs.", "min."))]


def summarize(source: Any) -> dict[str, dict[str, float]]:
    """Mean, std and percentiles (5, 50, 95) of the key outputs over the successful runs."""
    ok = _ok_mask(source)
    out: dict[str, dict[str, float]] = {}
    for name in _summary_names(source):
        x = _column(source, name)[ok]
        x = x[np.isfinite(x)]
        if x.size == 0:
            continue
        p5, p50, p95 = np.percentile(x, [5, 50, 95])
        out[name] = {"n": int(x.size), "mean": float(x.mean()),
                     "std": float(x.std(ddof=1)) if x.size > 1 else 0.0, "p5": float(p5),
                     "p50": float(p50), "p95": float(p95), "min": float(x.min()),
                     "max": float(x.max())}
    return out


def _kinds_text(title: str, kinds: dict[str, _Kind]) -> list[str]:
    if not kinds:
        return []
    lines = [f"{title} ({len(kinds)} distinct; messages that differ only in numbers are counted "
             "together):", f"{'runs':>8} {'first run':>10}  message"]
    for k in sorted(kinds.values(), key=lambda k: (-k.count, k.first)):
        lines.append(f"{k.count:>8} {k.first:>10}  {k.message}")
    return lines


def _margin_lines(source: Any, min_margin: float | None) -> list[str]:
    """Per modelled motor: in how many runs its minimum torque margin fell below the run's
    [margins] min_margin (the dispersed column when there is one), and the lowest run."""
    names = _column_names(source)
    margins = [c for c in names if c.startswith("min.") and c.endswith("_torque_margin")]
    if not margins or (min_margin is None and "margins.min_margin" not in names):
        return []
    ok = _ok_mask(source)
    limit = (_column(source, "margins.min_margin") if "margins.min_margin" in names
             else np.full(ok.size, float(min_margin)))
    index = _column(source, "index")
    lines = ["torque margins (each run's minimum, against its [margins] min_margin):"]
    for name in margins:
        x = _column(source, name)
        valid = ok & np.isfinite(x)
        if not valid.any():
            continue
        k = int(np.flatnonzero(valid)[np.argmin(x[valid])])
        lines.append(f"  {name[len('min.'):]}: below in {int(np.sum(valid & (x < limit)))} of "
                     f"{int(valid.sum())} runs; lowest {x[k]:.4g} (run {int(index[k])})")
    return lines


def summary_text(source: Any, t: Tally | None = None, min_margin: float | None = None) -> str:
    """The summary; ``min_margin``: the base config's [margins] min_margin (the margins'
    lines)."""
    t = t or tally(source)
    lines = [f"{t.runs} runs, {t.runs - t.failed} ok, {t.failed} failed, {t.with_warnings} with "
             "warnings"]
    lines += _kinds_text("errors", t.errors)
    lines += _kinds_text("warnings", t.warnings)
    stats = summarize(source)
    width = max([22] + [len(n) + 2 for n in stats])
    lines.append(f"{'output':<{width}}{'mean':>12}{'std':>12}{'p5':>12}{'p50':>12}{'p95':>12}")
    for name, s in stats.items():
        lines.append(f"{name:<{width}}" + "".join(f"{s[k]:>12.4g}" for k in
                                                  ("mean", "std", "p5", "p50", "p95")))
    lines += _margin_lines(source, min_margin)
    return "\n".join(lines)


def _running_band(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(n, running mean, half width of its 95 % band), at most kFigurePoints of them."""
    n = np.arange(1, x.size + 1)
    mean = np.cumsum(x) / n
    c = x - x.mean()  # centred for a stable running variance
    ss = np.cumsum(c * c) - n * (np.cumsum(c) / n) ** 2
    var = np.where(n > 1, ss / np.maximum(n - 1, 1), 0.0)
    half = 1.96 * np.sqrt(np.maximum(var, 0.0) / n)
    keep = np.unique(np.linspace(0, x.size - 1, min(x.size, kFigurePoints)).astype(int))
    return n[keep], mean[keep], half[keep]


#: Unit suffixes of the summary's columns, in axis-label form.
_UNITS = (("_kg_m2_s", "kg m$^2$/s"), ("_kg_m_s", "kg m/s"), ("_deg", "deg"), ("_Nm", "N m"))


def _unit(name: str) -> str:
    """The unit of a summary column, from its name's suffix ('tip_deg' -> 'deg'; an MRP: -)."""
    return next((u for suffix, u in _UNITS if name.endswith(suffix)), "-")


def summary_figures(source: Any) -> dict:
    """Histograms of the key outputs and the running mean of each with its 95 % band (a
    matplotlib Figure, no pyplot state: any backend, any thread)."""
    from matplotlib.figure import Figure

    ok = _ok_mask(source)
    names = _summary_names(source)[:4] or ["index"]
    fig = Figure(figsize=(4 * len(names), 6.5))
    axes = fig.subplots(2, len(names), squeeze=False)
    for k, name in enumerate(names):
        x = _column(source, name)[ok]
        x = x[np.isfinite(x)]
        if x.size == 0:
            continue
        axes[0][k].hist(x, bins=max(5, min(50, int(np.sqrt(x.size)) + 1)))
        # Short labels: the name is the title, and a long label would meet the 1e-15 offset.
        axes[0][k].set(title=name, xlabel=f"value [{_unit(name)}]", ylabel="runs")
        n, mean, half = _running_band(x)
        axes[1][k].plot(n, mean, label="running mean")
        axes[1][k].fill_between(n, mean - half, mean + half, alpha=0.3, label="95 % band")
        axes[1][k].set(xlabel="runs (index order)", ylabel=f"running mean [{_unit(name)}]")
        axes[1][k].legend(loc="best", fontsize="small")
    fig.tight_layout()
    return {"mc_summary": fig}
