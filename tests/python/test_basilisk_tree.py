"""gimbalkit's tree (SpacecraftHubDynamics with bodies added by addPrescribedBody, kSampled)
against Basilisk's Spacecraft carrying several prescribedMotionStateEffectors, all bodies on the
hub (Basilisk has no body on a body), each with its own non-identity mount, offsets, mass
properties and prescribed rotation and translation, fed the same samples at every dynamics step.

Sample-aligned, as in test_basilisk_dynamics.py: at every tick t_k Python writes each body's
analytic state at t_k (right limit) to both simulations' messages, then both run the tick. Each
integrates [t_{k-1}, t_k] from the samples of t_{k-1} (Basilisk's effectors after the spacecraft
in the task, gimbalkit's module reading its inputs at t_prev) holding omegaPrime_PM_P and
rPrimePrime_PM_M, extrapolating omega_PM_P and rPrime_PM_M and integrating sigma_PM and r_PM_M,
then re-seeds from the samples of t_k. Both integrate the same ODE with RK4 on the same grid with
the same inputs: they differ by round-off only, bounded by n_steps * eps * scale
(docs/basilisk.md, "Hub dynamics"). Every acceleration here is constant over each step and every
rotation is about an axis fixed in its mount, so the held samples are the motion itself and, in
free space, the momenta are conserved to round-off too.

Skipped when Basilisk or the extension is not installed (pip install '.[basilisk]' ./swig);
GIMBALKIT_REQUIRE_BASILISK=1 turns the skip into a failure (CI)."""
import numpy as np
import pytest
from basilisk_required import require_basilisk_and_extension

require_basilisk_and_extension()

import gimbalkit as gk  # noqa: E402
from Basilisk.architecture import messaging  # noqa: E402
from Basilisk.simulation import prescribedMotionStateEffector, spacecraft  # noqa: E402
from Basilisk.utilities import SimulationBaseClass  # noqa: E402

EPS = np.finfo(float).eps
H_NS = 10_000_000  # [ns] dynamics step, 0.01 s
N_STEPS = 300  # 3 s
H_S = H_NS * 1e-9

# A spinning, moving, tilted hub with products of inertia and an offset centre of mass.
HUB = {"mHub": 800.0,
       "IHubPntBc_B": [[900.0, 10.0, -5.0], [10.0, 800.0, 3.0], [-5.0, 3.0, 600.0]],
       "r_BcB_B": [0.05, -0.02, 0.1],
       "r_BN_N": [100.0, -50.0, 20.0], "v_BN_N": [1.0, 2.0, -0.5],
       "sigma_BN": [0.1, -0.2, 0.3], "omega_BN_B": [0.01, -0.02, 0.015]}


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def make_body(i):
    """Body i: its mass properties, mount, rest offsets, and two rest-to-rest moves each of its
    rotation (about a unit axis fixed in the mount) and of its translation (along a fixed
    direction of M), every start and switch on the dynamics grid (in steps)."""
    rng = np.random.default_rng(1300 + i)
    # Principal moments in [3, 6] kg m^2 (each below the sum of the other two), tilted axes:
    # products of inertia.
    dcm = gk.mrpToDcm(rng.uniform(-0.5, 0.5, 3))
    inertia = dcm.T @ np.diag(rng.uniform(3.0, 6.0, 3)) @ dcm
    return {
        "mass": rng.uniform(10.0, 60.0),
        "IPntPc_P": inertia,
        "r_PcP_P": rng.uniform(-0.4, 0.4, 3),
        "r_MB_B": rng.uniform(-1.5, 1.5, 3),
        "sigma_MB": rng.uniform(-0.35, 0.35, 3),
        "sigma_P0M": rng.uniform(-0.2, 0.2, 3),  # sigma_PM at rest, before the motion
        "r_P0M_M": rng.uniform(-0.2, 0.2, 3),  # r_PM_M at rest
        "axis_P": unit(rng.normal(size=3)),
        "dir_M": unit(rng.normal(size=3)),
        # (start step, steps accelerating (= decelerating), acceleration [rad/s^2 or m/s^2])
        "rotation_moves": [(int(rng.integers(1, 40)), int(rng.integers(10, 40)),
                            rng.uniform(0.5, 2.0)),
                           (int(rng.integers(130, 160)), int(rng.integers(10, 40)),
                            -rng.uniform(0.5, 2.0))],
        "translation_moves": [(int(rng.integers(1, 40)), int(rng.integers(10, 40)),
                               rng.uniform(0.05, 0.2)),
                              (int(rng.integers(130, 160)), int(rng.integers(10, 40)),
                               -rng.uniform(0.05, 0.2))],
    }


