"""Hub + prescribed-body dynamics costs (not a test).

Reports, as the best of several repeats of one C++ call:
  * the paper's Table 4-like maneuver (512 one-second bang-bang segments: 256 about the tip
    axis, then 256 about the tilt axis, 0.195 deg each) over 512 s at a 10 ms step with
    HubPropagator.propagate, in exact and in sampled coupling: whole run, cost per 10-ms step
    and per RK4 (sub-)step, and the relative momentum drifts of the run;
  * the SpacecraftHubDynamics module in the scheduler, per 10-ms tick: sampled mode with a
    constant PrescribedRotationMsg, and exact mode with a two-segment profile message;
  * the whole chain (StepController -> StepperMotor x2 -> GimbalProfiler, 0.1 s, ->
    SpacecraftHubDynamics, 10 ms) on the paper's maneuver, per 10-ms dynamics tick, side by side
    in one run (repeats interleaved): sequential step geodesic through the segment profile (the
    default before issue 14), sequential step geodesic through the gimbal motion profile, and
    both motors at once in table kinematics; the ratio simultaneous / sequential;
  * the tree (issue 13): HubPropagator with N = 1, 2, 4, 8, 16 prescribed bodies on smooth
    motions (bodies on the hub and chains up to depth 3), per RK4 step, and the least-squares
    slope per further body (issue 23's budget: 0.3 us per body per step), with the sources
    smooth, constant-rate, and at rest.

Usage: GIMBALKIT_BUILD_DIR=build/<dir> PYTHONPATH=python python benchmarks/bench_dynamics.py
       [--quick]
"""
import argparse
import math
import platform
import time

import numpy as np

import gimbalkit as gk


def spacecraft_config():
    cfg = gk.HubDynamicsConfig()
    cfg.hub.mHub = 800.0
    cfg.hub.IHubPntBc_B = np.diag([900.0, 800.0, 600.0])
    cfg.hub.r_BcB_B = [0.1, -0.05, 0.2]
    platform = gk.PrescribedBodyConfig()
    platform.mass = 50.0
    platform.IPntPc_P = np.diag([6.0, 5.0, 3.0])
    platform.r_PcP_P = [0.05, 0.02, 0.4]
    platform.r_MB_B = [0.3, -0.2, 1.1]
    platform.sigma_MB = [0.1, 0.2, -0.15]
    cfg.bodies = [platform]
    return cfg


def add_bodies(hub, cfg, table=None):
    """hub.config.dynamics = cfg, its bodies added with addPrescribedBody (each with table), so
    that body i has its ports hub.body(i)."""
    bodies = cfg.bodies
    cfg.bodies = []
    hub.config.dynamics = cfg
    for body in bodies:
        hub.addPrescribedBody(body, table)


def initial_state():
    return gk.HubState(r_BN_N=[100.0, -50.0, 20.0], v_BN_N=[1.0, 2.0, -0.5],
                       sigma_BN=[0.2, -0.1, 0.3], omega_BN_B=[0.01, -0.005, 0.02])


def table4_segments():
    dcm0 = gk.euler2ToDcm(1, 2, math.radians(25.0), 0.0)
    dcm, segs = dcm0, []
    step = math.radians(0.195)
    for i in range(512):
        axis = np.array([-1.0, 0.0, 0.0]) if i < 256 else np.array([0.0, 1.0, 0.0])
        segs.append(gk.RotationSegment(float(i), float(i + 1), dcm, axis, step))
        dcm = gk.principalRotationToDcm(axis, step) @ dcm
    return dcm0, segs


def drift(a, b):
    return float(np.linalg.norm(b - a) / np.linalg.norm(a))


def bench_maneuver(mode, repeats):
    dcm0, segs = table4_segments()
    src = gk.SegmentRotationSource(dcm0, segs)
    best, result = math.inf, None
    for _ in range(repeats):
        prop = gk.HubPropagator(spacecraft_config(), initial_state())
        o0 = prop.outputs(src)
        start = time.perf_counter()
        prop.propagate(512.0, 0.01, src, options=gk.IntegrationOptions(mode))
        seconds = time.perf_counter() - start
        o1 = prop.outputs(src)
        if seconds < best:
            best = seconds
            result = (prop.stats.rkSteps, drift(o0.P_N, o1.P_N), drift(o0.H_N, o1.H_N),
                      drift(o0.H_C_N, o1.H_C_N))
    return best, result


