"""Bad input to rotkit.Rotation raises the RotkitError subclass (a ValueError) for the
kind of problem, naming the argument, what was expected and what came in (and the index
of the first bad element of a batch, none for a single input); no input is ever mutated."""

import numpy as np
import pytest
import rotkit as rk

R = rk.Rotation


# ------------------------------------------------------------------ quaternions
@pytest.mark.parametrize("ctor", [R.from_quat, R], ids=["from_quat", "Rotation"])
@pytest.mark.parametrize(
    "quat, at, cls, match",
    [
        ([0.0, 0, 0, 0], "quat", rk.ZeroNormError, "zero norm"),
        ([[0.0, 0, 0, 1], [0, 0, 0, 0]], r"quat\[1\]", rk.ZeroNormError, "zero norm"),
        ([[0.0, 0, 0, 0]], r"quat\[0\]", rk.ZeroNormError, "zero norm"),
        ([np.nan, 0, 0, 1], "quat", rk.NonFiniteError, "non-finite"),
        ([[0.0, 0, 0, 1], [0, np.inf, 0, 1]], r"quat\[1\]", rk.NonFiniteError, "non-finite"),
    ],
)
def test_from_quat_rejects_zero_and_non_finite(ctor, quat, at, cls, match):
    with pytest.raises(cls, match=rf"^{at}: .*{match}"):
        ctor(quat)


@pytest.mark.parametrize("shape", [(3,), (2, 5), (4, 3)])
def test_from_quat_rejects_wrong_shapes(shape):
    with pytest.raises(rk.ShapeError, match=rf"`quat`.*\(\.\.\., 4\).*{shape[-1]}"):
        R.from_quat(np.ones(shape))


# ------------------------------------------------------------------ matrices
@pytest.mark.parametrize("shape", [(3,), (2, 5), (3, 4), (2, 3, 4), (4, 3)])
def test_from_matrix_rejects_wrong_shapes(shape):
    with pytest.raises(rk.ShapeError, match=r"`matrix`.*\(\.\.\., 3, 3\), got " + rf"\({shape[0]},"):
        R.from_matrix(np.ones(shape))


@pytest.mark.parametrize(
    "m, what",
    [
        (np.diag([-1.0, 1, 1]), "reflection"),
        (np.diag([1.0, 1, -1]), "reflection"),
        (-np.eye(3), "reflection"),
        (np.diag([0.0, 1, 1]), "singular"),
        (np.zeros((3, 3)), "singular"),
        (np.array([[1.0, 2, 3], [2, 4, 6], [0, 0, 1]]), "singular"),
    ],
)
def test_from_matrix_rejects_reflections_and_singular(m, what):
    # A single matrix is named without an index, a batch's by the first bad one.
    with pytest.raises(rk.NotARotationError, match=r"^matrix: .*determinant"):
        R.from_matrix(m)
    batch = np.stack([np.eye(3), m])
    with pytest.raises(rk.NotARotationError, match=r"matrix\[1\].*determinant"):
        R.from_matrix(batch)


def test_from_matrix_rejects_non_finite():
    m = np.eye(3)
    m[1, 2] = np.nan
    with pytest.raises(rk.NonFiniteError, match=r"^matrix: .*non-finite"):
        R.from_matrix(m)


# ------------------------------------------------------------------ Euler sequences
@pytest.mark.parametrize("seq", ["XYX ", "xyZ", "abc", "", "XYZX", "xxy", "ZZ", "x y"])
def test_from_euler_rejects_bad_sequences(seq):
    with pytest.raises(rk.SequenceError, match=r"^seq: seq must be 1 to 3 letters from 'xyz'.*'XYZ'") as e:
        R.from_euler(seq, [0.1, 0.2, 0.3][: max(1, min(3, len(seq)))])
    assert f'got "{seq}"' in str(e.value)


@pytest.mark.parametrize("seq", ["XYX ", "xyZ", "abc"])
def test_as_euler_rejects_bad_sequences(seq):
    with pytest.raises(rk.SequenceError, match=r"^seq: .*xyz.*got"):
        R.identity().as_euler(seq)


@pytest.mark.parametrize("seq", ["X", "xy"])
def test_as_euler_needs_three_axes(seq):
    with pytest.raises(rk.SequenceError, match=r"Expected 3 axes in `seq`"):
        R.identity().as_euler(seq)


def test_from_euler_rejects_angle_count_mismatch():
    with pytest.raises(rk.ShapeError, match=r"`angles`.*\(2,\).*'xyz' \(3 axes\)"):
        R.from_euler("xyz", [0.1, 0.2])


