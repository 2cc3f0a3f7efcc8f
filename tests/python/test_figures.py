"""What a reader of the figures needs, checked on every figure of a run (issue 28, item 8): every
axis labelled, curves of a panel told apart (colour, width, style, marker), per-step motion
drawn as an envelope rather than a solid band, legends outside the data or placed by
matplotlib's "best", coinciding curves said to coincide, the campaign's histograms labelled."""
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

from gimbalkit import plots  # noqa: E402
from gimbalkit.config import load_config, parse_config  # noqa: E402
from gimbalkit.scenario import run_scenario  # noqa: E402

from mc_support import ROOT  # noqa: E402

#: Many short steps, a row every 0.01 s: the rates turn back about 600 times (a band unless
#: drawn as an envelope).
STEPPY = {"command": {"steps": [150, 150]}, "motors": {"step_time_s": 0.2},
          "simulation": {"profiler_step_s": 0.01, "output_step_s": 0.01}}
SIMULTANEOUS = {"command": {"steps": [40, 40]}, "motors": {"order": "simultaneous"},
                "gimbal": {"kinematics": "table"}}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    # The shipped tree, its first 60 s.
    text = (ROOT / "scenarios" / "twoArraysAndGimbaledBoom.toml").read_text()
    tree = tmp_path_factory.mktemp("tree") / "tree.toml"
    tree.write_text(text.replace("[simulation]\n", "[simulation]\nstop_time_s = 60.0\n", 1))
    yield {"steppy": run_scenario(parse_config(STEPPY), plots=True),
           "simultaneous": run_scenario(parse_config(SIMULTANEOUS), plots=True),
           "tree": run_scenario(load_config(tree), plots=True, warn=lambda _: None)}
    matplotlib.pyplot.close("all")


def _axes(runs):
    for name, r in runs.items():
        for stem, fig in r.figures.items():
            for ax in fig.axes:
                yield f"{name}/{stem}", fig, ax


def _curves(ax):
    """(label, colour, width, style, marker) of every labelled curve of a panel."""
    out = [(ln.get_label(), matplotlib.colors.to_hex(ln.get_color()), ln.get_linewidth(),
            ln.get_linestyle(), ln.get_marker()) for ln in ax.get_lines()
           if not ln.get_label().startswith("_")]
    out += [(c.get_label(), matplotlib.colors.to_hex(c.get_facecolor()[0], keep_alpha=False),
             float(c.get_linewidth()[0]), "fill", "") for c in ax.collections
            if isinstance(c, PolyCollection) and not c.get_label().startswith("_")]
    return out


def test_every_axis_of_every_figure_is_labelled(runs):
    for where, _, ax in _axes(runs):
        shared = ax.get_shared_x_axes().get_siblings(ax)
        assert any(a.get_xlabel() for a in shared), (where, ax.get_title())
        assert ax.get_ylabel(), (where, ax.get_title())
        if hasattr(ax, "get_zlabel"):
            assert ax.get_zlabel(), where


def test_no_two_curves_of_a_panel_look_alike(runs):
    for where, _, ax in _axes(runs):
        looks = [c[1:] for c in _curves(ax)]
        assert len(looks) == len(set(looks)), (where, ax.get_title(), _curves(ax))


def test_per_step_motion_is_an_envelope_with_a_zoom_not_a_band(runs):
    figs = runs["steppy"].figures
    for where, _, ax in _axes(runs):
        lo, hi = ax.get_ylim()
        for ln in ax.get_lines():  # swings counted against the panel's height
            y = np.asarray(ln.get_ydata(), float)
            assert plots._turns(y, hi - lo) <= plots.kDenseTurns, (where, ln.get_label())
    fig8 = figs["fig8_prescribed_states"].axes  # rows of (whole run, zoom)
    assert any(isinstance(c, PolyCollection) for c in fig8[2].collections)  # the rates' envelope
    assert fig8[1].get_title().startswith("zoom: t = ")
    assert len(fig8[3].get_lines()[0].get_xdata()) == plots.kZoomRows


def test_legends_are_outside_the_data_or_placed_best(runs):
    for where, fig, ax in _axes(runs):
        leg = ax.get_legend()
        if leg is None:
            continue
        fig.canvas.draw()
        box, frame = leg.get_window_extent(), ax.get_window_extent()
        assert leg._loc == 0 or box.x0 >= frame.x1 or hasattr(ax, "get_zlabel"), where


def test_coinciding_curves_say_so(runs):
    figs = runs["simultaneous"].figures
    labels = [ln.get_label() for ln in figs["fig7_motor_angles"].axes[0].get_lines()]
    assert labels[1].endswith(r"(= motor 1 $\theta_1$)")
    zoom = figs["motor_torques"].axes[1]  # the torques' zoom
    assert [ln.get_label() for ln in zoom.get_lines()][1].endswith(r"(= motor 1 $\tau_1$)")


def test_the_campaign_histograms_have_axis_labels():
    import pyarrow as pa

    from gimbalkit.mc_summary import summary_figures

    table = pa.table({"index": np.arange(20), "status": ["ok"] * 20,
                      "tip_deg": np.linspace(-25.0, -24.0, 20),
                      "max_H_drift_kg_m2_s": np.linspace(1e-15, 2e-15, 20)})
    fig = summary_figures(table)["mc_summary"]
    labels = {ax.get_title(): ax.get_xlabel() for ax in fig.axes[:2]}
    assert labels == {"tip_deg": "value [deg]", "max_H_drift_kg_m2_s": "value [kg m$^2$/s]"}
    assert all(ax.get_xlabel() and ax.get_ylabel() for ax in fig.axes)
