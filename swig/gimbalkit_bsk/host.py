"""gimbalkit's chain builder inside Basilisk: the Basilisk host of ``gimbalkit.chain.build_chain``.

    from gimbalkit.chain import build_chain
    from gimbalkit_bsk.host import BasiliskHost
    chain = build_chain(cfg, host=BasiliskHost(exact_effector=True, split_integrator=True))
    gimbalkit.scenario.run_scenario(cfg, "out", host=BasiliskHost(...))   # states.csv, figures

Every body of ``cfg.bodies`` gets the drive modules the CLI's chain gives it, as gimbalkit_bsk's
Basilisk modules (StepController, StepperMotor x2 and GimbalProfiler for a gimbal; StepperMotor and
SingleAxisProfiler for a single-axis drive; nothing for a fixed body), with the same tags, step
counts, horizons, order and commands (gimbalkit.chain). The hub is Basilisk's ``Spacecraft`` and the
bodies are either

- Basilisk's own ``prescribedMotionStateEffector``, one per body, each reading its drive's sampled
  ``prescribedRotationOutMsg``: bodies on the hub only (Basilisk has no body on a body), no
  thruster on a body; or
- one gimbalkit_bsk ``ExactPrescribedMotionStateEffector`` carrying the whole tree
  (``exact_effector=True``), each body reading its drive's analytic profile
  (``prescribedRotationProfileOutMsg``, or ``gimbalMotionProfileOutMsg`` in table kinematics) and
  its thrusters; with ``split_integrator=True`` the spacecraft integrates with
  ``svIntegratorSplitRK4``.

Thrusters on the hub are an ``extForceTorque`` (their constant force and torque about B), gravity
a central body at N's origin (Basilisk evaluates it at the spacecraft's centre of mass, gimbalkit at
each body's: docs/basilisk.md). states.csv has gimbalkit's column names (gimbalkit.columns) for
what the run records: every column but the work and energy-balance ones, and with Basilisk's
effector none of the joint loads. ``basilisk_motors=True`` drives each gimbal with Basilisk's own
``stepperMotor`` modules through the profiler's motor-state input (no step controller; the second
motor's command is written from Python at its start).
"""
from __future__ import annotations

import math
import types
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import gimbalkit
from gimbalkit.chain import (GimbalChain, connect_controller, dynamics_config, module_tag,
                             profile_horizon_s)
from gimbalkit.columns import column_names
from gimbalkit.config import ConfigError, ScenarioConfig
from gimbalkit.tables import resolve_table_path

from Basilisk.architecture import messaging as bsk_messaging
from Basilisk.simulation import extForceTorque, prescribedMotionStateEffector, spacecraft
from Basilisk.utilities import SimulationBaseClass

from . import (exactPrescribedMotionStateEffector, gimbalProfiler, messaging, singleAxisProfiler,
               stepController, stepperMotor, svIntegratorSplitRK4)

__all__ = ["BasiliskHost", "BasiliskDynamics", "PARTS"]

#: The stages of the chain a host may leave out of the tasks (benchmarks): a leading part of these.
PARTS = ("motors", "gimbal", "dynamics", "output")


@dataclass
class BasiliskDynamics:
    """Basilisk's spacecraft and what hangs on it."""

    spacecraft: Any
    effectors: list  #: the state effectors (the tree effector, or one per body)
    #: per body (in body order): (its effector, its index there: always 0 for Basilisk's)
    body_effector: list
    mass_kg: float  #: the spacecraft's mass
    ext: Any = None  #: extForceTorque of the hub's thrusters
    gravity: Any = None  #: the gravBodyFactory of the central body
    integrator: Any = None  #: svIntegratorSplitRK4, when split
    keep: list = field(default_factory=list)


