"""Any gimbalkit scenario inside Basilisk: Basilisk's spacecraft and prescribed-body effectors driven
by gimbalkit's modules (the gimbalkit_bsk extension, docs/basilisk.md).

The chain is the one ``gimbalkit run`` builds for the same TOML (``gimbalkit.chain.build_chain``,
on the Basilisk host ``gimbalkit_bsk.host.BasiliskHost``): every body of the config gets the same
drive modules, as gimbalkit_bsk's Basilisk modules, with Basilisk's ``Spacecraft`` as the hub:

    gimbal body:       StepController -> StepperMotor 1, 2 -> GimbalProfiler   (profiler task)
    single-axis body:  StepperMotor -> SingleAxisProfiler                      (profiler task)
    Basilisk Spacecraft (RK4) + the bodies' effectors                           (dynamics task)
    recorders and a momentum logger                                             (output task)

Default config: the paper's maneuver (``scenarios/gimbalThrusterPointing.toml``: each motor takes
256 steps of 0.5 deg at 2 deg/s^2, motor 1 then motor 2, through the shipped default table).

The bodies are Basilisk's own ``prescribedMotionStateEffector`` (one per body, fed the drive's
sampled ``prescribedRotationOutMsg``; bodies on the hub only), or with ``--exact-effector``
(``exact_effector=True``) one gimbalkit_bsk ``ExactPrescribedMotionStateEffector`` carrying the
whole tree (bodies on bodies too), which evaluates every body's analytic profile at every RK4
stage: the bodies are exact whatever the profiler's period, and the momenta are conserved to
round-off. Basilisk's effector holds each sample over its dynamics step, so the default profiler
period of 0.1 s leaves the bodies stale between samples; ``profiler_step_s=0.01`` (the dynamics
step) gives the sample-aligned coupling. ``--split-integrator`` (``split_integrator=True``) sets
``svIntegratorSplitRK4``, which splits each step at the profiles' acceleration jumps and applies
the hub's velocity jumps (table kinematics). Both motors at once:
``--config scenarios/gimbalThrusterPointingSimultaneous.toml --exact-effector --split-integrator``.

``--basilisk-motors`` (``basilisk_motors=True``) drives each gimbal with Basilisk's own
``stepperMotor`` modules instead, through the profiler's motor-state input
(``setMotorInput("state")``): no step controller; the first motor's command is written before the
start and the second motor's from Python at the end of the first motor's motion. Basilisk's
stepper needs a step time that is a multiple of the profiler period (docs/basilisk.md,
difference 4), and at the samples completing a step the platform inherits its stale thetaDDot
(difference 1).

``--out DIR`` writes states.csv (gimbalkit's column names for what the run has: no work or
energy-balance columns, and the joint loads and motor torques only with the exact effector),
events.csv (empty: Basilisk's integrator logs no velocity jumps), config.resolved.toml,
manifest.json and the figures, all or nothing as ``gimbalkit run`` does. Run
``python scenarios/scenarioBasiliskGimbal.py`` to show the figures, or call
``run(show_plots=False)``.
"""
from __future__ import annotations

import dataclasses
import os
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from gimbalkit import _core as gk
from gimbalkit.chain import build_chain
from gimbalkit.cli import momentum_line
from gimbalkit.columns import chain_columns, check_unique
from gimbalkit.config import ScenarioConfig, load_config
from gimbalkit.scenario import ScenarioResult, run_scenario

from gimbalkit_bsk.host import PARTS, BasiliskHost

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gimbalThrusterPointing.toml")


@dataclass
class BasiliskGimbalSim:
    """A built, initialised Basilisk simulation of a config's chain."""

    sim: Any
    modules: dict[str, Any]  #: the first gimbal's modules, the spacecraft and the effector(s)
    recorders: dict[str, Any]  #: the chain's recorders (and the first gimbal's by short names)
    stop_ns: int  #: end of the run [ns]
    motion_end_s: float  #: end of the commanded motion [s]
    steps: tuple[int, int]  #: step counts of the first gimbal's motors 1 and 2
    config: ScenarioConfig
    chain: Any = None  #: the gimbalkit.chain.Chain
    #: (ns, write) commands written from Python just before the tick at ns
    commands: list = field(default_factory=list)

    def execute(self) -> float:
        """Run to stop_ns, writing each command just before its tick (as gimbalkit.scenario
        does); returns the wall time [s]."""
        start = time.perf_counter()
        t_ns = self.sim.TotalSim.CurrentNanos
        for at_ns, write in self.commands:
            if at_ns - 1 > t_ns:
                self.sim.ConfigureStopTime(at_ns - 1)
                self.sim.ExecuteSimulation()
                t_ns = at_ns - 1
            write()
        self.sim.ConfigureStopTime(self.stop_ns)
        self.sim.ExecuteSimulation()
        return time.perf_counter() - start


