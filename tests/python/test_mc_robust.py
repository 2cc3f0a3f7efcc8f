"""Campaigns that cannot be fooled (issue 29): every manifest line checked, the content of every
input fingerprinted, scheduler addresses and connections checked with time limits, and a
campaign that ran nothing leaves nothing behind."""
import json
import os
import re
import shutil
import socket
import threading
import time

import pytest

pytest.importorskip("distributed")
pytest.importorskip("pyarrow")

from distributed import Client, LocalCluster  # noqa: E402

import gimbalkit as gk  # noqa: E402
from gimbalkit import mc  # noqa: E402
from gimbalkit.cli import main  # noqa: E402
from mc_support import (BASE, HEAD, MASS, instant_runner, local_client,  # noqa: E402
                        simple_campaign, write_campaign)

kTimeout_s = 1.0  # --connect-timeout of the tests
kSlack_s = 15.0  # how much longer than that a refused connection may take on a loaded machine


@pytest.fixture(scope="module")
def client():
    yield from local_client(1)


@pytest.fixture(scope="module")
def recorded(tmp_path_factory, client):
    """A finished campaign of instant runs and its manifest lines."""
    tmp = tmp_path_factory.mktemp("recorded")
    camp = simple_campaign(tmp, runs=5)
    table = mc.run_campaign(camp, tmp / "out", client=client, runner=instant_runner)
    return camp, table, (tmp / "out" / "manifest.jsonl").read_text().splitlines()


def _record(lines, index):
    return next(json.loads(x) for x in lines if f'"index": {index},' in x)


def _edited(lines, index, change):
    r = _record(lines, index)
    change(r)
    return [json.dumps(r) if f'"index": {index},' in x else x for x in lines]


BAD_LINES = [
    ('{"foo": 1}', "a record without index, status, error, warnings, values, outputs"),
    ("[1, 2]", "a JSON list, not a record"),
    ('"text"', "a JSON str, not a record"),
    ('{"index": 1, "status": "ok", "error": "", "warnings": [], "outputs": [1.0, 2.0]}',
     "a record without values"),
    ('{"index": 1, "status": "ok", "error": "", "warnings": [], "values": [NaN], '
     '"outputs": [1.0, 2.0]}', "not a JSON line (NaN is not a number a run records)"),
    ('{"index": 9, "status": "ok", "error": "", "warnings": [], "values": [800.0], '
     '"outputs": [1.0, 2.0]}', "index = 9: expected a run index in [0, 5)"),
    ('{"index": 1, "status": "done", "error": "", "warnings": [], "values": [800.0], '
     '"outputs": [1.0, 2.0]}', "status = 'done'"),
    ('{"index": 1, "status": "ok", "error": "", "warnings": [], "values": [800.0], '
     '"outputs": [1.0, 2.0], "extra": 3}', "a record with the unknown field(s) extra"),
]


@pytest.mark.parametrize("line, fragment", BAD_LINES)
def test_a_malformed_manifest_line_is_an_error_naming_it(recorded, tmp_path, line, fragment):
    camp, _, lines = recorded
    out = tmp_path / "out"
    out.mkdir()
    at = next(n for n, x in enumerate(lines) if '"index"' in x) + 1  # the first record's line
    (out / "manifest.jsonl").write_text("\n".join(lines[:at] + [line] + lines[at:]) + "\n")
    with pytest.raises(mc.CampaignError) as info:
        mc.run_campaign(camp, out, resume=True, runner=instant_runner)
    msg = str(info.value)
    assert msg.startswith(f"{out / 'manifest.jsonl'}:{at + 1}: "), msg
    assert fragment in msg and "the manifest is damaged or was edited" in msg, msg
    assert sorted(os.listdir(out)) == ["manifest.jsonl"]


EDITS = [
    (lambda r: r["outputs"].__setitem__(0, float("inf")), "Infinity is not a number a run records"),
    (lambda r: r["outputs"].__setitem__(0, "1.0"), "not 2 finite numbers"),
    (lambda r: r["values"].__setitem__(0, 799.0), "values [799.0] are not what seed 7 draws"),
    (lambda r: r.__setitem__("warnings", "a text"), "warnings = 'a text': expected a list"),
]


