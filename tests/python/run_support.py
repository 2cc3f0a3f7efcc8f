"""Shared by the scenario tests: a run through the command line and its states.csv read back."""
from pathlib import Path

import numpy as np

from gimbalkit.cli import main


def cli_run(config: Path, out: Path) -> tuple[list[str], dict[str, np.ndarray]]:
    """`gimbalkit run config --out out --quiet` (asserting exit 0); the header of states.csv and
    its columns by name."""
    assert main(["run", str(config), "--out", str(out), "--quiet"]) == 0
    csv = out / "states.csv"
    header = csv.read_text().splitlines()[0].split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    return header, {name: data[:, i] for i, name in enumerate(header)}
