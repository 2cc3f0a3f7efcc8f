"""The columns of states.csv and events.csv: their names, units and values from a chain's recorders.

Every body is alike: its columns are named "<name>_<stem>", except the shorthand's "platform"
(the paper's file), whose columns keep today's names (no prefix), so the paper's states.csv has the
same header and values as before. The order: time_s; the shorthand platform's gimbal state; the
hub's state and momenta (CSV_COLUMNS ends there); the energies, the shorthand platform's mount
reaction, motor torques and powers, the work and the energy balance (EXTRA_COLUMNS); with
gravity the balance relative to the centre of mass; then every other body's columns, in body
order. A name that two columns would share is a config error (check_unique).

A host that cannot fill every column (gimbalkit_bsk's Basilisk host: no work accumulators, and
no joint loads with Basilisk's own effector) leaves out whole groups (COLUMN_GROUPS) with
``column_names(cfg, without=...)``; the columns it has keep their names and order.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from .config import ConfigError, ScenarioConfig
from .motors import MARGIN_STEMS, margin_columns, motor_kinematics, motor_models

__all__ = ["CSV_COLUMNS", "EXTRA_COLUMNS", "RELATIVE_COLUMNS", "EVENT_COLUMNS", "COLUMN_GROUPS",
           "column_names",
           "column_units", "chain_columns", "event_rows", "check_unique", "add_vector_columns",
           "gimbal_state_columns", "config_motor_models"]


def _vec(stem: str) -> list[str]:
    return [f"{stem}_{i}" for i in (1, 2, 3)]


#: A gimbal's state: its motors, tip/tilt and prescribed rotation (from its profiler).
_GIMBAL_STATE = ([f"motor{k}_{q}" for k in (1, 2)
                  for q in ("theta_deg", "thetaDot_deg_s", "thetaDDot_deg_s2", "stepCount")]
                 + ["tip_deg", "tilt_deg"] + _vec("sigma_PM") + _vec("omega_PM_P")
                 + _vec("omegaPrime_PM_P"))
_HUB_STATE = (_vec("r_BN_N") + _vec("v_BN_N") + _vec("sigma_BN") + _vec("omega_BN_B")
              + _vec("P_N") + _vec("H_N"))
#: A gimbal's mount reaction on its parent and its motors' torques and powers.
_GIMBAL_LOADS = (_vec("mountForce_B") + _vec("mountTorque_B")
                 + ["motor1_torque_Nm", "motor2_torque_Nm", "motor_power_W", "joint_power_W"])
_ENERGIES = _vec("H_C_N") + ["rotKineticEnergy_J", "orbKineticEnergy_J"]
_WORK = ["actuator_work_J", "energy_balance_residual_J"]

#: Contract of the paper's states.csv: these columns, in this order; further columns follow.
CSV_COLUMNS = ["time_s"] + _GIMBAL_STATE + _HUB_STATE
#: The paper's columns after the contract ones.
EXTRA_COLUMNS = _ENERGIES + _GIMBAL_LOADS + _WORK
#: With gravity: the balance of the motion relative to the centre of mass (docs/dynamics.md).
RELATIVE_COLUMNS = ["relative_load_work_J", "energy_balance_residual_C_J"]

_BODY_MOTION = _vec("sigma_PM") + _vec("omega_PM_P") + _vec("omegaPrime_PM_P")
_BODY_JOINT = (_vec("joint_force_M") + _vec("joint_torque_M") + _vec("mountForce_B")
               + _vec("mountTorque_B"))


#: The groups of columns a host may not fill: "loads" (every body's joint reaction, motor and
#: actuator torques and powers), "work" (the work accumulators and energy balances).
COLUMN_GROUPS = ("loads", "work")
_LOAD_STEMS = frozenset(_GIMBAL_LOADS + _BODY_JOINT
                        + ["actuator_power_W", "actuator_torque_Nm", "motor_torque_Nm"])


def _body_stems(drive: str) -> list[str]:
    """The column stems of a body that is not the shorthand's platform."""
    if drive == "gimbal":
        return _GIMBAL_STATE + _GIMBAL_LOADS + _vec("joint_force_M") + _vec("joint_torque_M") + [
            "actuator_power_W"]
    if drive == "single_axis":
        return (["theta_deg", "motor_theta_deg"] + _BODY_MOTION + _BODY_JOINT
                + ["actuator_torque_Nm", "motor_torque_Nm", "actuator_power_W"])
    return _BODY_MOTION + _BODY_JOINT + ["actuator_power_W"]


