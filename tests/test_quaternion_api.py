"""rotkit.Quaternion: construction, storage orders, batching, dtypes and operators."""

import copy
import math
import pickle

import numpy as np
import pytest
import rotkit as rk

Q = rk.Quaternion


def test_components_and_properties():
    q = Q(1, 2, 3, 4)
    assert (q.w, q.x, q.y, q.z) == (1, 2, 3, 4)
    assert q.scalar == 1
    np.testing.assert_array_equal(q.vector, [2, 3, 4])
    np.testing.assert_array_equal(q.wxyz, [1, 2, 3, 4])
    np.testing.assert_array_equal(q.xyzw, [2, 3, 4, 1])
    assert q.shape == ()


def test_from_wxyz_and_from_xyzw_name_their_order():
    a = np.array([[1.0, 2, 3, 4], [5, 6, 7, 8]])
    assert np.all(Q.from_wxyz(a) == Q.from_xyzw(a[:, [1, 2, 3, 0]]))
    np.testing.assert_array_equal(Q.from_xyzw(a).xyzw, a)
    np.testing.assert_array_equal(Q.from_wxyz(a).w, [1, 5])


def test_from_scalar_vector():
    q = Q.from_scalar_vector([1.0, 2.0], [[2, 3, 4], [0, 0, 1]])
    np.testing.assert_array_equal(q.wxyz, [[1, 2, 3, 4], [2, 0, 0, 1]])


def test_batched_product_matches_elementwise_products():
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(5, 3, 4)), rng.normal(size=(5, 3, 4))
    out = (Q.from_wxyz(a) * Q.from_wxyz(b)).wxyz
    assert out.shape == (5, 3, 4)
    for i in range(5):
        for j in range(3):
            w1, x1, y1, z1 = a[i, j]
            w2, x2, y2, z2 = b[i, j]
            ref = [
                w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
            ]
            np.testing.assert_allclose(out[i, j], ref, rtol=1e-14, atol=1e-14)


def test_broadcasting_between_operands():
    rng = np.random.default_rng(1)
    a, b = rng.normal(size=(4, 1, 4)), rng.normal(size=(3, 4))
    out = (Q.from_wxyz(a) * Q.from_wxyz(b)).wxyz
    assert out.shape == (4, 3, 4)
    np.testing.assert_allclose(out[2, 1], (Q.from_wxyz(a[2, 0]) * Q.from_wxyz(b[1])).wxyz, rtol=1e-15)
    single = Q(1, 2, 3, 4)
    np.testing.assert_allclose((single * Q.from_wxyz(b)).wxyz[1], (single * Q.from_wxyz(b[1])).wxyz, rtol=1e-15)


def test_operands_that_do_not_broadcast_raise():
    with pytest.raises(ValueError, match="do not broadcast"):
        Q.from_wxyz(np.ones((3, 4))) * Q.from_wxyz(np.ones((2, 4)))
    with pytest.raises(ValueError, match="do not broadcast"):
        Q.from_wxyz(np.ones((3, 4))) + Q.from_wxyz(np.ones((2, 4)))


def test_float32_is_preserved():
    a = np.ones((3, 4), dtype=np.float32)
    q = Q.from_wxyz(a)
    for r in (q * q, q.conj(), q.inv(), q.normalized(), q.exp(), q.log(), q**0.5, 2 * q, q / 2, -q, q + q):
        assert r.dtype == np.float32
    assert q.norm().dtype == np.float32
    assert (q * Q.from_wxyz(a.astype(np.float64))).dtype == np.float64


def test_scalar_arithmetic_on_both_sides():
    q = Q(1, 2, 3, 4)
    assert 2 * q == Q(2, 4, 6, 8)
    assert q * 2 == Q(2, 4, 6, 8)
    assert q / 2 == Q(0.5, 1, 1.5, 2)
    assert -q == Q(-1, -2, -3, -4)
    assert q + 1 == Q(2, 2, 3, 4)
    assert q - Q(1, 1, 1, 1) == Q(0, 1, 2, 3)
    assert q != Q(1, 2, 3, 5)


def test_division_by_a_quaternion_is_multiplication_by_its_inverse():
    p, q = Q(1, 2, 3, 4), Q(0.5, -1, 2, 0.25)
    np.testing.assert_allclose((p / q).wxyz, (p * q.inv()).wxyz, rtol=1e-15)
    np.testing.assert_allclose(((p / q) * q).wxyz, p.wxyz, rtol=1e-14)


def test_str_is_the_algebraic_form():
    assert str(Q(1, 2, 3, 4)) == "1 + 2i + 3j + 4k"
    assert str(Q(1, -2, 3, -4)) == "1 - 2i + 3j - 4k"
    assert str(Q(-0.5, 0, 0, 1)) == "-0.5 + 0i + 0j + 1k"
    assert "Quaternion" in repr(Q(1, 2, 3, 4))


def test_units():
    assert Q.one == Q(1, 0, 0, 0)
    assert Q.i == Q(0, 1, 0, 0) and Q.j == Q(0, 0, 1, 0) and Q.k == Q(0, 0, 0, 1)


