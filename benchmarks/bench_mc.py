"""Monte Carlo benchmark (not a test): per-run overhead, worker scaling, and Basilisk's Controller.

    GIMBALKIT_BUILD_DIR=build/<name> PYTHONPATH=python python benchmarks/bench_mc.py [--runs N]

1. Per-run overhead: ``gimbalkit.mc.run_one`` on the paper's scenario (keep = "final") in this
   process, split into the simulation loop (``ScenarioResult.wall_time_s``) and everything else
   (config, chain build, table noise, columns, outputs); the target is overhead <= 15 % of the loop
   (issue 23), trees included.
2. Scaling: the same campaign on a LocalCluster of 1 and of 2 worker processes (started and
   warmed up before the clock starts), runs per second of each; the target is >= 1.7x on 2 cores.
3. Basilisk's ``Controller`` (Basilisk.utilities.MonteCarlo) running the same number of runs with
   the same thread count: (a) with gimbalkit's engine in its execution function (the campaign
   machinery alone differs), and (b) with Basilisk's spacecraft and the gimbalkit_bsk modules
   (scenarios/scenarioBasiliskGimbal.py), when that extension is importable. Reported as ratios.
4. Scale (``--parts scale``, issue 27): a campaign of ``--scale-runs`` (default 100 000) short
   runs (0.2 s of the paper's chain, a few ms each) on a loopback LocalCluster of 2 workers:
   throughput against a plain loop of ``run_one`` in this process, the CPU every process spent
   against the CPU inside the runs (the campaign machinery's share), the resident memory of the
   client and of each worker sampled through the campaign (flat: it does not grow with the runs),
   and a resume: the same campaign started from the command line in a subprocess, killed with
   SIGKILL at ``--kill-at`` of its runs, resumed, and its runs.parquet compared with the
   uninterrupted one byte for byte.

    PYTHONPATH=python python benchmarks/bench_mc.py --parts scale --scale-runs 100000
"""
from __future__ import annotations

import argparse
import os
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scenarios"))

from gimbalkit import mc  # noqa: E402
from gimbalkit.config import load_config  # noqa: E402
from gimbalkit.scenario import run_scenario  # noqa: E402
from gimbalkit.toml_text import dump_toml  # noqa: E402

PAPER = ROOT / "scenarios" / "gimbalThrusterPointing.toml"
#: The dispersions of both campaigns: the hub's mass and the platform's centre of mass.
DISPERSE = [{"key": "hub.mass_kg", "dist": "normal", "std": 20.0},
            {"key": "platform.r_PcP_P_m", "dist": "uniform", "low": [-0.01, -0.01, 0.28],
             "high": [0.01, 0.01, 0.32]}]
NOISE = {"key": "gimbal.table_noise_deg", "dist": "normal", "std": 0.01}


def campaign_text(base: Path | str, runs: int, disperse: list[dict], seed: int = 1) -> str:
    """A campaign of `runs` runs of `base` with these dispersions, final states kept."""
    return dump_toml({"campaign": {"base": str(base), "runs": runs, "seed": seed,
                                   "keep": "final"},
                      "disperse": disperse})


def campaign(tmp: Path, runs: int, noise: bool) -> mc.Campaign:
    p = tmp / f"bench_{runs}_{int(noise)}.toml"
    p.write_text(campaign_text(PAPER, runs, DISPERSE + ([NOISE] if noise else [])))
    return mc.load_campaign(p)


TREE = ROOT / "scenarios" / "twoArraysAndGimbaledBoom.toml"
TREE_DISPERSE = [{"key": "body.array_plus_y.mass_kg", "dist": "normal", "std": 1.0},
                 {"key": "body.platform.r_PcP_P_m", "dist": "uniform",
                  "low": [-0.01, -0.01, 0.28], "high": [0.01, 0.01, 0.32]}]


def tree_campaign(tmp: Path, runs: int) -> mc.Campaign:
    p = tmp / f"bench_tree_{runs}.toml"
    p.write_text(campaign_text(TREE, runs, TREE_DISPERSE))
    return mc.load_campaign(p)