@pytest.mark.parametrize(
    "ctor, arg, name",
    [
        (R.from_rotvec, [np.nan, 0, 0], "rotvec"),
        (R.from_mrp, [0, np.inf, 0], "mrp"),
        (lambda a: R.from_euler("xyz", a), [0, 0, np.nan], "angles"),
    ],
)
def test_constructors_reject_non_finite(ctor, arg, name):
    with pytest.raises(rk.NonFiniteError, match=rf"^{name}: .*non-finite"):
        ctor(arg)
    with pytest.raises(rk.NonFiniteError, match=rf"^{name}\[1\]: .*non-finite"):
        ctor([np.zeros(3), arg])


# ------------------------------------------------------------------ apply and compose
@pytest.mark.parametrize("n_rot, n_vec", [(3, 2), (2, 3), ((2, 3), (3, 2))])
def test_apply_rejects_vector_count_mismatch(n_rot, n_vec):
    r = R.random(n_rot, rng=0) if isinstance(n_rot, int) else R.random(rng=0, shape=n_rot)
    v = np.ones((n_vec, 3) if isinstance(n_vec, int) else n_vec + (3,))
    with pytest.raises(rk.ShapeError, match=r"Cannot broadcast .* rotations to .* vectors"):
        r.apply(v)


@pytest.mark.parametrize("shape", [(2,), (3, 2), (4,)])
def test_apply_rejects_wrong_vector_shapes(shape):
    with pytest.raises(rk.ShapeError, match=r"Expected input of shape \(3,\) or \(P, 3\), got " + rf"\({shape[0]},"):
        R.random(rng=0).apply(np.ones(shape))


def test_compose_rejects_count_mismatch():
    with pytest.raises(rk.ShapeError, match=r"Cannot broadcast \(2,\) rotations in first to \(3,\) rotations"):
        R.random(2, rng=0) * R.random(3, rng=1)


def test_pow_rejects_array_and_non_finite_exponents():
    with pytest.raises(rk.ShapeError, match="Array exponent must be a scalar"):
        R.random(rng=0) ** np.array([1.0, 2.0])
    with pytest.raises(rk.NonFiniteError, match="exponent n must be finite, got nan"):
        R.random(rng=0) ** np.nan


def test_wrong_types_raise_type_error():
    with pytest.raises(TypeError, match="quat must be real numbers"):
        R.from_quat(["a", "b", "c", "d"])
    with pytest.raises(TypeError, match="quat must be real numbers.*complex"):
        R.from_quat(np.ones(4, dtype=complex))
    with pytest.raises(TypeError, match="seq must be a str"):
        R.from_euler(123, [0, 0, 0])


# ------------------------------------------------------------------ no input is mutated
def _snapshot(*arrays):
    return [a.copy() for a in arrays]


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_inputs_are_not_mutated(dtype):
    rng = np.random.default_rng(3)
    q = rng.normal(size=(5, 4)).astype(dtype)
    m = (R.random(5, rng=1).as_matrix() + 0.01 * rng.normal(size=(5, 3, 3))).astype(dtype)  # non-orthogonal: projected
    v = rng.normal(size=(5, 3)).astype(dtype)
    ang = rng.normal(size=(5, 3)).astype(dtype)
    axes = np.eye(3, dtype=dtype)[[2, 0, 2]]
    keep = _snapshot(q, m, v, ang, axes)
    r = R.from_quat(q)
    R.from_quat(q, scalar_first=True)
    R(q, normalize=False)
    R.from_matrix(m)
    R.from_rotvec(v, degrees=True)
    R.from_mrp(v)
    R.from_euler("ZYX", ang, degrees=True)
    R.from_davenport(axes, "e", ang, degrees=True)
    r.apply(v)
    r.apply(v, inverse=True)
    r.as_davenport(axes, "i")
    for a, b in zip(keep, (q, m, v, ang, axes)):
        np.testing.assert_array_equal(a, b)


def test_rotation_does_not_share_memory_with_inputs_or_outputs():
    q = np.array([[0.0, 0, 0, 1], [0, 0, 1, 0]])
    r = R(q, normalize=False)
    q[0, 0] = 5.0
    assert r.as_quat()[0, 0] == 0.0
    out = r.as_quat()
    out[:] = 7.0
    assert r.as_quat()[0, 3] == 1.0
    part = r[0:1]
    part[0] = R.from_quat([1.0, 0, 0, 0])
    assert r.as_quat()[0, 3] == 1.0
    ops = [r.inv(), r**1, r * R.identity(), R.concatenate([r])]
    for o in ops:
        o[0] = R.from_quat([0.0, 1, 0, 0])
    np.testing.assert_array_equal(r.as_quat(), [[0.0, 0, 0, 1], [0, 0, 1, 0]])
