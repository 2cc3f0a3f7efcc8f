"""Loading time of big tree configs (not a test): a chain of N fixed bodies, N = 1 000, 5 000 and
10 000, each written to a temporary file and loaded with `gimbalkit.config.load_config` (TOML
parsing, every key's check, the tree's parents). Loading is linear in the bodies: the seconds
per 1 000 bodies stay flat.

Usage: PYTHONPATH=python python benchmarks/bench_config.py [--bodies 1000 5000 10000]
"""
import argparse
import os
import tempfile
import time

from gimbalkit.config import load_config

BODY = ('[[body]]\nname = "b{i}"\nparent = "{parent}"\nmass_kg = 1.0\n'
        "inertia_kg_m2 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\n"
        'drive = "fixed"\n')


def tree_text(n: int) -> str:
    return "\n".join(BODY.format(i=i, parent="hub" if i == 0 else f"b{i - 1}") for i in range(n))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bodies", type=int, nargs="+", default=[1000, 5000, 10000])
    args = ap.parse_args()
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    print("| bodies | load_config [s] | per 1 000 bodies [s] |")
    print("|---|---|---|")
    with tempfile.TemporaryDirectory() as d:
        for n in args.bodies:
            path = os.path.join(d, f"tree{n}.toml")
            with open(path, "w") as f:
                f.write(tree_text(n))
            t0 = time.perf_counter()
            cfg = load_config(path)
            dt = time.perf_counter() - t0
            assert len(cfg.bodies) == n
            print(f"| {n} | {dt:.2f} | {dt / n * 1000:.3f} |")


if __name__ == "__main__":
    main()
