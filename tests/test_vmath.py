"""The core's atan2 (rotkit::lanes::atan2, behind as_euler and slerp) against mpmath.

The Euler kernels call it instead of libm's: it must stay within 0.7 ulp (the bound
its module notes derive: 0.5 for the last rounding, up to 0.15 for the tail t³P(t²),
0.03 for the fit) and be correctly rounded nearly everywhere, in every octant, at the
breakpoint of its reduction, and at the special values C's atan2 defines.
"""
import math

import mpmath
import numpy as np
import pytest
from rotkit import _rotkit as _rk

mpmath.mp.dps = 40
N = 4000


def fast(y, x):
    return _rk._atan2(np.stack([np.asarray(y, float), np.asarray(x, float)], 1)).ravel()


def ulp_errors(y, x):
    got = fast(y, x)
    err = np.empty(len(got))
    for k, (yk, xk) in enumerate(zip(y, x)):
        exact = mpmath.atan2(mpmath.mpf(float(yk)), mpmath.mpf(float(xk)))
        err[k] = float(abs(mpmath.mpf(float(got[k])) - exact) / np.spacing(abs(float(exact))))
    return err


def _sets():
    g = np.random.default_rng(20261213)
    s = lambda: np.where(g.random(N) < 0.5, -1.0, 1.0)  # noqa: E731
    x = g.uniform(0.05, 1, N)
    t8 = math.tan(math.pi / 8)
    return {
        "uniform": (g.uniform(-1, 1, N), g.uniform(-1, 1, N)),
        "near the breakpoint tan(pi/8)": (s() * x * t8 * (1 + g.uniform(-1e-6, 1e-6, N)), s() * x),
        "near the breakpoint, swapped": (s() * x, s() * x * t8 * (1 + g.uniform(-1e-6, 1e-6, N))),
        "near the diagonals": (s() * x * (1 + g.uniform(-1e-9, 1e-9, N)), s() * x),
        "near the axes": (s() * x * 10.0 ** g.uniform(-17, -3, N), s() * x),
        "magnitudes 1e-30 to 1e30": (s() * 10.0 ** g.uniform(-30, 30, N), s() * 10.0 ** g.uniform(-30, 30, N)),
    }


SETS = _sets()


@pytest.mark.parametrize("name", list(SETS))
def test_within_0_7_ulp_and_nearly_always_correctly_rounded(name):
    y, x = SETS[name]
    err = ulp_errors(y, x)
    assert err.max() <= 0.7, f"{name}: {err.max():.4f} ulp at y={y[err.argmax()]!r}, x={x[err.argmax()]!r}"
    assert np.mean(err > 0.5) <= 0.05, f"{name}: {np.mean(err > 0.5):.2%} not correctly rounded"


def test_agrees_with_libm_in_every_octant():
    # Angles all around the circle, including the octant boundaries.
    th = np.linspace(-math.pi, math.pi, 4097)
    y, x = np.sin(th), np.cos(th)
    got = fast(y, x)
    want = np.arctan2(y, x)
    assert np.all(np.abs(got - want) <= np.spacing(np.abs(want)) + 1e-300)


def test_special_values_follow_c():
    pi = math.pi
    cases = [
        (0.0, 0.0, 0.0), (-0.0, 0.0, -0.0), (0.0, -0.0, pi), (-0.0, -0.0, -pi),
        (0.0, 1.0, 0.0), (-0.0, 1.0, -0.0), (0.0, -1.0, pi), (-0.0, -1.0, -pi),
        (1.0, 0.0, pi / 2), (-1.0, 0.0, -pi / 2), (1.0, -0.0, pi / 2), (-1.0, -0.0, -pi / 2),
        (1.0, 1.0, pi / 4), (-1.0, -1.0, -3 * pi / 4), (1.0, -1.0, 3 * pi / 4),
        (1e300, 1e-300, pi / 2), (1e-300, -1e300, pi), (5e-324, 1.0, 5e-324),
    ]
    y, x, want = (np.array(c) for c in zip(*cases))
    got = fast(y, x)
    for yk, xk, g, w in zip(y, x, got, want):
        assert g == w and math.copysign(1, g) == math.copysign(1, w), f"atan2({yk!r}, {xk!r}) = {g!r}, want {w!r}"


def test_outside_the_domain_is_an_error_not_nan():
    # 1/d overflows for a subnormal d: the function's domain ends at 2^-1022.
    with pytest.raises(ValueError, match=r"yx\[1\].*2\^-1022"):
        fast([1.0, 1e-310], [1.0, 2e-310])
    with pytest.raises(ValueError, match=r"yx\[0\]"):
        fast([math.inf], [1.0])
    # The smallest normal magnitudes are inside it.
    assert fast([2.3e-308, -3e-308], [-2.3e-308, 1e-320]).tolist() == [math.atan2(2.3e-308, -2.3e-308), math.atan2(-3e-308, 1e-320)]


# The middle angle of a Tait–Bryan sequence is atan2(y, x) − π/2 with y ≥ 0, taken in
# one rounding (atan2 then a subtraction rounded twice: up to 1.9 eps against 1.2 in the
# as_euler middle angle). Its bound is the same 0.7 ulp, of the difference.


def upper(y, x, offset):
    yx = np.stack([np.asarray(y, float), np.asarray(x, float)], 1)
    return _rk._atan2(yx, upper=offset).ravel()


@pytest.mark.parametrize("name", list(SETS))
def test_upper_less_half_pi_within_0_7_ulp(name):
    y, x = SETS[name]
    y = np.abs(y)
    got = upper(y, x, True)
    err = np.empty(len(got))
    for k, (yk, xk) in enumerate(zip(y, x)):
        # atan2(y, x) − π/2 = −atan(x/y) for y > 0, with no cancellation at 40 digits.
        yk, xk = mpmath.mpf(float(yk)), mpmath.mpf(float(xk))
        exact = -mpmath.atan(xk / yk) if yk > 0 else mpmath.atan2(yk, xk) - mpmath.pi / 2
        err[k] = float(abs(mpmath.mpf(float(got[k])) - exact) / np.spacing(abs(float(exact))))
    assert err.max() <= 0.7, f"{name}: {err.max():.4f} ulp at y={y[err.argmax()]!r}, x={x[err.argmax()]!r}"


def test_upper_near_its_zero_keeps_relative_accuracy():
    # x tiny against y: atan2 − π/2 = −atan(x/y), which a subtraction after atan2 would
    # round to an ulp of π/2 (2.2e-16), whatever its size.
    g = np.random.default_rng(5)
    y = g.uniform(0.5, 1, 500)
    x = np.where(g.random(500) < 0.5, -1, 1) * y * 10.0 ** g.uniform(-15, -2, 500)
    got = upper(y, x, True)
    want = np.array([float(-mpmath.atan(mpmath.mpf(float(a)) / mpmath.mpf(float(b)))) for a, b in zip(x, y)])
    assert np.all(np.abs(got - want) <= np.spacing(np.abs(want)))


def test_upper_without_offset_is_atan2_and_the_edges_are_exact():
    y, x = SETS["uniform"]
    y = np.abs(y)
    assert np.array_equal(upper(y, x, False), fast(y, x))
    pi = math.pi
    got = upper([0.0, 1.0, 0.0, 1.0, -0.0], [1.0, 0.0, -1.0, 1.0, 1.0], True)
    assert got.tolist() == [-pi / 2, 0.0, pi / 2, -pi / 4, -pi / 2]


def test_upper_rejects_negative_y():
    with pytest.raises(ValueError, match=r"yx\[1\].*y must be >= 0"):
        upper([1.0, -1e-300], [1.0, 1.0], True)
