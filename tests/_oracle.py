"""Helpers shared by the scipy-oracle tests."""

import numpy as np


def quat_dist(a, b) -> float:
    """max over the batch of min(|a − b|, |a + b|), in NumPy (q and −q are one rotation)."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    d = np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))
    return float(np.max(d)) if d.size else 0.0