def overhead(tmp: Path, n: int) -> None:
    print("1. per-run overhead (in this process, keep = 'final'): the paper's scenario without "
          "and with table noise, and the four-body tree")
    cases = [("table noise off", campaign(tmp, n, False)),
             ("table noise on ", campaign(tmp, n, True)),
             ("four-body tree ", tree_campaign(tmp, n))]
    for label, camp in cases:
        mc.run_one(mc.RunSpec(0, camp.values(0), "final", camp.seed, camp.table_noise_deg),
                   camp.base)  # warm-up: imports, the table
        ratios, loops, totals = [], [], []
        for i in range(n):
            spec = mc.RunSpec(i, camp.values(i), "final", camp.seed, camp.table_noise_deg)
            t0 = time.perf_counter()
            r = mc.run_one(spec, camp.base)
            total = time.perf_counter() - t0
            assert r["status"] == "ok", r["error"]
            loops.append(r["loop_s"])
            totals.append(total)
            ratios.append((total - r["loop_s"]) / r["loop_s"])
        print(f"   {label}: loop median "
              f"{statistics.median(loops) * 1e3:7.1f} ms, run median "
              f"{statistics.median(totals) * 1e3:7.1f} ms, overhead / loop median "
              f"{statistics.median(ratios) * 100:5.1f} % (min {min(ratios) * 100:.1f} %)")


def _cpu_seconds() -> float:
    return time.process_time()


def rate(tmp: Path, runs: int, workers: int) -> float:
    """Runs per second of a campaign on a warmed-up LocalCluster; also prints the CPU the
    workers obtained (on a shared machine, fewer cores than workers is the limit, not the
    campaign machinery)."""
    from distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0")
    client = Client(cluster)
    try:
        warm = campaign(tmp, workers, True)
        mc.run_campaign(warm, tmp / f"warm{workers}", client=client)
        camp = campaign(tmp, runs, True)
        cpu0 = client.run(_cpu_seconds)
        client_cpu0 = time.process_time()
        t0 = time.perf_counter()
        table = mc.run_campaign(camp, tmp / f"rate{workers}", client=client)
        dt = time.perf_counter() - t0
        client_cpu = time.process_time() - client_cpu0
        cpu1 = client.run(_cpu_seconds)
        assert set(table.column("status").to_pylist()) == {"ok"}
    finally:
        client.close()
        cluster.close()
    worker_cpu = sum(cpu1[w] - cpu0[w] for w in cpu1)
    print(f"   {workers} worker(s): {runs / dt:6.2f} runs/s ({dt:.2f} s), worker CPU "
          f"{worker_cpu / runs * 1e3:.1f} ms/run, cores obtained {worker_cpu / dt:.2f}, "
          f"client CPU {client_cpu / runs * 1e3:.1f} ms/run")
    return runs / dt


# ---- Basilisk's Controller -------------------------------------------------------------------

class _Case:
    """What Basilisk's Controller disperses: plain attributes, read by the execution function."""

    def __init__(self) -> None:
        self.hubMass = 800.0
        self.rPcP0 = 0.0
        self.rPcP1 = 0.0
        self.rPcP2 = 0.3


def _case_config(case: _Case):
    return load_config(PAPER).with_values({
        "hub.mass_kg": float(case.hubMass), "platform.r_PcP_P_m[0]": float(case.rPcP0),
        "platform.r_PcP_P_m[1]": float(case.rPcP1), "platform.r_PcP_P_m[2]": float(case.rPcP2)})


def _execute_gimbalkit(case: _Case) -> None:
    run_scenario(_case_config(case), None, plots=False)


def _execute_basilisk(case: _Case) -> None:
    import scenarioBasiliskGimbal as bsk_scenario

    bsk_scenario.build(_case_config(case)).execute()


def controller_rate(tmp: Path, runs: int, threads: int, execute) -> float:
    from Basilisk.utilities.MonteCarlo.Controller import Controller
    from Basilisk.utilities.MonteCarlo.Dispersions import NormalDispersion, UniformDispersion

    c = Controller()
    c.setSimulationFunction(_Case)
    c.setExecutionFunction(execute)
    c.setExecutionCount(runs)
    c.setThreadCount(threads)
    c.setShouldDisperseSeeds(False)
    c.setVerbose(False)
    archive = tmp / f"bsk_{execute.__name__}_{threads}"
    c.setArchiveDir(str(archive))
    c.addDispersion(NormalDispersion("hubMass", mean=800.0, stdDeviation=20.0))
    c.addDispersion(UniformDispersion("rPcP0", bounds=[-0.01, 0.01]))
    c.addDispersion(UniformDispersion("rPcP1", bounds=[-0.01, 0.01]))
    c.addDispersion(UniformDispersion("rPcP2", bounds=[0.28, 0.32]))
    t0 = time.perf_counter()
    failed = c.executeSimulations()
    dt = time.perf_counter() - t0
    if failed:
        raise RuntimeError(f"Basilisk's Controller: runs {failed} failed")
    return runs / dt


