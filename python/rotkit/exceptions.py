"""The exceptions and warnings rotkit raises.

Every bad value is a :class:`RotkitError`, a :class:`ValueError`, so code written for
scipy (``except ValueError``) keeps working; its subclasses say what was wrong. A wrong
Python type (a string where an array is expected, a complex array where real numbers
are) is a :class:`TypeError`, as in NumPy. Messages name the argument, what was
expected and what came in, with the index of the first bad element in a batch::

    RotkitError (ValueError)
    ├── NonFiniteError       NaN or inf, or a result that would overflow
    ├── ZeroNormError        a zero quaternion, complex number or axis
    ├── NotARotationError    a matrix with det <= 0, or too far from orthogonal
    ├── ShapeError           a wrong shape, or lengths that do not match
    ├── SequenceError        a bad Euler sequence or Davenport axes/order
    ├── OutOfRangeError      a number outside the values it may take
    └── NotUniqueError       inputs that do not determine the result

The compiled extension raises these same classes: each error of the Rust core maps
to exactly one of them (``crates/rotkit-python/src/errors.rs``). This module imports
nothing from rotkit, so the extension can look its classes up at any time.
"""

__all__ = [
    "GimbalLockWarning",
    "NonFiniteError",
    "NotARotationError",
    "NotUniqueError",
    "OutOfRangeError",
    "RotkitError",
    "SequenceError",
    "ShapeError",
    "ZeroNormError",
]


class RotkitError(ValueError):
    """An input of the right type with a value rotkit cannot use.

    The base of rotkit's exceptions; raised itself for a bad value that none of the
    subclasses describes (keyframe times that do not increase, weights that are all
    zero or more than one infinite, an unknown group or axis name). A ``ValueError``,
    so ``except ValueError`` and scipy's tests catch it."""


class NonFiniteError(RotkitError):
    """An input has a NaN or infinite component where a finite number is needed.

    Raised for quaternions, matrices, vectors, angles, exponents, weights and times;
    in a batch the message names the first bad element (``quat[3]``). Also raised when
    a finite input would give an infinite result in the working precision (a vector
    near the float maximum turned, the inverse of a float32 quaternion of norm 1e-39)."""


class ZeroNormError(RotkitError):
    """A quaternion, complex number or axis of norm zero where a direction is needed.

    It has no rotation to normalize to; rotkit never turns it into an identity. Also
    raised by ``align_vectors`` for zero primary vectors and by ``from_davenport`` for a
    zero axis."""


class NotARotationError(RotkitError):
    """A matrix given as a rotation is not one: its determinant is not positive beyond
    rounding (a reflection or a singular matrix), or it is too far from orthogonal to
    project (a 2D matrix beyond ``Rotation2D.from_matrix``'s tolerance, a 3D one too
    ill-conditioned for the working precision). Any other 3D matrix with ``det > 0``
    is projected to the nearest rotation."""


class ShapeError(RotkitError):
    """An array has the wrong shape (the last axis is not 4, 3, (3, 3) or 2; a scalar
    where a vector is needed), batches that must broadcast or match in length do not,
    or there are fewer elements than the operation needs (an empty set to average,
    one keyframe)."""


class SequenceError(RotkitError):
    """The axes of Euler or Davenport angles are not a valid sequence: a ``seq`` that
    is not 1 to 3 letters of ``xyz`` or ``XYZ`` (not mixed, no axis repeated next to
    itself, 3 axes to convert to angles), Davenport ``axes`` whose consecutive axes are
    not orthogonal or that number more than 3, or an ``order`` other than
    ``'e'``/``'extrinsic'`` and ``'i'``/``'intrinsic'``."""


class OutOfRangeError(RotkitError):
    """A number outside the values it may take: an interpolation time outside the
    keyframes, a derivative order other than 0, 1 or 2, a negative count or weight,
    a thread count or group order that is not positive, an axis index out of bounds."""


class NotUniqueError(RotkitError):
    """The inputs do not determine the result: the mean of rotations that cancel (two
    rotations π apart, equally weighted), the alignment of vectors that are all
    parallel, or a sensitivity matrix that is not defined (one vector pair, an
    infinite weight)."""


class GimbalLockWarning(UserWarning):
    """Euler or Davenport angles were asked for a rotation at gimbal lock.

    The middle angle is within 1e-7 rad of its singular value, so only the sum or
    difference of the outer angles is determined."""
