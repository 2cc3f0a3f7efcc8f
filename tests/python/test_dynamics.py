"""Python surface of the dynamics: config with numpy/lists, the scheduler-free propagator with
C++ and Python prescribed-motion sources, the SpacecraftHubDynamics module in a simulation,
error mapping and lifetimes. The physics itself is tested in tests/cpp/dynamics."""
import gc
import math

import numpy as np
import pytest

import gimbalkit as gk

TOL_SAME = 1e-15  # the same computation through a different source adapter
kTolConservationP = 1e-12  # relative, linear momentum over the short runs here
kTolConservationH = 1e-10  # relative, angular momentum about the system CM
kTolDeltaV = 1e-6  # relative, accumulated DV of a constant force
kTolFreeFallRel = 1e-3  # relative, position under constant acceleration vs 1/2 a t^2


def platform_body(inertia=(6.0, 5.0, 3.0)):
    b = gk.PrescribedBodyConfig()
    b.mass = 50.0
    b.IPntPc_P = np.diag(inertia)
    b.r_PcP_P = [0.05, 0.02, 0.4]
    b.r_MB_B = [0.3, -0.2, 1.1]
    b.sigma_MB = [0.1, 0.2, -0.15]
    return b


def thruster(direction=(0.0, 0.0, 1.0)):
    t = gk.ThrusterConfig()
    t.body = 0
    t.thrLoc_P = [0.0, 0.0, 0.5]
    t.thrDir_P = list(direction)
    return t


def spacecraft_config(body=None):
    """The hub and the platform (the list of one body)."""
    cfg = gk.HubDynamicsConfig()
    cfg.hub.mHub = 800.0
    cfg.hub.IHubPntBc_B = [[900.0, 0.0, 0.0], [0.0, 800.0, 0.0], [0.0, 0.0, 600.0]]
    cfg.hub.r_BcB_B = [0.1, -0.05, 0.2]
    cfg.bodies = [body or platform_body()]
    return cfg


def segments(n=4, t_start=0.0371, duration=0.77, angle=0.1):
    dcm = gk.euler2ToDcm(1, 2, math.radians(25.0), 0.0)
    out = []
    for i in range(n):
        axis = np.array([1.0, 0.5, 0.0]) / math.sqrt(1.25)
        out.append(gk.RotationSegment(t_start + i * duration, t_start + (i + 1) * duration,
                                      dcm, axis, angle))
        dcm = gk.principalRotationToDcm(axis, angle) @ dcm
    return out


def initial_state():
    return gk.HubState(r_BN_N=[100.0, -50.0, 20.0], v_BN_N=[1.0, 2.0, -0.5],
                       sigma_BN=[0.2, -0.1, 0.3], omega_BN_B=[0.01, -0.005, 0.02])


def test_config_numpy_and_validation_errors():
    cfg = spacecraft_config()
    assert isinstance(cfg.hub.IHubPntBc_B, np.ndarray) and cfg.hub.IHubPntBc_B.shape == (3, 3)
    assert cfg.hub.r_BcB_B.shape == (3,)
    gk.validateConfig(cfg)
    with pytest.raises(AttributeError):
        cfg.hub.mhub = 1.0  # typo: no new attribute
    with pytest.raises(TypeError):
        cfg.hub.r_BcB_B = [1.0, 2.0]  # wrong shape
    cfg.hub.mHub = -1.0
    with pytest.raises(ValueError, match=r"hub\.mHub must be finite and > 0 kg, got -1"):
        gk.HubPropagator(cfg)
    cfg = spacecraft_config(platform_body(inertia=(1.0, 1.0, 3.0)))
    with pytest.raises(ValueError, match=r"bodies\[0\]\.IPntPc_P.*not physically possible"):
        gk.HubDynamics(cfg)
    cfg = spacecraft_config()
    cfg.thrusters = [thruster(direction=(0.0, 0.0, 0.0))]
    with pytest.raises(ValueError, match=r"thrusters\[0\]\.thrDir_P"):
        gk.validateConfig(cfg)
    cfg.bodies = cfg.bodies + [platform_body()]
    b = cfg.bodies
    b[1].parent = 1  # itself: not an earlier body
    cfg.bodies = b
    with pytest.raises(ValueError, match=r"bodies\[1\]\.parent must be kHub"):
        gk.validateConfig(cfg)


