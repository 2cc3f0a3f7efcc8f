"""The one chain builder on the Basilisk host (gimbalkit.chain.build_chain with
gimbalkit_bsk.host.BasiliskHost): a whole tree of bodies (gimbals on the hub and on a boom,
single-axis arrays, thrusters on gimbals) in one ExactPrescribedMotionStateEffector on Basilisk's
Spacecraft with svIntegratorSplitRK4, against the standalone run of the same TOML.

Both hosts build the same drive modules (the same cores), so the drives' columns are bit for
bit; the hub is integrated by two RK4 codes on the same exact prescribed motion, split at the same
breakpoints and with the same velocity jumps, so the hub's states and momenta agree to round-off:
measured at most 2.9e-14 (twoGimbaledThrusters, 912 rows), 2.4e-14 (the same with the boom's
gimbal off the table's nodes: 10 velocity jumps) and 4.5e-13 (twoArraysAndGimbaledBoom, 5201
rows) relative to each quantity's largest value, asserted below kTolHub = 1e-12. The joint
loads are not compared: Basilisk's effector reports them at the step's last RK4 stage (left
limit), gimbalkit at the output time (right limit), so they differ at every acceleration jump.

Skipped when Basilisk or the extension is not installed (pip install '.[basilisk]' ./swig);
GIMBALKIT_REQUIRE_BASILISK=1 turns the skip into a failure (CI)."""
from pathlib import Path

import numpy as np
import pytest
from basilisk_required import basilisk_scenario, require_basilisk_and_extension

require_basilisk_and_extension()

from gimbalkit.columns import column_names  # noqa: E402
from gimbalkit.config import ConfigError, load_config  # noqa: E402
from gimbalkit.scenario import run_scenario  # noqa: E402
from gimbalkit_bsk.host import BasiliskHost  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"
TREES = ("twoGimbaledThrusters.toml", "twoArraysAndGimbaledBoom.toml", "off-node")
kTolHub = 1e-12  # relative to the largest |value| of the quantity over the run
HUB_STEMS = ("r_BN_N", "v_BN_N", "sigma_BN", "omega_BN_B", "P_N", "H_N", "H_C_N")
DRIVE_STEMS = ("motor1_", "motor2_", "motor_theta_deg", "tip_deg", "tilt_deg", "theta_deg")
MOTION_STEMS = ("sigma_PM_", "omega_PM_P_", "omegaPrime_PM_P_")


_scenario_module = basilisk_scenario


def _off_node(directory):
    """twoGimbaledThrusters with the boom's gimbal (table kinematics, on the boom) starting off
    the table's nodes: it crosses nodes while turning, 10 velocity jumps of a body on a body."""
    text = (SCENARIOS / "twoGimbaledThrusters.toml").read_text()
    assert "initial_angles_deg = [10.0, 20.0]" in text
    path = directory / "twoGimbaledThrustersOffNode.toml"
    path.write_text(text.replace("initial_angles_deg = [10.0, 20.0]",
                                 "initial_angles_deg = [11.3, 21.7]"))
    return path


@pytest.fixture(scope="module")
def off_node(tmp_path_factory):
    return _off_node(tmp_path_factory.mktemp("off_node"))


@pytest.fixture(scope="module", params=TREES)
def tree_runs(request, off_node):
    cfg = load_config(off_node if request.param == "off-node" else SCENARIOS / request.param)
    ours = run_scenario(cfg, None, plots=False)
    host = BasiliskHost(exact_effector=True, split_integrator=True)
    bsk = run_scenario(cfg, None, plots=False, host=host)
    return cfg, ours.data, bsk.data


def _vectors(data, stem):
    return np.column_stack([data[f"{stem}_{k}"] for k in (1, 2, 3)])


def _drive_columns(data):
    """The motors', gimbals' and hinges' columns, not their torques and powers."""
    return [c for c in data if any(s in c for s in DRIVE_STEMS) and not c.endswith(("_Nm", "_W"))]


def test_hub_states_and_momenta_equal_the_standalone_run(tree_runs):
    _, ours, bsk = tree_runs
    np.testing.assert_array_equal(bsk["time_s"], ours["time_s"])
    for stem in HUB_STEMS:
        ref = _vectors(ours, stem)
        scale = np.abs(ref).max()
        assert scale > 0.0, stem  # the tree moves the hub: a comparison that can fail
        err = np.abs(_vectors(bsk, stem) - ref).max()
        assert err <= kTolHub * scale, f"{stem}: {err:.3g} of {scale:.3g}"


def test_drives_are_bit_for_bit_and_every_body_follows_its_motion(tree_runs):
    _, ours, bsk = tree_runs
    drive = _drive_columns(bsk)
    assert len(drive) >= 10
    for c in drive:
        np.testing.assert_array_equal(bsk[c], ours[c], err_msg=c)  # the same modules' cores
    motion = [c for c in bsk if any(s in c for s in MOTION_STEMS)]
    assert motion
    for c in motion:
        scale = max(np.abs(ours[c]).max(), 1.0)  # [-] and [rad/s]: absolute below 1
        assert np.abs(bsk[c] - ours[c]).max() <= kTolHub * scale, c


def test_the_exact_host_fills_every_column_but_the_work(tree_runs):
    cfg, ours, bsk = tree_runs
    assert list(bsk) == column_names(cfg, without=("work",))
    assert set(ours) - set(bsk) == {"actuator_work_J", "energy_balance_residual_J"}


