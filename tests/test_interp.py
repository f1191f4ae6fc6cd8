"""Interpolation: rotkit.Slerp, RotationSpline, nlerp, squad and Rotation.slerp.

scipy's ``Slerp`` and ``RotationSpline`` are the oracle on random keyframes
(hypothesis) to 1e-10; the rest are laws: end points, the angle growing linearly
in t, squad through its keyframes, the spline's continuity. Rotations are compared
up to the sign of the quaternion with a plain NumPy distance.
"""

from __future__ import annotations

import numpy as np
import pytest
import rotkit as rk
from _oracle import quat_dist
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import RotationSpline as SRotationSpline
from scipy.spatial.transform import Slerp as SSlerp

TOL = 1e-10
oracle = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])




@st.composite
def keyframes(draw, min_n=2, max_n=8):
    """(times, quats): random or clustered keyframes at random increasing times."""
    n = draw(st.integers(min_n, max_n))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    kind = draw(st.sampled_from(["random", "small steps", "tiny steps"]))
    if kind == "random":
        q = rng.normal(size=(n, 4))
    else:
        scale = 0.3 if kind == "small steps" else 1e-6
        steps = SR.from_rotvec(rng.normal(size=(n, 3)) * scale)
        r = SR.random(rng=rng)
        qs = [r]
        for s in steps[1:]:
            qs.append(qs[-1] * s)
        q = SR.concatenate(qs).as_quat()
    dt = rng.uniform(0.2, 3.0, size=n - 1)
    t0 = rng.uniform(-5, 5)
    times = np.concatenate([[t0], t0 + np.cumsum(dt)])
    return times, q


def inside(times, rng, m=25):
    """Query times across the range, with every keyframe time and both ends."""
    return np.sort(np.concatenate([rng.uniform(times[0], times[-1], m), times]))


# ------------------------------------------------------------------ Slerp: scipy as oracle


@oracle
@given(keyframes(), st.integers(0, 2**32 - 1))
def test_slerp_matches_scipy(kf, seed):
    times, q = kf
    t = inside(times, np.random.default_rng(seed))
    got = rk.Slerp(times, rk.Rotation.from_quat(q))(t).as_quat()
    want = SSlerp(times, SR.from_quat(q))(t).as_quat()
    assert quat_dist(got, want) < TOL


def test_slerp_scalar_time_gives_single_rotation():
    s = rk.Slerp([0, 2], rk.Rotation.from_rotvec([[0, 0, 0], [0, 0, 1.0]]))
    r = s(0.5)
    assert r.single
    np.testing.assert_allclose(r.as_rotvec(), [0, 0, 0.25], atol=1e-15)


def test_slerp_attributes_as_scipy():
    q = np.random.default_rng(1).normal(size=(4, 4))
    mine, ref = rk.Slerp([0, 1, 3, 4], rk.Rotation.from_quat(q)), SSlerp([0, 1, 3, 4], SR.from_quat(q))
    np.testing.assert_array_equal(mine.times, ref.times)
    np.testing.assert_array_equal(mine.timedelta, ref.timedelta)
    assert len(mine.rotations) == 3
    np.testing.assert_allclose(mine.rotvecs, ref.rotvecs, atol=1e-14)


@pytest.mark.parametrize(
    "times, match",
    [
        ([0, 1, 1, 2], "strictly increasing"),  # duplicated
        ([0, 2, 1, 3], "strictly increasing"),  # unsorted
        ([0, 1, np.nan, 3], "finite"),
        ([0, 1, 2], "number of rotations to be equal"),
        ([[0, 1], [2, 3]], "1 dimensional"),
    ],
)
def test_slerp_rejects_bad_keyframe_times(times, match):
    with pytest.raises(ValueError, match=match):
        rk.Slerp(times, rk.Rotation.random(4, rng=0))


def test_slerp_rejects_too_few_keyframes_and_non_rotations():
    with pytest.raises(ValueError, match="at least 2 rotations"):
        rk.Slerp([0], rk.Rotation.random(1, rng=0))
    with pytest.raises(ValueError, match="at least 2 rotations"):
        rk.Slerp([0], rk.Rotation.random(rng=0))
    with pytest.raises(TypeError, match="`Rotation` instance"):
        rk.Slerp([0, 1], np.eye(4)[:2])


@pytest.mark.parametrize("t", [-0.1, 3.0000001, np.nan, [0.5, 4]])
def test_slerp_rejects_times_out_of_range(t):
    s = rk.Slerp([0, 1, 3], rk.Rotation.random(3, rng=0))
    with pytest.raises(ValueError, match="within the range"):
        s(t)


def test_slerp_rejects_2d_query_times():
    s = rk.Slerp([0, 1], rk.Rotation.random(2, rng=0))
    with pytest.raises(ValueError, match="at most 1-dimensional"):
        s([[0.5]])


