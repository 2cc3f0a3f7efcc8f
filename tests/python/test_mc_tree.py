"""Campaigns over any spacecraft (issue 23): a tree of bodies as the base, dispersions of any
body's and thruster's keys by name, every body's final state and peak torques in the table."""
import re

import numpy as np
import pytest

pytest.importorskip("distributed")
pytest.importorskip("pyarrow")


import gimbalkit as gk  # noqa: E402
from gimbalkit import mc, mc_run  # noqa: E402
from gimbalkit.config import ConfigError, load_config  # noqa: E402
from gimbalkit.scenario import run_scenario  # noqa: E402
from mc_support import BASE, HEAD, TREE, client_fixture, write_campaign  # noqa: E402

TREE_CAMPAIGN = HEAD.format(base=TREE, runs=3, seed=11) + """
[[disperse]]
key = "body.array_plus_y.mass_kg"
dist = "normal"
std = 0.5

[[disperse]]
key = "body.array_plus_y.inertia_kg_m2[1][0]"
dist = "uniform"
low = -0.05
high = 0.05

[[disperse]]
key = "body.platform.motors.max_accel_deg_s2"
dist = "uniform"
low = 1.9
high = 2.1

[[disperse]]
key = "thruster.0.thrust_N"
dist = "uniform"
low = 0.4
high = 0.6

[[disperse]]
key = "body.boom.r_PcP_P_m"
dist = "normal"
std = 0.01

[[disperse]]
key = "gimbal.table_noise_deg"
dist = "normal"
std = 0.01
"""


client = client_fixture(2)


def test_a_tree_campaign_records_every_body_and_is_the_same_on_one_and_two_workers(tmp_path,
                                                                                  client):
    camp = mc.load_campaign(write_campaign(tmp_path, TREE_CAMPAIGN, base=None))
    assert camp.columns[:2] == ("body.array_plus_y.mass_kg",
                                "body.array_plus_y.inertia_kg_m2[0][1]")  # the upper triangle
    two = mc.run_campaign(camp, tmp_path / "two", client=client)
    one = mc.run_campaign(camp, tmp_path / "one", workers=1)
    assert two.column("status").to_pylist() == ["ok"] * 3, two.column("error").to_pylist()
    assert one.equals(two)
    assert (tmp_path / "one" / "runs.parquet").read_bytes() == \
        (tmp_path / "two" / "runs.parquet").read_bytes()  # row groups by index: the same file

    # run 1, run here with the same config and noisy table
    values = camp.values(1)
    cfg = mc.run_values(camp.base, values)
    assert cfg.bodies[0].mass_kg == values["body.array_plus_y.mass_kg"]
    assert cfg.bodies[0].inertia_kg_m2[1][0] == cfg.bodies[0].inertia_kg_m2[0][1] == \
        values["body.array_plus_y.inertia_kg_m2[0][1]"]
    assert cfg.bodies[3].motors.max_accel_deg_s2 == values["body.platform.motors.max_accel_deg_s2"]
    assert cfg.thrusters[0].thrust_N == values["thruster.0.thrust_N"]
    nominal = gk.LookupTable.fromFile(gk.defaultTablePath())
    res = run_scenario(cfg, None, plots=False,
                       table=mc_run._noisy_table(nominal, camp.table_noise_deg, camp.seed, 1))
    row = {name: two.column(name)[1].as_py() for name in two.column_names}
    for name, v in res.data.items():  # every column of the run's states, its last row
        assert row[name] == float(v[-1]), name
    torques = [c for c in res.data if c.endswith("_torque_Nm")]
    assert {"array_plus_y_actuator_torque_Nm", "array_plus_y_motor_torque_Nm",
            "platform_motor1_torque_Nm", "platform_motor2_torque_Nm"} <= set(torques)
    for name in torques:
        assert row[f"max_abs.{name}"] == float(np.max(np.abs(res.data[name]))), name
    assert row["max_abs.array_plus_y_actuator_torque_Nm"] > 0.0
    assert row["max_P_drift_kg_m_s"] == res.max_drift["P_N"]
    assert 0.0 < row["pointing_error_deg"] < 0.1  # the noise moves the end pointing a little
    assert "array_plus_y_theta_deg" in row and "boom_sigma_PM_1" in row
    assert "max_abs.platform_motor1_torque_Nm" in (tmp_path / "two" / "summary.txt").read_text()