class BasiliskHost:
    """Basilisk's simulation, gimbalkit_bsk's modules and Basilisk's Spacecraft (module
    docstring). ``parts``: a leading part of PARTS to put in the tasks (all by default)."""

    def __init__(self, *, exact_effector: bool = False, split_integrator: bool = False,
                 basilisk_motors: bool = False, parts: tuple = PARTS) -> None:
        if exact_effector and basilisk_motors:
            raise ValueError("exact_effector needs each gimbal's analytic profile, which the "
                             "motor-state input (basilisk_motors=True) does not produce")
        if tuple(parts) != PARTS[:len(parts)]:
            raise ValueError(f"parts = {parts!r}: allowed: a leading part of {PARTS!r}")
        self.exact_effector = exact_effector
        self.split_integrator = split_integrator
        self.basilisk_motors = basilisk_motors
        self.parts = tuple(parts)

    @property
    def description(self) -> str:
        effector = ("gimbalkit_bsk ExactPrescribedMotionStateEffector" if self.exact_effector
                    else "Basilisk prescribedMotionStateEffector")
        integrator = "svIntegratorSplitRK4" if self.split_integrator else "svIntegratorRK4"
        motors = "Basilisk stepperMotor" if self.basilisk_motors else "gimbalkit_bsk modules"
        return f"Basilisk Spacecraft, {effector}, {integrator}, {motors}"

    # ---- scheduler ---------------------------------------------------------------------------

    def simulation(self) -> Any:
        return SimulationBaseClass.SimBaseClass()

    def add(self, sim: Any, task: str, model: Any, priority: int, part: str) -> None:
        if part in self.parts:
            sim.AddModelToTask(task, model, priority)

    # ---- the drives --------------------------------------------------------------------------

    def gimbal(self, cfg: ScenarioConfig, i: int, view: ScenarioConfig, table: Any,
               steps: tuple[int, int], keep: list, commands: list) -> tuple[Any, list, Any]:
        if self.basilisk_motors:
            motors = _basilisk_steppers(cfg, i, view, steps, keep, commands)
            controller = None
        else:
            controller = _controller(cfg, i, view, steps, keep)
            theta0 = [math.radians(a) for a in view.motors.initial_angles_deg]
            motors = [_stepper(module_tag(cfg, i, f"stepperMotor{k + 1}"), theta0[k],
                               view.motors) for k in (0, 1)]
            connect_controller(controller, motors)
        profiler = _profiler(cfg, i, view, motors, self.basilisk_motors)
        return controller, motors, profiler

    def single_axis(self, cfg: ScenarioConfig, i: int) -> tuple[Any, Any, Any, Any]:
        b = cfg.bodies[i]
        s = b.single_axis
        motor = _stepper(f"{b.name}Motor", 0.0, s)
        drive = singleAxisProfiler.SingleAxisProfiler()
        drive.ModelTag = f"{b.name}Drive"
        drive.setHingeAxis_M(np.array(s.axis_M))
        drive.setGearRatio(s.gear_ratio)
        drive.setProfileHorizon(profile_horizon_s(cfg.simulation))
        drive.motorProfileInMsg.subscribeTo(motor.stepperMotorProfileOutMsg)
        command = bsk_messaging.MotorStepCommandMsg()
        motor.motorStepCommandInMsg.subscribeTo(command)
        return motor, drive, command, bsk_messaging.MotorStepCommandMsgPayload(
            stepsCommanded=s.steps)

    # ---- the dynamics ------------------------------------------------------------------------

    def dynamics(self, cfg: ScenarioConfig, bodies: list) -> BasiliskDynamics:
        _check_supported(cfg, self.exact_effector)
        sc = _spacecraft(cfg)
        sigma0 = [_initial_sigma_PM(ch) for ch in bodies]
        if self.exact_effector:
            effectors, where = _tree_effector(cfg, bodies, sigma0)
        else:
            effectors, where = _basilisk_effectors(cfg, bodies, sigma0)
        for eff in effectors:
            sc.addStateEffector(eff)
        dyn = BasiliskDynamics(sc, effectors, where, _mass(cfg))
        dyn.ext = _hub_thrusters(cfg, sc)
        dyn.gravity = _gravity(cfg, sc)
        if self.split_integrator:
            dyn.integrator = svIntegratorSplitRK4.svIntegratorSplitRK4(sc)
            sc.setIntegrator(dyn.integrator)
        # Basilisk starts from the centre of mass: where gimbalkit's B-based initial state puts it.
        sc.hub.r_CN_NInit, sc.hub.v_CN_NInit = _initial_cm_state(cfg, sigma0)
        return dyn

    def schedule_dynamics(self, sim: Any, dyn: BasiliskDynamics) -> None:
        # The effectors after the spacecraft: the sample read at t drives the step [t, t + dt]
        # (the exact effector reads its profiles at the spacecraft's step boundaries: either order).
        self.add(sim, "dynamicsTask", dyn.spacecraft, 20, "dynamics")
        for eff in dyn.effectors:
            self.add(sim, "dynamicsTask", eff, 10, "dynamics")

    def dynamics_recorders(self, bodies: list, dyn: BasiliskDynamics) -> dict:
        sc = dyn.spacecraft
        recs = {"sc": sc.scStateOutMsg.recorder(),
                "momentum": sc.logger(["totOrbAngMomPntN_N", "totRotAngMomPntC_N",
                                       "totRotEnergy"])}
        for ch in bodies:
            eff, k = dyn.body_effector[ch.index]
            ports = eff.body(k) if self.exact_effector else eff
            if ch.drive != "gimbal":
                recs[f"bodyrot{ch.index}"] = ports.prescribedRotationOutMsg.recorder()
            if self.exact_effector:
                recs[f"mount{ch.index}"] = ports.mountReactionOutMsg.recorder()
        return recs

    # ---- what the run reads ------------------------------------------------------------------

    def records(self, chain: Any) -> tuple[Any, dict]:
        recs = chain.recorders
        hub = _hub_record(recs["sc"], recs["momentum"], chain.dyn.mass_kg)
        return hub, {ch.index: _body_record(recs.get(f"mount{ch.index}"),
                                            recs.get(f"bodyrot{ch.index}"))
                     for ch in chain.bodies}

    def column_names(self, cfg: ScenarioConfig) -> list[str]:
        return column_names(cfg, without=("work",) if self.exact_effector else ("work", "loads"))

    def take_velocity_jumps(self, chain: Any) -> list:
        return []  # svIntegratorSplitRK4 applies them (getVelocityJumpCount) but logs none

    def limit_violations(self, gimbal: GimbalChain) -> tuple[int, str]:
        return gimbal.profiler.getLimitViolationCount(), gimbal.profiler.getLastLimitViolation()