# ---- scale (issue 27) ----------------------------------------------------------------------

TINY_BASE = ("[command]\nsteps = [1, 0]\n[motors]\nstep_time_s = 0.2\n"  # the motion ends with the run
             "[simulation]\nstop_time_s = 0.2\n")


def scale_campaign(tmp: Path, runs: int) -> Path:
    (tmp / "tiny.toml").write_text(TINY_BASE)
    p = tmp / f"scale_{runs}.toml"
    p.write_text(campaign_text("tiny.toml", runs, DISPERSE, seed=27))
    return p


def plain_loop(camp: mc.Campaign, n: int) -> tuple[float, float, float]:
    """(runs/s, CPU s a run, resident memory growth [bytes] a run) of run_one in a loop in this
    process: no Dask, no manifest. The growth is the scenario's own (a campaign's worker
    grows by as much a run)."""
    import psutil

    me = psutil.Process()
    mc.run_one(mc.RunSpec(0, camp.values(0), "final", camp.seed, 0.0), camp.base)  # the table
    rss0 = me.memory_info().rss
    t0, c0 = time.perf_counter(), time.thread_time()
    for i in range(n):
        r = mc.run_one(mc.RunSpec(i, camp.values(i), "final", camp.seed, 0.0), camp.base)
        assert r["status"] == "ok", r["error"]
    return (n / (time.perf_counter() - t0), (time.thread_time() - c0) / n,
            (me.memory_info().rss - rss0) / n)


