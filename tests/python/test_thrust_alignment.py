"""thrustThroughPoint (issue 25's closed form, src/profiles/thrust_alignment.h): the tip/tilt that
put a platform's thrust line through a point of the mount frame, against rotations built here
and against a brute-force search over the default table's motor angles."""
import math

import numpy as np
import pytest

import gimbalkit as gk


def _c(axis: int, a: float) -> np.ndarray:
    """The frame rotation C_axis(a) (S&J), built here, not by gimbalkit."""
    c, s = math.cos(a), math.sin(a)
    m = np.eye(3)
    p, q = axis % 3, (axis + 1) % 3
    m[p, p], m[p, q], m[q, p], m[q, q] = c, s, -s, c
    return m


@pytest.mark.parametrize("i, j", [(1, 2), (2, 1), (1, 3), (3, 1), (2, 3), (3, 2)])
def test_every_solution_puts_the_line_through_the_point(i, j):
    rng = np.random.default_rng(10 * i + j)
    count = 0
    for _ in range(200):
        loc, d = rng.uniform(-0.5, 0.5, 3), rng.uniform(-1, 1, 3)
        c = rng.uniform(-2, 2, 3)
        for s in gk.thrustThroughPoint(i, j, c, loc, d):
            dcm_PM = _c(j, s.tilt) @ _c(i, s.tip)
            miss = np.cross(dcm_PM @ c - loc, d / np.linalg.norm(d))
            assert np.linalg.norm(miss) < 1e-13
            assert np.allclose(dcm_PM @ c, loc + s.lambda_ * d / np.linalg.norm(d), atol=1e-13)
            count += 1
    assert count > 200


def test_on_the_default_table_the_brute_force_finds_the_closed_form_angles():
    table = gk.defaultTable()
    i, j = table.eulerI, table.eulerJ
    loc, d = np.array([0.0, 0.0, 0.5]), np.array([0.0, 0.0, 1.0])  # the paper's thruster
    m1, m2 = math.radians(100.0), math.radians(60.0)
    tip, tilt = table.tipTilt(m1, m2)
    c = (_c(j, tilt) @ _c(i, tip)).T @ (loc - 1.3 * d)  # a point 1.3 m behind the thruster
    sols = gk.thrustThroughPoint(i, j, c, loc, d)
    best = min(sols, key=lambda s: abs(s.tip - tip) + abs(s.tilt - tilt))
    assert best.tip == pytest.approx(tip, abs=1e-13) and best.tilt == pytest.approx(tilt, abs=1e-13)
    # the brute force: the offset on a 0.25 deg grid of motor angles around the table's cell
    grid = np.radians(np.arange(90.0, 110.0, 0.25)), np.radians(np.arange(50.0, 70.0, 0.25))
    offsets = [(gk.thrustLineOffset(i, j, *table.tipTilt(a, b), c, loc, d), a, b)
               for a in grid[0] for b in grid[1]]
    _, a, b = min(offsets)
    assert abs(a - m1) <= math.radians(0.25) and abs(b - m2) <= math.radians(0.25)
    back = gk.motorAnglesForTipTilt(table, best.tip, best.tilt, m1 + 0.01, m2 - 0.01)
    assert np.allclose(back, [m1, m2], atol=1e-9)


def test_bad_input_is_a_value_error_naming_it():
    with pytest.raises(ValueError, match=r"Euler sequence \(2, 2\)"):
        gk.thrustThroughPoint(2, 2, [0, 0, 1], [0, 0, 0], [0, 0, 1])
    with pytest.raises(ValueError, match="direction_P"):
        gk.thrustThroughPoint(1, 2, [0, 0, 1], [0, 0, 0], [0, 0, 0])
    with pytest.raises(ValueError, match="r_CM_M"):
        gk.thrustThroughPoint(1, 2, [0, 0, math.nan], [0, 0, 0], [0, 0, 1])


def test_step_counts_put_the_line_nearest_through_the_point():
    """From (90, 50) deg to a point the table reaches at (100, 60) deg: 20 steps each, the line
    through the point; no other whole-step pair nearby does better (a brute force)."""
    table = gk.defaultTable()
    i, j = table.eulerI, table.eulerJ
    loc, d = np.array([0.0, 0.0, 0.5]), np.array([0.0, 0.0, 1.0])
    tip, tilt = table.tipTilt(math.radians(100.0), math.radians(60.0))
    c = (_c(j, tilt) @ _c(i, tip)).T @ (loc - 1.3 * d)
    step = math.radians(0.5)
    a = gk.thrustAlignmentSteps(table, c, loc, d, math.radians(90.0), math.radians(50.0), step)
    assert (a.steps.steps1, a.steps.steps2) == (20, 20) and a.offset < 1e-12
    best = min(gk.thrustLineOffset(i, j, *table.tipTilt(math.radians(90.0) + n1 * step,
                                                        math.radians(50.0) + n2 * step),
                                   c, loc, d)
               for n1 in range(-5, 30) for n2 in range(-5, 30))
    assert best >= a.offset - 1e-15
    with pytest.raises(ValueError, match=r"no tip/tilt of the table puts the thrust line "
                                         r"through r_CM_M = \[0, 0, 0\.4\] m"):
        gk.thrustAlignmentSteps(table, [0, 0, 0.4], [0.5, 0, 0], d, 0.0, 0.0, step)
