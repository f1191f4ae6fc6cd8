"""Accuracy targets of issue 7 on a small fixed sample (benchmarks/accuracy.py has the full run).

The reference is mpmath at 50 digits; errors are in units of the output dtype's epsilon
(see benchmarks/accuracy.py for the measures). Targets:

- float64, every operation on uniform random rotations: rotkit within 4 eps;
- float32, every operation and input set: within 1 eps (computed in f64, rounded once);
- the Euler round trip (as_euler then from_euler) within 4 eps near gimbal lock, in
  every one of the 24 conventions, float64 and float32;
- rotkit's max error no worse than scipy's in any float64 cell where scipy's own error
  is above that 4-eps rounding level (below it, both are rounding noise and the larger of
  two maxima over a few dozen samples is a coin toss).
"""

from __future__ import annotations

import os
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "benchmarks"))
accuracy = pytest.importorskip("accuracy")  # benchmarks/accuracy.py; needs mpmath and scipy

N, N_EULER = 12, 2


@pytest.fixture(scope="module")
def cells():
    return accuracy.measure(accuracy.make_sets(N, seed=3), N_EULER, seed=5)


def _where(c, lib, dt):
    return c.worst.get((lib, dt), (None, ""))[1]


def test_accuracy_random_rotations_within_4_eps_float64(cells):
    bad = {
        op: c.stats("rotkit", "f64")[0]
        for (op, name), c in cells.items()
        if name == "random" and c.stats("rotkit", "f64")[0] > 4.0
    }
    assert not bad, f"rotkit float64 max error above 4 eps on random rotations: {bad}"


@pytest.mark.parametrize("dt", ["f64", "f32"])
def test_accuracy_euler_round_trip_near_gimbal_lock_within_4_eps(cells, dt):
    c = cells[("euler round trip", "gimbal lock")]
    worst = c.stats("rotkit", dt)[0]
    assert worst <= 4.0, f"{dt}: {worst:.3g} eps (seq {_where(c, 'rotkit', dt)})"


def test_accuracy_float32_within_1_eps(cells):
    """float32 data are computed in f64 and rounded once, so every float32 result is
    within about half an ulp; float32 arithmetic measured 1.1 to 2.7 eps in these cells
    (compose 1.2, apply 2.0 when they computed in float32)."""
    bad = {}
    for (op, name), c in cells.items():
        worst, bound = c.stats("rotkit", "f32")[0], 1.0
        if worst > bound:
            bad[f"{op} / {name}"] = (worst, bound)
    assert not bad, f"rotkit float32 max error (eps, bound): {bad}"


def test_accuracy_no_worse_than_scipy_float64(cells):
    bad = []
    for (op, name), c in cells.items():
        r, s = c.stats("rotkit", "f64")[0], c.stats("scipy", "f64")[0]
        if s > 4.0 and r > s:
            bad.append(f"{op} / {name}: rotkit {r:.3g} eps > scipy {s:.3g} eps")
    assert not bad, "; ".join(bad)


def test_accuracy_reference_sees_scipys_gimbal_lock_loss(cells):
    """The oracle can fail a library: scipy's as_euler near the lock (its 1e-7 lock band
    zeroes the third angle) is far above rounding here, as issue 7 measured."""
    assert cells[("euler round trip", "gimbal lock")].stats("scipy", "f64")[0] > 1e3


@pytest.mark.parametrize("seq", accuracy.SEQS)
def test_accuracy_euler_round_trip_just_off_the_lock(seq):
    """Middle angles 0.5e-15..3e-15 from the lock, where the band that zeroes the third
    angle used to be 8 eps wide and the round trip lost up to 9 eps (fuzz_like found it)."""
    import mpmath as mp
    import numpy as np
    import rotkit as rk

    proper = seq[0].lower() == seq[2].lower()
    rows = []
    for d in (5e-16, 1e-15, 1.5e-15, 2e-15, 3e-15):
        for lock in ((0.0, np.pi) if proper else (np.pi / 2, -np.pi / 2)):
            mid = lock + d if lock <= 0 or (proper and lock == 0) else lock - d
            rows.append([2.5, mid, -1.0])
    angles = np.array(rows)
    q = np.array([[float(c) for c in accuracy.m_from_euler(seq, [mp.mpf(a) for a in row])] for row in angles])
    r = rk.Rotation.from_quat(q[:, [1, 2, 3, 0]])
    back = rk.Rotation.from_euler(seq, r.as_euler(seq, suppress_warnings=True)).as_quat()[:, [3, 0, 1, 2]]
    stored = r.as_quat()[:, [3, 0, 1, 2]]
    errs = [accuracy.err_quat(back[i], accuracy.m_normalize(accuracy.mpv(stored[i])), accuracy.EPS["f64"]) for i in range(len(q))]
    assert max(errs) <= 4.0, f"{seq}: round trip {max(errs):.3g} eps at middle angles {angles[int(np.argmax(errs)), 1]!r}"


@pytest.mark.parametrize("name", ["random", "small angle", "near pi"])
def test_accuracy_compose_float64_compensated(name):
    """float64 compose carries the product's rounding errors (so3::compose_compensated):
    0.62 eps max against mpmath over 3000 pairs per set, where the plain product with a
    Newton step measured 1.07 and scipy 1.08. Asserted at 0.65 on these 400 pairs per
    set (compensated 0.53, 0.58, 0.44; the plain product 0.97, 0.69, 0.81), on the AVX2
    batch kernel, and the broadcast and single products against it bit for bit."""
    import numpy as np
    import rotkit as rk

    n, eps = 400, accuracy.EPS["f64"]
    q1 = accuracy.make_sets(n, seed=21)[name]
    q2 = accuracy.make_sets(n, seed=22)["random"]
    a, b = rk.Rotation.from_quat(accuracy.to_xyzw(q1)), rk.Rotation.from_quat(accuracy.to_xyzw(q2))
    # The reference: the exact product of the stored operands (what compose is given).
    sa, sb = accuracy.wxyz(a.as_quat()), accuracy.wxyz(b.as_quat())
    ref = [accuracy.m_normalize(accuracy.m_mul(accuracy.mpv(sa[i]), accuracy.mpv(sb[i]))) for i in range(n)]
    got = accuracy.wxyz((a * b).as_quat())
    errs = [accuracy.err_quat(got[i], ref[i], eps) for i in range(n)]
    assert max(errs) <= 0.65, f"compose {name}: {max(errs):.3g} eps at pair {int(np.argmax(errs))}"
    # Broadcast and single products run other code paths; same formula, same bits.
    np.testing.assert_array_equal((a[0] * b).as_quat(), (rk.Rotation.concatenate([a[0]] * n) * b).as_quat())
    np.testing.assert_array_equal((a[3] * b[5]).as_quat(), (a[3:4] * b[5:6]).as_quat()[0])
