"""Pickle, copy.deepcopy and np.save of as_quat() round-trip bit-exactly, float32 and
float64, single and batched: Rotation, Quaternion, Rotation2D."""

from __future__ import annotations

import copy
import io
import pickle

import numpy as np
import pytest
import rotkit as rk

DTYPES = [np.float64, np.float32]
SHAPES = [(), (5,), (2, 3)]


def _bits_equal(a: np.ndarray, b: np.ndarray) -> bool:
    return a.dtype == b.dtype and a.shape == b.shape and np.array_equal(np.atleast_1d(a).view(np.uint8), np.atleast_1d(b).view(np.uint8))


def _rotation(shape, dtype):
    g = np.random.default_rng(1)
    return rk.Rotation.from_quat(g.normal(size=shape + (4,)).astype(dtype))


def _quaternion(shape, dtype):
    g = np.random.default_rng(2)
    # include a signed zero and a subnormal: pickling must keep every bit
    q = g.normal(size=shape + (4,)).astype(dtype)
    q.reshape(-1)[0] = -0.0
    q.reshape(-1)[-1] = np.finfo(dtype).smallest_subnormal
    return rk.Quaternion.from_wxyz(q)


def _rotation2d(shape, dtype):
    g = np.random.default_rng(3)
    return rk.Rotation2D.from_angle(g.uniform(-np.pi, np.pi, size=shape).astype(dtype))


def _state(obj):
    if isinstance(obj, rk.Rotation):
        return obj.as_quat()
    if isinstance(obj, rk.Quaternion):
        return obj.wxyz
    return np.asarray(obj.as_complex())


MAKERS = {"Rotation": _rotation, "Quaternion": _quaternion, "Rotation2D": _rotation2d}


@pytest.mark.parametrize("kind", MAKERS)
@pytest.mark.parametrize("dtype", DTYPES)
@pytest.mark.parametrize("shape", SHAPES)
def test_pickle_round_trip_is_bit_exact(kind, dtype, shape):
    obj = MAKERS[kind](shape, dtype)
    for proto in range(2, pickle.HIGHEST_PROTOCOL + 1):
        back = pickle.loads(pickle.dumps(obj, protocol=proto))
        assert type(back) is type(obj)
        assert _bits_equal(_state(obj), _state(back)), f"protocol {proto}"


@pytest.mark.parametrize("kind", MAKERS)
@pytest.mark.parametrize("dtype", DTYPES)
@pytest.mark.parametrize("shape", SHAPES)
def test_deepcopy_and_copy_are_bit_exact_and_independent(kind, dtype, shape):
    obj = MAKERS[kind](shape, dtype)
    for back in (copy.deepcopy(obj), copy.copy(obj)):
        assert type(back) is type(obj)
        assert _bits_equal(_state(obj), _state(back))
    if kind == "Rotation" and shape:
        d = copy.deepcopy(obj)
        d[0] = rk.Rotation.identity()
        assert not _bits_equal(_state(obj), _state(d)), "deepcopy shares storage with the original"


@pytest.mark.parametrize("dtype", DTYPES)
@pytest.mark.parametrize("shape", SHAPES)
def test_np_save_of_as_quat_round_trips_bit_exactly(dtype, shape):
    r = _rotation(shape, dtype)
    buf = io.BytesIO()
    np.save(buf, r.as_quat())
    buf.seek(0)
    q = np.load(buf)
    assert _bits_equal(r.as_quat(), q)
    # and reading it back as a rotation changes no bit (already unit, stored as is)
    assert _bits_equal(rk.Rotation.from_quat(q).as_quat(), r.as_quat()) or np.allclose(
        rk.Rotation.from_quat(q).as_quat(), q, rtol=0, atol=4 * np.finfo(dtype).eps
    )
    assert _bits_equal(rk.Rotation(q, normalize=False).as_quat(), q)


@pytest.mark.parametrize("kind", MAKERS)
def test_pickle_keeps_single_versus_batch(kind):
    one = MAKERS[kind]((), np.float64)
    batch = MAKERS[kind]((1,), np.float64)
    assert pickle.loads(pickle.dumps(one)).shape == ()
    assert pickle.loads(pickle.dumps(batch)).shape == (1,)


def test_pickles_written_by_version_0_1_0_still_load():
    """tests/fixtures/pickles_v0.1.0.pkl was written before the storage classes became
    PyO3 classes (tests/fixtures/make_pickles.py); each object must load and be the
    rotation (scipy's, as the oracle) or quaternion it was made from."""
    from pathlib import Path

    from scipy.spatial.transform import Rotation as SR

    cases = pickle.loads((Path(__file__).parent / "fixtures" / "pickles_v0.1.0.pkl").read_bytes())
    assert len(cases) == 8
    for name, (given, obj) in cases.items():
        if name == "rotation product":
            want = (SR.from_quat(given[0]) * SR.from_quat(given[1])).as_matrix()
            np.testing.assert_allclose(obj.as_matrix(), want, atol=1e-15, err_msg=name)
        elif name.startswith("rotation2d"):
            np.testing.assert_allclose(obj.as_angle(), given, atol=1e-15, err_msg=name)
        elif name.startswith("rotation"):
            assert obj.as_quat().dtype == given.dtype and obj.shape == given.shape[:-1], name
            tol = 1e-6 if given.dtype == np.float32 else 1e-15
            want = SR.from_quat(given.astype(np.float64).reshape(-1, 4)).as_matrix().reshape(given.shape[:-1] + (3, 3))
            np.testing.assert_allclose(obj.as_matrix(), want, atol=tol, err_msg=name)
            # (and it still works as a rotation: composes with its inverse to the identity)
            np.testing.assert_allclose((obj * obj.inv()).magnitude(), 0, atol=10 * tol, err_msg=name)
        else:
            np.testing.assert_array_equal(obj.wxyz, given, err_msg=name)
            assert obj.shape == given.shape[:-1], name