def test_propagator_with_segment_source_numpy_out():
    src = gk.SegmentRotationSource(segments()[0].dcm_P0M, segments())
    assert src.breakpoints(0.0, 1.0) == pytest.approx([0.0371, 0.4221, 0.8071])
    prop = gk.HubPropagator(spacecraft_config(), initial_state())
    out0 = prop.outputs(src)
    prop.propagate(3.2, 0.01, src)
    assert prop.time == pytest.approx(3.2)
    out1 = prop.outputs(src)
    for value in (out1.P_N, out1.H_N, out1.H_C_N, out1.bodies[0].sigma_PN,
                  out1.bodies[0].omega_PN_P, out1.bodies[0].mountForce_B):
        assert isinstance(value, np.ndarray) and value.shape == (3,) and np.all(np.isfinite(value))
    np.testing.assert_allclose(out1.P_N, out0.P_N, rtol=kTolConservationP)
    np.testing.assert_allclose(out1.H_C_N, out0.H_C_N, rtol=kTolConservationH)
    state = prop.state
    assert state.omega_BN_B.shape == (3,)
    assert prop.stats.rkSteps > 320  # split at breakpoints inside steps


class PySegments(gk.PrescribedMotionSource):
    """A Python source forwarding to a C++ one (at and breakpoints)."""

    def __init__(self, inner):
        super().__init__()
        self.inner = inner
        self.calls = 0

    def at(self, t, limit):
        self.calls += 1
        return self.inner.at(t, limit)

    def breakpoints(self, t0, t1):
        return self.inner.breakpoints(t0, t1)


def test_python_subclass_source_gives_the_same_result():
    src = gk.SegmentRotationSource(segments()[0].dcm_P0M, segments())
    py_src = PySegments(src)
    a = gk.HubPropagator(spacecraft_config(), initial_state())
    b = gk.HubPropagator(spacecraft_config(), initial_state())
    a.propagate(1.0, 0.05, src)
    b.propagate(1.0, 0.05, py_src)
    # RK4: the shared midpoint and t1 (propagate starts each step from the one before's end)
    assert py_src.calls >= 2 * b.stats.rkSteps
    np.testing.assert_allclose(b.state.omega_BN_B, a.state.omega_BN_B, rtol=0, atol=TOL_SAME)
    np.testing.assert_allclose(b.state.r_BN_N, a.state.r_BN_N, rtol=TOL_SAME)
    assert b.stats.rkSteps == a.stats.rkSteps


def test_function_source_and_hub_step_tuple():
    held = gk.PrescribedState(sigma_PM=[0.1, 0.0, 0.0])
    src = gk.FunctionPrescribedSource(lambda t, limit: held)
    model = gk.HubDynamics(spacecraft_config())
    x, stats = gk.hubStep(model, initial_state(), 0.0, 0.1, src)
    assert stats.rkSteps == 1 and x.sigma_BN.shape == (3,)
    acc = model.accelerations(initial_state(), held)
    assert acc.omegaDot_BN_B.shape == (3,)
    y, _ = gk.hubStep(model, initial_state(), 0.0, 0.1, gk.ConstantPrescribedSource(held),
                      options=gk.IntegrationOptions(gk.CouplingMode.kSampled))
    np.testing.assert_allclose(y.omega_BN_B, x.omega_BN_B, rtol=0, atol=TOL_SAME)


def test_nan_from_python_source_raises_naming_time_and_field():
    def at(t, limit):
        p = gk.PrescribedState()
        if t > 0.26:
            p.omega_PM_P = [0.0, math.nan, 0.0]
        return p

    prop = gk.HubPropagator(spacecraft_config(), initial_state())
    with pytest.raises(RuntimeError, match=r"non-finite omega_PM_P at t = 0\.3"):
        prop.propagate(1.0, 0.1, gk.FunctionPrescribedSource(at))
    assert np.all(np.isfinite(prop.state.omega_BN_B))
    with pytest.raises(ValueError):
        gk.PrescribedState(sigma_PM=[math.inf, 0.0, 0.0])


def test_python_source_exception_propagates():
    class Broken(gk.PrescribedMotionSource):
        def __init__(self):
            super().__init__()

        def at(self, t, limit):
            raise KeyError("no motion here")

    prop = gk.HubPropagator(spacecraft_config())
    with pytest.raises(KeyError, match="no motion here"):
        prop.step(0.1, Broken())


