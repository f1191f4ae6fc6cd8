"""Input checking and shape handling shared by the façade classes.

Every public function funnels its array arguments through here, so that the
messages name the argument, the expected shape or dtype, and what came in.
dtype rule: float32 stays float32; every other real dtype becomes float64.
"""

from __future__ import annotations

from typing import NoReturn

import numpy as np

from .exceptions import NonFiniteError, ShapeError

_F64 = np.dtype(np.float64)
_F32 = np.dtype(np.float32)


def as_real(x, name: str, dtype=None) -> np.ndarray:
    """`x` as a float32/float64 ndarray (no copy when it already is one).

    Raises TypeError for strings, objects, complex and boolean data."""
    if type(x) is np.ndarray:
        a = x
    else:
        if isinstance(x, (str, bytes)):
            raise TypeError(f"{name} must be real numbers, got a string {x!r}")
        try:
            a = np.asarray(x)
        except (ValueError, TypeError) as e:
            raise TypeError(f"{name} must be an array of real numbers: {e}") from None
    dt = a.dtype
    if dtype is not None:
        if dt.kind not in "fiu":
            _bad_dtype(name, dt)
        return a.astype(dtype, copy=False)
    if dt is _F64 or dt == _F64 or dt == _F32:
        return a
    if dt.kind in "iuf":
        return a.astype(np.float64)
    _bad_dtype(name, dt)


def _bad_dtype(name, dt) -> NoReturn:
    kind = {"c": "complex", "b": "boolean", "O": "object", "U": "string", "S": "bytes"}.get(dt.kind, str(dt))
    raise TypeError(f"{name} must be real numbers (float or int), got {kind} data (dtype {dt})")


def common_dtype(*arrays: np.ndarray):
    """float32 only if every operand is float32."""
    return _F32 if all(a.dtype == _F32 for a in arrays) else _F64


def last_dim(a: np.ndarray, k: int, name: str, what: str) -> None:
    if a.ndim == 0 or a.shape[-1] != k:
        raise ShapeError(f"{name} must have shape (..., {k}) ({what}), got shape {a.shape}")


def bad_index(bad: np.ndarray, name: str, rows: bool = True) -> str:
    """``name[i]`` for the first True of ``bad`` (a mask the shape of the input), or
    ``name`` alone when the input is a single value: one row ``(k,)`` if ``rows`` (the
    last axis holds one value's components), else a scalar. The index counts values
    over the flattened batch dimensions, as the kernels' do."""
    if bad.ndim <= (1 if rows else 0):
        return name
    per_value = bad.reshape(-1, bad.shape[-1]).any(axis=1) if rows else bad.reshape(-1)
    return f"{name}[{int(np.flatnonzero(per_value)[0])}]"


def check_finite(a: np.ndarray, name: str, rows: bool = True) -> None:
    """NonFiniteError naming ``name`` (and the first bad value's index, see
    [`bad_index`][]) unless every element of ``a`` is finite."""
    ok = np.isfinite(a)
    if not ok.all():
        raise NonFiniteError(f"{bad_index(~ok, name, rows)} has a non-finite component (NaN or inf); expected finite values")


def flat(a: np.ndarray, k: int) -> np.ndarray:
    """C-contiguous `(n, k)` view (a copy only when `a` is not contiguous)."""
    return np.ascontiguousarray(a).reshape(-1, k)


def broadcast_pair(a: np.ndarray, b: np.ndarray, ka: int, kb: int, names: tuple[str, str]):
    """Two batches as `(n|1, ka)`, `(n|1, kb)` flat arrays plus the result's batch shape.

    Equal batch shapes, and a single element against any batch, pass without copying;
    other NumPy-broadcastable shapes are expanded."""
    sa, sb = a.shape[:-1], b.shape[:-1]
    if sa == sb:
        return flat(a, ka), flat(b, kb), sa
    try:
        shape = np.broadcast_shapes(sa, sb)
    except ValueError:
        raise ShapeError(
            f"{names[0]} with batch shape {sa} and {names[1]} with batch shape {sb} do not broadcast"
        ) from None
    na = int(np.prod(sa)) if sa else 1
    nb = int(np.prod(sb)) if sb else 1
    fa = flat(a, ka) if na == 1 else flat(np.broadcast_to(a, shape + (ka,)), ka)
    fb = flat(b, kb) if nb == 1 else flat(np.broadcast_to(b, shape + (kb,)), kb)
    return fa, fb, shape


def batch_shape(shapes, names) -> tuple:
    """``np.broadcast_shapes(*shapes)``, or ShapeError naming each operand and its shape."""
    try:
        return np.broadcast_shapes(*shapes)
    except ValueError:
        said = " and ".join(f"{n} with batch shape {s}" for n, s in zip(names, shapes))
        raise ShapeError(f"{said} do not broadcast") from None


def broadcast_rows(arrays, ks, names):
    """Any number of batches as `(n|1, k)` flat arrays, then the result's batch shape:
    [`broadcast_pair`][] for three operands and more."""
    shapes = [a.shape[:-1] for a in arrays]
    shape = batch_shape(shapes, names)
    out = []
    for a, k, s in zip(arrays, ks, shapes):
        one = (int(np.prod(s)) if s else 1) == 1
        out.append(flat(a, k) if one or s == shape else flat(np.broadcast_to(a, shape + (k,)), k))
    return (*out, shape)


def angles_in(x, name: str, degrees: bool) -> np.ndarray:
    a = as_real(x, name)
    if degrees:
        a = np.deg2rad(a).astype(a.dtype, copy=False)
    return a


def angles_out(a: np.ndarray, degrees: bool) -> np.ndarray:
    return np.rad2deg(a).astype(a.dtype, copy=False) if degrees else a
