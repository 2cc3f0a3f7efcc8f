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
