"""Figures of the gimbal thruster pointing scenario (the paper's Figs. 7-10 and more).

Every function takes the run's columns (``data[name]`` -> numpy array, names as in states.csv)
and returns a matplotlib Figure; :func:`save_all` writes them as PNG files.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["make_figures", "gimbal_figures", "hub_figures", "save_all", "FIGURE_STEMS",
           "TREE_FIGURE_STEMS", "fig_bodies"]

#: File stems of the figures make_figures returns (the PNG files of an output folder).
FIGURE_STEMS = ("fig7_motor_angles", "fig8_prescribed_states", "fig9a_tip_tilt",
                "fig9b_thrust_direction", "fig10_orientations", "hub_attitude_rate",
                "momentum_drift", "motor_torques")
#: Figures some runs add (scenario_figures): a tree of bodies' "bodies", the motor models'
#: "margins".
TREE_FIGURE_STEMS = ("bodies", "margins")


def _plt():
    import matplotlib.pyplot as plt  # the caller chooses the backend (the CLI: Agg)

    return plt


def _vec(data: dict[str, np.ndarray], stem: str) -> np.ndarray:
    return np.column_stack([data[f"{stem}_{i}"] for i in (1, 2, 3)])


def _mrp_to_dcm(s: np.ndarray) -> np.ndarray:
    """[BN] of each MRP row (S&J Eq. 3.153), vectorised."""
    s = np.atleast_2d(s)
    s2 = np.sum(s * s, axis=1)
    tilde = np.zeros((len(s), 3, 3))
    tilde[:, 0, 1], tilde[:, 0, 2] = -s[:, 2], s[:, 1]
    tilde[:, 1, 0], tilde[:, 1, 2] = s[:, 2], -s[:, 0]
    tilde[:, 2, 0], tilde[:, 2, 1] = -s[:, 1], s[:, 0]
    t2 = tilde @ tilde
    return np.eye(3) + (8.0 * t2 - 4.0 * (1.0 - s2)[:, None, None] * tilde) / (
        (1.0 + s2) ** 2)[:, None, None]


#: Line widths of the 1st, 2nd, 3rd curve of a panel (then again): coincident curves show as
#: nested stripes, not as a dashed line over a solid one (moire).
_WIDTHS = (2.6, 1.7, 1.0)
_MARKERS = "osd^v<>ph*"
#: A curve that turns back (by kTurnSwing of its range) more than kDenseTurns times over the
#: run (per-step motion) is drawn as its running min..max over kTurnsPerWindow of its turns (two periods of a
#: step's motion: the band a reader sees, with its edges where the motion starts and stops),
#: at most kEnvelopePoints points.
kDenseTurns = 60
kTurnSwing = 0.05  # a turn counts when the curve swings back by this fraction of its range
kTurnsPerWindow = 4
kEnvelopePoints = 2000
#: The zoom panels show this many rows around the largest value (a few steps of the paper's).
kZoomRows = 60


def _style(k: int) -> dict:
    return {"color": f"C{k % 10}", "linewidth": _WIDTHS[k % 3]}


def _turning_rows(y: np.ndarray, span: float | None = None) -> np.ndarray:
    """The rows where the curve turns back after swinging by more than kTurnSwing of `span`
    (default: its range; round-off jitter on a smooth curve is not a turn)."""
    y = np.asarray(y, float)
    d = np.sign(np.diff(y))
    rows = np.flatnonzero(d)
    d = d[rows]
    rows = rows[1:][d[1:] != d[:-1]]
    if rows.size < 2:
        return rows
    if span is None:
        span = float(np.nanmax(y) - np.nanmin(y))
    return rows[1:][np.abs(np.diff(y[rows])) > kTurnSwing * span]


def _turns(y: np.ndarray, span: float | None = None) -> int:
    """How many times the curve turns back (a band at the written size when many)."""
    return int(_turning_rows(y, span).size)


def _min_max(t: np.ndarray, y: np.ndarray, turning: np.ndarray
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t, min, max) of y over a centred window of kTurnsPerWindow turn spacings (the mean over
    the turns, or the median when larger: a sawtooth's turns come in close pairs), at most
    kEnvelopePoints of them."""
    gaps = np.diff(turning)
    w = int(kTurnsPerWindow * max(float(np.median(gaps)), float(np.mean(gaps)))) | 1  # odd
    padded = np.pad(y, w // 2, mode="edge")
    win = np.lib.stride_tricks.sliding_window_view(padded, w)
    step = max(1, len(y) // kEnvelopePoints)
    keep = np.r_[np.arange(0, len(y), step), len(y) - 1]
    return t[keep], win[keep].min(axis=1), win[keep].max(axis=1)


def _same(a, b) -> bool:
    """Whether two curves coincide at the plotted scale (one hides the other)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    scale = max(float(np.max(np.abs(a), initial=0.0)), float(np.max(np.abs(b), initial=0.0)))
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= 1e-6 * scale))


def _labels(curves: list, names: list) -> list:
    """Legend labels: a curve that coincides with an earlier one says so (it hides it)."""
    out = []
    for k, (y, name) in enumerate(zip(curves, names)):
        twin = next((names[j] for j in range(k) if _same(curves[j], y)), None)
        out.append(name if twin is None else f"{name} (= {twin.split(' (')[0]})")
    return out


def _trace(ax, t, y, k: int, label: str) -> None:
    """Curve k of a panel: a line, or its min..max envelope when per-step motion would make
    it a solid band."""
    st = _style(k)
    y = np.asarray(y, float)
    if _turns(y) > kDenseTurns:
        tt, lo, hi = _min_max(np.asarray(t, float), y, _turning_rows(y))
        ax.fill_between(tt, lo, hi, facecolor=st["color"], edgecolor=st["color"], alpha=0.45,
                        linewidth=st["linewidth"] * 0.5, label=f"{label} (min..max)")
    else:
        ax.plot(t, y, label=label, **st)


def _zoom_mask(t: np.ndarray, curves: list) -> np.ndarray:
    """kZoomRows consecutive rows centred on the largest |value| of the curves (within the
    run)."""
    n = len(t)
    peaks = [(float(np.max(np.abs(c))), int(np.argmax(np.abs(c)))) for c in curves if len(c)]
    centre = max(peaks)[1] if peaks else 0
    lo = max(0, min(centre - kZoomRows // 2, n - kZoomRows))
    m = np.zeros(n, bool)
    m[lo:lo + kZoomRows] = True
    return m


def _zoom(ax, t, curves: list, labels: list, m: np.ndarray) -> None:
    """The rows ``m`` (a short window: per-step motion at a readable time scale) of each curve,
    with markers; the legend beside the panel, outside the data."""
    t = np.asarray(t)
    for k, (y, label) in enumerate(zip(curves, labels)):
        ax.plot(t[m], np.asarray(y)[m], marker=_MARKERS[k % 10], markersize=3, label=label,
                color=f"C{k % 10}", linewidth=(2.2, 1.4, 0.8)[k % 3])
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")


def _zoomed_rows(plt, rows: int, height: float):
    """A figure of `rows` panels over the whole run (left) and their zooms (right)."""
    fig, axes = plt.subplots(rows, 2, figsize=(13, height), sharex="col", squeeze=False,
                             gridspec_kw={"width_ratios": (3.0, 1.3)})
    return fig, axes[:, 0], axes[:, 1]


def _label_time(axes, zooms, t, m: np.ndarray) -> None:
    """Time labels under both columns and the zoom's window above it."""
    axes[-1].set_xlabel("time [s]")
    zooms[-1].set_xlabel("time [s]")
    t = np.asarray(t)[m]
    shaded = any(ax.collections for ax in axes)
    if len(t):
        zooms[0].set_title(f"zoom: t = {t[0]:.15g} .. {t[-1]:.15g} s, each row marked"
                           + ("\n(left, shaded: running min..max over a few steps)" if shaded
                              else ""), fontsize="medium")


def fig_motor_angles(plt, data):
    t = data["time_s"]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    curves = [data[f"motor{k}_theta_deg"] for k in (1, 2)]
    for k, label in enumerate(_labels(curves, [rf"motor {k} $\theta_{k}$" for k in (1, 2)])):
        _trace(ax, t, curves[k], k, label)
    ax.set(xlabel="time [s]", ylabel="motor angle [deg]", title="Stepper motor angles (Fig. 7)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    fig.tight_layout()
    return fig


def fig_prescribed_states(plt, data):
    t = data["time_s"]
    fig, axes, zooms = _zoomed_rows(plt, 3, 10)
    rows = [("sigma_PM", r"$\sigma_{P/M}$ [-]", "MRP attitude"),
            ("omega_PM_P", r"$^P\omega_{P/M}$ [deg/s]",
             "angular velocity (rad/s in states.csv, plotted in deg/s)"),
            ("omegaPrime_PM_P", r"$^P\omega'_{P/M}$ [deg/s$^2$]",
             "angular acceleration (rad/s$^2$ in states.csv, plotted in deg/s$^2$)")]
    vs = [_vec(data, stem) if stem == "sigma_PM" else np.degrees(_vec(data, stem))
          for stem, _, _ in rows]
    m = _zoom_mask(t, list(vs[1].T))
    for ax, zoom, v, (stem, ylabel, title) in zip(axes, zooms, vs, rows):
        labels = _labels(list(v.T), [f"{stem}_{i + 1}" for i in range(3)])
        for i in range(3):
            _trace(ax, t, v[:, i], i, labels[i])
        ax.set(ylabel=ylabel, title=f"Gimbal {title} (Fig. 8)")
        ax.grid(True, alpha=0.3)
        _zoom(zoom, t, list(v.T), labels, m)
        zoom.set_ylabel(ylabel)
    _label_time(axes, zooms, t, m)
    fig.tight_layout()
    return fig


def fig_tip_tilt(plt, data, boundary_deg=None, tip_limits_deg=None, tilt_limits_deg=None):
    fig, ax = plt.subplots(figsize=(6.5, 6))
    if boundary_deg is not None and len(boundary_deg):
        b = np.vstack([boundary_deg, boundary_deg[:1]])
        # Wide and pale, under the trajectory: where the two coincide both stay visible.
        ax.plot(b[:, 1], b[:, 0], color="tab:red", linewidth=5, alpha=0.35,
                label="table reachable boundary")
    if tip_limits_deg is not None and tilt_limits_deg is not None:
        (p0, p1), (f0, f1) = tip_limits_deg, tilt_limits_deg
        ax.plot([f0, f1, f1, f0, f0], [p0, p0, p1, p1, p0], color="tab:gray", linestyle=":",
                label="tip/tilt limits")
    ax.plot(data["tilt_deg"], data["tip_deg"], color="tab:blue", linewidth=1.5,
            label="trajectory")
    ax.plot(data["tilt_deg"][0], data["tip_deg"][0], "o", color="tab:green", label="start")
    ax.plot(data["tilt_deg"][-1], data["tip_deg"][-1], "s", color="black", label="end")
    ax.set(xlabel=r"tilt $\phi$ [deg]", ylabel=r"tip $\psi$ [deg]",
           title="Gimbal pointing trajectory (Fig. 9a)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    return fig


def fig_thrust_direction(plt, data, direction_P):
    dcm_PM = _mrp_to_dcm(_vec(data, "sigma_PM"))
    d_M = np.einsum("nji,j->ni", dcm_PM, np.asarray(direction_P, float))  # [MP] d_P
    fig = plt.figure(figsize=(6.5, 6))
    ax = fig.add_subplot(projection="3d")
    u, v = np.mgrid[0:2 * np.pi:40j, 0:np.pi:20j]
    ax.plot_wireframe(np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v), color="0.85",
                      linewidth=0.4)
    ax.plot(d_M[:, 0], d_M[:, 1], d_M[:, 2], color="tab:blue", linewidth=1.5,
            label="thrust direction")
    ax.scatter(*d_M[0], color="tab:green", label="start")
    ax.scatter(*d_M[-1], color="black", marker="s", label="end")
    ax.set(xlabel=r"$\hat m_1$", ylabel=r"$\hat m_2$", zlabel=r"$\hat m_3$",
           title="Thrust direction in the mount frame (Fig. 9b)")
    ax.legend(loc="upper left", fontsize="small")
    fig.tight_layout()
    return fig


def fig_orientations(plt, data, sigma_MB):
    """Platform axes relative to the hub at the start and the end (Fig. 10)."""
    dcm_MB = _mrp_to_dcm(np.asarray(sigma_MB, float))[0]
    fig = plt.figure(figsize=(11, 5.5))
    for k, (idx, name) in enumerate([(0, "initial"), (-1, "final")]):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        dcm_PM = _mrp_to_dcm(_vec(data, "sigma_PM")[idx])[0]
        dcm_PB = dcm_PM @ dcm_MB
        for i, color in enumerate(("tab:red", "tab:green", "tab:blue")):
            axis_B = dcm_PB[i]  # row i of [PB]: p_i in B components
            ax.quiver(0, 0, 0, *np.eye(3)[i], color="0.6", linestyle=":", arrow_length_ratio=0.1)
            ax.quiver(0, 0, 0, *axis_B, color=color, arrow_length_ratio=0.12,
                      label=rf"$\hat p_{i + 1}$")
        ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1), xlabel=r"$\hat b_1$",
               ylabel=r"$\hat b_2$", zlabel=r"$\hat b_3$")
        ax.set_title(f"{name} platform orientation (t = {data['time_s'][idx]:.15g} s)",
                     fontsize="medium")
        ax.legend(loc="upper left", fontsize="small")
    fig.suptitle("Gimbal platform axes (colour) and hub axes (grey) (Fig. 10)")
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.94))
    return fig


