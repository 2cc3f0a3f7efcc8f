"""Python surface of the framework: Basilisk-shaped driving, messages written from Python,
recorders as numpy arrays, Python modules, lifetimes and error mapping."""
import gc
import math
import weakref
from fractions import Fraction

import numpy as np
import pytest

import gimbalkit
from gimbalkit import macros
from gimbalkit._core import _testing


class Logger(gimbalkit.SysModel):
    """Python module appending (ModelTag, t) to a shared list."""

    def __init__(self, tag, log):
        super().__init__()
        self.ModelTag = tag
        self.log = log

    def Reset(self, CurrentSimNanos):
        self.log.append(("reset:" + self.ModelTag, CurrentSimNanos))

    def UpdateState(self, CurrentSimNanos):
        self.log.append((self.ModelTag, CurrentSimNanos))


def make_sim(period=10, offset=0):
    sim = gimbalkit.SimBaseClass()
    proc = sim.CreateNewProcess("proc", 1)
    proc.addTask(sim.CreateNewTask("task", period, FirstStart=offset), 1)
    return sim


def run(sim, stop):
    sim.ConfigureStopTime(stop)
    sim.ExecuteSimulation()


# ---- time helpers -----------------------------------------------------------------------------

@pytest.mark.parametrize("seconds", [0.1, 0.3, 1e-9, 5e-10, 1.5e-9, 2.5e-9, 3600.1,
                                     86400 * 365.25, 1 / 1024, 3 / 1024, 9999999999.0,
                                     123456.789, 0.7, 2.675, 18446744073.709549])
def test_sec2nano_exact(seconds):
    assert macros.sec2nano(seconds) == round(Fraction(seconds) * 10**9)
    assert gimbalkit.sec2nano(seconds) == round(Fraction(seconds) * 10**9)


def test_sec2nano_random_against_fraction():
    rng = np.random.default_rng(5)
    for x in 10.0 ** rng.uniform(-9, 10, 2000):
        x = float(x)
        assert macros.sec2nano(x) == round(Fraction(x) * 10**9), x.hex()


