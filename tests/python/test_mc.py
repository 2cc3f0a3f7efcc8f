"""Monte Carlo campaigns on Dask: determinism, resume, failures, a dying worker, file errors."""
import functools
import json
import os
import re
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("distributed")
pytest.importorskip("pyarrow")

import cloudpickle  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402

from gimbalkit import mc  # noqa: E402
from mc_support import client_fixture, local_client  # noqa: E402
from gimbalkit.mc_manifest import ManifestWriter  # noqa: E402
from gimbalkit.cli import main  # noqa: E402

# The runners below are sent to the workers by value (this module is not importable there).
cloudpickle.register_pickle_by_value(sys.modules[__name__])

RUNS = 6
kTolMomentum = 1e-11  # [kg m^2/s] drift of a momentum that starts at 0
BASE = "[command]\nsteps = [2, 1]\n[simulation]\nstop_time_s = 3.5\n"
CAMPAIGN = """[campaign]
base = "base.toml"
runs = {runs}
seed = 20261215
keep = "{keep}"

[[disperse]]
key = "hub.mass_kg"
dist = "normal"
std = 20.0

[[disperse]]
key = "platform.r_PcP_P_m"
dist = "uniform"
low = [-0.01, -0.01, 0.28]
high = [0.01, 0.01, 0.32]

[[disperse]]
key = "hub.inertia_kg_m2[1][0]"
dist = "truncnormal"
std = 2.0
low = -5.0
high = 5.0

[[disperse]]
key = "gimbal.table_noise_deg"
dist = "normal"
std = 0.01
"""


client = client_fixture(2)


def campaign_file(tmp_path, runs=RUNS, keep="final", text=None, base=BASE):
    (tmp_path / "base.toml").write_text(base)
    p = tmp_path / "campaign.toml"
    p.write_text(text if text is not None else CAMPAIGN.format(runs=runs, keep=keep))
    return p


def manifest_order(out):
    """The run indices of the manifest's records, in the order they were written."""
    records = [json.loads(line) for line in (out / "manifest.jsonl").read_text().splitlines()]
    return [r["index"] for r in records if "index" in r]


def reversed_runner(spec, base):
    """Later runs finish first."""
    time.sleep(0.15 * (RUNS - spec.index))
    return mc.run_one(spec, base)


@pytest.fixture(scope="module")
def reference(tmp_path_factory, client):
    tmp = tmp_path_factory.mktemp("ref")
    camp = mc.load_campaign(campaign_file(tmp))
    return camp, mc.run_campaign(camp, tmp / "out", client=client), tmp / "out"


def test_outputs_are_the_runs_and_the_dispersed_values(reference):
    camp, table, out = reference
    assert table.num_rows == RUNS
    assert table.column("status").to_pylist() == ["ok"] * RUNS
    assert table.column("index").to_pylist() == list(range(RUNS))
    for i in range(RUNS):
        for name, x in camp.values(i).items():
            assert table.column(name)[i].as_py() == x
    # the inertia's off-diagonal element was dispersed symmetrically, so every run is valid
    assert "hub.inertia_kg_m2[0][1]" in table.column_names
    assert max(table.column("max_H_drift_kg_m2_s").to_pylist()) < kTolMomentum
    assert table.column("motor1_theta_deg").to_pylist() == pytest.approx([1.0] * RUNS, abs=1e-12)
    # table noise: the end pointing differs from the nominal table's, by about the noise
    err = np.array(table.column("pointing_error_deg").to_pylist())
    assert np.all(err > 0.0) and np.all(err < 0.1)
    assert pq.read_table(out / "runs.parquet").equals(table)
    again = mc.load_campaign(out / "campaign.resolved.toml")  # runs again as a campaign
    assert all(again.values(i) == camp.values(i) for i in range(RUNS))


def test_same_table_on_one_worker_and_in_any_completion_order(reference, tmp_path, client):
    camp, table, _ = reference
    shuffled = mc.run_campaign(camp, tmp_path / "rev", client=client, runner=reversed_runner,
                               chunk=1)
    assert manifest_order(tmp_path / "rev") != sorted(manifest_order(tmp_path / "rev"))
    assert shuffled.equals(table)
    single = mc.run_campaign(camp, tmp_path / "one", workers=1)  # its own 1-worker cluster
    assert single.equals(table)
    chunked = mc.run_campaign(camp, tmp_path / "chunks", client=client, chunk=4)
    assert chunked.equals(table)