def _config(config: ScenarioConfig | str | None, profiler_step_s: Optional[float]):
    cfg = config if isinstance(config, ScenarioConfig) else load_config(config)
    if profiler_step_s is None:
        return cfg
    sim = dataclasses.replace(cfg.simulation, profiler_step_s=profiler_step_s,
                              profiler_step_ns=gk.sec2nano(profiler_step_s))
    return dataclasses.replace(cfg, simulation=sim)


def _modules(chain: Any) -> dict[str, Any]:
    """The first gimbal's modules by the names of the one-body scenario, the spacecraft, the
    effector (the tree effector, or the first gimbal's Basilisk effector) and all effectors."""
    dyn = chain.dyn
    out: dict[str, Any] = {"spacecraft": dyn.spacecraft, "effectors": dyn.effectors}
    g = chain.gimbals[0] if chain.gimbals else None
    out["effector"] = dyn.body_effector[g.index][0] if g else dyn.effectors[0]
    if g is not None:
        out.update(motor1=g.motors[0], motor2=g.motors[1], gimbal=g.profiler)
        if g.controller is not None:
            out["controller"] = g.controller
    return out


def _recorders(chain: Any) -> dict[str, Any]:
    recs = dict(chain.recorders)
    if chain.gimbals:
        i = chain.gimbals[0].index
        recs.update(m1=recs[f"m1_{i}"], m2=recs[f"m2_{i}"], rot=recs[f"rot{i}"],
                    ang=recs[f"ang{i}"])
        if f"mount{i}" in recs:
            recs["mount"] = recs[f"mount{i}"]
    return recs


def build(config: ScenarioConfig | str | None = None, *,
          profiler_step_s: Optional[float] = None, parts: tuple = PARTS,
          basilisk_motors: bool = False, exact_effector: bool = False,
          split_integrator: bool = False) -> BasiliskGimbalSim:
    """Build and initialise the simulation of ``config`` (a ScenarioConfig, a TOML path or None
    for the defaults). ``profiler_step_s`` overrides the config's profiler period. ``parts``
    leaves out the later stages of the chain (for benchmarks): "motors" (controllers and
    motors), "gimbal" (profilers and drives), "dynamics", "output"; the tasks are created either
    way. ``basilisk_motors``, ``exact_effector``, ``split_integrator``: module docstring."""
    cfg = _config(config, profiler_step_s)
    check_unique(cfg)
    host = BasiliskHost(exact_effector=exact_effector, split_integrator=split_integrator,
                        basilisk_motors=basilisk_motors, parts=parts)
    chain = build_chain(cfg, host=host)
    chain.sim.InitializeSimulation()
    commands = list(chain.commands)
    while commands and commands[0][0] == 0:  # as gimbalkit.scenario: at t = 0 after Reset
        commands.pop(0)[1]()
    g = chain.gimbals[0] if chain.gimbals else None
    return BasiliskGimbalSim(sim=chain.sim, modules=_modules(chain), recorders=_recorders(chain),
                             stop_ns=chain.stop_ns, motion_end_s=gk.nano2sec(chain.motion_end_ns),
                             steps=tuple(g.steps) if g else (0, 0), config=cfg, chain=chain,
                             commands=commands)


def columns(run_: BasiliskGimbalSim) -> dict[str, np.ndarray]:
    """The states.csv columns of the run (gimbalkit.columns' names, those the host fills)."""
    chain = run_.chain
    return chain_columns(chain, chain.host.column_names(run_.config))


def run_result(config: Optional[str] = CONFIG, *, profiler_step_s: Optional[float] = None,
               basilisk_motors: bool = False, exact_effector: bool = False,
               split_integrator: bool = False, out_dir: Optional[str] = None,
               plots: bool = True) -> ScenarioResult:
    """The run as ``gimbalkit run`` makes it (gimbalkit.scenario.run_scenario on the Basilisk
    host): states.csv, figures and, with ``out_dir``, the output folder."""
    cfg = _config(config, profiler_step_s)
    host = BasiliskHost(exact_effector=exact_effector, split_integrator=split_integrator,
                        basilisk_motors=basilisk_motors)
    return run_scenario(cfg, out_dir, plots=plots, host=host)


