"""Modules that read each other's messages (a controller and its motors) keep each other alive
while either is reachable and are freed by the cycle collector once neither is (issue 27: every
run_scenario leaked its chain)."""
import gc
import tracemalloc
import weakref

import gimbalkit as gk
from gimbalkit.config import parse_config
from gimbalkit.scenario import run_scenario


def wired_gimbal():
    ctrl = gk.StepController()
    m1, m2 = gk.StepperMotor(), gk.StepperMotor()
    m1.motorStepCommandInMsg.subscribeTo(ctrl.motor1StepCommandOutMsg)
    m2.motorStepCommandInMsg.subscribeTo(ctrl.motor2StepCommandOutMsg)
    ctrl.motor1ProfileInMsg.subscribeTo(m1.stepperMotorProfileOutMsg)
    ctrl.motor2ProfileInMsg.subscribeTo(m2.stepperMotorProfileOutMsg)
    return ctrl, m1, m2


def test_modules_reading_each_other_are_freed_and_kept_while_read():
    ctrl, m1, m2 = wired_gimbal()
    refs = [weakref.ref(x) for x in (ctrl, m1, m2)]
    # While the controller lives, the motors it reads live (and it lives while they read it).
    del m1, m2
    gc.collect()
    assert all(r() is not None for r in refs)
    assert not ctrl.motor1ProfileInMsg.isWritten()  # still readable: the motor is there
    del ctrl
    gc.collect()
    assert [r() for r in refs] == [None, None, None]


def live_modules():
    return sum(isinstance(o, gk.SysModel) for o in gc.get_objects())


def test_modules_are_seen_by_the_collector():
    ctrl = gk.StepController()
    assert any(o is ctrl for o in gc.get_objects())  # so live_modules below counts them


def test_run_scenario_does_not_accumulate_memory():
    cfg = parse_config({"simulation": {"stop_time_s": 3.0}, "command": {"steps": [1, 1]}})
    run_scenario(cfg, plots=False)  # warm-up: caches, tables, first imports
    gc.collect()
    modules = live_modules()
    for _ in range(3):
        run_scenario(cfg, plots=False)
    gc.collect()
    assert live_modules() == modules  # every module of every run was freed
    tracemalloc.start()
    try:
        for _ in range(10):  # the caches of the first runs fill up
            run_scenario(cfg, plots=False)
        gc.collect()
        before = tracemalloc.get_traced_memory()[0]
        for _ in range(20):
            run_scenario(cfg, plots=False)
        gc.collect()
        growth = tracemalloc.get_traced_memory()[0] - before
    finally:
        tracemalloc.stop()
    # The chain's cycle leaked about 4 kB a run; what is left is well under 1 kB a run.
    assert growth < 20 * 1000, f"{growth} B over 20 runs"
