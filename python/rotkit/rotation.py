"""3D rotations: ``rotkit.Rotation``, a drop-in for ``scipy.spatial.transform.Rotation``.

A ``Rotation`` stores unit quaternions of shape ``(..., 4)`` in scalar-last order
``x, y, z, w``, as scipy does. Rotations are active: ``R.apply(v)`` turns ``v``.
``(A * B).apply(v) == A.apply(B.apply(v))``. Every formula is in the Rust core.
"""

from __future__ import annotations

import copy as _copy
import math
import sys
import warnings

import numpy as np

from . import _rotkit as _rk
from ._arrays import angles_in, angles_out, as_real, broadcast_pair, check_finite, common_dtype, flat, last_dim
from ._rng import NOT_GIVEN as _NOT_GIVEN, generator as _rng_generator, scipy_signature as _scipy_signature
from .exceptions import GimbalLockWarning
from .quaternion import Quaternion

__all__ = ["Rotation"]


# A module-level name: looking up `object` and then its attribute costs a tenth of a
# single-rotation call.
_new = object.__new__
_matrix1 = _rk._matrix1


def _wrap(quat: np.ndarray, out=None) -> "Rotation":
    r = _new(Rotation)
    r._quat = quat
    if out is not None:
        r._quat_out = out
    return r


def _shaped(r: "Rotation", shape: tuple) -> "Rotation":
    """``r`` with its arrays (the stored quaternions and any ``_quat_out``) reshaped."""
    return _wrap(r._quat.reshape(shape), None if r._quat_out is None else r._quat_out.reshape(shape))


def _outs(rots) -> list | None:
    """The quaternions ``as_quat`` returns, for each rotation, when any of them keeps a
    ``_quat_out``; else None (the common case)."""
    if all(r._quat_out is None for r in rots):
        return None
    return [r._quat if r._quat_out is None else r._quat_out for r in rots]


def _gimbal(locked: bool, suppress: bool) -> None:
    if locked and not suppress:
        warnings.warn(
            "Gimbal lock detected. Setting third angle to zero since it is not possible "
            "to uniquely determine all angles.",
            GimbalLockWarning,
            stacklevel=3,
        )


def _batch_shape(num, shape) -> tuple:
    """The batch shape from scipy's ``num=`` or ``shape=`` (one of them, or neither for one rotation)."""
    if num is not None and shape is not None:
        raise ValueError("Only one of `num` or `shape` can be specified.")
    if shape is None:
        return () if num is None else (_num(num, "num"),)
    if isinstance(shape, (int, np.integer)) and not isinstance(shape, bool):
        shape = (shape,)
    if not isinstance(shape, tuple) or not all(isinstance(d, (int, np.integer)) and not isinstance(d, bool) for d in shape):
        raise ValueError(f"`shape` must be an int or a tuple of ints or None, got {shape!r}.")
    if any(d < 0 for d in shape):
        raise ValueError(f"`shape` must have non-negative entries, got {shape!r}.")
    return tuple(int(d) for d in shape)


def _broadcast(sa: tuple, sb: tuple, message: str) -> tuple:
    """``np.broadcast_shapes(sa, sb)``, or ValueError with ``message.format(sa, sb)``
    (which scipy's tests match); the message is only formatted on failure."""
    if sa == sb:
        return sa
    try:
        return np.broadcast_shapes(sa, sb)
    except ValueError:
        raise ValueError(message.format(sa, sb)) from None


def _num(num, name: str) -> int:
    if isinstance(num, bool) or not isinstance(num, (int, np.integer)):
        raise TypeError(f"{name} must be an integer or None, got {type(num).__name__}")
    if num < 0:
        raise ValueError(f"{name} must be non-negative, got {num}")
    return int(num)


def _from_scipy(other) -> "Rotation | None":
    """``other`` as a rotkit Rotation if it is a ``scipy.spatial.transform.Rotation``,
    else None. scipy is only looked up among the imported modules: if it was never
    imported, ``other`` cannot be one of its rotations (and rotkit does not import it)."""
    mod = sys.modules.get("scipy.spatial.transform")
    if mod is not None and isinstance(other, getattr(mod, "Rotation", ())):
        return Rotation.from_scipy(other)
    return None


def _rotation_arg(other, name: str = "other") -> "Rotation":
    """``other`` as a rotkit Rotation (a scipy one is converted), or TypeError."""
    if isinstance(other, Rotation):
        return other
    r = _from_scipy(other)
    if r is None:
        raise TypeError(f"{name} must be a Rotation, got {type(other).__name__}")
    return r


