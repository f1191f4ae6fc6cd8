"""Averaging, reduction and alignment: Rotation.mean, .reduce, .align_vectors.

scipy is the oracle on random inputs (hypothesis) to 1e-10; laws cover the mean of
a repeated rotation, sign invariance, recovery of a known rotation from noiseless
data, and the degenerate inputs that must raise.
"""

from __future__ import annotations

import numpy as np
import pytest
import rotkit as rk
from _oracle import quat_dist
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation as SR

TOL = 1e-10
oracle = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])




def eigengap(q, w) -> float:
    """Relative gap between the top two eigenvalues of Σ w q qᵀ (NumPy), the
    conditioning of the mean: error ≈ eps / gap."""
    k = np.einsum("i,ij,ik->jk", w, q, q)
    ev = np.linalg.eigvalsh(k)
    return (ev[-1] - ev[-2]) / ev[-1]


@st.composite
def rotation_sets(draw, max_n=12):
    n = draw(st.integers(1, max_n))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    spread = draw(st.sampled_from([1e-8, 0.1, 1.0, None]))
    if spread is None:
        q = rng.normal(size=(n, 4))
    else:
        q = (SR.random(rng=rng) * SR.from_rotvec(rng.normal(size=(n, 3)) * spread)).as_quat()
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    # Random signs: the mean must not care.
    q = q * rng.choice([-1.0, 1.0], size=(n, 1))
    w = rng.uniform(0, 3, size=n)
    return q, w


# ------------------------------------------------------------------ mean


@oracle
@given(rotation_sets(), st.booleans())
def test_mean_matches_scipy(qw, weighted):
    q, w = qw
    w = w if weighted else np.ones(len(q))
    assume(eigengap(q, w) > 1e-4)
    got = rk.Rotation.from_quat(q).mean(weights=w if weighted else None)
    want = SR.from_quat(q).mean(weights=w if weighted else None)
    assert got.single
    assert quat_dist(got.as_quat(), want.as_quat()) < TOL


@oracle
@given(rotation_sets(), st.integers(0, 2**32 - 1))
def test_mean_is_invariant_under_sign_flips(qw, seed):
    q, w = qw
    assume(eigengap(q, w) > 1e-4)
    flips = np.random.default_rng(seed).choice([-1.0, 1.0], size=(len(q), 1))
    a = rk.Rotation.from_quat(q).mean(weights=w)
    b = rk.Rotation.from_quat(q * flips).mean(weights=w)
    assert quat_dist(a.as_quat(), b.as_quat()) < 1e-13


@oracle
@given(st.integers(0, 2**32 - 1), st.integers(1, 20))
def test_mean_of_a_repeated_rotation_is_itself(seed, n):
    r = rk.Rotation.random(rng=seed)
    m = rk.Rotation.from_quat(np.tile(r.as_quat(), (n, 1))).mean()
    assert quat_dist(m.as_quat(), r.as_quat()) < 1e-15 * 8


def test_mean_with_a_doubled_weight_equals_a_repeated_member():
    r = rk.Rotation.random(3, rng=4)
    a = r.mean(weights=[1, 2, 1])
    b = rk.Rotation.concatenate([r, r[1]]).mean()
    assert quat_dist(a.as_quat(), b.as_quat()) < 1e-14


def test_mean_over_axes_matches_scipy():
    q = np.random.default_rng(0).normal(size=(3, 4, 5, 4))
    w = np.random.default_rng(1).uniform(0.5, 1, size=(3, 4, 5))
    for axis in (None, 0, 1, -1, (0, 2), (1, 2), ()):
        got = rk.Rotation.from_quat(q).mean(weights=w, axis=axis)
        want = SR.from_quat(q).mean(weights=w, axis=axis)
        assert got.shape == want.shape
        assert quat_dist(got.as_quat(), want.as_quat()) < TOL


@pytest.mark.parametrize(
    "weights, match",
    [
        ([1, -1, 1], "non-negative"),
        ([0, 0, 0], "not all be zero"),
        ([1, 2], "Expected `weights` to"),
        ([1, np.nan, 1], "NaN"),
    ],
)
def test_mean_rejects_bad_weights(weights, match):
    with pytest.raises(ValueError, match=match):
        rk.Rotation.random(3, rng=0).mean(weights=weights)


def test_mean_rejects_empty_and_warns_when_not_unique():
    with pytest.raises(ValueError, match="empty rotation set"):
        rk.Rotation.from_quat(np.zeros((0, 4))).mean()
    # Two half-turn-apart rotations, equal weights: every rotation on the arc between is a
    # mean. scipy returns one of them (here the identity) without a word; rotkit returns
    # the same one and warns (issue 17; tests/test_scipy_habits.py has the rest).
    with pytest.warns(RuntimeWarning, match="not unique"):
        m = rk.Rotation.from_rotvec([[0, 0, 0], [np.pi, 0, 0]]).mean()
    assert m.magnitude() == 0.0
    with pytest.raises(ValueError, match="out of bounds"):
        rk.Rotation.random(3, rng=0).mean(axis=1)
    with pytest.raises(ValueError, match="must be None, int, or tuple"):
        rk.Rotation.random(3, rng=0).mean(axis="0")


