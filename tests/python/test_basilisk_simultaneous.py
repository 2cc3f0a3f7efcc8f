"""Both gimbal motors at once inside Basilisk (issue 14; docs/basilisk.md, "Both motors at once"):
gimbalkit_bsk's StepController.setMotorOrder("simultaneous"), GimbalProfiler.setKinematics("table")
and its gimbalMotionProfileOutMsg, and ExactPrescribedMotionStateEffector evaluating the table
kinematics at every stage of Basilisk's Spacecraft (the table shared through setGimbalTable).

- The paper's maneuver done simultaneously ends at the table's value at (128, 128) deg at t = 256 s
  and equals gimbalkit's own run of scenarios/gimbalThrusterPointingSimultaneous.toml within the
  round-off bound of docs/basilisk.md (n_steps eps scale) at every output time.
- Motors crossing table nodes while turning: the platform's velocity jumps there;
  svIntegratorSplitRK4 splits at the crossings and applies the hub's impulse the effector computes,
  so momentum is conserved to round-off and the run equals gimbalkit's (which applies the same
  impulse); without the impulse (or with Basilisk's RK4) the momentum drifts (figures asserted).
- The setters' errors and the fingerprint check.

Skipped when Basilisk or the extension is not installed (pip install '.[basilisk]' ./swig);
GIMBALKIT_REQUIRE_BASILISK=1 turns the skip into a failure (CI)."""
import copy
import math
from pathlib import Path

import numpy as np
import pytest
from basilisk_required import require_basilisk_and_extension

require_basilisk_and_extension()

import gimbalkit  # noqa: E402
from gimbalkit.config import load_config  # noqa: E402
from gimbalkit.scenario import run_scenario  # noqa: E402
from Basilisk.utilities import SimulationBaseClass  # noqa: E402
from gimbalkit_bsk import exactPrescribedMotionStateEffector as exact  # noqa: E402
from gimbalkit_bsk import (gimbalProfiler, stepController, stepperMotor,  # noqa: E402
                           svIntegratorSplitRK4)
from test_basilisk_dynamics import (EPS, FUZZED, config, drift,  # noqa: E402
                                    exchanged_momentum_scale, gimbalkit_run, max_norm, vec,
                                    _scenario)

ROOT = Path(__file__).resolve().parents[2]
SIMULTANEOUS_CONFIG = ROOT / "scenarios" / "gimbalThrusterPointingSimultaneous.toml"
OTHER_TABLE = ROOT / "tests" / "data" / "tables" / "nonuniform_grid.csv"

kTolClosedForm = 1e-12
HUB_STEMS = ("r_BN_N", "v_BN_N", "sigma_BN", "omega_BN_B", "P_N", "H_N")
GIMBAL_COLUMNS = ("motor1_theta_deg", "motor2_theta_deg", "tip_deg", "tilt_deg")
# Without the hub's impulse at the node crossings the momentum drifts by at least this fraction
# of the momentum the platform exchanges with the hub (measured: 1.5e-2 for H, 6.5e-2 for P).
kNoImpulseDriftRel = 1e-3

# Motors starting off the nodes of the default 2-degree table, both at once: 0.5-degree steps
# cross nodes 4 and 6 (motor 1) and 2 (motor 2) while turning.
CROSSING = {"motors": {"initial_angles_deg": [2.3, 3.65], "order": "simultaneous"},
            "gimbal": {"kinematics": "table"}, "command": {"steps": [9, -7]},
            "simulation": {"stop_time_s": 12.0}}
kCrossings = 3


def crossing_config(fuzzed=False):
    extra = copy.deepcopy(CROSSING)
    if fuzzed:
        base = copy.deepcopy(FUZZED)
        for section, body in extra.items():
            base.setdefault(section, {}).update(body)
        extra = base
    return config(0.01, profiler_step_s=0.1, output_step_s=0.1, extra=extra)


def hub_bound(ref, cfg, stem):
    """docs/basilisk.md's round-off bound n_steps eps scale; for the momenta of a hub starting at
    rest (total 0) the scale is what the platform exchanges with the hub."""
    h = cfg.simulation.dynamics_step_s
    n_steps = round(ref["time_s"][-1] / h)
    scale = max_norm(vec(ref, stem))
    if stem == "H_N":  # about N's origin: made of m r_CN x v_CN terms
        mass = cfg.hub.mass_kg + cfg.platform.mass_kg
        scale += mass * max_norm(vec(ref, "r_BN_N")) * max_norm(vec(ref, "v_BN_N"))
    if stem in ("H_N", "P_N"):
        scale = max(scale, exchanged_momentum_scale(ref, cfg)[0 if stem == "H_N" else 1])
    return n_steps * EPS * scale


