"""2D rotations as unit complex numbers (the notes §2–6)."""

from __future__ import annotations

import numpy as np

from . import _rotkit as _rk
from ._rng import NOT_GIVEN, generator, scipy_signature
from ._arrays import angles_in, angles_out, as_real, broadcast_pair, broadcast_rows, check_finite, common_dtype, flat, last_dim

__all__ = ["Rotation2D", "complex_matrix"]

# How far from orthogonal a 2x2 matrix may be (‖MᵀM − I‖_F) and still be read as a rotation.
_MATRIX_TOL = {np.dtype(np.float64): 1e-6, np.dtype(np.float32): 1e-4}


def _complex_parts(z, name: str) -> np.ndarray:
    """`z` (complex or real, scalar or array) as a `(..., 2)` real array of (re, im)."""
    if isinstance(z, (str, bytes)):
        raise TypeError(f"{name} must be complex numbers, got a string {z!r}")
    a = np.asarray(z)
    if a.dtype.kind == "c":
        dt = np.float32 if a.dtype == np.complex64 else np.float64
        return np.stack([a.real, a.imag], axis=-1).astype(dt, copy=False)
    r = as_real(a, name)
    return np.stack([r, np.zeros_like(r)], axis=-1)


def complex_matrix(z) -> np.ndarray:
    """The real 2×2 matrix ``[[a, −b], [b, a]]`` of multiplication by ``z = a + bi``.

    Parameters
    ----------
    z : complex or array_like of complex, shape (...)

    Returns
    -------
    ndarray, shape (..., 2, 2)

    Examples
    --------
    >>> import rotkit as rk
    >>> rk.complex_matrix(1j)
    array([[ 0., -1.],
           [ 1.,  0.]])
    """
    p = _complex_parts(z, "z")
    return _rk.so2_matrix(flat(p, 2)).reshape(p.shape[:-1] + (2, 2))


def _wrap(z: np.ndarray) -> "Rotation2D":
    r = object.__new__(Rotation2D)
    r._z = z
    return r


