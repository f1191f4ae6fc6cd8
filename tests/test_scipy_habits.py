"""Issue 17, item 7: code written for scipy.spatial.transform.Rotation behaves the same
with rotkit. scipy 1.17 (installed) is the oracle; where scipy has no answer (2D
rotations) the expected values come from NumPy's generators directly."""

import copy
import gc
import inspect
import math
import pickle
import weakref

import numpy as np
import pytest
import rotkit as rk
from scipy.spatial.transform import Rotation as SR

R = rk.Rotation


def same_rotation(a, b, atol=4e-16):
    """Quaternions equal up to sign, within ``atol`` per component."""
    qa, qb = np.asarray(a), np.asarray(b)
    sign = np.where(np.sum(qa * qb, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    np.testing.assert_allclose(qa, sign * qb, rtol=0, atol=atol)


@pytest.fixture
def global_state():
    """Leave NumPy's global RandomState as it was."""
    saved = np.random.get_state()
    yield
    np.random.set_state(saved)


# ---------------------------------------------------------------- Rotation.random


@pytest.mark.parametrize("size", [dict(), dict(num=1), dict(num=7), dict(shape=(2, 3)), dict(num=0)])
def test_random_with_an_int_rng_is_scipys_bit_for_bit(size):
    np.testing.assert_array_equal(R.random(rng=1234, **size).as_quat(), SR.random(rng=1234, **size).as_quat())


def test_random_of_many_is_scipys_bit_for_bit():
    np.testing.assert_array_equal(R.random(10_000, rng=5).as_quat(), SR.random(10_000, rng=5).as_quat())


def test_random_with_a_generator_draws_what_scipy_draws_and_advances_it_alike():
    g1, g2 = np.random.default_rng(99), np.random.default_rng(99)
    np.testing.assert_array_equal(R.random(5, rng=g1).as_quat(), SR.random(5, rng=g2).as_quat())
    np.testing.assert_array_equal(R.random(rng=g1).as_quat(), SR.random(rng=g2).as_quat())
    assert g1.random() == g2.random()


def test_random_with_a_generator_draws_normal_four_vectors():
    # The law behind it (Shoemake; scipy's method): normalized Gaussian 4-vectors.
    g = np.random.default_rng(3).normal(size=(4, 4))
    same_rotation(R.random(4, rng=3).as_quat(), g / np.linalg.norm(g, axis=1, keepdims=True), atol=1e-15)


@pytest.mark.parametrize("seed", [0, 42, np.int64(7)])
def test_random_state_int_is_a_legacy_randomstate(seed):
    want = SR.random(6, random_state=seed).as_quat()
    np.testing.assert_array_equal(R.random(6, random_state=seed).as_quat(), want)
    # ... which is RandomState(seed), not default_rng(seed):
    g = np.random.RandomState(seed).normal(size=(6, 4))
    same_rotation(want, g / np.linalg.norm(g, axis=1, keepdims=True), atol=1e-15)
    assert not np.allclose(R.random(6, rng=seed).as_quat(), want)


def test_random_state_randomstate_is_used_as_it_is():
    a, b = np.random.RandomState(11), np.random.RandomState(11)
    np.testing.assert_array_equal(R.random(3, random_state=a).as_quat(), SR.random(3, random_state=b).as_quat())
    assert a.random_sample() == b.random_sample()
    g1, g2 = np.random.default_rng(4), np.random.default_rng(4)
    np.testing.assert_array_equal(R.random(3, random_state=g1).as_quat(), SR.random(3, random_state=g2).as_quat())


def test_rng_by_position_keeps_the_legacy_meaning_as_scipy():
    # scipy passes a positional second argument on unnormalized: an int is RandomState(int).
    np.testing.assert_array_equal(R.random(4, 42).as_quat(), SR.random(4, 42).as_quat())
    np.testing.assert_array_equal(R.random(4, 42).as_quat(), R.random(4, random_state=42).as_quat())
    g1, g2 = np.random.default_rng(8), np.random.default_rng(8)
    np.testing.assert_array_equal(R.random(4, g1).as_quat(), SR.random(4, g2).as_quat())


def test_rng_by_keyword_takes_what_default_rng_takes():
    # (a bit generator is state: each side gets its own)
    for make in (lambda: np.random.SeedSequence(5), lambda: np.random.PCG64(5)):
        np.testing.assert_array_equal(R.random(2, rng=make()).as_quat(), SR.random(2, rng=make()).as_quat())


def test_random_without_rng_draws_from_the_global_state(global_state):
    np.random.seed(0)
    a = R.random(3).as_quat()
    after_rk = np.random.random_sample()
    np.random.seed(0)
    b = SR.random(3).as_quat()
    after_scipy = np.random.random_sample()
    np.testing.assert_array_equal(a, b)
    assert after_rk == after_scipy
    np.random.seed(1)
    single = R.random()
    np.random.seed(1)
    np.testing.assert_array_equal(single.as_quat(), SR.random().as_quat())
    assert single.single


@pytest.mark.parametrize("state", [None, np.random])
def test_random_state_none_is_the_global_state(global_state, state):
    np.random.seed(12)
    a = R.random(2, random_state=state).as_quat()
    np.random.seed(12)
    np.testing.assert_array_equal(a, SR.random(2, random_state=state).as_quat())


def test_rng_none_by_keyword_is_fresh_entropy_and_leaves_the_global_state(global_state):
    np.random.seed(3)
    before = np.random.get_state()[1].copy()
    a, b = R.random(2, rng=None).as_quat(), R.random(2, rng=None).as_quat()
    assert not np.array_equal(a, b)
    np.testing.assert_array_equal(np.random.get_state()[1], before)


def test_random_refuses_two_generators():
    with pytest.raises(TypeError, match="multiple values for argument now known as `rng`"):
        R.random(2, rng=1, random_state=1)
    with pytest.raises(TypeError, match="multiple values for argument now known as `rng`"):
        R.random(2, 1, rng=1)
    with pytest.raises(TypeError, match="multiple values for argument 'num'"):
        R.random(2, num=2)
    with pytest.raises(TypeError):
        R.random(2, 1, 3)


@pytest.mark.parametrize("bad", ["seed", 3.0])
def test_random_state_of_the_wrong_kind_names_the_argument(bad):
    with pytest.raises(ValueError, match="random_state must be None, an int"):
        R.random(2, random_state=bad)
    with pytest.raises(ValueError):
        SR.random(2, random_state=bad)  # scipy refuses it too


def test_random_has_scipys_signature():
    names = lambda f: [(p.name, p.kind) for p in inspect.signature(f).parameters.values()]  # noqa: E731
    assert names(R.random) == names(SR.random)


# ---------------------------------------------------------------- Rotation2D.random


def test_rotation2d_random_with_an_int_rng_is_default_rng():
    want = np.random.default_rng(21).uniform(-np.pi, np.pi, 5)
    np.testing.assert_array_equal(rk.Rotation2D.random(5, rng=21).as_angle(), want)


def test_rotation2d_random_state_and_position_are_legacy_randomstate():
    want = np.random.RandomState(21).uniform(-np.pi, np.pi, 5)
    np.testing.assert_array_equal(rk.Rotation2D.random(5, random_state=21).as_angle(), want)
    np.testing.assert_array_equal(rk.Rotation2D.random(5, 21).as_angle(), want)


def test_rotation2d_random_without_rng_draws_from_the_global_state(global_state):
    np.random.seed(5)
    a = rk.Rotation2D.random(4).as_angle()
    np.random.seed(5)
    np.testing.assert_array_equal(a, np.random.uniform(-np.pi, np.pi, 4))
    np.random.seed(5)
    one = rk.Rotation2D.random()
    assert one.single
    np.random.seed(5)
    assert one.as_angle() == np.random.uniform(-np.pi, np.pi)


def test_rotation2d_random_refuses_two_generators():
    with pytest.raises(TypeError, match="multiple values"):
        rk.Rotation2D.random(2, rng=1, random_state=1)
    assert [p.name for p in inspect.signature(rk.Rotation2D.random).parameters.values()] == ["n", "rng", "random_state"]


# ---------------------------------------------------------------- approx_equal

SHAPES = [(), (1,), (3,), (2, 3), (1, 3), (2, 1)]


def _broadcasts(sa, sb):
    try:
        np.broadcast_shapes(sa, sb)
        return True
    except ValueError:
        return False


@pytest.mark.parametrize("shape_a, shape_b", [(a, b) for a in SHAPES for b in SHAPES if _broadcasts(a, b)])
def test_approx_equal_has_scipys_shape_and_values(shape_a, shape_b):
    rng = np.random.default_rng(len(shape_a) * 10 + len(shape_b))
    full = np.broadcast_shapes(shape_a, shape_b)
    va = rng.normal(size=shape_a + (3,))
    # b is a where a broadcasts to b's shape, with its first rotation moved off by 1e-3.
    if full == shape_b:
        vb = np.broadcast_to(va, full + (3,)).copy()
        vb.reshape(-1, 3)[0] += 1e-3
    else:
        vb = rng.normal(size=shape_b + (3,))
    ra, rb, sa, sb = R.from_rotvec(va), R.from_rotvec(vb), SR.from_rotvec(va), SR.from_rotvec(vb)
    got, want = ra.approx_equal(rb), sa.approx_equal(sb)
    assert isinstance(got, np.ndarray) and got.dtype == np.bool_
    assert got.shape == want.shape
    np.testing.assert_array_equal(got, want)
    for atol in (1e-2, 0.1):
        np.testing.assert_array_equal(ra.approx_equal(rb, atol=atol), sa.approx_equal(sb, atol=atol))
        np.testing.assert_array_equal(ra.approx_equal(rb, atol=atol, degrees=True), sa.approx_equal(sb, atol=atol, degrees=True))


def test_approx_equal_of_two_single_rotations_is_an_array_of_one():
    r = R.from_rotvec([0.1, 0.2, 0.3])
    assert r.approx_equal(r).shape == (1,) and r.approx_equal(r)[0]
    assert r.approx_equal(r).shape == SR.from_rotvec([0.1, 0.2, 0.3]).approx_equal(SR.from_rotvec([0.1, 0.2, 0.3])).shape


def test_approx_equal_of_shapes_that_do_not_broadcast():
    with pytest.raises(ValueError, match="broadcastable"):
        R.identity(2).approx_equal(R.identity(3))


def test_approx_equal_takes_a_scipy_rotation():
    v = [[0.1, 0.2, 0.3], [0.3, 0.2, 0.1]]
    np.testing.assert_array_equal(R.from_rotvec(v).approx_equal(SR.from_rotvec(v)), [True, True])
    assert R.from_rotvec(v[0]).angle_to(SR.from_rotvec(v[1])) == pytest.approx(R.from_rotvec(v[0]).angle_to(R.from_rotvec(v[1])), abs=1e-15)


# ---------------------------------------------------------------- composing with scipy rotations


def test_scipy_gives_way_to_other_types_in_mul():
    # What makes scipy * rotkit possible: scipy returns NotImplemented, so Python asks
    # rotkit's __rmul__ (scipy issue 21541).
    assert SR.identity().__mul__(R.identity()) is NotImplemented


@pytest.mark.parametrize("sa, sb", [((), ()), ((), (3,)), ((3,), ()), ((3,), (3,)), ((2, 1), (1, 3)), ((1,), ())])
def test_rotkit_and_scipy_rotations_compose_either_way(sa, sb):
    rng = np.random.default_rng(17)
    va, vb = rng.normal(size=sa + (3,)), rng.normal(size=sb + (3,))
    want_ab = (SR.from_rotvec(va) * SR.from_rotvec(vb)).as_quat()
    for got in (R.from_rotvec(va) * SR.from_rotvec(vb), SR.from_rotvec(va) * R.from_rotvec(vb)):
        assert type(got) is R
        assert got.shape == np.broadcast_shapes(sa, sb)
        assert got.single == (sa == () and sb == ())
        same_rotation(got.as_quat(), want_ab, atol=8e-16)


def test_composing_with_something_else_is_still_a_type_error():
    with pytest.raises(TypeError):
        R.identity() * np.eye(3)
    with pytest.raises(TypeError):
        "R" * R.identity()


# ---------------------------------------------------------------- from_quat(Quaternion)


@pytest.mark.parametrize("scalar_first", [False, True])
def test_from_quat_reads_a_quaternion_as_w_x_y_z(scalar_first):
    q = rk.Quaternion(1, 2, 3, 4)  # w = 1
    want = np.array([2, 3, 4, 1]) / math.sqrt(30)  # x, y, z, w normalized
    r = R.from_quat(q, scalar_first=scalar_first)
    assert r.single
    np.testing.assert_allclose(r.as_quat(), want, rtol=0, atol=2e-16)
    same_rotation(r.as_quat(), SR.from_quat([1, 2, 3, 4], scalar_first=True).as_quat())


def test_from_quat_reads_a_batch_of_quaternions():
    wxyz = np.random.default_rng(2).normal(size=(2, 3, 4))
    r = R.from_quat(rk.Quaternion.from_wxyz(wxyz))
    assert r.shape == (2, 3)
    same_rotation(r.as_quat(), SR.from_quat(wxyz.reshape(-1, 4), scalar_first=True).as_quat().reshape(2, 3, 4))


def test_the_constructor_reads_a_quaternion_too():
    np.testing.assert_array_equal(R(rk.Quaternion(1, 2, 3, 4)).as_quat(), R.from_quat([2, 3, 4, 1]).as_quat())


def test_from_quat_of_a_float32_quaternion_stays_float32():
    q = rk.Quaternion.from_wxyz(np.array([0.5, 0.5, 0.5, 0.5], dtype=np.float32))
    assert R.from_quat(q).as_quat().dtype == np.float32


def test_from_quat_of_a_zero_quaternion_is_an_error():
    with pytest.raises(ValueError, match="quat"):
        R.from_quat(rk.Quaternion(0, 0, 0, 0))


# ---------------------------------------------------------------- new attributes


@pytest.mark.parametrize(
    "make",
    [
        lambda: R.from_rotvec([0.1, 0.2, 0.3]),
        lambda: R.from_rotvec(np.array([0.1, 0.2, 0.3])) * R.from_rotvec(np.array([0.3, 0.2, 0.1])),  # compiled path
        lambda: R.from_rotvec(np.array([0.1, 0.2, 0.3])).inv(),
        lambda: R.random(4, rng=0),
        lambda: rk.Quaternion(1, 2, 3, 4),
        lambda: rk.Quaternion(1, 2, 3, 4) * rk.Quaternion(0, 1, 0, 0),
        lambda: rk.Rotation2D.from_angle([0.1, 0.2]),
    ],
    ids=["rotation", "product", "inverse", "batch", "quaternion", "quaternion product", "rotation2d"],
)
def test_instances_take_new_attributes_which_copies_and_pickles_keep(make):
    x = make()
    x.wx_rot = {"frame": "base"}  # what weldx does with setattr
    x.other = 3
    assert x.wx_rot == {"frame": "base"} and x.other == 3
    for y in (copy.copy(x), copy.deepcopy(x), pickle.loads(pickle.dumps(x))):
        assert type(y) is type(x)
        assert y.wx_rot == {"frame": "base"} and y.other == 3
    deep = copy.deepcopy(x)
    assert deep.wx_rot is not x.wx_rot
    assert weakref.ref(x)() is x


def test_operation_results_start_without_attributes():
    r = R.from_rotvec([0.1, 0.2, 0.3])
    r.tag = 1
    for y in (r.inv(), r * r, r ** 1, r ** 2, R.concatenate([r, r])[0]):
        assert not hasattr(y, "tag")


def test_a_rotation_with_an_attribute_that_refers_to_itself_is_collected():
    r = R.from_rotvec(np.array([0.1, 0.2, 0.3])) * R.from_rotvec(np.array([0.3, 0.2, 0.1]))
    r.me = r
    ref = weakref.ref(r)
    del r
    gc.collect()
    assert ref() is None


def test_older_pickle_states_still_load():
    quat = np.array([0.0, 0.0, 0.6, 0.8])
    for state in ((quat, True), (quat, True, None), (quat, True, quat.astype(np.float32))):
        r = R.__new__(R)
        r.__setstate__(state)
        np.testing.assert_array_equal(r._quat, quat)
        assert r.__dict__ == {}


class Tagged(R):
    """A user subclass, as third-party code writes them."""

    def __init__(self, quat, label="none"):
        super().__init__(quat)
        self.label = label


def test_a_user_subclass_keeps_working():
    t = Tagged([0, 0, 0.6, 0.8], label="arm")
    assert isinstance(t, R) and t.label == "arm"
    np.testing.assert_allclose(t.as_quat(), [0, 0, 0.6, 0.8], rtol=0, atol=1e-16)
    for y in (copy.copy(t), copy.deepcopy(t), pickle.loads(pickle.dumps(t))):
        assert type(y) is Tagged and y.label == "arm"
        np.testing.assert_array_equal(y.as_quat(), t.as_quat())
    # Operations give plain rotations, as scipy's do for its subclasses.
    assert type(t * t) is R and type(t.inv()) is R
    same_rotation((t * t).as_quat(), (SR.from_quat([0, 0, 0.6, 0.8]) ** 2).as_quat())


# ---------------------------------------------------------------- other habits


def test_concatenate_of_one_rotation_is_a_copy_of_it():
    r = R.from_rotvec([0.1, 0.2, 0.3])
    c = R.concatenate(r)
    s = SR.concatenate(SR.from_rotvec([0.1, 0.2, 0.3]))
    assert c.single and c.single == s.single and c.as_quat().shape == s.as_quat().shape
    assert c is not r
    np.testing.assert_array_equal(c.as_quat(), r.as_quat())
    b = R.random(3, rng=0)
    cb = R.concatenate(b)
    cb[0] = R.identity()
    assert not np.array_equal(b[0].as_quat(), cb[0].as_quat())


# ---------------------------------------------------------------- a mean that is not unique


def _loss(quats, m, weights=None):
    """Σ wᵢ ‖Aᵢ − M‖²_F of the rotation matrices: what the chordal mean minimizes."""
    a = SR.from_quat(quats).as_matrix()
    w = np.ones(len(a)) if weights is None else np.asarray(weights, float)
    return float(np.sum(w * np.sum((a - SR.from_quat(m).as_matrix()) ** 2, axis=(1, 2))))


half = {axis: SR.from_rotvec(np.pi * e).as_quat() for axis, e in zip("xyz", np.eye(3))}
TIES = {
    # exact quaternions: Σ q qᵀ is diagonal
    "identity and i": [[0, 0, 0, 1], [1, 0, 0, 0]],
    "identity and j": [[0, 0, 0, 1], [0, 1, 0, 0]],
    "identity and k": [[0, 0, 0, 1], [0, 0, 1, 0]],
    "i and j": [[1, 0, 0, 0], [0, 1, 0, 0]],
    "j and k": [[0, 1, 0, 0], [0, 0, 1, 0]],
    "i and k": [[1, 0, 0, 0], [0, 0, 1, 0]],
    "k and j": [[0, 0, 1, 0], [0, 1, 0, 0]],
    "1, i, j and k": [[0, 0, 0, 1], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]],
    # made by the constructors, with cos(π/2) ≈ 6e-17 for w: diagonal to rounding
    "identity and a half turn about x (rotvec)": [[0, 0, 0, 1], half["x"]],
    "identity and a half turn about z (rotvec)": [[0, 0, 0, 1], half["z"]],
    "identity and 180° about x (euler)": SR.from_euler("xyz", [[0, 0, 0], [180, 0, 0]], degrees=True).as_quat(),
    "±90° about z (euler)": SR.from_euler("z", [[90], [-90]], degrees=True).as_quat(),
    "±90° about x (rotvec)": SR.from_rotvec([[np.pi / 2, 0, 0], [-np.pi / 2, 0, 0]]).as_quat(),
    "45° and −135° about z": SR.from_euler("z", [[45], [-135]], degrees=True).as_quat(),
    "identity and diag(1, −1, −1)": SR.from_matrix([np.eye(3), np.diag([1.0, -1, -1])]).as_quat(),
    "x90 and x90 then a half turn about y": np.array([SR.from_rotvec([np.pi / 2, 0, 0]).as_quat(),
                                                     (SR.from_rotvec([np.pi / 2, 0, 0]) * SR.from_rotvec([0, np.pi, 0])).as_quat()]),
}


@pytest.mark.parametrize("name", list(TIES))
def test_a_mean_that_is_not_unique_is_scipys_with_a_warning(name):
    q = np.asarray(TIES[name], dtype=float)
    with pytest.warns(RuntimeWarning, match="mean rotation is not unique"):
        m = R.from_quat(q).mean()
    want = SR.from_quat(q).mean().as_quat()
    assert m.single
    same_rotation(m.as_quat(), want, atol=1e-15)


def _half_turn_pairs():
    rng = np.random.default_rng(31)
    for _ in range(5):
        a = SR.random(rng=rng)
        axis = rng.normal(size=3)
        yield np.array([a.as_quat(), (a * SR.from_rotvec(np.pi * axis / np.linalg.norm(axis))).as_quat()])
    # Where LAPACK's Householder step swaps axes before it splits the matrix, scipy's choice
    # differs from rotkit's too (scipy picks the half turn here, rotkit the identity).
    yield np.array([[0, 0, 0, 1.0], half["y"]])
    yield np.array([half["x"], half["y"]])


@pytest.mark.parametrize("q", list(_half_turn_pairs()))
def test_any_mean_of_two_rotations_half_a_turn_apart_is_as_good_as_scipys(q):
    # scipy's choice in the plane of means is rounding noise of its LAPACK, which rotkit
    # does not reproduce; both minimize the loss, which is 8 for any mean of two rotations
    # π apart (tr(AᵢᵀM) = 4(qᵢ·m)² − 1 and (q₁·m)² + (q₂·m)² = 1).
    with pytest.warns(RuntimeWarning, match="not unique"):
        m = R.from_quat(q).mean().as_quat()
    assert _loss(q, m) == pytest.approx(8.0, abs=1e-13)
    assert _loss(q, SR.from_quat(q).mean().as_quat()) == pytest.approx(8.0, abs=1e-13)


def test_the_warning_counts_the_groups_without_a_unique_mean():
    q = np.array([[[0, 0, 0, 1], [1, 0, 0, 0]],  # not unique
                  [[0, 0, 0, 1], [0, 0, np.sin(0.1), np.cos(0.1)]]])  # unique: 0.1 rad about z
    with pytest.warns(RuntimeWarning, match="for 1 of the 2 groups"):
        m = R.from_quat(q).mean(axis=1)
    want = SR.from_quat(q).mean(axis=1).as_quat()
    assert m.shape == (2,)
    same_rotation(m.as_quat(), want, atol=1e-15)


def test_unequal_weights_make_the_mean_unique_again():
    q = np.array([[0, 0, 0, 1.0], [1, 0, 0, 0]])
    m = R.from_quat(q).mean(weights=[1.0, 1.001])  # no warning (warnings are errors here)
    same_rotation(m.as_quat(), [1, 0, 0, 0])
    same_rotation(m.as_quat(), SR.from_quat(q).mean(weights=[1.0, 1.001]).as_quat())


def test_a_float32_mean_that_is_not_unique_warns_too():
    q = np.array([[0, 0, 0, 1], [1, 0, 0, 0]], dtype=np.float32)
    with pytest.warns(RuntimeWarning, match="not unique"):
        m = R.from_quat(q).mean()
    assert m.as_quat().dtype == np.float32
    same_rotation(m.as_quat(), SR.from_quat(q.astype(float)).mean().as_quat(), atol=1e-7)


def test_concatenate_and_reduce_take_scipy_rotations():
    v = [[0.1, 0.2, 0.3], [0.3, -0.2, 0.1]]
    c = R.concatenate([R.from_rotvec(v[0]), SR.from_rotvec(v[1]), SR.from_rotvec(v)])
    assert type(c) is R and c.shape == (4,)
    same_rotation(c.as_quat(), SR.from_rotvec(v + v).as_quat())
    one = R.concatenate(SR.from_rotvec(v[0]))
    assert type(one) is R and one.single
    r = SR.from_rotvec(v)
    got = R.from_rotvec(v).reduce(SR.create_group("O"), return_indices=True)
    want = r.reduce(SR.create_group("O"), return_indices=True)
    same_rotation(got[0].as_quat(), want[0].as_quat(), atol=1e-15)
    np.testing.assert_array_equal(got[1], want[1])
    with pytest.raises(TypeError, match="Rotation objects only"):
        R.concatenate([R.identity(), np.eye(3)])
    with pytest.raises(TypeError, match="left must be a Rotation"):
        R.identity().reduce(np.eye(3))
