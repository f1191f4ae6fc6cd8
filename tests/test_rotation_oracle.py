"""rotkit.Rotation against scipy.spatial.transform.Rotation as the oracle (hypothesis).

Every conversion both ways, apply, compose, inv, pow, magnitude, approx_equal, on
random and adversarial rotations: angles of 1e-12 and π − 1e-9, exact half turns,
middle Euler angles within 1e-9 of gimbal lock, non-orthogonal matrices. float64
results agree with scipy to 1e-12. Rotations are compared up to the sign of the
quaternion (q and −q are the same rotation) with a plain NumPy distance, so the
comparison does not go through rotkit.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import rotkit as rk
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation as SR

TOL = 1e-12
settings.register_profile("oracle", max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("oracle")

AXES = "xyz"
TAIT_BRYAN = ["".join(p) for p in itertools.permutations(AXES)]
PROPER = [a + b + a for a in AXES for b in AXES if a != b]
SEQS = [s for base in TAIT_BRYAN + PROPER for s in (base, base.upper())]
assert len(SEQS) == 24


def quat_dist(a, b) -> float:
    """max over the batch of min(|a − b|, |a + b|) (the double cover), in NumPy."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    d = np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))
    return float(np.max(d)) if d.size else 0.0


def wrap(a):
    """Angles into (−π, π]."""
    return np.pi - np.mod(np.pi - np.asarray(a), 2 * np.pi)


# ------------------------------------------------------------------ strategies
unit = st.floats(-1, 1, allow_nan=False)


@st.composite
def axis(draw):
    v = np.array([draw(unit), draw(unit), draw(unit)])
    n = np.linalg.norm(v)
    if n < 1e-3:
        v, n = np.array([0.0, 0.0, 1.0]), 1.0
    return v / n


@st.composite
def quats(draw):
    """Unit quaternions, scalar last: generic, tiny angles, near and exactly π, identity."""
    kind = draw(st.sampled_from(["generic", "generic", "tiny", "near_pi", "pi", "identity", "axis_pi"]))
    if kind == "generic":
        q = np.array([draw(unit) for _ in range(4)])
        if np.linalg.norm(q) < 1e-3:
            q = np.array([0.1, -0.2, 0.3, 0.9])
        return q / np.linalg.norm(q)
    if kind == "identity":
        return np.array([0.0, 0.0, 0.0, draw(st.sampled_from([1.0, -1.0]))])
    if kind == "axis_pi":
        q = np.zeros(4)
        q[draw(st.integers(0, 2))] = draw(st.sampled_from([1.0, -1.0]))
        return q
    n = draw(axis())
    angle = {"tiny": 1e-12, "near_pi": np.pi - 1e-9, "pi": np.pi}[kind] * draw(st.sampled_from([1.0, -1.0]))
    return np.append(np.sin(angle / 2) * n, np.cos(angle / 2))


def quat_batches(max_n=4):
    return st.lists(quats(), min_size=1, max_size=max_n).map(np.array)


vectors = st.lists(st.tuples(unit, unit, unit), min_size=1, max_size=4).map(lambda v: 3 * np.array(v))


# ------------------------------------------------------------------ quaternions
@given(quat_batches(), st.booleans(), st.booleans())
def test_from_quat_as_quat_match_scipy(q, scalar_first, canonical):
    raw = q * 2.5  # not unit: both normalize
    if scalar_first:
        raw = np.roll(raw, 1, axis=-1)
    got = rk.Rotation.from_quat(raw, scalar_first=scalar_first).as_quat(canonical=canonical, scalar_first=scalar_first)
    want = SR.from_quat(raw, scalar_first=scalar_first).as_quat(canonical=canonical, scalar_first=scalar_first)
    np.testing.assert_allclose(got, want, rtol=0, atol=TOL)


def test_canonical_ties_match_scipy():
    # w = 0 (and x = 0, y = 0): the sign is decided by the first non-zero of x, y, z.
    q = np.array([[0, 0, -1, 0], [0, -1, 0, 0], [-1, 0, 0, 0], [0, -0.6, 0.8, 0], [0.0, -0.6, -0.8, 0.0], [0, 0, 0, -1]])
    np.testing.assert_array_equal(rk.Rotation.from_quat(q).as_quat(canonical=True), SR.from_quat(q).as_quat(canonical=True))


