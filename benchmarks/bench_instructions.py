"""Instruction counts of the paper's run and of the two chains (not a test).

Runs each case under valgrind's callgrind and reports the instructions of
`Simulation::ExecuteSimulation` (inclusive): deterministic, so builds can be compared on a loaded
machine. Cases: the paper's default scenario (`scenarios/gimbalThrusterPointing.toml` through
`run_scenario`, 520 s), the four-body example (`scenarios/twoArraysAndGimbaledBoom.toml`) and the
two-gimbal example (`scenarios/twoGimbaledThrusters.toml`), each with its ratio to the paper's,
and bench_dynamics.py's whole chain over the first 256 s sequentially (step geodesic, segment
profile) and simultaneously (table kinematics), with their ratio.

Needs valgrind (`apt-get install valgrind`). Each case takes about a minute.

Usage: GIMBALKIT_BUILD_DIR=build/<dir> PYTHONPATH=python python benchmarks/bench_instructions.py
       [--case paper|four_body|two_gimbals|sequential|simultaneous ...]
"""
import argparse
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCENARIOS = {"paper": "gimbalThrusterPointing.toml", "four_body": "twoArraysAndGimbaledBoom.toml",
             "two_gimbals": "twoGimbaledThrusters.toml"}
CASES = (*SCENARIOS, "sequential", "simultaneous")

DRIVER = r"""
import sys, tempfile
sys.path.insert(0, {bench!r})
case = sys.argv[1]
if case in {scenarios!r}:
    from gimbalkit.scenario import run_scenario
    with tempfile.TemporaryDirectory() as d:
        run_scenario({root!r} + "/scenarios/" + {scenarios!r}[case], d, plots=False, quiet=True)
else:
    import bench_dynamics as bd
    import gimbalkit as gk
    sim, keep = bd.chain_sim(case, 256.0)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(gk.sec2nano(256.0))
    sim.ExecuteSimulation()
"""


def count(case, workdir):
    driver = pathlib.Path(workdir) / "driver.py"
    driver.write_text(DRIVER.format(bench=str(ROOT / "benchmarks"),
                                    root=str(ROOT), scenarios=SCENARIOS))
    out = pathlib.Path(workdir) / f"callgrind.{case}"
    run = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                          sys.executable, str(driver), case], capture_output=True, text=True,
                         env=os.environ.copy())
    if run.returncode != 0:
        raise RuntimeError(f"case {case} failed under valgrind:\n{run.stderr[-2000:]}")
    text = subprocess.run(["callgrind_annotate", "--inclusive=yes", str(out)], check=True,
                          capture_output=True, text=True).stdout
    # The outermost ExecuteSimulation (the Python API calls the overload with a stop poll);
    # callgrind_annotate lists the largest inclusive count first.
    for line in text.splitlines():
        if "Simulation::ExecuteSimulation(" in line:
            return int(re.match(r"\s*([\d,]+)", line).group(1).replace(",", ""))
    raise RuntimeError(f"case {case}: no Simulation::ExecuteSimulation in the profile")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", action="append", choices=CASES,
                        help="run only these cases (repeatable); default: all")
    args = parser.parse_args()
    if shutil.which("valgrind") is None or shutil.which("callgrind_annotate") is None:
        sys.exit("bench_instructions.py needs valgrind and callgrind_annotate on PATH "
                 "(apt-get install valgrind)")
    cases = args.case or list(CASES)
    with tempfile.TemporaryDirectory() as d:
        counts = {case: count(case, d) for case in cases}
    print("| case | instructions (ExecuteSimulation, inclusive) |")
    print("|---|---|")
    for case in cases:
        ratio = (f" ({counts[case] / counts['paper']:.2f}x paper)"
                 if case in SCENARIOS and case != "paper" and "paper" in counts else "")
        print(f"| {case} | {counts[case] / 1e6:.1f} M{ratio} |")
    if "sequential" in counts and "simultaneous" in counts:
        print(f"| ratio simultaneous / sequential | "
              f"{counts['simultaneous'] / counts['sequential']:.2f} |")


if __name__ == "__main__":
    main()