def test_the_tree_keys_are_the_schemas_by_body_name():
    cfg = load_config(TREE)
    keys = cfg.dispersible()
    assert keys["body.boom.mass_kg"] == 20.0
    assert keys["body.array_minus_y.gear_ratio"] == 50.0
    assert keys["body.platform.motors.max_accel_deg_s2"] == 2.0
    assert keys["thruster.0.thrust_N"] == 0.5
    assert "body.boom.axis_M[0]" not in keys  # a fixed body has no hinge
    assert "body.array_plus_y.steps" not in keys  # whole numbers are not dispersed
    assert cfg.value("body.array_minus_y.mount_sigma[2]") == 1.0
    with pytest.raises(ConfigError, match=r'twoArraysAndGimbaledBoom.toml:\d+: \[\[body\]\] '
                                          r'"boom" mass_kg = -1.0 \(as dispersed\) is invalid'):
        cfg.with_values({"body.boom.mass_kg": -1.0})
    short = load_config(None)  # the shorthand's platform answers to its body name too
    assert short.value("body.platform.mount_position_m[2]") == short.platform.r_MB_B_m[2]
    assert short.with_values({"body.platform.mass_kg": 60.0}).platform.mass_kg == 60.0
    assert short.value("thruster.0.direction_P[2]") == 1.0


def _entry(key, dist="normal", rest="std = 0.1\n"):
    return f'\n[[disperse]]\nkey = "{key}"\ndist = "{dist}"\n{rest}'


BODIES = '"array_plus_y", "array_minus_y", "boom", "platform"'
TREE_ERRORS = [
    (_entry("body.array_plus_z.mass_kg"), f"no body 'array_plus_z': expected body.<name>.<key> "
                                          f"with a body of the base config ({BODIES})"),
    (_entry("body.boom.axis_M"), '[[body]] "boom" has no key axis_M'),
    (_entry("body.boom.motors.step_angle_deg"), "body 'boom' (drive = \"fixed\") has no "
                                                "sub-table 'motors'"),
    (_entry("thruster.1.thrust_N"), "no thruster '1': expected thruster.<index>.<key> with an "
                                    "index in [0, 1)"),
    (_entry("platform.mass_kg"), f"this config has no [platform] table (it has [[body]] or "
                                 f"[[thruster]] entries in its place): expected "
                                 f"body.<name>.<key> ({BODIES})"),
    (_entry("body.array_plus_y.steps"), "not a real-valued key"),
    (_entry("body.array_plus_y.inertia_kg_m2[0][1]") + _entry(
        "body.array_plus_y.inertia_kg_m2[1][0]"),
     "sets body.array_plus_y.inertia_kg_m2[0][1], which the entry at line 7 sets already"),
]


@pytest.mark.parametrize("entries, fragment", TREE_ERRORS)
def test_tree_keys_are_checked_before_any_run_naming_the_line_and_the_bodies(tmp_path, entries,
                                                                            fragment):
    p = write_campaign(tmp_path, HEAD.format(base=TREE, runs=2, seed=1) + entries, base=None)
    line = len(p.read_text().splitlines()) - 2  # the last entry's key line
    with pytest.raises(mc.CampaignError) as info:
        mc.load_campaign(p)
    msg = str(info.value)
    assert msg.startswith(f"{p}:{line}:"), msg
    assert fragment in msg, msg


def test_an_element_under_two_names_is_dispersed_once(tmp_path):
    text = HEAD.format(base="base.toml", runs=2, seed=1) + _entry("platform.r_MB_B_m[2]") + \
        _entry("body.platform.mount_position_m[2]")
    p = write_campaign(tmp_path, text, BASE)
    with pytest.raises(mc.CampaignError, match=re.escape(
            f"{p}:13: [[disperse]] key = 'body.platform.mount_position_m[2]' sets "
            "body.platform.mount_position_m[2], which the entry at line 7 sets already")):
        mc.load_campaign(p)
