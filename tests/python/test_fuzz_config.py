"""Seeded config fuzzing (issue 17, on the typed schema of issue 16): hostile values for keys drawn
from the schema itself, and byte mutations of a valid config file, each run through
`gimbalkit run` with the invariants of tests/python/fuzz_harness.py (a clean error naming the
file, line and key, or a complete valid output; never a traceback, a hang or a stale file)."""
from hypothesis import HealthCheck, given, settings, strategies as st

from fuzz_harness import check_cli_run
from gimbalkit.config_schema import SECTIONS, keys_of

SETTINGS = dict(derandomize=True, database=None, deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow])
#: Every case starts from a short run, so a valid case simulates well under a second.
BASE = {"simulation": {"stop_time_s": "0.5"}, "command": {"steps": "[1, 1]"},
        "gimbal": {"tip_limits_deg": "[]", "tilt_limits_deg": "[]"}}
#: Keys that set how long a valid run is: only values that are refused or short.
SHORT_ONLY = {("simulation", "stop_time_s"), ("simulation", "dynamics_step_s"),
              ("simulation", "profiler_step_s"), ("simulation", "output_step_s"),
              ("command", "steps"), ("motors", "step_time_s"), ("motors", "max_accel_deg_s2"),
              ("motors", "step_angle_deg")}
SCALARS = ["0", "-1", "1e308", "-1e308", "1e-300", "nan", "inf", "-inf", "2e200", "1",
           "0.5", '"x"', "true", "[]", "9223372036854775808", "-9223372036854775809",
           '"\u00e9"', "{}"]
REFUSED = ["0", "-1", "1e308", "-1e308", "1e-300", "nan", "inf", '"x"', "true", "[]", "2e200"]
KEYS = [(s, k) for s, cls in SECTIONS.items() for k in keys_of(cls)]


def vector_of(n: int):
    return st.lists(st.sampled_from(SCALARS[:12]), min_size=0, max_size=n + 1).map(
        lambda v: "[" + ", ".join(v) + "]")


@st.composite
def hostile_configs(draw):
    sections = {s: dict(body) for s, body in BASE.items()}
    for section, key in draw(st.lists(st.sampled_from(KEYS), min_size=1, max_size=3,
                                      unique=True)):
        if (section, key) in SHORT_ONLY:
            value = draw(st.sampled_from(REFUSED))
        else:
            value = draw(st.one_of(st.sampled_from(SCALARS), vector_of(3),
                                   st.lists(vector_of(3), min_size=0, max_size=4).map(
                                       lambda rows: "[" + ", ".join(rows) + "]")))
        sections.setdefault(section, {})[key] = value
    if draw(st.booleans()):  # an unknown key or section now and then
        sections.setdefault(draw(st.sampled_from(["hub", "nosuchsection"])), {})["bogus"] = "1"
    return "".join(f"[{s}]\n" + "".join(f"{k} = {v}\n" for k, v in body.items())
                   for s, body in sections.items())


@settings(max_examples=120, **SETTINGS)
@given(text=hostile_configs())
def test_hostile_config_values_give_a_clean_error_or_a_valid_run(tmp_path_factory, text):
    tmp = tmp_path_factory.mktemp("cfg")
    rc, stderr = check_cli_run(tmp, text)
    if rc != 0:
        assert "case.toml" in stderr, stderr  # the error names the file


VALID = ("[simulation]\nstop_time_s = 0.5\n[command]\nsteps = [1, 1]\n[hub]\nmass_kg = 800.0\n"
         "[gimbal]\ntip_limits_deg = []\ntilt_limits_deg = []\n").encode()


@settings(max_examples=120, **SETTINGS)
@given(flips=st.lists(st.tuples(st.integers(0, len(VALID) - 1), st.integers(0, 255)),
                      min_size=1, max_size=4))
def test_mutated_config_bytes_give_a_clean_error_or_a_valid_run(tmp_path_factory, flips):
    data = bytearray(VALID)
    for pos, byte in flips:
        data[pos] = byte
    # A mutation can lengthen the run only through a digit of stop_time_s or steps; keep those.
    text = bytes(data)
    if b"stop_time_s = 0.5\n" not in text or b"steps = [1, 1]\n" not in text:
        text = text.replace(b"[simulation]", b"[simulation]\nstop_time_s = 0.5", 1)
    tmp = tmp_path_factory.mktemp("bytes")
    rc, stderr = check_cli_run(tmp, text)
    if rc != 0:
        assert "case.toml" in stderr, stderr


# ---- motor models (issue 24): hostile model and [margins] values and pull-out curve bytes ------
from gimbalkit.config_schema import MOTOR_MODEL_KEYS, MarginsConfig  # noqa: E402

MODEL_KEYS = ([("motors", k) for k in MOTOR_MODEL_KEYS + ("gear_ratio",) if k != "pullout_curve"]
              + [("margins", k) for k in keys_of(MarginsConfig)])
CURVE = b"speed_steps_s, torque_Nm\n0, 0.4\n2, 0.3\n4, 0.1\n"