def run(show_plots: bool = False, config: Optional[str] = CONFIG,
        profiler_step_s: Optional[float] = None, basilisk_motors: bool = False,
        exact_effector: bool = False, split_integrator: bool = False,
        out_dir: Optional[str] = None):
    """Run the scenario; returns ``(data, figures)``: the states.csv columns as numpy arrays and
    the matplotlib figures by name (module docstring for the options)."""
    if not show_plots:
        import matplotlib

        matplotlib.use("Agg")
    res = run_result(config, profiler_step_s=profiler_step_s, basilisk_motors=basilisk_motors,
                     exact_effector=exact_effector, split_integrator=split_integrator,
                     out_dir=out_dir)
    if show_plots:
        import matplotlib.pyplot as plt

        plt.show()
    return res.data, res.figures


def drift_lines(res: ScenarioResult) -> list[str]:
    """Each gimbal's final motor and gimbal angles, then the momentum line of ``gimbalkit run``
    (the drift of the whole run)."""
    d = res.data
    lines = []
    for g in res.gimbals:
        p = g.prefix
        who = f"{g.name}: " if p else ""
        lines.append(f"t = {d['time_s'][-1]:.1f} s: {who}motors at "
                     f"({d[p + 'motor1_theta_deg'][-1]:.4f}, {d[p + 'motor2_theta_deg'][-1]:.4f}) "
                     f"deg, gimbal (tip, tilt) = ({d[p + 'tip_deg'][-1]:.4f}, "
                     f"{d[p + 'tilt_deg'][-1]:.4f}) deg")
    return lines + [momentum_line(res, res.config, balances=False)]


def summary_lines(res: ScenarioResult, host: str, out_dir: Optional[str]) -> list[str]:
    """What ran, how long and where the output went."""
    cfg = res.config
    bodies = ", ".join(f"{b.name} ({b.drive}, on {b.parent})" for b in cfg.bodies)
    lines = [f"  {host}",
             f"  bodies: {bodies}",
             f"  motion ends at {res.motion_end_s:.15g} s; {res.rows} rows of states.csv "
             f"({len(res.data)} columns); simulation loop {res.wall_time_s:.2f} s"]
    if out_dir is not None:
        lines.append(f"  output written to {out_dir}/: " + ", ".join(p.name for p in res.files))
    return lines


def main(argv: Optional[list] = None) -> int:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default=CONFIG, help="TOML configuration (default: %(default)s)")
    parser.add_argument("--profiler-step", type=float, default=None, metavar="S",
                        help="profiler period [s] (default: the configuration's)")
    parser.add_argument("--basilisk-motors", action="store_true",
                        help="drive each gimbal with Basilisk's stepperMotor modules")
    parser.add_argument("--exact-effector", action="store_true",
                        help="gimbalkit_bsk's ExactPrescribedMotionStateEffector (the whole tree, "
                             "analytic profiles) instead of Basilisk's prescribedMotionStateEffector")
    parser.add_argument("--split-integrator", action="store_true",
                        help="svIntegratorSplitRK4: RK4 split at the profiles' acceleration jumps")
    parser.add_argument("--out", default=None, metavar="DIR",
                        help="write states.csv, the figures and the manifest to DIR")
    parser.add_argument("--no-plots", action="store_true",
                        help="do not show the figures (with --out: nor write them)")
    args = parser.parse_args(argv)
    show = not args.no_plots and args.out is None
    import matplotlib

    if not show:
        matplotlib.use("Agg")
    try:
        res = run_result(args.config, profiler_step_s=args.profiler_step,
                         basilisk_motors=args.basilisk_motors, exact_effector=args.exact_effector,
                         split_integrator=args.split_integrator, out_dir=args.out,
                         plots=not args.no_plots)
    except (ValueError, RuntimeError, OSError) as exc:  # ConfigError is a ValueError
        unchanged = f"; {args.out} is unchanged" if args.out is not None else ""
        print(f"scenarioBasiliskGimbal: error: {exc}{unchanged}", file=sys.stderr)
        return 2
    for line in drift_lines(res):
        print(line)
    host = BasiliskHost(exact_effector=args.exact_effector,
                        split_integrator=args.split_integrator,
                        basilisk_motors=args.basilisk_motors).description
    print("\n".join(summary_lines(res, host, args.out)))
    if show:
        import matplotlib.pyplot as plt

        plt.show()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
