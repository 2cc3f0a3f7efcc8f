"""The docs' runnable Python examples run as written (the README's has its own test)."""
import re
from pathlib import Path

import numpy as np
import pytest

DOCS = Path(__file__).resolve().parents[2] / "docs"


def _run_first_block(name):
    text = (DOCS / name).read_text()
    block = re.findall(r"```python\n(.*?)```", text, flags=re.S)[0]
    scope = {}
    exec(compile(block, str(DOCS / name), "exec"), scope)
    return scope


def test_dynamics_example_runs_on_the_list_of_bodies():
    scope = _run_first_block("dynamics.md")
    out = scope["out"]
    # the hub spins about z at 0.01 rad/s with no load: H_N is the hub's and the body's I omega
    assert out.H_N[2] == pytest.approx(6.01, rel=1e-12)
    assert len(out.bodies) == 1 and np.all(np.isfinite(out.bodies[0].mountTorque_B))


def test_framework_example_steps_the_motor():
    scope = _run_first_block("framework.md")
    theta, t_s = scope["theta"], scope["t_s"]
    assert t_s[-1] == pytest.approx(5.0)
    assert theta[-1] == pytest.approx(np.deg2rad(10.0), abs=1e-12)


def test_single_axis_example_wires_any_body():
    scope = _run_first_block("single_axis.md")
    hub, i = scope["hub"], scope["i"]
    assert i == 0 and hub.body(i).prescribedRotationProfileInMsg.isLinked()
