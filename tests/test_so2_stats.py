"""2D statistics on Rotation2D: the circular mean, the closed-form alignment, and
slerp/angle_to, checked against angle arithmetic in NumPy and (alignment) against
scipy's 3D align_vectors on vectors in the z = 0 plane.
"""

from __future__ import annotations

import numpy as np
import pytest
import rotkit as rk
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation as SR

oracle = settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
angles = st.floats(-np.pi, np.pi, allow_nan=False)


def wrap(a):
    """Angles into (−π, π]."""
    return np.pi - np.mod(np.pi - np.asarray(a, dtype=np.float64), 2 * np.pi)


def ang_dist(a, b) -> float:
    return float(np.max(np.abs(wrap(np.asarray(a) - np.asarray(b)))))


# ------------------------------------------------------------------ mean


@oracle
@given(st.lists(angles, min_size=1, max_size=12), st.integers(0, 2**32 - 1))
def test_mean_is_the_angle_of_the_weighted_sum(th, seed):
    th = np.array(th)
    w = np.random.default_rng(seed).uniform(0, 2, size=len(th))
    s = np.sum(w * np.exp(1j * th))
    assume(abs(s) > 1e-6 * w.sum())
    m = rk.Rotation2D.from_angle(th).mean(weights=w)
    assert m.single
    assert ang_dist(m.as_angle(), np.angle(s)) < 1e-12


@oracle
@given(angles, st.floats(-np.pi / 2 + 1e-6, np.pi / 2 - 1e-6))
def test_mean_of_two_is_the_midpoint(a, d):
    """Equal weights, less than a half turn apart: the mean is half-way along the short arc."""
    m = rk.Rotation2D.from_angle([a - d, a + d]).mean()
    # |Σ z| = 2 cos d: near a half turn apart the mean is ill-conditioned, error ~ eps / cos d.
    assert ang_dist(m.as_angle(), a) < 1e-13 + 1e-15 / np.cos(d)


@oracle
@given(angles, st.lists(st.floats(0, 1.5), min_size=1, max_size=6))
def test_mean_of_a_symmetric_set_is_its_centre(c, ds):
    d = np.array(ds)
    th = np.concatenate([c + d, c - d])
    assert ang_dist(rk.Rotation2D.from_angle(th).mean().as_angle(), c) < 1e-12


@oracle
@given(angles, st.integers(1, 10))
def test_mean_of_a_repeated_rotation_is_itself(a, n):
    r = rk.Rotation2D.from_angle(np.full(n, a))
    assert ang_dist(r.mean().as_angle(), a) < 1e-15


def test_mean_agrees_with_the_3d_chordal_mean_about_one_axis():
    th = np.random.default_rng(0).uniform(-1, 1, 9)
    w = np.random.default_rng(1).uniform(0, 1, 9)
    m2 = rk.Rotation2D.from_angle(th).mean(weights=w).as_angle()
    m3 = SR.from_rotvec(np.outer(th, [0, 0, 1])).mean(weights=w).as_rotvec()
    # Not the same functional in general (3D averages quaternions, half angles), but
    # both are within the spread; on a symmetric set they agree exactly.
    assert abs(m3[2] - m2) < 0.1
    sym = np.array([0.3, -0.3, 1.0, -1.0]) + 0.5
    assert abs(rk.Rotation2D.from_angle(sym).mean().as_angle() - 0.5) < 1e-15
    assert abs(SR.from_rotvec(np.outer(sym, [0, 0, 1])).mean().as_rotvec()[2] - 0.5) < 1e-12


