#!/usr/bin/env python
"""Mutation check of the physics core: does a C++ test fail for each listed single-line mutant?

Each mutant replaces one snippet (which must occur exactly once in its file) by a wrong one. The
script copies the working tree (tracked and untracked, not ignored files) into a scratch folder,
builds the C++ tests there once, then for each mutant: applies it in the copy, rebuilds
incrementally, runs ctest, restores the file. A mutant is killed when the build or a test fails
(or a test times out), survived when every test passes. The user's files are never touched.

Not part of the test command (about 5 minutes on an idle two-core machine with a warm scratch
build, 22 on a loaded one; the first build adds about 8). tests/python/test_mutation_list.py
checks that every snippet still occurs exactly once, so the list cannot rot silently.

Usage: python scripts/mutation_check.py [--scratch DIR] [-j N] [--only NAME ...] [--list]
Exit status: 0 when every mutant is killed, 1 when any survived, 2 on a setup error.
"""
from __future__ import annotations

import argparse
import filecmp
import os
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


@dataclass(frozen=True)
class Mutant:
    name: str
    path: str  #: relative to the repository root
    original: str  #: occurs exactly once in the file
    replacement: str
    description: str


MUTANTS = (
    # ---- the five of issue 27
    Mutant("torque-power", "src/dynamics/hub_dynamics.cpp",
           "externalPower = (dcm_NB.transpose() * in.force_N + in.force_B).dot(v_BN_B) + "
           "in.torque_B.dot(w);",
           "externalPower = (dcm_NB.transpose() * in.force_N + in.force_B).dot(v_BN_B);",
           "the external torque's power torque_B . omega left out of the energy balance"),
    Mutant("thrust-power-translation", "src/dynamics/hub_dynamics.cpp",
           "loadPower0 += Fthr.dot(b0.rPrime_PB_B + b0.omega_PB_B.cross(rThr - b0.r_PB_B));",
           "loadPower0 += Fthr.dot(b0.rPrime_PB_B);",
           "a thruster on the rotating body of a tree of one: its point's velocity (in the "
           "joint's power) from the body's translation only"),
    Mutant("thrust-power-leaf-translation", "src/dynamics/hub_dynamics.cpp",
           "power[bi] -= Fthr.dot(b.rPrime_PB_B + b.omega_PB_B.cross(rThr - b.r_PB_B));",
           "power[bi] -= Fthr.dot(b.rPrime_PB_B);",
           "the same for a leaf body on the hub in a larger tree"),
    Mutant("thrust-power-load-translation", "src/dynamics/hub_dynamics.cpp",
           "v += b.rPrime_PB_B + b.omega_PB_B.cross(rThr - b.r_PB_B);",
           "v += b.rPrime_PB_B;",
           "the same in the thrusters' own power (thrustPower)"),
    Mutant("jump-dv-accumulator", "src/dynamics/hub_step.cpp",
           "dvAccum_BN_B += dv_B;  // the B point's non-conservative Delta-V",
           "// dvAccum_BN_B += dv_B;",
           "a velocity jump not added to TotalAccumDV_BN_B"),
    Mutant("simultaneous-waits-for-motor-1", "src/modules/step_controller.cpp",
           "state_.waitUntil = std::max(ends[0], ends[1]);",
           "state_.waitUntil = ends[0];",
           "the simultaneous controller waits for motor 1 only"),
    Mutant("simultaneous-plan-swapped", "src/modules/step_controller.cpp",
           "findTableLimitViolation(*configUsed_.table, planned[0], planned[1],",
           "findTableLimitViolation(*configUsed_.table, planned[1], planned[0],",
           "the simultaneous plan check with the motors swapped"),
    # ---- dynamics
    Mutant("joint-force-power", "src/dynamics/hub_dynamics.cpp",
           "power[i] = force[i].dot(b.rPrime_PM_B) + torque[i].dot(b.omega_PM_B);",
           "power[i] = torque[i].dot(b.omega_PM_B);",
           "a joint's power without its force's part (sliding joints)"),
    Mutant("dv-accumulator-gravity", "src/dynamics/hub_step.cpp",
           "d.segment<3>(18) = a.rDDot_BN_B - a.forceGravity_B * c.invMSc;",
           "d.segment<3>(18) = a.rDDot_BN_B;",
           "gravity counted in B's non-conservative Delta-V"),
    Mutant("jump-rate-sign", "src/dynamics/hub_step.cpp",
           "omega_BN_B += dw_B;",
           "omega_BN_B -= dw_B;",
           "the hub's rate jumps the wrong way"),
    Mutant("jump-velocity-lever", "src/dynamics/velocity_jump.cpp",
           "j.dv_BN_B = R27 / mSc + c_B.cross(j.dOmega_BN_B);",
           "j.dv_BN_B = R27 / mSc - c_B.cross(j.dOmega_BN_B);",
           "the Basilisk-side jump of v_BN with the lever arm's sign flipped"),
    Mutant("nonconservative-accel-gravity", "src/dynamics/hub_outputs.cpp",
           "o.nonConservativeAccelpntB_B = o.accel.rDDot_BN_B - o.accel.forceGravity_B / mSc_;",
           "o.nonConservativeAccelpntB_B = o.accel.rDDot_BN_B;",
           "nonConservativeAccelpntB_B with gravity in it"),
    Mutant("rk4-weights", "src/dynamics/rk4.h",
           "{{1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0}}",
           "{{1.0 / 6.0, 1.0 / 3.0, 1.0 / 6.0, 1.0 / 3.0}}",
           "RK4's weights of stages 3 and 4 swapped (consistent, no longer fourth order)"),
    # ---- math
    Mutant("mrp-shadow-sign", "src/math/attitude.cpp",
           "return -sigma / s2;",
           "return sigma / s2;",
           "the MRP shadow set without its minus sign"),
    Mutant("bang-bang-switch-late", "src/math/bang_bang.cpp",
           "const double ts = 0.5 * (t0 + tf);",
           "const double ts = 0.5 * (t0 + tf) + 1e-6 * (tf - t0);",
           "a bang-bang segment switching from +a to -a slightly after half time"),
    Mutant("spline-diagonal", "src/math/cubic_spline.cpp",
           "b[k] = 2.0 * (h_[k - 1] + h_[k]);",
           "b[k] = 2.0 * h_[k - 1] + h_[k];",
           "the cubic spline's tridiagonal system with a wrong diagonal"),
    # ---- stepper
    Mutant("stepper-pending-position", "src/profiles/stepper_profile.cpp",
           "r.b.positionStart = r.a.positionStart + signA * m.stepsRemaining;",
           "r.b.positionStart = r.a.positionStart;",
           "a motor's pending steps counted from where its current command started"),
    # ---- bodies at rest (kinematics reuse, stage powers)
    Mutant("rest-reuse-ignores-parent", "src/dynamics/hub_dynamics.cpp",
           "return b.rest.valid && (parent == nullptr || parent->rest.hit) && restsExactly(p) &&",
           "return b.rest.valid && restsExactly(p) &&",
           "a body at rest reused although its parent moved"),
    Mutant("still-ignores-ancestors", "src/dynamics/hub_dynamics.cpp",
           "rest.still = rest.valid && (q == nullptr || q->rest.still);",
           "rest.still = rest.valid;",
           "a body at rest on a moving parent skipped in the stage joint powers"),
    Mutant("segment-rest-any-segment", "src/dynamics/prescribed_motion.cpp",
           "if (past && restSegment_ != k) {",
           "if (past && restSegment_ == static_cast<std::size_t>(-1)) {",
           "a segment source reusing the rest state of an earlier segment"),
    # ---- a step's end motion carried to the next step (HubPropagator::propagate)
    Mutant("carry-left-limit", "src/dynamics/hub_step.cpp",
           "continues && !inner && !endedAtBreakpoint && ws.end.t == t0 && "
           "ws.end.side == Limit::kLeft;",
           "continues && ws.end.t == t0 && ws.end.side == Limit::kLeft;",
           "the left limit carried across a breakpoint at a step end (the jump's right side "
           "lost)"),
    Mutant("carry-always", "src/dynamics/hub_step.cpp",
           "std::exchange(ws.continues, false) && exact && options.splitAtBreakpoints;",
           "exact && options.splitAtBreakpoints;",
           "a step's end motion carried into a step with other sources"),
)