@pytest.mark.parametrize("change, fragment", EDITS)
def test_a_resumed_record_is_checked_as_a_fresh_runs_would_be(recorded, tmp_path, change,
                                                              fragment):
    camp, _, lines = recorded
    out = tmp_path / "out"
    out.mkdir()
    edited = _edited(lines, 3, change)
    (out / "manifest.jsonl").write_text("\n".join(edited) + "\n")
    n = next(k for k, x in enumerate(edited, start=1) if '"index": 3,' in x)
    with pytest.raises(mc.CampaignError, match=rf"manifest.jsonl:{n}: .*{re.escape(fragment)}"):
        mc.run_campaign(camp, out, resume=True, runner=instant_runner)


def test_a_run_recorded_twice_is_an_error_naming_both_lines(recorded, tmp_path):
    camp, _, lines = recorded
    out = tmp_path / "out"
    out.mkdir()
    (out / "manifest.jsonl").write_text("\n".join(lines + [lines[-1]]) + "\n")
    with pytest.raises(mc.CampaignError, match=rf"manifest.jsonl:{len(lines) + 1}: run \d is "
                                               rf"recorded twice \(also at line {len(lines)}\)"):
        mc.run_campaign(camp, out, resume=True, runner=instant_runner)


def test_a_resume_after_a_changed_table_csv_is_refused_naming_it(tmp_path, client):
    table = tmp_path / "table.csv"
    shutil.copy(gk.defaultTablePath(), table)
    camp = simple_campaign(tmp_path, runs=3, base=BASE + '[gimbal]\ntable = "table.csv"\n')
    assert (str(table), camp.inputs[1][1]) in camp.inputs
    out = tmp_path / "out"
    mc.run_campaign(camp, out, client=client, runner=instant_runner)
    lines = (out / "manifest.jsonl").read_text().splitlines()
    (out / "manifest.jsonl").write_text("\n".join(lines[:-1]) + "\n")  # one run to do
    text = table.read_text()
    table.write_text(text.replace("\n", "\n# a comment\n", 1))  # same table, other content
    again = mc.load_campaign(tmp_path / "c.toml")
    with pytest.raises(mc.CampaignError, match=rf"manifest.jsonl:1: the campaign's input files "
                                               rf"changed since it was started: "
                                               rf"{re.escape(str(table))} \(sha256"):
        mc.run_campaign(again, out, client=client, resume=True, runner=instant_runner)
    table.write_text(text)  # restored: the resume goes on
    mc.run_campaign(mc.load_campaign(tmp_path / "c.toml"), out, client=client, resume=True,
                    runner=instant_runner)


def test_a_table_changed_during_a_campaign_fails_its_runs(tmp_path, client):
    table = tmp_path / "table.csv"
    shutil.copy(gk.defaultTablePath(), table)
    camp = simple_campaign(tmp_path, runs=2, base=BASE + '[gimbal]\ntable = "table.csv"\n')
    table.write_text(table.read_text() + "\n")
    result = mc.run_campaign(camp, tmp_path / "out", client=client)
    assert result.column("status").to_pylist() == ["error", "error"]
    assert "changed since the campaign started" in result.column("error")[0].as_py()


def test_a_manifest_that_is_a_link_to_dev_null_is_refused_naming_it(tmp_path, client):
    camp = simple_campaign(tmp_path, runs=2)
    out = tmp_path / "out"
    out.mkdir()
    (out / "manifest.jsonl").symlink_to("/dev/null")
    for resume in (True, False):
        with pytest.raises(mc.CampaignError, match=re.escape(
                f"{out / 'manifest.jsonl'}: the manifest is a symbolic link (to '/dev/null'), "
                "not the file gimbalkit mc writes")):
            mc.run_campaign(camp, out, client=client, resume=resume, runner=instant_runner)
    assert os.readlink(out / "manifest.jsonl") == "/dev/null"  # left as it was


