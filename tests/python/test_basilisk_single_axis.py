"""gimbalkit_bsk's SingleAxisProfiler (docs/single_axis.md) inside Basilisk: Basilisk message types
in and out, the same values as gimbalkit's own module on the same commands, Basilisk's stepperMotor
driving it (motor-state input), setter and Reset errors, and exact coupling: a Basilisk spacecraft
with ExactPrescribedMotionStateEffector on the drive's analytic profile conserves its momenta to
round-off, where Basilisk's prescribedMotionStateEffector on the samples drifts.

Skipped when Basilisk or the extension is not installed (pip install '.[basilisk]' ./swig);
GIMBALKIT_REQUIRE_BASILISK=1 turns the skip into a failure (CI)."""
import math

import numpy as np
import pytest
from basilisk_required import require_basilisk_and_extension

require_basilisk_and_extension()

import gimbalkit as gk  # noqa: E402
from Basilisk.architecture import messaging  # noqa: E402
from Basilisk.simulation import prescribedMotionStateEffector, spacecraft  # noqa: E402
from Basilisk.simulation import stepperMotor as bskStepperMotor  # noqa: E402
from Basilisk.utilities import SimulationBaseClass, macros  # noqa: E402
from gimbalkit_bsk import exactPrescribedMotionStateEffector as exact  # noqa: E402
from gimbalkit_bsk import singleAxisProfiler, stepperMotor, svIntegratorSplitRK4  # noqa: E402

DEG = math.pi / 180.0
STEP_ANGLE = 1.8 * DEG
STEP_TIME = 0.1370000013  # [s] no multiple of the tasks' periods
GEAR = 2.5
AXIS = np.array([0.3, -1.0, 0.4])
SIGMA_P0M = np.array([0.1, 0.05, -0.2])
EPS = np.finfo(float).eps


def bsk_drive(motor=None):
    drive = singleAxisProfiler.SingleAxisProfiler()
    drive.ModelTag = "arrayDrive"
    drive.setHingeAxis_M(AXIS)
    drive.setGearRatio(GEAR)
    drive.setSigma_P0M(SIGMA_P0M)
    drive.setProfileHorizon(0.11)
    if motor is not None:
        drive.motorProfileInMsg.subscribeTo(motor.stepperMotorProfileOutMsg)
        drive.motorInMsg.subscribeTo(motor.stepperMotorOutMsg)
    return drive


def bsk_motor(steps, step_time=STEP_TIME):
    motor = stepperMotor.StepperMotor()
    motor.ModelTag = "arrayMotor"
    motor.setThetaInit(0.2)
    motor.setStepAngle(STEP_ANGLE)
    motor.setStepTime(step_time)
    cmd = messaging.MotorStepCommandMsg().write(
        messaging.MotorStepCommandMsgPayload(stepsCommanded=steps))
    motor.motorStepCommandInMsg.subscribeTo(cmd)
    return motor, cmd


def test_setters_validate_and_getters_report():
    drive = singleAxisProfiler.SingleAxisProfiler()
    with pytest.raises(ValueError, match="gearRatio"):
        drive.setGearRatio(0.0)
    with pytest.raises(ValueError, match="hingeAxis_M must be finite"):
        drive.setHingeAxis_M([math.nan, 0.0, 0.0])
    with pytest.raises(ValueError, match="limitAction"):
        drive.setLimitAction("ignore")
    with pytest.raises(ValueError, match="motorInput"):
        drive.setMotorInput("torque")
    with pytest.raises(ValueError, match="thetaMin <= thetaMax"):
        drive.setJointLimits(1.0, -1.0)
    drive.setGearRatio(4.0)
    drive.setJointLimits(-0.5, 0.5)
    drive.setMotorInput("state")
    assert drive.getGearRatio() == 4.0 and drive.getThetaMax() == 0.5
    assert drive.getMotorInput() == "state" and drive.getLimitAction() == "reject"
    with pytest.raises(ValueError, match="You tried to add this variable"):
        drive.gearRatio = 3.0  # protectAllClasses: no unknown attributes


def test_zero_axis_and_missing_input_are_reset_errors_naming_them():
    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", macros.sec2nano(0.1)))
    motor, _ = bsk_motor(3)
    drive = bsk_drive(motor)
    drive.setHingeAxis_M([0.0, 0.0, 0.0])
    sim.AddModelToTask("t", motor, 2)
    sim.AddModelToTask("t", drive, 1)
    zero_axis = r"arrayDrive config: hingeAxis_M.*\[0, 0, 0\]"
    with pytest.raises((RuntimeError, ValueError), match=zero_axis):
        sim.InitializeSimulation()
    lone = bsk_drive()
    with pytest.raises((RuntimeError, ValueError), match="motorProfileInMsg"):
        lone.Reset(0)