def _owned_columns(cfg: ScenarioConfig) -> list[tuple[str, int | None, str]]:
    """(column, body index or None for the run's own columns, group), in file order; group
    "state" or one of COLUMN_GROUPS."""
    shorthand = cfg.shorthand
    out: list[tuple[str, int | None, str]] = [("time_s", None, "state")]
    out += [(c, 0, "state") for c in _GIMBAL_STATE] if shorthand else []
    out += [(c, None, "state") for c in _HUB_STATE + _ENERGIES]
    out += [(c, 0, "loads") for c in _GIMBAL_LOADS] if shorthand else []
    out += [(c, None, "work") for c in _WORK]
    out += [(c, None, "work") for c in RELATIVE_COLUMNS] if cfg.gravity.mu_m3_s2 != 0.0 else []
    models = config_motor_models(cfg)
    for i, b in enumerate(cfg.bodies):
        if not (shorthand and i == 0):
            out += [(f"{b.name}_{s}", i, "loads" if s in _LOAD_STEMS else "state")
                    for s in _body_stems(b.drive)]
        out += [(m.prefix + s, i, "loads") for m in models if m.body == i
                for s in MARGIN_STEMS]
    return out


def config_motor_models(cfg: ScenarioConfig) -> list:
    """The motors with a model (gimbalkit.motors), their columns prefixed as their body's."""
    if not any(_has_model(b) for b in cfg.bodies):
        return []
    prefixes = ["" if cfg.shorthand and i == 0 else f"{b.name}_"
                for i, b in enumerate(cfg.bodies)]
    return motor_models(cfg, prefixes)


def _has_model(b: Any) -> bool:
    c = b.motors if b.drive == "gimbal" else b.single_axis
    return c is not None and bool(c.pullout_curves)


def column_names(cfg: ScenarioConfig, *, without: tuple[str, ...] = ()) -> list[str]:
    """Every column of the run's states.csv, in order; ``without``: groups of COLUMN_GROUPS to
    leave out (what a host cannot fill)."""
    unknown = [g for g in without if g not in COLUMN_GROUPS]
    if unknown:
        raise ValueError(f"column_names: without = {list(without)!r}: unknown group(s) "
                         f"{unknown!r}; allowed: {list(COLUMN_GROUPS)!r}")
    return [c for c, _, group in _owned_columns(cfg) if group not in without]


def check_unique(cfg: ScenarioConfig) -> None:
    """A body name that makes a column ambiguous (two columns of one name) is a ConfigError
    naming the body's line and the column."""
    owner: dict[str, int | None] = {}
    for col, i, _ in _owned_columns(cfg):
        if col in owner:
            j = i if i is not None else owner[col]
            other = owner[col] if i is not None else i
            what = ("the run's own column" if other is None
                    else f"a column of body {cfg.bodies[other].name!r}")
            raise ConfigError(
                f"{cfg.where(cfg.body_address(j), 'name')}: body name {cfg.bodies[j].name!r} "
                f"makes states.csv column {col!r} ambiguous (it is also {what}): rename the "
                "body")
        owner[col] = i


_UNIT_SUFFIXES = (("_deg_s2", "deg/s^2"), ("_deg_s", "deg/s"), ("_deg", "deg"), ("_Nm", "N m"),
                  ("_W", "W"), ("_J", "J"), ("_s", "s"))
