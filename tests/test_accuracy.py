"""Accuracy targets of issue 7 on a small fixed sample (benchmarks/accuracy.py has the full run).

The reference is mpmath at 50 digits; errors are in units of the output dtype's epsilon
(see benchmarks/accuracy.py for the measures). Targets:

- float64, every operation on uniform random rotations: rotkit within 4 eps;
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