class Rotation(_rk._RotationBase):
    """Rotations in 3 dimensions, stored as unit quaternions.

    The same interface as ``scipy.spatial.transform.Rotation``: ``from_*``
    constructors, ``as_*`` readers, ``apply``, ``*``, ``inv``, ``**``, indexing and
    pickling, plus ``slerp``, ``angle_to``, ``as_quaternion`` and scipy interop.

    Parameters
    ----------
    quat : array_like, shape (..., 4)
        Quaternions in scalar-last order unless ``scalar_first``.
    normalize : bool
        Normalize ``quat`` (the default). ``False`` trusts that it is unit.
    copy : bool
        Accepted for scipy compatibility; the input is never modified either way.
    scalar_first : bool
        Read ``quat`` as ``w, x, y, z``.

    Examples
    --------
    >>> import rotkit as rk
    >>> r = rk.Rotation.from_euler("ZYX", [68, 122, 248], degrees=True)
    >>> r.as_quat(scalar_first=True).round(8)
    array([ 0.18071281,  0.60670195, -0.18071281, -0.75272738])
    """

    # The quaternions live in `_quat`, an attribute of the compiled base class: an
    # array (..., 4), or one row held inline until first read (crates/rotkit-python/
    # src/holder.rs). `_quat_out`, also of the base, is None or what `as_quat` returns
    # instead: `from_quat` stores float32 quaternions that are unit to rounding as
    # given, so that every reader computes from the exact rotation given, and keeps
    # their normalized value (scipy's) for `as_quat` where it differs. Indexing,
    # assignment, concatenation, copies, pickles and `inv` carry it.
    #
    # No __slots__: instances take new attributes, as scipy's do (third-party code
    # such as weldx tags rotations with `setattr`). Copies and pickles keep them (scipy's
    # drop them); results of operations start without.

    def __init__(self, quat, normalize: bool = True, copy: bool = True, scalar_first: bool = False):
        if isinstance(quat, Quaternion):  # its own order, w, x, y, z (see from_quat)
            quat, scalar_first = quat._q, True
        q = as_real(quat, "quat")
        last_dim(q, 4, "quat", "quaternions")
        if normalize:
            r = _rk.so3_from_quat(q.reshape(-1, 4) if q.ndim > 2 else q, bool(scalar_first), Rotation)
            self._quat = r._quat.reshape(q.shape)
            if r._quat_out is not None:
                self._quat_out = r._quat_out.reshape(q.shape)
        else:
            q = q[..., [1, 2, 3, 0]] if scalar_first else q
            self._quat = np.array(q, copy=True)

    # ================================================================== construction
    @staticmethod
    def from_quat(quat, *, scalar_first: bool = False) -> "Rotation":
        """From quaternions, shape ``(..., 4)``: ``x, y, z, w`` (or ``w, x, y, z`` with
        ``scalar_first=True``), normalized. ValueError on a zero or non-finite one.

        ``quat`` may also be a :class:`rotkit.Quaternion` (one or a batch), whose
        components are read as what they are, ``w + xi + yj + zk``: it states its own
        order, so ``scalar_first`` does not apply to it and is ignored."""
        if isinstance(quat, Quaternion):
            return Rotation.from_quat(quat._q, scalar_first=True)
        q = as_real(quat, "quat")
        nd = q.ndim
        if nd == 0 or q.shape[-1] != 4:
            raise ValueError(f"Expected `quat` to have shape (..., 4), got {q.shape}.")
        # _rk gives (4,) for (4,) and (n, 4) for (n, 4): a reshape (a NumPy view, a
        # fifth of a single-rotation call) only for more leading dimensions. Given the
        # class, _rk also builds the Rotation (cheaper than from here).
        if nd <= 2:
            return _rk.so3_from_quat(q, bool(scalar_first), Rotation)
        return _shaped(_rk.so3_from_quat(q.reshape(-1, 4), bool(scalar_first), Rotation), q.shape)

    @staticmethod
    def from_matrix(matrix, *, assume_valid: bool = False) -> "Rotation":
        """From rotation matrices, shape ``(..., 3, 3)``.

        An orthogonal matrix is read by Shepperd/Markley's method; a non-orthogonal
        one is first projected to the nearest rotation (the polar factor). A matrix
        with ``det <= 0`` (reflection or singular) or non-finite entries raises
        ValueError. ``assume_valid`` is accepted for scipy compatibility and changes
        nothing: rotkit always checks (it costs little and never gives a wrong answer)."""
        m = as_real(matrix, "matrix")
        if m.ndim < 2 or m.shape[-2:] != (3, 3):
            raise ValueError(f"Expected `matrix` to have shape (..., 3, 3), got {m.shape}")
        if m.ndim == 2:  # one matrix: a (9,) row in, a (4,) row out
            return _rk.so3_from_matrix(m.reshape(9), Rotation)
        return _wrap(_rk.so3_from_matrix(flat(m, 9)).reshape(m.shape[:-2] + (4,)))

    @staticmethod
    def from_rotvec(rotvec, degrees: bool = False) -> "Rotation":
        """From rotation vectors (axis × angle), shape ``(..., 3)``."""
        v = angles_in(rotvec, "rotvec", degrees)
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected `rot_vec` to have shape (..., 3), got {v.shape}")
        if v.ndim <= 2:
            return _rk.so3_from_rotvec(v, Rotation)
        return _wrap(_rk.so3_from_rotvec(v).reshape(v.shape[:-1] + (4,)))

    @staticmethod
    def from_mrp(mrp) -> "Rotation":
        """From modified Rodrigues parameters ``n tan(θ/4)``, shape ``(..., 3)``."""
        p = as_real(mrp, "mrp")
        if p.ndim == 0 or p.shape[-1] != 3:
            raise ValueError(f"Expected `mrp` to have shape (..., 3), got {p.shape}")
        r = _rk.so3_from_mrp(p)
        return _wrap(r if p.ndim <= 2 else r.reshape(p.shape[:-1] + (4,)))

    @staticmethod
    def from_euler(seq: str, angles, degrees: bool = False) -> "Rotation":
        """From Euler angles.

        Parameters
        ----------
        seq : str
            1 to 3 letters of ``xyz``: upper case intrinsic (``"ZYX"`` = z-y'-x''),
            lower case extrinsic.
        angles : float or array_like, shape (..., len(seq))
            Radians unless ``degrees``. A scalar is one angle (one axis). As in
            scipy 1.17, the last axis holds the angles of one rotation, so for one
            axis N rotations take shape ``(N, 1)``.
        """
        if not isinstance(seq, str):
            raise TypeError(f"seq must be a str, got {type(seq).__name__}")
        a = angles_in(angles, "angles", degrees)
        # As scipy 1.17: a scalar is one angle; the last axis always holds len(seq) angles.
        if a.ndim == 0:
            a = a.reshape(1)
        if a.shape[-1] != len(seq):
            # The sequence is checked first (scipy's order of errors), then the shape.
            n_axes, _ = _rk.euler_check(seq)
            raise ValueError(
                "Expected last dimension of `angles` to match number of sequence axes specified, "
                f"got angles of shape {a.shape} for seq {seq!r} ({n_axes} axes)."
            )
        if a.ndim <= 2:
            return _rk.so3_from_euler(seq, a, Rotation)  # checks `seq` itself
        return _wrap(_rk.so3_from_euler(seq, a).reshape(a.shape[:-1] + (4,)))

    @staticmethod
    def from_davenport(axes, order: str, angles, degrees: bool = False) -> "Rotation":
        """From Davenport angles about ``axes`` (shape ``(3, 3)``, each row an axis; consecutive
        axes orthogonal), ``order`` ``'e'``/``'extrinsic'`` or ``'i'``/``'intrinsic'``."""
        intrinsic = _order(order)
        ax, n = _davenport_axes(axes)
        a = angles_in(angles, "angles", degrees)
        if a.ndim == 0:
            a = a.reshape(1)
        try:
            np.broadcast_shapes(ax.shape[:-2] + (n,), a.shape)
            ok = a.shape[-1] == n
        except ValueError:
            ok = False
        if not ok:
            raise ValueError(f"Expected `angles` to match number of axes, got {a.shape} angles and {ax.shape[:-2] + (n, 3)} axes.")
        check_finite(a, "angles")
        # Zero angles about the axes that complete the frame: a zero turn is the identity.
        dt = common_dtype(ax, a)
        if n < 3:
            a = np.concatenate([a, np.zeros(a.shape[:-1] + (3 - n,), dtype=a.dtype)], axis=-1)
        fa, fb, shape = broadcast_pair(ax.reshape(ax.shape[:-2] + (9,)).astype(dt, copy=False), a.astype(dt, copy=False), 9, 3, ("axes", "angles"))
        return _wrap(_rk.so3_from_davenport(fa, intrinsic, fb).reshape(shape + (4,)))

    @staticmethod
    def identity(num: int | None = None, *, shape=None) -> "Rotation":
        """The identity rotation, ``num`` of them, or an array of ``shape``."""
        shp = _batch_shape(num, shape)
        q = np.zeros(shp + (4,))
        q[..., 3] = 1.0
        return _wrap(q)

    @staticmethod
    @_scipy_signature("num", ("shape",))
    def random(_num=None, _rng=_NOT_GIVEN, /, *, num=None, rng=_NOT_GIVEN, shape=None, random_state=_NOT_GIVEN) -> "Rotation":
        """Rotations uniformly distributed on SO(3) (Haar measure): Gaussian 4-vectors,
        normalized, drawn exactly as scipy 1.17 draws them, so the same seed gives the
        same rotations.

        Parameters
        ----------
        num : int, optional
            How many; None for one rotation. Or ``shape``, a batch shape.
        rng : optional
            By keyword, anything ``numpy.random.default_rng`` takes (an int seeds a new
            ``Generator``; None draws fresh entropy). By position, the legacy meaning of
            ``random_state``, as in scipy.
        random_state : int, numpy.random.RandomState or Generator, optional
            scipy's older name: an int seeds a new ``RandomState``; None is NumPy's global
            ``RandomState``. With neither ``rng`` nor ``random_state`` the draws come from
            that global state, so ``np.random.seed`` makes them repeatable (see
            :mod:`rotkit._rng`)."""
        if num is not None and _num is not None:
            raise TypeError("random() got multiple values for argument 'num'")
        g = _rng_generator("random", _rng, rng, random_state)
        shp = _batch_shape(_num if num is None else num, shape)
        return Rotation.from_quat(g.normal(size=shp + (4,)))

    @staticmethod
    def concatenate(rotations) -> "Rotation":
        """Join rotations (single or batched; rotkit's or scipy's) into one batch. One
        Rotation given alone comes back as a copy, as in scipy."""
        if not isinstance(rotations, Rotation):
            rotations = _from_scipy(rotations) or rotations
        if isinstance(rotations, Rotation):  # a copy, single or not, as scipy
            o = rotations._quat_out
            return _wrap(rotations._quat.copy(), None if o is None else o.copy())
        try:  # scipy rotations among them are converted
            rots = [_rotation_arg(r) for r in rotations]
        except TypeError:
            raise TypeError("input must contain Rotation objects only") from None
        if not rots:
            return _wrap(np.zeros((0, 4)))
        outs = _outs(rots)
        return _wrap(
            np.concatenate([np.atleast_2d(r._quat) for r in rots]),
            None if outs is None else np.concatenate([np.atleast_2d(o) for o in outs]),
        )

    @classmethod
    def create_group(cls, group: str, axis: str = "Z") -> "Rotation":
        """A finite rotation group: ``'I'``, ``'O'``, ``'T'``, ``'Dn'`` or ``'Cn'`` (see scipy)."""
        from ._groups import create_group

        return create_group(cls, group, axis)

    # ================================================================== readers
    def as_quat(self, canonical: bool = False, *, scalar_first: bool = False) -> np.ndarray:
        """Unit quaternions, shape ``(..., 4)``: ``x, y, z, w`` (or ``w, x, y, z``).
        ``canonical`` picks ``w >= 0`` (ties broken by the first non-zero of x, y, z)."""
        q = self._quat if self._quat_out is None else self._quat_out
        if q.ndim == 1 and not canonical and not scalar_first:
            return q.copy()  # (NumPy's copy is the cheaper call for one row; the kernel, split over threads, for many)
        r = _rk.so3_to_quat(q, bool(canonical), bool(scalar_first))
        return r if q.ndim <= 2 else r.reshape(q.shape)

    def as_matrix(self, out=None) -> np.ndarray:
        """Rotation matrices, shape ``(..., 3, 3)``, into ``out`` if given (same shape and dtype,
        C-contiguous), which avoids allocating for large batches."""
        q = self._quat
        if out is None:
            if q.ndim == 1:
                return _matrix1(q)
            return _rk.so3_to_matrix(q).reshape(q.shape[:-1] + (3, 3))
        _check_out(out, q.shape[:-1] + (3, 3), q.dtype)
        _rk.so3_to_matrix(flat(q, 4), out.reshape(-1, 9))
        return out

    def as_rotvec(self, degrees: bool = False) -> np.ndarray:
        """Rotation vectors, shape ``(..., 3)``, with angle in [0, π]."""
        q = self._quat
        r = _rk.so3_to_rotvec(q)
        return angles_out(r if q.ndim <= 2 else r.reshape(q.shape[:-1] + (3,)), degrees)

    def as_mrp(self) -> np.ndarray:
        """Modified Rodrigues parameters, shape ``(..., 3)``, of norm ≤ 1."""
        q = self._quat
        r = _rk.so3_to_mrp(q)
        return r if q.ndim <= 2 else r.reshape(q.shape[:-1] + (3,))

    def as_euler(self, seq: str, degrees: bool = False, *, suppress_warnings: bool = False) -> np.ndarray:
        """Euler angles for a 3-axis ``seq``, shape ``(..., 3)``, by Bernardes & Viollet (2022).

        Tait–Bryan ranges [−π, π] × [−π/2, π/2] × [−π, π]; proper Euler [−π, π] × [0, π] × [−π, π].
        At gimbal lock a :class:`GimbalLockWarning` is raised unless ``suppress_warnings``."""
        if type(seq) is not str or len(seq) != 3:
            # The checks with scipy's messages; a 3-letter str is checked by the kernel.
            if not isinstance(seq, str):
                raise TypeError(f"seq must be a str, got {type(seq).__name__}")
            n_axes, _ = _rk.euler_check(seq)  # names `seq` and what is wrong with it
            if n_axes != 3:
                raise ValueError(f"Expected 3 axes in `seq` to convert to Euler angles, got {seq!r} ({n_axes} axes).")
        q = self._quat
        ang, locked = _rk.so3_to_euler(seq, q)
        if locked and not suppress_warnings:
            _gimbal(locked, suppress_warnings)
        return angles_out(ang if q.ndim <= 2 else ang.reshape(q.shape[:-1] + (3,)), degrees)

    def as_davenport(self, axes, order: str, degrees: bool = False, *, suppress_warnings: bool = False) -> np.ndarray:
        """Davenport angles about ``axes`` (shape ``(3, 3)``, consecutive axes orthogonal)."""
        intrinsic = _order(order)
        ax, n = _davenport_axes(axes)
        if n != 3:
            raise ValueError(f"Expected 3 axes, got {ax.shape[:-2] + (n, 3)}.")
        q = self._quat
        dt = q.dtype
        fa, fq, shape = broadcast_pair(ax.reshape(ax.shape[:-2] + (9,)).astype(dt, copy=False), q, 9, 4, ("axes", "rotations"))
        ang, locked = _rk.so3_to_davenport(fa, intrinsic, fq)
        _gimbal(locked, suppress_warnings)
        return angles_out(ang.reshape(shape + (3,)), degrees)

    def as_quaternion(self):
        """The unit quaternions as a :class:`rotkit.Quaternion` (``w, x, y, z``), for the algebra."""
        from .quaternion import Quaternion

        return Quaternion.from_xyzw(self._quat if self._quat_out is None else self._quat_out)

    # ================================================================== operations
    def apply(self, vectors, inverse: bool = False, out=None) -> np.ndarray:
        """Turn vectors, shape ``(..., 3)``, by the rotations (``q v q*``), or by their
        inverses. One rotation with N vectors, N with N, or N with one. ``out`` is
        an optional preallocated result array."""
        q = self._quat
        if out is None and q.ndim == 1 and type(vectors) is np.ndarray and vectors.shape == (3,) and vectors.dtype is q.dtype:
            # One rotation, one vector: straight to the kernel (which checks finiteness).
            return _rk.so3_apply(q, vectors, bool(inverse))
        v = as_real(vectors, "vectors")
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected input of shape (3,) or (P, 3), got {v.shape}.")
        # (a NaN or inf vector is rejected by the kernel, before it writes anything)
        q = self._quat
        if v.dtype != q.dtype:
            dt = common_dtype(q, v)
            q, v = q.astype(dt, copy=False), v.astype(dt, copy=False)
        sq, sv = q.shape[:-1], v.shape[:-1]
        _broadcast(sq, sv, "Cannot broadcast {} rotations to {} vectors: `vectors` must have batch "
                   "shape () or one that broadcasts with the rotations'.")
        a, b, shape = broadcast_pair(q, v, 4, 3, ("rotations", "vectors"))
        if out is None:
            return _rk.so3_apply(a, b, bool(inverse)).reshape(shape + (3,))
        _check_out(out, shape + (3,), q.dtype)
        _rk.so3_apply(a, b, bool(inverse), out.reshape(-1, 3))
        return out

    def __mul__(self, other) -> "Rotation":
        """Composition: ``(p * q).apply(v) == p.apply(q.apply(v))``."""
        # Replaced below the class by a C method that takes one rotation each (the
        # common case in control loops) itself and calls this for everything else.
        if not isinstance(other, Rotation):
            other = _from_scipy(other)  # rotkit * scipy is a rotkit Rotation
            if other is None:
                return NotImplemented
        a, b = self._quat, other._quat
        if a.dtype != b.dtype:
            a, b = a.astype(np.float64), b.astype(np.float64)
        sa, sb = a.shape[:-1], b.shape[:-1]
        if sa != sb:
            _broadcast(sa, sb, "Cannot broadcast {} rotations in first to {} rotations in second object.")
        fa, fb, shape = broadcast_pair(a, b, 4, 4, ("self", "other"))
        return _wrap(_rk.so3_compose(fa, fb).reshape(shape + (4,)))

    def __rmul__(self, other) -> "Rotation":
        """``scipy_rotation * self``: scipy's ``__mul__`` gives way to this for any other
        type, and the composition is a rotkit Rotation."""
        o = _from_scipy(other)
        if o is None:
            return NotImplemented
        return o * self

    def inv(self) -> "Rotation":
        """The inverse rotations."""
        # Replaced below the class by a C method, as __mul__.
        q, o = self._quat, self._quat_out
        if o is not None:
            return _wrap(_rk.so3_inverse(q).reshape(q.shape), _rk.so3_inverse(o).reshape(o.shape))
        if q.ndim <= 2:
            return _rk.so3_inverse(q, Rotation)
        return _wrap(_rk.so3_inverse(q).reshape(q.shape))

    def __pow__(self, n, modulus=None) -> "Rotation":
        """``R ** n``: the rotation about the same axis by ``n`` times its angle in [0, π].
        ``n`` is a real number (or an array of shape ``()`` or ``(1,)``, as scipy)."""
        if modulus is not None:
            raise NotImplementedError("modulus not supported")
        q = self._quat
        if isinstance(n, np.ndarray):
            # As scipy: an array exponent is a scalar in disguise, shape () or (1,); the
            # result takes the dtype the two promote to.
            if n.shape == (1,):
                n = n[0]
            elif n.ndim != 0:
                raise ValueError(f"Array exponent must be a scalar, got shape {n.shape}.")
            t = as_real(n, "n")
            dt = common_dtype(q, t)
            q, t = q.astype(dt, copy=False), t.astype(dt, copy=False)
        else:
            t = as_real(n, "n").astype(q.dtype, copy=False)
            if t.ndim != 0:
                raise ValueError(f"Array exponent must be a scalar, got shape {t.shape}.")
        tn = float(t)
        if not np.isfinite(tn):
            raise ValueError(f"the exponent n must be finite, got {tn}")
        if tn == -1 and q.dtype == self._quat.dtype:
            return self.inv()
        if tn == 1 and q.dtype == self._quat.dtype:
            o = self._quat_out
            return _wrap(q.copy(), None if o is None else o.copy())
        if tn == -1:
            return _wrap(_rk.so3_inverse(q).reshape(q.shape))
        if tn == 1:
            return _wrap(q.copy())
        if tn == 0:
            return _wrap(np.broadcast_to(np.array([0, 0, 0, 1], dtype=q.dtype), q.shape).copy())
        return _wrap(_rk.so3_powf(q, t.reshape(1, 1)).reshape(q.shape))

    def magnitude(self) -> np.ndarray:
        """Rotation angles in [0, π], ``2·atan2(|v|, |w|)``."""
        q = self._quat
        m = _rk.so3_magnitude(q).reshape(q.shape[:-1])
        return m[()] if m.ndim == 0 else m

    def angle_to(self, other: "Rotation") -> np.ndarray:
        """The geodesic angle to ``other`` in [0, π], accurate at tiny angles."""
        other = _rotation_arg(other)
        a, b = self._quat, other._quat
        dt = common_dtype(a, b)
        fa, fb, shape = broadcast_pair(a.astype(dt, copy=False), b.astype(dt, copy=False), 4, 4, ("self", "other"))
        m = _rk.so3_angle_to(fa, fb).reshape(shape)
        return m[()] if m.ndim == 0 else m

    def approx_equal(self, other: "Rotation", atol=None, degrees: bool = False) -> np.ndarray:
        """Whether the rotations are within ``atol`` (default 1e-8 rad) of ``other``.

        A boolean array of the broadcast shape of the two batches, and of shape ``(1,)``
        when both are single rotations, as scipy's."""
        other = _rotation_arg(other)
        if atol is None:
            if degrees:
                warnings.warn("atol must be set to use the degrees flag, defaulting to 1e-8 radians.", stacklevel=2)
            atol = 1e-8
        elif degrees:
            atol = np.deg2rad(atol)
        sa, sb = self._quat.shape[:-1], other._quat.shape[:-1]
        _broadcast(sa, sb, "Expected broadcastable shapes in both rotations, got {} rotations in first "
                   "and {} rotations in second object.")
        return np.atleast_1d((other * self.inv()).magnitude() < atol)

    def slerp(self, other: "Rotation", t) -> "Rotation":
        """Spherical linear interpolation to ``other`` along the shorter arc, elementwise
        (``t`` broadcasts). ``t = 0`` gives ``self``, ``t = 1`` gives ``other``."""
        other = _rotation_arg(other)
        a, b = self._quat, other._quat
        if type(t) is float and a.ndim == 1 and b.ndim == 1 and a.dtype is b.dtype:
            # One rotation each and a Python float: straight to the kernel.
            if not math.isfinite(t):
                raise ValueError("t[0] has a non-finite component (NaN or inf); expected finite values")
            return _rk.so3_slerp_one(a, b, t, False, Rotation)
        tt = as_real(t, "t")
        check_finite(tt, "t")
        dt = common_dtype(a, b)
        a, b, tt = a.astype(dt, copy=False), b.astype(dt, copy=False), tt.astype(dt, copy=False)
        shape = np.broadcast_shapes(a.shape[:-1], b.shape[:-1], tt.shape)
        fa = flat(a, 4) if a.ndim == 1 else flat(np.broadcast_to(a, shape + (4,)), 4)
        fb = flat(b, 4) if b.ndim == 1 else flat(np.broadcast_to(b, shape + (4,)), 4)
        ft = tt.reshape(1, 1) if tt.ndim == 0 else flat(np.broadcast_to(tt, shape)[..., None], 1)
        out = _rk.so3_slerp(fa, fb, ft, False).reshape(shape + (4,))
        return _wrap(out)

    # ================================================================== statistics (see _align.py)
    def mean(self, weights=None, axis=None) -> "Rotation":
        """The chordal L2 mean: the top eigenvector of ``Σ wᵢ qᵢ qᵢᵀ`` (sign-independent).
        Where it is not unique (e.g. two rotations π apart, equally weighted) one of the
        means is returned, as scipy does, with a RuntimeWarning (see ``rotkit._align.mean``)."""
        from ._align import mean

        return mean(self, weights=weights, axis=axis)

    def reduce(self, left=None, right=None, return_indices: bool = False):
        """Reduce each rotation by the groups ``left``/``right`` to the one of smallest magnitude (scipy's)."""
        from ._align import reduce

        return reduce(self, left=left, right=right, return_indices=return_indices)

    @staticmethod
    def align_vectors(a, b, weights=None, return_sensitivity: bool = False):
        """The rotation that best maps ``b`` onto ``a`` (Wahba/Kabsch), with rssd (and sensitivity)."""
        from ._align import align_vectors

        return align_vectors(a, b, weights=weights, return_sensitivity=return_sensitivity)

    # ================================================================== container
    @property
    def single(self) -> bool:
        """Whether this is one rotation rather than a batch."""
        return self._quat.ndim == 1

    @property
    def shape(self) -> tuple:
        """The batch shape; ``()`` for a single rotation."""
        return self._quat.shape[:-1]

    def __len__(self) -> int:
        if self._quat.ndim == 1:
            raise TypeError("Single rotation has no len().")
        return self._quat.shape[0]

    def __bool__(self) -> bool:
        return True

    def __getitem__(self, indexer) -> "Rotation":
        if self._quat.ndim == 1:
            raise TypeError("Single rotation is not subscriptable.")
        if isinstance(indexer, tuple):
            indexer = indexer + (slice(None),)
        q = self._quat[indexer]
        if q.ndim == 0 or q.shape[-1] != 4:
            raise IndexError(f"index {indexer!r} does not select whole rotations")
        # A copy, never a view: setting items of the result must not change ``self``.
        o = self._quat_out
        return _wrap(np.array(q, copy=True, order="C"), None if o is None else np.array(o[indexer], copy=True, order="C"))

    def __setitem__(self, indexer, value: "Rotation") -> None:
        if self._quat.ndim == 1:
            raise TypeError("Single rotation is not subscriptable.")
        if not isinstance(value, Rotation):
            raise TypeError("value must be a Rotation object")
        if isinstance(indexer, tuple):
            indexer = indexer + (slice(None),)
        o, vo = self._quat_out, value._quat_out
        if o is None and vo is not None:
            o = self._quat.copy()
        if o is not None:
            o[indexer] = value._quat if vo is None else vo
        self._quat[indexer] = value._quat
        self._quat_out = o

    def __iter__(self):
        if self._quat.ndim == 1:
            raise TypeError("Single rotation is not iterable.")
        for i in range(self._quat.shape[0]):
            yield self[i]

    def __getstate__(self):
        # (quat, single[, quat_out[, attributes]]): the first two are scipy's state, and
        # older rotkit pickles have two or three items.
        d = self.__dict__
        if d:
            return (self._quat, self._quat.ndim == 1, self._quat_out, dict(d))
        if self._quat_out is None:
            return (self._quat, self._quat.ndim == 1)
        return (self._quat, self._quat.ndim == 1, self._quat_out)

    def __setstate__(self, state):
        quat = state[0]
        self._quat = np.array(quat, copy=True)
        if len(state) > 2 and state[2] is not None:
            self._quat_out = np.array(state[2], copy=True)
        if len(state) > 3:
            self.__dict__.update(state[3])

    def __copy__(self):
        """A copy of the same class, with copies of the arrays and the same attributes."""
        o = self._quat_out
        r = _new(type(self))
        r._quat = self._quat.copy()
        if o is not None:
            r._quat_out = o.copy()
        if self.__dict__:
            r.__dict__.update(self.__dict__)
        return r

    def __deepcopy__(self, memo):
        r = self.__copy__()
        memo[id(self)] = r
        if r.__dict__:
            r.__dict__.update(_copy.deepcopy(self.__dict__, memo))
        return r

    def __repr__(self) -> str:
        m = f"{self.as_matrix()!r}".splitlines()
        m[0] = "Rotation.from_matrix(" + m[0]
        for i in range(1, len(m)):
            m[i] = "                     " + m[i]
        m[-1] += ")"
        return "\n".join(m)

    # ================================================================== interop
    @staticmethod
    def from_scipy(r) -> "Rotation":
        """From a ``scipy.spatial.transform.Rotation``."""
        return Rotation.from_quat(r.as_quat())

    def to_scipy(self):
        """As a ``scipy.spatial.transform.Rotation`` (scipy imported here, lazily)."""
        from scipy.spatial.transform import Rotation as ScipyRotation

        return ScipyRotation.from_quat(self._quat)