def fig_hub(plt, data):
    t = data["time_s"]
    fig, axes, zooms = _zoomed_rows(plt, 2, 7)
    s, w = _vec(data, "sigma_BN"), np.degrees(_vec(data, "omega_BN_B"))
    rows = [(s, "sigma_BN", r"$\sigma_{B/N}$ [-]", "Hub attitude"),
            (w, "omega_BN_B", r"$\omega_{B/N}$ [deg/s]",
             "Hub angular velocity (rad/s in states.csv, plotted in deg/s)")]
    m = _zoom_mask(t, list(w.T))
    for ax, zoom, (v, stem, ylabel, title) in zip(axes, zooms, rows):
        labels = _labels(list(v.T), [f"{stem}_{i + 1}" for i in range(3)])
        for i in range(3):
            _trace(ax, t, v[:, i], i, labels[i])
        ax.set(ylabel=ylabel, title=title)
        ax.grid(True, alpha=0.3)
        _zoom(zoom, t, list(v.T), labels, m)
        zoom.set_ylabel(ylabel)
    _label_time(axes, zooms, t, m)
    fig.tight_layout()
    return fig


def fig_momentum(plt, data):
    """Drift of the total momenta from their initial values (conserved without external forces)."""
    t = data["time_s"]
    P, H = _vec(data, "P_N"), _vec(data, "H_N")
    fig, axes = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True)
    for ax, v, name, unit in ((axes[0], P, "P_N", "kg m/s"), (axes[1], H, "H_N", "kg m$^2$/s")):
        for i in range(3):
            _trace(ax, t, v[:, i] - v[0, i], i, f"{name}_{i + 1}")
        ax.set(ylabel=f"{name} - {name}(0) [{unit}]",
               title=f"Drift of the total {'linear' if name == 'P_N' else 'angular'} momentum")
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    return fig


