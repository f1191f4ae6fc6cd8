"""Interpolation of 3D rotations: ``Slerp`` and ``RotationSpline`` (scipy's API and
results), and the functions ``nlerp`` and ``squad``.

Input checking and reshaping only; the interpolation formulas are in the Rust core
(``rotkit::so3::spline``, ``rotkit::so3::UnitQuaternion::{slerp, nlerp}``).
"""

from __future__ import annotations

import numpy as np

from . import _rotkit as _rk
from ._arrays import as_real, common_dtype, flat
from .exceptions import OutOfRangeError, ShapeError
from .rotation import Rotation, _wrap

__all__ = ["RotationSpline", "Slerp", "nlerp", "squad"]


def _keyframes(rotations, times, what: str):
    """Checks keyframes the way scipy's ``Slerp``/``RotationSpline`` do; returns
    ``(quats (N, 4), times (N,))`` in the rotations' dtype."""
    if not isinstance(rotations, Rotation):
        raise TypeError(f"`rotations` must be a `Rotation` instance, got {type(rotations).__name__}.")
    q = rotations._quat
    if q.ndim > 2:
        raise ShapeError("Rotations with more than 1 leading dimension are not supported.")
    if rotations.single or q.shape[0] < 2:
        n = "a single rotation" if rotations.single else f"{q.shape[0]} rotations"
        raise ShapeError(f"`rotations` must be a sequence of at least 2 rotations, got {n} ({what}).")
    t = as_real(times, "times").astype(q.dtype, copy=False)
    if t.ndim != 1:
        raise ShapeError(f"Expected times to be specified in a 1 dimensional array, got {t.ndim} dimensions.")
    if t.shape[0] != q.shape[0]:
        raise ShapeError(
            "Expected number of rotations to be equal to number of timestamps given, "
            f"got {q.shape[0]} rotations and {t.shape[0]} timestamps."
        )
    return np.ascontiguousarray(q), np.array(t, copy=True)


def _query(times, dtype):
    t = as_real(times, "times").astype(dtype, copy=False)
    if t.ndim > 1:
        raise ShapeError(f"`times` must be at most 1-dimensional, got shape {t.shape}.")
    # One time given as a scalar goes in as (1,), so that its errors carry no index.
    single = t.ndim == 0
    return single, np.ascontiguousarray(t).reshape((1,) if single else (-1, 1))


class Slerp:
    """Spherical linear interpolation of rotations between keyframes (scipy's ``Slerp``).

    Between consecutive keyframes the rotation turns about a fixed axis at a constant
    angular velocity, the shorter way: ``r(t) = qᵢ · exp(α ρᵢ)``, ``ρᵢ = log(qᵢ⁻¹ qᵢ₊₁)``,
    ``α = (t − tᵢ)/(tᵢ₊₁ − tᵢ)``.

    Parameters
    ----------
    times : array_like, shape (N,)
        Strictly increasing keyframe times, N ≥ 2.
    rotations : Rotation, shape (N,)
        The keyframes.

    Examples
    --------
    >>> import rotkit as rk
    >>> s = rk.Slerp([0, 1], rk.Rotation.from_euler("z", [0, 90], degrees=True))
    >>> s(0.5).as_euler("zyx", degrees=True).round(6)
    array([45.,  0.,  0.])
    """

    def __init__(self, times, rotations):
        q, t = _keyframes(rotations, times, "Slerp")
        self._q = q
        self.rotvecs = _rk.so3_slerp_keys(t.reshape(-1, 1), q)
        self.times = t
        self.timedelta = np.diff(t)
        self.rotations = _wrap(q[:-1].copy())

    def __call__(self, times) -> Rotation:
        """The interpolated rotations at ``times`` (scalar or 1-D), which must lie in
        ``[times[0], times[-1]]``."""
        single, t = _query(times, self._q.dtype)
        out = _rk.so3_slerp_eval(self.times.reshape(-1, 1), self._q, self.rotvecs, t)
        return _wrap(out[0] if single else out)


