"""Where splitting a batch over two threads starts to pay: the measurement behind
`rotkit::batch::{PAR_MIN, PROBE, PAR_WORK_NS}`.

For a cheap kernel (inverse, ~1 ns/element) and a costly one (from_euler, tens of
ns/element) it times 1 and 2 threads over a range of batch sizes and prints, per
size, the serial work (1-thread time) and the 2-thread/1-thread ratio. A good
threshold leaves no size at which 2 threads are slower than 1 (ratio > 1) and
splits as soon as the ratio would fall below 1. It also estimates the fixed cost
of one split (waking the pool and joining): t2 − t1/2 where the batch is split.

Usage: python benchmarks/threads.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

import rotkit as rk  # noqa: E402
from rotkit import _rotkit as _rk  # noqa: E402
from timing import measure  # noqa: E402


def main() -> int:
    rng = np.random.default_rng(0)
    sizes = [1 << k for k in range(10, 21)]
    q = rng.standard_normal((sizes[-1], 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    e = rng.uniform(-1, 1, (sizes[-1], 3))
    ops = {
        "inv (cheap)": lambda n: (lambda r=rk.Rotation.from_quat(q[:n]): r.inv()),
        "from_euler (costly)": lambda n: (lambda a=e[:n]: rk.Rotation.from_euler("ZYX", a)),
    }
    saved = rk.get_num_threads()
    print(f"PAR_MIN = {_rk.PAR_MIN}; machine threads = {saved}")
    try:
        for name, make in ops.items():
            print(f"\n{name}\n{'N':>9} {'1 thread µs':>12} {'2 threads µs':>13} {'t2/t1':>7} {'split cost µs':>14}")
            for n in sizes:
                fn = make(n)
                rk.set_num_threads(1)
                t1 = measure(fn, min_time=0.05, repeat=5).median
                rk.set_num_threads(2)
                t2 = measure(fn, min_time=0.05, repeat=5).median
                cost = (t2 - t1 / 2) * 1e6
                print(f"{n:>9} {t1 * 1e6:>12.1f} {t2 * 1e6:>13.1f} {t2 / t1:>7.2f} {cost:>14.1f}")
    finally:
        rk.set_num_threads(saved)
    return 0


if __name__ == "__main__":
    sys.exit(main())