# ---- the drives' modules ------------------------------------------------------------------------

def _stepper(tag: str, theta0: float, c: Any) -> Any:
    """gimbalkit_bsk's stepper motor from a [motors] or single-axis section (step_angle_deg and
    step_time_s or max_accel_deg_s2)."""
    motor = stepperMotor.StepperMotor()
    motor.ModelTag = tag
    motor.setThetaInit(theta0)
    motor.setStepAngle(math.radians(c.step_angle_deg))
    if c.step_time_s is not None:  # the one the user gave
        motor.setStepTime(c.step_time_s)
    else:
        motor.setThetaDDotMax(math.radians(c.max_accel_deg_s2))
    return motor


def _table_args(view: ScenarioConfig) -> tuple:
    """setTableFile's arguments of a gimbal's [gimbal] section."""
    gim = view.gimbal
    i, j = gim.euler_sequence
    return (resolve_table_path(view), i, j, False, gim.interpolation,
            math.radians(gim.table_sigma_deg or 0.0))


def _controller(cfg: ScenarioConfig, i: int, view: ScenarioConfig, steps: tuple[int, int],
                keep: list) -> Any:
    mot, cmd = view.motors, view.command
    controller = stepController.StepController()
    controller.ModelTag = module_tag(cfg, i, "stepController")
    controller.setMotorOrder("simultaneous" if mot.simultaneous else list(mot.order))
    if cmd.tip_tilt_deg is None:
        controller.setMotorSteps(*steps)
        return controller
    # The controller solves the inverse lookup itself, as gimbalkit's.
    controller.setTableFile(*_table_args(view))
    controller.setStepAngle(math.radians(mot.step_angle_deg))
    ref = messaging.GimbalTipTiltRefMsgPayload()
    ref.tipRef, ref.tiltRef = (math.radians(a) for a in cmd.tip_tilt_deg)
    ref_msg = messaging.GimbalTipTiltRefMsg().write(ref)
    controller.tipTiltRefInMsg.subscribeTo(ref_msg)
    keep.append(ref_msg)
    return controller


