"""gimbalkit_bsk's ExactPrescribedMotionStateEffector and svIntegratorSplitRK4 inside Basilisk's own
Spacecraft (docs/basilisk.md, "Exact coupling inside Basilisk"):

- at the paper's rates (profiler 0.1 s, dynamics 0.01 s) the momenta are conserved to round-off and
  the states equal gimbalkit.scenario's at every output time (Basilisk's effector drifts there);
- off the step grid Basilisk's RK4 loses order with any effector, svIntegratorSplitRK4 restores
  error / 16 per halving of h; RKF45 runs;
- a platform at rest is bit for bit Basilisk's effector holding the same mass;
- the effector before or after the spacecraft in the task, or in no task: identical results;
- a profile that does not cover a step, and bad setter values, are refused with clear errors.

Skipped when Basilisk or the extension is not installed (pip install '.[basilisk]' ./swig);
GIMBALKIT_REQUIRE_BASILISK=1 turns the skip into a failure (CI)."""
import math

import numpy as np
import pytest
from basilisk_required import require_basilisk_and_extension

require_basilisk_and_extension()

import gimbalkit  # noqa: E402
from Basilisk.simulation import prescribedMotionStateEffector, spacecraft  # noqa: E402
from Basilisk.simulation import svIntegrators  # noqa: E402
from Basilisk.utilities import SimulationBaseClass  # noqa: E402
from gimbalkit_bsk import exactPrescribedMotionStateEffector as exact  # noqa: E402
from gimbalkit_bsk import messaging, svIntegratorSplitRK4  # noqa: E402
from test_basilisk_dynamics import (EPS, FUZZED, SHORT,  # noqa: E402
                                    assert_only_exact_conserves_momentum, config, gimbalkit_run,
                                    max_norm, round_off_bound, vec, _scenario)

# Convergence: RK4 split at every jump has order 4 (error / 16 per halving of h); the ratio
# must be at least this. Without splitting, a jump inside a step costs orders: the observed
# order over the three halvings stays below kLostOrderMax (how much each halving gains depends on
# where the jumps fall in the steps), and the error stays kLostOrderFactor above the split one.
kOrder4Ratio = 12.0
kLostOrderMax = 2.0
kLostOrderFactor = 100.0

# RKF45 with tolerances 1e-10 (abs and rel): its final state within this of the reference.
kRkf45StateTol = 1e-7


def run_basilisk(built):
    built.execute()
    return _scenario().columns(built)


def scenario_columns(cfg, **kw):
    return run_basilisk(_scenario().build(cfg, **kw))


# ---- the paper's maneuver, profiler 0.1 s and dynamics 0.01 s --------------------------------

def test_at_the_papers_rates_the_exact_effector_conserves_momentum():
    cfg = config(0.01, profiler_step_s=0.1, output_step_s=0.1, extra=SHORT)
    exact_run = scenario_columns(cfg, exact_effector=True)
    basilisk_run = scenario_columns(cfg)
    # The same chain with Basilisk's effector holding the stale samples.
    assert_only_exact_conserves_momentum(exact_run, basilisk_run, cfg)


def test_exact_effector_matches_gimbalkit_scenario_at_every_output_time():
    # Fuzzed frames, profiler 0.1 s, dynamics 0.01 s (Basilisk's effector matches only with the
    # profiler at the dynamics step): the same ODE at the same stage times as gimbalkit's hub.
    cfg = config(0.01, profiler_step_s=0.1, output_step_s=0.1, extra=FUZZED)
    ref = gimbalkit_run(cfg)
    bsk = scenario_columns(cfg, exact_effector=True)
    assert len(bsk["time_s"]) == len(ref["time_s"])
    np.testing.assert_array_equal(bsk["time_s"], ref["time_s"])
    for stem in ("r_BN_N", "v_BN_N", "sigma_BN", "omega_BN_B", "P_N", "H_N"):
        err = max_norm(vec(bsk, stem) - vec(ref, stem))
        bound = round_off_bound(ref, cfg, stem)
        assert err <= bound, f"{stem}: {err:.3e} > {bound:.3e}"