def run_pair(steps=17, stop_s=3.0, period_s=0.1):
    """gimbalkit_bsk's motor + drive in Basilisk, and gimbalkit's own in gimbalkit's scheduler,
    on the same command and ticks: their recorded outputs."""
    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", macros.sec2nano(period_s)))
    motor, cmd = bsk_motor(steps)
    drive = bsk_drive(motor)
    sim.AddModelToTask("t", motor, 2)
    sim.AddModelToTask("t", drive, 1)
    recs = {"rot": drive.prescribedRotationOutMsg.recorder(),
            "joint": drive.hingedRigidBodyOutMsg.recorder()}
    for r in recs.values():
        sim.AddModelToTask("t", r)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(stop_s))
    sim.ExecuteSimulation()

    gsim = gk.SimBaseClass()
    gsim.CreateNewProcess("p", 1).addTask(gsim.CreateNewTask("t", macros.sec2nano(period_s)), 1)
    gm = gk.StepperMotor()
    gm.config.thetaInit = 0.2
    gm.config.stepAngle = STEP_ANGLE
    gm.config.stepTime = STEP_TIME
    gcmd = gk.MotorStepCommandMsg().write(gk.MotorStepCommandMsgPayload(stepsCommanded=steps))
    gm.motorStepCommandInMsg.subscribeTo(gcmd)
    gd = gk.SingleAxisProfiler()
    gd.config.hingeAxis_M = AXIS
    gd.config.gearRatio = GEAR
    gd.config.sigma_P0M = SIGMA_P0M
    gd.config.profileHorizon = 0.11
    gd.motorProfileInMsg.subscribeTo(gm.stepperMotorProfileOutMsg)
    grot = gd.prescribedRotationOutMsg.recorder()
    gjoint = gd.hingedRigidBodyOutMsg.recorder()
    gsim.AddModelToTask("t", gm, 3)
    gsim.AddModelToTask("t", gd, 2)
    gsim.AddModelToTask("t", grot, 1)
    gsim.AddModelToTask("t", gjoint, 1)
    gsim.InitializeSimulation()
    gsim.ConfigureStopTime(macros.sec2nano(stop_s))
    gsim.ExecuteSimulation()
    return recs, {"rot": grot, "joint": gjoint}, drive


def test_same_values_as_gimbalkits_module_in_basilisk_messages():
    bsk, ours, drive = run_pair()
    assert isinstance(drive.hingedRigidBodyOutMsg, messaging.HingedRigidBodyMsg)
    np.testing.assert_array_equal(bsk["rot"].times(), ours["rot"].times())
    for f in ("sigma_PM", "omega_PM_P", "omegaPrime_PM_P"):
        np.testing.assert_array_equal(np.asarray(getattr(bsk["rot"], f)),
                                      np.asarray(getattr(ours["rot"], f)), err_msg=f)
    for f in ("theta", "thetaDot"):
        np.testing.assert_array_equal(np.asarray(getattr(bsk["joint"], f)),
                                      np.asarray(getattr(ours["joint"], f)), err_msg=f)
    assert bsk["joint"].theta[-1] == pytest.approx((0.2 + 17 * STEP_ANGLE) / GEAR, abs=1e-15)
    # Basilisk's effector accepts the output.
    eff = prescribedMotionStateEffector.PrescribedMotionStateEffector()
    eff.prescribedRotationInMsg.subscribeTo(drive.prescribedRotationOutMsg)


def test_basilisks_stepper_drives_it_in_state_mode():
    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", macros.sec2nano(0.1)))
    stepper = bskStepperMotor.StepperMotor()
    stepper.setThetaInit(0.0)
    stepper.setStepAngle(STEP_ANGLE)
    stepper.setStepTime(1.0)
    cmd = messaging.MotorStepCommandMsg().write(
        messaging.MotorStepCommandMsgPayload(stepsCommanded=3))
    stepper.motorStepCommandInMsg.subscribeTo(cmd)
    drive = bsk_drive()
    drive.setMotorInput("state")
    drive.motorInMsg.subscribeTo(stepper.stepperMotorOutMsg)
    m = stepper.stepperMotorOutMsg.recorder()
    j = drive.hingedRigidBodyOutMsg.recorder()
    sim.AddModelToTask("t", stepper, 2)
    sim.AddModelToTask("t", drive, 1)
    sim.AddModelToTask("t", m)
    sim.AddModelToTask("t", j)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(4.0))
    sim.ExecuteSimulation()
    np.testing.assert_array_equal(np.asarray(j.theta), np.asarray(m.theta) / GEAR)
    np.testing.assert_array_equal(np.asarray(j.thetaDot), np.asarray(m.thetaDot) / GEAR)
    assert np.asarray(j.theta)[-1] == pytest.approx(3 * STEP_ANGLE / GEAR, abs=1e-15)