def test_time_helpers_units_and_ints():
    assert macros.sec2nano(5) == 5 * 10**9
    assert macros.sec2nano(np.int64(3)) == 3 * 10**9
    assert macros.hour2nano(0.1) == round(Fraction(0.1) * 3600 * 10**9)
    assert macros.day2nano(365.25) == 31557600 * 10**9
    assert macros.min2nano(1.5) == 90 * 10**9
    assert macros.nano2sec(123456789012345678) == 123456789012345678 / 10**9
    assert macros.nano2sec(np.uint64(2**64 - 1)) == (2**64 - 1) / 10**9
    assert macros.nano2hour(3600 * 10**9) == 1.0
    assert macros.nano2day(86400 * 10**9 // 2) == 0.5
    assert macros.nano2min(90 * 10**9) == 1.5


@pytest.mark.parametrize("bad", [-1.0, -1, float("nan"), math.inf, -math.inf, 1.9e10, 2**64])
def test_sec2nano_rejects(bad):
    with pytest.raises(ValueError):
        macros.sec2nano(bad)


def test_nano2sec_rejects():
    with pytest.raises(ValueError):
        macros.nano2sec(-1)
    with pytest.raises(ValueError):
        macros.nano2sec(2**64)
    with pytest.raises(TypeError):
        macros.nano2sec(1.5)


# ---- payloads and messages ---------------------------------------------------------------------

def test_payload_fields_arrays_and_typos():
    p = gimbalkit.PrescribedRotationMsgPayload(sigma_PM=[0.1, 0.2, 0.3])
    assert isinstance(p.sigma_PM, np.ndarray) and p.sigma_PM.shape == (3,)
    np.testing.assert_array_equal(p.sigma_PM, [0.1, 0.2, 0.3])
    p.omega_PM_P[1] = 2.0  # a view into the payload
    assert p.omega_PM_P[1] == 2.0
    p.omega_PM_P = np.array([1.0, 2.0, 3.0])
    np.testing.assert_array_equal(p.omega_PM_P, [1, 2, 3])
    with pytest.raises(ValueError, match="omega_PM_P: 2 values given, expected 3"):
        p.omega_PM_P = [1.0, 2.0]
    with pytest.raises(AttributeError):
        p.sigma_pm = [0, 0, 0]  # typo: no new attribute
    with pytest.raises(TypeError, match="unexpected keyword 'sigma'"):
        gimbalkit.PrescribedRotationMsgPayload(sigma=[0, 0, 0])
    s = gimbalkit.StepperMotorMsgPayload(theta=1.0, stepCount=3)
    with pytest.raises(TypeError):
        s.stepCount = 1.5  # int field
    with pytest.raises(TypeError):
        gimbalkit.StepperMotorMsgPayload(stepCount=1.5)
    assert "stepCount=3" in repr(s)
    copy = gimbalkit.StepperMotorMsgPayload(s)
    copy.theta = 2.0
    assert s.theta == 1.0


def test_nested_segments_payload():
    p = gimbalkit.PrescribedRotationProfileMsgPayload()
    assert len(p.segments) == gimbalkit.kMaxProfileSegments
    p.segments[2].phiRef = 0.5  # element references write through
    assert p.segments[2].phiRef == 0.5
    seg = gimbalkit.PrescribedRotationSegmentPayload(t0=1, tf=5, axis_P=[0, 0, 1])
    p.segments = [seg]
    assert p.segments[0].tf == 5 and p.segments[2].phiRef == 0.0
    with pytest.raises(ValueError):
        p.segments = [seg] * (gimbalkit.kMaxProfileSegments + 1)
    p.segments[3].sigma_P0M = [0.0, math.nan, 0.0]
    with pytest.raises(ValueError, match=r"segments\[3\]\.sigma_P0M\[1\] is NaN"):
        gimbalkit.PrescribedRotationProfileMsg().write(p)


def test_message_write_from_python():
    payload = gimbalkit.MotorStepCommandMsgPayload(stepsCommanded=-4)
    msg = gimbalkit.MotorStepCommandMsg().write(payload)  # Basilisk's chained form
    assert isinstance(msg, gimbalkit.MotorStepCommandMsg)
    assert msg.isWritten() and msg.timeWritten() == 0 and msg.read().stepsCommanded == -4
    msg.write(gimbalkit.MotorStepCommandMsgPayload(stepsCommanded=2), 1500, 9)
    h = msg.header()
    assert (h.timeWritten, h.moduleID, h.isWritten, h.isLinked) == (1500, 9, True, False)
    out = msg.read()
    out.stepsCommanded = 100  # read() returns a copy
    assert msg.read().stepsCommanded == 2
    reader = msg.addSubscriber()
    assert msg.isLinked() and reader().stepsCommanded == 2 and reader.timeWritten() == 1500
    with pytest.raises(ValueError, match=r"StepperMotorMsg.write: payload.thetaDot is NaN"):
        gimbalkit.StepperMotorMsg().write(gimbalkit.StepperMotorMsgPayload(thetaDot=math.nan))
    with pytest.raises(TypeError):
        msg.write(gimbalkit.StepperMotorMsgPayload())  # wrong payload type


def test_unconnected_reader_errors_name_module_and_port():
    mod = _testing.StepperMotorPassThrough()
    mod.ModelTag = "pass"
    with pytest.raises(RuntimeError, match=r"pass\.stepperMotorInMsg is not connected"):
        mod.stepperMotorInMsg()
    with pytest.raises(RuntimeError, match=r"pass\.stepperMotorInMsg is not connected"):
        mod.stepperMotorInMsg.recorder()
    with pytest.raises(TypeError):
        mod.stepperMotorInMsg.subscribeTo(gimbalkit.MotorStepCommandMsg())
    sim = make_sim()
    sim.AddModelToTask("task", mod)
    with pytest.raises(RuntimeError, match=r"Reset of model 'pass'.*pass\.stepperMotorInMsg is"):
        sim.InitializeSimulation()
    with pytest.raises(AttributeError):
        mod.stepperMotorInmsg  # noqa: B018  (typo)


# ---- scheduler ---------------------------------------------------------------------------------

def test_basilisk_shaped_run_with_cpp_and_python_modules():
    sim = gimbalkit.SimBaseClass()
    proc = sim.CreateNewProcess("dynamicsProcess", 10)
    proc.addTask(sim.CreateNewTask("dynTask", macros.sec2nano(0.5)), 5)
    cmd = gimbalkit.StepperMotorMsg().write(gimbalkit.StepperMotorMsgPayload(theta=0.25))
    mod = _testing.StepperMotorPassThrough()
    mod.ModelTag = "pass"
    mod.stepperMotorInMsg.subscribeTo(cmd)
    rec = mod.stepperMotorOutMsg.recorder()
    sim.AddModelToTask("dynTask", mod, 2)
    sim.AddModelToTask("dynTask", rec, 1)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(2.0))
    sim.ExecuteSimulation()
    np.testing.assert_array_equal(rec.times(), macros.sec2nano(0.5) * np.arange(5))
    np.testing.assert_array_equal(rec.theta, np.full(5, 0.25))
    assert sim.CurrentNanos == macros.sec2nano(2.0) == sim.TotalSim.CurrentNanos
    order = sim.executionOrder()
    assert [e.modelName for e in order] == ["pass", "StepperMotorMsgRecorder"]


