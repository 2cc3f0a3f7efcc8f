"""One chain builder for any spacecraft (issue 23): every body of ``cfg.bodies`` alike, its drive's
modules built from its own sections, on one scheduler with one hub dynamics.

    gimbal body:       StepController -> StepperMotor 1, 2 -> GimbalProfiler   (profiler task)
    single-axis body:  StepperMotor -> SingleAxisProfiler                      (profiler task)
    fixed body:        nothing (held at its mount)
    hub dynamics (RK4, every body, every thruster)                             (dynamics task)
    recorders                                                                  (output task)

At every time the profiler task runs before the dynamics task, and within it each gimbal's
controller, then its motors and profiler, then the drives, so commands written at t start at t
and the dynamics at time t uses the prescribed states of time t. ``build_chain(cfg)`` is what
``gimbalkit run``, ``gimbalkit mc``, the scenario scripts and the benchmarks use.

Where the chain runs is its :class:`Host`: the scheduler, the modules of the drives (constructed
and configured the host's way), the dynamics and what the run records. :class:`GimbalkitHost`
(the default) is gimbalkit's scheduler, modules and ``SpacecraftHubDynamics``;
``gimbalkit_bsk.host.BasiliskHost`` is Basilisk's simulation with gimbalkit_bsk's modules and
Basilisk's spacecraft. Everything else (the config views, step counts, end times, tags, wiring,
order, stop time, single-axis commands, column names) is this module's, for every host.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any, Callable, Protocol

import numpy as np

from . import _core as gk
from .config import STOP_MARGIN_S, ConfigError, ScenarioConfig, kMaxOutputRows, kMaxStopTime_s
from .tables import load_gimbal_table

__all__ = ["Chain", "GimbalChain", "SingleAxisChain", "FixedBody", "Host", "GimbalkitHost",
           "build_chain", "chain_view", "body_prefix", "gimbal_step_counts", "module_tag"]


def body_prefix(cfg: ScenarioConfig, i: int) -> str:
    """Column prefix of body i: none for the shorthand's "platform" (today's column names), else
    "<name>_"."""
    return "" if cfg.shorthand and i == 0 else f"{cfg.bodies[i].name}_"


def chain_view(cfg: ScenarioConfig, i: int) -> ScenarioConfig:
    """The config seen by body i's gimbal chain: its [body.motors], [body.command] and
    [body.gimbal] as the top-level sections, with where() naming that body's lines."""
    if cfg.shorthand and i == 0:
        return cfg
    b = cfg.bodies[i]
    a = cfg.body_address(i)
    return dataclasses.replace(
        cfg, motors=b.motors, command=b.command, gimbal=b.gimbal,
        aliases=(("motors", f"{a}.motors"), ("command", f"{a}.command"),
                 ("gimbal", f"{a}.gimbal")))


# ---- the bodies' chains ------------------------------------------------------------------------

@dataclass
class GimbalChain:
    """A gimbal body's controller, two motors and profiler."""

    index: int
    name: str
    prefix: str
    view: ScenarioConfig  #: the config as the chain reads it (chain_view)
    table: Any
    controller: Any
    motors: list
    profiler: Any
    steps: tuple[int, int]
    residual_deg: float | None
    end_ns: int  #: [ns] end of its commanded motion
    keep: list = field(default_factory=list)  #: messages written from Python
    #: (ns, write) commands the host writes from Python just before the tick at ns
    commands: list = field(default_factory=list)

    drive = "gimbal"


@dataclass
class SingleAxisChain:
    """A single-axis body's stepper motor and drive, and its step command (written once, before
    the run, time-tagged with its start: the motor takes it at that instant exactly, between
    profiler ticks or on one)."""

    index: int
    name: str
    prefix: str
    motor: Any
    drive_module: Any
    command: Any  #: the MotorStepCommandMsg the motor reads
    start_ns: int
    steps: int
    end_ns: int  #: [ns] end of its motion
    gear_ratio: float
    payload: Any = None  #: the MotorStepCommandMsgPayload written at start_ns

    drive = "single_axis"

    def write_command(self) -> None:
        """The command, written with timeWritten = its start: a motor update before then holds
        it as waiting (its description shows the pending steps, so the profiler's profile and
        the dynamics see the first step's start as a breakpoint); at t = 0 it starts at once."""
        self.command.write(self.payload, self.start_ns)


