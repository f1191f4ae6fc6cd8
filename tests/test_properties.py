"""Property tests over arbitrary input (hypothesis): any floats (NaN, ±inf, huge, tiny,
subnormal), any batch shape, any dtype.

Laws:
- every constructor either raises the documented exception (TypeError for a non-real
  dtype, ValueError for a bad shape or a non-finite, zero or improper input; see
  docs/errors.md) or returns finite rotations;
- unit norm is kept within 4 eps after every operation;
- round trips through every representation give the same rotation back.
"""

from __future__ import annotations

import numpy as np
import pytest
import rotkit as rk
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
SEQS = [s for b in ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"] for s in (b, b.lower())]
REAL = [np.float64, np.float32]
OTHER = [np.int64, np.int32, np.complex128, np.bool_]
DOCUMENTED = (ValueError, TypeError)


def eps(dt):
    return float(np.finfo(dt).eps)


def batch_shapes():
    return hnp.array_shapes(min_dims=0, max_dims=2, min_side=0, max_side=4)


def arrays(last, dtypes=REAL + OTHER, finite=False):
    """Arrays of shape batch + last with any values (finite ones if asked)."""

    @st.composite
    def build(draw):
        dt = np.dtype(draw(st.sampled_from(dtypes)))
        shape = draw(batch_shapes()) + last
        if dt.kind == "f":
            elems = st.floats(width=dt.itemsize * 8, allow_nan=not finite, allow_infinity=not finite, allow_subnormal=True)
        else:
            elems = None
        return draw(hnp.arrays(dt, shape, elements=elems))

    return build()


def unit_quats(dtypes=REAL):
    """Finite unit quaternions (batches of them), from arbitrary finite non-zero input."""

    @st.composite
    def build(draw):
        dt = np.dtype(draw(st.sampled_from(dtypes)))
        shape = draw(hnp.array_shapes(min_dims=0, max_dims=1, min_side=1, max_side=4)) + (4,)
        q = draw(hnp.arrays(dt, shape, elements=st.floats(-1e3, 1e3, width=dt.itemsize * 8)))
        assume(np.all(np.abs(q).max(axis=-1) > 1e-3))
        return rk.Rotation.from_quat(q)

    return build()


def assert_unit(q, what):
    q = np.asarray(q)
    assert np.all(np.isfinite(q)), f"{what}: non-finite {q}"
    n = np.sqrt(np.sum(q.astype(np.longdouble) ** 2, axis=-1))
    err = np.max(np.abs(n - 1), initial=0) / eps(q.dtype)
    assert err <= 4, f"{what}: |norm - 1| = {err} eps"


def assert_same_rotation(a: rk.Rotation, b: rk.Rotation, k: float, what: str):
    qa, qb = a.as_quat().astype(np.float64), b.as_quat().astype(np.float64)
    d = np.minimum(np.abs(qa - qb).max(axis=-1, initial=0), np.abs(qa + qb).max(axis=-1, initial=0))
    tol = k * eps(a.as_quat().dtype)
    assert np.all(d <= tol), f"{what}: {d.max() / eps(a.as_quat().dtype)} eps off"


def _construct(fn, x):
    """Documented exception or a finite unit rotation of the right shape and dtype."""
    before = np.array(x, copy=True)
    try:
        r = fn(x)
    except DOCUMENTED:
        return None
    finally:
        assert np.array_equal(before, x, equal_nan=True), "input mutated"
    assert x.dtype.kind in "fiu", f"{x.dtype} input accepted"
    assert r.as_quat().dtype == (np.float32 if x.dtype == np.float32 else np.float64)
    assert_unit(r.as_quat(), fn.__name__)
    return r


@SETTINGS
@given(arrays((4,)))
def test_from_quat_raises_or_gives_unit(x):
    r = _construct(rk.Rotation.from_quat, x)
    if r is not None:
        assert r.shape == x.shape[:-1]
    elif x.dtype.kind in "fiu" and x.size and np.all(np.isfinite(x)) and np.all(np.any(x != 0, axis=-1)):
        pytest.fail(f"finite non-zero quaternions rejected: {x!r}")


@SETTINGS
@given(arrays((3,)))
def test_from_rotvec_raises_or_gives_unit(x):
    r = _construct(rk.Rotation.from_rotvec, x)
    if r is None and x.dtype.kind in "fiu" and np.all(np.isfinite(x)):
        pytest.fail(f"finite rotation vectors rejected: {x!r}")


@SETTINGS
@given(arrays((3,)))
def test_from_mrp_raises_or_gives_unit(x):
    r = _construct(rk.Rotation.from_mrp, x)
    if r is None and x.dtype.kind in "fiu" and np.all(np.isfinite(x)):
        pytest.fail(f"finite MRPs rejected: {x!r}")


@SETTINGS
@given(arrays((3, 3)))
def test_from_matrix_raises_or_gives_unit(x):
    _construct(rk.Rotation.from_matrix, x)


@SETTINGS
@given(st.sampled_from(SEQS), arrays((3,)))
def test_from_euler_raises_or_gives_unit(seq, x):
    r = _construct(lambda a: rk.Rotation.from_euler(seq, a), x)
    if r is None and x.dtype.kind in "fiu" and np.all(np.isfinite(x)):
        pytest.fail(f"finite angles rejected for {seq}: {x!r}")


@SETTINGS
@given(arrays((4,)))
def test_quaternion_normalized_raises_or_gives_unit(x):
    try:
        q = rk.Quaternion.from_wxyz(x).normalized()
    except DOCUMENTED:
        return
    assert_unit(q.wxyz, "normalized")


@SETTINGS
@given(arrays((), dtypes=REAL + [np.complex128, np.complex64]))
def test_rotation2d_from_complex_or_angle_raises_or_gives_unit(x):
    for fn in (rk.Rotation2D.from_complex, rk.Rotation2D.from_angle):
        try:
            r = fn(x)
        except DOCUMENTED:
            continue
        z = np.asarray(r.as_complex())
        assert_unit(np.stack([z.real, z.imag], axis=-1), fn.__name__)


@SETTINGS
@given(unit_quats(), unit_quats(), st.floats(-10, 10), st.floats(0, 1))
def test_operations_keep_unit_norm(a, b, t, s):
    dt = a.as_quat().dtype
    b = rk.Rotation.from_quat(b.as_quat().astype(dt))
    assume(a.shape == b.shape or a.single or b.single)
    for what, r in [
        ("compose", a * b),
        ("inv", a.inv()),
        ("pow", a**t),
        ("slerp", a.slerp(b, s)),
        ("from_matrix(as_matrix)", rk.Rotation.from_matrix(a.as_matrix())),
        ("from_rotvec(as_rotvec)", rk.Rotation.from_rotvec(a.as_rotvec())),
        ("from_mrp(as_mrp)", rk.Rotation.from_mrp(a.as_mrp())),
        ("canonical", rk.Rotation.from_quat(a.as_quat(canonical=True))),
    ]:
        assert_unit(r.as_quat(), what)
    v = np.ones(a.shape + (3,), dtype=dt)
    w = a.apply(v)
    assert np.all(np.isfinite(w))
    n = np.linalg.norm(w.astype(np.float64), axis=-1)
    assert np.all(np.abs(n - np.sqrt(3)) <= 8 * eps(dt) * np.sqrt(3)), "apply changed a length"


@SETTINGS
@given(unit_quats(), st.sampled_from(SEQS))
def test_round_trips_give_the_same_rotation(r, seq):
    assert_same_rotation(r, rk.Rotation.from_matrix(r.as_matrix()), 8, "matrix")
    assert_same_rotation(r, rk.Rotation.from_rotvec(r.as_rotvec()), 8, "rotvec")
    assert_same_rotation(r, rk.Rotation.from_mrp(r.as_mrp()), 8, "mrp")
    assert_same_rotation(r, rk.Rotation.from_euler(seq, r.as_euler(seq, suppress_warnings=True)), 8, f"euler {seq}")
    assert_same_rotation(r, rk.Rotation.from_quat(r.as_quat(scalar_first=True), scalar_first=True), 2, "quat")
    assert_same_rotation(r, r.inv().inv(), 0, "inv inv")
    assert_same_rotation(r, r * r.inv() * r, 8, "r r^-1 r")