def test_order_across_processes_tasks_periods_offsets():
    log = []
    sim = gimbalkit.SimBaseClass()
    low = sim.CreateNewProcess("low", 1)
    high = sim.CreateNewProcess("high", 5)
    low.addTask(sim.CreateNewTask("fswTask", 20, FirstStart=5), 3)
    low.addTask(sim.CreateNewTask("slowTask", 25), 7)
    high.addTask(sim.CreateNewTask("sensTask", 10, 0, 5))
    high.addTask(sim.CreateNewTask("dynTask", 10), 2)
    for tag, task, prio in [("fsw", "fswTask", -1), ("slow", "slowTask", -1),
                            ("sensB", "sensTask", 0), ("sensA", "sensTask", 3),
                            ("dyn", "dynTask", -1)]:
        sim.AddModelToTask(task, Logger(tag, log), prio)
    sim.InitializeSimulation()
    assert log == [("reset:dyn", 0), ("reset:sensA", 0), ("reset:sensB", 0),
                   ("reset:slow", 0), ("reset:fsw", 0)]
    log.clear()
    run(sim, 25)
    assert log == [("dyn", 0), ("slow", 0), ("sensA", 5), ("sensB", 5), ("fsw", 5),
                   ("dyn", 10), ("sensA", 15), ("sensB", 15), ("dyn", 20), ("sensA", 25),
                   ("sensB", 25), ("slow", 25), ("fsw", 25)]


def test_stop_time_semantics_and_continuation():
    log = []
    sim = make_sim(period=10, offset=3)
    sim.AddModelToTask("task", Logger("m", log))
    sim.InitializeSimulation()
    log.clear()
    run(sim, 25)  # ticks <= 25
    assert [t for _, t in log] == [3, 13, 23] and sim.CurrentNanos == 25
    log.clear()
    run(sim, 33)  # (25, 33]
    assert [t for _, t in log] == [33]
    log.clear()
    run(sim, 33)
    assert log == []
    with pytest.raises(ValueError, match="before the current time 33 ns"):
        run(sim, 10)


def test_python_module_writes_and_reads_messages():
    class Ramp(gimbalkit.SysModel):
        def __init__(self):
            super().__init__()
            self.ModelTag = "ramp"
            self.rateInMsg = gimbalkit.HingedRigidBodyMsgReader(self, "rateInMsg")
            self.hingeOutMsg = gimbalkit.HingedRigidBodyMsg()

        def Reset(self, CurrentSimNanos):
            self.rateInMsg.requireLinked()

        def UpdateState(self, CurrentSimNanos):
            rate = self.rateInMsg().thetaDot
            out = gimbalkit.HingedRigidBodyMsgPayload(theta=rate * macros.nano2sec(CurrentSimNanos),
                                                      thetaDot=rate)
            self.hingeOutMsg.write(out, CurrentSimNanos, self.moduleID)

    sim = make_sim(period=macros.sec2nano(0.1))
    ramp = Ramp()
    with pytest.raises(RuntimeError, match=r"ramp\.rateInMsg is not connected"):
        sim.AddModelToTask("task", ramp)
        sim.InitializeSimulation()
    ramp.rateInMsg.subscribeTo(gimbalkit.HingedRigidBodyMsg().write(
        gimbalkit.HingedRigidBodyMsgPayload(thetaDot=2.0)))
    rec = ramp.hingeOutMsg.recorder(onChange=True)
    sim.AddModelToTask("task", rec, -5)
    sim.InitializeSimulation()
    run(sim, macros.sec2nano(1.0))
    assert len(rec) == 11
    np.testing.assert_allclose(rec.theta, 2.0 * np.arange(11) * 0.1, rtol=0, atol=1e-15)
    assert ramp.hingeOutMsg.header().moduleID == ramp.moduleID


def test_python_module_error_propagates_and_requires_reinit():
    class Bad(gimbalkit.SysModel):
        def UpdateState(self, CurrentSimNanos):
            if CurrentSimNanos == 20:
                raise KeyError("python failure")

    sim = make_sim()
    sim.AddModelToTask("task", Bad())
    sim.InitializeSimulation()
    with pytest.raises(KeyError, match="python failure"):
        run(sim, 50)
    with pytest.raises(RuntimeError, match="not initialized"):
        sim.ExecuteSimulation()