def test_module_in_simulation_with_recorders_and_ports():
    sim = gk.SimBaseClass()
    sim.CreateNewProcess("dyn").addTask(sim.CreateNewTask("dynamics", 10_000_000))
    hub = gk.SpacecraftHubDynamics()
    hub.ModelTag = "scObject"
    d = spacecraft_config()
    bodies, d.bodies = d.bodies, []
    hub.config.dynamics = d
    assert hub.addPrescribedBody(bodies[0]) == 0  # unconnected: held at its mount
    hub.config.r_BN_NInit = [7.0e6, 0.0, 0.0]
    hub.config.v_BN_NInit = [0.0, 7.5e3, 0.0]
    hub.config.dynamics.mu = 3.986004418e14
    ext = gk.ExtForceTorqueMsg().write(gk.ExtForceTorqueMsgPayload(forceRequestBody=[1.0, 0, 0]))
    hub.extForceTorqueInMsg.subscribeTo(ext)
    rec = hub.scStateOutMsg.recorder()
    hrec = hub.hubDynamicsOutMsg.recorder()
    sim.AddModelToTask("dynamics", hub)
    sim.AddModelToTask("dynamics", rec)
    sim.AddModelToTask("dynamics", hrec)
    del ext
    gc.collect()
    sim.InitializeSimulation()
    sim.ConfigureStopTime(1_000_000_000)
    sim.ExecuteSimulation()
    assert rec.r_BN_N.shape == (101, 3) and hrec.H_N.shape == (101, 3)
    assert np.all(rec.times() == np.arange(101) * 10_000_000)
    assert hub.state.lastUpdateTime == 1_000_000_000
    assert hub.state.sampledFallbackSteps == 0  # no rotation input: a fixed platform, exact
    m = hub.model.systemMass()
    np.testing.assert_allclose(rec.TotalAccumDVBdy[-1], [1.0 / m, 0, 0], rtol=kTolDeltaV, atol=kTolConservationP)
    assert rec.r_BN_N[-1][1] == pytest.approx(7.5e3, rel=kTolFreeFallRel)
    c = hub.config
    c.thrusterForces = []
    c.r_BN_NInit = [7.0e6, 1.0, 0.0]
    hub.config = c
    with pytest.raises(RuntimeError, match="config changed after Reset"):
        sim.ConfigureStopTime(1_100_000_000)
        sim.ExecuteSimulation()


def test_module_reset_errors_map_to_value_error():
    hub = gk.SpacecraftHubDynamics()
    hub.ModelTag = "sc"
    hub.config.couplingMode = gk.CouplingMode.kSampled
    hub.config.omega_BN_BInit = [0.0, math.nan, 0.0]
    with pytest.raises(ValueError, match="sc config: omega_BN_B"):
        hub.Reset(0)
    with pytest.raises(RuntimeError, match="Reset"):
        hub.model


def test_python_source_state_must_be_one_attitude():
    """The integrator trusts a source's dcm_PM and sigma_PM to be the same rotation; a Python
    source is checked at the boundary."""
    def at(t, limit):
        p = gk.PrescribedState(sigma_PM=[0.1, 0.0, 0.0])
        if t > 0.15:
            p.dcm_PM = gk.principalRotationToDcm([0.0, 0.0, 1.0], 0.3)  # not sigma_PM's attitude
        return p

    prop = gk.HubPropagator(spacecraft_config(), initial_state())
    with pytest.raises(RuntimeError, match=r"sigma_PM and dcm_PM must be the same attitude.*"
                                           r"at t = 0\.15"):  # the second step's midpoint
        prop.propagate(1.0, 0.1, gk.FunctionPrescribedSource(at))
    assert prop.time == pytest.approx(0.1)  # the failed step left the state as it was

    class Skewed(gk.PrescribedMotionSource):
        def __init__(self):
            super().__init__()

        def at(self, t, limit):
            p = gk.PrescribedState()
            p.dcm_PM = 1.1 * np.eye(3)  # not a rotation
            return p

    with pytest.raises(RuntimeError, match="dcm_PM must be a proper orthonormal matrix"):
        gk.HubPropagator(spacecraft_config()).step(0.1, Skewed())
    held = gk.PrescribedState(sigma_PM=[0.1, 0.0, 0.0])
    held.dcm_PM = np.eye(3)
    with pytest.raises(ValueError, match="ConstantPrescribedSource: sigma_PM and dcm_PM"):
        gk.ConstantPrescribedSource(held)
    with pytest.raises(RuntimeError, match="sigma_PM and dcm_PM"):
        gk.HubDynamics(spacecraft_config()).outputs(initial_state(), held)
