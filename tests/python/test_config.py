"""The scenario config: defaults, and every error path naming file, line, key, value, allowed."""
import math
import re

import numpy as np
import pytest

import gimbalkit as gk
from gimbalkit.config import (SECTIONS, ConfigError, ScenarioConfig, dump_toml, keys_of,
                              load_config, parse_config, resolved_toml)


def write(tmp_path, text, name="c.toml"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_defaults_are_table4():
    c = parse_config({})
    assert c.motors.step_angle_deg == 0.5
    assert c.motors.max_accel_deg_s2 == 2.0
    assert c.motors.step_time_s is None and c.motors.step_nanos == 1_000_000_000
    assert c.command.steps == (256, 256)
    assert c.simulation.coupling == "exact"
    assert c.gimbal.table == "default"
    assert (c.simulation.dynamics_step_ns, c.simulation.profiler_step_ns,
            c.simulation.output_step_ns) == (10_000_000, 100_000_000, 100_000_000)


def test_step_time_alternative(tmp_path):
    c = load_config(write(tmp_path, "[motors]\nstep_angle_deg = 1.0\nstep_time_s = 0.5\n"))
    assert c.motors.step_nanos == 500_000_000 and c.motors.max_accel_deg_s2 is None


def test_thruster_direction_is_normalised():
    c = parse_config({"thruster": {"direction_P": [0.0, 3.0, 4.0]}})
    assert c.thruster.direction_P == pytest.approx([0.0, 0.6, 0.8])


BAD = [
    ("[simulation]\nfoo = 1\n", 2, "unknown key [simulation] foo"),
    ("[nosuch]\na = 1\n", 1, "unknown section [nosuch]"),
    ("[simulation]\ndynamics_step_s = -0.01\n", 2, "a number in [1e-09, 1e+06]"),
    ("[simulation]\ndynamics_step_s = \"fast\"\n", 2, "a number"),
    ("[simulation]\noutput_step_s = 0.15\n", 2, "a multiple of both"),
    ("[simulation]\ndynamics_step_s = 0.03\nprofiler_step_s = 0.1\n", 3,
     "a whole multiple of dynamics_step_s = 0.03 (30000000 ns)"),
    ("[simulation]\ndynamics_step_s = 0.03\nprofiler_step_s = 0.02\noutput_step_s = 0.06\n",
     3, "a whole multiple of dynamics_step_s"),
    ("[simulation]\noutput_step_s = 1e308\n", 2, "output_step_s = 1e308 is invalid"),
    ("[simulation]\nstop_time_s = 1e12\n", 2, "stop_time_s = 1e12 is invalid"),
    ("[simulation]\nstop_time_s = 1e8\n", 2, "at most 10000000 rows"),
    ("[motors]\nstep_time_s = 1e200\n", 2, "step_time_s = 1e200 is invalid"),
    ("[motors]\nstep_time_s = 1e-200\n", 2, "step_time_s = 1e-200 is invalid"),
    ("[motors]\nmax_accel_deg_s2 = 1e-20\n", 2, "2 sqrt(step_angle_deg / max_accel_deg_s2)"),
    ("[hub]\nmass_kg = 1e200\n", 2, "mass_kg = 1e200 is invalid"),
    ("[hub]\ninertia_kg_m2 = [[1e200, 0, 0], [0, 1e200, 0], [0, 0, 1e200]]\n", 2,
     "inertia_kg_m2 = [[1e200, 0, 0], [0, 1e200, 0], [0, 0, 1e200]] is invalid"),
    ("[command]\nsteps = [1, 99999999999999999]\n", 2, "steps = [1, 99999999999999999]"),
    ("[gimbal]\ntilt_limits_deg = [30, -30]\n", 2, "tilt_limits_deg = [30, -30] is invalid"),
    ("[simulation]\ncoupling = \"loose\"\n", 2, "'exact' or 'sampled'"),
    ("[simulation]\nstop_time_s = 0.0\n", 2, "a number > 0"),
    ("[simulation]\nstop_time_s = nan\n", 2, "stop_time_s = nan is invalid: expected a number > 0"),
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
    ("[gimbal]\ntip_limits_deg = [5.0, -5.0]\n", 2, "lower <= upper"),
    ("[gimbal]\nlimit_action = \"ignore\"\n", 2, "'reject' or 'flag'"),
    ("[gimbal]\ntable = 3\n", 2, "a CSV path"),
    ("[hub]\nmass_kg = -800.0\n", 2, "a number in [1e-06, 1e+12]"),
    ("[platform]\nmass_kg = 1e-300\n", 2, "mass_kg = 1e-300 is invalid"),
    ("[platform]\ninertia_kg_m2 = [[1e-300, 0, 0], [0, 1, 0], [0, 0, 1]]\n", 2,
     "near-singular"),
    ("[platform]\ninertia_kg_m2 = [[1e-10, 0, 0], [0, 1e-10, 0], [0, 0, 1e-10]]\n", 2,
     "diagonal entries (moments about the body axes) >= 1e-09"),
    ("[hub]\ninertia_kg_m2 = [[1.0, 2.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\n", 2,
     "symmetric"),
    ("[hub]\ninertia_kg_m2 = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]\n", 2,
     "positive definite"),
    ("[hub]\ninertia_kg_m2 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 3.0]]\n", 2,
     "physically possible"),
    ("[hub]\ninertia_kg_m2 = [[1e-6, 0.0, 0.0], [0.0, 800.0, 0.0], [0.0, 0.0, 800.0]]\n", 2,
     "near-singular: its condition number (largest over smallest principal moment) is 8e+08, "
     "above 1e+08"),
    ("[hub]\nr_BcB_B_m = [0.0, 0.0]\n", 2, "a list of 3 numbers"),
    ("[platform]\nsigma_MB = [0.0, inf, 0.0]\n", 2, "a list of 3 numbers, each within +-1e+06"),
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
    for internal in ("thetaDDotMax", "profileHorizon", "mountForce_B", "IHubPntBc_B", "stepTime",
                     "tipMin", "tiltMin"):
        assert internal not in msg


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


def test_inertia_check_is_the_cpp_one():
    """At the C++ tolerances: an asymmetry of 1e-12 max|I| passes, 2e-12 does not, in the config
    as in requireInertia (the config used to scale its tolerance differently)."""
    base = [[900.0, 0.0, 0.0], [0.0, 800.0, 0.0], [0.0, 0.0, 600.0]]
    for asym, ok in ((0.5e-12 * 900.0, True), (2e-12 * 900.0, False)):
        inertia = [row[:] for row in base]
        inertia[0][1] = asym
        cpp_ok = True
        try:
            gk.requireInertia("I", np.array(inertia))
        except ValueError:
            cpp_ok = False
        assert cpp_ok is ok
        try:
            parse_config({"hub": {"inertia_kg_m2": inertia}})
            assert ok
        except ConfigError as exc:
            assert not ok and "symmetric" in str(exc)


def test_rates_are_whole_nanoseconds_compared_as_integers(tmp_path):
    # 0.1 / 3 rounds to 33333333 ns, and 100000000 ns is not a multiple of it.
    with pytest.raises(ConfigError, match=r"profiler_step_s = 0\.1 is invalid: expected a whole "
                                          r"multiple of dynamics_step_s = 0\.0333"):
        parse_config({"simulation": {"dynamics_step_s": 0.1 / 3, "profiler_step_s": 0.1,
                                     "output_step_s": 0.1}})
    with pytest.raises(ConfigError, match=r"output_step_s = 0\.1 is invalid: .*it is 100000000 ns"):
        parse_config({"simulation": {"dynamics_step_s": 0.1 / 3, "profiler_step_s": 0.1 / 3,
                                     "output_step_s": 0.1}})
    c = parse_config({"simulation": {"dynamics_step_s": 0.1 / 3, "profiler_step_s": 0.1 / 3,
                                     "output_step_s": 0.099999999}})
    assert c.simulation.dynamics_step_ns == 33_333_333
    assert c.simulation.output_step_ns == 99_999_999
    # The resolved file states the exact nanoseconds, and reads back to the same ones.
    text = resolved_toml(c, 1.0, "unused")
    assert "dynamics_step_s = 0.033333333  # exactly 33333333 ns" in text
    again = load_config(write(tmp_path, text))
    assert again.simulation == replace_stop(c.simulation, 1.0)


def replace_stop(sim, stop_s):
    from dataclasses import replace

    return replace(sim, stop_time_s=stop_s)


def test_limits_default_to_none_and_print_as_written(tmp_path):
    c = parse_config({})
    assert c.gimbal.tip_limits_deg is None and c.gimbal.tilt_limits_deg is None
    p = write(tmp_path, "[gimbal]\ntilt_limits_deg = [30, 20.5]  # a comment\n")
    with pytest.raises(ConfigError) as info:
        load_config(p)
    assert "tilt_limits_deg = [30, 20.5] is invalid" in str(info.value)
    assert "29.99" not in str(info.value)


def test_values_print_as_written_across_lines(tmp_path):
    p = write(tmp_path, "[platform]\ninertia_kg_m2 = [[10, 0, 0],  # row 1\n"
                        "  [0, 10, 0],\n  [0, 0, 50]]\n")
    with pytest.raises(ConfigError) as info:
        load_config(p)
    msg = str(info.value)
    assert msg.startswith(f"{p}:2:")
    assert "inertia_kg_m2 = [[10, 0, 0], [0, 10, 0], [0, 0, 50]] is invalid" in msg
    assert "physically possible" in msg


def test_non_utf8_bytes_name_the_line(tmp_path):
    p = tmp_path / "latin1.toml"
    p.write_bytes(b"[hub]\nmass_kg = 800.0\n# caf\xe9\n")
    with pytest.raises(ConfigError, match=rf"^{re.escape(str(p))}:3: not UTF-8"):
        load_config(p)


def test_toml_syntax_error_names_the_line(tmp_path):
    p = write(tmp_path, "[hub]\nmass_kg = 800.0\nx = = 1\n")
    with pytest.raises(ConfigError, match=rf"^{re.escape(str(p))}:3: not valid TOML"):
        load_config(p)


def test_schema_walks_every_key():
    """Every key of every section is in the resolved file of the defaults, and the dispersible
    keys are exactly the real-valued ones, element by element."""
    c = parse_config({})
    text = resolved_toml(c, 520.0, "unused")
    import tomllib

    back = tomllib.loads(text)
    for s, cls in SECTIONS.items():
        for k in keys_of(cls):
            written = k in back[s] or f"# {k} is not set" in text or k in (
                "step_time_s", "tip_tilt_deg")
            assert written, (s, k)
    keys = c.dispersible()
    assert keys["hub.mass_kg"] == 800.0
    assert keys["hub.inertia_kg_m2[2][2]"] == 600.0
    assert keys["platform.r_PcP_P_m[2]"] == 0.3
    assert "motors.order" not in keys and "command.steps" not in str(list(keys))
    assert not any(k.startswith("gimbal.tip_limits_deg") for k in keys)  # no limit set
    assert len([k for k in keys if k.startswith("hub.inertia_kg_m2")]) == 9


def test_with_values_revalidates_and_names_the_dispersed_key():
    c = parse_config({})
    d = c.with_values({"hub.mass_kg": 812.5, "platform.r_PcP_P_m[0]": 0.01})
    assert d.hub.mass_kg == 812.5 and d.platform.r_PcP_P_m == (0.01, 0.0, 0.3)
    assert c.hub.mass_kg == 800.0  # frozen: the original is unchanged
    with pytest.raises(ConfigError, match=r"\[hub\] inertia_kg_m2 = .* \(as dispersed\) is "
                                          r"invalid.*positive definite"):
        c.with_values({"hub.inertia_kg_m2[0][0]": -1.0})
    with pytest.raises(ConfigError, match="has no key nosuch"):
        c.with_values({"hub.nosuch": 1.0})


def test_a_config_path_that_is_a_fifo_or_a_folder_is_refused_without_blocking(tmp_path):
    import os

    from gimbalkit.config import load_config

    fifo = tmp_path / "pipe.toml"
    os.mkfifo(fifo)  # reading it would block until a writer came
    with pytest.raises(ConfigError, match="pipe.toml: the config file is not a regular file"):
        load_config(fifo)
    with pytest.raises(ConfigError, match="the config file is a folder"):
        load_config(tmp_path)