def moves_at(moves, k, refine=1):
    """Position, rate and right-limit acceleration at step k of the grid H_S / refine of a sum of
    rest-to-rest moves: +a over n steps (of H_S) from the start, -a over the next n."""
    x = xdot = xddot = 0.0
    h_s = H_S / refine
    for start, n, acc in moves:
        start, n = start * refine, n * refine
        tau, T = (k - start) * h_s, n * h_s
        if k < start:
            continue
        if k < start + n:
            x, xdot, xddot = x + 0.5 * acc * tau**2, xdot + acc * tau, xddot + acc
        elif k < start + 2 * n:
            u = tau - T
            x += acc * T**2 / 2.0 + acc * T * u - 0.5 * acc * u**2
            xdot += acc * T - acc * u
            xddot -= acc
        else:
            x += acc * T**2
    return x, xdot, xddot


def sample(body, k, refine=1):
    """The body's prescribed rotation and translation at step k (of H_S / refine): (sigma_PM,
    omega_PM_P,
    omegaPrime_PM_P), (r_PM_M, rPrime_PM_M, rPrimePrime_PM_M). [PM] = [P P0][P0 M] with
    [P P0] a rotation by theta about axis_P, so omega_PM_P = thetaDot axis_P."""
    theta, thetaDot, thetaDDot = moves_at(body["rotation_moves"], k, refine)
    axis = body["axis_P"]
    dcm_PM = gk.prvToDcm(theta * axis) @ gk.mrpToDcm(body["sigma_P0M"])
    s, sdot, sddot = moves_at(body["translation_moves"], k, refine)
    d = body["dir_M"]
    return ((gk.dcmToMrp(dcm_PM), thetaDot * axis, thetaDDot * axis),
            (body["r_P0M_M"] + s * d, sdot * d, sddot * d))


class _Run:
    """What both trees share: a simulation `sim` and the hub's state recorder `rec`."""

    def initialize(self):
        self.sim.InitializeSimulation()

    def run_to(self, t_ns):
        self.sim.ConfigureStopTime(t_ns)
        self.sim.ExecuteSimulation()

    def hub_states(self):
        return {stem: np.asarray(getattr(self.rec, stem))
                for stem in ("r_BN_N", "v_BN_N", "sigma_BN", "omega_BN_B")}


