"""General quaternions (the notes §7–9), batched like ndarrays.

``Quaternion`` is the algebra of ``w + x i + y j + z k`` with Hamilton's product
(``i² = j² = k² = ijk = −1``, so ``ij = k``): sums, products, conjugates,
inverses, norms, ``exp``, ``log`` and real powers, and the 4×4 matrices of
multiplication. A ``Quaternion`` holds an array of shape ``(..., 4)`` in
``w, x, y, z`` order (scalar first, as in the notes) and broadcasts like NumPy.
Unit quaternions as rotations are :class:`rotkit.Rotation`; convert with
:meth:`Quaternion.to_rotation` and :meth:`Rotation.as_quaternion`. The formulas
live in the Rust core.

Examples
--------
>>> import rotkit as rk
>>> i, j, k = rk.Quaternion.i, rk.Quaternion.j, rk.Quaternion.k
>>> print(i * j)
0 + 0i + 0j + 1k
>>> print(j * i)
0 + 0i + 0j - 1k
"""

from __future__ import annotations

import copy as _copy
import numbers
from collections.abc import Callable
from typing import Any, ClassVar

import numpy as np

from . import _qformat
from . import _rotkit as _rk
from ._arrays import as_real, batch_shape, broadcast_pair, common_dtype, last_dim
from .exceptions import ShapeError

__all__ = ["Quaternion"]


# `_new(cls)` is an empty instance (the storage class's `__new__`); `_mul1`, `_conj1`
# compute the result for one quaternion each from the rows held inline
# (crates/rotkit-python/src/store.rs) and return None for anything else.
_new = _rk._QuaternionBase.__new__
_mul1, _conj1 = _rk.quaternion_mul1, _rk.quaternion_conj1


def _wrap(arr: np.ndarray) -> "Quaternion":
    q = _new(Quaternion)
    q._q = arr
    return q


def _scalar_like(x) -> bool:
    return isinstance(x, (numbers.Real, np.floating, np.integer)) and not isinstance(x, (bool, np.bool_))


