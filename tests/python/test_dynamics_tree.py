"""Python surface of the tree of prescribed bodies (issue 13): the core with one source per body,
per-body outputs, thrusters on any body, work and the energy balance, and SpacecraftHubDynamics
with addPrescribedBody, per-body ports and messages, and thrArrayCmdForceInMsg. The physics is
tested in tests/cpp/dynamics/test_hub_tree.cpp."""
import math

import numpy as np
import pytest

import gimbalkit as gk

kTolConservation = 1e-11  # relative momentum drift over the short runs here
kTolEnergyBalance = 1e-10  # energy balance residual relative to the energies taking part
kTolSame = 1e-13  # the same quantity through two paths


def platform_body():
    b = gk.PrescribedBodyConfig()
    b.mass = 50.0
    b.IPntPc_P = np.diag([6.0, 5.0, 3.0])
    b.r_PcP_P = [0.05, 0.02, 0.4]
    b.r_MB_B = [0.3, -0.2, 1.1]
    b.sigma_MB = [0.1, 0.2, -0.15]
    return b


def hub_config():
    """The hub without bodies."""
    cfg = gk.HubDynamicsConfig()
    cfg.hub.mHub = 800.0
    cfg.hub.IHubPntBc_B = np.diag([900.0, 800.0, 600.0])
    cfg.hub.r_BcB_B = [0.1, -0.05, 0.2]
    return cfg


def array_body(parent, r_MB_B, sigma_MB):
    b = gk.PrescribedBodyConfig()
    b.mass = 20.0
    b.IPntPc_P = np.diag([4.0, 4.0, 0.5])
    b.r_PcP_P = [0.0, 0.0, 1.0]
    b.r_MB_B = r_MB_B
    b.sigma_MB = sigma_MB
    b.parent = parent
    return b


def tree_config():
    cfg = hub_config()
    cfg.bodies = [platform_body(), array_body(gk.kHub, [0.0, 1.0, 0.0], [0.1, 0.0, 0.0]),
                  array_body(1, [0.0, 0.0, 2.0], [0.0, 0.2, 0.1])]
    t = gk.ThrusterConfig()
    t.body = 2
    t.thrLoc_P = [0.0, 0.1, 0.5]
    t.thrDir_P = [0.0, 0.0, 1.0]
    cfg.thrusters = [t]
    return cfg


def smooth(a1, f1, a2, f2):
    sm = gk.SmoothMotionParams()
    sm.dcm_P0M = gk.euler3ToDcm(3, 2, 1, [0.4, -0.3, 0.2])
    sm.axis1, sm.amplitude1, sm.frequency1 = [1.0, 0.0, 0.0], a1, f1
    sm.axis2, sm.amplitude2, sm.frequency2 = [0.0, 1.0, 0.0], a2, f2
    return gk.SmoothPrescribedSource(sm)


def initial_state():
    return gk.HubState(r_BN_N=[100.0, -50.0, 20.0], v_BN_N=[0.0, 0.0, 0.0],
                       sigma_BN=[0.2, -0.1, 0.3], omega_BN_B=[0.01, -0.005, 0.02])


def energy_scale(o0, o1, x):
    return (o0.rotKineticEnergy + o1.rotKineticEnergy + o0.orbKineticEnergy
            + o1.orbKineticEnergy + abs(x.thrustWork) + abs(x.externalWork)
            + sum(abs(w) for w in x.actuatorWork))


def test_tree_config_lists_and_errors():
    cfg = tree_config()
    assert len(cfg.bodies) == 3 and cfg.bodies[2].parent == 1
    assert cfg.thrusters[0].body == 2
    gk.validateConfig(cfg)
    bad = tree_config()
    b = bad.bodies
    b[1].parent = 1  # itself
    bad.bodies = b
    with pytest.raises(ValueError, match=r"bodies\[1\]\.parent must be kHub"):
        gk.validateConfig(bad)
    bad = tree_config()
    t = bad.thrusters
    t[0].body = 3
    bad.thrusters = t
    with pytest.raises(ValueError, match=r"thrusters\[0\]\.body"):
        gk.validateConfig(bad)


