"""Motor models and torque margins (issue 24, docs/motors.md): the required torque against the
formula from states.csv's own columns, a motor sized with a known margin, the margin actions,
impulses at velocity jumps, hostile pull-out curves and the campaign output."""
import math
from pathlib import Path

import numpy as np
import pytest

from gimbalkit.cli import main
from gimbalkit.config import ConfigError, load_config, resolved_toml
from gimbalkit.motors import MarginError, PulloutCurve, read_pullout_curve
from gimbalkit.scenario import run_scenario

ROOT = Path(__file__).resolve().parents[2]
SHORT = """
[simulation]
stop_time_s = {stop}
[command]
steps = [{n}, {n}]
"""


def _write(tmp_path, text, name="m.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def _run(tmp_path, text, **kw):
    return run_scenario(_write(tmp_path, text), plots=False, quiet=True, **kw)


def test_required_torque_is_the_formula_of_the_states_columns(tmp_path):
    (tmp_path / "c.csv").write_text("speed_rad_s,torque_Nm\n0,0.5\n0.02,0.45\n0.06,0.2\n")
    res = _run(tmp_path, SHORT.format(stop=30.0, n=12) + """[motors]
gear_ratio = [2.0, 3.0]
gear_efficiency = [0.8, 0.9]
rotor_inertia_kg_m2 = [1e-3, 2e-3]
coulomb_friction_Nm = [0.01, 0.02]
viscous_friction_Nm_s_rad = [0.1, 0.2]
detent_torque_Nm = [0.003, 0.004]
holding_torque_Nm = [0.7, 0.8]
pullout_curve = "c.csv"
[margins]
load_factor = 1.3
inertial_factor = 1.2
friction_factor = 2.5
""")
    d, f = res.data, load_config(tmp_path / "m.toml").margins
    params = ((2.0, 0.8, 1e-3, 0.01, 0.1, 0.003, 0.7), (3.0, 0.9, 2e-3, 0.02, 0.2, 0.004, 0.8))
    for k, (n, eta, j, tc, c, td, hold) in zip((1, 2), params):
        rate = np.radians(d[f"motor{k}_thetaDot_deg_s"])
        accel = np.radians(d[f"motor{k}_thetaDDot_deg_s2"])
        stepping = (rate != 0) | (accel != 0)
        want = (f.load_factor * np.abs(d[f"motor{k}_torque_Nm"]) / (n * eta)
                + f.inertial_factor * j * n * np.abs(accel)
                + f.friction_factor * (tc + c * n * np.abs(rate) + td * stepping))
        got = d[f"motor{k}_required_torque_Nm"]
        assert np.max(np.abs(got - want)) <= 1e-15 * np.max(want)
        avail = np.where(stepping, np.interp(n * np.abs(rate), [0, 0.02, 0.06],
                                             [0.5, 0.45, 0.2]), hold)
        assert np.array_equal(d[f"motor{k}_available_torque_Nm"], avail)
        assert np.allclose(d[f"motor{k}_torque_margin"], avail / want, rtol=1e-15, atol=0)
        assert stepping.any() and (~stepping).any()


def test_a_motor_sized_with_a_known_margin_has_exactly_it(tmp_path):
    """Only the load, factors 1: the pull-out torque 3 x the peak load torque while stepping
    gives a minimum margin of 3 (to round-off), at the sample of the peak."""
    base = SHORT.format(stop=70.0, n=30)
    d = _run(tmp_path, base).data
    stepping = [(d[f"motor{k}_thetaDot_deg_s"] != 0) | (d[f"motor{k}_thetaDDot_deg_s2"] != 0)
                for k in (1, 2)]
    peaks = [float(np.max(np.abs(d[f"motor{k}_torque_Nm"])[s]))
             for k, s in zip((1, 2), stepping)]
    res = _run(tmp_path, base + f"""[motors]
pullout_torque_Nm = [{3 * peaks[0]!r}, {3 * peaks[1]!r}]
holding_torque_Nm = [1e3, 1e3]
[margins]
load_factor = 1.0
min_margin = 1.5
""")
    for low, peak in zip(res.margins, peaks):
        assert low.margin == pytest.approx(3.0, rel=1e-14)
        assert not low.impulse and low.below == 0
        assert low.low.required_Nm == pytest.approx(peak, rel=1e-15)
    k = int(np.argmin(res.data["motor1_torque_margin"]))
    assert res.margins[0].low.t_s == res.data["time_s"][k]


WEAK = SHORT.format(stop=30.0, n=10) + """[motors]
pullout_torque_Nm = [0.1, 1.0]
coulomb_friction_Nm = [0.02, 0.0]
[margins]
margin_action = "{action}"
"""


def test_reject_stops_the_run_naming_the_motor_step_time_and_torques(tmp_path):
    out = tmp_path / "out"
    with pytest.raises(MarginError, match=r"m\.toml:\d+: motor 1 of 'platform' falls below "
                       r"\[margins\] min_margin = 2: margin \d\.\d+ at t = 0 s \(step 1: "
                       r"required 0\.\d+ N m, available 0\.1 N m\); \[margins\] "
                       r'margin_action = "reject" stops the run'):
        run_scenario(_write(tmp_path, WEAK.format(action="reject")), out, plots=False,
                     quiet=True)
    assert not out.exists()
    assert main(["run", str(tmp_path / "m.toml"), "--out", str(out), "--quiet"]) == 2
    assert not out.exists()


def test_warn_warns_once_per_motor_and_report_only_reports(tmp_path):
    seen = []
    res = _run(tmp_path, WEAK.format(action="warn"), warn=seen.append)
    margin = [w for w in seen if "falls below" in w]
    assert len(margin) == 1 and "motor 1 of 'platform'" in margin[0]
    assert margin[0].endswith('([margins] margin_action = "warn": the run goes on)')
    assert res.margins[0].below > 0 and res.margins[1].below == 0
    seen.clear()
    res = _run(tmp_path, WEAK.format(action="report"), warn=seen.append)
    assert not [w for w in seen if "falls below" in w] and res.margins[0].below > 0


def test_the_summary_names_each_motor_s_minimum(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["run", str(ROOT / "scenarios" / "motorMargins.toml"), "--out", str(out),
                 "--no-plots"]) == 0
    text = capsys.readouterr().out
    assert ("  torque margins (available / required, [margins] min_margin = 2): below it: "
            "motor 2 of 'platform'\n") in text
    assert "    motor 1 of 'platform': minimum torque margin 2.233 at t = 83.5 s (step 84: " \
           "required 0.1344 N m, available 0.3 N m)\n" in text


def test_velocity_jump_impulses_count_against_the_margin(tmp_path):
    """Table kinematics with slerp: the rates jump at the table's nodes; each impulse J is
    delivered over impulse_window_s against the most the motor has."""
    res = _run(tmp_path, SHORT.format(stop=40.0, n=30) + """[motors]
order = "simultaneous"
step_angle_deg = 0.7
pullout_torque_Nm = [0.4, 0.4]
holding_torque_Nm = [0.5, 0.6]
gear_efficiency = [0.5, 0.5]
[gimbal]
kinematics = "table"
[margins]
impulse_window_s = 0.002
""")
    assert res.events
    f = load_config(tmp_path / "m.toml").margins
    for k, low in zip((1, 2), res.margins):
        impulses = [abs(r[3 + k]) for r in res.events if r[3 + k] != 0.0]
        most = (0.5, 0.6)[k - 1]
        want = min(most / (f.load_factor * j / (0.5 * 0.002)) for j in impulses)
        smooth = float(np.min(res.data[f"motor{k}_torque_margin"]))
        assert low.margin == pytest.approx(min(want, smooth), rel=1e-14)
        assert low.impulse == (want < smooth)


def test_a_single_axis_motor_works_through_its_gear(tmp_path):
    text = (ROOT / "scenarios" / "twoArraysAndGimbaledBoom.toml").read_text()
    cfg = load_config(ROOT / "scenarios" / "twoArraysAndGimbaledBoom.toml")
    arm = next(b for b in cfg.bodies if b.drive == "single_axis")
    marker = f'name = "{arm.name}"'
    assert marker in text
    text = text.replace(marker, marker + "\nrotor_inertia_kg_m2 = 1e-4\n"
                        "coulomb_friction_Nm = 0.01\npullout_torque_Nm = 50.0", 1)
    text = text.replace('table = "', 'table = "' + str(ROOT / "scenarios") + "/") \
        if 'table = "' in text and 'table = "default"' not in text else text
    res = _run(tmp_path, text)
    d, p, n = res.data, f"{arm.name}_", arm.single_axis.gear_ratio
    f = cfg.margins
    hinge = d[p + "actuator_torque_Nm"]
    req = d[p + "motor_required_torque_Nm"]
    rest = (d[p + "motor_available_torque_Nm"] == 50.0)
    assert rest.all()  # a constant pull-out: at rest the holding torque defaults to it
    low = f.load_factor * np.abs(hinge) / n + f.friction_factor * 0.01
    assert np.all(req >= low * (1 - 1e-15))  # plus the rotor's inertia while stepping
    assert res.margins[0].model.label == f"the motor of {arm.name!r}"
    assert np.any(req > low * (1 + 1e-9))


def test_the_resolved_config_runs_again_with_the_same_margins(tmp_path, monkeypatch):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "c.csv").write_text("speed_steps_s;torque_Nm\n0;0.4\n4;0.1\n")
    p = _write(tmp_path, SHORT.format(stop=12.0, n=4) + '[motors]\npullout_curve = '
                                                           '["sub/c.csv", "sub/c.csv"]\n')
    res = run_scenario(p, plots=False, quiet=True)
    cfg = load_config(p)
    again = _write(tmp_path, resolved_toml(cfg, 12.0, None), "again.toml")
    monkeypatch.chdir(tmp_path / "sub")  # the curve is written absolute: any directory
    res2 = run_scenario(again, plots=False, quiet=True)
    assert np.array_equal(res.data["motor1_torque_margin"], res2.data["motor1_torque_margin"])
    # steps/s: the shaft speed of one step per second is one step angle per second
    curve = load_config(p).motors.pullout_curves[0]
    assert curve.speeds_rad_s == (0.0, 4 * math.radians(0.5))


