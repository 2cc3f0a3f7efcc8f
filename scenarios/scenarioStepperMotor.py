"""Two stepper motors actuated one after the other (the paper's Fig. 6).

A StepController commands motor 1 to take ten steps and, once motor 1's last step has ended,
motor 2 to take ten steps. Each step is a bang-bang of the maximum acceleration: with
``dtheta = 0.5 deg`` and ``thetaDDotMax = 2 deg/s^2`` (Table 4) Eq. 2 gives a 1 s step, so motor 1
moves over [0, 10] s and motor 2 over [10, 20] s, both ending at 5 deg. The modules run on a
0.01 s task (controller first, then the motors, then the recorders) so that the recorded angle,
rate and acceleration show the bang-bang profile; the values at each sample are exact, and at an
acceleration jump the right-hand limit is recorded (see docs/stepper.md).

Run it as ``python scenarios/scenarioStepperMotor.py [--out DIR] [--no-plots]``: it prints each
motor's steps and where it ends, writes the samples (states.csv) and the figure to DIR with
``--out`` and otherwise shows the figure (when there is a display); or call
``run(show_plots=False, out_dir=...)`` to get the data and figure.
"""
from __future__ import annotations

import os
from typing import Optional

import gimbalkit as gk
from gimbalkit import macros

FIGURE_NAME = "scenarioStepperMotor"


def _pyplot(show_plots: bool):
    import matplotlib

    if not show_plots:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def run(show_plots: bool = False, out_dir: Optional[str] = None, step_angle_deg: float = 0.5,
        max_accel_deg_s2: float = 2.0, motor1_steps: int = 10, motor2_steps: int = 10,
        first_motor: int = 1, task_step_s: float = 0.01, rest_after_s: float = 2.0,
        plots: bool = True):
    """Simulate the two motors and plot angle, rate and acceleration against time.

    Returns ``(data, figures)``: ``data`` maps ``time_s`` and ``theta{1,2}_deg``,
    ``thetaDot{1,2}_deg_s``, ``thetaDDot{1,2}_deg_s2`` to numpy arrays (one value per task
    tick), plus ``stepTime_s``; ``figures`` maps the figure name to the matplotlib Figure (also
    saved as ``<out_dir>/<name>.png`` when ``out_dir`` is given; none without ``plots``). With
    ``out_dir`` the samples are also written to ``<out_dir>/states.csv``.
    """
    sim = gk.SimBaseClass()
    proc = sim.CreateNewProcess("stepperProcess", 10)
    task_name = "stepperTask"
    proc.addTask(sim.CreateNewTask(task_name, macros.sec2nano(task_step_s)), 10)

    controller = gk.StepController()
    controller.ModelTag = "stepController"
    controller.config.motor1Steps = motor1_steps
    controller.config.motor2Steps = motor2_steps
    controller.config.firstMotor = first_motor

    motors = []
    for k in (1, 2):
        motor = gk.StepperMotor()
        motor.ModelTag = f"stepperMotor{k}"
        motor.config.thetaInit = 0.0
        motor.config.stepAngle = step_angle_deg * macros.D2R
        motor.config.thetaDDotMax = max_accel_deg_s2 * macros.D2R
        motors.append(motor)
    motors[0].motorStepCommandInMsg.subscribeTo(controller.motor1StepCommandOutMsg)
    motors[1].motorStepCommandInMsg.subscribeTo(controller.motor2StepCommandOutMsg)
    controller.motor1ProfileInMsg.subscribeTo(motors[0].stepperMotorProfileOutMsg)
    controller.motor2ProfileInMsg.subscribeTo(motors[1].stepperMotorProfileOutMsg)

    # Controller before the motors (commands written at t start at t), recorders last.
    sim.AddModelToTask(task_name, controller, 30)
    sim.AddModelToTask(task_name, motors[0], 20)
    sim.AddModelToTask(task_name, motors[1], 19)
    recorders = [m.stepperMotorOutMsg.recorder() for m in motors]
    for rec in recorders:
        sim.AddModelToTask(task_name, rec, 10)

    sim.InitializeSimulation()
    step_time_s = motors[0].params.stepTime
    motion_s = (abs(motor1_steps) + abs(motor2_steps)) * step_time_s
    sim.ConfigureStopTime(macros.sec2nano(motion_s + task_step_s + rest_after_s))
    sim.ExecuteSimulation()

    data = {"time_s": recorders[0].times() * macros.NANO2SEC, "stepTime_s": step_time_s}
    for k, rec in zip((1, 2), recorders):
        data[f"theta{k}_deg"] = rec.theta * macros.R2D
        data[f"thetaDot{k}_deg_s"] = rec.thetaDot * macros.R2D
        data[f"thetaDDot{k}_deg_s2"] = rec.thetaDDot * macros.R2D
        data[f"stepCount{k}"] = rec.stepCount

    if out_dir is not None:
        _write_states(data, out_dir)
    if not plots:
        return data, {}
    plt = _pyplot(show_plots)
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7.5, 7.0))
    rows = [("theta", r"$\theta$ [deg]"), ("thetaDot", r"$\dot\theta$ [deg/s]"),
            ("thetaDDot", r"$\ddot\theta$ [deg/s$^2$]")]
    units = {"theta": "deg", "thetaDot": "deg_s", "thetaDDot": "deg_s2"}
    for ax, (name, label) in zip(axes, rows):
        for k, color in ((1, "tab:blue"), (2, "tab:orange")):
            # Samples are right-hand limits: the piecewise-constant acceleration as steps-post.
            style = "steps-post" if name == "thetaDDot" else "default"
            ax.plot(data["time_s"], data[f"{name}{k}_{units[name]}"], color=color,
                    label=f"motor {k}", drawstyle=style)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper left")
    axes[0].set_title(f"Stepper motors: {motor1_steps} + {motor2_steps} steps of "
                      f"{step_angle_deg:.15g} deg, step time {step_time_s:.15g} s")
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    figures = {FIGURE_NAME: fig}

    if out_dir is not None:
        fig.savefig(os.path.join(out_dir, FIGURE_NAME + ".png"), dpi=120)
    if show_plots:
        plt.show()
    return data, figures


def _write_states(data: dict, out_dir: str) -> None:
    """The samples as states.csv (one row a task tick)."""
    import numpy as np

    os.makedirs(out_dir, exist_ok=True)
    names = [k for k, v in data.items() if np.ndim(v) == 1]
    np.savetxt(os.path.join(out_dir, "states.csv"), np.column_stack([data[k] for k in names]),
               delimiter=",", header=",".join(names), comments="", fmt="%.17g")


def summary(data: dict) -> list:
    """What the script prints: the step time and where each motor ends."""
    import numpy as np

    lines = [f"scenarioStepperMotor: {len(data['time_s'])} samples, t = 0 .. "
             f"{data['time_s'][-1]:.15g} s, step time {data['stepTime_s']:.15g} s"]
    for k in (1, 2):
        moving = np.flatnonzero(data[f"thetaDot{k}_deg_s"] != 0.0)
        span = (f"moves over [{data['time_s'][moving[0] - 1]:.15g}, "
                f"{data['time_s'][moving[-1] + 1]:.15g}] s" if moving.size else "does not move")
        lines.append(f"  motor {k}: {int(data[f'stepCount{k}'][-1])} steps, ends at "
                     f"{data[f'theta{k}_deg'][-1]:.15g} deg; {span}")
    return lines


if __name__ == "__main__":
    from gimbalkit.script import figure_main

    raise SystemExit(figure_main(__doc__, run, summary))
