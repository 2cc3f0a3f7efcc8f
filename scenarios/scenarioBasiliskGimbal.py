"""The paper's gimbal maneuver inside Basilisk: Basilisk's spacecraft and prescribed-motion effector
driven by gimbalkit's modules (the gimbalkit_bsk extension, docs/basilisk.md).

Each motor takes 256 steps of 0.5 deg at 2 deg/s^2 (1 s a step), motor 1 then motor 2, through the
shipped default table (``gimbalkit.defaultTablePath()``). The chain is the one of
``gimbalkit.scenario`` with Basilisk in place of gimbalkit's scheduler and dynamics:

    gimbalkit_bsk StepController -> StepperMotor 1, 2 -> GimbalProfiler   (profiler task)
    Basilisk Spacecraft (RK4) + PrescribedMotionStateEffector            (dynamics task)
    recorders and a momentum logger                                      (output task)

The scenario takes the same TOML configuration as ``scenarioGimbalThrusterPointing.py`` (default:
every default value). Basilisk's effector holds each prescribed-rotation sample over its dynamics
step (it integrates sigma_PM from omega_PM_P = omega + omegaPrime * dt), so the default profiler
period of 0.1 s leaves the platform stale between samples; ``profiler_step_s=0.01`` (the dynamics
step) gives the consistent, sample-aligned coupling. Run ``python scenarios/scenarioBasiliskGimbal.py``
to show the figures, or call ``run(show_plots=False)``.

``basilisk_motors=True`` (``--basilisk-motors``) drives the gimbal with Basilisk's own
``stepperMotor`` modules instead, through the profiler's motor-state input
(``setMotorInput("state")``, docs/basilisk.md):

    Basilisk stepperMotor 1, 2 -> GimbalProfiler ("state")              (profiler task)

There is no step controller then (it needs gimbalkit's motor profiles): the first motor's command
is written before the start and the second motor's from Python at the end of the first motor's
motion (Basilisk's stepper anchors it there). Basilisk's stepper needs a step time that is a
multiple of the profiler period (docs/basilisk.md, difference 4), and at the samples completing a
step the platform inherits its stale thetaDDot (difference 1).

``exact_effector=True`` (``--exact-effector``) replaces Basilisk's effector by gimbalkit_bsk's
``ExactPrescribedMotionStateEffector``, which reads the gimbal's analytic profile
(``prescribedRotationProfileOutMsg``) and evaluates it at every RK4 stage: the platform is exact
whatever the profiler's period, and the momenta are conserved to round-off.
``split_integrator=True`` (``--split-integrator``) also sets ``svIntegratorSplitRK4``, which
splits each step at the profile's acceleration jumps (here they all fall on the 0.01 s grid, so
it takes the same steps as Basilisk's RK4).

Both motors at once: a configuration with ``[motors] order = "simultaneous"`` and ``[gimbal]
kinematics = "table"`` (``scenarios/gimbalThrusterPointingSimultaneous.toml``, ``--config``) sets
``StepController.setMotorOrder("simultaneous")`` and ``GimbalProfiler.setKinematics("table")``;
with ``exact_effector`` the effector then reads the gimbal motion profile
(``gimbalMotionProfileOutMsg``, with the profiler's table shared through ``setGimbalTable``) and
evaluates the table kinematics at every stage. The exact effector's mount reaction and motor
torques are recorded as ``recorders["mount"]``.
"""
from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

import gimbalkit
from gimbalkit.config import ConfigError, ScenarioConfig, load_config
from gimbalkit.scenario import (CSV_COLUMNS, add_vector_columns, recorder_columns,
                                resolve_table_path)

from Basilisk.simulation import prescribedMotionStateEffector, spacecraft
from Basilisk.utilities import RigidBodyKinematics as rbk
from Basilisk.utilities import SimulationBaseClass

import gimbalkit_bsk
from gimbalkit_bsk import (exactPrescribedMotionStateEffector, gimbalProfiler, stepController,
                           stepperMotor, svIntegratorSplitRK4)

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gimbalThrusterPointing.toml")


