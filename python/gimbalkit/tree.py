"""The tree of bodies in a run (issue 13): which body the paper's chain drives, the dynamics'
bodies and thrusters, the single-axis drives, and the per-body columns of states.csv.

A run simulates ``cfg.bodies`` in declaration order (body i of the config is body i of
SpacecraftHubDynamics; body 0 hangs on the hub) with exactly one gimbal body, the one the
contract columns of states.csv describe (motor angles, tip/tilt, sigma_PM, ...). Single-axis
bodies get a StepperMotor and a SingleAxisProfiler each, fixed bodies no source (P = M).
"""
from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from . import _core as gk
from .config import ConfigError, ScenarioConfig

__all__ = ["is_tree", "gimbal_index", "check_tree", "chain_view", "configure_tree",
           "SingleAxisChain", "build_single_axis", "body_ports", "tree_columns", "column_names",
           "explain_body_error", "gimbal_torque_columns"]


def is_tree(cfg: ScenarioConfig) -> bool:
    """Whether the config is more than the shorthand's single gimbal body and [thruster] table."""
    return not (cfg.shorthand and len(cfg.bodies) == 1 and cfg.thruster is not None)


def gimbal_index(cfg: ScenarioConfig) -> int | None:
    """Index of the (first) gimbal body, None without one."""
    return next((i for i, b in enumerate(cfg.bodies) if b.drive == "gimbal"), None)


def check_tree(cfg: ScenarioConfig) -> None:
    """What a run needs beyond a valid tree: exactly one gimbal body (the contract columns
    describe it), table kinematics only on body 0 (the further bodies' ports take segment
    profiles), and single-axis starts on the profiler's ticks."""
    gims = [i for i, b in enumerate(cfg.bodies) if b.drive == "gimbal"]
    if not gims:
        raise ConfigError(f"{cfg.where(cfg.body_address(0))}: the tree has no gimbal body: a "
                          "run needs exactly one body with drive = \"gimbal\" (states.csv's "
                          "motor, tip/tilt and sigma_PM columns describe it)")
    if len(gims) > 1:
        k = gims[1]
        raise ConfigError(f"{cfg.where(cfg.body_address(k), 'drive')}: body "
                          f"{cfg.bodies[k].name!r} is a second gimbal body (the first is "
                          f"{cfg.bodies[gims[0]].name!r}): a run takes exactly one, whose motors "
                          "and tip/tilt are states.csv's contract columns")
    g = gims[0]
    if g != 0 and cfg.bodies[g].gimbal.kinematics == "table":
        raise ConfigError(f"{cfg.where(cfg.body_address(g) + '.gimbal', 'kinematics')}: "
                          f"[body.gimbal] kinematics = \"table\" on body {cfg.bodies[g].name!r}: "
                          "table kinematics needs the gimbal body to be the first body (body 0, "
                          "on the hub); use \"step_geodesic\" or declare it first")
    prof_ns = cfg.simulation.profiler_step_ns
    for i, b in enumerate(cfg.bodies):
        if b.drive == "single_axis" and b.single_axis.start_time_ns % prof_ns:
            raise ConfigError(
                f"{cfg.where(cfg.body_address(i), 'start_time_s')}: body {b.name!r} "
                f"start_time_s = {b.single_axis.start_time_s!r}: expected a multiple of "
                f"[simulation] profiler_step_s = {gk.nano2sec(prof_ns):g} s (the motor "
                "takes its command at a profiler tick)")


def chain_view(cfg: ScenarioConfig, g: int) -> ScenarioConfig:
    """The config seen by the gimbal chain: the gimbal body's [body.motors], [body.command] and
    [body.gimbal] as the top-level sections, with where() naming that body's lines."""
    if cfg.shorthand and g == 0:
        return cfg
    b = cfg.bodies[g]
    a = cfg.body_address(g)
    return dataclasses.replace(
        cfg, motors=b.motors, command=b.command, gimbal=b.gimbal,
        aliases=(("motors", f"{a}.motors"), ("command", f"{a}.command"),
                 ("gimbal", f"{a}.gimbal")))


