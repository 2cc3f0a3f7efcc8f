"""gimbalkit inside Basilisk: gimbalkit's stepper motor, step controller, gimbal profiler and
single-axis drive as Basilisk modules (a bsk-sdk extension, see docs/basilisk.md).

    from gimbalkit_bsk import stepperMotor, stepController, gimbalProfiler
    motor = stepperMotor.StepperMotor()          # same setters as Basilisk's stepperMotor

The modules are Basilisk ``SysModel`` objects: add them to a Basilisk task, connect them with
``subscribeTo``. ``gimbalProfiler.GimbalProfiler.prescribedRotationOutMsg`` feeds Basilisk's
``prescribedMotionStateEffector``, as does
``singleAxisProfiler.SingleAxisProfiler.prescribedRotationOutMsg`` (docs/single_axis.md). The
extension's own message types (``StepperMotorProfileMsg``, ``GimbalAnglesMsg``,
``MotorStepCountsMsg``, ``GimbalTipTiltRefMsg``, ``GimbalMotionProfileMsg``, ...) are in
``gimbalkit_bsk.messaging``. ``gimbalkit_bsk.host.BasiliskHost`` runs gimbalkit's chain builder
(``gimbalkit.chain.build_chain``) on Basilisk's simulation and spacecraft; it needs gimbalkit.
"""
from ._bsk_compatibility import EXPECTED_BSK_VERSION, check_basilisk_compatibility

check_basilisk_compatibility()  # before any native module: Basilisk must be the pinned release

from . import messaging  # noqa: E402  registers the extension's message types first

__version__ = "0.1.0"
__all__ = ["EXPECTED_BSK_VERSION", "messaging", "stepperMotor", "stepController",
           "gimbalProfiler", "singleAxisProfiler", "exactPrescribedMotionStateEffector",
           "svIntegratorSplitRK4"]