# ------------------------------------------------------------------ reduce


@oracle
@given(st.integers(0, 2**32 - 1), st.integers(1, 6), st.integers(1, 6), st.integers(1, 6))
def test_reduce_matches_scipy(seed, nl, nr, npp):
    rng = np.random.default_rng(seed)
    l, r, p = (rng.normal(size=(n, 4)) for n in (nl, nr, npp))
    got, li, ri = rk.Rotation.from_quat(p).reduce(rk.Rotation.from_quat(l), rk.Rotation.from_quat(r), return_indices=True)
    want, li2, ri2 = SR.from_quat(p).reduce(SR.from_quat(l), SR.from_quat(r), return_indices=True)
    np.testing.assert_array_equal(li, li2)
    np.testing.assert_array_equal(ri, ri2)
    assert quat_dist(got.as_quat(), want.as_quat()) < 1e-14


def test_reduce_by_a_group_gives_the_smallest_magnitude():
    g = SR.create_group("O")
    p = rk.Rotation.random(20, rng=3)
    red, li, ri = p.reduce(right=rk.Rotation.from_quat(g.as_quat()), return_indices=True)
    assert li is None
    want = SR.from_quat(p.as_quat()).reduce(right=g)
    np.testing.assert_allclose(red.magnitude(), want.magnitude(), atol=1e-14)
    mags = np.array([[(SR.from_quat(q) * gi).magnitude() for gi in g] for q in p.as_quat()])
    np.testing.assert_allclose(red.magnitude(), mags.min(axis=1), atol=1e-14)


def test_reduce_without_groups_returns_the_rotations():
    p = rk.Rotation.random(4, rng=0)
    red, li, ri = p.reduce(return_indices=True)
    assert li is None and ri is None
    np.testing.assert_array_equal(red.as_quat(), p.as_quat())
    with pytest.raises(TypeError, match="left must be a Rotation"):
        p.reduce(left=np.eye(4))


# ------------------------------------------------------------------ align_vectors


@st.composite
def vector_pairs(draw, min_n=2, max_n=10):
    n = draw(st.integers(min_n, max_n))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    b = rng.normal(size=(n, 3)) * rng.uniform(0.1, 10, size=(n, 1))
    noise = draw(st.sampled_from([0.0, 1e-3, 0.3, None]))
    if noise is None:
        a = rng.normal(size=(n, 3))  # unrelated sets
    else:
        a = SR.random(rng=rng).apply(b) + noise * rng.normal(size=(n, 3))
    w = rng.uniform(0.1, 3, size=n)
    return a, b, w


def well_posed(a, b, w) -> bool:
    """The optimum is unique and well conditioned (NumPy's SVD of B = Σ w a bᵀ)."""
    s = np.linalg.svd((w[:, None] * a).T @ b, compute_uv=False)
    d = np.sign(np.linalg.det((w[:, None] * a).T @ b))
    return (s[1] + d * s[2]) > 1e-3 * s[0]


@oracle
@given(vector_pairs(), st.booleans())
def test_align_vectors_matches_scipy(abw, weighted):
    a, b, w = abw
    w = w if weighted else np.ones(len(a))
    assume(well_posed(a, b, w))
    wt = w if weighted else None
    r, rssd, sens = rk.Rotation.align_vectors(a, b, weights=wt, return_sensitivity=True)
    r2, rssd2, sens2 = SR.align_vectors(a, b, weights=wt, return_sensitivity=True)
    assert quat_dist(r.as_quat(), r2.as_quat()) < TOL
    # Compared squared: scipy's rssd = sqrt(Σw(|a|²+|b|²) − 2Σs) carries ~sqrt(eps) of
    # noise near 0 (rotkit sums the residuals directly); the squares agree to eps·scale.
    scale = np.sum(w * np.sum(a**2 + b**2, axis=1))
    assert abs(rssd**2 - rssd2**2) < TOL * scale
    np.testing.assert_allclose(sens, sens2, rtol=TOL, atol=TOL * np.abs(sens2).max())


@oracle
@given(vector_pairs(), st.integers(0, 9))
def test_align_vectors_with_an_infinite_weight_matches_scipy(abw, k):
    a, b, w = abw
    w = w.copy()
    w[k % len(w)] = np.inf
    r, rssd = rk.Rotation.align_vectors(a, b, weights=w)
    r2, rssd2 = SR.align_vectors(a, b, weights=w)
    assert quat_dist(r.as_quat(), r2.as_quat()) < TOL
    assert abs(rssd - rssd2) < TOL * (1 + rssd2)
    p = k % len(w)
    # The primary pair is aligned exactly (in direction).
    ua, ub = a[p] / np.linalg.norm(a[p]), r.apply(b[p]) / np.linalg.norm(b[p])
    np.testing.assert_allclose(ub, ua, atol=1e-13)