class _Sampler:
    """Resident memory [MB] of this process and of its child processes (the workers), every
    ``every`` seconds, in a thread."""

    def __init__(self, every: float = 2.0) -> None:
        import threading

        import psutil

        self.me = psutil.Process()
        self.samples: list[tuple[float, float, list[float]]] = []
        self.every = every
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)

    def _rss(self) -> tuple[float, list[float]]:
        kids = []
        for p in self.me.children(recursive=True):
            try:
                if "python" in p.name():
                    kids.append(p.memory_info().rss / 1e6)
            except Exception:  # noqa: BLE001 - a process that just ended
                pass
        return self.me.memory_info().rss / 1e6, sorted(kids, reverse=True)

    def _run(self) -> None:
        t0 = time.perf_counter()
        while not self.stop.wait(self.every):
            self.samples.append((time.perf_counter() - t0, *self._rss()))

    def __enter__(self) -> "_Sampler":
        self.thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop.set()
        self.thread.join()

    def report(self) -> None:
        if not self.samples:
            return
        n = len(self.samples)
        for label, k in (("10 %", n // 10), ("50 %", n // 2), ("90 %", n * 9 // 10)):
            t, client, workers = self.samples[k]
            print(f"     RSS at {label:>5} of the campaign ({t:6.0f} s): client {client:6.1f} MB, "
                  f"workers " + ", ".join(f"{w:.1f}" for w in workers[:2]) + " MB")
        peak_c = max(s[1] for s in self.samples)
        peak_w = max((max(s[2][:2]) for s in self.samples if s[2]), default=0.0)
        print(f"     peak RSS sampled: client {peak_c:.1f} MB, a worker {peak_w:.1f} MB")


def _cpu() -> float:
    return time.process_time()


def _instant(spec, base):
    """A run that does nothing: the campaign machinery alone."""
    return {"index": spec.index, "status": "ok", "error": "", "warnings": [],
            "outputs": {f"y{k}": float(k) for k in range(60)}, "run_s": 1e-5, "cpu_s": 0.0}


def machinery(tmp: Path, client, runs: int, run_cpu: float) -> None:
    """The cost of the campaign machinery per run and per Dask task, with runs that do nothing
    (60 outputs each, as a run of the paper's chain has): one run a task, then batched."""
    camp = mc.load_campaign(scale_campaign(tmp, runs))
    got = {}
    for chunk in (1, None):
        cpu0, me0 = client.run(_cpu), time.process_time()
        t0 = time.perf_counter()
        r = mc.execute_campaign(camp, tmp / f"machinery_{chunk}", client=client, runner=_instant,
                                chunk=chunk, figures=False)
        wall = time.perf_counter() - t0
        cpu1, me = client.run(_cpu), time.process_time() - me0
        workers = sum(cpu1[w] - cpu0[w] for w in cpu1)
        got[chunk] = (r.tasks, workers + me)
        print(f"   machinery alone, {'one run a task' if chunk else 'batched'}: {runs} runs in "
              f"{r.tasks} tasks, {wall:.1f} s; CPU a run: client + scheduler "
              f"{me / runs * 1e3:.3f} ms, workers {workers / runs * 1e3:.3f} ms")
    (t1, c1), (tb, cb) = got[1], got[None]
    per_task = (c1 - cb) / max(1, t1 - tb)
    per_run = (cb - tb * per_task) / runs
    print(f"     Dask's cost per task {per_task * 1e3:.2f} ms CPU; the bookkeeping (manifest, "
          f"table) {per_run * 1e3:.3f} ms a run; with batched tasks of {runs // max(1, tb)} "
          f"runs of {run_cpu * 1e3:.2f} ms, the scheduler's share is "
          f"{per_task / (runs / max(1, tb) * run_cpu) * 100:.2f} % and the bookkeeping's "
          f"{per_run / run_cpu * 100:.1f} %")


def machinery_memory(tmp: Path, client, runs: int) -> None:
    """Resident memory through a campaign of ``runs`` runs that do nothing: the campaign
    machinery's own (client, scheduler, workers)."""
    camp = mc.load_campaign(scale_campaign(tmp, runs))
    t0 = time.perf_counter()
    with _Sampler(every=1.0) as sampler:
        mc.execute_campaign(camp, tmp / "machinery_memory", client=client, runner=_instant,
                            figures=False)
    print(f"   machinery alone, {runs} runs that do nothing: {time.perf_counter() - t0:.1f} s")
    sampler.report()


def scale_run(tmp: Path, runs: int, loop_runs: int) -> Path:
    from gimbalkit import mc_dask

    camp = mc.load_campaign(scale_campaign(tmp, runs))
    rate_loop, cpu_run, growth = plain_loop(camp, loop_runs)
    print(f"   plain loop of run_one in one process ({loop_runs} runs): {rate_loop:.1f} runs/s, "
          f"{cpu_run * 1e3:.2f} ms CPU a run; its resident memory grows {growth / 1e3:.1f} kB "
          "a run (the scenario's own, no campaign involved)")
    cluster, client = mc_dask.start_local(2)
    try:
        warm = mc.load_campaign(scale_campaign(tmp, 20))
        mc.execute_campaign(warm, tmp / "warm", client=client, figures=False)
        machinery(tmp, client, min(runs, 5000), cpu_run)
        machinery_memory(tmp, client, runs)
        cpu0, me0 = client.run(_cpu), time.process_time()
        t0 = time.perf_counter()
        with _Sampler() as sampler:
            report = mc.execute_campaign(camp, tmp / "scale", client=client)
        wall = time.perf_counter() - t0
        cpu1, me = client.run(_cpu), time.process_time() - me0
    finally:
        mc_dask.close_quietly([client, cluster], local=True)
    assert report.failed == 0, report.summary
    workers_cpu = sum(cpu1[w] - cpu0[w] for w in cpu1)
    useful = report.run_cpu_s  # CPU inside run_one on the workers
    print(f"   campaign of {runs} runs, 2 workers: {wall:.1f} s, {runs / wall:.1f} runs/s "
          f"({runs / wall / rate_loop:.2f}x the plain loop; cores obtained by the workers "
          f"{workers_cpu / wall:.2f})")
    print(f"     CPU: workers {workers_cpu:.1f} s, client + scheduler {me:.1f} s, inside the runs "
          f"{useful:.1f} s ({useful / runs * 1e3:.2f} ms a run; {cpu_run * 1e3:.2f} ms in the "
          "plain loop): the campaign machinery costs "
          f"{(workers_cpu + me - useful) / useful * 100:.1f} % of the runs' CPU "
          f"(workers {(workers_cpu - useful) / useful * 100:.1f} %, client "
          f"{me / useful * 100:.1f} %)")
    print(f"     per core obtained: {runs / workers_cpu:.1f} runs per worker-CPU-second against "
          f"{1 / cpu_run:.1f} in the plain loop")
    sampler.report()
    return tmp / "scale"


def scale_resume(tmp: Path, runs: int, reference: Path, kill_at: float) -> None:
    """The command line, killed (SIGKILL, no cleanup) once ``kill_at`` of the runs are
    recorded, then resumed: the table must be the uninterrupted one, byte for byte."""
    import signal
    import subprocess

    from gimbalkit.campaign import load_campaign
    from gimbalkit.mc_manifest import scan_manifest

    p = scale_campaign(tmp, runs)
    out = tmp / "killed"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(ROOT / "python")] + [x for x in os.environ.get("PYTHONPATH", "").split(os.pathsep)
                                  if x]))
    cmd = [sys.executable, "-m", "gimbalkit", "mc", str(p), "--out", str(out), "--workers", "2",
           "--quiet"]
    proc = subprocess.Popen(cmd, env=env, start_new_session=True)
    target = int(kill_at * runs)
    while proc.poll() is None:
        time.sleep(1.0)
        m = out / "manifest.jsonl"
        if m.exists() and m.stat().st_size > 0 and _records(m) >= target:
            break
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    left = sorted(x for x in os.listdir(out))
    done = _records(out / "manifest.jsonl")
    camp = load_campaign(p)
    t0 = time.perf_counter()
    scan = scan_manifest(out / "manifest.jsonl", camp)
    scan_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    rc = subprocess.call(cmd + ["--resume"], env=env)
    resume_s = time.perf_counter() - t0
    same = (out / "runs.parquet").read_bytes() == (reference / "runs.parquet").read_bytes()
    print(f"   killed at {done} of {runs} runs recorded (left in the folder: {', '.join(left)}; "
          f"no runs.parquet: {'runs.parquet' not in left}); manifest checked line by line in "
          f"{scan_s:.1f} s ({scan.done} runs); resumed in {resume_s:.1f} s, exit status {rc}; "
          f"runs.parquet identical to the uninterrupted campaign's, byte for byte: {same}")