def test_slerp_keeps_float32():
    q = np.random.default_rng(2).normal(size=(3, 4)).astype(np.float32)
    out = rk.Slerp([0, 1, 2], rk.Rotation.from_quat(q))([0.5, 1.5]).as_quat()
    assert out.dtype == np.float32
    want = SSlerp([0, 1, 2], SR.from_quat(q.astype(np.float64)))([0.5, 1.5]).as_quat()
    assert quat_dist(out, want) < 1e-6


# ------------------------------------------------------------------ RotationSpline: scipy as oracle


@oracle
@given(keyframes(), st.integers(0, 2**32 - 1), st.sampled_from([0, 1, 2]))
def test_rotation_spline_matches_scipy(kf, seed, order):
    times, q = kf
    rng = np.random.default_rng(seed)
    # scipy's spline extrapolates the end pieces; so do we.
    t = np.concatenate([inside(times, rng), times[0] - rng.uniform(0, 1, 2), times[-1] + rng.uniform(0, 1, 2)])
    got = rk.RotationSpline(times, rk.Rotation.from_quat(q))(t, order)
    want = SRotationSpline(times, SR.from_quat(q))(t, order)
    if order == 0:
        assert quat_dist(got.as_quat(), want.as_quat()) < TOL
    else:
        np.testing.assert_allclose(got, want, rtol=TOL, atol=TOL * (1 + np.abs(want).max()))


def test_rotation_spline_two_keyframes_is_constant_rate():
    rots = rk.Rotation.from_rotvec([[0, 0, 0], [0.1, -0.2, 0.3]])
    s = rk.RotationSpline([0, 10], rots)
    t = np.array([-1.0, 5.0, 12.0])
    np.testing.assert_allclose(s(t).as_rotvec(), np.outer(t / 10, [0.1, -0.2, 0.3]), atol=1e-15)
    np.testing.assert_allclose(s(t, 1), np.tile([0.01, -0.02, 0.03], (3, 1)), atol=1e-16)
    np.testing.assert_allclose(s(t, 2), 0, atol=1e-16)


@st.composite
def gentle_keyframes(draw):
    """Keyframes at most ~0.5 rad apart, where the spline's fixed-point solve converges."""
    n = draw(st.integers(3, 8))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    steps = SR.from_rotvec(rng.normal(size=(n, 3)) * 0.2)
    qs = [SR.random(rng=rng)]
    for s in steps[1:]:
        qs.append(qs[-1] * s)
    times = np.concatenate([[0.0], np.cumsum(rng.uniform(0.5, 2.0, size=n - 1))])
    return times, SR.concatenate(qs).as_quat()


@settings(max_examples=25, deadline=None)
@given(gentle_keyframes())
def test_rotation_spline_is_c2_at_keyframes(kf):
    """Angular rate and acceleration are continuous across interior keyframes (the
    pieces meet with the same value from both sides).

    Only for moderate steps between keyframes: the acceleration condition is solved,
    as scipy does, by at most 10 fixed-point sweeps, and for steps near π those have
    not converged (scipy's own spline then jumps by up to ~1e-2 rad/s² at keyframes;
    test_rotation_spline_matches_scipy covers those inputs)."""
    times, q = kf
    s = rk.RotationSpline(times, rk.Rotation.from_quat(q))
    h = 1e-7
    for k in times[1:-1]:
        left, right = s(k - h), s(k + h)
        assert quat_dist(left.as_quat(), right.as_quat()) < 1e-5
        a = np.abs(s(k - h, 2)).max() + 1
        np.testing.assert_allclose(s(k - h, 1), s(k + h, 1), atol=1e-5 * a)
        np.testing.assert_allclose(s(k - h, 2), s(k + h, 2), atol=1e-4 * a)


def test_rotation_spline_passes_through_keyframes():
    q = np.random.default_rng(3).normal(size=(6, 4))
    times = np.array([0, 0.5, 2, 2.5, 4, 7.0])
    out = rk.RotationSpline(times, rk.Rotation.from_quat(q))(times).as_quat()
    assert quat_dist(out, rk.Rotation.from_quat(q).as_quat()) < 1e-14


def test_rotation_spline_rejects_bad_input():
    r = rk.Rotation.random(5, rng=0)
    with pytest.raises(ValueError, match="strictly increasing"):
        rk.RotationSpline([0, 1, 3, 2, 4], r)
    with pytest.raises(ValueError, match="strictly increasing"):
        rk.RotationSpline([0, 1, 1, 2, 4], r)
    with pytest.raises(ValueError, match="number of rotations"):
        rk.RotationSpline([0, 1, 2], r)
    with pytest.raises(ValueError, match="1-dimensional"):
        rk.RotationSpline(np.arange(5.0).reshape(5, 1), r)
    with pytest.raises(ValueError, match="sequence of rotations"):
        rk.RotationSpline([0], rk.Rotation.random(rng=0))
    with pytest.raises(ValueError, match="at least 2 rotations"):
        rk.RotationSpline([0], rk.Rotation.random(1, rng=0))
    s = rk.RotationSpline(np.arange(5), r)
    for order in (-1, 3, 1.5, True):
        with pytest.raises(ValueError, match="`order` must be 0, 1 or 2"):
            s(1.0, order)
    with pytest.raises(ValueError, match="at most 1-dimensional"):
        s(np.ones((2, 2)))
    with pytest.raises(ValueError, match="finite"):
        s([1.0, np.nan])