def _body_config(b) -> Any:
    p = gk.PrescribedBodyConfig()
    p.mass = b.mass_kg
    p.IPntPc_P = np.array(b.inertia_kg_m2)
    p.r_PcP_P = np.array(b.r_PcP_P_m)
    p.r_MB_B = np.array(b.mount_position_m)
    p.sigma_MB = np.array(b.mount_sigma)
    p.parent = gk.kHub if b.parent_index < 0 else b.parent_index
    return p


def configure_tree(dyn, cfg: ScenarioConfig) -> None:
    """The hub, every body and every thruster of the tree into dyn (a SpacecraftHubDynamics
    before Reset): body 0 in config.dynamics.prescribed, the others by addPrescribedBody, the
    thrusters in config.dynamics.thrusters with their forces in config.thrusterForces."""
    hub = cfg.hub
    c = dyn.config
    d = c.dynamics
    d.hub.mHub = hub.mass_kg
    d.hub.IHubPntBc_B = np.array(hub.inertia_kg_m2)
    d.hub.r_BcB_B = np.array(hub.r_BcB_B_m)
    d.prescribed = _body_config(cfg.bodies[0])
    d.mu = cfg.gravity.mu_m3_s2
    names = {b.name: i for i, b in enumerate(cfg.bodies)}
    thrusters = []
    for t in cfg.thrusters:
        tc = gk.ThrusterConfig()
        tc.body = gk.kHub if t.body == "hub" else names[t.body]
        tc.thrLoc_P = np.array(t.location_P_m)
        tc.thrDir_P = np.array(t.direction_P)
        thrusters.append(tc)
    d.thrusters = thrusters
    c.dynamics = d
    c.thrust = 0.0
    c.thrusterForces = [t.thrust_N for t in cfg.thrusters]
    c.couplingMode = (gk.CouplingMode.kExact if cfg.simulation.coupling == "exact"
                      else gk.CouplingMode.kSampled)
    c.r_BN_NInit = np.array(hub.r_BN_N_m)
    c.v_BN_NInit = np.array(hub.v_BN_N_m_s)
    c.sigma_BNInit = np.array(hub.sigma_BN)
    c.omega_BN_BInit = np.array(hub.omega_BN_B_rad_s)
    dyn.config = c
    for b in cfg.bodies[1:]:
        dyn.addPrescribedBody(_body_config(b))


def body_ports(dyn, i: int):
    """The input ports and output message of body i: the module's own for body 0."""
    return dyn if i == 0 else dyn.body(i)


@dataclasses.dataclass
class SingleAxisChain:
    """A single-axis body's stepper motor and drive, its step command and when it is written."""

    motor: Any
    drive: Any
    command: Any  # the MotorStepCommandMsg the motor reads
    start_ns: int
    steps: int
    end_ns: int  # [ns] end of its motion

    def write_command(self) -> None:
        self.command.write(gk.MotorStepCommandMsgPayload(stepsCommanded=self.steps),
                           self.start_ns)


def build_single_axis(b, prof_ns: int, dyn_ns: int) -> SingleAxisChain:
    """Stepper motor -> SingleAxisProfiler of a single-axis body (its modules not yet in a task)."""
    s = b.single_axis
    motor = gk.StepperMotor()
    motor.ModelTag = f"{b.name}Motor"
    motor.config.stepAngle = math.radians(s.step_angle_deg)
    if s.step_time_s is not None:
        motor.config.stepTime = s.step_time_s
    else:
        motor.config.thetaDDotMax = math.radians(s.max_accel_deg_s2)
    drive = gk.SingleAxisProfiler()
    drive.ModelTag = f"{b.name}Drive"
    drive.config.hingeAxis_M = np.array(s.axis_M)
    drive.config.gearRatio = s.gear_ratio
    drive.config.profileHorizon = gk.nano2sec(prof_ns + dyn_ns)
    drive.motorProfileInMsg.subscribeTo(motor.stepperMotorProfileOutMsg)
    command = gk.MotorStepCommandMsg()
    motor.motorStepCommandInMsg.subscribeTo(command)
    end = s.start_time_ns + abs(s.steps) * s.step_nanos
    return SingleAxisChain(motor, drive, command, s.start_time_ns, s.steps, end)


