"""timeit-style timing: autoranged loop counts, repeats, the median and the spread."""

from __future__ import annotations

import gc
import statistics
import timeit


class Timing:
    """Seconds per call: `median`, and `spread` = (max − min) / median of the repeats."""

    def __init__(self, per_call: list[float]):
        self.samples = sorted(per_call)
        self.median = statistics.median(per_call)
        self.spread = (self.samples[-1] - self.samples[0]) / self.median if self.median > 0 else 0.0


def measure(fn, *, min_time: float = 0.05, repeat: int = 7, max_loops: int = 10**7) -> Timing:
    """Time `fn()` like `timeit`: pick a loop count that takes at least `min_time`, then
    take `repeat` samples of that many loops (garbage collection off, as timeit does)."""
    t = timeit.Timer(fn)
    loops = 1
    while True:
        dt = t.timeit(loops)
        if dt >= min_time or loops >= max_loops:
            break
        loops = min(max_loops, max(loops * 2, int(loops * min_time / max(dt, 1e-9) * 1.2)))
    gc_was = gc.isenabled()
    gc.disable()
    try:
        samples = [t.timeit(loops) / loops for _ in range(repeat)]
    finally:
        if gc_was:
            gc.enable()
    return Timing(samples)