def _profiler(cfg: ScenarioConfig, i: int, view: ScenarioConfig, motors: list,
              state_input: bool) -> Any:
    gim = view.gimbal
    profiler = gimbalProfiler.GimbalProfiler()
    profiler.ModelTag = module_tag(cfg, i, "gimbalProfiler")
    profiler.setTableFile(*_table_args(view))
    profiler.setProfileHorizon(profile_horizon_s(view.simulation))
    if gim.tip_limits_deg is not None:
        profiler.setTipLimits(*(math.radians(a) for a in gim.tip_limits_deg))
    if gim.tilt_limits_deg is not None:
        profiler.setTiltLimits(*(math.radians(a) for a in gim.tilt_limits_deg))
    profiler.setLimitAction(gim.limit_action)
    profiler.setKinematics(gim.kinematics)
    profiler.motor1InMsg.subscribeTo(motors[0].stepperMotorOutMsg)
    profiler.motor2InMsg.subscribeTo(motors[1].stepperMotorOutMsg)
    if state_input:
        profiler.setMotorInput("state")  # Basilisk's stepper writes no step profile
    else:
        profiler.motor1ProfileInMsg.subscribeTo(motors[0].stepperMotorProfileOutMsg)
        profiler.motor2ProfileInMsg.subscribeTo(motors[1].stepperMotorProfileOutMsg)
    return profiler