# The effector's reported prescribed state against the gimbal's own sample at each tick: the
# profile crossed the bridge (gimbalkit -> Basilisk payload -> gimbalkit) intact.
kTolBridgedState = 1e-12


def test_effector_reports_the_gimbals_state_at_every_tick():
    cfg = config(0.01, profiler_step_s=0.1, output_step_s=0.1, extra=FUZZED)
    built = _scenario().build(cfg, exact_effector=True)
    eff, gimbal = built.modules["effector"], built.modules["gimbal"]
    ours = eff.prescribedRotationOutMsg.recorder()
    theirs = gimbal.prescribedRotationOutMsg.recorder()
    built.sim.AddModelToTask("outputTask", ours)
    built.sim.AddModelToTask("outputTask", theirs)
    built.execute()
    for field in ("sigma_PM", "omega_PM_P", "omegaPrime_PM_P"):
        a, b = np.asarray(getattr(ours, field)), np.asarray(getattr(theirs, field))
        assert a.shape == b.shape and len(a) > 100
        scale = max(np.abs(b).max(), EPS)
        assert np.abs(a - b).max() <= kTolBridgedState * scale, field


def test_split_integrator_takes_rk4_steps_when_the_jumps_lie_on_the_grid():
    cfg = config(0.01, profiler_step_s=0.1, output_step_s=0.1, extra=SHORT)
    built = _scenario().build(cfg, exact_effector=True, split_integrator=True)
    split = run_basilisk(built)
    plain = scenario_columns(cfg, exact_effector=True)
    for name in plain:
        np.testing.assert_array_equal(split[name], plain[name], err_msg=name)


# ---- a Basilisk spacecraft with the effector fed by a profile written from Python ----------

T0_OFF_GRID = 0.0371  # [s] first segment start
SEGMENT_TIME = 0.77  # [s]
SEGMENT_ANGLE = 0.4  # [rad]
AXES = ([1.0, 0.0, 0.0], [0.0, 0.6, 0.8], [-0.48, 0.6, 0.64], [0.0, 0.0, 1.0])
STOP_OFF_GRID = 3.5  # [s]
DCM_P0M = np.asarray(gimbalkit.mrpToDcm([0.1, -0.05, 0.2]))


def off_grid_profile(valid_until_s=STOP_OFF_GRID, t0=T0_OFF_GRID):
    """Four back-to-back segments whose starts, switches and ends all fall inside steps."""
    segs, dcm = [], DCM_P0M
    for k, axis in enumerate(AXES):
        start = t0 + k * SEGMENT_TIME
        segs.append(gimbalkit.RotationSegment(start, start + SEGMENT_TIME, dcm, axis,
                                              SEGMENT_ANGLE * (-1) ** k))
        dcm = np.asarray(gimbalkit.principalRotationToDcm(axis, SEGMENT_ANGLE * (-1) ** k)) @ dcm
    return to_bsk_profile(gimbalkit.makePrescribedProfile(segs, 0, round(valid_until_s * 1e9),
                                                          DCM_P0M))


def to_bsk_profile(g):
    """gimbalkit's payload as the extension's Basilisk payload, field by field."""
    p = messaging.PrescribedRotationProfileMsgPayload()
    p.validFrom, p.validUntil, p.numSegments = g.validFrom, g.validUntil, g.numSegments
    p.sigma_PM_start = list(g.sigma_PM_start)
    for k in range(g.numSegments):
        s, gs = messaging.PrescribedRotationSegmentPayload(), g.segments[k]
        s.t0, s.tf, s.phiRef = gs.t0, gs.tf, gs.phiRef
        s.sigma_P0M, s.axis_P = list(gs.sigma_P0M), list(gs.axis_P)
        exact.setProfileSegment(p, k, s)
    return p


