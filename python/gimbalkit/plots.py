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
#: Figures only a tree of bodies has (scenario_figures adds them).
TREE_FIGURE_STEMS = ("bodies",)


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


def fig_motor_angles(plt, data):
    t = data["time_s"]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(t, data["motor1_theta_deg"], label=r"motor 1 $\theta_1$")
    ax.plot(t, data["motor2_theta_deg"], label=r"motor 2 $\theta_2$", linestyle="--")
    ax.set(xlabel="time [s]", ylabel="motor angle [deg]", title="Stepper motor angles (Fig. 7)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    return fig


def fig_prescribed_states(plt, data):
    t = data["time_s"]
    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    rows = [("sigma_PM", r"$\sigma_{P/M}$ [-]", "MRP attitude"),
            ("omega_PM_P", r"$^P\omega_{P/M}$ [deg/s]", "angular velocity"),
            ("omegaPrime_PM_P", r"$^P\omega'_{P/M}$ [deg/s$^2$]", "angular acceleration")]
    for ax, (stem, ylabel, title) in zip(axes, rows):
        v = _vec(data, stem)
        if stem != "sigma_PM":
            v = np.degrees(v)
        for i in range(3):
            ax.plot(t, v[:, i], label=f"{stem}_{i + 1}")
        ax.set(ylabel=ylabel, title=f"Gimbal {title} (Fig. 8)")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="small")
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    return fig


def fig_tip_tilt(plt, data, boundary_deg=None, tip_limits_deg=None, tilt_limits_deg=None):
    fig, ax = plt.subplots(figsize=(6.5, 6))
    if boundary_deg is not None and len(boundary_deg):
        b = np.vstack([boundary_deg, boundary_deg[:1]])
        ax.plot(b[:, 1], b[:, 0], color="tab:red", label="table reachable boundary")
    if tip_limits_deg is not None and tilt_limits_deg is not None:
        (p0, p1), (f0, f1) = tip_limits_deg, tilt_limits_deg
        ax.plot([f0, f1, f1, f0, f0], [p0, p0, p1, p1, p0], color="tab:gray", linestyle=":",
                label="tip/tilt limits")
    ax.plot(data["tilt_deg"], data["tip_deg"], color="tab:blue", label="trajectory")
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
    ax.plot(d_M[:, 0], d_M[:, 1], d_M[:, 2], color="tab:blue", label="thrust direction")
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
               ylabel=r"$\hat b_2$", zlabel=r"$\hat b_3$",
               title=f"{name} platform orientation (t = {data['time_s'][idx]:.1f} s)")
        ax.legend(loc="upper left", fontsize="small")
    fig.suptitle("Gimbal platform axes (colour) and hub axes (grey) (Fig. 10)")
    fig.tight_layout()
    return fig


def fig_hub(plt, data):
    t = data["time_s"]
    fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    s, w = _vec(data, "sigma_BN"), _vec(data, "omega_BN_B")
    for i in range(3):
        axes[0].plot(t, s[:, i], label=f"sigma_BN_{i + 1}")
        axes[1].plot(t, np.degrees(w[:, i]), label=f"omega_BN_B_{i + 1}")
    axes[0].set(ylabel=r"$\sigma_{B/N}$ [-]", title="Hub attitude")
    axes[1].set(ylabel=r"$\omega_{B/N}$ [deg/s]", xlabel="time [s]", title="Hub angular velocity")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    return fig


def fig_momentum(plt, data):
    """Drift of the total momenta from their initial values (conserved without external forces)."""
    t = data["time_s"]
    P, H = _vec(data, "P_N"), _vec(data, "H_N")
    fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    for ax, v, name, unit in ((axes[0], P, "P_N", "kg m/s"), (axes[1], H, "H_N", "kg m$^2$/s")):
        for i in range(3):
            ax.plot(t, v[:, i] - v[0, i], label=f"{name}_{i + 1}")
        ax.set(ylabel=f"{name} - {name}(0) [{unit}]",
               title=f"Drift of the total {'linear' if name == 'P_N' else 'angular'} momentum")
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="small")
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    return fig


def fig_motor_torques(plt, data):
    """The torque each motor supplies (tau_i = J_i . L, L the mount's torque on the platform about
    the pivot) and the power: the numbers a motor is sized by."""
    t = data["time_s"]
    fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    for k, style in ((1, "-"), (2, "--")):
        tau = data[f"motor{k}_torque_Nm"]
        peak = float(np.max(np.abs(tau))) if len(tau) else 0.0
        axes[0].plot(t, tau, linestyle=style,
                     label=rf"motor {k} $\tau_{k}$ (peak {peak:.3g} N m)")
    axes[0].set(ylabel="motor torque [N m]", title="Motor torques")
    axes[1].plot(t, data["motor_power_W"], label=r"$\tau_1\dot\theta_1 + \tau_2\dot\theta_2$")
    axes[1].set(ylabel="power [W]", xlabel="time [s]", title="Motor power (= the joint power)")
    for ax in axes:
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="small")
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


def fig_bodies(plt, data, bodies):
    """Every body of a tree (name, drive, column prefix): its motion relative to its mount (the
    joint angle of a single-axis drive, else |omega_PM_P|), its drive's torques, and the
    spacecraft's energy balance (the panels of the columns the run has)."""
    t = data["time_s"]
    fig, axes = plt.subplots(3, 1, figsize=(8, 8.5), sharex=True)
    for name, drive, prefix in bodies:
        if drive == "single_axis":
            axes[0].plot(t, data[f"{prefix}theta_deg"], label=f"{name}: joint angle [deg]")
        elif drive == "gimbal":
            w = np.degrees(np.linalg.norm(np.column_stack(
                [data[f"{prefix}omega_PM_P_{i}"] for i in (1, 2, 3)]), axis=1))
            axes[0].plot(t, w, "--", label=rf"{name}: $|\omega_{{PM}}|$ [deg/s]")
        for label, tau in _torques(data, name, drive, prefix):
            peak = float(np.max(np.abs(tau))) if len(tau) else 0.0
            axes[1].plot(*_envelope(t, tau), label=f"{label} (peak {peak:.3g} N m)")
    axes[0].set(title="Body motion relative to its mount")
    axes[1].set(ylabel="|torque|, peak per interval [N m]",
                title="Torque of each drive (envelope of |torque| over 1/400 of the run)")
    for name, label in (("actuator_work_J", "actuator work [J]"),
                        ("energy_balance_residual_J", "energy balance residual [J]")):
        if name in data:
            axes[2].plot(t, data[name], label=label)
    axes[2].set(xlabel="time [s]", title="Energy: work done and the balance residual")
    for ax in axes:
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")
    fig.set_size_inches(11, 8.5)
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
