"""8 Python threads hammering shared and private Rotation objects give bit-identical
results to a serial run, for batches above and below rotkit._rotkit.PAR_MIN (where the
kernels switch to the rayon pool), in float64 and float32.

rotkit's only global state is the thread count (set_num_threads); it is changed here
while the threads run, and results must not depend on it.
"""

from __future__ import annotations

import threading

import numpy as np
import pytest
import rotkit as rk
from rotkit import _rotkit

THREADS = 8
ROUNDS = 3
BIG = _rotkit.PAR_MIN + 1234  # parallel kernels
SMALL = 7  # serial kernels


def _work(r: rk.Rotation, v: np.ndarray, other: rk.Rotation):
    """Every kind of kernel: readers, a fallible constructor, apply, compose, pow, Euler, slerp."""
    out = {}
    out["quat"] = r.as_quat(canonical=True)
    out["matrix"] = r.as_matrix()
    out["from_matrix"] = rk.Rotation.from_matrix(out["matrix"]).as_quat()
    out["rotvec"] = r.as_rotvec()
    out["from_rotvec"] = rk.Rotation.from_rotvec(out["rotvec"]).as_quat()
    out["mrp"] = r.as_mrp()
    out["euler"] = r.as_euler("ZYX", suppress_warnings=True)
    out["from_euler"] = rk.Rotation.from_euler("xzx", out["euler"]).as_quat()
    out["apply"] = r.apply(v)
    out["apply_inv"] = r.apply(v, inverse=True)
    out["compose"] = (r * other).as_quat()
    out["pow"] = (r**0.3).as_quat()
    out["slerp"] = r.slerp(other, 0.25).as_quat()
    out["magnitude"] = r.magnitude()
    return out


def _inputs(n, dtype, seed):
    g = np.random.default_rng(seed)
    r = rk.Rotation.from_quat(g.normal(size=(n, 4)).astype(dtype))
    o = rk.Rotation.from_quat(g.normal(size=(n, 4)).astype(dtype))
    v = g.normal(size=(n, 3)).astype(dtype)
    return r, v, o


def _same(a: dict, b: dict, where: str):
    for k in a:
        assert a[k].dtype == b[k].dtype, f"{where}/{k}: dtype"
        assert np.array_equal(a[k].view(np.uint8), b[k].view(np.uint8)), f"{where}/{k}: results differ bitwise"


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_threads_give_bit_identical_results(dtype):
    shared = {n: _inputs(n, dtype, seed=n) for n in (BIG, SMALL)}
    private = [{n: _inputs(n, dtype, seed=1000 * i + n) for n in (BIG, SMALL)} for i in range(THREADS)]
    snapshot = {n: [x.as_quat() if isinstance(x, rk.Rotation) else x.copy() for x in shared[n]] for n in shared}
    serial_shared = {n: _work(*shared[n]) for n in shared}
    serial_private = [{n: _work(*p[n]) for n in p} for p in private]

    errors, barrier = [], threading.Barrier(THREADS)
    old_threads = rk.get_num_threads()

    def hammer(i):
        try:
            barrier.wait()
            for rnd in range(ROUNDS):
                if i == 0:
                    rk.set_num_threads(1 + rnd % 3)  # the one global: must not change results
                for n in (BIG, SMALL):
                    _same(serial_shared[n], _work(*shared[n]), f"thread {i} shared n={n}")
                    _same(serial_private[i][n], _work(*private[i][n]), f"thread {i} private n={n}")
        except BaseException as e:  # noqa: BLE001 - reported below
            errors.append(e)

    ts = [threading.Thread(target=hammer, args=(i,)) for i in range(THREADS)]
    try:
        for t in ts:
            t.start()
        for t in ts:
            t.join()
    finally:
        rk.set_num_threads(old_threads)
    assert not errors, errors[0]
    for n in shared:  # nothing wrote into the shared inputs
        now = [x.as_quat() if isinstance(x, rk.Rotation) else x for x in shared[n]]
        for a, b in zip(snapshot[n], now):
            assert np.array_equal(a, b)


def test_threads_result_independent_of_thread_count():
    r, v, o = _inputs(BIG, np.float64, seed=42)
    old = rk.get_num_threads()
    try:
        rk.set_num_threads(1)
        one = _work(r, v, o)
        rk.set_num_threads(4)
        four = _work(r, v, o)
    finally:
        rk.set_num_threads(old)
    _same(one, four, "1 vs 4 threads")
