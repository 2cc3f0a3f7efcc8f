"""Seeded fuzz suite: mutated tables (a fixed corpus and Hypothesis), output folders and calls
into the Python API. Every case must end in a clean error naming the input (file:line where it
has one) or a valid, complete output; never a traceback, a hang, a non-finite number or a stale
file (tests/python/fuzz_harness.py states the invariants)."""
import math
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

import gimbalkit as gk
from fuzz_harness import OUT_KINDS, check_api_call, check_cli_run, check_table_file

ROOT = Path(__file__).resolve().parents[2]
CORPUS = ROOT / "tests" / "data" / "table_corpus"
CLI_EVERY = 3  # every third corpus table also runs through `gimbalkit run`
SETTINGS = dict(derandomize=True, database=None, deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow])
# A short run on the corpus tables (motor ranges 0..6 and 0..8 deg): one step each.
TABLE_CONFIG = """[simulation]
stop_time_s = 2.0
[command]
steps = [1, 1]
[gimbal]
table = "t.csv"
tip_limits_deg = []
tilt_limits_deg = []
"""


def corpus_cases():
    rows = (CORPUS / "cases.tsv").read_text().splitlines()[1:]
    return [tuple(r.split("\t")) for r in rows]


def names_line(msg: str, source: str, line: str) -> bool:
    return re.search(re.escape(source) + ":" + line + r"([^0-9]|$)", msg) is not None


def test_corpus_tables_give_what_cases_tsv_says():
    cases = corpus_cases()
    assert len(cases) >= 300
    outcomes = {"error": 0, "load": 0}
    for name, kind, expect, line in cases:
        path = CORPUS / name
        table, msg = check_table_file(path)
        outcomes["load" if table is not None else "error"] += 1
        if expect == "error":
            assert table is None, name
            if line != "-":
                assert msg.startswith(f"{path}:{line}"), (name, msg)
        elif expect == "load":
            assert table is not None and not table.warnings, (name, msg)
        elif expect == "warn":
            assert table is not None and len(table.warnings) == 1, (name, msg)
            assert names_line(table.warnings[0], str(path), line), table.warnings[0]
    assert outcomes["error"] > 200 and outcomes["load"] > 60


@pytest.mark.parametrize("index", range(0, 327, CLI_EVERY))
def test_corpus_tables_through_the_command_line(tmp_path, index):
    cases = corpus_cases()
    name, kind, expect, line = cases[index]
    rc, stderr = check_cli_run(tmp_path, TABLE_CONFIG, (CORPUS / name).read_bytes())
    if expect == "error":
        assert rc == 2
        if line != "-":
            assert names_line(stderr, str(tmp_path / "t.csv"), line), stderr
    if expect in ("load", "warn"):
        assert rc == 0, stderr
    if expect == "warn":
        assert "gimbalkit: warning: " in stderr and names_line(stderr, str(tmp_path / "t.csv"),
                                                               line), stderr


# ---- Hypothesis: table text ---------------------------------------------------------------------

def _base_rows(outer2: bool):
    m1, m2 = [0.0, 2.0, 4.0, 6.0], [0.0, 2.0, 4.0]
    pairs = [(a, b) for b in m2 for a in m1] if outer2 else [(a, b) for a in m1 for b in m2]
    return [[a, b, round(24.67 - 0.4 * a + 0.05 * b, 2), round(0.5 * b - 0.03 * a, 2)]
            for a, b in pairs]


FIELD = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.floats(-1e4, 1e4).map(lambda x: f"{x:g}"),
    st.text(alphabet="0123456789.eE+-,; \t#\"'xé\x00\x01", max_size=8),
    st.sampled_from(["", "nan", "1e999", "2467", "-181", "180", "+3", "1..2"]))