def test_values_depend_on_seed_and_index_alone(reference, tmp_path):
    camp, _, _ = reference
    bigger = mc.load_campaign(campaign_file(tmp_path, runs=50))
    assert all(bigger.values(i) == camp.values(i) for i in range(RUNS))
    assert camp.values(0) != camp.values(1)


def test_resume_after_a_torn_manifest_line_gives_the_same_table(reference, tmp_path, client):
    camp, table, _ = reference
    out = tmp_path / "out"
    mc.run_campaign(camp, out, client=client)
    m = out / "manifest.jsonl"
    lines = m.read_bytes().splitlines(keepends=True)
    m.write_bytes(b"".join(lines[:-2]) + lines[-2][:len(lines[-2]) // 2])  # torn mid-line
    torn = json.loads(lines[-2])["index"]
    with pytest.raises(mc.CampaignError, match="--resume"):
        mc.run_campaign(camp, out, client=client)
    resumed = mc.run_campaign(camp, out, client=client, resume=True)
    assert resumed.equals(table)
    order = manifest_order(out)
    assert sorted(order) == list(range(RUNS)) and torn in order[-2:]


def test_interrupted_campaign_leaves_no_results_and_resumes(reference, tmp_path, client,
                                                            monkeypatch):
    camp, table, _ = reference
    out = tmp_path / "out"
    real_append = ManifestWriter.append
    calls = []

    def interrupt_after_two(self, rows):
        calls.append(rows)
        if len(calls) == 3:  # two runs are recorded, the third is interrupted
            raise KeyboardInterrupt
        real_append(self, rows)

    monkeypatch.setattr(ManifestWriter, "append", interrupt_after_two)
    with pytest.raises(KeyboardInterrupt):
        mc.run_campaign(camp, out, client=client, chunk=1)
    monkeypatch.setattr(ManifestWriter, "append", real_append)
    assert sorted(p.name for p in out.iterdir()) == ["manifest.jsonl"]  # no temporary left
    assert len(manifest_order(out)) == 2
    assert mc.run_campaign(camp, out, client=client, resume=True).equals(table)


def exit_once_runner(spec, base, marker):
    """Kills its worker process the first time it runs run 2."""
    if spec.index == 2 and not Path(marker).exists():
        Path(marker).touch()
        os._exit(1)
    return mc.run_one(spec, base)


def test_a_dying_worker_loses_and_duplicates_no_run(reference, tmp_path, client):
    camp, table, _ = reference
    out = tmp_path / "out"
    runner = functools.partial(exit_once_runner, marker=str(tmp_path / "killed"))
    result = mc.run_campaign(camp, out, client=client, runner=runner, chunk=1)
    assert (tmp_path / "killed").exists()  # a worker did die
    assert sorted(manifest_order(out)) == list(range(RUNS))  # each run once
    assert result.equals(table)
    client.wait_for_workers(2, timeout=180)  # restarted workers (slow on a loaded machine)


def always_exit_runner(spec, base):
    """Kills its worker every time it runs run 4."""
    if spec.index == 4:
        os._exit(1)
    return mc.run_one(spec, base)


def test_a_run_that_kills_every_worker_fails_alone(reference, tmp_path):
    camp, table, _ = reference
    own = local_client(2)  # a cluster of its own: the module's stays whole for the other tests
    client = next(own)
    try:
        result = mc.run_campaign(camp, tmp_path / "out", client=client,
                                 runner=always_exit_runner, chunk=3)
    finally:
        next(own, None)  # closes the client and its cluster
    status = result.column("status").to_pylist()
    assert status == ["ok"] * 4 + ["error", "ok"]  # its task-mates 3 and 5 ran again alone
    assert "KilledWorker" in result.column("error")[4].as_py()
    assert result.column("tip_deg")[5].as_py() == table.column("tip_deg")[5].as_py()


def raising_runner(spec, base):
    if spec.index == 1:
        raise RuntimeError("a run that raises")
    return mc.run_one(spec, base)


def test_a_run_that_raises_is_recorded_and_the_campaign_goes_on(reference, tmp_path, client):
    camp, table, _ = reference
    result = mc.run_campaign(camp, tmp_path / "out", client=client, runner=raising_runner,
                             chunk=3)  # the other runs of its task go on
    status = result.column("status").to_pylist()
    assert status == ["ok", "error"] + ["ok"] * (RUNS - 2)
    assert "a run that raises" in result.column("error")[1].as_py()
    assert result.column("tip_deg")[1].as_py() is None  # no output, no NaN
    assert result.column("tip_deg")[2].as_py() == table.column("tip_deg")[2].as_py()


def test_invalid_dispersed_configs_fail_alone_and_set_the_exit_status(tmp_path, capsys):
    text = """[campaign]
base = "base.toml"
runs = 4
seed = 3
keep = "states"
[[disperse]]
key = "hub.mass_kg"
dist = "normal"
mean = 5.0
std = 10.0
"""
    p = campaign_file(tmp_path, text=text)
    out = tmp_path / "out"
    assert main(["mc", str(p), "--out", str(out), "--workers", "1"]) == 1
    printed = capsys.readouterr().out
    table = pq.read_table(out / "runs.parquet")
    status = table.column("status").to_pylist()
    masses = table.column("hub.mass_kg").to_pylist()
    assert status == ["ok" if m > 0 else "error" for m in masses]
    assert "error" in status and "ok" in status
    for k, s in enumerate(status):
        if s == "error":
            assert "[hub] mass_kg" in table.column("error")[k].as_py()
            assert "(as dispersed)" in table.column("error")[k].as_py()
        else:
            states = pq.read_table(out / "runs" / f"{k}.parquet")
            assert states.num_rows == 36 and states.column("time_s")[-1].as_py() == 3.5
    assert (out / "summary.txt").is_file() and (out / "mc_summary.png").is_file()
    # the distinct errors, each with its count and first run (the masses differ: one kind)
    failed = [k for k, s in enumerate(status) if s == "error"]
    assert f"4 runs, {4 - len(failed)} ok, {len(failed)} failed" in printed
    assert "errors (1 distinct; messages that differ only in numbers are counted together):" \
        in printed
    line = next(x for x in printed.splitlines() if "(as dispersed)" in x)
    assert line.split()[:2] == [str(len(failed)), str(failed[0])]
    assert table.column("error")[failed[0]].as_py() in line


def test_the_table_is_loaded_once_per_worker(reference, client):
    def loads():
        from gimbalkit import mc_run

        return mc_run.TABLE_LOADS

    counts = client.run(loads)
    assert all(n <= 1 for n in counts.values()) and sum(counts.values()) >= 1


def test_the_shipped_campaign_is_valid():
    root = Path(__file__).resolve().parents[2]
    camp = mc.load_campaign(root / "scenarios" / "gimbalCampaign.toml")
    assert camp.runs <= 100 and camp.table_noise_deg > 0.0
    assert "hub.mass_kg" in camp.columns


ERRORS = [
    ("[campaign]\nbase = 'base.toml'\nruns = 2\nfoo = 1\n", 4, "unknown key [campaign] foo"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[other]\nx = 1\n", 4, "unknown table [other]"),
    ("[campaign]\nbase = 'base.toml'\nruns = 0\n", 3, "runs = 0 is invalid"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\nkeep = 'all'\n", 4, "keep = \"all\" is invalid"),
    ("[campaign]\nbase = 'nope.toml'\nruns = 2\n", 2, "no file"),
    ("[campaign]\nbase = 'bad.toml'\nruns = 2\n", 2, "mass_kg"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.nosuch'\n"
     "dist = 'normal'\nstd = 1.0\n", 5, "[hub] has no key nosuch"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'simulation.coupling'\n"
     "dist = 'normal'\nstd = 1.0\n", 5, "not a real-valued key"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'gimbal.tip_limits_deg'\n"
     "dist = 'normal'\nstd = 1.0\n", 5, "is not set in"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.mass_kg'\n"
     "dist = 'gamma'\nstd = 1.0\n", 6, "dist = \"gamma\" is invalid"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.mass_kg'\n"
     "dist = 'uniform'\nlow = 1.0\nhigh = 2.0\nstd = 1.0\n", 9, "unknown key std"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.mass_kg'\n"
     "dist = 'uniform'\nlow = 1.0\n", 4, "needs high"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.mass_kg'\n"
     "dist = 'uniform'\nlow = 900.0\nhigh = 700.0\n", 8, "high >= low"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.r_BcB_B_m'\n"
     "dist = 'uniform'\nlow = [0.0, 0.0]\nhigh = 1.0\n", 7, "a list of 3"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.mass_kg'\n"
     "dist = 'truncnormal'\nstd = 1.0\nlow = 900.0\nhigh = 901.0\n", 8, "probability"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.mass_kg'\n"
     "dist = 'normal'\nstd = -1.0\n", 7, "standard deviations >= 0"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.mass_kg'\n"
     "dist = 'normal'\nstd = 1.0\n[[disperse]]\nkey = 'hub.mass_kg'\ndist = 'normal'\n"
     "std = 2.0\n", 9, "sets hub.mass_kg, which the entry at line 4"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'gimbal.table_noise_deg'\n"
     "dist = 'uniform'\nlow = 0.0\nhigh = 1.0\n", 6, "'normal' with std only"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.mass_kg'\n"
     "dist = 'uniform'\nlow = -10.0\nhigh = 900.0\n", 4, "low = [-10.0] gives an invalid"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.inertia_kg_m2[0][1]'\n"
     "dist = 'choice'\nvalues = [0.0, 5000.0]\n", 4, "positive definite"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.mass_kg'\n"
     "dist = 'choice'\nvalues = []\n", 7, "a non-empty list"),
    ("[campaign]\nbase = 'base.toml'\nruns = 2\n[[disperse]]\nkey = 'hub.mass_kg'\n"
     "dist = 'normal'\nmean = -5.0\nstd = 1.0\n", 4, "mean = [-5.0] gives an invalid config"),
]


@pytest.mark.parametrize("text, line, fragment", ERRORS)
def test_campaign_file_errors_name_file_line_and_key(tmp_path, text, line, fragment):
    (tmp_path / "bad.toml").write_text("[hub]\nmass_kg = -1.0\n")
    p = campaign_file(tmp_path, text=text)
    with pytest.raises(mc.CampaignError) as info:
        mc.load_campaign(p)
    msg = str(info.value)
    assert msg.startswith(f"{p}:{line}:"), msg
    assert fragment in msg, msg


def test_an_existing_cluster_by_its_scheduler_address(reference, tmp_path, client):
    camp, table, _ = reference
    address = client.scheduler.address
    assert mc.run_campaign(camp, tmp_path / "out", scheduler=address).equals(table)


def test_a_manifest_of_another_campaign_or_damaged_inside_is_refused(reference, tmp_path):
    camp, _, out = reference
    other = mc.load_campaign(campaign_file(tmp_path, runs=RUNS + 1))
    with pytest.raises(mc.CampaignError, match="written by a different campaign"):
        mc.run_campaign(other, out, resume=True)
    damaged = tmp_path / "damaged"
    damaged.mkdir()
    lines = (out / "manifest.jsonl").read_text().splitlines(keepends=True)
    (damaged / "manifest.jsonl").write_text("".join(lines[:2]) + "{not json\n" + "".join(lines[2:]))
    with pytest.raises(mc.CampaignError, match=r"manifest.jsonl:3: not a JSON line"):
        mc.run_campaign(camp, damaged, resume=True)


def test_a_campaign_file_that_is_not_utf8_names_the_line(tmp_path):
    p = tmp_path / "c.toml"
    p.write_bytes(b"[campaign]\nbase = 'base.toml'\n# caf\xe9\nruns = 2\n")
    with pytest.raises(mc.CampaignError, match=rf"^{re.escape(str(p))}:3: not UTF-8"):
        mc.load_campaign(p)