@oracle
@given(vector_pairs(min_n=1, max_n=1))
def test_align_a_single_pair_gives_the_minimal_rotation(abw):
    a, b, _ = abw
    r, rssd = rk.Rotation.align_vectors(a[0], b[0])
    r2, rssd2 = SR.align_vectors(a[0], b[0])
    assert quat_dist(r.as_quat(), r2.as_quat()) < TOL
    ua, ub = a[0] / np.linalg.norm(a[0]), b[0] / np.linalg.norm(b[0])
    # Minimal: the angle is the angle between the vectors, about an axis normal to both.
    angle = np.arctan2(np.linalg.norm(np.cross(ub, ua)), ua @ ub)
    assert abs(r.magnitude() - angle) < 1e-13
    np.testing.assert_allclose(r.as_rotvec() @ ua, 0, atol=1e-13)
    np.testing.assert_allclose(r.apply(ub), ua, atol=1e-13)


@oracle
@given(st.integers(0, 2**32 - 1), st.integers(2, 30))
def test_align_vectors_recovers_a_known_rotation(seed, n):
    rng = np.random.default_rng(seed)
    c = SR.random(rng=rng)
    b = rng.normal(size=(n, 3))
    a = c.apply(b)
    assume(well_posed(a, b, np.ones(n)))
    r, rssd = rk.Rotation.align_vectors(a, b)
    assert quat_dist(r.as_quat(), c.as_quat()) < 1e-12
    assert rssd < 1e-12 * np.sqrt(n)


def test_align_vectors_handles_reflected_data():
    """When the best orthogonal map is a reflection, the rotation still minimizes
    (the determinant correction): compare with scipy on scipy's issue-10444 data."""
    x = np.array([[0.89299824, -0.44372674, 0.0752378], [0.60221789, -0.47564102, -0.6411702]])
    y = np.array([[0.02386536, -0.82176463, 0.5693271], [-0.27654929, -0.95191427, -0.1318321]])
    r, rssd = rk.Rotation.align_vectors(x, y)
    r2, rssd2 = SR.align_vectors(x, y)
    assert quat_dist(r.as_quat(), r2.as_quat()) < TOL
    a = np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1]])
    b = -a
    r, rssd = rk.Rotation.align_vectors(a, b[:, [1, 0, 2]])
    # b is a, reflected and permuted: a proper rotation maps it exactly, so rssd = 0.
    assert rssd < 1e-14
    np.testing.assert_allclose(r.apply(b[:, [1, 0, 2]]), a, atol=1e-14)


@pytest.mark.parametrize(
    "a, b, w, match",
    [
        ([[0, 0, 0], [0, 0, 0]], [[1, 0, 0], [0, 1, 0]], None, "not uniquely defined"),
        ([[1, 0, 0], [2, 0, 0]], [[0, 1, 0], [0, 3, 0]], None, "not uniquely defined"),
        ([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [1, 0, 0]], [0, 0], "not uniquely defined"),
        ([[0, 0, 0]], [[1, 2, 3]], None, "zero length primary"),
        ([[1, 2, 3], [4, 5, 6]], [[1, 2, 3], [0, 0, 0]], [1, np.inf], "zero length primary"),
        ([[1, 2, 3], [4, 5, 6]], [[1, 2, 3], [4, 5, 6]], [np.inf, np.inf], "Only one infinite"),
        ([[1, 2, 3], [4, 5, 6]], [[1, 2, 3], [4, 5, 6]], [1, -1], "negative"),
        ([[1, 2, 3], [4, 5, 6]], [[1, 2, 3], [4, 5, 6]], [1, 2, 3], "number of values"),
        ([[1, 2, 3], [4, 5, np.nan]], [[1, 2, 3], [4, 5, 6]], None, "non-finite"),
        ([1, 2, 3, 4], [1, 2, 3], None, "`a` to have shape"),
        ([[1, 2, 3], [4, 5, 6]], [[1, 2, 3]], None, "same shapes"),
    ],
)
def test_align_vectors_rejects_degenerate_input(a, b, w, match):
    with pytest.raises(ValueError, match=match):
        rk.Rotation.align_vectors(a, b, weights=w)


def test_align_vectors_sensitivity_needs_finite_weights_and_two_pairs():
    with pytest.raises(ValueError, match="Cannot return sensitivity"):
        rk.Rotation.align_vectors([1, 2, 3], [3, 2, 1], return_sensitivity=True)
    with pytest.raises(ValueError, match="Cannot return sensitivity"):
        rk.Rotation.align_vectors([[1, 2, 3], [0, 1, 0]], [[3, 2, 1], [1, 0, 0]], [np.inf, 1], return_sensitivity=True)


def test_align_vectors_keeps_float32_and_does_not_mutate():
    a = np.random.default_rng(0).normal(size=(4, 3)).astype(np.float32)
    b = a[:, [1, 2, 0]].copy()
    a0, b0 = a.copy(), b.copy()
    r, rssd = rk.Rotation.align_vectors(a, b)
    assert r.as_quat().dtype == np.float32
    np.testing.assert_array_equal(a, a0)
    np.testing.assert_array_equal(b, b0)
    r2, _ = SR.align_vectors(a.astype(np.float64), b.astype(np.float64))
    assert quat_dist(r.as_quat(), r2.as_quat()) < 1e-5
