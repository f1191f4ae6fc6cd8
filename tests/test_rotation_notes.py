"""The notes' worked examples of §10–§12 (3D rotations), against ERRATA.md's corrected
values, computed both with the quaternion algebra (q v q*) and with Rotation."""

import math

import numpy as np
import pytest
import rotkit as rk
from hypothesis import given, settings
from hypothesis import strategies as st

Q = rk.Quaternion
R = rk.Rotation
D = math.radians


def close(a, b, tol=1e-8):
    np.testing.assert_allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), rtol=0, atol=tol)


def e_half(angle_deg, n):
    """The notes' e^{(θ/2) n} = cos(θ/2) + sin(θ/2)(n₁i + n₂j + n₃k) (ERRATA: the half angle)."""
    h = D(angle_deg) / 2
    return Q(math.cos(h), *(math.sin(h) * np.asarray(n, dtype=float)))


N_X, N_Y, N_Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)


def pure(v):
    return Q(0.0, *v)


# ------------------------------------------------------------------ §10
Q10 = (0.18071281, 0.60670195, -0.18071281, -0.75272738)  # ERRATA (the notes print .15 + .6i − .2j − .76k)


def test_s10_euler_zyx_68_122_248_to_quaternion_by_the_product():
    q = e_half(68, N_Z) * e_half(122, N_Y) * e_half(248, N_X)
    close(q.wxyz, Q10)


def test_s10_euler_zyx_68_122_248_to_quaternion_by_from_euler():
    r = R.from_euler("ZYX", [68, 122, 248], degrees=True)
    close(r.as_quat(scalar_first=True), Q10)
    close(r.as_quaternion().wxyz, Q10)


# ------------------------------------------------------------------ §11 #1
V1 = (-2.0, 7.0, 2.0)
V1_TURNED = (-0.24651367, 7.0, 2.81766411)


def test_s11_1_turn_40_degrees_about_y_by_q_v_qconj():
    q = e_half(40, N_Y)
    qv = q * pure(V1)
    close(qv.wxyz, (-2.3941410, -1.1953450, 6.5778484, 2.5634255), 1e-7)  # the notes' intermediate product
    out = qv * q.conj()
    close(out.w, 0.0, 1e-15)
    close(out.vector, V1_TURNED)


def test_s11_1_turn_40_degrees_about_y_by_rotation_apply():
    close(R.from_rotvec(np.array(N_Y) * D(40)).apply(V1), V1_TURNED)
    close(R.from_euler("y", 40, degrees=True).apply(V1), V1_TURNED)
    close(e_half(40, N_Y).to_rotation().apply(V1), V1_TURNED)


# ------------------------------------------------------------------ §11 #2
V2 = (2.0, -1.0, 2.0)
V2_TURNED = (1.66937164, 2.14326368, 1.27264257)
Q_ROT2 = (0.61303744, 0.23035401, 0.19328996, 0.73058957)


def test_s11_2_100_about_z_then_35_about_y_by_q_v_qconj():
    q = e_half(35, N_Y) * e_half(100, N_Z)  # first z, then y: the later turn multiplies on the left
    close(q.wxyz, Q_ROT2)
    qv = q * pure(V2)
    close(qv.wxyz, (-1.7285972, 2.3432444, 0.3874337, 0.6091410), 1e-7)  # the notes' intermediate product
    out = qv * q.conj()
    close(out.w, 0.0, 1e-15)
    close(out.vector, V2_TURNED)


def test_s11_2_100_about_z_then_35_about_y_by_rotation():
    first = R.from_euler("z", 100, degrees=True)
    then = R.from_euler("y", 35, degrees=True)
    close(then.apply(first.apply(V2)), V2_TURNED)
    both = then * first
    close(both.as_quat(scalar_first=True), Q_ROT2)
    close(both.apply(V2), V2_TURNED)
    close(R.from_euler("zy", [100, 35], degrees=True).apply(V2), V2_TURNED)  # extrinsic z then y


# ------------------------------------------------------------------ §12
def notes_s12_angles(q):
    """The notes' §12 formula: roll φ, pitch θ, yaw ψ of the z'y'x' sequence, written out here."""
    w, x, y, z = q
    phi = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    s = 2 * (w * y - x * z)
    theta = -math.pi / 2 + 2 * math.atan2(math.sqrt(1 + s), math.sqrt(1 - s))
    psi = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return phi, theta, psi