def module_sim(exact, seconds):
    sim = gk.SimBaseClass()
    sim.CreateNewProcess("dyn").addTask(sim.CreateNewTask("dynamics", 10_000_000))
    hub = gk.SpacecraftHubDynamics()
    add_bodies(hub, spacecraft_config())
    hub.config.r_BN_NInit = initial_state().r_BN_N
    hub.config.omega_BN_BInit = initial_state().omega_BN_B
    keep = []
    if exact:
        profile = gk.PrescribedRotationProfileMsgPayload()
        profile.validFrom, profile.validUntil = 0, gk.sec2nano(seconds)
        half = gk.sec2nano(seconds / 2)
        profile.numSegments = 2
        sigma1 = gk.dcmToMrp(gk.principalRotationToDcm([1.0, 0.0, 0.0], 0.01))
        profile.segments = [
            gk.PrescribedRotationSegmentPayload(t0=0, tf=half, axis_P=[1.0, 0.0, 0.0],
                                                phiRef=0.01),
            gk.PrescribedRotationSegmentPayload(t0=half, tf=2 * half, sigma_P0M=sigma1,
                                                axis_P=[0.0, 1.0, 0.0], phiRef=0.01)]
        msg = gk.PrescribedRotationProfileMsg().write(profile)
        hub.body(0).prescribedRotationProfileInMsg.subscribeTo(msg)
    else:
        hub.config.couplingMode = gk.CouplingMode.kSampled
        msg = gk.PrescribedRotationMsg().write(gk.PrescribedRotationMsgPayload(
            sigma_PM=[0.1, 0.0, 0.0], omega_PM_P=[0.01, 0.0, 0.0]))
        hub.body(0).prescribedRotationInMsg.subscribeTo(msg)
    keep.append(msg)
    sim.AddModelToTask("dynamics", hub)
    return sim, hub, keep


def bench_module(exact, seconds, repeats):
    best = math.inf
    for _ in range(repeats):
        sim, hub, _keep = module_sim(exact, seconds)
        sim.InitializeSimulation()
        sim.ConfigureStopTime(gk.sec2nano(seconds))
        start = time.perf_counter()
        sim.ExecuteSimulation()
        best = min(best, time.perf_counter() - start)
        if exact:
            assert hub.state.sampledFallbackSteps == 0
    return best / round(seconds / 0.01)


def chain_sim(kind, seconds):
    """kind: "sequential" (segment profile), "sequential-plan" (step geodesic through the gimbal
    motion profile) or "simultaneous" (table kinematics)."""
    table = gk.defaultTable()
    sim = gk.SimBaseClass()
    proc = sim.CreateNewProcess("p", 10)
    proc.addTask(sim.CreateNewTask("profiler", 100_000_000), 30)
    proc.addTask(sim.CreateNewTask("dynamics", 10_000_000), 20)
    ctrl = gk.StepController()
    ctrl.config.motor1Steps = ctrl.config.motor2Steps = 256
    if kind == "simultaneous":
        ctrl.config.order = gk.StepController.MotorOrder.kSimultaneous
    motors = []
    for k in range(2):
        m = gk.StepperMotor()
        m.config.stepAngle = math.radians(0.5)
        m.config.thetaDDotMax = math.radians(2.0)
        motors.append(m)
    motors[0].motorStepCommandInMsg.subscribeTo(ctrl.motor1StepCommandOutMsg)
    motors[1].motorStepCommandInMsg.subscribeTo(ctrl.motor2StepCommandOutMsg)
    ctrl.motor1ProfileInMsg.subscribeTo(motors[0].stepperMotorProfileOutMsg)
    ctrl.motor2ProfileInMsg.subscribeTo(motors[1].stepperMotorProfileOutMsg)
    prof = gk.GimbalProfiler()
    prof.config.table = table
    prof.config.profileHorizon = 0.11
    if kind == "simultaneous":
        prof.config.kinematics = gk.GimbalKinematics.kTable
    prof.motor1ProfileInMsg.subscribeTo(motors[0].stepperMotorProfileOutMsg)
    prof.motor2ProfileInMsg.subscribeTo(motors[1].stepperMotorProfileOutMsg)
    hub = gk.SpacecraftHubDynamics()
    add_bodies(hub, spacecraft_config(), table)
    platform = hub.body(0)
    platform.prescribedTranslationInMsg.subscribeTo(prof.prescribedTranslationOutMsg)
    if kind == "sequential":
        platform.prescribedRotationProfileInMsg.subscribeTo(prof.prescribedRotationProfileOutMsg)
    else:
        platform.gimbalMotionProfileInMsg.subscribeTo(prof.gimbalMotionProfileOutMsg)
    sim.AddModelToTask("profiler", ctrl, 40)
    sim.AddModelToTask("profiler", motors[0], 30)
    sim.AddModelToTask("profiler", motors[1], 29)
    sim.AddModelToTask("profiler", prof, 20)
    sim.AddModelToTask("dynamics", hub, 10)
    return sim, [ctrl, motors, prof, hub]


def bench_chains(seconds, repeats):
    kinds = ("sequential", "sequential-plan", "simultaneous")
    best = {k: math.inf for k in kinds}
    for _ in range(repeats):
        for kind in kinds:  # interleaved: the same load for each
            sim, _keep = chain_sim(kind, seconds)
            sim.InitializeSimulation()
            sim.ConfigureStopTime(gk.sec2nano(seconds))
            start = time.perf_counter()
            sim.ExecuteSimulation()
            best[kind] = min(best[kind], time.perf_counter() - start)
    ticks = round(seconds / 0.01)
    return {k: v / ticks for k, v in best.items()}