@pytest.mark.parametrize("address, fragment", [
    ("ucx://127.0.0.1:8786", "the ucx:// protocol is not supported"),
    ("inproc://nothing", "the inproc:// protocol is not supported"),
    ("tls://127.0.0.1:8786", "the tls:// protocol is not supported"),
    ("tcp://127.0.0.1", "is not a scheduler address"),
    ("tcp://:8786", "is not a scheduler address"),
    ("127.0.0.1:0", "with a port in [1, 65535]"),
    ("tcp://127.0.0.1:99999", "with a port in [1, 65535]"),
    ("   ", "is empty"),
])
def test_an_unsupported_scheduler_address_names_the_flag_and_the_forms(tmp_path, capsys,
                                                                       address, fragment):
    p = write_campaign(tmp_path, HEAD.format(base="base.toml", runs=2, seed=1) + MASS)
    assert main(["mc", str(p), "--out", str(tmp_path / "out"), "--scheduler", address]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"gimbalkit: error: --scheduler {address!r}"), err
    assert fragment in err and "tcp://HOST:PORT or HOST:PORT" in err, err
    assert not (tmp_path / "out").exists()


@pytest.fixture
def silent_port():
    """A port that accepts TCP connections and never says a word."""
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(8)
    held = []

    def accept():
        while True:
            try:
                held.append(server.accept()[0])
            except OSError:
                return

    threading.Thread(target=accept, daemon=True).start()
    yield server.getsockname()[1]
    server.close()
    for c in held:
        c.close()


def _refused_twice(camp, out, address, fragment):
    """The identical call fails the same way twice: nothing left blocks the retry."""
    for _ in range(2):
        t0 = time.perf_counter()
        with pytest.raises(mc.CampaignError) as info:
            mc.run_campaign(camp, out, scheduler=address, connect_timeout=kTimeout_s)
        assert time.perf_counter() - t0 < kTimeout_s + kSlack_s
        assert str(info.value).startswith(f"--scheduler tcp://{address}"), str(info.value)
        assert fragment in str(info.value), str(info.value)
        assert not out.exists()


def test_a_port_that_does_not_speak_dask_times_out_saying_so(tmp_path, silent_port):
    camp = simple_campaign(tmp_path, runs=2)
    _refused_twice(camp, tmp_path / "out", f"127.0.0.1:{silent_port}",
                   f"something accepts TCP connections there but did not answer as a Dask "
                   f"scheduler within {kTimeout_s:g} s (--connect-timeout)")


def test_a_scheduler_without_workers_times_out_saying_so(tmp_path):
    camp = simple_campaign(tmp_path, runs=2)
    cluster = LocalCluster(n_workers=0, dashboard_address=":0")
    try:
        address = cluster.scheduler_address[len("tcp://"):]
        _refused_twice(camp, tmp_path / "out", address,
                       f"the scheduler has no workers after {kTimeout_s:g} s (--connect-timeout)")
    finally:
        cluster.close()


def test_nothing_listening_is_said_at_once(tmp_path):
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    camp = simple_campaign(tmp_path, runs=2)
    _refused_twice(camp, tmp_path / "out", f"127.0.0.1:{port}",
                   "nothing listens there (connection refused)")


def test_the_connect_timeout_is_in_the_help(capsys):
    with pytest.raises(SystemExit):
        main(["mc", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "--connect-timeout SECONDS" in text and "(default: 30 s)" in text


def slow_runner(spec, base):
    time.sleep(0.2)
    return instant_runner(spec, base)


def test_a_cluster_whose_workers_all_go_ends_the_campaign_saying_so(tmp_path, monkeypatch):
    """Workers that die and never come back: a clear, resumable error, not a wait forever."""
    monkeypatch.setattr(mc, "kNoWorkers_s", 1.0)
    monkeypatch.setattr(mc, "kWorkersEvery_s", 0.1)
    camp = simple_campaign(tmp_path, runs=200)
    cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                           dashboard_address=":0")
    try:
        with Client(cluster) as c:
            threading.Timer(1.0, lambda: cluster.scale(0)).start()
            with pytest.raises(mc.CampaignError, match=r"the cluster has had no worker for 1 s "
                                                       r"with \d+ task\(s\) pending .*--resume"):
                mc.run_campaign(camp, tmp_path / "out", client=c, runner=slow_runner, chunk=1)
    finally:
        cluster.close()
    assert not (tmp_path / "out" / "runs.parquet").exists()
