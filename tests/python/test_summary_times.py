"""Times and config values print as written, not as %g's 6 digits or repr's 17 (issue 28,
item 7)."""
import contextlib
import io

from gimbalkit.cli import main


def test_times_in_the_summary_print_as_written(tmp_path):
    """A step time of 7 significant digits prints as written (%g showed 6: 1.23457)."""
    p = tmp_path / "s.toml"
    p.write_text("[command]\nsteps = [1, 0]\n[motors]\nstep_time_s = 1.234567\n"
                 "[simulation]\nstop_time_s = 1.3\n")
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["run", str(p), "--out", str(tmp_path / "o"), "--no-plots"]) == 0
    text = out.getvalue()
    assert "t = 0 .. 1.3 s" in text and "motion ends at 1.234567 s" in text


def test_a_short_stop_time_warns_with_the_time_as_written(tmp_path, capsys):
    p = tmp_path / "s.toml"
    p.write_text("[command]\nsteps = [1, 0]\n[motors]\nstep_time_s = 1.234567\n"
                 "[simulation]\nstop_time_s = 0.3\n")
    assert main(["run", str(p), "--out", str(tmp_path / "o"), "--no-plots"]) == 0
    err = capsys.readouterr().err
    assert (f"{p}:6: [simulation] stop_time_s = 0.3 ends the run before the commanded motion, "
            "which needs 1.234567 s") in err