class BasiliskTree(_Run):
    """Basilisk's Spacecraft (RK4) with one prescribedMotionStateEffector per body."""

    def __init__(self, bodies):
        self.sim = SimulationBaseClass.SimBaseClass()
        self.sim.CreateNewProcess("proc").addTask(self.sim.CreateNewTask("dynamics", H_NS))
        sc = spacecraft.Spacecraft()
        sc.ModelTag = "spacecraft"
        sc.hub.mHub = HUB["mHub"]
        sc.hub.IHubPntBc_B = np.array(HUB["IHubPntBc_B"])
        sc.hub.r_BcB_B = np.array(HUB["r_BcB_B"])
        sc.hub.sigma_BNInit = np.array(HUB["sigma_BN"])
        sc.hub.omega_BN_BInit = np.array(HUB["omega_BN_B"])
        r_CN, v_CN = initial_cm_state(bodies)
        sc.hub.r_CN_NInit = r_CN
        sc.hub.v_CN_NInit = v_CN
        self.sim.AddModelToTask("dynamics", sc, 100)
        self.effectors, self.rot_msgs, self.trans_msgs = [], [], []
        for i, b in enumerate(bodies):
            eff = prescribedMotionStateEffector.PrescribedMotionStateEffector()
            eff.ModelTag = f"body{i}"
            eff.setMass(b["mass"])
            eff.setIPntPc_P(b["IPntPc_P"])
            eff.setR_PcP_P(b["r_PcP_P"])
            eff.setR_MB_B(b["r_MB_B"])
            eff.setSigma_MB(b["sigma_MB"])
            eff.setSigma_PM(b["sigma_P0M"])  # at rest at t = 0
            rot, trans = messaging.PrescribedRotationMsg(), messaging.PrescribedTranslationMsg()
            eff.prescribedRotationInMsg.subscribeTo(rot)
            eff.prescribedTranslationInMsg.subscribeTo(trans)
            sc.addStateEffector(eff)
            # After the spacecraft: the sample read at t drives the step [t, t + h].
            self.sim.AddModelToTask("dynamics", eff, 50 - i)
            self.effectors.append(eff)
            self.rot_msgs.append(rot)
            self.trans_msgs.append(trans)
        self.sc = sc
        self.rec = sc.scStateOutMsg.recorder()
        self.sim.AddModelToTask("dynamics", self.rec, 0)
        self.momentum = sc.logger(["totOrbAngMomPntN_N", "totRotAngMomPntC_N"])
        self.sim.AddModelToTask("dynamics", self.momentum, 0)

    def write(self, i, rotation, translation, t_ns):
        sigma, omega, omega_prime = rotation
        r, r_prime, r_pprime = translation
        self.rot_msgs[i].write(messaging.PrescribedRotationMsgPayload(
            sigma_PM=list(sigma), omega_PM_P=list(omega), omegaPrime_PM_P=list(omega_prime)), t_ns)
        self.trans_msgs[i].write(messaging.PrescribedTranslationMsgPayload(
            r_PM_M=list(r), rPrime_PM_M=list(r_prime), rPrimePrime_PM_M=list(r_pprime)), t_ns)


