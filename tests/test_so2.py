"""rotkit.Rotation2D and complex_matrix: 2D rotations as unit complex numbers."""

import math
import pickle

import numpy as np
import pytest
import rotkit as rk
from hypothesis import assume, given
from hypothesis import strategies as st

R2 = rk.Rotation2D
EPS = np.finfo(np.float64).eps
angles = st.floats(-math.pi, math.pi, allow_nan=False)


def test_complex_matrix_layout():
    np.testing.assert_array_equal(rk.complex_matrix(3 + 2j), [[3, -2], [2, 3]])
    np.testing.assert_array_equal(rk.complex_matrix([1j, 2]).shape, (2, 2, 2))


def test_from_angle_is_cos_plus_i_sin():
    r = R2.from_angle(0.3)
    assert r.as_complex() == complex(math.cos(0.3), math.sin(0.3))
    np.testing.assert_allclose(r.as_matrix(), [[math.cos(0.3), -math.sin(0.3)], [math.sin(0.3), math.cos(0.3)]], rtol=0, atol=EPS)
    assert R2.from_angle(90, degrees=True).as_angle(degrees=True) == pytest.approx(90, rel=1e-15)


@given(angles, angles)
def test_composition_adds_angles(a, b):
    r = R2.from_angle(a) * R2.from_angle(b)
    d = (r.as_angle() - (a + b) + math.pi) % (2 * math.pi) - math.pi
    assert abs(d) <= 8 * EPS or abs(abs(d) - 2 * math.pi) <= 8 * EPS


@given(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3))
def test_multiplying_by_i_turns_90_degrees(x, y):
    p = R2.from_complex(1j).apply([x, y])
    np.testing.assert_allclose(p, [-y, x], rtol=0, atol=4 * EPS * max(1, abs(x), abs(y)))


@given(angles)
def test_matrix_and_complex_round_trips(a):
    r = R2.from_angle(a)
    assert abs(R2.from_matrix(r.as_matrix()).as_complex() - r.as_complex()) <= 4 * EPS
    assert abs(R2.from_complex(5 * r.as_complex()).as_complex() - r.as_complex()) <= 4 * EPS


@given(angles, st.floats(-3, 3))
def test_power_scales_the_angle(a, t):
    got = (R2.from_angle(a) ** t).as_complex()
    assert abs(got - complex(math.cos(a * t), math.sin(a * t))) <= 32 * EPS


@given(angles, angles, st.floats(0, 1))
def test_slerp_moves_along_the_shorter_arc(a, b, t):
    d = (b - a + math.pi) % (2 * math.pi) - math.pi
    # Within rounding of opposite rotations both arcs are equally short, and which one
    # this reference arithmetic picks is itself decided by rounding.
    assume(abs(abs(d) - math.pi) > 1e-9)
    got = R2.from_angle(a).slerp(R2.from_angle(b), t).as_complex()
    want = complex(math.cos(a + t * d), math.sin(a + t * d))
    assert abs(got - want) <= 64 * EPS


def test_inverse_and_angle_to():
    r = R2.from_angle(0.4)
    assert abs((r * r.inv()).as_complex() - 1) <= EPS
    assert R2.from_angle(0.1).angle_to(R2.from_angle(-0.2)) == pytest.approx(0.3, abs=4 * EPS)


def test_apply_keeps_the_kind_of_input():
    r = R2.from_angle(math.pi / 2)
    assert isinstance(r.apply(1 + 0j), complex)
    out = r.apply(np.array([[1.0, 0], [0, 1]]))
    np.testing.assert_allclose(out, [[0, 1], [-1, 0]], atol=EPS)
    assert r.apply(np.array([1, 0], dtype=np.float32)).dtype == np.float64  # the rotation is float64
    r32 = R2.from_angle(np.float32(0.5))
    assert r32.apply(np.ones(2, np.float32)).dtype == np.float32


def test_batches_identity_random_len_index():
    r = R2.from_angle(np.linspace(-1, 1, 5))
    assert len(r) == 5 and r.shape == (5,)
    assert r[2].as_angle() == 0
    assert R2.identity(3).as_angle().tolist() == [0, 0, 0]
    a = R2.random(100, rng=3).as_angle()
    assert a.shape == (100,) and np.all(np.abs(a) <= math.pi)
    np.testing.assert_array_equal(R2.random(4, rng=7).as_angle(), R2.random(4, rng=7).as_angle())
    s = pickle.loads(pickle.dumps(r))
    np.testing.assert_array_equal(s.as_complex(), r.as_complex())


# ---------------------------------------------------------------- bad input
def test_from_complex_zero_raises():
    # One number is named without an index, a batch's by its first bad element.
    with pytest.raises(rk.ZeroNormError, match=r"^z: .*zero norm"):
        R2.from_complex(0)
    with pytest.raises(rk.ZeroNormError, match=r"^z\[1\]: .*zero norm"):
        R2.from_complex([1j, 0])
    with pytest.raises(rk.NonFiniteError, match="^z: .*non-finite"):
        R2.from_complex(complex(math.nan, 1))


@pytest.mark.parametrize(
    "m, cls, what",
    [
        ([[1, 0], [0, -1]], rk.NotARotationError, "determinant"),  # reflection
        ([[1, 1], [1, 1]], rk.NotARotationError, "determinant"),  # singular
        ([[2, 0], [0, 2]], rk.NotARotationError, "not orthogonal"),  # scaling
        ([[1, 1], [0, 1]], rk.NotARotationError, "not orthogonal"),  # shear
        ([[math.nan, 0], [0, 1]], rk.NonFiniteError, "non-finite"),
    ],
)
def test_from_matrix_rejects_matrices_that_are_not_rotations(m, cls, what):
    with pytest.raises(cls, match=rf"^matrix: .*{what}"):
        R2.from_matrix(m)
    with pytest.raises(cls, match=rf"^matrix\[1\]: .*{what}"):
        R2.from_matrix([np.eye(2), m])


def test_from_matrix_wrong_shape():
    with pytest.raises(rk.ShapeError, match=r"matrix must have shape \(\.\.\., 2, 2\)"):
        R2.from_matrix(np.eye(3))


def test_strings_are_type_errors():
    with pytest.raises(TypeError):
        R2.from_angle("30")
    with pytest.raises(TypeError):
        R2.from_complex("1+1j")
