"""float32 quaternions kept as given, and the normalized value ``as_quat`` returns.

``Rotation.from_quat`` stores a float32 quaternion that is unit to its rounding bit for
bit, so that every reader computes from the exact rotation the user gave
(tests/test_float32_rounding.py). Where the normalized quaternion, rounded to float32,
differs from it, the rotation also keeps that value in ``_quat_out``, and ``as_quat``
returns it (scipy's value). These tests check that every way of making a rotation from
another carries it. The oracle is numpy's longdouble normalization, rounded to float32.
"""

from __future__ import annotations

import copy
import io
import pickle

import numpy as np
import pytest
import rotkit as rk

LD = np.longdouble


def unit32(n, seed):
    q = np.random.default_rng(seed).normal(size=(n, 4))
    return (q / np.linalg.norm(q, axis=1, keepdims=True)).astype(np.float32)


def normalized32(q):
    """q/|q| in longdouble, rounded to float32 (once, from 64 significand bits)."""
    x = q.astype(LD)
    return (x / np.sqrt((x * x).sum(axis=-1, keepdims=True))).astype(np.float32)


@pytest.fixture(scope="module")
def data():
    q = unit32(4000, 11)
    want = normalized32(q)
    differ = np.flatnonzero((want != q).any(axis=1))
    assert 0 < len(differ) < len(q)  # both kinds of rows are present
    return q, want, differ


def test_as_quat_is_the_normalized_quaternion_and_storage_is_as_given(data):
    q, want, _ = data
    r = rk.Rotation.from_quat(q)
    np.testing.assert_array_equal(r._quat, q)
    np.testing.assert_array_equal(r.as_quat(), want)
    np.testing.assert_array_equal(r.as_quat(scalar_first=True), want[:, [3, 0, 1, 2]])
    canon = np.where(want[:, 3:] < 0, -want, want)
    np.testing.assert_array_equal(r.as_quat(canonical=True), canon)
    np.testing.assert_array_equal(r.as_quaternion()._q, want[:, [3, 0, 1, 2]])
    # The input is not touched, and a copy of the result is returned.
    r.as_quat()[:] = 0
    np.testing.assert_array_equal(r.as_quat(), want)


def test_unit_rows_that_round_the_same_keep_no_second_array(data):
    q, want, differ = data
    same = np.setdiff1d(np.arange(len(q)), differ)[:50]
    assert rk.Rotation.from_quat(q[same])._quat_out is None
    assert rk.Rotation.from_quat(q.astype(np.float64))._quat_out is None  # float64 normalizes


@pytest.mark.parametrize("make", ["from_quat", "init", "scalar_first", "nd3"])
def test_every_constructor_keeps_it(data, make):
    q, want, _ = data
    if make == "from_quat":
        r, w = rk.Rotation.from_quat(q), want
    elif make == "init":
        r, w = rk.Rotation(q), want
    elif make == "scalar_first":
        r, w = rk.Rotation.from_quat(q[:, [3, 0, 1, 2]], scalar_first=True), want
    else:
        r, w = rk.Rotation.from_quat(q.reshape(40, 100, 4)), want.reshape(40, 100, 4)
    np.testing.assert_array_equal(r.as_quat(), w)


def test_a_single_rotation_keeps_it_through_the_fast_methods(data):
    q, want, differ = data
    i = differ[0]
    r = rk.Rotation.from_quat(q[i])
    assert r.single
    np.testing.assert_array_equal(r.as_quat(), want[i])
    np.testing.assert_array_equal(r.inv().as_quat(), want[i] * np.float32([-1, -1, -1, 1]))
    # Readers compute from the quaternion as given.
    np.testing.assert_array_equal(r.as_matrix(), rk.Rotation.from_quat(q[differ]).as_matrix()[0])


def test_indexing_assignment_and_concatenation_carry_it(data):
    q, want, differ = data
    r = rk.Rotation.from_quat(q)
    np.testing.assert_array_equal(r[differ[0]].as_quat(), want[differ[0]])
    np.testing.assert_array_equal(r[10:300].as_quat(), want[10:300])
    np.testing.assert_array_equal(r[differ].as_quat(), want[differ])
    mask = np.zeros(len(q), bool)
    mask[differ[::2]] = True
    np.testing.assert_array_equal(r[mask].as_quat(), want[mask])
    np.testing.assert_array_equal([x.as_quat() for x in r[differ[:3]]], want[differ[:3]])
    # Concatenating with rotations that keep none.
    plain = rk.Rotation.from_quat(np.float32([[0, 0, 0, 2], [0, 3, 0, 4]]))
    assert plain._quat_out is None
    both = rk.Rotation.concatenate([plain, r[differ], plain])
    np.testing.assert_array_equal(both.as_quat(), np.concatenate([plain.as_quat(), want[differ], plain.as_quat()]))
    np.testing.assert_array_equal(rk.Rotation.concatenate(r[differ]).as_quat(), want[differ])
    # Assignment, both ways round.
    s = rk.Rotation.from_quat(np.float32([[0, 0, 0, 2]] * 3))
    s[1] = r[differ[0]]
    np.testing.assert_array_equal(s.as_quat(), [[0, 0, 0, 1], want[differ[0]], [0, 0, 0, 1]])
    t = rk.Rotation.from_quat(q[differ[:3]])
    t[0] = plain[0]
    np.testing.assert_array_equal(t.as_quat(), [[0, 0, 0, 1], want[differ[1]], want[differ[2]]])
    np.testing.assert_array_equal(t._quat[1:], q[differ[1:3]])


def test_copies_pickles_and_saves_carry_it(data):
    q, want, _ = data
    r = rk.Rotation.from_quat(q)
    for c in (copy.copy(r), copy.deepcopy(r), pickle.loads(pickle.dumps(r))):
        np.testing.assert_array_equal(c.as_quat(), want)
        np.testing.assert_array_equal(c._quat, q)
        assert c._quat_out is not r._quat_out
    buf = io.BytesIO()
    np.save(buf, r.as_quat())
    buf.seek(0)
    np.testing.assert_array_equal(np.load(buf), want)
    # Read back, the normalized quaternion is itself unit to rounding, so it is kept as
    # given; its own normalized value may differ from it in the last bit (normalizing
    # and rounding is not idempotent, in scipy's float64 either), by at most an ulp.
    back = rk.Rotation.from_quat(want).as_quat()
    assert (np.abs(back.astype(LD) - want.astype(LD)) <= np.spacing(np.abs(want)).astype(LD)).all()


def test_inverse_and_powers_carry_it(data):
    q, want, _ = data
    r = rk.Rotation.from_quat(q)
    conj = want * np.float32([-1, -1, -1, 1])
    np.testing.assert_array_equal(r.inv().as_quat(), conj)
    np.testing.assert_array_equal((r ** -1).as_quat(), conj)
    np.testing.assert_array_equal((r ** 1).as_quat(), want)
    np.testing.assert_array_equal(r.inv().inv().as_quat(), want)