def tree_config(n):
    """Body 0 as in spacecraft_config, then bodies on the hub and on earlier bodies (depth <= 3)."""
    cfg = spacecraft_config()
    bodies, depth = [], [1]
    for i in range(1, n):
        b = gk.PrescribedBodyConfig()
        b.mass = 10.0 + i
        b.IPntPc_P = np.diag([2.0, 1.5, 1.0])
        b.r_PcP_P = [0.0, 0.1, 0.5]
        b.r_MB_B = [0.2 * i, -0.1, 0.8]
        b.sigma_MB = [0.05 * i, -0.1, 0.02]
        b.parent = i - 1 if depth[i - 1] < 3 and i % 2 == 0 else gk.kHub
        depth.append(1 if b.parent == gk.kHub else depth[b.parent] + 1)
        bodies.append(b)
    cfg.bodies = cfg.bodies + bodies
    return cfg


def tree_sources(n, kind="smooth"):
    """Smooth motions; "constant": each body held at a rotated attitude turning at a constant
    rate, the dynamics' own cost without the source's; "rest": the same attitudes at rest (a
    fixed body, a drive whose steps are done)."""
    out = []
    for i in range(n):
        if kind != "smooth":
            rate = [0.01, 0.02 * i, 0.0] if kind == "constant" else [0.0, 0.0, 0.0]
            out.append(gk.ConstantPrescribedSource(gk.PrescribedState(
                sigma_PM=[0.05 * i, 0.1, -0.02], omega_PM_P=rate)))
            continue
        sm = gk.SmoothMotionParams()
        sm.axis1, sm.amplitude1, sm.frequency1 = [1.0, 0.0, 0.0], 0.2 + 0.01 * i, 0.7 + 0.05 * i
        sm.axis2, sm.amplitude2, sm.frequency2 = [0.0, 1.0, 0.0], 0.1, 1.1
        out.append(gk.SmoothPrescribedSource(sm))
    return out


def bench_tree(counts, seconds, repeats, kind="smooth"):
    """Best time per RK4 step [s] for each body count (repeats interleaved)."""
    best = {n: math.inf for n in counts}
    steps = round(seconds / 0.01)
    for _ in range(repeats):
        for n in counts:
            sources = tree_sources(n, kind)
            prop = gk.HubPropagator(tree_config(n), initial_state())
            start = time.perf_counter()
            prop.propagate(seconds, 0.01, sources)
            best[n] = min(best[n], (time.perf_counter() - start) / steps)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats")
    args = parser.parse_args()
    repeats = 2 if args.quick else 5
    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}")
    steps = 51_200
    print("| case | whole 512-s run [ms] | per 10-ms step [us] | RK4 steps | per RK4 step [us] "
          "| drift P | drift H_N | drift H_C |")
    print("|---|---|---|---|---|---|---|---|")
    for name, mode in (("exact", gk.CouplingMode.kExact), ("sampled", gk.CouplingMode.kSampled)):
        seconds, (rk, dp, dh, dhc) = bench_maneuver(mode, repeats)
        print(f"| {name} | {seconds * 1e3:.1f} | {seconds / steps * 1e6:.2f} | {rk} | "
              f"{seconds / rk * 1e6:.2f} | {dp:.1e} | {dh:.1e} | {dhc:.1e} |")
    print()
    print("| module in the scheduler | per 10-ms tick [us] |")
    print("|---|---|")
    print(f"| sampled, constant PrescribedRotationMsg (100 s) | "
          f"{bench_module(False, 100.0, repeats) * 1e6:.2f} |")
    print(f"| exact, two-segment profile message (100 s) | "
          f"{bench_module(True, 100.0, repeats) * 1e6:.2f} |")
    print()
    chain_s = 100.0
    per = bench_chains(chain_s, repeats)
    print(f"| whole chain, paper's maneuver, first {chain_s:.0f} s | per 10-ms tick [us] |")
    print("|---|---|")
    for kind, label in (("sequential", "sequential, step geodesic, segment profile"),
                        ("sequential-plan", "sequential, step geodesic, gimbal motion profile"),
                        ("simultaneous", "simultaneous, table kinematics")):
        print(f"| {label} | {per[kind] * 1e6:.2f} |")
    print(f"| ratio simultaneous / sequential | {per['simultaneous'] / per['sequential']:.2f} |")
    print()
    counts = (1, 2, 4, 8, 16)
    kinds = ("smooth", "constant", "rest")
    per_kind = {kind: bench_tree(counts, 20.0, repeats, kind) for kind in kinds}
    print("| tree, N bodies, 20 s at 10 ms | per RK4 step, smooth motions [us] "
          "| per RK4 step, constant sources [us] | per RK4 step, bodies at rest [us] |")
    print("|---|---|---|---|")
    for n in counts:
        print(f"| N = {n} | " + " | ".join(f"{per_kind[k][n] * 1e6:.2f}" for k in kinds) + " |")
    x = np.array(counts, float)
    slopes = [np.polyfit(x, np.array([per_kind[k][n] for n in counts]), 1)[0] for k in kinds]
    print("| slope per further body | " + " | ".join(f"{v * 1e6:.3f}" for v in slopes) + " |")


if __name__ == "__main__":
    main()
