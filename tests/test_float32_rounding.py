"""float32 rotations: computed in float64 and rounded once.

The oracle is numpy's longdouble (the x87 80-bit format on x86-64: a 64-bit
significand, 11 bits past float64), computing the exact formulas from the float32
inputs; on platforms where longdouble is float64 the bound below still holds to within
float64 rounding, which is 2^-29 of a float32 ulp.
"""

from __future__ import annotations

import numpy as np
import pytest
import rotkit as rk
from rotkit import _rotkit as _rk

LD = np.longdouble


def unit32(n, seed):
    q = np.random.default_rng(seed).normal(size=(n, 4))
    return (q / np.linalg.norm(q, axis=1, keepdims=True)).astype(np.float32)


def rounded_once(got, exact, scale):
    """Whether every component is within half a float32 ulp of the exact value, plus the
    float64 arithmetic's error (a few 2^-53 of the result's scale: for components
    near zero that can exceed half of their own tiny ulp)."""
    half_ulp = np.spacing(np.abs(exact.astype(np.float32))).astype(LD) / 2
    err = np.abs(got.astype(LD) - exact)
    bad = err > half_ulp + 8 * LD(2.0) ** -53 * scale
    return not bad.any(), (err / (2 * half_ulp)).max()


def hamilton(a, b):
    """xyzw Hamilton product, in the arrays' dtype."""
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack([
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ], axis=-1)


def normalized(q):
    q = q.astype(LD)
    return q / np.sqrt((q * q).sum(axis=-1, keepdims=True))


def turned(q, v):
    """R(q) v for xyzw q, through the rotation matrix of the normalized q."""
    x, y, z, w = np.moveaxis(normalized(q), -1, 0)
    m = np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], -2)
    return np.einsum("nij,nj->ni", m, v.astype(LD))


def matrix(q):
    x, y, z, w = np.moveaxis(normalized(q), -1, 0)
    return np.stack([
        1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
        2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
        2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
    ], -1)


def test_float32_readers_round_once_from_the_quaternion_given():
    """A float32 unit quaternion (unit to its rounding) is the rotation the user means:
    rotkit keeps it as given, so what it reads back is rounded once from that exact
    rotation. Normalizing and storing it again in float32 would move the rotation by up
    to half an ulp per component, and the matrix would then be off by up to 0.7 ulp.
    ``as_quat`` returns the normalized quaternion, rounded once (scipy's value)."""
    q = unit32(20_000, 1)
    r = rk.Rotation.from_quat(q)
    np.testing.assert_array_equal(r._quat, q)
    ok, worst = rounded_once(r.as_matrix().reshape(-1, 9), matrix(q), 1.0)
    assert ok, f"as_matrix {worst:.3g} ulp"
    ok, worst = rounded_once(r.as_quat(), normalized(q), 1.0)
    assert ok, f"as_quat {worst:.3g} ulp"
    assert not np.array_equal(r.as_quat(), q)  # some rows do differ from the input
    # As given, the quaternion is within |q_i| eps/2 of the unit one (rounding's bound).
    eps = np.finfo(np.float32).eps
    assert (np.abs(q.astype(LD) - normalized(q)) <= np.abs(q.astype(LD)) * eps / 2 * (1 + 1e-3)).all()
    # A quaternion that is not unit is normalized, as before.
    one = rk.Rotation.from_quat(np.array([1, 2, 3, 4], np.float32)).as_quat()
    np.testing.assert_allclose(one, np.array([1, 2, 3, 4]) / np.sqrt(30), rtol=0, atol=6e-8)


@pytest.mark.parametrize("n", [7, 5000, 70_001])  # the scalar tail, serial and split runs
def test_float32_compose_is_rounded_once_from_the_exact_product(n):
    a, b = unit32(n, 2), unit32(n, 3)
    got = (rk.Rotation.from_quat(a) * rk.Rotation.from_quat(b)).as_quat()
    assert got.dtype == np.float32
    exact = hamilton(normalized(a), normalized(b))
    exact *= np.sign((exact * got.astype(LD)).sum(axis=1, keepdims=True))
    ok, worst = rounded_once(got, exact, 1.0)
    assert ok, f"{worst:.3g} ulp"


@pytest.mark.parametrize("n", [7, 5000, 70_001])
@pytest.mark.parametrize("inverse", [False, True])
def test_float32_apply_is_rounded_once_from_the_exact_turn(n, inverse):
    q = unit32(n, 4)
    v = (np.random.default_rng(5).normal(size=(n, 3)) * 10).astype(np.float32)
    got = rk.Rotation.from_quat(q).apply(v, inverse=inverse)
    assert got.dtype == np.float32
    qq = q.copy()
    if inverse:
        qq[:, :3] *= -1
    exact = turned(qq, v)
    ok, worst = rounded_once(got, exact, np.linalg.norm(v.astype(LD), axis=1, keepdims=True))
    assert ok, f"{worst:.3g} ulp"


def test_float32_kernels_agree_with_the_bindings_on_broadcast_and_split_sizes():
    """The equal-length AVX2 path and the broadcast (portable) path give the same rotation."""
    a, b = unit32(9, 6), unit32(1, 7)
    bb = np.repeat(b, 9, axis=0)
    np.testing.assert_allclose(_rk.so3_compose(a, b), _rk.so3_compose(a, bb), rtol=0, atol=1.2e-7)
