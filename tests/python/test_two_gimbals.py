"""The shipped two-gimbal example (issue 23, scenarios/twoGimbaledThrusters.toml): two gimbaled
thrusters, one on the hub (step geodesic), one on a fixed boom (table kinematics, both motors at
once), and two arrays on drives: every body's columns, momentum and the energy balance, and each
gimbal's motion against its own run with every other body still."""
import re
from pathlib import Path

import numpy as np
import pytest

from gimbalkit.cli import main
from gimbalkit.config import load_config
from gimbalkit.scenario import run_scenario

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "scenarios" / "twoGimbaledThrusters.toml"

kTolMomentum = 1e-11  # relative to the momentum the bodies exchange with the hub
kTolEnergy = 1e-10    # energy balance residual relative to the energies taking part


def variant(tmp_path: Path, name: str, **changes) -> Path:
    """The example with `key = value` lines replaced (regex on the line's start)."""
    text = EXAMPLE.read_text()
    for pattern, new in changes.values():
        text, n = re.subn(pattern, new, text, flags=re.M)
        assert n >= 1, pattern
    p = tmp_path / name
    p.write_text(text)
    return p


def energy_scale(d):
    return float(np.max(d["rotKineticEnergy_J"] + d["orbKineticEnergy_J"]))


def test_every_body_has_its_columns_and_the_energy_balances(tmp_path):
    r = run_scenario(EXAMPLE, tmp_path / "out", plots=True)
    d = r.data
    assert [g.name for g in r.gimbals] == ["hub_gimbal", "boom_gimbal"]
    # Each gimbal ends where its commands take it (0.5 deg steps).
    assert d["hub_gimbal_motor1_theta_deg"][-1] == pytest.approx(10.0, abs=1e-9)
    assert d["hub_gimbal_motor2_theta_deg"][-1] == pytest.approx(6.0, abs=1e-9)
    assert d["boom_gimbal_motor1_theta_deg"][-1] == pytest.approx(22.0, abs=1e-9)
    assert d["boom_gimbal_motor2_theta_deg"][-1] == pytest.approx(28.0, abs=1e-9)
    assert d["array_plus_y_theta_deg"][-1] == pytest.approx(300 * 1.8 / 50.0, abs=1e-9)
    # The arrays start between the profiler's ticks, exactly then: still on the row before,
    # moving on the row after.
    t = d["time_s"]
    for name, start in (("array_plus_y", 1.3456789), ("array_minus_y", 2.7123457)):
        assert np.all(d[f"{name}_theta_deg"][t < start] == 0.0)
        assert np.all(d[f"{name}_theta_deg"][(t > start) & (t < start + 1.0)] != 0.0)
    for g in ("hub_gimbal", "boom_gimbal"):
        for k in (1, 2):
            assert np.max(np.abs(d[f"{g}_motor{k}_torque_Nm"])) > 1e-3
        assert (tmp_path / "out" / f"fig9a_tip_tilt_{g}.png").is_file()
    # Thrust on: the momenta change; the energy balance holds to round-off.
    assert r.max_drift["P_N"] > 1.0
    assert np.max(np.abs(d["energy_balance_residual_J"])) <= kTolEnergy * energy_scale(d)
    assert np.max(np.abs(d["actuator_work_J"])) > 1e-5


def test_without_thrust_momentum_is_conserved(tmp_path):
    p = variant(tmp_path, "free.toml", thrust=(r"^thrust_N = .*$", "thrust_N = 0.0"))
    r = run_scenario(p, None, plots=False)
    d = r.data
    inertia = np.diag([900.0, 800.0, 600.0])
    w = np.column_stack([d[f"omega_BN_B_{i}"] for i in (1, 2, 3)])
    exchanged = float(np.max(np.linalg.norm((w - w[0]) @ inertia.T, axis=1)))
    assert exchanged > 1e-3
    assert r.max_drift["H_N"] <= kTolMomentum * exchanged
    v = np.column_stack([d[f"v_BN_N_{i}"] for i in (1, 2, 3)])
    assert r.max_drift["P_N"] <= kTolMomentum * 800.0 * float(np.max(np.linalg.norm(v, axis=1)))
    assert np.max(np.abs(d["energy_balance_residual_J"])) <= kTolEnergy * energy_scale(d)


KINEMATICS = ("motor1_theta_deg", "motor2_theta_deg", "motor1_thetaDot_deg_s", "tip_deg",
              "tilt_deg", "sigma_PM_1", "sigma_PM_2", "sigma_PM_3", "omega_PM_P_1",
              "omegaPrime_PM_P_3")


@pytest.mark.parametrize("gimbal, others", [
    ("hub_gimbal", [(r"^steps = \[24, 16\]", "steps = [0, 0]")]),
    ("boom_gimbal", [(r"^steps = \[20, 12\]", "steps = [0, 0]")]),
])
def test_each_gimbal_moves_as_in_its_own_run(tmp_path, gimbal, others):
    """A gimbal's motion is its own: the same columns, bit for bit, when every other body stays
    still (its torques then differ, the hub moving differently)."""
    still = others + [(r"^steps = 300$", "steps = 0"), (r"^steps = -300$", "steps = 0")]
    p = variant(tmp_path, "alone.toml", **{f"k{i}": c for i, c in enumerate(still)})
    alone = run_scenario(p, None, plots=False).data
    both = run_scenario(EXAMPLE, None, plots=False).data
    n = min(len(alone["time_s"]), len(both["time_s"]))
    for c in KINEMATICS:
        np.testing.assert_array_equal(both[f"{gimbal}_{c}"][:n], alone[f"{gimbal}_{c}"][:n],
                                      err_msg=c)
    assert np.max(np.abs(both[f"{gimbal}_motor1_torque_Nm"][:n]
                         - alone[f"{gimbal}_motor1_torque_Nm"][:n])) > 0.0


def test_the_documented_command_runs(tmp_path, capsys):
    out = tmp_path / "out_two_gimbals"
    assert main(["run", str(EXAMPLE), "--out", str(out), "--no-plots"]) == 0
    text = capsys.readouterr().out
    assert "gimbal 'hub_gimbal': steps 20 / 12" in text
    assert "gimbal 'boom_gimbal': steps 24 / 16" in text
    assert "body array_plus_y (single axis): peak hinge torque" in text
    assert (out / "events.csv").is_file() and len(load_config(EXAMPLE).bodies) == 5
