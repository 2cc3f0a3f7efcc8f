"""Scheduler and recorder costs (not a test).

Reports, as the best of several repeats of one ExecuteSimulation call:
  * scheduler overhead per module update [ns], with trivial C++ modules (Counter: one
    virtual UpdateState call that increments a counter), for 1, 10 and 100 modules in a task,
    and per tick of an empty task;
  * a C++ pass-through module (read one StepperMotorMsg, write one) per update;
  * recording cost per sample (the time added by a recorder in the same task) for a small
    (StepperMotorMsg, 40 B) and a large (SCStatesMsg, 272 B) payload, and the cost per sample of
    extracting one numpy column and the times;
  * for comparison, a module written in Python, per update.

Usage: GIMBALKIT_BUILD_DIR=build/<dir> PYTHONPATH=python python benchmarks/bench_framework.py
       [--quick]
"""
import argparse
import platform
import time

import gimbalkit
from gimbalkit._core import _testing


def best_of(repeats, setup_and_run):
    """Minimum over `repeats` of the seconds returned by setup_and_run()."""
    return min(setup_and_run() for _ in range(repeats))


def timed_run(sim, stop):
    sim.InitializeSimulation()
    sim.ConfigureStopTime(stop)
    start = time.perf_counter()
    sim.ExecuteSimulation()
    return time.perf_counter() - start


def one_task_sim(models, recorders=()):
    sim = gimbalkit.SimBaseClass()
    sim.CreateNewProcess("proc").addTask(sim.CreateNewTask("task", 1))
    for i, m in enumerate(models):
        sim.AddModelToTask("task", m, len(models) - i)
    for r in recorders:
        sim.AddModelToTask("task", r, -10)
    return sim


def bench_counters(n_models, ticks, repeats):
    def once():
        models = [_testing.Counter() for _ in range(n_models)]
        sim = one_task_sim(models)
        seconds = timed_run(sim, ticks - 1)
        assert all(m.count == ticks for m in models)
        return seconds
    return best_of(repeats, once)


def bench_pass_through(n_models, ticks, repeats):
    def once():
        src = gimbalkit.StepperMotorMsg().write(gimbalkit.StepperMotorMsgPayload(theta=1.0))
        models = []
        for _ in range(n_models):
            m = _testing.StepperMotorPassThrough()
            m.stepperMotorInMsg.subscribeTo(src if not models else models[-1].stepperMotorOutMsg)
            models.append(m)
        sim = one_task_sim(models)
        seconds = timed_run(sim, ticks - 1)
        assert models[-1].stepperMotorOutMsg.read().theta == 1.0
        return seconds
    return best_of(repeats, once)


def bench_recorder(msg_factory, payload, ticks, repeats):
    """(ns/sample recording, ns/sample column extraction, ns/sample times())."""
    def run(with_recorder):
        msg = msg_factory().write(payload)
        counter = _testing.Counter()
        rec = msg.recorder() if with_recorder else None
        sim = one_task_sim([counter], [rec] if rec is not None else [])
        seconds = timed_run(sim, ticks - 1)
        return seconds, rec

    base = best_of(repeats, lambda: run(False)[0])
    best = None
    rec = None
    for _ in range(repeats):
        seconds, r = run(True)
        if best is None or seconds < best:
            best, rec = seconds, r
    assert len(rec) == ticks
    field = rec._fields[0]

    def clock(fn):
        start = time.perf_counter()
        out = fn()
        assert out.shape[0] == ticks
        return time.perf_counter() - start

    extract = best_of(repeats, lambda: clock(lambda: getattr(rec, field)))
    times = best_of(repeats, lambda: clock(rec.times))
    return (best - base) / ticks * 1e9, extract / ticks * 1e9, times / ticks * 1e9, field


def bench_python_module(ticks, repeats):
    class PyCounter(gimbalkit.SysModel):
        def __init__(self):
            super().__init__()
            self.count = 0

        def UpdateState(self, CurrentSimNanos):
            self.count += 1

    def once():
        m = PyCounter()
        sim = one_task_sim([m])
        seconds = timed_run(sim, ticks - 1)
        assert m.count == ticks
        return seconds
    return best_of(repeats, once)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="10x fewer ticks")
    args = parser.parse_args()
    scale = 10 if args.quick else 1
    repeats = 5

    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}")
    print("| measurement | ticks | result |")
    print("|---|---|---|")
    ticks = 10_000_000 // scale
    empty_ns = bench_counters(0, ticks, repeats) / ticks * 1e9
    print(f"| empty task, per tick | {ticks:.0e} | {empty_ns:.2f} ns |")
    for n, t in [(1, 10_000_000), (10, 2_000_000), (100, 200_000)]:
        t //= scale
        tick_ns = bench_counters(n, t, repeats) / t * 1e9
        print(f"| {n} Counter module(s): per tick / per module update beyond the tick | "
              f"{t:.0e} | {tick_ns:.2f} ns / {(tick_ns - empty_ns) / n:.2f} ns |")
    for n, t in [(1, 5_000_000), (10, 1_000_000)]:
        t //= scale
        seconds = bench_pass_through(n, t, repeats)
        print(f"| {n} pass-through module(s) (read + write StepperMotorMsg), per update | "
              f"{t:.0e} | {seconds / (t * n) * 1e9:.2f} ns |")
    t = 2_000_000 // scale
    for name, factory, payload in [
            ("StepperMotorMsg (40 B)", gimbalkit.StepperMotorMsg,
             gimbalkit.StepperMotorMsgPayload(theta=1.0)),
            ("SCStatesMsg (272 B)", gimbalkit.SCStatesMsg,
             gimbalkit.SCStatesMsgPayload(r_BN_N=[1.0, 2.0, 3.0]))]:
        rec_ns, col_ns, times_ns, field = bench_recorder(factory, payload, t, repeats)
        print(f"| recorder of {name}, per sample | {t:.0e} | {rec_ns:.2f} ns |")
        print(f"| rec.{field} column extraction ({name}), per sample | {t:.0e} | "
              f"{col_ns:.2f} ns |")
        print(f"| rec.times() ({name}), per sample | {t:.0e} | {times_ns:.2f} ns |")
    t = 200_000 // scale
    seconds = bench_python_module(t, 3)
    print(f"| Python module (SysModel subclass), per update | {t:.0e} | "
          f"{seconds / t * 1e9:.0f} ns |")


if __name__ == "__main__":
    main()