def test_scheduler_error_paths():
    sim = gimbalkit.SimBaseClass()
    proc = sim.CreateNewProcess("proc")
    with pytest.raises(ValueError, match="exists already"):
        sim.CreateNewProcess("proc")
    with pytest.raises(ValueError, match="period must be > 0"):
        sim.CreateNewTask("t0", 0)
    with pytest.raises(ValueError, match="TaskRate = -5 ns: must be >= 0"):
        sim.CreateNewTask("t1", -5)
    with pytest.raises(TypeError, match="integer nanoseconds"):
        sim.CreateNewTask("t2", 0.5)
    with pytest.raises(ValueError, match="InputDelay"):
        sim.CreateNewTask("t3", 10, 5)
    with pytest.raises(ValueError, match="must be <= 2\\^64 - 1"):
        sim.ConfigureStopTime(2**64)
    task = sim.CreateNewTask("task", 10)
    counter = _testing.Counter()
    with pytest.raises(ValueError, match="no task named 'nope'"):
        sim.AddModelToTask("nope", counter)
    sim.AddModelToTask("task", counter)
    with pytest.raises(ValueError, match="already in task 'task'"):
        sim.AddModelToTask("task", counter)
    with pytest.raises(ValueError, match="in no process"):
        sim.InitializeSimulation()
    with pytest.raises(RuntimeError, match="not initialized"):
        sim.ExecuteSimulation()
    proc.addTask(task)
    with pytest.raises(ValueError, match="already in a process"):
        proc.addTask(task)
    other = gimbalkit.SimBaseClass()
    with pytest.raises(ValueError, match="another simulation"):
        other.CreateNewProcess("p").addTask(task)
    with pytest.raises(AttributeError):
        sim.ConfigureStoptime(5)  # typo
    with pytest.raises(AttributeError):
        task.TaskPeriod = 5  # read-only
    sim.InitializeSimulation()
    run(sim, 100)
    assert counter.count == 11 and counter.lastTime == 100
    assert task.ticksRun == 11 and task.NextStartTime == 110


# ---- recorders ---------------------------------------------------------------------------------

