"""gimbalkit's hub dynamics (SpacecraftHubDynamics, standalone) against Basilisk's spacecraft and
prescribedMotionStateEffector driven by the same prescribed motion (gimbalkit_bsk's modules), with
the tolerances derived in docs/basilisk.md:

- exact coupling vs Basilisk with sample-aligned messages: both integrate the same piecewise-smooth
  motion with RK4 on the same grid, so they differ by round-off only (n_steps * eps * scale);
- sampled coupling vs Basilisk: both hold only omegaPrime_PM_P (and rPrimePrime_PM_M) over a step,
  extrapolate omega_PM_P and integrate sigma_PM from the sample: round-off only again;
- momentum drift of each, on the same case and at the paper's rates, where the samples are stale
  for nine of every ten dynamics steps.

Skipped when Basilisk or the extension is not installed (pip install '.[basilisk]' ./swig);
GIMBALKIT_REQUIRE_BASILISK=1 turns the skip into a failure (CI)."""

import numpy as np
from basilisk_required import basilisk_scenario, require_basilisk_and_extension


require_basilisk_and_extension()

import gimbalkit  # noqa: E402
from gimbalkit.config import parse_config  # noqa: E402
from gimbalkit.scenario import dynamics_config, run_scenario  # noqa: E402

EPS = np.finfo(float).eps


_scenario = basilisk_scenario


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
    n_steps = round(cfg.simulation.stop_time_s / h)
    mass = cfg.hub.mass_kg + cfg.platform.mass_kg
    for stem in ("r_BN_N", "v_BN_N", "sigma_BN", "omega_BN_B", "P_N", "H_N"):
        scale = max_norm(vec(ref, stem))
        if stem == "H_N":  # about N's origin: made of m r_CN x v_CN terms
            scale += mass * max_norm(vec(ref, "r_BN_N")) * max_norm(vec(ref, "v_BN_N"))
        err = max_norm(vec(bsk, stem) - vec(ref, stem))
        assert err <= n_steps * EPS * scale, f"{stem}: {err:.3e} > {n_steps * EPS * scale:.3e}"


def sampled_and_basilisk(cfg_extra, **kw):
    return (gimbalkit_run(config(0.01, coupling="sampled", extra=cfg_extra, **kw)),
            basilisk(config(0.01, extra=cfg_extra, **kw)))


def round_off_bound(ref, cfg, stem, h=0.01):
    n_steps = round(cfg.simulation.stop_time_s / h)
    scale = max_norm(vec(ref, stem))
    if stem == "H_N":  # about N's origin: made of m r_CN x v_CN terms
        mass = cfg.hub.mass_kg + cfg.platform.mass_kg
        scale += mass * max_norm(vec(ref, "r_BN_N")) * max_norm(vec(ref, "v_BN_N"))
    return n_steps * EPS * scale


def test_sampled_coupling_equals_basilisk():
    cfg = config(0.01, extra=FUZZED)
    sampled, bsk = sampled_and_basilisk(FUZZED)  # a fresh sample at every step
    for stem in ("r_BN_N", "v_BN_N", "sigma_BN", "omega_BN_B", "P_N", "H_N"):
        err = max_norm(vec(bsk, stem) - vec(sampled, stem))
        bound = round_off_bound(sampled, cfg, stem)
        assert err <= bound, f"{stem}: {err:.3e} > {bound:.3e}"


def drift(data, stem):
    x = vec(data, stem)
    return max_norm(x - x[0])


def exchanged_momentum_scale(data, cfg):
    """The hub's own momenta (what the platform's motion exchanges with it, the total being 0
    here): the round-off scale of the total momenta."""
    inertia = np.linalg.eigvalsh(np.array(cfg.hub.inertia_kg_m2)).max()
    return (inertia * max_norm(vec(data, "omega_BN_B")),
            cfg.hub.mass_kg * max_norm(vec(data, "v_BN_N")))


def assert_only_exact_conserves_momentum(exact, stale, cfg):
    """At the paper's rates (SHORT, dynamics every 0.01 s): exact conserves the momenta to
    round-off, stale (Basilisk's effector on the stale samples) has errors of the size of the
    momentum exchanged over a profiler period. Returns (n_steps, scale_H, scale_P)."""
    n_steps = round(SHORT["simulation"]["stop_time_s"] / 0.01)
    scale_H, scale_P = exchanged_momentum_scale(exact, cfg)
    assert drift(exact, "H_N") <= n_steps * EPS * scale_H
    assert drift(exact, "P_N") <= n_steps * EPS * scale_P
    assert drift(stale, "H_N") > 1e-3 * scale_H
    assert drift(stale, "P_N") > 1e-3 * scale_P
    return n_steps, scale_H, scale_P


