"""Campaigns that scale without surprises (issue 27): values drawn as runs are submitted, a
bounded window of tasks, short runs batched, runs.parquet written as runs finish, each run's
warnings recorded, the local cluster's size and the scheduler address checked."""
import math
import os
import time

import pytest

pytest.importorskip("distributed")
pytest.importorskip("pyarrow")

import pyarrow.parquet as pq  # noqa: E402

from gimbalkit import mc, mc_dask, mc_table  # noqa: E402
from gimbalkit.cli import main  # noqa: E402
from gimbalkit.mc_manifest import ManifestWriter  # noqa: E402
from mc_support import (HEAD, MASS, TINY, growing_runner, instant_runner,  # noqa: E402
                        local_client, records, simple_campaign, sleepy_runner, write_campaign)

kMaxStartSeconds = 30.0  # a 10^7-run campaign records its first runs within this (loaded CI)


@pytest.fixture(scope="module")
def client():
    yield from local_client(2)


def test_a_ten_million_run_campaign_starts_at_once_drawing_values_as_it_submits(
        tmp_path, client, monkeypatch):
    camp = simple_campaign(tmp_path, runs=10_000_000)
    drawn = []
    real_values, real_append = mc.Campaign.values, ManifestWriter.append

    def counted(self, i):
        drawn.append(i)
        return real_values(self, i)

    def stop_after_three(self, rows):
        real_append(self, rows)
        if self.written >= 3 and len(records(tmp_path / "out")) >= 3:
            raise KeyboardInterrupt

    monkeypatch.setattr(mc.Campaign, "values", counted)
    monkeypatch.setattr(ManifestWriter, "append", stop_after_three)
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        mc.run_campaign(camp, tmp_path / "out", client=client, runner=instant_runner)
    assert time.perf_counter() - t0 < kMaxStartSeconds
    assert 3 <= len(drawn) <= mc.kMaxInFlight + mc.kSpan  # not 10^7 up front
    assert len(set(drawn)) == len(drawn)  # each run's values drawn once
    assert sorted(os.listdir(tmp_path / "out")) == ["manifest.jsonl"]


def test_tasks_in_flight_and_runs_ahead_are_bounded(tmp_path, client, monkeypatch):
    monkeypatch.setattr(mc, "kSpan", 16)
    camp = simple_campaign(tmp_path, runs=200)
    seen = []
    real_submit = mc._Dispatch._submit

    def watched(self, specs, alone=False):
        seen.append((len(self.groups), max(s.index for s in specs) - self.session.table.next,
                     len(specs)))
        real_submit(self, specs, alone)

    monkeypatch.setattr(mc._Dispatch, "_submit", watched)
    table = mc.run_campaign(camp, tmp_path / "out", client=client, runner=sleepy_runner)
    assert table.column("index").to_pylist() == list(range(200))
    assert max(n for n, _, _ in seen) < mc.kTasksPerWorker * 2  # 2 workers
    assert max(ahead for _, ahead, _ in seen) < 16
    assert (tmp_path / "out" / "manifest.jsonl").read_text().splitlines()[1] == \
        '{"session": 0, "span": 16}'


def test_short_runs_are_batched_so_the_scheduler_cost_is_shared(tmp_path, client, monkeypatch):
    camp = simple_campaign(tmp_path, runs=3000)
    sizes = []
    real_submit = mc._Dispatch._submit

    def watched(self, specs, alone=False):
        sizes.append(len(specs))
        real_submit(self, specs, alone)

    monkeypatch.setattr(mc._Dispatch, "_submit", watched)
    table = mc.run_campaign(camp, tmp_path / "out", client=client, runner=sleepy_runner)
    assert table.num_rows == 3000 and sum(sizes) == 3000
    # 2 ms runs: tasks of about kTaskTarget_s, so a few dozen tasks, not thousands
    assert max(sizes) >= 100 and len(sizes) < 3000 / 20, sizes


def test_runs_parquet_is_written_as_runs_finish_and_appears_only_when_complete(
        tmp_path, client, monkeypatch):
    monkeypatch.setattr(mc_table, "kGroupRows", 4)
    camp = simple_campaign(tmp_path, runs=30)
    out = tmp_path / "out"
    sizes = []
    real_append = ManifestWriter.append

    def watched(self, rows):
        real_append(self, rows)
        names = os.listdir(out)
        assert "runs.parquet" not in names and "summary.txt" not in names
        sizes.append(sum(os.path.getsize(out / n) for n in names if n.startswith(".runs.")))

    monkeypatch.setattr(ManifestWriter, "append", watched)
    table = mc.run_campaign(camp, out, client=client, runner=sleepy_runner, chunk=1)
    assert sizes[-1] > sizes[0]  # row groups went to the temporary file as runs finished
    f = pq.ParquetFile(out / "runs.parquet")
    assert [f.metadata.row_group(k).num_rows for k in range(f.num_row_groups)] == [4] * 7 + [2]
    assert table.column("index").to_pylist() == list(range(30))
    assert not [n for n in os.listdir(out) if n.startswith(".")]  # no temporary left


