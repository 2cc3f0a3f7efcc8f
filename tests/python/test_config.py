"""The scenario config: defaults, and every error path naming file, line, key, value, allowed."""
import math

import pytest

from gimbalkit.config import ConfigError, dump_toml, load_config, parse_config


def write(tmp_path, text, name="c.toml"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_defaults_are_table4():
    c = parse_config({})
    assert c["motors"]["step_angle_deg"] == 0.5
    assert c["motors"]["max_accel_deg_s2"] == 2.0
    assert c["motors"]["step_time_s"] == pytest.approx(1.0)
    assert c["command"]["steps"] == [256, 256]
    assert c["simulation"]["coupling"] == "exact"
    assert c["gimbal"]["table"] == "default"


def test_step_time_alternative(tmp_path):
    c = load_config(write(tmp_path, "[motors]\nstep_angle_deg = 1.0\nstep_time_s = 0.5\n"))
    assert c["motors"]["max_accel_deg_s2"] == pytest.approx(16.0)


def test_thruster_direction_is_normalised():
    c = parse_config({"thruster": {"direction_P": [0.0, 3.0, 4.0]}})
    assert c["thruster"]["direction_P"] == pytest.approx([0.0, 0.6, 0.8])


BAD = [
    ("[simulation]\nfoo = 1\n", 2, "unknown key [simulation] foo"),
    ("[nosuch]\na = 1\n", 1, "unknown section [nosuch]"),
    ("[simulation]\ndynamics_step_s = -0.01\n", 2, "a number > 0"),
    ("[simulation]\ndynamics_step_s = \"fast\"\n", 2, "a number"),
    ("[simulation]\noutput_step_s = 0.15\n", 2, "a multiple of both"),
    ("[simulation]\ncoupling = \"loose\"\n", 2, "'exact' or 'sampled'"),
    ("[simulation]\nstop_time_s = 0.0\n", 2, "a number > 0"),
    ("[simulation]\nstop_time_s = nan\n", 2, "a finite number"),
    ("[motors]\nstep_angle_deg = 0\n", 2, "a number > 0"),
    ("[motors]\nmax_accel_deg_s2 = 2.0\nstep_time_s = 1.0\n", 3, "not both"),
    ("[motors]\ninitial_angles_deg = [0.0]\n", 2, "a list of 2 numbers"),
    ("[motors]\norder = [1, 1]\n", 2, '[1, 2], [2, 1] or "simultaneous"'),
    ("[motors]\norder = [1, 3]\n", 2, '[1, 2], [2, 1] or "simultaneous"'),
    ("[command]\nsteps = [1, 2]\ntip_tilt_deg = [0.0, 0.0]\n", 3, "exactly one"),
    ("[command]\nsteps = [1.5, 2]\n", 2, "whole step counts"),
    ("[command]\nsteps = [true, 2]\n", 2, "whole step counts"),
    ("[gimbal]\neuler_sequence = [2, 2]\n", 2, "two different axes"),
    ("[gimbal]\neuler_sequence = [0, 2]\n", 2, "two different axes"),
    ("[gimbal]\ntip_limits_deg = [5.0, -5.0]\n", 2, "lower < upper"),
    ("[gimbal]\nlimit_action = \"ignore\"\n", 2, "'reject' or 'flag'"),
    ("[gimbal]\ntable = 3\n", 2, "a CSV path"),
    ("[hub]\nmass_kg = -800.0\n", 2, "a number > 0"),
    ("[hub]\ninertia_kg_m2 = [[1.0, 2.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\n", 2,
     "symmetric"),
    ("[hub]\ninertia_kg_m2 = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]\n", 2,
     "positive definite"),
    ("[hub]\ninertia_kg_m2 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 3.0]]\n", 2,
     "physically possible"),
    ("[hub]\nr_BcB_B_m = [0.0, 0.0]\n", 2, "a list of 3 numbers"),
    ("[platform]\nsigma_MB = [0.0, inf, 0.0]\n", 2, "finite numbers"),
    ("[thruster]\nthrust_N = -1.0\n", 2, "a number >= 0"),
    ("[thruster]\ndirection_P = [0.0, 0.0, 0.0]\n", 2, "a nonzero direction"),
    ("[gravity]\nmu_m3_s2 = 3.986e14\n", 2, "away from the central body"),
]


@pytest.mark.parametrize("text, line, fragment", BAD)
def test_errors_name_file_line_key_and_value(tmp_path, text, line, fragment):
    p = write(tmp_path, "# scenario\n" + text)
    with pytest.raises(ConfigError) as info:
        load_config(p)
    msg = str(info.value)
    assert fragment in msg
    assert msg.startswith(f"{p}:") and (f"{p}:{line + 1}:" in msg or "gravity" in text)
    assert isinstance(info.value, ValueError)


def test_not_toml_and_missing_file(tmp_path):
    with pytest.raises(ConfigError, match="not valid TOML"):
        load_config(write(tmp_path, "[simulation\n"))
    with pytest.raises(ConfigError, match="cannot read"):
        load_config(tmp_path / "absent.toml")


def test_dump_toml_round_trips(tmp_path):
    import tomllib

    values = {"a": {"x": 0.1, "n": 3, "s": "q\"uote", "m": [[1.0, 2.0], [3.0, math.pi]]},
              "b": {"none": None}}
    text = dump_toml(values, header="resolved")
    back = tomllib.loads(text)
    assert back["a"] == values["a"]
    assert "none" not in back["b"]


def test_inertia_eigenvalues_match_numpy():
    import numpy as np

    from gimbalkit.config import _sym3_eigenvalues

    rng = np.random.default_rng(7)
    cases = [np.diag([3.0, 1.0, 2.0]), np.eye(3), np.ones((3, 3))]
    cases += [(lambda a: a + a.T)(rng.normal(size=(3, 3))) for _ in range(200)]
    for a in cases:
        np.testing.assert_allclose(_sym3_eigenvalues(a.tolist()), np.linalg.eigvalsh(a),
                                   atol=1e-12 * max(1.0, np.abs(a).max()))