def test_recorder_columns_shapes_and_dtypes():
    sim = make_sim(period=10)
    msg = gimbalkit.SCStatesMsg()

    class Writer(gimbalkit.SysModel):
        def UpdateState(self, t):
            p = gimbalkit.SCStatesMsgPayload(r_BN_N=[t, 2.0 * t, 3.0 * t], MRPSwitchCount=t // 10)
            msg.write(p, t)

    sim.AddModelToTask("task", Writer(), 5)
    rec = msg.recorder(20)
    sim.AddModelToTask("task", rec)
    sim.InitializeSimulation()
    run(sim, 95)
    assert "r_BN_N" in rec._fields and "MRPSwitchCount" in rec._fields
    times = rec.times()
    assert times.dtype == np.uint64
    np.testing.assert_array_equal(times, [0, 20, 40, 60, 80])
    np.testing.assert_array_equal(rec.timesWritten(), times)
    r = rec.r_BN_N
    assert r.shape == (5, 3) and r.dtype == np.float64
    np.testing.assert_array_equal(r, np.outer(times, [1.0, 2.0, 3.0]))
    assert rec.MRPSwitchCount.dtype == np.uint64
    np.testing.assert_array_equal(rec.MRPSwitchCount, times // 10)
    assert rec.sigma_BN.shape == (5, 3)
    np.testing.assert_array_equal(rec.sample(-1).r_BN_N, [80, 160, 240])
    with pytest.raises(IndexError):
        rec.sample(5)
    rec.clear()
    assert len(rec) == 0 and rec.r_BN_N.shape == (0, 3) and rec.times().shape == (0,)
    run(sim, 150)  # recording resumes on the grid
    np.testing.assert_array_equal(rec.times(), [100, 120, 140])
    with pytest.raises(AttributeError):
        rec.r_bn_n  # noqa: B018  (typo)


def test_recorder_modes_intervals_and_reader_recorder():
    sim = make_sim(period=3)
    msg = gimbalkit.StepperMotorMsg()

    class EveryFourth(gimbalkit.SysModel):
        def UpdateState(self, t):
            if t % 12 == 0:
                msg.write(gimbalkit.StepperMotorMsgPayload(theta=t * 1.0), t)

    sim.AddModelToTask("task", EveryFourth(), 5)
    interval = msg.recorder(timeDiff=5)
    every = msg.recorder()
    changed = msg.recorder(onChange=True)
    reader = msg.addSubscriber()
    via_reader = gimbalkit.StepperMotorMsgRecorder(msg, 0, True)
    for r in (interval, every, changed, via_reader):
        sim.AddModelToTask("task", r)
    sim.InitializeSimulation()
    run(sim, 31)
    np.testing.assert_array_equal(interval.times(), [0, 6, 12, 15, 21, 27, 30])
    np.testing.assert_array_equal(every.times(), np.arange(0, 31, 3))
    np.testing.assert_array_equal(changed.times(), [0, 12, 24])
    np.testing.assert_array_equal(changed.theta, [0.0, 12.0, 24.0])
    np.testing.assert_array_equal(via_reader.times(), changed.times())
    assert changed.onChange and not interval.onChange and interval.timeInterval == 5
    rr = reader.recorder()
    assert isinstance(rr, gimbalkit.StepperMotorMsgRecorder)
    with pytest.raises(ValueError):
        msg.recorder(timeDiff=5, onChange=True)
    with pytest.raises(ValueError):
        changed.updateTimeInterval(3)
    profile = gimbalkit.PrescribedRotationProfileMsg().recorder()
    assert not hasattr(profile, "segments") and hasattr(profile, "numSegments")


# ---- lifetimes ---------------------------------------------------------------------------------

def test_subscribed_and_recorded_messages_stay_alive():
    sim = make_sim()
    mod = _testing.StepperMotorPassThrough()
    msg = gimbalkit.StepperMotorMsg().write(gimbalkit.StepperMotorMsgPayload(theta=3.0))
    alive_msg = weakref.ref(msg)
    mod.stepperMotorInMsg.subscribeTo(msg)  # the port object is a temporary view
    del msg
    gc.collect()
    assert alive_msg() is not None
    rec = mod.stepperMotorOutMsg.recorder()
    sim.AddModelToTask("task", mod)
    sim.AddModelToTask("task", rec)
    alive_mod = weakref.ref(mod)
    del mod
    gc.collect()
    assert alive_mod() is not None  # kept by the simulation
    sim.InitializeSimulation()
    run(sim, 20)
    np.testing.assert_array_equal(rec.theta, [3.0, 3.0, 3.0])
    del sim
    gc.collect()
    assert alive_mod() is not None  # the recorder keeps its message's module
    del rec
    gc.collect()
    assert alive_mod() is None and alive_msg() is None  # and nothing leaks


def test_python_module_kept_alive_by_simulation():
    log = []
    sim = make_sim()
    sim.AddModelToTask("task", Logger("temp", log))  # no other reference
    gc.collect()
    sim.InitializeSimulation()
    run(sim, 10)
    assert log[-2:] == [("temp", 0), ("temp", 10)]


def test_process_and_task_keep_simulation_alive():
    sim = gimbalkit.SimBaseClass()
    proc = sim.CreateNewProcess("p")
    task = sim.CreateNewTask("t", 5)
    alive = weakref.ref(sim)
    del sim
    gc.collect()
    assert alive() is not None
    proc.addTask(task)
    assert task.TaskName == "t" and proc.processName == "p"


# ---- every payload of messages.h is bound -----------------------------------------------------

def _payload_structs():
    """{struct name: [field names]} parsed from src/framework/messages.h."""
    import re
    from pathlib import Path

    header = Path(__file__).resolve().parents[2] / "src" / "framework" / "messages.h"
    if not header.is_file():
        pytest.skip("source tree not available")
    structs = {}
    for name, body in re.findall(r"struct\s+(\w+Payload)\s*\{(.*?)\n\};", header.read_text(), re.S):
        fields = re.findall(r"^\s*[\w:]+\s+(\w+)\s*(?:\[[^\]]*\])?\s*\{", body, re.M)
        structs[name] = fields
    return structs


def test_every_payload_and_field_is_bound():
    structs = _payload_structs()
    assert "StepperMotorMsgPayload" in structs and structs["StepperMotorMsgPayload"][0] == "theta"
    for name, fields in structs.items():
        cls = getattr(gimbalkit, name, None)
        assert cls is not None, f"{name} is not bound"
        text = repr(cls())
        for f in fields:
            assert f"{f}=" in text, f"{name}.{f} is not bound"
        if name.endswith("MsgPayload"):
            base = name[: -len("Payload")]
            for suffix in ("", "Reader", "Recorder"):
                assert hasattr(gimbalkit, base + suffix), f"{base + suffix} is not bound"