def run_basilisk(cfg, *, integrator="split", apply_jumps=True):
    """The scenario with the exact effector; integrator "split" (svIntegratorSplitRK4) or "rk4"
    (Basilisk's). Returns the columns, the built simulation and the integrator (or None)."""
    built = _scenario().build(cfg, exact_effector=True)
    integ = None
    if integrator == "split":
        integ = svIntegratorSplitRK4.svIntegratorSplitRK4(built.modules["spacecraft"])
        integ.setApplyVelocityJumps(apply_jumps)
        built.modules["spacecraft"].setIntegrator(integ)
    built.execute()
    return _scenario().columns(built), built, integ


# ---- the paper's maneuver, both motors at once -----------------------------------------------

@pytest.fixture(scope="module")
def paper_runs():
    cfg = load_config(SIMULTANEOUS_CONFIG)
    bsk, built, integ = run_basilisk(cfg)
    ref = run_scenario(cfg, None, plots=False).data
    return cfg, bsk, built, ref


def test_papers_maneuver_together_ends_at_the_tables_128_128_at_256_s(paper_runs):
    cfg, bsk, _, _ = paper_runs
    t = bsk["time_s"]
    k = int(np.argmin(np.abs(t - 256.0)))
    assert t[k] == pytest.approx(256.0, abs=1e-9)
    assert bsk["motor1_theta_deg"][k] == pytest.approx(128.0, abs=kTolClosedForm)
    assert bsk["motor2_theta_deg"][k] == pytest.approx(128.0, abs=kTolClosedForm)
    moving = t[bsk["omega_PM_P_1"] != 0.0]
    assert moving[-1] < 256.0 and moving[0] < 1.0  # both motors from the start, done by 256 s
    sigma = gimbalkit.defaultTable().mrp(math.radians(128.0), math.radians(128.0))
    for i in range(3):
        assert bsk[f"sigma_PM_{i + 1}"][k] == pytest.approx(sigma[i], abs=kTolClosedForm)
    assert np.max(np.abs(bsk["tilt_deg"])) < 1.0  # the simultaneous path (Fig. 9a), not 29.9 deg


def test_papers_maneuver_together_equals_gimbalkits_run(paper_runs):
    cfg, bsk, _, ref = paper_runs
    np.testing.assert_array_equal(bsk["time_s"], ref["time_s"])
    h = cfg.simulation.dynamics_step_s
    for stem in HUB_STEMS:
        err = max_norm(vec(bsk, stem) - vec(ref, stem))
        bound = hub_bound(ref, cfg, stem)
        assert err <= bound, f"{stem}: {err:.3e} > {bound:.3e}"
    for name in GIMBAL_COLUMNS:  # the same cores: bit for bit
        np.testing.assert_array_equal(bsk[name], ref[name], err_msg=name)
    n_steps = round(ref["time_s"][-1] / h)
    scale_H, scale_P = exchanged_momentum_scale(ref, cfg)
    assert scale_H > 1e-3  # the hub turns: the drift test can fail
    assert drift(bsk, "H_N") <= n_steps * EPS * scale_H
    assert drift(bsk, "P_N") <= n_steps * EPS * scale_P


# The effector's motor torques come from its mount reaction at the step's last RK4 stage (left
# limit), gimbalkit's from the state at the output time (right limit): away from the instants
# where the acceleration jumps they agree to round-off (measured 1.7e-15 of the 0.065 N m peak);
# at a jump they are the two one-sided values.
kTolTorqueRel = 1e-12


def test_motor_torques_match_gimbalkits_away_from_the_jumps(paper_runs):
    _, bsk, built, ref = paper_runs
    mount = built.recorders["mount"]
    tau = [np.asarray(mount.motor1Torque), np.asarray(mount.motor2Torque)]
    power, joint = np.asarray(mount.motorPower), np.asarray(mount.jointPower)
    assert len(tau[0]) == len(ref["time_s"])
    peak = np.max(np.abs(joint))
    assert peak > 0.0
    assert np.max(np.abs(power - joint)) <= kTolClosedForm * peak  # tau1 w1 + tau2 w2 = L . w
    t = ref["time_s"]
    smooth = np.abs(t / 0.5 - np.round(t / 0.5)) > 1e-6  # steps of 1 s: jumps every 0.5 s
    for k in (1, 2):
        theirs = ref[f"motor{k}_torque_Nm"]
        scale = np.max(np.abs(theirs))
        assert scale > 0.0
        assert np.max(np.abs(tau[k - 1][smooth] - theirs[smooth])) <= kTolTorqueRel * scale


# ---- node crossings while turning: the hub's impulse -------------------------------------------