@dataclass
class BasiliskGimbalSim:
    """A built, initialised Basilisk simulation of the maneuver."""

    sim: Any
    modules: dict[str, Any]  #: every module, by name (kept alive with the simulation)
    recorders: dict[str, Any]  #: message recorders and the momentum logger, by name
    stop_ns: int  #: end of the run [ns]
    motion_end_s: float  #: end of the commanded motion [s]
    steps: tuple[int, int]  #: step counts of motors 1 and 2
    config: ScenarioConfig
    keep: list = field(default_factory=list)  #: messages written from Python
    #: (time [ns], message, payload): commands written from Python at that time (basilisk_motors)
    commands: list = field(default_factory=list)

    def execute(self) -> float:
        """Run to stop_ns (in one ExecuteSimulation unless commands are scheduled); returns the
        wall time [s]."""
        start = time.perf_counter()
        for t_ns, msg, payload in self.commands:
            self.sim.ConfigureStopTime(t_ns)
            self.sim.ExecuteSimulation()
            msg.write(payload, self.sim.TotalSim.CurrentNanos)
        self.sim.ConfigureStopTime(self.stop_ns)
        self.sim.ExecuteSimulation()
        return time.perf_counter() - start


def _ns(seconds: float) -> int:
    return int(round(seconds * 1e9))


def _check_supported(cfg: ScenarioConfig) -> None:
    if cfg.thruster.thrust_N != 0.0:
        raise ConfigError(f"{cfg.source}: [thruster] thrust_N = {cfg.thruster.thrust_N}: the "
                          "Basilisk scenario models no thruster; allowed: 0")
    if cfg.gravity.mu_m3_s2 != 0.0:
        raise ConfigError(f"{cfg.source}: [gravity] mu_m3_s2 = {cfg.gravity.mu_m3_s2}: the "
                          "Basilisk scenario runs in free space; allowed: 0")


def _table(cfg: ScenarioConfig, table_path: str):
    """The config's table as the modules load it: [gimbal] euler_sequence, interpolation and
    table_sigma_deg (setTableFile's arguments)."""
    i, j = cfg.gimbal.euler_sequence
    table = gimbalkit.LookupTable.fromFile(table_path, eulerI=i, eulerJ=j)
    if cfg.gimbal.interpolation == "slerp":
        return table
    return table.withInterpolation(gimbalkit.TableInterpolation.kCubic,
                                   math.radians(cfg.gimbal.table_sigma_deg or 0.0))


def _step_counts(cfg: ScenarioConfig, table_path: str) -> tuple[int, int]:
    cmd, mot = cfg.command, cfg.motors
    if cmd.tip_tilt_deg is None:
        return int(cmd.steps[0]), int(cmd.steps[1])
    table = _table(cfg, table_path)
    sol = gimbalkit.stepCountsForTipTilt(
        table, *(math.radians(a) for a in cmd.tip_tilt_deg),
        *(math.radians(a) for a in mot.initial_angles_deg), math.radians(mot.step_angle_deg))
    return sol.steps1, sol.steps2


PARTS = ("motors", "gimbal", "dynamics", "output")