@dataclass
class FixedBody:
    """A body fixed to its parent (P = M): no modules."""

    index: int
    name: str
    prefix: str
    end_ns: int = 0

    drive = "fixed"


def gimbal_step_counts(view: ScenarioConfig, table: Any) -> tuple[tuple[int, int], float | None]:
    """The two motors' step counts of a gimbal chain (its [command] steps, or the inverse lookup
    of its tip/tilt reference) and the pointing residual [deg] the whole steps leave."""
    cmd, mot = view.command, view.motors
    if cmd.tip_tilt_deg is None:
        return (int(cmd.steps[0]), int(cmd.steps[1])), None
    deg = math.radians
    theta0 = [deg(a) for a in mot.initial_angles_deg]
    try:
        sol = gk.stepCountsForTipTilt(table, deg(cmd.tip_tilt_deg[0]), deg(cmd.tip_tilt_deg[1]),
                                      theta0[0], theta0[1], deg(mot.step_angle_deg))
    except ValueError as exc:
        raise ConfigError(f"{view.where('command', 'tip_tilt_deg')}: [command] tip_tilt_deg "
                          f"= {list(cmd.tip_tilt_deg)!r} cannot be reached from [motors] "
                          f"initial_angles_deg = {list(mot.initial_angles_deg)!r} with "
                          f"[gimbal] table = {view.gimbal.table!r}: {exc}") from None
    return (sol.steps1, sol.steps2), math.degrees(sol.pointingResidual)