def spacecraft_with(effector, h, stop_s, *, integrator=None, effector_priority=10,
                    in_task=True, log_step=None):
    """Fuzzed hub (spinning, moving, tilted, products of inertia) carrying `effector`."""
    sim = SimulationBaseClass.SimBaseClass()
    proc = sim.CreateNewProcess("p", 10)
    proc.addTask(sim.CreateNewTask("dyn", round(h * 1e9)), 20)
    sc = spacecraft.Spacecraft()
    sc.ModelTag = "sc"
    sc.hub.mHub = 800.0
    sc.hub.IHubPntBc_B = np.array([[900.0, 10.0, -5.0], [10.0, 800.0, 3.0], [-5.0, 3.0, 600.0]])
    sc.hub.r_BcB_B = np.array([0.05, -0.02, 0.1])
    sc.hub.sigma_BNInit = np.array([0.1, -0.2, 0.3])
    sc.hub.omega_BN_BInit = np.array([0.01, -0.02, 0.015])
    sc.hub.r_CN_NInit = np.array([100.0, -50.0, 20.0])
    sc.hub.v_CN_NInit = np.array([1.0, 2.0, -0.5])
    effector.ModelTag = "platform"
    effector.setMass(50.0)
    effector.setIPntPc_P(np.array([[10.0, 0.5, 0.2], [0.5, 9.0, -0.3], [0.2, -0.3, 5.0]]))
    effector.setR_PcP_P(np.array([0.05, 0.1, 0.3]))
    effector.setR_MB_B(np.array([0.3, -0.4, -1.0]))
    effector.setSigma_MB(np.array([0.2, 0.1, -0.3]))
    sc.addStateEffector(effector)
    integ = None
    if integrator is not None:
        integ = integrator(sc)
        sc.setIntegrator(integ)
    sim.AddModelToTask("dyn", sc, 20)
    if in_task:
        sim.AddModelToTask("dyn", effector, effector_priority)
    log = sc.logger(["totOrbAngMomPntN_N", "totRotAngMomPntC_N"], round((log_step or h) * 1e9))
    state = sc.scStateOutMsg.recorder(round((log_step or h) * 1e9))
    sim.AddModelToTask("dyn", log, 5)
    sim.AddModelToTask("dyn", state, 5)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(round(stop_s * 1e9))
    return sim, sc, log, state, integ


def exact_effector(profile):
    eff = exact.ExactPrescribedMotionStateEffector()
    msg = messaging.PrescribedRotationProfileMsg().write(profile)
    eff.prescribedRotationProfileInMsg.subscribeTo(msg)
    return eff, msg


def final_state(state):
    return np.concatenate([np.asarray(state.sigma_BN)[-1], np.asarray(state.omega_BN_B)[-1],
                           np.asarray(state.r_BN_N)[-1], np.asarray(state.v_BN_N)[-1]])


def run_off_grid(h, integrator):
    eff, msg = exact_effector(off_grid_profile())
    sim, sc, log, state, integ = spacecraft_with(eff, h, STOP_OFF_GRID, integrator=integrator,
                                                 log_step=0.1)
    sim.ExecuteSimulation()
    return final_state(state), log, integ


STEPS = (0.1, 0.05, 0.025, 0.0125)
H_REF = 0.0125 / 16


@pytest.fixture(scope="module")
def off_grid_reference():
    return run_off_grid(H_REF, svIntegratorSplitRK4.svIntegratorSplitRK4)[0]


def error_ratios(reference, integrator):
    errors = [np.abs(run_off_grid(h, integrator)[0] - reference).max() for h in STEPS]
    return errors, [a / b for a, b in zip(errors, errors[1:])]


def test_off_the_grid_split_rk4_restores_fourth_order(off_grid_reference):
    errors, ratios = error_ratios(off_grid_reference, svIntegratorSplitRK4.svIntegratorSplitRK4)
    assert all(r >= kOrder4Ratio for r in ratios), f"errors {errors}, ratios {ratios}"


def test_off_the_grid_basilisk_rk4_loses_order(off_grid_reference):
    errors, ratios = error_ratios(off_grid_reference, None)
    order = math.log2(errors[0] / errors[-1]) / (len(STEPS) - 1)
    assert order < kLostOrderMax, f"errors {errors}, ratios {ratios}"
    split, _ = error_ratios(off_grid_reference, svIntegratorSplitRK4.svIntegratorSplitRK4)
    assert all(e > kLostOrderFactor * s for e, s in zip(errors, split)), (errors, split)


