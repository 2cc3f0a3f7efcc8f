"""The cubic interpolation of the lookup table (issue 22): the [gimbal] interpolation and
table_sigma_deg keys, their errors with file and line, runs in both kinematics, the Python API
(withInterpolation, fingerprints, warnings) and the Monte Carlo's noisy tables."""
import math
import warnings

import numpy as np
import pytest

import gimbalkit as gk
from gimbalkit.config import ConfigError, load_config, parse_config
from gimbalkit.mc_run import _noisy_table
from gimbalkit.scenario import run_scenario

kTolClosedForm = 1e-12
kTolMomentumRel = 1e-11  # momentum drift relative to the momentum the hub exchanges
CUBIC = gk.TableInterpolation.kCubic


def write(tmp_path, text, name="c.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_keys_default_to_the_slerp_and_parse():
    c = parse_config({})
    assert c.gimbal.interpolation == "slerp"
    assert c.gimbal.table_sigma_deg is None
    c = parse_config({"gimbal": {"interpolation": "cubic", "table_sigma_deg": 0.01}})
    assert c.gimbal.interpolation == "cubic"
    assert c.gimbal.table_sigma_deg == 0.01


@pytest.mark.parametrize("text, line, fragment", [
    ('[gimbal]\ninterpolation = "spline"\n', 2,
     "[gimbal] interpolation = \"spline\" is invalid: expected 'slerp' or 'cubic'"),
    ('[gimbal]\ninterpolation = "cubic"\ntable_sigma_deg = 0.0\n', 3,
     "[gimbal] table_sigma_deg = 0.0 is invalid: expected a number > 0"),
    ('[gimbal]\ninterpolation = "cubic"\ntable_sigma_deg = -0.01\n', 3,
     "table_sigma_deg = -0.01 is invalid: expected a number > 0"),
    ('[gimbal]\ninterpolation = "cubic"\ntable_sigma_deg = "small"\n', 3,
     "table_sigma_deg = \"small\" is invalid"),
    ('[gimbal]\ntable_sigma_deg = 0.01\n', 2,
     "[gimbal] table_sigma_deg = 0.01 is invalid: expected no table_sigma_deg with "
     "interpolation = \"slerp\": the smoothing spline needs interpolation = \"cubic\""),
    ('[gimbal]\ninterpolation = "slerp"\n\ntable_sigma_deg = 0.01\n', 4,
     "expected no table_sigma_deg with interpolation = \"slerp\""),
])
def test_bad_keys_name_the_file_and_line(tmp_path, text, line, fragment):
    p = write(tmp_path, text)
    with pytest.raises(ConfigError) as info:
        load_config(p)
    msg = str(info.value)
    assert msg.startswith(f"{p}:{line}:"), msg
    assert fragment in msg, msg


@pytest.fixture(scope="module")
def runs():
    """The paper's maneuver in both kinematics, slerp and cubic."""
    out = {}
    for kin in ("step_geodesic", "table"):
        for interp in ("slerp", "cubic"):
            cfg = parse_config({"gimbal": {"kinematics": kin, "interpolation": interp}})
            out[kin, interp] = run_scenario(cfg, None, plots=False)
    return out


@pytest.mark.parametrize("kin", ["step_geodesic", "table"])
def test_a_cubic_run_works_in_both_kinematics(runs, kin):
    slerp, cubic = runs[kin, "slerp"], runs[kin, "cubic"]
    assert cubic.table.interpolation == CUBIC
    assert slerp.table.interpolation == gk.TableInterpolation.kSlerp
    assert gk.tableFingerprint(cubic.table) != gk.tableFingerprint(slerp.table)
    d, s = cubic.data, slerp.data
    # Same start and end (the nodes keep the file's values), a different path between them.
    for k in ("tip_deg", "tilt_deg"):
        assert d[k][0] == s[k][0] == pytest.approx(d[k][0], abs=kTolClosedForm)
        assert d[k][-1] == pytest.approx(s[k][-1], abs=1e-9)
    gap = np.max(np.abs(d["motor1_torque_Nm"] - s["motor1_torque_Nm"]))
    peak = np.max(np.abs(s["motor1_torque_Nm"]))
    assert 1e-4 * peak < gap < 0.05 * peak  # the slerp's few-% torque error, not more
    for stem in ("H_N", "P_N"):
        assert cubic.max_drift[stem] < 1e-12
    assert np.all(np.isfinite(d["motor_power_W"]))


def test_cubic_in_a_config_file_and_the_resolved_file(tmp_path):
    p = write(tmp_path, '[gimbal]\ninterpolation = "cubic"\ntable_sigma_deg = 0.002\n'
                        'kinematics = "table"\n[motors]\norder = "simultaneous"\n'
                        '[command]\nsteps = [20, 30]\n')
    r = run_scenario(p, tmp_path / "out", plots=False)
    assert r.table.smoothingSigma == pytest.approx(math.radians(0.002), rel=1e-15)
    n = r.table.tipGrid.size
    for rss in r.table.smoothingResidual:
        assert rss == pytest.approx(n * math.radians(0.002) ** 2, rel=1e-5)
    resolved = (tmp_path / "out" / "config.resolved.toml").read_text()
    assert 'interpolation = "cubic"' in resolved
    assert "table_sigma_deg = 0.002" in resolved
    again = run_scenario(tmp_path / "out" / "config.resolved.toml", None, plots=False)
    assert np.array_equal(again.data["sigma_PM_1"], r.data["sigma_PM_1"])


def test_a_sigma_beyond_the_tables_scatter_warns_once(tmp_path):
    p = write(tmp_path, '[gimbal]\ninterpolation = "cubic"\ntable_sigma_deg = 50.0\n'
                        '[command]\nsteps = [2, 2]\n')
    seen = []
    run_scenario(p, None, plots=False, warn=seen.append)
    assert len(seen) == 1 and "smoothest fit" in seen[0], seen


def test_the_python_api():
    t = gk.defaultTable()
    c = t.withInterpolation(CUBIC)
    assert t.interpolation == gk.TableInterpolation.kSlerp  # unchanged
    assert "interpolation=cubic" in repr(c)
    th = math.radians(64.0)
    assert np.array_equal(c.tipTilt(th, th), t.tipTilt(th, th))  # a node: the file's values
    mid = math.radians(65.3)
    assert abs(c.tipTilt(mid, mid)[0] - t.tipTilt(mid, mid)[0]) > 1e-7  # between: the spline's
    assert c.cellTipTilt(32, 32, 0.65, 0.65) == pytest.approx(c.tipTilt(mid, mid), abs=1e-12)
    assert c.smoothingSigma == 0.0 and c.smoothingResidual == [0.0, 0.0]
    with pytest.raises(ValueError, match=r"sigma_rad = -0\.1 must be finite and >= 0"):
        t.withInterpolation(CUBIC, -0.1)
    with pytest.raises(ValueError, match="only to the cubic"):
        t.withInterpolation(gk.TableInterpolation.kSlerp, 0.1)
    with pytest.warns(UserWarning, match="smoothest fit"):
        t.withInterpolation(CUBIC, math.radians(40.0))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        s = t.withInterpolation(CUBIC, math.radians(0.01))
    assert s.smoothingParameter[0] > 0.0
    assert len({gk.tableFingerprint(x) for x in (t, c, s)}) == 3
    assert gk.tableFingerprint(c.withInterpolation(gk.TableInterpolation.kSlerp)) == \
        gk.tableFingerprint(t)


def test_the_monte_carlos_noisy_table_keeps_the_interpolation():
    t = gk.defaultTable().withInterpolation(CUBIC, math.radians(0.01))
    n = _noisy_table(t, 0.01, 7, 3)
    assert n.interpolation == CUBIC
    assert n.smoothingSigma == t.smoothingSigma
    assert not np.array_equal(n.tipGrid, t.tipGrid)
    assert _noisy_table(gk.defaultTable(), 0.01, 7, 3).interpolation == \
        gk.TableInterpolation.kSlerp
