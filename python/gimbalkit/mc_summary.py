"""The summary of a Monte Carlo results table: statistics of the key outputs, histograms and
running means with their confidence bands."""
from __future__ import annotations

import numpy as np

__all__ = ["SUMMARY_COLUMNS", "summarize", "summary_text", "summary_figures"]

#: The outputs the summary reports.
SUMMARY_COLUMNS = ("pointing_error_deg", "max_H_drift_kg_m2_s", "max_P_drift_kg_m_s", "tip_deg",
                   "tilt_deg", "sigma_BN_1", "sigma_BN_2", "sigma_BN_3")


def summarize(table) -> dict[str, dict[str, float]]:
    """Mean, std and percentiles (5, 50, 95) of the key outputs over the successful runs."""
    ok = np.asarray(table.column("status").to_pylist()) == "ok"
    out: dict[str, dict[str, float]] = {}
    for name in SUMMARY_COLUMNS:
        x = np.asarray(table.column(name).to_pylist(), dtype=object)[ok].astype(float)
        if x.size == 0:
            continue
        p5, p50, p95 = np.percentile(x, [5, 50, 95])
        out[name] = {"n": int(x.size), "mean": float(x.mean()),
                     "std": float(x.std(ddof=1)) if x.size > 1 else 0.0, "p5": float(p5),
                     "p50": float(p50), "p95": float(p95), "min": float(x.min()),
                     "max": float(x.max())}
    return out


def summary_text(table) -> str:
    n = table.num_rows
    failed = sum(1 for s in table.column("status").to_pylist() if s != "ok")
    lines = [f"{n} runs, {n - failed} ok, {failed} failed",
             f"{'output':<22}{'mean':>12}{'std':>12}{'p5':>12}{'p50':>12}{'p95':>12}"]
    for name, s in summarize(table).items():
        lines.append(f"{name:<22}" + "".join(f"{s[k]:>12.4g}" for k in
                                             ("mean", "std", "p5", "p50", "p95")))
    return "\n".join(lines)


def summary_figures(table) -> dict:
    """Histograms of the key outputs and the running mean of each with its 95 % band."""
    import matplotlib.pyplot as plt

    ok = np.asarray(table.column("status").to_pylist()) == "ok"
    names = [n for n in SUMMARY_COLUMNS[:4]]
    figs = {}
    fig, axes = plt.subplots(2, len(names), figsize=(4 * len(names), 6.5), squeeze=False)
    for k, name in enumerate(names):
        x = np.asarray(table.column(name).to_pylist(), dtype=object)[ok].astype(float)
        if x.size == 0:
            continue
        axes[0][k].hist(x, bins=max(5, min(50, int(np.sqrt(x.size)) + 1)))
        axes[0][k].set_title(name)
        n = np.arange(1, x.size + 1)
        mean = np.cumsum(x) / n
        c = x - x.mean()  # centred for a stable running variance
        ss = np.cumsum(c * c) - n * (np.cumsum(c) / n) ** 2
        var = np.where(n > 1, ss / np.maximum(n - 1, 1), 0.0)
        half = 1.96 * np.sqrt(np.maximum(var, 0.0) / n)
        axes[1][k].plot(n, mean)
        axes[1][k].fill_between(n, mean - half, mean + half, alpha=0.3)
        axes[1][k].set_xlabel("runs (index order)")
        axes[1][k].set_ylabel(f"running mean of {name}")
    fig.tight_layout()
    figs["mc_summary"] = fig
    return figs
