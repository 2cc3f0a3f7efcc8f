"""Monte Carlo benchmark (not a test): per-run overhead, worker scaling, and Basilisk's Controller.

    GIMBALKIT_BUILD_DIR=build/<name> PYTHONPATH=python python benchmarks/bench_mc.py [--runs N]

1. Per-run overhead: ``gimbalkit.mc.run_one`` on the paper's scenario (keep = "final") in this
   process, split into the simulation loop (``ScenarioResult.wall_time_s``) and everything else
   (config, chain build, table noise, columns, outputs); the target is overhead <= 25 % of the loop.
2. Scaling: the same campaign on a LocalCluster of 1 and of 2 worker processes (started and
   warmed up before the clock starts), runs per second of each; the target is >= 1.7x on 2 cores.
3. Basilisk's ``Controller`` (Basilisk.utilities.MonteCarlo) running the same number of runs with
   the same thread count: (a) with gimbalkit's engine in its execution function (the campaign
   machinery alone differs), and (b) with Basilisk's spacecraft and the gimbalkit_bsk modules
   (scenarios/scenarioBasiliskGimbal.py), when that extension is importable. Reported as ratios.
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

PAPER = ROOT / "scenarios" / "gimbalThrusterPointing.toml"
CAMPAIGN = """[campaign]
base = "{base}"
runs = {runs}
seed = 1
keep = "final"
[[disperse]]
key = "hub.mass_kg"
dist = "normal"
std = 20.0
[[disperse]]
key = "platform.r_PcP_P_m"
dist = "uniform"
low = [-0.01, -0.01, 0.28]
high = [0.01, 0.01, 0.32]
{noise}"""
NOISE = '[[disperse]]\nkey = "gimbal.table_noise_deg"\ndist = "normal"\nstd = 0.01\n'


def campaign(tmp: Path, runs: int, noise: bool) -> mc.Campaign:
    p = tmp / f"bench_{runs}_{int(noise)}.toml"
    p.write_text(CAMPAIGN.format(base=PAPER, runs=runs, noise=NOISE if noise else ""))
    return mc.load_campaign(p)


def overhead(tmp: Path, n: int) -> None:
    print("1. per-run overhead (in this process, paper scenario, keep = 'final')")
    for noise in (False, True):
        camp = campaign(tmp, n, noise)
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
        print(f"   table noise {'on ' if noise else 'off'}: loop median "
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


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=40, help="runs of each timed campaign")
    ap.add_argument("--overhead-runs", type=int, default=10)
    ap.add_argument("--parts", default="overhead,scaling,basilisk",
                    help="comma-separated parts to run (default: all three)")
    args = ap.parse_args()
    parts = set(args.parts.split(","))
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} "
          "(shared: other jobs run beside this one)")
    tmp = Path(tempfile.mkdtemp(prefix="bench_mc_"))
    try:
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