# ------------------------------------------------------------------ matrices
@given(quat_batches())
def test_as_matrix_matches_scipy(q):
    np.testing.assert_allclose(rk.Rotation.from_quat(q).as_matrix(), SR.from_quat(q).as_matrix(), rtol=0, atol=TOL)


@given(quat_batches())
def test_from_matrix_matches_scipy(q):
    m = SR.from_quat(q).as_matrix()
    assert quat_dist(rk.Rotation.from_matrix(m).as_quat(), SR.from_matrix(m).as_quat()) < TOL


@given(quat_batches(), st.sampled_from([1e-9, 1e-6, 1e-3, 0.1, 0.4]), st.integers(0, 2**32 - 1))
def test_from_matrix_non_orthogonal_matches_scipy(q, scale, seed):
    # Both project to the nearest rotation (the orthogonal polar factor) first.
    m = SR.from_quat(q).as_matrix() + scale * np.random.default_rng(seed).normal(size=(len(q), 3, 3))
    m = m[np.linalg.det(m) > 0.05]
    if len(m):
        assert quat_dist(rk.Rotation.from_matrix(m).as_quat(), SR.from_matrix(m).as_quat()) < TOL


# ------------------------------------------------------------------ rotation vectors
@given(quat_batches(), st.booleans())
def test_as_rotvec_matches_scipy(q, degrees):
    got = rk.Rotation.from_quat(q).as_rotvec(degrees=degrees)
    want = SR.from_quat(q).as_rotvec(degrees=degrees)
    scale = 180 / np.pi if degrees else 1.0
    half_turn = np.isclose(np.linalg.norm(want, axis=-1), np.pi * scale, rtol=0, atol=1e-6 * scale)
    # At exactly π, n π and −n π are the same rotation; the sign is free.
    diff = np.where(half_turn[:, None], np.minimum(np.abs(got - want), np.abs(got + want)), np.abs(got - want))
    assert diff.max() <= TOL * scale


@given(st.lists(st.tuples(unit, unit, unit), min_size=1, max_size=4), st.sampled_from([1e-12, 1.0, np.pi - 1e-9, np.pi, 5.0]), st.booleans())
def test_from_rotvec_matches_scipy(dirs, angle, degrees):
    v = np.array(dirs)
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    v = np.where(n > 1e-3, v / np.where(n > 1e-3, n, 1), [1.0, 0, 0]) * angle
    if degrees:
        v = np.rad2deg(v)
    got = rk.Rotation.from_rotvec(v, degrees=degrees).as_quat()
    want = SR.from_rotvec(v, degrees=degrees).as_quat()
    np.testing.assert_allclose(got, want, rtol=0, atol=TOL)


def test_rotvec_exactly_pi():
    for v in np.pi * np.eye(3):
        np.testing.assert_allclose(rk.Rotation.from_rotvec(v).as_quat(), SR.from_rotvec(v).as_quat(), rtol=0, atol=1e-16)
        back = rk.Rotation.from_rotvec(v).as_rotvec()
        assert abs(np.linalg.norm(back) - np.pi) < 1e-15
        assert min(np.abs(back - v).max(), np.abs(back + v).max()) < 1e-15


# ------------------------------------------------------------------ MRPs
@given(quat_batches())
def test_mrp_match_scipy(q):
    got, want = rk.Rotation.from_quat(q).as_mrp(), SR.from_quat(q).as_mrp()
    half_turn = np.isclose(np.linalg.norm(want, axis=-1), 1.0, rtol=0, atol=1e-9)
    diff = np.where(half_turn[:, None], np.minimum(np.abs(got - want), np.abs(got + want)), np.abs(got - want))
    assert diff.max() <= TOL
    assert quat_dist(rk.Rotation.from_mrp(want).as_quat(), SR.from_mrp(want).as_quat()) < TOL


