"""Command line of gimbalkit: ``python -m gimbalkit`` or the ``gimbalkit`` console script."""
from __future__ import annotations

import argparse
import sys

import numpy as np


def _demo(_args: argparse.Namespace) -> int:
    """Slerp between two tip/tilt attitudes, printing the interpolated tip/tilt."""
    from . import _core

    tip0, tilt0, tip1, tilt1 = np.radians([25.0, 0.0, -25.0, 10.0])
    dcm0 = _core.euler2ToDcm(1, 2, tip0, tilt0)
    dcm1 = _core.euler2ToDcm(1, 2, tip1, tilt1)
    print("slerp between (tip, tilt) = (25, 0) deg and (-25, 10) deg, (1-2) sequence")
    print(f"{'u':>5} {'tip_deg':>12} {'tilt_deg':>12} {'sigma_PM':>40}")
    for u in np.linspace(0.0, 1.0, 11):
        dcm = _core.slerp(dcm0, dcm1, u)
        tip, tilt = np.degrees(_core.dcmToEuler2(1, 2, dcm))
        sigma = _core.dcmToMrp(dcm)
        print(f"{u:5.2f} {tip:12.6f} {tilt:12.6f}   [{sigma[0]: .6f} {sigma[1]: .6f} {sigma[2]: .6f}]")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="gimbalkit", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="print a slerp between two tip/tilt attitudes")
    demo.set_defaults(func=_demo)
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