def test_paper_columns_are_unchanged_without_a_motor_model():
    from gimbalkit.columns import column_names

    names = column_names(load_config(ROOT / "scenarios" / "gimbalThrusterPointing.toml"))
    assert not [n for n in names if "margin" in n or "required" in n]


@pytest.mark.parametrize("curve, message", [
    ("speed_rad_s,torque_Nm\n0,0.4\n0.2,0.3\n0.1,0.2\n",
     r"c\.csv:4: speed 0\.1 rad/s after 0\.2 rad/s: expected speeds strictly increasing"),
    ("speed_rad_s,torque_Nm\n0,0.4\n0,0.3\n",
     r"c\.csv:3: speed 0 rad/s after 0 rad/s: expected speeds strictly increasing"),
    ("speed_rad_s,torque_Nm\n0,0.4\n", r"m\.toml:\d+: \[motors\] pullout_curve = \"c\.csv\": "
                                        r"'.*c\.csv' has 1 point\(s\): expected at least 2"),
    ("speed_rad_s,torque_Nm\n0,nan\n1,0.3\n", r"c\.csv:2: torque 'nan' is not finite"),
    ("speed_rad_s,torque_Nm\n0,0.4\n1,1e300\n",
     r"c\.csv:3: torque 1e\+300 N m: expected a torque in \[0, 1e\+09\] N m"),
    ("speed_rad_s,torque_Nm\n-1,0.4\n1,0.3\n", r"c\.csv:2: speed -1 rad/s: expected a speed"),
    ("speed,torque_Nm\n0,0.4\n1,0.3\n", r"c\.csv:1: the speed column's header 'speed' names "
                                         r"no unit"),
    ("# only a comment\n\n", r"m\.toml:\d+: \[motors\] pullout_curve = \"c\.csv\": '.*c\.csv' "
                             r"has no header and no rows"),
    ("speed_steps_s,torque_Nm\n0,0.4\n2,0.3\n1,0.2\n",
     r"c\.csv:4: speed 1 steps/s after 2 steps/s: expected speeds strictly increasing"),
    ("speed_rad_s,torque_mNm\n0,400\n1,300\n", r"c\.csv:1: the torque column's header "
                                                r"'torque_mNm' names no unit"),
    ("speed_rad_s,torque\n0,0.4\n1,0.3\n", r"c\.csv:1: the torque column's header 'torque'"),
    (b"speed_rad_s,torque_Nm\n0,0.4\n\xff1,0.3\n", r"c\.csv:3: a byte that is not UTF-8"),
    ("speed_rad_s,torque_Nm\n0,0.4,9\n", r"c\.csv:2: expected two values \(speed, torque\), "
                                          r"got 3"),
    ("speed_rad_s,torque_Nm\n0,abc\n", r"c\.csv:2: torque 'abc' is not a number"),
    ("\ufeffspeed_rad_s\ttorque_Nm\r\n0 \t 0.4\r\n1e9 0.3\r\n2e9 0.2\r\n",
     r"c\.csv:4: speed 2e\+09 rad/s: expected a speed in \[0, 1e\+09\] rad/s"),
])
def test_hostile_pullout_curves_are_config_errors_with_file_and_line(tmp_path, curve, message):
    if isinstance(curve, bytes):
        (tmp_path / "c.csv").write_bytes(curve)
    else:
        (tmp_path / "c.csv").write_text(curve, encoding="utf-8")
    _write(tmp_path, '[motors]\npullout_curve = "c.csv"\n')
    with pytest.raises(ConfigError, match=message):
        load_config(tmp_path / "m.toml")