# The single-call entry points: compiled versions of four constructors that take a
# NumPy float array of one or n rows with no options straight to the kernel, and hand
# every other call to the Python implementation above, unchanged (rotkit._rotkit's
# `fast` module: the Python frame and checks were half of a single from_quat).
_py_from_quat, _py_from_rotvec = Rotation.from_quat, Rotation.from_rotvec
_py_from_matrix, _py_from_euler = Rotation.from_matrix, Rotation.from_euler
_rk._register_fast(Rotation, np.ndarray, _py_from_quat, _py_from_rotvec, _py_from_matrix, _py_from_euler)
# The single-rotation cases of these methods run as C methods of the class
# (crates/rotkit-python/src/methods.rs): no Python frame, and a product's row held
# inline. Every other call goes to the Python method above, passed as the fallback,
# whose docstring the C method takes.
for _name, _which, _sig in (
    ("__mul__", "rotation_mul", "($self, other, /)"),
    ("inv", "rotation_inv", "($self, /)"),
    ("as_quat", "rotation_as_quat", "($self, /, canonical=False, *, scalar_first=False)"),
    ("as_matrix", "rotation_as_matrix", "($self, /, out=None)"),
    ("as_rotvec", "rotation_as_rotvec", "($self, /, degrees=False)"),
    ("apply", "rotation_apply", "($self, /, vectors, inverse=False, out=None)"),
    ("slerp", "rotation_slerp", "($self, /, other, t)"),
):
    _rk._install_method(Rotation, _name, _which, getattr(Rotation, _name), np.ndarray, _sig)