def _records(manifest: Path) -> int:
    with open(manifest, "rb") as f:
        return sum(1 for line in f if line.startswith(b'{"index"'))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=40, help="runs of each timed campaign")
    ap.add_argument("--overhead-runs", type=int, default=10)
    ap.add_argument("--parts", default="overhead,scaling,basilisk",
                    help="comma-separated parts to run: overhead, scaling, basilisk, scale "
                         "(default: the first three)")
    ap.add_argument("--scale-runs", type=int, default=100_000,
                    help="runs of the scale campaign (default 100000: tens of minutes)")
    ap.add_argument("--loop-runs", type=int, default=2000,
                    help="runs of the plain loop the scale campaign is compared with")
    ap.add_argument("--kill-at", type=float, default=0.3,
                    help="fraction of the scale campaign's runs after which it is killed "
                         "and resumed (0: no resume test)")
    args = ap.parse_args()
    parts = set(args.parts.split(","))
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} "
          "(shared: other jobs run beside this one)")
    tmp = Path(tempfile.mkdtemp(prefix="bench_mc_"))
    try:
        if "scale" in parts:
            print(f"4. scale: {args.scale_runs} runs of 0.2 s of the paper's chain")
            reference = scale_run(tmp, args.scale_runs, args.loop_runs)
            if args.kill_at > 0:
                scale_resume(tmp, args.scale_runs, reference, args.kill_at)
        if "overhead" in parts:
            overhead(tmp, args.overhead_runs)
        if not parts & {"scaling", "basilisk"}:
            return 0
        print(f"2. scaling ({args.runs} runs of the paper's scenario, table noise on)")
        r1 = rate(tmp, args.runs, 1)
        r2 = rate(tmp, args.runs, 2)
        print(f"   2 workers / 1 worker: {r2 / r1:.2f}x the runs per second")
        if "basilisk" not in parts:
            return 0
        print(f"3. Basilisk's Controller, {args.runs} runs, 2 processes")
        try:
            import Basilisk.utilities.MonteCarlo.Controller  # noqa: F401
        except ImportError as exc:
            print(f"   Basilisk is not importable ({exc}): skipped")
            return 0
        rg = controller_rate(tmp, args.runs, 2, _execute_gimbalkit)
        print(f"   (a) Controller + gimbalkit engine: {rg:.2f} runs/s; gimbalkit mc (2 workers) "
              f"is {r2 / rg:.2f}x that")
        try:
            import gimbalkit_bsk  # noqa: F401
        except ImportError as exc:
            print(f"   (b) gimbalkit_bsk is not importable ({exc}): Controller + Basilisk "
                  "modules skipped (pip install ./swig installs it)")
            return 0
        rb = controller_rate(tmp, args.runs, 2, _execute_basilisk)
        print(f"   (b) Controller + Basilisk spacecraft and gimbalkit_bsk modules: {rb:.2f} "
              f"runs/s; gimbalkit mc (2 workers) is {r2 / rb:.2f}x that")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