def test_a_messy_curve_file_reads(tmp_path):
    p = tmp_path / "c.csv"
    p.write_bytes(b"\xef\xbb\xbf# vendor sheet\r\n Speed [rad/s] ; Torque [N m]\r\n\r\n"
                  b"0 ; 0.5 # stall\r\n0.5;0.25\r\n")
    c = read_pullout_curve(p, 0.01, "here")
    assert c == PulloutCurve((0.0, 0.5), (0.5, 0.25))
    assert list(c.at(np.array([0.0, 0.25, 0.5, 0.6]))) == [0.5, 0.375, 0.25, 0.0]


@pytest.mark.parametrize("motors, message", [
    ("rotor_inertia_kg_m2 = [1e-5, 1e-5]",
     r"m\.toml:\d+: \[motors\] rotor_inertia_kg_m2 = \[1e-5, 1e-5\] is given, and neither "
     r"pullout_torque_Nm nor pullout_curve"),
    ("gear_ratio = [2.0, 2.0]", r"m\.toml:\d+: \[motors\] gear_ratio = \[2\.0, 2\.0\] is given, "
                                r"and neither pullout_torque_Nm"),
    ('pullout_curve = "nope.csv"', r"m\.toml:\d+: \[motors\] pullout_curve = \"nope\.csv\": "
                                   r"'.*nope\.csv' is not a file: expected a CSV"),
    ('pullout_torque_Nm = [1.0, 1.0]\npullout_curve = "c.csv"',
     r"m\.toml:\d+: \[motors\] pullout_curve = \"c\.csv\" is invalid: expected either "
     r"pullout_torque_Nm or pullout_curve, not both"),
    ("gear_efficiency = [0.0, 1.0]\npullout_torque_Nm = [1.0, 1.0]",
     r"gear_efficiency = \[0\.0, 1\.0\] is invalid: expected a list of 2 numbers, each in "
     r"\(0, 1\]"),
    ("pullout_torque_Nm = [1.0, nan]", r"pullout_torque_Nm = \[1\.0, nan\] is invalid"),
    ('pullout_curve = ["c.csv"]', r"pullout_curve = \[\"c\.csv\"\] is invalid: expected a "
                                  r"CSV path, or a list of two"),
    ('pullout_curve = "c.csv"', r"m\.toml:\d+: \[motors\] pullout_curve: motor 1's steps of "
                                r"1 s \(1 steps/s\) peak at 0\.0174533 rad/s at the shaft, "
                                r"beyond the curve's range \[0, 0\.01\] rad/s"),
])
def test_motor_model_keys_are_checked(tmp_path, motors, message):
    (tmp_path / "c.csv").write_text("speed_rad_s,torque_Nm\n0,0.4\n0.01,0.3\n")
    _write(tmp_path, "[motors]\n" + motors + "\n")
    with pytest.raises(ConfigError, match=message):
        load_config(tmp_path / "m.toml")