def check_snippets(root: Path = ROOT) -> list[str]:
    """Problems with the list: a snippet not found exactly once, a duplicate name."""
    problems = []
    names = [m.name for m in MUTANTS]
    problems += [f"mutant name {n!r} is used twice" for n in set(names) if names.count(n) > 1]
    for m in MUTANTS:
        path = root / m.path
        if not path.is_file():
            problems.append(f"{m.name}: {m.path} does not exist")
            continue
        n = path.read_text(encoding="utf-8").count(m.original)
        if n != 1:
            problems.append(f"{m.name}: the snippet occurs {n} times in {m.path}, expected once: "
                            f"{m.original!r}")
        if m.original == m.replacement:
            problems.append(f"{m.name}: the replacement equals the original")
    return problems


def sync_tree(src: Path, dst: Path) -> None:
    """Copy the working tree's files (git ls-files: tracked and untracked, not ignored) into dst,
    only those whose content differs (unchanged files keep their times: builds stay
    incremental); files gone from the tree are removed from dst's list of sources."""
    out = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=src,
                         check=True, capture_output=True).stdout.decode()
    files = [f for f in out.split("\0") if f and (src / f).is_file()]
    for f in files:
        s, d = src / f, dst / f
        if d.is_file() and filecmp.cmp(s, d, shallow=False):
            continue
        d.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(s, d)
    listed = dst / ".mutation-files"
    old = set(listed.read_text().split("\0")) if listed.exists() else set()
    for f in old - set(files):
        if f and (dst / f).is_file():
            (dst / f).unlink()
    listed.write_text("\0".join(files))