def _basilisk_steppers(cfg: ScenarioConfig, i: int, view: ScenarioConfig,
                       steps: tuple[int, int], keep: list, commands: list) -> list:
    """Basilisk's own stepperMotor x2 for a sequential gimbal: the first motor's command written
    before the start, the second's from Python at the first one's end (after that tick, as
    Basilisk's stepper anchors it; docs/basilisk.md)."""
    from Basilisk.simulation import stepperMotor as bsk_stepper_motor

    mot = view.motors
    if mot.simultaneous:
        raise ConfigError(f"{view.where('motors', 'order')}: basilisk_motors runs the motors one "
                          'after the other; [motors] order = "simultaneous" needs gimbalkit_bsk\'s '
                          "step controller")
    first, second = mot.order[0] - 1, mot.order[1] - 1
    prof_ns = view.simulation.profiler_step_ns
    first_end = abs(steps[first]) * mot.step_nanos
    second_start = -(-first_end // prof_ns) * prof_ns if steps[second] else first_end
    msgs = [bsk_messaging.MotorStepCommandMsg() for _ in (0, 1)]
    msgs[first].write(bsk_messaging.MotorStepCommandMsgPayload(stepsCommanded=steps[first]))
    payload = bsk_messaging.MotorStepCommandMsgPayload(stepsCommanded=steps[second])
    if steps[second] and second_start > 0:
        msgs[second].write(bsk_messaging.MotorStepCommandMsgPayload(stepsCommanded=0))
        # gimbalkit.scenario writes a command (ns, write) just before the tick at ns: here the
        # tick at second_start has run, and the write carries its time.
        commands.append((second_start + 1,
                         lambda m=msgs[second], t=second_start: m.write(payload, t)))
    else:
        msgs[second].write(payload)
    keep.extend(msgs)
    theta0 = [math.radians(a) for a in mot.initial_angles_deg]
    motors = []
    for k in (0, 1):
        motor = bsk_stepper_motor.StepperMotor()
        motor.ModelTag = module_tag(cfg, i, f"stepperMotor{k + 1}")
        motor.setThetaInit(theta0[k])
        motor.setStepAngle(math.radians(mot.step_angle_deg))
        motor.setStepTime(mot.step_time_used_s)
        motor.motorStepCommandInMsg.subscribeTo(msgs[k])
        motors.append(motor)
    return motors


# ---- the spacecraft -----------------------------------------------------------------------------

def _check_supported(cfg: ScenarioConfig, exact: bool) -> None:
    """Basilisk's own effector: bodies on the hub and no thruster on a body."""
    if exact:
        return
    for i, b in enumerate(cfg.bodies):
        if b.parent_index >= 0:
            raise ConfigError(
                f"{cfg.where(cfg.body_address(i), 'parent')}: body {b.name!r} hangs on body "
                f"{b.parent!r}: Basilisk's prescribedMotionStateEffector carries bodies on the hub "
                "only (parent = \"hub\"); run it with the exact effector (--exact-effector: "
                "gimbalkit_bsk's ExactPrescribedMotionStateEffector carries the whole tree)")
    for j, t in enumerate(cfg.thrusters):
        if t.body != "hub" and t.thrust_N != 0.0:
            raise ConfigError(
                f"{cfg.where(cfg.thruster_address(j), 'thrust_N')}: a thruster on body "
                f"{t.body!r} (thrust_N = {t.thrust_N:g}): Basilisk's prescribedMotionStateEffector "
                "carries no thruster; allowed: thrust_N = 0, a thruster on the hub, or the exact "
                "effector (--exact-effector)")


def _mass(cfg: ScenarioConfig) -> float:
    return cfg.hub.mass_kg + sum(b.mass_kg for b in cfg.bodies)


def _spacecraft(cfg: ScenarioConfig) -> Any:
    hub = cfg.hub
    sc = spacecraft.Spacecraft()
    sc.ModelTag = "spacecraft"
    sc.hub.mHub = hub.mass_kg
    sc.hub.IHubPntBc_B = np.array(hub.inertia_kg_m2)
    sc.hub.r_BcB_B = np.array(hub.r_BcB_B_m)
    sc.hub.sigma_BNInit = np.array(hub.sigma_BN)
    sc.hub.omega_BN_BInit = np.array(hub.omega_BN_B_rad_s)
    return sc


def _initial_sigma_PM(ch: Any) -> np.ndarray:
    """A body's attitude relative to its mount at t = 0: a gimbal's table at its motors'
    initial angles; a single-axis drive and a fixed body start at P = M."""
    if ch.drive != "gimbal":
        return np.zeros(3)
    theta0 = [math.radians(a) for a in ch.view.motors.initial_angles_deg]
    return np.asarray(ch.table.mrp(theta0[0], theta0[1]))


def _connect_exact(eff: Any, k: int, ch: Any) -> None:
    """Body k of the tree effector to its drive's analytic profile (and translation)."""
    if ch.drive == "fixed":
        return
    ports = eff.body(k)
    drive = ch.profiler if ch.drive == "gimbal" else ch.drive_module
    if ch.drive == "gimbal" and ch.view.gimbal.kinematics == "table":
        # Both motors and the table kinematics, through the profiler's own (shared) table.
        eff.setBodyGimbalTable(k, drive.getTable())
        ports.gimbalMotionProfileInMsg.subscribeTo(drive.gimbalMotionProfileOutMsg)
    else:
        ports.prescribedRotationProfileInMsg.subscribeTo(drive.prescribedRotationProfileOutMsg)
    ports.prescribedTranslationInMsg.subscribeTo(drive.prescribedTranslationOutMsg)


def _tree_effector(cfg: ScenarioConfig, bodies: list, sigma0: list) -> tuple[list, list]:
    eff = exactPrescribedMotionStateEffector.ExactPrescribedMotionStateEffector()
    eff.ModelTag = "gimbalPlatform" if cfg.shorthand and len(bodies) == 1 else "bodies"
    for ch, s0 in zip(bodies, sigma0):
        b = cfg.bodies[ch.index]
        k = eff.addBody(b.mass_kg, np.array(b.inertia_kg_m2), np.array(b.r_PcP_P_m),
                        np.array(b.mount_position_m), np.array(b.mount_sigma), b.parent_index)
        eff.setBodySigma_PM(k, s0)
        _connect_exact(eff, k, ch)
    names = {b.name: i for i, b in enumerate(cfg.bodies)}
    for t in cfg.thrusters:
        if t.body != "hub" and t.thrust_N != 0.0:
            eff.addThruster(names[t.body], np.array(t.location_P_m), np.array(t.direction_P),
                            t.thrust_N)
    return [eff], [(eff, ch.index) for ch in bodies]


def _basilisk_effectors(cfg: ScenarioConfig, bodies: list, sigma0: list) -> tuple[list, list]:
    out = []
    for ch, s0 in zip(bodies, sigma0):
        b = cfg.bodies[ch.index]
        eff = prescribedMotionStateEffector.PrescribedMotionStateEffector()
        eff.ModelTag = "gimbalPlatform" if cfg.shorthand and ch.index == 0 else b.name
        eff.setMass(b.mass_kg)
        eff.setIPntPc_P(np.array(b.inertia_kg_m2))
        eff.setR_PcP_P(np.array(b.r_PcP_P_m))
        eff.setR_MB_B(np.array(b.mount_position_m))
        eff.setSigma_MB(np.array(b.mount_sigma))
        eff.setSigma_PM(s0)  # the body's initial attitude, before the first message
        if ch.drive != "fixed":
            drive = ch.profiler if ch.drive == "gimbal" else ch.drive_module
            eff.prescribedRotationInMsg.subscribeTo(drive.prescribedRotationOutMsg)
            eff.prescribedTranslationInMsg.subscribeTo(drive.prescribedTranslationOutMsg)
        out.append(eff)
    return out, [(eff, 0) for eff in out]


def _hub_thrusters(cfg: ScenarioConfig, sc: Any) -> Any:
    """The thrusters fixed in the hub as one extForceTorque (their constant force in B and
    torque about B); None without one."""
    hub = [t for t in cfg.thrusters if t.body == "hub" and t.thrust_N != 0.0]
    if not hub:
        return None
    force, torque = np.zeros(3), np.zeros(3)
    for t in hub:
        d = np.asarray(t.direction_P, dtype=float)
        f = t.thrust_N * d / np.linalg.norm(d)
        force += f
        torque += np.cross(np.asarray(t.location_P_m, dtype=float), f)
    ext = extForceTorque.ExtForceTorque()
    ext.ModelTag = "hubThrusters"
    ext.extForce_B = force
    ext.extTorquePntB_B = torque
    sc.addDynamicEffector(ext)
    return ext


def _gravity(cfg: ScenarioConfig, sc: Any) -> Any:
    """A central body of [gravity] mu_m3_s2 at N's origin; None in free space."""
    mu = cfg.gravity.mu_m3_s2
    if mu == 0.0:
        return None
    from Basilisk.utilities import simIncludeGravBody

    factory = simIncludeGravBody.gravBodyFactory()
    body = factory.createCustomGravObject("central", mu)
    body.isCentralBody = True
    factory.addBodiesTo(sc)
    return factory


def _initial_cm_state(cfg: ScenarioConfig, sigma0: list) -> tuple[np.ndarray, np.ndarray]:
    """Position and velocity of the system centre of mass for gimbalkit's initial r_BN, v_BN,
    every body at rest at its initial attitude (gimbalkit's own outputs)."""
    hub = cfg.hub
    model = gimbalkit.HubDynamics(dynamics_config(cfg))
    x = gimbalkit.HubState(np.array(hub.r_BN_N_m), np.array(hub.v_BN_N_m_s),
                           np.array(hub.sigma_BN), np.array(hub.omega_BN_B_rad_s))
    p = [gimbalkit.PrescribedState(np.asarray(s), np.zeros(3), np.zeros(3)) for s in sigma0]
    out = model.outputs(x, p, gimbalkit.HubInputs())
    return np.asarray(out.r_CN_N), np.asarray(out.v_CN_N)


# ---- records: the recorders under gimbalkit's field names ---------------------------------------

def _hub_record(sc: Any, momentum: Any, mass: float) -> Any:
    """The hub's momenta and energies under HubDynamicsMsg's names: P_N = m v_CN_N, H_N about
    N's origin (the orbital part m r_CN x v_CN plus the part about C), H_C_N, the kinetic energy
    of the motion relative to C (Basilisk's totRotEnergy) and of C's motion."""
    v_CN = np.asarray(sc.v_CN_N)
    H_C = np.asarray(momentum.totRotAngMomPntC_N)
    return types.SimpleNamespace(
        P_N=mass * v_CN, H_N=np.asarray(momentum.totOrbAngMomPntN_N) + H_C, H_C_N=H_C,
        rotKineticEnergy=np.asarray(momentum.totRotEnergy),
        orbKineticEnergy=0.5 * mass * np.einsum("ij,ij->i", v_CN, v_CN))


def _body_record(mount: Any, rot: Any) -> Any:
    """A body's motion (its effector's prescribedRotationOutMsg) and, from the exact effector,
    its joint loads (mountReactionOutMsg) under PrescribedBodyStateMsg's names."""
    fields: dict[str, Any] = {}
    if rot is not None:
        for stem in ("sigma_PM", "omega_PM_P", "omegaPrime_PM_P"):
            fields[stem] = np.asarray(getattr(rot, stem))
    if mount is not None:
        for ours, theirs in (("mountForce_B", "mountForce_B"), ("mountTorque_B", "mountTorque_B"),
                             ("jointForce_M", "jointForce_M"), ("jointTorque_M", "jointTorque_M"),
                             ("actuatorPower", "actuatorPower"), ("actuatorTorque", "motor1Torque"),
                             ("actuatorTorque2", "motor2Torque"),
                             ("jointTorquePower", "motorPower"), ("jointPower", "jointPower")):
            fields[ours] = np.asarray(getattr(mount, theirs))
    return types.SimpleNamespace(**fields)
