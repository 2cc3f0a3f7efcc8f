"""The Fig. 6 scenario (scenarios/scenarioStepperMotor.py) run headless into a temporary folder."""
import importlib.util
from pathlib import Path

import numpy as np
import pytest

SCENARIO = Path(__file__).resolve().parents[2] / "scenarios" / "scenarioStepperMotor.py"
TOL = 1e-12
TOL_TIME = 1e-9  # relative, sample spacing read from the recorder


def load_scenario():
    spec = importlib.util.spec_from_file_location("scenarioStepperMotor", SCENARIO)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_fig6_scenario(tmp_path):
    scenario = load_scenario()
    data, figures = scenario.run(show_plots=False, out_dir=str(tmp_path))
    png = tmp_path / (scenario.FIGURE_NAME + ".png")
    assert png.is_file() and png.stat().st_size > 10_000
    assert list(figures) == [scenario.FIGURE_NAME]

    t = data["time_s"]
    assert data["stepTime_s"] == 1.0  # Eq. 2 with Table 4's values
    np.testing.assert_allclose(np.diff(t), 0.01, rtol=TOL_TIME)
    th1, th2 = data["theta1_deg"], data["theta2_deg"]
    assert th1[-1] == pytest.approx(5.0, abs=TOL) and th2[-1] == pytest.approx(5.0, abs=TOL)
    # Sequential: motor 2 at rest until motor 1's last step ends at 10 s, then 10 s of motion.
    first = t <= 10.0 + 1e-9
    assert np.all(th2[first] == 0.0) and np.all(data["thetaDot2_deg_s"][first] == 0.0)
    assert th1[np.searchsorted(t, 10.0)] == pytest.approx(5.0, abs=TOL)
    moving2 = np.nonzero(data["thetaDot2_deg_s"])[0]
    assert t[moving2[0]] == pytest.approx(10.01) and t[moving2[-1]] == pytest.approx(19.99)
    # Bang-bang: accelerations are +-2 deg/s^2 or 0; peak rate 1 deg/s at each mid-step.
    for k in (1, 2):
        acc = data[f"thetaDDot{k}_deg_s2"]
        assert set(np.round(np.unique(acc), 12)) <= {-2.0, 0.0, 2.0}
        assert data[f"thetaDot{k}_deg_s"].max() == pytest.approx(1.0, abs=TOL)
        assert data[f"thetaDot{k}_deg_s"].min() >= 0.0
        assert data[f"stepCount{k}"][-1] == 10
    # Half a step in: 0.25 deg, at the switch (right-hand limit: decelerating).
    i = np.searchsorted(t, 0.5 - 1e-9)
    assert th1[i] == pytest.approx(0.25, abs=TOL)
    assert data["thetaDDot1_deg_s2"][i] == pytest.approx(-2.0, abs=TOL)
