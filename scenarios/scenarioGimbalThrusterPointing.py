"""Gimbal thruster pointing (the paper's numerical simulation, Table 4, Figs. 7-10).

Two stepper motors, actuated one after the other by a StepController, drive a two-axis gimbal
through the shipped lookup table; the GimbalProfiler turns each motor step into the platform's
prescribed attitude, rate and acceleration, and SpacecraftHubDynamics integrates the hub carrying
the gimbaled platform (and, when thrust_N > 0, its thruster) with RK4, exactly coupled.

This script and ``gimbalkit run`` share one implementation (gimbalkit.scenario). Run it as
``python scenarios/scenarioGimbalThrusterPointing.py [--out DIR] [--no-plots] [--config FILE]``:
it prints the run's summary, writes the outputs to DIR with ``--out`` and otherwise shows the
figures (when there is a display); or call ``run(show_plots=False, out_dir=...)``.
"""
from __future__ import annotations

import os
from typing import Optional

from gimbalkit.script import run_config

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gimbalThrusterPointing.toml")


def run(show_plots: bool = False, out_dir: Optional[str] = None, config: Optional[str] = CONFIG):
    """Run the scenario; returns ``(data, figures)``: the states.csv columns as numpy arrays and
    the matplotlib figures by name (written as PNG files, with states.csv and
    config.resolved.toml, when ``out_dir`` is given)."""
    return run_config(config, out_dir, show_plots)


if __name__ == "__main__":
    from gimbalkit.script import scenario_main

    raise SystemExit(scenario_main(__doc__, CONFIG, name="scenarioGimbalThrusterPointing"))