class RotationSpline:
    """Interpolation of rotations with continuous angular rate and acceleration
    (scipy's ``RotationSpline``).

    On each segment the rotation vector relative to the segment's first keyframe is
    a cubic in time; the angular rates at the interior keyframes are solved for so
    that the angular acceleration is continuous (Mayorov's method, as scipy). Times
    outside ``[times[0], times[-1]]`` extrapolate the end pieces, as scipy does.

    Parameters
    ----------
    times : array_like, shape (N,)
        Strictly increasing keyframe times, N ≥ 2.
    rotations : Rotation, shape (N,)
    """

    def __init__(self, times, rotations):
        if isinstance(rotations, Rotation):
            if rotations.single:
                raise ShapeError("`rotations` must be a sequence of rotations.")
            if rotations._quat.ndim == 2 and rotations._quat.shape[0] == 1:
                raise ShapeError("`rotations` must contain at least 2 rotations.")
        if isinstance(times, (list, tuple, np.ndarray)) and np.ndim(times) != 1:
            raise ShapeError("`times` must be 1-dimensional.")
        q, t = _keyframes(rotations, times, "RotationSpline")
        self._q = q
        self._coeffs = _rk.so3_spline_keys(t.reshape(-1, 1), q)
        self.times = t
        self.rotations = rotations

    def __call__(self, times, order: int = 0):
        """Rotations (``order=0``), angular rates in rad per time unit (``order=1``,
        shape (..., 3)) or angular accelerations (``order=2``) at ``times``."""
        if isinstance(order, bool) or order not in (0, 1, 2):
            raise OutOfRangeError(f"`order` must be 0, 1 or 2, got {order!r}.")
        single, t = _query(times, self._q.dtype)
        out = _rk.so3_spline_eval(self.times.reshape(-1, 1), self._q, self._coeffs, t, int(order))
        if order == 0:
            return _wrap(out[0] if single else out)
        return out[0] if single else out


def _pairwise(a: Rotation, b: Rotation, t, normalized_linear: bool) -> Rotation:
    for name, r in (("a", a), ("b", b)):
        if not isinstance(r, Rotation):
            raise TypeError(f"{name} must be a Rotation, got {type(r).__name__}")
    qa, qb = a._quat, b._quat
    tt = as_real(t, "t")
    dt = common_dtype(qa, qb)
    qa, qb, tt = qa.astype(dt, copy=False), qb.astype(dt, copy=False), tt.astype(dt, copy=False)
    try:
        shape = np.broadcast_shapes(qa.shape[:-1], qb.shape[:-1], tt.shape)
    except ValueError:
        raise ShapeError(
            f"a {qa.shape[:-1]}, b {qb.shape[:-1]} and t {tt.shape} batch shapes do not broadcast"
        ) from None
    fa = flat(qa, 4) if qa.ndim == 1 else flat(np.broadcast_to(qa, shape + (4,)), 4)
    fb = flat(qb, 4) if qb.ndim == 1 else flat(np.broadcast_to(qb, shape + (4,)), 4)
    ft = tt.reshape(1, 1) if tt.ndim == 0 else flat(np.broadcast_to(tt, shape)[..., None], 1)
    return _wrap(_rk.so3_slerp(fa, fb, ft, normalized_linear).reshape(shape + (4,)))


def nlerp(a: Rotation, b: Rotation, t) -> Rotation:
    """Normalized linear interpolation ``(a(1 − t) + b t)/|·|`` of quaternions, along the
    shorter arc, elementwise (``a``, ``b``, ``t`` broadcast). Same end points as slerp,
    cheaper, but the angle is not linear in ``t``."""
    return _pairwise(a, b, t, True)


def squad(times, rotations, t) -> Rotation:
    """Shoemake's spherical quadrangle interpolation through keyframes.

    ``squad(h) = slerp(slerp(qᵢ, qᵢ₊₁, h), slerp(sᵢ, sᵢ₊₁, h), 2h(1 − h))`` on the segment
    holding ``t``, with ``h`` the fraction of the segment and the control points
    ``sᵢ = qᵢ exp(−(log(qᵢ⁻¹qᵢ₊₁) + log(qᵢ⁻¹qᵢ₋₁))/4)`` (``s₀ = q₀``, ``s_{N−1} = q_{N−1}``).
    It passes through the keyframes with a continuous angular rate; with two keyframes
    it is slerp. ``times`` and ``rotations`` are checked as for :class:`Slerp`, and ``t``
    must lie in ``[times[0], times[-1]]``.
    """
    q, kt = _keyframes(rotations, times, "squad")
    kt = kt.reshape(-1, 1)
    s = _rk.so3_squad_keys(kt, q)
    single, tq = _query(t, q.dtype)
    out = _rk.so3_squad_eval(kt, q, s, tq)
    return _wrap(out[0] if single else out)