WARNED = HEAD.format(base="base.toml", runs=6, seed=5) + """
[[disperse]]
key = "hub.omega_BN_B_rad_s[0]"
dist = "choice"
values = [0.0, 25.0]
"""


def test_each_runs_warnings_are_recorded_and_counted_and_workers_are_capped(tmp_path, capsys):
    p = write_campaign(tmp_path, WARNED, TINY + "[hub]\nomega_BN_B_rad_s = [0.0, 0.0, 0.0]\n")
    out = tmp_path / "out"
    assert main(["mc", str(p), "--out", str(out), "--workers", "1000"]) == 0
    err = capsys.readouterr()
    assert f"gimbalkit: warning: --workers 1000 is more than the {mc_dask._cores()} cores" \
        in err.err
    table = pq.read_table(out / "runs.parquet")
    spin = table.column("hub.omega_BN_B_rad_s[0]").to_pylist()
    warned = [w for w in table.column("warnings").to_pylist()]
    assert 0 < spin.count(25.0) < 6
    for rate, w in zip(spin, warned):
        assert ("the hub turns 0.25 rad in one RK4 step" in " ".join(w)) == (rate == 25.0)
    first = spin.index(25.0)
    summary = (out / "summary.txt").read_text()
    assert f"6 runs, 6 ok, 0 failed, {spin.count(25.0)} with warnings" in summary
    line = next(x for x in summary.splitlines() if "the hub turns" in x)
    assert line.split()[:2] == [str(spin.count(25.0)), str(first)]  # runs, first run
    assert summary in err.out


def test_runs_turning_the_hub_too_far_a_step_fail_with_the_reason(tmp_path, capsys):
    text = WARNED.replace("values = [0.0, 25.0]", "values = [0.0, 100.0]")  # 1 rad a step
    p = write_campaign(tmp_path, text, TINY + "[hub]\nomega_BN_B_rad_s = [0.0, 0.0, 0.0]\n")
    out = tmp_path / "out"
    assert main(["mc", str(p), "--out", str(out), "--workers", "1", "--quiet"]) == 1
    table = pq.read_table(out / "runs.parquet")
    spin = table.column("hub.omega_BN_B_rad_s[0]").to_pylist()
    assert 0 < spin.count(100.0) < 6
    for rate, status, error in zip(spin, table.column("status").to_pylist(),
                                   table.column("error").to_pylist()):
        assert (status == "error") == (rate == 100.0)
        assert ("the hub turns 1 rad in one RK4 step" in error and
                "above 0.5 rad a step the run is refused" in error) == (rate == 100.0)


def test_local_workers_default_to_the_cores_and_are_capped_there():
    told = []
    cores = mc_dask._cores()
    assert mc_dask.local_workers(None, told.append) == cores
    assert mc_dask.local_workers(1, told.append) == 1 and not told
    assert mc_dask.local_workers(cores + 1, told.append) == cores
    assert told == [f"--workers {cores + 1} is more than the {cores} cores this machine lets the "
                    f"campaign use: starting {cores} worker processes (one run at a time each)"]
    with pytest.raises(mc.CampaignError, match=r"--workers 0: expected a whole number"):
        mc_dask.local_workers(0, told.append)


def test_an_empty_scheduler_address_is_an_error_naming_the_flag(tmp_path, capsys):
    p = write_campaign(tmp_path, HEAD.format(base="base.toml", runs=2, seed=1) + MASS)
    assert main(["mc", str(p), "--out", str(tmp_path / "out"), "--scheduler", ""]) == 2
    err = capsys.readouterr().err
    assert err.startswith("gimbalkit: error: --scheduler '' is empty: expected tcp://HOST:PORT "
                          "or HOST:PORT"), err
    assert not (tmp_path / "out").exists()


def test_the_window_never_waits_on_a_finished_prefix_when_resuming(tmp_path, client):
    camp = simple_campaign(tmp_path, runs=50)
    out = tmp_path / "out"
    full = mc.run_campaign(camp, out, client=client, runner=instant_runner)
    m = out / "manifest.jsonl"
    lines = m.read_text().splitlines(keepends=True)
    kept = [x for x in lines if '"index": 17,' not in x and '"index": 49,' not in x]
    m.write_text("".join(kept))
    assert mc.run_campaign(camp, out, client=client, resume=True,
                           runner=instant_runner).equals(full)
    assert math.isfinite(full.column("x")[0].as_py())


def test_outputs_that_appear_late_still_get_their_column(tmp_path, client, monkeypatch):
    camp = simple_campaign(tmp_path, runs=12)
    whole = mc.run_campaign(camp, tmp_path / "one_group", client=client, runner=growing_runner)
    monkeypatch.setattr(mc_table, "kGroupRows", 4)  # "late" is not in the first row group
    grouped = mc.run_campaign(camp, tmp_path / "groups", client=client, runner=growing_runner)
    assert grouped.equals(whole)
    assert whole.column_names[-3:] == ["x", "i", "late"]
    assert whole.column("late").to_pylist() == [None] * 5 + [2.0 * i for i in range(5, 12)]
    assert whole.column("x")[1].as_py() is None and whole.column("warnings")[1].as_py() == ["w"]
