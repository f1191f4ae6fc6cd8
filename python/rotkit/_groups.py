"""Finite subgroups of SO(3): ``Rotation.create_group``.

The elements come out in scipy's order, so that ``rk.Rotation.create_group(g)``
and scipy's agree element by element. The quaternions of the polyhedral groups
are closed-form constants (Coxeter, *Regular Polytopes*, §3.6: the binary
polyhedral groups as unit quaternions); the cyclic and dihedral ones are built
from rotation vectors by the core. Nothing is composed here.

Arrays out: ``group_elements`` says how the elements are given (quaternions or
rotation vectors) and ``Rotation.create_group`` builds the rotations, so that
this module needs no class module.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from . import _rotkit as _rk
from .exceptions import OutOfRangeError, RotkitError

__all__ = ["group_elements"]

_AXES = ("x", "y", "z", "X", "Y", "Z")


def group_elements(group, axis="Z") -> tuple[str, np.ndarray]:
    """The elements of the group ``'I'`` (60), ``'O'`` (24), ``'T'`` (12), ``'Dn'`` (2n)
    or ``'Cn'`` (n), ``axis`` the main axis of Cn and Dn: ``("quat", q)`` with ``q``
    the ``x, y, z, w`` rows (not normalized) or ``("rotvec", v)`` with ``v`` the rows
    of rotation vectors, in scipy's order."""
    if not isinstance(group, str):
        # A ValueError, not a TypeError, as scipy's (its tests check it).
        raise RotkitError(f"`group` argument must be a string, got {type(group).__name__}")
    if axis not in _AXES:
        raise RotkitError("`axis` must be one of " + ", ".join(_AXES) + f", got {axis!r}")
    if group in ("I", "O", "T"):
        symbol, order = group, 1
    elif group[:1] in ("C", "D") and group[1:].isdigit():
        symbol, order = group[:1], int(group[1:])
    else:
        raise RotkitError(f"`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn', got {group!r}")
    if order < 1:
        raise OutOfRangeError(f"Group order must be positive, got {order} in {group!r}")
    k = "xyz".index(axis.lower())
    if symbol == "T":
        return "quat", _tetrahedral()
    if symbol == "O":
        return "quat", np.concatenate([_tetrahedral(), _octahedral_extra()])
    if symbol == "I":
        return "quat", np.concatenate([_tetrahedral(), _icosahedral_extra()])
    if symbol == "C":
        return "rotvec", _cyclic_rotvecs(order, k)
    # Dn lists the turns of Cn by their rotation vectors of angle in [0, π] (as scipy
    # does, so w >= 0 there; the core's round trip, as Rotation.as_rotvec), then the flips.
    turns = _rk.so3_to_rotvec(_rk.so3_from_rotvec(_cyclic_rotvecs(order, k)))
    return "rotvec", np.concatenate([turns, _dihedral_flips(order, k)])


def _tetrahedral() -> np.ndarray:
    """The 12 rotations of the tetrahedron, ``x, y, z, w``: the half turns about the
    coordinate axes and the identity, then the eight third turns ``(½, ±½, ±½, ±½)``."""
    q = [list(r) for r in np.eye(4)]
    for s_w, s_y, s_z in itertools.product((1, -1), (-1, 1), (-1, 1)):
        q.append([0.5, 0.5 * s_y, 0.5 * s_z, 0.5 * s_w])
    return np.array(q)


def _octahedral_extra() -> np.ndarray:
    """The 12 rotations the octahedron adds: the quarter turns about ±x, ±y, ±z and
    the half turns about the six face diagonals (axes ``e_i ± e_j``)."""
    c = math.sqrt(0.5)
    q = []
    for i, s in [(0, 1), (1, 1), (2, 1), (2, -1), (1, -1), (0, -1)]:
        r = [0.0, 0.0, 0.0, c]
        r[i] = s * c
        q.append(r)
    for i, j in [(1, 2), (0, 2), (0, 1)]:
        for s in (1, -1):
            r = [0.0, 0.0, 0.0, 0.0]
            r[i], r[j] = s * c, c
            q.append(r)
    return np.array(q)


def _icosahedral_extra() -> np.ndarray:
    """The 48 rotations the icosahedron adds to the tetrahedron's 12: the even
    permutations of ``(½, ½/φ, φ/2, 0)`` with every sign of the non-zero entries,
    one of ``±q`` each (first non-zero entry positive), in scipy's order."""
    phi = (1 + math.sqrt(5)) / 2
    value = {"a": 0.5, "b": 0.5 / phi, "c": phi / 2, "0": 0.0}
    # scipy lists them lexicographically with +a < +b < +c < -a < -b < -c < 0.
    rank = {"+a": 0, "+b": 1, "+c": 2, "-a": 3, "-b": 4, "-c": 5, "0": 6}
    rows = set()
    for perm in itertools.permutations(range(4)):
        if _parity(perm):
            continue
        sym = [("a", "b", "c", "0")[p] for p in perm]
        for signs in itertools.product("+-", repeat=3):
            it = iter(signs)
            row = tuple("0" if s == "0" else next(it) + s for s in sym)
            if next(e for e in row if e != "0")[0] == "+":
                rows.add(row)
    ordered = sorted(rows, key=lambda r: [rank[e] for e in r])
    return np.array([[0.0 if e == "0" else (1 if e[0] == "+" else -1) * value[e[1]] for e in r] for r in ordered])


def _parity(perm) -> int:
    """0 for an even permutation, 1 for an odd one."""
    p, odd = list(perm), 0
    for i in range(len(p)):
        while p[i] != i:
            j = p[i]
            p[i], p[j] = p[j], p[i]
            odd ^= 1
    return odd


def _cyclic_rotvecs(n: int, k: int) -> np.ndarray:
    """The turns by ``2πj/n``, j = 0 … n−1, about axis ``k``, as rotation vectors."""
    rv = np.zeros((n, 3))
    rv[:, k] = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return rv


def _dihedral_flips(n: int, k: int) -> np.ndarray:
    """The n half turns about axes perpendicular to axis ``k`` at angles ``πj/n``, measured
    from the next axis ``k+1`` towards ``k+2`` (cyclically), as rotation vectors."""
    t = np.linspace(0, np.pi, n, endpoint=False)
    rv = np.zeros((n, 3))
    rv[:, (k + 1) % 3] = np.pi * np.cos(t)
    rv[:, (k + 2) % 3] = np.pi * np.sin(t)
    return rv
