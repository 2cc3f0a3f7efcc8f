"""Valid values that are likely mistakes warn, naming file:line and the fix (issue 28 item 7)."""
import pytest

from gimbalkit.scenario import run_scenario


def warnings_of(tmp_path, text):
    p = tmp_path / "c.toml"
    p.write_text(text)
    got = []
    run_scenario(str(p), None, plots=False, quiet=True, warn=got.append)
    return [w.replace(f"{p}:", "c.toml:") for w in got]


@pytest.mark.parametrize("section,key", [("platform", "sigma_MB"), ("hub", "sigma_BN")])
def test_an_mrp_above_norm_1_warns_of_degrees(tmp_path, section, key):
    got = warnings_of(tmp_path, f"[simulation]\nstop_time_s = 0.2\n[command]\nsteps = [0, 0]\n"
                                f"[{section}]\n{key} = [0.0, 0.0, 90.0]\n")
    mrp = [w for w in got if "MRP" in w]
    assert len(mrp) == 1
    assert mrp[0].startswith(f"c.toml:6: [{section}] {key} = [0.0, 0.0, 90.0] is an MRP of norm 90")
    assert "degrees typed into an MRP?" in mrp[0] and "[0, 0, 0.414214]" in mrp[0]


def test_an_mrp_of_norm_1_does_not_warn(tmp_path):
    got = warnings_of(tmp_path, "[simulation]\nstop_time_s = 0.2\n[command]\nsteps = [0, 0]\n"
                                "[platform]\nsigma_MB = [0.0, 0.0, 1.0]\n")
    assert not [w for w in got if "MRP" in w]


def test_a_stop_before_the_motion_ends_warns_with_the_time_needed(tmp_path):
    got = warnings_of(tmp_path, "[simulation]\nstop_time_s = 2.5\n[command]\nsteps = [2, 1]\n")
    assert got == ["c.toml:2: [simulation] stop_time_s = 2.5 ends the run before the commanded "
                   "motion, which needs 3 s: the motors stop where they are then"]
    assert warnings_of(tmp_path, "[simulation]\nstop_time_s = 3.0\n[command]\nsteps = [2, 1]\n") \
        == []