del _name, _which, _sig
Rotation.from_quat = staticmethod(_rk._from_quat)
Rotation.from_rotvec = staticmethod(_rk._from_rotvec)
Rotation.from_matrix = staticmethod(_rk._from_matrix)
Rotation.from_euler = staticmethod(_rk._from_euler)


def _order(order) -> bool:
    """True for intrinsic."""
    if order in ("e", "extrinsic"):
        return False
    if order in ("i", "intrinsic"):
        return True
    raise ValueError(
        "order should be 'e'/'extrinsic' for extrinsic sequences or 'i'/'intrinsic' for intrinsic "
        f"sequences, got {order!r}"
    )


def _davenport_axes(axes) -> tuple[np.ndarray, int]:
    """Axes ``(..., n, 3)`` (n = 1 to 3) as ``(..., 3, 3)`` unit rows, consecutive ones
    orthogonal, completed to three by the core (``rotkit::euler::davenport_frame``), and n."""
    ax = as_real(axes, "axes")
    if ax.ndim == 1:
        ax = ax[None, :]
    if ax.shape[-1] != 3:
        raise ValueError("Axes must be vectors of length 3.")
    n = ax.shape[-2]
    if n < 1 or n > 3:
        raise ValueError(f"Expected up to 3 axes, got {n}")
    frames = _rk.so3_davenport_axes(flat(ax.reshape(ax.shape[:-2] + (3 * n,)), 3 * n), n)
    return frames.reshape(ax.shape[:-2] + (3, 3)), n


def _check_out(out, shape, dtype) -> None:
    if not isinstance(out, np.ndarray):
        raise TypeError(f"out must be a numpy array, got {type(out).__name__}")
    if out.shape != shape or out.dtype != dtype or not out.flags.c_contiguous or not out.flags.writeable:
        raise ValueError(
            f"out must be a writeable C-contiguous array of shape {shape} and dtype {dtype}, "
            f"got shape {out.shape}, dtype {out.dtype}"
        )
