"""Shared pieces of the Monte Carlo tests (test_mc*.py): small bases and campaigns, runners that
stand in for the scenario on the workers, and the manifest's records."""
import json
import sys
import time
from pathlib import Path

import cloudpickle
import pytest

from gimbalkit import mc

# The runners below are sent to the workers by value (this module is not importable there).
cloudpickle.register_pickle_by_value(sys.modules[__name__])

ROOT = Path(__file__).resolve().parents[2]


def local_client(workers: int):
    """A loopback cluster of `workers` one-thread processes and its client, closed after use
    (the body of a test module's `client` fixture: `yield from local_client(2)`)."""
    from distributed import Client, LocalCluster
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0")
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def client_fixture(workers: int):
    """A module-scoped fixture on local_client(workers), for a test module's `client`."""
    @pytest.fixture(scope="module")
    def client():
        yield from local_client(workers)

    return client

TREE = ROOT / "scenarios" / "twoArraysAndGimbaledBoom.toml"
#: A run of a few ms: two steps of motor 1, one of motor 2, 3.5 s.
BASE = "[command]\nsteps = [2, 1]\n[simulation]\nstop_time_s = 3.5\n"
#: The shortest runs: 0.2 s of the paper's chain, one step of 0.2 s (the motion ends with the run:
#: a stop before it would warn).
TINY = ("[command]\nsteps = [1, 0]\n[motors]\nstep_time_s = 0.2\n"
        "[simulation]\nstop_time_s = 0.2\n")
HEAD = """[campaign]
base = "{base}"
runs = {runs}
seed = {seed}
keep = "final"
"""
MASS = """
[[disperse]]
key = "hub.mass_kg"
dist = "normal"
std = 20.0
"""


def write_campaign(tmp_path: Path, text: str, base: str | None = BASE, name: str = "c.toml"
                   ) -> Path:
    """The campaign file (and base.toml beside it, unless base is None)."""
    if base is not None:
        (tmp_path / "base.toml").write_text(base)
    p = tmp_path / name
    p.write_text(text)
    return p


def simple_campaign(tmp_path: Path, runs: int, base: str | None = BASE, seed: int = 7,
                    extra: str = MASS) -> mc.Campaign:
    return mc.load_campaign(write_campaign(
        tmp_path, HEAD.format(base="base.toml", runs=runs, seed=seed) + extra, base))


def records(out: Path) -> list[dict]:
    """The manifest's run records, in the order they were written."""
    lines = (out / "manifest.jsonl").read_text().splitlines()
    return [r for r in map(json.loads, lines) if "index" in r]


def instant_runner(spec, base):
    """No scenario: an output from the run's values, at once."""
    return {"index": spec.index, "status": "ok", "error": "", "warnings": [],
            "outputs": {"x": float(sum(spec.values.values())), "i": float(spec.index)},
            "run_s": 1e-4}


def sleepy_runner(spec, base, seconds=0.002):
    """A short run: ``seconds`` of waiting, timed."""
    t0 = time.perf_counter()
    time.sleep(seconds)
    out = instant_runner(spec, base)
    out["run_s"] = time.perf_counter() - t0
    return out


def growing_runner(spec, base):
    """Runs from index 5 on have one output more (and run 1 fails): the columns are every
    output of every run, in the order they first appear."""
    out = instant_runner(spec, base)
    if spec.index == 1:
        return {"index": 1, "status": "error", "error": "ValueError: no", "outputs": {},
                "warnings": ["w"]}
    if spec.index >= 5:
        out["outputs"]["late"] = 2.0 * spec.index
    return out