class Quaternion(_rk._QuaternionBase):
    """A quaternion ``w + x i + y j + z k``, or an array of them.

    The components are the scalar (real) part ``w`` and the vector (imaginary)
    part ``(x, y, z)``. The product ``*`` is Hamilton's and is not commutative;
    ``+``, ``-``, ``*`` and ``/`` also take real scalars and arrays, and
    ``q ** t`` is a real power. Every operation works elementwise on arrays of
    quaternions and broadcasts like NumPy; ``shape`` is the batch shape (``()``
    for one quaternion). ``str(q)`` is the algebraic form, for example
    ``1 + 2i + 3j + 4k``.

    Parameters
    ----------
    w, x, y, z : float or array_like
        The components, scalars or arrays that broadcast together. `x`, `y` and
        `z` default to 0, so ``Quaternion(2)`` is the real number 2 and
        ``Quaternion(a, b)`` the complex number ``a + bi``.

    Attributes
    ----------
    one, i, j, k : Quaternion
        The units ``1``, ``i``, ``j`` and ``k`` (class attributes).

    Raises
    ------
    TypeError
        If a component is not real numbers (strings, complex, booleans).
    ValueError
        If the components do not broadcast together.

    See Also
    --------
    Rotation : unit quaternions as 3D rotations.
    Rotation2D : unit complex numbers as 2D rotations.

    Notes
    -----
    float32 components (all of them) give a float32 quaternion; any other real
    input is float64. Nothing normalizes a ``Quaternion``: it is general algebra.
    Arrays of components enter as ``w, x, y, z`` (:meth:`from_wxyz`) or
    ``x, y, z, w`` (:meth:`from_xyzw`); the order is always named.

    Examples
    --------
    >>> import numpy as np
    >>> import rotkit as rk

    The notes' product of §7 and its reverse (not commutative):

    >>> p, q = rk.Quaternion(1, 2, 3, 4), rk.Quaternion(0, 5, 6, 0)
    >>> print(p * q)
    -28 - 19i + 26j - 3k
    >>> print(q * p)
    -28 + 29i - 14j + 3k

    The units:

    >>> i, j, k = rk.Quaternion.i, rk.Quaternion.j, rk.Quaternion.k
    >>> print(i * i, "|", i * j * k)
    -1 + 0i + 0j + 0k | -1 + 0i + 0j + 0k

    Arrays of quaternions broadcast:

    >>> a = rk.Quaternion(np.arange(3.0), 1)         # 0 + i, 1 + i, 2 + i
    >>> a.shape
    (3,)
    >>> (a * rk.Quaternion.j).wxyz
    array([[0., 0., 0., 1.],
           [0., 0., 1., 1.],
           [0., 0., 2., 1.]])
    """

    # `_q` (w, x, y, z) is an attribute of the compiled base class, as Rotation's `_quat`.
    # No __slots__: instances take new attributes (as Rotation's, see there), which
    # copies and pickles keep.
    # The units 1, i, j, k (set below the class).
    one: ClassVar[Quaternion]
    i: ClassVar[Quaternion]
    j: ClassVar[Quaternion]
    k: ClassVar[Quaternion]
    __array_priority__ = 100  # make ndarray * Quaternion defer to __rmul__

    def __init__(self, w, x=0.0, y=0.0, z=0.0):
        parts = [as_real(c, name) for c, name in zip((w, x, y, z), "wxyz")]
        dt = common_dtype(*parts)
        try:
            arrays = np.broadcast_arrays(*[p.astype(dt, copy=False) for p in parts])
        except ValueError:
            batch_shape([p.shape for p in parts], "wxyz")  # raises ShapeError naming each part
            raise
        self._q = np.stack(arrays, axis=-1)

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_wxyz(cls, wxyz) -> "Quaternion":
        """Initialize from an array in scalar-first order ``w, x, y, z``.

        Parameters
        ----------
        wxyz : array_like, shape (..., 4)
            The components along the last axis, the scalar first.

        Returns
        -------
        quaternion : Quaternion
            Quaternions of shape ``wxyz.shape[:-1]`` (a copy of the data).

        Raises
        ------
        ValueError
            If the last axis does not have length 4.
        TypeError
            If `wxyz` is not real numbers.

        See Also
        --------
        from_xyzw, wxyz

        Examples
        --------
        >>> import rotkit as rk
        >>> q = rk.Quaternion.from_wxyz([1, 2, 3, 4])
        >>> print(q)
        1 + 2i + 3j + 4k
        >>> rk.Quaternion.from_wxyz([[1, 0, 0, 0], [0, 1, 0, 0]]).shape
        (2,)
        """
        a = as_real(wxyz, "wxyz")
        last_dim(a, 4, "wxyz", "quaternions as w, x, y, z")
        return _wrap(a.copy())

    @classmethod
    def from_xyzw(cls, xyzw) -> "Quaternion":
        """Initialize from an array in scalar-last order ``x, y, z, w``.

        The order of scipy's ``Rotation.as_quat``, ROS messages and Eigen's
        ``coeffs()``.

        Parameters
        ----------
        xyzw : array_like, shape (..., 4)
            The components along the last axis, the scalar last.

        Returns
        -------
        quaternion : Quaternion
            Quaternions of shape ``xyzw.shape[:-1]``.

        Raises
        ------
        ValueError
            If the last axis does not have length 4.
        TypeError
            If `xyzw` is not real numbers.

        See Also
        --------
        from_wxyz, xyzw

        Examples
        --------
        >>> import rotkit as rk
        >>> print(rk.Quaternion.from_xyzw([2, 3, 4, 1]))
        1 + 2i + 3j + 4k
        """
        a = as_real(xyzw, "xyzw")
        last_dim(a, 4, "xyzw", "quaternions as x, y, z, w")
        return _wrap(np.ascontiguousarray(a[..., [3, 0, 1, 2]]))

    @classmethod
    def from_scalar_vector(cls, w, v) -> "Quaternion":
        """Initialize from the scalar-vector form ``(w, v)``.

        The notes' third form of a quaternion: ``q = (w, v)`` with ``w`` real and
        ``v`` a 3-vector, so that ``(0, v₁)(0, v₂) = (−v₁·v₂, v₁ × v₂)``.

        Parameters
        ----------
        w : float or array_like, shape (...)
            The scalar parts.
        v : array_like, shape (..., 3)
            The vector parts; their batch shape broadcasts with that of `w`.

        Returns
        -------
        quaternion : Quaternion
            Quaternions of the broadcast batch shape.

        Raises
        ------
        ValueError
            If `v` does not have shape ``(..., 3)`` or the shapes do not broadcast.

        Examples
        --------
        >>> import rotkit as rk
        >>> print(rk.Quaternion.from_scalar_vector(1, [2, 3, 4]))
        1 + 2i + 3j + 4k

        The product of two pure quaternions holds both the dot and the cross product
        (the notes' §7 vectors):

        >>> v1 = rk.Quaternion.from_scalar_vector(0, [2, 3, 4])
        >>> v2 = rk.Quaternion.from_scalar_vector(0, [5, 6, 0])
        >>> print(v1 * v2)
        -28 - 24i + 20j - 3k
        """
        w = as_real(w, "w")
        v = as_real(v, "v")
        last_dim(v, 3, "v", "vector parts")
        dt = common_dtype(w, v)
        w, v = w.astype(dt, copy=False), v.astype(dt, copy=False)
        shape = batch_shape([w.shape, v.shape[:-1]], ("w", "v"))
        out = np.empty(shape + (4,), dtype=dt)
        out[..., 0] = w
        out[..., 1:] = v
        return _wrap(out)

    # ------------------------------------------------------------------ components
    # One quaternion's components are Python floats (as ``complex.real`` is); a batch's
    # are arrays of the batch shape (views of the stored components).
    @property
    def w(self) -> float | np.ndarray:
        """The scalar component ``w`` (the real part), shape ``shape``.

        Examples
        --------
        >>> import rotkit as rk
        >>> q = rk.Quaternion(1, 2, 3, 4)
        >>> print(q.w)
        1.0
        >>> rk.Quaternion.from_wxyz([[1, 2, 3, 4], [5, 6, 7, 8]]).w
        array([1., 5.])
        """
        q = self._q
        return float(q[0]) if q.ndim == 1 else q[..., 0]

    @property
    def x(self) -> float | np.ndarray:
        """The ``i`` component ``x``: a float for one quaternion, an array of shape ``shape`` for a batch.

        Examples
        --------
        >>> import rotkit as rk
        >>> q = rk.Quaternion(1, 2, 3, 4)
        >>> print(q.x)
        2.0
        >>> rk.Quaternion.from_wxyz([[1, 2, 3, 4], [5, 6, 7, 8]]).x
        array([2., 6.])
        """
        q = self._q
        return float(q[1]) if q.ndim == 1 else q[..., 1]

    @property
    def y(self) -> float | np.ndarray:
        """The ``j`` component ``y``: a float for one quaternion, an array of shape ``shape`` for a batch.

        Examples
        --------
        >>> import rotkit as rk
        >>> q = rk.Quaternion(1, 2, 3, 4)
        >>> print(q.y)
        3.0
        >>> rk.Quaternion.from_wxyz([[1, 2, 3, 4], [5, 6, 7, 8]]).y
        array([3., 7.])
        """
        q = self._q
        return float(q[2]) if q.ndim == 1 else q[..., 2]

    @property
    def z(self) -> float | np.ndarray:
        """The ``k`` component ``z``: a float for one quaternion, an array of shape ``shape`` for a batch.

        Examples
        --------
        >>> import rotkit as rk
        >>> q = rk.Quaternion(1, 2, 3, 4)
        >>> print(q.z)
        4.0
        >>> rk.Quaternion.from_wxyz([[1, 2, 3, 4], [5, 6, 7, 8]]).z
        array([4., 8.])
        """
        q = self._q
        return float(q[3]) if q.ndim == 1 else q[..., 3]

    @property
    def scalar(self) -> float | np.ndarray:
        """The scalar (real) part ``w``, as :attr:`w`: a float for one quaternion, an array for a batch.

        Examples
        --------
        >>> import rotkit as rk
        >>> print(rk.Quaternion(1, 2, 3, 4).scalar)
        1.0
        """
        return self.w

    @property
    def vector(self) -> np.ndarray:
        """The vector (imaginary) part ``(x, y, z)``, shape ``shape + (3,)``.

        Examples
        --------
        >>> import rotkit as rk
        >>> rk.Quaternion(1, 2, 3, 4).vector
        array([2., 3., 4.])
        """
        return self._q[..., 1:]

    @property
    def wxyz(self) -> np.ndarray:
        """The components in ``w, x, y, z`` order, shape ``shape + (4,)`` (a copy).

        Examples
        --------
        >>> import rotkit as rk
        >>> rk.Quaternion(1, 2, 3, 4).wxyz
        array([1., 2., 3., 4.])
        """
        return self._q.copy()

    @property
    def xyzw(self) -> np.ndarray:
        """The components in ``x, y, z, w`` order, shape ``shape + (4,)`` (a copy).

        The order of scipy's ``Rotation.from_quat`` and of ROS.

        Examples
        --------
        >>> import rotkit as rk
        >>> rk.Quaternion(1, 2, 3, 4).xyzw
        array([2., 3., 4., 1.])
        """
        return np.ascontiguousarray(self._q[..., [1, 2, 3, 0]])

    @property
    def shape(self) -> tuple:
        """The batch shape: ``()`` for a single quaternion.

        Examples
        --------
        >>> import numpy as np
        >>> import rotkit as rk
        >>> rk.Quaternion(1, 2, 3, 4).shape
        ()
        >>> rk.Quaternion.from_wxyz(np.zeros((2, 5, 4))).shape
        (2, 5)
        """
        return self._q.shape[:-1]

    @property
    def ndim(self) -> int:
        """The number of batch dimensions: ``len(shape)``.

        Examples
        --------
        >>> import numpy as np
        >>> import rotkit as rk
        >>> rk.Quaternion(1).ndim, rk.Quaternion.from_wxyz(np.zeros((2, 5, 4))).ndim
        (0, 2)
        """
        return self._q.ndim - 1

    @property
    def dtype(self) -> np.dtype:
        """The components' dtype: float32 or float64.

        Examples
        --------
        >>> import numpy as np
        >>> import rotkit as rk
        >>> rk.Quaternion(1, 2, 3, 4).dtype
        dtype('float64')
        >>> rk.Quaternion.from_wxyz(np.ones(4, dtype=np.float32)).dtype
        dtype('float32')
        """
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
            raise ShapeError(
                f"scalar operand of shape {a.shape} does not broadcast with quaternions of shape {self.shape}"
            ) from None
        return a

    # ------------------------------------------------------------------ operators
    def __mul__(self, other):
        """The Hamilton product ``self * other``, or a real multiple.

        For quaternions ``p = (a, u)`` and ``q = (b, v)`` in scalar-vector form,
        ``p q = (ab − u·v, a v + b u + u × v)``: associative and distributive, not
        commutative (``ij = k = −ji``). As a matrix product it is
        ``p.left_matrix() @ q.wxyz``. A real scalar or array scales every component.
        Operands broadcast like NumPy.

        Parameters
        ----------
        other : Quaternion, float or ndarray
            A quaternion, or real numbers whose shape broadcasts with ``shape``.

        Returns
        -------
        product : Quaternion
            Quaternions of the broadcast shape.

        Raises
        ------
        ValueError
            If the shapes do not broadcast.

        See Also
        --------
        left_matrix, right_matrix, __rmul__

        Examples
        --------
        >>> import numpy as np
        >>> import rotkit as rk

        The notes' §7 product, in algebraic form and as the ordered set:

        >>> p, q = rk.Quaternion(1, 2, 3, 4), rk.Quaternion(0, 5, 6, 0)
        >>> print(p * q)
        -28 - 19i + 26j - 3k
        >>> (p * q).wxyz
        array([-28., -19.,  26.,  -3.])
        >>> bool(np.array_equal((p * q).wxyz, p.left_matrix() @ q.wxyz))
        True

        Scaling and broadcasting:

        >>> print(p * 2)
        2 + 4i + 6j + 8k
        >>> (p * np.array([1.0, -1.0])).wxyz
        array([[ 1.,  2.,  3.,  4.],
               [-1., -2., -3., -4.]])
        """
        r = _mul1(self, other, Quaternion)
        if r is not None:
            return r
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
        """A real scalar times a quaternion: ``s * q``.

        A real number commutes with every quaternion, so this is ``q * s``.

        Parameters
        ----------
        other : float or ndarray
            Real numbers whose shape broadcasts with ``shape``.

        Returns
        -------
        product : Quaternion
            Quaternions of the broadcast shape.

        Examples
        --------
        >>> import rotkit as rk
        >>> print(3 * rk.Quaternion(1, 2, 3, 4))
        3 + 6i + 9j + 12k
        """
        if _scalar_like(other) or isinstance(other, np.ndarray):
            s = self._real_operand(other, "*")
            return _wrap(s[..., None] * self._q)
        return NotImplemented

    def __truediv__(self, other):
        """Division: ``q / s`` by a real, ``p / q = p * q.inv()`` by a quaternion.

        Division by a quaternion multiplies by its inverse on the right; since the
        product does not commute, ``q.inv() * p`` is in general different.

        Parameters
        ----------
        other : Quaternion, float or ndarray
            The divisor; real numbers broadcast with ``shape``.

        Returns
        -------
        quotient : Quaternion
            Quaternions of the broadcast shape.

        Raises
        ------
        ZeroDivisionError
            If a real divisor is 0.
        ValueError
            If a quaternion divisor is zero or not finite.

        Examples
        --------
        >>> import rotkit as rk
        >>> p, q = rk.Quaternion(1, 2, 3, 4), rk.Quaternion(0, 5, 6, 0)
        >>> print((p / 2).format(1))
        0.5 + 1.0i + 1.5j + 2.0k
        >>> print((p * q / q).format(6))
        1.000000 + 2.000000i + 3.000000j + 4.000000k
        """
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
        """The sum, componentwise; a real number adds to the scalar part.

        Parameters
        ----------
        other : Quaternion, float or ndarray
            A quaternion, or real numbers whose shape broadcasts with ``shape``.

        Returns
        -------
        sum : Quaternion
            Quaternions of the broadcast shape.

        Examples
        --------
        >>> import rotkit as rk
        >>> print(rk.Quaternion(1, 2, 3, 4) + rk.Quaternion(0, 5, 6, 0))
        1 + 7i + 9j + 4k
        >>> print(1 + rk.Quaternion.i)
        1 + 1i + 0j + 0k
        """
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
        """The difference, componentwise; a real number is taken from the scalar part.

        Parameters
        ----------
        other : Quaternion, float or ndarray
            A quaternion, or real numbers whose shape broadcasts with ``shape``.

        Returns
        -------
        difference : Quaternion
            Quaternions of the broadcast shape.

        Examples
        --------
        >>> import rotkit as rk
        >>> print(rk.Quaternion(1, 2, 3, 4) - rk.Quaternion(0, 5, 6, 0))
        1 - 3i - 3j + 4k
        >>> print(rk.Quaternion(1, 2, 3, 4) - 1)
        0 + 2i + 3j + 4k
        """
        if isinstance(other, Quaternion):
            a, b, shape = self._pair(other)
            return _wrap((a - b).reshape(shape + (4,)))
        if _scalar_like(other) or isinstance(other, np.ndarray):
            return self + (-self._real_operand(other, "-"))
        return NotImplemented

    def __rsub__(self, other):
        return (-self) + other

    def __neg__(self):
        """The negative ``-q``, every component negated.

        For a unit quaternion, ``-q`` is the same rotation as ``q``.

        Returns
        -------
        negative : Quaternion
            Quaternions of the same shape.

        Examples
        --------
        >>> import rotkit as rk
        >>> print(-rk.Quaternion(1, -2, 3, -4))
        -1 + 2i - 3j + 4k
        """
        return _wrap(-self._q)

    def __pos__(self):
        return _wrap(self._q.copy())

    def __eq__(self, other):
        """Exact equality of all four components, elementwise.

        Parameters
        ----------
        other : Quaternion or float
            A quaternion, or a real number (the quaternion ``other + 0i + 0j + 0k``).

        Returns
        -------
        equal : bool or ndarray of bool
            A bool for single quaternions, else an array of the broadcast shape.

        Examples
        --------
        >>> import rotkit as rk
        >>> i, j, k = rk.Quaternion.i, rk.Quaternion.j, rk.Quaternion.k
        >>> i * j == k, j * i == k, i * i == -1
        (True, False, True)
        """
        if isinstance(other, Quaternion):
            try:
                a, b = np.broadcast_arrays(self._q, other._q)
            except ValueError:
                batch_shape([self.shape, other.shape], ("self", "other"))  # raises ShapeError
                raise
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

    __hash__ = None  # type: ignore[assignment]  # (mutable and compared elementwise: unhashable, as ndarray)

    def __pow__(self, t, modulus=None):
        """A real power ``q ** t = exp(t log q)``.

        For a unit quaternion ``cos(θ/2) + sin(θ/2) n`` it is the rotation by ``t θ``
        about ``n``. It uses the principal logarithm, so integer powers agree with
        repeated products up to rounding.

        Parameters
        ----------
        t : float or ndarray
            The exponents, real; their shape broadcasts with ``shape``.
        modulus : None
            Not supported (Python's three-argument ``pow``).

        Returns
        -------
        power : Quaternion
            Quaternions of the broadcast shape.

        See Also
        --------
        exp, log

        Examples
        --------
        >>> import numpy as np
        >>> import rotkit as rk
        >>> q = rk.Quaternion(1, 2, 3, 4)
        >>> print((q ** 2).format(6))
        -28.000000 + 4.000000i + 6.000000j + 8.000000k
        >>> print(q * q)
        -28 + 4i + 6j + 8k

        ``i`` is the half turn about x, and its square root the quarter turn:

        >>> print((rk.Quaternion.i ** 0.5).format(6))
        0.707107 + 0.707107i + 0.000000j + 0.000000k
        """
        if modulus is not None:
            return NotImplemented
        if not (_scalar_like(t) or isinstance(t, np.ndarray)):
            return NotImplemented
        t = self._real_operand(t, "**").astype(self.dtype, copy=False)
        a, tt, shape = broadcast_pair(self._q, t[..., None], 4, 1, ("q", "t"))
        return _wrap(_rk.quat_powf(a, tt).reshape(shape + (4,)))

    # ------------------------------------------------------------------ algebra
    def conj(self) -> "Quaternion":
        """The conjugate ``w − x i − y j − z k``.

        The vector part is negated. ``q q* = |q|²`` is real, and
        ``(p q)* = q* p*``. For a unit quaternion the conjugate is the inverse, the
        inverse rotation. ``conjugate`` is the same method.

        Returns
        -------
        conjugate : Quaternion
            Quaternions of the same shape.

        See Also
        --------
        inv

        Examples
        --------
        >>> import rotkit as rk
        >>> q = rk.Quaternion(1, 2, 3, 4)
        >>> print(q.conj())
        1 - 2i - 3j - 4k

        The notes' §6, a complex number times its conjugate:

        >>> c = rk.Quaternion(35.3, 2.718)
        >>> print((c * c.conj()).format(6))
        1253.477524 + 0.000000i + 0.000000j + 0.000000k
        """
        r = _conj1(self, Quaternion)
        if r is not None:
            return r
        a = self._q
        if a.ndim <= 2:
            return _rk.quat_conj(a, Quaternion)
        return _wrap(_rk.quat_conj(a).reshape(a.shape))

    conjugate = conj

    def norm(self) -> np.ndarray:
        """The norm ``|q| = sqrt(w² + x² + y² + z²)``.

        Computed with scaling, so it neither overflows nor underflows where the
        result is representable.

        Returns
        -------
        norm : float or ndarray
            A NumPy float for a single quaternion, else an array of shape ``shape``.

        See Also
        --------
        norm2, normalized

        Examples
        --------
        >>> import rotkit as rk
        >>> print(rk.Quaternion(1, 2, 2, 4).norm())
        5.0
        >>> import numpy as np
        >>> bool(np.isclose(rk.Quaternion(3e200, 4e200).norm(), 5e200))   # the squares overflow
        True
        """
        r = self._unary(_rk.quat_norm, 1)
        return r[()] if r.ndim == 0 else r

    def __abs__(self):
        """``abs(q)`` is the norm ``|q|``: a float for one quaternion, an array for a batch."""
        r = self._unary(_rk.quat_norm, 1)
        return float(r) if r.ndim == 0 else r

    def norm2(self) -> np.ndarray:
        """The squared norm ``|q|² = q q* = w² + x² + y² + z²``.

        Summed in float64 and rounded once (also for float32 data).

        Returns
        -------
        norm2 : float or ndarray
            A NumPy float for a single quaternion, else an array of shape ``shape``.

        See Also
        --------
        norm

        Examples
        --------
        >>> import rotkit as rk

        The notes' §9 quaternion has ``q q* = 20.246972`` (the notes round to 20.25):

        >>> q = rk.Quaternion(-3.14, 2.718, 1.618, -0.618)
        >>> print(q.norm2().round(7))
        20.246972
        """
        r = self._unary(_rk.quat_norm2, 1)
        return r[()] if r.ndim == 0 else r

    def dot(self, other: "Quaternion") -> np.ndarray:
        """The Euclidean dot product of the 4-vectors, ``w₁w₂ + x₁x₂ + y₁y₂ + z₁z₂``.

        For unit quaternions it is ``cos(θ/2)`` of the angle ``θ`` between the
        rotations (up to sign), the scalar part of ``p* q``.

        Parameters
        ----------
        other : Quaternion
            Quaternions whose shape broadcasts with ``shape``.

        Returns
        -------
        dot : float or ndarray
            A NumPy float for single quaternions, else an array of the broadcast
            shape.

        Raises
        ------
        TypeError
            If `other` is not a ``Quaternion``.

        Examples
        --------
        >>> import rotkit as rk
        >>> p, q = rk.Quaternion(1, 2, 3, 4), rk.Quaternion(0, 5, 6, 0)
        >>> print(p.dot(q))
        28.0
        >>> print((p.conj() * q).scalar)
        28.0
        """
        if not isinstance(other, Quaternion):
            raise TypeError(f"other must be a Quaternion, got {type(other).__name__}")
        a, b, shape = self._pair(other)
        return _rk.quat_dot(a, b).reshape(shape)[()]

    def inv(self) -> "Quaternion":
        """The inverse ``q⁻¹ = q* / |q|²``.

        ``q q⁻¹ = q⁻¹ q = 1``. The notes' §9 prints ``q* / |q|``, which is wrong:
        it gives ``q q⁻¹ = |q|`` (see docs/errata.md). ``inverse`` is the same method.

        Returns
        -------
        inverse : Quaternion
            Quaternions of the same shape.

        Raises
        ------
        ValueError
            If a quaternion is zero or not finite.

        See Also
        --------
        conj, __truediv__

        Examples
        --------
        >>> import rotkit as rk
        >>> q = rk.Quaternion(-3.14, 2.718, 1.618, -0.618)
        >>> print(q.inv().format(8))
        -0.15508492 - 0.13424230i - 0.07991318j + 0.03052308k
        >>> print((q * q.inv()).format(7))
        1.0000000 + 0.0000000i + 0.0000000j + 0.0000000k
        >>> print(rk.Quaternion.i.inv())
        0 - 1i + 0j + 0k
        """
        return _wrap(self._unary(_rk.quat_inverse))

    inverse = inv

    def normalized(self) -> "Quaternion":
        """The unit quaternion ``q / |q|``.

        Returns
        -------
        unit : Quaternion
            Quaternions of the same shape, of norm 1.

        Raises
        ------
        ValueError
            If a quaternion is zero or not finite.

        See Also
        --------
        norm, to_rotation

        Examples
        --------
        >>> import rotkit as rk
        >>> print(rk.Quaternion(0, 3, 0, 4).normalized().format(6))
        0.000000 + 0.600000i + 0.000000j + 0.800000k
        >>> try:
        ...     rk.Quaternion(0).normalized()
        ... except ValueError as err:
        ...     print(err)
        q: ...zero norm...
        """
        return _wrap(self._unary(_rk.quat_normalize))

    def exp(self) -> "Quaternion":
        """The exponential ``e^q = e^w (cos|v| + sin|v| v/|v|)``.

        The quaternion form of Euler's formula (the notes §4, §10): for a unit
        vector ``n``, ``e^{θ n} = cos θ + n sin θ``, and ``e^{(θ/2) n}`` is the
        rotation by ``θ`` about ``n``. Accurate for tiny ``|v|`` (no 0/0).

        Returns
        -------
        exp : Quaternion
            Quaternions of the same shape.

        See Also
        --------
        log, __pow__

        Examples
        --------
        >>> import numpy as np
        >>> import rotkit as rk

        Euler's formula, ``e^{iπ/6} = cos 30° + i sin 30°``:

        >>> print(rk.Quaternion(0, np.pi / 6).exp().format(8))
        0.86602540 + 0.50000000i + 0.00000000j + 0.00000000k

        ``e^{(θ/2) n}`` is the rotation by ``θ`` about ``n`` (here 90° about z):

        >>> q = rk.Quaternion(0, 0, 0, np.pi / 4).exp()
        >>> q.to_rotation().as_rotvec(degrees=True).round(6)
        array([ 0.,  0., 90.])
        """
        return _wrap(self._unary(_rk.quat_exp))

    def log(self) -> "Quaternion":
        """The principal logarithm ``ln|q| + atan2(|v|, w) v/|v|``.

        ``exp(log q)`` gives back ``q``, and ``log(exp p)`` gives back ``p`` when the
        vector part of ``p`` is shorter than π. For a negative real ``q`` (``v = 0``,
        ``w < 0``) the vector part is taken along ``i``; the log of 0 has the scalar
        part ``-inf``.

        Returns
        -------
        log : Quaternion
            Quaternions of the same shape.

        See Also
        --------
        exp, __pow__

        Examples
        --------
        >>> import numpy as np
        >>> import rotkit as rk
        >>> print(rk.Quaternion(-1).log().format(6))
        0.000000 + 3.141593i + 0.000000j + 0.000000k
        >>> q = rk.Quaternion(1, 2, 3, 4)
        >>> bool(np.allclose(q.log().exp().wxyz, q.wxyz))
        True

        The log of a unit quaternion is half its rotation vector:

        >>> r = rk.Rotation.from_rotvec([0.3, -0.2, 0.5])
        >>> (2 * r.as_quaternion().log()).vector.round(6)
        array([ 0.3, -0.2,  0.5])
        """
        return _wrap(self._unary(_rk.quat_log))

    def left_matrix(self) -> np.ndarray:
        """The 4×4 matrix ``L(q)`` of multiplication by ``q`` on the left.

        ``L(p) @ q.wxyz == (p * q).wxyz``: the notes' matrix form of the product
        (§8). ``L(i)``, ``L(j)`` and ``L(k)`` square to ``-I`` (§8.1).

        Returns
        -------
        matrix : ndarray, shape (..., 4, 4)
            ``shape + (4, 4)``, acting on ``w, x, y, z`` columns.

        See Also
        --------
        right_matrix

        Examples
        --------
        >>> import numpy as np
        >>> import rotkit as rk

        The notes' §8 example:

        >>> p, q = rk.Quaternion(3, -7, 2, -2), rk.Quaternion(-23, 0, 24, 8)
        >>> p.left_matrix()
        array([[ 3.,  7., -2.,  2.],
               [-7.,  3.,  2.,  2.],
               [ 2., -2.,  3.,  7.],
               [-2., -2., -7.,  3.]])
        >>> p.left_matrix() @ q.wxyz
        array([-101.,  225.,   82.,  -98.])
        >>> L = rk.Quaternion.i.left_matrix()
        >>> bool(np.array_equal(L @ L, -np.eye(4)))
        True
        """
        return self._unary(_rk.quat_left_matrix, 16).reshape(self.shape + (4, 4))

    def right_matrix(self) -> np.ndarray:
        """The 4×4 matrix ``R(q)`` of multiplication by ``q`` on the right.

        ``R(q) @ p.wxyz == (p * q).wxyz``. Left and right multiplications commute:
        ``L(p) R(q) == R(q) L(p)``.

        Returns
        -------
        matrix : ndarray, shape (..., 4, 4)
            ``shape + (4, 4)``, acting on ``w, x, y, z`` columns.

        See Also
        --------
        left_matrix

        Examples
        --------
        >>> import numpy as np
        >>> import rotkit as rk
        >>> p, q = rk.Quaternion(3, -7, 2, -2), rk.Quaternion(-23, 0, 24, 8)
        >>> q.right_matrix() @ p.wxyz
        array([-101.,  225.,   82.,  -98.])
        >>> bool(np.allclose(p.left_matrix() @ q.right_matrix(), q.right_matrix() @ p.left_matrix()))
        True
        """
        return self._unary(_rk.quat_right_matrix, 16).reshape(self.shape + (4, 4))

    # `to_rotation` (the rotation of q / |q|) is defined in rotation.py and installed
    # on this class there: it returns a Rotation, and rotation.py imports this module
    # (a Rotation is built from and read as Quaternions), so this one cannot import
    # rotation.py back without an import cycle. Declared here for type checkers.
    to_rotation: ClassVar[Callable[[Quaternion], Any]]

    # ------------------------------------------------------------------ container
    def __len__(self) -> int:
        """The length of the first batch axis.

        Returns
        -------
        length : int
            ``shape[0]``.

        Raises
        ------
        TypeError
            For a single quaternion.

        Examples
        --------
        >>> import numpy as np
        >>> import rotkit as rk
        >>> len(rk.Quaternion.from_wxyz(np.zeros((3, 4))))
        3
        """
        if self._q.ndim == 1:
            raise TypeError("a single Quaternion has no len()")
        return self._q.shape[0]

    def __getitem__(self, idx) -> "Quaternion":
        """The quaternions at an index, slice or mask, as a new ``Quaternion``.

        Indexing works as on a NumPy array of shape ``shape``; the components are
        never indexed. The result is a copy.

        Parameters
        ----------
        idx : int, slice, array_like of int or bool, or tuple of them
            Indices into the batch axes.

        Returns
        -------
        quaternion : Quaternion
            The selected quaternions.

        Raises
        ------
        TypeError
            For a single quaternion.

        Examples
        --------
        >>> import numpy as np
        >>> import rotkit as rk
        >>> q = rk.Quaternion.from_wxyz(np.arange(12.0).reshape(3, 4))
        >>> print(q[1])
        4 + 5i + 6j + 7k
        >>> q[1:].wxyz
        array([[ 4.,  5.,  6.,  7.],
               [ 8.,  9., 10., 11.]])
        """
        if self._q.ndim == 1:
            raise TypeError("a single Quaternion cannot be indexed")
        if isinstance(idx, tuple):
            idx = idx + (slice(None),) if Ellipsis not in idx else idx
        return _wrap(np.ascontiguousarray(self._q[idx]))

    def __iter__(self):
        """Iterate over the quaternions along the first batch axis.

        Yields
        ------
        quaternion : Quaternion
            ``self[0]``, ``self[1]``, …

        Raises
        ------
        TypeError
            For a single quaternion.

        Examples
        --------
        >>> import rotkit as rk
        >>> for q in rk.Quaternion.from_wxyz([[1, 2, 3, 4], [0, 5, 6, 0]]):
        ...     print(q)
        1 + 2i + 3j + 4k
        0 + 5i + 6j + 0k
        """
        if self._q.ndim == 1:
            raise TypeError("a single Quaternion is not iterable")
        for i in range(len(self)):
            yield self[i]

    def copy(self) -> "Quaternion":
        """A copy, with its own array of components.

        Returns
        -------
        copy : Quaternion
            Quaternions equal to these.

        Examples
        --------
        >>> import rotkit as rk
        >>> q = rk.Quaternion(1, 2, 3, 4)
        >>> c = q.copy()
        >>> c == q, c is q
        (True, False)
        """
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
        """The algebraic form ``w + xi + yj + zk`` with a fixed number of decimals.

        Every component is written with `precision` digits after the point, and the
        signs join the terms. A batch is written as a bracketed list.

        NumPy's print options do not apply (``str`` follows them).

        Parameters
        ----------
        precision : int, optional
            Digits after the decimal point. Default None: each component in the
            shortest form that reads back exactly (``0.1``, ``2``).

        Returns
        -------
        text : str
            The formatted quaternion(s).

        Examples
        --------
        >>> import numpy as np
        >>> import rotkit as rk
        >>> q = rk.Quaternion(-3.14, 2.718, 1.618, -0.618)
        >>> print(q.inv().format(4))
        -0.1551 - 0.1342i - 0.0799j + 0.0305k
        >>> print(rk.Quaternion(0, np.pi / 6).exp().format(3))
        0.866 + 0.500i + 0.000j + 0.000k
        """
        if self._q.ndim != 1:
            return "[" + ", ".join(q.format(precision) for q in self) + "]"
        w, x, y, z = (float(c) for c in self._q)
        return _rk.quat_format(w, x, y, z, precision)

    def __repr__(self) -> str:
        if self._q.ndim == 1:
            return f"Quaternion({', '.join(repr(float(c)) for c in self._q)})"
        return f"Quaternion.from_wxyz({np.array2string(self._q, separator=', ')})"


Quaternion.one = _wrap(np.array([1.0, 0.0, 0.0, 0.0]))
Quaternion.i = _wrap(np.array([0.0, 1.0, 0.0, 0.0]))
Quaternion.j = _wrap(np.array([0.0, 0.0, 1.0, 0.0]))
Quaternion.k = _wrap(np.array([0.0, 0.0, 0.0, 1.0]))

