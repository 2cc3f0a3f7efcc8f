"""gimbalkit's hub dynamics (SpacecraftHubDynamics, standalone) against Basilisk's spacecraft and
prescribedMotionStateEffector driven by the same prescribed motion (gimbalkit_bsk's modules), with
the tolerances derived in docs/basilisk.md:

- exact coupling vs Basilisk with sample-aligned messages: both integrate the same piecewise-smooth
  motion with RK4 on the same grid, so they differ by round-off only (n_steps * eps * scale);
- sampled coupling vs Basilisk: gimbalkit holds sigma_PM, omega_PM_P and omegaPrime_PM_P over a
  step where Basilisk extrapolates omega and integrates sigma, a first-order hold error bounded by
  (h / 2) * (total variation of the platform's force and torque on the hub);
- momentum drift of each, on the same case and at the paper's rates.

Skipped when Basilisk or the extension is not installed (pip install '.[basilisk]' ./swig);
GIMBALKIT_REQUIRE_BASILISK=1 turns the skip into a failure (CI)."""
import importlib
import importlib.util
import os
import sys
from pathlib import Path

import numpy as np
import pytest


def _require(module: str, how: str):
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        if os.environ.get("GIMBALKIT_REQUIRE_BASILISK") == "1":
            raise
        pytest.skip(f"{module} is not importable ({exc}); install it with {how}",
                    allow_module_level=True)


_require("Basilisk", "pip install '.[basilisk]' (bsk==2.12.1)")
_require("gimbalkit_bsk", "pip install ./swig (the gimbalkit-basilisk extension)")

import gimbalkit  # noqa: E402
from gimbalkit.config import parse_config  # noqa: E402
from gimbalkit.scenario import run_scenario  # noqa: E402

EPS = np.finfo(float).eps
kHoldBoundMargin = 1.25  # the hold-error bound is first order: room for the O(h^2) rest
kFirstOrderRatio = (1.6, 2.4)  # error(2h) / error(h) of a first-order difference