# ------------------------------------------------------------------ Euler angles
@st.composite
def euler_angles(draw, seq):
    """Angles for ``seq``; the middle one sometimes within 1e-9 of (or at) gimbal lock."""
    first, last = draw(st.floats(-np.pi, np.pi)), draw(st.floats(-np.pi, np.pi))
    proper = seq[0].lower() == seq[2].lower()
    locks = [0.0, np.pi] if proper else [-np.pi / 2, np.pi / 2]
    kind = draw(st.sampled_from(["free", "free", "near", "at"]))
    if kind == "free":
        mid = draw(st.floats(0.01, np.pi - 0.01)) if proper else draw(st.floats(-np.pi / 2 + 0.01, np.pi / 2 - 0.01))
    else:
        lock = draw(st.sampled_from(locks))
        off = 0.0 if kind == "at" else draw(st.sampled_from([1e-9, 5e-10, 1e-10]))
        mid = lock + off if lock in (0.0, -np.pi / 2) else lock - off
    return np.array([first, mid, last]), kind


@pytest.mark.parametrize("seq", SEQS)
@given(data=st.data())
def test_from_euler_matches_scipy(seq, data):
    angles, _ = data.draw(euler_angles(seq))
    assert quat_dist(rk.Rotation.from_euler(seq, angles).as_quat(), SR.from_euler(seq, angles).as_quat()) < TOL
    deg = np.rad2deg(angles)
    assert quat_dist(rk.Rotation.from_euler(seq, deg, degrees=True).as_quat(), SR.from_euler(seq, deg, degrees=True).as_quat()) < TOL


@pytest.mark.parametrize("seq", SEQS)
@given(data=st.data())
def test_as_euler_matches_scipy(seq, data):
    angles, kind = data.draw(euler_angles(seq))
    q = SR.from_euler(seq, angles).as_quat()
    got = rk.Rotation.from_quat(q).as_euler(seq, suppress_warnings=True)
    # Whatever the case, the angles must give back the rotation (through scipy).
    assert quat_dist(SR.from_euler(seq, got).as_quat(), q) < TOL
    proper = seq[0].lower() == seq[2].lower()
    lo, hi = (0, np.pi) if proper else (-np.pi / 2, np.pi / 2)
    assert lo - 1e-15 <= got[1] <= hi + 1e-15 and np.all(np.abs(got) <= np.pi + 1e-15)
    if kind == "free":
        # Away from the lock the triple is unique (up to the ±π wrap): equal to scipy's.
        want = SR.from_quat(q).as_euler(seq)
        assert np.abs(wrap(got - want)).max() < TOL


@pytest.mark.parametrize("seq", SEQS)
def test_as_euler_at_lock_warns_and_zeroes_third_angle(seq):
    proper = seq[0].lower() == seq[2].lower()
    for mid in ([0.0, np.pi] if proper else [-np.pi / 2, np.pi / 2]):
        r = rk.Rotation.from_euler(seq, [0.4, mid, -0.3])
        with pytest.warns(rk.GimbalLockWarning, match="Gimbal lock"):
            got = r.as_euler(seq)
        assert got[2] == 0.0
        assert quat_dist(SR.from_euler(seq, got).as_quat(), r.as_quat()) < TOL


@pytest.mark.parametrize("seq", ["xyz", "ZXZ", "X", "yz", "XY"])
def test_from_euler_fewer_axes_matches_scipy(seq):
    a = np.random.default_rng(0).uniform(-3, 3, size=(5, len(seq)))
    np.testing.assert_allclose(rk.Rotation.from_euler(seq, a).as_quat(), SR.from_euler(seq, a).as_quat(), rtol=0, atol=TOL)


# ------------------------------------------------------------------ Davenport
@st.composite
def davenport_axes(draw):
    """Three unit axes, each orthogonal to the next, the first and last at any angle."""
    r = SR.from_quat(draw(quats())).as_matrix()
    lam = draw(st.floats(0.05, np.pi - 0.05))
    a0 = r[0]
    a1 = r[1]
    a2 = np.cos(lam) * a0 + np.sin(lam) * r[2]
    return np.array([a0, a1, a2])