def test_split_integrator_splits_at_every_jump_inside_a_step():
    h = 0.1
    _, _, integ = run_off_grid(h, svIntegratorSplitRK4.svIntegratorSplitRK4)
    # Starts, switches and ends (a shared end once), all strictly inside steps, never two in one.
    jumps = sorted({round(T0_OFF_GRID + k * SEGMENT_TIME / 2, 9) for k in range(2 * len(AXES) + 1)})
    steps_with_jump = {math.floor(t / h) for t in jumps}
    assert len(steps_with_jump) == len(jumps) and all(t % h > 1e-6 for t in jumps)
    n_steps = round(STOP_OFF_GRID / h)
    assert integ.getSplitStepCount() == len(jumps)
    # The spacecraft also integrates a zero-length step at t = 0 (its first tick).
    assert integ.getSubstepCount() == n_steps + 1 + len(jumps)


def test_rkf45_runs_with_the_exact_effector(off_grid_reference):
    def rkf45(sc):
        integ = svIntegrators.svIntegratorRKF45(sc)
        integ.absTol = 1e-10
        integ.relTol = 1e-10
        return integ

    final, log, _ = run_off_grid(0.1, rkf45)
    assert np.all(np.isfinite(final))
    assert np.abs(final - off_grid_reference).max() <= kRkf45StateTol


# ---- fixed platform, task order, errors ----------------------------------------------------

SIGMA_PM_FIXED = np.array([0.3, -0.1, 0.2])


def fixed_platform_run(effector, **kw):
    effector.setSigma_PM(SIGMA_PM_FIXED)
    sim, sc, log, state, _ = spacecraft_with(effector, 0.01, 2.0, **kw)
    sim.ExecuteSimulation()
    return (np.column_stack([np.asarray(state.sigma_BN), np.asarray(state.omega_BN_B),
                             np.asarray(state.r_BN_N), np.asarray(state.v_BN_N)]),
            np.asarray(log.totOrbAngMomPntN_N), np.asarray(log.totRotAngMomPntC_N))


def test_fixed_platform_is_bitwise_basilisks_effector():
    ours = fixed_platform_run(exact.ExactPrescribedMotionStateEffector())
    theirs = fixed_platform_run(prescribedMotionStateEffector.PrescribedMotionStateEffector())
    # Every hub state at every step, the orbital and the rotational angular momentum.
    for a, b in zip(ours, theirs):
        np.testing.assert_array_equal(a, b)


def test_effector_order_in_the_task_does_not_matter():
    runs = []
    for kw in ({"effector_priority": 10}, {"effector_priority": 30}, {"in_task": False}):
        eff, msg = exact_effector(off_grid_profile())
        sim, sc, log, state, _ = spacecraft_with(eff, 0.05, 1.0, **kw)
        sim.ExecuteSimulation()
        runs.append(np.column_stack([np.asarray(state.sigma_BN), np.asarray(state.omega_BN_B),
                                     np.asarray(log.totRotAngMomPntC_N)]))
    np.testing.assert_array_equal(runs[0], runs[1])
    np.testing.assert_array_equal(runs[0], runs[2])


def test_the_prescribed_state_is_evaluated_once_per_stage():
    # RK4 asks for 4 stages per step, the spacecraft for the mass properties, contributions and
    # derivatives at each and for the mass properties and momenta at the step end: the effector
    # evaluates the profile once per distinct stage time (the two midpoints share one), so 3 per
    # step, plus the step end when its double differs from the last stage's t0 + h.
    eff, msg = exact_effector(off_grid_profile())
    sim, *_ = spacecraft_with(eff, 0.05, 2.0)
    before = eff.getStageCount()
    sim.ExecuteSimulation()
    n_steps = round(2.0 / 0.05)  # plus the zero-length step at t = 0: one evaluation
    assert 3 * n_steps + 1 <= eff.getStageCount() - before <= 4 * n_steps + 1