@st.composite
def hostile_motor_models(draw):
    sections = {s: dict(body) for s, body in BASE.items()}
    sections["motors"] = {"pullout_curve": '"t.csv"'} if draw(st.booleans()) else \
        {"pullout_torque_Nm": "[0.5, 0.5]"}
    for section, key in draw(st.lists(st.sampled_from(MODEL_KEYS), min_size=0, max_size=3,
                                      unique=True)):
        value = draw(st.one_of(st.sampled_from(SCALARS), vector_of(2),
                               st.sampled_from(['"warn"', '"reject"', '"report"', "[0.1, 0.2]",
                                                "[1.0, 2.0]", "[0.01, 0.02]"])))
        sections.setdefault(section, {})[key] = value
    curve = bytearray(CURVE)
    for pos, byte in draw(st.lists(st.tuples(st.integers(0, len(CURVE) - 1),
                                             st.integers(0, 255)), max_size=2)):
        curve[pos] = byte
    text = "".join(f"[{s}]\n" + "".join(f"{k} = {v}\n" for k, v in body.items())
                   for s, body in sections.items())
    return text, bytes(curve)


@settings(max_examples=80, **SETTINGS)
@given(case=hostile_motor_models())
def test_hostile_motor_models_give_a_clean_error_or_a_valid_run(tmp_path_factory, case):
    text, curve = case
    tmp = tmp_path_factory.mktemp("motor")
    rc, stderr = check_cli_run(tmp, text, table_bytes=curve)
    if rc != 0:
        assert "case.toml" in stderr or "t.csv" in stderr, stderr


# ---- the tree (issue 13): hostile values for the [[body]] / [[thruster]] keys of the schema -----
# Parsed only (the scenario runs the shorthand today): a ConfigError naming the file and line, or
# a valid tree whose resolved file reads back to the same config.
from gimbalkit.config_schema import (DRIVE_KEYS, GIMBAL_TABLES, BodyConfig,  # noqa: E402
                                     ThrusterConfig)

TREE_BASE = {
    "body[0]": {"name": '"arm"', "parent": '"hub"', "mass_kg": "5.0",
                "inertia_kg_m2": "[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]",
                "drive": '"single_axis"', "axis_M": "[0.0, 1.0, 0.0]", "steps": "10"},
    "body[1]": {"name": '"p"', "parent": '"arm"', "mass_kg": "50.0",
                "inertia_kg_m2": "[[10.0, 0.0, 0.0], [0.0, 10.0, 0.0], [0.0, 0.0, 5.0]]",
                "drive": '"gimbal"'},
    "body[1].motors": {}, "body[1].command": {"steps": "[1, 1]"}, "body[1].gimbal": {},
    "thruster[0]": {"body": '"p"', "thrust_N": "0.5", "location_P_m": "[0.0, 0.0, 0.5]",
                    "direction_P": "[0.0, 0.0, 1.0]"},
}
TREE_KEYS = ([("body[0]", k) for k in list(keys_of(BodyConfig)) + list(DRIVE_KEYS["single_axis"])]
             + [("body[1]", k) for k in keys_of(BodyConfig)]
             + [(f"body[1].{t}", k) for t, cls in GIMBAL_TABLES.items() for k in keys_of(cls)]
             + [("thruster[0]", k) for k in keys_of(ThrusterConfig, entry=True)])
NAMES = ['"hub"', '"arm"', '"p"', '"platform"', '"nosuch"', '"a-b"', '""', '"fixed"',
         '"gimbal"', '"single_axis"']


def tree_text(tables: dict[str, dict[str, str]]) -> str:
    out = []
    for address, body in tables.items():
        if address.startswith("body[") and "." not in address:
            out.append("[[body]]")
        elif address.startswith("body["):
            out.append(f"[body.{address.split('.')[1]}]")
        else:
            out.append("[[thruster]]")
        out += [f"{k} = {v}" for k, v in body.items()]
    return "\n".join(out) + "\n"


@st.composite
def hostile_trees(draw):
    tables = {a: dict(body) for a, body in TREE_BASE.items()}
    for address, key in draw(st.lists(st.sampled_from(TREE_KEYS), min_size=1, max_size=3,
                                      unique=True)):
        action = draw(st.sampled_from(["value", "value", "name", "drop"]))
        if action == "drop":
            tables[address].pop(key, None)
            continue
        value = draw(st.sampled_from(NAMES)) if action == "name" else draw(st.one_of(
            st.sampled_from(SCALARS), vector_of(3),
            st.lists(vector_of(3), min_size=0, max_size=4).map(
                lambda rows: "[" + ", ".join(rows) + "]")))
        tables[address][key] = value
    if draw(st.booleans()):  # a key of another drive, or an unknown one, now and then
        tables[draw(st.sampled_from(["body[0]", "body[1]"]))][draw(st.sampled_from(
            ["bogus", "axis_M", "gear_ratio"]))] = "1.0"
    return tree_text(tables)


@settings(max_examples=300, **SETTINGS)
@given(text=hostile_trees())
def test_hostile_tree_values_give_a_clean_error_or_a_tree_that_reads_back(tmp_path_factory,
                                                                         text):
    import re
    from dataclasses import replace

    from gimbalkit.config import ConfigError, load_config, resolved_toml

    p = tmp_path_factory.mktemp("tree") / "case.toml"
    p.write_text(text, encoding="utf-8")
    try:
        cfg = load_config(p)
    except ConfigError as exc:
        assert re.match(rf"{re.escape(str(p))}:\d+: ", str(exc)), str(exc)
        return
    again_path = p.with_name("again.toml")
    again_path.write_text(resolved_toml(cfg, 1.0, "unused"), encoding="utf-8")
    again = load_config(again_path)
    assert again == replace(cfg, simulation=replace(cfg.simulation, stop_time_s=1.0))