# ------------------------------------------------------------------ elementwise slerp and nlerp: laws


@st.composite
def rot_pair(draw):
    seed = draw(st.integers(0, 2**32 - 1))
    q = np.random.default_rng(seed).normal(size=(2, 4))
    return rk.Rotation.from_quat(q[0]), rk.Rotation.from_quat(q[1])


@oracle
@given(rot_pair())
def test_slerp_end_points(pair):
    a, b = pair
    assert quat_dist(a.slerp(b, 0.0).as_quat(), a.as_quat()) < 1e-15
    assert quat_dist(a.slerp(b, 1.0).as_quat(), b.as_quat()) < 1e-15
    assert quat_dist(rk.nlerp(a, b, 0.0).as_quat(), a.as_quat()) < 1e-15
    assert quat_dist(rk.nlerp(a, b, 1.0).as_quat(), b.as_quat()) < 1e-15


@oracle
@given(rot_pair(), st.lists(st.floats(0, 1), min_size=1, max_size=8))
def test_slerp_angle_grows_linearly_in_t(pair, ts):
    a, b = pair
    t = np.array(ts)
    total = float(a.angle_to(b))
    np.testing.assert_allclose(a.angle_to(a.slerp(b, t)), t * total, atol=1e-13)
    np.testing.assert_allclose(a.slerp(b, t).angle_to(b), (1 - t) * total, atol=1e-13)


@oracle
@given(rot_pair(), st.floats(0, 1))
def test_nlerp_stays_on_the_short_arc(pair, t):
    """nlerp moves along the same geodesic as slerp: the angles to both ends add up."""
    a, b = pair
    x = rk.nlerp(a, b, t)
    assert abs(float(a.angle_to(x) + x.angle_to(b) - a.angle_to(b))) < 1e-13


def test_nlerp_broadcasts_and_checks_types():
    a = rk.Rotation.random(5, rng=0)
    b = rk.Rotation.random(rng=1)
    assert rk.nlerp(a, b, np.linspace(0, 1, 5)).shape == (5,)
    with pytest.raises(TypeError, match="b must be a Rotation"):
        rk.nlerp(a, np.eye(4), 0.5)


# ------------------------------------------------------------------ squad: laws


@settings(max_examples=30, deadline=None)
@given(keyframes())
def test_squad_passes_through_keyframes(kf):
    times, q = kf
    out = rk.squad(times, rk.Rotation.from_quat(q), times).as_quat()
    assert quat_dist(out, rk.Rotation.from_quat(q).as_quat()) < 1e-12


@settings(max_examples=30, deadline=None)
@given(keyframes(max_n=2), st.lists(st.floats(0, 1), min_size=1, max_size=6))
def test_squad_with_two_keyframes_is_slerp(kf, fr):
    times, q = kf
    t = times[0] + np.array(fr) * (times[1] - times[0])
    got = rk.squad(times, rk.Rotation.from_quat(q), t).as_quat()
    want = SSlerp(times, SR.from_quat(q))(t).as_quat()
    assert quat_dist(got, want) < 1e-12


def test_squad_angular_rate_is_continuous_at_keyframes():
    """Shoemake's control points make the tangent continuous: the one-sided rotation
    rates at an interior keyframe agree (equal segment lengths, as squad assumes)."""
    rots = rk.Rotation.from_rotvec([[0, 0, 0], [0.4, 0.1, 0], [0.5, 0.7, 0.2], [0.1, 0.9, 0.8]])
    times = np.array([0.0, 1.0, 2.0, 3.0])
    h = 1e-6
    for k in times[1:-1]:
        r = rk.squad(times, rots, [k - h, k, k + h])
        left = (r[0].inv() * r[1]).as_rotvec() / h
        right = (r[1].inv() * r[2]).as_rotvec() / h
        np.testing.assert_allclose(left, right, atol=1e-5)


def test_squad_rejects_bad_times():
    r = rk.Rotation.random(3, rng=0)
    with pytest.raises(ValueError, match="strictly increasing"):
        rk.squad([0, 2, 1], r, 0.5)
    with pytest.raises(ValueError, match="within the range"):
        rk.squad([0, 1, 2], r, 2.5)


# ------------------------------------------------------------------ no mutated inputs


def test_interpolators_do_not_mutate_inputs():
    q = np.random.default_rng(5).normal(size=(4, 4))
    r = rk.Rotation.from_quat(q)
    before = r.as_quat()
    times = np.array([0.0, 1, 2, 3])
    t_before = times.copy()
    rk.Slerp(times, r)(1.5)
    rk.RotationSpline(times, r)(1.5, 2)
    rk.squad(times, r, 1.5)
    np.testing.assert_array_equal(r.as_quat(), before)
    np.testing.assert_array_equal(times, t_before)
