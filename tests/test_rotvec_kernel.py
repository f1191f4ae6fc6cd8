"""The from_rotvec series (rotkit::so3::rotvec::from_rotvec_series over rotkit::lanes::half_angle_sincos) against mpmath and scipy.

For angles up to π the kernel evaluates sin(θ/2)/θ and cos(θ/2) as series in |v|²
(no libm call); beyond π it hands the vector to the core's sin/cos form. These tests
hold it to what its notes claim: per component within 0.8 eps of the exact quaternion
at random and 1.0 eps near π, and never worse than scipy on the same vectors; float32
input rounded once from f64; the long-vector path, the half turn, tiny angles, and the
first non-finite vector's error, on both sides of the threads' threshold.
"""
import mpmath
import numpy as np
import pytest
import rotkit as rk
from rotkit import _rotkit as _rk
from scipy.spatial.transform import Rotation as S

mpmath.mp.dps = 40
N = 1500
EPS64 = np.finfo(np.float64).eps


def exact(v):
    x, y, z = (mpmath.mpf(float(c)) for c in v)
    t = mpmath.sqrt(x * x + y * y + z * z)
    if t == 0:
        return [mpmath.mpf(0)] * 3 + [mpmath.mpf(1)]
    s = mpmath.sin(t / 2) / t
    return [x * s, y * s, z * s, mpmath.cos(t / 2)]


def max_err(q, v, eps):
    """Largest absolute component error, up to sign, in units of eps."""
    worst = 0.0
    for qq, vv in zip(q, v):
        ref = exact(vv)
        d1 = max(abs(mpmath.mpf(float(a)) - b) for a, b in zip(qq, ref))
        d2 = max(abs(mpmath.mpf(float(a)) + b) for a, b in zip(qq, ref))
        worst = max(worst, float(min(d1, d2)) / eps)
    return worst


def vectors(kind, n=N, seed=0):
    g = np.random.default_rng(seed)
    ax = g.standard_normal((n, 3))
    ax /= np.linalg.norm(ax, axis=1, keepdims=True)
    theta = {
        "random": g.uniform(0, np.pi, n),
        "small": 10 ** g.uniform(-15, -3, n),
        "near pi": np.pi - 10 ** g.uniform(-12, -3, n),
    }[kind]
    return ax * theta[:, None]


@pytest.mark.parametrize("kind,bound", [("random", 0.8), ("small", 0.5), ("near pi", 1.0)])
def test_from_rotvec_against_mpmath_and_no_worse_than_scipy(kind, bound):
    v = vectors(kind)
    ours = max_err(rk.Rotation.from_rotvec(v).as_quat(), v, EPS64)
    theirs = max_err(S.from_rotvec(v).as_quat(), v, EPS64)
    assert ours <= bound, (kind, ours)
    assert ours <= theirs + 1e-9, (kind, ours, theirs)


def test_float32_is_the_f64_result_rounded_once():
    v = vectors("random", 2000, 3).astype(np.float32)
    got = rk.Rotation.from_rotvec(v).as_quat()
    assert got.dtype == np.float32
    # Within 0.5 ulp of float32 of the exact quaternion, plus the f64 error (< 1e-15).
    err = max_err(got, v.astype(np.float64), np.finfo(np.float32).eps)
    assert err <= 0.5 + 1e-7, err


def test_closed_forms_and_the_half_turn():
    # A quarter turn about each axis: sin(π/4) and cos(π/4).
    h = np.sqrt(0.5)
    for k in range(3):
        v = np.zeros(3)
        v[k] = np.pi / 2
        q = rk.Rotation.from_rotvec(v).as_quat()
        want = np.zeros(4)
        want[k], want[3] = h, h
        assert np.max(np.abs(q - want)) <= EPS64
        # The half turn: the axis, and w = cos(fl(π)/2) = 6.1e-17 to an absolute 0.1 eps
        # (the series is accurate in absolute terms; the angle it implies, 2 atan2(1, w),
        # is then within 1e-17 rad).
        v[k] = np.pi
        q = rk.Rotation.from_rotvec(v).as_quat()
        assert abs(q[k] - 1) <= EPS64 and abs(q[3] - float(mpmath.cos(mpmath.mpf(np.pi) / 2))) <= 0.1 * EPS64
    # Zero and subnormal vectors: the identity and v/2.
    np.testing.assert_array_equal(rk.Rotation.from_rotvec(np.zeros(3)).as_quat(), [0, 0, 0, 1])
    tiny = np.array([5e-324, -1e-310, 3e-200])
    np.testing.assert_array_equal(rk.Rotation.from_rotvec(tiny).as_quat(), np.r_[tiny / 2, 1.0])


@pytest.mark.parametrize("n", [7, _rk.PAR_MIN + 5, 200_003])
def test_long_vectors_mixed_in_take_the_general_form(n):
    """Every fourth vector is longer than π (up to 1e4 rad): the same rotation as scipy
    (which reduces the angle with libm), in one batch with short ones, on one and two
    threads."""
    g = np.random.default_rng(n)
    v = vectors("random", n, n)
    long_ = g.standard_normal((n, 3))
    long_ *= (np.pi + g.uniform(0, 1e4, n) / np.linalg.norm(long_, axis=1))[:, None]
    v[::4] = long_[::4]
    got = rk.Rotation.from_rotvec(v).as_quat()
    want = S.from_rotvec(v).as_quat()
    d = np.abs(np.einsum("ij,ij->i", got, want))
    # Long angles: libm and the core agree to the angle's own rounding (θ·eps).
    assert np.all(np.abs(d - 1) <= 1e-12)
    np.testing.assert_allclose(np.linalg.norm(got, axis=1), 1, rtol=0, atol=4 * EPS64)
    prev = rk.get_num_threads()
    try:
        rk.set_num_threads(1)
        one = rk.Rotation.from_rotvec(v).as_quat()
    finally:
        rk.set_num_threads(prev)
    np.testing.assert_array_equal(got, one)


@pytest.mark.parametrize("n", [3, _rk.PAR_MIN + 5, 200_003])
def test_the_first_non_finite_vector_is_reported(n):
    v = vectors("random", n, 1)
    v[n - 1, 0] = np.inf
    v[n // 2, 2] = np.nan
    with pytest.raises(ValueError, match=rf"rotvec\[{n // 2}\]"):
        rk.Rotation.from_rotvec(v)
    assert np.isnan(v[n // 2, 2])  # input untouched