def test_with_a_fresh_sample_every_step_every_coupling_conserves_momentum():
    # Profiler at the dynamics step and every acceleration jump on a step boundary: holding the
    # sampled acceleration over a step is then exact too.
    h = 0.01
    cfg = config(h, extra=SHORT)
    n_steps = round(SHORT["simulation"]["stop_time_s"] / h)
    exact = gimbalkit_run(cfg)
    sampled, bsk = sampled_and_basilisk(SHORT)
    scale_H, scale_P = exchanged_momentum_scale(exact, cfg)
    for data in (exact, sampled, bsk):
        assert drift(data, "H_N") <= n_steps * EPS * scale_H
        assert drift(data, "P_N") <= n_steps * EPS * scale_P


def test_at_the_papers_rates_only_exact_coupling_conserves_momentum():
    # Profiler every 0.1 s, dynamics every 0.01 s: Basilisk's effector re-reads the same sample
    # for ten steps and resets sigma_PM to it each time; exact coupling evaluates the motion.
    cfg = config(0.01, profiler_step_s=0.1, output_step_s=0.1, extra=SHORT)
    exact = gimbalkit_run(cfg)
    # Basilisk: errors of the size of the momentum exchanged over a profiler period.
    n_steps, scale_H, scale_P = assert_only_exact_conserves_momentum(exact, basilisk(cfg), cfg)
    # gimbalkit's sampled mode re-seeds each step from the stale sample too: far above
    # round-off, though smaller than Basilisk's (docs/basilisk.md).
    sampled = gimbalkit_run(config(0.01, coupling="sampled", profiler_step_s=0.1,
                                   output_step_s=0.1, extra=SHORT))
    assert drift(sampled, "H_N") > 1e3 * n_steps * EPS * scale_H
    assert drift(sampled, "P_N") > 1e3 * n_steps * EPS * scale_P


def test_with_stale_samples_basilisk_reports_momentum_before_the_reseed():
    """Profiler every 0.1 s, dynamics every 0.01 s. At every tick Basilisk's effector re-seeds
    sigma_PM (a spacecraft state) from the message and restarts the omega extrapolation at the
    tick, whether or not the message was rewritten, exactly as kSampled does: the hub states agree
    to round-off. The momenta differ only in when they are evaluated. The spacecraft integrates
    [t - h, t] and computes c_B, cDot_B, H and P at the end of its integration, with the platform
    where the step left it (sample at t_prev extrapolated over h), before the effector re-seeds
    from the sample written at t. gimbalkit evaluates its outputs after the re-seed."""
    h = 0.01
    cfg = config(h, profiler_step_s=0.1, output_step_s=0.1, extra=FUZZED)
    bsk = basilisk(cfg)
    sampled = gimbalkit_run(config(h, coupling="sampled", profiler_step_s=0.1,
                                   output_step_s=0.1, extra=FUZZED))
    for stem in ("r_BN_N", "v_BN_N", "sigma_BN", "omega_BN_B"):
        err = max_norm(vec(bsk, stem) - vec(sampled, stem))
        bound = round_off_bound(bsk, cfg, stem)
        assert err <= bound, f"{stem}: {err:.3e} > {bound:.3e}"

    model = gimbalkit.HubDynamics(dynamics_config(cfg))

    def end_of_step(sigma, omega, omega_prime):
        """The sample seeds the step; omega extrapolated, sigma_PM integrated by RK4 over h."""
        rate = lambda tau, s: gimbalkit.mrpRate(s, omega + tau * omega_prime)  # noqa: E731
        k1 = rate(0.0, sigma)
        k2 = rate(0.5 * h, sigma + 0.5 * h * k1)
        k3 = rate(0.5 * h, sigma + 0.5 * h * k2)
        k4 = rate(h, sigma + h * k3)
        return gimbalkit.PrescribedState(sigma + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4),
                                         omega + h * omega_prime, omega_prime)

    samples = [vec(bsk, stem) for stem in ("sigma_PM", "omega_PM_P", "omegaPrime_PM_P")]
    hub_states = [vec(bsk, stem) for stem in ("r_BN_N", "v_BN_N", "sigma_BN", "omega_BN_B")]
    emulated = {"H_N": [], "P_N": []}
    for j in range(1, len(bsk["time_s"])):  # the last step before t_j used the sample of t_{j-1}
        x = gimbalkit.HubState(*(s[j] for s in hub_states))
        out = model.outputs(x, end_of_step(*(s[j - 1] for s in samples)), gimbalkit.HubInputs())
        emulated["H_N"].append(out.H_N)
        emulated["P_N"].append(out.P_N)
    for stem, values in emulated.items():
        bound = round_off_bound(bsk, cfg, stem)
        err = max_norm(vec(bsk, stem)[1:] - np.array(values))
        assert err <= bound, f"{stem}: {err:.3e} > {bound:.3e}"
        # gimbalkit's outputs, after the re-seed, are another evaluation: far from Basilisk's.
        assert max_norm(vec(bsk, stem) - vec(sampled, stem)) > 1e3 * bound