def test_crossings_are_split_and_the_impulse_conserves_momentum():
    cfg = crossing_config()
    ref = gimbalkit_run(cfg)
    bsk, built, integ = run_basilisk(cfg)
    assert integ.getVelocityJumpCount() == kCrossings
    assert built.modules["effector"].getVelocityJumpCount() == kCrossings
    n_steps = round(cfg.simulation.stop_time_s / 0.01)
    scale_H, scale_P = exchanged_momentum_scale(ref, cfg)
    assert drift(bsk, "H_N") <= n_steps * EPS * scale_H
    assert drift(bsk, "P_N") <= n_steps * EPS * scale_P
    for stem in HUB_STEMS:
        err = max_norm(vec(bsk, stem) - vec(ref, stem))
        assert err <= hub_bound(ref, cfg, stem), f"{stem}: {err:.3e}"


def test_without_the_impulse_the_momentum_drifts():
    cfg = crossing_config()
    ref = gimbalkit_run(cfg)
    scale_H, scale_P = exchanged_momentum_scale(ref, cfg)
    for kw in ({"apply_jumps": False}, {"integrator": "rk4"}):
        bsk, _, integ = run_basilisk(cfg, **kw)
        if integ is not None:
            assert integ.getVelocityJumpCount() == 0
        assert drift(bsk, "H_N") > kNoImpulseDriftRel * scale_H, kw
        assert drift(bsk, "P_N") > kNoImpulseDriftRel * scale_P, kw


def test_cubic_table_crosses_nodes_without_velocity_jumps_and_equals_gimbalkits_run():
    # The crossing run on the cubic interpolation (issue 22): no velocity jump to split at or
    # to apply, momentum conserved all the same, and the same run as gimbalkit's.
    extra = copy.deepcopy(CROSSING)
    extra["gimbal"]["interpolation"] = "cubic"
    cfg = config(0.01, profiler_step_s=0.1, output_step_s=0.1, extra=extra)
    ref = gimbalkit_run(cfg)
    bsk, built, integ = run_basilisk(cfg)
    assert integ.getVelocityJumpCount() == 0
    assert built.modules["effector"].getVelocityJumpCount() == 0
    cubic = gimbalkit.defaultTable().withInterpolation(gimbalkit.TableInterpolation.kCubic)
    assert built.modules["gimbal"].getTable().getFingerprint() == \
        gimbalkit.tableFingerprint(cubic)
    for stem in HUB_STEMS:
        err = max_norm(vec(bsk, stem) - vec(ref, stem))
        assert err <= hub_bound(ref, cfg, stem), f"{stem}: {err:.3e}"
    slerp = gimbalkit_run(crossing_config())
    assert max_norm(vec(ref, "omega_BN_B") - vec(slerp, "omega_BN_B")) > 0.0


def test_crossings_with_fuzzed_frames_equal_gimbalkits_run_at_every_output_time():
    cfg = crossing_config(fuzzed=True)
    ref = gimbalkit_run(cfg)
    bsk, _, integ = run_basilisk(cfg)
    assert integ.getVelocityJumpCount() == kCrossings
    np.testing.assert_array_equal(bsk["time_s"], ref["time_s"])
    for stem in HUB_STEMS:
        err = max_norm(vec(bsk, stem) - vec(ref, stem))
        bound = hub_bound(ref, cfg, stem)
        assert err <= bound, f"{stem}: {err:.3e} > {bound:.3e}"


# ---- setters, sharing and errors -----------------------------------------------------------

def test_set_kinematics_and_motor_order():
    gimbal = gimbalProfiler.GimbalProfiler()
    assert gimbal.getKinematics() == "step_geodesic"
    gimbal.setKinematics("table")
    assert gimbal.getKinematics() == "table"
    with pytest.raises(ValueError, match=r'kinematics must be "step_geodesic" or "table", '
                                         r'got "geodesic"'):
        gimbal.setKinematics("geodesic")
    controller = stepController.StepController()
    assert controller.getMotorOrder() == [1, 2]
    controller.setMotorOrder("simultaneous")
    assert controller.getMotorOrder() == "simultaneous"
    controller.setMotorOrder([2, 1])
    assert controller.getMotorOrder() == [2, 1] and controller.getFirstMotor() == 2
    controller.setMotorOrder("1,2")
    assert controller.getMotorOrder() == [1, 2]
    for bad in ("both", [1, 1], [1, 2, 3], (2.0, 1.0), 12):
        with pytest.raises(ValueError, match=r'motorOrder must be "simultaneous", \[1, 2\] or '
                                             r'\[2, 1\]'):
            controller.setMotorOrder(bad)