def test_s12_the_s10_quaternion_gives_68_58_minus_112():
    q = np.array(Q10) / np.linalg.norm(Q10)
    close(np.degrees(notes_s12_angles(q)), (68.0, 58.0, -112.0), 1e-5)
    r = R.from_euler("ZYX", [68, 122, 248], degrees=True)
    close(r.as_euler("ZYX", degrees=True)[::-1], (68.0, 58.0, -112.0), 1e-10)


@settings(max_examples=200, deadline=None)
@given(
    st.floats(-math.pi, math.pi),
    st.floats(-math.pi / 2 + 1e-3, math.pi / 2 - 1e-3),
    st.floats(-math.pi, math.pi),
)
def test_s12_formula_equals_as_euler_zyx_reversed_away_from_lock(yaw, pitch, roll):
    r = R.from_euler("ZYX", [yaw, pitch, roll])
    got = r.as_euler("ZYX")[::-1]
    want = np.array(notes_s12_angles(r.as_quat(scalar_first=True)))
    d = np.pi - np.mod(np.pi - (got - want), 2 * np.pi)  # equal up to the ±π wrap
    assert np.abs(d).max() < 1e-7  # the notes' sqrt form loses ~√eps near the lock


# ------------------------------------------------------------------ quaternion → matrix (missing in the notes)
def matrix_of(q):
    """Rotation matrix of a unit quaternion w + xi + yj + zk (docs/conventions.md):
    the matrix of v ↦ q v q*."""
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


@pytest.mark.parametrize(
    "q", [Q10, Q_ROT2, (math.cos(D(20)), 0, math.sin(D(20)), 0), (0.5, 0.5, 0.5, 0.5), (0.0, 0.0, 0.0, 1.0)]
)
def test_quaternion_to_matrix_formula_equals_q_v_qconj(q):
    q = np.array(q) / np.linalg.norm(q)
    m = matrix_of(q)
    qq = Q(*q)
    for v in np.eye(3).tolist() + [list(V1), list(V2)]:
        close(m @ v, (qq * pure(v) * qq.conj()).vector, 1e-14)
    close(R.from_quat(q, scalar_first=True).as_matrix(), m, 1e-15)
    close(qq.to_rotation().as_matrix(), m, 1e-15)


# ------------------------------------------------------------------ the extras of DESIGN.md
def test_as_quaternion_and_to_rotation_round_trip():
    r = R.from_euler("ZYX", [[68, 122, 248], [10, 20, 30]], degrees=True)
    q = r.as_quaternion()
    assert isinstance(q, Q) and q.shape == (2,)
    close(q.wxyz, r.as_quat(scalar_first=True), 0)
    close(q.to_rotation().as_quat(), r.as_quat(), 4e-16)  # renormalized: within an ulp or two
    with pytest.raises(ValueError, match="zero norm"):
        Q(0, 0, 0, 0).to_rotation()


def test_scipy_interop():
    from scipy.spatial.transform import Rotation as SR

    s = SR.from_euler("ZYX", [68, 122, 248], degrees=True)
    r = R.from_scipy(s)
    close(r.as_quat(), s.as_quat(), 4e-16)  # renormalized: within an ulp or two
    back = r.to_scipy()
    assert isinstance(back, SR)
    close(back.as_quat(), s.as_quat(), 4e-16)


def test_slerp_and_angle_to():
    a = R.identity()
    b = R.from_rotvec([0, 0, D(90)])
    close(a.slerp(b, 0.5).as_rotvec(), [0, 0, D(45)], 1e-15)
    close(a.slerp(b, [0.0, 1.0]).as_quat(), [a.as_quat(), b.as_quat()], 1e-15)
    close(a.angle_to(b), D(90), 1e-15)
    close(R.from_rotvec([1e-12, 0, 0]).angle_to(a), 1e-12, 1e-27)


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_apply_and_as_matrix_into_out(dtype):
    r = R.from_quat(np.random.default_rng(1).normal(size=(5, 4)).astype(dtype))
    v = np.random.default_rng(2).normal(size=(5, 3)).astype(dtype)
    out = np.empty((5, 3), dtype=dtype)
    assert r.apply(v, out=out) is out
    close(out, r.apply(v), 0)
    m = np.empty((5, 3, 3), dtype=dtype)
    assert r.as_matrix(out=m) is m
    close(m, r.as_matrix(), 0)
    with pytest.raises(ValueError, match=r"out must be a writeable C-contiguous array of shape \(5, 3\)"):
        r.apply(v, out=np.empty((4, 3), dtype=dtype))
