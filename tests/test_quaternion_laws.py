"""Laws of the quaternion algebra, as hypothesis properties, over tiny to huge magnitudes."""

import math

import numpy as np
import rotkit as rk
from hypothesis import given, settings
from hypothesis import strategies as st

Q = rk.Quaternion
EPS = np.finfo(np.float64).eps


@st.composite
def quats(draw, lo=-8, hi=8):
    """A quaternion with a random direction and a norm from 10^lo to 10^hi."""
    v = draw(st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4))
    v = np.array(v)
    n = np.linalg.norm(v)
    if n < 1e-3:
        v, n = np.array([0.3, -0.4, 0.5, 0.6]), np.linalg.norm([0.3, -0.4, 0.5, 0.6])
    scale = 10.0 ** draw(st.floats(lo, hi))
    return Q.from_wxyz(v / n * scale)


def rel_close(a: Q, b: Q, scale, tol=64 * EPS):
    np.testing.assert_allclose(a.wxyz / scale, b.wxyz / scale, rtol=0, atol=tol)


@given(quats(), quats(), quats())
def test_hamilton_product_is_associative(p, q, r):
    scale = p.norm() * q.norm() * r.norm()
    rel_close((p * q) * r, p * (q * r), scale)


def test_hamilton_product_is_not_commutative():
    p, q = Q(1, 2, 3, 4), Q(0, 5, 6, 0)
    assert p * q != q * p
    assert Q.i * Q.j == -(Q.j * Q.i)


@given(quats(-100, 100), quats(-100, 100))
def test_norm_is_multiplicative(p, q):
    assert math.isclose((p * q).norm(), p.norm() * q.norm(), rel_tol=16 * EPS)


@given(quats(-150, 150))
def test_inverse_is_a_two_sided_inverse(q):
    one = [1, 0, 0, 0]
    np.testing.assert_allclose((q * q.inv()).wxyz, one, rtol=0, atol=16 * EPS)
    np.testing.assert_allclose((q.inv() * q).wxyz, one, rtol=0, atol=16 * EPS)


@given(quats(), quats())
def test_conjugate_of_product_reverses_order(p, q):
    rel_close((p * q).conj(), q.conj() * p.conj(), p.norm() * q.norm())


@given(quats(-3, 3), quats(-3, 3))
def test_left_and_right_matrices_are_homomorphisms(p, q):
    s = p.norm() * q.norm()
    tol = 64 * EPS
    np.testing.assert_allclose(p.left_matrix() @ q.left_matrix() / s, (p * q).left_matrix() / s, atol=tol)
    np.testing.assert_allclose(q.right_matrix() @ p.right_matrix() / s, (p * q).right_matrix() / s, atol=tol)
    np.testing.assert_allclose(p.left_matrix() @ q.right_matrix() / s, q.right_matrix() @ p.left_matrix() / s, atol=tol)
    np.testing.assert_allclose(p.left_matrix() @ q.wxyz / s, (p * q).wxyz / s, atol=tol)
    np.testing.assert_allclose(q.right_matrix() @ p.wxyz / s, (p * q).wxyz / s, atol=tol)


@given(quats(-2, 1))
def test_exp_inverts_log(q):
    rel_close(q.log().exp(), q, q.norm(), 128 * EPS)


@given(st.floats(-50, 50))
def test_euler_formula(theta):
    e = Q(0, theta, 0, 0).exp()
    np.testing.assert_allclose(e.wxyz, [math.cos(theta), math.sin(theta), 0, 0], rtol=0, atol=8 * EPS * max(1, abs(theta)))
    z = rk.Rotation2D.from_angle(theta).as_complex()
    assert abs(z - complex(math.cos(theta), math.sin(theta))) <= 4 * EPS


@settings(max_examples=50)
@given(st.floats(-1e6, 1e6).filter(lambda x: abs(x) > 1e-300 or x == 0))
def test_batched_and_float32_agree_with_float64(s):
    rng = np.random.default_rng(abs(int(s)) % 1000)
    a = rng.normal(size=(7, 4))
    b = rng.normal(size=(7, 4))
    p64, q64 = Q.from_wxyz(a), Q.from_wxyz(b)
    p32, q32 = Q.from_wxyz(a.astype(np.float32)), Q.from_wxyz(b.astype(np.float32))
    np.testing.assert_allclose((p32 * q32).wxyz, (p64 * q64).wxyz, rtol=0, atol=1e-5 * np.abs(a).max() * np.abs(b).max() * 4)
