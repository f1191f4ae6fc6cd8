"""The notes' worked examples of §2–§9, against ERRATA.md's corrected values."""

import math

import numpy as np
import pytest
import rotkit as rk

Q = rk.Quaternion


def close(a, b, tol=1e-12):
    np.testing.assert_allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), rtol=0, atol=tol)


# §2: multiplying by i turns 90° counter-clockwise: 3+2i -> -2+3i -> -3-2i -> 2-3i -> 3+2i
def test_powers_of_i_turn_3_plus_2i_by_quarter_turns():
    r = rk.Rotation2D.from_complex(1j)
    z = 3 + 2j
    seen = []
    for _ in range(4):
        z = r.apply(z)
        seen.append(z)
    close([[c.real, c.imag] for c in seen], [[-2, 3], [-3, -2], [2, -3], [3, 2]])


def test_multiplying_by_i_matrix_turns_3_plus_2i():
    m = rk.complex_matrix(1j)
    close(m @ [3, 2], [-2, 3])


# §3: (2 − 2i) turned 30° = 2.7320508 − 0.7320508i (the notes round cos 30° to .87)
def test_2_minus_2i_turned_30_degrees():
    r = rk.Rotation2D.from_angle(30, degrees=True)
    z = r.apply(2 - 2j)
    c, s = math.cos(math.pi / 6), math.sin(math.pi / 6)
    close([z.real, z.imag], [2 * c + 2 * s, 2 * s - 2 * c])
    close([z.real, z.imag], [2.7320508, -0.7320508], 1e-7)
    close(r.apply([2, -2]), [2 * c + 2 * s, 2 * s - 2 * c])


# §5: (−1.14 + 2.5i) turned 80° through complex_matrix = −2.6599783 − 0.6885604i
def test_minus_1_14_plus_2_5i_turned_80_degrees_through_complex_matrix():
    t = math.radians(80)
    m = rk.complex_matrix(complex(math.cos(t), math.sin(t)))
    v = m @ [-1.14, 2.5]
    exact = [-1.14 * math.cos(t) - 2.5 * math.sin(t), -1.14 * math.sin(t) + 2.5 * math.cos(t)]
    close(v, exact)
    close(v, [-2.6599783, -0.6885604], 1e-7)
    close(rk.Rotation2D.from_angle(t).apply([-1.14, 2.5]), exact)


def test_i_matrix_squared_is_minus_identity():
    m = rk.complex_matrix(1j)
    close(m @ m, -np.eye(2))


# §6: (35.3 + 2.718i)(35.3 − 2.718i) = 1253.477524
def test_conjugate_product_is_the_squared_magnitude():
    z = 35.3 + 2.718j
    m = rk.complex_matrix(z) @ [z.real, -z.imag]
    close(m, [1253.477524, 0.0], 1e-9)


# §7.2: (1,2,3,4)(0,5,6,0) = (−28, −19, 26, −3), by all three forms
def test_hamilton_product_of_the_notes():
    p, q = Q(1, 2, 3, 4), Q(0, 5, 6, 0)
    expected = [-28, -19, 26, -3]
    close((p * q).wxyz, expected, 0)
    close(p.left_matrix() @ q.wxyz, expected, 0)
    close(q.right_matrix() @ p.wxyz, expected, 0)
    # scalar-vector form: (w1 w2 − v1·v2, w1 v2 + w2 v1 + v1 × v2), v1 × v2 = (−24, 20, −3)
    w1, v1, w2, v2 = 1.0, np.array([2.0, 3, 4]), 0.0, np.array([5.0, 6, 0])
    close(np.cross(v1, v2), [-24, 20, -3], 0)
    sv = Q.from_scalar_vector(w1 * w2 - v1 @ v2, w1 * v2 + w2 * v1 + np.cross(v1, v2))
    assert sv == p * q
    assert str(p * q) == "-28 - 19i + 26j - 3k"


# §8: L(3,−7,2,−2)·(−23,0,24,8) = (−101, 225, 82, −98)
def test_left_matrix_example():
    L = Q(3, -7, 2, -2).left_matrix()
    close(L, [[3, 7, -2, 2], [-7, 3, 2, 2], [2, -2, 3, 7], [-2, -2, -7, 3]], 0)
    close(L @ [-23, 0, 24, 8], [-101, 225, 82, -98], 0)


# §8.1: the matrices of i, j, k and i² = j² = k² = ijk = −1
def test_unit_matrices_of_the_notes():
    close(Q.i.left_matrix(), [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, -1], [0, 0, 1, 0]], 0)
    close(Q.j.left_matrix(), [[0, 0, -1, 0], [0, 0, 0, 1], [1, 0, 0, 0], [0, -1, 0, 0]], 0)
    close(Q.k.left_matrix(), [[0, 0, 0, -1], [0, 0, -1, 0], [0, 1, 0, 0], [1, 0, 0, 0]], 0)


def test_i_j_k_square_to_minus_one_in_both_forms():
    i, j, k = Q.i, Q.j, Q.k
    minus_one = -Q.one
    for x in (i * i, j * j, k * k, i * j * k):
        assert x == minus_one
    I, J, K = i.left_matrix(), j.left_matrix(), k.left_matrix()
    for m in (I @ I, J @ J, K @ K, I @ J @ K):
        close(m, -np.eye(4), 0)


@pytest.mark.parametrize(
    "a, b, c",
    [("i", "j", "k"), ("j", "k", "i"), ("k", "i", "j")],
)
def test_multiplication_table(a, b, c):
    A, B, C = getattr(Q, a), getattr(Q, b), getattr(Q, c)
    assert A * B == C
    assert B * A == -C


# §9: qq* = 20.2469720 and q⁻¹ = q*/|q|² = (−0.15508492, −0.13424230, −0.07991318, 0.03052308)
def test_conjugate_and_inverse_of_the_notes():
    q = Q(-3.14, 2.718, 1.618, -0.618)
    close((q * q.conj()).wxyz, [20.246972, 0, 0, 0], 1e-12)
    close(q.norm2(), 20.246972, 1e-12)
    n2 = 3.14**2 + 2.718**2 + 1.618**2 + 0.618**2
    close(q.inv().wxyz, np.array([-3.14, -2.718, -1.618, 0.618]) / n2)
    close(q.inv().wxyz, [-0.15508492, -0.13424230, -0.07991318, 0.03052308], 5e-9)
    close((q * q.inv()).wxyz, [1, 0, 0, 0], 1e-15)
    # The notes' q*/|q| is not an inverse: it gives |q| = 4.4997, not 1.
    close((q * (q.conj() / q.norm())).w, math.sqrt(n2))
