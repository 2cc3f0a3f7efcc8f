"""Runs from the Python API are bounded (issue 27): a stop time above the CLI's limits is refused
unless forced, recorder memory is refused up front, and a long ExecuteSimulation stops on SIGINT
with a state that says so."""
import signal
import threading
import time

import pytest

import gimbalkit as gk
from gimbalkit import checks
from gimbalkit._core import _testing

U64_MAX = 2**64 - 1


def counter_sim(period_ns=1000):
    sim = gk.SimBaseClass()
    proc = sim.CreateNewProcess("proc")
    proc.addTask(sim.CreateNewTask("task", period_ns))
    counter = _testing.Counter()
    counter.ModelTag = "counter"
    sim.AddModelToTask("task", counter)
    return sim, counter


def test_a_huge_stop_time_is_refused_naming_the_task_and_the_limit():
    sim, counter = counter_sim()
    sim.InitializeSimulation()
    sim.ConfigureStopTime(U64_MAX)
    with pytest.raises(ValueError) as err:
        sim.ExecuteSimulation()
    msg = str(err.value)
    assert f"stop time {U64_MAX} ns" in msg
    assert "1.84e+16 ticks of task 'task' (the limit is 1e+09)" in msg
    assert "force=True" in msg
    assert counter.count == 0 and sim.CurrentNanos == 0 and not sim.interrupted
    # The limit is the CLI's, read when the run starts.
    sim.ConfigureStopTime(10**6)  # 1001 ticks
    sim.ExecuteSimulation()
    assert counter.count == 1001


def test_the_limit_is_the_clis(monkeypatch):
    sim, counter = counter_sim()
    sim.InitializeSimulation()
    monkeypatch.setattr(checks, "MAX_DYNAMICS_STEPS", 100)
    sim.ConfigureStopTime(100_000)  # 101 ticks
    with pytest.raises(ValueError, match=r"101 ticks of task 'task' \(the limit is 1e\+02\)"):
        sim.ExecuteSimulation()
    sim.ConfigureStopTime(99_000)  # 100 ticks
    sim.ExecuteSimulation()
    assert counter.count == 100
    sim.ConfigureStopTime(300_000)
    sim.ExecuteSimulation(force=True)  # the ticks left count, not those run already
    assert counter.count == 301


def test_recorder_memory_is_refused_up_front(monkeypatch):
    sim, _ = counter_sim()
    msg = gk.StepperMotorMsg().write(gk.StepperMotorMsgPayload(theta=1.0))
    rec = msg.recorder()
    rec.ModelTag = "thetaLog"
    sparse = msg.recorder(timeDiff=10**6)  # one sample a ms: 1/1000 of the ticks
    sparse.ModelTag = "sparseLog"
    sim.AddModelToTask("task", rec)
    sim.AddModelToTask("task", sparse)
    sim.InitializeSimulation()
    sample = rec.sampleBytes  # [bytes] one sample: the payload, its tick time and timeWritten
    assert sample >= 2 * 8 + 3 * 8 and sparse.sampleBytes == sample
    monkeypatch.setattr(checks, "MAX_OUTPUT_BYTES", 10_000 * sample)
    sim.ConfigureStopTime(20_000_000)  # 20 001 ticks, 21 samples for the sparse one
    with pytest.raises(ValueError) as err:
        sim.ExecuteSimulation()
    text = str(err.value)
    assert "stop time 20000000 ns" in text and "recorder 'thetaLog'" in text
    assert "2e+04 samples" in text and "the limit is" in text
    assert "sparseLog" not in text and "ticks of task" not in text
    assert rec.size() == 0
    sim.ConfigureStopTime(5_000_000)
    sim.ExecuteSimulation()
    assert (rec.size(), sparse.size()) == (5001, 6)
    # Samples already held count: what is stored plus what the run adds.
    monkeypatch.setattr(checks, "MAX_OUTPUT_BYTES", 12_000 * sample)
    sim.ConfigureStopTime(12_000_000)
    with pytest.raises(ValueError, match="recorder 'thetaLog'"):
        sim.ExecuteSimulation()
    rec.clear()
    sim.ExecuteSimulation()
    assert rec.size() == 7000


def test_sigint_stops_a_long_run_with_a_state_that_says_so():
    sim, counter = counter_sim()
    sim.InitializeSimulation()
    stop = 10**13  # 1e10 ticks: minutes without the interrupt (a failure, not a hang)
    sim.ConfigureStopTime(stop)
    main = threading.main_thread().ident
    done = threading.Event()

    def interrupt():  # SIGINT at 0.3 s, again every second while the run goes on
        if not done.wait(0.3):
            signal.pthread_kill(main, signal.SIGINT)
        while not done.wait(1.0):
            signal.pthread_kill(main, signal.SIGINT)

    # Python's own handler, whatever the suite inherited (an ignored SIGINT in a background job).
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    sender = threading.Thread(target=interrupt, daemon=True)
    t0 = time.monotonic()
    sender.start()
    try:
        with pytest.raises(KeyboardInterrupt) as err:
            sim.ExecuteSimulation(force=True)
    finally:
        done.set()
        sender.join()
        signal.signal(signal.SIGINT, previous)
    elapsed = time.monotonic() - t0
    # Within about 50 ms of a signal. A CI run once hung here with a single signal (not
    # reproduced since): the sender repeats it, so such a loss shows as a late stop, not a hang.
    assert 0.25 < elapsed < 5.0, elapsed
    assert sim.interrupted
    stopped = sim.CurrentNanos
    assert 0 < stopped < stop and stopped == counter.lastTime  # every tick up to it ran
    assert counter.count == stopped // 1000 + 1
    assert any(f"stopped at t = {stopped} ns" in note for note in err.value.__notes__)
    # The run goes on from there.
    sim.ConfigureStopTime(stopped + 10_000)
    sim.ExecuteSimulation()
    assert not sim.interrupted and sim.CurrentNanos == stopped + 10_000
    assert counter.count == stopped // 1000 + 11
    sim.InitializeSimulation()
    assert sim.CurrentNanos == 0 and not sim.interrupted