class Rotation2D:
    """Rotations of the plane, stored as unit complex numbers ``cos θ + i sin θ``.

    Build one with :meth:`from_angle`, :meth:`from_complex` or :meth:`from_matrix`.
    A scalar input gives a single rotation (``shape == ()``); an array gives a batch.
    Positive angles turn counter-clockwise.

    Examples
    --------
    >>> import rotkit as rk
    >>> r = rk.Rotation2D.from_angle(30, degrees=True)
    >>> print(r.apply(2 - 2j))
    (2.732050807568877-0.7320508075688775j)
    """

    # `_z` in a slot for speed; `__dict__` so that instances take new attributes, as
    # Rotation's do (copies and pickles keep them).
    __slots__ = ("_z", "__dict__", "__weakref__")
    _z: np.ndarray  # the unit complex numbers as (..., 2) rows [re, im]

    def __init__(self, *args, **kwargs):
        raise TypeError("build a Rotation2D with from_angle, from_complex or from_matrix")

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_angle(cls, theta, degrees: bool = False) -> "Rotation2D":
        """``e^{iθ}``. ``theta`` : float or array_like, shape (...)."""
        t = angles_in(theta, "theta", degrees)
        _finite(t, "theta")
        return _wrap(_rk.so2_from_angle(flat(t[..., None], 1)).reshape(t.shape + (2,)))

    @classmethod
    def from_complex(cls, z) -> "Rotation2D":
        """``z/|z|``. ValueError for zero or non-finite ``z``."""
        p = _complex_parts(z, "z")
        return _wrap(_rk.so2_from_complex(flat(p, 2)).reshape(p.shape))

    @classmethod
    def from_matrix(cls, matrix) -> "Rotation2D":
        """From rotation matrices, shape ``(..., 2, 2)``.

        A matrix within 1e-6 (float32: 1e-4) of orthogonal, ``‖MᵀM − I‖_F``, is
        projected to the nearest rotation; a reflection, singular matrix or any
        other matrix is a ValueError."""
        m = as_real(matrix, "matrix")
        if m.ndim < 2 or m.shape[-2:] != (2, 2):
            raise ValueError(f"matrix must have shape (..., 2, 2), got shape {m.shape}")
        out = _rk.so2_from_matrix(flat(m, 4), _MATRIX_TOL[m.dtype])
        return _wrap(out.reshape(m.shape[:-2] + (2,)))

    @classmethod
    def identity(cls, n: int | None = None) -> "Rotation2D":
        """The identity, or ``n`` of them."""
        z = np.zeros((2,) if n is None else (_count(n, "n"), 2))
        z[..., 0] = 1.0
        return _wrap(z)

    @classmethod
    @scipy_signature("n", for_classmethod=True)
    def random(cls, _n=None, _rng=NOT_GIVEN, /, *, n=None, rng=NOT_GIVEN, random_state=NOT_GIVEN) -> "Rotation2D":
        """Uniformly distributed rotations: angles drawn uniformly from [−π, π).

        ``n`` rotations, or one when None. ``rng`` and ``random_state`` choose the
        generator as for :meth:`rotkit.Rotation.random` (scipy's rules): ``rng=`` by
        keyword goes through ``numpy.random.default_rng``; by position, or as
        ``random_state=``, an int seeds a ``RandomState``; with neither, NumPy's global
        state is used (``np.random.seed`` makes the draws repeatable)."""
        if n is not None and _n is not None:
            raise TypeError("random() got multiple values for argument 'n'")
        g = generator("random", _rng, rng, random_state)
        n = _n if n is None else n
        t = g.uniform(-np.pi, np.pi, size=None if n is None else _count(n, "n"))
        return cls.from_angle(t)

    # ------------------------------------------------------------------ conversion
    def as_angle(self, degrees: bool = False) -> np.ndarray:
        """The angle in (−π, π] (or degrees), shape ``self.shape``."""
        a = _rk.so2_angle(flat(self._z, 2)).reshape(self.shape)
        a = angles_out(a, degrees)
        return a[()] if a.ndim == 0 else a

    def as_complex(self) -> np.ndarray:
        """``cos θ + i sin θ`` as complex128 (complex64 for float32)."""
        c = self._z[..., 0] + 1j * self._z[..., 1]
        c = c.astype(np.complex64 if self._z.dtype == np.float32 else np.complex128)
        return c[()] if c.ndim == 0 else c

    def as_matrix(self) -> np.ndarray:
        """``[[cos θ, −sin θ], [sin θ, cos θ]]``, shape ``(..., 2, 2)``."""
        return _rk.so2_matrix(flat(self._z, 2)).reshape(self.shape + (2, 2))

    # ------------------------------------------------------------------ operations
    def apply(self, points):
        """Turn points: ``(..., 2)`` real arrays, or complex numbers (the same kind comes back)."""
        is_complex = np.iscomplexobj(points)
        if is_complex:
            p = _complex_parts(points, "points")
        else:
            p = as_real(points, "points")
            last_dim(p, 2, "points", "2D points as x, y; or pass complex numbers")
        check_finite(p, "points")
        z = self._z
        dt = common_dtype(z, p)
        a, b, shape = broadcast_pair(z.astype(dt, copy=False), p.astype(dt, copy=False), 2, 2, ("rotations", "points"))
        out = _rk.so2_apply(a, b).reshape(shape + (2,))
        if is_complex:
            c = out[..., 0] + 1j * out[..., 1]
            return c[()] if c.ndim == 0 else c
        return out

    def __mul__(self, other):
        if not isinstance(other, Rotation2D):
            return NotImplemented
        dt = common_dtype(self._z, other._z)
        a, b, shape = broadcast_pair(self._z.astype(dt, copy=False), other._z.astype(dt, copy=False), 2, 2, ("self", "other"))
        return _wrap(_rk.so2_compose(a, b).reshape(shape + (2,)))

    def inv(self) -> "Rotation2D":
        """The inverse rotation (the conjugate)."""
        return _wrap(_rk.so2_inverse(flat(self._z, 2)).reshape(self._z.shape))

    def __pow__(self, t, modulus=None) -> "Rotation2D":
        """Rotation by ``t`` times the angle in (−π, π]."""
        if modulus is not None:
            return NotImplemented
        t = as_real(t, "t").astype(self._z.dtype, copy=False)
        _finite(t, "t")
        a, tt, shape = broadcast_pair(self._z, t[..., None], 2, 1, ("rotations", "t"))
        return _wrap(_rk.so2_powf(a, tt).reshape(shape + (2,)))

    def slerp(self, other: "Rotation2D", t) -> "Rotation2D":
        """Interpolate along the shorter arc: ``t = 0`` gives ``self``, ``t = 1`` gives ``other``.

        Broadcasts ``self``, ``other`` and ``t``; at exactly opposite rotations the turn is
        counter-clockwise."""
        if not isinstance(other, Rotation2D):
            raise TypeError(f"other must be a Rotation2D, got {type(other).__name__}")
        dt = common_dtype(self._z, other._z)
        t = as_real(t, "t").astype(dt, copy=False)
        _finite(t, "t")
        a, b, tt, shape = broadcast_rows(
            [self._z.astype(dt, copy=False), other._z.astype(dt, copy=False), t[..., None]], [2, 2, 1], ("self", "other", "t")
        )
        return _wrap(_rk.so2_slerp(a, b, tt).reshape(shape + (2,)))

    def angle_to(self, other: "Rotation2D") -> np.ndarray:
        """The unsigned angle between the rotations, in [0, π]."""
        if not isinstance(other, Rotation2D):
            raise TypeError(f"other must be a Rotation2D, got {type(other).__name__}")
        dt = common_dtype(self._z, other._z)
        a, b, shape = broadcast_pair(self._z.astype(dt, copy=False), other._z.astype(dt, copy=False), 2, 2, ("self", "other"))
        r = _rk.so2_angle_to(a, b).reshape(shape)
        return r[()] if r.ndim == 0 else r

    # ------------------------------------------------------------------ container
    @property
    def shape(self) -> tuple:
        return self._z.shape[:-1]

    @property
    def single(self) -> bool:
        return self._z.ndim == 1

    def __len__(self) -> int:
        if self.single:
            raise TypeError("a single Rotation2D has no len()")
        return self._z.shape[0]

    def __getitem__(self, idx) -> "Rotation2D":
        if self.single:
            raise TypeError("a single Rotation2D cannot be indexed")
        return _wrap(np.ascontiguousarray(self._z[idx]))

    def __iter__(self):
        if self.single:
            raise TypeError("a single Rotation2D is not iterable")
        for i in range(len(self)):
            yield self[i]

    def __reduce__(self):
        return (_wrap, (self._z,), self.__dict__ or None)

    def __repr__(self) -> str:
        return f"Rotation2D.from_angle({np.array2string(np.asarray(self.as_angle()), separator=', ')})"

    # ------------------------------------------------------------------ statistics (issue 4, see _align.py)
    def mean(self, weights=None) -> "Rotation2D":
        """The weighted circular mean ``Σ wᵢ zᵢ / |Σ wᵢ zᵢ|`` of all the rotations, a single
        Rotation2D (the chordal L2 mean). ``weights`` broadcast to ``shape``, non-negative."""
        from ._align import mean_2d

        return mean_2d(self, weights)

    @staticmethod
    def align_vectors(a, b, weights=None):
        """The rotation minimizing ``Σ wᵢ |aᵢ − R bᵢ|²`` for 2D vectors ``a``, ``b`` of shape
        ``(2,)`` or ``(N, 2)``, in closed form, and the rssd. One infinite weight aligns
        its pair exactly. Returns ``(Rotation2D, rssd)``."""
        from ._align import align_vectors_2d

        return align_vectors_2d(a, b, weights)


def _finite(a: np.ndarray, name: str) -> None:
    """Angles and exponents must be finite: a NaN angle is no rotation."""
    if not np.isfinite(a).all():
        bad = np.flatnonzero(~np.isfinite(a))[0] if a.ndim else None
        at = name if bad is None else f"{name}[{bad}]"
        raise ValueError(f"{at} must be finite, got {a.flat[0 if bad is None else bad]}")


def _count(n, name: str) -> int:
    if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 0:
        raise ValueError(f"{name} must be a non-negative integer, got {n!r}")
    return int(n)