def test_a_campaign_records_each_motor_s_minimum_margin(tmp_path):
    pytest.importorskip("pyarrow")
    from gimbalkit.mc_run import MIN_PREFIX, RunSpec, run_one

    cfg = load_config(ROOT / "scenarios" / "motorMargins.toml")
    spec = RunSpec(0, {"motors.coulomb_friction_Nm[1]": 0.05}, "final", 1, 0.0)
    got = run_one(spec, cfg)
    assert got["status"] == "ok", got["error"]
    out = got["outputs"]
    assert out[MIN_PREFIX + "motor1_torque_margin"] == pytest.approx(2.233, abs=5e-4)
    assert out[MIN_PREFIX + "motor2_torque_margin"] < 1.558


def test_a_campaign_over_the_margins_scenario_answers_how_many_fall_below(tmp_path):
    """The issue's question, on a small campaign: in how many cases does motor 2 fall below 2."""
    pytest.importorskip("distributed")
    pq = pytest.importorskip("pyarrow.parquet")
    camp = tmp_path / "c.toml"
    camp.write_text(f"""[campaign]
base = "{ROOT / 'scenarios' / 'motorMargins.toml'}"
runs = 6
seed = 5
[[disperse]]
key = "motors.coulomb_friction_Nm[1]"
dist = "uniform"
low = 0.0
high = 0.04
""")
    assert main(["mc", str(camp), "--out", str(tmp_path / "out"), "--workers", "1",
                 "--quiet"]) == 0
    t = pq.read_table(tmp_path / "out" / "runs.parquet").to_pydict()
    friction = t["motors.coulomb_friction_Nm[1]"]
    low = t["min.motor2_torque_margin"]
    assert all(isinstance(x, float) and x > 0 for x in low)
    # more friction, less margin: the order of the runs' margins is the reverse of friction's
    assert sorted(range(6), key=lambda i: friction[i]) == sorted(range(6), key=lambda i: -low[i])
    assert "motor2_torque_margin" not in t
    below = sum(x < 2.0 for x in low)
    text = (tmp_path / "out" / "summary.txt").read_text()
    k = min(range(6), key=lambda i: low[i])
    assert (f"  motor2_torque_margin: below in {below} of 6 runs; lowest {low[k]:.4g} (run "
            f"{t['index'][k]})\n") in text
    assert "torque margins (each run's minimum, against its [margins] min_margin):" in text