@st.composite
def table_bytes(draw):
    delim = draw(st.sampled_from([",", ";", " ", "\t"]))
    header = draw(st.sampled_from([None, ["m1", "m2", "tip", "tilt"],
                                   ["Motor 1 (deg)", "motor2_deg", "psi", "phi"]]))
    rows = [[f"{v:g}" for v in r] for r in _base_rows(draw(st.booleans()))]
    for _ in range(draw(st.integers(0, 4))):
        op = draw(st.sampled_from(["field", "dup", "drop", "swap", "bytes"]))
        k = draw(st.integers(0, len(rows) - 1))
        if op == "field":
            rows[k][draw(st.integers(0, 3))] = draw(FIELD)
        elif op == "dup":
            rows.insert(k, list(rows[k]))
        elif op == "drop" and len(rows) > 1:
            del rows[k]
        elif op == "swap" and k + 1 < len(rows):
            rows[k], rows[k + 1] = rows[k + 1], rows[k]
    lines = ([delim.join(header)] if header else []) + [delim.join(r) for r in rows]
    data = (draw(st.sampled_from(["\n", "\r\n", "\r"])).join(lines) + "\n").encode("utf-8")
    if draw(st.booleans()):
        pos = draw(st.integers(0, len(data)))
        data = data[:pos] + draw(st.binary(min_size=1, max_size=4)) + data[pos:]
    if draw(st.booleans()):
        data = data[:draw(st.integers(1, len(data)))]
    return data


@settings(max_examples=250, **SETTINGS)
@given(data=table_bytes())
def test_hypothesis_tables_load_sane_or_name_a_line(tmp_path, data):
    path = tmp_path / "h.csv"
    path.write_bytes(data)
    check_table_file(path)


# ---- output folders -----------------------------------------------------------------------------

GOOD = "[simulation]\nstop_time_s = 1.0\n[command]\nsteps = [1, 1]\n"
# Valid values, but the plan leaves the tilt limits: refused at t = 0, inside the simulation.
FAILING = "[simulation]\nstop_time_s = 1.0\n[gimbal]\ntilt_limits_deg = [-30, 0.5]\n"


@pytest.mark.parametrize("kind", OUT_KINDS)
@pytest.mark.parametrize("config", ["good", "failing"])
def test_output_folder_kinds(tmp_path, kind, config):
    rc, stderr = check_cli_run(tmp_path, GOOD if config == "good" else FAILING, out_kind=kind)
    usable = kind in ("new", "previous", "nested_new", "unicode")
    assert rc == (0 if usable and config == "good" else 2), stderr
    if not usable:
        assert "output folder" in stderr or "--out" in stderr, stderr
    if usable and config == "failing":
        assert "tilt_limits_deg = [-30, 0.5]" in stderr, stderr
        assert ("previous result" if kind == "previous" else "nothing was written") in stderr


# ---- Hypothesis: the Python API -----------------------------------------------------------------

ANY = st.one_of(st.none(), st.booleans(), st.integers(-2**70, 2**70),
                st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=5),
                st.binary(max_size=3), st.lists(st.integers(-3, 3), max_size=4),
                st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
                st.just(np.array(["a", "b", "c"])), st.just(np.full(3, np.nan)))


def _api():
    table = gk.defaultTable()
    msg = gk.MotorStepCommandMsg()
    prof = gk.GimbalProfiler()
    payload = gk.PrescribedRotationProfileMsgPayload()
    return [
        table.tipTilt, table.dcm, table.tipTiltMany, table.cellDcm, table.nodeDcm,
        table.inReachableSet, gk.LookupTable.fromCsvText, gk.LookupTable.fromRows,
        gk.LookupTable.fromGrid, gk.LookupTable.fromFile,
        lambda *a: gk.motorAnglesForTipTilt(table, *a), lambda *a: gk.stepCountsForTipTilt(
            table, *a), msg.recorder, msg.write, msg.addSubscriber, gk.sec2nano, gk.nano2sec,
        gk.slerp, gk.dcmToMrp, gk.euler2ToDcm,
        lambda v: setattr(prof.config, "profileHorizon", v),
        lambda v: setattr(prof.config, "limits", v),
        lambda v: setattr(gk.StepperMotor().config, "thetaInit", v),
        lambda v: setattr(gk.HubDynamicsConfig().hub, "mHub", v),
        lambda v: setattr(prof.config, "table", v), lambda v: setattr(payload, "segments", v),
        lambda v: gk.MotorStepCommandMsgPayload(stepsCommanded=v),
        lambda *a: gk.TipTiltLimits(*a),
    ]


API = _api()


@settings(max_examples=300, **SETTINGS)
@given(index=st.integers(0, len(API) - 1), args=st.lists(ANY, max_size=6))
def test_hypothesis_api_calls_never_leak_pybind11_internals(index, args):
    check_api_call(API[index], args)