def test_mean_rejects_bad_input():
    r = rk.Rotation2D.from_angle([0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="non-negative"):
        r.mean(weights=[1, -1, 1])
    with pytest.raises(ValueError, match="not all be zero"):
        r.mean(weights=[0, 0, 0])
    with pytest.raises(ValueError, match="Expected `weights` to"):
        r.mean(weights=[1, 2])
    with pytest.raises(ValueError, match="not unique"):
        rk.Rotation2D.from_angle([0, np.pi]).mean()
    with pytest.raises(ValueError, match="empty"):
        rk.Rotation2D.from_angle(np.zeros(0)).mean()


# ------------------------------------------------------------------ slerp and angle_to


@oracle
@given(angles, angles, st.floats(0, 1))
def test_slerp_is_angle_arithmetic_on_the_short_arc(a, b, t):
    d = wrap(b - a)
    assume(abs(abs(d) - np.pi) > 1e-9)
    r = rk.Rotation2D.from_angle(a).slerp(rk.Rotation2D.from_angle(b), t)
    assert ang_dist(r.as_angle(), a + t * d) < 1e-13


@oracle
@given(angles, angles)
def test_angle_to_is_the_wrapped_difference(a, b):
    got = rk.Rotation2D.from_angle(a).angle_to(rk.Rotation2D.from_angle(b))
    assert abs(got - abs(wrap(b - a))) < 1e-13


# ------------------------------------------------------------------ align_vectors


@st.composite
def planar_pairs(draw):
    n = draw(st.integers(1, 10))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    b = rng.normal(size=(n, 2)) * rng.uniform(0.1, 5, size=(n, 1))
    th = rng.uniform(-np.pi, np.pi)
    c, s = np.cos(th), np.sin(th)
    noise = draw(st.sampled_from([0.0, 0.01, 0.5]))
    a = b @ np.array([[c, s], [-s, c]]) + noise * rng.normal(size=(n, 2))
    w = rng.uniform(0.1, 2, size=n)
    return a, b, w, th, noise


@oracle
@given(planar_pairs())
def test_align_vectors_matches_scipy_in_the_plane(abw):
    a, b, w, _, _ = abw
    assume(len(a) >= 2)
    # In 3D a half turn about an in-plane axis acts on the plane as a reflection, so
    # scipy's optimum leaves the plane when the best planar orthogonal map is a
    # reflection (det B < 0); compare where it is a rotation, well conditioned.
    b2 = (w[:, None] * a).T @ b
    assume(np.linalg.det(b2) > 1e-3 * np.sum(b2**2))
    z = np.zeros((len(a), 1))
    a3, b3 = np.hstack([a, z]), np.hstack([b, z])
    r, rssd = rk.Rotation2D.align_vectors(a, b, weights=w)
    r3, rssd3 = SR.align_vectors(a3, b3, weights=w)
    rv = r3.as_rotvec()
    assert abs(rv[0]) < 1e-9 and abs(rv[1]) < 1e-9
    assert ang_dist(r.as_angle(), rv[2]) < 1e-10
    assert abs(rssd**2 - rssd3**2) < 1e-10 * np.sum(w * np.sum(a**2 + b**2, axis=1))


@oracle
@given(planar_pairs())
def test_align_vectors_recovers_a_known_rotation(abw):
    a, b, w, th, noise = abw
    assume(noise == 0)
    r, rssd = rk.Rotation2D.align_vectors(a, b, weights=w)
    assert ang_dist(r.as_angle(), th) < 1e-12
    assert rssd < 1e-12 * np.sqrt(np.sum(w * np.sum(a**2, axis=1)))
    np.testing.assert_allclose(r.apply(b), a, atol=1e-12 * (1 + np.abs(a).max()))


def test_align_vectors_single_pair_and_infinite_weight():
    r, rssd = rk.Rotation2D.align_vectors([0, 2], [3, 0])
    assert abs(r.as_angle() - np.pi / 2) < 1e-15
    assert abs(rssd - 1.0) < 1e-15  # |(0,2) − (0,3)|
    r, rssd = rk.Rotation2D.align_vectors([[1, 0], [0, 5]], [[0, 1], [1, 1]], weights=[np.inf, 1])
    assert abs(r.as_angle() + np.pi / 2) < 1e-15  # the primary pair is aligned exactly
    assert abs(rssd - np.hypot(1 - 0, 5 + 1)) < 1e-14


@pytest.mark.parametrize(
    "a, b, w, match",
    [
        ([[0, 0], [0, 0]], [[1, 0], [0, 1]], None, "not uniquely defined"),
        ([[1, 0], [-1, 0]], [[1, 0], [1, 0]], None, "not uniquely defined"),
        ([[1, 0]], [[1, 0, 0]], None, "`b` to have shape"),
        ([[1, 0], [0, 1]], [[1, 0]], None, "same shapes"),
        ([[1, 0], [0, 1]], [[1, 0], [0, 1]], [1, -1], "negative"),
        ([[1, 0], [0, 1]], [[1, 0], [0, 1]], [np.inf, np.inf], "Only one infinite"),
        ([[1, 0], [0, np.inf]], [[1, 0], [0, 1]], None, "non-finite"),
    ],
)
def test_align_vectors_rejects_degenerate_input(a, b, w, match):
    with pytest.raises(ValueError, match=match):
        rk.Rotation2D.align_vectors(a, b, weights=w)