def test_reject_names_the_earliest_failure_a_jump_before_any_sample(tmp_path):
    """Samples and jumps are taken in time order: a jump failing at 3.2 s is named before a
    sample failing later in the same chunk."""
    text = SHORT.format(stop=40.0, n=30) + """[motors]
order = "simultaneous"
step_angle_deg = 0.7
pullout_torque_Nm = [0.4, 0.4]
holding_torque_Nm = [0.5, 0.6]
[gimbal]
kinematics = "table"
[margins]
impulse_window_s = 1e-9
min_margin = 6.75
margin_action = "{action}"
"""
    res = _run(tmp_path, text.format(action="report"))
    first_jump = min(r[0] for r in res.events)
    first_sample = min(float(res.data["time_s"][np.argmax(res.data[f"motor{k}_torque_margin"]
                                                          < 6.75)]) for k in (1, 2))
    assert first_jump < first_sample
    with pytest.raises(MarginError, match=rf"at t = {first_jump:.15g} s \(a velocity jump's "
                                          r"impulse: required"):
        _run(tmp_path, text.format(action="reject"))


def test_a_motor_that_never_steps_is_named_at_rest_and_its_figure_draws(tmp_path):
    """Motor 2 takes no step and bears no load here: with friction its minimum is at rest,
    without it nothing is required (and its margin, all inf, draws no trace)."""
    text = SHORT.format(stop=6.0, n=4).replace("[4, 4]", "[4, 0]")
    res = _run(tmp_path, text + "[motors]\npullout_torque_Nm = [0.4, 0.4]\n"
                                "coulomb_friction_Nm = [0.0, 0.01]\n")
    assert res.margins[1].text() == ("motor 2 of 'platform': minimum torque margin 13.33 at "
                                     "t = 0 s (at rest before its first step: required 0.03 N "
                                     "m, available 0.4 N m)")
    res = run_scenario(_write(tmp_path, text + "[motors]\npullout_torque_Nm = [0.4, 0.4]\n"),
                       plots=True, quiet=True)
    assert res.margins[1].text() == "motor 2 of 'platform': nothing required"
    assert np.all(np.isinf(res.data["motor2_torque_margin"])) and "margins" in res.figures


def test_a_pull_out_curve_changed_during_a_campaign_fails_its_runs(tmp_path):
    from gimbalkit.mc_run import RunSpec, run_one

    (tmp_path / "c.csv").write_text("speed_rad_s,torque_Nm\n0,0.4\n0.1,0.3\n")
    p = _write(tmp_path, SHORT.format(stop=12.0, n=4) + '[motors]\npullout_curve = "c.csv"\n')
    cfg = load_config(p)
    (path, digest), = [k.file for k in cfg.motors.pullout_curves[:1]]
    assert run_one(RunSpec(0, {}, "final", 1, 0.0, ((path, digest),)), cfg)["status"] == "ok"
    (tmp_path / "c.csv").write_text("speed_rad_s,torque_Nm\n0,0.5\n0.1,0.3\n")
    got = run_one(RunSpec(1, {"hub.mass_kg": 801.0}, "final", 1, 0.0, ((path, digest),)), cfg)
    assert got["status"] == "error"
    assert f"the pull-out curve {path!r} changed since the campaign started" in got["error"]
