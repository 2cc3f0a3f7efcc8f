"""
gimbalkit compiled core (private; import gimbalkit instead)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
from . import _testing
__all__: list[str] = ['AlignmentSteps', 'BodyJumpImpulse', 'BodyKinematics', 'BodyOutputs', 'ConstantPrescribedSource', 'CouplingMode', 'ExecutionEntry', 'ExtForceTorqueMsg', 'ExtForceTorqueMsgPayload', 'ExtForceTorqueMsgReader', 'ExtForceTorqueMsgRecorder', 'FunctionPrescribedSource', 'GimbalAnglesMsg', 'GimbalAnglesMsgPayload', 'GimbalAnglesMsgReader', 'GimbalAnglesMsgRecorder', 'GimbalKinematics', 'GimbalMotionProfileMsg', 'GimbalMotionProfileMsgPayload', 'GimbalMotionProfileMsgReader', 'GimbalMotionProfileMsgRecorder', 'GimbalMotionState', 'GimbalProfiler', 'GimbalState', 'GimbalStep', 'GimbalTipTiltRefMsg', 'GimbalTipTiltRefMsgPayload', 'GimbalTipTiltRefMsgReader', 'GimbalTipTiltRefMsgRecorder', 'HingedRigidBodyMsg', 'HingedRigidBodyMsgPayload', 'HingedRigidBodyMsgReader', 'HingedRigidBodyMsgRecorder', 'HubAccelerations', 'HubConfig', 'HubDynamics', 'HubDynamicsConfig', 'HubDynamicsMsg', 'HubDynamicsMsgPayload', 'HubDynamicsMsgReader', 'HubDynamicsMsgRecorder', 'HubInputs', 'HubOutputs', 'HubPropagator', 'HubState', 'IntegrationOptions', 'IntegrationStats', 'JointAngleLimits', 'Limit', 'LookupTable', 'MotionPhase', 'MotionStep', 'MotorPairKinematics', 'MotorStepCommandMsg', 'MotorStepCommandMsgPayload', 'MotorStepCommandMsgReader', 'MotorStepCommandMsgRecorder', 'MotorStepCountsMsg', 'MotorStepCountsMsgPayload', 'MotorStepCountsMsgReader', 'MotorStepCountsMsgRecorder', 'MsgHeader', 'NodeCrossing', 'PrescribedBodyConfig', 'PrescribedBodyPorts', 'PrescribedBodyStateMsg', 'PrescribedBodyStateMsgPayload', 'PrescribedBodyStateMsgReader', 'PrescribedBodyStateMsgRecorder', 'PrescribedMotionSource', 'PrescribedRotationMsg', 'PrescribedRotationMsgPayload', 'PrescribedRotationMsgReader', 'PrescribedRotationMsgRecorder', 'PrescribedRotationProfileMsg', 'PrescribedRotationProfileMsgPayload', 'PrescribedRotationProfileMsgReader', 'PrescribedRotationProfileMsgRecorder', 'PrescribedRotationSegmentPayload', 'PrescribedState', 'PrescribedTranslationMsg', 'PrescribedTranslationMsgPayload', 'PrescribedTranslationMsgReader', 'PrescribedTranslationMsgRecorder', 'PrincipalRotation', 'RotationSegment', 'RotationState', 'SCStatesMsg', 'SCStatesMsgPayload', 'SCStatesMsgReader', 'SCStatesMsgRecorder', 'SegmentRotationSource', 'SimBaseClass', 'SingleAxisDrive', 'SingleAxisProfiler', 'SingleAxisState', 'SingleAxisStep', 'SmoothMotionParams', 'SmoothPrescribedSource', 'SpacecraftHubDynamics', 'StepController', 'StepCountSolution', 'StepDescription', 'StepRange', 'StepperKinematics', 'StepperMotion', 'StepperMotor', 'StepperMotorMsg', 'StepperMotorMsgPayload', 'StepperMotorMsgReader', 'StepperMotorMsgRecorder', 'StepperMotorProfileMsg', 'StepperMotorProfileMsgPayload', 'StepperMotorProfileMsgReader', 'StepperMotorProfileMsgRecorder', 'StepperParams', 'StepperProfile', 'StepperRun', 'StepperState', 'StopPoint', 'SysModel', 'SysModelTask', 'SysProcess', 'THRArrayCmdForceMsg', 'THRArrayCmdForceMsgPayload', 'THRArrayCmdForceMsgReader', 'THRArrayCmdForceMsgRecorder', 'TableInterpolation', 'ThrustAlignment', 'ThrusterConfig', 'TipTiltLimits', 'TreeKinematics', 'VelocityJumpEvent', 'accumulatedWork', 'bmatMrp', 'c1', 'c2', 'c3', 'day2nano', 'dcmToEp', 'dcmToEuler2', 'dcmToMrp', 'dcmToPrv', 'describedStep', 'describedSteps', 'energyBalanceResidual', 'epCompose', 'epRelative', 'epToDcm', 'epToMrp', 'epToPrv', 'euler2Rates', 'euler2ToDcm', 'euler3ToDcm', 'evaluateGimbal', 'evaluateGimbalMany', 'evaluateGimbalMotion', 'evaluateMotion', 'evaluatePrescribedProfile', 'evaluateSingleAxis', 'evaluateSingleAxisMany', 'findAngleLimitViolation', 'findJointLimitViolation', 'findLimitViolation', 'findTableLimitViolation', 'gimbalFromMotorStates', 'gimbalStepsInWindow', 'hour2nano', 'hubStep', 'kDcmOrthoTol', 'kEuler2Singular', 'kHub', 'kMaxProfileSegments', 'kMaxThrusters', 'kPrvSmallAngle', 'kSlerpSmallAngle', 'kVelocityJumpRelTol', 'makePrescribedProfile', 'mechanicalEnergy', 'min2nano', 'motionEndTime', 'motionFromPayload', 'motionPhaseAt', 'motorAnglesForTipTilt', 'mrpCompose', 'mrpRate', 'mrpRelative', 'mrpShadow', 'mrpSwitch', 'mrpToDcm', 'mrpToEp', 'mrpToPrv', 'nano2day', 'nano2hour', 'nano2min', 'nano2sec', 'normalizeColumnName', 'normalizedAxis', 'principalRotationToDcm', 'profileBreakpoints', 'profileSegments', 'prvAdd', 'prvSubtract', 'prvToDcm', 'prvToEp', 'prvToMrp', 'relativeEnergyBalanceResidual', 'relativeWork', 'requireInertia', 'requireSequential', 'sec2nano', 'singleAxisDcm', 'singleAxisFromMotorState', 'singleAxisStepsInWindow', 'slerp', 'stepCountsForTipTilt', 'stepNodeCrossings', 'stepSegment', 'stepsMeeting', 'stopIfCommandedAt', 'tableColumnAliases', 'tableFingerprint', 'tableRateAxis', 'thrustAlignmentSteps', 'thrustLineOffset', 'thrustThroughPoint', 'tilde', 'toProfilePayload', 'validateConfig', 'validatePrescribedProfile']
class PrincipalRotation:
    def __init__(self, axis: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], angle: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def angle(self) -> float:
        ...
    @property
    def axis(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
class Limit:
    """
    Which one-sided limit to take where an acceleration jumps.
    
    Members:
    
      kLeft
    
      kRight
    """
    __members__: typing.ClassVar[dict[str, Limit]]
    kLeft: typing.ClassVar[Limit]
    kRight: typing.ClassVar[Limit]
    @typing.overload
    def __eq__(self, other: Limit) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Limit) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class RotationSegment:
    """
    Rest-to-rest bang-bang rotation [P(t)M] = R(Phi(t), axis) [P0M].
    """
    def __init__(self, t0: typing.SupportsFloat | typing.SupportsIndex, tf: typing.SupportsFloat | typing.SupportsIndex, dcm_P0M: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], axis_P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], phiRef: typing.SupportsFloat | typing.SupportsIndex, joint: typing.SupportsInt | typing.SupportsIndex = 0, jointAngle: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def ts(self) -> float:
        """
        [s] switch time
        """
    @property
    def axis_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        unit rotation axis
        """
    @axis_P.setter
    def axis_P(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def dcm_P0M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        attitude at t0
        """
    @dcm_P0M.setter
    def dcm_P0M(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> None:
        ...
    @property
    def joint(self) -> int:
        """
        [-] joint driving the segment (gimbal motor 1 or 2; 0 none)
        """
    @joint.setter
    def joint(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def jointAngle(self) -> float:
        """
        [rad] joint angle covered (nonzero when joint != 0)
        """
    @jointAngle.setter
    def jointAngle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phiRef(self) -> float:
        """
        [rad] angle covered
        """
    @phiRef.setter
    def phiRef(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t0(self) -> float:
        """
        [s] start
        """
    @t0.setter
    def t0(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tf(self) -> float:
        """
        [s] end
        """
    @tf.setter
    def tf(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RotationState:
    """
    Prescribed rotation of P relative to M.
    """
    def __init__(self) -> None:
        ...
    @property
    def dcm_PM(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        [PM]
        """
    @property
    def omegaPrime_PM_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s^2]
        """
    @property
    def omega_PM_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s]
        """
    @property
    def sigma_PM(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        short-set MRP of [PM]
        """
class SysModel:
    """
    Base of every module; subclass it in Python to prototype a module (override Reset and UpdateState, call super().__init__()).
    """
    ModelTag: str
    def Reset(self, CurrentSimNanos: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def UpdateState(self, CurrentSimNanos: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __init__(self) -> None:
        ...
    def displayName(self) -> str:
        ...
    @property
    def moduleID(self) -> int:
        ...
class MsgHeader:
    """
    Header of a message (read-only copy).
    """
    def __repr__(self) -> str:
        ...
    @property
    def isLinked(self) -> bool:
        ...
    @property
    def isWritten(self) -> bool:
        ...
    @property
    def moduleID(self) -> int:
        ...
    @property
    def timeWritten(self) -> int:
        ...
    @property
    def writeCount(self) -> int:
        ...
class SysModelTask:
    """
    A task: models run at firstStart + k * period.
    """
    def __repr__(self) -> str:
        ...
    @property
    def FirstTaskTime(self) -> int:
        """
        [ns] time of the first tick
        """
    @property
    def NextStartTime(self) -> int:
        """
        [ns] time of the next tick to run
        """
    @property
    def TaskName(self) -> str:
        ...
    @property
    def TaskPeriod(self) -> int:
        """
        [ns] period
        """
    @property
    def ticksRun(self) -> int:
        """
        ticks run since InitializeSimulation
        """
class SysProcess:
    """
    A process: a prioritised group of tasks.
    """
    def __repr__(self) -> str:
        ...
    def addTask(self, newTask: SysModelTask, taskPriority: typing.SupportsInt | typing.SupportsIndex = -1) -> None:
        """
        Add a task of this simulation (higher taskPriority runs first at equal times).
        """
    @property
    def processName(self) -> str:
        ...
    @property
    def processPriority(self) -> int:
        ...
class ExecutionEntry:
    """
    One model in the execution order.
    """
    def __repr__(self) -> str:
        ...
    @property
    def modelName(self) -> str:
        ...
    @property
    def modelPriority(self) -> int:
        ...
    @property
    def processName(self) -> str:
        ...
    @property
    def processPriority(self) -> int:
        ...
    @property
    def taskName(self) -> str:
        ...
    @property
    def taskPriority(self) -> int:
        ...
class SimBaseClass:
    """
    The simulation (Basilisk's SimBaseClass); the run loop is C++.
    """
    def AddModelToTask(self, TaskName: str, NewModel: SysModel, ModelPriority: typing.SupportsInt | typing.SupportsIndex = -1) -> None:
        """
        Add a model (kept alive by the simulation); higher priority runs first.
        """
    def ConfigureStopTime(self, TimeStop: typing.Any) -> None:
        """
        [ns] stop time of the next ExecuteSimulation.
        """
    def CreateNewProcess(self, procName: str, priority: typing.SupportsInt | typing.SupportsIndex = -1) -> SysProcess:
        """
        New process; at equal times higher-priority processes run first.
        """
    def CreateNewTask(self, TaskName: str, TaskRate: typing.Any, InputDelay: typing.Any = 0, FirstStart: typing.Any = 0) -> SysModelTask:
        """
        New task ticking at FirstStart + k * TaskRate [ns]; add it to a process.
        """
    def ExecuteSimulation(self, force: bool = False) -> None:
        """
        Run every tick with time <= the stop time not run yet. A run above the limits of gimbalkit.checks (ticks per task, recorder memory) is refused unless force. Ctrl-C (KeyboardInterrupt) stops it between ticks: interrupted is then True, CurrentNanos the time of the last tick run, and ExecuteSimulation goes on from there.
        """
    def InitializeSimulation(self) -> None:
        """
        Reset(0) every model in execution order; time back to 0.
        """
    def ShowExecutionOrder(self) -> None:
        ...
    def __init__(self) -> None:
        ...
    def executionOrder(self) -> list[ExecutionEntry]:
        """
        Every model in execution order (the order at equal times).
        """
    @property
    def CurrentNanos(self) -> int:
        """
        [ns] 0 after InitializeSimulation, the stop time after a run (the last tick's time after an interrupted one).
        """
    @property
    def StopTime(self) -> int:
        """
        [ns] configured stop time
        """
    @property
    def TotalSim(self) -> SimBaseClass:
        """
        This object (Basilisk scripts read sim.TotalSim.CurrentNanos).
        """
    @property
    def interrupted(self) -> bool:
        """
        True when the last ExecuteSimulation was interrupted.
        """
class MotorStepCommandMsgPayload:
    """
    Stepper motor step command (Basilisk).
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: MotorStepCommandMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def stepsCommanded(self) -> int:
        """
        [steps] signed number of steps to take
        """
    @stepsCommanded.setter
    def stepsCommanded(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class MotorStepCommandMsg:
    """
    Message carrying a MotorStepCommandMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> MotorStepCommandMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> MotorStepCommandMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> MotorStepCommandMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: MotorStepCommandMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> MotorStepCommandMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class MotorStepCommandMsgReader:
    """
    Input port reading a MotorStepCommandMsg.
    """
    def __call__(self) -> MotorStepCommandMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> MotorStepCommandMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: MotorStepCommandMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class MotorStepCommandMsgRecorder(SysModel):
    """
    Recorder of a MotorStepCommandMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('stepsCommanded')
    def __init__(self, msg: MotorStepCommandMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> MotorStepCommandMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inMsg(self) -> MotorStepCommandMsgReader:
        ...
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def stepsCommanded(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        [steps] signed number of steps to take (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
class StepperMotorMsgPayload:
    """
    Stepper motor state (Basilisk).
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: StepperMotorMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def stepCount(self) -> int:
        """
        [steps] steps of that command completed so far
        """
    @stepCount.setter
    def stepCount(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stepsCommanded(self) -> int:
        """
        [steps] steps of the command in progress
        """
    @stepsCommanded.setter
    def stepsCommanded(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def theta(self) -> float:
        """
        [rad] motor angle
        """
    @theta.setter
    def theta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thetaDDot(self) -> float:
        """
        [rad/s^2] motor angular acceleration
        """
    @thetaDDot.setter
    def thetaDDot(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thetaDot(self) -> float:
        """
        [rad/s] motor angle rate
        """
    @thetaDot.setter
    def thetaDot(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class StepperMotorMsg:
    """
    Message carrying a StepperMotorMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> StepperMotorMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> StepperMotorMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> StepperMotorMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: StepperMotorMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> StepperMotorMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class StepperMotorMsgReader:
    """
    Input port reading a StepperMotorMsg.
    """
    def __call__(self) -> StepperMotorMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> StepperMotorMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: StepperMotorMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class StepperMotorMsgRecorder(SysModel):
    """
    Recorder of a StepperMotorMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('theta', 'thetaDot', 'thetaDDot', 'stepsCommanded', 'stepCount')
    def __init__(self, msg: StepperMotorMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> StepperMotorMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inMsg(self) -> StepperMotorMsgReader:
        ...
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def stepCount(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        [steps] steps of that command completed so far (one row per sample)
        """
    @property
    def stepsCommanded(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        [steps] steps of the command in progress (one row per sample)
        """
    @property
    def theta(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad] motor angle (one row per sample)
        """
    @property
    def thetaDDot(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s^2] motor angular acceleration (one row per sample)
        """
    @property
    def thetaDot(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s] motor angle rate (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
class PrescribedRotationMsgPayload:
    """
    Prescribed rotational states (Basilisk).
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: PrescribedRotationMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def omegaPrime_PM_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s^2] P-frame derivative of omega_PM_P
        """
    @omegaPrime_PM_P.setter
    def omegaPrime_PM_P(self, arg1: typing.Any) -> None:
        ...
    @property
    def omega_PM_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s] angular velocity of P relative to M, P
        """
    @omega_PM_P.setter
    def omega_PM_P(self, arg1: typing.Any) -> None:
        ...
    @property
    def sigma_PM(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [-] MRP of P relative to M
        """
    @sigma_PM.setter
    def sigma_PM(self, arg1: typing.Any) -> None:
        ...
class PrescribedRotationMsg:
    """
    Message carrying a PrescribedRotationMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> PrescribedRotationMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> PrescribedRotationMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> PrescribedRotationMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: PrescribedRotationMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> PrescribedRotationMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class PrescribedRotationMsgReader:
    """
    Input port reading a PrescribedRotationMsg.
    """
    def __call__(self) -> PrescribedRotationMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> PrescribedRotationMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: PrescribedRotationMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class PrescribedRotationMsgRecorder(SysModel):
    """
    Recorder of a PrescribedRotationMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('omega_PM_P', 'omegaPrime_PM_P', 'sigma_PM')
    def __init__(self, msg: PrescribedRotationMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> PrescribedRotationMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inMsg(self) -> PrescribedRotationMsgReader:
        ...
    @property
    def omegaPrime_PM_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s^2] P-frame derivative of omega_PM_P (one row per sample)
        """
    @property
    def omega_PM_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s] angular velocity of P relative to M, P (one row per sample)
        """
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def sigma_PM(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [-] MRP of P relative to M (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
class PrescribedTranslationMsgPayload:
    """
    Prescribed translational states (Basilisk).
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: PrescribedTranslationMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def rPrimePrime_PM_M(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s^2] M-frame derivative of rPrime_PM_M
        """
    @rPrimePrime_PM_M.setter
    def rPrimePrime_PM_M(self, arg1: typing.Any) -> None:
        ...
    @property
    def rPrime_PM_M(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s] M-frame derivative of r_PM_M
        """
    @rPrime_PM_M.setter
    def rPrime_PM_M(self, arg1: typing.Any) -> None:
        ...
    @property
    def r_PM_M(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m] position of P's origin relative to M's, M components
        """
    @r_PM_M.setter
    def r_PM_M(self, arg1: typing.Any) -> None:
        ...
class PrescribedTranslationMsg:
    """
    Message carrying a PrescribedTranslationMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> PrescribedTranslationMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> PrescribedTranslationMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> PrescribedTranslationMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: PrescribedTranslationMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> PrescribedTranslationMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class PrescribedTranslationMsgReader:
    """
    Input port reading a PrescribedTranslationMsg.
    """
    def __call__(self) -> PrescribedTranslationMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> PrescribedTranslationMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: PrescribedTranslationMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class PrescribedTranslationMsgRecorder(SysModel):
    """
    Recorder of a PrescribedTranslationMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('r_PM_M', 'rPrime_PM_M', 'rPrimePrime_PM_M')
    def __init__(self, msg: PrescribedTranslationMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> PrescribedTranslationMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inMsg(self) -> PrescribedTranslationMsgReader:
        ...
    @property
    def onChange(self) -> bool:
        ...
    @property
    def rPrimePrime_PM_M(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s^2] M-frame derivative of rPrime_PM_M (one row per sample)
        """
    @property
    def rPrime_PM_M(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s] M-frame derivative of r_PM_M (one row per sample)
        """
    @property
    def r_PM_M(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m] position of P's origin relative to M's, M components (one row per sample)
        """
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
class HingedRigidBodyMsgPayload:
    """
    Hinge angle and rate (Basilisk).
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: HingedRigidBodyMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def theta(self) -> float:
        """
        [rad] hinge angle
        """
    @theta.setter
    def theta(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thetaDot(self) -> float:
        """
        [rad/s] hinge angle rate
        """
    @thetaDot.setter
    def thetaDot(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class HingedRigidBodyMsg:
    """
    Message carrying a HingedRigidBodyMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> HingedRigidBodyMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> HingedRigidBodyMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> HingedRigidBodyMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: HingedRigidBodyMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> HingedRigidBodyMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class HingedRigidBodyMsgReader:
    """
    Input port reading a HingedRigidBodyMsg.
    """
    def __call__(self) -> HingedRigidBodyMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> HingedRigidBodyMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: HingedRigidBodyMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class HingedRigidBodyMsgRecorder(SysModel):
    """
    Recorder of a HingedRigidBodyMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('theta', 'thetaDot')
    def __init__(self, msg: HingedRigidBodyMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> HingedRigidBodyMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inMsg(self) -> HingedRigidBodyMsgReader:
        ...
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def theta(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad] hinge angle (one row per sample)
        """
    @property
    def thetaDot(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s] hinge angle rate (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
class SCStatesMsgPayload:
    """
    Spacecraft hub states (Basilisk).
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: SCStatesMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def MRPSwitchCount(self) -> int:
        """
        [-] number of MRP shadow-set switches
        """
    @MRPSwitchCount.setter
    def MRPSwitchCount(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def TotalAccumDVBdy(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s] accumulated DV of the CM, B
        """
    @TotalAccumDVBdy.setter
    def TotalAccumDVBdy(self, arg1: typing.Any) -> None:
        ...
    @property
    def TotalAccumDV_BN_B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s] accumulated DV of B, B
        """
    @TotalAccumDV_BN_B.setter
    def TotalAccumDV_BN_B(self, arg1: typing.Any) -> None:
        ...
    @property
    def TotalAccumDV_CN_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s] accumulated DV of the CM, N
        """
    @TotalAccumDV_CN_N.setter
    def TotalAccumDV_CN_N(self, arg1: typing.Any) -> None:
        ...
    @property
    def nonConservativeAccelpntB_B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s^2] non-conservative acceleration of B
        """
    @nonConservativeAccelpntB_B.setter
    def nonConservativeAccelpntB_B(self, arg1: typing.Any) -> None:
        ...
    @property
    def omegaDot_BN_B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s^2] angular acceleration of B
        """
    @omegaDot_BN_B.setter
    def omegaDot_BN_B(self, arg1: typing.Any) -> None:
        ...
    @property
    def omega_BN_B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s] angular velocity of B, B components
        """
    @omega_BN_B.setter
    def omega_BN_B(self, arg1: typing.Any) -> None:
        ...
    @property
    def r_BN_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m] position of B, inertial components
        """
    @r_BN_N.setter
    def r_BN_N(self, arg1: typing.Any) -> None:
        ...
    @property
    def r_CN_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m] position of the system centre of mass
        """
    @r_CN_N.setter
    def r_CN_N(self, arg1: typing.Any) -> None:
        ...
    @property
    def sigma_BN(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [-] MRP of B relative to N
        """
    @sigma_BN.setter
    def sigma_BN(self, arg1: typing.Any) -> None:
        ...
    @property
    def v_BN_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s] velocity of B, inertial components
        """
    @v_BN_N.setter
    def v_BN_N(self, arg1: typing.Any) -> None:
        ...
    @property
    def v_CN_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s] velocity of the system centre of mass
        """
    @v_CN_N.setter
    def v_CN_N(self, arg1: typing.Any) -> None:
        ...
class SCStatesMsg:
    """
    Message carrying a SCStatesMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> SCStatesMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> SCStatesMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> SCStatesMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: SCStatesMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> SCStatesMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class SCStatesMsgReader:
    """
    Input port reading a SCStatesMsg.
    """
    def __call__(self) -> SCStatesMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> SCStatesMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: SCStatesMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class SCStatesMsgRecorder(SysModel):
    """
    Recorder of a SCStatesMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('r_BN_N', 'v_BN_N', 'r_CN_N', 'v_CN_N', 'sigma_BN', 'omega_BN_B', 'omegaDot_BN_B', 'TotalAccumDVBdy', 'TotalAccumDV_BN_B', 'TotalAccumDV_CN_N', 'nonConservativeAccelpntB_B', 'MRPSwitchCount')
    def __init__(self, msg: SCStatesMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> SCStatesMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def MRPSwitchCount(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [-] number of MRP shadow-set switches (one row per sample)
        """
    @property
    def TotalAccumDVBdy(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s] accumulated DV of the CM, B (one row per sample)
        """
    @property
    def TotalAccumDV_BN_B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s] accumulated DV of B, B (one row per sample)
        """
    @property
    def TotalAccumDV_CN_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s] accumulated DV of the CM, N (one row per sample)
        """
    @property
    def inMsg(self) -> SCStatesMsgReader:
        ...
    @property
    def nonConservativeAccelpntB_B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s^2] non-conservative acceleration of B (one row per sample)
        """
    @property
    def omegaDot_BN_B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s^2] angular acceleration of B (one row per sample)
        """
    @property
    def omega_BN_B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s] angular velocity of B, B components (one row per sample)
        """
    @property
    def onChange(self) -> bool:
        ...
    @property
    def r_BN_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m] position of B, inertial components (one row per sample)
        """
    @property
    def r_CN_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m] position of the system centre of mass (one row per sample)
        """
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def sigma_BN(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [-] MRP of B relative to N (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
    @property
    def v_BN_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s] velocity of B, inertial components (one row per sample)
        """
    @property
    def v_CN_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m/s] velocity of the system centre of mass (one row per sample)
        """
class StepperMotorProfileMsgPayload:
    """
    Analytic description of a stepper motor's motion.
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: StepperMotorProfileMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def moving(self) -> int:
        """
        [-] 1 while a step is in progress at the write time
        """
    @moving.setter
    def moving(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stepAngle(self) -> float:
        """
        [rad] signed angle of each step
        """
    @stepAngle.setter
    def stepAngle(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stepDuration(self) -> int:
        """
        [ns] duration of every step
        """
    @stepDuration.setter
    def stepDuration(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stepPosition(self) -> int:
        """
        [steps] cumulative signed steps since Reset
        """
    @stepPosition.setter
    def stepPosition(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stepStartTime(self) -> int:
        """
        [ns] start of the step in progress
        """
    @stepStartTime.setter
    def stepStartTime(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stepsPending(self) -> int:
        """
        [steps] signed steps of a command starting when those end
        """
    @stepsPending.setter
    def stepsPending(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stepsPendingStart(self) -> int:
        """
        [ns] earliest start of the pending steps (0: right after those)
        """
    @stepsPendingStart.setter
    def stepsPendingStart(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stepsRemaining(self) -> int:
        """
        [steps] steps from stepStartTime on
        """
    @stepsRemaining.setter
    def stepsRemaining(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def thetaStepStart(self) -> float:
        """
        [rad] angle at stepStartTime
        """
    @thetaStepStart.setter
    def thetaStepStart(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class StepperMotorProfileMsg:
    """
    Message carrying a StepperMotorProfileMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> StepperMotorProfileMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> StepperMotorProfileMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> StepperMotorProfileMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: StepperMotorProfileMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> StepperMotorProfileMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class StepperMotorProfileMsgReader:
    """
    Input port reading a StepperMotorProfileMsg.
    """
    def __call__(self) -> StepperMotorProfileMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> StepperMotorProfileMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: StepperMotorProfileMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class StepperMotorProfileMsgRecorder(SysModel):
    """
    Recorder of a StepperMotorProfileMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('stepPosition', 'moving', 'stepStartTime', 'stepDuration', 'thetaStepStart', 'stepAngle', 'stepsRemaining', 'stepsPending', 'stepsPendingStart')
    def __init__(self, msg: StepperMotorProfileMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> StepperMotorProfileMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inMsg(self) -> StepperMotorProfileMsgReader:
        ...
    @property
    def moving(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        [-] 1 while a step is in progress at the write time (one row per sample)
        """
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def stepAngle(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad] signed angle of each step (one row per sample)
        """
    @property
    def stepDuration(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] duration of every step (one row per sample)
        """
    @property
    def stepPosition(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        [steps] cumulative signed steps since Reset (one row per sample)
        """
    @property
    def stepStartTime(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] start of the step in progress (one row per sample)
        """
    @property
    def stepsPending(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        [steps] signed steps of a command starting when those end (one row per sample)
        """
    @property
    def stepsPendingStart(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] earliest start of the pending steps (0: right after those) (one row per sample)
        """
    @property
    def stepsRemaining(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        [steps] steps from stepStartTime on (one row per sample)
        """
    @property
    def thetaStepStart(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad] angle at stepStartTime (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
class GimbalAnglesMsgPayload:
    """
    Two-axis gimbal angles and rates.
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: GimbalAnglesMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def tilt(self) -> float:
        """
        [rad] second (tilt) angle
        """
    @tilt.setter
    def tilt(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tiltDot(self) -> float:
        """
        [rad/s] tilt rate
        """
    @tiltDot.setter
    def tiltDot(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tip(self) -> float:
        """
        [rad] first (tip) angle
        """
    @tip.setter
    def tip(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tipDot(self) -> float:
        """
        [rad/s] tip rate
        """
    @tipDot.setter
    def tipDot(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GimbalAnglesMsg:
    """
    Message carrying a GimbalAnglesMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> GimbalAnglesMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> GimbalAnglesMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> GimbalAnglesMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: GimbalAnglesMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> GimbalAnglesMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class GimbalAnglesMsgReader:
    """
    Input port reading a GimbalAnglesMsg.
    """
    def __call__(self) -> GimbalAnglesMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> GimbalAnglesMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: GimbalAnglesMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class GimbalAnglesMsgRecorder(SysModel):
    """
    Recorder of a GimbalAnglesMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('tip', 'tilt', 'tipDot', 'tiltDot')
    def __init__(self, msg: GimbalAnglesMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> GimbalAnglesMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inMsg(self) -> GimbalAnglesMsgReader:
        ...
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def tilt(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad] second (tilt) angle (one row per sample)
        """
    @property
    def tiltDot(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s] tilt rate (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
    @property
    def tip(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad] first (tip) angle (one row per sample)
        """
    @property
    def tipDot(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s] tip rate (one row per sample)
        """
class GimbalTipTiltRefMsgPayload:
    """
    Tip/tilt reference command.
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: GimbalTipTiltRefMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def tiltRef(self) -> float:
        """
        [rad] reference tilt angle
        """
    @tiltRef.setter
    def tiltRef(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tipRef(self) -> float:
        """
        [rad] reference tip angle
        """
    @tipRef.setter
    def tipRef(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GimbalTipTiltRefMsg:
    """
    Message carrying a GimbalTipTiltRefMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> GimbalTipTiltRefMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> GimbalTipTiltRefMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> GimbalTipTiltRefMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: GimbalTipTiltRefMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> GimbalTipTiltRefMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class GimbalTipTiltRefMsgReader:
    """
    Input port reading a GimbalTipTiltRefMsg.
    """
    def __call__(self) -> GimbalTipTiltRefMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> GimbalTipTiltRefMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: GimbalTipTiltRefMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class GimbalTipTiltRefMsgRecorder(SysModel):
    """
    Recorder of a GimbalTipTiltRefMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('tipRef', 'tiltRef')
    def __init__(self, msg: GimbalTipTiltRefMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> GimbalTipTiltRefMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inMsg(self) -> GimbalTipTiltRefMsgReader:
        ...
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def tiltRef(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad] reference tilt angle (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
    @property
    def tipRef(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad] reference tip angle (one row per sample)
        """
class PrescribedRotationSegmentPayload:
    """
    One rest-to-rest bang-bang rotation.
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: PrescribedRotationSegmentPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def axis_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [-] unit rotation axis
        """
    @axis_P.setter
    def axis_P(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint(self) -> int:
        """
        [-] joint (motor) driving the segment: 1 or 2; 0 none
        """
    @joint.setter
    def joint(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def jointAngle(self) -> float:
        """
        [rad] joint angle covered (nonzero for a joint)
        """
    @jointAngle.setter
    def jointAngle(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phiRef(self) -> float:
        """
        [rad] principal angle covered over the segment
        """
    @phiRef.setter
    def phiRef(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_P0M(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [-] MRP of the attitude at t0 relative to M
        """
    @sigma_P0M.setter
    def sigma_P0M(self, arg1: typing.Any) -> None:
        ...
    @property
    def t0(self) -> int:
        """
        [ns] segment start
        """
    @t0.setter
    def t0(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def tf(self) -> int:
        """
        [ns] segment end
        """
    @tf.setter
    def tf(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class PrescribedRotationProfileMsgPayload:
    """
    Analytic prescribed rotation over [validFrom, validUntil].
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: PrescribedRotationProfileMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def numSegments(self) -> int:
        """
        [-] number of valid entries in segments
        """
    @numSegments.setter
    def numSegments(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def segments(self) -> list:
        """
        the segments (list of 64 element references; assign a list of at most that many, the rest are reset)
        """
    @segments.setter
    def segments(self, arg1: typing.Any) -> None:
        ...
    @property
    def sigma_PM_start(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [-] attitude at validFrom at rest
        """
    @sigma_PM_start.setter
    def sigma_PM_start(self, arg1: typing.Any) -> None:
        ...
    @property
    def validFrom(self) -> int:
        """
        [ns] start of the window
        """
    @validFrom.setter
    def validFrom(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def validUntil(self) -> int:
        """
        [ns] end of the window
        """
    @validUntil.setter
    def validUntil(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class PrescribedRotationProfileMsg:
    """
    Message carrying a PrescribedRotationProfileMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> PrescribedRotationProfileMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> PrescribedRotationProfileMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> PrescribedRotationProfileMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: PrescribedRotationProfileMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> PrescribedRotationProfileMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class PrescribedRotationProfileMsgReader:
    """
    Input port reading a PrescribedRotationProfileMsg.
    """
    def __call__(self) -> PrescribedRotationProfileMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> PrescribedRotationProfileMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: PrescribedRotationProfileMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class PrescribedRotationProfileMsgRecorder(SysModel):
    """
    Recorder of a PrescribedRotationProfileMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('validFrom', 'validUntil', 'sigma_PM_start', 'numSegments')
    def __init__(self, msg: PrescribedRotationProfileMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> PrescribedRotationProfileMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inMsg(self) -> PrescribedRotationProfileMsgReader:
        ...
    @property
    def numSegments(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        [-] number of valid entries in segments (one row per sample)
        """
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def sigma_PM_start(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [-] attitude at validFrom at rest (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
    @property
    def validFrom(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] start of the window (one row per sample)
        """
    @property
    def validUntil(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] end of the window (one row per sample)
        """
class GimbalMotionProfileMsgPayload:
    """
    Both motors' descriptions and the gimbal's kinematic model over [validFrom, validUntil] (the table is shared with the consumer).
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: GimbalMotionProfileMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def clampToTable(self) -> int:
        """
        [-] 1: angles beyond the table hold its edge
        """
    @clampToTable.setter
    def clampToTable(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def kinematics(self) -> int:
        """
        [-] 0 step geodesic, 1 table
        """
    @kinematics.setter
    def kinematics(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def motor1(self) -> StepperMotorProfileMsgPayload:
        """
        motor 1's StepperMotorProfileMsgPayload
        """
    @motor1.setter
    def motor1(self, arg1: StepperMotorProfileMsgPayload) -> None:
        ...
    @property
    def motor2(self) -> StepperMotorProfileMsgPayload:
        """
        motor 2's StepperMotorProfileMsgPayload
        """
    @motor2.setter
    def motor2(self, arg1: StepperMotorProfileMsgPayload) -> None:
        ...
    @property
    def tableFingerprint(self) -> int:
        """
        [-] fingerprint of the table used
        """
    @tableFingerprint.setter
    def tableFingerprint(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def validFrom(self) -> int:
        """
        [ns] start of the window
        """
    @validFrom.setter
    def validFrom(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def validUntil(self) -> int:
        """
        [ns] end of the window
        """
    @validUntil.setter
    def validUntil(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class GimbalMotionProfileMsg:
    """
    Message carrying a GimbalMotionProfileMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> GimbalMotionProfileMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> GimbalMotionProfileMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> GimbalMotionProfileMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: GimbalMotionProfileMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> GimbalMotionProfileMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class GimbalMotionProfileMsgReader:
    """
    Input port reading a GimbalMotionProfileMsg.
    """
    def __call__(self) -> GimbalMotionProfileMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> GimbalMotionProfileMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: GimbalMotionProfileMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class GimbalMotionProfileMsgRecorder(SysModel):
    """
    Recorder of a GimbalMotionProfileMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('validFrom', 'validUntil', 'kinematics', 'clampToTable', 'tableFingerprint')
    def __init__(self, msg: GimbalMotionProfileMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> GimbalMotionProfileMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def clampToTable(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        [-] 1: angles beyond the table hold its edge (one row per sample)
        """
    @property
    def inMsg(self) -> GimbalMotionProfileMsgReader:
        ...
    @property
    def kinematics(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        [-] 0 step geodesic, 1 table (one row per sample)
        """
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def tableFingerprint(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [-] fingerprint of the table used (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
    @property
    def validFrom(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] start of the window (one row per sample)
        """
    @property
    def validUntil(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] end of the window (one row per sample)
        """
class HubDynamicsMsgPayload:
    """
    Hub + prescribed-body dynamics outputs.
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: HubDynamicsMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def H_C_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [kg m^2/s] total angular momentum about the system CM, N
        """
    @H_C_N.setter
    def H_C_N(self, arg1: typing.Any) -> None:
        ...
    @property
    def H_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [kg m^2/s] total angular momentum about N's origin, N
        """
    @H_N.setter
    def H_N(self, arg1: typing.Any) -> None:
        ...
    @property
    def P_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [kg m/s] total linear momentum, N components
        """
    @P_N.setter
    def P_N(self, arg1: typing.Any) -> None:
        ...
    @property
    def actuatorWork(self) -> float:
        """
        [J] work of every joint's actuators since Reset
        """
    @actuatorWork.setter
    def actuatorWork(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def energyBalanceResidual(self) -> float:
        """
        [J] energy change minus the work done since Reset
        """
    @energyBalanceResidual.setter
    def energyBalanceResidual(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def externalWork(self) -> float:
        """
        [J] work of extForceTorqueInMsg since Reset
        """
    @externalWork.setter
    def externalWork(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def orbKineticEnergy(self) -> float:
        """
        [J] orbital kinetic energy
        """
    @orbKineticEnergy.setter
    def orbKineticEnergy(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def potentialEnergy(self) -> float:
        """
        [J] gravitational potential energy
        """
    @potentialEnergy.setter
    def potentialEnergy(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def relativeEnergyBalanceResidual(self) -> float:
        """
        [J] kinetic energy change relative to the CM minus its work since Reset
        """
    @relativeEnergyBalanceResidual.setter
    def relativeEnergyBalanceResidual(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def relativeLoadWork(self) -> float:
        """
        [J] work of the loads on the motion relative to the CM since Reset
        """
    @relativeLoadWork.setter
    def relativeLoadWork(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rotKineticEnergy(self) -> float:
        """
        [J] rotational kinetic energy
        """
    @rotKineticEnergy.setter
    def rotKineticEnergy(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thrustWork(self) -> float:
        """
        [J] work of every thruster since Reset
        """
    @thrustWork.setter
    def thrustWork(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class HubDynamicsMsg:
    """
    Message carrying a HubDynamicsMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> HubDynamicsMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> HubDynamicsMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> HubDynamicsMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: HubDynamicsMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> HubDynamicsMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class HubDynamicsMsgReader:
    """
    Input port reading a HubDynamicsMsg.
    """
    def __call__(self) -> HubDynamicsMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> HubDynamicsMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: HubDynamicsMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class HubDynamicsMsgRecorder(SysModel):
    """
    Recorder of a HubDynamicsMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('P_N', 'H_N', 'H_C_N', 'rotKineticEnergy', 'orbKineticEnergy', 'potentialEnergy', 'actuatorWork', 'thrustWork', 'externalWork', 'energyBalanceResidual', 'relativeLoadWork', 'relativeEnergyBalanceResidual')
    def __init__(self, msg: HubDynamicsMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> HubDynamicsMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def H_C_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [kg m^2/s] total angular momentum about the system CM, N (one row per sample)
        """
    @property
    def H_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [kg m^2/s] total angular momentum about N's origin, N (one row per sample)
        """
    @property
    def P_N(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [kg m/s] total linear momentum, N components (one row per sample)
        """
    @property
    def actuatorWork(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [J] work of every joint's actuators since Reset (one row per sample)
        """
    @property
    def energyBalanceResidual(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [J] energy change minus the work done since Reset (one row per sample)
        """
    @property
    def externalWork(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [J] work of extForceTorqueInMsg since Reset (one row per sample)
        """
    @property
    def inMsg(self) -> HubDynamicsMsgReader:
        ...
    @property
    def onChange(self) -> bool:
        ...
    @property
    def orbKineticEnergy(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [J] orbital kinetic energy (one row per sample)
        """
    @property
    def potentialEnergy(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [J] gravitational potential energy (one row per sample)
        """
    @property
    def relativeEnergyBalanceResidual(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [J] kinetic energy change relative to the CM minus its work since Reset (one row per sample)
        """
    @property
    def relativeLoadWork(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [J] work of the loads on the motion relative to the CM since Reset (one row per sample)
        """
    @property
    def rotKineticEnergy(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [J] rotational kinetic energy (one row per sample)
        """
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def thrustWork(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [J] work of every thruster since Reset (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
class PrescribedBodyStateMsgPayload:
    """
    One prescribed body: attitude, rates and the joint reaction on its subtree.
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: PrescribedBodyStateMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def actuatorPower(self) -> float:
        """
        [W] torque . omega_PM + force . rPrime_PM
        """
    @actuatorPower.setter
    def actuatorPower(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def actuatorTorque(self) -> float:
        """
        [N m] jointAxis1_P . torque about P
        """
    @actuatorTorque.setter
    def actuatorTorque(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def actuatorTorque2(self) -> float:
        """
        [N m] jointAxis2_P . torque about P
        """
    @actuatorTorque2.setter
    def actuatorTorque2(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def actuatorWork(self) -> float:
        """
        [J] integral of actuatorPower since Reset
        """
    @actuatorWork.setter
    def actuatorWork(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def jointForce_M(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N] joint force on the subtree, M components
        """
    @jointForce_M.setter
    def jointForce_M(self, arg1: typing.Any) -> None:
        ...
    @property
    def jointPower(self) -> float:
        """
        [W] jointTorquePntP_P . omega_PM_P
        """
    @jointPower.setter
    def jointPower(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def jointTorquePntP_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N m] the same about P, P components
        """
    @jointTorquePntP_P.setter
    def jointTorquePntP_P(self, arg1: typing.Any) -> None:
        ...
    @property
    def jointTorquePower(self) -> float:
        """
        [W] actuatorTorque jointRate1 + actuatorTorque2 jointRate2
        """
    @jointTorquePower.setter
    def jointTorquePower(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def jointTorque_M(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N m] joint torque about M, M components
        """
    @jointTorque_M.setter
    def jointTorque_M(self, arg1: typing.Any) -> None:
        ...
    @property
    def mountForce_B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N] the subtree's force on its parent, B
        """
    @mountForce_B.setter
    def mountForce_B(self, arg1: typing.Any) -> None:
        ...
    @property
    def mountTorque_B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N m] the subtree's torque on its parent about B, B components
        """
    @mountTorque_B.setter
    def mountTorque_B(self, arg1: typing.Any) -> None:
        ...
    @property
    def omegaPrime_PM_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s^2] P-frame derivative
        """
    @omegaPrime_PM_P.setter
    def omegaPrime_PM_P(self, arg1: typing.Any) -> None:
        ...
    @property
    def omega_PM_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s] omega of P relative to M, P components
        """
    @omega_PM_P.setter
    def omega_PM_P(self, arg1: typing.Any) -> None:
        ...
    @property
    def omega_PN_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s] angular velocity of P, P components
        """
    @omega_PN_P.setter
    def omega_PN_P(self, arg1: typing.Any) -> None:
        ...
    @property
    def sigma_PM(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [-] MRP of P relative to M
        """
    @sigma_PM.setter
    def sigma_PM(self, arg1: typing.Any) -> None:
        ...
    @property
    def sigma_PN(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [-] MRP of P relative to N
        """
    @sigma_PN.setter
    def sigma_PN(self, arg1: typing.Any) -> None:
        ...
class PrescribedBodyStateMsg:
    """
    Message carrying a PrescribedBodyStateMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> PrescribedBodyStateMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> PrescribedBodyStateMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> PrescribedBodyStateMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: PrescribedBodyStateMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> PrescribedBodyStateMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class PrescribedBodyStateMsgReader:
    """
    Input port reading a PrescribedBodyStateMsg.
    """
    def __call__(self) -> PrescribedBodyStateMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> PrescribedBodyStateMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: PrescribedBodyStateMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class PrescribedBodyStateMsgRecorder(SysModel):
    """
    Recorder of a PrescribedBodyStateMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('sigma_PN', 'omega_PN_P', 'sigma_PM', 'omega_PM_P', 'omegaPrime_PM_P', 'jointForce_M', 'jointTorque_M', 'jointTorquePntP_P', 'mountForce_B', 'mountTorque_B', 'actuatorTorque', 'actuatorTorque2', 'actuatorPower', 'jointTorquePower', 'jointPower', 'actuatorWork')
    def __init__(self, msg: PrescribedBodyStateMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> PrescribedBodyStateMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def actuatorPower(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [W] torque . omega_PM + force . rPrime_PM (one row per sample)
        """
    @property
    def actuatorTorque(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N m] jointAxis1_P . torque about P (one row per sample)
        """
    @property
    def actuatorTorque2(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N m] jointAxis2_P . torque about P (one row per sample)
        """
    @property
    def actuatorWork(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [J] integral of actuatorPower since Reset (one row per sample)
        """
    @property
    def inMsg(self) -> PrescribedBodyStateMsgReader:
        ...
    @property
    def jointForce_M(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N] joint force on the subtree, M components (one row per sample)
        """
    @property
    def jointPower(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [W] jointTorquePntP_P . omega_PM_P (one row per sample)
        """
    @property
    def jointTorquePntP_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N m] the same about P, P components (one row per sample)
        """
    @property
    def jointTorquePower(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [W] actuatorTorque jointRate1 + actuatorTorque2 jointRate2 (one row per sample)
        """
    @property
    def jointTorque_M(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N m] joint torque about M, M components (one row per sample)
        """
    @property
    def mountForce_B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N] the subtree's force on its parent, B (one row per sample)
        """
    @property
    def mountTorque_B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N m] the subtree's torque on its parent about B, B components (one row per sample)
        """
    @property
    def omegaPrime_PM_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s^2] P-frame derivative (one row per sample)
        """
    @property
    def omega_PM_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s] omega of P relative to M, P components (one row per sample)
        """
    @property
    def omega_PN_P(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad/s] angular velocity of P, P components (one row per sample)
        """
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def sigma_PM(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [-] MRP of P relative to M (one row per sample)
        """
    @property
    def sigma_PN(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [-] MRP of P relative to N (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
class THRArrayCmdForceMsgPayload:
    """
    Thruster force commands (Basilisk).
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: THRArrayCmdForceMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def thrForce(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N] force of each thruster
        """
    @thrForce.setter
    def thrForce(self, arg1: typing.Any) -> None:
        ...
class THRArrayCmdForceMsg:
    """
    Message carrying a THRArrayCmdForceMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> THRArrayCmdForceMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> THRArrayCmdForceMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> THRArrayCmdForceMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: THRArrayCmdForceMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> THRArrayCmdForceMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class THRArrayCmdForceMsgReader:
    """
    Input port reading a THRArrayCmdForceMsg.
    """
    def __call__(self) -> THRArrayCmdForceMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> THRArrayCmdForceMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: THRArrayCmdForceMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class THRArrayCmdForceMsgRecorder(SysModel):
    """
    Recorder of a THRArrayCmdForceMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('thrForce')
    def __init__(self, msg: THRArrayCmdForceMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> THRArrayCmdForceMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inMsg(self) -> THRArrayCmdForceMsgReader:
        ...
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def thrForce(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N] force of each thruster (one row per sample)
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
class ExtForceTorqueMsgPayload:
    """
    External force and torque on the hub.
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: ExtForceTorqueMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def forceRequestBody(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N] force, B components
        """
    @forceRequestBody.setter
    def forceRequestBody(self, arg1: typing.Any) -> None:
        ...
    @property
    def forceRequestInertial(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N] force, N components
        """
    @forceRequestInertial.setter
    def forceRequestInertial(self, arg1: typing.Any) -> None:
        ...
    @property
    def torqueRequestBody(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N m] torque about B, B components
        """
    @torqueRequestBody.setter
    def torqueRequestBody(self, arg1: typing.Any) -> None:
        ...
class ExtForceTorqueMsg:
    """
    Message carrying a ExtForceTorqueMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> ExtForceTorqueMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> ExtForceTorqueMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> ExtForceTorqueMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: ExtForceTorqueMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> ExtForceTorqueMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class ExtForceTorqueMsgReader:
    """
    Input port reading a ExtForceTorqueMsg.
    """
    def __call__(self) -> ExtForceTorqueMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> ExtForceTorqueMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: ExtForceTorqueMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class ExtForceTorqueMsgRecorder(SysModel):
    """
    Recorder of a ExtForceTorqueMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('forceRequestInertial', 'forceRequestBody', 'torqueRequestBody')
    def __init__(self, msg: ExtForceTorqueMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> ExtForceTorqueMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def forceRequestBody(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N] force, B components (one row per sample)
        """
    @property
    def forceRequestInertial(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N] force, N components (one row per sample)
        """
    @property
    def inMsg(self) -> ExtForceTorqueMsgReader:
        ...
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
    @property
    def torqueRequestBody(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [N m] torque about B, B components (one row per sample)
        """
class StepperParams:
    """
    Validated step parameters; the step time is whole nanoseconds.
    """
    @staticmethod
    def fromMaxAcceleration(stepAngle: typing.SupportsFloat | typing.SupportsIndex, thetaDDotMax: typing.SupportsFloat | typing.SupportsIndex) -> StepperParams:
        """
        From the step angle [rad] and maximum acceleration [rad/s^2] (Eq. 2).
        """
    @staticmethod
    def fromStepTime(stepAngle: typing.SupportsFloat | typing.SupportsIndex, stepTime: typing.SupportsFloat | typing.SupportsIndex) -> StepperParams:
        """
        From the step angle [rad] and step time [s].
        """
    @staticmethod
    def roundNanos(name: str, t_s: typing.SupportsFloat | typing.SupportsIndex) -> int:
        """
        [s] -> [ns], rounded once from the exact product (ties to even).
        """
    def __repr__(self) -> str:
        ...
    @property
    def stepAngle(self) -> float:
        """
        [rad]
        """
    @property
    def stepNanos(self) -> int:
        """
        [ns]
        """
    @property
    def stepTime(self) -> float:
        """
        [s]
        """
    @property
    def thetaDDotMax(self) -> float:
        """
        [rad/s^2] 4 stepAngle / stepTime^2 with the rounded step time
        """
class StepperKinematics:
    """
    Motor kinematics at one instant.
    """
    def __init__(self) -> None:
        ...
    @property
    def moving(self) -> bool:
        ...
    @property
    def stepPosition(self) -> int:
        """
        [steps]
        """
    @property
    def theta(self) -> float:
        """
        [rad]
        """
    @property
    def thetaDDot(self) -> float:
        """
        [rad/s^2]
        """
    @property
    def thetaDot(self) -> float:
        """
        [rad/s]
        """
class StepperState(StepperKinematics):
    """
    Kinematics plus the command being executed.
    """
    def __init__(self) -> None:
        ...
    @property
    def stepCount(self) -> int:
        """
        [steps]
        """
    @property
    def stepsCommanded(self) -> int:
        """
        [steps]
        """
class StepDescription:
    """
    One step: [t0, tf], switch at ts.
    """
    def __init__(self) -> None:
        ...
    @property
    def direction(self) -> int:
        """
        +1, -1, or 0 before any step
        """
    @property
    def inProgress(self) -> bool:
        ...
    @property
    def t0(self) -> int:
        """
        [ns] start
        """
    @property
    def tf(self) -> int:
        """
        [ns] end
        """
    @property
    def theta0(self) -> float:
        """
        [rad] angle at t0
        """
    @property
    def thetaRef(self) -> float:
        """
        [rad] angle at tf
        """
    @property
    def ts(self) -> float:
        """
        [ns] switch time (may be a half-integer)
        """
class StepperMotion:
    """
    The motion from stepStartTime on (StepperMotorProfileMsgPayload).
    """
    moving: bool
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, *, stepPosition: typing.SupportsInt | typing.SupportsIndex = 0, moving: bool = False, stepStartTime: typing.SupportsInt | typing.SupportsIndex = 0, stepDuration: typing.SupportsInt | typing.SupportsIndex = 0, thetaStepStart: typing.SupportsFloat | typing.SupportsIndex = 0.0, stepAngle: typing.SupportsFloat | typing.SupportsIndex = 0.0, stepsRemaining: typing.SupportsInt | typing.SupportsIndex = 0, stepsPending: typing.SupportsInt | typing.SupportsIndex = 0, stepsPendingStart: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    @property
    def stepAngle(self) -> float:
        """
        [rad] signed
        """
    @stepAngle.setter
    def stepAngle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stepDuration(self) -> int:
        """
        [ns]
        """
    @stepDuration.setter
    def stepDuration(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stepPosition(self) -> int:
        """
        [steps]
        """
    @stepPosition.setter
    def stepPosition(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stepStartTime(self) -> int:
        """
        [ns]
        """
    @stepStartTime.setter
    def stepStartTime(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stepsPending(self) -> int:
        """
        [steps] signed
        """
    @stepsPending.setter
    def stepsPending(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stepsPendingStart(self) -> int:
        """
        [ns] earliest start of the pending steps (0: right after the others)
        """
    @stepsPendingStart.setter
    def stepsPendingStart(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stepsRemaining(self) -> int:
        """
        [steps]
        """
    @stepsRemaining.setter
    def stepsRemaining(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def thetaStepStart(self) -> float:
        """
        [rad]
        """
    @thetaStepStart.setter
    def thetaStepStart(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class StopPoint:
    """
    Where a motor comes to rest after a zero-step command.
    """
    @property
    def stepPosition(self) -> int:
        """
        [steps]
        """
    @property
    def theta(self) -> float:
        """
        [rad]
        """
    @property
    def time(self) -> int:
        """
        [ns]
        """
class MotionStep:
    """
    Step k of a described motion, in integer ns.
    """
    def tf(self) -> int:
        """
        [ns] end
        """
    @property
    def duration(self) -> int:
        """
        [ns]
        """
    @property
    def index(self) -> int:
        ...
    @property
    def t0(self) -> int:
        """
        [ns] start
        """
    @property
    def thetaEnd(self) -> float:
        """
        [rad]
        """
    @property
    def thetaStart(self) -> float:
        """
        [rad]
        """
class MotionPhase:
    """
    Where a described motor is at an instant.
    """
    @property
    def moving(self) -> bool:
        ...
    @property
    def step(self) -> MotionStep:
        ...
    @property
    def tau(self) -> int:
        """
        [ns] since the step's start
        """
    @property
    def theta(self) -> float:
        """
        [rad] rest angle or the step's start angle
        """
class StepRange:
    """
    Described steps first..last (none when first > last).
    """
    def count(self) -> int:
        ...
    @property
    def first(self) -> int:
        ...
    @property
    def last(self) -> int:
        ...
class StepperRun:
    """
    One command as executed.
    """
    @property
    def commanded(self) -> int:
        """
        [steps] as commanded
        """
    @property
    def positionStart(self) -> int:
        """
        [steps]
        """
    @property
    def start(self) -> int:
        """
        [ns] start of its first step
        """
    @property
    def steps(self) -> int:
        """
        [steps] executed
        """
class StepperProfile:
    """
    Analytic history of one stepper motor.
    """
    def __init__(self, params: StepperParams, thetaInit: typing.SupportsFloat | typing.SupportsIndex, startTime: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def command(self, steps: typing.SupportsInt | typing.SupportsIndex, t: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        A command of `steps` signed steps arriving at t [ns].
        """
    def describe(self, t: typing.SupportsInt | typing.SupportsIndex) -> StepperMotion:
        ...
    def discardBefore(self, t: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def evaluate(self, t: typing.SupportsInt | typing.SupportsIndex, limit: Limit = ...) -> StepperState:
        ...
    def evaluateMany(self, t: typing.Annotated[numpy.typing.ArrayLike, numpy.uint64], limit: Limit = ...) -> dict:
        """
        Evaluate at an array of times [ns]: dict of numpy arrays theta, thetaDot, thetaDDot, stepPosition.
        """
    def motionEndTime(self) -> int:
        ...
    def schedule(self, steps: typing.SupportsInt | typing.SupportsIndex, now: typing.SupportsInt | typing.SupportsIndex, at: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        A command of `steps` signed steps known at `now` [ns] that arrives at `at` >= now (time-tagged when later); a command still waiting then is withdrawn.
        """
    def step(self, t: typing.SupportsInt | typing.SupportsIndex) -> StepDescription:
        ...
    def stepsRemaining(self, t: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    def waitingAt(self, t: typing.SupportsInt | typing.SupportsIndex) -> bool:
        """
        Whether the latest command is still waiting at t [ns] (it arrives later).
        """
    @property
    def params(self) -> StepperParams:
        ...
    @property
    def runs(self) -> list[StepperRun]:
        ...
    @property
    def startTime(self) -> int:
        ...
    @property
    def thetaInit(self) -> float:
        ...
class StepperMotor(SysModel):
    """
    Stepper motor driven by step commands (see docs/stepper.md).
    """
    class Config:
        """
        Set before Reset; read-only afterwards.
        """
        def __init__(self) -> None:
            ...
        @property
        def stepAngle(self) -> float:
            """
            [rad] step angle > 0
            """
        @stepAngle.setter
        def stepAngle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
            ...
        @property
        def stepTime(self) -> float:
            """
            [s] step time (set this or thetaDDotMax, the other 0)
            """
        @stepTime.setter
        def stepTime(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
            ...
        @property
        def thetaDDotMax(self) -> float:
            """
            [rad/s^2] maximum acceleration (Eq. 2 gives the step time)
            """
        @thetaDDotMax.setter
        def thetaDDotMax(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
            ...
        @property
        def thetaInit(self) -> float:
            """
            [rad] initial angle
            """
        @thetaInit.setter
        def thetaInit(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
            ...
    class State:
        """
        Read-only copy of the module's state.
        """
        @property
        def commandSeen(self) -> bool:
            ...
        @property
        def lastCommandTimeWritten(self) -> int:
            """
            [ns]
            """
        @property
        def lastUpdateTime(self) -> int:
            """
            [ns]
            """
        @property
        def output(self) -> StepperState:
            ...
    config: StepperMotor.Config
    def __init__(self) -> None:
        ...
    @property
    def motorStepCommandInMsg(self) -> MotorStepCommandMsgReader:
        ...
    @property
    def params(self) -> StepperParams:
        """
        Parameters validated by the last Reset.
        """
    @property
    def profile(self) -> StepperProfile:
        """
        The motion history (valid while the module lives).
        """
    @property
    def state(self) -> StepperMotor.State:
        ...
    @property
    def stepperMotorOutMsg(self) -> StepperMotorMsg:
        ...
    @property
    def stepperMotorProfileOutMsg(self) -> StepperMotorProfileMsg:
        ...
class MotorStepCountsMsgPayload:
    """
    Step-count request for the step controller.
    """
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Default payload, then any field=value keywords.
        """
    @typing.overload
    def __init__(self, other: MotorStepCountsMsgPayload) -> None:
        """
        Copy.
        """
    def __repr__(self) -> str:
        ...
    @property
    def motor1Steps(self) -> int:
        """
        [steps] signed steps for motor 1
        """
    @motor1Steps.setter
    def motor1Steps(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def motor2Steps(self) -> int:
        """
        [steps] signed steps for motor 2
        """
    @motor2Steps.setter
    def motor2Steps(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class MotorStepCountsMsg:
    """
    Message carrying a MotorStepCountsMsgPayload.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def addSubscriber(self) -> MotorStepCountsMsgReader:
        """
        New stand-alone reader subscribed to this message.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def read(self) -> MotorStepCountsMsgPayload:
        """
        Copy of the payload.
        """
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> MotorStepCountsMsgRecorder:
        """
        New recorder of this message: every tick at or after each multiple of timeDiff [ns] (0: every tick), or on each change of timeWritten when onChange.
        """
    def timeWritten(self) -> int:
        """
        [ns] time of the last write.
        """
    def write(self, payload: MotorStepCountsMsgPayload, time: typing.SupportsInt | typing.SupportsIndex = 0, moduleID: typing.SupportsInt | typing.SupportsIndex = 0) -> MotorStepCountsMsg:
        """
        Store a copy of payload as written at `time` [ns]; returns this message.
        """
class MotorStepCountsMsgReader:
    """
    Input port reading a MotorStepCountsMsg.
    """
    def __call__(self) -> MotorStepCountsMsgPayload:
        """
        Copy of the linked payload.
        """
    def __init__(self, owner: SysModel = None, portName: str = 'reader') -> None:
        """
        Stand-alone input port; owner and portName name it in errors.
        """
    def header(self) -> MsgHeader:
        ...
    def isLinked(self) -> bool:
        ...
    def isWritten(self) -> bool:
        ...
    def recorder(self, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> MotorStepCountsMsgRecorder:
        """
        New recorder of the message this input is linked to now.
        """
    def requireLinked(self) -> None:
        ...
    def subscribeTo(self, msg: MotorStepCountsMsg) -> None:
        """
        Read `msg` from now on (keeps it alive while the reader's module lives).
        """
    def timeWritten(self) -> int:
        """
        [ns] timeWritten of the linked message.
        """
    def unsubscribe(self) -> None:
        ...
    @property
    def portName(self) -> str:
        ...
class MotorStepCountsMsgRecorder(SysModel):
    """
    Recorder of a MotorStepCountsMsg (a SysModel: add it to a task).
    """
    _fields: typing.ClassVar[tuple] = ('motor1Steps', 'motor2Steps')
    def __init__(self, msg: MotorStepCountsMsg, timeDiff: typing.SupportsInt | typing.SupportsIndex = 0, onChange: bool = False) -> None:
        """
        Same as msg.recorder(timeDiff, onChange).
        """
    def __len__(self) -> int:
        ...
    def clear(self) -> None:
        """
        Drop every sample.
        """
    def sample(self, i: typing.SupportsInt | typing.SupportsIndex) -> MotorStepCountsMsgPayload:
        """
        Copy of the payload of sample i (negative counts from the end).
        """
    def size(self) -> int:
        ...
    def times(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] tick time of each sample (uint64 array).
        """
    def timesWritten(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        [ns] the message's timeWritten at each sample (uint64 array).
        """
    def updateTimeInterval(self, timeDiff: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def inMsg(self) -> MotorStepCountsMsgReader:
        ...
    @property
    def motor1Steps(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        [steps] signed steps for motor 1 (one row per sample)
        """
    @property
    def motor2Steps(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        [steps] signed steps for motor 2 (one row per sample)
        """
    @property
    def onChange(self) -> bool:
        ...
    @property
    def sampleBytes(self) -> int:
        """
        [bytes] memory of one sample (payload, time, timeWritten).
        """
    @property
    def timeInterval(self) -> int:
        """
        [ns] recording interval.
        """
class StepController(SysModel):
    """
    Sequential or simultaneous actuation of two stepper motors (see docs/stepper.md).
    """
    class MotorOrder:
        """
        Members:
        
          kSequential
        
          kSimultaneous
        """
        __members__: typing.ClassVar[dict[str, StepController.MotorOrder]]
        kSequential: typing.ClassVar[StepController.MotorOrder]
        kSimultaneous: typing.ClassVar[StepController.MotorOrder]
        @typing.overload
        def __eq__(self, other: StepController.MotorOrder) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: StepController.MotorOrder) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    class Config:
        """
        Set before Reset; read-only afterwards.
        """
        def __init__(self) -> None:
            ...
        @property
        def firstMotor(self) -> int:
            """
            motor that moves first: 1 or 2 (kSequential)
            """
        @firstMotor.setter
        def firstMotor(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        @property
        def limits(self) -> ...:
            """
            TipTiltLimits [rad] each request's whole plan is checked against before it starts (default: none; needs table and stepAngle)
            """
        @limits.setter
        def limits(self, arg0: ...) -> None:
            ...
        @property
        def motor1Steps(self) -> int:
            """
            [steps] request when no request message is connected
            """
        @motor1Steps.setter
        def motor1Steps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        @property
        def motor2Steps(self) -> int:
            """
            [steps]
            """
        @motor2Steps.setter
        def motor2Steps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        @property
        def order(self) -> StepController.MotorOrder:
            """
            kSequential (firstMotor, then the other) or kSimultaneous (both at once)
            """
        @order.setter
        def order(self, arg0: StepController.MotorOrder) -> None:
            ...
        @property
        def stepAngle(self) -> float:
            """
            [rad] step angle of the tip/tilt mode and the plan check
            """
        @stepAngle.setter
        def stepAngle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
            ...
        @property
        def table(self) -> ...:
            """
            LookupTable of the tip/tilt mode and the plan check (shared, not copied; None to clear)
            """
        @table.setter
        def table(self, arg1: ...) -> None:
            ...
    class Phase:
        """
        Members:
        
          kIdle
        
          kStopping
        
          kFirst
        
          kSecond
        
          kBoth
        """
        __members__: typing.ClassVar[dict[str, StepController.Phase]]
        kBoth: typing.ClassVar[StepController.Phase]
        kFirst: typing.ClassVar[StepController.Phase]
        kIdle: typing.ClassVar[StepController.Phase]
        kSecond: typing.ClassVar[StepController.Phase]
        kStopping: typing.ClassVar[StepController.Phase]
        @typing.overload
        def __eq__(self, other: StepController.Phase) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: StepController.Phase) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    class State:
        """
        Read-only copy of the module's state.
        """
        @property
        def awaitedMotor(self) -> int:
            ...
        @property
        def commandsWritten(self) -> int:
            ...
        @property
        def hasSolution(self) -> bool:
            ...
        @property
        def phase(self) -> StepController.Phase:
            ...
        @property
        def solution(self) -> ...:
            """
            StepCountSolution of the last tip/tilt solve (counts, residual)
            """
        @property
        def steps(self) -> typing.Annotated[list[int], "FixedSize(2)"]:
            """
            [steps] counts of the request, motors 1 and 2
            """
        @property
        def waitUntil(self) -> int:
            """
            [ns]
            """
    config: StepController.Config
    def __init__(self) -> None:
        ...
    @property
    def motor1ProfileInMsg(self) -> StepperMotorProfileMsgReader:
        ...
    @property
    def motor1StepCommandOutMsg(self) -> MotorStepCommandMsg:
        ...
    @property
    def motor2ProfileInMsg(self) -> StepperMotorProfileMsgReader:
        ...
    @property
    def motor2StepCommandOutMsg(self) -> MotorStepCommandMsg:
        ...
    @property
    def state(self) -> StepController.State:
        ...
    @property
    def stepCountsInMsg(self) -> MotorStepCountsMsgReader:
        ...
    @property
    def tipTiltRefInMsg(self) -> GimbalTipTiltRefMsgReader:
        ...
class StepCountSolution:
    """
    Whole step counts for a tip/tilt reference and the residual.
    """
    def __repr__(self) -> str:
        ...
    @property
    def pointingResidual(self) -> float:
        """
        [rad] principal angle between reached and reference attitudes
        """
    @property
    def steps1(self) -> int:
        """
        [steps] motor 1 (Eq. 1, rounded)
        """
    @property
    def steps2(self) -> int:
        """
        [steps] motor 2 (Eq. 1, rounded)
        """
    @property
    def theta1Final(self) -> float:
        """
        [rad]
        """
    @property
    def theta1Ref(self) -> float:
        """
        [rad] exact motor 1 angle
        """
    @property
    def theta2Final(self) -> float:
        """
        [rad]
        """
    @property
    def theta2Ref(self) -> float:
        """
        [rad] exact motor 2 angle
        """
    @property
    def tiltReached(self) -> float:
        """
        [rad]
        """
    @property
    def tiltResidual(self) -> float:
        """
        [rad] reached - reference
        """
    @property
    def tipReached(self) -> float:
        """
        [rad]
        """
    @property
    def tipResidual(self) -> float:
        """
        [rad] reached - reference
        """
class TableInterpolation:
    """
    How a LookupTable interpolates between its nodes.
    
    Members:
    
      kSlerp : the paper's two-stage slerp of the node attitudes (the default)
    
      kCubic : C2 bicubic spline of (tip, tilt), the attitude by the table's Euler sequence
    """
    __members__: typing.ClassVar[dict[str, TableInterpolation]]
    kCubic: typing.ClassVar[TableInterpolation]
    kSlerp: typing.ClassVar[TableInterpolation]
    @typing.overload
    def __eq__(self, other: TableInterpolation) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: TableInterpolation) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class LookupTable:
    """
    Motor-to-gimbal lookup table (degrees in files and factories, radians in queries), interpolated by slerp between node attitudes (or a cubic spline: withInterpolation). See docs/gimbal.md.
    """
    @staticmethod
    def fromCsvText(text: str, sourceName: str = '<text>', *, columns: typing.Any = None, eulerI: typing.SupportsInt | typing.SupportsIndex = 1, eulerJ: typing.SupportsInt | typing.SupportsIndex = 2, clamp: bool = False) -> LookupTable:
        """
        Parse CSV text (sourceName stands for the path in messages).
        """
    @staticmethod
    def fromFile(path: str, *, columns: typing.Any = None, eulerI: typing.SupportsInt | typing.SupportsIndex = 1, eulerJ: typing.SupportsInt | typing.SupportsIndex = 2, clamp: bool = False) -> LookupTable:
        """
        Load a CSV table; repeated rows give a UserWarning. columns: dict role -> column name (str) or 0-based index (int), roles 'motor1', 'motor2', 'tip', 'tilt'; eulerI, eulerJ: the (i-j) sequence of tip and tilt; clamp: clamp queries outside the table instead of raising.
        """
    @staticmethod
    def fromGrid(motor1_deg: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], motor2_deg: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], tip_deg: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], tilt_deg: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], *, eulerI: typing.SupportsInt | typing.SupportsIndex = 1, eulerJ: typing.SupportsInt | typing.SupportsIndex = 2, clamp: bool = False) -> LookupTable:
        """
        Tensor form [deg]: node arrays (n1,), (n2,) and tip/tilt arrays of shape (n1, n2).
        """
    @staticmethod
    def fromRows(rows_deg: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], *, eulerI: typing.SupportsInt | typing.SupportsIndex = 1, eulerJ: typing.SupportsInt | typing.SupportsIndex = 2, clamp: bool = False) -> LookupTable:
        """
        Long form [deg]: an (N, 4) array of rows motor 1, motor 2, tip, tilt (file rules).
        """
    def __repr__(self) -> str:
        ...
    def cellDcm(self, a: typing.SupportsInt | typing.SupportsIndex, b: typing.SupportsInt | typing.SupportsIndex, u1: typing.SupportsFloat | typing.SupportsIndex, u2: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        [FM] of cell (a, b) at cell coordinates (u1, u2).
        """
    def cellTipTilt(self, a: typing.SupportsInt | typing.SupportsIndex, b: typing.SupportsInt | typing.SupportsIndex, u1: typing.SupportsFloat | typing.SupportsIndex, u2: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (tip, tilt) [rad] of cell (a, b) at cell coordinates (u1, u2).
        """
    def contains(self, theta1: typing.SupportsFloat | typing.SupportsIndex, theta2: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        ...
    def dcm(self, theta1: typing.SupportsFloat | typing.SupportsIndex, theta2: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        [FM] at the motor angles [rad].
        """
    def inReachableSet(self, tip: typing.SupportsFloat | typing.SupportsIndex, tilt: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        ...
    def mrp(self, theta1: typing.SupportsFloat | typing.SupportsIndex, theta2: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Short-set MRP sigma_FM at the motor angles [rad].
        """
    def nodeDcm(self, a: typing.SupportsInt | typing.SupportsIndex, b: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    def reachableBoundary(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (M, 2) array [rad]: (tip, tilt) of the outer nodes in order.
        """
    def tipTilt(self, theta1: typing.SupportsFloat | typing.SupportsIndex, theta2: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (tip, tilt) [rad] at the motor angles [rad].
        """
    def tipTiltMany(self, theta1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], theta2: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 2) array of (tip, tilt) [rad] at arrays of motor angles [rad].
        """
    def withInterpolation(self, interpolation: TableInterpolation, sigma_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> LookupTable:
        """
        This table interpolated by `interpolation` (a new table; this one is unchanged). kCubic with sigma_rad > 0 [rad, the tip/tilt noise of a measured table] smooths: the residual sum of squares of each angle over the N nodes is N sigma_rad^2 (a UserWarning when that exceeds the scatter about the smoothest fit, which is then the result). ValueError for sigma_rad < 0 or not finite, or nonzero with kSlerp.
        """
    @property
    def clamps(self) -> bool:
        ...
    @property
    def eulerI(self) -> int:
        ...
    @property
    def eulerJ(self) -> int:
        ...
    @property
    def interpolation(self) -> TableInterpolation:
        ...
    @property
    def maxRateGain(self) -> float:
        """
        [rad/rad] largest rotation between neighbouring nodes per motor angle between them: bounds |omega_PM_P| / |thetaDot|
        """
    @property
    def motor1Nodes(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad]
        """
    @property
    def motor2Nodes(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [rad]
        """
    @property
    def smoothingParameter(self) -> typing.Annotated[list[float], "FixedSize(2)"]:
        """
        [-] (tip, tilt): the smoothing parameters mu found for the residual target (0: none)
        """
    @property
    def smoothingResidual(self) -> typing.Annotated[list[float], "FixedSize(2)"]:
        """
        [rad^2] (tip, tilt): each angle's residual sum of squares at the nodes, N sigma^2 for a smoothing spline
        """
    @property
    def smoothingSigma(self) -> float:
        """
        [rad] the smoothing spline's sigma (0: slerp or interpolating)
        """
    @property
    def source(self) -> str:
        ...
    @property
    def tiltGrid(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        [rad] shape (n1, n2)
        """
    @property
    def tipGrid(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        [rad] shape (n1, n2)
        """
    @property
    def warnings(self) -> list[str]:
        ...
class TipTiltLimits:
    """
    Tip and tilt limits [rad]; +-inf: no limit.
    """
    def __init__(self, *, tipMin: typing.SupportsFloat | typing.SupportsIndex = ..., tipMax: typing.SupportsFloat | typing.SupportsIndex = ..., tiltMin: typing.SupportsFloat | typing.SupportsIndex = ..., tiltMax: typing.SupportsFloat | typing.SupportsIndex = ...) -> None:
        ...
    def contains(self, tip: typing.SupportsFloat | typing.SupportsIndex, tilt: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        ...
    def validate(self) -> None:
        ...
    @property
    def tiltMax(self) -> float:
        """
        [rad]
        """
    @tiltMax.setter
    def tiltMax(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tiltMin(self) -> float:
        """
        [rad]
        """
    @tiltMin.setter
    def tiltMin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tipMax(self) -> float:
        """
        [rad]
        """
    @tipMax.setter
    def tipMax(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tipMin(self) -> float:
        """
        [rad]
        """
    @tipMin.setter
    def tipMin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GimbalState:
    """
    Gimbal state at one time.
    """
    @property
    def movingMotor(self) -> int:
        ...
    @property
    def rotation(self) -> RotationState:
        ...
    @property
    def theta1(self) -> float:
        """
        [rad]
        """
    @property
    def theta2(self) -> float:
        """
        [rad]
        """
    @property
    def tilt(self) -> float:
        """
        [rad]
        """
    @property
    def tiltDot(self) -> float:
        """
        [rad/s]
        """
    @property
    def tip(self) -> float:
        """
        [rad]
        """
    @property
    def tipDot(self) -> float:
        """
        [rad/s]
        """
class GimbalStep:
    """
    One motor step and its geodesic in the step's local time [s].
    """
    @property
    def motor(self) -> int:
        ...
    @property
    def segment(self) -> RotationSegment:
        ...
    @property
    def step(self) -> MotionStep:
        ...
class ThrustAlignment:
    """
    A tip/tilt putting a thrust line through a point.
    """
    def __repr__(self) -> str:
        ...
    @property
    def lambda_(self) -> float:
        """
        [m] the point's place on the line, from location_P along direction_P
        """
    @property
    def tilt(self) -> float:
        """
        [rad] in (-pi, pi]
        """
    @property
    def tip(self) -> float:
        """
        [rad] in (-pi, pi]
        """
class AlignmentSteps:
    """
    The step counts putting a thrust line nearest through a point.
    """
    @property
    def offset(self) -> float:
        """
        [m] the point's distance from the line at the angles reached
        """
    @property
    def steps(self) -> StepCountSolution:
        """
        its whole step counts
        """
    @property
    def target(self) -> ThrustAlignment:
        """
        the closed-form tip/tilt chosen
        """
class GimbalKinematics:
    """
    Kinematic model of the gimbal.
    
    Members:
    
      kStepGeodesic
    
      kTable
    """
    __members__: typing.ClassVar[dict[str, GimbalKinematics]]
    kStepGeodesic: typing.ClassVar[GimbalKinematics]
    kTable: typing.ClassVar[GimbalKinematics]
    @typing.overload
    def __eq__(self, other: GimbalKinematics) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: GimbalKinematics) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class MotorPairKinematics:
    """
    Both motors at one instant.
    """
    @property
    def theta(self) -> typing.Annotated[list[float], "FixedSize(2)"]:
        """
        [rad] (motor 1, motor 2)
        """
    @property
    def thetaDDot(self) -> typing.Annotated[list[float], "FixedSize(2)"]:
        """
        [rad/s^2]
        """
    @property
    def thetaDot(self) -> typing.Annotated[list[float], "FixedSize(2)"]:
        """
        [rad/s]
        """
class GimbalMotionState:
    """
    Rotation, Jacobian columns and motors at one instant.
    """
    @property
    def J1_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/rad] d omega_PM_P / d thetaDot1
        """
    @property
    def J2_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/rad] d omega_PM_P / d thetaDot2
        """
    @property
    def motors(self) -> MotorPairKinematics:
        ...
    @property
    def rotation(self) -> RotationState:
        ...
class NodeCrossing:
    """
    A table node crossed inside a step.
    """
    @property
    def node(self) -> int:
        """
        index in the motor's node list
        """
    @property
    def tau(self) -> float:
        """
        [s] time since the step's start
        """
class GimbalProfiler(SysModel):
    """
    Two-axis lookup-table gimbal driven by two stepper motors, from their profiles (kProfile) or their states (kState); see docs/gimbal.md.
    """
    class LimitAction:
        """
        Members:
        
          kReject
        
          kFlag
        """
        __members__: typing.ClassVar[dict[str, GimbalProfiler.LimitAction]]
        kFlag: typing.ClassVar[GimbalProfiler.LimitAction]
        kReject: typing.ClassVar[GimbalProfiler.LimitAction]
        @typing.overload
        def __eq__(self, other: GimbalProfiler.LimitAction) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: GimbalProfiler.LimitAction) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    class MotorInput:
        """
        Members:
        
          kProfile
        
          kState
        """
        __members__: typing.ClassVar[dict[str, GimbalProfiler.MotorInput]]
        kProfile: typing.ClassVar[GimbalProfiler.MotorInput]
        kState: typing.ClassVar[GimbalProfiler.MotorInput]
        @typing.overload
        def __eq__(self, other: GimbalProfiler.MotorInput) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: GimbalProfiler.MotorInput) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    class Config:
        """
        Set before Reset; read-only afterwards.
        """
        def __init__(self) -> None:
            ...
        @property
        def kinematics(self) -> GimbalKinematics:
            """
            GimbalKinematics.kStepGeodesic (the paper's, sequential) or kTable (the table at the instantaneous angles, exact rates, both motors at once)
            """
        @kinematics.setter
        def kinematics(self, arg0: GimbalKinematics) -> None:
            ...
        @property
        def limitAction(self) -> GimbalProfiler.LimitAction:
            """
            kReject (raise) or kFlag (count)
            """
        @limitAction.setter
        def limitAction(self, arg0: GimbalProfiler.LimitAction) -> None:
            ...
        @property
        def limits(self) -> TipTiltLimits:
            """
            TipTiltLimits [rad]
            """
        @limits.setter
        def limits(self, arg0: TipTiltLimits) -> None:
            ...
        @property
        def motorInput(self) -> GimbalProfiler.MotorInput:
            """
            kProfile (motor1/2ProfileInMsg, exact) or kState (motor1/2InMsg alone)
            """
        @motorInput.setter
        def motorInput(self, arg0: GimbalProfiler.MotorInput) -> None:
            ...
        @property
        def profileHorizon(self) -> float:
            """
            [s] window of prescribedRotationProfileOutMsg (>= the task period)
            """
        @profileHorizon.setter
        def profileHorizon(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
            ...
        @property
        def table(self) -> LookupTable:
            """
            LookupTable (shared, not copied; None to clear)
            """
        @table.setter
        def table(self, arg1: LookupTable) -> None:
            ...
    class State:
        """
        Read-only copy of the module's state.
        """
        @property
        def hasOutput(self) -> bool:
            ...
        @property
        def isReset(self) -> bool:
            ...
        @property
        def lastLimitViolation(self) -> str:
            ...
        @property
        def lastUpdateTime(self) -> int:
            """
            [ns]
            """
        @property
        def limitViolationCount(self) -> int:
            """
            commands (kProfile) or excursions (kState) that left the limits (kFlag)
            """
        @property
        def output(self) -> GimbalState:
            """
            GimbalState written at lastUpdateTime
            """
        @property
        def outsideLimits(self) -> bool:
            """
            kState: the last update was outside the limits
            """
    config: GimbalProfiler.Config
    def __init__(self) -> None:
        ...
    @property
    def gimbalAnglesOutMsg(self) -> GimbalAnglesMsg:
        ...
    @property
    def gimbalMotionProfileOutMsg(self) -> GimbalMotionProfileMsg:
        ...
    @property
    def motor1InMsg(self) -> StepperMotorMsgReader:
        ...
    @property
    def motor1ProfileInMsg(self) -> StepperMotorProfileMsgReader:
        ...
    @property
    def motor2InMsg(self) -> StepperMotorMsgReader:
        ...
    @property
    def motor2ProfileInMsg(self) -> StepperMotorProfileMsgReader:
        ...
    @property
    def prescribedRotationOutMsg(self) -> PrescribedRotationMsg:
        ...
    @property
    def prescribedRotationProfileOutMsg(self) -> PrescribedRotationProfileMsg:
        ...
    @property
    def prescribedTranslationOutMsg(self) -> PrescribedTranslationMsg:
        ...
    @property
    def state(self) -> GimbalProfiler.State:
        ...
class JointAngleLimits:
    """
    Joint angle limits [rad]; +-inf: no limit.
    """
    def __init__(self, *, thetaMin: typing.SupportsFloat | typing.SupportsIndex = ..., thetaMax: typing.SupportsFloat | typing.SupportsIndex = ...) -> None:
        ...
    def contains(self, theta: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        ...
    def validate(self) -> None:
        ...
    @property
    def thetaMax(self) -> float:
        """
        [rad]
        """
    @thetaMax.setter
    def thetaMax(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thetaMin(self) -> float:
        """
        [rad]
        """
    @thetaMin.setter
    def thetaMin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SingleAxisDrive:
    """
    Validated single-axis drive geometry: hinge axis fixed in M, gear ratio (motor angle per joint angle), attitude at joint angle 0.
    """
    def __init__(self, hingeAxis_M: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], gearRatio: typing.SupportsFloat | typing.SupportsIndex, sigma_P0M: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> None:
        ...
    def rotationAt(self, theta: typing.SupportsFloat | typing.SupportsIndex, thetaDot: typing.SupportsFloat | typing.SupportsIndex = 0.0, thetaDDot: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> RotationState:
        """
        RotationState at joint angle theta [rad], rate [rad/s], acceleration [rad/s^2].
        """
    @property
    def dcm_P0M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        [P0M] at joint angle 0
        """
    @property
    def gearRatio(self) -> float:
        ...
    @property
    def hingeAxis_M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [-] unit, M
        """
    @property
    def hingeAxis_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [-] unit, P
        """
    @property
    def motorAxis_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/rad] omega_PM_P per motor rate: the motor torque is this . L
        """
class SingleAxisState:
    """
    The drive at one instant.
    """
    @property
    def motor(self) -> StepperKinematics:
        """
        StepperKinematics of the motor
        """
    @property
    def rotation(self) -> RotationState:
        ...
    @property
    def theta(self) -> float:
        """
        [rad] joint angle, motor angle / N
        """
    @property
    def thetaDDot(self) -> float:
        """
        [rad/s^2]
        """
    @property
    def thetaDot(self) -> float:
        """
        [rad/s]
        """
class SingleAxisStep:
    """
    One motor step and its rotation segment in the step's local time [s].
    """
    @property
    def segment(self) -> RotationSegment:
        ...
    @property
    def step(self) -> MotionStep:
        ...
class SingleAxisProfiler(SysModel):
    """
    One stepper motor turning a body about a hinge axis fixed in the mount frame through a gear ratio (solar-array drive); see docs/single_axis.md.
    """
    class LimitAction:
        """
        Members:
        
          kReject
        
          kFlag
        """
        __members__: typing.ClassVar[dict[str, SingleAxisProfiler.LimitAction]]
        kFlag: typing.ClassVar[SingleAxisProfiler.LimitAction]
        kReject: typing.ClassVar[SingleAxisProfiler.LimitAction]
        @typing.overload
        def __eq__(self, other: SingleAxisProfiler.LimitAction) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: SingleAxisProfiler.LimitAction) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    class MotorInput:
        """
        Members:
        
          kProfile
        
          kState
        """
        __members__: typing.ClassVar[dict[str, SingleAxisProfiler.MotorInput]]
        kProfile: typing.ClassVar[SingleAxisProfiler.MotorInput]
        kState: typing.ClassVar[SingleAxisProfiler.MotorInput]
        @typing.overload
        def __eq__(self, other: SingleAxisProfiler.MotorInput) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: SingleAxisProfiler.MotorInput) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    class Config:
        """
        Set before Reset; read-only afterwards.
        """
        def __init__(self) -> None:
            ...
        @property
        def gearRatio(self) -> float:
            """
            [-] motor angle per joint angle (> 0): joint angle = motor angle / gearRatio
            """
        @gearRatio.setter
        def gearRatio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
            ...
        @property
        def hingeAxis_M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
            """
            [-] hinge axis, M components (required, nonzero; normalised by Reset)
            """
        @hingeAxis_M.setter
        def hingeAxis_M(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
            ...
        @property
        def limitAction(self) -> SingleAxisProfiler.LimitAction:
            """
            kReject (raise) or kFlag (count)
            """
        @limitAction.setter
        def limitAction(self, arg0: SingleAxisProfiler.LimitAction) -> None:
            ...
        @property
        def limits(self) -> JointAngleLimits:
            """
            JointAngleLimits [rad]
            """
        @limits.setter
        def limits(self, arg0: JointAngleLimits) -> None:
            ...
        @property
        def motorInput(self) -> SingleAxisProfiler.MotorInput:
            """
            kProfile (motorProfileInMsg, exact) or kState (motorInMsg alone)
            """
        @motorInput.setter
        def motorInput(self, arg0: SingleAxisProfiler.MotorInput) -> None:
            ...
        @property
        def profileHorizon(self) -> float:
            """
            [s] window of prescribedRotationProfileOutMsg (>= the task period)
            """
        @profileHorizon.setter
        def profileHorizon(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
            ...
        @property
        def sigma_P0M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
            """
            [-] MRP of P relative to M at joint angle 0
            """
        @sigma_P0M.setter
        def sigma_P0M(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
            ...
    class State:
        """
        Read-only copy of the module's state.
        """
        @property
        def hasOutput(self) -> bool:
            ...
        @property
        def isReset(self) -> bool:
            ...
        @property
        def lastLimitViolation(self) -> str:
            ...
        @property
        def lastUpdateTime(self) -> int:
            """
            [ns]
            """
        @property
        def limitViolationCount(self) -> int:
            """
            commands (kProfile) or excursions (kState) that left the limits (kFlag)
            """
        @property
        def output(self) -> SingleAxisState:
            """
            SingleAxisState written at lastUpdateTime
            """
        @property
        def outsideLimits(self) -> bool:
            """
            kState: the last update was outside the limits
            """
    config: SingleAxisProfiler.Config
    def __init__(self) -> None:
        ...
    @property
    def drive(self) -> SingleAxisDrive:
        """
        SingleAxisDrive validated by the last Reset.
        """
    @property
    def hingedRigidBodyOutMsg(self) -> HingedRigidBodyMsg:
        ...
    @property
    def motorInMsg(self) -> StepperMotorMsgReader:
        ...
    @property
    def motorProfileInMsg(self) -> StepperMotorProfileMsgReader:
        ...
    @property
    def prescribedRotationOutMsg(self) -> PrescribedRotationMsg:
        ...
    @property
    def prescribedRotationProfileOutMsg(self) -> PrescribedRotationProfileMsg:
        ...
    @property
    def prescribedTranslationOutMsg(self) -> PrescribedTranslationMsg:
        ...
    @property
    def state(self) -> SingleAxisProfiler.State:
        ...
class CouplingMode:
    """
    kExact: prescribed motion evaluated at every RK4 stage, steps split at its jumps; kSampled: as Basilisk's effector, the sample at the step start seeds the step, its accelerations held, omega extrapolated and sigma_PM integrated.
    
    Members:
    
      kExact
    
      kSampled
    """
    __members__: typing.ClassVar[dict[str, CouplingMode]]
    kExact: typing.ClassVar[CouplingMode]
    kSampled: typing.ClassVar[CouplingMode]
    @typing.overload
    def __eq__(self, other: CouplingMode) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: CouplingMode) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class HubConfig:
    """
    Rigid hub (Basilisk's spacecraft.hub).
    """
    def __init__(self) -> None:
        ...
    @property
    def IHubPntBc_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        [kg m^2] inertia about Bc, B
        """
    @IHubPntBc_B.setter
    def IHubPntBc_B(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> None:
        ...
    @property
    def mHub(self) -> float:
        """
        [kg] hub mass
        """
    @mHub.setter
    def mHub(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_BcB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m] hub centre of mass relative to B
        """
    @r_BcB_B.setter
    def r_BcB_B(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class PrescribedBodyConfig:
    """
    A prescribed body P of the tree; r_MB_B and sigma_MB are relative to the parent's frame (the hub's B, or the parent body's P).
    """
    def __init__(self) -> None:
        ...
    @property
    def IPntPc_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        [kg m^2] inertia about Pc, P
        """
    @IPntPc_P.setter
    def IPntPc_P(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> None:
        ...
    @property
    def mass(self) -> float:
        """
        [kg] body mass
        """
    @mass.setter
    def mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def parent(self) -> int:
        """
        kHub (-1) or the index of an earlier body
        """
    @parent.setter
    def parent(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def r_MB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m] mount origin relative to the parent's origin, parent components
        """
    @r_MB_B.setter
    def r_MB_B(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def r_PcP_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m] Pc relative to P, P
        """
    @r_PcP_P.setter
    def r_PcP_P(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def sigma_MB(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [-] MRP of M relative to the parent's frame
        """
    @sigma_MB.setter
    def sigma_MB(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class ThrusterConfig:
    """
    A thruster fixed in the hub (body = kHub) or in a body (a gimbaled thruster); its force is HubInputs.thrusterForces[its index].
    """
    def __init__(self) -> None:
        ...
    @property
    def body(self) -> int:
        """
        kHub (-1) or a body index
        """
    @body.setter
    def body(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def thrDir_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [-] direction of the force on the spacecraft, the body's components
        """
    @thrDir_P.setter
    def thrDir_P(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def thrLoc_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m] application point relative to the body's origin, its components
        """
    @thrLoc_P.setter
    def thrLoc_P(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class HubDynamicsConfig:
    """
    Hub, bodies, thrusters and gravity.
    """
    hub: HubConfig
    def __init__(self) -> None:
        ...
    @property
    def bodies(self) -> list[PrescribedBodyConfig]:
        """
        the bodies (a list: assign the whole list; parents first)
        """
    @bodies.setter
    def bodies(self, arg0: collections.abc.Sequence[PrescribedBodyConfig]) -> None:
        ...
    @property
    def mu(self) -> float:
        """
        [m^3/s^2] gravitational parameter (0: no gravity), on each body's CM
        """
    @mu.setter
    def mu(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thrusters(self) -> list[ThrusterConfig]:
        """
        the thrusters on any body or the hub (a list: assign the whole list)
        """
    @thrusters.setter
    def thrusters(self, arg0: collections.abc.Sequence[ThrusterConfig]) -> None:
        ...
class HubInputs:
    """
    Forces held over a step.
    """
    def __init__(self) -> None:
        ...
    @property
    def force_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N] external force at B, B
        """
    @force_B.setter
    def force_B(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def force_N(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N] external force at B, N
        """
    @force_N.setter
    def force_N(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def thrusterForces(self) -> list[float]:
        """
        [N] forces of HubDynamicsConfig.thrusters (empty: all zero)
        """
    @thrusterForces.setter
    def thrusterForces(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def torque_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N m] external torque about B, B
        """
    @torque_B.setter
    def torque_B(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class HubState:
    """
    Integrated hub state.
    """
    def __init__(self, r_BN_N: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., v_BN_N: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., sigma_BN: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., omega_BN_B: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> None:
        ...
    @property
    def TotalAccumDVBdy(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s]
        """
    @TotalAccumDVBdy.setter
    def TotalAccumDVBdy(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def TotalAccumDV_BN_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s]
        """
    @TotalAccumDV_BN_B.setter
    def TotalAccumDV_BN_B(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def TotalAccumDV_CN_N(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s]
        """
    @TotalAccumDV_CN_N.setter
    def TotalAccumDV_CN_N(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def actuatorWork(self) -> list[float]:
        """
        [J] per body, the integral of its joint's actuator power
        """
    @actuatorWork.setter
    def actuatorWork(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def externalWork(self) -> float:
        """
        [J] integral of the input force and torque power
        """
    @externalWork.setter
    def externalWork(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega_BN_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s]
        """
    @omega_BN_B.setter
    def omega_BN_B(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def r_BN_N(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @r_BN_N.setter
    def r_BN_N(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def relativeLoadWork(self) -> float:
        """
        [J] integral of the loads' power on the motion relative to the CM
        """
    @relativeLoadWork.setter
    def relativeLoadWork(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_BN(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [-]
        """
    @sigma_BN.setter
    def sigma_BN(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def thrustWork(self) -> float:
        """
        [J] integral of the thrust power
        """
    @thrustWork.setter
    def thrustWork(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_BN_N(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s]
        """
    @v_BN_N.setter
    def v_BN_N(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class PrescribedState:
    """
    Prescribed state of P relative to M.
    """
    def __init__(self, sigma_PM: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., omega_PM_P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., omegaPrime_PM_P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., r_PM_M: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., rPrime_PM_M: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., rPrimePrime_PM_M: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> None:
        """
        From an MRP and rates (dcm_PM is computed); non-finite values raise ValueError.
        """
    @property
    def dcm_PM(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @dcm_PM.setter
    def dcm_PM(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> None:
        ...
    @property
    def jointAxis1_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/rad] Jacobian column of joint 1 (omega_PM_P = sum axis_i rate_i)
        """
    @jointAxis1_P.setter
    def jointAxis1_P(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def jointAxis2_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/rad]
        """
    @jointAxis2_P.setter
    def jointAxis2_P(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def jointRate1(self) -> float:
        """
        [rad/s]
        """
    @jointRate1.setter
    def jointRate1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def jointRate2(self) -> float:
        """
        [rad/s]
        """
    @jointRate2.setter
    def jointRate2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omegaPrime_PM_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s^2]
        """
    @omegaPrime_PM_P.setter
    def omegaPrime_PM_P(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def omega_PM_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s]
        """
    @omega_PM_P.setter
    def omega_PM_P(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def rPrimePrime_PM_M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s^2]
        """
    @rPrimePrime_PM_M.setter
    def rPrimePrime_PM_M(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def rPrime_PM_M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s]
        """
    @rPrime_PM_M.setter
    def rPrime_PM_M(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def r_PM_M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @r_PM_M.setter
    def r_PM_M(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def sigma_PM(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @sigma_PM.setter
    def sigma_PM(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class PrescribedMotionSource:
    """
    Analytic prescribed motion. Subclass it in Python (call super().__init__()): define at(t, limit) -> PrescribedState and optionally breakpoints(t0, t1) -> list of the jump instants strictly inside (t0, t1).
    """
    def __init__(self) -> None:
        ...
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex, limit: Limit = ...) -> PrescribedState:
        ...
    def breakpoints(self, t0: typing.SupportsFloat | typing.SupportsIndex, t1: typing.SupportsFloat | typing.SupportsIndex) -> list[float]:
        ...
class ConstantPrescribedSource(PrescribedMotionSource):
    """
    A state held constant.
    """
    def __init__(self, state: PrescribedState) -> None:
        ...
class SegmentRotationSource(PrescribedMotionSource):
    """
    Bang-bang rotation segments with a fixed translation.
    """
    def __init__(self, dcm_PM_initial: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], segments: collections.abc.Sequence[RotationSegment], r_PM_M: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> None:
        ...
    @property
    def segments(self) -> list[RotationSegment]:
        ...
class SmoothMotionParams:
    """
    [PM] = R(phi2, axis2) R(phi1, axis1) [P0M], sinusoidal angles.
    """
    def __init__(self) -> None:
        ...
    @property
    def amplitude1(self) -> float:
        """
        [rad]
        """
    @amplitude1.setter
    def amplitude1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def amplitude2(self) -> float:
        """
        [rad]
        """
    @amplitude2.setter
    def amplitude2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def axis1(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @axis1.setter
    def axis1(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def axis2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @axis2.setter
    def axis2(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def dcm_P0M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @dcm_P0M.setter
    def dcm_P0M(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> None:
        ...
    @property
    def frequency1(self) -> float:
        """
        [rad/s]
        """
    @frequency1.setter
    def frequency1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def frequency2(self) -> float:
        """
        [rad/s]
        """
    @frequency2.setter
    def frequency2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phase1(self) -> float:
        """
        [rad]
        """
    @phase1.setter
    def phase1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phase2(self) -> float:
        """
        [rad]
        """
    @phase2.setter
    def phase2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r0_PM_M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @r0_PM_M.setter
    def r0_PM_M(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def rAmplitude_PM_M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @rAmplitude_PM_M.setter
    def rAmplitude_PM_M(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def rFrequency(self) -> float:
        """
        [rad/s]
        """
    @rFrequency.setter
    def rFrequency(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SmoothPrescribedSource(PrescribedMotionSource):
    """
    Smooth analytic test motion.
    """
    def __init__(self, params: SmoothMotionParams) -> None:
        ...
class FunctionPrescribedSource(PrescribedMotionSource):
    """
    A source from callables at(t, limit) and breakpoints(t0, t1).
    """
    def __init__(self, at: collections.abc.Callable[[float, Limit], PrescribedState], breakpoints: collections.abc.Callable[[float, float], collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]] = None) -> None:
        ...
class BodyKinematics:
    """
    One body relative to B, B components.
    """
    @property
    def IPntPc_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        [kg m^2]
        """
    @property
    def dcm_BM(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def dcm_BP(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def omegaPrime_PB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s^2]
        """
    @property
    def omega_PB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s]
        """
    @property
    def omega_PM_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s] joint rotation rate
        """
    @property
    def rPrimePrime_PB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s^2]
        """
    @property
    def rPrimePrime_PcB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s^2]
        """
    @property
    def rPrime_PB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s]
        """
    @property
    def rPrime_PM_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s] joint translation rate
        """
    @property
    def rPrime_PcB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s]
        """
    @property
    def r_PB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @property
    def r_PcB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
class TreeKinematics:
    """
    The tree relative to B: every body's kinematics and the system terms (B components).
    """
    @property
    def IScPntBPrime_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        [kg m^2/s] B-frame derivative of IScPntB_B
        """
    @property
    def IScPntB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        [kg m^2] system inertia about B
        """
    @property
    def IScPntCInv_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        [1/(kg m^2)] inverse of the system inertia about C
        """
    @property
    def bodies(self) -> list[BodyKinematics]:
        """
        per body, in body order
        """
    @property
    def hRel_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [kg m^2/s] sum of IPntPc_B omega_PB_B + m_P r_PcB_B x rPrime_PcB_B
        """
    @property
    def rPrime_CB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s]
        """
    @property
    def r_CB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m] system centre of mass
        """
class BodyOutputs:
    """
    One body's outputs; the joint reaction is what the parent exerts on the body's subtree through the joint.
    """
    @property
    def actuatorPower(self) -> float:
        """
        [W] joint torque . omega_PM + joint force . rPrime_PM
        """
    @property
    def actuatorTorque(self) -> float:
        """
        [N m] jointAxis1_P . jointTorquePntP_P
        """
    @property
    def actuatorTorque2(self) -> float:
        """
        [N m] jointAxis2_P . jointTorquePntP_P
        """
    @property
    def jointForce_M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N] M components
        """
    @property
    def jointPower(self) -> float:
        """
        [W] jointTorquePntP_P . omega_PM_P, actuatorPower's rotational part
        """
    @property
    def jointTorquePntP_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N m] about P, P components
        """
    @property
    def jointTorquePower(self) -> float:
        """
        [W] actuatorTorque jointRate1 + actuatorTorque2 jointRate2
        """
    @property
    def jointTorque_M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N m] about M, M components
        """
    @property
    def mountForce_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N] the subtree's force on its parent, B components
        """
    @property
    def mountTorque_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N m] the subtree's torque on its parent about B, B components
        """
    @property
    def omegaPrime_PM_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s^2]
        """
    @property
    def omega_PM_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s]
        """
    @property
    def omega_PN_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s]
        """
    @property
    def r_PM_M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @property
    def sigma_PM(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [-]
        """
    @property
    def sigma_PN(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [-]
        """
class HubAccelerations:
    """
    Solution of Eqs. 27-28.
    """
    @property
    def forceGravity_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N]
        """
    @property
    def forceNonConservative_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N]
        """
    @property
    def omegaDot_BN_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s^2]
        """
    @property
    def rDDot_BN_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s^2]
        """
class HubOutputs:
    """
    Outputs at one instant.
    """
    @property
    def H_C_N(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [kg m^2/s] about the system CM
        """
    @property
    def H_N(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [kg m^2/s] about N's origin
        """
    @property
    def P_N(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [kg m/s]
        """
    @property
    def accel(self) -> HubAccelerations:
        ...
    @property
    def actuatorPower(self) -> float:
        """
        [W] sum over the joints
        """
    @property
    def bodies(self) -> list[BodyOutputs]:
        """
        per body, in body order
        """
    @property
    def externalPower(self) -> float:
        """
        [W] input force and torque
        """
    @property
    def nonConservativeAccelpntB_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s^2]
        """
    @property
    def orbKineticEnergy(self) -> float:
        """
        [J]
        """
    @property
    def potentialEnergy(self) -> float:
        """
        [J] gravitational potential energy of the point masses (0 without mu)
        """
    @property
    def r_CN_N(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @property
    def relativeLoadPower(self) -> float:
        """
        [W] thrust, input loads and gravity on the motion relative to the CM
        """
    @property
    def rotKineticEnergy(self) -> float:
        """
        [J]
        """
    @property
    def thrustPower(self) -> float:
        """
        [W] all thrusters
        """
    @property
    def v_CN_N(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s]
        """
class HubDynamics:
    """
    Validated model: Eqs. 27-28 at one instant.
    """
    def __init__(self, config: HubDynamicsConfig) -> None:
        ...
    @typing.overload
    def accelerations(self, state: HubState, prescribed: PrescribedState, inputs: HubInputs = ...) -> HubAccelerations:
        ...
    @typing.overload
    def accelerations(self, state: HubState, prescribed: collections.abc.Sequence[PrescribedState], inputs: HubInputs = ...) -> HubAccelerations:
        """
        With one prescribed state per body.
        """
    @typing.overload
    def kinematics(self, prescribed: collections.abc.Sequence[PrescribedState]) -> TreeKinematics:
        """
        The tree's kinematics from one prescribed state per body.
        """
    @typing.overload
    def kinematics(self, prescribed: PrescribedState) -> TreeKinematics:
        """
        A model of one body: its kinematics from its state.
        """
    def numBodies(self) -> int:
        ...
    @typing.overload
    def outputs(self, state: HubState, prescribed: PrescribedState, inputs: HubInputs = ...) -> HubOutputs:
        ...
    @typing.overload
    def outputs(self, state: HubState, prescribed: collections.abc.Sequence[PrescribedState], inputs: HubInputs = ...) -> HubOutputs:
        """
        With one prescribed state per body.
        """
    def systemMass(self) -> float:
        """
        [kg]
        """
    @property
    def config(self) -> HubDynamicsConfig:
        ...
class IntegrationOptions:
    mode: CouplingMode
    splitAtBreakpoints: bool
    def __init__(self, mode: CouplingMode = ..., splitAtBreakpoints: bool = True) -> None:
        ...
class IntegrationStats:
    def __init__(self) -> None:
        ...
    @property
    def mrpSwitchCount(self) -> int:
        ...
    @property
    def rkSteps(self) -> int:
        """
        RK4 steps, sub-steps included
        """
    @property
    def velocityJumps(self) -> int:
        """
        instants where a prescribed velocity jumped by more than kVelocityJumpRelTol (impulse applied)
        """
class BodyJumpImpulse:
    """
    One body's share of a velocity jump (its joint's impulse).
    """
    @property
    def dOmega_PM_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s]
        """
    @property
    def force_M(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N s] on the subtree, M components
        """
    @property
    def joint1(self) -> float:
        """
        [N m s] along joint column 1
        """
    @property
    def joint2(self) -> float:
        """
        [N m s] along joint column 2
        """
    @property
    def torquePntP_P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [N m s] on the subtree about P, P components
        """
    @property
    def work(self) -> float:
        """
        [J] the joint's impulsive work
        """
class VelocityJumpEvent:
    """
    A velocity jump at one instant.
    """
    @property
    def bodies(self) -> list[BodyJumpImpulse]:
        """
        per body, in body order
        """
    @property
    def dOmega_BN_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [rad/s]
        """
    @property
    def dv_BN_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m/s]
        """
    @property
    def t(self) -> float:
        """
        [s] the instant
        """
    @property
    def time_ns(self) -> int:
        """
        [ns] the instant to the nearest ns (scheduler modules; else 0)
        """
class HubPropagator:
    """
    Model, state and time advanced by fixed RK4 steps (no scheduler).
    """
    def __init__(self, config: HubDynamicsConfig, initial: HubState = ..., t0: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def clearJumps(self) -> None:
        ...
    def jumps(self) -> list[VelocityJumpEvent]:
        """
        The significant velocity jumps applied so far (list of VelocityJumpEvent).
        """
    @typing.overload
    def outputs(self, source: PrescribedMotionSource, inputs: HubInputs = ...) -> HubOutputs:
        """
        Outputs at the current time.
        """
    @typing.overload
    def outputs(self, sources: collections.abc.Sequence[PrescribedMotionSource], inputs: HubInputs = ...) -> HubOutputs:
        """
        Outputs of the tree at the current time, one source per body.
        """
    @typing.overload
    def propagate(self, tEnd: typing.SupportsFloat | typing.SupportsIndex, h: typing.SupportsFloat | typing.SupportsIndex, source: PrescribedMotionSource, inputs: HubInputs = ..., options: IntegrationOptions = ...) -> None:
        """
        Steps of h [s] up to tEnd (the last one lands on tEnd).
        """
    @typing.overload
    def propagate(self, tEnd: typing.SupportsFloat | typing.SupportsIndex, h: typing.SupportsFloat | typing.SupportsIndex, sources: collections.abc.Sequence[PrescribedMotionSource], inputs: HubInputs = ..., options: IntegrationOptions = ...) -> None:
        """
        The tree, one source per body.
        """
    @typing.overload
    def step(self, h: typing.SupportsFloat | typing.SupportsIndex, source: PrescribedMotionSource, inputs: HubInputs = ..., options: IntegrationOptions = ...) -> None:
        """
        One step of h [s].
        """
    @typing.overload
    def step(self, h: typing.SupportsFloat | typing.SupportsIndex, sources: collections.abc.Sequence[PrescribedMotionSource], inputs: HubInputs = ..., options: IntegrationOptions = ...) -> None:
        """
        One step of the tree, one source per body.
        """
    @property
    def model(self) -> HubDynamics:
        ...
    @property
    def state(self) -> HubState:
        ...
    @property
    def stats(self) -> IntegrationStats:
        ...
    @property
    def time(self) -> float:
        """
        [s]
        """
class SpacecraftHubDynamics(SysModel):
    """
    Rigid hub carrying a tree of prescribed bodies (every body alike: addPrescribedBody, body(i)), RK4, exactly coupled to their analytic motions (see docs/dynamics.md).
    """
    class Config:
        """
        Set before Reset; read-only afterwards.
        """
        couplingMode: CouplingMode
        dynamics: HubDynamicsConfig
        def __init__(self) -> None:
            ...
        @property
        def gimbalTables(self) -> list[LookupTable]:
            """
            per body: the LookupTable of its gimbalMotionProfileInMsg (shared with the profiler, not copied; None without)
            """
        @gimbalTables.setter
        def gimbalTables(self, arg1: collections.abc.Sequence[LookupTable]) -> None:
            ...
        @property
        def omega_BN_BInit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
            """
            [rad/s]
            """
        @omega_BN_BInit.setter
        def omega_BN_BInit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
            ...
        @property
        def r_BN_NInit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
            """
            [m]
            """
        @r_BN_NInit.setter
        def r_BN_NInit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
            ...
        @property
        def sigma_BNInit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
            """
            [-]
            """
        @sigma_BNInit.setter
        def sigma_BNInit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
            ...
        @property
        def thrusterForces(self) -> list[float]:
            """
            [N] forces of dynamics.thrusters without thrArrayCmdForceInMsg (empty: 0)
            """
        @thrusterForces.setter
        def thrusterForces(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
            ...
        @property
        def v_BN_NInit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
            """
            [m/s]
            """
        @v_BN_NInit.setter
        def v_BN_NInit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
            ...
    class State:
        """
        Read-only copy of the module's state.
        """
        @property
        def energyReference(self) -> float:
            """
            [J] mechanical energy minus the work at Reset
            """
        @property
        def hub(self) -> HubState:
            ...
        @property
        def isReset(self) -> bool:
            ...
        @property
        def lastUpdateTime(self) -> int:
            """
            [ns]
            """
        @property
        def origin(self) -> int:
            """
            [ns] local time 0 of every body's source
            """
        @property
        def outputs(self) -> HubOutputs:
            ...
        @property
        def sampledFallbackSteps(self) -> int:
            ...
        @property
        def stats(self) -> IntegrationStats:
            ...
    config: SpacecraftHubDynamics.Config
    def __init__(self) -> None:
        ...
    def addPrescribedBody(self, body: PrescribedBodyConfig, gimbalTable: LookupTable = None) -> int:
        """
        Append a body (before Reset) with its own ports and, for a gimbal driven through gimbalMotionProfileInMsg, its profiler's table; returns its index (0, 1, ...).
        """
    def body(self, i: typing.SupportsInt | typing.SupportsIndex) -> PrescribedBodyPorts:
        """
        Ports of body i (0 <= i < numBodies()).
        """
    def clearVelocityJumps(self) -> None:
        ...
    def numBodies(self) -> int:
        ...
    def velocityJumps(self) -> list[VelocityJumpEvent]:
        """
        The significant velocity jumps since Reset or clearVelocityJumps (list of VelocityJumpEvent, time_ns the instant).
        """
    @property
    def extForceTorqueInMsg(self) -> ExtForceTorqueMsgReader:
        ...
    @property
    def hubDynamicsOutMsg(self) -> HubDynamicsMsg:
        ...
    @property
    def model(self) -> HubDynamics:
        ...
    @property
    def scStateOutMsg(self) -> SCStatesMsg:
        ...
    @property
    def state(self) -> SpacecraftHubDynamics.State:
        ...
    @property
    def thrArrayCmdForceInMsg(self) -> THRArrayCmdForceMsgReader:
        """
        thrForce[i]: force of config.dynamics.thrusters[i]
        """
class PrescribedBodyPorts:
    """
    Ports of one body of SpacecraftHubDynamics.
    """
    @property
    def gimbalMotionProfileInMsg(self) -> GimbalMotionProfileMsgReader:
        """
        both motors and the kinematic model (needs the body's gimbal table)
        """
    @property
    def prescribedBodyOutMsg(self) -> PrescribedBodyStateMsg:
        ...
    @property
    def prescribedRotationInMsg(self) -> PrescribedRotationMsgReader:
        ...
    @property
    def prescribedRotationProfileInMsg(self) -> PrescribedRotationProfileMsgReader:
        ...
    @property
    def prescribedTranslationInMsg(self) -> PrescribedTranslationMsgReader:
        ...
def accumulatedWork(state: HubState) -> float:
    """
    [J] sum of actuatorWork + thrustWork + externalWork.
    """
def bmatMrp(sigma: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    [B(sigma)] of MRP kinematics.
    """
def c1(angle: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    Single-axis DCM C1(angle) [rad].
    """
def c2(angle: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    Single-axis DCM C2(angle) [rad].
    """
def c3(angle: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    Single-axis DCM C3(angle) [rad].
    """
def day2nano(days: typing.SupportsFloat | typing.SupportsIndex) -> int:
    """
    [day] -> [ns], exactly rounded.
    """
def dcmToEp(dcm: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
    """
    Sheppard's method; beta0 >= 0.
    """
def dcmToEuler2(i: typing.SupportsInt | typing.SupportsIndex, j: typing.SupportsInt | typing.SupportsIndex, dcm: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    """
    Angles (a, b) of the (i-j) sequence, each in (-pi, pi].
    """
def dcmToMrp(dcm: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    Short-set MRP.
    """
def dcmToPrv(dcm: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    PRV with Phi in [0, pi].
    """
def describedStep(motion: StepperMotion, k: typing.SupportsInt | typing.SupportsIndex) -> MotionStep:
    ...
def describedSteps(motion: StepperMotion) -> int:
    ...
def energyBalanceResidual(outputs0: HubOutputs, state0: HubState, outputs1: HubOutputs, state1: HubState) -> float:
    """
    [J] (E1 - E0) - (W1 - W0) between two instants of one run.
    """
def epCompose(beta_FB: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], beta_BN: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
    """
    EP of [FB][BN].
    """
def epRelative(beta_FN: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], beta_BN: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
    """
    EP of [FN][BN]^T.
    """
def epToDcm(beta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    ...
def epToMrp(beta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    ...
def epToPrv(beta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    ...
def euler2Rates(i: typing.SupportsInt | typing.SupportsIndex, j: typing.SupportsInt | typing.SupportsIndex, dcm_FM: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], omega_FM_F: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    """
    (tipDot, tiltDot) of the angles dcmToEuler2 reads.
    """
def euler2ToDcm(i: typing.SupportsInt | typing.SupportsIndex, j: typing.SupportsInt | typing.SupportsIndex, a: typing.SupportsFloat | typing.SupportsIndex, b: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    [C_j(b)][C_i(a)] for the two-axis (i-j) sequence.
    """
def euler3ToDcm(i: typing.SupportsInt | typing.SupportsIndex, j: typing.SupportsInt | typing.SupportsIndex, k: typing.SupportsInt | typing.SupportsIndex, angles: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    [C_k(angles[2])][C_j(angles[1])][C_i(angles[0])].
    """
def evaluateGimbal(table: LookupTable, motion1: StepperMotion, motion2: StepperMotion, t: typing.SupportsInt | typing.SupportsIndex, limit: Limit = ..., clampToTable: bool = False) -> GimbalState:
    """
    Gimbal state at t [ns] (analytic).
    """
def evaluateGimbalMany(table: LookupTable, motion1: StepperMotion, motion2: StepperMotion, t: typing.Annotated[numpy.typing.ArrayLike, numpy.uint64]) -> dict:
    """
    evaluateGimbal at an array of times [ns]: dict of numpy arrays sigma_PM (N, 3), omega_PM_P, omegaPrime_PM_P, tipTilt (N, 4: tip, tilt, tipDot, tiltDot) and theta (N, 2).
    """
def evaluateGimbalMotion(table: LookupTable, kinematics: GimbalKinematics, m1: StepperMotion, m2: StepperMotion, t: typing.SupportsInt | typing.SupportsIndex, limit: Limit = ..., clampToTable: bool = False) -> GimbalMotionState:
    """
    Gimbal at t [ns] (integer) in either kinematic model, with the Jacobian columns.
    """
def evaluateMotion(motion: StepperMotion, t: typing.SupportsInt | typing.SupportsIndex, limit: Limit = ...) -> StepperKinematics:
    """
    Kinematics of the described motion at t [ns].
    """
def evaluatePrescribedProfile(profile: PrescribedRotationProfileMsgPayload, t_s: typing.SupportsFloat | typing.SupportsIndex, limit: Limit = ...) -> RotationState:
    """
    RotationState of the profile at t_s [s] (at rest between segments).
    """
def evaluateSingleAxis(drive: SingleAxisDrive, motion: StepperMotion, t: typing.SupportsInt | typing.SupportsIndex, limit: Limit = ...) -> SingleAxisState:
    """
    The drive at t [ns] (integer) driven by the described motor motion.
    """
def evaluateSingleAxisMany(drive: SingleAxisDrive, motion: StepperMotion, t: typing.Annotated[numpy.typing.ArrayLike, numpy.uint64], limit: Limit = ...) -> dict:
    """
    evaluateSingleAxis at an array of times [ns]: dict of numpy arrays theta (N, 3: theta, thetaDot, thetaDDot of the joint), sigma_PM, omega_PM_P, omegaPrime_PM_P (N, 3).
    """
def findAngleLimitViolation(table: LookupTable, theta1: typing.SupportsFloat | typing.SupportsIndex, theta2: typing.SupportsFloat | typing.SupportsIndex, limits: TipTiltLimits, where: str = '') -> str | None:
    """
    Message if the gimbal at these motor angles leaves the table or the limits, else None.
    """
def findJointLimitViolation(drive: SingleAxisDrive, motion: StepperMotion, t: typing.SupportsInt | typing.SupportsIndex, limits: JointAngleLimits) -> str | None:
    """
    Message of the first step from t [ns] on that leaves the joint limits, else None.
    """
def findLimitViolation(table: LookupTable, motion1: StepperMotion, motion2: StepperMotion, limits: TipTiltLimits) -> str | None:
    """
    Message of the first place the motion leaves the limits or the table, else None.
    """
def findTableLimitViolation(table: LookupTable, m1: StepperMotion, m2: StepperMotion, limits: TipTiltLimits) -> str | None:
    """
    Message if the (simultaneous) motion in table kinematics leaves the table or the limits, else None.
    """
def gimbalFromMotorStates(table: LookupTable, theta1: typing.SupportsFloat | typing.SupportsIndex, thetaDot1: typing.SupportsFloat | typing.SupportsIndex, thetaDDot1: typing.SupportsFloat | typing.SupportsIndex, theta2: typing.SupportsFloat | typing.SupportsIndex, thetaDot2: typing.SupportsFloat | typing.SupportsIndex, thetaDDot2: typing.SupportsFloat | typing.SupportsIndex, clampToTable: bool = False) -> GimbalState:
    """
    Gimbal state from the motors' sampled theta [rad], thetaDot [rad/s], thetaDDot [rad/s^2] (StepperMotorMsgPayload): the table attitude and rates along the moving motor's cell.
    """
def gimbalStepsInWindow(table: LookupTable, motion1: StepperMotion, motion2: StepperMotion, t0: typing.SupportsInt | typing.SupportsIndex, t1: typing.SupportsInt | typing.SupportsIndex, clampToTable: bool = False) -> list[GimbalStep]:
    ...
def hour2nano(hours: typing.SupportsFloat | typing.SupportsIndex) -> int:
    """
    [h] -> [ns], exactly rounded.
    """
@typing.overload
def hubStep(model: HubDynamics, state: HubState, t0: typing.SupportsFloat | typing.SupportsIndex, t1: typing.SupportsFloat | typing.SupportsIndex, source: PrescribedMotionSource, inputs: HubInputs = ..., options: IntegrationOptions = ...) -> tuple[HubState, IntegrationStats]:
    """
    One RK4 step (split at the source's breakpoints): returns (state, stats).
    """
@typing.overload
def hubStep(model: HubDynamics, state: HubState, t0: typing.SupportsFloat | typing.SupportsIndex, t1: typing.SupportsFloat | typing.SupportsIndex, sources: collections.abc.Sequence[PrescribedMotionSource], inputs: HubInputs = ..., options: IntegrationOptions = ...) -> tuple[HubState, IntegrationStats]:
    """
    One RK4 step of the tree, one source per body: returns (state, stats).
    """
def makePrescribedProfile(segments: collections.abc.Sequence[RotationSegment], validFrom_ns: typing.SupportsInt | typing.SupportsIndex, validUntil_ns: typing.SupportsInt | typing.SupportsIndex, dcm_PM_start: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> PrescribedRotationProfileMsgPayload:
    ...
def mechanicalEnergy(outputs: HubOutputs) -> float:
    """
    [J] rotKineticEnergy + orbKineticEnergy + potentialEnergy.
    """
def min2nano(minutes: typing.SupportsFloat | typing.SupportsIndex) -> int:
    """
    [min] -> [ns], exactly rounded.
    """
def motionEndTime(motion: StepperMotion) -> int:
    """
    [ns] end of the described motion.
    """
def motionFromPayload(payload: StepperMotorProfileMsgPayload) -> StepperMotion:
    ...
def motionPhaseAt(motion: StepperMotion, t: typing.SupportsInt | typing.SupportsIndex, limit: Limit = ...) -> MotionPhase:
    """
    Phase of the described motor at t [ns].
    """
def motorAnglesForTipTilt(table: LookupTable, tipRef_rad: typing.SupportsFloat | typing.SupportsIndex, tiltRef_rad: typing.SupportsFloat | typing.SupportsIndex, theta1_0_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0, theta2_0_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    """
    Motor angles [rad] reaching the reference (nearest the start); ValueError outside the reachable set.
    """
def mrpCompose(sigma_FB: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], sigma_BN: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    MRP of [FB][BN].
    """
def mrpRate(sigma: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], omega: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    sigmaDot = B(sigma) omega / 4.
    """
def mrpRelative(sigma_FN: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], sigma_BN: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    MRP of [FN][BN]^T.
    """
def mrpShadow(sigma: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    ...
def mrpSwitch(sigma: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], threshold: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    ...
def mrpToDcm(sigma: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    ...
def mrpToEp(sigma: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
    ...
def mrpToPrv(sigma: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    ...
def nano2day(nanos: typing.SupportsInt | typing.SupportsIndex) -> float:
    ...
def nano2hour(nanos: typing.SupportsInt | typing.SupportsIndex) -> float:
    ...
def nano2min(nanos: typing.SupportsInt | typing.SupportsIndex) -> float:
    ...
def nano2sec(nanos: typing.SupportsInt | typing.SupportsIndex) -> float:
    """
    [ns] -> [s], correctly rounded.
    """
def normalizeColumnName(name: str) -> str:
    ...
def normalizedAxis(name: str, v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    v / |v|; raises ValueError naming `name` unless v is finite and of nonzero norm.
    """
def principalRotationToDcm(axis: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], phi: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    DCM of a rotation by phi [rad] about axis.
    """
def profileBreakpoints(profile: PrescribedRotationProfileMsgPayload, t0_s: typing.SupportsFloat | typing.SupportsIndex, t1_s: typing.SupportsFloat | typing.SupportsIndex) -> list[float]:
    """
    Acceleration-jump instants strictly inside (t0_s, t1_s), sorted.
    """
def profileSegments(profile: PrescribedRotationProfileMsgPayload) -> list[RotationSegment]:
    """
    Segments of a PrescribedRotationProfileMsgPayload (times in s).
    """
def prvAdd(first: PrincipalRotation, second: PrincipalRotation) -> PrincipalRotation:
    """
    Principal rotation of 'first, then second' (paper Eq. 19).
    """
def prvSubtract(final: PrincipalRotation, initial: PrincipalRotation) -> PrincipalRotation:
    """
    Relative principal rotation (paper Eq. 16).
    """
def prvToDcm(gamma: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    ...
def prvToEp(gamma: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
    ...
def prvToMrp(gamma: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    ...
def relativeEnergyBalanceResidual(outputs0: HubOutputs, state0: HubState, outputs1: HubOutputs, state1: HubState) -> float:
    """
    [J] the balance of the motion relative to the CM between two instants of one run.
    """
def relativeWork(state: HubState) -> float:
    """
    [J] sum of actuatorWork + relativeLoadWork.
    """
def requireInertia(name: str, inertia: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> None:
    """
    Raise ValueError naming `name` unless the 3x3 inertia is finite, symmetric, positive definite and physically possible (the check HubDynamicsConfig uses).
    """
def requireSequential(motion1: StepperMotion, motion2: StepperMotion) -> None:
    ...
def sec2nano(seconds: typing.SupportsFloat | typing.SupportsIndex) -> int:
    """
    [s] -> [ns], exactly rounded (ties to even); negative, NaN, inf or too large raise.
    """
def singleAxisDcm(axis: typing.SupportsInt | typing.SupportsIndex, angle: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    C_axis(angle) for axis in {1, 2, 3}.
    """
def singleAxisFromMotorState(drive: SingleAxisDrive, theta: typing.SupportsFloat | typing.SupportsIndex, thetaDot: typing.SupportsFloat | typing.SupportsIndex, thetaDDot: typing.SupportsFloat | typing.SupportsIndex) -> SingleAxisState:
    """
    The drive from the motor's sampled theta [rad], thetaDot [rad/s], thetaDDot [rad/s^2].
    """
def singleAxisStepsInWindow(drive: SingleAxisDrive, motion: StepperMotion, t0: typing.SupportsInt | typing.SupportsIndex, t1: typing.SupportsInt | typing.SupportsIndex) -> list[SingleAxisStep]:
    """
    Every described step meeting [t0, t1] [ns], as SingleAxisSteps in time order.
    """
def slerp(dcm0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], dcm1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], u: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    Spherical linear interpolation between two DCMs.
    """
def stepCountsForTipTilt(table: LookupTable, tipRef_rad: typing.SupportsFloat | typing.SupportsIndex, tiltRef_rad: typing.SupportsFloat | typing.SupportsIndex, theta1_0_rad: typing.SupportsFloat | typing.SupportsIndex, theta2_0_rad: typing.SupportsFloat | typing.SupportsIndex, stepAngle_rad: typing.SupportsFloat | typing.SupportsIndex) -> StepCountSolution:
    """
    Whole step counts (Eq. 1 rounded) and the pointing residual.
    """
def stepNodeCrossings(nodes: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], thetaStart: typing.SupportsFloat | typing.SupportsIndex, thetaEnd: typing.SupportsFloat | typing.SupportsIndex, duration: typing.SupportsInt | typing.SupportsIndex) -> list[NodeCrossing]:
    """
    Nodes [rad] crossed strictly inside a step of duration [ns], with their instants.
    """
def stepSegment(table: LookupTable, motor: typing.SupportsInt | typing.SupportsIndex, thetaStart: typing.SupportsFloat | typing.SupportsIndex, thetaEnd: typing.SupportsFloat | typing.SupportsIndex, otherTheta: typing.SupportsFloat | typing.SupportsIndex, t0: typing.SupportsFloat | typing.SupportsIndex, duration: typing.SupportsFloat | typing.SupportsIndex, clampToTable: bool = False) -> RotationSegment:
    ...
def stepsMeeting(motion: StepperMotion, t0: typing.SupportsInt | typing.SupportsIndex, t1: typing.SupportsInt | typing.SupportsIndex) -> StepRange:
    """
    Described steps whose interval meets [t0, t1] [ns].
    """
def stopIfCommandedAt(motion: StepperMotion, t: typing.SupportsInt | typing.SupportsIndex) -> StopPoint:
    """
    Rest point if a zero-step command arrives at t [ns].
    """
def tableColumnAliases() -> dict:
    """
    dict role -> accepted (normalised) header names.
    """
def tableFingerprint(table: LookupTable) -> int:
    """
    64-bit fingerprint of a table's nodes and values.
    """
def tableRateAxis(table: LookupTable, motor: typing.SupportsInt | typing.SupportsIndex, theta1: typing.SupportsFloat | typing.SupportsIndex, theta2: typing.SupportsFloat | typing.SupportsIndex, direction: typing.SupportsInt | typing.SupportsIndex, clampToTable: bool = False) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    Rate axis w [rad/rad] (numpy (3,)) of the table attitude along one motor, in the cell that motion towards direction (+1/-1) enters: omega_PM_P = w thetaDot.
    """
def thrustAlignmentSteps(table: LookupTable, r_CM_M: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], location_P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], direction_P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], theta1_rad: typing.SupportsFloat | typing.SupportsIndex, theta2_rad: typing.SupportsFloat | typing.SupportsIndex, stepAngle_rad: typing.SupportsFloat | typing.SupportsIndex) -> AlignmentSteps:
    """
    Whole step counts from (theta1, theta2) putting the thrust line nearest through r_CM_M: the closed-form solution nearest the current attitude that the table reaches.
    """
def thrustLineOffset(eulerI: typing.SupportsInt | typing.SupportsIndex, eulerJ: typing.SupportsInt | typing.SupportsIndex, tip: typing.SupportsFloat | typing.SupportsIndex, tilt: typing.SupportsFloat | typing.SupportsIndex, r_CM_M: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], location_P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], direction_P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> float:
    """
    [m] distance from r_CM_M to the thrust line at (tip, tilt).
    """
def thrustThroughPoint(eulerI: typing.SupportsInt | typing.SupportsIndex, eulerJ: typing.SupportsInt | typing.SupportsIndex, r_CM_M: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], location_P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], direction_P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], tipFree: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> list[ThrustAlignment]:
    """
    Every (tip, tilt) [rad] of the (i-j) sequence putting the thrust line (location_P, direction_P in P) through r_CM_M (M components, from the pivot): up to four.
    """
def tilde(v: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    Cross-product matrix [v~] (tilde(v) @ w = v x w).
    """
def toProfilePayload(motion: StepperMotion) -> StepperMotorProfileMsgPayload:
    ...
def validateConfig(config: HubDynamicsConfig) -> None:
    """
    Raise ValueError naming the first bad field.
    """
def validatePrescribedProfile(profile: PrescribedRotationProfileMsgPayload, name: str = 'prescribed rotation profile') -> None:
    ...
kDcmOrthoTol: float = 1e-09
kEuler2Singular: float = 1e-12
kHub: int = -1
kMaxProfileSegments: int = 64
kMaxThrusters: int = 36
kPrvSmallAngle: float = 1e-08
kSlerpSmallAngle: float = 1e-10
kVelocityJumpRelTol: float = 1e-09