class GimbalkitTree(_Run):
    """SpacecraftHubDynamics in kSampled: body 0 on the module's own ports, bodies 1, 2, ... on
    the hub by addPrescribedBody, each fed by its own messages."""

    def __init__(self, bodies, refine=1):
        self.sim = gk.SimBaseClass()
        self.sim.CreateNewProcess("proc").addTask(
            self.sim.CreateNewTask("dynamics", H_NS // refine))
        hub = gk.SpacecraftHubDynamics()
        hub.ModelTag = "spacecraft"
        c = hub.config
        c.dynamics.hub.mHub = HUB["mHub"]
        c.dynamics.hub.IHubPntBc_B = np.array(HUB["IHubPntBc_B"])
        c.dynamics.hub.r_BcB_B = HUB["r_BcB_B"]
        c.couplingMode = gk.CouplingMode.kSampled
        c.r_BN_NInit, c.v_BN_NInit = HUB["r_BN_N"], HUB["v_BN_N"]
        c.sigma_BNInit, c.omega_BN_BInit = HUB["sigma_BN"], HUB["omega_BN_B"]
        hub.config = c
        ports = [hub.body(hub.addPrescribedBody(body_config(b))) for b in bodies]
        self.rot_msgs, self.trans_msgs = [], []
        for p in ports:
            rot, trans = gk.PrescribedRotationMsg(), gk.PrescribedTranslationMsg()
            p.prescribedRotationInMsg.subscribeTo(rot)
            p.prescribedTranslationInMsg.subscribeTo(trans)
            self.rot_msgs.append(rot)
            self.trans_msgs.append(trans)
        self.hub = hub
        self.rec = hub.scStateOutMsg.recorder()
        self.hrec = hub.hubDynamicsOutMsg.recorder()
        self.sim.AddModelToTask("dynamics", hub, 100)
        self.sim.AddModelToTask("dynamics", self.rec, 0)
        self.sim.AddModelToTask("dynamics", self.hrec, 0)

    def write(self, i, rotation, translation, t_ns):
        sigma, omega, omega_prime = rotation
        r, r_prime, r_pprime = translation
        self.rot_msgs[i].write(gk.PrescribedRotationMsgPayload(
            sigma_PM=sigma, omega_PM_P=omega, omegaPrime_PM_P=omega_prime), t_ns)
        self.trans_msgs[i].write(gk.PrescribedTranslationMsgPayload(
            r_PM_M=r, rPrime_PM_M=r_prime, rPrimePrime_PM_M=r_pprime), t_ns)


def body_config(b):
    c = gk.PrescribedBodyConfig()
    c.mass = b["mass"]
    c.IPntPc_P = b["IPntPc_P"]
    c.r_PcP_P = b["r_PcP_P"]
    c.r_MB_B = b["r_MB_B"]
    c.sigma_MB = b["sigma_MB"]
    c.parent = gk.kHub
    return c


def initial_cm_state(bodies):
    """Basilisk's initial r_CN_N, v_CN_N that give gimbalkit's B-based initial state (every body at
    rest at t = 0). Basilisk's spacecraft turns them into the hub's r_BN_N, v_BN_N at
    InitializeSimulation with each effector's mass properties at that time: sigma_PM from
    setSigma_PM, but r_PM_M from the effector's translation epoch, which is zero until a
    translation message is read (setR_PM_M does not reach it; measured: with r_PM_M included the
    hub starts 1.8e-2 m off). So c_B here is the one with r_PM_M = 0; from the first tick on both
    simulations place every body at its message's r_PM_M."""
    m_total = HUB["mHub"] + sum(b["mass"] for b in bodies)
    mc_B = HUB["mHub"] * np.array(HUB["r_BcB_B"])
    for b in bodies:
        dcm_BM = gk.mrpToDcm(b["sigma_MB"]).T
        dcm_MP = gk.mrpToDcm(b["sigma_P0M"]).T
        mc_B += b["mass"] * (b["r_MB_B"] + dcm_BM @ dcm_MP @ b["r_PcP_P"])
    c_B = mc_B / m_total
    dcm_NB = gk.mrpToDcm(HUB["sigma_BN"]).T
    return (np.array(HUB["r_BN_N"]) + dcm_NB @ c_B,
            np.array(HUB["v_BN_N"]) + dcm_NB @ np.cross(HUB["omega_BN_B"], c_B))


def feed_and_run(bodies, sims, refine=1):
    """Write every body's sample of each tick to every simulation, then run the tick."""
    h_ns = H_NS // refine
    for k in range(N_STEPS * refine + 1):
        for i, b in enumerate(bodies):
            rotation, translation = sample(b, k, refine)
            for s in sims:
                s.write(i, rotation, translation, k * h_ns)
        if k == 0:
            for s in sims:
                s.initialize()
        for s in sims:
            s.run_to(k * h_ns)


def run_both(n_bodies):
    bodies = [make_body(i) for i in range(n_bodies)]
    sims = (BasiliskTree(bodies), GimbalkitTree(bodies))
    feed_and_run(bodies, sims)
    return bodies, sims


def max_norm(x):
    return np.linalg.norm(np.atleast_2d(x), axis=1).max()


@pytest.fixture(scope="module", params=[3, 5], ids=lambda n: f"{n}_bodies")
def runs(request):
    return run_both(request.param)


def test_hub_states_equal_basilisks_to_round_off(runs):
    bodies, (bsk, gkt) = runs
    ref, got = bsk.hub_states(), gkt.hub_states()
    assert ref["r_BN_N"].shape == (N_STEPS + 1, 3) == got["r_BN_N"].shape
    np.testing.assert_array_equal(bsk.rec.times(), gkt.rec.times())
    # The bodies moved the hub: its rate changed by far more than the tolerance below.
    assert max_norm(got["omega_BN_B"] - got["omega_BN_B"][0]) > 1e-4
    for stem in ref:
        err = max_norm(ref[stem] - got[stem])
        bound = N_STEPS * EPS * max_norm(ref[stem])
        assert err <= bound, f"{stem}: {err:.3e} > {bound:.3e}"


def basilisk_momenta(bsk):
    rot = np.asarray(bsk.momentum.totRotAngMomPntC_N)
    return {"H_N": np.asarray(bsk.momentum.totOrbAngMomPntN_N) + rot, "H_C_N": rot}


def test_basilisks_momenta_equal_gimbalkits_from_the_first_tick(runs):
    """Basilisk evaluates its momenta at the end of each integration, before the effectors
    re-seed (docs/basilisk.md); here the motion over a step is the sample's own, so they are the
    momenta of the same state, apart from the RK4 error of sigma_PM integrated over the step
    (O(h^5), below the round-off bound here). Except at t = 0: Basilisk's are evaluated at
    InitializeSimulation with every r_PM_M = 0 (initial_cm_state), before the first translation
    sample."""
    bodies, (bsk, gkt) = runs
    ref = basilisk_momenta(bsk)
    m_total = HUB["mHub"] + sum(b["mass"] for b in bodies)
    r_v = max_norm(bsk.hub_states()["r_BN_N"]) * max_norm(bsk.hub_states()["v_BN_N"])
    for stem, extra in (("H_N", m_total * r_v), ("H_C_N", 0.0)):
        got = np.asarray(getattr(gkt.hrec, stem))
        bound = N_STEPS * EPS * (max_norm(ref[stem]) + extra)  # H_N: made of m r_CN x v_CN terms
        err = max_norm(ref[stem][1:] - got[1:])
        assert err <= bound, f"{stem}: {err:.3e} > {bound:.3e}"
        assert max_norm(ref[stem][0] - got[0]) > 1e3 * bound  # the bodies' first translation


def momentum_drifts(gkt):
    """max |X(t) - X(0)| of P_N and H_C_N (about the system centre of mass), over the hub's own
    momenta (what the bodies exchange with it): their round-off and truncation scale."""
    states = gkt.hub_states()
    inertia = np.linalg.eigvalsh(np.array(HUB["IHubPntBc_B"])).max()
    scale = {"P_N": HUB["mHub"] * max_norm(states["v_BN_N"]),
             "H_C_N": inertia * max_norm(states["omega_BN_B"])}
    drifts = {}
    for stem, s in scale.items():
        x = np.asarray(getattr(gkt.hrec, stem))
        drifts[stem] = max_norm(x - x[0]) / s
    return drifts


# Relative momentum drift of gimbalkit's kSampled run over 3 s at h = 0.01 s: RK4's truncation
# error (the hub's equations are not linear in its state, and the bodies turn at up to 0.47
# rad/s), fourth order in h (halving h divides it by 15-16): measured H_C_N 3.2e-11 (3 bodies),
# 6.0e-11 (5), P_N 6.0e-13, 7.2e-13; the tolerance a bit over 3 times the largest.
kTolMomentumRk4 = 2e-10
kMinOrderRatio = 12.0  # drift(h) / drift(h / 2) for a fourth-order method (16)


def test_gimbalkit_conserves_momentum_in_free_space_to_rk4_truncation(runs):
    bodies, (_, gkt) = runs
    assert gkt.hub.config.dynamics.mu == 0.0
    assert gkt.hub.state.sampledFallbackSteps == 0
    assert min(abs(w) for w in gkt.hub.state.hub.actuatorWork) > 1e-4  # every joint works
    drifts = momentum_drifts(gkt)
    fine = GimbalkitTree(bodies, refine=2)
    feed_and_run(bodies, [fine], refine=2)
    fine_drifts = momentum_drifts(fine)
    for stem, d in drifts.items():
        assert d <= kTolMomentumRk4, f"{stem}: {d:.3e} > {kTolMomentumRk4:.0e}"
        assert d >= kMinOrderRatio * fine_drifts[stem], (
            f"{stem}: drift {d:.3e} at h, {fine_drifts[stem]:.3e} at h / 2")