def test_the_split_integrator_splits_at_every_bodys_breakpoints_and_applies_the_jumps(off_node):
    """The off-node tree: the boom's gimbal crosses table nodes while turning (velocity jumps at
    irrational instants, of a body on a body), the hub's gimbal and the arrays jump in
    acceleration. The split integrator applies every jump the standalone run logs; Basilisk's
    RK4 (no split, no jump) departs from the standalone hub by about 1e-4 relative."""
    scenario = _scenario_module()
    cfg = load_config(off_node)
    built = scenario.build(cfg, exact_effector=True, split_integrator=True)
    built.execute()
    dyn = built.chain.dyn
    eff = dyn.effectors[0]
    assert len(dyn.effectors) == 1 and eff.getNumBodies() == len(cfg.bodies)
    assert eff.getNumThrusters() == 2
    assert dyn.integrator.getSplitStepCount() > 0
    ours = run_scenario(cfg, None, plots=False)
    jumps = len({row[0] for row in ours.events})
    assert jumps == 10
    assert dyn.integrator.getVelocityJumpCount() == eff.getVelocityJumpCount() == jumps
    unsplit = run_scenario(cfg, None, plots=False, host=BasiliskHost(exact_effector=True)).data
    ref = _vectors(ours.data, "omega_BN_B")
    assert np.abs(_vectors(unsplit, "omega_BN_B") - ref).max() > 1e3 * kTolHub * np.abs(ref).max()


def test_basilisks_own_effector_refuses_a_body_on_a_body():
    cfg = load_config(SCENARIOS / "twoGimbaledThrusters.toml")
    with pytest.raises(ConfigError, match=r"body 'boom_gimbal' hangs on body 'boom'.*"
                                          r"--exact-effector"):
        run_scenario(cfg, None, plots=False, host=BasiliskHost())


def _effector():
    from gimbalkit_bsk import exactPrescribedMotionStateEffector

    return exactPrescribedMotionStateEffector.ExactPrescribedMotionStateEffector()


def test_the_tree_api_names_the_bad_parent_index_and_thruster():
    eff = _effector()
    z = [0.0, 0.0, 0.0]
    assert eff.addBody(20.0, np.eye(3), z, [1.0, 0.0, 0.0], z) == 0
    assert eff.addBody(30.0, np.eye(3), z, [2.0, 0.0, 0.0], z, 0) == 1
    assert eff.getNumBodies() == 2 and eff.getBodyParent(1) == 0
    with pytest.raises(ValueError, match=r"parent must be -1 \(the hub\) or an earlier body "
                                         r"\(0 to 1\), got 2"):
        eff.addBody(1.0, np.eye(3), z, z, z, 2)
    with pytest.raises(ValueError, match=r"addBody: bodies\[2\]\.mass must be finite and > 0 kg, "
                                         r"got 0"):
        eff.addBody(0.0, np.eye(3), z, z, z)
    with pytest.raises(ValueError, match=r"body index must be in \[0, 1\] \(2 bodies\), got 5"):
        eff.body(5)
    with pytest.raises(ValueError, match=r"thrDir_P must have a nonzero norm"):
        eff.addThruster(1, z, z, 1.0)
    j = eff.addThruster(1, z, [0.0, 0.0, 2.0], 0.5)
    with pytest.raises(ValueError, match=r"thrust \[N\] must be finite and >= 0, got -1"):
        eff.setThrust(j, -1.0)
    assert eff.getThrust(j) == 0.5 and eff.getNumThrusters() == 1


def test_a_body_or_thruster_added_after_the_spacecraft_linked_the_effector_is_refused():
    from Basilisk.simulation import spacecraft
    from Basilisk.utilities import SimulationBaseClass

    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", 10_000_000))
    sc = spacecraft.Spacecraft()
    eff = _effector()
    z = [0.0, 0.0, 0.0]
    eff.addBody(20.0, np.eye(3), z, [1.0, 0.0, 0.0], z)
    sc.addStateEffector(eff)
    sim.AddModelToTask("t", sc)
    sim.InitializeSimulation()
    with pytest.raises(RuntimeError, match=r"add every body before InitializeSimulation"):
        eff.addBody(1.0, np.eye(3), z, z, z)
    with pytest.raises(RuntimeError, match=r"add every thruster before InitializeSimulation"):
        eff.addThruster(0, z, [1.0, 0.0, 0.0], 1.0)


def test_a_bodys_gimbal_profile_without_its_table_is_refused_naming_the_body():
    from Basilisk.simulation import spacecraft
    from Basilisk.utilities import SimulationBaseClass
    from gimbalkit_bsk import messaging

    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", 10_000_000))
    sc = spacecraft.Spacecraft()
    eff = _effector()
    eff.ModelTag = "bodies"
    z = [0.0, 0.0, 0.0]
    eff.addBody(20.0, np.eye(3), z, [1.0, 0.0, 0.0], z)
    eff.addBody(30.0, np.eye(3), z, [2.0, 0.0, 0.0], z, 0)
    msg = messaging.GimbalMotionProfileMsg()
    eff.body(1).gimbalMotionProfileInMsg.subscribeTo(msg)
    sc.addStateEffector(eff)
    sim.AddModelToTask("t", sc)
    with pytest.raises((RuntimeError, ValueError),
                       match=r'"bodies"\.body\(1\)\.gimbalMotionProfileInMsg is connected but no '
                             r"gimbal table is set: call setBodyGimbalTable\(1, "):
        sim.InitializeSimulation()