def test_a_profile_rewritten_at_the_same_time_is_taken():
    # Basilisk runs a first update at t = 0 right after Reset: a profiler then rewrites the
    # profile it wrote in Reset with the same write time (here: at rest, then the motion). The
    # effector cached the first in registerStates; it must take the second at the first step
    # boundary, whatever the write time says.
    def run(rewrite):
        moving = off_grid_profile()
        rest = messaging.PrescribedRotationProfileMsgPayload()
        rest.validUntil = moving.validUntil
        rest.sigma_PM_start = list(moving.sigma_PM_start)
        eff, msg = exact_effector(rest if rewrite else moving)
        sim, sc, log, state, _ = spacecraft_with(eff, 0.05, 1.0)
        if rewrite:
            msg.write(moving, 0)
        sim.ExecuteSimulation()
        return final_state(state)

    np.testing.assert_array_equal(run(rewrite=True), run(rewrite=False))


def test_a_profile_that_does_not_cover_the_step_is_refused():
    eff, msg = exact_effector(off_grid_profile(valid_until_s=0.5))
    sim, *_ = spacecraft_with(eff, 0.1, 1.0)
    with pytest.raises(RuntimeError, match=r"outside the window \[0, 500000000\] ns"):
        sim.ExecuteSimulation()


def test_a_malformed_profile_is_refused_naming_the_input():
    profile = off_grid_profile()
    seg = exact.getProfileSegment(profile, 1)
    seg.t0 = seg.tf  # tf > t0 violated
    exact.setProfileSegment(profile, 1, seg)
    eff, msg = exact_effector(profile)
    with pytest.raises(RuntimeError, match=r"prescribedRotationProfileInMsg.*segment 1 must have "
                                           r"tf > t0"):
        spacecraft_with(eff, 0.1, 1.0)


@pytest.mark.parametrize("setter, value, expected", [
    ("setMass", 0.0, "mass must be finite and > 0"),
    ("setMass", float("nan"), "mass must be finite and > 0"),
    ("setIPntPc_P", np.diag([1.0, 1.0, 3.0]), "not physically possible"),
    ("setR_MB_B", np.array([0.0, float("nan"), 0.0]), "r_MB_B .m. must be finite"),
    ("setSigma_PM", np.array([float("inf"), 0.0, 0.0]), "sigma_PM must be finite"),
])
def test_bad_setter_values_raise_value_error(setter, value, expected):
    eff = exact.ExactPrescribedMotionStateEffector()
    with pytest.raises(ValueError, match=expected):
        getattr(eff, setter)(value)


def test_segment_index_out_of_range_raises():
    profile = messaging.PrescribedRotationProfileMsgPayload()
    with pytest.raises(ValueError, match=r"segment index k must be in \[0, 63\], got 64"):
        exact.getProfileSegment(profile, 64)


def test_mount_reaction_in_a_steady_spin():
    # Hub and platform balanced about B with the platform's centre of mass in the spin plane:
    # a steady spin about z through C = B. The mount then supplies the platform's centripetal
    # force m_P w^2 r_PcB (towards B) and no torque.
    w, m_p, r = 0.2, 50.0, np.array([1.2, 0.0, 0.0])
    sim = SimulationBaseClass.SimBaseClass()
    proc = sim.CreateNewProcess("p", 10)
    proc.addTask(sim.CreateNewTask("dyn", round(0.01 * 1e9)), 20)
    sc = spacecraft.Spacecraft()
    sc.hub.mHub = 800.0
    sc.hub.IHubPntBc_B = np.diag([900.0, 800.0, 600.0])
    sc.hub.r_BcB_B = -m_p * r / 800.0
    sc.hub.omega_BN_BInit = np.array([0.0, 0.0, w])
    eff = exact.ExactPrescribedMotionStateEffector()
    eff.setMass(m_p)
    eff.setIPntPc_P(np.diag([10.0, 9.0, 5.0]))
    eff.setR_MB_B(r)
    sc.addStateEffector(eff)
    sim.AddModelToTask("dyn", sc, 20)
    rec = eff.mountReactionOutMsg.recorder()
    sim.AddModelToTask("dyn", rec, 5)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(round(0.5 * 1e9))
    sim.ExecuteSimulation()
    force, torque = np.asarray(rec.mountForce_B)[-1], np.asarray(rec.mountTorque_B)[-1]
    expected = m_p * w * w * r  # the reaction on the hub points away from B
    scale = np.linalg.norm(expected)
    assert np.linalg.norm(force - expected) <= 100 * EPS * scale
    assert np.linalg.norm(torque) <= 100 * EPS * scale * np.linalg.norm(r)
