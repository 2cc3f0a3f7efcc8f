"""
Trivial C++ modules for tests and benchmarks.
"""
from __future__ import annotations
import gimbalkit._core
__all__: list[str] = ['Counter', 'StepperMotorPassThrough']
class Counter(gimbalkit._core.SysModel):
    """
    Counts its UpdateState calls.
    """
    def __init__(self) -> None:
        ...
    @property
    def count(self) -> int:
        ...
    @property
    def lastTime(self) -> int:
        """
        [ns] time of the last UpdateState
        """
class StepperMotorPassThrough(gimbalkit._core.SysModel):
    """
    Copies its input message to its output.
    """
    def __init__(self) -> None:
        ...
    @property
    def stepperMotorInMsg(self) -> gimbalkit._core.StepperMotorMsgReader:
        ...
    @property
    def stepperMotorOutMsg(self) -> gimbalkit._core.StepperMotorMsg:
        ...