_STEM_UNITS = {  # stem -> (unit, frame): vectors and the names without a unit suffix
    "sigma_PM": ("-", "MRP of P relative to its mount M"),
    "omega_PM_P": ("rad/s", "P components"), "omegaPrime_PM_P": ("rad/s^2", "P components"),
    "r_BN_N": ("m", "N components"), "v_BN_N": ("m/s", "N components"),
    "sigma_BN": ("-", "MRP of B relative to N"), "omega_BN_B": ("rad/s", "B components"),
    "P_N": ("kg m/s", "N components"), "H_N": ("kg m^2/s", "about N's origin, N components"),
    "H_C_N": ("kg m^2/s", "about the system centre of mass, N components"),
    "mountForce_B": ("N", "on the parent, B components"),
    "mountTorque_B": ("N m", "on the parent about B, B components"),
    "joint_force_M": ("N", "on the subtree, M components"),
    "joint_torque_M": ("N m", "on the subtree about M, M components"),
    "stepCount": ("steps", ""),
}


def column_units(name: str) -> tuple[str, str]:
    """(unit, frame or meaning) of a states.csv column, for the manifest and the docs."""
    stem = name[:-2] if name[-2:] in ("_1", "_2", "_3") else name
    for known, unit in _STEM_UNITS.items():
        if stem == known or stem.endswith("_" + known):
            return unit
    for suffix, unit in _UNIT_SUFFIXES:
        if stem.endswith(suffix):
            return unit, ""
    return "-", ""


def add_vector_columns(d: dict[str, np.ndarray], stem: str, arr: Any) -> None:
    """d["<stem>_1"], d["<stem>_2"], d["<stem>_3"] from an (N, 3) array."""
    a = np.asarray(arr)
    for i in range(3):
        d[f"{stem}_{i + 1}"] = a[:, i]


def gimbal_state_columns(d: dict, p: str, m1: Any, m2: Any, rot: Any, ang: Any) -> None:
    """A gimbal's state columns (prefix p) from recorders of its motors, its prescribed rotation
    and its gimbal angles (gimbalkit's or Basilisk's, same field names)."""
    for k, r in ((1, m1), (2, m2)):
        d[f"{p}motor{k}_theta_deg"] = np.degrees(r.theta)
        d[f"{p}motor{k}_thetaDot_deg_s"] = np.degrees(r.thetaDot)
        d[f"{p}motor{k}_thetaDDot_deg_s2"] = np.degrees(r.thetaDDot)
        d[f"{p}motor{k}_stepCount"] = np.asarray(r.stepCount, dtype=float)
    d[f"{p}tip_deg"] = np.degrees(ang.tip)
    d[f"{p}tilt_deg"] = np.degrees(ang.tilt)
    for stem in ("sigma_PM", "omega_PM_P", "omegaPrime_PM_P"):
        add_vector_columns(d, p + stem, getattr(rot, stem))


def _body_columns(d: dict, ch: Any, r: Any) -> None:
    """Body columns from its record r (prefix ch.prefix): a PrescribedBodyState recorder, or a
    host's record with the fields it has (no joint loads: no load columns)."""
    p = ch.prefix
    if ch.drive != "gimbal" and hasattr(r, "sigma_PM"):
        for stem in ("sigma_PM", "omega_PM_P", "omegaPrime_PM_P"):
            add_vector_columns(d, p + stem, getattr(r, stem))
    if not hasattr(r, "mountForce_B"):
        return
    add_vector_columns(d, p + "mountForce_B", r.mountForce_B)
    add_vector_columns(d, p + "mountTorque_B", r.mountTorque_B)
    if p:
        add_vector_columns(d, p + "joint_force_M", r.jointForce_M)
        add_vector_columns(d, p + "joint_torque_M", r.jointTorque_M)
        d[p + "actuator_power_W"] = np.asarray(r.actuatorPower)
    if ch.drive == "gimbal":
        d[p + "motor1_torque_Nm"] = np.asarray(r.actuatorTorque)
        d[p + "motor2_torque_Nm"] = np.asarray(r.actuatorTorque2)
        d[p + "motor_power_W"] = np.asarray(r.jointTorquePower)
        d[p + "joint_power_W"] = np.asarray(r.jointPower)
    elif ch.drive == "single_axis":
        hinge = np.asarray(r.actuatorTorque)  # the gear's output, about the hinge
        d[p + "actuator_torque_Nm"] = hinge
        d[p + "motor_torque_Nm"] = hinge / ch.gear_ratio


