"""gimbalkit vs Basilisk on the paper's maneuver, side by side in one run (not a test).

The same scenario in both: the shipped default table, 256 + 256 steps of 0.5 deg at 2 deg/s^2
(motor 1 then motor 2), 520 s; controller, motors and gimbal profiler every 0.1 s, dynamics (RK4)
every 0.01 s, the same outputs recorded every 0.1 s (both motors, the prescribed rotation, the
gimbal angles, the spacecraft state, the momenta).

- gimbalkit: ``gimbalkit.scenario.run_scenario(None, None, plots=False)`` (StepController ->
  2 StepperMotors -> GimbalProfiler -> SpacecraftHubDynamics, exact coupling, on gimbalkit's
  scheduler); the time is the simulation loop's.
- Basilisk: ``scenarios/scenarioBasiliskGimbal.py`` (the same modules through the gimbalkit_bsk
  extension, Basilisk's Spacecraft + PrescribedMotionStateEffector, on Basilisk's scheduler), at
  the same rates, and with the profiler at the dynamics step (the sample-aligned case in which
  Basilisk's effector is consistent); the time is one ExecuteSimulation.

- Basilisk with gimbalkit_bsk's ExactPrescribedMotionStateEffector (the analytic profile evaluated
  at every RK4 stage) in place of Basilisk's effector, with Basilisk's RK4 and with
  svIntegratorSplitRK4, at the paper's rates.

Per-update costs come from staged builds (each stage adds the next part of the chain to the same
tasks; a part's cost is the time it adds, divided by its number of updates), and the cost of one
stepper motor from two motors driven by commands written from Python. Figures are the best of
--repeats runs; the momentum drifts are max |X(t) - X(0)| over the run.

Usage: python benchmarks/bench_basilisk.py [--repeats N] [--quick]
(needs gimbalkit, Basilisk 2.12.1 and gimbalkit_bsk: pip install '.[basilisk]' ./swig)
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import time
from pathlib import Path

import numpy as np

import gimbalkit as gk
from gimbalkit.config import parse_config
from gimbalkit.chain import dynamics_config
from gimbalkit.scenario import run_scenario
from gimbalkit.script import load_script

from Basilisk.architecture import messaging
from Basilisk.simulation import stepperMotor as bskStepperMotor
from Basilisk.utilities import SimulationBaseClass

from Basilisk.simulation import prescribedMotionStateEffector, spacecraft

from gimbalkit_bsk import exactPrescribedMotionStateEffector as gkbExact
from gimbalkit_bsk import messaging as gkbMessaging
from gimbalkit_bsk import stepperMotor as gkbStepperMotor
from gimbalkit_bsk import svIntegratorSplitRK4 as gkbSplit

ROOT = Path(__file__).resolve().parents[1]


bsk_scenario = load_script(ROOT / "scenarios" / "scenarioBasiliskGimbal.py")


def best(repeats, fn):
    """(best seconds, result of the best run) over `repeats` calls of fn() -> (seconds, result)."""
    runs = [fn() for _ in range(repeats)]
    return min(runs, key=lambda r: r[0])


def vec(data, stem):
    return np.column_stack([data[f"{stem}_{i}"] for i in (1, 2, 3)])


def drift(data, stem):
    x = vec(data, stem)
    return float(np.linalg.norm(x - x[0], axis=1).max())


# ---- gimbalkit, staged (the chain of gimbalkit.scenario, built part by part) ---------------------

def gk_staged(cfg, parts):
    """gimbalkit's chain with the leading `parts` of ("motors", "gimbal", "dynamics", "output");
    returns (seconds of one ExecuteSimulation to the end, sim)."""
    sim_c, mot_c = cfg.simulation, cfg.motors
    table = gk.LookupTable.fromFile(gk.defaultTablePath())
    sim = gk.SimBaseClass()
    proc = sim.CreateNewProcess("proc", 10)
    proc.addTask(sim.CreateNewTask("profilerTask", gk.sec2nano(sim_c.profiler_step_s)), 30)
    proc.addTask(sim.CreateNewTask("dynamicsTask", gk.sec2nano(sim_c.dynamics_step_s)), 20)
    proc.addTask(sim.CreateNewTask("outputTask", gk.sec2nano(sim_c.output_step_s)), 10)
    controller = gk.StepController()
    controller.config.motor1Steps, controller.config.motor2Steps = cfg.command.steps
    motors = []
    for k in (0, 1):
        m = gk.StepperMotor()
        m.config.stepAngle = math.radians(mot_c.step_angle_deg)
        m.config.thetaDDotMax = math.radians(mot_c.max_accel_deg_s2)
        motors.append(m)
    controller.motor1ProfileInMsg.subscribeTo(motors[0].stepperMotorProfileOutMsg)
    controller.motor2ProfileInMsg.subscribeTo(motors[1].stepperMotorProfileOutMsg)
    motors[0].motorStepCommandInMsg.subscribeTo(controller.motor1StepCommandOutMsg)
    motors[1].motorStepCommandInMsg.subscribeTo(controller.motor2StepCommandOutMsg)
    gimbal = gk.GimbalProfiler()
    gimbal.config.table = table
    gimbal.config.profileHorizon = sim_c.profiler_step_s
    for k, m in enumerate(motors):
        getattr(gimbal, f"motor{k + 1}InMsg").subscribeTo(m.stepperMotorOutMsg)
        getattr(gimbal, f"motor{k + 1}ProfileInMsg").subscribeTo(m.stepperMotorProfileOutMsg)
    dyn = gk.SpacecraftHubDynamics()
    c = dyn.config
    d = dynamics_config(cfg)
    bodies, d.bodies = d.bodies, []
    c.dynamics = d
    dyn.config = c
    body = dyn.body(dyn.addPrescribedBody(bodies[0]))
    body.prescribedRotationInMsg.subscribeTo(gimbal.prescribedRotationOutMsg)
    body.prescribedTranslationInMsg.subscribeTo(gimbal.prescribedTranslationOutMsg)
    body.prescribedRotationProfileInMsg.subscribeTo(gimbal.prescribedRotationProfileOutMsg)
    if "motors" in parts:
        sim.AddModelToTask("profilerTask", controller, 40)
        sim.AddModelToTask("profilerTask", motors[0], 30)
        sim.AddModelToTask("profilerTask", motors[1], 29)
    if "gimbal" in parts:
        sim.AddModelToTask("profilerTask", gimbal, 20)
    if "dynamics" in parts:
        sim.AddModelToTask("dynamicsTask", dyn, 10)
    recs = [motors[0].stepperMotorOutMsg.recorder(), motors[1].stepperMotorOutMsg.recorder(),
            gimbal.prescribedRotationOutMsg.recorder(), gimbal.gimbalAnglesOutMsg.recorder(),
            dyn.scStateOutMsg.recorder(), dyn.hubDynamicsOutMsg.recorder()]
    if "output" in parts:
        for r in recs:
            sim.AddModelToTask("outputTask", r)
    sim.InitializeSimulation()
    stop = gk.sec2nano(stop_time(cfg))
    sim.ConfigureStopTime(stop)
    start = time.perf_counter()
    sim.ExecuteSimulation()
    return time.perf_counter() - start, (sim, controller, motors, gimbal, dyn, recs)


def stop_time(cfg):
    s = cfg.command.steps
    step_time = cfg.motors.step_time_used_s
    return (abs(s[0]) + abs(s[1])) * step_time + 8.0


def bsk_staged(cfg, parts, profiler_step_s=None, **kw):
    def run():
        built = bsk_scenario.build(cfg, parts=parts, profiler_step_s=profiler_step_s, **kw)
        return built.execute(), built
    return run


# ---- one stepper motor, driven by a command written from Python ----------------------------------

def motor_pair_seconds(kind, cfg, with_motors):
    """Two motors of `kind` ("gimbalkit", "gimbalkit_bsk", "basilisk"), each commanded 256 steps
    at t = 0, in one 0.1 s task for the whole run (with_motors False: the empty task)."""
    mot_c = cfg.motors
    angle = math.radians(mot_c.step_angle_deg)
    step_time = mot_c.step_time_used_s
    n = cfg.command.steps[0]
    period = cfg.simulation.profiler_step_s
    stop = stop_time(cfg)
    if kind == "gimbalkit":
        sim = gk.SimBaseClass()
        sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", gk.sec2nano(period)))
        cmd = gk.MotorStepCommandMsg().write(gk.MotorStepCommandMsgPayload(stepsCommanded=n), 0)
        motors = []
        for _ in range(2):
            m = gk.StepperMotor()
            m.config.stepAngle, m.config.stepTime = angle, step_time
            m.motorStepCommandInMsg.subscribeTo(cmd)
            motors.append(m)
        stop_ns = gk.sec2nano(stop)
    else:
        sim = SimulationBaseClass.SimBaseClass()
        sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", int(round(period * 1e9))))
        cmd = messaging.MotorStepCommandMsg().write(
            messaging.MotorStepCommandMsgPayload(stepsCommanded=n))
        module = gkbStepperMotor if kind == "gimbalkit_bsk" else bskStepperMotor
        motors = []
        for _ in range(2):
            m = module.StepperMotor()
            m.setStepAngle(angle)
            m.setStepTime(step_time)
            m.motorStepCommandInMsg.subscribeTo(cmd)
            motors.append(m)
        stop_ns = int(round(stop * 1e9))
    if with_motors:
        for m in motors:
            sim.AddModelToTask("t", m)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(stop_ns)
    start = time.perf_counter()
    sim.ExecuteSimulation()
    seconds = time.perf_counter() - start
    return seconds, (sim, motors, cmd)


# ---- Spacecraft + one effector alone, its input written once from Python ------------------------

ALONE_STOP_S = 20.0  # [s] 2000 dynamics steps of 0.01 s
ALONE_SEGMENTS = 16  # one-second rotations of 0.5 deg, back to back from t = 0 (jumps on the grid)


def alone_profile():
    """The gimbalkit_bsk profile payload of ALONE_SEGMENTS segments (made by gimbalkit's core)."""
    segs, dcm = [], np.eye(3)
    for k in range(ALONE_SEGMENTS):
        axis = [1.0, 0.0, 0.0] if k % 2 == 0 else [0.0, 1.0, 0.0]
        segs.append(gk.RotationSegment(float(k), float(k + 1), dcm, axis, math.radians(0.5)))
        dcm = np.asarray(gk.principalRotationToDcm(axis, math.radians(0.5))) @ dcm
    g = gk.makePrescribedProfile(segs, 0, int(round(ALONE_STOP_S * 1e9)), np.eye(3))
    p = gkbMessaging.PrescribedRotationProfileMsgPayload()
    p.validFrom, p.validUntil, p.numSegments = g.validFrom, g.validUntil, g.numSegments
    p.sigma_PM_start = list(g.sigma_PM_start)
    for k in range(g.numSegments):
        seg, gs = gkbMessaging.PrescribedRotationSegmentPayload(), g.segments[k]
        seg.t0, seg.tf, seg.phiRef = gs.t0, gs.tf, gs.phiRef
        seg.sigma_P0M, seg.axis_P = list(gs.sigma_P0M), list(gs.axis_P)
        gkbExact.setProfileSegment(p, k, seg)
    return p


def effector_alone_seconds(kind):
    """Seconds of one ExecuteSimulation over ALONE_STOP_S of a Spacecraft (RK4, 0.01 s) carrying
    one effector: "basilisk" (prescribedMotionStateEffector, a rotation sample written once),
    "exact" (ExactPrescribedMotionStateEffector on alone_profile()), "split" (the same with
    svIntegratorSplitRK4), or "none" (the hub alone, Basilisk's hub-only fast path)."""
    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("dyn", int(round(0.01 * 1e9))))
    sc = spacecraft.Spacecraft()
    sc.hub.mHub = 800.0
    sc.hub.IHubPntBc_B = np.diag([900.0, 800.0, 600.0])
    sc.hub.omega_BN_BInit = np.array([0.01, -0.02, 0.015])
    keep = []
    if kind != "none":
        if kind == "basilisk":
            eff = prescribedMotionStateEffector.PrescribedMotionStateEffector()
            rot = messaging.PrescribedRotationMsgPayload()
            rot.omega_PM_P = [0.001, 0.002, 0.0]
            msg = messaging.PrescribedRotationMsg().write(rot)
            eff.prescribedRotationInMsg.subscribeTo(msg)
        else:
            eff = gkbExact.ExactPrescribedMotionStateEffector()
            msg = gkbMessaging.PrescribedRotationProfileMsg().write(alone_profile())
            eff.prescribedRotationProfileInMsg.subscribeTo(msg)
        eff.setMass(50.0)
        eff.setIPntPc_P(np.diag([10.0, 9.0, 5.0]))
        eff.setR_MB_B(np.array([0.3, -0.4, -1.0]))
        sc.addStateEffector(eff)
        keep += [eff, msg]
        if kind == "basilisk":
            sim.AddModelToTask("dyn", eff)  # it reads its input in UpdateState
        if kind == "split":
            sc.setIntegrator(gkbSplit.svIntegratorSplitRK4(sc))
    sim.AddModelToTask("dyn", sc)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(int(round(ALONE_STOP_S * 1e9)))
    start = time.perf_counter()
    sim.ExecuteSimulation()
    return time.perf_counter() - start, keep


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="16 + 16 steps instead of 256 + 256")
    args = parser.parse_args()
    steps = [16, 16] if args.quick else [256, 256]
    cfg = parse_config({"command": {"steps": steps}})
    stop = stop_time(cfg)
    prof_updates = round(stop / cfg.simulation.profiler_step_s) + 1
    dyn_updates = round(stop / cfg.simulation.dynamics_step_s) + 1
    out_samples = round(stop / cfg.simulation.output_step_s) + 1
    r = args.repeats

    print(f"# {platform.machine()}, Python {platform.python_version()}, load average "
          f"{os.getloadavg()[0]:.2f}, best of {r}; {steps[0]} + {steps[1]} steps, {stop:.0f} s "
          "simulated")

    # ---- the full scenario, side by side ----
    def gk_full():
        res = run_scenario(cfg, None, plots=False)
        return res.wall_time_s, res.data

    def bsk_full(profiler_step_s, **kw):
        def run():
            built = bsk_scenario.build(cfg, profiler_step_s=profiler_step_s, **kw)
            seconds = built.execute()
            return seconds, bsk_scenario.columns(built)
        return run

    exact = {"exact_effector": True}
    split = {"exact_effector": True, "split_integrator": True}
    runs = {}
    for _ in range(r):  # interleaved, so that a load change hits every case alike
        for name, fn in (("gimbalkit", gk_full), ("basilisk", bsk_full(None)),
                         ("basilisk_aligned", bsk_full(0.01)),
                         ("basilisk_exact", bsk_full(None, **exact)),
                         ("basilisk_exact_split", bsk_full(None, **split))):
            seconds, data = fn()
            if name not in runs or seconds < runs[name][0]:
                runs[name] = (seconds, data)
    t_gk = runs["gimbalkit"][0]
    print()
    print("| full scenario | wall [s] | ratio to gimbalkit | max drift H_N [kg m^2/s] | "
          "max drift P_N [kg m/s] |")
    print("|---|---|---|---|---|")
    rows = (("gimbalkit (exact coupling), profiler 0.1 s, dynamics 0.01 s", "gimbalkit"),
            ("Basilisk + gimbalkit_bsk, profiler 0.1 s, dynamics 0.01 s", "basilisk"),
            ("Basilisk + gimbalkit_bsk, profiler 0.01 s (sample-aligned)", "basilisk_aligned"),
            ("Basilisk + gimbalkit_bsk exact effector, profiler 0.1 s", "basilisk_exact"),
            ("Basilisk + gimbalkit_bsk exact effector + svIntegratorSplitRK4, profiler 0.1 s",
             "basilisk_exact_split"))
    for label, key in rows:
        seconds, data = runs[key]
        print(f"| {label} | {seconds:.3f} | {seconds / t_gk:.1f} | {drift(data, 'H_N'):.2e} | "
              f"{drift(data, 'P_N'):.2e} |")

    # ---- per-update costs from staged builds ----
    stages = ((), ("motors",), ("motors", "gimbal"), ("motors", "gimbal", "dynamics"),
              ("motors", "gimbal", "dynamics", "output"))
    gk_t = [best(r, lambda p=p: gk_staged(cfg, p))[0] for p in stages]
    bsk_t = [best(r, bsk_staged(cfg, p))[0] for p in stages]
    motors = {kind: (best(r, lambda k=kind: motor_pair_seconds(k, cfg, True))[0]
                     - best(r, lambda k=kind: motor_pair_seconds(k, cfg, False))[0])
              / (2 * prof_updates)
              for kind in ("gimbalkit", "gimbalkit_bsk", "basilisk")}

    def per(times, k, n):
        return (times[k] - times[k - 1]) / n * 1e6

    print()
    print("| per update [us] | gimbalkit | Basilisk (+ gimbalkit_bsk) | ratio |")
    print("|---|---|---|---|")
    lines = [
        ("empty tasks, per 10 ms tick", gk_t[0] / dyn_updates * 1e6,
         bsk_t[0] / dyn_updates * 1e6),
        ("StepController + 2 StepperMotors, per 0.1 s tick", per(gk_t, 1, prof_updates),
         per(bsk_t, 1, prof_updates)),
        ("one StepperMotor (command from Python): gimbalkit / gimbalkit_bsk",
         motors["gimbalkit"] * 1e6, motors["gimbalkit_bsk"] * 1e6),
        ("one StepperMotor: gimbalkit / Basilisk's stepperMotor",
         motors["gimbalkit"] * 1e6, motors["basilisk"] * 1e6),
        ("GimbalProfiler", per(gk_t, 2, prof_updates), per(bsk_t, 2, prof_updates)),
        ("dynamics per 10 ms step: SpacecraftHubDynamics / Spacecraft + effector",
         per(gk_t, 3, dyn_updates), per(bsk_t, 3, dyn_updates)),
        ("recording, per 0.1 s sample: 6 recorders / 5 recorders + momentum logger",
         per(gk_t, 4, out_samples), per(bsk_t, 4, out_samples)),
    ]
    for label, a, b in lines:
        print(f"| {label} | {a:.3f} | {b:.3f} | {b / a:.1f} |")
    print(f"| whole staged run [ms] | {gk_t[-1] * 1e3:.1f} | {bsk_t[-1] * 1e3:.1f} | "
          f"{bsk_t[-1] / gk_t[-1]:.1f} |")

    # ---- the exact effector's cost per dynamics step, against Basilisk's effector ----
    alone = {k: float("inf") for k in ("none", "basilisk", "exact", "split")}
    for _ in range(max(r, 5)):  # interleaved
        for kind in alone:
            alone[kind] = min(alone[kind], effector_alone_seconds(kind)[0])
    n_alone = round(ALONE_STOP_S / 0.01)
    print()
    print(f"| Spacecraft (RK4, 0.01 s) + one effector alone, {n_alone} steps: per step [us] | "
          "cost | ratio to Basilisk's effector |")
    print("|---|---|---|")
    for label, key in (("hub alone (no effector: Basilisk's hub-only path)", "none"),
                       ("Basilisk's PrescribedMotionStateEffector", "basilisk"),
                       ("ExactPrescribedMotionStateEffector", "exact"),
                       ("ExactPrescribedMotionStateEffector + svIntegratorSplitRK4", "split")):
        print(f"| {label} | {alone[key] / n_alone * 1e6:.2f} | "
              f"{alone[key] / alone['basilisk']:.2f} |")

    to_gimbal, to_dynamics = stages[2], stages[3]
    per_step = {}
    for name, kw in (("basilisk", {}), ("exact", exact), ("exact_split", split)):
        with_dyn = best(r, bsk_staged(cfg, to_dynamics, **kw))[0]
        without = best(r, bsk_staged(cfg, to_gimbal, **kw))[0]
        per_step[name] = (with_dyn - without) / dyn_updates * 1e6
    base = per_step["basilisk"]
    print()
    print("| in the scenario (staged): Spacecraft (RK4) + effector, per 10 ms step [us] | cost | "
          "ratio to Basilisk's effector |")
    print("|---|---|---|")
    for label, key in (("Basilisk's PrescribedMotionStateEffector", "basilisk"),
                       ("ExactPrescribedMotionStateEffector", "exact"),
                       ("ExactPrescribedMotionStateEffector + svIntegratorSplitRK4",
                        "exact_split")):
        print(f"| {label} | {per_step[key]:.2f} | {per_step[key] / base:.2f} |")


if __name__ == "__main__":
    main()