def column_names(cfg: ScenarioConfig) -> list[str]:
    """The per-body columns of a tree run, after the contract and extra columns."""
    out: list[str] = []
    for b in cfg.bodies:
        n = b.name
        for stem in ("sigma_PM", "omega_PM_P", "omegaPrime_PM_P"):
            out += [f"{n}_{stem}_{i}" for i in (1, 2, 3)]
        if b.drive == "single_axis":
            out.append(f"{n}_theta_deg")
        for stem in ("joint_force_M", "joint_torque_M"):
            out += [f"{n}_{stem}_{i}" for i in (1, 2, 3)]
        out += [f"{n}_actuator_torque_Nm", f"{n}_actuator_power_W"]
    return out


def tree_columns(cfg: ScenarioConfig, recs: dict, times: np.ndarray) -> dict[str, np.ndarray]:
    """The per-body columns from the recorders "body<i>" (PrescribedBodyState) and "hinge<i>"
    (a single-axis body's HingedRigidBody), all sampled at `times` [ns]."""
    d: dict[str, np.ndarray] = {}
    for i, b in enumerate(cfg.bodies):
        r = recs[f"body{i}"]
        if not np.array_equal(r.times(), times):
            raise RuntimeError(f"recorder of body {b.name!r} sampled at different times")
        n = b.name
        for stem, field in (("sigma_PM", "sigma_PM"), ("omega_PM_P", "omega_PM_P"),
                            ("omegaPrime_PM_P", "omegaPrime_PM_P"),
                            ("joint_force_M", "jointForce_M"),
                            ("joint_torque_M", "jointTorque_M")):
            a = np.asarray(getattr(r, field))
            for k in range(3):
                d[f"{n}_{stem}_{k + 1}"] = a[:, k]
        if b.drive == "single_axis":
            h = recs[f"hinge{i}"]
            d[f"{n}_theta_deg"] = np.degrees(np.asarray(h.theta))
        d[f"{n}_actuator_torque_Nm"] = np.asarray(r.actuatorTorque)
        d[f"{n}_actuator_power_W"] = np.asarray(r.actuatorPower)
    return d


def gimbal_torque_columns(recs: dict, g: int) -> dict[str, np.ndarray]:
    """motor{1,2}_torque_Nm, motor_power_W and joint_power_W of a gimbal body that is not body 0
    (body 0's come from hubDynamicsOutMsg): its actuator torques along the motors' Jacobian
    columns, their power with the motors' rates, and its joint power."""
    r = recs[f"body{g}"]
    t1, t2 = np.asarray(r.actuatorTorque), np.asarray(r.actuatorTorque2)
    w1, w2 = np.asarray(recs["m1"].thetaDot), np.asarray(recs["m2"].thetaDot)
    return {"motor1_torque_Nm": t1, "motor2_torque_Nm": t2, "motor_power_W": t1 * w1 + t2 * w2,
            "joint_power_W": np.asarray(r.actuatorPower)}


def explain_body_error(cfg: ScenarioConfig, exc: BaseException, t_s: float):
    """A runtime error of a single-axis body's motor or drive (ModelTag "<name>Motor",
    "<name>Drive") as a ScenarioRunError naming that [[body]] entry's line; None otherwise."""
    from .checks import ScenarioRunError

    msg = str(exc)
    for i, b in enumerate(cfg.bodies):
        if b.drive == "single_axis" and (f"'{b.name}Motor'" in msg or f"'{b.name}Drive'" in msg):
            return ScenarioRunError(f"{cfg.where(cfg.body_address(i))}: body {b.name!r} "
                                    f"(drive = \"single_axis\") failed at t = {t_s:g} s: check "
                                    f"its keys (detail: {msg})")
    return None
