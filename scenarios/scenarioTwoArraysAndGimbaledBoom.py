"""Many mechanisms on one spacecraft (issue 13): two solar arrays on single-axis stepper drives on
the hub, and a fixed boom carrying the paper's gimbaled thruster platform at its tip
(scenarios/twoArraysAndGimbaledBoom.toml).

Each array's StepperMotor drives a SingleAxisProfiler (50:1 gear about the array's span); the
paper's StepController -> StepperMotor x2 -> GimbalProfiler chain drives the platform on the boom;
SpacecraftHubDynamics integrates the hub with the whole tree (bodies on bodies), exactly coupled,
and reports each body's joint reaction, actuator torque and power, the actuator work and the
energy balance residual.

This script and ``gimbalkit run scenarios/twoArraysAndGimbaledBoom.toml`` share one
implementation (gimbalkit.scenario). Run it as
``python scenarios/scenarioTwoArraysAndGimbaledBoom.py [--out DIR] [--no-plots] [--config FILE]``:
it prints the run's summary, writes the outputs to DIR with ``--out`` and otherwise shows the
figures (when there is a display); or call ``run(show_plots=False, out_dir=...)``.
"""
from __future__ import annotations

import os
from typing import Optional

from gimbalkit.script import run_config

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "twoArraysAndGimbaledBoom.toml")


def run(show_plots: bool = False, out_dir: Optional[str] = None, config: Optional[str] = CONFIG):
    """Run the scenario; returns ``(data, figures)``: the states.csv columns (the contract ones of
    the gimbal platform, then ``<body>_*`` for every body) as numpy arrays and the figures by name
    ("bodies": each body's motion and actuator torque, and the energy balance)."""
    return run_config(config, out_dir, show_plots)


if __name__ == "__main__":
    from gimbalkit.script import scenario_main

    raise SystemExit(scenario_main(__doc__, CONFIG, name="scenarioTwoArraysAndGimbaledBoom"))