def _scenario():
    if "scenarioBasiliskGimbal" not in sys.modules:
        path = Path(__file__).resolve().parents[2] / "scenarios" / "scenarioBasiliskGimbal.py"
        spec = importlib.util.spec_from_file_location("scenarioBasiliskGimbal", path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = module  # its dataclass needs to find its module
        spec.loader.exec_module(module)
    return sys.modules["scenarioBasiliskGimbal"]


def vec(data, stem):
    return np.column_stack([data[f"{stem}_{i}"] for i in (1, 2, 3)])


def max_norm(x):
    return np.linalg.norm(x, axis=1).max()


def config(h, *, coupling="exact", profiler_step_s=None, output_step_s=None, extra=None):
    values = {"simulation": {"dynamics_step_s": h, "profiler_step_s": profiler_step_s or h,
                             "output_step_s": output_step_s or h, "coupling": coupling}}
    for section, body in (extra or {}).items():
        values.setdefault(section, {}).update(body)
    return parse_config(values)


def basilisk(cfg):
    built = _scenario().build(cfg)
    built.execute()
    return _scenario().columns(built)


def gimbalkit_run(cfg):
    return run_scenario(cfg, None, plots=False).data


# Non-identity frames everywhere, a spinning and moving hub, off-node motor angles, both signs.
FUZZED = {
    "command": {"steps": [5, -4]},
    "motors": {"initial_angles_deg": [2.0, 3.5]},
    "simulation": {"stop_time_s": 11.0},
    "hub": {"omega_BN_B_rad_s": [0.01, -0.02, 0.015], "sigma_BN": [0.1, -0.2, 0.3],
            "r_BcB_B_m": [0.05, -0.02, 0.1], "r_BN_N_m": [100.0, -50.0, 20.0],
            "v_BN_N_m_s": [1.0, 2.0, -0.5],
            "inertia_kg_m2": [[900.0, 10.0, -5.0], [10.0, 800.0, 3.0], [-5.0, 3.0, 600.0]]},
    "platform": {"sigma_MB": [0.2, 0.1, -0.3], "r_MB_B_m": [0.3, -0.4, -1.0],
                 "r_PcP_P_m": [0.05, 0.1, 0.3],
                 "inertia_kg_m2": [[10.0, 0.5, 0.2], [0.5, 9.0, -0.3], [0.2, -0.3, 5.0]]},
}
# The paper's geometry, a few steps of each motor.
SHORT = {"command": {"steps": [4, 3]}, "simulation": {"stop_time_s": 8.0}}


def test_exact_coupling_equals_basilisk_with_sample_aligned_messages():
    h = 0.01
    cfg = config(h, output_step_s=0.1, extra=FUZZED)
    ref = gimbalkit_run(config(h, profiler_step_s=0.1, output_step_s=0.1, extra=FUZZED))
    bsk = basilisk(cfg)  # profiler at the dynamics step: messages exact at every step start
    n_steps = round(cfg["simulation"]["stop_time_s"] / h)
    mass = cfg["hub"]["mass_kg"] + cfg["platform"]["mass_kg"]
    for stem in ("r_BN_N", "v_BN_N", "sigma_BN", "omega_BN_B", "P_N", "H_N"):
        scale = max_norm(vec(ref, stem))
        if stem == "H_N":  # about N's origin: made of m r_CN x v_CN terms
            scale += mass * max_norm(vec(ref, "r_BN_N")) * max_norm(vec(ref, "v_BN_N"))
        err = max_norm(vec(bsk, stem) - vec(ref, stem))
        assert err <= n_steps * EPS * scale, f"{stem}: {err:.3e} > {n_steps * EPS * scale:.3e}"


def hold_error_bound(exact, h):
    """(h / 2) * total variation of the platform's force and of its torque about N's origin on
    the hub, over the intervals without an acceleration jump (docs/basilisk.md)."""
    dcm_NB = np.array([np.asarray(gimbalkit.mrpToDcm(s)).T for s in vec(exact, "sigma_BN")])
    force_N = np.einsum("kij,kj->ki", dcm_NB, vec(exact, "mountForce_B"))
    torque_N = (np.einsum("kij,kj->ki", dcm_NB, vec(exact, "mountTorque_B"))
                + np.cross(vec(exact, "r_BN_N"), force_N))
    # omegaPrime_PM_P is constant between jumps (each half step): an interval over which it
    # changes holds a jump, whose step the bound does not cover (the held sample is exact there).
    alpha = vec(exact, "omegaPrime_PM_P")
    smooth = np.all(np.diff(alpha, axis=0) == 0.0, axis=1)

    def tv(x):
        return np.linalg.norm(np.diff(x, axis=0)[smooth], axis=1).sum()

    return 0.5 * h * tv(torque_N), 0.5 * h * tv(force_N)


def sampled_minus_basilisk(h):
    sampled = gimbalkit_run(config(h, coupling="sampled", extra=SHORT))
    bsk = basilisk(config(h, extra=SHORT))
    return sampled, bsk


def test_sampled_coupling_differs_from_basilisk_by_the_hold_error():
    h = 0.01
    sampled, bsk = sampled_minus_basilisk(h)
    exact = gimbalkit_run(config(h, extra=SHORT))
    bound_H, bound_P = hold_error_bound(exact, h)
    dH = max_norm(vec(sampled, "H_N") - vec(bsk, "H_N"))
    dP = max_norm(vec(sampled, "P_N") - vec(bsk, "P_N"))
    assert dH <= kHoldBoundMargin * bound_H, f"|dH| {dH:.3e} > bound {bound_H:.3e}"
    assert dP <= kHoldBoundMargin * bound_P, f"|dP| {dP:.3e} > bound {bound_P:.3e}"
    # The difference is the hold error, not noise: first order in h.
    sampled2, bsk2 = sampled_minus_basilisk(2 * h)
    dH2 = max_norm(vec(sampled2, "H_N") - vec(bsk2, "H_N"))
    dP2 = max_norm(vec(sampled2, "P_N") - vec(bsk2, "P_N"))
    assert kFirstOrderRatio[0] <= dH2 / dH <= kFirstOrderRatio[1], dH2 / dH
    assert kFirstOrderRatio[0] <= dP2 / dP <= kFirstOrderRatio[1], dP2 / dP


def drift(data, stem):
    x = vec(data, stem)
    return max_norm(x - x[0])


def exchanged_momentum_scale(data, cfg):
    """The hub's own momenta (what the platform's motion exchanges with it, the total being 0
    here): the round-off scale of the total momenta."""
    inertia = np.linalg.eigvalsh(np.array(cfg["hub"]["inertia_kg_m2"])).max()
    return (inertia * max_norm(vec(data, "omega_BN_B")),
            cfg["hub"]["mass_kg"] * max_norm(vec(data, "v_BN_N")))


def test_exact_coupling_conserves_momentum_where_sampled_coupling_drifts():
    h = 0.01
    cfg = config(h, extra=SHORT)
    n_steps = round(SHORT["simulation"]["stop_time_s"] / h)
    exact = gimbalkit_run(cfg)
    sampled, bsk = sampled_minus_basilisk(h)
    scale_H, scale_P = exchanged_momentum_scale(exact, cfg)
    bound_H, _ = hold_error_bound(exact, h)
    for data in (exact, bsk):  # gimbalkit exact, Basilisk sample-aligned: round-off only
        assert drift(data, "H_N") <= n_steps * EPS * scale_H
        assert drift(data, "P_N") <= n_steps * EPS * scale_P
    # gimbalkit sampled: the hold error, within its bound, far above round-off.
    assert 1e3 * n_steps * EPS * scale_H < drift(sampled, "H_N") <= kHoldBoundMargin * bound_H


def test_at_the_papers_rates_only_exact_coupling_conserves_momentum():
    # Profiler every 0.1 s, dynamics every 0.01 s: Basilisk's effector re-reads the same sample
    # for ten steps and resets sigma_PM to it each time; exact coupling evaluates the motion.
    cfg = config(0.01, profiler_step_s=0.1, output_step_s=0.1, extra=SHORT)
    exact = gimbalkit_run(cfg)
    bsk = basilisk(cfg)
    n_steps = round(SHORT["simulation"]["stop_time_s"] / 0.01)
    scale_H, scale_P = exchanged_momentum_scale(exact, cfg)
    assert drift(exact, "H_N") <= n_steps * EPS * scale_H
    assert drift(exact, "P_N") <= n_steps * EPS * scale_P
    # Basilisk: errors of the size of the momentum exchanged over a profiler period.
    assert drift(bsk, "H_N") > 1e-3 * scale_H
    assert drift(bsk, "P_N") > 1e-3 * scale_P