def test_the_table_is_shared_not_copied():
    gimbal = gimbalProfiler.GimbalProfiler()
    assert not gimbal.getTable().isSet()
    gimbal.setTableFile(gimbalkit.defaultTablePath())
    handle = gimbal.getTable()
    held = handle.getUseCount()  # the profiler and this handle
    eff = exact.ExactPrescribedMotionStateEffector()
    eff.setGimbalTable(handle)
    assert handle.getUseCount() == held + 1
    assert eff.getGimbalTable().getFingerprint() == handle.getFingerprint() != 0
    assert handle.getFingerprint() == gimbalkit.tableFingerprint(gimbalkit.defaultTable())
    with pytest.raises(ValueError, match="setGimbalTable: the handle holds no table"):
        eff.setGimbalTable(gimbalProfiler.GimbalTable())


def small_chain(*, kinematics="table", table=None, effector_table="same"):
    """Controller (simultaneous, 3 + 3 steps), two motors, profiler and a spacecraft with the
    exact effector on the gimbal motion profile; initialised (errors of Reset raise here)."""
    from Basilisk.simulation import spacecraft

    sim = SimulationBaseClass.SimBaseClass()
    proc = sim.CreateNewProcess("p", 10)
    proc.addTask(sim.CreateNewTask("prof", round(0.1e9)), 30)
    proc.addTask(sim.CreateNewTask("dyn", round(0.01e9)), 20)
    controller = stepController.StepController()
    controller.setMotorOrder("simultaneous")
    controller.setMotorSteps(3, 3)
    motors = []
    for k in (0, 1):
        m = stepperMotor.StepperMotor()
        m.ModelTag = f"motor{k + 1}"
        m.setStepAngle(math.radians(0.5))
        m.setStepTime(1.0)
        m.setThetaInit(math.radians(20.3))
        m.motorStepCommandInMsg.subscribeTo(getattr(controller, f"motor{k + 1}StepCommandOutMsg"))
        getattr(controller, f"motor{k + 1}ProfileInMsg").subscribeTo(m.stepperMotorProfileOutMsg)
        motors.append(m)
    gimbal = gimbalProfiler.GimbalProfiler()
    gimbal.ModelTag = "gimbal"
    gimbal.setTableFile(str(table or gimbalkit.defaultTablePath()))
    gimbal.setKinematics(kinematics)
    gimbal.setProfileHorizon(0.1)
    gimbal.motor1ProfileInMsg.subscribeTo(motors[0].stepperMotorProfileOutMsg)
    gimbal.motor2ProfileInMsg.subscribeTo(motors[1].stepperMotorProfileOutMsg)
    sc = spacecraft.Spacecraft()
    eff = exact.ExactPrescribedMotionStateEffector()
    eff.ModelTag = "platform"
    eff.setMass(50.0)
    if effector_table == "same":
        eff.setGimbalTable(gimbal.getTable())
    elif effector_table is not None:
        other = gimbalProfiler.GimbalProfiler()
        other.setTableFile(str(effector_table))
        eff.setGimbalTable(other.getTable())
    eff.gimbalMotionProfileInMsg.subscribeTo(gimbal.gimbalMotionProfileOutMsg)
    sc.addStateEffector(eff)
    sim.AddModelToTask("prof", controller, 40)
    sim.AddModelToTask("prof", motors[0], 30)
    sim.AddModelToTask("prof", motors[1], 29)
    sim.AddModelToTask("prof", gimbal, 20)
    sim.AddModelToTask("dyn", sc, 20)
    keep = (controller, motors, gimbal, sc, eff)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(round(3.5e9))
    return sim, keep


def test_simultaneous_with_the_step_geodesic_raises_the_standalone_error():
    sim, keep = small_chain(kinematics="step_geodesic")
    with pytest.raises(RuntimeError, match=r"supports sequential actuation only.*"
                                           r"config.kinematics = kTable"):
        sim.ExecuteSimulation()


def test_a_connected_gimbal_profile_needs_the_table():
    with pytest.raises(RuntimeError, match=r'"platform".gimbalMotionProfileInMsg is connected but '
                                           r"no gimbal table is set"):
        small_chain(effector_table=None)


def test_another_table_is_refused_naming_both_fingerprints():
    with pytest.raises(RuntimeError, match=r"gimbalMotionProfileInMsg: the profiler's table "
                                           r"\(fingerprint \d+\) is not the gimbal table set "
                                           r"here \(.*nonuniform_grid.csv, fingerprint \d+\)"):
        sim, keep = small_chain(effector_table=OTHER_TABLE)
        sim.ExecuteSimulation()


def test_the_small_chain_runs_both_motors_at_once():
    sim, (controller, motors, gimbal, sc, eff) = small_chain()
    sim.ExecuteSimulation()
    profile = gimbal.gimbalMotionProfileOutMsg.read()
    assert profile.kinematics == 1
    assert profile.tableFingerprint == gimbal.getTable().getFingerprint()
    theta = [m.stepperMotorOutMsg.read().theta for m in motors]
    assert theta == pytest.approx([math.radians(21.8)] * 2, abs=kTolClosedForm)
