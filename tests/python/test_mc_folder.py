"""Campaign folders (issue 28): the mc extra named when missing, the ownership and
all-or-nothing rules of `gimbalkit run` for a campaign's folder, and Ctrl-C or a crash leaving a
folder that resumes and a runs.parquet only when complete."""
import contextlib
import os
import signal
import subprocess
import sys
import time

import pytest

pytest.importorskip("distributed")
pytest.importorskip("pyarrow")

from gimbalkit import mc  # noqa: E402
from gimbalkit.cli import main  # noqa: E402
from gimbalkit.mc_folder import CampaignFolder  # noqa: E402
from mc_support import HEAD, MASS, ROOT, TINY, records, simple_campaign, write_campaign  # noqa

kStartSeconds = 180.0  # a subprocess campaign records its first run within this (loaded CI)


def test_without_the_mc_extra_the_message_names_it(tmp_path, capsys, monkeypatch):
    p = write_campaign(tmp_path, HEAD.format(base="base.toml", runs=2, seed=1) + MASS)
    monkeypatch.setitem(sys.modules, "distributed", None)  # as if not installed
    assert main(["mc", str(p), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err == ("gimbalkit: error: gimbalkit mc needs the 'mc' extra (dask, distributed, "
                   "pyarrow), and distributed cannot be imported: install it with pip install "
                   "'gimbalkit[mc]' (from a source checkout: pip install '.[mc]')\n")
    assert not (tmp_path / "out").exists()


def test_a_folder_holding_a_run_output_or_other_files_is_refused_and_left_alone(tmp_path):
    camp = simple_campaign(tmp_path, runs=2, base=TINY)
    out = tmp_path / "out"
    assert main(["run", str(tmp_path / "base.toml"), "--out", str(out), "--no-plots",
                 "--quiet"]) == 0
    before = sorted(os.listdir(out))
    with pytest.raises(mc.CampaignError, match=r"output folder '.*out' holds 'config.resolved."
                                               r"toml', 'events.csv', 'manifest.json', 'states.csv', which "
                                               r"gimbalkit mc does not write"):
        mc.run_campaign(camp, out)
    assert sorted(os.listdir(out)) == before
    other = tmp_path / "other"
    (other / "runs").mkdir(parents=True)
    (other / "runs" / "notes.txt").write_text("mine")
    (other / "summary.txt").symlink_to(tmp_path / "base.toml")
    with pytest.raises(mc.CampaignError, match=r"holds 'runs/notes.txt', 'summary.txt'"):
        mc.run_campaign(camp, other)


def test_one_campaign_at_a_time_in_a_folder(tmp_path):
    camp = simple_campaign(tmp_path, runs=2, base=TINY)
    held = CampaignFolder(tmp_path / "out")
    try:
        with pytest.raises(mc.CampaignError, match="is in use by another campaign"):
            mc.run_campaign(camp, tmp_path / "out")
    finally:
        held.close()


@pytest.fixture
def started():
    """Subprocess campaigns of the test, their process groups killed whatever happens."""
    procs = []
    yield procs
    for proc in procs:
        if proc.poll() is None:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGKILL)
            proc.communicate()


def _cli(tmp_path, runs, started):
    p = write_campaign(tmp_path, HEAD.format(base="base.toml", runs=runs, seed=3) + MASS, TINY)
    env = dict(os.environ)  # the gimbalkit this test imports: installed, or PYTHONPATH's
    proc = subprocess.Popen([sys.executable, "-m", "gimbalkit", "mc", str(p), "--out",
                             str(tmp_path / "out"), "--workers", "2"], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)  # its own process group, as a terminal's
    started.append(proc)
    deadline = time.monotonic() + kStartSeconds
    while time.monotonic() < deadline and proc.poll() is None:
        if (tmp_path / "out" / "manifest.jsonl").exists() and records(tmp_path / "out"):
            return p, proc
        time.sleep(0.05)
    pytest.fail("no run recorded")


def test_ctrl_c_prints_one_clean_message_and_leaves_a_resumable_folder(tmp_path, started):
    _, proc = _cli(tmp_path, runs=1_000_000, started=started)
    os.killpg(proc.pid, signal.SIGINT)  # the terminal's Ctrl-C: to the whole process group
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert err.splitlines() == [
        f"gimbalkit: interrupted by SIGINT: the running runs were cancelled; every finished run "
        f"is in {tmp_path / 'out' / 'manifest.jsonl'} and runs.parquet is written only once all "
        "are: continue with the same command and --resume"], err
    assert sorted(os.listdir(tmp_path / "out")) == ["manifest.jsonl"]


def test_a_killed_campaign_never_leaves_a_complete_looking_table_and_resumes(tmp_path, started):
    p, proc = _cli(tmp_path, runs=3000, started=started)
    os.killpg(proc.pid, signal.SIGKILL)  # no cleanup at all
    proc.communicate(timeout=60)
    out = tmp_path / "out"
    left = os.listdir(out)
    assert "runs.parquet" not in left and "summary.txt" not in left
    assert all(n == "manifest.jsonl" or n.startswith(".runs.parquet.tmp-") for n in left)
    done = len(records(out))
    assert main(["mc", str(p), "--out", str(out), "--resume", "--workers", "2", "--quiet"]) == 0
    assert sorted(os.listdir(out)) == ["campaign.resolved.toml", "manifest.jsonl",
                                       "mc_summary.png", "runs.parquet", "summary.txt"]
    assert len(records(out)) == 3000 and done >= 1


def test_a_signal_during_dask_code_is_delivered_at_the_loop_never_swallowed():
    """The dispatch loop defers SIGINT and SIGTERM: a handler raising wherever the main thread
    is could raise inside a finalizer (printed and lost: a campaign that went on after Ctrl-C)."""
    before = signal.getsignal(signal.SIGINT)
    with pytest.raises(KeyboardInterrupt):
        with mc._DeferredSignals() as signals:
            with contextlib.suppress(BaseException):  # as a finalizer swallows what it raises
                signal.raise_signal(signal.SIGINT)
            assert signal.getsignal(signal.SIGINT) != before  # still deferred
            signals.deliver()  # the caller's handler, now: KeyboardInterrupt
    assert signal.getsignal(signal.SIGINT) is before
    with pytest.raises(KeyboardInterrupt):  # recorded but not yet delivered when the loop ends
        with mc._DeferredSignals():
            signal.raise_signal(signal.SIGINT)
    assert signal.getsignal(signal.SIGINT) is before
    with mc._DeferredSignals() as signals:  # nothing recorded: nothing delivered
        signals.deliver()
    assert signal.getsignal(signal.SIGINT) is before