@given(davenport_axes(), st.sampled_from(["e", "i", "extrinsic", "intrinsic"]), st.lists(st.floats(-np.pi, np.pi), min_size=3, max_size=3))
def test_davenport_match_scipy(axes, order, angles):
    angles = np.array(angles)
    got = rk.Rotation.from_davenport(axes, order, angles)
    assert quat_dist(got.as_quat(), SR.from_davenport(axes, order, angles).as_quat()) < TOL
    back = got.as_davenport(axes, order, suppress_warnings=True)
    assert quat_dist(SR.from_davenport(axes, order, back).as_quat(), got.as_quat()) < TOL
    want = SR.from_quat(got.as_quat()).as_davenport(axes, order, suppress_warnings=True)
    # Away from the lock the angles are unique: equal to scipy's.
    lam = np.arccos(np.clip(axes[0] @ axes[2], -1, 1))
    if not _near_lock_davenport(back, lam):
        assert np.abs(wrap(back - want)).max() < 1e-10


def _near_lock_davenport(ang, lam) -> bool:
    # scipy's middle angle is θ − λ with θ ∈ [0, π], locked at θ = 0 or π; when the
    # axes make λ negative both flip sign (θ = λ − middle), so check both readings.
    return any(min(abs(theta), abs(theta - np.pi)) < 1e-3 for theta in (ang[1] + lam, lam - ang[1]))


# ------------------------------------------------------------------ apply
@given(quat_batches(), vectors, st.booleans())
def test_apply_matches_scipy(q, v, inverse):
    r, s = rk.Rotation.from_quat(q), SR.from_quat(q)
    # one rotation to N vectors, N rotations to one vector, N to N
    np.testing.assert_allclose(r[0].apply(v, inverse=inverse), s[0].apply(v, inverse=inverse), rtol=0, atol=TOL)
    np.testing.assert_allclose(r.apply(v[0], inverse=inverse), s.apply(v[0], inverse=inverse), rtol=0, atol=TOL)
    vv = np.resize(v, (len(q), 3))
    np.testing.assert_allclose(r.apply(vv, inverse=inverse), s.apply(vv, inverse=inverse), rtol=0, atol=TOL)
    np.testing.assert_allclose(r[0].apply(v[0], inverse=inverse), s[0].apply(v[0], inverse=inverse), rtol=0, atol=TOL)


# ------------------------------------------------------------------ group operations
@given(quat_batches(), quat_batches())
def test_compose_and_inv_match_scipy(p, q):
    n = min(len(p), len(q))
    p, q = p[:n], q[:n]
    rp, rq, sp, sq = rk.Rotation.from_quat(p), rk.Rotation.from_quat(q), SR.from_quat(p), SR.from_quat(q)
    assert quat_dist((rp * rq).as_quat(), (sp * sq).as_quat()) < TOL
    assert quat_dist((rp[0] * rq).as_quat(), (sp[0] * sq).as_quat()) < TOL
    assert quat_dist((rp * rq[0]).as_quat(), (sp * sq[0]).as_quat()) < TOL
    assert quat_dist(rp.inv().as_quat(), sp.inv().as_quat()) < TOL


@given(quat_batches(), st.one_of(st.sampled_from([-3, -2, -1, 0, 1, 2, 3, 0.5, -0.5]), st.floats(-4, 4)))
def test_pow_matches_scipy(q, n):
    assert quat_dist((rk.Rotation.from_quat(q) ** n).as_quat(), (SR.from_quat(q) ** n).as_quat()) < 1e-11


@given(quat_batches())
def test_magnitude_matches_scipy(q):
    np.testing.assert_allclose(rk.Rotation.from_quat(q).magnitude(), SR.from_quat(q).magnitude(), rtol=0, atol=TOL)


@given(quat_batches(), st.sampled_from([1e-9, 1e-6, 1e-3, 0.5, 3.0]), st.booleans())
def test_approx_equal_matches_scipy(q, size, degrees):
    p = SR.from_quat(q) * SR.from_rotvec([size, 0, 0])
    atol = 1e-4 if not degrees else np.rad2deg(1e-4)
    got = rk.Rotation.from_quat(q).approx_equal(rk.Rotation.from_quat(p.as_quat()), atol=atol, degrees=degrees)
    want = SR.from_quat(q).approx_equal(p, atol=atol, degrees=degrees)
    np.testing.assert_array_equal(got, want)