def fig_motor_torques(plt, data):
    """The torque each motor supplies (tau_i = J_i . L, L the mount's torque on the platform about
    the pivot) and the power: the numbers a motor is sized by."""
    t = data["time_s"]
    fig, axes, zooms = _zoomed_rows(plt, 2, 7)
    taus = [data[f"motor{k}_torque_Nm"] for k in (1, 2)]
    peaks = [float(np.max(np.abs(tau))) if len(tau) else 0.0 for tau in taus]
    labels = _labels(taus, [rf"motor {k + 1} $\tau_{k + 1}$ (peak {p:.3g} N m)"
                            for k, p in enumerate(peaks)])
    for k, tau in enumerate(taus):
        _trace(axes[0], t, tau, k, labels[k])
    axes[0].set(ylabel="motor torque [N m]", title="Motor torques")
    m = _zoom_mask(t, taus)
    _zoom(zooms[0], t, taus, labels, m)
    zooms[0].set_ylabel("motor torque [N m]")
    power = r"$\tau_1\dot\theta_1 + \tau_2\dot\theta_2$"
    _trace(axes[1], t, data["motor_power_W"], 0, power)
    axes[1].set(ylabel="power [W]", title="Motor power (= the joint power)")
    _zoom(zooms[1], t, [data["motor_power_W"]], [power], m)
    zooms[1].set_ylabel("power [W]")
    _label_time(axes, zooms, t, m)
    for ax in (*axes, *zooms):
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    return fig


