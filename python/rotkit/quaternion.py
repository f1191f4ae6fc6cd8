"""General quaternions (the notes §7–9), batched like ndarrays.

``Quaternion`` holds an array of shape ``(..., 4)`` in ``w, x, y, z`` order.
``*`` is the Hamilton product (``ij = k``); the formulas live in the Rust core.
"""

from __future__ import annotations

import copy as _copy
import numbers

import numpy as np

from . import _qformat, _rotkit as _rk
from ._arrays import as_real, broadcast_pair, common_dtype, last_dim

__all__ = ["Quaternion"]


_new = object.__new__


def _wrap(arr: np.ndarray) -> "Quaternion":
    q = _new(Quaternion)
    q._q = arr
    return q


def _scalar_like(x) -> bool:
    return isinstance(x, (numbers.Real, np.floating, np.integer)) and not isinstance(x, (bool, np.bool_))


class Quaternion(_rk._QuaternionBase):
    """A quaternion ``w + x i + y j + z k``, or an array of them.

    Parameters
    ----------
    w, x, y, z : array_like
        The components; scalars or arrays that broadcast together. ``x, y, z``
        default to 0, so ``Quaternion(2)`` is the real number 2.

    Notes
    -----
    ``shape`` is the batch shape (``()`` for one quaternion). float32 input stays
    float32; other real input is float64. Operators broadcast like NumPy.

    Examples
    --------
    >>> import rotkit as rk
    >>> print(rk.Quaternion(1, 2, 3, 4) * rk.Quaternion(0, 5, 6, 0))
    -28 - 19i + 26j - 3k
    """

    # `_q` (w, x, y, z) is an attribute of the compiled base class, as Rotation's `_quat`.
    # No __slots__: instances take new attributes (as Rotation's, see there), which
    # copies and pickles keep.
    __array_priority__ = 100  # make ndarray * Quaternion defer to __rmul__

    def __init__(self, w, x=0.0, y=0.0, z=0.0):
        parts = [as_real(c, name) for c, name in zip((w, x, y, z), "wxyz")]
        dt = common_dtype(*parts)
        self._q = np.stack(np.broadcast_arrays(*[p.astype(dt, copy=False) for p in parts]), axis=-1)

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_wxyz(cls, wxyz) -> "Quaternion":
        """From an array of shape ``(..., 4)`` in scalar-first order ``w, x, y, z``."""
        a = as_real(wxyz, "wxyz")
        last_dim(a, 4, "wxyz", "quaternions as w, x, y, z")
        return _wrap(a.copy())

    @classmethod
    def from_xyzw(cls, xyzw) -> "Quaternion":
        """From an array of shape ``(..., 4)`` in scalar-last order ``x, y, z, w`` (scipy, ROS)."""
        a = as_real(xyzw, "xyzw")
        last_dim(a, 4, "xyzw", "quaternions as x, y, z, w")
        return _wrap(np.ascontiguousarray(a[..., [3, 0, 1, 2]]))

    @classmethod
    def from_scalar_vector(cls, w, v) -> "Quaternion":
        """From the scalar-vector form ``(w, v)``: ``w`` of shape ``(...)``, ``v`` of shape ``(..., 3)``."""
        w = as_real(w, "w")
        v = as_real(v, "v")
        last_dim(v, 3, "v", "vector parts")
        dt = common_dtype(w, v)
        w, v = w.astype(dt, copy=False), v.astype(dt, copy=False)
        shape = np.broadcast_shapes(w.shape, v.shape[:-1])
        out = np.empty(shape + (4,), dtype=dt)
        out[..., 0] = w
        out[..., 1:] = v
        return _wrap(out)

    # ------------------------------------------------------------------ components
    # One quaternion's components are Python floats (as ``complex.real`` is); a batch's
    # are arrays of the batch shape (views of the stored components).
    @property
    def w(self):
        q = self._q
        return float(q[0]) if q.ndim == 1 else q[..., 0]

    @property
    def x(self):
        q = self._q
        return float(q[1]) if q.ndim == 1 else q[..., 1]

    @property
    def y(self):
        q = self._q
        return float(q[2]) if q.ndim == 1 else q[..., 2]

    @property
    def z(self):
        q = self._q
        return float(q[3]) if q.ndim == 1 else q[..., 3]

    @property
    def scalar(self):
        """The real part ``w``: a float for one quaternion, an array ``(...)`` for a batch."""
        return self.w

    @property
    def vector(self) -> np.ndarray:
        """The imaginary part ``(x, y, z)``, shape ``(..., 3)``."""
        return self._q[..., 1:]

    @property
    def wxyz(self) -> np.ndarray:
        """The components as ``(..., 4)`` in ``w, x, y, z`` order (a copy)."""
        return self._q.copy()

    @property
    def xyzw(self) -> np.ndarray:
        """The components as ``(..., 4)`` in ``x, y, z, w`` order (a copy)."""
        return np.ascontiguousarray(self._q[..., [1, 2, 3, 0]])

    @property
    def shape(self) -> tuple:
        """The batch shape; ``()`` for a single quaternion."""
        return self._q.shape[:-1]

    @property
    def ndim(self) -> int:
        return self._q.ndim - 1

    @property
    def dtype(self) -> np.dtype:
        return self._q.dtype

    # ------------------------------------------------------------------ helpers
    def _unary(self, fn, k_out=4) -> np.ndarray:
        # _rk flattens the leading dimensions itself (and copies a strided array once).
        out = fn(self._q)
        return out.reshape(self.shape + ((k_out,) if k_out != 1 else ()))

    def _coerce(self, other):
        """`other` as a Quaternion of a common dtype with self, or None if it is not one."""
        if isinstance(other, Quaternion):
            return other
        return None

    def _pair(self, other: "Quaternion"):
        a, b = self._q, other._q
        if a.dtype != b.dtype:
            a, b = a.astype(np.float64, copy=False), b.astype(np.float64, copy=False)
        return broadcast_pair(a, b, 4, 4, ("p", "q"))

    def _real_operand(self, s, op: str) -> np.ndarray:
        try:
            a = as_real(s, "scalar")
        except TypeError:
            raise TypeError(f"unsupported operand for Quaternion {op}: {type(s).__name__}") from None
        # Python scalars and integer data take the quaternion's dtype (float32 stays float32).
        if not isinstance(s, np.ndarray) or s.dtype.kind in "iu":
            a = a.astype(self._q.dtype, copy=False)
        try:
            np.broadcast_shapes(a.shape, self.shape)
        except ValueError:
            raise ValueError(
                f"scalar operand of shape {a.shape} does not broadcast with quaternions of shape {self.shape}"
            ) from None
        return a

    # ------------------------------------------------------------------ operators
    def __mul__(self, other):
        """The Hamilton product ``self * other`` (``ij = k``), or a real scalar multiple;
        broadcasting."""
        # Replaced below the class by a C method that takes one quaternion each itself
        # and calls this for everything else.
        if type(other) is Quaternion:
            a, b = self._q, other._q
            # Fast path: equal shapes and dtypes need no broadcasting or casting, and
            # _rk takes (..., 4) arrays as they are (copying only strided ones).
            if a.dtype is b.dtype:
                if a.shape == b.shape:
                    return _wrap(_rk.quat_mul(a, b).reshape(a.shape))
        if isinstance(other, Quaternion):
            a, b, shape = self._pair(other)
            return _wrap(_rk.quat_mul(a, b).reshape(shape + (4,)))
        if _scalar_like(other) or isinstance(other, np.ndarray):
            s = self._real_operand(other, "*")
            return _wrap(self._q * s[..., None])
        return NotImplemented

    def __rmul__(self, other):
        # A real scalar commutes with every quaternion.
        if _scalar_like(other) or isinstance(other, np.ndarray):
            s = self._real_operand(other, "*")
            return _wrap(s[..., None] * self._q)
        return NotImplemented

    def __truediv__(self, other):
        """``q / s`` divides by a real; ``p / q`` is ``p * q.inv()``."""
        if isinstance(other, Quaternion):
            return self * other.inv()
        if _scalar_like(other) or isinstance(other, np.ndarray):
            s = self._real_operand(other, "/")
            if np.any(s == 0):
                raise ZeroDivisionError("division of a quaternion by zero")
            return _wrap(self._q / s[..., None])
        return NotImplemented

    def __rtruediv__(self, other):
        if _scalar_like(other) or isinstance(other, np.ndarray):
            s = self._real_operand(other, "/")
            return _wrap(s[..., None] * self.inv()._q)
        return NotImplemented

    def __add__(self, other):
        if isinstance(other, Quaternion):
            a, b, shape = self._pair(other)
            return _wrap((a + b).reshape(shape + (4,)))
        if _scalar_like(other) or isinstance(other, np.ndarray):
            s = self._real_operand(other, "+")
            out = np.array(np.broadcast_to(self._q, np.broadcast_shapes(self.shape, s.shape) + (4,)), dtype=np.result_type(self._q, s))
            out[..., 0] += s
            return _wrap(out)
        return NotImplemented

    __radd__ = __add__

    def __sub__(self, other):
        if isinstance(other, Quaternion):
            a, b, shape = self._pair(other)
            return _wrap((a - b).reshape(shape + (4,)))
        if _scalar_like(other) or isinstance(other, np.ndarray):
            return self + (-self._real_operand(other, "-"))
        return NotImplemented

    def __rsub__(self, other):
        return (-self) + other

    def __neg__(self):
        return _wrap(-self._q)

    def __pos__(self):
        return _wrap(self._q.copy())

    def __eq__(self, other):
        if isinstance(other, Quaternion):
            a, b = np.broadcast_arrays(self._q, other._q)
            r = np.all(a == b, axis=-1)
            return bool(r) if r.ndim == 0 else r
        if _scalar_like(other):
            return self == Quaternion(other)
        return NotImplemented

    def __ne__(self, other):
        r = self.__eq__(other)
        if r is NotImplemented:
            return r
        return not r if isinstance(r, bool) else ~r

    __hash__ = None

    def __pow__(self, t, modulus=None):
        """``q ** t = exp(t log q)`` for a real ``t`` (scalar or array broadcasting with ``shape``)."""
        if modulus is not None:
            return NotImplemented
        if not (_scalar_like(t) or isinstance(t, np.ndarray)):
            return NotImplemented
        t = self._real_operand(t, "**").astype(self.dtype, copy=False)
        a, tt, shape = broadcast_pair(self._q, t[..., None], 4, 1, ("q", "t"))
        return _wrap(_rk.quat_powf(a, tt).reshape(shape + (4,)))

    # ------------------------------------------------------------------ algebra
    def conj(self) -> "Quaternion":
        """The conjugate ``w − x i − y j − z k``."""
        a = self._q
        if a.ndim <= 2:
            return _rk.quat_conj(a, Quaternion)
        return _wrap(_rk.quat_conj(a).reshape(a.shape))

    conjugate = conj

    def norm(self) -> np.ndarray:
        """``|q|``, computed without overflow; shape ``self.shape``."""
        r = self._unary(_rk.quat_norm, 1)
        return r[()] if r.ndim == 0 else r

    def __abs__(self):
        """``abs(q)`` is the norm ``|q|``: a float for one quaternion, an array for a batch."""
        r = self._unary(_rk.quat_norm, 1)
        return float(r) if r.ndim == 0 else r

    def norm2(self) -> np.ndarray:
        """``|q|² = q q*``, summed ``((x² + y²) + z²) + w²`` in f64 and rounded once."""
        r = self._unary(_rk.quat_norm2, 1)
        return r[()] if r.ndim == 0 else r

    def dot(self, other: "Quaternion") -> np.ndarray:
        """The Euclidean dot product of the 4-vectors, broadcasting."""
        if not isinstance(other, Quaternion):
            raise TypeError(f"other must be a Quaternion, got {type(other).__name__}")
        a, b, shape = self._pair(other)
        return _rk.quat_dot(a, b).reshape(shape)[()]

    def inv(self) -> "Quaternion":
        """``q⁻¹ = q*/|q|²``; ValueError for a zero or non-finite quaternion."""
        return _wrap(self._unary(_rk.quat_inverse))

    inverse = inv

    def normalized(self) -> "Quaternion":
        """``q/|q|``; ValueError for a zero or non-finite quaternion."""
        return _wrap(self._unary(_rk.quat_normalize))

    def exp(self) -> "Quaternion":
        """``e^q = e^w (cos|v| + sin|v| v/|v|)``."""
        return _wrap(self._unary(_rk.quat_exp))

    def log(self) -> "Quaternion":
        """The principal logarithm ``ln|q| + atan2(|v|, w) v/|v|``."""
        return _wrap(self._unary(_rk.quat_log))

    def left_matrix(self) -> np.ndarray:
        """``L(q)``, shape ``(..., 4, 4)``: ``L(p) @ q.wxyz == (p*q).wxyz``."""
        return self._unary(_rk.quat_left_matrix, 16).reshape(self.shape + (4, 4))

    def right_matrix(self) -> np.ndarray:
        """``R(q)``, shape ``(..., 4, 4)``: ``R(q) @ p.wxyz == (p*q).wxyz``."""
        return self._unary(_rk.quat_right_matrix, 16).reshape(self.shape + (4, 4))

    def to_rotation(self):
        """The rotation of ``q/|q|`` as a :class:`rotkit.Rotation`; ValueError on zero or non-finite."""
        from .rotation import Rotation

        return Rotation.from_quat(self._q, scalar_first=True)

    # ------------------------------------------------------------------ container
    def __len__(self) -> int:
        if self._q.ndim == 1:
            raise TypeError("a single Quaternion has no len()")
        return self._q.shape[0]

    def __getitem__(self, idx) -> "Quaternion":
        if self._q.ndim == 1:
            raise TypeError("a single Quaternion cannot be indexed")
        if isinstance(idx, tuple):
            idx = idx + (slice(None),) if Ellipsis not in idx else idx
        return _wrap(np.ascontiguousarray(self._q[idx]))

    def __iter__(self):
        if self._q.ndim == 1:
            raise TypeError("a single Quaternion is not iterable")
        for i in range(len(self)):
            yield self[i]

    def copy(self) -> "Quaternion":
        """A copy of the components (and of any attributes set on the instance)."""
        q = _wrap(self._q.copy())
        if self.__dict__:
            q.__dict__.update(self.__dict__)
        return q

    def __copy__(self):
        return self.copy()

    def __deepcopy__(self, memo):
        q = self.copy()
        memo[id(self)] = q
        if q.__dict__:
            q.__dict__.update(_copy.deepcopy(self.__dict__, memo))
        return q

    def __reduce__(self):
        return (Quaternion.from_wxyz, (self._q,), self.__dict__ or None)

    # ------------------------------------------------------------------ printing
    def __str__(self) -> str:
        """The algebraic form ``w + xi + yj + zk``, each component rounded as NumPy prints
        (``np.get_printoptions()``: ``precision``, ``floatmode``, ``suppress``); a large
        batch is summarized as NumPy's are (``threshold``, ``edgeitems``). See
        :mod:`rotkit._qformat`; ``format`` writes exact digits instead."""
        if self._q.ndim == 1:
            return _qformat.algebraic(self._q)
        return _qformat.batch(self._q)

    def format(self, precision: int | None = None) -> str:
        """The algebraic form with ``precision`` digits after the point, or without a
        precision the shortest digits that give each component back exactly; NumPy's
        print options do not apply."""
        if self._q.ndim != 1:
            return "[" + ", ".join(q.format(precision) for q in self) + "]"
        return _rk.quat_format(*map(float, self._q), precision)

    def __repr__(self) -> str:
        if self._q.ndim == 1:
            return f"Quaternion({', '.join(repr(float(c)) for c in self._q)})"
        return f"Quaternion.from_wxyz({np.array2string(self._q, separator=', ')})"


Quaternion.one = _wrap(np.array([1.0, 0.0, 0.0, 0.0]))
Quaternion.i = _wrap(np.array([0.0, 1.0, 0.0, 0.0]))
Quaternion.j = _wrap(np.array([0.0, 0.0, 1.0, 0.0]))
Quaternion.k = _wrap(np.array([0.0, 0.0, 0.0, 1.0]))


# Single-quaternion products and conjugates as C methods (see rotation.py).
_rk._install_method(Quaternion, "__mul__", "quaternion_mul", Quaternion.__mul__, np.ndarray, "($self, other, /)")
_rk._install_method(Quaternion, "conj", "quaternion_conj", Quaternion.conj, np.ndarray, "($self, /)")
_rk._install_method(Quaternion, "conjugate", "quaternion_conj", Quaternion.conj, np.ndarray, "($self, /)")