def test_tree_propagator_outputs_momentum_and_energy():
    sources = [smooth(0.3, 1.1, 0.2, 0.7), smooth(0.5, 0.9, 0.1, 1.3), smooth(0.4, 0.6, 0.3, 1.0)]
    prop = gk.HubPropagator(tree_config(), initial_state())
    assert prop.model.numBodies() == 3
    o0 = prop.outputs(sources)
    x0 = prop.state
    assert len(o0.bodies) == 3 and len(x0.actuatorWork) == 3
    prop.propagate(3.0, 0.005, sources)
    o1 = prop.outputs(sources)
    x1 = prop.state
    assert np.linalg.norm(o1.P_N - o0.P_N) <= kTolConservation * max(1.0, np.linalg.norm(o0.P_N))
    assert np.linalg.norm(o1.H_N - o0.H_N) <= kTolConservation * np.linalg.norm(o0.H_N)
    residual = gk.energyBalanceResidual(o0, x0, o1, x1)
    assert abs(residual) <= kTolEnergyBalance * energy_scale(o0, o1, x1)
    assert abs(gk.accumulatedWork(x1)) > 1e-3  # the joints did work
    assert sum(x1.actuatorWork) == pytest.approx(gk.accumulatedWork(x1), rel=1e-12)
    # Per-body outputs are numpy arrays; every body's mount reaction on its parent.
    b0 = o1.bodies[0]
    assert b0.jointForce_M.shape == (3,) and b0.mountForce_B.shape == (3,)
    assert o1.actuatorPower == pytest.approx(sum(b.actuatorPower for b in o1.bodies), rel=1e-12)
    # The single-instant core API with one state per body agrees with the propagator's outputs.
    states = [s.at(prop.time) for s in sources]
    o = prop.model.outputs(x1, states)
    np.testing.assert_allclose(o.H_N, o1.H_N, rtol=kTolSame)
    k = prop.model.kinematics(states)
    assert len(k.bodies) == 3
    with pytest.raises(ValueError, match="one prescribed state per body"):
        prop.model.kinematics(states[:2])
    with pytest.raises(ValueError, match="one prescribed motion source per body"):
        prop.step(0.01, sources[0])


def test_tree_thruster_work_and_hub_step():
    sources = [smooth(0.3, 1.1, 0.2, 0.7), smooth(0.5, 0.9, 0.1, 1.3), smooth(0.4, 0.6, 0.3, 1.0)]
    inputs = gk.HubInputs()
    inputs.thrusterForces = [2.0]
    prop = gk.HubPropagator(tree_config(), initial_state())
    o0, x0 = prop.outputs(sources, inputs), prop.state
    prop.propagate(2.0, 0.005, sources, inputs)
    o1, x1 = prop.outputs(sources, inputs), prop.state
    assert x1.thrustWork > 0.0
    residual = gk.energyBalanceResidual(o0, x0, o1, x1)
    assert abs(residual) <= kTolEnergyBalance * energy_scale(o0, o1, x1)
    x, stats = gk.hubStep(prop.model, x1, 2.0, 2.01, sources, inputs)
    assert stats.rkSteps == 1 and len(x.actuatorWork) == 3
    inputs.thrusterForces = [1.0, 2.0]  # one thruster only
    with pytest.raises(RuntimeError, match="thrusterForces must have 0 or 1 entries"):
        prop.step(0.01, sources, inputs)


def profile_payload(seconds, axis, angle):
    p = gk.PrescribedRotationProfileMsgPayload()
    p.validFrom, p.validUntil = 0, gk.sec2nano(seconds)
    p.numSegments = 1
    p.segments = [gk.PrescribedRotationSegmentPayload(t0=gk.sec2nano(0.2),
                                                      tf=gk.sec2nano(seconds - 0.2),
                                                      axis_P=axis, phiRef=angle)]
    return p