def _drive_columns(d: dict, ch: Any, recs: dict) -> None:
    i, p = ch.index, ch.prefix
    if ch.drive == "gimbal":
        gimbal_state_columns(d, p, recs[f"m1_{i}"], recs[f"m2_{i}"], recs[f"rot{i}"],
                             recs[f"ang{i}"])
    elif ch.drive == "single_axis":
        d[p + "theta_deg"] = np.degrees(np.asarray(recs[f"hinge{i}"].theta))
        d[p + "motor_theta_deg"] = np.degrees(np.asarray(recs[f"motor{i}"].theta))


#: Hub columns: (column or vector stem, record field, vector); a record without the field (a host
#: that has not got it) leaves the column out.
_HUB_FIELDS = (("P_N", "P_N", True), ("H_N", "H_N", True), ("H_C_N", "H_C_N", True),
               ("rotKineticEnergy_J", "rotKineticEnergy", False),
               ("orbKineticEnergy_J", "orbKineticEnergy", False),
               ("actuator_work_J", "actuatorWork", False),
               ("energy_balance_residual_J", "energyBalanceResidual", False),
               ("relative_load_work_J", "relativeLoadWork", False),
               ("energy_balance_residual_C_J", "relativeEnergyBalanceResidual", False))


def _hub_columns(d: dict, sc: Any, hub: Any) -> None:
    """The hub's columns from the spacecraft states recorder sc and the hub record (gimbalkit's
    HubDynamicsMsg recorder, or a host's record with the fields it has)."""
    for stem in ("r_BN_N", "v_BN_N", "sigma_BN", "omega_BN_B"):
        add_vector_columns(d, stem, getattr(sc, stem))
    for column, name, vector in _HUB_FIELDS:
        if not hasattr(hub, name):
            continue
        if vector:
            add_vector_columns(d, column, getattr(hub, name))
        else:
            d[column] = np.asarray(getattr(hub, name))


def chain_columns(chain: Any, names: list[str]) -> dict[str, np.ndarray]:
    """The columns `names` of the rows a chain's recorders hold (all sampled at one time)."""
    recs = chain.recorders
    times = recs["sc"].times()
    for key, rec in recs.items():
        if not np.array_equal(rec.times(), times):
            raise RuntimeError(f"recorder {key} sampled at different times than the spacecraft")
    d: dict[str, np.ndarray] = {"time_s": times * 1e-9}
    hub, bodies = chain.host.records(chain)
    _hub_columns(d, recs["sc"], hub)
    for ch in chain.bodies:
        _drive_columns(d, ch, recs)
        _body_columns(d, ch, bodies[ch.index])
    for m in chain.motor_models:
        r = bodies[m.body]
        if hasattr(r, m.torque):  # a host without joint loads has no margins
            rate, accel = motor_kinematics(m, recs[m.rec])
            d.update(margin_columns(m, np.asarray(getattr(r, m.torque)), rate, accel,
                                    chain.cfg.margins))
    return {name: d[name] for name in names}


#: events.csv: one row per body and velocity jump where that body's joint delivered an impulse.
EVENT_COLUMNS = (["time_s", "body", "joint1_impulse_Nms", "joint2_impulse_Nms",
                  "motor1_impulse_Nms", "motor2_impulse_Nms"] + _vec("dOmega_PM_P_rad_s")
                 + _vec("dOmega_BN_B_rad_s") + _vec("dv_BN_B_m_s") + ["work_J"])


def event_rows(chain: Any, events: list) -> list[list]:
    """events.csv rows of velocity jumps (VelocityJumpEvent): per body whose joint's impulse or
    own rate jumped. A single-axis motor's impulse is the hinge's divided by the gear ratio."""
    rows = []
    for e in events:
        for ch in chain.bodies:
            b = e.bodies[ch.index]
            impulse = np.hypot(np.linalg.norm(b.force_M), np.linalg.norm(b.torquePntP_P))
            if impulse == 0.0 and not np.any(b.dOmega_PM_P):
                continue
            ratio = ch.gear_ratio if ch.drive == "single_axis" else 1.0
            rows.append([e.time_ns * 1e-9, ch.name, b.joint1, b.joint2, b.joint1 / ratio,
                         b.joint2 / ratio, *b.dOmega_PM_P, *e.dOmega_BN_B, *e.dv_BN_B, b.work])
    return rows