def build(config: ScenarioConfig | str | None = None, *,
          profiler_step_s: Optional[float] = None, parts: tuple = PARTS,
          basilisk_motors: bool = False, exact_effector: bool = False,
          split_integrator: bool = False) -> BasiliskGimbalSim:
    """Build and initialise the simulation from ``config`` (a ScenarioConfig, a TOML path or None
    for the defaults). ``profiler_step_s`` overrides the config's profiler period. ``parts``
    leaves out the later stages of the chain (for benchmarks): "motors" (controller and motors),
    "gimbal", "dynamics", "output"; the tasks are created either way. ``basilisk_motors``: use
    Basilisk's stepperMotor modules and the profiler's motor-state input (module docstring).
    ``exact_effector``: gimbalkit_bsk's ExactPrescribedMotionStateEffector on the gimbal's analytic
    profile; ``split_integrator``: svIntegratorSplitRK4 (module docstring)."""
    if exact_effector and basilisk_motors:
        raise ValueError("exact_effector needs the gimbal's analytic profile, which the "
                         "motor-state input (basilisk_motors=True) does not produce")
    if tuple(parts) != PARTS[:len(parts)]:
        raise ValueError(f"parts = {parts!r}: allowed: a leading part of {PARTS!r}")
    cfg = config if isinstance(config, ScenarioConfig) else load_config(config)
    _check_supported(cfg)
    sim_c, mot_c, gim_c = cfg.simulation, cfg.motors, cfg.gimbal
    hub_c, plat_c = cfg.hub, cfg.platform
    deg = math.radians
    prof_s = sim_c.profiler_step_s if profiler_step_s is None else profiler_step_s
    table_path = resolve_table_path(cfg)
    eulerI, eulerJ = gim_c.euler_sequence
    steps = _step_counts(cfg, table_path)
    theta0 = [deg(a) for a in mot_c.initial_angles_deg]

    if mot_c.simultaneous:
        if basilisk_motors:
            raise ValueError('basilisk_motors runs the motors one after the other; [motors] '
                             'order = "simultaneous" needs gimbalkit_bsk\'s step controller')
        first, second = 0, 1
        motion_end = max(abs(steps[0]), abs(steps[1])) * mot_c.step_time_used_s
        second_start = 0.0
    else:
        first, second = mot_c.order[0] - 1, mot_c.order[1] - 1
        first_end = abs(steps[first]) * mot_c.step_time_used_s
        second_start = (math.ceil(round(first_end / prof_s, 9)) * prof_s if steps[second]
                        else first_end)
        motion_end = (second_start + abs(steps[second]) * mot_c.step_time_used_s
                      if abs(steps[0]) + abs(steps[1]) else 0.0)
    stop_s = sim_c.stop_time_s if sim_c.stop_time_s is not None else motion_end + 8.0

    sim = SimulationBaseClass.SimBaseClass()
    proc = sim.CreateNewProcess("gimbalProcess", 10)
    proc.addTask(sim.CreateNewTask("profilerTask", _ns(prof_s)), 30)
    proc.addTask(sim.CreateNewTask("dynamicsTask", _ns(sim_c.dynamics_step_s)), 20)
    proc.addTask(sim.CreateNewTask("outputTask", _ns(sim_c.output_step_s)), 10)
    keep: list = []

    # [gimbal] interpolation and table_sigma_deg, as setTableFile's last two arguments.
    interp = (gim_c.interpolation, deg(gim_c.table_sigma_deg or 0.0))
    controller = stepController.StepController()
    controller.ModelTag = "stepController"
    controller.setMotorOrder("simultaneous" if mot_c.simultaneous else list(mot_c.order))
    if cfg.command.tip_tilt_deg is not None:  # the controller solves the inverse lookup itself
        controller.setTableFile(table_path, eulerI, eulerJ, False, *interp)
        controller.setStepAngle(deg(mot_c.step_angle_deg))
        ref = gimbalkit_bsk.messaging.GimbalTipTiltRefMsgPayload()
        ref.tipRef, ref.tiltRef = (deg(a) for a in cfg.command.tip_tilt_deg)
        ref_msg = gimbalkit_bsk.messaging.GimbalTipTiltRefMsg().write(ref)
        controller.tipTiltRefInMsg.subscribeTo(ref_msg)
        keep.append(ref_msg)
    else:
        controller.setMotorSteps(*steps)

    motors = []
    commands: list = []
    if basilisk_motors:
        from Basilisk.architecture import messaging
        from Basilisk.simulation import stepperMotor as bskStepperMotor

        cmd_msgs = [messaging.MotorStepCommandMsg() for _ in (0, 1)]
        cmd_msgs[first].write(messaging.MotorStepCommandMsgPayload(stepsCommanded=steps[first]))
        second_cmd = messaging.MotorStepCommandMsgPayload(stepsCommanded=steps[second])
        if steps[second] and second_start > 0.0:
            cmd_msgs[second].write(messaging.MotorStepCommandMsgPayload(stepsCommanded=0))
            commands.append((_ns(second_start), cmd_msgs[second], second_cmd))
        else:
            cmd_msgs[second].write(second_cmd)
        keep.extend(cmd_msgs)
        for k in (0, 1):
            motor = bskStepperMotor.StepperMotor()
            motor.ModelTag = f"stepperMotor{k + 1}"
            motor.setThetaInit(theta0[k])
            motor.setStepAngle(deg(mot_c.step_angle_deg))
            motor.setStepTime(mot_c.step_time_used_s)
            motor.motorStepCommandInMsg.subscribeTo(cmd_msgs[k])
            motors.append(motor)
    else:
        for k in (0, 1):
            motor = stepperMotor.StepperMotor()
            motor.ModelTag = f"stepperMotor{k + 1}"
            motor.setThetaInit(theta0[k])
            motor.setStepAngle(deg(mot_c.step_angle_deg))
            if mot_c.step_time_s is not None:  # the one the user gave
                motor.setStepTime(mot_c.step_time_s)
            else:
                motor.setThetaDDotMax(deg(mot_c.max_accel_deg_s2))
            motors.append(motor)
        controller.motor1ProfileInMsg.subscribeTo(motors[0].stepperMotorProfileOutMsg)
        controller.motor2ProfileInMsg.subscribeTo(motors[1].stepperMotorProfileOutMsg)
        motors[0].motorStepCommandInMsg.subscribeTo(controller.motor1StepCommandOutMsg)
        motors[1].motorStepCommandInMsg.subscribeTo(controller.motor2StepCommandOutMsg)

    gimbal = gimbalProfiler.GimbalProfiler()
    gimbal.ModelTag = "gimbalProfiler"
    gimbal.setTableFile(table_path, eulerI, eulerJ, False, *interp)
    gimbal.setProfileHorizon(prof_s)
    if gim_c.tip_limits_deg is not None:
        gimbal.setTipLimits(*(deg(a) for a in gim_c.tip_limits_deg))
    if gim_c.tilt_limits_deg is not None:
        gimbal.setTiltLimits(*(deg(a) for a in gim_c.tilt_limits_deg))
    gimbal.setLimitAction(gim_c.limit_action)
    gimbal.setKinematics(gim_c.kinematics)
    gimbal.motor1InMsg.subscribeTo(motors[0].stepperMotorOutMsg)
    gimbal.motor2InMsg.subscribeTo(motors[1].stepperMotorOutMsg)
    if basilisk_motors:
        gimbal.setMotorInput("state")  # Basilisk's stepper writes no step profile
    else:
        gimbal.motor1ProfileInMsg.subscribeTo(motors[0].stepperMotorProfileOutMsg)
        gimbal.motor2ProfileInMsg.subscribeTo(motors[1].stepperMotorProfileOutMsg)

    # Basilisk's spacecraft: hub plus the gimbaled platform as a prescribed-motion effector.
    sc = spacecraft.Spacecraft()
    sc.ModelTag = "spacecraft"
    sc.hub.mHub = hub_c.mass_kg
    sc.hub.IHubPntBc_B = np.array(hub_c.inertia_kg_m2)
    sc.hub.r_BcB_B = np.array(hub_c.r_BcB_B_m)
    sc.hub.sigma_BNInit = np.array(hub_c.sigma_BN)
    sc.hub.omega_BN_BInit = np.array(hub_c.omega_BN_B_rad_s)
    if exact_effector:
        eff = exactPrescribedMotionStateEffector.ExactPrescribedMotionStateEffector()
    else:
        eff = prescribedMotionStateEffector.PrescribedMotionStateEffector()
    eff.ModelTag = "gimbalPlatform"
    eff.setMass(plat_c.mass_kg)
    eff.setIPntPc_P(np.array(plat_c.inertia_kg_m2))
    eff.setR_PcP_P(np.array(plat_c.r_PcP_P_m))
    eff.setR_MB_B(np.array(plat_c.r_MB_B_m))
    eff.setSigma_MB(np.array(plat_c.sigma_MB))
    sigma_PM0 = np.asarray(_table(cfg, table_path).mrp(theta0[0], theta0[1]))
    eff.setSigma_PM(sigma_PM0)  # the platform's initial attitude, before the first message
    if exact_effector and gim_c.kinematics == "table":
        # Both motors and the table kinematics, through the profiler's own (shared) table.
        eff.setGimbalTable(gimbal.getTable())
        eff.gimbalMotionProfileInMsg.subscribeTo(gimbal.gimbalMotionProfileOutMsg)
    elif exact_effector:
        eff.prescribedRotationProfileInMsg.subscribeTo(gimbal.prescribedRotationProfileOutMsg)
    else:
        eff.prescribedRotationInMsg.subscribeTo(gimbal.prescribedRotationOutMsg)
    eff.prescribedTranslationInMsg.subscribeTo(gimbal.prescribedTranslationOutMsg)
    sc.addStateEffector(eff)
    if split_integrator:
        sc.setIntegrator(svIntegratorSplitRK4.svIntegratorSplitRK4(sc))
    # Basilisk initialises the system centre of mass: place it where gimbalkit's B-based initial
    # state puts it (the platform at rest at sigma_PM0).
    r_CN, v_CN = _initial_cm_state(cfg, sigma_PM0)
    sc.hub.r_CN_NInit = r_CN
    sc.hub.v_CN_NInit = v_CN

    if "motors" in parts:
        if not basilisk_motors:
            sim.AddModelToTask("profilerTask", controller, 40)
        sim.AddModelToTask("profilerTask", motors[0], 30)
        sim.AddModelToTask("profilerTask", motors[1], 29)
    if "gimbal" in parts:
        sim.AddModelToTask("profilerTask", gimbal, 20)
    if "dynamics" in parts:
        # The effector after the spacecraft: the sample read at t drives the step [t, t + dt]
        # (the exact effector reads its profile at the spacecraft's step boundaries: either order).
        sim.AddModelToTask("dynamicsTask", sc, 20)
        sim.AddModelToTask("dynamicsTask", eff, 10)

    recorders = {
        "m1": motors[0].stepperMotorOutMsg.recorder(),
        "m2": motors[1].stepperMotorOutMsg.recorder(),
        "rot": gimbal.prescribedRotationOutMsg.recorder(),
        "ang": gimbal.gimbalAnglesOutMsg.recorder(),
        "sc": sc.scStateOutMsg.recorder(),
        "momentum": sc.logger(["totOrbAngMomPntN_N", "totRotAngMomPntC_N"]),
    }
    if exact_effector:
        recorders["mount"] = eff.mountReactionOutMsg.recorder()
    if "output" in parts:
        for rec in recorders.values():
            sim.AddModelToTask("outputTask", rec)

    sim.InitializeSimulation()
    modules = {"motor1": motors[0], "motor2": motors[1], "gimbal": gimbal, "spacecraft": sc,
               "effector": eff}
    if not basilisk_motors:
        modules["controller"] = controller
    return BasiliskGimbalSim(sim=sim, modules=modules, recorders=recorders, stop_ns=_ns(stop_s),
                             motion_end_s=motion_end, steps=steps, config=cfg, keep=keep,
                             commands=commands)


