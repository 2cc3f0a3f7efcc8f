"""Bindings of the attitude math: numpy in and out, errors mapped to ValueError."""
import numpy as np
import pytest

import gimbalkit as gk

kTolClosedForm = 1e-12
kTolRoundTrip = 1e-13


def test_numpy_in_and_out():
    dcm = gk.euler2ToDcm(1, 2, 0.3, -0.2)
    assert isinstance(dcm, np.ndarray) and dcm.shape == (3, 3) and dcm.dtype == np.float64
    ab = gk.dcmToEuler2(1, 2, dcm)
    assert ab.shape == (2,)
    np.testing.assert_allclose(ab, [0.3, -0.2], atol=kTolClosedForm)
    sigma = gk.dcmToMrp(dcm)
    assert sigma.shape == (3,)
    beta = gk.mrpToEp(sigma)
    assert beta.shape == (4,)
    np.testing.assert_allclose(gk.epToDcm(beta), dcm, atol=kTolRoundTrip)
    # Lists are accepted where arrays are expected.
    np.testing.assert_allclose(gk.tilde([1.0, 2.0, 3.0]) @ [0.0, 0.0, 1.0], [2.0, -1.0, 0.0])


def test_slerp_ends_and_prp():
    a = gk.euler2ToDcm(1, 2, np.radians(25.0), 0.0)
    b = gk.euler2ToDcm(1, 2, np.radians(-25.0), np.radians(10.0))
    assert np.array_equal(gk.slerp(a, b, 0.0), a)
    assert np.array_equal(gk.slerp(a, b, 1.0), b)
    p = gk.PrincipalRotation([0.0, 0.0, 2.0], 0.5)
    np.testing.assert_allclose(p.axis, [0.0, 0.0, 1.0])
    s = gk.prvAdd(p, p)
    assert s.angle == pytest.approx(1.0)
    with pytest.raises(AttributeError):
        p.angel = 3.0  # typo: no dynamic attributes


@pytest.mark.parametrize(
    "call, fragment",
    [
        (lambda: gk.dcmToEp(np.ones((3, 3))), "orthonormal"),
        (lambda: gk.principalRotationToDcm([0.0, 0.0, 0.0], 0.1), "axis"),
        (lambda: gk.mrpToDcm([np.nan, 0.0, 0.0]), "finite"),
        (lambda: gk.singleAxisDcm(4, 0.1), "1, 2 or 3"),
        (lambda: gk.dcmToEuler2(1, 2, gk.c3(np.pi / 2)), "singularity"),
        (lambda: gk.mrpShadow([0.0, 0.0, 0.0]), "shadow"),
    ],
)
def test_errors_are_value_errors_with_the_value(call, fragment):
    with pytest.raises(ValueError, match=fragment):
        call()


def test_wrong_shape_is_a_type_error():
    with pytest.raises(TypeError):
        gk.dcmToEp(np.eye(4))