def test_len_indexing_and_iteration():
    q = Q.from_wxyz(np.arange(12.0).reshape(3, 4))
    assert len(q) == 3
    assert q[1] == Q(4, 5, 6, 7)
    assert [x.w for x in q] == [0, 4, 8]
    assert q[1:].shape == (2,)
    with pytest.raises(TypeError):
        len(Q(1, 2, 3, 4))


def test_norm_dot_norm2():
    q = Q(1, 2, 3, 4)
    assert q.norm() == pytest.approx(math.sqrt(30), rel=1e-15)
    assert q.norm2() == 30
    assert q.dot(Q(1, 1, 1, 1)) == 10


def test_norm_does_not_overflow_or_underflow():
    assert Q(3e200, 4e200, 0, 0).norm() == pytest.approx(5e200, rel=1e-15)
    assert Q(3e-200, 4e-200, 0, 0).norm() == pytest.approx(5e-200, rel=1e-15)
    big = Q(1e300, 1e300, 0, 0)
    np.testing.assert_allclose((big.inv() * big).wxyz, [1, 0, 0, 0], atol=1e-15)


def test_exp_log_known_values():
    t = 0.7
    e = Q(0, 0, t, 0).exp()
    np.testing.assert_allclose(e.wxyz, [math.cos(t), 0, math.sin(t), 0], rtol=0, atol=1e-16)
    # log(-1) = pi i: rotkit's documented choice of axis for a negative real.
    np.testing.assert_allclose(Q(-1, 0, 0, 0).log().wxyz, [0, math.pi, 0, 0], atol=1e-16)
    q = Q(2, 0, 0, 0)
    np.testing.assert_allclose(q.log().wxyz, [math.log(2), 0, 0, 0], atol=1e-16)


def test_tiny_vector_exp_keeps_relative_precision():
    e = Q(0, 1e-20, 0, 0).exp()
    assert e.x == 1e-20 and e.w == 1.0


def test_power_matches_repeated_products():
    q = Q(0.5, -1, 2, 0.25)
    np.testing.assert_allclose((q**3).wxyz, (q * q * q).wxyz, rtol=1e-13)
    np.testing.assert_allclose((q**-1).wxyz, q.inv().wxyz, rtol=1e-13)
    np.testing.assert_allclose(((q**0.5) * (q**0.5)).wxyz, q.wxyz, rtol=1e-13)


def test_to_rotation_normalizes():
    r = Q(2, 0, 0, 0).to_rotation()
    np.testing.assert_allclose(r.as_quat(), [0, 0, 0, 1])
    np.testing.assert_allclose(Q(0, 0, 0, 3).to_rotation().apply([1, 0, 0]), [-1, 0, 0], atol=1e-15)


def test_pickle_and_copy_round_trip_bit_exactly():
    for dt in (np.float32, np.float64):
        q = Q.from_wxyz(np.random.default_rng(2).normal(size=(3, 4)).astype(dt))
        for r in (pickle.loads(pickle.dumps(q)), copy.deepcopy(q), copy.copy(q)):
            assert r.dtype == dt
            np.testing.assert_array_equal(r.wxyz, q.wxyz)


# ---------------------------------------------------------------- bad input
def test_inverse_and_normalize_of_zero_raise():
    # One quaternion is named without an index, a batch's by its first bad element.
    with pytest.raises(rk.ZeroNormError, match=r"^q: .*zero norm"):
        Q(0, 0, 0, 0).inv()
    with pytest.raises(rk.ZeroNormError, match=r"^q\[1\]: .*zero norm"):
        Q.from_wxyz([[1, 0, 0, 0], [0, 0, 0, 0]]).normalized()
    with pytest.raises(rk.ZeroNormError, match=r"^quat: .*zero norm"):
        Q(0, 0, 0, 0).to_rotation()


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_components_raise_where_meaningless(bad):
    q = Q(1, bad, 0, 0)
    for op in (q.inv, q.normalized, q.to_rotation):
        with pytest.raises(rk.NonFiniteError, match="non-finite"):
            op()


@pytest.mark.parametrize("shape", [(3,), (5, 3), (4, 5), ()])
def test_from_wxyz_rejects_wrong_shapes(shape):
    with pytest.raises(rk.ShapeError, match=r"wxyz must have shape \(\.\.\., 4\)"):
        Q.from_wxyz(np.ones(shape))
    with pytest.raises(rk.ShapeError, match=r"xyzw must have shape \(\.\.\., 4\)"):
        Q.from_xyzw(np.ones(shape))


def test_strings_and_complex_are_type_errors():
    with pytest.raises(TypeError, match="wxyz must be real numbers"):
        Q.from_wxyz("1,2,3,4")
    with pytest.raises(TypeError, match="w must be real numbers"):
        Q("1", 2, 3, 4)
    with pytest.raises(TypeError, match="complex"):
        Q.from_wxyz(np.ones(4, dtype=complex))
    with pytest.raises(TypeError):
        Q(1, 2, 3, 4) * "x"


def test_inputs_are_not_mutated():
    a = np.array([[1.0, 2, 3, 4], [0, 0, 0, 0]])
    keep = a.copy()
    q = Q.from_wxyz(a)
    with pytest.raises(ValueError):
        q.inv()
    _ = q * q, q.conj(), q.exp(), q.log(), q + 1, 2 * q
    np.testing.assert_array_equal(a, keep)
    a[0, 0] = 99  # the Quaternion owns a copy
    assert q.w[0] == 1