def run(cmd: list[str], cwd: Path, log: Path, timeout: float | None = None) -> bool:
    """True when cmd exits 0 (output to log); a timeout counts as a failure."""
    with open(log, "w") as f:
        try:
            return subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT,
                                  timeout=timeout).returncode == 0
        except subprocess.TimeoutExpired:
            f.write(f"\n[mutation_check] timed out after {timeout} s\n")
            return False


def configure(scratch: Path, build: Path) -> None:
    if (build / "build.ninja").exists():
        return
    cmeel = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix"  # as scripts/dev_build.sh
    cmd = ["cmake", "-S", str(scratch), "-B", str(build), "-G", "Ninja",
           "-DCMAKE_BUILD_TYPE=Release", "-DGK_BUILD_TESTS=ON", "-DGK_BUILD_PYTHON=OFF",
           f"-DCMAKE_PREFIX_PATH={cmeel}"]
    if not run(cmd, scratch, build.parent / "configure.log"):
        raise SystemExit(f"mutation_check: cmake configure failed, see "
                         f"{build.parent / 'configure.log'}")


def build_and_test(build: Path, jobs: int, log: Path) -> tuple[str, float]:
    """'build-failed', 'tests-failed' or 'passed', and the seconds it took."""
    t0 = time.monotonic()
    if not run(["cmake", "--build", str(build), "-j", str(jobs)], build, log.with_suffix(".build")):
        return "build-failed", time.monotonic() - t0
    ok = run(["ctest", "--test-dir", str(build), "-j", str(jobs), "--stop-on-failure",
              "--timeout", "600", "--output-on-failure"], build, log)
    return ("passed" if ok else "tests-failed"), time.monotonic() - t0


def check_mutant(m: Mutant, scratch: Path, build: Path, jobs: int, logs: Path) -> str:
    path = scratch / m.path
    text = path.read_text(encoding="utf-8")
    if text.count(m.original) != 1:
        print(f"  stale    {m.name}: its snippet is not once in {m.path}", flush=True)
        return "stale"
    path.write_text(text.replace(m.original, m.replacement), encoding="utf-8")
    try:
        outcome, seconds = build_and_test(build, jobs, logs / f"{m.name}.log")
    finally:
        path.write_text(text, encoding="utf-8")
    verdict = "survived" if outcome == "passed" else "killed"
    print(f"  {verdict:8s} {m.name:32s} {seconds:6.0f} s  ({outcome}) {m.description}",
          flush=True)
    return verdict


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scratch", type=Path,
                        default=Path(tempfile.gettempdir()) / "gimbalkit-mutation",
                        help="scratch copy of the tree and its build (kept between runs: "
                             "the next run builds incrementally); default %(default)s")
    parser.add_argument("-j", "--jobs", type=int, default=2)
    parser.add_argument("--only", action="append", help="run only these mutants (by name)")
    parser.add_argument("--list", action="store_true", help="list the mutants and exit")
    args = parser.parse_args()
    if args.list:
        for m in MUTANTS:
            print(f"{m.name:32s} {m.path}: {m.description}")
        return 0
    problems = check_snippets()
    if problems:
        print("mutation_check: the list is stale:\n  " + "\n  ".join(problems), file=sys.stderr)
        return 2
    chosen = [m for m in MUTANTS if not args.only or m.name in args.only]
    scratch = args.scratch.resolve()
    if scratch == ROOT or (ROOT in scratch.parents and ROOT / "build" not in scratch.parents):
        print(f"mutation_check: the scratch folder {scratch} is inside the tree", file=sys.stderr)
        return 2
    tree, build, logs = scratch / "tree", scratch / "build", scratch / "logs"
    for d in (tree, logs):
        d.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    sync_tree(ROOT, tree)
    configure(tree, build)
    print(f"mutation_check: {len(chosen)} mutants, scratch {scratch}", flush=True)
    outcome, seconds = build_and_test(build, args.jobs, logs / "baseline.log")
    if outcome != "passed":
        print(f"mutation_check: the unmutated tree does not pass ({outcome}); see "
              f"{logs / 'baseline.log'}", file=sys.stderr)
        return 2
    print(f"  baseline passes ({seconds:.0f} s)", flush=True)
    verdicts = {m.name: check_mutant(m, tree, build, args.jobs, logs) for m in chosen}
    survived = [n for n, v in verdicts.items() if v != "killed"]
    killed = len(chosen) - len(survived)
    print(f"mutation_check: {killed} of {len(chosen)} killed "
          f"({100.0 * killed / max(1, len(chosen)):.0f} %) in {time.monotonic() - t0:.0f} s"
          + (f"; survived: {', '.join(survived)}" if survived else ""))
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main())
