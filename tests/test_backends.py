"""The batch kernels give the same bits on the portable backend and on the CPU's SIMD
one (``ROTKIT_SIMD``; ``rotkit.simd_backend()`` says which runs), through the Python
API: every conversion and operation, float32 and float64, at lengths with tails of the
four-lane blocks and past the thread split. ``make test`` also runs the whole suite
under ``ROTKIT_SIMD=portable``."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
import rotkit as rk
from rotkit import _rotkit as _rk

SIZES = [1, 2, 3, 5, 7, 9, 63, 257, 70001]


def _ops(dtype, n):
    rng = np.random.default_rng(n)
    q = rng.normal(size=(n, 4)).astype(dtype)
    q2 = rng.normal(size=(n, 4)).astype(dtype)
    v = (3 * rng.normal(size=(n, 3))).astype(dtype)
    t = rng.uniform(-1.5, 2.5, size=n).astype(dtype)
    a, b = rk.Rotation.from_quat(q), rk.Rotation.from_quat(q2)
    out = {
        "from_quat": a.as_quat(),
        "compose": (a * b).as_quat(),
        "compose 1xN": (a[0] * b).as_quat(),
        "apply": a.apply(v),
        "apply inverse": a.apply(v, inverse=True),
        "apply 1xN": a[0].apply(v),
        "as_matrix": a.as_matrix(),
        "from_matrix": rk.Rotation.from_matrix(a.as_matrix()).as_quat(),
        "from_rotvec": rk.Rotation.from_rotvec(v).as_quat(),
        "as_rotvec": a.as_rotvec(),
        "as_mrp": a.as_mrp(),
        "magnitude": a.magnitude(),
        "pow": (a ** 1.7).as_quat(),
        "slerp": a.slerp(b, t).as_quat(),
        "quaternion product": (rk.Quaternion.from_wxyz(q) * rk.Quaternion.from_wxyz(q2)).wxyz,
        "quaternion dot": rk.Quaternion.from_wxyz(q).dot(rk.Quaternion.from_wxyz(q2)),
    }
    for seq in ("ZYX", "xzy", "ZXZ", "yzy"):
        out[seq] = a.as_euler(seq, suppress_warnings=True)
    return out


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_every_kernel_has_the_same_bits_on_every_backend(dtype):
    best = rk.simd_backend()
    try:
        for n in SIZES:
            _rk._set_simd_backend("portable")
            portable = _ops(dtype, n)
            _rk._set_simd_backend(best)
            simd = _ops(dtype, n)
            for name in portable:
                p, s = np.asarray(portable[name]), np.asarray(simd[name])
                assert p.dtype == s.dtype == np.dtype(dtype), name
                assert np.array_equal(p.view(np.uint8), s.view(np.uint8)), f"{name}, n = {n}: {best} differs from portable"
    finally:
        _rk._set_simd_backend(best)


def test_the_environment_chooses_the_backend():
    code = "import rotkit; print(rotkit.simd_backend())"
    def run(value):
        return subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, env={**os.environ, "ROTKIT_SIMD": value}, check=True
        )
    assert run("portable").stdout.strip() == "portable"
    auto = run("auto")
    assert auto.stdout.strip() in ("avx2+fma", "neon", "portable")


def test_an_unknown_backend_is_refused():
    with pytest.raises(ValueError, match="name must be"):
        _rk._set_simd_backend("avx512")