# ------------------------------------------------------------------ round trips, f32 and f64
ROUND_TRIPS = {
    "quat": (lambda r: r.as_quat(), lambda a: rk.Rotation.from_quat(a)),
    "quat_scalar_first": (lambda r: r.as_quat(scalar_first=True), lambda a: rk.Rotation.from_quat(a, scalar_first=True)),
    "matrix": (lambda r: r.as_matrix(), rk.Rotation.from_matrix),
    "rotvec": (lambda r: r.as_rotvec(), rk.Rotation.from_rotvec),
    "rotvec_degrees": (lambda r: r.as_rotvec(degrees=True), lambda a: rk.Rotation.from_rotvec(a, degrees=True)),
    "mrp": (lambda r: r.as_mrp(), rk.Rotation.from_mrp),
    **{
        f"euler_{s}": (
            (lambda s: lambda r: r.as_euler(s, suppress_warnings=True))(s),  # noqa: B023 (bound by the call)
            (lambda s: lambda a: rk.Rotation.from_euler(s, a))(s),  # noqa: B023
        )
        for s in SEQS
    },
    "davenport": (
        lambda r: r.as_davenport(np.eye(3)[[2, 0, 2]], "extrinsic", suppress_warnings=True),
        # axes in the angles' dtype: mixed float32/float64 operands compute in float64
        lambda a: rk.Rotation.from_davenport(np.eye(3, dtype=a.dtype)[[2, 0, 2]], "extrinsic", a),
    ),
}


@pytest.mark.parametrize("dtype, tol", [(np.float64, 1e-12), (np.float32, 2e-6)])
@pytest.mark.parametrize("rep", sorted(ROUND_TRIPS))
@settings(max_examples=25)  # 62 parametrizations; the adversarial kinds are drawn often enough
@given(q=quat_batches())
def test_round_trip(rep, dtype, tol, q):
    to, back = ROUND_TRIPS[rep]
    r = rk.Rotation.from_quat(q.astype(dtype))
    a = to(r)
    assert a.dtype == dtype
    r2 = back(a)
    assert r2.as_quat().dtype == dtype
    assert quat_dist(r2.as_quat(), r.as_quat()) < tol


# ------------------------------------------------------------------ batches of any shape, dtype kept
SHAPES = [(), (1,), (3,), (2, 3), (2, 1, 3)]


@pytest.mark.parametrize("shape", SHAPES)
@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_batches_of_any_shape_keep_dtype(shape, dtype):
    rng = np.random.default_rng(7)
    q = rng.normal(size=shape + (4,)).astype(dtype)
    r, s = rk.Rotation.from_quat(q), SR.from_quat(q.astype(np.float64))
    assert r.single == (shape == ())
    tol = TOL if dtype == np.float64 else 1e-5
    v = rng.normal(size=shape + (3,)).astype(dtype)
    outs = {
        "as_quat": (r.as_quat(), s.as_quat()),
        "as_matrix": (r.as_matrix(), s.as_matrix()),
        "as_rotvec": (r.as_rotvec(), s.as_rotvec()),
        "as_mrp": (r.as_mrp(), s.as_mrp()),
        "as_euler": (r.as_euler("zyx"), s.as_euler("zyx")),
        "apply": (r.apply(v), s.apply(v.astype(np.float64))),
        "magnitude": (r.magnitude(), s.magnitude()),
        "compose": ((r * r).as_quat(), (s * s).as_quat()),
        "inv": (r.inv().as_quat(), s.inv().as_quat()),
        "pow": ((r**0.3).as_quat(), (s**0.3).as_quat()),
    }
    for name, (got, want) in outs.items():
        assert np.shape(got) == np.shape(want), name
        assert np.asarray(got).dtype == dtype, name
        if name in ("compose", "inv", "pow"):
            assert quat_dist(got, want) < tol, name
        else:
            np.testing.assert_allclose(got, want, rtol=0, atol=tol * 10, err_msg=name)
    for ctor, arr in [
        (rk.Rotation.from_rotvec, s.as_rotvec()),
        (rk.Rotation.from_mrp, s.as_mrp()),
        (rk.Rotation.from_matrix, s.as_matrix()),
        (lambda a: rk.Rotation.from_euler("XYZ", a), s.as_euler("XYZ")),
    ]:
        got = ctor(arr.astype(dtype))
        assert got.as_quat().shape == shape + (4,) and got.as_quat().dtype == dtype
        assert quat_dist(got.as_quat(), s.as_quat()) < tol