def _torques(data, name, drive, prefix):
    """(label, torque) of a body's drive: a gimbal's two motors, a single-axis drive's hinge
    (none when the run has no torque columns)."""
    if f"{prefix}motor1_torque_Nm" not in data and f"{prefix}actuator_torque_Nm" not in data:
        return []
    if drive == "gimbal":
        return [(f"{name} motor {k}", data[f"{prefix}motor{k}_torque_Nm"]) for k in (1, 2)]
    if drive == "single_axis":
        return [(f"{name} (hinge)", data[f"{prefix}actuator_torque_Nm"])]
    return []


def _envelope(t, y, bins=400):
    """(t, max |y|) over `bins` equal slices of the run: a drive that steps many times in the
    plotted span reads as its peak torque over time, not as a solid band."""
    y = np.abs(np.asarray(y))
    if len(y) <= 2 * bins:
        return t, y
    edges = np.linspace(0, len(y), bins + 1).astype(int)
    peaks = np.array([y[a:b].max() for a, b in zip(edges[:-1], edges[1:])])
    mids = np.array([t[(a + b - 1) // 2] for a, b in zip(edges[:-1], edges[1:])])
    return mids, peaks


def _body_motions(data, bodies) -> tuple[list, list]:
    """(label, curve) of every single-axis body's joint angle [deg] and of every gimbal's
    |omega_PM_P| [deg/s]."""
    angles, rates = [], []
    for name, drive, prefix in bodies:
        if drive == "single_axis":
            angles.append((f"{name}: joint angle", data[f"{prefix}theta_deg"]))
        elif drive == "gimbal":
            w = np.linalg.norm(np.column_stack(
                [data[f"{prefix}omega_PM_P_{i}"] for i in (1, 2, 3)]), axis=1)
            rates.append((rf"{name}: $|\omega_{{PM}}|$", np.degrees(w)))
    return angles, rates


def fig_bodies(plt, data, bodies):
    """Every body of a tree (name, drive, column prefix): its motion relative to its mount (the
    joint angles of single-axis drives; the |omega_PM_P| of gimbals, a panel of its own), its
    drive's torques, and the spacecraft's energy balance (the panels of the columns the run
    has)."""
    t = data["time_s"]
    angles, rates = _body_motions(data, bodies)
    motion = [(c, unit, title) for c, unit, title in (
        (angles, "joint angle [deg]", "Joint angle of each single-axis drive"),
        (rates, r"$|\omega_{PM}|$ [deg/s]",
         "Gimbal rate relative to its mount (rad/s in states.csv, plotted in deg/s)")) if c]
    fig, axes = plt.subplots(len(motion) + 2, 1, figsize=(11, 3 * (len(motion) + 2)),
                             sharex=True, squeeze=False)
    axes = axes[:, 0]
    for ax, (curves, unit, title) in zip(axes, motion):
        for k, label in enumerate(_labels([c for _, c in curves], [n for n, _ in curves])):
            _trace(ax, t, curves[k][1], k, label)
        ax.set(ylabel=unit, title=title)
    torques = [(f"{label} (peak {float(np.max(np.abs(tau), initial=0.0)):.3g} N m)",
                _envelope(t, tau)) for name, drive, prefix in bodies
               for label, tau in _torques(data, name, drive, prefix)]
    ax = axes[len(motion)]
    for k, label in enumerate(_labels([e[1] for _, e in torques], [n for n, _ in torques])):
        ax.plot(*torques[k][1], label=label, **_style(k))
    ax.set(ylabel="|torque|, peak per interval [N m]",
           title="Torque of each drive (envelope of |torque| over 1/400 of the run)")
    for k, (name, label) in enumerate((("actuator_work_J", "actuator work"),
                                       ("energy_balance_residual_J",
                                        "energy balance residual"))):
        if name in data:
            _trace(axes[-1], t, data[name], k, label)
    axes[-1].set(xlabel="time [s]", ylabel="energy [J]",
                 title="Energy: work done and the balance residual")
    for ax in axes:
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")
    fig.tight_layout()
    return fig


def gimbal_figures(data: dict[str, np.ndarray], *, boundary_deg: Any = None,
                   tip_limits_deg: Any = None, tilt_limits_deg: Any = None,
                   direction_P: Any = (0.0, 0.0, 1.0), sigma_MB: Any = (0.0, 0.0, 0.0)) -> dict:
    """A gimbal's figures (its columns under the shorthand platform's names), keyed by stem;
    "motor_torques" only when the run has the motor torque columns."""
    plt = _plt()
    figs = {
        "fig7_motor_angles": fig_motor_angles(plt, data),
        "fig8_prescribed_states": fig_prescribed_states(plt, data),
        "fig9a_tip_tilt": fig_tip_tilt(plt, data, boundary_deg, tip_limits_deg, tilt_limits_deg),
        "fig9b_thrust_direction": fig_thrust_direction(plt, data, direction_P),
        "fig10_orientations": fig_orientations(plt, data, sigma_MB),
    }
    if "motor1_torque_Nm" in data:
        figs["motor_torques"] = fig_motor_torques(plt, data)
    return figs


def fig_margins(plt, data, motors: list[tuple[str, str]], min_margin: float):
    """Each motor's torque margin (available / required) over time, against the minimum;
    ``motors``: (label, column prefix) of each motor with a model."""
    t = data["time_s"]
    fig, axes = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True)
    for i, (label, p) in enumerate(motors):
        m = np.where(np.isfinite(data[p + "torque_margin"]), data[p + "torque_margin"], np.nan)
        if np.any(np.isfinite(m)):  # else nothing was required: no margin to draw
            _trace(axes[0], t, m, i, f"{label} (min {float(np.nanmin(m)):.3g})")
        _trace(axes[1], t, data[p + "required_torque_Nm"], i, f"{label} required")
        _trace(axes[1], t, data[p + "available_torque_Nm"], i + len(motors),
               f"{label} available")
    axes[0].axhline(min_margin, color="r", ls="--", label=f"min_margin {min_margin:g}")
    axes[0].set(ylabel="available / required [-]", yscale="log",
                title="Torque margin of each motor (smooth part; impulses in the summary)")
    axes[1].set(ylabel="torque at the shaft [N m]", xlabel="time [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")
    fig.tight_layout()
    return fig


def hub_figures(data: dict[str, np.ndarray]) -> dict:
    """The hub's attitude and rate and the momenta, keyed by stem."""
    plt = _plt()
    return {"hub_attitude_rate": fig_hub(plt, data), "momentum_drift": fig_momentum(plt, data)}


def make_figures(data: dict[str, np.ndarray], **gimbal: Any) -> dict:
    """All figures of the paper's spacecraft (gimbal_figures' keywords), keyed by file stem."""
    figs = gimbal_figures(data, **gimbal)
    hub = hub_figures(data)
    out = {**{k: figs[k] for k in list(figs)[:5]}, **hub}
    if "motor_torques" in figs:
        out["motor_torques"] = figs["motor_torques"]
    return out


def save_all(figures: dict, out_dir: str | Path, dpi: int = 110) -> list[Path]:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for stem, fig in figures.items():
        p = out / f"{stem}.png"
        fig.savefig(p, dpi=dpi)
        paths.append(p)
    return paths