def test_module_tree_ports_messages_and_energy_balance():
    seconds = 2.0
    sim = gk.SimBaseClass()
    sim.CreateNewProcess("dyn").addTask(sim.CreateNewTask("dynamics", 10_000_000))
    hub = gk.SpacecraftHubDynamics()
    hub.ModelTag = "sc"
    hub.config.dynamics = hub_config()
    cfg = tree_config()
    assert [hub.addPrescribedBody(b) for b in cfg.bodies] == [0, 1, 2]
    assert hub.numBodies() == 3
    c = hub.config
    c.dynamics.thrusters = cfg.thrusters
    hub.config = c
    keep = [gk.PrescribedRotationProfileMsg().write(profile_payload(seconds, [0.0, 0.0, 1.0], 0.3)),
            gk.PrescribedRotationProfileMsg().write(profile_payload(seconds, [1.0, 0.0, 0.0], 0.2)),
            gk.PrescribedRotationProfileMsg().write(profile_payload(seconds, [0.0, 1.0, 0.0], -0.4))]
    hub.body(0).prescribedRotationProfileInMsg.subscribeTo(keep[0])
    hub.body(1).prescribedRotationProfileInMsg.subscribeTo(keep[1])
    hub.body(2).prescribedRotationProfileInMsg.subscribeTo(keep[2])
    thr = gk.THRArrayCmdForceMsgPayload()
    forces = np.zeros(gk.kMaxThrusters)
    forces[0] = 1.5
    thr.thrForce = forces
    keep.append(gk.THRArrayCmdForceMsg().write(thr))
    hub.thrArrayCmdForceInMsg.subscribeTo(keep[-1])
    hrec = hub.hubDynamicsOutMsg.recorder()
    b0rec = hub.body(0).prescribedBodyOutMsg.recorder()
    b2rec = hub.body(2).prescribedBodyOutMsg.recorder()
    for m in (hub, hrec, b0rec, b2rec):
        sim.AddModelToTask("dynamics", m)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(gk.sec2nano(seconds))
    sim.ExecuteSimulation()
    assert hub.state.sampledFallbackSteps == 0
    assert b2rec.sigma_PM.shape == (201, 3)
    # Body 2 turned by its profile about its mount's y axis.
    assert gk.mrpToPrv(b2rec.sigma_PM[-1]) == pytest.approx([0.0, -0.4, 0.0], abs=1e-12)
    assert np.max(np.abs(b2rec.actuatorPower)) > 0.0
    assert hrec.energyBalanceResidual[0] == 0.0
    scale = np.max(np.abs(hrec.rotKineticEnergy)) + abs(hrec.thrustWork[-1]) + np.max(
        np.abs(hrec.actuatorWork))
    assert abs(hrec.thrustWork[-1]) > 1e-6  # the thruster did work
    assert np.max(np.abs(hrec.energyBalanceResidual)) <= kTolEnergyBalance * scale
    works = [hub.state.hub.actuatorWork[i] for i in range(3)]
    assert b2rec.actuatorWork[-1] == pytest.approx(works[2], rel=1e-15)
    assert hrec.actuatorWork[-1] == pytest.approx(sum(works), rel=1e-12)
    np.testing.assert_array_equal(b0rec.sigma_PN[-1], hub.state.outputs.bodies[0].sigma_PN)


def test_module_tree_errors():
    hub = gk.SpacecraftHubDynamics()
    hub.ModelTag = "sc"
    with pytest.raises(IndexError, match=r"body\(0\): the bodies are none yet"):
        hub.body(0)
    with pytest.raises(ValueError, match="parent must be kHub"):
        hub.addPrescribedBody(array_body(0, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]))
    c = hub.config
    c.dynamics.bodies = [array_body(gk.kHub, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0])]
    hub.config = c
    with pytest.raises(ValueError, match="add bodies with addPrescribedBody"):
        hub.Reset(0)
    hub = gk.SpacecraftHubDynamics()
    hub.addPrescribedBody(array_body(gk.kHub, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]))
    hub.addPrescribedBody(array_body(0, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]))
    with pytest.raises(IndexError, match=r"body\(2\): the bodies are 0 to 1"):
        hub.body(2)
    hub.Reset(0)
    with pytest.raises(RuntimeError, match="addPrescribedBody after Reset"):
        hub.addPrescribedBody(array_body(0, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]))
    hub = gk.SpacecraftHubDynamics()
    c = hub.config
    c.thrusterForces = [1.0]  # no thruster configured
    hub.config = c
    with pytest.raises(ValueError, match="thrusterForces must be empty or have one entry"):
        hub.Reset(0)