def _gimbal_end_ns(view: ScenarioConfig, steps: tuple[int, int]) -> int:
    """[ns] end of a gimbal's commanded motion: both at once, or one after the other (the
    second starting at the first profiler tick at or after the first one's end)."""
    step_ns, prof_ns = view.motors.step_nanos, view.simulation.profiler_step_ns
    if view.motors.simultaneous:
        return max(abs(steps[0]), abs(steps[1])) * step_ns
    first, second = (abs(steps[k - 1]) for k in view.motors.order)
    first_end = first * step_ns
    second_start = -(-first_end // prof_ns) * prof_ns if second else first_end
    return second_start + second * step_ns if first + second else 0


def _limits(gim: Any) -> Any:
    limits = gk.TipTiltLimits()
    if gim.tip_limits_deg is not None:  # None: no limit
        limits.tipMin, limits.tipMax = (math.radians(a) for a in gim.tip_limits_deg)
    if gim.tilt_limits_deg is not None:
        limits.tiltMin, limits.tiltMax = (math.radians(a) for a in gim.tilt_limits_deg)
    return limits


def _stepper(tag: str, theta0: float, step_angle_deg: float, step_time_s: float | None,
             max_accel_deg_s2: float | None) -> Any:
    motor = gk.StepperMotor()
    motor.ModelTag = tag
    motor.config.thetaInit = theta0
    motor.config.stepAngle = math.radians(step_angle_deg)
    if step_time_s is not None:  # the one the user gave; the other stays 0
        motor.config.stepTime = step_time_s
    else:
        motor.config.thetaDDotMax = math.radians(max_accel_deg_s2)
    return motor


def _controller(tag: str, view: ScenarioConfig, steps: tuple[int, int], table: Any,
                limits: Any, keep: list) -> Any:
    mot, cmd, gim = view.motors, view.command, view.gimbal
    controller = gk.StepController()
    controller.ModelTag = tag
    if mot.simultaneous:
        controller.config.order = gk.StepController.MotorOrder.kSimultaneous
    else:
        controller.config.firstMotor = mot.order[0]
    if cmd.tip_tilt_deg is not None:  # the controller solves the inverse lookup itself
        controller.config.table = table
        controller.config.stepAngle = math.radians(mot.step_angle_deg)
        ref = gk.GimbalTipTiltRefMsg().write(gk.GimbalTipTiltRefMsgPayload(
            tipRef=math.radians(cmd.tip_tilt_deg[0]), tiltRef=math.radians(cmd.tip_tilt_deg[1])),
            0)
        controller.tipTiltRefInMsg.subscribeTo(ref)
        keep.append(ref)
    else:
        controller.config.motor1Steps = int(steps[0])
        controller.config.motor2Steps = int(steps[1])
    if gim.limit_action == "reject" and (gim.tip_limits_deg is not None
                                         or gim.tilt_limits_deg is not None):
        # The whole plan is known at t = 0: checked before any motion, naming step and motor.
        controller.config.table = table
        controller.config.stepAngle = math.radians(mot.step_angle_deg)
        controller.config.limits = limits
    return controller


def _profiler(tag: str, view: ScenarioConfig, table: Any, limits: Any, motors: list) -> Any:
    gim, sim = view.gimbal, view.simulation
    profiler = gk.GimbalProfiler()
    profiler.ModelTag = tag
    profiler.config.table = table
    profiler.config.kinematics = (gk.GimbalKinematics.kTable if gim.kinematics == "table"
                                  else gk.GimbalKinematics.kStepGeodesic)
    # The profile written at a profiler tick must cover the dynamics steps that start before
    # the next one: one profiler period plus one dynamics step.
    profiler.config.profileHorizon = profile_horizon_s(sim)
    profiler.config.limits = limits
    profiler.config.limitAction = (gk.GimbalProfiler.LimitAction.kReject
                                   if gim.limit_action == "reject"
                                   else gk.GimbalProfiler.LimitAction.kFlag)
    for k, motor in enumerate(motors):
        getattr(profiler, f"motor{k + 1}InMsg").subscribeTo(motor.stepperMotorOutMsg)
        getattr(profiler, f"motor{k + 1}ProfileInMsg").subscribeTo(
            motor.stepperMotorProfileOutMsg)
    return profiler


def profile_horizon_s(sim: Any) -> float:
    """[s] How far a profile written at a profiler tick must reach: the dynamics steps that start
    before the next tick, so one profiler period plus one dynamics step."""
    return gk.nano2sec(sim.profiler_step_ns + sim.dynamics_step_ns)


def module_tag(cfg: ScenarioConfig, i: int, module: str) -> str:
    """ModelTag of body i's module: today's names for the shorthand's platform."""
    return module if cfg.shorthand and i == 0 else f"{cfg.bodies[i].name}.{module}"


def connect_controller(controller: Any, motors: list) -> None:
    """A gimbal's step controller and its two motors (the same port names on every host)."""
    for k, motor in enumerate(motors):
        getattr(controller, f"motor{k + 1}ProfileInMsg").subscribeTo(
            motor.stepperMotorProfileOutMsg)
        motor.motorStepCommandInMsg.subscribeTo(
            getattr(controller, f"motor{k + 1}StepCommandOutMsg"))


def build_gimbal(cfg: ScenarioConfig, i: int, table: Any = None,
                 host: "Host | None" = None) -> GimbalChain:
    """Body i's gimbal chain on ``host`` (default gimbalkit's; its modules not yet in a task);
    ``table``: a LookupTable to use instead of loading its [gimbal] table (the Monte Carlo
    passes its per-worker copy)."""
    host = host if host is not None else GimbalkitHost()
    view = chain_view(cfg, i)
    if table is None:
        table = load_gimbal_table(view)
    steps, residual = gimbal_step_counts(view, table)
    keep: list = []
    commands: list = []
    controller, motors, profiler = host.gimbal(cfg, i, view, table, steps, keep, commands)
    return GimbalChain(i, cfg.bodies[i].name, body_prefix(cfg, i), view, table, controller,
                       motors, profiler, steps, residual, _gimbal_end_ns(view, steps), keep,
                       commands)


def build_single_axis(cfg: ScenarioConfig, i: int, host: "Host | None" = None) -> SingleAxisChain:
    """Body i's stepper motor -> SingleAxisProfiler on ``host`` (its modules not yet in a
    task)."""
    host = host if host is not None else GimbalkitHost()
    b = cfg.bodies[i]
    s = b.single_axis
    motor, drive, command, payload = host.single_axis(cfg, i)
    end = s.start_time_ns + abs(s.steps) * s.step_nanos
    chain = SingleAxisChain(i, b.name, body_prefix(cfg, i), motor, drive, command,
                            s.start_time_ns, s.steps, end, s.gear_ratio, payload)
    chain.write_command()
    return chain


# ---- the dynamics -------------------------------------------------------------------------------

def body_config(b) -> Any:
    """The core's PrescribedBodyConfig of a config body."""
    p = gk.PrescribedBodyConfig()
    p.mass = b.mass_kg
    p.IPntPc_P = np.array(b.inertia_kg_m2)
    p.r_PcP_P = np.array(b.r_PcP_P_m)
    p.r_MB_B = np.array(b.mount_position_m)
    p.sigma_MB = np.array(b.mount_sigma)
    p.parent = gk.kHub if b.parent_index < 0 else b.parent_index
    return p


def dynamics_config(cfg: ScenarioConfig) -> Any:
    """The hub, every body, every thruster (thrust_N > 0) and gravity of a configuration as the
    core's HubDynamicsConfig (gimbalkit.HubDynamics(dynamics_config(cfg)) for one instant)."""
    hub = cfg.hub
    d = gk.HubDynamicsConfig()
    d.hub.mHub = hub.mass_kg
    d.hub.IHubPntBc_B = np.array(hub.inertia_kg_m2)
    d.hub.r_BcB_B = np.array(hub.r_BcB_B_m)
    d.bodies = [body_config(b) for b in cfg.bodies]
    d.thrusters = [_thruster(cfg, t) for t in _active_thrusters(cfg)]
    d.mu = cfg.gravity.mu_m3_s2
    return d


def _active_thrusters(cfg: ScenarioConfig) -> list:
    """The thrusters that push (thrust_N = 0 means none)."""
    return [t for t in cfg.thrusters if t.thrust_N != 0.0]


def _thruster(cfg: ScenarioConfig, t) -> Any:
    names = {b.name: i for i, b in enumerate(cfg.bodies)}
    tc = gk.ThrusterConfig()
    tc.body = gk.kHub if t.body == "hub" else names[t.body]
    tc.thrLoc_P = np.array(t.location_P_m)
    tc.thrDir_P = np.array(t.direction_P)
    return tc


def _dynamics(cfg: ScenarioConfig, chains: list) -> Any:
    """SpacecraftHubDynamics with every body (and each gimbal's table where the dynamics reads
    its gimbal motion profile) and every thruster, its ports connected to the bodies' drives."""
    hub = cfg.hub
    dyn = gk.SpacecraftHubDynamics()
    dyn.ModelTag = "hubDynamics"
    c = dyn.config
    d = dynamics_config(cfg)
    bodies, d.bodies = d.bodies, []
    c.dynamics = d
    c.thrusterForces = [t.thrust_N for t in _active_thrusters(cfg)]
    c.couplingMode = (gk.CouplingMode.kExact if cfg.simulation.coupling == "exact"
                      else gk.CouplingMode.kSampled)
    c.r_BN_NInit = np.array(hub.r_BN_N_m)
    c.v_BN_NInit = np.array(hub.v_BN_N_m_s)
    c.sigma_BNInit = np.array(hub.sigma_BN)
    c.omega_BN_BInit = np.array(hub.omega_BN_B_rad_s)
    dyn.config = c
    for ch, body in zip(chains, bodies):
        table = ch.table if ch.drive == "gimbal" and ch.view.gimbal.kinematics == "table" else None
        dyn.addPrescribedBody(body, table)
        _connect(dyn.body(ch.index), ch)
    return dyn


def _connect(ports: Any, ch: Any) -> None:
    """A body's dynamics ports to its drive. Table kinematics: both motors and the table (the
    gimbal motion profile, which the step geodesic does not need: its segment profile carries
    the moving motor and its angle, so the motor torques come out the same at the segment
    path's speed). The table is shared, not copied."""
    if ch.drive == "fixed":
        return
    drive = ch.profiler if ch.drive == "gimbal" else ch.drive_module
    ports.prescribedRotationInMsg.subscribeTo(drive.prescribedRotationOutMsg)
    ports.prescribedTranslationInMsg.subscribeTo(drive.prescribedTranslationOutMsg)
    ports.prescribedRotationProfileInMsg.subscribeTo(drive.prescribedRotationProfileOutMsg)
    if ch.drive == "gimbal" and ch.view.gimbal.kinematics == "table":
        ports.gimbalMotionProfileInMsg.subscribeTo(drive.gimbalMotionProfileOutMsg)


# ---- the host ----------------------------------------------------------------------------------

class Host(Protocol):
    """Where a chain runs. build_chain asks it for the scheduler, each body's modules (built,
    configured and wired the host's way, with the tags, step counts and horizons the chain
    gives), the dynamics and the recorders, and the run (gimbalkit.scenario) for the columns it
    can fill, the velocity jumps it logged and the gimbals' limit violations. The drives'
    recorders (motors, profilers, hinges) are read by field name, the same on every host."""

    description: str  #: what runs the chain, for the manifest

    def simulation(self) -> Any:
        """A new simulation (SimBaseClass: CreateNewProcess, CreateNewTask, AddModelToTask)."""

    def add(self, sim: Any, task: str, model: Any, priority: int, part: str) -> None:
        """Put a model in a task; part: "motors", "gimbal" (profilers and drives), "dynamics",
        "output" (a host may leave parts out, for benchmarks)."""

    def gimbal(self, cfg: ScenarioConfig, i: int, view: ScenarioConfig, table: Any,
               steps: tuple[int, int], keep: list, commands: list) -> tuple[Any, list, Any]:
        """Body i's (controller or None, [motor 1, motor 2], profiler), wired; messages written
        from Python go to keep, commands to write during the run ((ns, write): just before the
        tick at ns) to commands."""

    def single_axis(self, cfg: ScenarioConfig, i: int) -> tuple[Any, Any, Any, Any]:
        """Body i's (motor, drive, command message, command payload), wired."""

    def dynamics(self, cfg: ScenarioConfig, bodies: list) -> Any:
        """The hub dynamics carrying every body and thruster, connected to the drives."""

    def schedule_dynamics(self, sim: Any, dyn: Any) -> None:
        """Put the dynamics' models in "dynamicsTask"."""

    def dynamics_recorders(self, bodies: list, dyn: Any) -> dict:
        """The dynamics' recorders; "sc" (SCStatesMsg: r_BN_N, v_BN_N, sigma_BN, omega_BN_B)
        among them."""

    def records(self, chain: "Chain") -> tuple[Any, dict]:
        """(hub record, {body index: body record}) with the fields of gimbalkit's
        HubDynamicsMsg and PrescribedBodyStateMsg recorders the host has
        (gimbalkit.columns)."""

    def column_names(self, cfg: ScenarioConfig) -> list[str]:
        """The states.csv columns the host fills, in gimbalkit.columns' order."""

    def take_velocity_jumps(self, chain: "Chain") -> list:
        """The velocity jumps (VelocityJumpEvent) logged since the last call, then forgotten."""

    def limit_violations(self, gimbal: GimbalChain) -> tuple[int, str]:
        """(count, the last one described) of a gimbal's tip/tilt limit violations."""


class GimbalkitHost:
    """gimbalkit's scheduler, modules and SpacecraftHubDynamics (the CLI's chain)."""

    description = "gimbalkit"

    def simulation(self) -> Any:
        return gk.SimBaseClass()

    def add(self, sim: Any, task: str, model: Any, priority: int, part: str) -> None:
        sim.AddModelToTask(task, model, priority)

    def gimbal(self, cfg, i, view, table, steps, keep, commands):
        mot = view.motors
        theta0 = [math.radians(a) for a in mot.initial_angles_deg]
        limits = _limits(view.gimbal)
        controller = _controller(module_tag(cfg, i, "stepController"), view, steps, table, limits,
                                 keep)
        motors = [_stepper(module_tag(cfg, i, f"stepperMotor{k + 1}"), theta0[k],
                           mot.step_angle_deg, mot.step_time_s, mot.max_accel_deg_s2)
                  for k in (0, 1)]
        connect_controller(controller, motors)
        profiler = _profiler(module_tag(cfg, i, "gimbalProfiler"), view, table, limits, motors)
        return controller, motors, profiler

    def single_axis(self, cfg, i):
        b = cfg.bodies[i]
        s = b.single_axis
        motor = _stepper(f"{b.name}Motor", 0.0, s.step_angle_deg, s.step_time_s,
                         s.max_accel_deg_s2)
        drive = gk.SingleAxisProfiler()
        drive.ModelTag = f"{b.name}Drive"
        drive.config.hingeAxis_M = np.array(s.axis_M)
        drive.config.gearRatio = s.gear_ratio
        drive.config.profileHorizon = profile_horizon_s(cfg.simulation)
        drive.motorProfileInMsg.subscribeTo(motor.stepperMotorProfileOutMsg)
        command = gk.MotorStepCommandMsg()
        motor.motorStepCommandInMsg.subscribeTo(command)
        return motor, drive, command, gk.MotorStepCommandMsgPayload(stepsCommanded=s.steps)

    def dynamics(self, cfg, bodies):
        return _dynamics(cfg, bodies)

    def schedule_dynamics(self, sim, dyn):
        sim.AddModelToTask("dynamicsTask", dyn, 10)

    def dynamics_recorders(self, bodies, dyn):
        recs = {"sc": dyn.scStateOutMsg.recorder(), "hub": dyn.hubDynamicsOutMsg.recorder()}
        for ch in bodies:
            recs[f"body{ch.index}"] = dyn.body(ch.index).prescribedBodyOutMsg.recorder()
        return recs

    def records(self, chain):
        recs = chain.recorders
        return recs["hub"], {ch.index: recs[f"body{ch.index}"] for ch in chain.bodies}

    def column_names(self, cfg):
        from .columns import column_names

        return column_names(cfg)

    def take_velocity_jumps(self, chain):
        jumps = chain.dyn.velocityJumps()
        if jumps:
            chain.dyn.clearVelocityJumps()
        return jumps

    def limit_violations(self, gimbal):
        state = gimbal.profiler.state
        return state.limitViolationCount, str(state.lastLimitViolation)


# ---- the chain ----------------------------------------------------------------------------------

@dataclass
class Chain:
    """A built chain: the simulation, every body's modules, the dynamics and the recorders."""

    cfg: ScenarioConfig
    sim: Any
    bodies: list  #: GimbalChain | SingleAxisChain | FixedBody, in body order
    dyn: Any
    recorders: dict
    motion_end_ns: int
    stop_ns: int
    #: (ns, write) commands a host writes from Python just before the tick at ns (Basilisk's own
    #: steppers' second command); single-axis commands are written time-tagged by build_chain
    commands: list = field(default_factory=list)
    host: Any = None  #: the Host it runs on
    #: gimbalkit.motors.MotorModel of every motor with a model (columns.config_motor_models)
    motor_models: list = field(default_factory=list)
    #: body name -> index in cfg.bodies
    body_index: dict = field(default_factory=dict)

    @property
    def gimbals(self) -> list:
        return [b for b in self.bodies if b.drive == "gimbal"]


def _stop_ns(cfg: ScenarioConfig, motion_end_ns: int) -> int:
    if cfg.simulation.stop_time_s is not None:
        return gk.sec2nano(cfg.simulation.stop_time_s)
    stop = motion_end_ns + gk.sec2nano(STOP_MARGIN_S)
    if stop > gk.sec2nano(kMaxStopTime_s) or stop // cfg.simulation.output_step_ns + 1 > \
            kMaxOutputRows:
        g = next((i for i, b in enumerate(cfg.bodies) if b.drive == "gimbal"), None)
        where = cfg.where("command", "steps") if g == 0 and cfg.shorthand else cfg.source
        raise ConfigError(
            f"{where}: the commanded motion ends at {gk.nano2sec(motion_end_ns):.15g} s, so the "
            f"default stop time would be {gk.nano2sec(stop):.15g} s: expected at most "
            f"{kMaxStopTime_s:g} s and {kMaxOutputRows} rows of output_step_s; set "
            "[simulation] stop_time_s or command fewer steps")
    return stop


def _build_bodies(cfg: ScenarioConfig, tables: dict | None, host: Host) -> list:
    out = []
    for i, b in enumerate(cfg.bodies):
        if b.drive == "gimbal":
            out.append(build_gimbal(cfg, i, (tables or {}).get(i), host))
        elif b.drive == "single_axis":
            out.append(build_single_axis(cfg, i, host))
        else:
            out.append(FixedBody(i, b.name, body_prefix(cfg, i)))
    return out


def _schedule(sim: Any, bodies: list, dyn: Any, host: Host) -> None:
    # Each gimbal's controller, motors and profiler, then the drives (each motor before its
    # drive), all before the dynamics.
    prio = 10_000
    for ch in bodies:
        if ch.drive == "gimbal":
            for model, part in ((ch.controller, "motors"), (ch.motors[0], "motors"),
                                (ch.motors[1], "motors"), (ch.profiler, "gimbal")):
                if model is not None:
                    host.add(sim, "profilerTask", model, prio, part)
                prio -= 1
    for ch in bodies:
        if ch.drive == "single_axis":
            for model, part in ((ch.motor, "motors"), (ch.drive_module, "gimbal")):
                host.add(sim, "profilerTask", model, prio, part)
                prio -= 1
    host.schedule_dynamics(sim, dyn)


def _recorders(bodies: list, dyn: Any, host: Host) -> dict:
    recs = host.dynamics_recorders(bodies, dyn)
    for ch in bodies:
        i = ch.index
        if ch.drive == "gimbal":
            recs[f"m1_{i}"] = ch.motors[0].stepperMotorOutMsg.recorder()
            recs[f"m2_{i}"] = ch.motors[1].stepperMotorOutMsg.recorder()
            recs[f"rot{i}"] = ch.profiler.prescribedRotationOutMsg.recorder()
            recs[f"ang{i}"] = ch.profiler.gimbalAnglesOutMsg.recorder()
        elif ch.drive == "single_axis":
            recs[f"hinge{i}"] = ch.drive_module.hingedRigidBodyOutMsg.recorder()
            recs[f"motor{i}"] = ch.motor.stepperMotorOutMsg.recorder()
    return recs


def build_chain(cfg: ScenarioConfig, *, tables: dict | None = None,
                host: Host | None = None) -> Chain:
    """The whole chain of ``cfg`` on ``host`` (default: gimbalkit's scheduler and dynamics; not
    yet initialised): every body's drive, the dynamics with every body and thruster, and the
    recorders in the output task. ``tables``: body index -> LookupTable to use instead of loading
    that gimbal's table."""
    host = host if host is not None else GimbalkitHost()
    bodies = _build_bodies(cfg, tables, host)
    motion_end = max([ch.end_ns for ch in bodies], default=0)
    sim_c = cfg.simulation
    sim = host.simulation()
    proc = sim.CreateNewProcess("gimbalThrusterProcess", 10)
    proc.addTask(sim.CreateNewTask("profilerTask", sim_c.profiler_step_ns), 30)
    proc.addTask(sim.CreateNewTask("dynamicsTask", sim_c.dynamics_step_ns), 20)
    proc.addTask(sim.CreateNewTask("outputTask", sim_c.output_step_ns), 10)
    dyn = host.dynamics(cfg, bodies)
    _schedule(sim, bodies, dyn, host)
    recs = _recorders(bodies, dyn, host)
    for rec in recs.values():
        host.add(sim, "outputTask", rec, -1, "output")
    commands = sorted((c for ch in bodies if ch.drive == "gimbal" for c in ch.commands),
                      key=lambda e: e[0])
    from .columns import config_motor_models

    return Chain(cfg, sim, bodies, dyn, recs, motion_end, _stop_ns(cfg, motion_end), commands,
                 host, config_motor_models(cfg), {b.name: i for i, b in enumerate(cfg.bodies)})


def explain_body_error(cfg: ScenarioConfig, exc: BaseException, t_s: float):
    """A runtime error of a body's modules (ModelTag "<name>Motor", "<name>Drive",
    "<name>.<module>") as a ScenarioRunError naming that [[body]] entry's line; None otherwise."""
    from .checks import ScenarioRunError

    msg = str(exc)
    for i, b in enumerate(cfg.bodies):
        if cfg.shorthand and i == 0:
            continue
        tags = (f"'{b.name}Motor'", f"'{b.name}Drive'", f"'{b.name}.")
        if any(t in msg for t in tags):
            return ScenarioRunError(f"{cfg.where(cfg.body_address(i))}: body {b.name!r} "
                                    f"(drive = \"{b.drive}\") failed at t = {t_s:.15g} s: "
                                    f"{_what_to_change(cfg, i, msg)} (detail: {msg})")
    return None


def _what_to_change(cfg: ScenarioConfig, i: int, msg: str) -> str:
    """The config keys behind a body's runtime error: a profile horizon (profiler_step_s +
    dynamics_step_s) that holds too many steps names the step time and the profiler step."""
    if "profileHorizon" in msg and "kMaxProfileSegments" in msg:
        return (f"its steps are too short for one profiler update to describe: its step time "
                f"({cfg.where(cfg.body_address(i), 'step_time_s')}) against [simulation] "
                f"profiler_step_s ({cfg.where('simulation', 'profiler_step_s')}; the profile "
                "covers profiler_step_s + dynamics_step_s, at most 64 steps): "
                "lengthen the step (step_time_s, or lower max_accel_deg_s2) or shorten "
                "profiler_step_s")
    return "check its keys"


Callback = Callable[[], None]