def spacecraft_run(exact_effector, stop_s=8.0):
    """A free Basilisk spacecraft with the drive's body as a prescribed-motion effector; the
    drive turns 8 steps out and 5 back (0.53 s steps: RK4's truncation at 10 ms stays at
    round-off). Returns the momentum drift and the exchange."""
    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("fsw", 10).addTask(sim.CreateNewTask("drive", macros.sec2nano(0.1)))
    sim.CreateNewProcess("dyn", 0).addTask(sim.CreateNewTask("dyn", macros.sec2nano(0.01)))
    motor, cmd = bsk_motor(8, step_time=0.5300000017)
    drive = bsk_drive(motor)
    sc = spacecraft.Spacecraft()
    sc.ModelTag = "sc"
    sc.hub.mHub = 400.0
    sc.hub.IHubPntBc_B = np.array([[300.0, 10.0, -5.0], [10.0, 250.0, 8.0], [-5.0, 8.0, 200.0]])
    sc.hub.r_BcB_B = np.array([0.05, -0.1, 0.02])
    sc.hub.sigma_BNInit = np.array([0.1, -0.2, 0.3])
    eff = (exact.ExactPrescribedMotionStateEffector() if exact_effector
           else prescribedMotionStateEffector.PrescribedMotionStateEffector())
    eff.ModelTag = "array"
    eff.setMass(40.0)
    eff.setIPntPc_P(np.array([[30.0, 0.0, 0.0], [0.0, 5.0, 0.0], [0.0, 0.0, 30.0]]))
    eff.setR_PcP_P(np.array([0.0, 2.0, 0.1]))
    eff.setR_MB_B(np.array([0.8, 0.3, -0.2]))
    eff.setSigma_MB(np.array([0.0, 0.2, -0.1]))
    joint0 = 0.2 / GEAR
    eff.setSigma_PM(np.asarray(gk.SingleAxisDrive(AXIS, GEAR, SIGMA_P0M).rotationAt(joint0)
                               .sigma_PM))
    if exact_effector:
        eff.prescribedRotationProfileInMsg.subscribeTo(drive.prescribedRotationProfileOutMsg)
    else:
        eff.prescribedRotationInMsg.subscribeTo(drive.prescribedRotationOutMsg)
    eff.prescribedTranslationInMsg.subscribeTo(drive.prescribedTranslationOutMsg)
    sc.addStateEffector(eff)
    if exact_effector:
        sc.setIntegrator(svIntegratorSplitRK4.svIntegratorSplitRK4(sc))
    sim.AddModelToTask("drive", motor, 20)
    sim.AddModelToTask("drive", drive, 10)
    sim.AddModelToTask("dyn", sc, 20)
    sim.AddModelToTask("dyn", eff, 10)
    log = sc.logger(["totOrbAngMomPntN_N", "totRotAngMomPntC_N"])
    st = sc.scStateOutMsg.recorder()
    sim.AddModelToTask("dyn", log)
    sim.AddModelToTask("dyn", st)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(5.0))
    sim.ExecuteSimulation()
    cmd.write(messaging.MotorStepCommandMsgPayload(stepsCommanded=-5), macros.sec2nano(5.0))
    sim.ConfigureStopTime(macros.sec2nano(stop_s))
    sim.ExecuteSimulation()
    H = np.asarray(log.totOrbAngMomPntN_N) + np.asarray(log.totRotAngMomPntC_N)
    drift = np.abs(H - H[0]).max()
    exchange = np.abs(np.asarray(st.omega_BN_B)).max() * 300.0
    return drift, exchange


def test_exact_effector_on_the_drive_profile_conserves_momentum():
    drift, exchange = spacecraft_run(exact_effector=True)
    sampled, _ = spacecraft_run(exact_effector=False)
    print(f"Basilisk spacecraft + single-axis drive: |dH| = {drift:.2e} (exact effector), "
          f"{sampled:.2e} (Basilisk's effector) of {exchange:.2e} kg m^2/s exchanged")
    assert exchange > 1e-3
    assert drift <= 1e-11 * exchange, (drift, exchange)
    assert sampled > 1e3 * drift