def _initial_cm_state(cfg: ScenarioConfig, sigma_PM0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Position and velocity of the system centre of mass for gimbalkit's initial r_BN, v_BN."""
    hub_c, plat_c = cfg.hub, cfg.platform
    dcm_BM = rbk.MRP2C(np.array(plat_c.sigma_MB)).T  # MRP2C gives [MB]
    dcm_MP = rbk.MRP2C(sigma_PM0).T
    r_PcB = np.array(plat_c.r_MB_B_m) + dcm_BM @ dcm_MP @ np.array(plat_c.r_PcP_P_m)
    m_hub, m_p = hub_c.mass_kg, plat_c.mass_kg
    c_B = (m_hub * np.array(hub_c.r_BcB_B_m) + m_p * r_PcB) / (m_hub + m_p)
    dcm_NB = rbk.MRP2C(np.array(hub_c.sigma_BN)).T
    omega = np.array(hub_c.omega_BN_B_rad_s)
    r_CN = np.array(hub_c.r_BN_N_m) + dcm_NB @ c_B
    v_CN = np.array(hub_c.v_BN_N_m_s) + dcm_NB @ np.cross(omega, c_B)
    return r_CN, v_CN


def columns(run_: BasiliskGimbalSim) -> dict[str, np.ndarray]:
    """The states.csv columns of gimbalkit.scenario (CSV_COLUMNS) from the recorded outputs."""
    rec = run_.recorders
    d = recorder_columns(rec)
    cfg = run_.config
    m_sc = cfg.hub.mass_kg + cfg.platform.mass_kg
    add_vector_columns(d, "P_N", m_sc * np.asarray(rec["sc"].v_CN_N))
    # About N's origin: the orbital part (m r_CN x v_CN) plus the part about the centre of mass.
    add_vector_columns(d, "H_N", np.asarray(rec["momentum"].totOrbAngMomPntN_N)
                       + np.asarray(rec["momentum"].totRotAngMomPntC_N))
    return {name: d[name] for name in CSV_COLUMNS}


def _figures(data: dict, cfg: ScenarioConfig, table: Any) -> dict:
    """gimbalkit's figures of the columns this run has (the motor torques only with them)."""
    from gimbalkit import plots

    figs = plots.hub_figures(data) if "H_N_1" in data else {}
    gim = plots.gimbal_figures if "motor1_torque_Nm" in data else _gimbal_figures_without_torques
    figs.update(gim(data, boundary_deg=np.degrees(table.reachableBoundary()),
                    tip_limits_deg=cfg.gimbal.tip_limits_deg,
                    tilt_limits_deg=cfg.gimbal.tilt_limits_deg,
                    direction_P=cfg.thruster.direction_P, sigma_MB=cfg.platform.sigma_MB))
    return figs


def _gimbal_figures_without_torques(data: dict, **kw: Any) -> dict:
    from gimbalkit import plots

    plt = plots._plt()
    return {"fig7_motor_angles": plots.fig_motor_angles(plt, data),
            "fig8_prescribed_states": plots.fig_prescribed_states(plt, data),
            "fig9a_tip_tilt": plots.fig_tip_tilt(plt, data, kw["boundary_deg"],
                                                 kw["tip_limits_deg"], kw["tilt_limits_deg"]),
            "fig9b_thrust_direction": plots.fig_thrust_direction(plt, data, kw["direction_P"]),
            "fig10_orientations": plots.fig_orientations(plt, data, kw["sigma_MB"])}


def run(show_plots: bool = False, config: Optional[str] = CONFIG,
        profiler_step_s: Optional[float] = None, basilisk_motors: bool = False,
        exact_effector: bool = False, split_integrator: bool = False):
    """Run the maneuver; returns ``(data, figures)``: the states.csv columns of gimbalkit's scenario
    as numpy arrays and the matplotlib figures by name. ``basilisk_motors``: Basilisk's
    stepperMotor modules drive the gimbal; ``exact_effector``, ``split_integrator``: module
    docstring."""
    if not show_plots:
        import matplotlib

        matplotlib.use("Agg")
    built = build(config, profiler_step_s=profiler_step_s, basilisk_motors=basilisk_motors,
                  exact_effector=exact_effector, split_integrator=split_integrator)
    built.execute()
    data = columns(built)
    cfg = built.config
    figures = _figures(data, cfg, _table(cfg, resolve_table_path(cfg)))
    if show_plots:
        import matplotlib.pyplot as plt

        plt.show()
    return data, figures


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default=CONFIG, help="TOML configuration (default: %(default)s)")
    parser.add_argument("--profiler-step", type=float, default=None, metavar="S",
                        help="profiler period [s] (default: the configuration's)")
    parser.add_argument("--basilisk-motors", action="store_true",
                        help="drive the gimbal with Basilisk's stepperMotor modules")
    parser.add_argument("--exact-effector", action="store_true",
                        help="gimbalkit_bsk's ExactPrescribedMotionStateEffector on the analytic "
                             "profile instead of Basilisk's prescribedMotionStateEffector")
    parser.add_argument("--split-integrator", action="store_true",
                        help="svIntegratorSplitRK4: RK4 split at the profile's acceleration jumps")
    parser.add_argument("--no-plots", action="store_true", help="do not show the figures")
    args = parser.parse_args()
    data, _ = run(show_plots=not args.no_plots, config=args.config,
                  profiler_step_s=args.profiler_step, basilisk_motors=args.basilisk_motors,
                  exact_effector=args.exact_effector, split_integrator=args.split_integrator)

    def max_drift(stem):
        x = np.column_stack([data[f"{stem}_{i}"] for i in (1, 2, 3)])
        return float(np.linalg.norm(x - x[0], axis=1).max())

    print(f"t = {data['time_s'][-1]:.1f} s: motors at ({data['motor1_theta_deg'][-1]:.4f}, "
          f"{data['motor2_theta_deg'][-1]:.4f}) deg, gimbal (tip, tilt) = "
          f"({data['tip_deg'][-1]:.4f}, {data['tilt_deg'][-1]:.4f}) deg; "
          f"max drift |H_N| = {max_drift('H_N'):.3g} kg m^2/s, |P_N| = {max_drift('P_N'):.3g} kg m/s")
